//! Min/max recruitment in two stages.
//!
//! 1. LP: `min beta  s.t.  A a = b,  a_i <= beta,  lower <= a <= upper,  beta >= 0`
//!    (`beta` is not bounded by 1).
//! 2. SOCP: with `cap = beta* (1 + level_rel_tol) + level_abs_tol`,
//!    `min t  s.t.  ||a||_2 <= t,  A a = b,  lower <= a <= min(upper, cap)`.
//!    Strictly convex in `a`, so the activations are unique and continuous in `d`;
//!    the reported maximum lies in `[beta*, cap]`. Solved first by the certified dual
//!    Newton path (`dual.rs`), by Clarabel when that path cannot certify its answer.

use super::conic::{ConicModel, Outcome, RowTag, StageOutcome};
use super::polish::polish_point;
use super::problem::RecruitmentProblem;
use super::scaling::Scaled;
use super::settings::RecruitSettings;
use super::solution::{RecruitStatus, Run, StageInfo};

/// Groups held at a level: each member is capped, `a_i <= cap_g`. (Caps rather than
/// shared-variable equalities: a borderline member wrongly put in a group then only
/// costs a cap it does not reach, instead of forcing it equal to the others.)
pub(crate) type Groups = [(Vec<usize>, f64)];

/// Add the group caps.
pub(crate) fn add_groups(model: &mut ConicModel, groups: &Groups) {
    for (members, cap) in groups {
        for &i in members {
            model.le(&[(i, 1.0)], *cap, RowTag::Other);
        }
    }
}

/// One level LP: `min beta` over the muscles marked free (`a_i <= beta`);
/// the others are held by `ub` and `groups`. Variables: `a` (0..n), `beta` (n). Returns the model, the outcome and the row index of each free muscle's
/// level row.
pub(crate) fn level_lp(
    sc: &Scaled,
    ub: &[f64],
    groups: &Groups,
    free: &[bool],
    settings: &RecruitSettings,
    name: &str,
) -> (ConicModel, StageOutcome, Vec<Option<usize>>) {
    let n = sc.n;
    let beta = n;
    let mut model = ConicModel::new(beta + 1);
    model.cost(beta, 1.0);
    model.feasibility(sc, ub);
    add_groups(&mut model, groups);
    let mut rows = vec![None; n];
    for i in 0..n {
        if free[i] {
            rows[i] = Some(model.le(&[(i, 1.0), (beta, -1.0)], 0.0, RowTag::Level));
        }
    }
    model.le(&[(beta, -1.0)], 0.0, RowTag::Other);
    let out = model.solve(settings, name);
    (model, out, rows)
}

/// `min ||a||_2` over the feasible set with activation caps `ub` and `groups`.
/// Variables `a`, `t`.
pub(crate) fn min_norm(sc: &Scaled, ub: &[f64], groups: &Groups, settings: &RecruitSettings, name: &str) -> (ConicModel, StageOutcome) {
    let n = sc.n;
    let t = n;
    let mut model = ConicModel::new(t + 1);
    model.cost(t, 1.0);
    model.feasibility(sc, ub);
    add_groups(&mut model, groups);
    let rest: Vec<usize> = (0..n).collect();
    model.soc(t, &rest);
    let out = model.solve(settings, name);
    (model, out)
}

/// Settings for a quick interior-point guess that only has to find the active set.
pub(crate) fn guess_settings(settings: &RecruitSettings) -> RecruitSettings {
    RecruitSettings {
        tol_gap_abs: settings.guess_tol,
        tol_gap_rel: settings.guess_tol,
        tol_feas: settings.guess_tol,
        ..settings.clone()
    }
}

/// Fast path of stage 2: an interior-point guess on a thicker slab
/// (`cap = beta (1 + guess_level_rel_tol) + level_abs_tol`) at the loose `guess_tol`,
/// then exact polishing against the true caps `ub`. `None` if off or if polishing fails
/// (the caller then solves stage 2 at full accuracy).
fn fast_min_norm(sc: &Scaled, beta: f64, ub: &[f64], settings: &RecruitSettings, stages: &mut Vec<super::solution::StageInfo>) -> Option<(Vec<f64>, Vec<f64>)> {
    if !settings.fast_polish {
        return None;
    }
    let wide = beta.max(0.0) * (1.0 + settings.guess_level_rel_tol) + settings.level_abs_tol;
    let ub_guess: Vec<f64> = sc.upper.iter().map(|&u| u.min(wide)).collect();
    let (model, out) = min_norm(sc, &ub_guess, &[], &guess_settings(settings), "min-norm-soc-guess");
    stages.push(out.info.clone());
    if out.outcome() != Outcome::Solved {
        return None;
    }
    polish_point(sc, ub, &model, &out, 2)
}

/// A certified fast path's stage, timed and recorded: `Certified` with its iterations, or
/// `NotCertified: <why>` (the caller then solves the stage with Clarabel). `None` when the
/// path is off or declines.
fn certified_stage<T>(on: bool, name: &str, stages: &mut Vec<StageInfo>, solve: impl FnOnce() -> Result<T, String>, iterations: impl Fn(&T) -> u32) -> Option<T> {
    if !on {
        return None;
    }
    let start = std::time::Instant::now();
    let answer = solve();
    let time_us = start.elapsed().as_micros() as u64;
    match answer {
        Ok(found) => {
            stages.push(StageInfo { name: name.into(), status: "Certified".into(), iterations: iterations(&found), time_us });
            Some(found)
        }
        Err(why) => {
            stages.push(StageInfo { name: name.into(), status: format!("NotCertified: {why}; Clarabel solves the stage"), iterations: 0, time_us });
            None
        }
    }
}

/// Stage 2 by the certified dual path (`dual.rs`), if on.
pub(crate) fn dual_min_norm(sc: &Scaled, ub: &[f64], contact_guess: Option<&[f64]>, settings: &RecruitSettings, stages: &mut Vec<StageInfo>) -> Option<(Vec<f64>, Vec<f64>)> {
    certified_stage(settings.dual_fast_path, "min-norm-dual", stages, || super::dual::min_norm(sc, ub, contact_guess), |c| c.newton_steps).map(|c| (c.activations, c.contacts))
}

/// The upper bounds with each group's cap on its members.
pub(crate) fn capped_upper(sc: &Scaled, groups: &Groups) -> Vec<f64> {
    let mut ub = sc.upper.clone();
    for (members, c) in groups {
        for &i in members {
            ub[i] = ub[i].min(*c);
        }
    }
    ub
}

/// The level cap held in later stages.
pub(crate) fn cap(level: f64, settings: &RecruitSettings) -> f64 {
    level.max(0.0) * (1.0 + settings.level_rel_tol) + settings.level_abs_tol
}

/// Map a non-solved stage to a status.
pub(crate) fn failed_status(p: &RecruitmentProblem, model: &ConicModel, out: &StageOutcome) -> RecruitStatus {
    match out.outcome() {
        Outcome::Solved => RecruitStatus::Solved,
        Outcome::Infeasible => RecruitStatus::Infeasible { reason: model.explain_infeasible(p, &out.z) },
        Outcome::MaxIterations => RecruitStatus::MaxIterations,
        Outcome::Failed(detail) => RecruitStatus::NumericalError { detail },
    }
}

/// Scaled-row shortfall above which the elastic check calls a problem infeasible.
const SHORTFALL_TOL: f64 = 1e-6;

/// When a level LP stalls (interior-point methods can fail to certify
/// infeasibility on degenerate sets, e.g. every muscle capped at 0), decide
/// feasibility with an LP that always has a solution: minimize the total
/// slack of `A a + p - m = b` within the bounds. A positive optimum proves
/// infeasibility and names the rows that cannot be met.
pub(crate) fn elastic_status(p: &RecruitmentProblem, sc: &Scaled, ub: &[f64], settings: &RecruitSettings, stages: &mut Vec<super::solution::StageInfo>) -> Option<RecruitStatus> {
    let rows = sc.a.nrows();
    let mut model = ConicModel::new(sc.n + 2 * rows);
    for j in sc.n..sc.n + 2 * rows {
        model.cost(j, 1.0);
    }
    model.elastic_feasibility(sc, ub, sc.n);
    let out = model.solve(settings, "elastic-feasibility");
    stages.push(out.info.clone());
    if out.outcome() != Outcome::Solved {
        return None;
    }
    let short: Vec<usize> = (0..rows).filter(|&r| out.x[sc.n + r] + out.x[sc.n + rows + r] > SHORTFALL_TOL).collect();
    if short.is_empty() {
        return None;
    }
    let mut dofs: Vec<String> = Vec::new();
    for &r in &short {
        match &sc.origin[r] {
            super::scaling::RowOrigin::Dof(j) => dofs.push(format!("'{}'", p.dof_name(*j))),
            super::scaling::RowOrigin::Projected(js) => dofs.extend(js.iter().map(|j| format!("'{}'", p.dof_name(*j)))),
        }
    }
    dofs.dedup();
    Some(RecruitStatus::Infeasible { reason: format!("no activations within the bounds meet the demand at dofs {} (shown by a minimum-shortfall LP)", dofs.join(", ")) })
}

/// Finite activations of a stage, if any.
pub(crate) fn activations_of(out: &StageOutcome, n: usize) -> Option<Vec<f64>> {
    if out.finite && out.x.len() >= n {
        Some(out.x[..n].to_vec())
    } else {
        None
    }
}

/// A level LP by the certified simplex (`simplex.rs`), if on: `ub` the caps, `free` the
/// muscles with an `a_i <= beta` row.
pub(crate) fn simplex_level(sc: &Scaled, ub: &[f64], free: &[bool], name: &str, settings: &RecruitSettings, stages: &mut Vec<StageInfo>) -> Option<super::simplex::Level> {
    certified_stage(settings.lp_fast_path, name, stages, || super::simplex::level(sc, ub, free), |l| l.pivots)
}

/// Stage 1's answer: the level with its point and contact variables (scaled units, if
/// the problem has contacts), or the Clarabel model and outcome that did not solve.
pub(crate) enum StageOne {
    Solved { beta: f64, point: Option<Vec<f64>>, contacts: Option<Vec<f64>> },
    Failed(ConicModel, StageOutcome),
}

/// Stage 1, the min/max level LP over every muscle: the certified simplex first, Clarabel
/// when it is off or declines.
pub(crate) fn stage_one(sc: &Scaled, settings: &RecruitSettings, stages: &mut Vec<StageInfo>) -> StageOne {
    let free = vec![true; sc.n];
    if let Some(level) = simplex_level(sc, &sc.upper, &free, "minmax-simplex", settings, stages) {
        return StageOne::Solved { beta: level.beta, point: Some(level.activations), contacts: (sc.n_contact() > 0).then_some(level.contacts) };
    }
    let (model, lp, _) = level_lp(sc, &sc.upper, &[], &free, settings, "minmax-lp");
    stages.push(lp.info.clone());
    if lp.outcome() != Outcome::Solved {
        return StageOne::Failed(model, lp);
    }
    StageOne::Solved { beta: lp.x[sc.n].max(0.0), point: activations_of(&lp, sc.n), contacts: model.contact_values(&lp) }
}

/// Min/max followed by the min-norm stage.
pub(crate) fn solve(p: &RecruitmentProblem, sc: &Scaled, settings: &RecruitSettings) -> Run {
    let n = sc.n;
    let mut stages = Vec::new();
    let (beta, point, point_contacts) = match stage_one(sc, settings, &mut stages) {
        StageOne::Solved { beta, point, contacts } => (beta, point, contacts),
        StageOne::Failed(model, lp) => {
            let mut status = failed_status(p, &model, &lp);
            if !matches!(status, RecruitStatus::Infeasible { .. }) {
                if let Some(s) = elastic_status(p, sc, &sc.upper, settings, &mut stages) {
                    status = s;
                }
            }
            return Run { activations: activations_of(&lp, n), contacts: model.contact_values(&lp), status, stages, levels: vec![], polished: false, fallback: None, level_groups: vec![] };
        }
    };
    let c = cap(beta, settings);
    let ub: Vec<f64> = sc.upper.iter().map(|&u| u.min(c)).collect();
    let fast = dual_min_norm(sc, &ub, point_contacts.as_deref(), settings, &mut stages).or_else(|| fast_min_norm(sc, beta, &ub, settings, &mut stages));
    if let Some((a, y)) = fast {
        return Run { activations: Some(a), contacts: Some(y), status: RecruitStatus::Solved, stages, levels: vec![beta], polished: true, fallback: None, level_groups: vec![] };
    }
    let (model2, soc) = min_norm(sc, &ub, &[], settings, "min-norm-soc");
    stages.push(soc.info.clone());
    if soc.outcome() != Outcome::Solved {
        // keep stage 1's (feasible, optimal) point; report why uniqueness failed
        let status = match failed_status(p, &model2, &soc) {
            RecruitStatus::Infeasible { reason } => RecruitStatus::NumericalError {
                detail: format!("min-norm stage reported infeasible after a solved LP: {reason}"),
            },
            s => s,
        };
        return Run { activations: point, contacts: point_contacts, status, stages, levels: vec![beta], polished: false, fallback: None, level_groups: vec![] };
    }
    let (activations, contacts, polished) = match polish_point(sc, &ub, &model2, &soc, 2) {
        Some((a, y)) => (Some(a), Some(y), true),
        None => (activations_of(&soc, n), model2.contact_values(&soc), false),
    };
    Run {
        polished,
        fallback: None,
        level_groups: vec![],
        activations,
        contacts,
        status: RecruitStatus::Solved,
        stages,
        levels: vec![beta],
    }
}
