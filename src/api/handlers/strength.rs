use super::{page, paginate, path_id};
use crate::api::dto::{profile_json, ProfilePage, StrengthProfile, TuningReport, TuningRequest};
use crate::api::error::ApiError;
use crate::api::extract::{JsonBody, ReadAccess, WriteAccess};
use crate::api::state::AppState;
use crate::api::tuning::{self, TuneError};
use crate::input::FieldError;
use axum::extract::{Path, Query, State};
use axum::http::{header, StatusCode};
use axum::response::IntoResponse;
use axum::Json;
use serde_json::{json, Value};
use std::collections::HashMap;
use std::time::Instant;

impl From<TuneError> for ApiError {
    fn from(e: TuneError) -> ApiError {
        match e {
            TuneError::Store(s) => s.into(),
            TuneError::NoSession { .. } => ApiError::Conflict(e.to_string()),
            TuneError::Refused { session_id, error } => {
                ApiError::Invalid(FieldError::new(error.field, format!("{} (input built from session {session_id})", error.reason)))
            }
            TuneError::BadOutput(m) => ApiError::Internal(m),
        }
    }
}

/// Tunes the subject's strength from its anthropometry and newest session (the most
/// recently stored) and stores the result as a new profile version; earlier versions
/// are kept. No request body. 409 when the subject has no session.
#[utoipa::path(post, path = "/v1/subjects/{subject_id}/strength-tuning", tag = "strength",
    params(("subject_id" = i64, Path)),
    responses((status = 201, description = "The new profile version; Location names it", body = StrengthProfile),
              (status = 409, description = "The subject has no session", body = crate::api::dto::Problem, content_type = "application/problem+json"),
              (status = 422, description = "tune_value refused the data of the newest session; `field` names the input field", body = crate::api::dto::Problem, content_type = "application/problem+json")),
    security(("bearer" = ["write"])))]
pub async fn tune_subject(_: WriteAccess, State(app): State<AppState>, Path(id): Path<String>) -> Result<impl IntoResponse, ApiError> {
    let subject_id = path_id(&id, "subject")?;
    let store = app.store.clone();
    let metrics = app.metrics.clone();
    let tune = app.engine.tune;
    let profile = app
        .cpu(move |model| {
            let tuner = |v: &TuningRequest| {
                let t = Instant::now();
                let out = tune(model, v);
                metrics.observe_tuning(t.elapsed().as_secs_f64());
                out
            };
            tuning::tune_subject(store.as_ref(), &tuner, subject_id, None, false)
        })
        .await??
        .ok_or_else(|| ApiError::Internal("profile not stored".into()))?;
    let location = format!("/v1/subjects/{subject_id}/strength-profiles/{}", profile.version);
    Ok((StatusCode::CREATED, [(header::LOCATION, location)], Json(profile_json(&profile))))
}

/// The subject's profile versions, oldest first (the cursor is a version number).
#[utoipa::path(get, path = "/v1/subjects/{subject_id}/strength-profiles", tag = "strength",
    params(("subject_id" = i64, Path),
           ("limit" = Option<usize>, Query, minimum = 1, maximum = 1000, description = "page size, 1..1000, default 100"),
           ("cursor" = Option<String>, Query, pattern = "^[0-9]+$", description = "next_cursor of the previous page")),
    responses((status = 200, description = "Profile history", body = ProfilePage)),
    security(("bearer" = ["read"])))]
pub async fn list(_: ReadAccess, State(app): State<AppState>, Path(id): Path<String>, Query(q): Query<HashMap<String, String>>) -> Result<Json<Value>, ApiError> {
    let subject_id = path_id(&id, "subject")?;
    let (after, limit) = page(&q)?;
    let rows = app.db(move |s| s.list_profiles(subject_id, after, limit + 1)).await?;
    let (rows, next_cursor) = paginate(rows, limit, |r| r.version);
    Ok(Json(json!({"profiles": rows.iter().map(profile_json).collect::<Vec<_>>(), "next_cursor": next_cursor})))
}

/// The newest profile version; 404 when the subject has none.
#[utoipa::path(get, path = "/v1/subjects/{subject_id}/strength-profiles/current", tag = "strength",
    params(("subject_id" = i64, Path)),
    responses((status = 200, description = "The current profile", body = StrengthProfile)),
    security(("bearer" = ["read"])))]
pub async fn current(_: ReadAccess, State(app): State<AppState>, Path(id): Path<String>) -> Result<Json<Value>, ApiError> {
    let subject_id = path_id(&id, "subject")?;
    let row = app.db(move |s| s.current_profile(subject_id)).await?;
    let row = row.ok_or_else(|| ApiError::NotFound(format!("subject {subject_id} has no strength profile yet")))?;
    Ok(Json(profile_json(&row)))
}

/// One profile version.
#[utoipa::path(get, path = "/v1/subjects/{subject_id}/strength-profiles/{version}", tag = "strength",
    params(("subject_id" = i64, Path), ("version" = i64, Path)),
    responses((status = 200, description = "The profile version", body = StrengthProfile)),
    security(("bearer" = ["read"])))]
pub async fn version(_: ReadAccess, State(app): State<AppState>, Path((id, v)): Path<(String, String)>) -> Result<Json<Value>, ApiError> {
    let subject_id = path_id(&id, "subject")?;
    let version = path_id(&v, "strength profile version")?;
    let row = app.db(move |s| s.get_profile_version(subject_id, version)).await?;
    Ok(Json(profile_json(&row)))
}

/// Tunes strength from inline data (a subjects/ file's shape) and answers the result;
/// nothing is stored.
#[utoipa::path(post, path = "/v1/strength-tuning", tag = "strength", request_body = TuningRequest,
    responses((status = 200, description = "Per-channel comparison and group factors", body = TuningReport)),
    security(("bearer" = ["read"])))]
pub async fn tune_inline(_: ReadAccess, State(app): State<AppState>, JsonBody(body): JsonBody) -> Result<Json<TuningReport>, ApiError> {
    let req: TuningRequest = crate::api::dto::from_value(body)?;
    let metrics = app.metrics.clone();
    let tune = app.engine.tune;
    let out = app
        .cpu(move |model| {
            let t = Instant::now();
            let out = tune(model, &req);
            metrics.observe_tuning(t.elapsed().as_secs_f64());
            out
        })
        .await??;
    Ok(Json(out))
}

