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

use crate::geometry::Workspace;
use crate::input::{self, join, FieldError};
use crate::model::{Group, Model, SegmentLengths, Side};
use crate::recruit::RecruitSettings;
use crate::subjects::{Condition, MvcTest, TestName};
use crate::tasks::channels::{channel_activation, channel_muscles};
use crate::tasks::conventions::{Pedal, SeedPosture};
use crate::tasks::request::{parse_subject, Strength};
use crate::tasks::{self, Solution};
use mvc::BeltPositions;
use serde_json::{json, Map, Value};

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
        self.group_factors.iter().find(|f| f.group == g).map(|f| f.factor).unwrap_or(1.0)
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
            let case = mvc::load_case(scaled, ws, m, f, strengths, &input.belts);
            let demand_nm = mvc::demand(scaled, ws, &case, 0);
            let solution = tasks::solve(scaled, &case, ws, &settings).map_err(|e| e.to_string())?;
            let beta = solution.legs[0].recruitment.max_activation;
            Ok(Simulated { solution, model: scaled.clone(), summary: TrialResult { trial: test.to_string(), beta, demand_nm, belt_force_n: Some(f) } })
        }
        TestName::Condition(c) => {
            let ci = input.conditions.iter().find(|x| x.condition == c).ok_or_else(|| format!("the trial {c} is not among the subject's conditions"))?;
            let req = braking_request(input, ci);
            let (r, model) = tasks::request::parse(&req, base).map_err(|e| format!("conditions[{c}]: {e}"))?;
            let mut ws2 = Workspace::new(&model);
            let demand_nm = mvc::demand(&model, &mut ws2, &r.case, 0);
            let solution = tasks::solve(&model, &r.case, &mut ws2, &settings).map_err(|e| e.to_string())?;
            let beta = solution.legs[0].recruitment.max_activation;
            Ok(Simulated { solution, model, summary: TrialResult { trial: test.to_string(), beta, demand_nm, belt_force_n: None } })
        }
    }
}

/// The prediction request of a braking/bracing trial: the subject, the condition's seed posture and pedal, baseline strength.
pub fn braking_request(input: &TuningInput, c: &ConditionInput) -> Value {
    let s = &input.segments;
    json!({
        "subject": {"mass_kg": input.mass_kg, "stature_cm": input.stature_cm,
                    "hip_to_hip_cm": s.hip_to_hip_m * 100.0, "femur_cm": s.femur_m * 100.0, "leg_cm": s.leg_m * 100.0},
        "task": c.condition.task.as_str(),
        "posture": {"convention": "seed", "hip_flexion": c.posture.hip_flexion, "hip_abduction": c.posture.hip_abduction,
                    "knee": c.posture.knee, "ankle": c.posture.ankle},
        "pedal": {"force_x_N": c.pedal.force_x_n, "force_y_N": c.pedal.force_y_n, "torque_z_Nm": c.pedal.torque_z_nm},
        "criterion": "minmax",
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
            warnings.push(format!("{}: no channel tuned (needs {}); factor falls back to 1.0", g.name(), chs.join(", ")));
            group_factors.push(GroupFactor { group: g, factor: 1.0, channels: Vec::new() });
        } else {
            let factor = used.iter().map(|c| c.ratio).sum::<f64>() / used.len() as f64;
            group_factors.push(GroupFactor { group: g, factor, channels: used.iter().map(|c| c.channel).collect() });
        }
    }
    let trials = sims.into_iter().filter_map(|(_, s)| s.ok().map(|s| s.summary)).collect();
    Ok(TuningResult { channels, group_factors, trials, warnings })
}

/// The result as the CLI and the service print it.
pub fn to_json(r: &TuningResult) -> Value {
    let channels: Vec<Value> = r
        .channels
        .iter()
        .map(|c| {
            let mut o = json!({
                "channel": c.channel,
                "trial": c.trial,
                "measured_activation": c.measured_activation,
                "model_activation": c.model_activation,
                "ratio": c.ratio,
                "group": c.group.name(),
                "beta": c.beta,
                "at_max_level": c.at_max_level,
                "used": c.used,
                "muscle_activations": Value::Object(c.muscles.iter().map(|(n, a)| (n.clone(), json!(a))).collect()),
            });
            if let Some(l) = &c.trial_label {
                o["trial_label"] = json!(l);
            }
            o
        })
        .collect();
    let groups: Map<String, Value> = r.group_factors.iter().map(|g| (g.group.name().to_string(), json!(g.factor))).collect();
    json!({"channels": channels, "group_factors": groups, "warnings": r.warnings})
}

/// Tuning input (a subjects/ file's shape) to `{"channels":[...],"group_factors":{...},"warnings":[...]}`.
pub fn tune_value(model: &Model, input: &Value) -> Result<Value, FieldError> {
    let parsed = parse_input(input)?;
    Ok(to_json(&tune(model, &parsed)?))
}

const TOP_KEYS: &[&str] = &["id", "source", "anthropometry", "segments", "mvc_forces_N", "conditions", "emg_max", "study", "tuning"];
const ANTHRO_KEYS: &[&str] = &["age_yr", "stature_cm", "mass_kg", "knee_height_cm", "buttock_knee_length_cm", "hip_breadth_cm"];
const CONDITION_KEYS: &[&str] = &["test", "task", "level", "knee_target_deg", "pedal", "posture", "emg", "source"];

/// Read a subjects/ file's JSON (id, source, study, conditions[].emg and anthropometry other than
/// mass_kg and stature_cm optional) plus an optional `tuning` object
/// `{"tibia_belt_fraction": 0.9, "femur_belt_fraction": 0.9}`.
pub fn parse_input(v: &Value) -> Result<TuningInput, FieldError> {
    let o = input::object(v, "(body)")?;
    input::only_keys(o, TOP_KEYS, "")?;
    let id = input::optional(o, "id").map(|x| input::string(x, "id").map(str::to_string)).transpose()?;
    if let Some(s) = input::optional(o, "source") {
        input::string(s, "source")?;
    }
    if let Some(s) = input::optional(o, "study") {
        input::object(s, "study")?;
    }
    let an = input::object(input::required(o, "anthropometry", "")?, "anthropometry")?;
    input::only_keys(an, ANTHRO_KEYS, "anthropometry")?;
    let seg = input::object(input::required(o, "segments", "")?, "segments")?;
    input::only_keys(seg, &["hip_to_hip_cm", "femur_cm", "leg_cm"], "segments")?;
    // The request reader checks ranges; its fields are renamed back to this file's.
    let mut subj = Map::new();
    for k in ["mass_kg", "stature_cm"] {
        subj.insert(k.into(), input::required(an, k, "anthropometry")?.clone());
    }
    for k in ["hip_to_hip_cm", "femur_cm", "leg_cm"] {
        subj.insert(k.into(), input::required(seg, k, "segments")?.clone());
    }
    let subject = parse_subject(&Value::Object(subj), "subject").map_err(|e| {
        let k = e.field.trim_start_matches("subject.").to_string();
        let field = if k == "mass_kg" || k == "stature_cm" { join("anthropometry", &k) } else { join("segments", &k) };
        FieldError::new(field, e.reason)
    })?;
    let stature_cm = subject.stature_cm.expect("stature_cm is required above");

    let mf = input::object(input::required(o, "mvc_forces_N", "")?, "mvc_forces_N")?;
    let names: Vec<&str> = MvcTest::ALL.iter().map(|m| m.as_str()).collect();
    input::only_keys(mf, &names, "mvc_forces_N")?;
    let mut mvc_forces_n = [None; 6];
    for (i, m) in MvcTest::ALL.iter().enumerate() {
        if let Some(x) = input::optional(mf, m.as_str()) {
            let f = join("mvc_forces_N", m.as_str());
            let n = input::number(x, &f)?;
            if !(0.0..=20_000.0).contains(&n) {
                return Err(FieldError::new(f, format!("{n} N is outside 0 to 20000 N")));
            }
            mvc_forces_n[i] = Some(n);
        }
    }

    let mut conditions = Vec::new();
    if let Some(cs) = input::optional(o, "conditions") {
        for (i, c) in input::array(cs, "conditions")?.iter().enumerate() {
            conditions.push(parse_condition(c, &format!("conditions[{i}]"))?);
        }
    }

    let em = input::object(input::required(o, "emg_max", "")?, "emg_max")?;
    let channels = em.iter().map(|(ch, e)| parse_channel(ch, e)).collect();

    let mut belts = BeltPositions::default();
    if let Some(t) = input::optional(o, "tuning") {
        let to = input::object(t, "tuning")?;
        input::only_keys(to, &["tibia_belt_fraction", "femur_belt_fraction"], "tuning")?;
        for (k, slot) in [("tibia_belt_fraction", &mut belts.tibia), ("femur_belt_fraction", &mut belts.femur)] {
            if let Some(x) = input::optional(to, k) {
                let f = join("tuning", k);
                let n = input::number(x, &f)?;
                let (lo, hi) = mvc::BELT_FRACTION_RANGE;
                if !(lo..=hi).contains(&n) {
                    return Err(FieldError::new(f, format!("{n} is outside {lo} to {hi} (fraction of the segment from its proximal joint)")));
                }
                *slot = n;
            }
        }
    }
    Ok(TuningInput { id, mass_kg: subject.mass_kg, stature_cm, segments: subject.segments, mvc_forces_n, conditions, channels, belts })
}

fn parse_condition(c: &Value, field: &str) -> Result<ConditionInput, FieldError> {
    let o = input::object(c, field)?;
    input::only_keys(o, CONDITION_KEYS, field)?;
    let tf = join(field, "test");
    let test = input::string(input::required(o, "test", field)?, &tf)?;
    let condition: Condition = test.parse().map_err(|e: String| FieldError::new(&tf, e))?;
    let pf = join(field, "pedal");
    let p = input::object(input::required(o, "pedal", field)?, &pf)?;
    input::only_keys(p, &["force_x_N", "force_y_N", "torque_z_Nm"], &pf)?;
    let pn = |k: &str| input::number(input::required(p, k, &pf)?, &join(&pf, k));
    let pedal = Pedal { force_x_n: pn("force_x_N")?, force_y_n: pn("force_y_N")?, torque_z_nm: pn("torque_z_Nm")? };
    let sf = join(field, "posture");
    let s = input::object(input::required(o, "posture", field)?, &sf)?;
    input::only_keys(s, &["convention", "hip_flexion", "hip_abduction", "knee", "ankle"], &sf)?;
    if let Some(cv) = input::optional(s, "convention") {
        let cf = join(&sf, "convention");
        if input::string(cv, &cf)? != "seed" {
            return Err(FieldError::new(cf, "must be \"seed\" (the study's included angles)"));
        }
    }
    let sn = |k: &str| input::number(input::required(s, k, &sf)?, &join(&sf, k));
    let posture = SeedPosture { hip_flexion: sn("hip_flexion")?, hip_abduction: sn("hip_abduction")?, knee: sn("knee")?, ankle: sn("ankle")? };
    Ok(ConditionInput { condition, pedal, posture })
}

/// A channel entry; problems are kept for the warnings, not raised.
fn parse_channel(ch: &str, e: &Value) -> ChannelInput {
    let mut ci = ChannelInput { channel: ch.to_string(), trial_label: None, test: None, activation: None, problem: None };
    let Some(o) = e.as_object() else {
        ci.problem = Some(format!("emg_max.{ch} must be an object with trial, test and activation"));
        return ci;
    };
    let mut problems = Vec::new();
    for (k, v) in o {
        match (k.as_str(), v) {
            (_, Value::Null) => {}
            ("trial", Value::String(s)) => ci.trial_label = Some(s.clone()),
            ("test", Value::String(s)) => ci.test = Some(s.clone()),
            ("activation", v) => match input::number(v, &format!("emg_max.{ch}.activation")) {
                Ok(a) => ci.activation = Some(a),
                Err(e) => problems.push(e.to_string()),
            },
            ("trial" | "test", _) => problems.push(format!("emg_max.{ch}.{k} must be a string")),
            _ => problems.push(format!("emg_max.{ch}.{k} is not a known field (trial, test, activation)")),
        }
    }
    if !problems.is_empty() {
        ci.problem = Some(problems.join("; "));
    }
    ci
}
