//! A prediction by `subject_id` with `session_id` and `trial`: the stored session's EMG
//! for that trial is used (the same answer as the values inline), the response says
//! which session and trial; a missing session or trial is a 422 naming the field.

#[path = "http_common/mod.rs"]
mod common;

use common::*;
use serde_json::{json, Value};

fn by_subject(id: i64, extra: Value) -> Value {
    let mut req = prediction_request();
    let o = req.as_object_mut().unwrap();
    o.remove("subject");
    o.remove("strength");
    o.insert("subject_id".into(), json!(id));
    o.insert("profile".into(), json!("current"));
    for (k, v) in extra.as_object().unwrap() {
        o.insert(k.clone(), v.clone());
    }
    req
}

#[tokio::test]
async fn a_stored_sessions_emg_is_used_by_trial() {
    let app = test_app();
    let r = app.call("POST", "/v1/subjects", Some(WRITE), Some(&subject_body().to_string())).await;
    assert_eq!(r.status, 201, "{}", r.text);
    let id = r.body["id"].as_i64().unwrap();
    let session = session_body("2026-01-31");
    let r = app.call("POST", &format!("/v1/subjects/{id}/sessions"), Some(WRITE), Some(&session.to_string())).await;
    assert_eq!(r.status, 201, "{}", r.text);
    let sid = r.body["id"].as_i64().unwrap();
    let t = app.call("POST", &format!("/v1/subjects/{id}/strength-tuning"), Some(WRITE), None).await;
    assert_eq!(t.status, 201, "{}", t.text);

    let trial = "one_foot_braking_max_120";
    let stored = session["emg"][trial].clone();
    assert!(stored.as_object().map_or(false, |o| o.len() == 12), "the study session has 12 channels for {trial}: {stored}");
    let req = by_subject(id, json!({"session_id": sid, "trial": trial, "emg_use": "antagonist_lower_bounds"}));
    let p = app.call("POST", "/v1/predictions", Some(READ), Some(&req.to_string())).await;
    assert_eq!(p.status, 200, "{}", p.text);
    assert_eq!(p.body["emg"]["session"], json!({"subject_id": id, "session_id": sid, "trial": trial}));
    assert_eq!(p.body["emg"]["emg_use"], "antagonist_lower_bounds");
    let channels = p.body["emg"]["legs"]["right"]["channels"].as_array().unwrap();
    assert_eq!(channels.len(), 12);
    for c in channels {
        assert_eq!(c["measured"], stored[c["channel"].as_str().unwrap()], "{c}");
    }
    // the same values inline give the same forces
    let inline = by_subject(id, json!({"emg": stored, "emg_use": "antagonist_lower_bounds"}));
    let q = app.call("POST", "/v1/predictions", Some(READ), Some(&inline.to_string())).await;
    assert_eq!(q.status, 200, "{}", q.text);
    let forces = |v: &Value| v["muscles"].as_array().unwrap().iter().map(|m| m["force_N"].as_f64().unwrap()).collect::<Vec<f64>>();
    assert_eq!(forces(&p.body), forces(&q.body));
    // the batch route takes the same fields
    let b = app.call("POST", "/v1/predictions:batch", Some(READ), Some(&json!({"requests": [req]}).to_string())).await;
    assert_eq!(b.status, 200, "{}", b.text);
    assert_eq!(b.body["results"][0]["status"], 200, "{}", b.text);
    assert_eq!(forces(&b.body["results"][0]["body"]), forces(&p.body));

    for (extra, field) in [
        (json!({"session_id": sid + 100, "trial": trial, "emg_use": "track"}), "session_id"),
        (json!({"session_id": sid, "trial": "two_foot_bracing_half_90x", "emg_use": "track"}), "trial"),
        (json!({"session_id": sid, "emg_use": "track"}), "trial"),
        (json!({"session_id": sid, "trial": trial}), "emg_use"),
    ] {
        let r = app.call("POST", "/v1/predictions", Some(READ), Some(&by_subject(id, extra.clone()).to_string())).await;
        assert_eq!(r.status, 422, "{extra}: {}", r.text);
        assert!(is_problem(&r));
        assert_eq!(r.body["field"], field, "{extra}: {}", r.text);
    }
}
