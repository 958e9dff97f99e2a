//! Edges of the recruitment solver that the closed cases and the simplex comparisons do
//! not reach, found by mutation testing (docs/mutants.md).

use legforce::recruit::{solve, Criterion, RecruitSettings, RecruitStatus, RecruitmentProblem};
use nalgebra::{dmatrix, dvector};

/// Two coordinates, four muscles (two agonists of each, one biarticular), within strength.
fn problem(criterion: Criterion) -> RecruitmentProblem {
    RecruitmentProblem::new(dmatrix![0.05, 0.03, 0.0, 0.02; 0.0, 0.01, 0.04, -0.03], dvector![30.0, 12.0], dvector![1000.0, 2000.0, 1500.0, 800.0]).with_criterion(criterion)
}

/// Only the lexicographic criterion falls back to the min/max answer when its deeper
/// levels stall (its level 1 is that answer). A polynomial solve cut off by its
/// iteration cap must say so, never hand back a min/max answer as if it were its own:
/// the two criteria recruit differently.
#[test]
fn a_capped_polynomial_solve_reports_the_cap_and_no_min_max_answer() {
    // The min/max criterion's stages; a failed polynomial solve may add its own
    // (`elastic-feasibility`, `poly3-scale`), never these.
    let min_max_stage = |name: &str| name.starts_with("minmax") || name.starts_with("min-norm");
    let mut capped = 0;
    for max_iter in 1..=40 {
        let settings = RecruitSettings { max_iter, ..RecruitSettings::default() };
        let r = solve(&problem(Criterion::Polynomial { power: 3 }), &settings).expect("well-formed");
        if r.status.is_solved() {
            assert!(r.fallback.is_none() && r.levels.is_empty(), "cap {max_iter}: {:?} {:?}", r.fallback, r.levels);
            assert!(!r.stages.iter().any(|s| min_max_stage(&s.name)), "cap {max_iter}: {:?}", r.stages);
            continue;
        }
        capped += 1;
        // The cap itself, or a point short of equilibrium that the residual check refuses.
        assert!(matches!(r.status, RecruitStatus::MaxIterations | RecruitStatus::NumericalError { .. }), "cap {max_iter}: {}", r.status);
        assert!(r.fallback.is_none(), "cap {max_iter}: {:?}", r.fallback);
        assert!(!r.stages.iter().any(|s| min_max_stage(&s.name)), "cap {max_iter}: {:?}", r.stages);
    }
    // Some caps are too low for the power cones and some are enough.
    assert!(capped > 0 && capped < 40, "{capped} of 40 caps failed");
}

/// `fast_polish` (off by default): the strictly convex stage is an interior-point guess at
/// the loose `guess_tol`, polished to its exact KKT point. The answer is the same unique
/// minimizer the full-accuracy path finds, and it comes from the guess: the full solve
/// runs only if polishing fails, which it must not on a plain problem.
#[test]
fn fast_polish_answers_from_the_polished_guess_with_the_full_solves_answer() {
    let fast = RecruitSettings { fast_polish: true, dual_fast_path: false, ..RecruitSettings::default() };
    for (criterion, stages) in [
        // (stage 1 is the certified simplex: the level LP has its own fast path)
        (Criterion::MinMax, vec!["minmax-simplex", "min-norm-soc-guess"]),
        (Criterion::Polynomial { power: 2 }, vec!["poly2-guess"]),
        (Criterion::Polynomial { power: 3 }, vec!["poly3-guess"]),
    ] {
        let p = problem(criterion);
        let full = solve(&p, &RecruitSettings::default()).expect("well-formed");
        let r = solve(&p, &fast).expect("well-formed");
        assert!(full.status.is_solved() && r.status.is_solved(), "{criterion:?}: {} / {}", full.status, r.status);
        let names: Vec<&str> = r.stages.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(names, stages, "{criterion:?}");
        assert!(r.polished, "{criterion:?}");
        // Both are the exact KKT point of the same strictly convex stage (activations ~0.3):
        // equal to rounding, far inside the interior point's own 1e-7.
        for i in 0..4 {
            assert!((r.activations[i] - full.activations[i]).abs() < 1e-9, "{criterion:?} muscle {i}: {} vs {}", r.activations[i], full.activations[i]);
        }
        assert!(r.residual_norm <= 1e-9 * 32.3, "{criterion:?}: residual {}", r.residual_norm);
    }
}
