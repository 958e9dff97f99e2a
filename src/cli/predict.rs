//! `legforce predict --input FILE`: a prediction request (JSON) to its response.

use crate::input::{self, FieldError};
use crate::model::Model;

pub fn run(model: &Model, text: &str) -> Result<String, FieldError> {
    let v = input::parse(text)?;
    let out = crate::tasks::predict_value(model, &v)?;
    Ok(serde_json::to_string_pretty(&out).expect("JSON values serialize"))
}
