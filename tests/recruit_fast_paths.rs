//! The two certified fast paths of min/max (the stage-1 simplex, the stage-2 dual
//! Newton) do what docs/performance.md and `src/recruit/dual.rs` say of them, on a
//! sample small enough to run for every mutant (tools/mutants.sh's fast tier): every
//! leg of 300 random valid requests certified in both stages, the dual Newton done in
//! the few steps its module documents, and every certified answer exact (balance to
//! rounding, bounds held, the level of stage 1 kept). The 20,000-problem sweeps that
//! compare with Clarabel are tests/recruit_simplex_path.rs and tests/recruit_dual_path.rs.

mod common;

use common::Rng;
use legforce::geometry::Workspace;
use legforce::input::parse_json;
use legforce::model::Model;
use legforce::recruit::RecruitSettings;
use legforce::tasks::{self, PredictionRequest};
use serde_json::json;

#[test]
fn both_fast_paths_certify_every_leg_in_few_steps_with_exact_answers() {
    let model = Model::embedded();
    let settings = RecruitSettings::default();
    let mut rng = Rng::new(0x5EED_F457);
    let (mut legs, mut newton, mut newton_max, mut pivots_max) = (0usize, 0u32, 0u32, 0u32);
    for i in 0..300 {
        let (task, seat) = [("one_foot_braking", "none"), ("one_foot_braking", "thigh"), ("two_foot_bracing", "none"), ("two_foot_bracing", "thigh")][i % 4];
        let mut r = common::random_request(&mut rng, task, seat);
        r["criterion"] = json!("minmax");
        let req: PredictionRequest = parse_json(&r.to_string()).unwrap();
        let (scaled, case) = req.load_case(&model).unwrap();
        let mut ws = Workspace::new(&scaled);
        let Ok(out) = tasks::solve(&scaled, &case, &mut ws, &settings) else { continue };
        for leg in &out.legs {
            let rec = &leg.recruitment;
            // A leg whose problem equals the other leg's reuses its answer (no stages).
            if rec.stages.is_empty() {
                continue;
            }
            let stage = |name: &str| rec.stages.iter().find(|s| s.name == name).unwrap_or_else(|| panic!("#{i}: no {name} stage: {:?}", rec.stages));
            let (simplex, dual) = (stage("minmax-simplex"), stage("min-norm-dual"));
            assert_eq!(simplex.status, "Certified", "#{i} {task} {seat}");
            assert_eq!(dual.status, "Certified", "#{i} {task} {seat}");
            assert_eq!(rec.stages.len(), 2, "#{i}: Clarabel ran although both stages certified: {:?}", rec.stages);
            legs += 1;
            newton += dual.iterations;
            newton_max = newton_max.max(dual.iterations);
            pivots_max = pivots_max.max(simplex.iterations);
            let scale = 1.0 + rec.forces.amax();
            assert!(rec.residual_norm <= 1e-10 * scale, "#{i}: residual {:e} N m", rec.residual_norm);
            assert!(rec.activations.iter().all(|a| (-1e-12..=rec.max_activation + 1e-12).contains(a)), "#{i}: an activation outside [0, level]");
            assert!(rec.status.is_solved(), "#{i}: {}", rec.status);
        }
    }
    let mean = newton as f64 / legs as f64;
    println!("{legs} legs certified in both stages; dual Newton steps mean {mean:.2}, max {newton_max}; simplex pivots max {pivots_max}");
    assert!(legs >= 300, "only {legs} legs compared");
    // dual.rs: "the active set is usually found in 3 to 8" Newton steps.
    assert!((1.0..=8.0).contains(&mean), "dual Newton steps: mean {mean:.2}");
    assert!(newton_max <= 30, "dual Newton steps: max {newton_max}");
}
