//! Lexicographic min/max (AnyBody's equal-activation groups).
//!
//! Stage k solves the level LP of `minmax.rs` over the muscles not yet held, by the
//! certified simplex (`simplex.rs`) when `lp_fast_path` is on and it certifies, else by
//! Clarabel as below. The simplex's certificate gives exact multipliers `mu_i` of the
//! `a_i <= beta` rows, so a muscle is at the level in every optimal solution when
//! `mu_i > 1e-9` (complementary slackness), is not when it is below the level at the
//! simplex's optimum, and is verified (`lex-verify`) when it is at the level with a zero
//! multiplier (degenerate). Each
//! earlier stage's muscles form a group held by `a_i <= level_g (1 + level_rel_tol) +
//! level_abs_tol`.
//! The muscles that are at the new level `beta_k` in *every* optimal solution are then
//! held at it. They are found from the interior-point pair of each `a_i <= beta` row:
//! Clarabel converges to a strictly complementary pair (slack and dual not both
//! zero), and a dual > 0 in any optimal dual means the row is tight in every optimal
//! primal. With `ratio = dual / (slack / beta)`:
//! `ratio >= tight_ratio` is at the level, `ratio <= 1/tight_ratio` is not, and in
//! between a verification LP (`min a_i` over the optimal set) decides: at the level
//! iff that minimum is `>= beta (1 - verify_rel_tol)`. If no muscle qualifies (numerical
//! corner), the one with the largest dual is held, so each stage holds at least one.
//! A level at or below `max(level_abs_tol, lex_floor_rel * level_1)` holds every
//! remaining muscle (tiny levels are not split further). A later level LP reported infeasible
//! (held caps a hair too tight for the interior point) is retried once with the held
//! caps relaxed 100x (except the first group's, which sets the reported maximum); if a later level LP still fails, splitting stops there and the
//! remaining muscles are held under the last level (visible in `stages`/`levels`). At most n level stages, then the min-norm stage of
//! `minmax.rs` over the groups (its certified dual path first, Clarabel when that declines). The lexicographic point is unique, so that stage only
//! refines it: if it fails, the last level LP's point is kept (status still Solved,
//! subject to the residual check). The group structure is not polished (`polished`
//! is false).

use super::conic::{ConicModel, Outcome};
use super::minmax::{activations_of, add_groups, cap, capped_upper, failed_status, level_lp, min_norm};
use super::problem::RecruitmentProblem;
use super::scaling::Scaled;
use super::settings::RecruitSettings;
use super::solution::{RecruitStatus, Run, StageInfo};

fn capped(groups: &[(Vec<usize>, f64)], settings: &RecruitSettings) -> Vec<(Vec<usize>, f64)> {
    groups.iter().map(|(m, l)| (m.clone(), cap(*l, settings))).collect()
}

/// Least activation of muscle `i` over the feasible set with caps `ub` and groups.
fn least_activation(sc: &Scaled, ub: &[f64], groups: &[(Vec<usize>, f64)], i: usize, settings: &RecruitSettings) -> (Option<f64>, StageInfo) {
    let mut model = ConicModel::new(sc.n);
    model.cost(i, 1.0);
    model.feasibility(sc, ub);
    add_groups(&mut model, groups);
    let out = model.solve(settings, "lex-verify");
    let v = if out.outcome() == Outcome::Solved { Some(out.x[i]) } else { None };
    (v, out.info)
}

/// The borderline muscles (each with the guess that stands if its LP fails) that are at
/// level `beta` in every optimal solution: their least activation over the optimal set
/// (`lex-verify`) is `>= beta (1 - verify_rel_tol)`.
fn verify(sc: &Scaled, free: &[bool], beta: f64, gcaps: &[(Vec<usize>, f64)], borderline: &[(usize, bool)], settings: &RecruitSettings, stages: &mut Vec<StageInfo>) -> Vec<usize> {
    if borderline.is_empty() {
        return Vec::new();
    }
    let c = cap(beta, settings);
    let ub_opt: Vec<f64> = (0..sc.n).map(|i| if free[i] { sc.upper[i].min(c) } else { sc.upper[i] }).collect();
    let mut at = Vec::new();
    for &(i, guess) in borderline {
        let (least, info) = least_activation(sc, &ub_opt, gcaps, i, settings);
        stages.push(info);
        let at_level = match least {
            Some(v) => v >= beta * (1.0 - settings.verify_rel_tol) - settings.level_abs_tol,
            None => guess,
        };
        if at_level {
            at.push(i);
        }
    }
    at
}

/// A level at or below this (a fraction of the first level, at least the absolute
/// tolerance) holds every remaining muscle in one last group.
fn level_floor(first_level: f64, settings: &RecruitSettings) -> f64 {
    settings.level_abs_tol.max(settings.lex_floor_rel * first_level)
}

/// Hold the muscles found at `beta` as the next group.
fn hold(mut tight: Vec<usize>, beta: f64, held: &mut [bool], groups: &mut Vec<(Vec<usize>, f64)>) {
    tight.sort_unstable();
    for &i in &tight {
        held[i] = true;
    }
    groups.push((tight, beta));
}

/// Multiplier of a level row above which the certified simplex's muscle is at the level
/// in every optimal solution (the multipliers are O(1): they sum to 1).
const TIGHT_DUAL: f64 = 1e-9;

/// A level LP by the certified simplex (`simplex.rs`), if on: the level, its point and
/// the muscles at it in every optimal solution (complementary slackness against the
/// certificate's multipliers; a muscle at the level with a zero multiplier is verified by
/// `lex-verify`). `None`, with the stage saying why, when it does not certify.
/// `first_level`: level 1, once solved.
fn simplex_level(sc: &Scaled, gcaps: &[(Vec<usize>, f64)], free: &[bool], first_level: Option<f64>, settings: &RecruitSettings, name: &str, stages: &mut Vec<StageInfo>) -> Option<(f64, Vec<f64>, Vec<f64>, Vec<usize>)> {
    let level = super::minmax::simplex_level(sc, &capped_upper(sc, gcaps), free, &format!("{name}-simplex"), settings, stages)?;
    let beta = level.beta;
    let free_muscles = (0..sc.n).filter(|&i| free[i]);
    let mut tight: Vec<usize>;
    if beta <= level_floor(first_level.unwrap_or(beta), settings) {
        tight = free_muscles.collect();
    } else {
        tight = free_muscles.clone().filter(|&i| level.level_duals[i] > TIGHT_DUAL).collect();
        let borderline: Vec<(usize, bool)> = free_muscles.clone().filter(|&i| level.level_duals[i] <= TIGHT_DUAL && level.activations[i] >= beta).map(|i| (i, false)).collect();
        tight.extend(verify(sc, free, beta, gcaps, &borderline, settings, stages));
        if tight.is_empty() {
            // every multiplier is zero only if the level is 0 (below the floor); keep one
            // muscle per level all the same
            tight.extend(free_muscles.max_by(|&i, &j| level.level_duals[i].total_cmp(&level.level_duals[j])));
        }
    }
    Some((beta, level.activations, level.contacts, tight))
}

pub(crate) fn solve(p: &RecruitmentProblem, sc: &Scaled, settings: &RecruitSettings) -> Run {
    let n = sc.n;
    let mut held = vec![false; n];
    let mut groups: Vec<(Vec<usize>, f64)> = Vec::new();
    let mut levels = Vec::new();
    let mut stages = Vec::new();
    let mut last: Option<Vec<f64>> = None;
    let mut last_contacts: Option<Vec<f64>> = None;
    let mut fallback: Option<String> = None;
    for stage in 0..n {
        let free: Vec<bool> = held.iter().map(|h| !h).collect();
        if !free.iter().any(|&f| f) {
            break;
        }
        let name = format!("lex-level-{}", stage + 1);
        let mut gcaps = capped(&groups, settings);
        if let Some((beta, point, contacts, tight)) = simplex_level(sc, &gcaps, &free, levels.first().copied(), settings, &name, &mut stages) {
            last = Some(point);
            last_contacts = (sc.n_contact() > 0).then_some(contacts);
            levels.push(beta);
            hold(tight, beta, &mut held, &mut groups);
            continue;
        }
        let (mut model, mut out, mut rows) = level_lp(sc, &sc.upper, &gcaps, &free, settings, &name);
        stages.push(out.info.clone());
        if stage > 0 && out.outcome() == Outcome::Infeasible {
            // the held levels came out a hair too tight for the interior point: relax them 100x once
            let wider = RecruitSettings {
                level_rel_tol: 100.0 * settings.level_rel_tol,
                level_abs_tol: 100.0 * settings.level_abs_tol,
                ..settings.clone()
            };
            // (the first group keeps its cap: it sets the reported maximum)
            gcaps = capped(&groups, &wider);
            gcaps[0].1 = cap(groups[0].1, settings);
            (model, out, rows) = level_lp(sc, &sc.upper, &gcaps, &free, settings, &format!("{name}-relaxed"));
            stages.push(out.info.clone());
        }
        // A deeper level LP at Clarabel's reduced accuracy (AlmostSolved) is not taken as a
        // level: measured against an independent simplex it can be off by 1e-3 (tests/recruit_vs_lp.rs).
        if stage > 0 && (out.outcome() != Outcome::Solved || out.info.status == "AlmostSolved") {
            // a deeper level failed numerically: stop splitting; the remaining muscles
            // go to the min-norm stage under the last level's cap (they were below it)
            let rest: Vec<usize> = (0..n).filter(|&i| free[i]).collect();
            let last_level = *levels.last().expect("stage > 0 has a level");
            fallback = Some(format!("{} ended {}; the {} muscles below level {} were not split further", out.info.name, out.info.status, rest.len(), stage));
            groups.push((rest, last_level));
            break;
        }
        if out.outcome() != Outcome::Solved {
            let status = match failed_status(p, &model, &out) {
                RecruitStatus::Infeasible { reason } if stage > 0 => RecruitStatus::NumericalError {
                    detail: format!("level stage {} reported infeasible after solved stages: {reason}", stage + 1),
                },
                RecruitStatus::Infeasible { reason } => RecruitStatus::Infeasible { reason },
                s => super::minmax::elastic_status(p, sc, &sc.upper, settings, &mut stages).unwrap_or(s),
            };
            let (activations, contacts) = if stage == 0 { (activations_of(&out, n), model.contact_values(&out)) } else { (last, last_contacts) };
            let level_groups = groups.iter().map(|(m, _)| m.clone()).collect();
            return Run { activations, contacts, status, stages, levels, polished: false, fallback: None, level_groups };
        }
        let beta = out.x[n].max(0.0);
        last = activations_of(&out, n);
        last_contacts = model.contact_values(&out);
        levels.push(beta);
        let mut tight = Vec::new();
        if beta <= level_floor(levels[0], settings) {
            tight = (0..n).filter(|&i| free[i]).collect();
        } else {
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
            let borderline: Vec<(usize, bool)> = borderline.into_iter().map(|(i, ratio)| (i, ratio >= 1.0)).collect();
            tight.extend(verify(sc, &free, beta, &gcaps, &borderline, settings, &mut stages));
            if tight.is_empty() {
                if let Some((i, _)) = best {
                    tight.push(i);
                }
            }
        }
        hold(tight, beta, &mut held, &mut groups);
    }
    let gcaps = capped(&groups, settings);
    let level_groups: Vec<Vec<usize>> = groups.into_iter().map(|(m, _)| m).collect();
    // The groups' caps are upper bounds of their members, so the certified dual path takes
    // the stage as it takes min/max's; Clarabel when it declines.
    if let Some((a, y)) = super::minmax::dual_min_norm(sc, &capped_upper(sc, &gcaps), last_contacts.as_deref(), settings, &mut stages) {
        return Run { activations: Some(a), contacts: Some(y), status: RecruitStatus::Solved, stages, levels, polished: false, fallback, level_groups };
    }
    let (soc_model, soc) = min_norm(sc, &sc.upper, &gcaps, settings, "min-norm-soc");
    stages.push(soc.info.clone());
    let (activations, contacts) = if soc.outcome() == Outcome::Solved {
        (activations_of(&soc, n), soc_model.contact_values(&soc))
    } else {
        let note = format!("min-norm-soc ended {}; the last level LP's point stands", soc.info.status);
        fallback = Some(match fallback {
            Some(f) => format!("{f}; {note}"),
            None => note,
        });
        (last, last_contacts)
    };
    Run { activations, contacts, status: RecruitStatus::Solved, stages, levels, polished: false, fallback, level_groups }
}
