//! `POST /v1/injury-risk`: knee, hip and femur injury risk from FE peaks (`crate::injury`).

use crate::api::dto::from_value;
use crate::api::error::ApiError;
use crate::api::extract::{JsonBody, ReadAccess};
use crate::injury::{injury_risk, InjuryRiskRequest, InjuryRiskResponse};
use axum::Json;

/// Injury risk of the knee, hip and femoral shaft from peak forces and moments.
///
/// The study's curves (section 5.2.2): knee equation 5-1, hip equation 5-2, femur
/// equation 5-3, read for a population (default: midsize male, LX FE model posture).
/// Stores nothing. Same as `legforce injury-risk`.
#[utoipa::path(post, path = "/v1/injury-risk", tag = "injury", request_body = InjuryRiskRequest,
    responses((status = 200, description = "The risks, the population used, the equations", body = InjuryRiskResponse)),
    security(("bearer" = ["read"])))]
pub async fn post(_: ReadAccess, JsonBody(body): JsonBody) -> Result<Json<InjuryRiskResponse>, ApiError> {
    let req: InjuryRiskRequest = from_value(body)?;
    Ok(Json(injury_risk(&req)?))
}
