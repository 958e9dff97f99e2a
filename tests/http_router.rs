//! The router without a socket (`tower::ServiceExt::oneshot`): auth, validation,
//! storage rules and error format. Every reply is also checked against openapi.yaml.

#[path = "http_common/mod.rs"]
mod common;

use common::*;
use legforce::store::Store;
use serde_json::{json, Value};

async fn create_subject(app: &TestApp) -> i64 {
    let r = app.call("POST", "/v1/subjects", Some(WRITE), Some(&subject_body().to_string())).await;
    assert_eq!(r.status, 201, "{}", r.text);
    r.body["id"].as_i64().unwrap()
}

#[tokio::test]
async fn open_endpoints_need_no_token() {
    let app = test_app();
    assert_eq!(app.call("GET", "/healthz", None, None).await.status, 200);
    assert_eq!(app.call("GET", "/readyz", None, None).await.status, 200);
    let m = app.call("GET", "/v1/model", None, None).await;
    assert_eq!(m.status, 200);
    let muscles = m.body["muscles"].as_array().unwrap();
    assert_eq!(muscles.len(), 35);
    assert_eq!(muscles[0]["name"], "Soleus");
    assert!(muscles.iter().all(|x| !x["name"].as_str().unwrap().ends_with("_r")));
    assert_eq!(m.body["coordinates"].as_array().unwrap().len(), 6);
    assert!(m.body["conventions"]["units"].is_string());
}

#[tokio::test]
async fn no_or_unknown_token_is_401_and_weak_scope_is_403_before_the_body_is_read() {
    let app = test_app();
    let body = subject_body().to_string();
    let r = app.call("POST", "/v1/subjects", None, Some(&body)).await;
    assert_eq!(r.status, 401);
    assert!(is_problem(&r));
    assert_eq!(r.headers.get("www-authenticate").unwrap(), "Bearer");
    assert_eq!(app.call("GET", "/v1/subjects", Some("lf_not_a_token"), None).await.status, 401);
    assert_eq!(app.call("GET", "/metrics", None, None).await.status, 401);
    // A read token cannot write, even with a body that would be refused anyway.
    let r = app.call("POST", "/v1/subjects", Some(READ), Some("{not json")).await;
    assert_eq!(r.status, 403, "{}", r.text);
    assert!(is_problem(&r));
    assert_eq!(app.call("POST", "/v1/subjects", Some(READ), Some(&body)).await.status, 403);
    // write cannot start a tuning run (admin); admin can do everything below it.
    assert_eq!(app.call("POST", "/v1/tuning-runs", Some(WRITE), None).await.status, 403);
    assert_eq!(app.call("POST", "/v1/subjects", Some(ADMIN), Some(&body)).await.status, 201);
    assert_eq!(app.call("GET", "/v1/subjects", Some(READ), None).await.status, 200);
    // Not a bearer scheme.
    let r = app.call_with("GET", "/v1/subjects", None, None, &[("authorization", "Basic dXNlcjpwYXNz")]).await;
    assert_eq!(r.status, 401);
    assert_eq!(app.store.count_subjects().unwrap(), 1);
}

#[tokio::test]
async fn subject_crud_and_cursor_pagination() {
    let app = test_app();
    let id = create_subject(&app).await;
    let r = app.call("GET", &format!("/v1/subjects/{id}"), Some(READ), None).await;
    assert_eq!(r.body["anthropometry"]["femur_cm"], 42.8);
    let mut upd = subject_body();
    upd["anthropometry"]["mass_kg"] = json!(80.0);
    let r = app.call("PUT", &format!("/v1/subjects/{id}"), Some(WRITE), Some(&upd.to_string())).await;
    assert_eq!(r.status, 200);
    assert_eq!(r.body["anthropometry"]["mass_kg"], 80.0);
    for _ in 0..4 {
        create_subject(&app).await;
    }
    let p1 = app.call("GET", "/v1/subjects?limit=2", Some(READ), None).await;
    assert_eq!(p1.body["subjects"].as_array().unwrap().len(), 2);
    let c = p1.body["next_cursor"].as_str().unwrap().to_string();
    let p2 = app.call("GET", &format!("/v1/subjects?limit=2&cursor={c}"), Some(READ), None).await;
    let c2 = p2.body["next_cursor"].as_str().unwrap().to_string();
    let p3 = app.call("GET", &format!("/v1/subjects?limit=2&cursor={c2}"), Some(READ), None).await;
    assert_eq!(p3.body["subjects"].as_array().unwrap().len(), 1);
    assert!(p3.body["next_cursor"].is_null());
    let all = app.call("GET", "/v1/subjects", Some(READ), None).await;
    assert_eq!(all.body["subjects"].as_array().unwrap().len(), 5);
    assert!(all.body["next_cursor"].is_null());
    assert_eq!(app.call("GET", "/v1/subjects?limit=0", Some(READ), None).await.status, 422);
    assert_eq!(app.call("GET", "/v1/subjects?cursor=abc", Some(READ), None).await.status, 422);
    assert_eq!(app.call("DELETE", &format!("/v1/subjects/{id}"), Some(WRITE), None).await.status, 204);
    assert_eq!(app.call("GET", &format!("/v1/subjects/{id}"), Some(READ), None).await.status, 404);
    assert_eq!(app.call("DELETE", &format!("/v1/subjects/{id}"), Some(WRITE), None).await.status, 404);
}

/// One bad thing per case: 4xx problem+json naming the field, never 5xx, nothing stored.
#[tokio::test]
async fn bad_subject_input_is_refused_naming_the_field_and_stores_nothing() {
    let app = test_app();
    let good = subject_body();
    let with = |path: &[&str], v: Value| {
        let mut b = good.clone();
        let mut at = &mut b;
        for p in &path[..path.len() - 1] {
            at = &mut at[*p];
        }
        at[path[path.len() - 1]] = v;
        b.to_string()
    };
    let without = |key: &str| {
        let mut b = good.clone();
        b["anthropometry"].as_object_mut().unwrap().remove(key);
        b.to_string()
    };
    let cases: Vec<(String, u16, Option<&str>)> = vec![
        ("{not json".into(), 400, None),
        ("".into(), 400, None),
        ("[1,2]".into(), 422, Some("(body)")),
        (r#"{"anthropometry":{"mass_kg":1e309,"stature_cm":178,"hip_to_hip_cm":16.7,"femur_cm":42,"leg_cm":41}}"#.into(), 400, None),
        (with(&["anthropometry", "mass_kg"], json!("NaN")), 422, Some("anthropometry.mass_kg")),
        (with(&["anthropometry", "mass_kg"], json!("Infinity")), 422, Some("anthropometry.mass_kg")),
        (with(&["anthropometry", "stature_cm"], json!("178")), 422, Some("anthropometry.stature_cm")),
        (with(&["anthropometry", "mass_kg"], json!(-3.0)), 422, Some("anthropometry.mass_kg")),
        (with(&["anthropometry", "mass_kg"], json!(0)), 422, Some("anthropometry.mass_kg")),
        // The rule predictions and tuning apply (mass 20 to 300 kg, stature 100 to 250 cm):
        // a subject stored outside it would break every later tuning run.
        (with(&["anthropometry", "mass_kg"], json!(10.0)), 422, Some("anthropometry.mass_kg")),
        (with(&["anthropometry", "mass_kg"], json!(1e308)), 422, Some("anthropometry.mass_kg")),
        (with(&["anthropometry", "mass_kg"], json!(5e-324)), 422, Some("anthropometry.mass_kg")),
        (with(&["anthropometry", "stature_cm"], json!(60.0)), 422, Some("anthropometry.stature_cm")),
        (with(&["anthropometry", "femur_cm"], json!(100.0)), 422, Some("anthropometry.femur_cm")),
        (with(&["anthropometry", "hip_to_hip_cm"], json!(5.0)), 422, Some("anthropometry.hip_to_hip_cm")),
        (with(&["anthropometry", "leg_cm"], json!(null)), 422, Some("anthropometry.leg_cm")),
        (with(&["name"], json!(12)), 422, Some("name")),
        (with(&["extra"], json!(1)), 422, Some("extra")),
        (with(&["anthropometry", "knee_cm"], json!(1)), 422, Some("anthropometry.knee_cm")),
        (without("leg_cm"), 422, Some("anthropometry.leg_cm")),
        (r#"{"name":"x"}"#.into(), 422, Some("anthropometry")),
    ];
    for (body, status, field) in cases {
        let r = app.call("POST", "/v1/subjects", Some(WRITE), Some(&body)).await;
        assert_eq!(r.status.as_u16(), status, "{body} -> {}", r.text);
        assert!(is_problem(&r), "{body} -> {}", r.text);
        if let Some(f) = field {
            assert_eq!(r.body["field"], f, "{body} -> {}", r.text);
            assert_eq!(r.body["errors"][0]["field"], f);
        }
    }
    // Wrong content type, and an oversize body (2 MiB + 1).
    let r = app.call_with("POST", "/v1/subjects", Some(WRITE), None, &[("content-type", "text/plain")]).await;
    assert_eq!(r.status, 415);
    assert!(is_problem(&r));
    let big = format!("{{\"name\":\"{}\"}}", "x".repeat(2 * 1024 * 1024));
    let r = app.call("POST", "/v1/subjects", Some(WRITE), Some(&big)).await;
    assert_eq!(r.status, 413, "{}", &r.text[..r.text.len().min(300)]);
    assert!(is_problem(&r));
    // Unknown subject.
    let r = app.call("PUT", "/v1/subjects/999", Some(WRITE), Some(&good.to_string())).await;
    assert_eq!(r.status, 404);
    assert!(is_problem(&r));
    assert_eq!(app.call("GET", "/v1/subjects/abc", Some(READ), None).await.status, 404);
    assert_eq!(app.store.count_subjects().unwrap(), 0);
    // A replacement obeys the same rule.
    let id = create_subject(&app).await;
    let r = app.call("PUT", &format!("/v1/subjects/{id}"), Some(WRITE), Some(&with(&["anthropometry", "mass_kg"], json!(10.0)))).await;
    assert_eq!((r.status.as_u16(), r.body["field"].as_str()), (422, Some("anthropometry.mass_kg")), "{}", r.text);
    assert_eq!(app.call("GET", &format!("/v1/subjects/{id}"), Some(READ), None).await.body["anthropometry"]["mass_kg"], 74.4);
}

#[tokio::test]
async fn bad_session_input_names_the_field_and_stores_nothing() {
    let app = test_app();
    let id = create_subject(&app).await;
    let url = format!("/v1/subjects/{id}/sessions");
    let edit = |f: &dyn Fn(&mut Value)| {
        let mut b = session_body("2026-01-31");
        f(&mut b);
        b.to_string()
    };
    let cases: Vec<(String, &str)> = vec![
        (edit(&|b| b["session_date"] = json!("2026-02-30")), "session_date"),
        (edit(&|b| b["mvc_forces_N"]["knee_flexion"] = json!(-1)), "mvc_forces_N.knee_flexion"),
        (edit(&|b| b["mvc_forces_N"]["knee_flexion"] = json!("Infinity")), "mvc_forces_N.knee_flexion"),
        (edit(&|b| {
            b["mvc_forces_N"].as_object_mut().unwrap().remove("hip_adduction");
        }), "mvc_forces_N.hip_adduction"),
        (edit(&|b| b["trials"][0]["test"] = json!("one_foot_braking_max_100")), "trials[0].test"),
        (edit(&|b| b["trials"][1]["test"] = b["trials"][0]["test"].clone()), "trials[1].test"),
        (edit(&|b| b["trials"][2]["pedal"]["force_x_N"] = json!("NaN")), "trials[2].pedal.force_x_N"),
        (edit(&|b| b["trials"][2]["pedal"]["force_y_N"] = json!(-347.6)), "trials[2].pedal.force_y_N"),
        (edit(&|b| b["trials"][2]["posture"]["convention"] = json!("opensim")), "trials[2].posture.convention"),
        (edit(&|b| b["trials"][0]["posture"]["knee"] = json!(720)), "trials[0].posture.knee"),
        (edit(&|b| b["trials"] = json!([])), "trials"),
        (edit(&|b| b["emg"]["one_foot_braking_max_120"]["XX"] = json!(0.5)), "emg.one_foot_braking_max_120.XX"),
        (edit(&|b| b["emg"]["one_foot_braking_max_120"]["RF"] = json!(1.5)), "emg.one_foot_braking_max_120.RF"),
        (edit(&|b| b["emg_max"]["RF"]["activation"] = json!(0)), "emg_max.RF.activation"),
        (edit(&|b| b["emg_max"]["RF"]["test"] = json!("sprinting")), "emg_max.RF.test"),
        (edit(&|b| {
            b.as_object_mut().unwrap().remove("emg_max");
        }), "emg_max"),
        (edit(&|b| b["emg_max"]["GMAX"]["extra"] = json!(1)), "emg_max.GMAX.extra"),
    ];
    for (body, field) in cases {
        let r = app.call("POST", &url, Some(WRITE), Some(&body)).await;
        assert_eq!(r.status, 422, "{field}: {}", r.text);
        assert!(is_problem(&r));
        assert_eq!(r.body["field"], field, "{}", r.text);
    }
    let r = app.call("POST", "/v1/subjects/999/sessions", Some(WRITE), Some(&session_body("2026-01-31").to_string())).await;
    assert_eq!(r.status, 404);
    assert!(app.store.list_sessions(id, 0, 10).unwrap().is_empty());
}

#[tokio::test]
async fn sessions_are_immutable_and_idempotency_keys_make_retries_safe() {
    let app = test_app();
    let id = create_subject(&app).await;
    let url = format!("/v1/subjects/{id}/sessions");
    let body = session_body("2026-01-31").to_string();
    let a = app.call_with("POST", &url, Some(WRITE), Some(&body), &[("idempotency-key", "abc-1")]).await;
    assert_eq!(a.status, 201, "{}", a.text);
    let b = app.call_with("POST", &url, Some(WRITE), Some(&body), &[("idempotency-key", "abc-1")]).await;
    assert_eq!(b.status, 201);
    assert_eq!(a.body, b.body);
    assert_eq!(b.headers.get("idempotent-replayed").unwrap(), "true");
    let other = session_body("2026-02-01").to_string();
    let c = app.call_with("POST", &url, Some(WRITE), Some(&other), &[("idempotency-key", "abc-1")]).await;
    assert_eq!(c.status, 422);
    assert_eq!(c.body["field"], "Idempotency-Key");
    assert_eq!(app.store.list_sessions(id, 0, 10).unwrap().len(), 1);
    // Without a key every POST stores.
    assert_eq!(app.call("POST", &url, Some(WRITE), Some(&other)).await.status, 201);
    let list = app.call("GET", &url, Some(READ), None).await;
    assert_eq!(list.body["sessions"].as_array().unwrap().len(), 2);
    let sid = a.body["id"].as_i64().unwrap();
    let one = app.call("GET", &format!("{url}/{sid}"), Some(READ), None).await;
    assert_eq!(one.body, a.body);
    assert_eq!(one.body["trials"].as_array().unwrap().len(), 12);
    assert_eq!(app.call("PUT", &format!("{url}/{sid}"), Some(WRITE), Some(&body)).await.status, 405);
    assert_eq!(app.call("DELETE", &format!("{url}/{sid}"), Some(WRITE), None).await.status, 405);
    assert_eq!(app.call("GET", &format!("{url}/999"), Some(READ), None).await.status, 404);
}

#[tokio::test]
async fn strength_endpoints_before_any_profile() {
    let app = test_app();
    let id = create_subject(&app).await;
    // No session yet: 409.
    let r = app.call("POST", &format!("/v1/subjects/{id}/strength-tuning"), Some(WRITE), None).await;
    assert_eq!(r.status, 409, "{}", r.text);
    assert!(is_problem(&r));
    let r = app.call("GET", &format!("/v1/subjects/{id}/strength-profiles/current"), Some(READ), None).await;
    assert_eq!(r.status, 404);
    let r = app.call("GET", &format!("/v1/subjects/{id}/strength-profiles"), Some(READ), None).await;
    assert_eq!(r.body, json!({"profiles": [], "next_cursor": null}));
    // Prediction by subject without a profile: 422 naming `profile`.
    let mut req = prediction_request();
    let o = req.as_object_mut().unwrap();
    o.remove("subject");
    o.remove("strength");
    o.insert("subject_id".into(), json!(id));
    o.insert("profile".into(), json!("current"));
    let r = app.call("POST", "/v1/predictions", Some(READ), Some(&req.to_string())).await;
    assert_eq!(r.status, 422);
    assert_eq!(r.body["field"], "profile");
    req["subject_id"] = json!(999);
    let r = app.call("POST", "/v1/predictions", Some(READ), Some(&req.to_string())).await;
    assert_eq!(r.status, 422);
    assert_eq!(r.body["field"], "subject_id");
    req["subject"] = prediction_request()["subject"].clone();
    let r = app.call("POST", "/v1/predictions", Some(READ), Some(&req.to_string())).await;
    assert_eq!(r.body["field"], "subject");
}

#[tokio::test]
async fn batch_answers_one_result_per_request_in_order_and_a_bad_item_fails_only_itself() {
    let app = test_app();
    let good = prediction_request();
    let reqs = json!({"requests": [good, {"subject_id": "x", "profile": "current"}, 5, good]});
    let r = app.call("POST", "/v1/predictions:batch", Some(READ), Some(&reqs.to_string())).await;
    assert_eq!(r.status, 200, "{}", r.text);
    let res = r.body["results"].as_array().unwrap();
    assert_eq!(res.len(), 4);
    assert_eq!(res[1]["status"], 422);
    // Neither a task request nor a load case: the error names the shape's key.
    assert_eq!(res[1]["body"]["field"], "task");
    assert_eq!(res[2]["status"], 422);
    assert_eq!(res[2]["body"]["field"], "(body)");
    // Items 0 and 3 are the same valid request: answered, the same.
    assert_eq!(res[0]["status"], 200, "{}", res[0]);
    assert_eq!(res[0]["body"]["muscles"], res[3]["body"]["muscles"]);
    let too_many = json!({"requests": vec![json!({}); 1001]});
    let r = app.call("POST", "/v1/predictions:batch", Some(READ), Some(&too_many.to_string())).await;
    assert_eq!(r.status, 422);
    assert_eq!(r.body["field"], "requests");
    let r = app.call("POST", "/v1/predictions:batch", Some(READ), Some(r#"{"reqs":[]}"#)).await;
    assert_eq!(r.body["field"], "reqs");
}

#[tokio::test]
async fn batch_fields_answer_only_the_parts_named_with_the_whole_answers_values() {
    let app = test_app();
    let good = prediction_request();
    let whole = app.call("POST", "/v1/predictions", Some(READ), Some(&good.to_string())).await;
    assert_eq!(whole.status, 200, "{}", whole.text);
    let fields = ["max_activation", "muscles.force_N", "muscles.activation", "muscles.name", "joint_reactions_N"];
    let reqs = json!({"requests": [good, {"task": 1}], "fields": fields});
    let r = app.call("POST", "/v1/predictions:batch", Some(READ), Some(&reqs.to_string())).await;
    assert_eq!(r.status, 200, "{}", r.text);
    let item = &r.body["results"][0];
    assert_eq!(item["status"], 200);
    let body = item["body"].as_object().unwrap();
    let mut keys: Vec<&str> = body.keys().map(String::as_str).collect();
    keys.sort();
    let mut want = fields.to_vec();
    want.sort();
    assert_eq!(keys, want, "exactly the parts named");
    assert_eq!(body["max_activation"], whole.body["max_activation"]);
    assert_eq!(body["joint_reactions_N"], whole.body["joint_reactions_N"]);
    let muscles = whole.body["muscles"].as_array().unwrap();
    for (column, key) in [("muscles.force_N", "force_N"), ("muscles.activation", "activation"), ("muscles.name", "name")] {
        let col = body[column].as_array().unwrap();
        assert_eq!(col.len(), muscles.len(), "{column}: one per muscle");
        assert!(col.iter().zip(muscles).all(|(c, m)| *c == m[key]), "{column} in the muscles' order");
    }
    // A bad item is still its own problem, not a selection.
    assert_eq!(r.body["results"][1]["status"], 422);
    assert_eq!(r.body["results"][1]["body"]["field"], "task");

    // The single route's ?fields= gives the same selection.
    let one = app.call("POST", "/v1/predictions?fields=max_activation,muscles.force_N", Some(READ), Some(&good.to_string())).await;
    assert_eq!(one.status, 200, "{}", one.text);
    assert_eq!(one.body.as_object().unwrap().len(), 2);
    assert_eq!((&one.body["max_activation"], &one.body["muscles.force_N"]), (&body["max_activation"], &body["muscles.force_N"]));
    for bad in ["", "muscles.force", "max_activation,,solver"] {
        let r = app.call("POST", &format!("/v1/predictions?fields={bad}"), Some(READ), Some(&good.to_string())).await;
        assert_eq!(r.status, 422, "{bad:?}: {}", r.text);
        assert_eq!(r.body["field"], "fields", "{bad:?}: {}", r.text);
    }
    for (fields, field) in [(json!([]), "fields"), (json!(["muscles.force"]), "fields[0]"), (json!("max_activation"), "fields")] {
        let r = app.call("POST", "/v1/predictions:batch", Some(READ), Some(&json!({"requests": [good], "fields": fields}).to_string())).await;
        assert_eq!(r.status, 422, "{fields}: {}", r.text);
        assert_eq!(r.body["field"], field, "{fields}: {}", r.text);
    }
}

#[tokio::test]
async fn tuning_runs_start_and_report_per_subject_outcomes() {
    let app = test_app();
    let id = create_subject(&app).await;
    app.call("POST", &format!("/v1/subjects/{id}/sessions"), Some(WRITE), Some(&session_body("2026-01-31").to_string())).await;
    let r = app.call("POST", "/v1/tuning-runs", Some(ADMIN), None).await;
    assert_eq!(r.status, 202, "{}", r.text);
    let run = r.body["id"].as_i64().unwrap();
    assert_eq!(r.headers.get("location").unwrap().to_str().unwrap(), format!("/v1/tuning-runs/{run}"));
    let mut body = Value::Null;
    for _ in 0..200 {
        body = app.call("GET", &format!("/v1/tuning-runs/{run}"), Some(READ), None).await.body;
        if body["status"] != "running" {
            break;
        }
        tokio::time::sleep(std::time::Duration::from_millis(20)).await;
    }
    assert_ne!(body["status"], "running", "{body}");
    assert_eq!(body["progress"]["total"], 1);
    assert_eq!(body["progress"]["done"], 1);
    assert_eq!(body["subjects"][0]["subject_id"], id);
    // With the engine: succeeded and a profile; before it: failed with tune_value's reason.
    let s = body["subjects"][0]["status"].as_str().unwrap();
    assert!(s == "succeeded" || s == "failed", "{body}");
    assert_eq!(app.call("GET", "/v1/tuning-runs/999", Some(READ), None).await.status, 404);
}

#[tokio::test]
async fn unknown_routes_and_methods_are_problems_and_metrics_count_requests() {
    let app = test_app();
    let r = app.call("GET", "/v2/nothing", Some(READ), None).await;
    assert_eq!(r.status, 404);
    assert!(is_problem(&r));
    let r = app.call("DELETE", "/v1/model", None, None).await;
    assert_eq!(r.status, 405);
    assert!(is_problem(&r));
    app.call("GET", "/v1/subjects/7", Some(READ), None).await;
    let m = app.call("GET", "/metrics", Some(READ), None).await;
    assert_eq!(m.status, 200);
    assert!(m.content_type.starts_with("text/plain"));
    assert!(m.text.contains(r#"legforce_http_requests_total{method="GET",route="/v1/subjects/{subject_id}",status="404"} 1"#), "{}", m.text);
    assert!(m.text.contains("legforce_http_request_duration_seconds_bucket{method=\"GET\",route=\"/v1/subjects/{subject_id}\",le=\"+Inf\"} 1"));
    assert!(m.text.contains("# TYPE legforce_solve_seconds histogram"));
}

#[tokio::test]
async fn inline_tuning_and_prediction_errors_are_problems_not_5xx() {
    let app = test_app();
    let input = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/subjects/subject01.json")).unwrap();
    let r = app.call("POST", "/v1/strength-tuning", Some(READ), Some(&input)).await;
    assert_eq!(r.status, 200, "{}", r.text);
    assert!(r.body["group_factors"]["knee_flexors"].is_number());
    for bad in [r#"{"task": 3}"#, r#"{}"#, "[]"] {
        let r = app.call("POST", "/v1/predictions", Some(READ), Some(bad)).await;
        assert!(r.status.is_client_error(), "{bad}: {}", r.text);
        assert!(is_problem(&r));
    }
}


/// The series of `legforce_http_requests_total` in a metrics text.
fn request_series(text: &str) -> Vec<&str> {
    text.lines().filter(|l| l.starts_with("legforce_http_requests_total{")).collect()
}

/// Issue 11, finding 3: every distinct method token used to become a label (220,000
/// invented methods: +120 MB, a 369 MB /metrics). Invented methods count as `other`.
#[tokio::test]
async fn invented_methods_do_not_grow_the_metric_label_set() {
    let app = test_app();
    for i in 0..300 {
        let m = format!("INVENTED{i}");
        let r = app.call(&m, "/healthz", None, None).await;
        assert_eq!(r.status, 405);
        app.call(&m, &format!("/no/such/{i}"), None, None).await;
    }
    app.call("GET", "/healthz", None, None).await;
    let m = app.call("GET", "/metrics", Some(READ), None).await;
    assert!(!m.text.contains("INVENTED"), "an invented method became a label");
    let series = request_series(&m.text);
    assert!(series.len() <= 3, "{series:#?}");
    assert!(m.text.contains(r#"legforce_http_requests_total{method="other",route="/healthz",status="405"} 300"#), "{}", m.text);
    assert!(m.text.contains(r#"legforce_http_requests_total{method="other",route="(unmatched)",status="404"} 300"#), "{}", m.text);
    let histograms = m.text.lines().filter(|l| l.starts_with("legforce_http_request_duration_seconds_count{")).count();
    assert!(histograms <= 3, "{}", m.text);
}

/// Routes are labelled by their template (or `(unmatched)`), never by the raw path, so
/// neither ids nor invented paths add series. (A guard: this already held before issue 11.)
#[tokio::test]
async fn raw_paths_do_not_become_route_labels() {
    let app = test_app();
    for i in 1..=100 {
        app.call("GET", &format!("/v1/subjects/{i}"), Some(READ), None).await;
        app.call("GET", &format!("/v1/made-up-{i}/x"), Some(READ), None).await;
    }
    let m = app.call("GET", "/metrics", Some(READ), None).await;
    let series = request_series(&m.text);
    assert_eq!(
        series,
        vec![
            r#"legforce_http_requests_total{method="GET",route="(unmatched)",status="404"} 100"#,
            r#"legforce_http_requests_total{method="GET",route="/v1/subjects/{subject_id}",status="404"} 100"#,
        ],
        "{}",
        m.text
    );
    assert!(!m.text.contains("made-up"));
}

/// The figures besides the request counters: in-flight requests, connections, the CPU
/// pool's queue, build information and process figures from /proc.
#[tokio::test]
async fn metrics_report_gauges_build_info_and_process_figures() {
    let app = test_app();
    let m = app.call("GET", "/metrics", Some(READ), None).await;
    // The scrape itself is in flight.
    assert!(m.text.contains("\nlegforce_http_requests_in_flight 1\n"), "{}", m.text);
    for name in ["legforce_cpu_pool_queue_length 0", "legforce_cpu_pool_busy 0", "legforce_http_connections_open 0"] {
        assert!(m.text.contains(&format!("\n{name}\n")), "{name}: {}", m.text);
    }
    assert!(m.text.contains(&format!("legforce_build_info{{version=\"{}\"}} 1", env!("CARGO_PKG_VERSION"))));
    #[cfg(target_os = "linux")]
    for name in ["process_resident_memory_bytes", "process_cpu_seconds_total", "process_open_fds", "process_max_fds"] {
        let v: f64 = m.text.lines().find_map(|l| l.strip_prefix(&format!("{name} "))).unwrap_or_else(|| panic!("{name} missing")).parse().unwrap();
        assert!(v > 0.0, "{name} = {v}");
    }
}

/// Token lifecycle over HTTP (issue 11, finding 9): an admin creates, lists and revokes;
/// the revoked token is refused on its very next request; the list never shows a secret.
#[tokio::test]
async fn a_revoked_token_gets_401_on_its_next_request() {
    let app = test_app();
    let body = serde_json::json!({"scope": "read", "label": "ci", "expires_in": "30d"}).to_string();
    assert_eq!(app.call("POST", "/v1/tokens", Some(WRITE), Some(&body)).await.status, 403);
    let c = app.call("POST", "/v1/tokens", Some(ADMIN), Some(&body)).await;
    assert_eq!(c.status, 201, "{}", c.text);
    let token = c.body["token"].as_str().unwrap().to_string();
    let id = c.body["id"].as_i64().unwrap();
    assert_eq!(c.headers["location"], format!("/v1/tokens/{id}"));
    assert!(c.body["expires_at"].as_str().unwrap() > c.body["created_at"].as_str().unwrap());
    assert_eq!(app.call("GET", "/v1/subjects", Some(&token), None).await.status, 200);
    let l = app.call("GET", "/v1/tokens", Some(ADMIN), None).await;
    assert_eq!(l.status, 200);
    assert!(!l.text.contains(&token) && !l.text.contains(&token[3..]), "the list shows a secret");
    assert!(!l.text.contains(&legforce::api::extract::token_hash(&token)), "the list shows a hash");
    let mine = l.body["tokens"].as_array().unwrap().iter().find(|t| t["id"] == id).unwrap().clone();
    assert_eq!((mine["scope"].as_str(), mine["label"].as_str()), (Some("read"), Some("ci")));
    assert!(mine["last_used_at"].is_string(), "use recorded: {mine}");
    assert!(mine["revoked_at"].is_null());

    assert_eq!(app.call("DELETE", &format!("/v1/tokens/{id}"), Some(ADMIN), None).await.status, 204);
    let r = app.call("GET", "/v1/subjects", Some(&token), None).await;
    assert_eq!(r.status, 401);
    assert!(r.body["detail"].as_str().unwrap().contains("revoked"), "{}", r.text);
    assert_eq!(app.call("DELETE", &format!("/v1/tokens/{id}"), Some(ADMIN), None).await.status, 204, "revoking twice is harmless");
    assert_eq!(app.call("DELETE", "/v1/tokens/9999", Some(ADMIN), None).await.status, 404);
    // Faults name the field.
    for (bad, field) in [(r#"{"scope":"root"}"#, "scope"), (r#"{"scope":"read","expires_in":"30x"}"#, "expires_in"), (r#"{"scope":"read","expires_in":"0d"}"#, "expires_in"), (r#"{"scope":"read","extra":1}"#, "extra")] {
        let r = app.call("POST", "/v1/tokens", Some(ADMIN), Some(bad)).await;
        assert_eq!((r.status.as_u16(), r.body["field"].as_str()), (422, Some(field)), "{bad}: {}", r.text);
    }
}

/// An expired token is 401; the last use is written at most once a minute.
#[tokio::test]
async fn an_expired_token_gets_401_and_last_use_is_written_at_most_once_a_minute() {
    let app = test_app();
    let raw = rusqlite::Connection::open(&app.db).unwrap();
    let last_used = |raw: &rusqlite::Connection| -> Option<String> {
        raw.query_row("SELECT last_used_at FROM tokens WHERE label = 'test' AND scope = 'read'", [], |r| r.get(0)).unwrap()
    };
    assert_eq!(app.call("GET", "/v1/subjects", Some(READ), None).await.status, 200);
    let first = last_used(&raw).expect("recorded on first use");
    std::thread::sleep(std::time::Duration::from_millis(5));
    assert_eq!(app.call("GET", "/v1/subjects", Some(READ), None).await.status, 200);
    assert_eq!(last_used(&raw).as_deref(), Some(first.as_str()), "written again within the minute");
    raw.execute("UPDATE tokens SET last_used_at = '2000-01-01T00:00:00.000Z' WHERE scope = 'read'", []).unwrap();
    assert_eq!(app.call("GET", "/v1/subjects", Some(READ), None).await.status, 200);
    assert!(last_used(&raw).unwrap() > first, "a use over a minute after the stored one is recorded");

    raw.execute("UPDATE tokens SET expires_at = '2000-01-01T00:00:00.000Z' WHERE scope = 'read'", []).unwrap();
    let r = app.call("GET", "/v1/subjects", Some(READ), None).await;
    assert_eq!(r.status, 401);
    assert!(r.body["detail"].as_str().unwrap().contains("expired"), "{}", r.text);
}
