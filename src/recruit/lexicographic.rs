//! Lexicographic min/max (AnyBody's equal-activation groups).
//!
//! Stage k solves the level LP of `minmax.rs` over the muscles not yet held, with the
//! held muscles capped at their level (`a_i <= level (1 + level_rel_tol) + level_abs_tol`).
//! The muscles that are at the new level `beta_k` in *every* optimal solution are then
//! held at it. They are found from the interior-point pair of each `a_i <= beta` row:
//! Clarabel converges to a strictly complementary pair (slack and dual not both
//! zero), and a dual > 0 in any optimal dual means the row is tight in every optimal
//! primal. With `ratio = dual / (slack / beta)`:
//! `ratio >= tight_ratio` is at the level, `ratio <= 1/tight_ratio` is not, and in
//! between a verification LP (`min a_i` over the optimal set) decides: at the level
//! iff that minimum is `>= beta (1 - verify_rel_tol)`. If no muscle qualifies (numerical
//! corner), the one with the largest dual is held, so each stage holds at least one.
//! A zero level holds every remaining muscle. At most n level stages, then the
//! min-norm SOC stage of `minmax.rs` with every muscle capped at its level.

use super::conic::{ConicModel, Outcome};
use super::minmax::{activations_of, cap, failed_status, level_lp, min_norm};
use super::polish::polish;
use super::problem::RecruitmentProblem;
use super::scaling::Scaled;
use super::settings::RecruitSettings;
use super::solution::{RecruitStatus, Run};

fn caps(sc: &Scaled, level: &[Option<f64>], settings: &RecruitSettings) -> Vec<f64> {
    (0..sc.n)
        .map(|i| match level[i] {
            Some(l) => sc.upper[i].min(cap(l, settings)),
            None => sc.upper[i],
        })
        .collect()
}

/// Least activation of muscle `i` over the feasible set with caps `ub`.
fn least_activation(sc: &Scaled, ub: &[f64], i: usize, settings: &RecruitSettings) -> (Option<f64>, super::solution::StageInfo) {
    let mut model = ConicModel::new(sc.n);
    model.cost(i, 1.0);
    model.feasibility(sc, ub);
    let out = model.solve(settings, "lex-verify");
    let v = if out.outcome() == Outcome::Solved { Some(out.x[i]) } else { None };
    (v, out.info)
}

pub(crate) fn solve(p: &RecruitmentProblem, sc: &Scaled, settings: &RecruitSettings) -> Run {
    let n = sc.n;
    let mut level: Vec<Option<f64>> = vec![None; n];
    let mut levels = Vec::new();
    let mut stages = Vec::new();
    let mut last: Option<Vec<f64>> = None;
    for stage in 0..n {
        let free: Vec<bool> = level.iter().map(|l| l.is_none()).collect();
        if !free.iter().any(|&f| f) {
            break;
        }
        let ub = caps(sc, &level, settings);
        let (model, out, rows) = level_lp(sc, &ub, &free, settings, &format!("lex-level-{}", stage + 1));
        stages.push(out.info.clone());
        if out.outcome() != Outcome::Solved {
            let status = match failed_status(p, &model, &out) {
                RecruitStatus::Infeasible { reason } if stage > 0 => RecruitStatus::NumericalError {
                    detail: format!("level stage {} reported infeasible after solved stages: {reason}", stage + 1),
                },
                s => s,
            };
            let activations = if stage == 0 { activations_of(&out, n) } else { last };
            return Run { activations, status, stages, levels, polished: false };
        }
        let beta = out.x[n].max(0.0);
        last = activations_of(&out, n);
        levels.push(beta);
        if beta <= settings.level_abs_tol {
            for i in 0..n {
                if free[i] {
                    level[i] = Some(beta);
                }
            }
            break;
        }
        let mut tight = Vec::new();
        let mut borderline = Vec::new();
        let mut best: Option<(usize, f64)> = None;
        for i in 0..n {
            let Some(r) = rows[i] else { continue };
            let slack = (out.s[r] / beta).max(1e-300);
            let dual = out.z[r];
            if best.map_or(true, |(_, z)| dual > z) {
                best = Some((i, dual));
            }
            let ratio = dual / slack;
            if ratio >= settings.tight_ratio {
                tight.push(i);
            } else if ratio > 1.0 / settings.tight_ratio {
                borderline.push((i, ratio));
            }
        }
        if !borderline.is_empty() {
            let c = cap(beta, settings);
            let ub_opt: Vec<f64> = (0..n).map(|i| if free[i] { sc.upper[i].min(c) } else { ub[i] }).collect();
            for (i, ratio) in borderline {
                let (least, info) = least_activation(sc, &ub_opt, i, settings);
                stages.push(info);
                let at_level = match least {
                    Some(v) => v >= beta * (1.0 - settings.verify_rel_tol) - settings.level_abs_tol,
                    None => ratio >= 1.0,
                };
                if at_level {
                    tight.push(i);
                }
            }
        }
        if tight.is_empty() {
            if let Some((i, _)) = best {
                tight.push(i);
            }
        }
        for i in tight {
            level[i] = Some(beta);
        }
    }
    let ub = caps(sc, &level, settings);
    let (model, soc) = min_norm(sc, &ub, settings, "min-norm-soc");
    stages.push(soc.info.clone());
    if soc.outcome() != Outcome::Solved {
        let status = match failed_status(p, &model, &soc) {
            RecruitStatus::Infeasible { reason } => RecruitStatus::NumericalError {
                detail: format!("min-norm stage reported infeasible after solved level stages: {reason}"),
            },
            s => s,
        };
        return Run { activations: last, status, stages, levels, polished: false };
    }
    let polished = polish(sc, &ub, &model, &soc, 2);
    Run {
        polished: polished.is_some(),
        activations: polished.or_else(|| activations_of(&soc, n)),
        status: RecruitStatus::Solved,
        stages,
        levels,
    }
}
