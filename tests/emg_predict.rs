//! EMG in prediction requests (`emg`, `emg_use`): measured activations as lower
//! bounds (all channels, or the antagonists'), honoured to 1e-6 with equilibrium to
//! 1e-6 (checked independently), relaxed by least total violation when they leave no
//! solution within strength and reported; `"track"` reproducing a feasible
//! measurement exactly; bad EMG fields refused naming the field.

mod equilibrium_common;

use equilibrium_common::balance;
use legforce::input::parse_json;
use legforce::model::Model;
use legforce::tasks::{self, Prediction, PredictionRequest};
use serde_json::{json, Value};
use std::collections::BTreeMap;

/// The README's one-foot braking request (the study's mean subject, 120 degrees).
fn base() -> Value {
    json!({
        "subject": {"mass_kg": 74.4, "stature_cm": 178.4, "hip_to_hip_cm": 16.7, "femur_cm": 42.8, "leg_cm": 41.2},
        "strength": {"groups": {"knee_flexors": 0.6225, "knee_extensors": 0.561, "hip_abductors": 0.554, "hip_adductors": 0.593}},
        "task": "one_foot_braking",
        "posture": {"convention": "seed", "hip_flexion": 121.5, "hip_abduction": 94.6, "knee": 144.3, "ankle": 88.7},
        "pedal": {"force_x_N": 603.1, "force_y_N": 347.6, "torque_z_Nm": 33.6},
        "criterion": "minmax"
    })
}

fn with(mut v: Value, extra: Value) -> Value {
    for (k, x) in extra.as_object().unwrap() {
        v[k] = x.clone();
    }
    v
}

fn request(v: &Value) -> PredictionRequest {
    parse_json(&v.to_string()).unwrap()
}

fn predict(model: &Model, v: &Value) -> Prediction {
    tasks::predict(model, &request(v)).unwrap_or_else(|e| panic!("{e}"))
}

fn activation(p: &Prediction, side: &str, name: &str) -> f64 {
    p.muscles.iter().find(|m| m.name == name && serde_json::to_value(m.side).unwrap() == side).unwrap().activation
}

fn equilibrium(model: &Model, v: &Value) {
    for (err, _, _) in balance(model, &request(v)) {
        assert!(err <= 1e-6, "equilibrium error {err:.2e} of |d|");
    }
}

/// Every applied channel's muscles at or above the bound solved with (measured, or relaxed as reported).
fn bounds_hold(p: &Prediction) -> usize {
    let used = p.emg.as_ref().expect("the response states the EMG use");
    let mut n = 0;
    for (side, leg) in [("right", &used.legs.right), ("left", &used.legs.left)] {
        let Some(leg) = leg else { continue };
        for ch in leg.channels.iter().filter(|c| c.applied) {
            for m in &ch.muscles {
                let bound = leg.relaxed.iter().find(|r| &r.muscle == m).map_or(ch.measured, |r| r.applied_lower);
                let a = activation(p, side, m);
                assert!(a >= bound - 1e-6, "{side} {m} ({}): activation {a} under its bound {bound}", ch.channel);
                n += 1;
            }
        }
    }
    n
}

#[test]
fn antagonist_bounds_hold_and_the_leg_balances() {
    let model = Model::embedded();
    let emg = json!({"TA": 0.12, "BFLH": 0.05, "BFSH": 0.08, "SOL": 0.4, "VL": 0.3, "VM": 0.3});
    let v = with(base(), json!({"emg": emg, "emg_use": "antagonist_lower_bounds"}));
    let p = predict(&model, &v);
    let leg = p.emg.as_ref().unwrap().legs.right.as_ref().unwrap();
    let role = |c: &str| leg.channels.iter().find(|x| x.channel == c).unwrap().clone();
    // pure knee flexor and ankle dorsiflexor against the knee-extension and plantarflexion
    // demand of braking: antagonists; soleus and the vasti: agonists
    for c in ["TA", "BFSH"] {
        assert!(role(c).opposes_demand && role(c).applied, "{c}: {:?}", role(c));
    }
    for c in ["SOL", "VL", "VM"] {
        assert!(!role(c).opposes_demand && !role(c).applied, "{c}: {:?}", role(c));
    }
    for ch in &leg.channels {
        assert_eq!(ch.applied, ch.demand_alignment < 0.0, "{}: the rule", ch.channel);
    }
    assert_eq!(role("BFSH").muscles, vec!["BicepsFemorisCaputBreve".to_string()]);
    assert!(leg.relaxed.is_empty() && leg.total_relaxation == 0.0, "feasible bounds are not relaxed: {leg:?}");
    assert!(bounds_hold(&p) >= 2);
    assert_eq!(activation(&p, "right", "TibialisAnterior"), 0.12, "a bound that binds is held exactly");
    equilibrium(&model, &v);
    // the bounds add co-contraction: the knee reaction grows
    let p0 = predict(&model, &base());
    let knee = |p: &Prediction| {
        let k = p.joint_reactions_N.right.unwrap().knee;
        (k[0] * k[0] + k[1] * k[1] + k[2] * k[2]).sqrt()
    };
    assert!(knee(&p) > knee(&p0), "knee {} with bounds vs {} without", knee(&p), knee(&p0));
    assert!(p0.emg.is_none());
}

#[test]
fn every_channel_as_lower_bounds_in_two_foot_bracing() {
    let model = Model::embedded();
    let emg: BTreeMap<&str, f64> = legforce::tasks::channels::CHANNELS.iter().map(|&c| (c, 0.1)).collect();
    let v = with(base(), json!({"task": "two_foot_bracing", "emg": emg, "emg_use": "lower_bounds"}));
    let p = predict(&model, &v);
    let used = p.emg.as_ref().unwrap();
    assert!(used.legs.right.is_some() && used.legs.left.is_some(), "both legs solved, both bounded");
    // 12 channels, 16 muscle bounds per leg (Gastrocnemius twice, the gluteal channels three parts each)
    assert_eq!(bounds_hold(&p), 2 * 16);
    equilibrium(&model, &v);
}

#[test]
fn bounds_beyond_strength_are_relaxed_by_least_total_violation_and_reported() {
    let model = Model::embedded();
    // weak knee extensors and every antagonist at full activation: no solution within strength
    let mut v = with(base(), json!({"emg": {"TA": 1.0, "BFLH": 1.0, "BFSH": 1.0}, "emg_use": "lower_bounds"}));
    v["strength"]["groups"]["knee_extensors"] = json!(0.35);
    let p = predict(&model, &v);
    let leg = p.emg.as_ref().unwrap().legs.right.as_ref().unwrap();
    assert!(!leg.relaxed.is_empty(), "{leg:?}");
    let listed: f64 = leg.relaxed.iter().map(|r| r.relaxed_by).sum();
    assert!(listed > 0.1 && leg.total_relaxation >= listed - 1e-12 && leg.total_relaxation <= listed + 35.0 * 1e-6, "{leg:?}");
    for r in &leg.relaxed {
        assert!(r.relaxed_by >= 1e-6 && (r.requested_lower - r.relaxed_by - r.applied_lower).abs() <= 1e-12, "{r:?}");
        assert!(r.requested_lower == 1.0);
    }
    assert!(p.within_strength && p.max_activation <= 1.0, "the relaxed bounds leave a solution within strength: {}", p.max_activation);
    assert!(leg.level_without_emg.unwrap() < 1.0);
    assert!(bounds_hold(&p) == 3);
    equilibrium(&model, &v);
    // least total: lowering any listed bound by less leaves no solution within strength
    // (checked by asking for a bit more of the relaxed muscle: it is relaxed again to the same)
    let r0 = &leg.relaxed[0];
    let mut tighter = v.clone();
    tighter["bounds"] = json!({"right": {(r0.muscle.clone()): {"lower": r0.applied_lower + 0.05}}});
    let p2 = predict(&model, &tighter);
    let leg2 = p2.emg.as_ref().unwrap().legs.right.as_ref().unwrap();
    assert!(leg2.total_relaxation > leg.total_relaxation + 0.04, "a request bound is hard: the others give way ({} vs {})", leg2.total_relaxation, leg.total_relaxation);
}

#[test]
fn beyond_strength_without_emg_the_bounds_may_not_raise_the_level() {
    let model = Model::embedded();
    // no seat: the hip flexors alone hold the thigh, beyond strength (README: about 1.2)
    let v = with(base(), json!({"seat": "none", "emg": {"TA": 1.0, "BFLH": 1.0, "BFSH": 1.0, "GMAX": 1.0}, "emg_use": "lower_bounds"}));
    let p = predict(&model, &v);
    let leg = p.emg.as_ref().unwrap().legs.right.as_ref().unwrap();
    let level = leg.level_without_emg.unwrap();
    assert!(level > 1.0, "{level}");
    assert!(p.max_activation <= level * (1.0 + 1e-6), "level {} raised from {level}", p.max_activation);
    assert!(!leg.relaxed.is_empty());
    bounds_hold(&p);
    equilibrium(&model, &v);
}

#[test]
fn track_reproduces_a_feasible_measurement_of_every_channel() {
    let model = Model::embedded();
    let p_minmax = predict(&model, &base());
    let p_poly = predict(&model, &with(base(), json!({"criterion": "polynomial"})));
    // a known solution other than min/max's: the two answers blended (same loads, so it
    // balances), then every channel's muscles held at one value each by request bounds
    // (GMED, GMAX: their parts' mean) and the rest solved by min/max
    let blend = |name: &str| 0.9 * activation(&p_minmax, "right", name) + 0.1 * activation(&p_poly, "right", name);
    let mut emg = BTreeMap::new();
    let mut fixed = serde_json::Map::new();
    for &ch in &legforce::tasks::channels::CHANNELS {
        let muscles = legforce::tasks::channels::channel_muscles(ch).unwrap();
        let e = muscles.iter().map(|m| blend(m)).sum::<f64>() / muscles.len() as f64;
        emg.insert(ch, e);
        for m in muscles {
            fixed.insert(m.to_string(), json!({"lower": e, "upper": e}));
        }
    }
    // MG and LG are one Gastrocnemius: one value
    emg.insert("LG", emg["MG"]);
    let known = predict(&model, &with(base(), json!({"bounds": {"right": fixed}})));
    let level = p_minmax.max_activation;
    assert!(known.max_activation <= 1.05 * level, "the known solution must be under the track cap: {} vs {level}", known.max_activation);
    let v = with(base(), json!({"emg": emg, "emg_use": "track"}));
    let p = predict(&model, &v);
    let track = p.emg.as_ref().unwrap().legs.right.as_ref().unwrap().track.clone().unwrap();
    assert_eq!(track.slack, 1.05);
    assert!((track.level_minmax - level).abs() <= 1e-6 * level, "{} vs {level}", track.level_minmax);
    let mut moved = 0.0f64;
    for (&ch, &e) in &emg {
        for m in legforce::tasks::channels::channel_muscles(ch).unwrap() {
            let a = activation(&p, "right", m);
            assert!((a - e).abs() <= 1e-6, "{ch} {m}: tracked {a} vs measured {e}");
            moved = moved.max((e - activation(&p_minmax, "right", m)).abs());
        }
    }
    assert!(moved > 0.01, "the measurement differs from the min/max answer ({moved})");
    assert!(track.distance <= 1e-6);
    assert!(p.max_activation <= track.cap * (1.0 + 1e-6));
    equilibrium(&model, &v);
}

#[test]
fn bad_emg_fields_are_refused_naming_the_field() {
    let model = Model::embedded();
    let cases = [
        (json!({"emg": {"XYZ": 0.1}, "emg_use": "lower_bounds"}), "emg.XYZ", "unknown EMG channel"),
        (json!({"emg": {"TA": 1.5}, "emg_use": "lower_bounds"}), "emg.TA", ""),
        (json!({"emg": {"TA": -0.1}, "emg_use": "lower_bounds"}), "emg.TA", ""),
        (json!({"emg": {"TA": 0.1}}), "emg_use", "required"),
        (json!({"emg_use": "track"}), "emg_use", "needs emg"),
        (json!({"emg": {"TA": 0.1}, "emg_use": "track", "criterion": "polynomial"}), "emg_use", "minmax"),
        (json!({"trial": "one_foot_braking_max_120", "emg_use": "track"}), "trial", "session_id"),
        (json!({"session_id": 1, "trial": "one_foot_braking_max_120", "emg_use": "track"}), "session_id", "subject_id"),
    ];
    for (extra, field, says) in cases {
        let v = with(base(), extra.clone());
        let e = match parse_json::<PredictionRequest>(&v.to_string()) {
            Err(e) => e,
            Ok(r) => tasks::predict(&model, &r).err().unwrap_or_else(|| panic!("{extra} was accepted")),
        };
        assert_eq!(e.field, field, "{extra}: {e}");
        assert!(e.reason.contains(says), "{extra}: {e}");
    }
    // a channel name is exact, as sessions store it
    let v = with(base(), json!({"emg": {"ta": 0.1}, "emg_use": "lower_bounds"}));
    assert_eq!(tasks::predict(&model, &request(&v)).unwrap_err().field, "emg.ta");
    let v = with(base(), json!({"emg_use": "sometimes", "emg": {"TA": 0.1}}));
    assert!(parse_json::<PredictionRequest>(&v.to_string()).unwrap_err().field.contains("emg_use"));
}

#[test]
fn export_fe_takes_the_same_fields() {
    let model = Model::embedded();
    let v = with(base(), json!({"emg": {"TA": 0.12, "BFSH": 0.08}, "emg_use": "antagonist_lower_bounds"}));
    let opts = legforce::cli::export_fe::Options::default();
    let out: Value = serde_json::from_str(&legforce::cli::export_fe::run(&model, &v.to_string(), legforce::cli::export_fe::Format::Json, &opts).unwrap()).unwrap();
    let p = predict(&model, &v);
    let text = out.to_string();
    let ta = p.muscles.iter().find(|m| m.name == "TibialisAnterior").unwrap();
    assert!((ta.activation - 0.12).abs() < 1e-12);
    assert!(text.contains("TibialisAnterior"), "{text}");
    // the FE stage receives the bounded forces: the exported TA force is the bounded one
    let fe_ta = out["muscles"].as_array().unwrap().iter().find(|m| m["name"] == "TibialisAnterior" && m["side"] == "right").unwrap();
    let f = fe_ta.get("force_N").or(fe_ta.get("force")).and_then(Value::as_f64).unwrap_or_else(|| panic!("{fe_ta}"));
    assert!((f - ta.force_n).abs() <= 1e-9 * ta.force_n.max(1.0), "{f} vs {}", ta.force_n);
}

#[test]
fn the_requests_page_example_bounds_the_antagonists() {
    let md = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/requests.md")).unwrap();
    let at = md.find("### Measured co-contraction").expect("docs/requests.md has the EMG section");
    let start = at + md[at..].find("```json {example=predict}").unwrap() + "```json {example=predict}".len();
    let text = &md[start..start + md[start..].find("```").unwrap()];
    let v: Value = serde_json::from_str(text).unwrap();
    let model = Model::embedded();
    let p = predict(&model, &v);
    let leg = p.emg.as_ref().unwrap().legs.right.as_ref().unwrap();
    let applied: Vec<&str> = leg.channels.iter().filter(|c| c.applied).map(|c| c.channel.as_str()).collect();
    // what the page says: TA, BFLH and BFSH oppose the braking demand; SOL and VL do not
    assert_eq!(applied, vec!["BFLH", "BFSH", "TA"]);
    assert_eq!(bounds_hold(&p), 3);
    equilibrium(&model, &v);
}
