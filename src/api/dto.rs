//! Wire types of API v1 that belong to the service alone (problems, stored
//! subjects, sessions, profiles, runs, the model). The computations' own types
//! (prediction requests and responses, anthropometry, pedal, posture) are the
//! domain types of `tasks`, re-exported here: one definition each. Units are in
//! the field names (`_kg`, `_cm`, `_N`, `_Nm`, `_deg`); request types refuse
//! unknown fields.

use super::error::ApiError;
use crate::input::{check_range, FieldError};
use crate::store::{NewSubject, ProfileRow, RunRow, SessionRow, SubjectRow};
use crate::subjects::{EmgChannel, TestName, EMG_MIN};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use std::collections::{BTreeMap, BTreeSet};
use utoipa::ToSchema;

pub use crate::subjects::MvcForces;
pub use crate::tasks::conventions::{Pedal, SeedPosture};
pub use crate::tasks::request::{Anthropometry, ProfileSelector, PredictionRequest};
pub use crate::tasks::response::{Field, Prediction, PredictionFields, ProfileUsed};

/// Deserialises `value` into `T`; a mismatch names the field (`trials[2].pedal.force_x_N`).
pub fn from_value<T: DeserializeOwned>(value: Value) -> Result<T, ApiError> {
    crate::input::from_value(value).map_err(ApiError::Invalid)
}

fn finite(field: &str, x: f64) -> Result<(), FieldError> {
    check_range(field, x, (f64::MIN, f64::MAX), "")
}

// ---------------------------------------------------------------------------
// Problems
// ---------------------------------------------------------------------------

/// RFC 9457 problem details (`application/problem+json`).
#[derive(Clone, Debug, Serialize, Deserialize, ToSchema)]
pub struct Problem {
    /// Relative URI of the problem type, `/problems/<slug>`.
    #[serde(rename = "type")]
    pub type_: String,
    pub title: String,
    /// The HTTP status code.
    pub status: u16,
    pub detail: String,
    /// The field at fault (a path such as `trials[0].pedal.force_x_N`), for validation problems.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub field: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub errors: Option<Vec<FieldProblem>>,
}

#[derive(Clone, Debug, Serialize, Deserialize, ToSchema)]
pub struct FieldProblem {
    pub field: String,
    pub reason: String,
}

// ---------------------------------------------------------------------------
// Subjects
// ---------------------------------------------------------------------------

/// A subject to create, or the full replacement in an update.
#[derive(Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct SubjectInput {
    #[serde(default)]
    pub name: Option<String>,
    #[serde(default)]
    pub label: Option<String>,
    pub anthropometry: Anthropometry,
}

impl SubjectInput {
    pub fn validate(&self) -> Result<NewSubject, FieldError> {
        for (k, v) in [("name", &self.name), ("label", &self.label)] {
            if v.as_ref().is_some_and(|s| s.len() > 200) {
                return Err(FieldError::new(k, "must be at most 200 bytes"));
            }
        }
        self.anthropometry.validate("anthropometry")?;
        Ok(NewSubject { name: self.name.clone(), label: self.label.clone(), anthropometry: self.anthropometry.clone() })
    }
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct Subject {
    pub id: i64,
    pub name: Option<String>,
    pub label: Option<String>,
    pub anthropometry: Anthropometry,
    /// UTC, RFC 3339.
    pub created_at: String,
    pub updated_at: String,
}

impl From<&SubjectRow> for Subject {
    fn from(r: &SubjectRow) -> Self {
        Subject {
            id: r.id,
            name: r.name.clone(),
            label: r.label.clone(),
            anthropometry: r.anthropometry.clone(),
            created_at: r.created_at.clone(),
            updated_at: r.updated_at.clone(),
        }
    }
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct SubjectPage {
    pub subjects: Vec<Subject>,
    /// Pass as `cursor` for the next page; null on the last page.
    pub next_cursor: Option<String>,
}

// ---------------------------------------------------------------------------
// Sessions
// ---------------------------------------------------------------------------

/// One braking/bracing trial of a session.
#[derive(Clone, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct TrialDto {
    /// A condition name: `{one_foot_braking,two_foot_bracing}_{max,half}_{120,105,90}`.
    #[schema(example = "one_foot_braking_max_90", pattern = "^(one_foot_braking|two_foot_bracing)_(max|half)_(120|105|90)$")]
    pub test: String,
    pub pedal: Pedal,
    pub posture: SeedPosture,
}

/// Where a channel's maximum EMG was recorded, and the measured activation there (0..1].
#[derive(Clone, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct EmgMaxDto {
    /// A test name: an MVC test or a condition.
    #[schema(
        example = "knee_extension",
        pattern = "^(knee_extension|knee_flexion|hip_extension|hip_flexion|hip_abduction|hip_adduction|(one_foot_braking|two_foot_bracing)_(max|half)_(120|105|90))$"
    )]
    pub test: String,
    #[schema(example = 1.0, exclusive_minimum = 0.0, maximum = 1.0)]
    pub activation: f64,
}

/// A measurement session: MVC forces, trials, EMG per trial, and each channel's maximum.
#[derive(Clone, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct SessionInput {
    /// Calendar date, `YYYY-MM-DD`.
    #[serde(default)]
    #[schema(example = "2026-01-31", format = Date, pattern = "^[0-9]{4}-[0-9]{2}-[0-9]{2}$")]
    pub session_date: Option<String>,
    pub mvc_forces_N: MvcForces,
    #[schema(min_items = 1)]
    pub trials: Vec<TrialDto>,
    /// Per test name (a trial's or an MVC test), per EMG channel (MG, LG, SOL, TA, RF,
    /// VL, VM, AL, BFLH, BFSH, GMED, GMAX): activation as a fraction of the channel's
    /// maximum, -0.01..1.
    #[serde(default)]
    pub emg: BTreeMap<String, BTreeMap<String, f64>>,
    /// Per EMG channel: the trial with its maximum EMG (tuning needs the channels of Appendix D).
    pub emg_max: BTreeMap<String, EmgMaxDto>,
}

fn channel(name: &str, field: &str) -> Result<EmgChannel, FieldError> {
    EmgChannel::ALL.into_iter().find(|c| c.as_str() == name).ok_or_else(|| {
        FieldError::new(field, format!("unknown EMG channel (expected one of {})", EmgChannel::ALL.map(|c| c.as_str()).join(", ")))
    })
}

fn test_name(name: &str, field: &str) -> Result<TestName, FieldError> {
    name.parse::<TestName>().map_err(|_| FieldError::new(field, format!("unknown test name {name:?}")))
}

/// `YYYY-MM-DD` with a real month and day.
pub fn valid_date(s: &str) -> bool {
    let b = s.as_bytes();
    if b.len() != 10 || b[4] != b'-' || b[7] != b'-' {
        return false;
    }
    let num = |r: std::ops::Range<usize>| s[r].parse::<u32>().ok().filter(|_| b[0..4].iter().chain(&b[5..7]).chain(&b[8..10]).all(u8::is_ascii_digit));
    let (Some(y), Some(m), Some(d)) = (num(0..4), num(5..7), num(8..10)) else { return false };
    let leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    let days = match m {
        1 | 3 | 5 | 7 | 8 | 10 | 12 => 31,
        4 | 6 | 9 | 11 => 30,
        2 if leap => 29,
        2 => 28,
        _ => return false,
    };
    (1..=days).contains(&d)
}

impl SessionInput {
    /// Checks what the types cannot: finite, in-range numbers and known names.
    pub fn validate(&self) -> Result<(), FieldError> {
        if let Some(d) = &self.session_date {
            if !valid_date(d) {
                return Err(FieldError::new("session_date", format!("must be a date YYYY-MM-DD, got {d:?}")));
            }
        }
        self.mvc_forces_N.validate("mvc_forces_N")?;
        if self.trials.is_empty() {
            return Err(FieldError::new("trials", "must hold at least one trial"));
        }
        let mut seen = BTreeSet::new();
        for (i, t) in self.trials.iter().enumerate() {
            let p = format!("trials[{i}]");
            let name = test_name(&t.test, &format!("{p}.test"))?;
            if name.condition().is_none() {
                return Err(FieldError::new(format!("{p}.test"), "must be a braking/bracing condition, not an MVC test"));
            }
            if !seen.insert(t.test.as_str()) {
                return Err(FieldError::new(format!("{p}.test"), format!("duplicate trial {:?}", t.test)));
            }
            t.pedal.validate(&format!("{p}.pedal"))?;
            t.posture.validate(&format!("{p}.posture"))?;
        }
        for (test, levels) in &self.emg {
            let p = format!("emg.{test}");
            let name = test_name(test, &p)?;
            if name.condition().is_some() && !seen.contains(test.as_str()) {
                return Err(FieldError::new(p, "names no trial of this session"));
            }
            for (ch, &x) in levels {
                let f = format!("{p}.{ch}");
                channel(ch, &f)?;
                finite(&f, x)?;
                if !(EMG_MIN..=1.0).contains(&x) {
                    return Err(FieldError::new(f, format!("must be a fraction of the maximum within {EMG_MIN}..1, got {x}")));
                }
            }
        }
        for (ch, e) in &self.emg_max {
            let p = format!("emg_max.{ch}");
            channel(ch, &p)?;
            test_name(&e.test, &format!("{p}.test"))?;
            let f = format!("{p}.activation");
            finite(&f, e.activation)?;
            if !(e.activation > 0.0 && e.activation <= 1.0) {
                return Err(FieldError::new(f, format!("must be within (0, 1], got {}", e.activation)));
            }
        }
        Ok(())
    }

    /// The stored form: everything but the date (kept in its own column).
    pub fn body(&self) -> Value {
        let mut v = serde_json::to_value(self).expect("plain data");
        v.as_object_mut().expect("object").remove("session_date");
        v
    }
}

#[derive(Serialize, Deserialize, ToSchema)]
#[allow(non_snake_case)]
pub struct Session {
    pub id: i64,
    pub subject_id: i64,
    pub session_date: Option<String>,
    pub created_at: String,
    pub mvc_forces_N: MvcForces,
    pub trials: Vec<TrialDto>,
    pub emg: BTreeMap<String, BTreeMap<String, f64>>,
    pub emg_max: BTreeMap<String, EmgMaxDto>,
    /// Present on sessions uploaded as raw EMG (`POST .../emg-sessions`): the processed
    /// session they were built from, with the SHA-256 of every raw file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub emg_processing: Option<EmgProcessing>,
}

pub fn session_json(r: &SessionRow) -> Value {
    let mut v = json!({"id": r.id, "subject_id": r.subject_id, "session_date": r.session_date, "created_at": r.created_at});
    if let Some(body) = r.body.as_object() {
        for (k, x) in body {
            v[k] = x.clone();
        }
    }
    if let Some(p) = &r.emg_processing {
        v["emg_processing"] = p.clone();
    }
    v
}

// ---------------------------------------------------------------------------
// EMG uploads (documented here; processed by emg::process_session)
// ---------------------------------------------------------------------------

/// One recording of an EMG manifest.
#[derive(Clone, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct EmgRecordingDto {
    /// The file's name: a key of the upload's `files`; `.csv` or `.c3d` (any case).
    #[schema(example = "mvc_knee_ext_1.csv")]
    pub file: String,
    /// An MVC test or a condition name.
    #[schema(
        example = "knee_extension",
        pattern = "^(knee_extension|knee_flexion|hip_extension|hip_flexion|hip_abduction|hip_adduction|(one_foot_braking|two_foot_bracing)_(max|half)_(120|105|90))$"
    )]
    pub test: String,
    #[schema(example = 1, minimum = 0)]
    pub repetition: u32,
}

/// The EMG manifest (docs/emg.md): the session date, what each analog label is, and
/// the recordings. Cross-field rules the schema does not state: each of the 12 EMG
/// channel names is mapped by exactly one label, and exactly one label is `force`;
/// a (test, repetition) pair appears once; the upload's `files` holds exactly the
/// files the recordings name; every braking/bracing condition recorded has a trial.
#[derive(Clone, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct EmgManifestDto {
    #[schema(example = "2026-01-31", format = Date, pattern = "^[0-9]{4}-[0-9]{2}-[0-9]{2}$")]
    pub session_date: String,
    /// Analog label (C3D `ANALOG:LABELS` entry or CSV header, no surrounding spaces) -> one
    /// of the 12 EMG channel names (MG, LG, SOL, TA, RF, VL, VM, AL, BFLH, BFSH, GMED, GMAX) or `force`.
    #[schema(schema_with = manifest_channels_schema)]
    pub channels: BTreeMap<String, String>,
    #[schema(min_items = 1)]
    pub recordings: Vec<EmgRecordingDto>,
}

fn upload_files_schema() -> utoipa::openapi::schema::ObjectBuilder {
    use utoipa::openapi::schema::{ObjectBuilder, SchemaType, Type};
    let b64 = ObjectBuilder::new()
        .schema_type(SchemaType::Type(Type::String))
        .pattern(Some("^([A-Za-z0-9+/]{4})*([A-Za-z0-9+/]{2}==|[A-Za-z0-9+/]{3}=)?$"))
        .content_encoding("base64");
    ObjectBuilder::new()
        .description(Some("File name (as in manifest.recordings[].file) -> base64 of the raw .csv or .c3d bytes."))
        .additional_properties(Some(b64))
        .examples([json!({"mvc_knee_ext_1.csv": "dGltZV9zLEVNRzEsRngKMC4wMDAsMC4wMTIsMC4wCg=="})])
}

fn manifest_channels_schema() -> utoipa::openapi::schema::ObjectBuilder {
    use utoipa::openapi::schema::{ObjectBuilder, SchemaType, Type};
    let names: Vec<&str> = EmgChannel::ALL.iter().map(|c| c.as_str()).chain(["force"]).collect();
    let value = ObjectBuilder::new().schema_type(SchemaType::Type(Type::String)).enum_values(Some(names));
    let label = ObjectBuilder::new().schema_type(SchemaType::Type(Type::String)).pattern(Some(r"^\S(.*\S)?$"));
    ObjectBuilder::new()
        .description(Some("Analog label -> EMG channel name or `force`; each of the 12 channels and `force` exactly once."))
        .property_names(Some(label))
        .additional_properties(Some(value))
        .min_properties(Some(13))
        .max_properties(Some(13))
        .examples([json!({"EMG1": "MG", "EMG2": "LG", "EMG3": "SOL", "EMG4": "TA", "EMG5": "RF", "EMG6": "VL", "EMG7": "VM", "EMG8": "AL", "EMG9": "BFLH", "EMG10": "BFSH", "EMG11": "GMED", "EMG12": "GMAX", "Fx": "force"})])
}

impl From<EmgManifestDto> for crate::emg::Manifest {
    fn from(m: EmgManifestDto) -> Self {
        crate::emg::Manifest {
            session_date: m.session_date,
            channels: m.channels,
            recordings: m.recordings.into_iter().map(|r| crate::emg::RecordingEntry { file: r.file, test: r.test, repetition: r.repetition }).collect(),
        }
    }
}

/// An EMG session as raw recordings: the manifest, every file it lists (base64 of the
/// raw C3D or CSV bytes, keyed by the manifest's file name), and the pedal loads and
/// postures of the braking/bracing conditions (not in the EMG files). Up to 64 MiB.
#[derive(Clone, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct EmgUploadInput {
    pub manifest: EmgManifestDto,
    /// File name (as in `manifest.recordings[].file`) -> base64 (standard alphabet, padded) of its
    /// bytes. Cross-field rule: each decodes to a C3D or CSV recording with the manifest's channels.
    #[schema(schema_with = upload_files_schema)]
    pub files: BTreeMap<String, String>,
    /// The session's trials (as in a session): one per condition recorded in the
    /// manifest, and optionally further conditions without EMG. A session holds at least one.
    #[serde(default)]
    pub trials: Vec<TrialDto>,
}

/// One test of a processed EMG session: repetitions averaged, activations normalized.
#[derive(Serialize, Deserialize, ToSchema)]
#[allow(non_snake_case)]
pub struct EmgTrialResult {
    #[schema(example = "knee_extension")]
    pub test: String,
    pub repetitions: usize,
    /// Hold-window mean force (absolute), N, averaged over the repetitions.
    pub force_N: f64,
    /// Per EMG channel: the window mean of its envelope over the channel's session maximum, 0..1.
    pub activation: BTreeMap<String, f64>,
}

/// A raw file that went into a session, with its SHA-256.
#[derive(Serialize, Deserialize, ToSchema)]
pub struct EmgSource {
    pub file: String,
    /// SHA-256 of the raw file's bytes (the decoded upload), lowercase hex.
    #[schema(pattern = "^[0-9a-f]{64}$")]
    pub sha256: String,
}

/// A processed EMG session (`legforce emg process`'s output, docs/emg.md).
#[derive(Serialize, Deserialize, ToSchema)]
pub struct EmgProcessing {
    pub trials: Vec<EmgTrialResult>,
    /// Per EMG channel (all 12): the test holding its maximum (activation 1.0).
    pub channel_max: BTreeMap<String, EmgMaxDto>,
    pub sources: Vec<EmgSource>,
    pub notes: Vec<String>,
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct SessionPage {
    pub sessions: Vec<Session>,
    pub next_cursor: Option<String>,
}

// ---------------------------------------------------------------------------
// Strength
// ---------------------------------------------------------------------------

pub use crate::tuning::{TunedGroupFactors, TuningChannel, TuningReport, TuningRequest};

/// A stored strength profile version.
#[derive(Serialize, Deserialize, ToSchema)]
pub struct StrengthProfile {
    pub id: i64,
    pub subject_id: i64,
    /// 1, 2, ... per subject; a new tuning adds a version, none is overwritten.
    pub version: i64,
    /// The sessions whose data the tuning used.
    pub session_ids: Vec<i64>,
    /// The subject's newest session when computed; a newer session makes the profile stale.
    pub basis_session_id: i64,
    pub group_factors: TunedGroupFactors,
    pub tuning: TuningReport,
    /// The tuning run that computed it (null: POST strength-tuning).
    pub tuning_run_id: Option<i64>,
    pub created_at: String,
}

pub fn profile_json(p: &ProfileRow) -> Value {
    json!({
        "id": p.id, "subject_id": p.subject_id, "version": p.version, "session_ids": p.session_ids,
        "basis_session_id": p.basis_session_id, "group_factors": p.group_factors, "tuning": p.tuning,
        "tuning_run_id": p.tuning_run_id, "created_at": p.created_at,
    })
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct ProfilePage {
    pub profiles: Vec<StrengthProfile>,
    pub next_cursor: Option<String>,
}

// ---------------------------------------------------------------------------
// Tuning runs
// ---------------------------------------------------------------------------

#[derive(Serialize, Deserialize, ToSchema)]
pub struct RunProgress {
    pub total: usize,
    pub done: usize,
    pub succeeded: usize,
    pub failed: usize,
    /// Already up to date when their turn came (another run tuned them).
    pub skipped: usize,
    /// Held back, not tuned (an earlier failure on unchanged data); counted in total and done.
    pub held: usize,
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct RunSubjectOutcome {
    pub subject_id: i64,
    /// pending, succeeded, failed, skipped or held (held back by an earlier failure on
    /// unchanged data; `error` is that failure's reason).
    pub status: String,
    pub profile_id: Option<i64>,
    pub error: Option<String>,
    /// For status held: when the failure that holds the subject back happened (RFC 3339).
    pub held_since: Option<String>,
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct TuningRun {
    pub id: i64,
    /// running, succeeded, failed (some subject failed in this run; held subjects do not
    /// count) or interrupted (the process stopped mid-run).
    pub status: String,
    pub created_at: String,
    pub finished_at: Option<String>,
    pub progress: RunProgress,
    pub subjects: Vec<RunSubjectOutcome>,
}

pub fn run_json(r: &RunRow) -> Value {
    let count = |s: &str| r.subjects.iter().filter(|x| x.status == s).count();
    let pending = count("pending");
    json!({
        "id": r.id, "status": r.status, "created_at": r.created_at, "finished_at": r.finished_at,
        "progress": {
            "total": r.subjects.len(), "done": r.subjects.len() - pending,
            "succeeded": count("succeeded"), "failed": count("failed"), "skipped": count("skipped"), "held": count("held"),
        },
        "subjects": r.subjects.iter().map(|s| json!({
            "subject_id": s.subject_id, "status": s.status, "profile_id": s.profile_id, "error": s.error, "held_since": s.held_since,
        })).collect::<Vec<_>>(),
    })
}

// ---------------------------------------------------------------------------
// Predictions (the request and response are the domain types of `tasks`)
// ---------------------------------------------------------------------------

#[derive(Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct BatchRequest {
    /// Up to 1000 prediction requests (see PredictionRequest). Each item is validated
    /// on its own: an invalid item, of any JSON type, gets its own 422 result.
    #[schema(max_items = 1000)]
    pub requests: Vec<Value>,
    /// Only these parts of each prediction (e.g. `["max_activation", "muscles.force_N"]`):
    /// each 200 result's body is then a PredictionFields, not a whole Prediction. For
    /// oracle callers; absent: whole predictions.
    #[serde(default)]
    #[schema(min_items = 1)]
    pub fields: Option<Vec<Field>>,
}

/// One batch item: the status and body the single-request endpoint would answer.
#[derive(Serialize, Deserialize, ToSchema)]
pub struct BatchItem {
    pub status: u16,
    pub body: BatchBody,
}

/// A Prediction (status 200) or a Problem (any other status).
#[derive(Serialize, Deserialize, ToSchema)]
#[serde(untagged)]
pub enum BatchBody {
    Prediction(Box<Prediction>),
    Problem(Problem),
    /// With the envelope's `fields`.
    Fields(Box<PredictionFields>),
}

impl From<crate::tasks::response::PredictionAnswer> for BatchBody {
    fn from(a: crate::tasks::response::PredictionAnswer) -> BatchBody {
        match a {
            crate::tasks::response::PredictionAnswer::Whole(p) => BatchBody::Prediction(p),
            crate::tasks::response::PredictionAnswer::Fields(f) => BatchBody::Fields(f),
        }
    }
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct BatchResponse {
    pub results: Vec<BatchItem>,
}

// ---------------------------------------------------------------------------
// Model, health
// ---------------------------------------------------------------------------

#[derive(Serialize, Deserialize, ToSchema)]
#[allow(non_snake_case)]
pub struct ModelMuscle {
    /// Table A1 name, without side suffix.
    #[schema(example = "Soleus")]
    pub name: String,
    /// Table 4-1 strength group (null: Piriformis, in no group).
    pub group: Option<String>,
    /// Table A1 strength (maximum isometric force), N.
    pub strength_N: f64,
    /// Physiological cross-sectional area, cm².
    pub pcsa_cm2: f64,
    pub pennation_deg: f64,
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct ModelCoordinate {
    /// OpenSim coordinate name without side suffix.
    #[schema(example = "knee_angle")]
    pub name: String,
    /// [min, max], degrees, OpenSim sign.
    pub range_deg: [f64; 2],
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct ModelInfo {
    pub muscles: Vec<ModelMuscle>,
    pub coordinates: Vec<ModelCoordinate>,
    /// Units and sign conventions, one sentence per topic.
    pub conventions: BTreeMap<String, String>,
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct Health {
    #[schema(example = "ok")]
    pub status: String,
}

// ---------------------------------------------------------------------------
// Tokens
// ---------------------------------------------------------------------------

/// A token to create (admin). The token itself is in the reply, once.
#[derive(Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct TokenInput {
    /// What the token may do: `read` < `write` < `admin`, each including the ones before.
    #[schema(example = "read", pattern = "^(read|write|admin)$")]
    pub scope: String,
    /// A note kept with the token (who or what it is for), at most 200 bytes.
    #[serde(default)]
    pub label: Option<String>,
    /// Lifetime: a whole number and a unit `s`, `m`, `h`, `d` or `w` (e.g. `30d`, `12h`), at most
    /// ten years; absent or null: the token never expires. Past it the token is refused (401).
    #[serde(default)]
    #[schema(example = "30d", pattern = "^[0-9]+[smhdw]$")]
    pub expires_in: Option<String>,
}

/// A token as stored: never the token itself, which only its creator saw.
#[derive(Serialize, Deserialize, ToSchema)]
pub struct TokenInfo {
    pub id: i64,
    #[schema(pattern = "^(read|write|admin)$")]
    pub scope: String,
    pub label: Option<String>,
    /// UTC, RFC 3339.
    pub created_at: String,
    /// The last request it authorised, to within a minute (UTC, RFC 3339); null: never used.
    pub last_used_at: Option<String>,
    /// When it stops working (UTC, RFC 3339); null: never.
    pub expires_at: Option<String>,
    /// When it was revoked (UTC, RFC 3339); null: not revoked.
    pub revoked_at: Option<String>,
}

impl From<&crate::store::TokenRow> for TokenInfo {
    fn from(t: &crate::store::TokenRow) -> Self {
        TokenInfo {
            id: t.id,
            scope: t.scope.as_str().to_string(),
            label: t.label.clone(),
            created_at: t.created_at.clone(),
            last_used_at: t.last_used_at.clone(),
            expires_at: t.expires_at.clone(),
            revoked_at: t.revoked_at.clone(),
        }
    }
}

/// A created token: the only time the token is shown (the database keeps its SHA-256).
#[derive(Serialize, Deserialize, ToSchema)]
pub struct TokenCreated {
    /// `lf_` and 64 hex digits: send as `Authorization: Bearer <token>`.
    #[schema(pattern = "^lf_[0-9a-f]{64}$")]
    pub token: String,
    pub id: i64,
    #[schema(pattern = "^(read|write|admin)$")]
    pub scope: String,
    pub label: Option<String>,
    /// UTC, RFC 3339.
    pub created_at: String,
    /// When it stops working (UTC, RFC 3339); null: never.
    pub expires_at: Option<String>,
}

/// Every token, revoked and expired ones included, by id.
#[derive(Serialize, Deserialize, ToSchema)]
pub struct TokenList {
    pub tokens: Vec<TokenInfo>,
}

// Request structs are read from JSON objects only (see `input::ObjectsOnly`).
crate::objects_only!(SubjectInput, TrialDto, EmgMaxDto, SessionInput, EmgRecordingDto, EmgManifestDto, EmgUploadInput, BatchRequest, TokenInput);
