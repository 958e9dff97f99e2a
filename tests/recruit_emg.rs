//! Measured lower bounds relaxed by least total violation, and the tracking stage,
//! on random 6 x 35 leg problems: the relaxation's total against an independent
//! simplex, the bounds honoured, equilibrium, the level kept under its cap, and
//! tracking reproducing a known feasible point exactly.

mod common;

use common::{leg_problem, minmax_by_simplex, simplex, Rng, Spec};
use legforce::recruit::{relax_lower_bounds, solve, track, Criterion, RecruitSettings, RecruitmentProblem};
use nalgebra::{DMatrix, DVector};

/// `min sum r  s.t.  C N a + S (s+ - s-) = d,  a + r >= m,  a <= cap,  r <= m`, all >= 0,
/// by the simplex (no own lower or upper bounds, no contacts). Variables:
/// a (n), r (n), s+ (k), s- (k), w (n: a + r - w = m), v (n: a + v = cap), y (n: r + y = m).
fn least_relaxation_by_simplex(p: &RecruitmentProblem, m: &DVector<f64>, cap: f64) -> Option<f64> {
    let (rows, n, k) = (p.n_dof(), p.n_muscles(), p.n_supports());
    let nv = 2 * n + 2 * k + 3 * n;
    let (r0, s0, w0, v0, y0) = (n, 2 * n, 2 * n + 2 * k, 3 * n + 2 * k, 4 * n + 2 * k);
    let nr = rows + 3 * n;
    let mut a = DMatrix::zeros(nr, nv);
    let mut b = DVector::zeros(nr);
    for j in 0..rows {
        for i in 0..n {
            a[(j, i)] = p.moment_arms[(j, i)] * p.strengths[i];
        }
        for s in 0..k {
            a[(j, s0 + s)] = p.supports[(j, s)];
            a[(j, s0 + k + s)] = -p.supports[(j, s)];
        }
        let scale = a.row(j).amax().max(1e-300);
        for c in 0..nv {
            a[(j, c)] /= scale;
        }
        b[j] = p.demand[j] / scale;
    }
    for i in 0..n {
        let (x, y, z) = (rows + i, rows + n + i, rows + 2 * n + i);
        a[(x, i)] = 1.0;
        a[(x, r0 + i)] = 1.0;
        a[(x, w0 + i)] = -1.0;
        b[x] = m[i];
        a[(y, i)] = 1.0;
        a[(y, v0 + i)] = 1.0;
        b[y] = cap;
        a[(z, r0 + i)] = 1.0;
        a[(z, y0 + i)] = 1.0;
        b[z] = m[i];
    }
    let mut cost = DVector::zeros(nv);
    for i in 0..n {
        cost[r0 + i] = 1.0;
    }
    simplex(&a, &b, &cost)
}

#[test]
fn relaxation_is_the_least_total_and_the_bounds_hold() {
    let settings = RecruitSettings::default();
    let mut rng = Rng::new(0xe3_6a);
    let (mut relaxed, mut beyond, mut worst_total, mut worst_resid) = (0, 0, 0.0f64, 0.0f64);
    for k in 0..60 {
        let spec = Spec { supports: k % 2 == 1, bounds: false, amax: if k % 3 == 0 { 4.0 } else { 0.6 } };
        let p = leg_problem(&mut rng, spec);
        // measured co-contraction on a third of the muscles, some of it heavy
        let m = DVector::from_fn(35, |_, _| if rng.chance(0.33) { rng.uniform(0.0, 1.0) } else { 0.0 });
        let rx = relax_lower_bounds(&p, &m, &settings).unwrap().unwrap_or_else(|s| panic!("problem {k}: {s}"));
        let beta0 = minmax_by_simplex(&p).unwrap();
        assert!((rx.level_without - beta0).abs() <= 1e-6 * beta0.max(1.0), "problem {k}: level {} vs simplex {beta0}", rx.level_without);
        if beta0 > 1.0 {
            beyond += 1;
        }
        let lp = least_relaxation_by_simplex(&p, &m, rx.cap).unwrap();
        worst_total = worst_total.max((rx.total() - lp).abs());
        assert!((rx.total() - lp).abs() <= 1e-6 * lp.max(1.0), "problem {k}: total relaxation {} vs simplex {lp}", rx.total());
        if rx.total() > 1e-6 {
            relaxed += 1;
        }
        for i in 0..35 {
            assert!(rx.relaxed_by[i] >= 0.0 && rx.relaxed_by[i] <= m[i] + 1e-12, "problem {k}: r[{i}]");
            assert!((rx.lower[i] - (m[i] - rx.relaxed_by[i])).abs() <= 1e-12);
        }
        let bounded = p.clone().with_bounds(Some(rx.lower.clone()), None);
        let r = solve(&bounded, &settings).unwrap();
        assert!(r.status.is_solved(), "problem {k}: {}", r.status);
        for i in 0..35 {
            assert!(r.activations[i] >= rx.lower[i] - 1e-12, "problem {k}: muscle {i} under its bound");
        }
        // the bounds, relaxed, do not push the level over max(1, beta0)
        assert!(r.max_activation <= rx.cap * (1.0 + 1e-6), "problem {k}: level {} above cap {}", r.max_activation, rx.cap);
        if beta0 <= 1.0 - 1e-6 {
            assert!(r.within_strength, "problem {k}: {}", r.max_activation);
        }
        let resid = r.residual_norm / p.demand.norm();
        worst_resid = worst_resid.max(resid);
        assert!(resid <= 1e-6, "problem {k}: residual {resid}");
    }
    println!("60 problems: {relaxed} needed relaxation, {beyond} beyond strength without bounds; worst |total - simplex| {worst_total:.2e}, residual/|d| {worst_resid:.2e}");
    assert!(relaxed >= 10 && beyond >= 5, "the sample must exercise both: {relaxed} relaxed, {beyond} beyond strength");
}

#[test]
fn feasible_bounds_are_not_relaxed() {
    let settings = RecruitSettings::default();
    let mut rng = Rng::new(11);
    let p = leg_problem(&mut rng, Spec { supports: true, bounds: false, amax: 0.4 });
    let r0 = solve(&p, &settings).unwrap();
    // the min/max answer's own activations are feasible bounds within strength
    let m = r0.activations.map(|a| a * 0.9);
    let rx = relax_lower_bounds(&p, &m, &settings).unwrap().unwrap();
    assert_eq!(rx.total(), 0.0);
    assert_eq!(rx.lower, m);
}

#[test]
fn tracking_reproduces_a_feasible_measurement() {
    let settings = RecruitSettings::default();
    let mut rng = Rng::new(5);
    let (mut done, mut moved) = (0, 0);
    for k in 0..20 {
        let p = leg_problem(&mut rng, Spec { supports: k % 2 == 0, bounds: false, amax: 0.6 });
        let r0 = solve(&p, &settings).unwrap();
        let beta = r0.max_activation;
        // a different point of the same equilibrium: towards the least-squares answer
        // (criterion polynomial, power 2; same demand, so any convex combination balances),
        // as far as keeps every activation under 1.04 beta
        let r2 = solve(&p.clone().with_criterion(Criterion::Polynomial { power: 2 }), &settings).unwrap();
        let excess = r2.max_activation - beta;
        let lambda = if excess > 0.0 { (0.04 * beta / excess).min(1.0) } else { 1.0 };
        let target = &r0.activations * (1.0 - lambda) + &r2.activations * lambda;
        if (&target - &r0.activations).amax() > 1e-2 * beta {
            moved += 1;
        }
        let tracked: Vec<(usize, f64)> = (0..35).filter(|i| i % 3 != 0).map(|i| (i, target[i])).collect();
        let (r, t) = track(&p, &tracked, 1.05, &settings).unwrap();
        assert!(r.status.is_solved(), "problem {k}: {}", r.status);
        let t = t.unwrap();
        assert!((t.level - beta).abs() <= 1e-6 * beta);
        for &(i, m) in &tracked {
            assert!((r.activations[i] - m).abs() <= 1e-6, "problem {k}: muscle {i}: {} vs measured {m}", r.activations[i]);
        }
        assert!(t.distance <= 1e-6);
        assert!(r.residual_norm <= 1e-6 * p.demand.norm());
        assert!(r.max_activation <= t.cap * (1.0 + 1e-6), "problem {k}: {} above cap {}", r.max_activation, t.cap);
        done += 1;
    }
    assert_eq!(done, 20);
    // a point other than the min/max answer itself, in most problems
    assert!(moved >= 15, "only {moved} of 20 targets differ from the min/max answer by 1 % of the level");
}

#[test]
fn tracking_an_infeasible_measurement_stays_under_the_cap() {
    let settings = RecruitSettings::default();
    let mut rng = Rng::new(9);
    let p = leg_problem(&mut rng, Spec { supports: false, bounds: false, amax: 0.6 });
    // every muscle measured at full activation: far from any answer near min/max
    let all: Vec<(usize, f64)> = (0..35).map(|i| (i, 1.0)).collect();
    let (r, t) = track(&p, &all, 1.05, &settings).unwrap();
    let t = t.unwrap();
    assert!(r.status.is_solved());
    assert!(t.distance > 0.1);
    assert!(r.max_activation <= t.cap * (1.0 + 1e-6) && (t.cap - 1.05 * t.level).abs() <= 1e-7);
    assert!(r.residual_norm <= 1e-6 * p.demand.norm());
}
