//! The certified dual path of the min-norm stage against Clarabel on the same problems:
//! random valid requests of both tasks (seat under the thigh and no seat, criterion
//! minmax, fixed seed), each solved twice, once with the fast path (the default) and once
//! with Clarabel alone (`dual_fast_path: false`). Where the fast path answers, its
//! activations equal Clarabel's within 1e-7 relative to the level and its contact forces
//! within 1e-7 of the seat's scale; where it declines, the stage list says why and
//! Clarabel answers. Equilibrium of every fast answer is checked by an independent
//! Jacobian-transpose balance elsewhere (tests/predict.rs); here the residual the solver
//! reports is bounded as well. Both CPU cores share the sweep.

mod common;

use common::Rng;
use legforce::geometry::Workspace;
use legforce::input::parse_json;
use legforce::model::Model;
use legforce::recruit::RecruitSettings;
use legforce::tasks::{self, PredictionRequest};
use serde_json::json;

fn request(rng: &mut Rng, task: &str, seat: &str) -> PredictionRequest {
    let mut r = common::random_request(rng, task, seat);
    r["criterion"] = json!("minmax");
    parse_json(&r.to_string()).unwrap()
}

#[derive(Default, Debug)]
struct Tally {
    compared: usize,
    certified: usize,
    declined: usize,
    infeasible: usize,
    worst_activation: f64,
    worst_contact: f64,
    reasons: Vec<String>,
    /// Problems where Clarabel's stage 2 stalled and the fast path certified.
    clarabel_failed: usize,
    /// Legs whose Clarabel answer stood unpolished, the largest gap to it and its residual.
    clarabel_unpolished: usize,
    worst_unpolished: f64,
    worst_unpolished_residual: f64,
}

fn sweep(task: &'static str, seat: &'static str, seed: u64, n: usize) -> Tally {
    let model = Model::embedded();
    let mut rng = Rng::new(seed);
    let fast = RecruitSettings::default();
    assert!(fast.dual_fast_path, "the fast path is the default");
    let clarabel = RecruitSettings { dual_fast_path: false, ..RecruitSettings::default() };
    let mut t = Tally::default();
    for i in 0..n {
        let req = request(&mut rng, task, seat);
        let (scaled, case) = req.load_case(&model).unwrap();
        let mut ws = Workspace::new(&scaled);
        let (a, b) = match (tasks::solve(&scaled, &case, &mut ws, &fast), tasks::solve(&scaled, &case, &mut ws, &clarabel)) {
            (Ok(a), Ok(b)) => (a, b),
            (Err(e), Err(_)) if e.to_string().contains("infeasible") => {
                t.infeasible += 1;
                continue;
            }
            // Clarabel's stage 2 stalling where the fast path certifies: the certified answer
            // must balance the loads to rounding.
            (Ok(a), Err(e)) if e.to_string().contains("did not converge") => {
                t.clarabel_failed += 1;
                for l in &a.legs {
                    assert!(l.recruitment.residual_norm <= 1e-10 * (1.0 + l.recruitment.forces.amax()), "{task} #{i}: residual {}", l.recruitment.residual_norm);
                }
                continue;
            }
            (a, b) => panic!("{task} {seat} #{i}: the paths disagree on solvability: {:?} / {:?}", a.err().map(|e| e.to_string()), b.err().map(|e| e.to_string())),
        };
        t.compared += 1;
        for (la, lb) in a.legs.iter().zip(&b.legs) {
            let (ra, rb) = (&la.recruitment, &lb.recruitment);
            assert!(!rb.stages.iter().any(|s| s.name == "min-norm-dual"), "Clarabel alone when the fast path is off");
            // A leg whose problem equals the other leg's reuses its answer (no stages of its own).
            let dual = ra.stages.iter().find(|s| s.name == "min-norm-dual");
            assert!(dual.is_some() || ra.stages.is_empty(), "{task} #{i}: no dual stage: {:?}", ra.stages);
            if dual.is_some_and(|d| d.status == "Certified") {
                t.certified += 1;
                assert_eq!(ra.stages.last().map(|s| s.name.as_str()), Some("min-norm-dual"), "a certified answer ends the solve");
            } else if let Some(dual) = dual {
                t.declined += 1;
                assert!(dual.status.starts_with("NotCertified: "), "{}", dual.status);
                if t.reasons.len() < 8 && !t.reasons.contains(&dual.status) {
                    t.reasons.push(dual.status.clone());
                }
            }
            let level = rb.max_activation.max(1e-9);
            let da = ra.activations.iter().zip(rb.activations.iter()).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / level;
            if !rb.polished {
                // Clarabel's interior-point answer stood unpolished (accurate to about the
                // square root of its gap; its residual up to the 1e-6 acceptance): the
                // exact fast answer is compared at that accuracy, and must itself be exact.
                t.clarabel_unpolished += 1;
                t.worst_unpolished = t.worst_unpolished.max(da);
                t.worst_unpolished_residual = t.worst_unpolished_residual.max(rb.residual_norm);
                assert!(da <= 1e-2, "{task} {seat} #{i}: {da:.3e} from Clarabel's unpolished answer");
                assert!(!ra.polished || ra.residual_norm <= 1e-10 * (1.0 + ra.forces.amax()), "{task} #{i}: residual {}", ra.residual_norm);
                continue;
            }
            t.worst_activation = t.worst_activation.max(da);
            assert!(da <= 1e-7, "{task} {seat} #{i} {:?}: activations differ by {da:.3e} of the level\n{}", la.side, serde_json::to_string(&req).unwrap());
            assert!((ra.max_activation - rb.max_activation).abs() <= 1e-7 * level, "{task} #{i}: level {} vs {}", ra.max_activation, rb.max_activation);
            if let (Some(sa), Some(sb)) = (&la.seat, &lb.seat) {
                let scale = 1.0 + sb.normal_n.abs();
                let dc = (sa.normal_n - sb.normal_n).abs() / scale;
                t.worst_contact = t.worst_contact.max(dc);
                assert!(dc <= 1e-7, "{task} #{i}: seat {} N vs {} N", sa.normal_n, sb.normal_n);
            }
        }
    }
    t
}

#[test]
fn the_dual_path_equals_clarabel_on_twenty_thousand_problems() {
    let n: usize = std::env::var("LEGFORCE_DUAL_SWEEP").ok().and_then(|v| v.parse().ok()).unwrap_or(5_000);
    let one = std::thread::spawn(move || (sweep("one_foot_braking", "thigh", 21, n), sweep("one_foot_braking", "none", 22, n)));
    let two = (sweep("two_foot_bracing", "thigh", 23, n), sweep("two_foot_bracing", "none", 24, n));
    let one = one.join().unwrap();
    let all = [("one_foot_braking", "thigh", one.0), ("one_foot_braking", "none", one.1), ("two_foot_bracing", "thigh", two.0), ("two_foot_bracing", "none", two.1)];
    let mut total = 0;
    for (task, seat, t) in &all {
        eprintln!(
            "{task} seat {seat}: {n} requests, {} compared ({} infeasible, {} where only the fast path solved), legs certified {} declined {}, worst |a - a_clarabel| {:.2e} of the level, seat {:.2e}; {} legs against an unpolished Clarabel answer (within {:.2e}, its residual up to {:.2e} N m); reasons {:?}",
            t.compared, t.infeasible, t.clarabel_failed, t.certified, t.declined, t.worst_activation, t.worst_contact, t.clarabel_unpolished, t.worst_unpolished, t.worst_unpolished_residual, t.reasons
        );
        total += t.compared;
        assert!(t.certified > 9 * (t.certified + t.declined) / 10, "{task} {seat}: the fast path must answer most problems ({} of {})", t.certified, t.certified + t.declined);
    }
    assert!(total >= 4 * n * 9 / 10 || n < 5_000, "the sweep must mostly reach solutions ({total})");
}
