//! OpenSim's PiecewiseLinearFunction and NaturalCubicSpline (issue 16 part 4)
//! against OpenSim 4.6 itself: the functions alone, and in a model.
//!
//! The fixture `tests/fixtures/opensim_functions.json` is written by
//! `tools/opensim_reference_functions.py`: calcValue and calcDerivative at the
//! knots, 1e-9 either side of them and through and beyond their range; and
//! Rajagopal 2016 with every SimmSpline tag renamed to each of the two
//! functions, its muscles' lengths and moment arms at 12 postures per leg. The
//! model is read from `../shared` (never committed) and renamed here the same way.

use legforce::geometry::{muscle_geometry, LegPosture, Workspace};
use legforce::model::function::{Function, PiecewiseLinear, SimmSpline};
use legforce::model::import::{import, MuscleMap};
use legforce::model::osim::OsimModel;
use legforce::model::sidecar::Source;
use legforce::model::{urdf, Side};
use serde_json::Value;
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn fixture() -> Value {
    serde_json::from_str(&std::fs::read_to_string(root().join("tests/fixtures/opensim_functions.json")).unwrap()).unwrap()
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

/// Values and first derivatives as OpenSim computes them, to the fixture's 14 digits,
/// at and 1e-9 beside every knot (where the side of the search decides the slope),
/// between knots and extrapolated beyond them.
#[test]
fn piecewise_linear_and_natural_cubic_spline_evaluate_as_opensim_does() {
    let fx = fixture();
    let cases = fx["functions"].as_array().unwrap();
    assert_eq!(cases.len(), 4);
    for c in cases {
        let (x, y) = (floats(&c["x"]), floats(&c["y"]));
        let f = match c["requested"].as_str().unwrap() {
            "PiecewiseLinearFunction" => Function::PiecewiseLinear(PiecewiseLinear::new(x, y).unwrap()),
            // OpenSim 4.6 loads the name as a SimmSpline: the fixture records the class it used.
            "NaturalCubicSpline" => {
                assert_eq!(c["opensim_class"], "SimmSpline", "OpenSim 4.6 no longer maps NaturalCubicSpline to SimmSpline");
                Function::SimmSpline(SimmSpline::new(x, y).unwrap())
            }
            other => panic!("{other}"),
        };
        let (mut ev, mut ed) = (0.0f64, 0.0f64);
        for ((t, v), d) in floats(&c["points"]).iter().zip(floats(&c["values"])).zip(floats(&c["derivatives"])) {
            let (ov, od) = (f.value(*t), f.derivative(*t));
            assert!((ov - v).abs() <= 1e-15 + 1e-13 * v.abs(), "{} {}: value at {t}: {ov} vs OpenSim {v}", c["knots"], c["requested"]);
            assert!((od - d).abs() <= 1e-14 + 1e-12 * d.abs(), "{} {}: derivative at {t}: {od} vs OpenSim {d}", c["knots"], c["requested"]);
            (ev, ed) = (ev.max((ov - v).abs()), ed.max((od - d).abs()));
        }
        println!("{} {}: worst value error {ev:.1e}, derivative {ed:.1e}", c["knots"], c["requested"]);
    }
}

/// Rajagopal 2016 with its SimmSplines (knee rotations and translations, the patella's
/// coupler) renamed to each function imports, and every imported muscle's length and
/// moment arms match OpenSim's for the renamed model, both legs.
#[test]
fn a_model_built_on_either_function_imports_and_matches_opensim() {
    let p = root().join("../shared/opensim/models/Rajagopal2016.osim");
    if !p.exists() {
        assert!(std::env::var_os("CI").is_none(), "{} is missing in CI (CI=true)", p.display());
        eprintln!("skipping: {} is not present (outside CI)", p.display());
        return;
    }
    let text = std::fs::read_to_string(&p).unwrap();
    let map: MuscleMap = serde_json::from_str(&std::fs::read_to_string(root().join("musculoskeletal/maps/generic_legs.json")).unwrap()).unwrap();
    let fx = fixture();
    for case in fx["models"].as_array().unwrap() {
        let kind = case["renamed_to"].as_str().unwrap();
        let renamed = text.replace("<SimmSpline", &format!("<{kind}")).replace("</SimmSpline>", &format!("</{kind}>"));
        assert!(!renamed.contains("SimmSpline") && renamed.contains(&format!("<{kind} name=")));
        let osim = OsimModel::parse(&renamed).unwrap_or_else(|e| panic!("{kind}: {e}"));
        let source = Source { osim_model: "test".into(), osim_sha256: String::new(), map_sha256: String::new(), generator: "test".into() };
        let imported = import(&osim, &map, source).unwrap_or_else(|e| panic!("{kind}: {e}"));
        let model = urdf::from_strings(&imported.urdf, &serde_json::to_string(&imported.sidecar).unwrap()).unwrap();
        let mut ws = Workspace::new(&model);
        let (mut el, mut er, mut n) = (0.0f64, 0.0f64, 0);
        for side in Side::BOTH {
            let s = &case["sides"][side.name()];
            let names: Vec<String> = s["muscles"].as_array().unwrap().iter().map(|m| m.as_str().unwrap().trim_end_matches(side.suffix()).to_string()).collect();
            for (p, q) in s["postures_rad"].as_array().unwrap().iter().enumerate() {
                let g = muscle_geometry(&model, &mut ws, side, &LegPosture(floats(q).try_into().unwrap()));
                for (row, m) in model.muscle_names.iter().enumerate() {
                    let col = names.iter().position(|x| x == m).unwrap_or_else(|| panic!("fixture has no {m}"));
                    el = el.max((g.lengths[row] - s["lengths_m"][p][col].as_f64().unwrap()).abs());
                    for k in 0..6 {
                        er = er.max((g.moment_arms[(row, k)] - s["moment_arms_m"][p][col][k].as_f64().unwrap()).abs());
                    }
                    n += 1;
                }
            }
        }
        println!("{kind}: {} muscles, {n} muscle-postures: worst length error {el:.3e} m, moment arm {er:.3e} m", model.muscle_names.len());
        // The fixture's ten digits are 1e-10 m on a length of about 0.5 m.
        assert!(el < 1e-9 && er < 1e-9, "{kind}: length {el:e} m, moment arm {er:e} m");
    }
}
