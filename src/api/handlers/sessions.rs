use super::{page, paginate, path_id};
use crate::api::dto::{from_value, session_json, Session, SessionInput, SessionPage};
use crate::api::error::ApiError;
use crate::api::extract::{JsonBody, ReadAccess, WriteAccess};
use crate::api::state::AppState;
use crate::store::Idempotency;
use axum::extract::{Path, Query, State};
use axum::http::{header, HeaderMap, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::Json;
use serde_json::{json, Value};
use std::collections::HashMap;

pub const IDEMPOTENCY_KEY: &str = "idempotency-key";

/// Stores a measurement session (immutable once stored). With an `Idempotency-Key`
/// header, a retry with the same key and body answers the stored session again
/// (201, header `Idempotent-Replayed: true`) and stores nothing new; the same key with
/// a different body is refused with 422.
#[utoipa::path(post, path = "/v1/subjects/{subject_id}/sessions", tag = "sessions", request_body = SessionInput,
    params(("subject_id" = i64, Path),
           ("Idempotency-Key" = Option<String>, Header, pattern = "^[!-~]{1,255}$", description = "1..255 visible ASCII characters; makes retries safe")),
    responses((status = 201, description = "Created (or replayed); Location names it", body = Session)),
    security(("bearer" = ["write"])))]
pub async fn create(
    _: WriteAccess,
    State(app): State<AppState>,
    Path(id): Path<String>,
    headers: HeaderMap,
    JsonBody(body): JsonBody,
) -> Result<Response, ApiError> {
    let subject_id = path_id(&id, "subject")?;
    let key = idempotency(&headers, format!("POST /v1/subjects/{subject_id}/sessions"), &body)?;
    let input: SessionInput = from_value(body)?;
    store_session(&app, subject_id, input, None, key).await
}

/// The `Idempotency-Key` header, if any, with the hash of the request body (compared
/// as parsed JSON); `scope` is the route the key belongs to.
pub fn idempotency(headers: &HeaderMap, scope: String, body: &Value) -> Result<Option<Idempotency>, ApiError> {
    let Some(v) = headers.get(IDEMPOTENCY_KEY) else { return Ok(None) };
    let k = v.to_str().ok().filter(|k| (1..=255).contains(&k.len()) && k.bytes().all(|b| (0x21..0x7f).contains(&b)));
    let k = k.ok_or_else(|| ApiError::invalid("Idempotency-Key", "must be 1..255 visible ASCII characters"))?;
    Ok(Some(Idempotency { scope, key: k.to_string(), request_hash: crate::util::sha256_hex(body.to_string().as_bytes()) }))
}

/// Validates and stores a session (with the EMG processing it came from, if any) and
/// answers 201 with its Location, or the replay of an earlier request with the same key.
pub async fn store_session(
    app: &AppState,
    subject_id: i64,
    input: SessionInput,
    emg_processing: Option<Value>,
    key: Option<Idempotency>,
) -> Result<Response, ApiError> {
    input.validate()?;
    let date = input.session_date.clone();
    let stored = input.body();
    let (row, replayed) =
        app.db(move |s| s.create_session(subject_id, date.as_deref(), &stored, emg_processing.as_ref(), key.as_ref())).await?;
    let mut resp = (
        StatusCode::CREATED,
        [(header::LOCATION, format!("/v1/subjects/{subject_id}/sessions/{}", row.id))],
        Json(session_json(&row)),
    )
        .into_response();
    if replayed {
        resp.headers_mut().insert("idempotent-replayed", HeaderValue::from_static("true"));
    }
    Ok(resp)
}

#[utoipa::path(get, path = "/v1/subjects/{subject_id}/sessions", tag = "sessions",
    params(("subject_id" = i64, Path),
           ("limit" = Option<usize>, Query, minimum = 1, maximum = 1000, description = "page size, 1..1000, default 100"),
           ("cursor" = Option<String>, Query, pattern = "^[0-9]+$", description = "next_cursor of the previous page")),
    responses((status = 200, description = "The subject's sessions, oldest first", body = SessionPage)),
    security(("bearer" = ["read"])))]
pub async fn list(_: ReadAccess, State(app): State<AppState>, Path(id): Path<String>, Query(q): Query<HashMap<String, String>>) -> Result<Json<Value>, ApiError> {
    let subject_id = path_id(&id, "subject")?;
    let (after, limit) = page(&q)?;
    let rows = app.db(move |s| s.list_sessions(subject_id, after, limit + 1)).await?;
    let (rows, next_cursor) = paginate(rows, limit, |r| r.id);
    Ok(Json(json!({"sessions": rows.iter().map(session_json).collect::<Vec<_>>(), "next_cursor": next_cursor})))
}

#[utoipa::path(get, path = "/v1/subjects/{subject_id}/sessions/{session_id}", tag = "sessions",
    params(("subject_id" = i64, Path), ("session_id" = i64, Path)),
    responses((status = 200, description = "The session", body = Session)),
    security(("bearer" = ["read"])))]
pub async fn get(_: ReadAccess, State(app): State<AppState>, Path((id, sid)): Path<(String, String)>) -> Result<Json<Value>, ApiError> {
    let subject_id = path_id(&id, "subject")?;
    let session_id = path_id(&sid, "session")?;
    let row = app.db(move |s| s.get_session(subject_id, session_id)).await?;
    Ok(Json(session_json(&row)))
}
