//! `legforce moment-arms --input FILE`: muscle lengths and moment arms
//! (the request and response types are `tasks::moment_arms`).

use crate::input::{parse_json, FieldError};
use crate::model::Model;
use crate::tasks::moment_arms::MomentArmRequest;

pub fn run(model: &Model, text: &str) -> Result<String, FieldError> {
    let req: MomentArmRequest = parse_json(text)?;
    Ok(super::pretty(&req.compute(model)?))
}
