//! `POST /v1/subjects/{id}/emg-sessions`: a session uploaded as raw EMG recordings.
//!
//! The body carries the manifest (docs/emg.md), every raw file in base64 and the
//! trials' pedal loads and postures. The files are decoded, read and processed with
//! `emg::process_session` on the CPU pool; the result becomes an ordinary session
//! (validated and stored by the sessions endpoint's own code, so tuning and the
//! nightly re-tune use it unchanged), with the processed session (sources with the
//! SHA-256 of every raw file) kept beside it as `emg_processing`. Any fault is a 422
//! naming `files.<name>`, `manifest...` or `trials...`, and nothing is stored.

use super::path_id;
use super::sessions::{idempotency, store_session};
use crate::api::dto::{from_value, EmgMaxDto, EmgUploadInput, MvcForces, Session, SessionInput};
use crate::api::error::ApiError;
use crate::api::extract::{UploadJsonBody, WriteAccess};
use crate::api::state::AppState;
use crate::emg::{self, io, EmgError, Manifest, ProcessedSession};
use crate::input::FieldError;
use axum::extract::{Path, State};
use axum::http::HeaderMap;
use axum::response::Response;
use base64::Engine as _;
use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};

/// The channels strength tuning compares (Appendix D); `emg_max` holds these.
pub const TUNING_CHANNELS: [&str; 8] = crate::study::Channel::APPENDIX_D_NAMES;


/// Processes raw EMG recordings (C3D or CSV) into a session and stores it with its
/// provenance. The manifest must record all six MVC tests (a session needs every
/// MVC force); each condition it records needs its entry in `trials`. The body may be
/// up to 64 MiB (other routes: 2 MiB). `Idempotency-Key` works as for sessions.
#[utoipa::path(post, path = "/v1/subjects/{subject_id}/emg-sessions", tag = "sessions", operation_id = "create_from_emg", request_body = EmgUploadInput,
    params(("subject_id" = i64, Path),
           ("Idempotency-Key" = Option<String>, Header, pattern = "^[!-~]{1,255}$", description = "1..255 visible ASCII characters; makes retries safe")),
    responses((status = 201, description = "Processed and stored (or replayed); Location names the session", body = Session),
              (status = 413, description = "Body over 64 MiB", body = crate::api::dto::Problem, content_type = "application/problem+json"),
              (status = 422, description = "A bad field, file or recording (`field`: `files.<name>`, `manifest...` or `trials...`); nothing stored", body = crate::api::dto::Problem, content_type = "application/problem+json")),
    security(("bearer" = ["write"])))]
pub async fn create(
    _: WriteAccess,
    State(app): State<AppState>,
    Path(id): Path<String>,
    headers: HeaderMap,
    UploadJsonBody(body): UploadJsonBody,
) -> Result<Response, ApiError> {
    let subject_id = path_id(&id, "subject")?;
    let key = idempotency(&headers, format!("POST /v1/subjects/{subject_id}/emg-sessions"), &body)?;
    let upload: EmgUploadInput = from_value(body)?;
    // A missing subject is 404 before any processing.
    app.db(move |s| s.get_subject(subject_id)).await?;
    let (input, processing) = app.cpu(move |_| session_from_upload(upload)).await??;
    store_session(&app, subject_id, input, Some(processing), key).await
}

/// Decodes, reads and processes the upload; returns the session to store and the processed session JSON.
pub fn session_from_upload(upload: EmgUploadInput) -> Result<(SessionInput, Value), ApiError> {
    let EmgUploadInput { manifest, files, trials } = upload;
    let manifest: Manifest = manifest.into();
    // Names, channels and duplicates first, before any file is decoded.
    manifest.validate().map_err(|p| emg_error(&manifest, manifest_problem(p)))?;
    let listed: BTreeSet<&str> = manifest.recordings.iter().map(|r| r.file.as_str()).collect();
    if let Some(extra) = files.keys().find(|f| !listed.contains(f.as_str())) {
        return Err(ApiError::invalid(format!("files.{extra}"), "is not a file of manifest.recordings"));
    }
    // validate() refused a file named twice, so each file is decoded, read and
    // processed once; the session's samples stay within emg::MAX_SESSION_SAMPLES.
    let mut decoded: BTreeMap<&str, emg::Recording> = BTreeMap::new();
    let mut total = 0usize;
    for name in &listed {
        let text = files.get(*name).ok_or_else(|| ApiError::invalid(format!("files.{name}"), "is missing: manifest.recordings lists it"))?;
        let bytes = base64::engine::general_purpose::STANDARD
            .decode(text.as_bytes())
            .map_err(|e| ApiError::invalid(format!("files.{name}"), format!("is not valid base64: {e}")))?;
        let rec = io::read_recording_bytes(name, &bytes).map_err(|e| {
            let reason = match e {
                io::ReadError::C3d(msg) if name.to_ascii_lowercase().ends_with(".c3d") => format!("not a readable C3D file: {msg}"),
                io::ReadError::C3d(msg) => msg,
                io::ReadError::Csv { line, msg } => format!("CSV line {line}: {msg}"),
            };
            ApiError::invalid(format!("files.{name}"), reason)
        })?;
        debug_assert_eq!(rec.sha256, io::sha256_hex(&bytes));
        total = emg::add_to_session_budget(total, &rec).map_err(|e| emg_error(&manifest, e))?;
        decoded.insert(name, rec);
    }
    // Borrowed, not copied: one copy of the samples in memory.
    let recordings: Vec<&emg::Recording> = manifest.recordings.iter().map(|r| &decoded[r.file.as_str()]).collect();
    let processed = emg::process_session_refs("manifest", &manifest, &recordings).map_err(|e| emg_error(&manifest, e))?;
    let input = session_input(&manifest, &processed, trials)?;
    let processing = serde_json::to_value(&processed).map_err(|e| ApiError::Internal(format!("processed session: {e}")))?;
    Ok((input, processing))
}

/// The session: MVC forces from the MVC tests, EMG per test (12 channels), `emg_max`
/// for the tuning channels from `channel_max`, the upload's trials, the manifest's date.
fn session_input(manifest: &Manifest, p: &ProcessedSession, trials: Vec<crate::api::dto::TrialDto>) -> Result<SessionInput, ApiError> {
    let force = |test: &str| p.trials.iter().find(|t| t.test.as_str() == test).map(|t| t.force_n);
    let missing: Vec<&str> = crate::study::MvcTest::ALL.iter().map(|m| m.as_str()).filter(|t| force(t).is_none()).collect();
    if !missing.is_empty() {
        return Err(ApiError::invalid(
            "manifest.recordings",
            format!("records no {}: a session needs the force of all six MVC tests", missing.join(", ")),
        ));
    }
    let f = |t: &str| force(t).expect("checked");
    let mvc = MvcForces {
        knee_extension: f("knee_extension"),
        knee_flexion: f("knee_flexion"),
        hip_extension: f("hip_extension"),
        hip_flexion: f("hip_flexion"),
        hip_abduction: f("hip_abduction"),
        hip_adduction: f("hip_adduction"),
    };
    for t in p.trials.iter().filter(|t| !t.test.is_mvc()) {
        if !trials.iter().any(|x| x.test == t.test.as_str()) {
            return Err(ApiError::invalid("trials", format!("has no entry for {}, which the manifest records: give its pedal and posture", t.test)));
        }
    }
    let emg = p.trials.iter().map(|t| (t.test.as_str().to_string(), t.activation.iter().map(|(m, &a)| (m.as_str().to_string(), a)).collect())).collect();
    let emg_max = p
        .channel_max
        .iter()
        .filter(|(m, _)| TUNING_CHANNELS.contains(&m.as_str()))
        .map(|(m, c)| (m.as_str().to_string(), EmgMaxDto { test: c.test.as_str().to_string(), activation: c.activation }))
        .collect();
    let input = SessionInput { session_date: Some(manifest.session_date.clone()), mvc_forces_N: mvc, trials, emg, emg_max };
    // The date comes from the manifest: name it there.
    input.validate().map_err(|e| match e.field.as_str() {
        "session_date" => ApiError::Invalid(FieldError::new("manifest.session_date", e.reason)),
        _ => ApiError::Invalid(e),
    })?;
    Ok(input)
}

fn manifest_problem(p: emg::manifest::ManifestProblem) -> EmgError {
    use emg::manifest::ManifestProblem as P;
    match p {
        P::General(msg) => EmgError::Manifest { file: "manifest".into(), msg },
        P::UnknownTest { file, test } => EmgError::UnknownTest { file, test },
        P::Duplicate { file, other, test, repetition } => EmgError::Duplicate { file, other, test, repetition },
        P::DuplicateFile { file, index, first } => EmgError::DuplicateFile { file, index, first },
    }
}

/// An EMG error as a 422 naming the field: the file (`files.<name>`) for what a
/// recording shows, the manifest entry for names and mappings.
fn emg_error(manifest: &Manifest, e: EmgError) -> ApiError {
    let entry = |file: &str| manifest.recordings.iter().position(|r| r.file == file);
    let field = match &e {
        EmgError::Manifest { msg, .. } => {
            if msg.contains("session_date") {
                "manifest.session_date".to_string()
            } else if msg.contains("channel") {
                "manifest.channels".to_string()
            } else {
                "manifest".to_string()
            }
        }
        EmgError::UnknownTest { file, .. } => entry(file).map_or("manifest.recordings".into(), |i| format!("manifest.recordings[{i}].test")),
        EmgError::Duplicate { file, .. } => entry(file).map_or("manifest.recordings".into(), |i| format!("manifest.recordings[{i}]")),
        EmgError::DuplicateFile { index, .. } => format!("manifest.recordings[{index}].file"),
        EmgError::ZeroChannel { label, .. } => format!("manifest.channels.{label}"),
        EmgError::Io { file, .. }
        | EmgError::Budget { file, .. }
        | EmgError::C3d { file, .. }
        | EmgError::Csv { file, .. }
        | EmgError::RateTooLow { file, .. }
        | EmgError::MissingChannel { file, .. }
        | EmgError::AmbiguousChannel { file, .. }
        | EmgError::NonFinite { file, .. }
        | EmgError::Flat { file, .. }
        | EmgError::Clipped { file, .. }
        | EmgError::EmgUnit { file, .. }
        | EmgError::ImplausibleForce { file, .. }
        | EmgError::TooShort { file, .. }
        | EmgError::NoHold { file, .. }
        | EmgError::NoForce { file, .. } => format!("files.{file}"),
    };
    // The messages begin with the file name (or "manifest: "); the field says which.
    let reason = e.to_string();
    ApiError::invalid(field, reason)
}
