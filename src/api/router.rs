//! The one route table, and the layers every request passes.
//!
//! Scopes (checked by each handler's first extractor, before the body is read):
//! open: /healthz, /readyz, GET /v1/model, / and /web/*, /docs; read: every other GET, /metrics, and the
//! computations that store nothing (predictions, POST /v1/strength-tuning, POST /v1/leg-geometry);
//! write: subject, session and profile changes; admin: POST /v1/tuning-runs and /v1/tokens.

use super::error::ApiError;
use super::metrics;
use super::handlers::{emg_sessions, health, injury, model, predictions, sessions, strength, subjects, tokens, tuning_runs};
use super::state::AppState;
use super::web;
use axum::extract::{DefaultBodyLimit, MatchedPath, Request, State};
use axum::http::header;
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::Router;
use std::time::Instant;
use tower_http::sensitive_headers::SetSensitiveRequestHeadersLayer;
use tower::util::option_layer;
use tower_http::compression::CompressionLayer;
use tower_http::trace::{DefaultOnResponse, TraceLayer};
use tracing::Level;

pub fn app(state: AppState) -> Router {
    let body_limit = state.limits.body_bytes;
    let upload_limit = state.limits.emg_upload_bytes;
    Router::new()
        .route("/healthz", get(health::healthz))
        .route("/readyz", get(health::readyz))
        .route("/metrics", get(health::metrics))
        .route("/v1/model", get(model::get))
        .route("/v1/subjects", post(subjects::create).get(subjects::list))
        .route("/v1/subjects/{subject_id}", get(subjects::get).put(subjects::update).delete(subjects::delete))
        .route("/v1/subjects/{subject_id}/sessions", post(sessions::create).get(sessions::list))
        .route("/v1/subjects/{subject_id}/sessions/{session_id}", get(sessions::get))
        // Raw recordings in base64: this route alone takes bodies up to `emg_upload_bytes`
        // (the route's limit replaces the router-wide one below).
        .route("/v1/subjects/{subject_id}/emg-sessions", post(emg_sessions::create).layer(DefaultBodyLimit::max(upload_limit)))
        .route("/v1/subjects/{subject_id}/strength-tuning", post(strength::tune_subject))
        .route("/v1/subjects/{subject_id}/strength-profiles", get(strength::list))
        .route("/v1/subjects/{subject_id}/strength-profiles/current", get(strength::current))
        .route("/v1/subjects/{subject_id}/strength-profiles/{version}", get(strength::version))
        .route("/v1/strength-tuning", post(strength::tune_inline))
        .route("/v1/tuning-runs", post(tuning_runs::create))
        .route("/v1/tuning-runs/{run_id}", get(tuning_runs::get))
        .route("/v1/predictions", post(predictions::post))
        .route("/v1/predictions:batch", post(predictions::batch))
        .route("/v1/injury-risk", post(injury::post))
        .route("/v1/tokens", get(tokens::list).post(tokens::create))
        .route("/v1/tokens/{token_id}", axum::routing::delete(tokens::revoke))
        .route("/v1/leg-geometry", post(web::geometry::post))
        // The results page and the API reference (open, offline: src/api/web).
        .route("/", get(web::index))
        .route("/web/{file}", get(web::web_file))
        .route("/web/validation/{file}", get(web::validation_figure))
        .route("/docs", get(web::docs_index))
        .route("/docs/", get(web::docs_index))
        .route("/docs/{*file}", get(web::docs_file))
        .fallback(not_found)
        .method_not_allowed_fallback(method_not_allowed)
        .layer(DefaultBodyLimit::max(body_limit))
        .layer(middleware::from_fn_with_state(state.clone(), timeout))
        .layer(middleware::from_fn_with_state(state.clone(), track))
        // gzip when the client accepts it (tower-http's default predicate: bodies of 32
        // bytes or more, not images, gRPC or event streams; JSON and problem+json included).
        .layer(CompressionLayer::new())
        // Inside the request id (below), so preflight answers carry one too.
        .layer(option_layer(state.cors.layer()))
        // Spans carry method, URI, version and the request id only (no other headers).
        .layer(
            TraceLayer::new_for_http()
                .make_span_with(|req: &Request| {
                    let id = req.headers().get(&web::REQUEST_ID).and_then(|v| v.to_str().ok()).unwrap_or("");
                    tracing::info_span!("request", method = %req.method(), uri = %req.uri(), version = ?req.version(), request_id = %id)
                })
                .on_response(DefaultOnResponse::new().level(Level::INFO)),
        )
        .layer(middleware::from_fn(web::request_id))
        // Marks Authorization as sensitive so no layer prints it (tokens stay out of logs).
        .layer(SetSensitiveRequestHeadersLayer::new([header::AUTHORIZATION]))
        .with_state(state)
}

async fn not_found() -> ApiError {
    ApiError::NotFound("no such resource".into())
}

async fn method_not_allowed() -> ApiError {
    ApiError::MethodNotAllowed
}

/// The per-request time limit.
async fn timeout(State(app): State<AppState>, req: Request, next: Next) -> Response {
    match tokio::time::timeout(app.limits.request_timeout, next.run(req)).await {
        Ok(r) => r,
        Err(_) => ApiError::Timeout.into_response(),
    }
}

/// Request count and latency by route template and status.
async fn track(State(app): State<AppState>, req: Request, next: Next) -> Response {
    // Bounded labels: a standard method or `other`, the route template or `(unmatched)`.
    let route = req.extensions().get::<MatchedPath>().map_or(metrics::UNMATCHED.to_string(), |m| m.as_str().to_string());
    let method = metrics::method_label(req.method());
    let start = Instant::now();
    let resp = {
        let _in_flight = app.metrics.request_in_flight();
        next.run(req).await
    };
    app.metrics.observe_request(method, &route, resp.status().as_u16(), start.elapsed().as_secs_f64());
    resp
}
