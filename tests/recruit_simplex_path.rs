//! The certified simplex of stage 1 (the min/max level LP) against Clarabel and against
//! the independent simplex of `tests/common` (which shares no code with the solver) on a
//! fixed-seed sample of random one-leg problems: supports, frictionless seat contacts,
//! EMG-like lower bounds, finite and infinite uppers, beyond-strength demands, and
//! degenerate ties (duplicated muscles, lower bounds that set the level, zero demand
//! rows). Each problem is solved with the fast path (the default) and with Clarabel
//! alone for stage 1 (`lp_fast_path: false`). Where the simplex certifies, beta must
//! equal the oracle's within 1e-9 relative and the final activations Clarabel's within
//! 1e-7 of the level; where it declines, the stage says why and Clarabel answers.

mod common;

use common::{leg_problem, level_by_simplex, minmax_by_simplex, Rng, Spec};
use legforce::recruit::{solve, Contact, RecruitSettings, RecruitStatus, RecruitmentProblem};
use nalgebra::DVector;

/// Problem k of the sample.
fn problem(rng: &mut Rng, k: usize) -> RecruitmentProblem {
    let spec = Spec { supports: k % 3 == 1, bounds: k % 4 != 0, amax: if k % 7 == 3 { 1.6 } else { 0.6 } };
    let mut p = leg_problem(rng, spec);
    let n = p.n_muscles();
    if k % 5 == 2 {
        // a frictionless seat under the thigh: pushes on the hip rows; the demand carries
        // a push it may or may not need
        let g = DVector::from_fn(p.n_dof(), |j, _| if j < 3 { rng.uniform(-0.3, 0.3) } else { 0.0 });
        let push = if rng.chance(0.5) { rng.uniform(0.0, 300.0) } else { 0.0 };
        p.demand += &g * push;
        p.contacts = vec![Contact::frictionless(g)];
    }
    match k % 11 {
        // duplicated muscles: ties at the level in every optimum
        4 => {
            for i in 0..4 {
                let j = i + 20;
                let col = p.moment_arms.column(i).into_owned();
                p.moment_arms.set_column(j, &col);
                p.strengths[j] = p.strengths[i];
                if let Some(l) = p.lower.as_mut() {
                    l[j] = l[i];
                }
                if let Some(u) = p.upper.as_mut() {
                    u[j] = u[i];
                }
            }
        }
        // one EMG-like lower bound high enough to set the level itself
        6 => {
            let i = (rng.unit() * n as f64) as usize % n;
            let lower = p.lower.get_or_insert_with(|| DVector::zeros(n));
            lower[i] = rng.uniform(0.7, 1.2);
            if let Some(u) = p.upper.as_mut() {
                u[i] = u[i].max(lower[i]);
            }
        }
        // a muscle fixed by equal bounds
        8 => {
            let i = (rng.unit() * n as f64) as usize % n;
            let v = rng.uniform(0.0, 0.3);
            p.lower.get_or_insert_with(|| DVector::zeros(n))[i] = v;
            p.upper.get_or_insert_with(|| DVector::from_element(n, f64::INFINITY))[i] = v;
        }
        // a row without demand (the muscles crossing it must cancel)
        9 => p.demand[3] = 0.0,
        _ => {}
    }
    p
}

#[derive(Default, Debug)]
struct Tally {
    problems: usize,
    certified: usize,
    declined: usize,
    infeasible: usize,
    worst_beta_oracle: f64,
    worst_beta_clarabel: f64,
    /// At Clarabel's cap: the largest difference of the activations, relative to the level.
    worst_activation: f64,
    /// The same without matching the caps.
    raw_worst_activation: f64,
    /// Largest ratio of the raw activations' difference to the levels' (both relative).
    worst_amplification: f64,
    /// Problems re-solved at Clarabel's cap (its level differed), and those where that
    /// cap is below the fast path's level (not comparable; counted).
    cap_matched: usize,
    cap_not_matched: usize,
    /// Comparisons with an unpolished answer on either side, and their worst difference.
    unpolished: usize,
    worst_unpolished: f64,
    reasons: Vec<String>,
    /// Lexicographic (every tenth problem): compared, skipped (Clarabel's side not solved or
    /// with a fallback note), level LPs run by the simplex and certified, group splits that differ
    /// from Clarabel's, worst level and activation differences (of the top level).
    lex_compared: usize,
    lex_skipped: usize,
    /// The simplex side not solved or with a fallback note (and the first notes).
    lex_fast_fallback: usize,
    lex_notes: Vec<String>,
    lex_levels: usize,
    lex_certified: usize,
    lex_groups_differ: usize,
    lex_worst_level: f64,
    /// Deeper levels against the oracle (of the top level), and comparisons skipped because
    /// Clarabel's levels were more than 1e-6 of the top level from the simplex's.
    lex_worst_oracle: f64,
    lex_levels_apart: usize,
    lex_worst_activation: f64,
}

fn sweep(seed: u64, count: usize) -> Tally {
    let mut rng = Rng::new(seed);
    let fast = RecruitSettings::default();
    assert!(fast.lp_fast_path, "the stage-1 fast path is the default");
    let clarabel = RecruitSettings { lp_fast_path: false, ..RecruitSettings::default() };
    let mut t = Tally::default();
    for k in 0..count {
        let p = problem(&mut rng, k);
        t.problems += 1;
        let oracle = minmax_by_simplex(&p);
        let ra = solve(&p, &fast).unwrap();
        let rb = solve(&p, &clarabel).unwrap();
        assert!(!rb.stages.iter().any(|s| s.name == "minmax-simplex"), "Clarabel alone when the path is off");
        let stage = ra.stages.iter().find(|s| s.name == "minmax-simplex").expect("the fast path runs first");
        let Some(lp) = oracle else {
            t.infeasible += 1;
            assert!(stage.status.starts_with("NotCertified: "), "#{k}: certified an infeasible problem");
            assert!(matches!(ra.status, RecruitStatus::Infeasible { .. }), "#{k}: {}", ra.status);
            continue;
        };
        if stage.status != "Certified" {
            t.declined += 1;
            assert!(stage.status.starts_with("NotCertified: ") && stage.status.ends_with("; Clarabel solves the stage"), "{}", stage.status);
            assert_eq!(ra.stages.get(1).map(|s| s.name.as_str()), Some("minmax-lp"), "#{k}: Clarabel takes over");
            let why = stage.status.split(';').next().unwrap_or("").to_string();
            if t.reasons.len() < 12 && !t.reasons.contains(&why) {
                t.reasons.push(why);
            }
            continue;
        }
        t.certified += 1;
        assert!(!ra.stages.iter().any(|s| s.name == "minmax-lp"), "#{k}: a certified level is not solved again");
        assert_eq!(ra.status, RecruitStatus::Solved, "#{k}: {}", ra.status);
        if k % 10 == 0 {
            lexicographic(&p, lp, k, &mut t);
        }
        let beta = ra.levels[0];
        let scale = lp.abs().max(1e-12);
        let d_oracle = (beta - lp).abs() / scale;
        t.worst_beta_oracle = t.worst_beta_oracle.max(d_oracle);
        assert!(d_oracle <= 1e-9, "#{k}: beta {beta:e} vs the oracle {lp:e} ({d_oracle:.2e} relative)");
        if !rb.status.is_solved() {
            continue;
        }
        let d_clarabel = (beta - rb.levels[0]).abs() / scale;
        t.worst_beta_clarabel = t.worst_beta_clarabel.max(d_clarabel);
        assert!(d_clarabel <= 1e-6, "#{k}: beta {beta:e} vs Clarabel's {:e}", rb.levels[0]);
        let level = rb.max_activation.max(1e-9);
        let da = ra.activations.iter().zip(rb.activations.iter()).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / level;
        // Stage 2 amplifies a difference of the levels (the issue measured 2.4e-5 of activation
        // from 2.3e-9 of beta; here up to ~1e5 times): the raw difference is reported, and the
        // 1e-7 comparison is made at Clarabel's cap, the only way the level enters stage 2
        // (`level_rel_tol` chosen so that beta (1 + tol) is Clarabel's level (1 + 1e-7)).
        t.raw_worst_activation = t.raw_worst_activation.max(da);
        if d_clarabel > 0.0 {
            t.worst_amplification = t.worst_amplification.max(da / d_clarabel);
        }
        let same_cap = if rb.levels[0] == beta {
            ra.clone()
        } else {
            let tol = rb.levels[0] * (1.0 + fast.level_rel_tol) / beta - 1.0;
            if !(tol >= 0.0) {
                t.cap_not_matched += 1;
                continue;
            }
            t.cap_matched += 1;
            solve(&p, &RecruitSettings { level_rel_tol: tol, ..fast.clone() }).unwrap()
        };
        let da = same_cap.activations.iter().zip(rb.activations.iter()).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / level;
        if rb.polished && same_cap.polished {
            t.worst_activation = t.worst_activation.max(da);
            assert!(da <= 1e-7, "#{k}: at Clarabel's cap the activations differ from Clarabel's by {da:.3e} of the level (beta {beta:e}, Clarabel's {:e}, oracle {lp:e})", rb.levels[0]);
        } else {
            t.unpolished += 1;
            t.worst_unpolished = t.worst_unpolished.max(da);
            assert!(da <= 1e-3, "#{k}: activations differ from Clarabel's unpolished answer by {da:.3e} of the level");
        }
        // the fast answer's largest activation lies in [beta, cap(beta)] (an interior-point
        // stage 2 that stood unpolished may overshoot the cap by its tolerance)
        let cap = beta * (1.0 + fast.level_rel_tol) + fast.level_abs_tol;
        assert!(!ra.polished || ra.max_activation >= beta * (1.0 - 1e-12) - 1e-15 && ra.max_activation <= cap + 1e-15, "#{k}: max activation {} outside [{beta}, {cap}]", ra.max_activation);
    }
    t
}

/// The lexicographic criterion on the same problem, each level LP by the simplex (the
/// default) and by Clarabel: every level is the oracle's within 1e-9 (of the top level for
/// the deeper ones); where Clarabel finds the same groups and levels (within 1e-6), the
/// activations agree within 1e-3 (the last stage's caps differ by the levels' differences).
fn lexicographic(p: &RecruitmentProblem, lp: f64, k: usize, t: &mut Tally) {
    let p = p.clone().with_criterion(legforce::recruit::Criterion::MinMaxLexicographic);
    let ra = solve(&p, &RecruitSettings::default()).unwrap();
    let rb = solve(&p, &RecruitSettings { lp_fast_path: false, ..RecruitSettings::default() }).unwrap();
    if !ra.status.is_solved() || ra.fallback.is_some() {
        t.lex_fast_fallback += 1;
        if t.lex_notes.len() < 4 {
            t.lex_notes.push(format!("{}: {:?}", ra.status, ra.fallback));
        }
        return;
    }
    if !rb.status.is_solved() || rb.fallback.is_some() {
        t.lex_skipped += 1;
        return;
    }
    t.lex_compared += 1;
    let certified = ra.stages.iter().filter(|s| s.name.starts_with("lex-level-") && s.name.ends_with("-simplex")).count();
    let all = ra.stages.iter().filter(|s| s.name.starts_with("lex-level-") && s.name.ends_with("-simplex")).filter(|s| s.status == "Certified").count();
    t.lex_levels += certified;
    t.lex_certified += all;
    if ra.stages[0].status == "Certified" {
        let d = (ra.levels[0] - lp).abs() / lp.abs().max(1e-12);
        assert!(d <= 1e-9, "lexicographic #{k}: level 1 {} vs the oracle {lp} ({d:.2e})", ra.levels[0]);
    }
    // Every deeper level against the oracle, with the earlier groups held under their caps
    // as the solver holds them (levels at the floor hold every remaining muscle unsplit).
    let settings = RecruitSettings::default();
    let cap = |level: f64| level * (1.0 + settings.level_rel_tol) + settings.level_abs_tol;
    let top = ra.levels[0].max(1e-9);
    let mut group = vec![usize::MAX; p.n_muscles()];
    for (j, members) in ra.level_groups.iter().enumerate() {
        for &i in members {
            group[i] = j;
        }
    }
    for (j, &level) in ra.levels.iter().enumerate().skip(1) {
        if level <= settings.level_abs_tol.max(settings.lex_floor_rel * ra.levels[0]) {
            continue;
        }
        let held: Vec<Option<f64>> = (0..p.n_muscles()).map(|i| (group[i] < j).then(|| cap(ra.levels[group[i]]))).collect();
        let oracle = level_by_simplex(&p, &held).unwrap_or_else(|| panic!("lexicographic #{k}: level {} infeasible for the oracle", j + 1));
        let d = (level - oracle).abs() / top;
        t.lex_worst_oracle = t.lex_worst_oracle.max(d);
        assert!(d <= 1e-9, "lexicographic #{k}: level {} is {level}, the oracle's {oracle} ({d:.2e} of the top level)", j + 1);
    }
    if ra.level_groups != rb.level_groups {
        t.lex_groups_differ += 1;
        return;
    }
    // Clarabel's deeper levels are accurate to ~1e-5 of the top level (tests/recruit_vs_lp.rs):
    // recorded; the activations are compared where its levels are the simplex's to 1e-6.
    let d = ra.levels.iter().zip(&rb.levels).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / top;
    t.lex_worst_level = t.lex_worst_level.max(d);
    if d > 1e-6 {
        t.lex_levels_apart += 1;
        return;
    }
    let da = ra.activations.iter().zip(rb.activations.iter()).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / top;
    t.lex_worst_activation = t.lex_worst_activation.max(da);
    assert!(da <= 1e-3, "lexicographic #{k}: activations differ by {da:.2e} of the level");
}

#[test]
fn the_simplex_level_equals_the_oracle_and_clarabel_on_twenty_thousand_problems() {
    let n: usize = std::env::var("LEGFORCE_SIMPLEX_SWEEP").ok().and_then(|v| v.parse().ok()).unwrap_or(10_000);
    let other = std::thread::spawn(move || sweep(0x5eed_0001, n));
    let one = sweep(0x5eed_0002, n);
    let two = other.join().unwrap();
    let mut certified = 0;
    for t in [&one, &two] {
        eprintln!("{t:?}");
        certified += t.certified;
        assert!(t.certified >= 9 * (t.certified + t.declined) / 10, "the simplex must certify most problems ({} of {})", t.certified, t.certified + t.declined);
    }
    assert!(certified >= 2 * n * 8 / 10 || n < 10_000, "too few certified: {certified}");
}

/// Closed cases of the simplex alone (`certified_minmax_level`): the level of two agonists,
/// a lower bound that sets the level by itself, and the refusals (infeasible, friction).
#[test]
fn the_simplex_alone_on_closed_cases_and_refusals() {
    use legforce::recruit::certified_minmax_level;
    use nalgebra::{dmatrix, dvector, DMatrix};
    // 50 a1 + 60 a2 = 30 -> beta = 30 / 110
    let p = RecruitmentProblem::new(dmatrix![0.05, 0.03], dvector![30.0], dvector![1000.0, 2000.0]);
    let beta = certified_minmax_level(&p).unwrap().unwrap();
    assert!((beta - 30.0 / 110.0).abs() <= 1e-15, "{beta}");
    // a lower bound of 0.5 on the second muscle: it alone gives 60 x 0.5 = 30 N m, so the
    // level is the bound and the first muscle stays at 0
    let q = p.clone().with_bounds(Some(dvector![0.0, 0.5]), None);
    assert_eq!(certified_minmax_level(&q).unwrap(), Ok(0.5));
    // both muscles capped below what the demand needs: declined (Clarabel explains it)
    let r = p.clone().with_bounds(None, Some(dvector![0.1, 0.1]));
    let why = certified_minmax_level(&r).unwrap().unwrap_err();
    assert!(why.contains("phase 1"), "{why}");
    assert!(matches!(solve(&r, &RecruitSettings::default()).unwrap().status, RecruitStatus::Infeasible { .. }));
    // a seat with friction is a cone: declined with the reason
    let mut s = p.clone();
    s.contacts = vec![Contact { directions: DMatrix::from_row_slice(1, 3, &[0.1, 0.05, 0.0]), friction: 0.5 }];
    let why = certified_minmax_level(&s).unwrap().unwrap_err();
    assert!(why.contains("friction"), "{why}");
    let r = solve(&s, &RecruitSettings::default()).unwrap();
    assert!(r.stages[0].status.starts_with("NotCertified: a contact with friction"), "{:?}", r.stages[0]);
    assert_eq!(r.stages[1].name, "minmax-lp");
}
