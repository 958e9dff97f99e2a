//! Push-only contacts (the seat under the thigh) in the recruitment problem:
//! closed cases, the independent simplex on random leg problems, equilibrium,
//! the sign of the normal force and the friction cone, for every criterion.

mod common;

use common::{leg_problem, minmax_by_simplex, Rng, Spec};
use legforce::recruit::{solve, Contact, Criterion, ProblemError, RecruitSettings, RecruitStatus, RecruitmentProblem};
use nalgebra::{DMatrix, DVector};

/// C f + S s + G c - d, relative to |d|.
fn equilibrium_error(p: &RecruitmentProblem, r: &legforce::recruit::Recruitment) -> f64 {
    let g = p.contact_matrix();
    let resid = &p.moment_arms * &r.forces + &p.supports * &r.supports + &g * &r.contacts - &p.demand;
    resid.norm() / p.demand.norm()
}

fn one_dof(contact_arm: f64) -> RecruitmentProblem {
    let c = DMatrix::from_row_slice(1, 1, &[0.05]);
    RecruitmentProblem::new(c, DVector::from_element(1, 10.0), DVector::from_element(1, 1000.0))
        .with_contacts(vec![Contact::frictionless(DVector::from_element(1, contact_arm))])
}

#[test]
fn a_contact_that_can_push_takes_the_load_and_one_that_would_have_to_pull_takes_none() {
    for criterion in [Criterion::MinMax, Criterion::MinMaxLexicographic, Criterion::Polynomial { power: 2 }, Criterion::Polynomial { power: 3 }] {
        let settings = RecruitSettings::default();
        // pushing supplies +0.2 N m per N: 10 N m needs 50 N and no muscle
        let r = solve(&one_dof(0.2).with_criterion(criterion), &settings).unwrap();
        assert_eq!(r.status, RecruitStatus::Solved, "{criterion:?}");
        assert!(r.activations[0].abs() <= 1e-9, "{criterion:?}: {}", r.activations[0]);
        assert!((r.contacts[0] - 50.0).abs() <= 1e-6 * 50.0, "{criterion:?}: {}", r.contacts[0]);
        // pushing supplies -0.2 N m per N: it would have to pull, so the muscle does it all: 10 / (0.05 x 1000)
        let r = solve(&one_dof(-0.2).with_criterion(criterion), &settings).unwrap();
        assert_eq!(r.status, RecruitStatus::Solved, "{criterion:?}");
        assert!((r.activations[0] - 0.2).abs() <= 1e-9, "{criterion:?}: {}", r.activations[0]);
        assert!(r.contacts[0] <= 1e-6, "{criterion:?}: {} N", r.contacts[0]);
    }
}

#[test]
fn a_contact_that_would_have_to_pull_leaves_an_unreachable_demand_infeasible() {
    // no muscle: only the contact, which would have to pull
    let c = DMatrix::zeros(1, 1);
    let p = RecruitmentProblem::new(c, DVector::from_element(1, 10.0), DVector::from_element(1, 1000.0))
        .with_contacts(vec![Contact::frictionless(DVector::from_element(1, -0.2))]);
    let r = solve(&p, &RecruitSettings::default()).unwrap();
    match &r.status {
        RecruitStatus::Infeasible { reason } => assert!(reason.contains("dof_0"), "{reason}"),
        other => panic!("expected infeasible, got {other}"),
    }
}

#[test]
fn malformed_contacts_are_refused() {
    let mut p = one_dof(0.2);
    p.contacts[0].friction = -0.1;
    assert!(matches!(p.validate(), Err(ProblemError::InvalidContact { index: 0, .. })));
    let mut p = one_dof(0.2);
    p.contacts[0].friction = 0.5; // friction without tangential directions
    assert!(matches!(p.validate(), Err(ProblemError::InvalidContact { index: 0, .. })));
    let mut p = one_dof(0.2);
    p.contacts[0].directions = DMatrix::zeros(2, 1);
    assert!(matches!(p.validate(), Err(ProblemError::DimensionMismatch { .. })));
    let mut p = one_dof(0.2);
    p.contacts[0].directions[(0, 0)] = f64::NAN;
    assert!(matches!(p.validate(), Err(ProblemError::NonFinite { .. })));
}

/// A seat-like contact on the hip dofs of a random leg problem. `c0` N of it is in
/// the demand (so the problem stays feasible); the min/max may use more or less.
fn with_seat(rng: &mut Rng, mut p: RecruitmentProblem, friction: f64) -> RecruitmentProblem {
    let mut g = DMatrix::zeros(p.n_dof(), if friction > 0.0 { 3 } else { 1 });
    for col in 0..g.ncols() {
        g[(0, col)] = if col == 0 { rng.uniform(0.05, 0.3) } else { rng.uniform(-0.05, 0.05) };
        g[(1, col)] = rng.uniform(-0.05, 0.05);
        g[(2, col)] = rng.uniform(-0.05, 0.05);
    }
    let c0 = rng.uniform(0.0, 400.0);
    let push = g.column(0) * c0;
    p.demand += push;
    p.contacts = vec![Contact { directions: g, friction }];
    p
}

fn problems(friction: f64) -> Vec<RecruitmentProblem> {
    let mut rng = Rng::new(0x5ea7);
    (0..120)
        .map(|k| {
            let spec = Spec { supports: k % 2 == 0, bounds: k % 4 == 1, amax: if k % 5 == 3 { 1.5 } else { 0.6 } };
            let p = leg_problem(&mut rng, spec);
            // half of them get the demand flipped at the hip: there the seat would have to pull
            let mut p = with_seat(&mut rng, p, friction);
            if k % 3 == 2 {
                let n = p.n_muscles();
                let a0 = DVector::from_fn(n, |_, _| rng.uniform(0.0, 0.5));
                p.demand = &p.moment_arms * a0.component_mul(&p.strengths);
                p.demand[0] -= rng.uniform(0.0, 30.0);
            }
            p
        })
        .collect()
}

#[test]
fn minmax_with_a_seat_matches_the_independent_simplex_and_balances_the_loads() {
    let settings = RecruitSettings::default();
    let fast = RecruitSettings { fast_polish: true, ..RecruitSettings::default() };
    let (mut pressed, mut idle, mut worst_beta, mut worst_eq, mut worst_fast) = (0, 0, 0.0f64, 0.0f64, 0.0f64);
    for (k, p) in problems(0.0).into_iter().enumerate() {
        let lp = minmax_by_simplex(&p).expect("feasible by construction");
        let r = solve(&p, &settings).unwrap();
        assert_eq!(r.status, RecruitStatus::Solved, "problem {k}: {}", r.status);
        let rel = (r.max_activation - lp).abs() / lp.max(1e-3);
        worst_beta = worst_beta.max(rel);
        assert!(rel <= 1e-6, "problem {k}: max activation {} vs simplex {lp}", r.max_activation);
        let eq = equilibrium_error(&p, &r);
        worst_eq = worst_eq.max(eq);
        assert!(eq <= 1e-6, "problem {k}: equilibrium off by {eq:e} of |d|");
        assert!(r.contacts[0] >= 0.0, "problem {k}: normal {}", r.contacts[0]);
        if r.contacts[0] > 1e-6 {
            pressed += 1;
        } else {
            idle += 1;
        }
        // the polished fast path gives the same activations
        let rf = solve(&p, &fast).unwrap();
        assert_eq!(rf.status, RecruitStatus::Solved, "problem {k} (fast): {}", rf.status);
        let d = (&rf.activations - &r.activations).amax() / (1.0 + r.max_activation);
        worst_fast = worst_fast.max(d);
        assert!(d <= 1e-6, "problem {k}: fast path differs by {d:e}");
        assert!(equilibrium_error(&p, &rf) <= 1e-6);
    }
    eprintln!("120 problems: seat pressed in {pressed}, idle in {idle}; |beta - LP|/LP <= {worst_beta:.1e}; equilibrium <= {worst_eq:.1e}; fast path <= {worst_fast:.1e}");
    assert!(pressed >= 30 && idle >= 10, "the sample must exercise both states: pressed {pressed}, idle {idle}");
}

#[test]
fn every_criterion_keeps_the_seat_pushing_and_the_loads_balanced() {
    let settings = RecruitSettings::default();
    for criterion in [Criterion::MinMaxLexicographic, Criterion::Polynomial { power: 2 }, Criterion::Polynomial { power: 3 }] {
        for (k, p) in problems(0.0).into_iter().enumerate().step_by(3) {
            let lp = minmax_by_simplex(&p).expect("feasible");
            let r = solve(&p.clone().with_criterion(criterion), &settings).unwrap();
            assert_eq!(r.status, RecruitStatus::Solved, "{criterion:?} problem {k}: {}", r.status);
            assert!(equilibrium_error(&p, &r) <= 1e-6, "{criterion:?} problem {k}");
            assert!(r.contacts[0] >= 0.0);
            if criterion == Criterion::MinMaxLexicographic {
                assert!((r.levels[0] - lp).abs() <= 1e-6 * lp.max(1e-3), "problem {k}: level {} vs simplex {lp}", r.levels[0]);
            } else {
                // a polynomial optimum is never below the min/max level
                assert!(r.max_activation >= lp * (1.0 - 1e-6), "{criterion:?} problem {k}");
            }
        }
    }
}

#[test]
fn friction_stays_in_its_cone_and_can_only_lower_the_level() {
    let settings = RecruitSettings::default();
    let mu = 0.5;
    let mut used = 0;
    let mut worst_norm = f64::NEG_INFINITY;
    for (k, p) in problems(mu).into_iter().enumerate() {
        let r = solve(&p, &settings).unwrap();
        assert_eq!(r.status, RecruitStatus::Solved, "problem {k}: {}", r.status);
        assert!(equilibrium_error(&p, &r) <= 1e-6, "problem {k}");
        let (n, t) = (r.contacts[0], r.contacts[1].hypot(r.contacts[2]));
        assert!(n >= 0.0 && t <= mu * n * (1.0 + 1e-12), "problem {k}: normal {n}, tangential {t}");
        // frictionless: the normal column only
        let mut p0 = p.clone();
        p0.contacts[0] = Contact::frictionless(p.contacts[0].directions.column(0).into_owned());
        let b0 = minmax_by_simplex(&p0).expect("feasible");
        assert!(r.max_activation <= b0 * (1.0 + 1e-6) + 1e-9, "problem {k}: with friction {} above frictionless {b0}", r.max_activation);
        if r.max_activation < b0 * (1.0 - 1e-4) {
            used += 1;
        }
        // The min-norm stage under the level: no other answer with friction has a smaller
        // norm than the default solve's (Clarabel's second-order cone, dual path off).
        let rc = solve(&p, &RecruitSettings { dual_fast_path: false, ..RecruitSettings::default() }).unwrap();
        let (na, nc) = (r.activations.norm(), rc.activations.norm());
        worst_norm = worst_norm.max((na - nc) / nc);
    }
    println!("friction used in {used}; min-norm stage: worst (|a| - |a_clarabel|) / |a_clarabel| = {worst_norm:.3e}");
    assert!(used > 0, "friction never mattered in the sample");
    // Measured 0 (both go through Clarabel: the dual path declines friction); a dual path
    // that took the cone as frictionless was 6.6e-2 above.
    assert!(worst_norm <= 1e-6, "the min-norm stage ignored friction somewhere: {worst_norm:.3e}");
}
