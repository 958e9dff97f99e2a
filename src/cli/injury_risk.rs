//! `legforce injury-risk --input FILE`: FE peaks to knee, hip and femur injury risk.

use crate::injury::{injury_risk, InjuryRiskRequest};
use crate::input::{parse_json, FieldError};

pub fn run(text: &str) -> Result<String, FieldError> {
    let req: InjuryRiskRequest = parse_json(text)?;
    Ok(super::pretty(&injury_risk(&req)?))
}
