//! The prediction response: one type for `legforce predict`'s output and the
//! body of `POST /v1/predictions`. SI units, named in the fields; vectors are
//! `[x, y, z]` in the world frame (X forward, Y up, Z to the right).

use super::loadcase::{self, Solution};
use super::request::{Anthropometry, CriterionName, EmgUse, ModelPosture, PredictionRequest, Task};
use crate::model::{Group, Model, SegmentLengths, Side};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use utoipa::ToSchema;

/// Muscle density used by the study's FE model, kg/m^3 (section 5.2.1).
pub const MUSCLE_DENSITY_KG_M3: f64 = 1056.0;

/// Muscle mass at a length: density x PCSA x cos(pennation) x length (Table A1 PCSA and pennation).
pub fn muscle_mass_kg(m: &crate::model::Muscle, length_m: f64) -> f64 {
    MUSCLE_DENSITY_KG_M3 * m.pcsa_cm2 * 1e-4 * m.pennation_deg.to_radians().cos() * length_m
}

/// Which length a muscle's mass is computed from (density x PCSA x cos(pennation) x length).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum MassBasis {
    /// The muscle-tendon path length at the posture, origin to insertion (tendon included).
    #[default]
    Path,
    /// OpenSim's optimal fibre length (gait2392), scaled with the subject.
    Fibre,
    /// The path length at the posture minus OpenSim's tendon slack length, scaled with the subject.
    PathMinusTendon,
}

impl MassBasis {
    pub fn name(self) -> &'static str {
        match self {
            MassBasis::Path => "path",
            MassBasis::Fibre => "fibre",
            MassBasis::PathMinusTendon => "path_minus_tendon",
        }
    }

    /// The length the mass is computed from, m: `path_m` at the posture, and `scale`
    /// (scaled over unscaled path length at the default pose) for the OpenSim
    /// fibre and tendon lengths, which OpenSim's scale tool keeps in proportion to
    /// the path. Elements are weighted by their strength share. None if the model
    /// has no fibre or tendon length for a muscle.
    pub fn length_m(self, m: &crate::model::Muscle, path_m: f64, scale: f64) -> Option<f64> {
        let weighted = |f: fn(&crate::model::Element) -> Option<f64>| m.elements.iter().map(|e| f(e).map(|v| e.share * v)).sum::<Option<f64>>();
        match self {
            MassBasis::Path => Some(path_m),
            MassBasis::Fibre => weighted(|e| e.optimal_fiber_length_m).map(|l| l * scale),
            MassBasis::PathMinusTendon => weighted(|e| e.tendon_slack_length_m).map(|t| (path_m - t * scale).max(0.0)),
        }
    }
}

/// `-0.0` printed as `0`: a sign that carries no information confuses readers and diffs.
fn clean(x: f64) -> f64 {
    x + 0.0
}

fn clean3(v: &nalgebra::Vector3<f64>) -> [f64; 3] {
    [clean(v.x), clean(v.y), clean(v.z)]
}

/// A value per leg; a leg not solved is left out.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(bound(deserialize = "T: Deserialize<'de>"))]
pub struct PerSide<T> {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub right: Option<T>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub left: Option<T>,
}

impl<T> Default for PerSide<T> {
    fn default() -> Self {
        PerSide { right: None, left: None }
    }
}

impl<T> PerSide<T> {
    fn set(&mut self, side: Side, value: T) {
        match side {
            Side::Right => self.right = Some(value),
            Side::Left => self.left = Some(value),
        }
    }
}

/// A value per leg coordinate (OpenSim names and signs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct CoordinateValues {
    pub hip_flexion: f64,
    pub hip_adduction: f64,
    pub hip_rotation: f64,
    pub knee_angle: f64,
    pub ankle_angle: f64,
    pub subtalar_angle: f64,
}

impl CoordinateValues {
    pub(crate) fn from(q: &[f64]) -> CoordinateValues {
        let c = |k: usize| clean(q[k]);
        CoordinateValues { hip_flexion: c(0), hip_adduction: c(1), hip_rotation: c(2), knee_angle: c(3), ankle_angle: c(4), subtalar_angle: c(5) }
    }
}

/// Forces at the three joints of a leg, [x, y, z], N.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct JointForces {
    pub hip: [f64; 3],
    pub knee: [f64; 3],
    pub ankle: [f64; 3],
}

impl JointForces {
    fn from(r: &crate::geometry::statics::JointReactions) -> JointForces {
        JointForces { hip: clean3(&r.hip), knee: clean3(&r.knee), ankle: clean3(&r.ankle) }
    }
}

/// The free footplate reactions of the `"cartesian"` support model.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[allow(non_snake_case)]
pub struct PlateReactions {
    /// Lateral force along world Z, N.
    pub force_z_N: f64,
    /// Moment about world X (fore-aft), N m.
    pub moment_x_Nm: f64,
    /// Moment about world Y (vertical), N m.
    pub moment_y_Nm: f64,
}

/// The seat's reaction on one thigh (the `"seat": "thigh"` contact).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[allow(non_snake_case)]
pub struct SeatReactions {
    /// Normal force on the thigh, up (world +Y), N, never negative.
    pub normal_N: f64,
    /// Friction on the thigh, [x, z] (world: forward, right), N; zero without friction.
    pub tangential_N: [f64; 2],
    /// Where it acts, femur frame, m.
    pub point_femur_m: [f64; 3],
}

/// One muscle of one leg.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct MuscleForce {
    /// Table A1 name.
    #[schema(example = "Soleus")]
    pub name: String,
    pub side: Side,
    /// Muscle force, N (>= 0).
    #[serde(rename = "force_N")]
    pub force_n: f64,
    /// Force over strength, dimensionless: within strength at 1 or below.
    pub activation: f64,
    /// The strength used (Table A1 times the strength factors), N.
    #[serde(rename = "strength_N")]
    pub strength_n: f64,
    /// Table 4-1 strength group (null: Piriformis, in none).
    pub group: Option<Group>,
    /// Muscle-tendon path length at the posture, m.
    pub length_m: f64,
    /// Muscle mass at the posture, 1056 kg/m^3 x PCSA x cos(pennation) x length, kg.
    pub mass_kg: f64,
}

/// One stage of the recruitment: a Clarabel interior-point solve, or a certified fast
/// path: the simplex of the min/max level LP (`minmax-simplex`) or the dual path of the
/// min-norm stage (`min-norm-dual`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct SolverStage {
    pub side: Side,
    /// e.g. minmax-simplex, minmax-lp, min-norm-dual, min-norm-soc, lex-level-2, elastic-feasibility.
    pub name: String,
    /// Clarabel's status (e.g. Solved); for minmax-simplex and min-norm-dual `Certified`
    /// (the answer passed the KKT checks and stands) or `NotCertified: <why>` (Clarabel's
    /// minmax-lp or min-norm-soc follows).
    pub status: String,
    /// Interior-point iterations; for minmax-simplex the pivots, for min-norm-dual the Newton steps.
    pub iterations: u32,
    /// Setup plus solve time, microseconds.
    pub time_us: u64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct SolverInfo {
    /// The solver outcome: "Solved", or "SolvedWithFallback" when a stage stalled and
    /// a fallback answered (`notes` says which stage and what stands instead).
    /// Problems without a solution are errors.
    pub status: String,
    /// Per leg, why a fallback answered (empty when every stage solved).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
    pub iterations: u32,
    /// Recruitment time summed over the legs, microseconds.
    pub solve_time_us: u64,
    /// Kinematics, lengths, moment arms and load Jacobians, microseconds.
    pub geometry_time_us: u64,
    pub stages: Vec<SolverStage>,
}

/// The subject the model was scaled to.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct ScaledSubject {
    pub mass_kg: f64,
    pub stature_cm: f64,
    pub segment_lengths_m: SegmentLengths,
}

/// Which stored data a prediction by `subject_id` used.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct ProfileUsed {
    pub subject_id: i64,
    pub profile_id: i64,
    pub version: i64,
}

/// One EMG channel of a request and what it did on one leg.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct EmgChannelUse {
    /// The study channel (MG, LG, SOL, TA, RF, VL, VM, AL, BFLH, BFSH, GMED, GMAX).
    pub channel: String,
    /// The measured activation, fraction of the channel's maximum (0 to 1).
    pub measured: f64,
    /// The model muscles (Table A1 names) the channel stands for: the map strength
    /// tuning uses (MG and LG: Gastrocnemius; GMED, GMAX: their three parts).
    pub muscles: Vec<String>,
    /// Cosine between the moments of the channel's muscles at full strength and the
    /// leg's demand, both off the supports' directions (-1 to 1): negative means
    /// their pull opposes what the muscles must produce (docs/recruitment.md).
    pub demand_alignment: f64,
    /// demand_alignment < 0.
    pub opposes_demand: bool,
    /// Whether the measurement entered the recruitment: every channel with
    /// "lower_bounds" and "track", the opposing ones with "antagonist_lower_bounds".
    pub applied: bool,
}

/// A measured lower bound that had to be lowered for a solution within strength.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct EmgBoundRelaxed {
    /// Table A1 name.
    pub muscle: String,
    /// The lower activation bound asked for (the measurement, or the request's own bound if higher).
    pub requested_lower: f64,
    /// The lower bound solved with: requested_lower - relaxed_by.
    pub applied_lower: f64,
    /// How much it was lowered, activation (> 0).
    pub relaxed_by: f64,
}

/// The `"track"` stage.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct EmgTrack {
    /// The min/max level without tracking, dimensionless.
    pub level_minmax: f64,
    /// The factor the tracked answer may raise the level by (1.05).
    pub slack: f64,
    /// The activation cap held: level_minmax x slack (plus 1e-7 relative, 1e-8 absolute).
    pub cap: f64,
    /// Euclidean distance between the tracked muscles' predicted and measured activations.
    pub distance: f64,
}

/// What the measured activations did on one leg.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct EmgLeg {
    /// Each channel given, its muscles, its role and whether it was applied.
    pub channels: Vec<EmgChannelUse>,
    /// The bounds lowered by 1e-6 or more (empty: every bound applied holds within
    /// 1e-6 of its measurement; smaller lowerings are the solver's tolerances, e.g. a
    /// bound of exactly 1 held at 1 - 1.1e-7 within strength).
    pub relaxed: Vec<EmgBoundRelaxed>,
    /// The sum of all lowerings, listed or not, activation (the least total violation).
    pub total_relaxation: f64,
    /// With bounds: the min/max level of the leg without the measured bounds.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub level_without_emg: Option<f64>,
    /// With bounds: the level the bounds may not push the activations beyond,
    /// max(1, level_without_emg); above it bounds are relaxed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub relaxation_cap: Option<f64>,
    /// With "track": the tracking stage.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub track: Option<EmgTrack>,
}

/// The stored session whose EMG a prediction used.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct EmgSessionUsed {
    pub subject_id: i64,
    pub session_id: i64,
    /// The session's trial (test name).
    pub trial: String,
    /// Channels whose stored value was below 0 (baseline noise, down to -0.01) and was used as 0.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub clamped_to_zero: Vec<String>,
}

/// The measured activations' use in a prediction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct EmgUsed {
    pub emg_use: EmgUse,
    /// Present when the EMG came from a stored session.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub session: Option<EmgSessionUsed>,
    pub legs: PerSide<EmgLeg>,
}

/// A prediction: the muscle forces of each leg solved, the joint loads, and how the solve went.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[allow(non_snake_case)]
pub struct Prediction {
    /// The largest muscle activation (the min/max criterion's level), dimensionless.
    pub max_activation: f64,
    /// Whether every muscle stays within its strength (max_activation <= 1, to 1e-6):
    /// false means the strengths given cannot produce the loads in this posture.
    pub within_strength: bool,
    /// The criterion, as the request named it.
    pub criterion: CriterionName,
    /// The polynomial criterion's power.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub power: Option<u8>,
    /// The task, for task requests.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub task: Option<Task>,
    /// 35 per leg solved, in Table A1 order, right leg first.
    pub muscles: Vec<MuscleForce>,
    /// Per leg, per coordinate: the moment the muscles supply, N m (OpenSim's coordinate signs).
    pub joint_moments_Nm: PerSide<CoordinateValues>,
    /// Per leg: the moments carried by supports rather than muscles, per supported coordinate, N m.
    pub supports_Nm: PerSide<BTreeMap<String, f64>>,
    /// Per leg: the seat's push-only reaction under the thigh, when the request has a seat.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seat_reactions_N: Option<PerSide<SeatReactions>>,
    /// Per leg: the joint reaction forces (all forces: muscles, loads, weight, seat), N.
    pub joint_reactions_N: PerSide<JointForces>,
    /// Per leg: the part of the joint forces that muscle tension alone produces, N.
    pub muscle_joint_forces_N: PerSide<JointForces>,
    /// Per leg: the posture as the model's coordinates, degrees.
    pub model_posture_deg: PerSide<ModelPosture>,
    /// Per leg: free footplate reactions, when `supports` is "cartesian".
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plate_reactions: Option<PerSide<PlateReactions>>,
    /// The subject the model was scaled to, when the request gave one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub subject: Option<ScaledSubject>,
    pub solver: SolverInfo,
    /// Present when the request named `subject_id`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile_used: Option<ProfileUsed>,
    /// Present when the request carried EMG (`emg`, or a stored session's trial).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub emg: Option<EmgUsed>,
}

impl Prediction {
    /// The response to `req`, solved as `s` on `model` (the model scaled to the subject).
    pub fn new(model: &Model, req: &PredictionRequest, s: &Solution) -> Prediction {
        let mut p = Prediction {
            max_activation: clean(s.max_activation()),
            within_strength: s.within_strength(),
            criterion: req.common().criterion,
            power: match req.common().criterion {
                CriterionName::Polynomial => Some(req.common().power.unwrap_or(2)),
                _ => None,
            },
            task: req.task(),
            muscles: Vec::with_capacity(35 * s.legs.len()),
            joint_moments_Nm: PerSide::default(),
            supports_Nm: PerSide::default(),
            seat_reactions_N: None,
            joint_reactions_N: PerSide::default(),
            muscle_joint_forces_N: PerSide::default(),
            model_posture_deg: PerSide::default(),
            plate_reactions: None,
            subject: req.common().subject.as_ref().map(|a: &Anthropometry| ScaledSubject { mass_kg: a.mass_kg, stature_cm: a.stature_cm, segment_lengths_m: a.segments() }),
            solver: SolverInfo { status: "Solved".into(), notes: Vec::new(), iterations: 0, solve_time_us: 0, geometry_time_us: 0, stages: Vec::new() },
            profile_used: None,
            emg: req.common().emg_use.filter(|_| s.legs.iter().any(|l| l.emg.is_some())).map(|emg_use| EmgUsed { emg_use, session: None, legs: PerSide::default() }),
        };
        for leg in &s.legs {
            let side = leg.side;
            let r = &leg.recruitment;
            for (i, name) in model.muscle_names.iter().enumerate() {
                let m = &model.muscles[model.leg(side).muscles[i]];
                p.muscles.push(MuscleForce {
                    name: name.clone(),
                    side,
                    force_n: clean(r.forces[i]),
                    activation: clean(r.activations[i]),
                    strength_n: leg.strengths[i],
                    group: m.group,
                    length_m: leg.lengths[i],
                    mass_kg: muscle_mass_kg(m, leg.lengths[i]),
                });
            }
            p.joint_moments_Nm.set(side, CoordinateValues::from(&leg.muscle_moments));
            p.supports_Nm.set(side, leg.supports.iter().map(|(k, v)| (crate::model::LEG_COORDINATES[*k].to_string(), clean(*v))).collect());
            if let Some([fz, mx, my]) = leg.plate {
                debug_assert_eq!(loadcase::PLATE_REACTIONS, ["force_z_N", "moment_x_Nm", "moment_y_Nm"]);
                let plate = PlateReactions { force_z_N: clean(fz), moment_x_Nm: clean(mx), moment_y_Nm: clean(my) };
                p.plate_reactions.get_or_insert_with(PerSide::default).set(side, plate);
            }
            if let Some(seat) = &leg.seat {
                let reaction = SeatReactions { normal_N: clean(seat.normal_n), tangential_N: seat.tangential_n.map(clean), point_femur_m: clean3(&seat.point_femur_m) };
                p.seat_reactions_N.get_or_insert_with(PerSide::default).set(side, reaction);
            }
            if let (Some(e), Some(used)) = (&leg.emg, p.emg.as_mut()) {
                used.legs.set(side, e.clone());
            }
            p.joint_reactions_N.set(side, JointForces::from(&leg.reactions));
            p.muscle_joint_forces_N.set(side, JointForces::from(&leg.muscle_reactions));
            // Degrees to 1e-9: the round trip through radians adds digits the request never had (58.49999999999999).
            p.model_posture_deg.set(side, ModelPosture::from_deg(leg.posture.0.map(|q| clean((q.to_degrees() * 1e9).round() / 1e9))));
            if let Some(note) = &r.fallback {
                p.solver.status = "SolvedWithFallback".into();
                p.solver.notes.push(format!("{} leg: {note}", side.name()));
            }
            p.solver.iterations += r.iterations;
            p.solver.solve_time_us += r.solve_time_us;
            p.solver.geometry_time_us += leg.geometry_us;
            for st in &r.stages {
                p.solver.stages.push(SolverStage { side, name: st.name.clone(), status: st.status.clone(), iterations: st.iterations, time_us: st.time_us });
            }
        }
        p
    }

}

/// A part of a prediction that a caller may ask for alone (`fields`), for oracle
/// callers that need a few numbers of many predictions. `muscles.*` are columns: one
/// value per muscle, in the order of the full answer's `muscles` (Table A1 order per
/// leg solved, right leg first), so `muscles.name` and `muscles.side` label the others.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
pub enum Field {
    #[serde(rename = "max_activation")]
    MaxActivation,
    #[serde(rename = "within_strength")]
    WithinStrength,
    #[serde(rename = "muscles.name")]
    MuscleNames,
    #[serde(rename = "muscles.side")]
    MuscleSides,
    #[serde(rename = "muscles.force_N")]
    MuscleForces,
    #[serde(rename = "muscles.activation")]
    MuscleActivations,
    #[serde(rename = "joint_moments_Nm")]
    JointMoments,
    #[serde(rename = "supports_Nm")]
    Supports,
    #[serde(rename = "seat_reactions_N")]
    SeatReactions,
    #[serde(rename = "joint_reactions_N")]
    JointReactions,
    #[serde(rename = "solver")]
    Solver,
    #[serde(rename = "emg")]
    Emg,
}

/// The parts of a [`Prediction`] that `fields` named, each as in the full answer
/// (muscle columns as arrays); the parts not named are absent.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)] // so that a whole Prediction is never also one (oneOf)
#[allow(non_snake_case)]
pub struct PredictionFields {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_activation: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub within_strength: Option<bool>,
    /// Table A1 names, one per muscle of the full answer.
    #[serde(default, rename = "muscles.name", skip_serializing_if = "Option::is_none")]
    pub muscle_names: Option<Vec<String>>,
    #[serde(default, rename = "muscles.side", skip_serializing_if = "Option::is_none")]
    pub muscle_sides: Option<Vec<Side>>,
    /// N, one per muscle.
    #[serde(default, rename = "muscles.force_N", skip_serializing_if = "Option::is_none")]
    pub muscle_forces_N: Option<Vec<f64>>,
    /// Force over strength, one per muscle.
    #[serde(default, rename = "muscles.activation", skip_serializing_if = "Option::is_none")]
    pub muscle_activations: Option<Vec<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint_moments_Nm: Option<PerSide<CoordinateValues>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub supports_Nm: Option<PerSide<BTreeMap<String, f64>>>,
    /// Absent also when the request has no seat.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seat_reactions_N: Option<PerSide<SeatReactions>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint_reactions_N: Option<PerSide<JointForces>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub solver: Option<SolverInfo>,
    /// Absent also when the request carried no EMG.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub emg: Option<EmgUsed>,
}

impl Prediction {
    /// The whole prediction, or with `fields` only the parts it names.
    pub fn answer(self, fields: Option<&[Field]>) -> PredictionAnswer {
        match fields {
            Some(f) => PredictionAnswer::Fields(Box::new(self.select(f))),
            None => PredictionAnswer::Whole(Box::new(self)),
        }
    }

    /// Only the parts `fields` names (moved out, nothing copied twice).
    pub fn select(self, fields: &[Field]) -> PredictionFields {
        let has = |f: Field| fields.contains(&f);
        let column = |get: &dyn Fn(&MuscleForce) -> f64| self.muscles.iter().map(get).collect::<Vec<f64>>();
        let mut out = PredictionFields {
            max_activation: has(Field::MaxActivation).then_some(self.max_activation),
            within_strength: has(Field::WithinStrength).then_some(self.within_strength),
            muscle_sides: has(Field::MuscleSides).then(|| self.muscles.iter().map(|m| m.side).collect()),
            muscle_forces_N: has(Field::MuscleForces).then(|| column(&|m| m.force_n)),
            muscle_activations: has(Field::MuscleActivations).then(|| column(&|m| m.activation)),
            ..PredictionFields::default()
        };
        if has(Field::MuscleNames) {
            out.muscle_names = Some(self.muscles.into_iter().map(|m| m.name).collect());
        }
        out.joint_moments_Nm = has(Field::JointMoments).then_some(self.joint_moments_Nm);
        out.supports_Nm = has(Field::Supports).then_some(self.supports_Nm);
        out.seat_reactions_N = if has(Field::SeatReactions) { self.seat_reactions_N } else { None };
        out.joint_reactions_N = has(Field::JointReactions).then_some(self.joint_reactions_N);
        out.solver = has(Field::Solver).then_some(self.solver);
        out.emg = if has(Field::Emg) { self.emg } else { None };
        out
    }
}

/// The answer of a single prediction: whole, or only the parts `fields` named.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(untagged)]
pub enum PredictionAnswer {
    Whole(Box<Prediction>),
    Fields(Box<PredictionFields>),
}
