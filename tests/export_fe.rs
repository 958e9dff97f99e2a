//! `legforce export-fe`: activations relative to Table A1, masses, and one
//! LS-DYNA curve per muscle, from a request or from a prediction.

use legforce::cli::export_fe::{self, Format};
use legforce::model::{Model, Side};
use serde_json::{json, Value};

fn request(task: &str) -> Value {
    json!({
        "subject": {"mass_kg": 74.4, "stature_cm": 178.4, "hip_to_hip_cm": 16.7, "femur_cm": 42.8, "leg_cm": 41.2},
        "strength": {"groups": {"knee_flexors": 0.6225, "knee_extensors": 0.561, "hip_abductors": 0.554, "hip_adductors": 0.593}},
        "task": task,
        "posture": {"convention": "seed", "hip_flexion": 111.5, "hip_abduction": 95.0, "knee": 109.7, "ankle": 64.3},
        "pedal": {"force_x_N": 478.3, "force_y_N": 356.1, "torque_z_Nm": 28.2}
    })
}

#[test]
fn activations_are_relative_to_table_a1_and_masses_follow_the_formula() {
    let model = Model::embedded();
    let prediction = serde_json::to_value(legforce::tasks::predict(&model, &legforce::input::from_value(request("one_foot_braking")).unwrap()).unwrap()).unwrap();
    let out: Value = serde_json::from_str(&export_fe::run(&model, &prediction.to_string(), Format::Json).unwrap()).unwrap();
    let ms = out["muscles"].as_array().unwrap();
    assert_eq!(ms.len(), 35);
    for (m, p) in ms.iter().zip(prediction["muscles"].as_array().unwrap()) {
        let muscle = &model.muscles[model.muscle_index(Side::Right, m["name"].as_str().unwrap()).unwrap()];
        let f = p["force_N"].as_f64().unwrap();
        assert!((m["activation_table_a1"].as_f64().unwrap() - f / muscle.strength_n).abs() < 1e-12);
        let mass = 1056.0 * muscle.pcsa_cm2 * 1e-4 * muscle.pennation_deg.to_radians().cos() * p["length_m"].as_f64().unwrap();
        assert!((m["mass_kg"].as_f64().unwrap() - mass).abs() < 1e-12);
    }
    // A request gives the same as its prediction.
    let direct: Value = serde_json::from_str(&export_fe::run(&model, &request("one_foot_braking").to_string(), Format::Json).unwrap()).unwrap();
    assert_eq!(direct, out);
}

#[test]
fn lsdyna_has_one_ramped_curve_per_muscle_and_side() {
    let model = Model::embedded();
    let deck = export_fe::run(&model, &request("two_foot_bracing").to_string(), Format::Lsdyna).unwrap();
    assert_eq!(deck.lines().filter(|l| l.starts_with("*DEFINE_CURVE")).count(), 70);
    assert!(deck.contains("Soleus_right") && deck.contains("Soleus_left") && deck.trim_end().ends_with("*END"));
    // Each curve: 0 at t = 0, the target at 30 ms, held.
    let soleus: Vec<&str> = deck.lines().skip_while(|l| !l.starts_with("Soleus_right")).skip(4).take(3).collect();
    let pts: Vec<(f64, f64)> = soleus.iter().map(|l| {
        let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
        (v[0], v[1])
    }).collect();
    assert_eq!(pts[0], (0.0, 0.0));
    assert_eq!(pts[1].0, 0.03);
    assert!(pts[1].1 > 0.0 && pts[1].1 == pts[2].1);
}
