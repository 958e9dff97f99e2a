//! Latency distribution of predictions over the study's 144 Appendix C trials
//! (each subject's own dimensions and Table 4-2 factors), every stage included.
//! `cargo run --release --example latency -- [ROUNDS]` prints p50/p90/p99 per task.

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
    for _ in 0..rounds {
        for (both, r) in &requests {
            let t = Instant::now();
            // As the CLI and the service do it: JSON text in, JSON text out.
            let req: PredictionRequest = legforce::input::parse_json(r).expect("the study's trials parse");
            let out = predict(&model, &req).expect("the study's trials solve");
            std::hint::black_box(serde_json::to_string(&out).unwrap());
            let us = t.elapsed().as_secs_f64() * 1e6;
            if *both { two.push(us) } else { one.push(us) }
        }
    }
    for (name, mut v) in [("one_foot_braking (1 leg)", one), ("two_foot_bracing (2 legs)", two)] {
        v.sort_by(|a, b| a.partial_cmp(b).unwrap());
        let p = |q: f64| v[((v.len() - 1) as f64 * q).round() as usize];
        println!("{name}: n = {}, p50 {:.0} us, p90 {:.0} us, p99 {:.0} us, max {:.0} us", v.len(), p(0.5), p(0.9), p(0.99), v[v.len() - 1]);
    }
}
