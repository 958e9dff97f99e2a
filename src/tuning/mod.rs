//! Per-subject strength tuning from MVC tests and EMG (study section 4.3,
//! Tables 4-1 and 4-2, Appendix D).
//!
//! For each Appendix D channel (RF, VL, VM, AL, BFLH, BFSH, GMED, GMAX) the
//! trial that held the channel's maximum EMG (`emg_max[ch].test`) is simulated
//! on the model scaled to the subject (segments, mass) with the BASELINE
//! strengths (Table A1, all factors 1) and min/max recruitment:
//!
//! - an MVC test ([`mvc`]): the subject's Table 3-5 force through the belt;
//! - a braking/bracing condition: the prediction conventions
//!   (`tasks::request::parse` of a task request built from the subject's
//!   condition: seed posture, pedal loads, default supports).
//!
//! The channel's model activation is `tasks::channels::channel_activation`
//! (GMED and GMAX: the three parts' total force over their total strength,
//! the strength-weighted mean activation, since a surface electrode samples
//! the whole muscle); it may exceed 1. ratio = model / measured. Group
//! factors are Table 4-1's averages of the ratios: knee flexors BFLH, BFSH;
//! knee extensors RF, VL, VM; hip abductors GMED, GMAX; hip adductors AL.
//!
//! Under min/max a channel's muscle may sit below the level beta (the largest
//! activation), e.g. GluteusMedius1 idle in hip abduction; each channel says
//! whether it is at the level: `at_max_level` when its activation is within
//! [`AT_LEVEL_REL_TOL`] of beta.
//!
//! A channel whose muscle is idle in its trial (activation <= [`IDLE_REL`] x beta; AL in the
//! knee flexion test of subjects 6, 9 and 10) is reported with `used: false` and left out of
//! its group's factor, with a warning (its ratio 0 would zero the group's strength).
//!
//! Bad channel inputs (missing or unknown trial, a trial without the data to
//! simulate it, measured activation missing, <= 0 or > 1, a failed solve) do
//! not stop the tuning: the channel is left out with a message in `warnings`
//! and a group left without channels gets factor 1.0 with a warning.
//! Structural input errors (missing mass, wrong types) are a [`FieldError`].
//! Deterministic: the same input gives the identical output.

pub mod capacity;
pub mod from_session;
pub mod mvc;
pub mod report;

use crate::tasks::request::{SeatModel, DEFAULT_TASK_SEAT};
use crate::geometry::Workspace;
use crate::input::{self, join, FieldError};
use crate::subjects::Segments;
use crate::tasks::request::Anthropometry;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use utoipa::ToSchema;
use crate::model::{Group, Model, SegmentLengths, Side};
use crate::recruit::RecruitSettings;
use crate::subjects::{Condition, MvcTest, TestName};
use crate::tasks::channels::{channel_activation, channel_muscles};
use crate::tasks::conventions::{Pedal, SeedPosture};
use crate::tasks::request::{PredictionRequest, Posture, Strength, TaskRequest};
use crate::tasks::{self, Solution};
use mvc::BeltPositions;
use serde_json::Value;

/// The eight channels of Appendix D, in its row order.
pub const TUNING_CHANNELS: [&str; 8] = crate::study::Channel::APPENDIX_D_NAMES;

/// Table 4-1's groups in Table 4-2's column order, with their EMG channels.
pub const GROUP_CHANNELS: [(Group, &[&str]); 4] = [
    (Group::KneeFlexors, &["BFLH", "BFSH"]),
    (Group::KneeExtensors, &["RF", "VL", "VM"]),
    (Group::HipAbductors, &["GMED", "GMAX"]),
    (Group::HipAdductors, &["AL"]),
];

/// A channel is at the min/max level when its activation >= beta * (1 - AT_LEVEL_REL_TOL).
pub const AT_LEVEL_REL_TOL: f64 = 1e-4;
/// The factor of a group that has no tuned channel: the baseline strength, unchanged.
pub const FALLBACK_FACTOR: f64 = 1.0;

/// A channel whose model activation is at most this fraction of its trial's level beta is idle
/// in the trial (e.g. AdductorLongus in the knee flexion test, where the rig holds the hip; the
/// solver leaves such muscles at 0 or at round-off, ~1e-5 of beta): its ratio would be about 0, and
/// a group factor near 0 would remove the group's strength, so it is reported but left out of the
/// group factor, with a warning.
pub const IDLE_REL: f64 = 1e-3;

/// One channel's `emg_max` entry as given (each part may be missing or bad: checked when tuning).
#[derive(Clone, Debug, PartialEq)]
pub struct ChannelInput {
    pub channel: String,
    /// Appendix D "Trial" label, e.g. "knee 90 Max. (one-foot)".
    pub trial_label: Option<String>,
    /// Test name, e.g. "knee_extension" or "one_foot_braking_max_90"; takes precedence over the label.
    pub test: Option<String>,
    pub activation: Option<f64>,
    /// Why the entry could not be read (not an object, activation not a number, ...).
    pub problem: Option<String>,
}

/// One braking/bracing condition of the subject (the data a braking trial needs).
#[derive(Clone, Debug, PartialEq)]
pub struct ConditionInput {
    pub condition: Condition,
    pub pedal: Pedal,
    pub posture: SeedPosture,
}

/// Everything the tuning reads from a subject.
#[derive(Clone, Debug, PartialEq)]
pub struct TuningInput {
    pub id: Option<String>,
    pub mass_kg: f64,
    pub stature_cm: f64,
    pub segments: SegmentLengths,
    /// Table 3-5 peak forces, N, in `MvcTest::ALL` order; None when not given.
    pub mvc_forces_n: [Option<f64>; 6],
    pub conditions: Vec<ConditionInput>,
    /// `emg_max` entries in input order (unknown channel names are warned about).
    pub channels: Vec<ChannelInput>,
    pub belts: BeltPositions,
    /// The rig's seat under the thigh in the braking trials and the hip extension
    /// test (`mvc::seat`); the tasks' default seat unless set.
    pub seat: SeatModel,
}

/// One tuned channel.
#[derive(Clone, Debug, PartialEq)]
pub struct ChannelResult {
    pub channel: &'static str,
    pub group: Group,
    /// Test name of the simulated trial.
    pub trial: String,
    pub trial_label: Option<String>,
    pub measured_activation: f64,
    pub model_activation: f64,
    pub ratio: f64,
    /// Largest activation of the trial's solve (the min/max level).
    pub beta: f64,
    pub at_max_level: bool,
    /// Whether the ratio enters the group factor (false: the channel is idle in its trial).
    pub used: bool,
    /// The channel's model muscles and their activations.
    pub muscles: Vec<(String, f64)>,
}

/// One simulated trial.
#[derive(Clone, Debug, PartialEq)]
pub struct TrialResult {
    pub trial: String,
    pub beta: f64,
    /// Generalized forces demanded of muscles and supports, d = -Q, N m (right leg).
    pub demand_nm: [f64; 6],
    /// Belt force for an MVC test, N.
    pub belt_force_n: Option<f64>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct GroupFactor {
    pub group: Group,
    pub factor: f64,
    /// Channels averaged (empty: fallback 1.0).
    pub channels: Vec<&'static str>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct TuningResult {
    pub channels: Vec<ChannelResult>,
    pub group_factors: Vec<GroupFactor>,
    pub trials: Vec<TrialResult>,
    pub warnings: Vec<String>,
}

impl TuningResult {
    pub fn factor(&self, g: Group) -> f64 {
        self.group_factors.iter().find(|f| f.group == g).map(|f| f.factor).unwrap_or(FALLBACK_FACTOR)
    }
    pub fn channel(&self, ch: &str) -> Option<&ChannelResult> {
        self.channels.iter().find(|c| c.channel == ch)
    }
}

fn group_of(ch: &str) -> Option<Group> {
    GROUP_CHANNELS.iter().find(|(_, chs)| chs.contains(&ch)).map(|(g, _)| *g)
}

fn mvc_index(t: MvcTest) -> usize {
    MvcTest::ALL.iter().position(|&m| m == t).expect("MvcTest::ALL lists every test")
}

/// The outcome of one trial's simulation (shared by the channels that use it).
struct Simulated {
    solution: Solution,
    model: Model,
    summary: TrialResult,
}

/// Simulate one trial with baseline strengths. Err: the reason, for the channel warnings.
fn simulate(scaled: &Model, base: &Model, input: &TuningInput, test: TestName, ws: &mut Workspace) -> Result<Simulated, String> {
    let settings = RecruitSettings::default();
    match test {
        TestName::Mvc(m) => {
            let f = input.mvc_forces_n[mvc_index(m)].ok_or_else(|| format!("no MVC force for {} (mvc_forces_N.{})", m.as_str(), m.as_str()))?;
            let strengths = Strength::default().strengths(scaled, Side::Right);
            let mut case = mvc::load_case(scaled, ws, m, f, strengths, &input.belts);
            if input.seat == SeatModel::None {
                case.legs[0].seat = None;
            }
            let demand_nm = mvc::demand(scaled, ws, &case, 0);
            let solution = tasks::solve(scaled, &case, ws, &settings).map_err(|e| e.to_string())?;
            let beta = solution.legs[0].recruitment.max_activation;
            Ok(Simulated { solution, model: scaled.clone(), summary: TrialResult { trial: test.to_string(), beta, demand_nm, belt_force_n: Some(f) } })
        }
        TestName::Condition(c) => {
            let ci = input.conditions.iter().find(|x| x.condition == c).ok_or_else(|| format!("the trial {c} is not among the subject's conditions"))?;
            let req = braking_request(input, ci);
            let (model, case) = req.load_case(base).map_err(|e| format!("conditions[{c}]: {e}"))?;
            let mut ws2 = Workspace::new(&model);
            let demand_nm = mvc::demand(&model, &mut ws2, &case, 0);
            let solution = tasks::solve(&model, &case, &mut ws2, &settings).map_err(|e| e.to_string())?;
            let beta = solution.legs[0].recruitment.max_activation;
            Ok(Simulated { solution, model, summary: TrialResult { trial: test.to_string(), beta, demand_nm, belt_force_n: None } })
        }
    }
}

/// The prediction request of a braking/bracing trial: the subject, the condition's seed posture and pedal, baseline strength.
pub fn braking_request(input: &TuningInput, c: &ConditionInput) -> PredictionRequest {
    let s = &input.segments;
    PredictionRequest::Task(TaskRequest {
        subject: Some(Anthropometry {
            mass_kg: input.mass_kg,
            stature_cm: input.stature_cm,
            hip_to_hip_cm: crate::util::shift10(s.hip_to_hip_m, 2),
            femur_cm: crate::util::shift10(s.femur_m, 2),
            leg_cm: crate::util::shift10(s.leg_m, 2),
        }),
        strength: None,
        subject_id: None,
        profile: None,
        task: c.condition.task,
        posture: Posture::Seed(c.posture),
        pedal: c.pedal,
        criterion: Default::default(),
        power: None,
        bounds: None,
        supports: None,
        seatback_deg: None,
        gravity: None,
        foot_centre_calcn_m: None,
        seat: Some(input.seat),
        seat_friction: None,
        seat_point_fraction: None,
        emg: None,
        emg_use: None,
        session_id: None,
        trial: None,
    })
}

/// A channel's trial after checking its entry: the test and the measured activation.
fn check_channel(ci: &ChannelInput) -> Result<(TestName, f64), String> {
    let ch = &ci.channel;
    if let Some(p) = &ci.problem {
        return Err(format!("{ch}: {p}; channel not tuned"));
    }
    let test = match (&ci.test, &ci.trial_label) {
        (Some(t), _) => t.parse::<TestName>().map_err(|_| format!("{ch}: unknown trial \"{t}\" in emg_max.{ch}.test (expected an MVC test such as knee_extension or a condition such as one_foot_braking_max_90); channel not tuned"))?,
        (None, Some(l)) => TestName::from_trial_label(l).map_err(|_| format!("{ch}: unknown trial label \"{l}\" in emg_max.{ch}.trial; channel not tuned"))?,
        (None, None) => return Err(format!("{ch}: no trial (emg_max.{ch}.test or .trial is missing); channel not tuned")),
    };
    let a = ci.activation.ok_or_else(|| format!("{ch}: no measured activation (emg_max.{ch}.activation is missing); channel not tuned"))?;
    if !a.is_finite() || a <= 0.0 || a > 1.0 {
        return Err(format!("{ch}: measured activation {a} in emg_max.{ch}.activation must be above 0 and at most 1; channel not tuned"));
    }
    Ok((test, a))
}

/// Tune one subject (see the module documentation). `base` is the unscaled model.
pub fn tune(base: &Model, input: &TuningInput) -> Result<TuningResult, FieldError> {
    let scaled = base
        .scaled(&input.segments, Some(input.mass_kg))
        .map_err(|e| FieldError::new("segments", FieldError::from(e).reason))?;
    let mut ws = Workspace::new(&scaled);
    let mut warnings = Vec::new();
    for ci in &input.channels {
        if !TUNING_CHANNELS.contains(&ci.channel.as_str()) {
            warnings.push(format!("{}: not a tuning channel (expected one of {}); ignored", ci.channel, TUNING_CHANNELS.join(", ")));
        }
    }
    // Trials are simulated once each, in the order the channels first need them.
    let mut sims: Vec<(TestName, Result<Simulated, String>)> = Vec::new();
    let mut channels = Vec::new();
    for ch in TUNING_CHANNELS {
        let entries: Vec<&ChannelInput> = input.channels.iter().filter(|c| c.channel == ch).collect();
        let ci = match entries.as_slice() {
            [] => {
                warnings.push(format!("{ch}: no emg_max entry; channel not tuned"));
                continue;
            }
            [one] => *one,
            [first, ..] => {
                warnings.push(format!("{ch}: {} emg_max entries; the first is used", entries.len()));
                *first
            }
        };
        let (test, measured) = match check_channel(ci) {
            Ok(x) => x,
            Err(w) => {
                warnings.push(w);
                continue;
            }
        };
        if !sims.iter().any(|(t, _)| *t == test) {
            let s = simulate(&scaled, base, input, test, &mut ws);
            sims.push((test, s));
        }
        let sim = match &sims.iter().find(|(t, _)| *t == test).expect("just simulated").1 {
            Ok(s) => s,
            Err(e) => {
                warnings.push(format!("{ch}: trial {test} could not be simulated: {e}; channel not tuned"));
                continue;
            }
        };
        let leg = &sim.solution.legs[0];
        let forces: Vec<f64> = leg.recruitment.forces.iter().copied().collect();
        let model_activation = channel_activation(&sim.model, leg.side, ch, &forces, &leg.strengths).expect("tuning channels have model muscles");
        let beta = leg.recruitment.max_activation;
        let muscles = channel_muscles(ch)
            .expect("tuning channels have model muscles")
            .iter()
            .map(|m| {
                let i = sim.model.muscle_names.iter().position(|n| n == m).expect("channel muscles are Table A1 names");
                (m.to_string(), leg.recruitment.activations[i])
            })
            .collect();
        let used = model_activation > IDLE_REL * beta;
        if !used {
            warnings.push(format!(
                "{ch}: the model's {} is idle in the trial {test} (activation {model_activation:.1e}; the trial's level is {beta:.3}); its ratio {:.1e} is left out of the {} factor",
                channel_muscles(ch).expect("tuning channels have model muscles").join(", "),
                model_activation / measured,
                group_of(ch).expect("every tuning channel is in a group").name()
            ));
        }
        channels.push(ChannelResult {
            channel: ch,
            group: group_of(ch).expect("every tuning channel is in a group"),
            trial: test.to_string(),
            trial_label: ci.trial_label.clone(),
            measured_activation: measured,
            model_activation,
            ratio: model_activation / measured,
            beta,
            at_max_level: model_activation >= beta * (1.0 - AT_LEVEL_REL_TOL),
            used,
            muscles,
        });
    }
    let mut group_factors = Vec::new();
    for (g, chs) in GROUP_CHANNELS {
        let used: Vec<&ChannelResult> = channels.iter().filter(|c| c.used && chs.contains(&c.channel)).collect();
        if used.is_empty() {
            warnings.push(format!("{}: no channel tuned (needs {}); factor falls back to {FALLBACK_FACTOR:.1}", g.name(), chs.join(", ")));
            group_factors.push(GroupFactor { group: g, factor: FALLBACK_FACTOR, channels: Vec::new() });
        } else {
            let factor = used.iter().map(|c| c.ratio).sum::<f64>() / used.len() as f64;
            group_factors.push(GroupFactor { group: g, factor, channels: used.iter().map(|c| c.channel).collect() });
        }
    }
    let trials = sims.into_iter().filter_map(|(_, s)| s.ok().map(|s| s.summary)).collect();
    Ok(TuningResult { channels, group_factors, trials, warnings })
}

/// The four strength factors a tuning gives, per Table 4-1 group: each multiplies the group's Table A1 strengths.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct TunedGroupFactors {
    pub knee_flexors: f64,
    pub knee_extensors: f64,
    pub hip_abductors: f64,
    pub hip_adductors: f64,
}

impl TunedGroupFactors {
    pub fn get(&self, g: Group) -> f64 {
        match g {
            Group::KneeFlexors => self.knee_flexors,
            Group::KneeExtensors => self.knee_extensors,
            Group::HipAbductors => self.hip_abductors,
            Group::HipAdductors => self.hip_adductors,
        }
    }
}

/// A profile's factors as a request's strength groups (all four given).
impl From<TunedGroupFactors> for crate::tasks::request::GroupFactors {
    fn from(t: TunedGroupFactors) -> Self {
        crate::tasks::request::GroupFactors::all(|g| t.get(g))
    }
}

/// One EMG channel's comparison in the tuning.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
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
    pub group: Group,
    /// The trial's min/max level (largest activation), dimensionless; may exceed 1.
    pub beta: f64,
    /// Whether the channel's muscle sits at the min/max level (within 1e-4 relative of beta).
    pub at_max_level: bool,
    /// Whether the ratio enters the group factor (false: the muscle is idle in its trial).
    pub used: bool,
    /// Activation of each model muscle behind the channel, dimensionless.
    pub muscle_activations: BTreeMap<String, f64>,
    /// The study's own label of the trial (Appendix D), when given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trial_label: Option<String>,
}

/// A tuning's answer: what `legforce tune` prints and the service stores with a profile.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[schema(as = TuningResult)]
pub struct TuningReport {
    pub channels: Vec<TuningChannel>,
    pub group_factors: TunedGroupFactors,
    pub warnings: Vec<String>,
}

impl TuningReport {
    pub fn new(r: &TuningResult) -> TuningReport {
        let channels = r
            .channels
            .iter()
            .map(|c| TuningChannel {
                channel: c.channel.to_string(),
                trial: c.trial.clone(),
                measured_activation: c.measured_activation,
                model_activation: c.model_activation,
                ratio: c.ratio,
                group: c.group,
                beta: c.beta,
                at_max_level: c.at_max_level,
                used: c.used,
                muscle_activations: c.muscles.iter().cloned().collect(),
                trial_label: c.trial_label.clone(),
            })
            .collect();
        let f = |g| r.factor(g);
        let group_factors = TunedGroupFactors {
            knee_flexors: f(Group::KneeFlexors),
            knee_extensors: f(Group::KneeExtensors),
            hip_abductors: f(Group::HipAbductors),
            hip_adductors: f(Group::HipAdductors),
        };
        TuningReport { channels, group_factors, warnings: r.warnings.clone() }
    }
}

/// The result as the CLI and the service print it.
pub fn to_json(r: &TuningResult) -> Value {
    serde_json::to_value(TuningReport::new(r)).expect("a tuning report serialises")
}

/// A tuning request to its report: the engine the CLI and the service call.
pub fn tune_request(model: &Model, req: &TuningRequest) -> Result<TuningReport, FieldError> {
    Ok(TuningReport::new(&tune(model, &req.checked()?)?))
}

/// Tuning input (a subjects/ file's shape) to `{"channels":[...],"group_factors":{...},"warnings":[...]}`.
pub fn tune_value(model: &Model, input: &Value) -> Result<Value, FieldError> {
    let parsed = parse_input(input)?;
    Ok(to_json(&tune(model, &parsed)?))
}

/// Tuning input: the shape of a `subjects/subjectNN.json` file (subjects/README.md),
/// so a study subject file tunes as it is. `id`, `source`, `study`, the study's
/// extra anthropometry and each condition's `task`, `level`, `knee_target_deg`,
/// `emg` and `source` are accepted and not used.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct TuningRequest {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub id: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
    /// The study's own results for the subject (a subjects/ file carries them; not used).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub study: Option<BTreeMap<String, Value>>,
    pub anthropometry: TuningAnthropometry,
    pub segments: Segments,
    /// Peak force of each MVC test, N (0 to 10000); a test left out cannot tune its channels.
    pub mvc_forces_N: MvcForcesGiven,
    /// The braking/bracing conditions a channel's maximum may have come from.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub conditions: Vec<TuningCondition>,
    /// Per EMG channel (the eight of Appendix D: RF, VL, VM, AL, BFLH, BFSH, GMED, GMAX):
    /// the trial that held its maximum EMG and the activation measured there.
    /// A bad or missing entry leaves its channel untuned with a warning.
    pub emg_max: BTreeMap<String, EmgMaxEntry>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tuning: Option<TuningOptions>,
}

/// The subject's body: mass and stature as [`Anthropometry`] takes them (the same
/// rule), plus the study's other measures (Table 3-1), accepted and not used.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct TuningAnthropometry {
    #[schema(example = 73.3, minimum = 20.0, maximum = 300.0)]
    pub mass_kg: f64,
    #[schema(example = 178.2, minimum = 100.0, maximum = 250.0)]
    pub stature_cm: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub age_yr: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub knee_height_cm: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub buttock_knee_length_cm: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hip_breadth_cm: Option<f64>,
}

/// MVC peak forces, N, each optional.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct MvcForcesGiven {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0, maximum = 10000.0)]
    pub knee_extension: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0, maximum = 10000.0)]
    pub knee_flexion: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0, maximum = 10000.0)]
    pub hip_extension: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0, maximum = 10000.0)]
    pub hip_flexion: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0, maximum = 10000.0)]
    pub hip_abduction: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0, maximum = 10000.0)]
    pub hip_adduction: Option<f64>,
}

impl MvcForcesGiven {
    /// In `MvcTest::ALL` order.
    fn values(&self) -> [Option<f64>; 6] {
        [self.knee_extension, self.knee_flexion, self.hip_extension, self.hip_flexion, self.hip_abduction, self.hip_adduction]
    }
}

impl From<&crate::subjects::MvcForces> for MvcForcesGiven {
    fn from(m: &crate::subjects::MvcForces) -> Self {
        MvcForcesGiven {
            knee_extension: Some(m.knee_extension),
            knee_flexion: Some(m.knee_flexion),
            hip_extension: Some(m.hip_extension),
            hip_flexion: Some(m.hip_flexion),
            hip_abduction: Some(m.hip_abduction),
            hip_adduction: Some(m.hip_adduction),
        }
    }
}

/// One braking/bracing condition of the subject: what its simulation needs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct TuningCondition {
    /// A condition name, `{one_foot_braking,two_foot_bracing}_{max,half}_{120,105,90}`.
    #[schema(example = "one_foot_braking_max_90", pattern = "^(one_foot_braking|two_foot_bracing)_(max|half)_(120|105|90)$")]
    pub test: String,
    pub pedal: Pedal,
    pub posture: SeedPosture,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub task: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub level: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub knee_target_deg: Option<f64>,
    /// Measured activation per EMG channel (not used by the tuning).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub emg: Option<BTreeMap<String, f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
}

/// A channel's maximum: the trial (a test name, or the Appendix D label) and the activation.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct EmgMaxEntry {
    /// Test name, e.g. knee_extension or one_foot_braking_max_90; takes precedence over `trial`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(example = "knee_extension")]
    pub test: Option<String>,
    /// Appendix D's "Trial" label, e.g. "knee 90 Max. (one-foot)".
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trial: Option<String>,
    /// Measured activation there: above 0 and at most 1 tunes the channel; another value
    /// is accepted and leaves the channel untuned, with a warning (as a missing entry does).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(example = 1.0)]
    pub activation: Option<f64>,
}

/// Where the MVC rig's belts sit, as fractions of the segment from its proximal joint (default 0.9).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(remote = "Self", deny_unknown_fields)]
pub struct TuningOptions {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.3, maximum = 1.0)]
    pub tibia_belt_fraction: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.3, maximum = 1.0)]
    pub femur_belt_fraction: Option<f64>,
}

crate::objects_only!(TuningOptions, TuningRequest, TuningAnthropometry, MvcForcesGiven, TuningCondition, EmgMaxEntry);

impl TuningRequest {
    /// The checked input: the subject's rule of [`Anthropometry::validate`] (fields named as
    /// this shape names them), MVC forces, each condition's pedal and posture, the belts.
    pub fn checked(&self) -> Result<TuningInput, FieldError> {
        let a = Anthropometry {
            mass_kg: self.anthropometry.mass_kg,
            stature_cm: self.anthropometry.stature_cm,
            hip_to_hip_cm: self.segments.hip_to_hip_cm,
            femur_cm: self.segments.femur_cm,
            leg_cm: self.segments.leg_cm,
        };
        a.validate("").map_err(|e| {
            let part = if e.field.ends_with("_kg") || e.field == "stature_cm" { "anthropometry" } else { "segments" };
            FieldError::new(join(part, &e.field), e.reason)
        })?;
        let mvc_forces_n = self.mvc_forces_N.values();
        for (t, f) in MvcTest::ALL.iter().zip(mvc_forces_n) {
            if let Some(f) = f {
                input::check_range(&join("mvc_forces_N", t.as_str()), f, crate::subjects::MVC_FORCE_N, "N")?;
            }
        }
        let mut conditions = Vec::with_capacity(self.conditions.len());
        for (i, c) in self.conditions.iter().enumerate() {
            let field = format!("conditions[{i}]");
            let condition: Condition = c.test.parse().map_err(|e: String| FieldError::new(join(&field, "test"), e))?;
            c.pedal.validate(&join(&field, "pedal"))?;
            c.posture.validate(&join(&field, "posture"))?;
            conditions.push(ConditionInput { condition, pedal: c.pedal, posture: c.posture });
        }
        let channels = self
            .emg_max
            .iter()
            .map(|(ch, e)| ChannelInput { channel: ch.clone(), trial_label: e.trial.clone(), test: e.test.clone(), activation: e.activation, problem: None })
            .collect();
        let mut belts = BeltPositions::default();
        let t = self.tuning.unwrap_or_default();
        for (k, given, slot) in [("tibia_belt_fraction", t.tibia_belt_fraction, &mut belts.tibia), ("femur_belt_fraction", t.femur_belt_fraction, &mut belts.femur)] {
            if let Some(x) = given {
                input::check_range(&join("tuning", k), x, mvc::BELT_FRACTION_RANGE, "(fraction of the segment from its proximal joint)")?;
                *slot = x;
            }
        }
        Ok(TuningInput { id: self.id.clone(), mass_kg: a.mass_kg, stature_cm: a.stature_cm, segments: a.segments(), mvc_forces_n, conditions, channels, belts, seat: DEFAULT_TASK_SEAT })
    }
}

/// Read a tuning input (a subjects/ file's JSON, see [`TuningRequest`]) and check it.
pub fn parse_input(v: &Value) -> Result<TuningInput, FieldError> {
    input::from_value::<TuningRequest>(v.clone())?.checked()
}
