//! `legforce predict --input FILE`: a prediction request (JSON) to its response.

use crate::input::{parse_json, FieldError};
use crate::model::Model;
use crate::tasks::{self, PredictionRequest};

pub fn run(model: &Model, text: &str) -> Result<String, FieldError> {
    let req: PredictionRequest = parse_json(text)?;
    Ok(super::pretty(&tasks::predict(model, &req)?))
}
