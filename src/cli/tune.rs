//! `legforce tune --subject FILE`: a subject file (subjects/ schema) to its
//! strength tuning: `{"channels":[...],"group_factors":{...},"warnings":[...]}`.

use crate::input::{parse_json, FieldError};
use crate::model::Model;
use crate::tuning::{tune_request, TuningRequest};

pub fn run(model: &Model, text: &str) -> Result<String, FieldError> {
    let req: TuningRequest = parse_json(text)?;
    Ok(serde_json::to_string(&tune_request(model, &req)?).expect("a tuning report serialises"))
}
