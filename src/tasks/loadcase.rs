//! A load case: per leg a posture, external loads, free supports and
//! activation bounds; solved by inverse statics plus muscle recruitment.
//! This is the generic problem every task (braking, bracing, MVC tests) becomes.

use crate::geometry::statics::{generalized_forces, joint_reactions, JointReactions, Load};
use crate::geometry::{forward_kinematics, muscles::muscle_geometry_at_current_pose, LegPosture, Workspace};
use crate::model::{Model, Side, LEG_COORDINATES, N_COORD};
use super::request::EmgUse;
use super::response::{EmgBoundRelaxed, EmgChannelUse, EmgLeg, EmgTrack};
use crate::recruit::{self, Contact, Criterion, RecruitSettings, RecruitStatus, Recruitment, RecruitmentProblem};
use nalgebra::{DMatrix, DVector, Isometry3, Vector3};

/// One leg of a load case.
#[derive(Clone, Debug)]
pub struct LegCase {
    pub side: Side,
    pub posture: LegPosture,
    pub loads: Vec<Load>,
    /// Coordinates (indices into LEG_COORDINATES) held by free generalized
    /// reactions of the environment (seat, footplate, test rig): unknowns
    /// solved with the muscle forces, neither bounded nor penalized.
    pub supports: Vec<usize>,
    /// Free Cartesian reactions of a footplate at a point of a body instead
    /// (the alternative to generalized hip supports): a lateral force along
    /// world Z and moments about world X and Y, unknowns like the supports.
    pub plate: Option<PlateSupport>,
    /// A push-only seat contact under the thigh, solved with the muscles.
    pub seat: Option<SeatContact>,
    /// Strengths of the 35 muscles (Table A1 order), N.
    pub strengths: Vec<f64>,
    /// Activation bounds per muscle (Table A1 order); None = [0, inf).
    pub lower: Option<Vec<f64>>,
    pub upper: Option<Vec<f64>>,
    /// Measured activations (EMG) and how they enter the recruitment.
    pub emg: Option<LegEmg>,
}

/// Measured activations of one leg, per study channel, and their use.
#[derive(Clone, Debug)]
pub struct LegEmg {
    pub mode: EmgUse,
    /// Channel name, measured activation (fraction of the channel's maximum, 0 to 1),
    /// the channel's muscles (indices in Table A1 order), in the request's order.
    pub channels: Vec<(String, f64, Vec<usize>)>,
}

/// `"track"`: the tracked answer may raise the min/max level by at most this factor.
/// A judgment, not fitted to any result: with a cap of exactly the level the muscles
/// at the level have (generically) no freedom left and tracking could move only the
/// others; 5 % lets every muscle move towards its measurement while the criterion the
/// study uses gives up at most 5 % of its optimum, which the response states.
pub const TRACK_SLACK: f64 = 1.05;

/// Where a footplate's free Cartesian reactions act.
#[derive(Clone, Debug)]
pub struct PlateSupport {
    pub body: crate::model::BodyId,
    /// Point in the body frame, m.
    pub point_m: nalgebra::Vector3<f64>,
}

/// A seat pan under the thigh (horizontal, the study's rig): a contact force at a
/// point of the femur that can only push up (world +Y) and, with friction,
/// carries fore-aft (X) and lateral (Z) forces within `friction` times the normal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeatContact {
    /// Where it acts: this fraction of the way from the hip centre to the knee
    /// centre (dimensionless), fixed in the femur at the leg's posture.
    pub femur_fraction: f64,
    /// Coulomb coefficient (dimensionless, >= 0).
    pub friction: f64,
}

/// The seat's reaction on one thigh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeatReaction {
    /// Normal force, up (world +Y), N, >= 0.
    pub normal_n: f64,
    /// Friction, world X (forward) and Z (right), N.
    pub tangential_n: [f64; 2],
    /// Where it acts, femur frame, m.
    pub point_femur_m: Vector3<f64>,
}

impl SeatReaction {
    /// The force on the thigh, world frame, N.
    pub fn force(&self) -> Vector3<f64> {
        Vector3::new(self.tangential_n[0], self.normal_n, self.tangential_n[1])
    }
}

/// Names of the plate reactions, in column order.
pub const PLATE_REACTIONS: [&str; 3] = ["force_z_N", "moment_x_Nm", "moment_y_Nm"];

/// A whole load case on one (already scaled) model.
#[derive(Clone, Debug)]
pub struct LoadCase {
    pub pelvis: Isometry3<f64>,
    pub gravity: bool,
    pub criterion: Criterion,
    pub legs: Vec<LegCase>,
}

/// The solved leg.
#[derive(Clone, Debug)]
pub struct LegSolution {
    pub side: Side,
    pub posture: LegPosture,
    pub strengths: Vec<f64>,
    pub recruitment: Recruitment,
    /// Moments the muscles produce, C f, N m per coordinate.
    pub muscle_moments: [f64; N_COORD],
    /// Reactions of the supports, N m, with their coordinate indices.
    pub supports: Vec<(usize, f64)>,
    /// Plate reactions (N, N m) in [`PLATE_REACTIONS`] order, when the case has a plate.
    pub plate: Option<[f64; 3]>,
    /// The seat's reaction, when the case has a seat.
    pub seat: Option<SeatReaction>,
    /// Joint forces, world frame, N: all forces, and muscle tension alone.
    pub reactions: JointReactions,
    pub muscle_reactions: JointReactions,
    /// Muscle lengths at the posture, m (Table A1 order).
    pub lengths: Vec<f64>,
    /// Moment arms at the posture, 35 x 6, m.
    pub moment_arms: DMatrix<f64>,
    /// Time spent in geometry (kinematics, lengths, moment arms, loads), microseconds.
    pub geometry_us: u64,
    /// What the measured activations did, when the leg had any.
    pub emg: Option<EmgLeg>,
}

#[derive(Clone, Debug)]
pub struct Solution {
    pub legs: Vec<LegSolution>,
    pub criterion: Criterion,
}

impl Solution {
    /// The largest activation over the legs solved.
    pub fn max_activation(&self) -> f64 {
        self.legs.iter().map(|l| l.recruitment.max_activation).fold(0.0, f64::max)
    }
    pub fn within_strength(&self) -> bool {
        self.legs.iter().all(|l| l.recruitment.within_strength)
    }
}

/// Why a load case has no answer.
#[derive(Clone, Debug, thiserror::Error)]
pub enum SolveError {
    #[error("{side} leg: infeasible: {reason}")]
    Infeasible { side: &'static str, reason: String },
    #[error("{side} leg: the solver did not converge ({status})")]
    Numerical { side: &'static str, status: String },
    #[error("{0}")]
    Problem(String),
}

/// Solve each leg on its own: the legs share no unknowns, and each leg's
/// min/max is its own (a joint solve would leave the less loaded leg's
/// answer at the other leg's level).
pub fn solve(model: &Model, case: &LoadCase, ws: &mut Workspace, settings: &RecruitSettings) -> Result<Solution, SolveError> {
    let mut legs: Vec<LegSolution> = Vec::with_capacity(case.legs.len());
    let mut solved: Vec<(RecruitmentProblem, Recruitment)> = Vec::new();
    for leg in &case.legs {
        legs.push(solve_leg(model, case, leg, ws, settings, &mut solved)?);
    }
    Ok(Solution { legs, criterion: case.criterion })
}

/// The same numbers as an earlier leg's problem (two-foot bracing of a
/// mirror-symmetric model): the solver is deterministic, so its answer is reused.
fn same_problem(a: &RecruitmentProblem, b: &RecruitmentProblem) -> bool {
    a.moment_arms == b.moment_arms && a.demand == b.demand && a.strengths == b.strengths && a.lower == b.lower && a.upper == b.upper && a.supports == b.supports && a.contacts == b.contacts && a.criterion == b.criterion
}

fn solve_leg(model: &Model, case: &LoadCase, leg: &LegCase, ws: &mut Workspace, settings: &RecruitSettings, solved: &mut Vec<(RecruitmentProblem, Recruitment)>) -> Result<LegSolution, SolveError> {
    let t0 = std::time::Instant::now();
    forward_kinematics(model, ws, leg.side, &leg.posture, &case.pelvis);
    let q_ext = generalized_forces(model, ws, leg.side, &leg.loads, case.gravity);
    let geometry = muscle_geometry_at_current_pose(model, ws, leg.side, &leg.posture);
    let lengths = geometry.lengths.to_vec();
    let moment_arms = geometry.moment_arms.clone();
    let geometry_us = t0.elapsed().as_micros() as u64;
    let c = moment_arms.transpose();
    let d = DVector::from_iterator(N_COORD, q_ext.iter().map(|q| -q));
    let n_plate = if leg.plate.is_some() { 3 } else { 0 };
    let mut s = DMatrix::zeros(N_COORD, leg.supports.len() + n_plate);
    for (j, &k) in leg.supports.iter().enumerate() {
        s[(k, j)] = 1.0;
    }
    if let Some(plate) = &leg.plate {
        // Each unit plate reaction's generalized force (its Jacobian-transpose column).
        let unit = |f: Vector3<f64>, m: Vector3<f64>| Load { body: plate.body, point_m: plate.point_m, force_n: f, moment_nm: m };
        let units = [unit(Vector3::z(), Vector3::zeros()), unit(Vector3::zeros(), Vector3::x()), unit(Vector3::zeros(), Vector3::y())];
        for (j, u) in units.iter().enumerate() {
            let col = generalized_forces(model, ws, leg.side, std::slice::from_ref(u), false);
            for k in 0..N_COORD {
                s[(k, leg.supports.len() + j)] = col[k];
            }
        }
    }
    // where the seat pushes: the femur and the point in its frame (no lookup without a seat)
    let seat_at = leg.seat.map(|seat| {
        let femur = model.body_id(&format!("femur{}", leg.side.suffix())).expect("the model has femurs");
        let (hip, knee) = (ws.centres[0], ws.centres[3]);
        let p = hip + (knee - hip) * seat.femur_fraction;
        (femur, ws.frames[femur.0 as usize].inverse_transform_point(&p).coords)
    });
    let contacts = match leg.seat.zip(seat_at) {
        Some((seat, (femur, point))) => {
            let directions: &[Vector3<f64>] = if seat.friction > 0.0 { &[Vector3::y(), Vector3::x(), Vector3::z()] } else { &[Vector3::y()] };
            let mut g = DMatrix::zeros(N_COORD, directions.len());
            for (j, dir) in directions.iter().enumerate() {
                let unit = Load { body: femur, point_m: point, force_n: *dir, moment_nm: Vector3::zeros() };
                let col = generalized_forces(model, ws, leg.side, std::slice::from_ref(&unit), false);
                for k in 0..N_COORD {
                    g[(k, j)] = col[k];
                }
            }
            vec![Contact { directions: g, friction: seat.friction }]
        }
        None => Vec::new(),
    };
    let problem = RecruitmentProblem::new(c.clone(), d, DVector::from_vec(leg.strengths.clone()))
        .with_criterion(case.criterion)
        .with_supports(s)
        .with_contacts(contacts)
        .with_bounds(leg.lower.clone().map(DVector::from_vec), leg.upper.clone().map(DVector::from_vec))
        .with_names(model.muscle_names.clone(), LEG_COORDINATES.iter().map(|c| c.to_string()).collect());
    let (r, emg) = match &leg.emg {
        Some(e) => {
            let (r, report) = solve_with_emg(model, &problem, e, settings).map_err(|e| SolveError::Problem(e.to_string()))?;
            (r, Some(report))
        }
        None => (solve_cached(&problem, settings, solved)?, None),
    };
    finish_leg(model, case, leg, ws, r, emg, seat_at, c, lengths, moment_arms, geometry_us)
}

fn solve_cached(problem: &RecruitmentProblem, settings: &RecruitSettings, solved: &mut Vec<(RecruitmentProblem, Recruitment)>) -> Result<Recruitment, SolveError> {
    Ok(match solved.iter().find(|(p, _)| same_problem(p, problem)) {
        Some((_, r)) => {
            // Reported as no work done: the time and iterations were spent on the first leg.
            let mut r = r.clone();
            r.solve_time_us = 0;
            r.iterations = 0;
            r.stages.clear();
            r
        }
        None => {
            let r = recruit::solve(problem, settings).map_err(|e| SolveError::Problem(e.to_string()))?;
            solved.push((problem.clone(), r.clone()));
            r
        }
    })
}

#[allow(clippy::too_many_arguments)]
fn finish_leg(
    model: &Model,
    case: &LoadCase,
    leg: &LegCase,
    ws: &mut Workspace,
    r: Recruitment,
    emg: Option<EmgLeg>,
    seat_at: Option<(crate::model::BodyId, Vector3<f64>)>,
    c: DMatrix<f64>,
    lengths: Vec<f64>,
    moment_arms: DMatrix<f64>,
    geometry_us: u64,
) -> Result<LegSolution, SolveError> {
    let side = leg.side.name();
    let n = lengths.len();
    match &r.status {
        RecruitStatus::Solved => {}
        RecruitStatus::Infeasible { reason } => return Err(SolveError::Infeasible { side, reason: reason.clone() }),
        other => return Err(SolveError::Numerical { side, status: other.to_string() }),
    }
    let produced = &c * &r.forces;
    let mut muscle_moments = [0.0; N_COORD];
    muscle_moments.copy_from_slice(produced.as_slice());
    let supports = leg.supports.iter().zip(r.supports.iter()).map(|(&k, &v)| (k, v)).collect();
    let plate = leg.plate.as_ref().map(|_| {
        let o = leg.supports.len();
        [r.supports[o], r.supports[o + 1], r.supports[o + 2]]
    });
    let seat = seat_at.map(|(_, point)| {
        let tangential_n = if r.contacts.len() == 3 { [r.contacts[1], r.contacts[2]] } else { [0.0, 0.0] };
        SeatReaction { normal_n: r.contacts[0], tangential_n, point_femur_m: point }
    });
    let forces: Vec<f64> = r.forces.iter().copied().collect();
    debug_assert_eq!(forces.len(), n);
    let mut loads = leg.loads.clone();
    if let (Some(s), Some((femur, _))) = (&seat, seat_at) {
        loads.push(Load { body: femur, point_m: s.point_femur_m, force_n: s.force(), moment_nm: Vector3::zeros() });
    }
    if let (Some(p), Some(v)) = (&leg.plate, plate) {
        // The plate's lateral force loads the joints too (its moments do not change forces).
        loads.push(Load { body: p.body, point_m: p.point_m, force_n: Vector3::new(0.0, 0.0, v[0]), moment_nm: Vector3::zeros() });
    }
    let (reactions, muscle_reactions) = joint_reactions(model, ws, leg.side, &leg.posture, &loads, case.gravity, &forces);
    Ok(LegSolution { side: leg.side, posture: leg.posture, strengths: leg.strengths.clone(), recruitment: r, muscle_moments, supports, plate, seat, reactions, muscle_reactions, lengths, moment_arms, geometry_us, emg })
}

/// Alignment of a channel's pull with what the leg's muscles must produce: the
/// cosine between `P sum_i N_i r_i` (the moments of the channel's muscles at
/// full strength, `r_i` their moment-arm columns) and `P d` (the demand), with
/// `P` the projection off the supports' columns (what free supports carry is no
/// muscle's demand). 0 when either vanishes.
///
/// The rule of `"antagonist_lower_bounds"`: a channel's muscles oppose the demand
/// when the alignment is negative. Why this sign: from rest, a little force in
/// the channel's muscles changes the unmet demand `||P (d - C f)||^2` at the rate
/// `-2 N_i r_i . P d`; a negative alignment means their pull moves the muscle
/// moments away from the demand, so every newton of theirs must be overcome by
/// the others: co-contraction that min/max never chooses.
pub fn demand_alignment(problem: &RecruitmentProblem, muscles: &[usize]) -> f64 {
    let project = |v: &DVector<f64>| -> DVector<f64> {
        if problem.supports.ncols() == 0 {
            return v.clone();
        }
        let svd = problem.supports.clone().svd(true, true);
        let smax = svd.singular_values.iter().cloned().fold(0.0, f64::max);
        match svd.solve(v, smax * 1e-12 * (N_COORD as f64)) {
            Ok(x) => v - &problem.supports * x,
            Err(_) => v.clone(),
        }
    };
    let mut pull = DVector::zeros(problem.n_dof());
    for &i in muscles {
        pull += problem.moment_arms.column(i) * problem.strengths[i];
    }
    let (pd, pp) = (project(&problem.demand), project(&pull));
    let (a, b) = (pd.norm(), pp.norm());
    if a <= 1e-12 * problem.demand.norm().max(f64::MIN_POSITIVE) || b == 0.0 || a == 0.0 {
        return 0.0;
    }
    pp.dot(&pd) / (a * b)
}

/// One leg's recruitment with its measured activations: bounds (relaxed by least
/// total violation when they leave no solution within strength) or tracking.
fn solve_with_emg(model: &Model, problem: &RecruitmentProblem, emg: &LegEmg, settings: &RecruitSettings) -> Result<(Recruitment, EmgLeg), recruit::ProblemError> {
    let n = problem.n_muscles();
    let mut channels: Vec<EmgChannelUse> = emg
        .channels
        .iter()
        .map(|(name, value, muscles)| {
            let alignment = demand_alignment(problem, muscles);
            let applied = match emg.mode {
                EmgUse::AntagonistLowerBounds => alignment < 0.0,
                EmgUse::LowerBounds | EmgUse::Track => true,
            };
            EmgChannelUse {
                channel: name.clone(),
                measured: *value,
                muscles: muscles.iter().map(|&i| model.muscle_names[i].clone()).collect(),
                demand_alignment: alignment + 0.0,
                opposes_demand: alignment < 0.0,
                applied,
            }
        })
        .collect();
    let mut report = EmgLeg { channels: Vec::new(), relaxed: Vec::new(), total_relaxation: 0.0, level_without_emg: None, relaxation_cap: None, track: None };
    match emg.mode {
        EmgUse::Track => {
            // A muscle behind two channels (MG and LG: one Gastrocnemius) tracks their mean.
            let mut sum = vec![(0.0, 0usize); n];
            for ((_, value, muscles), ch) in emg.channels.iter().zip(&channels) {
                if ch.applied {
                    for &i in muscles {
                        sum[i].0 += value;
                        sum[i].1 += 1;
                    }
                }
            }
            let targets: Vec<(usize, f64)> = (0..n).filter(|&i| sum[i].1 > 0).map(|i| (i, sum[i].0 / sum[i].1 as f64)).collect();
            let (r, t) = recruit::track(problem, &targets, TRACK_SLACK, settings)?;
            if let Some(t) = t {
                report.track = Some(EmgTrack { level_minmax: t.level, slack: TRACK_SLACK, cap: t.cap, distance: t.distance });
            }
            report.channels = std::mem::take(&mut channels);
            Ok((r, report))
        }
        EmgUse::AntagonistLowerBounds | EmgUse::LowerBounds => {
            // A muscle behind two channels is bounded by the larger measurement.
            let mut measured = DVector::zeros(n);
            for ((_, value, muscles), ch) in emg.channels.iter().zip(&channels) {
                if ch.applied {
                    for &i in muscles {
                        measured[i] = f64::max(measured[i], *value);
                    }
                }
            }
            report.channels = std::mem::take(&mut channels);
            if measured.iter().all(|&m| m == 0.0) {
                return Ok((recruit::solve(problem, settings)?, report));
            }
            let relaxation = match recruit::relax_lower_bounds(problem, &measured, settings)? {
                Ok(rx) => rx,
                // the problem has no solution even without the measured bounds: solving it says why
                Err(_) => return Ok((recruit::solve(problem, settings)?, report)),
            };
            let bounded = problem.clone().with_bounds(Some(relaxation.lower.clone()), problem.upper.clone());
            let mut r = recruit::solve(&bounded, settings)?;
            let mut stages = relaxation.stages.clone();
            stages.append(&mut r.stages);
            r.stages = stages;
            for i in 0..n {
                if relaxation.relaxed_by[i] >= recruit::RELAX_TOL {
                    report.relaxed.push(EmgBoundRelaxed {
                        muscle: model.muscle_names[i].clone(),
                        requested_lower: measured[i].max(problem.lower_bound(i)),
                        applied_lower: relaxation.lower[i],
                        relaxed_by: relaxation.relaxed_by[i],
                    });
                }
            }
            report.total_relaxation = relaxation.total();
            report.level_without_emg = Some(relaxation.level_without);
            report.relaxation_cap = Some(relaxation.cap);
            Ok((r, report))
        }
    }
}
