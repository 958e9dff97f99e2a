//! Braking and bracing predictions: the study's conventions over the recruitment solver.

use crate::input::FieldError;
use crate::model::Model;
use serde_json::Value;

/// A prediction request (the task format of `legforce predict`) to its response JSON.
pub fn predict_value(_model: &Model, _request: &Value) -> Result<Value, FieldError> {
    Err(FieldError::new("(body)", "predictions are not implemented yet"))
}
