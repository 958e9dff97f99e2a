use super::path_id;
use crate::api::dto::{run_json, TuningRun};
use crate::api::error::ApiError;
use crate::api::extract::{AdminAccess, ReadAccess};
use crate::api::state::AppState;
use crate::api::tuning;
use axum::extract::{Path, State};
use axum::http::{header, StatusCode};
use axum::response::IntoResponse;
use axum::Json;
use serde_json::Value;

/// Starts a tuning run over every subject with a session newer than its current
/// profile; the run goes on in the background (202; poll the Location). Each subject's
/// profile commits on its own.
#[utoipa::path(post, path = "/v1/tuning-runs", tag = "tuning runs",
    responses((status = 202, description = "Started; Location names the run", body = TuningRun)),
    security(("bearer" = ["admin"])))]
pub async fn create(_: AdminAccess, State(app): State<AppState>) -> Result<impl IntoResponse, ApiError> {
    let run = app.db(|s| tuning::start_run(s)).await?;
    let id = run.id;
    let bg = app.clone();
    tokio::spawn(async move {
        let store = bg.store.clone();
        let metrics = bg.metrics.clone();
        let flag = bg.clone();
        let tune = bg.engine.tune;
        let result = bg
            .cpu(move |model| {
                let tuner = |v: &crate::tuning::TuningRequest| {
                    let t = std::time::Instant::now();
                    let out = tune(model, v);
                    metrics.observe_tuning(t.elapsed().as_secs_f64());
                    out
                };
                let progress = &mut |done, total, s: &crate::store::RunSubject| {
                    tracing::info!(run = id, done, total, subject = s.subject_id, status = %s.status, "tuning run progress");
                };
                tuning::execute_run_until(store.as_ref(), &tuner, id, progress, &|| flag.stopping())
            })
            .await;
        match result {
            Ok(Ok(r)) => tracing::info!(run = id, status = %r.status, "tuning run finished"),
            Ok(Err(e)) => {
                tracing::error!(run = id, error = %e, "tuning run stopped");
                let _ = bg.store.finish_run(id, "interrupted");
            }
            Err(e) => tracing::error!(run = id, error = ?e, "tuning run could not start"),
        }
    });
    Ok((StatusCode::ACCEPTED, [(header::LOCATION, format!("/v1/tuning-runs/{id}"))], Json(run_json(&run))))
}

/// A run's status, progress and per-subject outcome.
#[utoipa::path(get, path = "/v1/tuning-runs/{run_id}", tag = "tuning runs",
    params(("run_id" = i64, Path)),
    responses((status = 200, description = "The run", body = TuningRun)),
    security(("bearer" = ["read"])))]
pub async fn get(_: ReadAccess, State(app): State<AppState>, Path(id): Path<String>) -> Result<Json<Value>, ApiError> {
    let id = path_id(&id, "tuning run")?;
    let run = app.db(move |s| s.get_run(id)).await?;
    Ok(Json(run_json(&run)))
}
