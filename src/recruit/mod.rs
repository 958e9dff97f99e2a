//! Muscle recruitment: a pure, deterministic solver over matrices.
//!
//! Given moment arms `C` (n_dof x n_muscles, m), demand `d` (N·m), strengths `N`
//! (N), optional activation bounds and free supports `S`, find activations
//! `a = f / N` with `C f + S s = d` by one of the [`Criterion`]s. Every solve is one
//! or more Clarabel interior-point solves on a row-scaled system in activations
//! (see `scaling.rs`), except where a certified fast path answers first (min/max: the
//! level LP by `simplex.rs`, the min-norm stage by `dual.rs`; each returns only with a
//! KKT certificate, else Clarabel solves the stage); the answer is clamped to the bounds,
//! the supports are recovered by least squares and the residual is checked (`solution.rs`).
//!
//! No I/O, no geometry, no panics on numerical trouble: malformed input is a
//! [`ProblemError`]; everything else is a [`RecruitStatus`] in the [`Recruitment`].

mod conic;
mod dual;
mod emg;
mod lexicographic;
mod minmax;
mod polish;
mod polynomial;
mod problem;
mod scaling;
mod settings;
mod simplex;
mod solution;

pub use emg::{relax_lower_bounds, track, BoundRelaxation, Tracking, RELAX_TOL};
pub use problem::{Contact, Criterion, ProblemError, RecruitmentProblem};
pub use settings::RecruitSettings;
pub use solution::{RecruitStatus, Recruitment, StageInfo};

use std::time::Instant;

/// The min/max level `beta*` of `p` (the least largest activation, stage 1 of
/// [`Criterion::MinMax`]) by the certified simplex alone: no stage 2, no Clarabel.
/// `Ok(Err(why))` when the simplex cannot certify it (infeasible problems included);
/// [`solve`] then has Clarabel solve the stage. For benchmarks and cross-checks.
pub fn certified_minmax_level(p: &RecruitmentProblem) -> Result<Result<f64, String>, ProblemError> {
    p.validate()?;
    Ok(scaling::reduce(p).and_then(|sc| simplex::level(&sc, &sc.upper, &vec![true; sc.n]).map(|l| l.beta)))
}

/// Solve a recruitment problem.
///
/// `Err` only for malformed input or settings; numerical outcomes (including
/// infeasibility and iteration caps) are in [`Recruitment::status`].
pub fn solve(p: &RecruitmentProblem, settings: &RecruitSettings) -> Result<Recruitment, ProblemError> {
    p.validate()?;
    settings.validate()?;
    let start = Instant::now();
    let run = match scaling::reduce(p) {
        Err(reason) => solution::Run {
            activations: None,
            contacts: None,
            status: RecruitStatus::Infeasible { reason },
            stages: Vec::new(),
            levels: Vec::new(),
            polished: false,
            fallback: None,
        level_groups: vec![],
        },
        Ok(sc) => match p.criterion {
            Criterion::MinMax => minmax::solve(p, &sc, settings),
            Criterion::MinMaxLexicographic => lexicographic::solve(p, &sc, settings),
            Criterion::Polynomial { power } => polynomial::solve(p, &sc, settings, power),
        },
    };
    let r = solution::assemble(p, settings, run, start);
    if p.criterion == Criterion::MinMaxLexicographic && matches!(r.status, RecruitStatus::MaxIterations | RecruitStatus::NumericalError { .. }) {
        // A feasible problem always has its min/max answer; when the deeper levels
        // cannot be resolved, that answer (level 1, min-norm tie-break) stands, and says so.
        if let Ok(sc) = scaling::reduce(p) {
            let mut run = minmax::solve(p, &sc, settings);
            let mut stages = r.stages.clone();
            stages.append(&mut run.stages);
            run.stages = stages;
            run.fallback = Some(format!("the lexicographic levels were not resolved ({}); the min/max answer (level 1, min-norm tie-break) stands", r.status));
            let fallback = solution::assemble(p, settings, run, start);
            if fallback.status.is_solved() {
                return Ok(fallback);
            }
        }
    }
    Ok(r)
}
