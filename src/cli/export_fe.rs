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
use crate::model::Model;
use crate::tasks::{self, Prediction, PredictionRequest};
use serde_json::{json, Value};
use std::fmt::Write as _;

/// Ramp time of the activation curve, s (Figure 5-2).
pub const RAMP_S: f64 = 0.030;
/// End time of the held part of the curve, s.
pub const HOLD_UNTIL_S: f64 = 1.0;
/// First curve id; muscles count up from here, right leg then left.
pub const FIRST_CURVE_ID: u32 = 1001;

/// What `--format` accepts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// `*DEFINE_CURVE` cards, one per muscle (LS-DYNA keyword format).
    Lsdyna,
    /// The same numbers as JSON.
    Json,
}

pub struct FeMuscle {
    pub name: String,
    pub side: String,
    pub force_n: f64,
    pub table_a1_activation: f64,
    pub mass_kg: f64,
    pub curve_id: u32,
}

/// A prediction response (it has `muscles` and `max_activation`), or a request, predicted first.
pub fn prediction(model: &Model, v: Value) -> Result<Prediction, FieldError> {
    if v.get("muscles").is_some() && v.get("max_activation").is_some() {
        input::from_value(v)
    } else {
        tasks::predict(model, &input::from_value::<PredictionRequest>(v)?)
    }
}

pub fn muscles(model: &Model, prediction: &Prediction) -> Result<Vec<FeMuscle>, FieldError> {
    let mut out = Vec::with_capacity(prediction.muscles.len());
    for (i, m) in prediction.muscles.iter().enumerate() {
        let field = format!("muscles[{i}]");
        let idx = model.muscle_index(m.side, &m.name).ok_or_else(|| FieldError::new(format!("{field}.name"), format!("unknown muscle {}", m.name)))?;
        let muscle = &model.muscles[idx];
        for (k, x) in [("force_N", m.force_n), ("length_m", m.length_m)] {
            input::check_range(&format!("{field}.{k}"), x, (0.0, f64::MAX), if k == "force_N" { "N" } else { "m" })?;
        }
        out.push(FeMuscle {
            name: m.name.clone(),
            side: m.side.name().into(),
            force_n: m.force_n,
            table_a1_activation: m.force_n / muscle.strength_n,
            mass_kg: tasks::muscle_mass_kg(muscle, m.length_m),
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

pub fn run(model: &Model, text: &str, format: Format) -> Result<String, FieldError> {
    let p = prediction(model, input::parse(text)?)?;
    let ms = muscles(model, &p)?;
    Ok(match format {
        Format::Lsdyna => to_lsdyna(&ms),
        Format::Json => super::pretty(&to_json(&ms)),
    })
}
