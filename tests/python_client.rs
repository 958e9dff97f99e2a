//! The generated Python client (clients/python) runs the README's flow against a live
//! server: create a subject, post a session (and replay it with its Idempotency-Key),
//! tune, predict with the current profile, batch. What the client returns must be what
//! the server answers to the same requests over plain HTTP.
//!
//! Needs a python with the client's dependencies: LEGFORCE_PYTHON (`.ci/run` sets it to
//! the venv `tools/python_client.sh` makes). Without it the test says so and passes,
//! except in CI (CI=true), where it fails unless `.ci/run` found no python3 and said
//! so by setting LEGFORCE_PYTHON_CLIENT=skip.

#[path = "http_common/mod.rs"]
mod common;

use common::*;
use serde_json::{json, Value};
use std::path::Path;
use std::process::Command;

fn python() -> Option<String> {
    if let Ok(p) = std::env::var("LEGFORCE_PYTHON") {
        return Some(p);
    }
    let why = "LEGFORCE_PYTHON is not set (a python with httpx and attrs: tools/python_client.sh makes one)";
    if std::env::var("CI").is_ok_and(|v| v == "true") && std::env::var("LEGFORCE_PYTHON_CLIENT").map_or(true, |v| v != "skip") {
        panic!("python client test cannot run in CI: {why}");
    }
    eprintln!("python client test skipped: {why}");
    None
}

fn close(a: &Value, b: &Value) -> bool {
    match (a.as_f64(), b.as_f64()) {
        (Some(x), Some(y)) => (x - y).abs() <= 1e-12 * x.abs().max(y.abs()).max(1.0),
        _ => a == b,
    }
}

fn muscles_match(client: &Value, server: &Value, what: &str) {
    let (c, s) = (client["muscles"].as_array().unwrap(), server["muscles"].as_array().unwrap());
    assert_eq!(c.len(), s.len(), "{what}: muscle count");
    assert_eq!(s.len(), 35, "{what}: one-foot braking solves the right leg, 35 muscles");
    for (m, n) in c.iter().zip(s) {
        assert_eq!((&m["name"], &m["side"]), (&n["name"], &n["side"]), "{what}");
        assert!(close(&m["force_N"], &n["force_N"]), "{what}: {} {}: client {} server {}", m["name"], m["side"], m["force_N"], n["force_N"]);
    }
    assert!(close(&client["max_activation"], &server["max_activation"]), "{what}: max_activation");
    assert_eq!(client["within_strength"], server["within_strength"], "{what}");
}

#[test]
fn the_readme_flow_runs_through_the_generated_python_client() {
    let Some(py) = python() else { return };
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = temp_dir("pyclient");
    let server = Server::start(&dir.join("client.db"));
    let request = prediction_request();
    std::fs::write(dir.join("session.json"), session_body("2026-03-01").to_string()).unwrap();
    std::fs::write(dir.join("request.json"), request.to_string()).unwrap();
    let out = Command::new(&py)
        .arg(root.join("clients/python/tests/readme_flow.py"))
        .args(["--base-url", &format!("http://{}", server.addr), "--write-token", WRITE, "--read-token", READ])
        .arg("--session")
        .arg(dir.join("session.json"))
        .arg("--request")
        .arg(dir.join("request.json"))
        .env("PYTHONPATH", root.join("clients/python"))
        .output()
        .unwrap_or_else(|e| panic!("cannot run {py}: {e}"));
    assert!(out.status.success(), "readme_flow.py failed: {}\n{}", String::from_utf8_lossy(&out.stderr), String::from_utf8_lossy(&out.stdout));
    let got: Value = serde_json::from_slice(&out.stdout).expect("readme_flow.py prints one JSON object");

    let id = got["subject_id"].as_i64().unwrap();
    assert_eq!((got["profile_version"].as_i64(), got["current_version"].as_i64()), (Some(1), Some(1)));
    // The session stored once, whatever the replay: the server lists one.
    let sessions = http(server.addr, "GET", &format!("/v1/subjects/{id}/sessions"), Some(READ), None);
    assert_eq!(sessions.body["sessions"].as_array().map(Vec::len), Some(1), "{}", sessions.text);
    assert_eq!(sessions.body["sessions"][0]["id"], got["session_id"]);
    // The profile the client read is the stored one.
    let current = http(server.addr, "GET", &format!("/v1/subjects/{id}/strength-profiles/current"), Some(READ), None);
    assert_eq!(current.status, 200);
    for (g, v) in current.body["group_factors"].as_object().unwrap() {
        assert!(close(v, &got["group_factors"][g]), "{g}: server {v}, client {}", got["group_factors"][g]);
    }
    // The same predictions over plain HTTP.
    let mut by_profile = request.clone();
    let o = by_profile.as_object_mut().unwrap();
    o.remove("subject");
    o.remove("strength");
    o.insert("subject_id".into(), json!(id));
    o.insert("profile".into(), json!("current"));
    let one = http(server.addr, "POST", "/v1/predictions", Some(READ), Some(&by_profile.to_string()));
    assert_eq!(one.status, 200, "{}", one.text);
    muscles_match(&got["prediction"], &one.body, "prediction by profile");
    assert_eq!(got["profile_used"]["subject_id"], json!(id));
    assert_eq!(got["profile_used"]["version"], json!(1));
    let inline = http(server.addr, "POST", "/v1/predictions", Some(READ), Some(&request.to_string()));
    muscles_match(&got["batch"][0], &one.body, "batch item 0 (by profile)");
    muscles_match(&got["batch"][1], &inline.body, "batch item 1 (inline)");
    server.stop();
}
