//! `legforce tune --subject FILE`: a subject file (subjects/ schema) to its
//! strength tuning: `{"channels":[...],"group_factors":{...},"warnings":[...]}`.

use crate::input::{self, FieldError};
use crate::model::Model;

pub fn run(model: &Model, text: &str) -> Result<String, FieldError> {
    let v = input::parse(text)?;
    let out = crate::tuning::tune_value(model, &v)?;
    Ok(serde_json::to_string(&out).expect("JSON values serialize"))
}
