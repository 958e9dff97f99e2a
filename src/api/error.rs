//! The service's one error type and its RFC 9457 problem+json form.
//!
//! Every refusal goes through [`ApiError::into_response`]: the status is chosen
//! in one `match`, the body names the field at fault where there is one, and an
//! internal cause is logged (never sent).

use crate::input::FieldError;
use crate::store::StoreError;
use axum::http::{header, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use super::dto::{FieldProblem, Problem};

pub const PROBLEM_JSON: &str = "application/problem+json";

#[derive(Debug)]
pub enum ApiError {
    /// The body is not JSON at all (syntax, encoding, number out of range): 400.
    MalformedJson(String),
    /// A field is missing, of the wrong type or out of range: 422, naming it.
    Invalid(FieldError),
    UnsupportedMediaType,
    PayloadTooLarge { limit_bytes: usize },
    Unauthorized(&'static str),
    Forbidden { needed: &'static str, have: &'static str },
    NotFound(String),
    MethodNotAllowed,
    /// The same Idempotency-Key with a different body: 422.
    IdempotencyMismatch(String),
    Conflict(String),
    Timeout,
    Unavailable(String),
    /// Logged with its cause; the client sees only "internal error".
    Internal(String),
}

impl From<FieldError> for ApiError {
    fn from(e: FieldError) -> ApiError {
        ApiError::Invalid(e)
    }
}

impl From<StoreError> for ApiError {
    fn from(e: StoreError) -> ApiError {
        match e {
            StoreError::NotFound { .. } => ApiError::NotFound(e.to_string()),
            StoreError::IdempotencyMismatch { .. } => ApiError::IdempotencyMismatch(e.to_string()),
            StoreError::Conflict(m) => ApiError::Conflict(m),
            // The cause is logged, not sent: it may name the database host.
            StoreError::Unavailable(cause) => {
                tracing::warn!(%cause, "database unavailable");
                ApiError::Unavailable("the database is not reachable; retry later".into())
            }
            StoreError::Other(m) => ApiError::Internal(m),
        }
    }
}

impl ApiError {
    pub fn invalid(field: impl Into<String>, reason: impl Into<String>) -> ApiError {
        ApiError::Invalid(FieldError::new(field, reason))
    }

    pub fn status(&self) -> StatusCode {
        match self {
            ApiError::MalformedJson(_) => StatusCode::BAD_REQUEST,
            ApiError::Invalid(_) | ApiError::IdempotencyMismatch(_) => StatusCode::UNPROCESSABLE_ENTITY,
            ApiError::UnsupportedMediaType => StatusCode::UNSUPPORTED_MEDIA_TYPE,
            ApiError::PayloadTooLarge { .. } => StatusCode::PAYLOAD_TOO_LARGE,
            ApiError::Unauthorized(_) => StatusCode::UNAUTHORIZED,
            ApiError::Forbidden { .. } => StatusCode::FORBIDDEN,
            ApiError::NotFound(_) => StatusCode::NOT_FOUND,
            ApiError::MethodNotAllowed => StatusCode::METHOD_NOT_ALLOWED,
            ApiError::Conflict(_) => StatusCode::CONFLICT,
            ApiError::Timeout | ApiError::Unavailable(_) => StatusCode::SERVICE_UNAVAILABLE,
            ApiError::Internal(_) => StatusCode::INTERNAL_SERVER_ERROR,
        }
    }

    /// The problem document (RFC 9457). `type` is a relative URI: `/problems/<slug>`.
    pub fn problem(&self) -> Problem {
        let status = self.status();
        let (slug, title, detail) = match self {
            ApiError::MalformedJson(m) => ("malformed-json", "Malformed JSON", m.clone()),
            ApiError::Invalid(e) => ("invalid-field", "Invalid field", format!("{}: {}", e.field, e.reason)),
            ApiError::UnsupportedMediaType => {
                ("unsupported-media-type", "Unsupported media type", "the body must be JSON (Content-Type: application/json)".into())
            }
            ApiError::PayloadTooLarge { limit_bytes } => {
                ("payload-too-large", "Payload too large", format!("the body exceeds the limit of {limit_bytes} bytes"))
            }
            ApiError::Unauthorized(m) => ("unauthorized", "Unauthorized", (*m).to_string()),
            ApiError::Forbidden { needed, have } => {
                ("forbidden", "Forbidden", format!("this request needs the {needed} scope; the token has {have}"))
            }
            ApiError::NotFound(m) => ("not-found", "Not found", m.clone()),
            ApiError::MethodNotAllowed => ("method-not-allowed", "Method not allowed", "this resource does not support that method".into()),
            ApiError::IdempotencyMismatch(m) => ("idempotency-key-reused", "Idempotency-Key reused", m.clone()),
            ApiError::Conflict(m) => ("conflict", "Conflict", m.clone()),
            ApiError::Timeout => ("timeout", "Request timed out", "the request took longer than the server's time limit".into()),
            ApiError::Unavailable(m) => ("unavailable", "Service unavailable", m.clone()),
            ApiError::Internal(_) => ("internal", "Internal error", "the server failed; the cause is in its log".into()),
        };
        let (field, reason) = match self {
            ApiError::Invalid(e) => (Some(e.field.clone()), e.reason.clone()),
            ApiError::IdempotencyMismatch(_) => (Some("Idempotency-Key".to_string()), "already used with a different request body".to_string()),
            _ => (None, String::new()),
        };
        Problem {
            type_: format!("/problems/{slug}"),
            title: title.into(),
            status: status.as_u16(),
            detail,
            errors: field.clone().map(|field| vec![FieldProblem { field, reason }]),
            field,
        }
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        if let ApiError::Internal(cause) = &self {
            tracing::error!(%cause, "internal error");
        }
        let status = self.status();
        let body = serde_json::to_string(&self.problem()).expect("a problem serialises");
        let mut resp = (status, body).into_response();
        resp.headers_mut().insert(header::CONTENT_TYPE, HeaderValue::from_static(PROBLEM_JSON));
        if status == StatusCode::UNAUTHORIZED {
            resp.headers_mut().insert(header::WWW_AUTHENTICATE, HeaderValue::from_static("Bearer"));
        }
        resp
    }
}
