use crate::api::dto::{from_value, BatchBody, BatchItem, BatchRequest, BatchResponse, Prediction, PredictionRequest, ProfileSelector, ProfileUsed};
use crate::api::error::ApiError;
use crate::api::extract::{JsonBody, ReadAccess};
use crate::api::state::AppState;
use crate::store::StoreError;
use crate::tasks::request::{GroupFactors, Strength};
use crate::tasks::response::EmgSessionUsed;
use axum::extract::State;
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
#[utoipa::path(post, path = "/v1/predictions", tag = "predictions", request_body = PredictionRequest,
    responses((status = 200, description = "The prediction", body = Prediction)),
    security(("bearer" = ["read"])))]
pub async fn post(_: ReadAccess, State(app): State<AppState>, JsonBody(req): JsonBody) -> Result<Json<Prediction>, ApiError> {
    Ok(Json(predict_one(&app, req).await?))
}

/// Up to 1000 predictions in one call. Always 200 when the envelope is valid: each
/// result carries the status and body the single endpoint would have answered, in
/// request order; a bad item fails only itself.
#[utoipa::path(post, path = "/v1/predictions:batch", tag = "predictions", request_body = BatchRequest,
    responses((status = 200, description = "One result per request, in order", body = BatchResponse)),
    security(("bearer" = ["read"])))]
pub async fn batch(_: ReadAccess, State(app): State<AppState>, JsonBody(body): JsonBody) -> Result<Json<BatchResponse>, ApiError> {
    let BatchRequest { requests } = from_value(body)?;
    if requests.len() > app.limits.batch_max {
        return Err(ApiError::invalid("requests", format!("holds {} requests; at most {} per batch", requests.len(), app.limits.batch_max)));
    }
    let n = requests.len();
    let mut set = tokio::task::JoinSet::new();
    for (i, r) in requests.into_iter().enumerate() {
        let app = app.clone();
        set.spawn(async move { (i, predict_one(&app, r).await) });
    }
    let mut results: Vec<Option<BatchItem>> = (0..n).map(|_| None).collect();
    while let Some(done) = set.join_next().await {
        let (i, r) = done.map_err(|e| ApiError::Internal(format!("batch item: {e}")))?;
        results[i] = Some(match r {
            Ok(p) => BatchItem { status: 200, body: BatchBody::Prediction(Box::new(p)) },
            Err(e) => {
                if let ApiError::Internal(cause) = &e {
                    tracing::error!(%cause, item = i, "internal error in batch item");
                }
                BatchItem { status: e.status().as_u16(), body: BatchBody::Problem(e.problem()) }
            }
        });
    }
    Ok(Json(BatchResponse { results: results.into_iter().map(|r| r.expect("every item joined")).collect() }))
}
