use crate::api::dto::Health;
use crate::api::error::ApiError;
use crate::api::extract::ReadAccess;
use crate::api::state::AppState;
use axum::extract::State;
use axum::http::header;
use axum::response::IntoResponse;
use axum::Json;

/// Liveness: the process answers.
#[utoipa::path(get, path = "/healthz", tag = "health", responses((status = 200, description = "Alive", body = Health)))]
pub async fn healthz() -> Json<Health> {
    Json(Health { status: "ok".into() })
}

/// Readiness: the database answers a query.
#[utoipa::path(get, path = "/readyz", tag = "health", responses((status = 200, description = "Ready", body = Health)))]
pub async fn readyz(State(app): State<AppState>) -> Result<Json<Health>, ApiError> {
    app.db(|s| s.ping()).await.map_err(|e| ApiError::Unavailable(format!("database not reachable: {}", e.problem().detail)))?;
    Ok(Json(Health { status: "ready".into() }))
}

/// Prometheus text exposition: `legforce_http_requests_total{method,route,status}`,
/// `legforce_http_request_duration_seconds` (histogram by method and route),
/// `legforce_solve_seconds` (solver time of predictions), `legforce_tuning_seconds`.
#[utoipa::path(get, path = "/metrics", tag = "health",
    responses((status = 200, description = "Prometheus text format 0.0.4", body = String, content_type = "text/plain; version=0.0.4")),
    security(("bearer" = ["read"])))]
pub async fn metrics(_: ReadAccess, State(app): State<AppState>) -> impl IntoResponse {
    ([(header::CONTENT_TYPE, "text/plain; version=0.0.4; charset=utf-8")], app.metrics.render())
}
