//! The service's success paths (profiles, substitution of stored data into predictions,
//! tuning runs, restart) with stand-ins for predict_value and tune_value, so they are
//! covered before the engine lands. Replies are checked against openapi.yaml.

#[path = "http_common/mod.rs"]
mod common;

use common::*;
use serde_json::{json, Value};

fn by_subject(id: i64, profile: Value) -> Value {
    let mut req = prediction_request();
    let o = req.as_object_mut().unwrap();
    o.remove("subject");
    o.remove("strength");
    o.insert("subject_id".into(), json!(id));
    o.insert("profile".into(), profile);
    req
}

#[tokio::test]
async fn profiles_version_up_and_predictions_use_the_stored_subject_and_profile() {
    let app = test_app_with(standin_engine());
    let r = app.call("POST", "/v1/subjects", Some(WRITE), Some(&subject_body().to_string())).await;
    let id = r.body["id"].as_i64().unwrap();
    let url = format!("/v1/subjects/{id}/sessions");
    let s1 = app.call("POST", &url, Some(WRITE), Some(&session_body("2026-01-31").to_string())).await.body["id"].as_i64().unwrap();
    let mut second = session_body("2026-01-01"); // back-dated, but stored last: the newest
    second["mvc_forces_N"]["knee_extension"] = json!(800.0);
    let s2 = app.call("POST", &url, Some(WRITE), Some(&second.to_string())).await.body["id"].as_i64().unwrap();
    assert!(s2 > s1);

    let t1 = app.call("POST", &format!("/v1/subjects/{id}/strength-tuning"), Some(WRITE), None).await;
    assert_eq!(t1.status, 201, "{}", t1.text);
    assert_eq!(t1.body["version"], 1);
    assert_eq!(t1.body["session_ids"], json!([s2]));
    assert_eq!(t1.body["basis_session_id"], s2);
    let f = 800.0 / 1000.0 + 12.0 / 100.0;
    assert_eq!(t1.body["group_factors"]["knee_flexors"], f);
    assert_eq!(t1.body["tuning"]["channels"][0]["channel"], "RF");
    assert_eq!(t1.headers.get("location").unwrap().to_str().unwrap(), format!("/v1/subjects/{id}/strength-profiles/1"));
    let t2 = app.call("POST", &format!("/v1/subjects/{id}/strength-tuning"), Some(WRITE), None).await;
    assert_eq!(t2.body["version"], 2);
    let hist = app.call("GET", &format!("/v1/subjects/{id}/strength-profiles"), Some(READ), None).await;
    let versions: Vec<i64> = hist.body["profiles"].as_array().unwrap().iter().map(|p| p["version"].as_i64().unwrap()).collect();
    assert_eq!(versions, vec![1, 2]);
    let page = app.call("GET", &format!("/v1/subjects/{id}/strength-profiles?limit=1"), Some(READ), None).await;
    assert_eq!(page.body["next_cursor"], "1");
    assert_eq!(app.call("GET", &format!("/v1/subjects/{id}/strength-profiles/current"), Some(READ), None).await.body, t2.body);
    assert_eq!(app.call("GET", &format!("/v1/subjects/{id}/strength-profiles/1"), Some(READ), None).await.body, t1.body);
    assert_eq!(app.call("GET", &format!("/v1/subjects/{id}/strength-profiles/3"), Some(READ), None).await.status, 404);

    // Prediction by subject: the stored anthropometry and the profile's factors.
    let p = app.call("POST", "/v1/predictions", Some(READ), Some(&by_subject(id, json!("current")).to_string())).await;
    assert_eq!(p.status, 200, "{}", p.text);
    assert_eq!(p.body["muscles"][0]["force_N"], 74.4 * f);
    assert_eq!(p.body["profile_used"], json!({"subject_id": id, "profile_id": t2.body["id"], "version": 2}));
    let p1 = app.call("POST", "/v1/predictions", Some(READ), Some(&by_subject(id, json!(1)).to_string())).await;
    assert_eq!(p1.body["profile_used"]["version"], 1);
    let r = app.call("POST", "/v1/predictions", Some(READ), Some(&by_subject(id, json!(7)).to_string())).await;
    assert_eq!(r.status, 422);
    assert_eq!(r.body["field"], "profile");
    // After an update, predictions use the new anthropometry.
    let mut upd = subject_body();
    upd["anthropometry"]["mass_kg"] = json!(80.0);
    app.call("PUT", &format!("/v1/subjects/{id}"), Some(WRITE), Some(&upd.to_string())).await;
    let p = app.call("POST", "/v1/predictions", Some(READ), Some(&by_subject(id, json!("current")).to_string())).await;
    assert_eq!(p.body["muscles"][0]["force_N"], 80.0 * f);

    // Batch: one result per request, in order; the bad ones fail alone.
    let reqs = json!({"requests": [prediction_request(), by_subject(id, json!("current")), {"task": "x"}, by_subject(999, json!("current"))]});
    let b = app.call("POST", "/v1/predictions:batch", Some(READ), Some(&reqs.to_string())).await;
    let st: Vec<u64> = b.body["results"].as_array().unwrap().iter().map(|r| r["status"].as_u64().unwrap()).collect();
    assert_eq!(st, vec![200, 200, 422, 422]);
    assert_eq!(b.body["results"][0]["body"]["muscles"][0]["force_N"], 74.4 * 0.6225);
    assert_eq!(b.body["results"][1]["body"], p.body);
    assert_eq!(b.body["results"][3]["body"]["field"], "subject_id");

    // Metrics saw the solves.
    let m = app.call("GET", "/metrics", Some(READ), None).await;
    assert!(m.text.contains("legforce_solve_seconds_count 5"), "{}", m.text);
}

#[tokio::test]
async fn a_tuning_run_tunes_exactly_the_subjects_with_newer_sessions() {
    let app = test_app_with(standin_engine());
    let mut ids = vec![];
    for _ in 0..3 {
        let id = app.call("POST", "/v1/subjects", Some(WRITE), Some(&subject_body().to_string())).await.body["id"].as_i64().unwrap();
        app.call("POST", &format!("/v1/subjects/{id}/sessions"), Some(WRITE), Some(&session_body("2026-01-31").to_string())).await;
        ids.push(id);
    }
    // Subject 0 is tuned by hand, so only subjects 1 and 2 are stale.
    app.call("POST", &format!("/v1/subjects/{}/strength-tuning", ids[0]), Some(WRITE), None).await;
    let run = app.call("POST", "/v1/tuning-runs", Some(ADMIN), None).await;
    assert_eq!(run.status, 202);
    assert_eq!(run.body["progress"]["total"], 2);
    let run_id = run.body["id"].as_i64().unwrap();
    let body = wait_run(&app, run_id).await;
    assert_eq!(body["status"], "succeeded", "{body}");
    assert_eq!(body["progress"], json!({"total": 2, "done": 2, "succeeded": 2, "failed": 0, "skipped": 0, "held": 0}));
    for s in body["subjects"].as_array().unwrap() {
        let cur = app.call("GET", &format!("/v1/subjects/{}/strength-profiles/current", s["subject_id"]), Some(READ), None).await;
        assert_eq!(cur.body["id"], s["profile_id"]);
        assert_eq!(cur.body["tuning_run_id"], run_id);
    }
    // A new session makes exactly that subject stale again.
    app.call("POST", &format!("/v1/subjects/{}/sessions", ids[0]), Some(WRITE), Some(&session_body("2026-03-01").to_string())).await;
    let run2 = app.call("POST", "/v1/tuning-runs", Some(ADMIN), None).await;
    assert_eq!(run2.body["subjects"], json!([{"subject_id": ids[0], "status": "pending", "profile_id": null, "error": null, "held_since": null}]));
    let body = wait_run(&app, run2.body["id"].as_i64().unwrap()).await;
    assert_eq!(body["status"], "succeeded");
    let hist = app.call("GET", &format!("/v1/subjects/{}/strength-profiles", ids[0]), Some(READ), None).await;
    assert_eq!(hist.body["profiles"].as_array().unwrap().len(), 2);
    let run3 = app.call("POST", "/v1/tuning-runs", Some(ADMIN), None).await;
    assert_eq!(run3.body["progress"]["total"], 0);
}

/// The stand-in tune_value with the real engine's mass rule, so one subject can fail.
fn mass_checking_engine() -> legforce::api::Engine {
    fn tune(model: &legforce::model::Model, input: &legforce::tuning::TuningRequest) -> Result<legforce::tuning::TuningReport, legforce::input::FieldError> {
        let m = input.anthropometry.mass_kg;
        if !(20.0..=300.0).contains(&m) {
            return Err(legforce::input::FieldError::new("anthropometry.mass_kg", format!("{m} kg is outside 20 to 300 kg")));
        }
        (standin_engine().tune)(model, input)
    }
    legforce::api::Engine { tune, ..standin_engine() }
}

/// A background run records a failure as a hold: the next run lists the subject as
/// "held" with the reason (and no new failure) until a PUT changes its data.
#[tokio::test]
async fn a_subject_that_failed_is_held_by_the_next_runs_until_it_is_edited() {
    let app = test_app_with(mass_checking_engine());
    let mut ids = vec![];
    for _ in 0..2 {
        let id = app.call("POST", "/v1/subjects", Some(WRITE), Some(&subject_body().to_string())).await.body["id"].as_i64().unwrap();
        app.call("POST", &format!("/v1/subjects/{id}/sessions"), Some(WRITE), Some(&session_body("2026-01-31").to_string())).await;
        ids.push(id);
    }
    // By SQL: the API refuses such a subject, an older version stored it.
    let c = rusqlite::Connection::open(&app.db).unwrap();
    c.execute("UPDATE subjects SET mass_kg = 10 WHERE id = ?1", [ids[0]]).unwrap();

    let first = wait_run(&app, start(&app).await["id"].as_i64().unwrap()).await;
    assert_eq!(first["status"], "failed", "{first}");
    assert_eq!(first["subjects"][0]["status"], "failed");
    let reason = first["subjects"][0]["error"].as_str().unwrap().to_string();
    assert!(reason.contains("anthropometry.mass_kg: 10 kg is outside 20 to 300 kg"), "{reason}");
    assert_eq!(first["subjects"][1]["status"], "succeeded");

    for _ in 0..2 {
        let started = start(&app).await;
        assert_eq!(started["subjects"].as_array().unwrap().len(), 1, "{started}");
        assert_eq!(started["subjects"][0]["subject_id"], ids[0]);
        assert_eq!(started["subjects"][0]["status"], "held");
        assert_eq!(started["subjects"][0]["error"], reason.as_str());
        let done = wait_run(&app, started["id"].as_i64().unwrap()).await;
        assert_eq!(done["status"], "succeeded", "{done}");
        assert_eq!(done["subjects"][0]["status"], "held");
    }
    assert_eq!(app.call("GET", &format!("/v1/subjects/{}/strength-profiles/current", ids[0]), Some(READ), None).await.status, 404);

    // A PUT (valid data again) voids the hold: the next run tunes the subject.
    assert_eq!(app.call("PUT", &format!("/v1/subjects/{}", ids[0]), Some(WRITE), Some(&subject_body().to_string())).await.status, 200);
    let started = start(&app).await;
    assert_eq!(started["subjects"][0]["status"], "pending", "{started}");
    let done = wait_run(&app, started["id"].as_i64().unwrap()).await;
    assert_eq!(done["subjects"][0]["status"], "succeeded", "{done}");
    assert_eq!(start(&app).await["subjects"], json!([]));
}

async fn start(app: &TestApp) -> Value {
    let r = app.call("POST", "/v1/tuning-runs", Some(ADMIN), None).await;
    assert_eq!(r.status, 202, "{}", r.text);
    r.body
}

async fn wait_run(app: &TestApp, id: i64) -> Value {
    for _ in 0..250 {
        let b = app.call("GET", &format!("/v1/tuning-runs/{id}"), Some(READ), None).await.body;
        if b["status"] != "running" {
            return b;
        }
        tokio::time::sleep(std::time::Duration::from_millis(20)).await;
    }
    panic!("run {id} still running");
}

/// The end-to-end flow of `tests/http_e2e.rs` with the stand-in engine: subject, two
/// sessions, tune, predict with profile current, restart, identical prediction.
#[test]
fn tune_predict_restart_gives_the_identical_prediction_over_real_http() {
    let dir = temp_dir("standin-e2e");
    let db = dir.join("e.db");
    let server = Server::start_engine(&db, legforce::api::Limits::default(), standin_engine());
    let addr = server.addr;
    let id = http(addr, "POST", "/v1/subjects", Some(WRITE), Some(&subject_body().to_string())).body["id"].as_i64().unwrap();
    for d in ["2026-01-31", "2026-02-14"] {
        assert_eq!(http(addr, "POST", &format!("/v1/subjects/{id}/sessions"), Some(WRITE), Some(&session_body(d).to_string())).status, 201);
    }
    let tune = http(addr, "POST", &format!("/v1/subjects/{id}/strength-tuning"), Some(WRITE), None);
    assert_eq!(tune.status, 201, "{}", tune.text);
    let p1 = http(addr, "POST", "/v1/predictions", Some(READ), Some(&by_subject(id, json!("current")).to_string()));
    assert_eq!(p1.status, 200);
    server.stop();
    let server = Server::start_engine(&db, legforce::api::Limits::default(), standin_engine());
    let addr = server.addr;
    assert_eq!(http(addr, "GET", &format!("/v1/subjects/{id}/strength-profiles/current"), Some(READ), None).body, tune.body);
    let p2 = http(addr, "POST", "/v1/predictions", Some(READ), Some(&by_subject(id, json!("current")).to_string()));
    assert_eq!(without_timings(p2.body), without_timings(p1.body));
    server.stop();
}
