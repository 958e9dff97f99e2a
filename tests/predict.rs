//! Predictions: the response contract, equilibrium, the study's qualitative
//! pattern (Table 4-4), symmetry, bounds, and bad input naming the field.

mod equilibrium_common;

use equilibrium_common::balance;
use legforce::input::FieldError;
use legforce::model::Model;
use legforce::tasks::{predict, PredictionRequest};
use serde_json::{json, Value};

/// A request written as JSON, its answer read back as JSON: these tests read fields by name.
fn predict_value(model: &Model, req: &Value) -> Result<Value, FieldError> {
    let typed: PredictionRequest = legforce::input::from_value(req.clone())?;
    Ok(serde_json::to_value(predict(model, &typed)?).unwrap())
}

const GROUPS: &str = r#"{"knee_flexors":0.6225,"knee_extensors":0.561,"hip_abductors":0.554,"hip_adductors":0.593}"#;

/// The six maximal conditions of Table 4-3 (hip, abduction, knee, ankle; X, Y, Z torque).
const TABLE_4_3: [(&str, [f64; 4], [f64; 3]); 6] = [
    ("one_foot_braking", [121.5, 94.6, 144.3, 88.7], [603.1, 347.6, 33.6]),
    ("one_foot_braking", [115.4, 95.1, 125.8, 76.5], [564.6, 366.9, 33.2]),
    ("one_foot_braking", [111.5, 95.0, 109.7, 64.3], [478.3, 356.1, 28.2]),
    ("two_foot_bracing", [120.5, 97.3, 142.7, 88.6], [781.6, 398.0, 71.6]),
    ("two_foot_bracing", [115.0, 99.7, 123.5, 75.4], [733.8, 439.5, 58.8]),
    ("two_foot_bracing", [110.7, 99.9, 108.5, 64.4], [636.5, 424.0, 46.6]),
];

fn request(i: usize) -> Value {
    let (task, p, f) = TABLE_4_3[i];
    json!({
        "subject": {"mass_kg": 74.4, "stature_cm": 178.4, "hip_to_hip_cm": 16.7, "femur_cm": 42.8, "leg_cm": 41.2},
        "strength": {"groups": serde_json::from_str::<Value>(GROUPS).unwrap()},
        "task": task,
        "posture": {"convention": "seed", "hip_flexion": p[0], "hip_abduction": p[1], "knee": p[2], "ankle": p[3]},
        "pedal": {"force_x_N": f[0], "force_y_N": f[1], "torque_z_Nm": f[2]},
        "criterion": "minmax"
    })
}

fn force(r: &Value, side: &str, name: &str) -> f64 {
    r["muscles"].as_array().unwrap().iter().find(|m| m["name"] == name && m["side"] == side).unwrap()["force_N"].as_f64().unwrap()
}

#[test]
fn response_has_the_contract_shape_and_equilibrium_holds() {
    let model = Model::embedded();
    for i in [0, 3] {
        let r = predict_value(&model, &request(i)).unwrap();
        let sides: Vec<&str> = if i < 3 { vec!["right"] } else { vec!["right", "left"] };
        assert_eq!(r["muscles"].as_array().unwrap().len(), 35 * sides.len());
        assert_eq!(r["solver"]["status"], "Solved");
        for side in &sides {
            for c in legforce::model::LEG_COORDINATES {
                assert!(r["joint_moments_Nm"][side][c].is_number());
                assert!(r["model_posture_deg"][side][c].is_number());
            }
            for j in ["hip", "knee", "ankle"] {
                assert_eq!(r["joint_reactions_N"][side][j].as_array().unwrap().len(), 3);
            }
        }
        let beta = r["max_activation"].as_f64().unwrap();
        let max_a = r["muscles"].as_array().unwrap().iter().map(|m| m["activation"].as_f64().unwrap()).fold(0.0, f64::max);
        assert!((beta - max_a).abs() <= 1e-9 * beta.max(1.0));
        assert_eq!(r["within_strength"].as_bool().unwrap(), beta <= 1.0 + 1e-9);
        // equilibrium: muscles + supports + seat balance the pedal load and the weight
        let typed: PredictionRequest = legforce::input::from_value(request(i)).unwrap();
        for (err, normal, _) in balance(&model, &typed) {
            assert!(err <= 1e-9, "condition {i}: equilibrium off by {err:e} of the applied moments");
            assert!(normal >= 0.0);
        }
    }
}

#[test]
fn seed_postures_map_as_documented() {
    let model = Model::embedded();
    let r = predict_value(&model, &request(1)).unwrap();
    let q = &r["model_posture_deg"]["right"];
    let close = |k: &str, v: f64| assert!((q[k].as_f64().unwrap() - v).abs() < 1e-9, "{k}");
    close("hip_flexion", 180.0 - 115.4);
    close("hip_adduction", 90.0 - 95.1);
    close("knee_angle", -(180.0 - 125.8));
    close("ankle_angle", 90.0 - 76.5);
    close("hip_rotation", 0.0);
    close("subtalar_angle", 0.0);
}

#[test]
fn the_studys_pattern_holds() {
    let model = Model::embedded();
    let results: Vec<Value> = (0..6).map(|i| predict_value(&model, &request(i)).unwrap()).collect();
    for (i, r) in results.iter().enumerate() {
        // Antagonists idle under min/max: the toe extensors and the hamstrings.
        for m in ["ExtensorDigitorumLongus", "ExtensorHallucisLongus", "Semitendinosus", "Semimembranosus", "BicepsFemorisCaputLongum", "BicepsFemorisCaputBreve"] {
            assert!(force(r, "right", m) < 0.5, "condition {i}: {m} carries {} N", force(r, "right", m));
        }
        // Tibialis anterior is not zero here (docs/predictions.md): the pedal load
        // asks for subtalar inversion about gait2392's oblique axis, and the
        // min-norm tie-break shares it with TA at a low activation.
        let ta = r["muscles"].as_array().unwrap().iter().find(|m| m["name"] == "TibialisAnterior").unwrap()["activation"].as_f64().unwrap();
        assert!(ta < 0.2, "condition {i}: TA activation {ta}");
        // Plantarflexors and knee extensors carry the load.
        assert!(force(r, "right", "Soleus") > 400.0);
        assert!(force(r, "right", "VastusLateralis") > 150.0);
    }
    for (a, b) in [(0, 1), (1, 2), (3, 4), (4, 5)] {
        assert!(force(&results[b], "right", "Soleus") > force(&results[a], "right", "Soleus"), "soleus rises as the knee closes");
        assert!(force(&results[b], "right", "VastusLateralis") > force(&results[a], "right", "VastusLateralis"), "vasti rise as the knee closes");
    }
    for k in 0..3 {
        let one: f64 = ["Soleus", "VastusLateralis", "VastusMedialis", "VastusIntermedius"].iter().map(|m| force(&results[k], "right", m)).sum();
        let two: f64 = ["Soleus", "VastusLateralis", "VastusMedialis", "VastusIntermedius"].iter().map(|m| force(&results[k + 3], "right", m)).sum();
        assert!(one > two, "one-foot braking per leg exceeds two-foot bracing at knee target {k}");
    }
}

#[test]
fn two_foot_bracing_is_mirror_symmetric() {
    let model = Model::embedded();
    let r = predict_value(&model, &request(4)).unwrap();
    for name in &model.muscle_names {
        let (fr, fl) = (force(&r, "right", name), force(&r, "left", name));
        assert!((fr - fl).abs() <= 1e-6 * fr.abs().max(1.0), "{name}: right {fr} left {fl}");
    }
    let (hr, hl) = (&r["joint_reactions_N"]["right"]["hip"], &r["joint_reactions_N"]["left"]["hip"]);
    assert!((hr[0].as_f64().unwrap() - hl[0].as_f64().unwrap()).abs() < 1e-6 * 1000.0);
    assert!((hr[2].as_f64().unwrap() + hl[2].as_f64().unwrap()).abs() < 1e-6 * 1000.0, "lateral components mirror");
}

#[test]
fn a_lower_bound_imposes_co_contraction() {
    let model = Model::embedded();
    let mut req = request(2);
    req["bounds"] = json!({"right": {"TibialisAnterior": {"lower": 0.2}}});
    let r = predict_value(&model, &req).unwrap();
    let ta = r["muscles"].as_array().unwrap().iter().find(|m| m["name"] == "TibialisAnterior").unwrap()["activation"].as_f64().unwrap();
    assert!((ta - 0.2).abs() < 1e-6, "TA at its lower bound, got {ta}");
    let base = predict_value(&model, &request(2)).unwrap();
    assert!(force(&r, "right", "Soleus") > force(&base, "right", "Soleus"), "plantarflexors compensate the antagonist");
}

#[test]
fn generic_load_case_balances_the_stated_loads() {
    let model = Model::embedded();
    let req = json!({
        "posture": {"convention": "model", "right": {"hip_flexion": 60, "hip_adduction": -5, "hip_rotation": 0, "knee_angle": -70, "ankle_angle": 20, "subtalar_angle": 0}},
        "loads": [{"side": "right", "body": "calcn", "point_m": [0.12, -0.01, 0.0], "force_N": [-300.0, 200.0, 0.0], "moment_Nm": [0.0, 0.0, 10.0]}],
        "supports": ["hip_adduction", "hip_rotation"],
        "gravity": false
    });
    let r = predict_value(&model, &req).unwrap();
    assert_eq!(r["muscles"].as_array().unwrap().len(), 35);
    let same = predict_value(&model, &req).unwrap();
    assert_eq!(serde_json::to_string(&r["muscles"]).unwrap(), serde_json::to_string(&same["muscles"]).unwrap(), "bit-identical");
    let typed: PredictionRequest = legforce::input::from_value(req).unwrap();
    for (err, _, _) in balance(&model, &typed) {
        assert!(err <= 1e-9, "equilibrium off by {err:e} of the applied moments");
    }
    // Closed form: a free moment M on the femur (gravity off, hip ab/adduction and rotation
    // supported) asks nothing of the knee, ankle and subtalar joints, and of the muscles a
    // hip flexion moment of -(hip flexion axis . M), with M as the request states it.
    let m = [4.0, -3.0, 20.0];
    let posture = json!({"hip_flexion": 70, "hip_adduction": 0, "hip_rotation": 0, "knee_angle": -60, "ankle_angle": 10, "subtalar_angle": 0});
    let req = json!({"posture": {"convention": "model", "right": posture}, "loads": [{"side": "right", "body": "femur", "point_m": [0.0, -0.2, 0.0], "moment_Nm": m}], "gravity": false});
    let r = predict_value(&model, &req).unwrap();
    let mut ws = legforce::geometry::Workspace::new(&model);
    let q = legforce::geometry::LegPosture::from_degrees([70.0, 0.0, 0.0, -60.0, 10.0, 0.0]);
    legforce::geometry::forward_kinematics(&model, &mut ws, legforce::model::Side::Right, &q, &legforce::tasks::conventions::pelvis_pose(90.0));
    let axis = ws.axes[0];
    let expected = -(axis.x * m[0] + axis.y * m[1] + axis.z * m[2]);
    let jm = &r["joint_moments_Nm"]["right"];
    assert!((jm["hip_flexion"].as_f64().unwrap() - expected).abs() <= 1e-9 * 20.0, "hip flexion {} vs {expected}", jm["hip_flexion"]);
    assert!(expected.abs() > 10.0, "the moment must load the hip flexion: {expected}");
    for c in ["knee_angle", "ankle_angle", "subtalar_angle"] {
        assert!(jm[c].as_f64().unwrap().abs() <= 1e-9, "{c}: {}", jm[c]);
    }
}

#[test]
fn an_unsatisfiable_problem_gets_a_reason() {
    let model = Model::embedded();
    let mut req = request(0);
    let all_zero: serde_json::Map<String, Value> = model.muscle_names.iter().map(|m| (m.clone(), json!({"upper": 0.0}))).collect();
    req["bounds"] = json!({"right": all_zero});
    let e = predict_value(&model, &req).unwrap_err();
    assert_eq!(e.field, "(problem)");
    assert!(e.reason.to_lowercase().contains("infeasible"), "{}", e.reason);
}

#[test]
fn bad_input_names_the_field() {
    let model = Model::embedded();
    let cases: Vec<(&str, Value, &str)> = vec![
        ("/task", json!("one_foot_pushing"), "task"),
        ("/posture/convention", json!("dutch"), "posture.convention"),
        ("/posture/knee", json!(200.0), "posture.knee"),
        ("/posture/hip_flexion", json!(40.0), "posture.hip_flexion"),
        ("/pedal/force_x_N", json!("NaN"), "pedal.force_x_N"),
        // The sign rule of sessions holds here too: the study's pedal forces are pushes.
        ("/pedal/force_x_N", json!(-5.0), "pedal.force_x_N"),
        ("/pedal/force_y_N", json!(-347.6), "pedal.force_y_N"),
        ("/power", json!(3), "power"),
        // serde would read a struct from an array by position; the schema says object.
        ("/subject", json!([74.4, 178.4, 16.7, 42.8, 41.2]), "subject"),
        ("/strength", json!([]), "strength"),
        ("/pedal/torque_z_Nm", json!("Infinity"), "pedal.torque_z_Nm"),
        ("/subject/femur_cm", json!(100.0), "subject.femur_cm"),
        ("/subject/leg_cm", json!(-4.0), "subject.leg_cm"),
        ("/subject/hip_to_hip_cm", json!(5.0), "subject.hip_to_hip_cm"),
        ("/strength/groups/knee_flexors", json!(-0.5), "strength.groups.knee_flexors"),
        ("/strength/groups/ankle_people", json!(0.5), "strength.groups.ankle_people"),
        ("/criterion", json!("maxmin"), "criterion"),
        ("/pedal", json!({"force_x_N": 1.0}), "pedal.force_y_N"),
    ];
    for (ptr, value, field) in cases {
        let mut req = request(0);
        let (parent, key) = ptr.rsplit_once('/').unwrap();
        let target = if parent.is_empty() { &mut req } else { req.pointer_mut(parent).unwrap() };
        target[key] = value;
        let e = predict_value(&model, &req).unwrap_err();
        assert_eq!(e.field, field, "{ptr}: {e}");
    }
}

/// Far beyond strength (kN pedal loads at an extreme posture) the power-3 solve is
/// retried on the problem scaled to activations near 1. Exact by homogeneity: with
/// gravity off the demand is linear in the pedal, so the answer at load P is k times
/// the answer at P / k, which solves directly.
#[test]
fn polynomial_3_far_beyond_strength_solves_and_scales_exactly() {
    let model = Model::embedded();
    let req_seat = |scale: f64, seat: &str| {
        json!({
            "subject": {"mass_kg": 74.4, "stature_cm": 178.4, "hip_to_hip_cm": 16.7, "femur_cm": 42.8, "leg_cm": 41.2},
            "task": "one_foot_braking",
            "posture": {"convention": "seed", "hip_flexion": 208.19, "hip_abduction": -13.4, "knee": 76.57, "ankle": 17.5},
            "pedal": {"force_x_N": 4544.96 / scale, "force_y_N": 4482.93 / scale, "torque_z_Nm": 1728.83 / scale},
            "criterion": "polynomial", "power": 3, "gravity": false,
            // without the seat, the hip flexion moment is the muscles' alone and scales exactly
            "seat": seat
        })
    };
    let req = |scale: f64| req_seat(scale, "none");
    let big = predict_value(&model, &req(1.0)).unwrap();
    let stages: Vec<&str> = big["solver"]["stages"].as_array().unwrap().iter().map(|s| s["name"].as_str().unwrap()).collect();
    assert!(stages.contains(&"poly3-scale"), "the direct solve did not need the scaled retry here: {stages:?}");
    let k = 50.0;
    let small = predict_value(&model, &req(k)).unwrap();
    assert!(!small["solver"]["stages"].as_array().unwrap().iter().any(|s| s["name"] == "poly3-scale"), "P/k solves directly");
    let acts = |r: &Value, k: f64| -> Vec<f64> { r["muscles"].as_array().unwrap().iter().map(|m| k * m["activation"].as_f64().unwrap()).collect() };
    let (a, b) = (acts(&big, 1.0), acts(&small, k));
    let amax = a.iter().cloned().fold(0.0, f64::max);
    assert!(amax > 10.0, "far beyond strength: {amax}");
    // What the criterion determines: its value and the top activation, to the solver's
    // tolerance (1e-6 relative). The split among muscles that act only on the supported
    // hip coordinates is nearly flat in the objective at this size and is not compared.
    let cube = |v: &[f64]| v.iter().map(|x| x * x * x).sum::<f64>();
    assert!((cube(&a) - cube(&b)).abs() <= 1e-6 * cube(&a), "objective {} vs {}", cube(&a), cube(&b));
    assert!((amax - b.iter().cloned().fold(0.0, f64::max)).abs() <= 1e-6 * amax);
    // And the muscles balance the demand: muscle moments equal the load's, support-free coordinates.
    for c in ["hip_flexion", "knee_angle", "ankle_angle", "subtalar_angle"] {
        let (mb, ms) = (big["joint_moments_Nm"]["right"][c].as_f64().unwrap(), small["joint_moments_Nm"]["right"][c].as_f64().unwrap());
        assert!((mb - k * ms).abs() <= 1e-6 * mb.abs().max(1.0), "{c}: {mb} vs {k} x {ms}");
    }
    // With the seat under the thigh, the scaled retry's seat force must be scaled back as
    // well: muscles + supports + seat balance the load (the seat's share itself is nearly
    // flat in the objective here, like the hip muscles', and is not compared with P / k).
    let seated = req_seat(1.0, "thigh");
    let big = predict_value(&model, &seated).unwrap();
    assert!(big["solver"]["stages"].as_array().unwrap().iter().any(|s| s["name"] == "poly3-scale"), "{}", big["solver"]["stages"]);
    for (err, normal, _) in balance(&model, &legforce::input::from_value(seated).unwrap()) {
        // Power cones without a polish: the interior point's 1e-8, inside the 1e-6 acceptance.
        assert!(err <= 1e-6 && normal > 0.0, "equilibrium off by {err:e} of the applied moments (seat {normal} N)");
    }
}
