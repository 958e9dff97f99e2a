//! A processed EMG session (the `legforce emg process` output) as tuning input.
//!
//! The session gives what the EMG and force channels measured: the MVC test
//! forces (each MVC test's hold-window force) and, per channel, the test that
//! held its maximum (activation 1.0 by the session-wide normalization). The
//! subject gives the rest: anthropometry, segments, and the pedal loads and
//! postures of braking/bracing conditions (not in the EMG recordings).

use crate::input::{self, FieldError};
use serde_json::{json, Map, Value};


/// `subject`: a subjects/ file shape (anthropometry, segments, optional
/// conditions); `session`: the processed session JSON. Returns tune_value's input.
pub fn tuning_input(subject: &Value, session: &Value) -> Result<Value, FieldError> {
    let s = input::object(subject, "subject")?;
    let trials = input::array(input::required(input::object(session, "session")?, "trials", "session")?, "session.trials")?;
    let mut forces = Map::new();
    let mut conditions: Vec<Value> = s.get("conditions").and_then(|c| c.as_array()).cloned().unwrap_or_default();
    for (i, t) in trials.iter().enumerate() {
        let field = format!("session.trials[{i}]");
        let test = input::string(input::required(input::object(t, &field)?, "test", &field)?, &format!("{field}.test"))?;
        let f = input::number(&t["force_N"], &format!("{field}.force_N"))?;
        if crate::study::MvcTest::ALL.iter().any(|m| m.as_str() == test) {
            forces.insert(test.to_string(), json!(f));
        } else if let Some(c) = conditions.iter_mut().find(|c| c["test"] == test) {
            // The recorded activations of the braking trial replace the subject's.
            c["emg"] = t["activation"].clone();
        }
    }
    let cmax = input::object(input::required(input::object(session, "session")?, "channel_max", "session")?, "session.channel_max")?;
    let mut emg_max = Map::new();
    for ch in ["RF", "VL", "VM", "AL", "BFLH", "BFSH", "GMED", "GMAX"] {
        if let Some(m) = cmax.get(ch) {
            emg_max.insert(ch.to_string(), json!({"test": m["test"], "activation": m["activation"]}));
        }
    }
    let mut out = json!({
        "anthropometry": s.get("anthropometry").cloned().unwrap_or(Value::Null),
        "segments": s.get("segments").cloned().unwrap_or(Value::Null),
        "mvc_forces_N": forces,
        "emg_max": emg_max,
    });
    if !conditions.is_empty() {
        out["conditions"] = Value::Array(conditions);
    }
    Ok(out)
}
