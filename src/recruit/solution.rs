//! The answer: activations, forces, support reactions, status and per-stage
//! diagnostics; and the final polishing shared by all criteria.

use super::problem::RecruitmentProblem;
use super::settings::RecruitSettings;
use nalgebra::DVector;
use serde::Serialize;
use std::fmt;
use std::time::Instant;

/// Outcome of a recruitment solve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum RecruitStatus {
    /// Solved to the requested accuracy; the residual check passed.
    Solved,
    /// No activations within the bounds meet the demand.
    Infeasible {
        /// Which dofs and bounds are in conflict.
        reason: String,
    },
    /// An interior-point solve hit its iteration (or time) cap.
    MaxIterations,
    /// A solve failed numerically, or the final residual check failed.
    NumericalError {
        /// What failed.
        detail: String,
    },
}

impl fmt::Display for RecruitStatus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RecruitStatus::Solved => write!(f, "Solved"),
            RecruitStatus::Infeasible { reason } => write!(f, "Infeasible: {reason}"),
            RecruitStatus::MaxIterations => write!(f, "MaxIterations"),
            RecruitStatus::NumericalError { detail } => write!(f, "NumericalError: {detail}"),
        }
    }
}

impl RecruitStatus {
    /// `true` for [`RecruitStatus::Solved`].
    pub fn is_solved(&self) -> bool {
        matches!(self, RecruitStatus::Solved)
    }
}

/// One interior-point solve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StageInfo {
    /// Stage name, e.g. `minmax-simplex`, `minmax-lp`, `min-norm-dual`, `min-norm-soc`, `lex-level-2`, `lex-verify`.
    pub name: String,
    /// Clarabel's status, e.g. `Solved`; for `minmax-simplex` and `min-norm-dual` `Certified` or `NotCertified: <why>`.
    pub status: String,
    /// Interior-point iterations (count); simplex pivots, dual Newton steps.
    pub iterations: u32,
    /// Setup plus solve wall time, microseconds.
    pub time_us: u64,
}

/// The recruitment found.
///
/// For a status other than `Solved` the vectors still hold finite numbers: the
/// best point available (the last feasible stage's, or the lower bounds).
#[derive(Debug, Clone)]
pub struct Recruitment {
    /// Outcome.
    pub status: RecruitStatus,
    /// a_i, dimensionless (f_i / N_i), within the bounds exactly.
    pub activations: DVector<f64>,
    /// f_i = N_i a_i, newtons.
    pub forces: DVector<f64>,
    /// s, the support reactions (minimum-norm least squares given the forces and
    /// contacts), units of S's columns.
    pub supports: DVector<f64>,
    /// c, the contact forces, N, per contact its components in order (normal,
    /// then tangential): normal >= 0, tangential within the friction cone.
    pub contacts: DVector<f64>,
    /// beta = max_i a_i (0 without muscles), dimensionless.
    pub max_activation: f64,
    /// Solved and beta <= 1 + strength_tol.
    pub within_strength: bool,
    /// Iterations summed over the stages (interior-point iterations, simplex pivots, dual Newton steps).
    pub iterations: u32,
    /// Wall time of the whole call, microseconds.
    pub solve_time_us: u64,
    /// One entry per Clarabel solve.
    pub stages: Vec<StageInfo>,
    /// ||C f + S s + G c - d||_2, N·m.
    pub residual_norm: f64,
    /// Min/max levels found: [beta*] for MinMax, the successive group levels for
    /// MinMaxLexicographic (descending), empty for Polynomial.
    pub levels: Vec<f64>,
    /// The strictly convex stage's answer was polished to its exact KKT point
    /// (`polish.rs`); false: the interior-point answer stands.
    pub polished: bool,
    /// Set when a stage stalled and the answer comes from a fallback: which stage
    /// and what the answer is instead (the status is still `Solved` if it checks out).
    pub fallback: Option<String>,
    /// MinMaxLexicographic: the muscles held at each of `levels` (capped at it in the
    /// later stages; when splitting stopped, a last group is held under the last
    /// level); empty for the other criteria.
    pub level_groups: Vec<Vec<usize>>,
}

/// What a criterion hands back before polishing.
pub(crate) struct Run {
    /// Activations (un-clamped), if any finite point is available.
    pub activations: Option<Vec<f64>>,
    /// Contact variables of the same point (scaled units), if the problem has contacts.
    pub contacts: Option<Vec<f64>>,
    pub status: RecruitStatus,
    pub stages: Vec<StageInfo>,
    pub levels: Vec<f64>,
    pub polished: bool,
    /// What a stage that stalled left (see [`Recruitment::fallback`]).
    pub fallback: Option<String>,
    /// See [`Recruitment::level_groups`].
    pub level_groups: Vec<Vec<usize>>,
}

/// Clamp to the bounds, recover the supports, compute the residual, check it.
pub(crate) fn assemble(p: &RecruitmentProblem, settings: &RecruitSettings, run: Run, start: Instant) -> Recruitment {
    let n = p.n_muscles();
    let k = p.n_supports();
    let a = DVector::from_fn(n, |i, _| {
        let lo = p.lower_bound(i);
        let up = p.upper_bound(i);
        match &run.activations {
            Some(v) if v[i].is_finite() => v[i].clamp(lo, up),
            _ => lo,
        }
    });
    let forces = a.component_mul(&p.strengths);
    let contacts = contact_forces(p, run.contacts.as_deref(), super::scaling::contact_scale(p));
    let mut unmet = &p.demand - &p.moment_arms * &forces;
    if !p.contacts.is_empty() {
        unmet -= p.contact_matrix() * &contacts;
    }
    let supports = if k == 0 {
        DVector::zeros(0)
    } else {
        let svd = p.supports.clone().svd(true, true);
        let smax = svd.singular_values.iter().cloned().fold(0.0, f64::max);
        let eps = smax * 1e-12 * (p.n_dof().max(k) as f64);
        match svd.solve(&unmet, eps) {
            Ok(s) if s.iter().all(|v| v.is_finite()) => s,
            _ => DVector::zeros(k),
        }
    };
    let residual = if k == 0 { unmet.clone() } else { &unmet - &p.supports * &supports };
    let residual_norm = residual.norm();
    let max_activation = a.iter().cloned().fold(0.0, f64::max);
    let mut status = run.status;
    let limit = settings.max_residual_rel * p.demand.norm() + settings.max_residual_abs;
    if status.is_solved() && !(residual_norm <= limit) {
        status = RecruitStatus::NumericalError {
            detail: format!("residual ||C f + S s - d|| = {residual_norm:.3e} N·m exceeds {limit:.3e} N·m"),
        };
    }
    let within_strength = status.is_solved() && max_activation <= 1.0 + settings.strength_tol;
    let iterations = run.stages.iter().map(|s| s.iterations).sum();
    Recruitment {
        status,
        activations: a,
        forces,
        supports,
        contacts,
        max_activation,
        within_strength,
        iterations,
        solve_time_us: start.elapsed().as_micros() as u64,
        stages: run.stages,
        residual_norm,
        levels: run.levels,
        polished: run.polished,
        fallback: run.fallback,
        level_groups: run.level_groups,
    }
}

/// The contact forces, N, from the scaled variables, put exactly into their
/// cones (the solver's answer may sit a rounding error outside).
fn contact_forces(p: &RecruitmentProblem, scaled: Option<&[f64]>, scale: f64) -> DVector<f64> {
    let nc = p.n_contact_components();
    let mut c = DVector::zeros(nc);
    let Some(y) = scaled.filter(|y| y.len() == nc && y.iter().all(|v| v.is_finite())) else { return c };
    let mut col = 0;
    for contact in &p.contacts {
        let normal = (y[col] * scale).max(0.0);
        c[col] = normal;
        if contact.n_components() == 3 {
            let (t1, t2) = (y[col + 1] * scale, y[col + 2] * scale);
            let limit = contact.friction * normal;
            let t = t1.hypot(t2);
            let shrink = if t > limit { if t > 0.0 { limit / t } else { 0.0 } } else { 1.0 };
            c[col + 1] = t1 * shrink;
            c[col + 2] = t2 * shrink;
        }
        col += contact.n_components();
    }
    c
}
