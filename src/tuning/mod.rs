//! Per-subject strength tuning from MVC tests and EMG (study Chapter 4.3).

use crate::input::FieldError;
use crate::model::Model;
use serde_json::Value;

/// Tuning input (a subjects/ file's shape) to `{"channels":[...],"group_factors":{...},"warnings":[...]}`.
pub fn tune_value(_model: &Model, _input: &Value) -> Result<Value, FieldError> {
    Err(FieldError::new("(body)", "strength tuning is not implemented yet"))
}
