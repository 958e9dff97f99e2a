//! `legforce export-fe --input REQUEST_OR_PREDICTION.json --format lsdyna|json`:
//! muscle forces for the finite-element stage (study section 5.2.1).
//!
//! Per muscle and side: the force, the activation relative to the Table A1
//! strength (how the study set its FE model: force / Table A1 strength, not
//! the subject-tuned strength), and the muscle mass at the posture
//! (1056 kg/m^3 x PCSA x cos(pennation) x length). For LS-DYNA, one
//! *DEFINE_CURVE per muscle: the activation ramps from 0 to the target over
//! 30 ms and is held after (Figure 5-2); time in seconds.

use crate::input::{self, FieldError};
use crate::model::{Model, Side};
use serde_json::{json, Value};
use std::fmt::Write as _;

/// Ramp time of the activation curve, s (Figure 5-2).
pub const RAMP_S: f64 = 0.030;
/// End time of the held part of the curve, s.
pub const HOLD_UNTIL_S: f64 = 1.0;
/// First curve id; muscles count up from here, right leg then left.
pub const FIRST_CURVE_ID: u32 = 1001;

pub struct FeMuscle {
    pub name: String,
    pub side: String,
    pub force_n: f64,
    pub table_a1_activation: f64,
    pub mass_kg: f64,
    pub curve_id: u32,
}

/// Accept a prediction response (it has `muscles`) or a request (predicted first).
pub fn muscles(model: &Model, v: &Value) -> Result<Vec<FeMuscle>, FieldError> {
    let prediction = if v.get("muscles").is_some() && v.get("max_activation").is_some() { v.clone() } else { crate::tasks::predict_value(model, v)? };
    let list = input::array(&prediction["muscles"], "muscles")?;
    let mut out = Vec::with_capacity(list.len());
    for (i, m) in list.iter().enumerate() {
        let field = format!("muscles[{i}]");
        let o = input::object(m, &field)?;
        let name = input::string(input::required(o, "name", &field)?, &format!("{field}.name"))?.to_string();
        let side_s = input::string(input::required(o, "side", &field)?, &format!("{field}.side"))?;
        let side = Side::parse(side_s).ok_or_else(|| FieldError::new(format!("{field}.side"), "must be right or left"))?;
        let idx = model.muscle_index(side, &name).ok_or_else(|| FieldError::new(format!("{field}.name"), format!("unknown muscle {name}")))?;
        let muscle = &model.muscles[idx];
        let force_n = input::number(input::required(o, "force_N", &field)?, &format!("{field}.force_N"))?;
        let length = input::number(input::required(o, "length_m", &field)?, &format!("{field}.length_m"))?;
        out.push(FeMuscle {
            name,
            side: side.name().into(),
            force_n,
            table_a1_activation: force_n / muscle.strength_n,
            mass_kg: crate::tasks::muscle_mass_kg(muscle, length),
            curve_id: FIRST_CURVE_ID + i as u32,
        });
    }
    Ok(out)
}

pub fn to_json(ms: &[FeMuscle]) -> Value {
    json!({
        "ramp_s": RAMP_S,
        "muscles": ms.iter().map(|m| json!({"name": m.name, "side": m.side, "force_N": m.force_n, "activation_table_a1": m.table_a1_activation, "mass_kg": m.mass_kg, "curve_id": m.curve_id})).collect::<Vec<_>>(),
        "total_mass_kg": ms.iter().map(|m| m.mass_kg).sum::<f64>(),
    })
}

pub fn to_lsdyna(ms: &[FeMuscle]) -> String {
    let mut s = String::new();
    writeln!(s, "$ legforce export-fe: muscle activation curves for the FE stage").unwrap();
    writeln!(s, "$ activation = force / Table A1 strength; ramp 0 -> target over {RAMP_S} s, held to {HOLD_UNTIL_S} s (Figure 5-2); time in s").unwrap();
    for m in ms {
        writeln!(s, "$ muscle {} {}: curve {}, force {:.3} N, activation {:.6}, mass {:.5} kg", m.name, m.side, m.curve_id, m.force_n, m.table_a1_activation, m.mass_kg).unwrap();
        writeln!(s, "*DEFINE_CURVE_TITLE\n{}_{}", m.name, m.side).unwrap();
        writeln!(s, "$#    lcid      sidr       sfa       sfo      offa      offo    dattyp").unwrap();
        writeln!(s, "{:>10}{:>10}{:>10}{:>10}{:>10}{:>10}{:>10}", m.curve_id, 0, 1.0, 1.0, 0.0, 0.0, 0).unwrap();
        writeln!(s, "$#                a1                  o1").unwrap();
        for (t, a) in [(0.0, 0.0), (RAMP_S, m.table_a1_activation), (HOLD_UNTIL_S, m.table_a1_activation)] {
            writeln!(s, "{t:>20.6}{a:>20.9}").unwrap();
        }
    }
    writeln!(s, "*END").unwrap();
    s
}

pub fn run(model: &Model, text: &str, format: &str) -> Result<String, FieldError> {
    let v = input::parse(text)?;
    let ms = muscles(model, &v)?;
    match format {
        "lsdyna" => Ok(to_lsdyna(&ms)),
        "json" => Ok(serde_json::to_string_pretty(&to_json(&ms)).expect("JSON values serialize")),
        other => Err(FieldError::new("--format", format!("unknown format {other} (expected lsdyna or json)"))),
    }
}
