//! Latency distribution of predictions over the study's 144 Appendix C trials
//! (each subject's own dimensions and Table 4-2 factors), every stage included.
//! `cargo run --release --example latency -- [ROUNDS] [RANDOM]` prints p50/p90/p99 per
//! task, then the same over RANDOM (default 10,000) random one-foot braking problems
//! (fixed seed: the study's mean subject, postures and pedal loads drawn across the
//! study's ranges), with how often stage 1's certified simplex and stage 2's certified dual
//! path answered.

use legforce::model::Model;
use legforce::tasks::{predict, PredictionRequest};
use legforce::validation::predictions::condition_request;
use serde_json::Value;
use std::time::Instant;

fn main() {
    let rounds: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(5);
    let model = Model::embedded();
    let mut requests: Vec<(bool, String)> = Vec::new();
    for i in 1..=12 {
        let s: Value = serde_json::from_str(&std::fs::read_to_string(format!("subjects/subject{i:02}.json")).expect("run from the repository root")).unwrap();
        for c in s["conditions"].as_array().unwrap() {
            requests.push((c["task"] == "two_foot_bracing", condition_request(&s, c, &s["study"]["strength_factors"], "minmax").to_string()));
        }
    }
    let (mut one, mut two) = (Vec::new(), Vec::new());
    let (mut legs, mut level_certified) = (0, 0);
    for _ in 0..rounds {
        for (both, r) in &requests {
            let t = Instant::now();
            // As the CLI and the service do it: JSON text in, JSON text out.
            let req: PredictionRequest = legforce::input::parse_json(r).expect("the study's trials parse");
            let out = predict(&model, &req).expect("the study's trials solve");
            std::hint::black_box(serde_json::to_string(&out).unwrap());
            let us = t.elapsed().as_secs_f64() * 1e6;
            let (l, c) = level_stages(out.solver.stages.iter().map(|s| (s.name.as_str(), s.status.as_str())));
            (legs, level_certified) = (legs + l, level_certified + c);
            if *both { two.push(us) } else { one.push(us) }
        }
    }
    for (name, v) in [("one_foot_braking (1 leg)", one), ("two_foot_bracing (2 legs)", two)] {
        report(name, v);
    }
    println!("stage 1 answered by the certified simplex: {level_certified} of {legs} stage-1 solves");

    let count: usize = std::env::args().nth(2).and_then(|a| a.parse().ok()).unwrap_or(10_000);
    let mut rng = legforce::util::SplitMix64::new(0x5eed);
    let mut uniform = |lo: f64, hi: f64| rng.uniform(lo, hi);
    let (mut times, mut certified) = (Vec::new(), 0);
    let (mut legs, mut level_certified) = (0, 0);
    for _ in 0..count {
        let r = serde_json::json!({
            "subject": {"mass_kg": 74.4, "stature_cm": 178.4, "hip_to_hip_cm": 16.7, "femur_cm": 42.8, "leg_cm": 41.2},
            "strength": {"groups": {"knee_flexors": 0.6225, "knee_extensors": 0.561, "hip_abductors": 0.554, "hip_adductors": 0.593}},
            "task": "one_foot_braking",
            "posture": {"convention": "seed", "hip_flexion": uniform(110.0, 130.0), "hip_abduction": uniform(90.0, 98.0), "knee": uniform(95.0, 150.0), "ankle": uniform(80.0, 100.0)},
            "pedal": {"force_x_N": uniform(100.0, 700.0), "force_y_N": uniform(50.0, 400.0), "torque_z_Nm": uniform(0.0, 35.0)},
        })
        .to_string();
        let t = Instant::now();
        let req: PredictionRequest = legforce::input::parse_json(&r).expect("a random problem parses");
        let out = predict(&model, &req).expect("a random problem solves");
        std::hint::black_box(serde_json::to_string(&out).unwrap());
        times.push(t.elapsed().as_secs_f64() * 1e6);
        certified += out.solver.stages.iter().any(|s| s.name == "min-norm-dual" && s.status == "Certified") as usize;
        let (l, c) = level_stages(out.solver.stages.iter().map(|s| (s.name.as_str(), s.status.as_str())));
        (legs, level_certified) = (legs + l, level_certified + c);
    }
    report(&format!("{count} random one-foot braking problems"), times);
    println!("stage 2 answered by the certified dual path: {certified} of {count}");
    println!("stage 1 answered by the certified simplex: {level_certified} of {legs} stage-1 solves");
}

/// Stage-1 solves of a prediction (each starts with the simplex; a leg reusing the other
/// leg's answer has none) and how many of them the certified simplex answered.
fn level_stages<'a>(stages: impl Iterator<Item = (&'a str, &'a str)>) -> (usize, usize) {
    let simplex: Vec<&str> = stages.filter(|s| s.0 == "minmax-simplex").map(|s| s.1).collect();
    (simplex.len(), simplex.iter().filter(|&&s| s == "Certified").count())
}

fn report(name: &str, mut v: Vec<f64>) {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let p = |q: f64| v[((v.len() - 1) as f64 * q).round() as usize];
    println!("{name}: n = {}, p50 {:.0} us, p90 {:.0} us, p99 {:.0} us, max {:.0} us", v.len(), p(0.5), p(0.9), p(0.99), v[v.len() - 1]);
}
