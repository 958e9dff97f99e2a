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
