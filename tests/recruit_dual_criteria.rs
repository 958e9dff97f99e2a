//! The certified dual path in the other criteria against Clarabel: polynomial p = 2
//! (`min sum a_i^2`, min/max's stage 2 without the level cap). Random valid requests of
//! both tasks, seat under the thigh and no seat (fixed seeds; 20,000 by default), each
//! solved with the fast path (the default) and with Clarabel alone
//! (`dual_fast_path: false`); where the fast path answers, its
//! activations equal Clarabel's within 1e-7 of the largest activation and the seat's
//! normal force within 1e-7 of its scale; where it declines, the stage says why.

mod common;

use common::Rng;
use legforce::geometry::Workspace;
use legforce::input::parse_json;
use legforce::model::Model;
use legforce::recruit::RecruitSettings;
use legforce::tasks::{self, PredictionRequest};
use serde_json::json;

fn request(rng: &mut Rng, task: &str, seat: &str, criterion: &serde_json::Value) -> PredictionRequest {
    let mut r = common::random_request(rng, task, seat);
    r.as_object_mut().unwrap().extend(criterion.as_object().unwrap().clone());
    parse_json(&r.to_string()).unwrap()
}

/// (legs compared, legs certified, legs declined, worst activation gap of the level, a declined reason)
fn sweep(criterion: &serde_json::Value, task: &'static str, seat: &'static str, seed: u64, n: usize) -> (usize, usize, usize, f64, Option<String>) {
    let model = Model::embedded();
    let mut rng = Rng::new(seed);
    let fast = RecruitSettings::default();
    let clarabel = RecruitSettings { dual_fast_path: false, ..RecruitSettings::default() };
    let (mut compared, mut certified, mut declined, mut worst, mut reason) = (0, 0, 0, 0.0f64, None);
    for i in 0..n {
        let req = request(&mut rng, task, seat, criterion);
        let (scaled, case) = req.load_case(&model).unwrap();
        let mut ws = Workspace::new(&scaled);
        let (a, b) = match (tasks::solve(&scaled, &case, &mut ws, &fast), tasks::solve(&scaled, &case, &mut ws, &clarabel)) {
            (Ok(a), Ok(b)) => (a, b),
            (Err(e), Err(f)) => panic!("{task} {seat} #{i}: neither path solved a problem without an upper bound: {e} / {f}"),
            (a, b) => panic!("{task} {seat} #{i}: the paths disagree on solvability: {:?} / {:?}", a.err().map(|e| e.to_string()), b.err().map(|e| e.to_string())),
        };
        for (la, lb) in a.legs.iter().zip(&b.legs) {
            let (ra, rb) = (&la.recruitment, &lb.recruitment);
            assert!(!rb.stages.iter().any(|s| s.name == "min-norm-dual"), "Clarabel alone when the fast path is off");
            let Some(dual) = ra.stages.iter().find(|s| s.name == "min-norm-dual") else {
                // a leg whose problem equals the other leg's reuses its answer
                assert!(ra.stages.is_empty(), "{task} #{i}: no dual stage: {:?}", ra.stages);
                continue;
            };
            if dual.status == "Certified" {
                certified += 1;
                assert_eq!(ra.stages.last().map(|s| s.name.as_str()), Some("min-norm-dual"), "a certified answer ends the solve: {:?}", ra.stages);
            } else {
                declined += 1;
                assert!(dual.status.starts_with("NotCertified: "), "{}", dual.status);
                reason.get_or_insert_with(|| dual.status.clone());
            }
            compared += 1;
            let level = rb.max_activation.max(1e-9);
            let da = ra.activations.iter().zip(rb.activations.iter()).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / level;
            // Clarabel's answer unpolished is accurate to about the root of its gap only.
            let tol = if rb.polished { 1e-7 } else { 1e-2 };
            assert!(da <= tol, "{task} {seat} #{i} {:?}: activations differ by {da:.3e} of the largest; Clarabel's stages {:?}\n{}", la.side, rb.stages.iter().map(|s| format!("{} {}", s.name, s.status)).collect::<Vec<_>>(), serde_json::to_string(&req).unwrap());
            if rb.polished {
                worst = worst.max(da);
            }
            if let (Some(sa), Some(sb)) = (&la.seat, &lb.seat) {
                assert!((sa.normal_n - sb.normal_n).abs() <= tol * (1.0 + sb.normal_n.abs()), "{task} #{i}: seat {} N vs {} N", sa.normal_n, sb.normal_n);
            }
        }
    }
    (compared, certified, declined, worst, reason)
}

fn sweep_all(criterion: serde_json::Value, n: usize, seed: u64) {
    let c = criterion.clone();
    let one = std::thread::spawn(move || (sweep(&c, "one_foot_braking", "thigh", seed, n), sweep(&c, "one_foot_braking", "none", seed + 1, n)));
    let two = (sweep(&criterion, "two_foot_bracing", "thigh", seed + 2, n), sweep(&criterion, "two_foot_bracing", "none", seed + 3, n));
    let one = one.join().unwrap();
    for (name, (compared, certified, declined, worst, reason)) in [("one-foot, seat", one.0), ("one-foot, no seat", one.1), ("two-foot, seat", two.0), ("two-foot, no seat", two.1)] {
        eprintln!("{criterion} {name}: {n} requests, {compared} legs compared, {certified} certified, {declined} declined ({reason:?}), worst |a - a_clarabel| {worst:.2e} of the largest activation");
        assert!(certified > 9 * compared / 10, "{name}: the fast path must answer most problems ({certified} of {compared})");
    }
}

#[test]
fn polynomial_two_by_the_dual_path_equals_clarabel_on_twenty_thousand_problems() {
    let n: usize = std::env::var("LEGFORCE_DUAL_SWEEP").ok().and_then(|v| v.parse().ok()).unwrap_or(5_000);
    sweep_all(json!({"criterion": "polynomial", "power": 2}), n, 31);
}

/// The lexicographic criterion's last stage: the min-norm point under the groups' caps.
/// Its levels are Clarabel's either way, and Clarabel's answer of that stage is its
/// interior point, unpolished (it is often AlmostSolved with the seat), so the certified
/// answer is checked on its own terms, exactly: it meets the loads (residual), its
/// groups' caps and its bounds, holds the first level as its largest activation, and is
/// no longer than Clarabel's point by more than that point's own inaccuracy allows.
#[test]
fn the_lexicographic_min_norm_stage_by_the_dual_path_is_exact_and_no_longer_than_clarabels() {
    let n: usize = std::env::var("LEGFORCE_DUAL_SWEEP").ok().and_then(|v| v.parse().ok()).map_or(2_000, |k: usize| k / 2);
    let model = Model::embedded();
    let fast = RecruitSettings::default();
    let clarabel = RecruitSettings { dual_fast_path: false, ..RecruitSettings::default() };
    let cap = |level: f64| level.max(0.0) * (1.0 + fast.level_rel_tol) + fast.level_abs_tol;
    for (task, seed) in [("one_foot_braking", 41), ("two_foot_bracing", 43)] {
        let mut rng = Rng::new(seed);
        let (mut legs, mut certified, mut clarabel_inexact, mut worst_clarabel_residual, mut worst_norm_gap) = (0, 0, 0, 0.0f64, f64::NEG_INFINITY);
        let mut reasons = std::collections::BTreeMap::new();
        for i in 0..n {
            let seat = if i % 2 == 0 { "thigh" } else { "none" };
            let req = request(&mut rng, task, seat, &json!({"criterion": "minmax_lexicographic"}));
            let (scaled, case) = req.load_case(&model).unwrap();
            let mut ws = Workspace::new(&scaled);
            let (Ok(a), Ok(b)) = (tasks::solve(&scaled, &case, &mut ws, &fast), tasks::solve(&scaled, &case, &mut ws, &clarabel)) else { continue };
            for (la, lb) in a.legs.iter().zip(&b.legs) {
                let (ra, rb) = (&la.recruitment, &lb.recruitment);
                let Some(dual) = ra.stages.iter().find(|s| s.name == "min-norm-dual") else { continue };
                legs += 1;
                if dual.status != "Certified" {
                    *reasons.entry(dual.status.clone()).or_insert(0usize) += 1;
                    continue;
                }
                certified += 1;
                let scale = 1.0 + ra.forces.amax();
                assert!(ra.residual_norm <= 1e-10 * scale, "{task} {seat} #{i}: residual {} N m", ra.residual_norm);
                for (g, level) in ra.level_groups.iter().zip(&ra.levels) {
                    for &k in g {
                        assert!(ra.activations[k] <= cap(*level) * (1.0 + 1e-12), "{task} {seat} #{i}: muscle {k} at {} above its group's cap {}", ra.activations[k], cap(*level));
                    }
                }
                // the first level within its cap (the min-norm point may use the cap's slack)
                assert!(ra.max_activation <= cap(ra.levels[0]) * (1.0 + 1e-12) && ra.max_activation >= ra.levels[0] * (1.0 - 1e-9), "{task} {seat} #{i}: largest activation {} against level 1 {}", ra.max_activation, ra.levels[0]);
                let clarabel_exact = rb.stages.last().is_some_and(|s| s.status == "Solved");
                clarabel_inexact += !clarabel_exact as usize;
                worst_clarabel_residual = worst_clarabel_residual.max(rb.residual_norm / scale);
                // A point that misses its caps by v or the loads by r (relative) can be shorter
                // than the exact minimum by up to the problem's sensitivity times that; the
                // lexicographic stages' sensitivity was measured up to 2,848 (docs/recruitment.md's
                // table) and 45,149 (issue 19's audit), so 1e5.
                let gap = (ra.activations.norm() - rb.activations.norm()) / rb.activations.norm();
                worst_norm_gap = worst_norm_gap.max(gap);
                let viol = |r: &legforce::recruit::Recruitment| r.level_groups.iter().zip(&r.levels).flat_map(|(g, l)| g.iter().map(move |&k| (k, *l))).map(|(k, l)| r.activations[k] - cap(l)).fold(f64::NEG_INFINITY, f64::max);
                let allowed = 1e-6 + 1e5 * (viol(rb).max(0.0) + rb.residual_norm / scale);
                assert!(viol(ra) <= 0.0 || ra.level_groups.is_empty(), "certified caps hold");
                assert!(gap <= allowed, "{task} {seat} #{i}: the certified answer is {gap:.2e} longer than Clarabel's (allowed {allowed:.2e}); residuals {:.2e} / {:.2e}, cap violations {:.2e} / {:.2e}, lower-bound violations {:.2e} / {:.2e}, levels {:?} / {:?}, groups {:?} / {:?}, stages {:?} / {:?}", ra.residual_norm, rb.residual_norm, viol(ra), viol(rb), ra.activations.min(), rb.activations.min(), ra.levels, rb.levels, ra.level_groups, rb.level_groups, ra.stages.iter().map(|s| format!("{} {}", s.name, s.status)).collect::<Vec<_>>(), rb.stages.iter().map(|s| format!("{} {}", s.name, s.status)).collect::<Vec<_>>());
            }
        }
        eprintln!("lexicographic {task}: {n} requests (seat and none alternating), {legs} legs, {certified} certified; Clarabel's last stage inexact in {clarabel_inexact}, its residual up to {worst_clarabel_residual:.2e} of the force scale; certified norm minus Clarabel's at most {worst_norm_gap:+.2e} of it; declined: {reasons:?}");
        // Measured (2,000 requests each): 55% and 57% of the legs; the dual Newton ran out of
        // its 60 steps on 774 and 753, stalled on an active set failing the KKT check on 129
        // and 110. Clarabel answers those.
        assert!(certified >= legs / 2, "{task}: the fast path answered {certified} of {legs} legs");
    }
}
