//! The spec's ranges are the code's: every `minimum`/`maximum` that openapi.yaml
//! states for a bounded field equals the constant `validate` enforces (utoipa takes
//! literals, so this is where the two are tied), the seed and model posture ranges
//! are the embedded model's, and at each edge the code accepts the bound and
//! refuses just past it, naming the field.

mod http_common;

use http_common::spec;
use legforce::model::{CoordinateId, Model, Side, BASELINE, LEG_COORDINATES};
use legforce::tasks::conventions::SEED_RANGES_DEG;
use legforce::tasks::request::*;
use legforce::util::shift10;
use serde_json::{json, Value};

/// The range openapi.yaml states for `property` of `component` (a schema name, or
/// `Bounds.right` for the activation bounds, which are inline in `Bounds`).
fn bounds(component: &str, property: &str) -> (f64, f64) {
    let schemas = &spec()["components"]["schemas"];
    let schema = match component {
        "ActivationBound" => &schemas["Bounds"]["properties"]["right"]["additionalProperties"],
        name => &schemas[name],
    };
    let p = &schema["properties"][property];
    let lo = p.get("minimum").or_else(|| p.get("exclusiveMinimum")).and_then(Value::as_f64);
    let hi = p.get("maximum").and_then(Value::as_f64);
    match (lo, hi) {
        (Some(lo), Some(hi)) => (lo, hi),
        _ => panic!("openapi.yaml states no range for {component}.{property}: {p}"),
    }
}

fn segment_range_cm(base_m: f64) -> (f64, f64) {
    let base = shift10(base_m, 2);
    (SEGMENT_SCALE.0 * base, SEGMENT_SCALE.1 * base)
}

/// The embedded model's range of one coordinate, degrees.
fn model_range_deg(model: &Model, k: usize) -> (f64, f64) {
    let (lo, hi) = model.coordinate_range_rad(CoordinateId { side: Side::Right, index: k });
    (lo.to_degrees(), hi.to_degrees())
}

fn close(a: (f64, f64), b: (f64, f64), tol: f64) -> bool {
    (a.0 - b.0).abs() <= tol && (a.1 - b.1).abs() <= tol
}

#[test]
fn the_spec_states_the_ranges_the_code_enforces() {
    let segs = [("hip_to_hip_cm", BASELINE.hip_to_hip_m), ("femur_cm", BASELINE.femur_m), ("leg_cm", BASELINE.leg_m)];
    let mut expect: Vec<(&str, &str, (f64, f64))> = vec![
        ("Anthropometry", "mass_kg", MASS_KG),
        ("Anthropometry", "stature_cm", STATURE_CM),
        ("TuningAnthropometry", "mass_kg", MASS_KG),
        ("TuningAnthropometry", "stature_cm", STATURE_CM),
        ("Pedal", "force_x_N", PEDAL_FORCE_N),
        ("Pedal", "force_y_N", PEDAL_FORCE_N),
        ("Pedal", "torque_z_Nm", PEDAL_TORQUE_NM),
        ("TaskRequest", "seatback_deg", SEATBACK_RANGE_DEG),
        ("LoadCaseRequest", "pelvis_tilt_deg", PELVIS_TILT_DEG),
        ("ActivationBound", "lower", LOWER_BOUND),
        ("ActivationBound", "upper", UPPER_BOUND),
        ("TuningOptions", "tibia_belt_fraction", legforce::tuning::mvc::BELT_FRACTION_RANGE),
        ("TuningOptions", "femur_belt_fraction", legforce::tuning::mvc::BELT_FRACTION_RANGE),
        ("SegmentLengths", "hip_to_hip_m", (SEGMENT_SCALE.0 * BASELINE.hip_to_hip_m, SEGMENT_SCALE.1 * BASELINE.hip_to_hip_m)),
        ("SegmentLengths", "femur_m", (SEGMENT_SCALE.0 * BASELINE.femur_m, SEGMENT_SCALE.1 * BASELINE.femur_m)),
        ("SegmentLengths", "leg_m", (SEGMENT_SCALE.0 * BASELINE.leg_m, SEGMENT_SCALE.1 * BASELINE.leg_m)),
    ];
    for (name, base) in segs {
        expect.push(("Anthropometry", name, segment_range_cm(base)));
        expect.push(("SegmentsCm", name, segment_range_cm(base)));
    }
    for g in ["knee_flexors", "knee_extensors", "hip_abductors", "hip_adductors"] {
        expect.push(("GroupFactors", g, (0.0, FACTOR_MAX)));
    }
    for t in legforce::study::MvcTest::ALL {
        expect.push(("MvcForces", t.as_str(), legforce::subjects::MVC_FORCE_N));
        expect.push(("MvcForcesGiven", t.as_str(), legforce::subjects::MVC_FORCE_N));
    }
    use legforce::injury;
    expect.extend([
        ("Population", "stature_cm", injury::STATURE_CM),
        ("Population", "hip_flexion_deg", injury::HIP_FLEXION_DEG),
        ("Population", "hip_abduction_deg", injury::HIP_ABDUCTION_DEG),
        ("Population", "femur_area_mm2", injury::FEMUR_AREA_MM2),
        ("RiskCase", "knee_force_kN", (0.0, injury::FORCE_KN_MAX)),
        ("RiskCase", "hip_force_kN", (0.0, injury::FORCE_KN_MAX)),
        ("RiskCase", "femur_moment_Nm", (0.0, injury::MOMENT_NM_MAX)),
    ]);
    for (name, range) in SEED_RANGES_DEG {
        expect.push(("SeedPosture", name, range));
    }
    for (component, property, range) in expect {
        let stated = bounds(component, property);
        // Equal to the last bit, or (for ranges computed in metres) to 1e-12 of the value.
        assert!(close(stated, range, 1e-12 * range.1.abs().max(1.0)), "{component}.{property}: openapi.yaml says {stated:?}, the code enforces {range:?}");
    }
}

#[test]
fn posture_ranges_are_the_embedded_models() {
    let model = Model::embedded();
    for (k, c) in LEG_COORDINATES.iter().enumerate() {
        let stated = bounds("ModelPosture", c);
        assert!(close(stated, model_range_deg(&model, k), 1e-6), "ModelPosture.{c}: {stated:?} vs the model's {:?}", model_range_deg(&model, k));
    }
    // The seed ranges are the model's mapped through the conventions (docs/conventions.md).
    let hf = model_range_deg(&model, 0);
    let add = model_range_deg(&model, 1);
    let knee = model_range_deg(&model, 3);
    let ankle = model_range_deg(&model, 4);
    let mapped = [(180.0 - hf.1, 180.0 - hf.0), (90.0 - add.1, 90.0 - add.0), (180.0 + knee.0, 180.0 + knee.1), (90.0 - ankle.1, 90.0 - ankle.0)];
    for ((name, range), m) in SEED_RANGES_DEG.iter().zip(mapped) {
        assert!(close(*range, m, 1e-6), "seed {name}: {range:?} vs the model's mapped {m:?}");
    }
}

fn base_request() -> Value {
    json!({
        "subject": {"mass_kg": 74.4, "stature_cm": 178.4, "hip_to_hip_cm": 16.7, "femur_cm": 42.8, "leg_cm": 41.2},
        "task": "one_foot_braking",
        "posture": {"convention": "seed", "hip_flexion": 115.4, "hip_abduction": 95.1, "knee": 125.8, "ankle": 76.5},
        "pedal": {"force_x_N": 564.6, "force_y_N": 366.9, "torque_z_Nm": 33.2},
        "seatback_deg": 100.0
    })
}

/// Validation and the model-dependent checks (not the solve): what decides 422.
fn refusal(model: &Model, v: &Value) -> Option<String> {
    let req: PredictionRequest = match legforce::input::from_value(v.clone()) {
        Ok(r) => r,
        Err(e) => return Some(e.field),
    };
    req.validate().and_then(|_| req.load_case(model).map(|_| ())).err().map(|e| e.field)
}

#[test]
fn each_bound_is_accepted_and_just_past_it_refused_naming_the_field() {
    let model = Model::embedded();
    let cases: Vec<(&str, &str, &str)> = vec![
        ("/subject", "mass_kg", "Anthropometry"),
        ("/subject", "stature_cm", "Anthropometry"),
        ("/subject", "hip_to_hip_cm", "Anthropometry"),
        ("/subject", "femur_cm", "Anthropometry"),
        ("/subject", "leg_cm", "Anthropometry"),
        ("/pedal", "force_x_N", "Pedal"),
        ("/pedal", "force_y_N", "Pedal"),
        ("/pedal", "torque_z_Nm", "Pedal"),
        ("/posture", "hip_flexion", "SeedPosture"),
        ("/posture", "hip_abduction", "SeedPosture"),
        ("/posture", "knee", "SeedPosture"),
        ("/posture", "ankle", "SeedPosture"),
        ("", "seatback_deg", "TaskRequest"),
    ];
    for (parent, key, component) in cases {
        let field = if parent.is_empty() { key.to_string() } else { format!("{}.{key}", &parent[1..]) };
        let (lo, hi) = bounds(component, key);
        for (x, ok) in [(lo, true), (hi, true), (lo - 1e-6 * lo.abs().max(1.0), false), (hi + 1e-6 * hi.abs().max(1.0), false)] {
            let mut v = base_request();
            let target = if parent.is_empty() { &mut v } else { v.pointer_mut(parent).unwrap() };
            target[key] = json!(x);
            let got = refusal(&model, &v);
            if ok {
                assert_eq!(got, None, "{field} = {x} (a bound openapi.yaml states) is refused");
            } else {
                assert_eq!(got.as_deref(), Some(field.as_str()), "{field} = {x}, just past openapi.yaml's bound");
            }
        }
    }
}
