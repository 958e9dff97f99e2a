//! Wire types of API v1: what the JSON looks like (serde) and what `openapi.yaml`
//! says about it (utoipa). Units are in the field names (`_kg`, `_cm`, `_N`,
//! `_Nm`, `_deg`); request types refuse unknown fields.
//!
//! The prediction and tuning bodies belong to `tasks::predict_value` and
//! `tuning::tune_value`, which validate them; their types here only document them.

use super::error::ApiError;
use crate::input::FieldError;
use crate::store::{Anthropometry, NewSubject, ProfileRow, RunRow, SessionRow, SubjectRow};
use crate::subjects::{EmgChannel, TestName, EMG_MIN};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use std::collections::{BTreeMap, BTreeSet};
use utoipa::ToSchema;

/// Baseline segment lengths of the model (cm): hip-to-hip, femur, leg. A subject's
/// segments must lie within 0.5..2 times these.
pub const BASELINE_SEGMENTS_CM: [(&str, f64); 3] = [("hip_to_hip_cm", 16.7), ("femur_cm", 39.58), ("leg_cm", 43.0)];

/// Deserialises `value` into `T`; a mismatch names the field (`trials[2].pedal.force_x_N`).
pub fn from_value<T: DeserializeOwned>(value: Value) -> Result<T, ApiError> {
    // serde would read a struct from an array too; every request body is an object.
    if !value.is_object() {
        return Err(ApiError::invalid("(body)", "must be a JSON object"));
    }
    serde_path_to_error::deserialize(value).map_err(|e| {
        let path = e.path().to_string();
        let msg = e.inner().to_string();
        let path = if path == "." { String::new() } else { path };
        // "NaN" / "Infinity" as strings: say what is wrong with them, as input::number does.
        let msg = match msg.strip_prefix("invalid type: string \"").and_then(|r| r.split_once("\", expected f64")) {
            Some((s, _)) if ["nan", "inf", "+inf", "-inf", "infinity", "+infinity", "-infinity"].contains(&s.to_ascii_lowercase().as_str()) => {
                format!("must be a finite number, got \"{s}\"")
            }
            _ => msg,
        };
        // serde reports a missing field against its parent; name the field itself.
        let field = match msg.strip_prefix("missing field `").and_then(|r| r.split('`').next()) {
            Some(name) => crate::input::join(&path, name),
            None if path.is_empty() => "(body)".to_string(),
            None => path,
        };
        ApiError::Invalid(FieldError::new(field, msg))
    })
}

fn finite(field: &str, x: f64) -> Result<(), FieldError> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(FieldError::new(field, "must be a finite number"))
    }
}

fn positive(field: &str, x: f64) -> Result<(), FieldError> {
    finite(field, x)?;
    if x > 0.0 {
        Ok(())
    } else {
        Err(FieldError::new(field, format!("must be positive, got {x}")))
    }
}

fn non_negative(field: &str, x: f64) -> Result<(), FieldError> {
    finite(field, x)?;
    if x >= 0.0 {
        Ok(())
    } else {
        Err(FieldError::new(field, format!("must not be negative, got {x}")))
    }
}

// ---------------------------------------------------------------------------
// Problems
// ---------------------------------------------------------------------------

/// RFC 9457 problem details (`application/problem+json`).
#[derive(Serialize, Deserialize, ToSchema)]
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

#[derive(Serialize, Deserialize, ToSchema)]
pub struct FieldProblem {
    pub field: String,
    pub reason: String,
}

// ---------------------------------------------------------------------------
// Subjects
// ---------------------------------------------------------------------------

/// Anthropometry as the model scales to it. Segment lengths are distances between
/// joint centres and must be 0.5..2 times the model's baseline (16.7, 39.58, 43.0 cm).
#[derive(Clone, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct AnthropometryDto {
    /// Body mass, kg (> 0).
    #[schema(example = 74.4, exclusive_minimum = 0.0)]
    pub mass_kg: f64,
    /// Standing height, cm (> 0).
    #[schema(example = 178.4, exclusive_minimum = 0.0)]
    pub stature_cm: f64,
    /// Inter H-point (hip joint centre) distance, cm.
    #[schema(example = 16.7, minimum = 8.35, maximum = 33.4)]
    pub hip_to_hip_cm: f64,
    /// Hip to knee joint centre, cm.
    #[schema(example = 42.8, minimum = 19.79, maximum = 79.16)]
    pub femur_cm: f64,
    /// Knee to ankle joint centre, cm.
    #[schema(example = 41.2, minimum = 21.5, maximum = 86.0)]
    pub leg_cm: f64,
}

impl AnthropometryDto {
    pub fn validate(&self, prefix: &str) -> Result<Anthropometry, FieldError> {
        let f = |k: &str| crate::input::join(prefix, k);
        positive(&f("mass_kg"), self.mass_kg)?;
        positive(&f("stature_cm"), self.stature_cm)?;
        for ((name, base), x) in BASELINE_SEGMENTS_CM.iter().zip([self.hip_to_hip_cm, self.femur_cm, self.leg_cm]) {
            positive(&f(name), x)?;
            if !(0.5 * base..=2.0 * base).contains(&x) {
                return Err(FieldError::new(
                    f(name),
                    format!("must be within 0.5..2 times the model's {base} cm ({:.2}..{:.2} cm), got {x}", 0.5 * base, 2.0 * base),
                ));
            }
        }
        Ok(Anthropometry {
            mass_kg: self.mass_kg,
            stature_cm: self.stature_cm,
            hip_to_hip_cm: self.hip_to_hip_cm,
            femur_cm: self.femur_cm,
            leg_cm: self.leg_cm,
        })
    }
}

impl From<&Anthropometry> for AnthropometryDto {
    fn from(a: &Anthropometry) -> Self {
        AnthropometryDto { mass_kg: a.mass_kg, stature_cm: a.stature_cm, hip_to_hip_cm: a.hip_to_hip_cm, femur_cm: a.femur_cm, leg_cm: a.leg_cm }
    }
}

/// A subject to create, or the full replacement in an update.
#[derive(Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SubjectInput {
    #[serde(default)]
    pub name: Option<String>,
    #[serde(default)]
    pub label: Option<String>,
    pub anthropometry: AnthropometryDto,
}

impl SubjectInput {
    pub fn validate(&self) -> Result<NewSubject, FieldError> {
        for (k, v) in [("name", &self.name), ("label", &self.label)] {
            if v.as_ref().is_some_and(|s| s.len() > 200) {
                return Err(FieldError::new(k, "must be at most 200 bytes"));
            }
        }
        Ok(NewSubject { name: self.name.clone(), label: self.label.clone(), anthropometry: self.anthropometry.validate("anthropometry")? })
    }
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct Subject {
    pub id: i64,
    pub name: Option<String>,
    pub label: Option<String>,
    pub anthropometry: AnthropometryDto,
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
            anthropometry: (&r.anthropometry).into(),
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

/// Peak force of each isometric MVC test, N (>= 0).
#[derive(Clone, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct MvcForcesDto {
    #[schema(minimum = 0.0)]
    pub knee_extension: f64,
    #[schema(minimum = 0.0)]
    pub knee_flexion: f64,
    #[schema(minimum = 0.0)]
    pub hip_extension: f64,
    #[schema(minimum = 0.0)]
    pub hip_flexion: f64,
    #[schema(minimum = 0.0)]
    pub hip_abduction: f64,
    #[schema(minimum = 0.0)]
    pub hip_adduction: f64,
}

/// Foot-plate loads, as the study's Appendix C prints them: X force (fore-aft) and
/// Y force (vertical) in N, >= 0; torque about the plate's Z axis at the foot centre,
/// N·m, may be negative. Two-foot bracing values are the plate totals (both feet).
#[derive(Clone, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct PedalDto {
    #[serde(rename = "force_x_N")]
    #[schema(minimum = 0.0)]
    pub force_x_n: f64,
    #[serde(rename = "force_y_N")]
    #[schema(minimum = 0.0)]
    pub force_y_n: f64,
    #[serde(rename = "torque_z_Nm")]
    pub torque_z_nm: f64,
}

/// A posture in the study's ("seed") convention, degrees as the study prints them:
/// hip flexion and abduction angles, the included knee angle (180 = straight) and the
/// ankle angle.
#[derive(Clone, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SeedPostureDto {
    /// Always "seed".
    #[schema(example = "seed", pattern = "^seed$")]
    pub convention: String,
    #[schema(minimum = 0.0, maximum = 360.0)]
    pub hip_flexion: f64,
    #[schema(minimum = 0.0, maximum = 360.0)]
    pub hip_abduction: f64,
    #[schema(minimum = 0.0, maximum = 360.0)]
    pub knee: f64,
    #[schema(minimum = 0.0, maximum = 360.0)]
    pub ankle: f64,
}

/// One braking/bracing trial of a session.
#[derive(Clone, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct TrialDto {
    /// A condition name: `{one_foot_braking,two_foot_bracing}_{max,half}_{120,105,90}`.
    #[schema(example = "one_foot_braking_max_90", pattern = "^(one_foot_braking|two_foot_bracing)_(max|half)_(120|105|90)$")]
    pub test: String,
    pub pedal: PedalDto,
    pub posture: SeedPostureDto,
}

/// Where a channel's maximum EMG was recorded, and the measured activation there (0..1].
#[derive(Clone, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct SessionInput {
    /// Calendar date, `YYYY-MM-DD`.
    #[serde(default)]
    #[schema(example = "2026-01-31", format = Date, pattern = "^[0-9]{4}-[0-9]{2}-[0-9]{2}$")]
    pub session_date: Option<String>,
    pub mvc_forces_N: MvcForcesDto,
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
        let m = &self.mvc_forces_N;
        for (k, x) in [
            ("knee_extension", m.knee_extension),
            ("knee_flexion", m.knee_flexion),
            ("hip_extension", m.hip_extension),
            ("hip_flexion", m.hip_flexion),
            ("hip_abduction", m.hip_abduction),
            ("hip_adduction", m.hip_adduction),
        ] {
            non_negative(&format!("mvc_forces_N.{k}"), x)?;
        }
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
            non_negative(&format!("{p}.pedal.force_x_N"), t.pedal.force_x_n)?;
            non_negative(&format!("{p}.pedal.force_y_N"), t.pedal.force_y_n)?;
            finite(&format!("{p}.pedal.torque_z_Nm"), t.pedal.torque_z_nm)?;
            if t.posture.convention != "seed" {
                return Err(FieldError::new(format!("{p}.posture.convention"), "must be \"seed\""));
            }
            for (k, x) in [("hip_flexion", t.posture.hip_flexion), ("hip_abduction", t.posture.hip_abduction), ("knee", t.posture.knee), ("ankle", t.posture.ankle)] {
                let f = format!("{p}.posture.{k}");
                finite(&f, x)?;
                if !(0.0..=360.0).contains(&x) {
                    return Err(FieldError::new(f, format!("must be an angle in degrees within 0..360, got {x}")));
                }
            }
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
    pub mvc_forces_N: MvcForcesDto,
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
#[serde(deny_unknown_fields)]
pub struct EmgRecordingDto {
    /// The file's name: a key of the upload's `files`; `.csv` or `.c3d` (any case).
    #[schema(example = "mvc_knee_ext_1.csv")]
    pub file: String,
    /// An MVC test or a condition name.
    #[schema(example = "knee_extension")]
    pub test: String,
    #[schema(example = 1, minimum = 0)]
    pub repetition: u32,
}

/// The EMG manifest (docs/emg.md): the session date, what each analog label is, and the recordings.
#[derive(Clone, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct EmgManifestDto {
    #[schema(example = "2026-01-31", format = Date, pattern = "^[0-9]{4}-[0-9]{2}-[0-9]{2}$")]
    pub session_date: String,
    /// Analog label (C3D `ANALOG:LABELS` entry or CSV header) -> one of the 12 EMG channel
    /// names (MG, LG, SOL, TA, RF, VL, VM, AL, BFLH, BFSH, GMED, GMAX) or `force`.
    #[schema(example = json!({"EMG1": "MG", "Fx": "force"}))]
    pub channels: BTreeMap<String, String>,
    #[schema(min_items = 1)]
    pub recordings: Vec<EmgRecordingDto>,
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
#[serde(deny_unknown_fields)]
pub struct EmgUploadInput {
    pub manifest: EmgManifestDto,
    /// File name (as in `manifest.recordings[].file`) -> base64 (standard alphabet, padded) of its bytes.
    #[schema(example = json!({"mvc_knee_ext_1.csv": "dGltZV9zLEVNRzEsRngK..."}))]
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

/// Strength factors per Table 4-1 group: each multiplies the group's Table A1 strengths.
#[derive(Serialize, Deserialize, ToSchema)]
pub struct GroupFactors {
    pub knee_flexors: f64,
    pub knee_extensors: f64,
    pub hip_abductors: f64,
    pub hip_adductors: f64,
}

/// One EMG channel's comparison in the tuning.
#[derive(Serialize, Deserialize, ToSchema)]
pub struct TuningChannel {
    #[schema(example = "RF")]
    pub channel: String,
    /// The test simulated (the channel's emg_max trial).
    #[schema(example = "knee_extension")]
    pub trial: String,
    pub measured_activation: f64,
    pub model_activation: f64,
    /// model_activation / measured_activation.
    pub ratio: f64,
    /// Table 4-1 group the channel tunes.
    #[schema(example = "knee_extensors")]
    pub group: String,
    /// The trial's min/max level (largest activation), dimensionless; may exceed 1.
    pub beta: f64,
    /// Whether the channel's muscle sits at the min/max level (within 1e-4 relative of beta).
    pub at_max_level: bool,
    /// Whether the ratio enters the group factor (false: the muscle is idle in its trial).
    pub used: bool,
    /// Activation of each model muscle behind the channel, dimensionless.
    #[schema(value_type = Object)]
    pub muscle_activations: Value,
    /// The study's own label of the trial (Appendix D), when given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trial_label: Option<String>,
}

/// tune_value's output.
#[derive(Serialize, Deserialize, ToSchema)]
pub struct TuningResult {
    pub channels: Vec<TuningChannel>,
    pub group_factors: GroupFactors,
    pub warnings: Vec<String>,
}

/// tune_value's input: the shape of a `subjects/subjectNN.json` file (see subjects/README.md).
#[derive(Serialize, Deserialize, ToSchema)]
#[allow(non_snake_case)]
pub struct TuningInput {
    /// `{"mass_kg":..,"stature_cm":..}`
    #[schema(value_type = Object)]
    pub anthropometry: Value,
    /// `{"hip_to_hip_cm":..,"femur_cm":..,"leg_cm":..}`
    #[schema(value_type = Object)]
    pub segments: Value,
    pub mvc_forces_N: MvcForcesDto,
    /// `[{"test":..,"pedal":{..},"posture":{..},"emg":{channel: level}}]` (emg optional).
    #[schema(value_type = Vec<Object>)]
    pub conditions: Vec<Value>,
    pub emg_max: BTreeMap<String, EmgMaxDto>,
}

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
    pub group_factors: GroupFactors,
    pub tuning: TuningResult,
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
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct RunSubjectOutcome {
    pub subject_id: i64,
    /// pending, succeeded, failed or skipped.
    pub status: String,
    pub profile_id: Option<i64>,
    pub error: Option<String>,
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct TuningRun {
    pub id: i64,
    /// running, succeeded, failed (some subject failed) or interrupted (the process stopped mid-run).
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
            "succeeded": count("succeeded"), "failed": count("failed"), "skipped": count("skipped"),
        },
        "subjects": r.subjects.iter().map(|s| json!({
            "subject_id": s.subject_id, "status": s.status, "profile_id": s.profile_id, "error": s.error,
        })).collect::<Vec<_>>(),
    })
}

// ---------------------------------------------------------------------------
// Predictions (documented here, validated by tasks::predict_value)
// ---------------------------------------------------------------------------

/// `{"groups": GroupFactors}`: strength factors to apply.
#[derive(Serialize, Deserialize, ToSchema)]
pub struct StrengthInput {
    pub groups: GroupFactors,
}

/// A prediction request: predict_value's own request (`subject` and `strength` inline),
/// or `subject_id` with `profile` in their place (the service substitutes the stored
/// anthropometry and the profile's group factors). predict_value validates the rest.
#[derive(Serialize, Deserialize, ToSchema)]
#[serde(untagged)]
pub enum PredictionRequest {
    Inline(InlinePrediction),
    BySubject(SubjectPrediction),
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct InlinePrediction {
    pub subject: AnthropometryDto,
    pub strength: StrengthInput,
    /// one_foot_braking or two_foot_bracing.
    #[schema(example = "one_foot_braking")]
    pub task: String,
    /// `{"convention":"seed","hip_flexion":..,"hip_abduction":..,"knee":..,"ankle":..}`, degrees.
    #[schema(value_type = Object)]
    pub posture: Value,
    pub pedal: PedalDto,
    /// Recruitment criterion, e.g. "minmax".
    #[schema(example = "minmax")]
    pub criterion: Option<String>,
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct SubjectPrediction {
    /// A stored subject.
    #[schema(minimum = 1)]
    pub subject_id: i64,
    /// "current" or a profile version number.
    pub profile: ProfileSelector,
    #[schema(example = "one_foot_braking")]
    pub task: String,
    #[schema(value_type = Object)]
    pub posture: Value,
    pub pedal: PedalDto,
    #[schema(example = "minmax")]
    pub criterion: Option<String>,
}

/// "current" or a profile version number (1, 2, ...).
#[derive(Serialize, Deserialize, ToSchema)]
#[serde(untagged)]
pub enum ProfileSelector {
    Named(ProfileName),
    /// A version number, 1 or more.
    Version(i64),
}

#[derive(Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum ProfileName {
    /// The subject's newest profile version.
    Current,
}

/// Which stored data a prediction by `subject_id` used.
#[derive(Serialize, Deserialize, ToSchema)]
pub struct ProfileUsed {
    pub subject_id: i64,
    pub profile_id: i64,
    pub version: i64,
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct MuscleForce {
    #[schema(example = "Soleus")]
    pub name: String,
    /// right or left.
    pub side: String,
    /// Muscle force, N (>= 0).
    #[serde(rename = "force_N")]
    pub force_n: f64,
    /// force / strength, 0..1 within strength.
    pub activation: f64,
    /// The strength used (Table A1 times the group factor), N.
    #[serde(rename = "strength_N")]
    pub strength_n: f64,
    /// Table 4-1 strength group (null: Piriformis).
    pub group: Option<String>,
    /// Muscle-tendon path length at the posture, m.
    pub length_m: f64,
    /// Muscle mass at the posture, 1056 kg/m^3 x PCSA x cos(pennation) x length, kg.
    pub mass_kg: f64,
}

/// One interior-point solve of the recruitment.
#[derive(Serialize, Deserialize, ToSchema)]
pub struct SolverStage {
    /// right or left.
    pub side: String,
    /// e.g. minmax-lp, min-norm-soc, lex-level-2, elastic-feasibility.
    pub name: String,
    /// Clarabel's status, e.g. Solved.
    pub status: String,
    pub iterations: u32,
    /// Setup plus solve time, microseconds.
    pub time_us: f64,
}

#[derive(Serialize, Deserialize, ToSchema)]
pub struct SolverInfo {
    /// The solver outcome, e.g. "Solved".
    pub status: String,
    pub iterations: u32,
    /// Recruitment time summed over the legs, microseconds.
    pub solve_time_us: f64,
    /// Kinematics, lengths, moment arms and load Jacobians, microseconds.
    pub geometry_time_us: f64,
    pub stages: Vec<SolverStage>,
}

/// predict_value's response.
#[derive(Serialize, Deserialize, ToSchema)]
#[allow(non_snake_case)]
pub struct Prediction {
    /// The largest muscle activation (the min/max criterion's beta).
    pub max_activation: f64,
    /// Whether every muscle stays within its strength (max_activation <= 1).
    pub within_strength: bool,
    pub muscles: Vec<MuscleForce>,
    /// Per side, per OpenSim coordinate (hip_flexion, hip_adduction, hip_rotation,
    /// knee_angle, ankle_angle, subtalar_angle): the moment the muscles must supply, N·m.
    #[schema(value_type = Object)]
    pub joint_moments_Nm: Value,
    /// Per side, per joint (hip, knee, ankle): reaction force [x, y, z], N.
    #[schema(value_type = Object)]
    pub joint_reactions_N: Value,
    /// Moments carried by supports rather than muscles, N·m.
    #[schema(value_type = Object)]
    pub supports_Nm: Value,
    /// The posture as OpenSim coordinates, degrees, per side.
    #[schema(value_type = Object)]
    pub model_posture_deg: Value,
    /// Per side, per joint (hip, knee, ankle): the part of the joint force that muscle tension alone produces [x, y, z], N.
    #[schema(value_type = Object)]
    pub muscle_joint_forces_N: Value,
    /// Per side: free footplate reactions (force_z_N, moment_x_Nm, moment_y_Nm) when `supports` is "cartesian".
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<Object>)]
    pub plate_reactions: Option<Value>,
    /// The recruitment criterion used: minmax, minmax_lexicographic, polynomial2 or polynomial3.
    pub criterion: String,
    /// The task, for task requests.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub task: Option<String>,
    /// The subject the model was scaled to: mass_kg, stature_cm, segment_lengths_m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<Object>)]
    pub subject: Option<Value>,
    pub solver: SolverInfo,
    /// Present when the request named `subject_id`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile_used: Option<ProfileUsed>,
}

#[derive(Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct BatchRequest {
    /// Up to 1000 prediction requests (see PredictionRequest). Each item is validated
    /// on its own: an invalid item, of any JSON type, gets its own 422 result.
    #[schema(max_items = 1000)]
    pub requests: Vec<Value>,
}

/// One batch item: the status and body the single-request endpoint would answer.
#[derive(Serialize, Deserialize, ToSchema)]
pub struct BatchItem {
    pub status: u16,
    /// A Prediction (status 200) or a Problem.
    #[schema(value_type = Object)]
    pub body: Value,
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
