use super::{page, paginate, path_id};
use crate::api::dto::{from_value, Subject, SubjectInput, SubjectPage};
use crate::api::error::ApiError;
use crate::api::extract::{JsonBody, ReadAccess, WriteAccess};
use crate::api::state::AppState;
use axum::extract::{Path, Query, State};
use axum::http::{header, StatusCode};
use axum::response::IntoResponse;
use axum::Json;
use std::collections::HashMap;

/// Creates a subject. Segment lengths must be 0.5..2 times the model's baseline.
#[utoipa::path(post, path = "/v1/subjects", tag = "subjects", request_body = SubjectInput,
    responses((status = 201, description = "Created; Location names it", body = Subject)),
    security(("bearer" = ["write"])))]
pub async fn create(_: WriteAccess, State(app): State<AppState>, JsonBody(body): JsonBody) -> Result<impl IntoResponse, ApiError> {
    let input: SubjectInput = from_value(body)?;
    let new = input.validate()?;
    let row = app.db(move |s| s.create_subject(&new)).await?;
    let location = format!("/v1/subjects/{}", row.id);
    Ok((StatusCode::CREATED, [(header::LOCATION, location)], Json(Subject::from(&row))))
}

/// Lists subjects by id, `limit` (default 100, at most 1000) per page.
#[utoipa::path(get, path = "/v1/subjects", tag = "subjects",
    params(("limit" = Option<usize>, Query, minimum = 1, maximum = 1000, description = "page size, 1..1000, default 100"),
           ("cursor" = Option<String>, Query, pattern = "^[0-9]+$", description = "next_cursor of the previous page")),
    responses((status = 200, description = "A page of subjects", body = SubjectPage)),
    security(("bearer" = ["read"])))]
pub async fn list(_: ReadAccess, State(app): State<AppState>, Query(q): Query<HashMap<String, String>>) -> Result<Json<SubjectPage>, ApiError> {
    let (after, limit) = page(&q)?;
    let rows = app.db(move |s| s.list_subjects(after, limit + 1)).await?;
    let (rows, next_cursor) = paginate(rows, limit, |r| r.id);
    Ok(Json(SubjectPage { subjects: rows.iter().map(Subject::from).collect(), next_cursor }))
}

#[utoipa::path(get, path = "/v1/subjects/{subject_id}", tag = "subjects",
    params(("subject_id" = i64, Path)),
    responses((status = 200, description = "The subject", body = Subject)),
    security(("bearer" = ["read"])))]
pub async fn get(_: ReadAccess, State(app): State<AppState>, Path(id): Path<String>) -> Result<Json<Subject>, ApiError> {
    let id = path_id(&id, "subject")?;
    let row = app.db(move |s| s.get_subject(id)).await?;
    Ok(Json(Subject::from(&row)))
}

/// Replaces the subject's name, label and anthropometry. Stored sessions and
/// profiles are kept; predictions use the new anthropometry from now on.
#[utoipa::path(put, path = "/v1/subjects/{subject_id}", tag = "subjects", request_body = SubjectInput,
    params(("subject_id" = i64, Path)),
    responses((status = 200, description = "The updated subject", body = Subject)),
    security(("bearer" = ["write"])))]
pub async fn update(_: WriteAccess, State(app): State<AppState>, Path(id): Path<String>, JsonBody(body): JsonBody) -> Result<Json<Subject>, ApiError> {
    let id = path_id(&id, "subject")?;
    let input: SubjectInput = from_value(body)?;
    let new = input.validate()?;
    let row = app.db(move |s| s.update_subject(id, &new)).await?;
    Ok(Json(Subject::from(&row)))
}

/// Deletes the subject with its sessions and strength profiles.
#[utoipa::path(delete, path = "/v1/subjects/{subject_id}", tag = "subjects",
    params(("subject_id" = i64, Path)),
    responses((status = 204, description = "Deleted")),
    security(("bearer" = ["write"])))]
pub async fn delete(_: WriteAccess, State(app): State<AppState>, Path(id): Path<String>) -> Result<StatusCode, ApiError> {
    let id = path_id(&id, "subject")?;
    app.db(move |s| s.delete_subject(id)).await?;
    Ok(StatusCode::NO_CONTENT)
}
