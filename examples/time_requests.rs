//! Times whole predictions of the requests in a file, in process: JSON text in, JSON
//! text out, as the CLI and the service do it. For comparisons run by other tools
//! (tools/opensim_speed.py), which need legforce's time on exactly their problems.
//!
//! `cargo run --release --example time_requests -- REQUESTS.json [ROUNDS] [ANSWERS.json]`
//!
//! REQUESTS.json is a JSON array of prediction requests. Prints one JSON object to
//! stdout: the wall time of each round over all requests (s), and each request's
//! median over the rounds (us). With ANSWERS.json, the first round's predictions are
//! written there (an array, in request order).

use legforce::model::Model;
use legforce::tasks::{predict, PredictionRequest};
use serde_json::{json, Value};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let Some(path) = args.get(1) else {
        eprintln!("usage: time_requests REQUESTS.json [ROUNDS] [ANSWERS.json]");
        std::process::exit(2);
    };
    let rounds: usize = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(1).max(1);
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| fail(&format!("{path}: {e}")));
    let requests: Vec<Value> = serde_json::from_str(&text).unwrap_or_else(|e| fail(&format!("{path}: not a JSON array of requests: {e}")));
    // Each request as the text a caller would send.
    let texts: Vec<String> = requests.iter().map(Value::to_string).collect();
    let model = Model::embedded();
    let mut per_request = vec![Vec::with_capacity(rounds); texts.len()];
    let mut round_s = Vec::with_capacity(rounds);
    let mut answers = Vec::new();
    for round in 0..rounds {
        let start = Instant::now();
        for (i, r) in texts.iter().enumerate() {
            let t = Instant::now();
            let req: PredictionRequest = legforce::input::parse_json(r).unwrap_or_else(|e| fail(&format!("request {i}: {e}")));
            let out = predict(&model, &req).unwrap_or_else(|e| fail(&format!("request {i}: {e}")));
            let answer = serde_json::to_string(&out).expect("a prediction serialises");
            per_request[i].push(t.elapsed().as_secs_f64() * 1e6);
            if round == 0 && args.len() > 3 {
                answers.push(answer);
            } else {
                std::hint::black_box(answer);
            }
        }
        round_s.push(start.elapsed().as_secs_f64());
    }
    if let Some(out) = args.get(3) {
        std::fs::write(out, format!("[{}]", answers.join(","))).unwrap_or_else(|e| fail(&format!("{out}: {e}")));
    }
    let median_us: Vec<f64> = per_request
        .into_iter()
        .map(|mut v| {
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        })
        .collect();
    println!("{}", json!({"requests": texts.len(), "rounds": rounds, "round_s": round_s, "median_us": median_us}));
}

fn fail(why: &str) -> ! {
    eprintln!("time_requests: {why}");
    std::process::exit(1);
}
