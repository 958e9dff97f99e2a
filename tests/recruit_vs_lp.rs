//! Min/max and lexicographic recruitment against an independent simplex on 240
//! random, feasible 6 x 35 leg problems (some with supports, some with bounds,
//! some beyond strength).

mod common;

use common::{leg_problem, level_by_simplex, minmax_by_simplex, Rng, Spec};
use legforce::recruit::{solve, Criterion, RecruitSettings, RecruitStatus, RecruitmentProblem};

fn spec_of(k: usize) -> Spec {
    Spec { supports: k % 3 == 1, bounds: k % 4 == 2, amax: if k % 5 == 3 { 2.0 } else { 0.6 } }
}

fn problems() -> Vec<RecruitmentProblem> {
    let mut rng = Rng::new(0x1e9f0ce);
    (0..240).map(|k| leg_problem(&mut rng, spec_of(k))).collect()
}

fn check(criterion: Criterion) {
    let settings = RecruitSettings::default();
    let mut rng = Rng::new(77);
    let mut beyond = 0;
    let mut worst_beta = 0.0f64;
    let mut worst_resid = 0.0f64;
    let mut worst_sens = 0.0f64;
    let mut unpolished = 0;
    let mut troubled = 0;
    let mut jumpy = 0;
    for (k, p0) in problems().into_iter().enumerate() {
        let p = p0.with_criterion(criterion);
        let lp = minmax_by_simplex(&p).expect("feasible by construction");
        let r = solve(&p, &settings).unwrap();
        assert_eq!(r.status, RecruitStatus::Solved, "problem {k}: {}", r.status);
        if !r.polished {
            unpolished += 1;
        }
        if r.stages.iter().any(|s| !matches!(s.status.as_str(), "Solved" | "AlmostSolved" | "Certified")) {
            troubled += 1;
        }
        let rel = (r.max_activation - lp).abs() / lp;
        worst_beta = worst_beta.max(rel);
        assert!(rel <= 1e-6, "problem {k}: max activation {} vs simplex {lp} (rel {rel:e})", r.max_activation);
        let first_level = (r.levels[0] - lp).abs() / lp;
        assert!(first_level <= 1e-6, "problem {k}: level {} vs simplex {lp}", r.levels[0]);
        if lp > 1.0 {
            beyond += 1;
            assert!(!r.within_strength);
        }
        // residual
        let resid = (&p.moment_arms * &r.forces + &p.supports * &r.supports - &p.demand).norm();
        let dn = p.demand.norm();
        worst_resid = worst_resid.max(resid / dn);
        assert!(resid <= 1e-6 * dn, "problem {k}: residual {resid:e} vs |d| {dn:e}");
        assert!((r.residual_norm - resid).abs() <= 1e-9 * dn);
        // bounds
        for i in 0..p.n_muscles() {
            let a = r.activations[i];
            assert!(a >= p.lower_bound(i) - 1e-9 && a <= p.upper_bound(i) + 1e-9, "problem {k} muscle {i}: {a}");
            assert!(a <= r.max_activation);
            assert_eq!(r.forces[i], a * p.strengths[i]);
        }
        // determinism
        let r2 = solve(&p, &settings).unwrap();
        for i in 0..p.n_muscles() {
            assert_eq!(r.activations[i].to_bits(), r2.activations[i].to_bits(), "problem {k}: run-to-run difference");
        }
        for s in 0..p.n_supports() {
            assert_eq!(r.supports[s].to_bits(), r2.supports[s].to_bits());
        }
        assert_eq!(r.max_activation.to_bits(), r2.max_activation.to_bits());
        // continuity: perturb d by 1e-6 relative
        let mut q = p.clone();
        let dn = p.demand.norm();
        for j in 0..q.n_dof() {
            q.demand[j] += 1e-6 * dn * rng.uniform(-1.0, 1.0) / (q.n_dof() as f64).sqrt();
        }
        let rq = solve(&q, &settings).unwrap();
        assert_eq!(rq.status, RecruitStatus::Solved, "perturbed problem {k}: {}", rq.status);
        let da = (&rq.activations - &r.activations).amax();
        let sens = da / (1e-6 * r.max_activation.max(1e-3));
        worst_sens = worst_sens.max(sens);
        if sens > 1e3 {
            jumpy += 1;
            if criterion == Criterion::MinMax {
                panic!("problem {k}: a 1e-6 change of d moved an activation by {da:e} (x{sens:.1})");
            }
        }
    }
    assert!(beyond >= 10, "only {beyond} problems beyond strength");
    // Lexicographic: the group split is decided with tolerances, so near-ties between
    // levels may split differently after a 1e-6 change of d; allow a few such problems.
    assert!(jumpy <= 12, "{jumpy} problems jump under a 1e-6 change of d");
    println!(
        "{criterion:?}: worst |beta - LP|/LP = {worst_beta:.2e}, worst residual/|d| = {worst_resid:.2e}, worst sensitivity = {worst_sens:.2}, beyond strength: {beyond}, unpolished: {unpolished}, with a failed stage: {troubled}, sensitivity > 1e3: {jumpy}"
    );
}

#[test]
fn minmax_matches_simplex() {
    check(Criterion::MinMax);
}

#[test]
fn lexicographic_first_level_matches_simplex() {
    check(Criterion::MinMaxLexicographic);
}

#[test]
fn simplex_fixture_solves_a_known_lp() {
    // the closed case: 50 a1 + 60 a2 = 30 -> beta = 30/110
    let p = RecruitmentProblem::new(nalgebra::dmatrix![0.05, 0.03], nalgebra::dvector![30.0], nalgebra::dvector![1000.0, 2000.0]);
    let v = minmax_by_simplex(&p).unwrap();
    assert!((v - 30.0 / 110.0).abs() < 1e-12);
}

/// Every lexicographic level against the independent simplex: level k is the least
/// largest activation of the muscles not at an earlier level, with those held under
/// their level's cap (as the solver holds them). A stage that failed is reported: it
/// has a fallback note, unless its relaxed retry solved it.
#[test]
fn lexicographic_levels_match_the_simplex_level_by_level() {
    let settings = RecruitSettings::default();
    let cap = |level: f64| level * (1.0 + settings.level_rel_tol) + settings.level_abs_tol;
    let (mut checked, mut worst, mut noted) = (0, 0.0f64, 0);
    for (k, p0) in problems().into_iter().enumerate() {
        let p = p0.with_criterion(Criterion::MinMaxLexicographic);
        let r = solve(&p, &settings).unwrap();
        assert_eq!(r.status, RecruitStatus::Solved, "problem {k}: {}", r.status);
        for (s, st) in r.stages.iter().enumerate() {
            // a certified fast path that declines hands the stage to Clarabel (the next stage): not a failure
            let declined = st.status.starts_with("NotCertified: ");
            let failed = st.status != "Solved" && st.status != "AlmostSolved" && st.status != "Certified" && !declined;
            let retried = r.stages.get(s + 1).is_some_and(|next| next.name == format!("{}-relaxed", st.name) && next.status == "Solved");
            assert!(!failed || retried || r.fallback.is_some(), "problem {k}: stage {} ended {} but the result has no fallback note", st.name, st.status);
        }
        if r.fallback.is_some() {
            noted += 1;
            if r.fallback.as_deref().is_some_and(|f| f.contains("min/max answer")) {
                continue; // the levels are the min/max answer's, checked by the min/max test
            }
        }
        // the group each muscle was held in (past the last: never held)
        let mut group = vec![usize::MAX; p.n_muscles()];
        for (j, members) in r.level_groups.iter().enumerate() {
            for &i in members {
                group[i] = j.min(r.levels.len() - 1);
            }
        }
        for (j, &level) in r.levels.iter().enumerate().skip(1) {
            if level <= settings.level_abs_tol.max(settings.lex_floor_rel * r.levels[0]) {
                continue; // the floor: every remaining muscle is held there, no split is claimed
            }
            // a level retried with its held caps relaxed 100x (all but the first group's) is checked with those caps
            let relaxed = r.stages.iter().any(|st| st.name == format!("lex-level-{}-relaxed", j + 1));
            let held_cap = |g: usize| if relaxed && g > 0 { r.levels[g] * (1.0 + 100.0 * settings.level_rel_tol) + 100.0 * settings.level_abs_tol } else { cap(r.levels[g]) };
            let held: Vec<Option<f64>> = (0..p.n_muscles()).map(|i| (group[i] < j).then(|| held_cap(group[i]))).collect();
            let lp = level_by_simplex(&p, &held).unwrap_or_else(|| panic!("problem {k}: level {} infeasible for the simplex", j + 1));
            // relative to the top level: each held cap carries 1e-7 relative and 1e-8 of
            // slack into the next level, so deep, tiny levels are compared on the problem's scale
            // (plus 1e-6 of activation, a millinewton per kilonewton of strength: the
            // interior point's feasibility tolerance shows at levels near zero)
            let rel = (level - lp).abs() / r.levels[0];
            worst = worst.max(rel);
            // measured: at most 7e-6 of the top level (docs/recruitment.md); held here to 1e-5
            assert!((level - lp).abs() <= 1e-5 * r.levels[0] + 1e-6, "problem {k}: level {} is {level}, the simplex {lp} ({rel:e} of the top level); levels {:?}; stages {:?}; fallback {:?}", j + 1, r.levels, r.stages.iter().map(|s| (s.name.clone(), s.status.clone())).collect::<Vec<_>>(), r.fallback);
            checked += 1;
        }
    }
    println!("lexicographic: {checked} deeper levels checked against the simplex, worst difference {worst:.1e} of the top level; {noted} of 240 problems carry a fallback note");
    assert!(checked >= 240, "only {checked} deeper levels were checked");
}
