//! The study's subjects and reference tables (`subjects/*.json`).
//!
//! Files are written by `tools/extract_study_tables.py` from the dissertation;
//! `subjects/README.md` documents the schema and units. Numbers are as printed
//! in the dissertation. [`load`] reads a subject file (`subjectNN.json` or
//! `average.json`) and validates it; [`load_study_tables`] reads
//! `study_tables.json`. Validation errors name the field and the reason.
//!
//! Postures use the study's ("seed") angle convention, in degrees, exactly as
//! Appendix C and Table 4-3 print them; they are not OpenSim coordinates.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

// ---------------------------------------------------------------------------
// Test names and EMG channels (defined in `crate::study`)
// ---------------------------------------------------------------------------

pub use crate::study::{Condition, Level, MvcTest, Task, TestName, KNEE_TARGETS_DEG};
/// EMG channels of Table 3-2.
pub use crate::study::Channel as EmgChannel;

// ---------------------------------------------------------------------------
// Subject files
// ---------------------------------------------------------------------------

/// `subjectNN.json` or `average.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SubjectFile {
    /// "subject01".."subject12" or "average".
    pub id: String,
    /// Dissertation tables the data come from.
    pub source: String,
    pub anthropometry: Anthropometry,
    pub segments: Segments,
    #[serde(rename = "mvc_forces_N")]
    pub mvc_forces_n: MvcForces,
    /// Subjects: all 12 conditions; average: the six maximal ones.
    pub conditions: Vec<ConditionRecord>,
    /// Subjects only (Appendix D): the trial that gave each channel's maximum EMG.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub emg_max: Option<EmgMaxSet>,
    pub study: StudyResults,
}

/// Table 3-1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Anthropometry {
    pub age_yr: f64,
    pub stature_cm: f64,
    /// Printed as "Weight (kg)".
    pub mass_kg: f64,
    pub knee_height_cm: f64,
    pub buttock_knee_length_cm: f64,
    pub hip_breadth_cm: f64,
}

/// Table 3-4: distances between joint centres, cm. Where a subject enters (a
/// prediction's `subject`, moment arms, tuning) each is 0.5 to 2 times the model's
/// baseline (16.7, 39.58 and 43.0 cm).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
#[schema(as = SegmentsCm)]
pub struct Segments {
    /// Inter H-point (hip joint centre) distance.
    #[schema(example = 16.7, minimum = 8.35, maximum = 33.4)]
    pub hip_to_hip_cm: f64,
    /// Hip to knee joint centre.
    #[schema(example = 42.8, minimum = 19.79, maximum = 79.16)]
    pub femur_cm: f64,
    /// Knee to ankle joint centre.
    #[schema(example = 41.2, minimum = 21.5, maximum = 86.0)]
    pub leg_cm: f64,
}

impl Segments {
    /// The rule for a subject's segments: 0.5 to 2 times the model's baseline.
    pub fn validate(&self, prefix: &str) -> Result<(), crate::input::FieldError> {
        use crate::model::{scaling::SCALE_RANGE, BASELINE};
        for (name, x, base_m) in [
            ("hip_to_hip_cm", self.hip_to_hip_cm, BASELINE.hip_to_hip_m),
            ("femur_cm", self.femur_cm, BASELINE.femur_m),
            ("leg_cm", self.leg_cm, BASELINE.leg_m),
        ] {
            let base = crate::util::shift10(base_m, 2);
            let range = (SCALE_RANGE.0 * base, SCALE_RANGE.1 * base);
            crate::input::check_range(&crate::input::join(prefix, name), x, range, "cm")
                .map_err(|e| crate::input::FieldError::new(e.field, format!("{} (0.5 to 2 times the model's {base} cm)", e.reason)))?;
        }
        Ok(())
    }

    /// In metres, by a decimal shift (16.7 cm is 0.167 m, not 0.16699999999999998).
    pub fn metres(&self) -> crate::model::SegmentLengths {
        use crate::util::shift10;
        crate::model::SegmentLengths { hip_to_hip_m: shift10(self.hip_to_hip_cm, -2), femur_m: shift10(self.femur_cm, -2), leg_m: shift10(self.leg_cm, -2) }
    }
}

/// Table 3-5: peak force of each isometric MVC test, N (0 to 10000).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct MvcForces {
    #[schema(example = 301.0, minimum = 0.0, maximum = 10000.0)]
    pub knee_flexion: f64,
    #[schema(example = 645.0, minimum = 0.0, maximum = 10000.0)]
    pub knee_extension: f64,
    #[schema(example = 262.0, minimum = 0.0, maximum = 10000.0)]
    pub hip_flexion: f64,
    #[schema(example = 553.0, minimum = 0.0, maximum = 10000.0)]
    pub hip_extension: f64,
    #[schema(example = 228.0, minimum = 0.0, maximum = 10000.0)]
    pub hip_abduction: f64,
    #[schema(example = 268.0, minimum = 0.0, maximum = 10000.0)]
    pub hip_adduction: f64,
}

/// MVC forces, N: what [`MvcForces::validate`] accepts.
pub const MVC_FORCE_N: (f64, f64) = (0.0, 10_000.0);

impl MvcForces {
    pub fn validate(&self, prefix: &str) -> Result<(), crate::input::FieldError> {
        for t in MvcTest::ALL {
            crate::input::check_range(&crate::input::join(prefix, t.as_str()), self.get(t), MVC_FORCE_N, "N")?;
        }
        Ok(())
    }

    pub fn get(&self, t: MvcTest) -> f64 {
        match t {
            MvcTest::KneeExtension => self.knee_extension,
            MvcTest::KneeFlexion => self.knee_flexion,
            MvcTest::HipExtension => self.hip_extension,
            MvcTest::HipFlexion => self.hip_flexion,
            MvcTest::HipAbduction => self.hip_abduction,
            MvcTest::HipAdduction => self.hip_adduction,
        }
    }
}

/// One braking/bracing condition (Appendix C, or Table 4-3 for the average).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConditionRecord {
    /// One of the 12 condition test names; must agree with task/level/knee.
    pub test: String,
    pub task: String,
    pub level: String,
    pub knee_target_deg: u16,
    pub pedal: Pedal,
    pub posture: Posture,
    /// Subjects only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub emg: Option<Emg>,
    pub source: String,
}

impl ConditionRecord {
    /// The parsed test name (always valid in a file returned by [`load`]).
    pub fn condition(&self) -> Result<Condition, String> {
        self.test.parse()
    }
}

/// Foot-plate loads as printed: total over both feet in two-foot bracing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pedal {
    #[serde(rename = "force_x_N")]
    pub force_x_n: f64,
    #[serde(rename = "force_y_N")]
    pub force_y_n: f64,
    /// May be negative.
    #[serde(rename = "torque_z_Nm")]
    pub torque_z_nm: f64,
}

impl Pedal {
    /// sqrt(X^2 + Y^2), N.
    pub fn resultant_n(&self) -> f64 {
        self.force_x_n.hypot(self.force_y_n)
    }
}

/// Joint angles in degrees, study ("seed") convention.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Posture {
    /// Always "seed".
    pub convention: String,
    /// Appendix C "Hip Flex. Angle" (Table 4-3 prints it as "Hip extension angle").
    pub hip_flexion: f64,
    pub hip_abduction: f64,
    pub knee: f64,
    pub ankle: f64,
}

/// Normalised EMG, fraction of the subject's maximum (0..1) as printed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "UPPERCASE")]
pub struct Emg {
    pub mg: f64,
    pub lg: f64,
    pub sol: f64,
    pub ta: f64,
    pub rf: f64,
    pub vl: f64,
    pub vm: f64,
    pub al: f64,
    pub bflh: f64,
    pub bfsh: f64,
    pub gmed: f64,
    pub gmax: f64,
}

impl Emg {
    pub fn get(&self, ch: EmgChannel) -> f64 {
        match ch {
            EmgChannel::MG => self.mg,
            EmgChannel::LG => self.lg,
            EmgChannel::SOL => self.sol,
            EmgChannel::TA => self.ta,
            EmgChannel::RF => self.rf,
            EmgChannel::VL => self.vl,
            EmgChannel::VM => self.vm,
            EmgChannel::AL => self.al,
            EmgChannel::BFLH => self.bflh,
            EmgChannel::BFSH => self.bfsh,
            EmgChannel::GMED => self.gmed,
            EmgChannel::GMAX => self.gmax,
        }
    }
}

/// Per Appendix D channel: where the subject's maximum EMG was recorded.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EmgMax {
    /// Raw Appendix D "Trial" label.
    pub trial: String,
    /// `trial` mapped to a test name.
    pub test: String,
    /// Appendix D "Subject" column (measured activation in that trial).
    pub activation: f64,
}

/// The eight channels of Appendix D.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "UPPERCASE")]
pub struct ChannelSet<T> {
    pub rf: T,
    pub vl: T,
    pub vm: T,
    pub al: T,
    pub bflh: T,
    pub bfsh: T,
    pub gmed: T,
    pub gmax: T,
}

impl<T> ChannelSet<T> {
    /// `None` for channels outside Appendix D (MG, LG, SOL, TA).
    pub fn get(&self, ch: EmgChannel) -> Option<&T> {
        Some(match ch {
            EmgChannel::RF => &self.rf,
            EmgChannel::VL => &self.vl,
            EmgChannel::VM => &self.vm,
            EmgChannel::AL => &self.al,
            EmgChannel::BFLH => &self.bflh,
            EmgChannel::BFSH => &self.bfsh,
            EmgChannel::GMED => &self.gmed,
            EmgChannel::GMAX => &self.gmax,
            _ => return None,
        })
    }
    pub fn iter(&self) -> impl Iterator<Item = (EmgChannel, &T)> {
        EmgChannel::APPENDIX_D.into_iter().map(move |c| (c, self.get(c).expect("appendix D channel")))
    }
}

pub type EmgMaxSet = ChannelSet<EmgMax>;

/// One Appendix D row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AppendixDRow {
    /// Measured activation in the trial (fraction).
    pub subject: f64,
    /// Activation predicted by the baseline model for that trial.
    pub model: f64,
    /// Printed Model/Subject: the strength ratio.
    pub ratio: f64,
    /// Raw trial label.
    pub trial: String,
}

/// Muscle-group strength factors (Table 4-2), ratio to the baseline model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StrengthFactors {
    pub knee_flexors: f64,
    pub knee_extensors: f64,
    pub hip_abductors: f64,
    pub hip_adductors: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyResults {
    pub strength_factors: StrengthFactors,
    /// Subjects only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub appendix_d: Option<ChannelSet<AppendixDRow>>,
}

// ---------------------------------------------------------------------------
// Errors and validation
// ---------------------------------------------------------------------------

#[derive(Debug, thiserror::Error)]
pub enum SubjectError {
    #[error("{path}: cannot read: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    #[error("{path}: not a valid file of this kind: {source}")]
    Parse { path: PathBuf, source: serde_json::Error },
    #[error("{path}: field `{field}`: {reason}")]
    Invalid { path: PathBuf, field: String, reason: String },
}

impl SubjectError {
    /// The offending field for validation errors.
    pub fn field(&self) -> Option<&str> {
        match self {
            SubjectError::Invalid { field, .. } => Some(field),
            _ => None,
        }
    }
}

/// Printed EMG values may fall one printed unit (0.01) below zero: Table C4
/// prints LG = -0.01 for subject 10 (baseline noise). Anything lower is refused.
pub const EMG_MIN: f64 = -0.01;
/// EMG is normalised to the subject's maximum; above 1 is refused.
pub const EMG_MAX: f64 = 1.0;

struct V<'a> {
    path: &'a Path,
}

impl V<'_> {
    fn err(&self, field: impl Into<String>, reason: impl Into<String>) -> SubjectError {
        SubjectError::Invalid { path: self.path.to_path_buf(), field: field.into(), reason: reason.into() }
    }
    fn finite(&self, field: &str, x: f64) -> Result<(), SubjectError> {
        if x.is_finite() {
            Ok(())
        } else {
            Err(self.err(field, format!("not finite ({x})")))
        }
    }
    fn nonneg(&self, field: &str, x: f64, what: &str) -> Result<(), SubjectError> {
        self.finite(field, x)?;
        if x < 0.0 {
            Err(self.err(field, format!("negative {what} ({x})")))
        } else {
            Ok(())
        }
    }
    fn positive(&self, field: &str, x: f64, what: &str) -> Result<(), SubjectError> {
        self.finite(field, x)?;
        if x <= 0.0 {
            Err(self.err(field, format!("{what} must be positive ({x})")))
        } else {
            Ok(())
        }
    }
    fn fraction(&self, field: &str, x: f64, lo: f64) -> Result<(), SubjectError> {
        self.finite(field, x)?;
        if x < lo || x > EMG_MAX {
            Err(self.err(field, format!("EMG level {x} outside 0..1")))
        } else {
            Ok(())
        }
    }
    fn test_name(&self, field: &str, s: &str) -> Result<TestName, SubjectError> {
        s.parse::<TestName>().map_err(|e| self.err(field, e))
    }
}

/// The study's subjects: subject01 to subject12 (Appendices C and D, Table 4-2).
pub const STUDY_SUBJECTS: usize = 12;

fn subject_number(id: &str) -> Option<u32> {
    let n = id.strip_prefix("subject")?;
    if n.len() != 2 {
        return None;
    }
    let k: u32 = n.parse().ok()?;
    (1..=STUDY_SUBJECTS as u32).contains(&k).then_some(k)
}

impl SubjectFile {
    /// Whether this is the study's mean subject (`average.json`).
    pub fn is_average(&self) -> bool {
        self.id == "average"
    }

    /// The record for one condition, if present.
    pub fn condition(&self, c: Condition) -> Option<&ConditionRecord> {
        let name = c.to_string();
        self.conditions.iter().find(|r| r.test == name)
    }

    /// Check every field; `path` is only used in error messages.
    pub fn validate(&self, path: &Path) -> Result<(), SubjectError> {
        let v = V { path };
        let average = self.is_average();
        if !average && subject_number(&self.id).is_none() {
            return Err(v.err("id", format!("expected \"subject01\"..\"subject12\" or \"average\", got {:?}", self.id)));
        }
        if self.source.trim().is_empty() {
            return Err(v.err("source", "empty"));
        }
        let a = &self.anthropometry;
        for (f, x) in [
            ("anthropometry.age_yr", a.age_yr),
            ("anthropometry.stature_cm", a.stature_cm),
            ("anthropometry.mass_kg", a.mass_kg),
            ("anthropometry.knee_height_cm", a.knee_height_cm),
            ("anthropometry.buttock_knee_length_cm", a.buttock_knee_length_cm),
            ("anthropometry.hip_breadth_cm", a.hip_breadth_cm),
            ("segments.hip_to_hip_cm", self.segments.hip_to_hip_cm),
            ("segments.femur_cm", self.segments.femur_cm),
            ("segments.leg_cm", self.segments.leg_cm),
        ] {
            v.positive(f, x, "dimension")?;
        }
        for t in MvcTest::ALL {
            v.nonneg(&format!("mvc_forces_N.{}", t.as_str()), self.mvc_forces_n.get(t), "force")?;
        }

        let mut seen: BTreeMap<Condition, usize> = BTreeMap::new();
        for (i, r) in self.conditions.iter().enumerate() {
            let p = format!("conditions[{i}]");
            let c = match v.test_name(&format!("{p}.test"), &r.test)? {
                TestName::Condition(c) => c,
                TestName::Mvc(_) => {
                    return Err(v.err(format!("{p}.test"), format!("{:?} is an MVC test, not a condition", r.test)))
                }
            };
            if let Some(j) = seen.insert(c, i) {
                return Err(v.err(format!("{p}.test"), format!("duplicate condition {c} (also conditions[{j}])")));
            }
            if r.task != c.task.as_str() {
                return Err(v.err(format!("{p}.task"), format!("{:?} disagrees with test {c}", r.task)));
            }
            if r.level != c.level.as_str() {
                return Err(v.err(format!("{p}.level"), format!("{:?} disagrees with test {c}", r.level)));
            }
            if r.knee_target_deg != c.knee_target_deg {
                return Err(v.err(format!("{p}.knee_target_deg"), format!("{} disagrees with test {c}", r.knee_target_deg)));
            }
            v.nonneg(&format!("{p}.pedal.force_x_N"), r.pedal.force_x_n, "force")?;
            v.nonneg(&format!("{p}.pedal.force_y_N"), r.pedal.force_y_n, "force")?;
            v.finite(&format!("{p}.pedal.torque_z_Nm"), r.pedal.torque_z_nm)?;
            if r.posture.convention != "seed" {
                return Err(v.err(format!("{p}.posture.convention"), format!("expected \"seed\", got {:?}", r.posture.convention)));
            }
            for (f, x) in [
                ("hip_flexion", r.posture.hip_flexion),
                ("hip_abduction", r.posture.hip_abduction),
                ("knee", r.posture.knee),
                ("ankle", r.posture.ankle),
            ] {
                let field = format!("{p}.posture.{f}");
                v.finite(&field, x)?;
                if !(0.0..=360.0).contains(&x) {
                    return Err(v.err(field, format!("angle {x} deg outside 0..360")));
                }
            }
            match (&r.emg, average) {
                (Some(_), true) => return Err(v.err(format!("{p}.emg"), "the average subject has no EMG")),
                (None, false) => return Err(v.err(format!("{p}.emg"), "missing")),
                (Some(e), false) => {
                    for ch in EmgChannel::ALL {
                        v.fraction(&format!("{p}.emg.{}", ch.as_str()), e.get(ch), EMG_MIN)?;
                    }
                }
                (None, true) => {}
            }
            if r.source.trim().is_empty() {
                return Err(v.err(format!("{p}.source"), "empty"));
            }
        }
        let required = if average { Condition::maximal() } else { Condition::all() };
        for c in required {
            if !seen.contains_key(&c) {
                return Err(v.err("conditions", format!("missing condition {c}")));
            }
        }

        match (&self.emg_max, average) {
            (Some(_), true) => return Err(v.err("emg_max", "the average subject has no EMG")),
            (None, false) => return Err(v.err("emg_max", "missing")),
            (Some(m), false) => {
                for (ch, e) in m.iter() {
                    let p = format!("emg_max.{}", ch.as_str());
                    let t = v.test_name(&format!("{p}.test"), &e.test)?;
                    let from_label = TestName::from_trial_label(&e.trial).map_err(|r| v.err(format!("{p}.trial"), r))?;
                    if from_label != t {
                        return Err(v.err(format!("{p}.test"), format!("{t} does not match trial label {:?} ({from_label})", e.trial)));
                    }
                    v.fraction(&format!("{p}.activation"), e.activation, 0.0)?;
                }
            }
            (None, true) => {}
        }

        let s = &self.study.strength_factors;
        for (f, x) in [
            ("study.strength_factors.knee_flexors", s.knee_flexors),
            ("study.strength_factors.knee_extensors", s.knee_extensors),
            ("study.strength_factors.hip_abductors", s.hip_abductors),
            ("study.strength_factors.hip_adductors", s.hip_adductors),
        ] {
            v.positive(f, x, "strength factor")?;
        }
        match (&self.study.appendix_d, average) {
            (Some(_), true) => return Err(v.err("study.appendix_d", "not defined for the average subject")),
            (None, false) => return Err(v.err("study.appendix_d", "missing")),
            (Some(d), false) => {
                for (ch, row) in d.iter() {
                    let p = format!("study.appendix_d.{}", ch.as_str());
                    v.fraction(&format!("{p}.subject"), row.subject, 0.0)?;
                    if row.subject == 0.0 {
                        return Err(v.err(format!("{p}.subject"), "zero activation"));
                    }
                    v.nonneg(&format!("{p}.model"), row.model, "activation")?;
                    v.positive(&format!("{p}.ratio"), row.ratio, "ratio")?;
                    TestName::from_trial_label(&row.trial).map_err(|r| v.err(format!("{p}.trial"), r))?;
                }
            }
            (None, true) => {}
        }
        Ok(())
    }
}

fn read(path: &Path) -> Result<String, SubjectError> {
    std::fs::read_to_string(path).map_err(|source| SubjectError::Io { path: path.to_path_buf(), source })
}

/// Parse and validate a subject file from JSON text; `path` names it in errors.
pub fn from_json_str(text: &str, path: &Path) -> Result<SubjectFile, SubjectError> {
    let f: SubjectFile =
        serde_json::from_str(text).map_err(|source| SubjectError::Parse { path: path.to_path_buf(), source })?;
    f.validate(path)?;
    Ok(f)
}

/// Read and validate `subjectNN.json` or `average.json`.
pub fn load(path: impl AsRef<Path>) -> Result<SubjectFile, SubjectError> {
    let path = path.as_ref();
    from_json_str(&read(path)?, path)
}

// ---------------------------------------------------------------------------
// study_tables.json
// ---------------------------------------------------------------------------

/// The model's 35 muscle names, in Table 4-4 order.
pub const MODEL_MUSCLES: [&str; 35] = [
    "Soleus",
    "Gastrocnemius",
    "FlexorDigitorumLongus",
    "FlexorHallucisLongus",
    "TibialisPosterior",
    "PeroneusBrevis",
    "TibialisAnterior",
    "ExtensorDigitorumLongus",
    "ExtensorHallucisLongus",
    "Sartorius",
    "Gracilis",
    "VastusLateralis",
    "VastusMedialis",
    "VastusIntermedius",
    "RectusFemoris",
    "Semitendinosus",
    "Semimembranosus",
    "BicepsFemorisCaputLongum",
    "BicepsFemorisCaputBreve",
    "Iliopsoas",
    "AdductorLongus",
    "AdductorMagnus1",
    "AdductorMagnus2",
    "AdductorMagnus3",
    "GluteusMinimus1",
    "GluteusMinimus2",
    "GluteusMinimus3",
    "GluteusMedius1",
    "GluteusMedius2",
    "GluteusMedius3",
    "GluteusMaximus1",
    "GluteusMaximus2",
    "GluteusMaximus3",
    "TensorFasciaeLatae",
    "Piriformis",
];

/// Strength-factor groups of Table 4-1 / 4-2.
pub const GROUPS: [&str; 4] = ["knee_flexors", "knee_extensors", "hip_abductors", "hip_adductors"];

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyTables {
    pub source: String,
    /// Table 3-1 Mean and sd rows (keys as [`Anthropometry`] fields).
    pub table_3_1: SummaryRows,
    /// Table 3-4 Mean and sd rows (keys as [`Segments`] fields).
    pub table_3_4: SummaryRows,
    /// Table 3-5 Mean and sd rows (keys as [`MvcForces`] fields), N.
    pub table_3_5: SummaryRows,
    pub table_3_6: Table36,
    pub table_3_7: Table37,
    pub table_3_8: Table38,
    pub table_4_1: Table41,
    pub table_4_2: Table42,
    pub table_4_3: Table43,
    pub table_4_4: Table44,
    pub table_a2: TableA2,
}

/// Printed Mean and sd (sample standard deviation) rows of a per-subject table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SummaryRows {
    pub source: String,
    pub units: String,
    pub mean: BTreeMap<String, f64>,
    pub sd: BTreeMap<String, f64>,
}

/// Peak resultant foot-plate force (N) per subject and maximal condition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table36 {
    pub source: String,
    pub units: String,
    /// subject id -> condition -> N.
    pub subjects: BTreeMap<String, BTreeMap<String, f64>>,
    pub mean: BTreeMap<String, f64>,
    pub sd: BTreeMap<String, f64>,
}

/// Mean EMG (fraction) per channel in each MVC test.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table37 {
    pub source: String,
    pub units: String,
    /// channel -> MVC test -> fraction.
    pub activation: BTreeMap<String, BTreeMap<String, f64>>,
}

/// Mean RF, VL, VM activation in the maximal conditions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table38 {
    pub source: String,
    pub units: String,
    /// condition -> channel -> fraction.
    pub activation: BTreeMap<String, BTreeMap<String, f64>>,
}

/// Muscle groups for strength scaling.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table41 {
    pub source: String,
    /// group -> the printed muscle list.
    pub printed: BTreeMap<String, String>,
    /// group -> EMG channels the group's factor comes from.
    pub emg_channels: BTreeMap<String, Vec<String>>,
    /// model muscle name -> group.
    pub muscle_group: BTreeMap<String, String>,
    pub note: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table42 {
    pub source: String,
    pub units: String,
    pub subjects: BTreeMap<String, StrengthFactors>,
}

/// One Table 4-3 column (a maximal condition).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table43Column {
    /// Printed "Hip extension angle"; the same quantity as Appendix C "Hip Flex. Angle".
    pub hip_extension_angle_deg: f64,
    pub hip_abduction_angle_deg: f64,
    pub knee_angle_deg: f64,
    pub ankle_angle_deg: f64,
    #[serde(rename = "force_x_N")]
    pub force_x_n: f64,
    #[serde(rename = "force_y_N")]
    pub force_y_n: f64,
    #[serde(rename = "torque_z_Nm")]
    pub torque_z_nm: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table43 {
    pub source: String,
    pub units: String,
    pub row_labels: BTreeMap<String, String>,
    /// condition -> column.
    pub columns: BTreeMap<String, Table43Column>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table44Muscle {
    /// The row name printed in Table 4-4.
    pub table_name: String,
    /// condition -> predicted force, N.
    #[serde(rename = "forces_N")]
    pub forces_n: BTreeMap<String, f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table44 {
    pub source: String,
    pub units: String,
    pub split: String,
    pub table_order: Vec<String>,
    /// model muscle name -> row.
    pub muscles: BTreeMap<String, Table44Muscle>,
}

/// Table A2: the muscles' characteristic curves (after Delp 1990), as `*MAT_156` takes them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableA2 {
    pub source: String,
    pub after: String,
    pub curves: TableA2Curves,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableA2Curves {
    /// Active force over strength against stretch ratio l/l0.
    pub active_force_length: TableA2Curve,
    /// Active force over strength against strain rate over its maximum (lengthening > 0).
    pub active_force_velocity: TableA2Curve,
    /// Passive force over strength against stretch ratio l/l0.
    pub passive_force_length: TableA2Curve,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableA2Curve {
    /// The column's printed heading.
    pub table_column: String,
    /// What the abscissa is (the printed caption says strain; the numbers are stretch ratios).
    pub x: String,
    pub y: String,
    /// (x, y) as printed, x increasing.
    pub points: Vec<[f64; 2]>,
}

impl TableA2Curves {
    pub fn named(&self) -> [(&'static str, &TableA2Curve); 3] {
        [("active_force_length", &self.active_force_length), ("active_force_velocity", &self.active_force_velocity), ("passive_force_length", &self.passive_force_length)]
    }
}

/// The study's tables as committed (`subjects/study_tables.json`), in the binary.
pub const EMBEDDED_STUDY_TABLES: &str = include_str!("../subjects/study_tables.json");

/// [`EMBEDDED_STUDY_TABLES`], parsed and validated once.
pub fn embedded_study_tables() -> &'static StudyTables {
    static TABLES: std::sync::OnceLock<StudyTables> = std::sync::OnceLock::new();
    TABLES.get_or_init(|| {
        let path = Path::new("subjects/study_tables.json (embedded)");
        let t: StudyTables = serde_json::from_str(EMBEDDED_STUDY_TABLES).expect("the committed study_tables.json parses");
        t.validate(path).expect("the committed study_tables.json is valid");
        t
    })
}

fn check_maximal_keys<T>(v: &V<'_>, field: &str, m: &BTreeMap<String, T>) -> Result<(), SubjectError> {
    for k in m.keys() {
        let c: Condition = k.parse().map_err(|e: String| v.err(format!("{field}.{k}"), e))?;
        if c.level != Level::Max {
            return Err(v.err(format!("{field}.{k}"), "not a maximal condition"));
        }
    }
    for c in Condition::maximal() {
        if !m.contains_key(&c.to_string()) {
            return Err(v.err(field, format!("missing condition {c}")));
        }
    }
    Ok(())
}

fn check_subject_keys<T>(v: &V<'_>, field: &str, m: &BTreeMap<String, T>) -> Result<(), SubjectError> {
    for k in m.keys() {
        if subject_number(k).is_none() {
            return Err(v.err(format!("{field}.{k}"), "not a subject id"));
        }
    }
    if m.len() != STUDY_SUBJECTS {
        return Err(v.err(field, format!("{} subjects, expected {STUDY_SUBJECTS}", m.len())));
    }
    Ok(())
}

impl StudyTables {
    pub fn validate(&self, path: &Path) -> Result<(), SubjectError> {
        let v = V { path };
        for (name, t) in [("table_3_1", &self.table_3_1), ("table_3_4", &self.table_3_4), ("table_3_5", &self.table_3_5)] {
            for (row, m) in [("mean", &t.mean), ("sd", &t.sd)] {
                for (k, x) in m {
                    v.nonneg(&format!("{name}.{row}.{k}"), *x, "value")?;
                }
            }
        }
        let t = &self.table_3_6;
        check_subject_keys(&v, "table_3_6.subjects", &t.subjects)?;
        for (s, m) in &t.subjects {
            check_maximal_keys(&v, &format!("table_3_6.subjects.{s}"), m)?;
            for (c, x) in m {
                v.nonneg(&format!("table_3_6.subjects.{s}.{c}"), *x, "force")?;
            }
        }
        for (name, m) in [("mean", &t.mean), ("sd", &t.sd)] {
            check_maximal_keys(&v, &format!("table_3_6.{name}"), m)?;
            for (c, x) in m {
                v.nonneg(&format!("table_3_6.{name}.{c}"), *x, "force")?;
            }
        }
        for (ch, m) in &self.table_3_7.activation {
            if !EmgChannel::ALL.iter().any(|c| c.as_str() == ch) {
                return Err(v.err(format!("table_3_7.activation.{ch}"), "unknown EMG channel"));
            }
            for (test, x) in m {
                let f = format!("table_3_7.activation.{ch}.{test}");
                if !matches!(v.test_name(&f, test)?, TestName::Mvc(_)) {
                    return Err(v.err(f, "not an MVC test"));
                }
                v.fraction(&f, *x, 0.0)?;
            }
        }
        check_maximal_keys(&v, "table_3_8.activation", &self.table_3_8.activation)?;
        for (c, m) in &self.table_3_8.activation {
            for (ch, x) in m {
                v.fraction(&format!("table_3_8.activation.{c}.{ch}"), *x, 0.0)?;
            }
        }
        for (m, g) in &self.table_4_1.muscle_group {
            if !MODEL_MUSCLES.contains(&m.as_str()) {
                return Err(v.err(format!("table_4_1.muscle_group.{m}"), "unknown model muscle"));
            }
            if !GROUPS.contains(&g.as_str()) {
                return Err(v.err(format!("table_4_1.muscle_group.{m}"), format!("unknown group {g:?}")));
            }
        }
        check_subject_keys(&v, "table_4_2.subjects", &self.table_4_2.subjects)?;
        for (s, f) in &self.table_4_2.subjects {
            for (g, x) in [
                ("knee_flexors", f.knee_flexors),
                ("knee_extensors", f.knee_extensors),
                ("hip_abductors", f.hip_abductors),
                ("hip_adductors", f.hip_adductors),
            ] {
                v.positive(&format!("table_4_2.subjects.{s}.{g}"), x, "strength factor")?;
            }
        }
        check_maximal_keys(&v, "table_4_3.columns", &self.table_4_3.columns)?;
        for (c, col) in &self.table_4_3.columns {
            let p = format!("table_4_3.columns.{c}");
            for (f, x) in [
                ("hip_extension_angle_deg", col.hip_extension_angle_deg),
                ("hip_abduction_angle_deg", col.hip_abduction_angle_deg),
                ("knee_angle_deg", col.knee_angle_deg),
                ("ankle_angle_deg", col.ankle_angle_deg),
                ("torque_z_Nm", col.torque_z_nm),
            ] {
                v.finite(&format!("{p}.{f}"), x)?;
            }
            v.nonneg(&format!("{p}.force_x_N"), col.force_x_n, "force")?;
            v.nonneg(&format!("{p}.force_y_N"), col.force_y_n, "force")?;
        }
        let t44 = &self.table_4_4;
        for m in MODEL_MUSCLES {
            if !t44.muscles.contains_key(m) {
                return Err(v.err("table_4_4.muscles", format!("missing muscle {m}")));
            }
        }
        for (m, row) in &t44.muscles {
            let p = format!("table_4_4.muscles.{m}");
            if !MODEL_MUSCLES.contains(&m.as_str()) {
                return Err(v.err(p, "unknown model muscle"));
            }
            check_maximal_keys(&v, &format!("{p}.forces_N"), &row.forces_n)?;
            for (c, x) in &row.forces_n {
                v.nonneg(&format!("{p}.forces_N.{c}"), *x, "force")?;
            }
        }
        for (name, c) in self.table_a2.curves.named() {
            let p = format!("table_a2.curves.{name}.points");
            if c.points.len() < 2 {
                return Err(v.err(p, "want at least 2 points"));
            }
            for (i, [x, y]) in c.points.iter().enumerate() {
                v.finite(&format!("{p}[{i}][0]"), *x)?;
                v.nonneg(&format!("{p}[{i}][1]"), *y, "force ratio")?;
                if i > 0 && *x <= c.points[i - 1][0] {
                    return Err(v.err(format!("{p}[{i}][0]"), "abscissae must increase"));
                }
            }
        }
        Ok(())
    }
}

/// Read and validate `study_tables.json`.
pub fn load_study_tables(path: impl AsRef<Path>) -> Result<StudyTables, SubjectError> {
    let path = path.as_ref();
    let text = read(path)?;
    let t: StudyTables =
        serde_json::from_str(&text).map_err(|source| SubjectError::Parse { path: path.to_path_buf(), source })?;
    t.validate(path)?;
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eighteen_test_names_round_trip() {
        let all = TestName::all();
        assert_eq!(all.len(), 18);
        for t in &all {
            assert_eq!(t.to_string().parse::<TestName>().unwrap(), *t);
        }
        let c: Condition = "one_foot_braking_max_90".parse().unwrap();
        assert_eq!(c, Condition { task: Task::OneFootBraking, level: Level::Max, knee_target_deg: 90 });
        assert!("one_foot_braking_max_95".parse::<TestName>().is_err());
        assert!("knee_extension".parse::<Condition>().is_err());
    }

    #[test]
    fn trial_labels() {
        let t = |s: &str| TestName::from_trial_label(s).unwrap().to_string();
        assert_eq!(t("knee extension"), "knee_extension");
        assert_eq!(t("knee 90 Max. (one-foot)"), "one_foot_braking_max_90");
        assert_eq!(t("knee 105 Max (braking)"), "one_foot_braking_max_105");
        assert!(TestName::from_trial_label("ankle flexion").is_err());
        assert!(TestName::from_trial_label("knee 95 Max. (braking)").is_err());
    }
}

// Request structs are read from JSON objects only (see `input::ObjectsOnly`).
crate::objects_only!(Segments, MvcForces);
