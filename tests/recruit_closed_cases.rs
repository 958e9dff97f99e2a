//! Closed-form cases of the recruitment solver.

use legforce::recruit::{solve, Criterion, ProblemError, RecruitSettings, RecruitStatus, RecruitmentProblem};
use nalgebra::{dmatrix, dvector, DMatrix, DVector};

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-12)
}

fn assert_close(a: f64, b: f64, rel: f64, what: &str) {
    assert!(close(a, b, rel), "{what}: got {a}, expected {b} (rel tol {rel})");
}

/// One coordinate, two agonists: r = 0.05, 0.03 m; N = 1000, 2000 N.
fn two_agonists(d: f64) -> RecruitmentProblem {
    RecruitmentProblem::new(dmatrix![0.05, 0.03], dvector![d], dvector![1000.0, 2000.0])
        .with_names(vec!["vasti".into(), "rectus_femoris".into()], vec!["knee_angle_r".into()])
}

fn solved(p: &RecruitmentProblem) -> legforce::recruit::Recruitment {
    let r = solve(p, &RecruitSettings::default()).expect("well-formed");
    assert_eq!(r.status, RecruitStatus::Solved, "{}", r.status);
    r
}

#[test]
fn minmax_two_agonists_share_one_activation() {
    let r = solved(&two_agonists(30.0));
    let expect = 30.0 / (0.05 * 1000.0 + 0.03 * 2000.0);
    assert_close(r.activations[0], expect, 1e-6, "a1");
    assert_close(r.activations[1], expect, 1e-6, "a2");
    assert_close(r.max_activation, expect, 1e-6, "beta");
    assert!(r.within_strength);
    assert_close(r.forces[0], expect * 1000.0, 1e-6, "f1");
    assert!(r.residual_norm <= 1e-6 * 30.0);
    assert_eq!(r.stages.len(), 2);
    assert_eq!(r.levels.len(), 1);
    assert_close(r.levels[0], expect, 1e-7, "LP level");
}

#[test]
fn minmax_antagonist_stays_at_zero() {
    let c = dmatrix![0.05, 0.03, -0.04];
    let p = RecruitmentProblem::new(c, dvector![30.0], dvector![1000.0, 2000.0, 1500.0]);
    let r = solved(&p);
    assert!(r.activations[2].abs() <= 1e-9, "antagonist {}", r.activations[2]);
    let expect = 30.0 / 110.0;
    assert_close(r.activations[0], expect, 1e-6, "a1");
    assert_close(r.activations[1], expect, 1e-6, "a2");
}

#[test]
fn minmax_antagonist_at_lower_bound_agonists_compensate() {
    let c = dmatrix![0.05, 0.03, -0.04];
    let lower = dvector![0.0, 0.0, 0.1];
    let p = RecruitmentProblem::new(c, dvector![30.0], dvector![1000.0, 2000.0, 1500.0]).with_bounds(Some(lower), None);
    let r = solved(&p);
    assert_eq!(r.activations[2], 0.1, "antagonist exactly at its lower bound");
    // 50 a + 60 a - 60 * 0.1 = 30
    let expect = (30.0 + 0.04 * 1500.0 * 0.1) / 110.0;
    assert_close(r.activations[0], expect, 1e-6, "a1");
    assert_close(r.activations[1], expect, 1e-6, "a2");
}

#[test]
fn minmax_beyond_strength_reports_beta_above_one() {
    let r = solved(&two_agonists(200.0));
    let expect = 200.0 / 110.0;
    assert!(expect > 1.0);
    assert_close(r.max_activation, expect, 1e-6, "beta");
    assert!(!r.within_strength);
}

/// Three agonists on one coordinate; w_i = r_i N_i.
fn three_agonists(criterion: Criterion) -> (RecruitmentProblem, [f64; 3], f64) {
    let r = [0.05, 0.03, 0.02];
    let n = [1000.0, 2000.0, 500.0];
    let d = 25.0;
    let p = RecruitmentProblem::new(DMatrix::from_row_slice(1, 3, &r), dvector![d], DVector::from_row_slice(&n)).with_criterion(criterion);
    (p, [r[0] * n[0], r[1] * n[1], r[2] * n[2]], d)
}

/// min sum a^p s.t. sum w_i a_i = d: p a_i^(p-1) = lambda w_i, so a_i = c w_i^(1/(p-1)),
/// c = d / sum w_j^(p/(p-1)).
fn polynomial_closed_form(w: &[f64; 3], d: f64, p: f64) -> Vec<f64> {
    let e = 1.0 / (p - 1.0);
    let c = d / w.iter().map(|wi| wi * wi.powf(e)).sum::<f64>();
    w.iter().map(|wi| c * wi.powf(e)).collect()
}

#[test]
fn polynomial_power_2_closed_form() {
    let (p, w, d) = three_agonists(Criterion::Polynomial { power: 2 });
    let r = solved(&p);
    let expect = polynomial_closed_form(&w, d, 2.0);
    for i in 0..3 {
        assert_close(r.activations[i], expect[i], 1e-6, &format!("a{i}"));
    }
    assert!(r.levels.is_empty());
}

#[test]
fn polynomial_power_3_closed_form() {
    let (p, w, d) = three_agonists(Criterion::Polynomial { power: 3 });
    let r = solved(&p);
    let expect = polynomial_closed_form(&w, d, 3.0);
    for i in 0..3 {
        assert_close(r.activations[i], expect[i], 1e-6, &format!("a{i}"));
    }
}

#[test]
fn polynomial_has_no_implicit_upper_bound() {
    let (mut p, w, _) = three_agonists(Criterion::Polynomial { power: 3 });
    p.demand[0] = 500.0;
    let r = solved(&p);
    let expect = polynomial_closed_form(&w, 500.0, 3.0);
    assert!(expect.iter().any(|&a| a > 1.0));
    for i in 0..3 {
        assert_close(r.activations[i], expect[i], 1e-6, &format!("a{i}"));
    }
    assert!(!r.within_strength);
}

#[test]
fn supports_absorb_their_dof() {
    // dof 0: knee (muscles only); dof 1: hip rotation (muscle 0 crosses it, and a support).
    let c = dmatrix![0.05, 0.04; 0.02, -0.01];
    let s = dmatrix![0.0; 1.0];
    let p = RecruitmentProblem::new(c.clone(), dvector![20.0, 7.0], dvector![1000.0, 1000.0]).with_supports(s);
    let r = solved(&p);
    let a = 20.0 / 90.0;
    assert_close(r.activations[0], a, 1e-6, "a1");
    assert_close(r.activations[1], a, 1e-6, "a2");
    let muscles_hip = 0.02 * 1000.0 * a - 0.01 * 1000.0 * a;
    assert_close(r.supports[0], 7.0 - muscles_hip, 1e-6, "support");
    assert!(r.residual_norm <= 1e-9 * 20.0);
}

#[test]
fn supports_alone_carry_an_uncrossed_dof() {
    let c = dmatrix![0.05; 0.0];
    let s = dmatrix![0.0, 0.0; 1.0, 2.0]; // two dependent supports on dof 1
    let p = RecruitmentProblem::new(c, dvector![10.0, -5.0], dvector![1000.0]).with_supports(s);
    let r = solved(&p);
    assert_close(r.activations[0], 0.2, 1e-7, "a");
    // minimum-norm split of -5 over (1, 2): s = -5 (1, 2) / 5
    assert_close(r.supports[0], -1.0, 1e-9, "s1");
    assert_close(r.supports[1], -2.0, 1e-9, "s2");
}

#[test]
fn zero_row_with_demand_is_infeasible_naming_the_dof() {
    let c = dmatrix![0.05, 0.03; 0.0, 0.0];
    let p = RecruitmentProblem::new(c, dvector![30.0, 5.0], dvector![1000.0, 2000.0])
        .with_names(vec!["a".into(), "b".into()], vec!["knee_angle_r".into(), "hip_rotation_r".into()]);
    let r = solve(&p, &RecruitSettings::default()).unwrap();
    match &r.status {
        RecruitStatus::Infeasible { reason } => assert!(reason.contains("'hip_rotation_r'"), "{reason}"),
        s => panic!("expected Infeasible, got {s}"),
    }
    assert!(r.activations.iter().all(|a| a.is_finite()));
    assert!(r.max_activation.is_finite());
    assert!(!r.within_strength);
}

#[test]
fn zero_row_without_demand_is_fine() {
    let c = dmatrix![0.05, 0.03; 0.0, 0.0];
    let r = solved(&RecruitmentProblem::new(c, dvector![30.0, 0.0], dvector![1000.0, 2000.0]));
    assert_close(r.max_activation, 30.0 / 110.0, 1e-6, "beta");
}

#[test]
fn contradictory_upper_bounds_are_infeasible_with_a_reason() {
    let p = two_agonists(30.0).with_bounds(None, Some(dvector![0.1, 0.1]));
    let r = solve(&p, &RecruitSettings::default()).unwrap();
    match &r.status {
        RecruitStatus::Infeasible { reason } => {
            assert!(reason.contains("upper bounds"), "{reason}");
            assert!(reason.contains("'vasti'") && reason.contains("'rectus_femoris'"), "{reason}");
        }
        s => panic!("expected Infeasible, got {s}"),
    }
    assert!(r.activations.iter().all(|a| a.is_finite()));
}

#[test]
fn demand_against_every_muscle_is_infeasible() {
    let r = solve(&two_agonists(-30.0), &RecruitSettings::default()).unwrap();
    match &r.status {
        RecruitStatus::Infeasible { reason } => assert!(reason.contains("knee_angle_r"), "{reason}"),
        s => panic!("expected Infeasible, got {s}"),
    }
}

#[test]
fn upper_bound_shifts_load_to_the_other_muscle() {
    let p = two_agonists(30.0).with_bounds(None, Some(dvector![0.1, f64::INFINITY]));
    let r = solved(&p);
    assert_close(r.activations[0], 0.1, 1e-6, "a1 at its upper bound");
    assert_close(r.activations[1], (30.0 - 5.0) / 60.0, 1e-6, "a2");
    assert!(r.activations[0] <= 0.1);
}

#[test]
fn zero_demand_gives_zero_activations() {
    for criterion in [Criterion::MinMax, Criterion::MinMaxLexicographic, Criterion::Polynomial { power: 2 }, Criterion::Polynomial { power: 3 }] {
        let r = solved(&two_agonists(0.0).with_criterion(criterion));
        assert!(r.activations.iter().all(|&a| (0.0..=1e-8).contains(&a)), "{criterion:?}: {}", r.activations);
    }
}

#[test]
fn lexicographic_equalizes_the_second_group() {
    // dof 0 crossed only by muscle 0 (w = 50): a0 = 0.8 sets the min/max level.
    // dof 1 crossed by muscles 1, 2 (w = 50, 100), demand 15:
    //   lexicographic: a1 = a2 = 15 / 150 = 0.1;  min/max + min-norm: a ∝ w: 0.06, 0.12.
    let c = dmatrix![0.05, 0.0, 0.0; 0.0, 0.05, 0.05];
    let n = dvector![1000.0, 1000.0, 2000.0];
    let d = dvector![40.0, 15.0];
    let lex = solved(&RecruitmentProblem::new(c.clone(), d.clone(), n.clone()).with_criterion(Criterion::MinMaxLexicographic));
    assert_close(lex.activations[0], 0.8, 1e-6, "lex a0");
    assert_close(lex.activations[1], 0.1, 1e-6, "lex a1");
    assert_close(lex.activations[2], 0.1, 1e-6, "lex a2");
    assert_close(lex.levels[0], 0.8, 1e-7, "level 1");
    assert_close(lex.levels[1], 0.1, 1e-6, "level 2");
    let mm = solved(&RecruitmentProblem::new(c, d, n));
    assert_close(mm.activations[0], 0.8, 1e-6, "minmax a0");
    assert_close(mm.activations[1], 0.06, 1e-6, "minmax a1");
    assert_close(mm.activations[2], 0.12, 1e-6, "minmax a2");
}

#[test]
fn lower_above_upper_is_a_problem_error_naming_the_muscle() {
    let p = two_agonists(30.0).with_bounds(Some(dvector![0.0, 0.5]), Some(dvector![1.0, 0.4]));
    let e = solve(&p, &RecruitSettings::default()).unwrap_err();
    assert_eq!(e, ProblemError::LowerAboveUpper { muscle: "rectus_femoris".into(), lower: 0.5, upper: 0.4 });
    assert!(e.to_string().contains("rectus_femoris"));
}

#[test]
fn malformed_inputs_are_problem_errors() {
    let s = RecruitSettings::default();
    let mut p = two_agonists(30.0);
    p.moment_arms[(0, 1)] = f64::NAN;
    assert!(matches!(solve(&p, &s), Err(ProblemError::NonFinite { what: "moment_arms", .. })));
    let mut p = two_agonists(30.0);
    p.demand[0] = f64::INFINITY;
    assert!(matches!(solve(&p, &s), Err(ProblemError::NonFinite { what: "demand", .. })));
    let mut p = two_agonists(30.0);
    p.strengths[0] = 0.0;
    assert!(matches!(solve(&p, &s), Err(ProblemError::NonPositiveStrength { .. })));
    let p = two_agonists(30.0).with_bounds(Some(dvector![-0.1, 0.0]), None);
    assert!(matches!(solve(&p, &s), Err(ProblemError::NegativeLowerBound { .. })));
    let p = two_agonists(30.0).with_criterion(Criterion::Polynomial { power: 4 });
    assert_eq!(solve(&p, &s).unwrap_err(), ProblemError::UnsupportedPower { power: 4 });
    let mut p = two_agonists(30.0);
    p.strengths = dvector![1000.0];
    assert!(matches!(solve(&p, &s), Err(ProblemError::DimensionMismatch { .. })));
    let p = two_agonists(30.0).with_supports(dmatrix![1.0; 0.0]);
    assert!(matches!(solve(&p, &s), Err(ProblemError::DimensionMismatch { .. })));
}

#[test]
fn status_displays_and_serializes_by_name() {
    assert_eq!(RecruitStatus::Solved.to_string(), "Solved");
    assert_eq!(RecruitStatus::MaxIterations.to_string(), "MaxIterations");
    assert_eq!(serde_json::to_string(&RecruitStatus::Solved).unwrap(), "\"Solved\"");
}

#[test]
fn iteration_cap_is_respected() {
    // (the cap is the interior point's: with stage 1's certified simplex on, no Clarabel
    // solve runs on this problem at all)
    let s = RecruitSettings { max_iter: 2, lp_fast_path: false, ..RecruitSettings::default() };
    let r = solve(&two_agonists(30.0), &s).unwrap();
    assert_eq!(r.status, RecruitStatus::MaxIterations);
    assert!(r.iterations <= 2 * r.stages.len() as u32);
    assert!(r.activations.iter().all(|a| a.is_finite()));
}

/// Every muscle capped at zero against a nonzero demand: infeasible under every
/// criterion (Clarabel now certifies this degenerate set itself, PrimalInfeasible in 5
/// iterations; the minimum-shortfall LP that once had to decide it is checked below).
#[test]
fn all_muscles_capped_at_zero_is_infeasible_under_every_criterion() {
    use legforce::recruit::{solve, Criterion, RecruitSettings, RecruitStatus, RecruitmentProblem};
    use nalgebra::{DMatrix, DVector};
    let c = DMatrix::from_row_slice(2, 3, &[0.05, 0.03, -0.02, 0.0, 0.04, 0.01]);
    for crit in [Criterion::MinMax, Criterion::MinMaxLexicographic, Criterion::Polynomial { power: 2 }, Criterion::Polynomial { power: 3 }] {
        let p = RecruitmentProblem::new(c.clone(), DVector::from_vec(vec![10.0, 5.0]), DVector::from_vec(vec![500.0, 300.0, 200.0]))
            .with_criterion(crit)
            .with_bounds(None, Some(DVector::zeros(3)));
        let r = solve(&p, &RecruitSettings::default()).unwrap();
        assert!(matches!(r.status, RecruitStatus::Infeasible { .. }), "{crit:?}: {:?}", r.status);
        assert!(r.activations.iter().all(|a| a.is_finite()));
    }
}

/// A level LP cut off by its iteration cap decides nothing; the minimum-shortfall LP
/// (`elastic-feasibility`) then does. With every muscle capped at 0.01 the two dofs can
/// reach only 0.34 and 0.14 N m of their 10 and 5 N m (or -0.04 N m of -10), so both are
/// short and named;
/// with caps of 1 the problem is feasible, nothing is short, and the status stays the
/// cap's. The caps of 5 and 4 iterations are where Clarabel (deterministic on these
/// problems) has stopped stage 1 but already solved the always-feasible elastic LP.
#[test]
fn a_stalled_level_lp_is_decided_by_the_minimum_shortfall_lp() {
    use legforce::recruit::{solve, RecruitSettings, RecruitStatus, RecruitmentProblem};
    use nalgebra::{DMatrix, DVector};
    let problem_for = |cap: f64, demand: [f64; 2]| {
        RecruitmentProblem::new(DMatrix::from_row_slice(2, 3, &[0.05, 0.03, -0.02, 0.0, 0.04, 0.01]), DVector::from_vec(demand.to_vec()), DVector::from_vec(vec![500.0, 300.0, 200.0]))
            .with_bounds(None, Some(DVector::from_element(3, cap)))
    };
    let problem = |cap: f64| problem_for(cap, [10.0, 5.0]);
    let stalled = |max_iter| RecruitSettings { max_iter, lp_fast_path: false, ..RecruitSettings::default() };
    let r = solve(&problem(0.01), &stalled(5)).unwrap();
    let stages: Vec<(&str, &str)> = r.stages.iter().map(|s| (s.name.as_str(), s.status.as_str())).collect();
    assert_eq!(stages[0], ("minmax-lp", "MaxIterations"), "{stages:?}");
    assert_eq!(stages[1].0, "elastic-feasibility", "{stages:?}");
    let short_both = RecruitStatus::Infeasible { reason: "no activations within the bounds meet the demand at dofs 'dof_0', 'dof_1' (shown by a minimum-shortfall LP)".into() };
    assert_eq!(r.status, short_both);
    // dof_0 short the other way (-10 N m against a reach of -0.04): its slack is the
    // negative one, and it is named all the same. (dof_1 short that way, demand (10, -5),
    // never stalled stage 1 with the elastic LP solved at any cap up to 8.)
    // The cap at which stage 1 has stopped and the elastic LP has solved depends on the
    // problem: the first such cap up to 8 is taken, and one must exist.
    for demand in [[-10.0, 5.0]] {
        let decided = (2..=8).map(|k| solve(&problem_for(0.01, demand), &stalled(k)).unwrap()).find(|r| {
            r.stages.len() == 2 && r.stages[0].status == "MaxIterations" && r.stages[1].name == "elastic-feasibility" && r.stages[1].status.ends_with("Solved")
        });
        let r = decided.unwrap_or_else(|| panic!("{demand:?}: no cap up to 8 stalls stage 1 with the elastic LP solved"));
        assert_eq!(r.status, short_both, "{demand:?}");
    }
    let r = solve(&problem(1.0), &stalled(4)).unwrap();
    let stages: Vec<(&str, &str)> = r.stages.iter().map(|s| (s.name.as_str(), s.status.as_str())).collect();
    assert_eq!(stages.iter().map(|s| s.0).collect::<Vec<_>>(), ["minmax-lp", "elastic-feasibility"], "{stages:?}");
    assert!(stages[1].1.ends_with("Solved"), "the elastic LP must have solved for the check to mean anything: {stages:?}");
    assert_eq!(r.status, RecruitStatus::MaxIterations);
}
