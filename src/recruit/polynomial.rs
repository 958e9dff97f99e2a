//! Polynomial recruitment: `min sum a_i^p`, p = 2 or 3, no implicit upper bound.
//!
//! * p = 2: `min t  s.t.  ||a||_2 <= t` (one second-order cone; same minimizer as
//!   `sum a_i^2`). This is min/max's stage 2 without the level cap, so it goes first
//!   through the same certified dual path (`dual.rs`, setting `dual_fast_path`);
//!   Clarabel solves it when that path cannot certify.
//! * p = 3: `min sum t_i  s.t.  (t_i, y, a_i) in K_pow(1/3),  y = 1`, i.e.
//!   `t_i^(1/3) >= |a_i|`, and `a_i >= lower_i >= 0`, so `t_i >= a_i^3`.

use super::conic::{ConicModel, Outcome, RowTag};
use super::minmax::{activations_of, failed_status, guess_settings, min_norm};
use super::polish::polish_point;
use super::problem::RecruitmentProblem;
use super::scaling::Scaled;
use super::settings::RecruitSettings;
use super::solution::{RecruitStatus, Run};

fn model_and_solve(sc: &Scaled, settings: &RecruitSettings, power: u32, name: &str) -> (ConicModel, super::conic::StageOutcome) {
    let n = sc.n;
    if power == 2 {
        min_norm(sc, &sc.upper, &[], settings, name)
    } else {
        // variables: a (0..n), t (n..2n), y (2n)
        let y = 2 * n;
        let mut model = ConicModel::new(2 * n + 1);
        for i in 0..n {
            model.cost(n + i, 1.0);
        }
        model.feasibility(sc, &sc.upper);
        model.eq(&[(y, 1.0)], 1.0, RowTag::Other);
        for i in 0..n {
            model.pow(1.0 / 3.0, n + i, y, i);
        }
        let out = model.solve(settings, name);
        (model, out)
    }
}

pub(crate) fn solve(p: &RecruitmentProblem, sc: &Scaled, settings: &RecruitSettings, power: u32) -> Run {
    let run = solve_once(p, sc, settings, power);
    if power == 2 || matches!(run.status, RecruitStatus::Solved | RecruitStatus::Infeasible { .. }) {
        return run;
    }
    // Far beyond strength (activations in the tens, loads of several kN) the power cones
    // are badly scaled and the interior point stalls. sum a_i^p is homogeneous: with the
    // demand and bounds divided by s, the minimiser is the original one divided by s. The
    // scale is the largest activation of the p = 2 solution (one well-conditioned cone).
    let mut stages = run.stages.clone();
    let (_, guess) = min_norm(sc, &sc.upper, &[], settings, &format!("poly{power}-scale"));
    stages.push(guess.info.clone());
    let s = activations_of(&guess, sc.n).map_or(0.0, |a| a.iter().fold(0.0, |m: f64, x| m.max(x.abs())));
    if !(s.is_finite() && s > 1.0) {
        return Run { stages, ..run };
    }
    let mut down = sc.clone();
    down.b.unscale_mut(s);
    for x in down.lower.iter_mut().chain(down.upper.iter_mut()) {
        *x /= s;
    }
    let retry = solve_once(p, &down, settings, power);
    stages.extend(retry.stages.iter().cloned());
    match retry.status {
        RecruitStatus::Solved => Run {
            activations: retry.activations.map(|a| a.iter().map(|x| x * s).collect()),
            contacts: retry.contacts.map(|y| y.iter().map(|x| x * s).collect()),
            stages,
            ..retry
        },
        _ => Run { stages, ..run },
    }
}

fn solve_once(p: &RecruitmentProblem, sc: &Scaled, settings: &RecruitSettings, power: u32) -> Run {
    let n = sc.n;
    let mut stages = Vec::new();
    if power == 2 {
        if let Some((a, y)) = super::minmax::dual_min_norm(sc, &sc.upper, None, settings, &mut stages) {
            return Run { activations: Some(a), contacts: Some(y), status: RecruitStatus::Solved, stages, levels: vec![], polished: true, fallback: None, level_groups: vec![] };
        }
    }
    if settings.fast_polish {
        // quick guess at the loose tolerance, exact polish; else the full-accuracy solve
        let (model, out) = model_and_solve(sc, &guess_settings(settings), power, &format!("poly{power}-guess"));
        stages.push(out.info.clone());
        if out.outcome() == Outcome::Solved {
            if let Some((a, y)) = polish_point(sc, &sc.upper, &model, &out, power) {
                return Run { activations: Some(a), contacts: Some(y), status: RecruitStatus::Solved, stages, levels: vec![], polished: true, fallback: None, level_groups: vec![] };
            }
        }
    }
    let (model, out) = model_and_solve(sc, settings, power, &format!("poly{power}"));
    stages.push(out.info.clone());
    if out.outcome() != Outcome::Solved {
        let status = match failed_status(p, &model, &out) {
            RecruitStatus::Infeasible { reason } => RecruitStatus::Infeasible { reason },
            s => super::minmax::elastic_status(p, sc, &sc.upper, settings, &mut stages).unwrap_or(s),
        };
        return Run { activations: activations_of(&out, n), contacts: model.contact_values(&out), status, stages, levels: vec![], polished: false, fallback: None, level_groups: vec![] };
    }
    let (activations, contacts, polished) = match polish_point(sc, &sc.upper, &model, &out, power) {
        Some((a, y)) => (Some(a), Some(y), true),
        None => (activations_of(&out, n), model.contact_values(&out), false),
    };
    Run {
        polished,
        fallback: None,
        level_groups: vec![],
        activations,
        contacts,
        status: RecruitStatus::Solved,
        stages,
        levels: vec![],
    }
}
