//! openapi.yaml is generated from the code (utoipa) and committed; this fails when
//! the committed file differs, and checks that every documented operation is routed.
//! Regenerate: `UPDATE_OPENAPI=1 cargo test --test openapi` (or `legforce openapi > openapi.yaml`).

#[path = "http_common/mod.rs"]
mod common;

use common::*;

#[test]
fn committed_openapi_yaml_matches_the_code() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml");
    let generated = format!("{}\n", legforce::api::openapi::yaml().trim_end());
    if std::env::var_os("UPDATE_OPENAPI").is_some() {
        std::fs::write(path, &generated).unwrap();
    }
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(committed == generated, "openapi.yaml is out of date: run `UPDATE_OPENAPI=1 cargo test --test openapi` and commit it");
}

/// No documented operation falls through to the router's 404/405 (every one is implemented).
#[tokio::test]
async fn every_documented_operation_is_routed() {
    let app = test_app();
    let spec = spec();
    let mut n = 0;
    for (template, item) in spec["paths"].as_object().unwrap() {
        let path = template.replace("{subject_id}", "1").replace("{session_id}", "1").replace("{version}", "1").replace("{run_id}", "1").replace("{token_id}", "1");
        for method in ["get", "put", "post", "delete"] {
            if item.get(method).is_none() {
                continue;
            }
            n += 1;
            let body = matches!(method, "put" | "post").then_some("{}");
            let r = app.call(&method.to_uppercase(), &path, Some(ADMIN), body).await;
            assert_ne!(r.status, 405, "{method} {template}");
            if r.status == 404 {
                assert_ne!(r.body["detail"], "no such resource", "{method} {template} is not routed");
            }
        }
    }
    assert_eq!(n, 27);
}

#[test]
fn every_operation_documents_units_and_problems() {
    let spec = spec();
    for (template, item) in spec["paths"].as_object().unwrap() {
        for (method, op) in item.as_object().unwrap() {
            let responses = op["responses"].as_object().unwrap();
            assert!(responses.contains_key("500"), "{method} {template}");
            for (status, r) in responses {
                if status.starts_with('4') || status.starts_with('5') {
                    assert!(r["content"].get("application/problem+json").is_some(), "{method} {template} {status}");
                }
            }
            // Open routes say `security: []`; the others need a token and document 401 and 403.
            let secured = op.get("security").and_then(|s| s.as_array()).is_some_and(|a| !a.is_empty());
            if secured {
                assert!(responses.contains_key("401") && responses.contains_key("403"), "{method} {template}");
            }
        }
    }
    assert!(spec["info"]["description"].as_str().unwrap().contains("problem+json"));
}

#[test]
fn operation_ids_are_unique() {
    let mut ids = std::collections::BTreeSet::new();
    for item in spec()["paths"].as_object().unwrap().values() {
        for op in item.as_object().unwrap().values() {
            let id = op["operationId"].as_str().unwrap();
            assert!(ids.insert(id.to_string()), "duplicate operationId {id}");
        }
    }
}
