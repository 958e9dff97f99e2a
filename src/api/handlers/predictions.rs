use crate::api::dto::{from_value, BatchBody, BatchItem, BatchRequest, BatchResponse, Field, Prediction, PredictionRequest, ProfileSelector, ProfileUsed};
use crate::api::error::ApiError;
use crate::api::extract::{JsonBody, ReadAccess};
use crate::api::state::AppState;
use crate::store::StoreError;
use crate::tasks::request::{GroupFactors, Strength};
use crate::tasks::response::{EmgSessionUsed, PredictionAnswer};
use axum::body::{Body, Bytes};
use axum::extract::{Query, State};
use std::collections::HashMap;
use std::sync::Arc;
use axum::http::header;
use axum::response::{IntoResponse, Response};
use axum::Json;
use serde_json::Value;

/// Puts the stored anthropometry and the profile's group factors in place of
/// `subject_id` + `profile`, and says which it used. A request without
/// `subject_id` passes unchanged.
pub async fn resolve(app: &AppState, req: &mut PredictionRequest) -> Result<Option<ProfileUsed>, ApiError> {
    let common = req.common();
    let (Some(subject_id), Some(profile)) = (common.subject_id, common.profile) else { return Ok(None) };
    let version = match profile {
        ProfileSelector::Named(_) => None,
        ProfileSelector::Version(v) => Some(i64::from(v)),
    };
    let found = app
        .db(move |s| {
            let subject = s.get_subject(subject_id)?;
            let profile = match version {
                None => s.current_profile(subject_id)?,
                Some(v) => match s.get_profile_version(subject_id, v) {
                    Ok(p) => Some(p),
                    Err(StoreError::NotFound { .. }) => None,
                    Err(e) => return Err(e),
                },
            };
            Ok((subject, profile))
        })
        .await;
    let (subject, profile) = match found {
        Err(ApiError::NotFound(_)) => return Err(ApiError::invalid("subject_id", format!("no subject {subject_id}"))),
        other => other?,
    };
    let profile = profile.ok_or_else(|| match version {
        None => ApiError::invalid(
            "profile",
            format!("subject {subject_id} has no strength profile yet (POST /v1/subjects/{subject_id}/strength-tuning)"),
        ),
        Some(v) => ApiError::invalid("profile", format!("subject {subject_id} has no profile version {v}")),
    })?;
    let factors: crate::api::dto::TunedGroupFactors = serde_json::from_value(profile.group_factors.clone())
        .map_err(|e| ApiError::Internal(format!("profile {}: stored group factors: {e}", profile.id)))?;
    req.substitute(subject.anthropometry.clone(), Strength { groups: Some(GroupFactors::from(factors)), ..Strength::default() });
    Ok(Some(ProfileUsed { subject_id, profile_id: profile.id, version: profile.version }))
}

/// Puts the stored session's EMG for `trial` in place of `session_id` + `trial`, and
/// says which it used (values below 0, baseline noise down to -0.01, are used as 0).
/// Runs before [`resolve`], which clears `subject_id`.
pub async fn resolve_emg(app: &AppState, req: &mut PredictionRequest) -> Result<Option<EmgSessionUsed>, ApiError> {
    let common = req.common();
    let (Some(subject_id), Some(session_id), Some(trial)) = (common.subject_id, common.session_id, common.trial.clone()) else { return Ok(None) };
    let row = match app.db(move |s| s.get_session(subject_id, session_id)).await {
        Err(ApiError::NotFound(_)) => return Err(ApiError::invalid("session_id", format!("subject {subject_id} has no session {session_id}"))),
        other => other?,
    };
    let stored = row.body.get("emg").and_then(Value::as_object);
    let Some(levels) = stored.and_then(|e| e.get(&trial)).and_then(Value::as_object).filter(|l| !l.is_empty()) else {
        let has: Vec<&str> = stored.map(|e| e.keys().map(String::as_str).collect()).unwrap_or_default();
        return Err(ApiError::invalid("trial", format!("session {session_id} has no EMG for trial {trial:?} (it has EMG for: {})", if has.is_empty() { "none".to_string() } else { has.join(", ") })));
    };
    let (mut emg, mut clamped) = (std::collections::BTreeMap::new(), Vec::new());
    for (channel, v) in levels {
        let x = v.as_f64().ok_or_else(|| ApiError::Internal(format!("session {session_id}: stored emg.{trial}.{channel} is not a number")))?;
        if x < 0.0 {
            clamped.push(channel.clone());
        }
        emg.insert(channel.clone(), x.max(0.0));
    }
    req.substitute_emg(emg);
    Ok(Some(EmgSessionUsed { subject_id, session_id, trial, clamped_to_zero: clamped }))
}

async fn predict_one(app: &AppState, body: Value) -> Result<Prediction, ApiError> {
    let mut req: PredictionRequest = from_value(body)?;
    req.validate()?;
    let session = resolve_emg(app, &mut req).await?;
    let used = resolve(app, &mut req).await?;
    let predict = app.engine.predict;
    let mut out = app.cpu(move |model| predict(model, &req)).await??;
    app.metrics.observe_prediction(&out);
    out.profile_used = used;
    if let (Some(session), Some(emg)) = (session, out.emg.as_mut()) {
        emg.session = Some(session);
    }
    Ok(out)
}

/// Muscle forces for one braking or bracing posture: predict_value's request, or
/// `subject_id` with `"profile": "current"` (or a version number) in place of
/// `subject` and `strength`; then the answer also has
/// `profile_used: {subject_id, profile_id, version}`. With `subject_id`, `session_id`
/// and `trial` (and `emg_use`), the stored session's EMG for that trial is used, and
/// `emg.session` says which.
/// With `?fields=max_activation,muscles.force_N` (the names of a batch's `fields`,
/// comma-separated), only those parts: a PredictionFields.
#[utoipa::path(post, path = "/v1/predictions", tag = "predictions", request_body = PredictionRequest,
    params(("fields" = Option<String>, Query, description = "comma-separated parts of the answer (as a batch's `fields`), e.g. max_activation,muscles.force_N; the answer is then a PredictionFields")),
    responses((status = 200, description = "The prediction (a PredictionFields with `fields`)", body = PredictionAnswer)),
    security(("bearer" = ["read"])))]
pub async fn post(_: ReadAccess, State(app): State<AppState>, Query(q): Query<HashMap<String, String>>, JsonBody(req): JsonBody) -> Result<Json<PredictionAnswer>, ApiError> {
    let fields = fields_query(&q)?;
    let p = predict_one(&app, req).await?;
    Ok(Json(p.answer(fields.as_deref())))
}

/// The refusal of a `fields` that names nothing (batch or query).
const NO_FIELDS: &str = "names no part; name at least one, or leave it out for whole predictions";

/// `?fields=a,b`: the names serde knows for [`Field`], so the error lists them.
fn fields_query(q: &HashMap<String, String>) -> Result<Option<Vec<Field>>, ApiError> {
    let Some(list) = q.get("fields") else { return Ok(None) };
    if list.trim().is_empty() {
        return Err(ApiError::invalid("fields", NO_FIELDS));
    }
    list.split(',')
        .map(|name| serde_json::from_value::<Field>(Value::String(name.trim().to_string())).map_err(|e| ApiError::invalid("fields", e.to_string())))
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

/// Up to 1000 predictions in one call. Always 200 when the envelope is valid: each
/// result carries the status and body the single endpoint would have answered, in
/// request order; a bad item fails only itself. With `fields`, each prediction holds
/// only the parts named. The answer is streamed: results are written in order as they
/// are solved, a few at a time (so a batch needs memory for a few items, not all).
#[utoipa::path(post, path = "/v1/predictions:batch", tag = "predictions", request_body = BatchRequest,
    responses((status = 200, description = "One result per request, in order", body = BatchResponse)),
    security(("bearer" = ["read"])))]
pub async fn batch(_: ReadAccess, State(app): State<AppState>, JsonBody(body): JsonBody) -> Result<Response, ApiError> {
    let BatchRequest { requests, fields } = from_value(body)?;
    if requests.len() > app.limits.batch_max {
        return Err(ApiError::invalid("requests", format!("holds {} requests; at most {} per batch", requests.len(), app.limits.batch_max)));
    }
    if fields.as_ref().is_some_and(Vec::is_empty) {
        return Err(ApiError::invalid("fields", NO_FIELDS));
    }
    // Enough items in flight to keep every solver worker busy while one is written.
    let window = 2 * app.limits.cpu_workers.max(1);
    let (tx, rx) = tokio::sync::mpsc::channel::<Bytes>(window);
    let fields: Option<Arc<[Field]>> = fields.map(Arc::from);
    tokio::spawn(async move {
        let mut todo = requests.into_iter().enumerate().peekable();
        let mut running = std::collections::VecDeque::new();
        let mut out = b"{\"results\":[".to_vec();
        loop {
            while running.len() < window {
                let Some(first) = todo.next() else { break };
                // A run of items without stored data goes to a solver thread as one group; an
                // item with `subject_id` is a group of its own (it reads the store first).
                let mut group = vec![first];
                if !needs_store(&group[0].1) {
                    while group.len() < GROUP && todo.peek().is_some_and(|(_, r)| !needs_store(r)) {
                        group.extend(todo.next());
                    }
                }
                let indices: Vec<usize> = group.iter().map(|(i, _)| *i).collect();
                let (app, fields) = (app.clone(), fields.clone());
                running.push_back((indices, tokio::spawn(async move { batch_group_json(&app, group, fields).await })));
            }
            let Some((indices, next)) = running.pop_front() else { break };
            let items = match next.await {
                Ok(json) => json,
                Err(e) => join_items(indices.iter().map(|&i| item_json(i, Err(ApiError::Internal(format!("batch item: {e}"))), fields.as_deref()))),
            };
            if !out.ends_with(b"[") {
                out.push(b',');
            }
            out.extend_from_slice(&items);
            if tx.send(Bytes::from(std::mem::take(&mut out))).await.is_err() {
                // The client has gone: stop solving for it.
                running.iter().for_each(|(_, h)| h.abort());
                return;
            }
        }
        let _ = tx.send(Bytes::from_static(b"]}")).await;
        crate::util::release_freed_memory();
    });
    // poll_recv keeps answering None once the writer has hung up, however often the
    // server polls after the end (as hyper's compression layer does).
    let mut rx = rx;
    let chunks = futures_util::stream::poll_fn(move |cx| rx.poll_recv(cx).map(|c| c.map(Ok::<_, std::convert::Infallible>)));
    Ok(([(header::CONTENT_TYPE, "application/json")], Body::from_stream(chunks)).into_response())
}

/// Items a solver thread takes at once from a batch. Each hand-off between threads costs
/// wake-ups that left the solver threads idle about half the time with one item per
/// hand-off (measured: the blocking threads used 1.06 of the 2 cores); a group of 8 holds
/// a CPU permit for ~1 ms.
const GROUP: usize = 8;

/// An item that reads the store (a stored subject's dimensions, profile or session).
fn needs_store(body: &Value) -> bool {
    body.get("subject_id").is_some()
}

/// Items' JSON texts joined as array elements.
fn join_items(items: impl Iterator<Item = Vec<u8>>) -> Vec<u8> {
    let mut out = Vec::new();
    for item in items {
        if !out.is_empty() {
            out.push(b',');
        }
        out.extend_from_slice(&item);
    }
    out
}

/// A group of batch items as JSON array elements. Items that name no stored subject are
/// parsed, solved and written on one solver thread, one after the other, so that the
/// async workers only move bytes; an item with `subject_id` (alone in its group) resolves
/// its stored data first, as the single route does. Either way each item is what
/// `POST /v1/predictions` would answer.
async fn batch_group_json(app: &AppState, mut group: Vec<(usize, Value)>, fields: Option<Arc<[Field]>>) -> Vec<u8> {
    if group.len() == 1 && needs_store(&group[0].1) {
        let (i, body) = group.pop().expect("one item");
        let r = predict_one(app, body).await;
        return item_json(i, r, fields.as_deref());
    }
    let indices: Vec<usize> = group.iter().map(|(i, _)| *i).collect();
    let (predict, metrics) = (app.engine.predict, app.metrics.clone());
    let on_solver = {
        let fields = fields.clone();
        app.cpu(move |model| {
            join_items(group.into_iter().map(|(i, body)| {
                let solved = (|| -> Result<Prediction, ApiError> {
                    let req: PredictionRequest = from_value(body)?;
                    req.validate()?;
                    let out = predict(model, &req)?;
                    metrics.observe_prediction(&out);
                    Ok(out)
                })();
                item_json(i, solved, fields.as_deref())
            }))
        })
        .await
    };
    // The pool refused (shutting down) or the group's thread failed: every item says so.
    let each = |e: &ApiError| match e {
        ApiError::Unavailable(why) => ApiError::Unavailable(why.clone()),
        other => ApiError::Internal(format!("{other:?}")),
    };
    on_solver.unwrap_or_else(|e| join_items(indices.iter().map(|&i| item_json(i, Err(each(&e)), fields.as_deref()))))
}

fn item_json(i: usize, r: Result<Prediction, ApiError>, fields: Option<&[Field]>) -> Vec<u8> {
    serde_json::to_vec(&batch_item(i, r, fields)).expect("a batch item serialises")
}

fn batch_item(i: usize, r: Result<Prediction, ApiError>, fields: Option<&[Field]>) -> BatchItem {
    match r {
        Ok(p) => BatchItem { status: 200, body: p.answer(fields).into() },
        Err(e) => {
            if let ApiError::Internal(cause) = &e {
                tracing::error!(%cause, item = i, "internal error in batch item");
            }
            BatchItem { status: e.status().as_u16(), body: BatchBody::Problem(e.problem()) }
        }
    }
}
