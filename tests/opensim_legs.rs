//! Rajagopal 2016 and Lai-Uhlrich 2022 legs imported with the generic map
//! (`musculoskeletal/maps/generic_legs.json`) against OpenSim 4.6 itself.
//!
//! The fixtures `tests/fixtures/opensim_legs_*.json` are written by
//! `tools/opensim_reference_legs.py` (OpenSim's `Muscle.getLength` and
//! `Muscle.computeMomentArm`, every muscle of each leg, 100 postures through
//! the model's coordinate ranges, both legs). The models themselves are read
//! from `../shared` (never committed).

mod cli_common;

use legforce::geometry::{muscle_geometry, LegPosture, Workspace};
use legforce::model::import::{import, MuscleMap};
use legforce::model::osim::OsimModel;
use legforce::model::sidecar::Source;
use legforce::model::{urdf, Model, Side};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A model of ../shared/opensim/models. CI has ../shared: there a missing model
/// fails; elsewhere the test says it skips and passes.
fn shared_model(file: &str) -> Option<PathBuf> {
    let p = root().join("../shared/opensim/models").join(file);
    if p.exists() {
        return Some(p);
    }
    assert!(std::env::var_os("CI").is_none(), "{} is missing in CI (CI=true)", p.display());
    eprintln!("skipping: {} is not present (outside CI)", p.display());
    None
}

fn generic_map() -> MuscleMap {
    serde_json::from_str(&std::fs::read_to_string(root().join("musculoskeletal/maps/generic_legs.json")).unwrap()).unwrap()
}

fn load(osim: &Path, map: &MuscleMap) -> Model {
    let model = OsimModel::from_file(osim).unwrap();
    let source = Source { osim_model: "test".into(), osim_sha256: String::new(), map_sha256: String::new(), generator: "test".into() };
    let imported = import(&model, map, source).unwrap_or_else(|e| panic!("{}: {e}", osim.display()));
    urdf::from_strings(&imported.urdf, &serde_json::to_string(&imported.sidecar).unwrap()).unwrap()
}

/// Worst length and moment-arm errors over every muscle the model holds, both legs.
fn worst_errors(model: &Model, fixture: &str) -> (f64, f64, usize) {
    let text = std::fs::read_to_string(root().join("tests/fixtures").join(fixture)).unwrap();
    let fx: Value = serde_json::from_str(&text).unwrap();
    let mut ws = Workspace::new(model);
    let (mut el, mut er, mut n) = (0.0f64, 0.0f64, 0);
    for side in Side::BOTH {
        let s = &fx["sides"][side.name()];
        let names: Vec<String> = s["muscles"].as_array().unwrap().iter().map(|m| m.as_str().unwrap().trim_end_matches(side.suffix()).to_string()).collect();
        let columns: Vec<(usize, usize)> = model.muscle_names.iter().enumerate().map(|(row, m)| (row, names.iter().position(|x| x == m).unwrap_or_else(|| panic!("fixture has no {m}")))).collect();
        for (p, q) in s["postures_rad"].as_array().unwrap().iter().enumerate() {
            let q: Vec<f64> = q.as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
            let g = muscle_geometry(model, &mut ws, side, &LegPosture(q.try_into().unwrap()));
            for &(row, col) in &columns {
                let l = s["lengths_m"][p][col].as_f64().unwrap();
                if std::env::var_os("LEGS_DEBUG").is_some() && (g.lengths[row] - l).abs() > 1e-5 {
                    println!("{} {} posture {p}: length {} vs {} ({:e})", side.name(), model.muscle_names[row], g.lengths[row], l, g.lengths[row] - l);
                }
                el = el.max((g.lengths[row] - l).abs());
                for k in 0..6 {
                    let r = s["moment_arms_m"][p][col][k].as_f64().unwrap();
                    if std::env::var_os("LEGS_DEBUG").is_some() && (g.moment_arms[(row, k)] - r).abs() > 1e-5 {
                        println!("{} {} posture {p} coordinate {k}: moment arm {} vs {r}", side.name(), model.muscle_names[row], g.moment_arms[(row, k)]);
                    }
                    er = er.max((g.moment_arms[(row, k)] - r).abs());
                }
                n += 1;
            }
        }
    }
    (el, er, n)
}

/// Every muscle of both legs, wrap cylinders included, 100 postures: exact to the
/// fixtures' ten digits (measured 5.0e-11 m on lengths, 5.0e-12 m on moment arms,
/// both models), the gastrocnemii over their two cylinders (shank and condyles) as
/// well as the muscles over one or none.
#[test]
fn every_imported_muscle_matches_opensim() {
    for (file, fixture) in [("Rajagopal2016.osim", "opensim_legs_rajagopal2016.json"), ("LaiUhlrich2022.osim", "opensim_legs_laiuhlrich2022.json")] {
        let Some(osim) = shared_model(file) else { return };
        let model = load(&osim, &generic_map());
        assert_eq!(model.muscle_names.len(), 40, "{file}: the 40 muscles of each leg");
        for m in ["gasmed", "gaslat"] {
            assert!(model.muscles.iter().filter(|x| x.name == m).all(|x| x.elements[0].wraps.len() == 2), "{file}: {m} wraps over two cylinders");
        }
        let (el, er, n) = worst_errors(&model, fixture);
        println!("{file}: {} muscles, {n} muscle-postures: worst length error {el:.3e} m, worst moment-arm error {er:.3e} m", model.muscle_names.len());
        assert!(el < 1e-9 && er < 1e-9, "{file}: length {el:e} m, moment arm {er:e} m");
    }
}

/// A path over two wrap surfaces imports under an explicit map as well: a muscle
/// mapped to gasmed alone matches OpenSim's gasmed, both legs, 100 postures each.
#[test]
fn paths_over_two_wrap_surfaces_import_by_an_explicit_map() {
    let Some(osim) = shared_model("Rajagopal2016.osim") else { return };
    let model = OsimModel::from_file(&osim).unwrap();
    let source = Source { osim_model: "test".into(), osim_sha256: String::new(), map_sha256: String::new(), generator: "test".into() };
    let imported = import(&model, &generic_map(), source).unwrap();
    assert!(!imported.notes.iter().any(|n| n.contains("gasmed") || n.contains("gaslat")), "{:?}", imported.notes);
    let mut map = generic_map();
    map.all_muscles = false;
    map.muscles = serde_json::from_value(serde_json::json!([{ "name": "gasmed", "strength_N": 1000.0, "pcsa_cm2": 10.0, "pennation_deg": 10.0, "group": null, "elements": [{ "osim": "gasmed" }] }])).unwrap();
    let gasmed = load(&osim, &map);
    assert_eq!(gasmed.muscle_names, ["gasmed"]);
    let (el, er, n) = worst_errors(&gasmed, "opensim_legs_rajagopal2016.json");
    assert!(n == 200 && el < 1e-9 && er < 1e-9, "{n} muscle-postures: length {el:e} m, moment arm {er:e} m");
}

/// `import-osim` with the generic map, then `moment-arms` and a generic load case
/// (`predict` with `loads`) on the imported Rajagopal 2016 model through `--model`;
/// the study's task requests are refused naming the reason.
#[test]
fn moment_arms_and_a_generic_load_case_run_on_an_imported_rajagopal_model() {
    let Some(osim) = shared_model("Rajagopal2016.osim") else { return };
    let dir = std::env::temp_dir().join(format!("legforce-rajagopal-{}", std::process::id()));
    let out = dir.join("rajagopal2016");
    let map = root().join("musculoskeletal/maps/generic_legs.json");
    let (code, stdout, err) = cli_common::outcome_code(&cli_common::command().args(["import-osim", "--osim"]).arg(&osim).arg("--map").arg(&map).arg("--out").arg(&out).output().unwrap());
    assert_eq!(code, 0, "{err}");
    assert!(stdout.contains("80 muscles (40 per leg)") && !stdout.contains("left out"), "{stdout}");
    let model = out.to_str().unwrap();
    // Rajagopal's knee_angle is positive in flexion (0 to 120 degrees).
    let posture = r#"{"hip_flexion":60,"hip_adduction":-5,"hip_rotation":0,"knee_angle":70,"ankle_angle":20,"subtalar_angle":0}"#;
    let (code, stdout, err) = cli_common::outcome_code(&cli_common::with_stdin(&["moment-arms", "--input", "-", "--model", model], &format!(r#"{{"side":"right","postures":[{posture}]}}"#)));
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(v["muscles"].as_array().unwrap().len(), 40);
    let r = &v["results"][0]["moment_arm_m"];
    // Knee flexion positive: the vasti (over the patella the coupler drives) extend it, the hamstrings flex it.
    assert!(r["vaslat"]["knee_angle"].as_f64().unwrap() < -0.02, "{}", r["vaslat"]);
    assert!(r["semiten"]["knee_angle"].as_f64().unwrap() > 0.02, "{}", r["semiten"]);
    assert!(r["soleus"]["ankle_angle"].as_f64().unwrap() < -0.02 && r["soleus"]["knee_angle"].as_f64().unwrap() == 0.0);
    let case = format!(
        r#"{{"posture":{{"convention":"model","right":{posture}}},"loads":[{{"side":"right","body":"calcn","point_m":[0.12,-0.01,0.0],"force_N":[-300.0,200.0,0.0],"moment_Nm":[0.0,0.0,10.0]}}],"supports":["hip_adduction","hip_rotation"],"gravity":false}}"#
    );
    let (code, stdout, err) = cli_common::outcome_code(&cli_common::with_stdin(&["predict", "--input", "-", "--model", model], &case));
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&stdout).unwrap();
    let muscles = v["muscles"].as_array().unwrap();
    assert_eq!(muscles.len(), 40);
    assert!(v["within_strength"].as_bool().unwrap() && muscles.iter().any(|m| m["force_N"].as_f64().unwrap() > 10.0));
    let task = r#"{"task":"one_foot_braking","posture":{"convention":"seed","hip_flexion":121.5,"hip_abduction":94.6,"knee":144.3,"ankle":88.7},"pedal":{"force_x_N":603.1,"force_y_N":347.6,"torque_z_Nm":33.6}}"#;
    let (code, stdout, err) = cli_common::outcome_code(&cli_common::with_stdin(&["predict", "--input", "-", "--model", model], task));
    assert_ne!(code, 0);
    assert!(stdout.is_empty() && err.contains("task: a task request (the study's braking and bracing) is defined on the study's Delp (1990) model"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
    // Strength tuning is the study's too.
    let model = load(&osim, &generic_map());
    let subject: Value = serde_json::from_str(&std::fs::read_to_string(root().join("subjects/subject01.json")).unwrap()).unwrap();
    let e = legforce::tuning::tune_value(&model, &subject).unwrap_err();
    assert!(e.field == "(model)" && e.reason.starts_with("strength tuning is defined on the study's Delp (1990) model"), "{e}");
}
