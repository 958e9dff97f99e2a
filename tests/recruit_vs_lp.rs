//! Min/max and lexicographic recruitment against an independent simplex on 240
//! random, feasible 6 x 35 leg problems (some with supports, some with bounds,
//! some beyond strength).

mod common;

use common::{leg_problem, minmax_by_simplex, Rng, Spec};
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
        if r.stages.iter().any(|s| s.status != "Solved" && s.status != "AlmostSolved") {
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
