//! Measured activations (EMG) in the recruitment: lower bounds relaxed by least
//! total violation when they leave no solution within strength, and a tracking
//! stage that draws the chosen muscles towards their measured activations.
//!
//! Both keep the problem convex and reuse the stages of `minmax.rs`:
//!
//! * [`relax_lower_bounds`]: stage R1 is the min/max LP of the problem without
//!   the measured bounds (its level `beta0`); the cap is `max(1, beta0)` (1 less
//!   1e-7 when the loads alone are within strength, `beta0` plus the usual level
//!   tolerances when they are not): the bounds may ask for co-contraction up to
//!   full strength, or up to the level the loads alone already need when that is
//!   above strength, but may not push the level beyond both. Stage R2 is the LP
//!   `min sum_i r_i  s.t.  A a = b,  a_i + r_i >= m_i,  0 <= r_i <= m_i - l_i,
//!   l <= a <= min(u, cap)`, with `m` the measured bounds and `l` the problem's
//!   own lower bounds (kept hard). Stage R3 makes the relaxation unique when one
//!   is needed: `min ||r||_2` with `sum r <= r* + 1e-9` (the least total, spread
//!   as evenly as it can be). The bounds solved with are `m - r`. Within strength
//!   the cap is `(1 - 1e-8) / (1 + 1e-7) - 1e-9`, the level whose min-norm slab ends
//!   at 1, so a bound of exactly 1 is held at 1 - 1.1e-7 (below [`RELAX_TOL`]).
//! * [`track`]: stage T1 is the min/max LP (level `beta*`); T2 the second-order
//!   cone program `min ||a_S - m_S||_2  s.t.  A a = b,  bounds,  a <= beta* x slack`;
//!   T3 `min ||a||_2` with `||a_S - m_S|| <= t* (1 + 1e-7) + 1e-9`, so the muscles
//!   without a measurement are unique too. The interior-point answer stands
//!   (`polished` false): the KKT polishing of `polish.rs` knows only the min-norm
//!   and polynomial objectives.

use super::conic::{ConicModel, Outcome, RowTag};
use super::minmax::{activations_of, cap, failed_status, level_lp, stage_one, StageOne};
use super::problem::{ProblemError, RecruitmentProblem};
use super::scaling;
use super::settings::RecruitSettings;
use super::solution::{assemble, RecruitStatus, Recruitment, Run, StageInfo};
use nalgebra::DVector;
use std::time::Instant;

/// Lowerings below this (activation) are the interior point's error or the level
/// tolerances (a bound of exactly 1 is held at 1 - 1.1e-7 within strength): they
/// are applied but not listed as relaxations (every bound holds within it).
pub const RELAX_TOL: f64 = 1e-6;

/// Relative and absolute slack on an optimum held by a later stage.
const HOLD_REL: f64 = 1e-7;
const HOLD_ABS: f64 = 1e-9;

/// Margin under the within-strength cap for the interior point's own error (activation).
const STRENGTH_MARGIN: f64 = 1e-9;

/// How far measured lower bounds had to be lowered.
#[derive(Debug, Clone)]
pub struct BoundRelaxation {
    /// The lower bounds to solve with, per muscle: `max(l, m) - r`.
    pub lower: DVector<f64>,
    /// `r`, per muscle, activation (0 where the bound stands; below [`RELAX_TOL`] the
    /// solver's tolerances, not a bound that had to give).
    pub relaxed_by: DVector<f64>,
    /// The min/max level without the measured bounds (`beta0`).
    pub level_without: f64,
    /// The level the relaxation kept the activations under: `max(1, beta0)` plus tolerances.
    pub cap: f64,
    /// One entry per Clarabel solve.
    pub stages: Vec<StageInfo>,
}

impl BoundRelaxation {
    /// `sum r`, activation.
    pub fn total(&self) -> f64 {
        self.relaxed_by.sum()
    }
}

/// The least total lowering of the measured lower bounds `measured` (per muscle,
/// activation, 0 for none) that leaves a solution of `p` with every activation
/// within `max(1, beta0)`. `p`'s own bounds stay hard. `Err(status)` when `p`
/// itself has no solution (then no relaxation of the measured bounds helps;
/// solving `p` reports why).
pub fn relax_lower_bounds(p: &RecruitmentProblem, measured: &DVector<f64>, settings: &RecruitSettings) -> Result<Result<BoundRelaxation, RecruitStatus>, ProblemError> {
    p.validate()?;
    settings.validate()?;
    let n = p.n_muscles();
    if measured.len() != n {
        return Err(ProblemError::DimensionMismatch { what: "measured lower bounds (columns of moment_arms)", expected: n, found: measured.len() });
    }
    for i in 0..n {
        let m = measured[i];
        if !(m.is_finite() && m >= 0.0) {
            return Err(ProblemError::NegativeLowerBound { muscle: p.muscle_name(i), value: m });
        }
    }
    let sc = match scaling::reduce(p) {
        Ok(sc) => sc,
        Err(reason) => return Ok(Err(RecruitStatus::Infeasible { reason })),
    };
    let free = vec![true; n];
    let (m0, lp0, _) = level_lp(&sc, &sc.upper, &[], &free, settings, "emg-level-without-bounds");
    let mut stages = vec![lp0.info.clone()];
    if lp0.outcome() != Outcome::Solved {
        return Ok(Err(failed_status(p, &m0, &lp0)));
    }
    let beta0 = lp0.x[n].max(0.0);
    // Within strength: the largest level whose min-norm slab (`cap`) stays at 1, so that
    // the answer solved with the relaxed bounds reports max_activation <= 1, not 1 + 1e-7.
    let within = (1.0 - settings.level_abs_tol) / (1.0 + settings.level_rel_tol) - STRENGTH_MARGIN;
    let level_cap = cap(beta0, settings).max(within);
    let ub: Vec<f64> = sc.upper.iter().map(|&u| u.min(level_cap)).collect();
    let want: Vec<f64> = (0..n).map(|i| measured[i].max(sc.lower[i])).collect();
    let room: Vec<f64> = (0..n).map(|i| want[i] - sc.lower[i]).collect();

    // variables: a (0..n), r (n..2n), [t (2n) in R3], then the contacts
    let build = |with_t: bool| {
        let mut model = ConicModel::new(2 * n + usize::from(with_t));
        model.feasibility(&sc, &ub);
        for i in 0..n {
            model.le(&[(i, -1.0), (n + i, -1.0)], -want[i], RowTag::Lower(i));
        }
        for i in 0..n {
            model.le(&[(n + i, -1.0)], 0.0, RowTag::Other);
            model.le(&[(n + i, 1.0)], room[i], RowTag::Other);
        }
        model
    };
    let mut lp = build(false);
    for i in 0..n {
        lp.cost(n + i, 1.0);
    }
    let out = lp.solve(settings, "emg-relax-lp");
    stages.push(out.info.clone());
    if out.outcome() != Outcome::Solved {
        return Ok(Err(match failed_status(p, &lp, &out) {
            // Cannot happen in exact arithmetic (r = m - l is feasible at beta0 <= cap): say so.
            RecruitStatus::Infeasible { reason } => RecruitStatus::NumericalError { detail: format!("the bound relaxation LP reported infeasible although the problem without the bounds solved: {reason}") },
            s => s,
        }));
    }
    let total: f64 = out.x[n..2 * n].iter().map(|v| v.max(0.0)).sum();
    let mut r: Vec<f64> = out.x[n..2 * n].to_vec();
    if total > HOLD_ABS {
        let t = 2 * n;
        let mut soc = build(true);
        soc.cost(t, 1.0);
        let sum: Vec<(usize, f64)> = (0..n).map(|i| (n + i, 1.0)).collect();
        // the least total itself (to the interior point's tolerance): a slab above it would
        // let the spread stage buy evenness with extra relaxation
        soc.le(&sum, total + HOLD_ABS, RowTag::Other);
        let rest: Vec<usize> = (n..2 * n).collect();
        soc.soc(t, &rest);
        let out2 = soc.solve(settings, "emg-relax-spread-soc");
        stages.push(out2.info.clone());
        if out2.outcome() == Outcome::Solved {
            r = out2.x[n..2 * n].to_vec();
        }
        // else the LP's relaxation (least total, possibly not the evenest) stands
    }
    // At or below the LP's tolerance nothing had to give: the measured bounds stand exactly.
    let relaxed_by = if total > HOLD_ABS { DVector::from_fn(n, |i, _| r[i].clamp(0.0, room[i])) } else { DVector::zeros(n) };
    let lower = DVector::from_fn(n, |i, _| (want[i] - relaxed_by[i]).max(sc.lower[i]));
    Ok(Ok(BoundRelaxation { lower, relaxed_by, level_without: beta0, cap: level_cap, stages }))
}

/// What the tracking stage found.
#[derive(Debug, Clone)]
pub struct Tracking {
    /// The min/max level `beta*` of the problem.
    pub level: f64,
    /// The cap the tracked answer was held under: `beta* x slack`.
    pub cap: f64,
    /// `||a_S - m_S||_2` at the answer, activation.
    pub distance: f64,
}

/// Min/max level, then the activations nearest (2-norm) to `targets` (muscle
/// index, measured activation) among those in equilibrium within the bounds
/// and under `level x slack`, then the least-norm of those. `slack >= 1`.
pub fn track(p: &RecruitmentProblem, targets: &[(usize, f64)], slack: f64, settings: &RecruitSettings) -> Result<(Recruitment, Option<Tracking>), ProblemError> {
    p.validate()?;
    settings.validate()?;
    if !(slack.is_finite() && slack >= 1.0) {
        return Err(ProblemError::InvalidSetting { name: "track slack", value: slack, why: "must be finite and >= 1" });
    }
    let n = p.n_muscles();
    for &(i, m) in targets {
        if i >= n {
            return Err(ProblemError::DimensionMismatch { what: "tracked muscle index (columns of moment_arms)", expected: n, found: i });
        }
        if !m.is_finite() {
            return Err(ProblemError::NonFinite { what: "tracked activation", location: format!("muscle '{}'", p.muscle_name(i)), value: m });
        }
    }
    let start = Instant::now();
    let sc = match scaling::reduce(p) {
        Ok(sc) => sc,
        Err(reason) => {
            let run = Run { activations: None, contacts: None, status: RecruitStatus::Infeasible { reason }, stages: vec![], levels: vec![], polished: false, fallback: None, level_groups: vec![] };
            return Ok((assemble(p, settings, run, start), None));
        }
    };
    let mut stages = Vec::new();
    let (beta, point, point_contacts) = match stage_one(&sc, settings, &mut stages) {
        StageOne::Solved { beta, point, contacts } => (beta, point, contacts),
        StageOne::Failed(m0, lp) => {
            let status = failed_status(p, &m0, &lp);
            let run = Run { activations: activations_of(&lp, n), contacts: m0.contact_values(&lp), status, stages, levels: vec![], polished: false, fallback: None, level_groups: vec![] };
            return Ok((assemble(p, settings, run, start), None));
        }
    };
    let track_cap = cap(beta * slack, settings);
    let ub: Vec<f64> = sc.upper.iter().map(|&u| u.min(track_cap)).collect();
    let k = targets.len();
    // variables: a (0..n), t (n), e (n+1..n+1+k), [s (n+1+k) in T3], then the contacts
    let (t, e0, s) = (n, n + 1, n + 1 + k);
    let build = |with_s: bool| {
        let mut model = ConicModel::new(n + 1 + k + usize::from(with_s));
        model.feasibility(&sc, &ub);
        for (j, &(i, m)) in targets.iter().enumerate() {
            model.eq(&[(e0 + j, 1.0), (i, -1.0)], -m, RowTag::Other);
        }
        let es: Vec<usize> = (e0..e0 + k).collect();
        model.soc(t, &es);
        model
    };
    let mut m2 = build(false);
    m2.cost(t, 1.0);
    let out2 = m2.solve(settings, "emg-track-soc");
    stages.push(out2.info.clone());
    if out2.outcome() != Outcome::Solved {
        let status = match failed_status(p, &m2, &out2) {
            RecruitStatus::Infeasible { reason } => RecruitStatus::NumericalError { detail: format!("the tracking stage reported infeasible after a solved min/max LP: {reason}") },
            st => st,
        };
        let run = Run { activations: point, contacts: point_contacts, status, stages, levels: vec![beta], polished: false, fallback: None, level_groups: vec![] };
        return Ok((assemble(p, settings, run, start), None));
    }
    let dist = out2.x[t].max(0.0);
    let mut m3 = build(true);
    m3.cost(s, 1.0);
    m3.le(&[(t, 1.0)], dist * (1.0 + HOLD_REL) + HOLD_ABS, RowTag::Other);
    let all: Vec<usize> = (0..n).collect();
    m3.soc(s, &all);
    let out3 = m3.solve(settings, "emg-track-min-norm-soc");
    stages.push(out3.info.clone());
    let (activations, contacts, fallback) = if out3.outcome() == Outcome::Solved {
        (activations_of(&out3, n), m3.contact_values(&out3), None)
    } else {
        (activations_of(&out2, n), m2.contact_values(&out2), Some(format!("the least-norm stage after tracking ended {}; the tracking stage's point stands (the untracked muscles are not unique)", out3.info.status)))
    };
    let run = Run { activations, contacts, status: RecruitStatus::Solved, stages, levels: vec![beta], polished: false, fallback, level_groups: vec![] };
    let r = assemble(p, settings, run, start);
    let distance = targets.iter().map(|&(i, m)| (r.activations[i] - m).powi(2)).sum::<f64>().sqrt();
    Ok((r, Some(Tracking { level: beta, cap: track_cap, distance })))
}
