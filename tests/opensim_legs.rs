//! Rajagopal 2016 and Lai-Uhlrich 2022 legs imported with the generic map
//! (`musculoskeletal/maps/generic_legs.json`) against OpenSim 4.6 itself.
//!
//! The fixtures `tests/fixtures/opensim_legs_*.json` are written by
//! `tools/opensim_reference_legs.py` (OpenSim's `Muscle.getLength` and
//! `Muscle.computeMomentArm`, every muscle of each leg, 100 postures through
//! the model's coordinate ranges, both legs). The models themselves are read
//! from `../shared` (never committed).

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

/// Every muscle the generic map imports, wrap cylinders included, both legs,
/// 100 postures: exact to the fixtures' ten digits (measured 5.0e-11 m on lengths,
/// 5.0e-12 m on moment arms, both models). The gastrocnemii (two wrap surfaces
/// each) are left out, and the import says so.
#[test]
fn every_imported_muscle_matches_opensim() {
    for (file, fixture) in [("Rajagopal2016.osim", "opensim_legs_rajagopal2016.json"), ("LaiUhlrich2022.osim", "opensim_legs_laiuhlrich2022.json")] {
        let Some(osim) = shared_model(file) else { return };
        let model = load(&osim, &generic_map());
        assert_eq!(model.muscle_names.len(), 38, "{file}: 40 muscles per leg less the two gastrocnemii");
        assert!(model.muscles.iter().any(|m| m.elements.iter().any(|e| !e.wraps.is_empty())));
        let (el, er, n) = worst_errors(&model, fixture);
        println!("{file}: {} muscles, {n} muscle-postures: worst length error {el:.3e} m, worst moment-arm error {er:.3e} m", model.muscle_names.len());
        assert!(el < 1e-9 && er < 1e-9, "{file}: length {el:e} m, moment arm {er:e} m");
    }
}

/// A path over two wrap surfaces is refused by name (OpenSim's iteration over
/// several is not reproduced to 0.1 mm); a generic map leaves it out and says why.
#[test]
fn paths_over_several_wrap_surfaces_are_left_out_or_refused_by_name() {
    let Some(osim) = shared_model("Rajagopal2016.osim") else { return };
    let model = OsimModel::from_file(&osim).unwrap();
    let source = || Source { osim_model: "test".into(), osim_sha256: String::new(), map_sha256: String::new(), generator: "test".into() };
    let imported = import(&model, &generic_map(), source()).unwrap();
    for m in ["gasmed", "gaslat"] {
        assert!(imported.notes.iter().any(|n| n.starts_with(&format!("muscle {m} left out: its path wraps over 2 surfaces"))), "{:?}", imported.notes);
        assert!(imported.notice.contains(&format!("muscle {m} left out")));
    }
    let mut map: MuscleMap = serde_json::from_str(&std::fs::read_to_string(root().join("musculoskeletal/maps/generic_legs.json")).unwrap()).unwrap();
    map.all_muscles = false;
    map.muscles = serde_json::from_value(serde_json::json!([{ "name": "gastrocnemius", "strength_N": 1000.0, "pcsa_cm2": 10.0, "pennation_deg": 10.0, "group": null, "elements": [{ "osim": "gasmed" }] }])).unwrap();
    let e = import(&model, &map, source()).err().unwrap().to_string();
    assert!(e.contains("muscle gasmed_r: its path wraps over 2 surfaces (GasMed_at_shank_r, Gastroc_at_condyles_r)"), "{e}");
}
