use crate::api::dto::{BatchRequest, BatchResponse, Prediction, PredictionRequest};
use crate::api::error::ApiError;
use crate::api::extract::{JsonBody, ReadAccess};
use crate::api::state::AppState;
use crate::store::StoreError;
use axum::extract::State;
use axum::Json;
use serde_json::{json, Value};

/// Replaces `subject_id` + `profile` by the stored anthropometry (`subject`) and the
/// profile's factors (`strength.groups`); adds `profile_used` to say which. A request
/// without `subject_id` passes unchanged.
pub async fn resolve(app: &AppState, mut req: Value) -> Result<(Value, Option<Value>), ApiError> {
    let Some(obj) = req.as_object_mut() else {
        return Err(ApiError::invalid("(body)", "must be an object"));
    };
    let Some(sid) = obj.remove("subject_id") else {
        if obj.contains_key("profile") {
            return Err(ApiError::invalid("profile", "is only meaningful with subject_id"));
        }
        return Ok((req, None));
    };
    let subject_id = sid.as_i64().filter(|&i| i > 0).ok_or_else(|| ApiError::invalid("subject_id", "must be a positive integer"))?;
    for k in ["subject", "strength"] {
        if obj.contains_key(k) {
            return Err(ApiError::invalid(k, "give either subject_id with profile, or subject and strength inline"));
        }
    }
    let version = match obj.remove("profile") {
        Some(Value::String(s)) if s == "current" => None,
        Some(v) if v.as_i64().is_some_and(|n| n > 0) => v.as_i64(),
        Some(_) => return Err(ApiError::invalid("profile", "must be \"current\" or a profile version number")),
        None => return Err(ApiError::invalid("profile", "is required with subject_id (\"current\" or a version number)")),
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
    let a = &subject.anthropometry;
    obj.insert(
        "subject".into(),
        json!({"mass_kg": a.mass_kg, "stature_cm": a.stature_cm, "hip_to_hip_cm": a.hip_to_hip_cm, "femur_cm": a.femur_cm, "leg_cm": a.leg_cm}),
    );
    obj.insert("strength".into(), json!({"groups": profile.group_factors}));
    let used = json!({"subject_id": subject_id, "profile_id": profile.id, "version": profile.version});
    Ok((req, Some(used)))
}

async fn predict_one(app: &AppState, req: Value) -> Result<Value, ApiError> {
    let (req, used) = resolve(app, req).await?;
    let predict = app.engine.predict;
    let mut out = app.cpu(move |model| predict(model, &req)).await??;
    app.metrics.observe_prediction(&out);
    if let (Some(used), Some(o)) = (used, out.as_object_mut()) {
        o.insert("profile_used".into(), used);
    }
    Ok(out)
}

/// Muscle forces for one braking or bracing posture: predict_value's request, or
/// `subject_id` with `"profile": "current"` (or a version number) in place of
/// `subject` and `strength`; then the answer also has
/// `profile_used: {subject_id, profile_id, version}`.
#[utoipa::path(post, path = "/v1/predictions", tag = "predictions", request_body = PredictionRequest,
    responses((status = 200, description = "The prediction", body = Prediction)),
    security(("bearer" = ["read"])))]
pub async fn post(_: ReadAccess, State(app): State<AppState>, JsonBody(req): JsonBody) -> Result<Json<Value>, ApiError> {
    Ok(Json(predict_one(&app, req).await?))
}

/// Up to 1000 predictions in one call. Always 200 when the envelope is valid: each
/// result carries the status and body the single endpoint would have answered, in
/// request order; a bad item fails only itself.
#[utoipa::path(post, path = "/v1/predictions:batch", tag = "predictions", request_body = BatchRequest,
    responses((status = 200, description = "One result per request, in order", body = BatchResponse)),
    security(("bearer" = ["read"])))]
pub async fn batch(_: ReadAccess, State(app): State<AppState>, JsonBody(body): JsonBody) -> Result<Json<Value>, ApiError> {
    let obj = body.as_object().ok_or_else(|| ApiError::invalid("(body)", "must be an object {\"requests\": [...]}"))?;
    if let Some(k) = obj.keys().find(|k| *k != "requests") {
        return Err(ApiError::invalid(k.clone(), "unknown field (expected requests)"));
    }
    let requests = obj
        .get("requests")
        .ok_or_else(|| ApiError::invalid("requests", "is required"))?
        .as_array()
        .ok_or_else(|| ApiError::invalid("requests", "must be an array"))?;
    if requests.len() > app.limits.batch_max {
        return Err(ApiError::invalid("requests", format!("holds {} requests; at most {} per batch", requests.len(), app.limits.batch_max)));
    }
    let mut set = tokio::task::JoinSet::new();
    for (i, r) in requests.iter().cloned().enumerate() {
        let app = app.clone();
        set.spawn(async move { (i, predict_one(&app, r).await) });
    }
    let mut results = vec![Value::Null; requests.len()];
    while let Some(done) = set.join_next().await {
        let (i, r) = done.map_err(|e| ApiError::Internal(format!("batch item: {e}")))?;
        results[i] = match r {
            Ok(p) => json!({"status": 200, "body": p}),
            Err(e) => {
                let problem = e.problem();
                if let ApiError::Internal(cause) = &e {
                    tracing::error!(%cause, item = i, "internal error in batch item");
                }
                json!({"status": e.status().as_u16(), "body": problem})
            }
        };
    }
    Ok(Json(json!({"results": results})))
}
