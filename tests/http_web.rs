//! What browsers rely on, through the router without a socket: a request id on every
//! response (problems included), CORS only when configured, gzip when accepted.

#[path = "http_common/mod.rs"]
mod common;

use axum::body::Body;
use axum::http::{HeaderMap, Request, StatusCode};
use common::*;
use legforce::api::web::CorsOrigins;
use legforce::api::{AppState, Limits};
use std::io::Read;
use tower::ServiceExt;

fn app_with(cors: CorsOrigins) -> axum::Router {
    let dir = temp_dir("web");
    let store = store_with_tokens(&dir.join("t.db"));
    legforce::api::app(AppState::new(model(), store, Limits::default()).with_cors(cors))
}

/// One request, headers as given, the raw reply (no spec check: preflights and
/// compressed bodies are not JSON documents of an operation).
async fn raw(router: &axum::Router, method: &str, path: &str, headers: &[(&str, &str)], body: Option<&str>) -> (StatusCode, HeaderMap, Vec<u8>) {
    let mut b = Request::builder().method(method).uri(path);
    for (k, v) in headers {
        b = b.header(*k, *v);
    }
    let req = b.body(body.map_or_else(Body::empty, |s| Body::from(s.to_string()))).unwrap();
    let resp = router.clone().oneshot(req).await.unwrap();
    let (parts, body) = resp.into_parts();
    let bytes = http_body_util::BodyExt::collect(body).await.unwrap().to_bytes().to_vec();
    (parts.status, parts.headers, bytes)
}

fn header<'a>(h: &'a HeaderMap, name: &str) -> Option<&'a str> {
    h.get(name).map(|v| v.to_str().unwrap())
}

fn gunzip(b: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    flate2::read::GzDecoder::new(b).read_to_end(&mut out).unwrap();
    out
}

#[tokio::test]
async fn every_response_has_a_request_id_generated_or_echoed() {
    let app = test_app();
    let bearer = format!("Bearer {READ}");
    // 200, 401, 404, 405, 422 (the last four problem+json), each with an id of its own.
    let cases: [(&str, &str, Option<&str>, Option<&str>, u16); 5] = [
        ("GET", "/healthz", None, None, 200),
        ("GET", "/v1/subjects", None, None, 401),
        ("GET", "/no/such/thing", None, None, 404),
        ("PATCH", "/healthz", None, None, 405),
        ("POST", "/v1/predictions", Some(bearer.as_str()), Some(r#"{"task":"one_foot_braking"}"#), 422),
    ];
    let mut seen = std::collections::BTreeSet::new();
    for (method, path, auth, body, status) in cases {
        let mut h = vec![("content-type", "application/json")];
        if let Some(a) = auth {
            h.push(("authorization", a));
        }
        let (s, headers, bytes) = raw(&app.router, method, path, &h, body).await;
        assert_eq!(s.as_u16(), status, "{method} {path}: {}", String::from_utf8_lossy(&bytes));
        if status >= 400 {
            assert_eq!(header(&headers, "content-type"), Some("application/problem+json"), "{method} {path}");
        }
        let id = header(&headers, "x-request-id").unwrap_or_else(|| panic!("{method} {path}: no x-request-id"));
        assert!(id.len() == 32 && id.bytes().all(|c| c.is_ascii_hexdigit()), "{id}");
        assert!(seen.insert(id.to_string()), "id {id} repeated");
    }
    // A client's own id comes back unchanged, on success and on a problem.
    for path in ["/healthz", "/v1/subjects"] {
        let r = app.call_with("GET", path, None, None, &[("x-request-id", "trace-42.a_b")]).await;
        assert_eq!(r.headers.get("x-request-id").unwrap(), "trace-42.a_b", "{path}");
    }
    // One too long to log is replaced, not echoed.
    let long = "a".repeat(legforce::api::web::REQUEST_ID_MAX + 1);
    let r = app.call_with("GET", "/healthz", None, None, &[("x-request-id", &long)]).await;
    assert_eq!(r.headers.get("x-request-id").unwrap().len(), 32);
}

#[tokio::test]
async fn cors_is_off_unless_configured() {
    let router = app_with(CorsOrigins::Off);
    let pre = [("origin", "http://localhost:3000"), ("access-control-request-method", "POST"), ("access-control-request-headers", "authorization,content-type")];
    let (s, h, _) = raw(&router, "OPTIONS", "/v1/predictions", &pre, None).await;
    assert_eq!(s, StatusCode::METHOD_NOT_ALLOWED);
    assert!(h.get("access-control-allow-origin").is_none());
    let (s, h, _) = raw(&router, "GET", "/healthz", &[("origin", "http://localhost:3000")], None).await;
    assert_eq!(s, StatusCode::OK);
    assert!(h.get("access-control-allow-origin").is_none());
}

#[tokio::test]
async fn cors_answers_preflights_for_configured_origins_only() {
    let cors = CorsOrigins::parse(&["http://localhost:3000".into()]).unwrap();
    let router = app_with(cors);
    let pre = |origin| [("origin", origin), ("access-control-request-method", "POST"), ("access-control-request-headers", "authorization,content-type")];
    let (s, h, _) = raw(&router, "OPTIONS", "/v1/predictions", &pre("http://localhost:3000"), None).await;
    assert!(s.is_success(), "{s}");
    assert_eq!(header(&h, "access-control-allow-origin"), Some("http://localhost:3000"));
    assert!(header(&h, "access-control-allow-methods").unwrap().contains("POST"));
    let allowed = header(&h, "access-control-allow-headers").unwrap().to_ascii_lowercase();
    assert!(allowed.contains("authorization") && allowed.contains("content-type"), "{allowed}");
    assert!(h.get("x-request-id").is_some(), "a preflight answer carries a request id too");
    // Another origin gets no permission.
    let (_, h, _) = raw(&router, "OPTIONS", "/v1/predictions", &pre("http://evil.example"), None).await;
    assert!(h.get("access-control-allow-origin").is_none());
    // The real request: allowed, and a problem is readable too (the page can show why).
    let (s, h, _) = raw(&router, "GET", "/v1/subjects", &[("origin", "http://localhost:3000")], None).await;
    assert_eq!(s, StatusCode::UNAUTHORIZED);
    assert_eq!(header(&h, "access-control-allow-origin"), Some("http://localhost:3000"));
    assert!(header(&h, "access-control-expose-headers").unwrap().to_ascii_lowercase().contains("x-request-id"));
    // `*`: any origin.
    let router = app_with(CorsOrigins::Any);
    let (_, h, _) = raw(&router, "GET", "/healthz", &[("origin", "http://anything.example:8000")], None).await;
    assert_eq!(header(&h, "access-control-allow-origin"), Some("*"));
}

#[tokio::test]
async fn json_is_gzipped_when_the_client_accepts_it() {
    let app = test_app();
    let body = prediction_request().to_string();
    let auth = format!("Bearer {READ}");
    let base = [("authorization", auth.as_str()), ("content-type", "application/json")];
    let (s, h, plain) = raw(&app.router, "POST", "/v1/predictions", &base, Some(&body)).await;
    assert_eq!(s, StatusCode::OK);
    assert!(h.get("content-encoding").is_none(), "not asked for, not compressed");
    let mut with_gzip = base.to_vec();
    with_gzip.push(("accept-encoding", "gzip"));
    let (s, h, zipped) = raw(&app.router, "POST", "/v1/predictions", &with_gzip, Some(&body)).await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(header(&h, "content-encoding"), Some("gzip"));
    assert_eq!(header(&h, "content-type"), Some("application/json"));
    let a: serde_json::Value = serde_json::from_slice(&plain).unwrap();
    let b: serde_json::Value = serde_json::from_slice(&gunzip(&zipped)).unwrap();
    assert_eq!(without_timings(a), without_timings(b));
    assert!(zipped.len() * 3 < plain.len(), "gzip {} of {} bytes", zipped.len(), plain.len());
    // A problem document too.
    let bad = r#"{"task":"one_foot_braking","subject":{"mass_kg":-1}}"#;
    let (s, h, zipped) = raw(&app.router, "POST", "/v1/predictions", &with_gzip, Some(bad)).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(header(&h, "content-encoding"), Some("gzip"));
    let p: serde_json::Value = serde_json::from_slice(&gunzip(&zipped)).unwrap();
    assert_eq!(p["status"], 422);
    assert!(p["field"].is_string(), "{p}");
}

/// `/docs`: Swagger UI from the binary, open, with the served document, loading nothing
/// from elsewhere (every src/href relative, the online validator off, a CSP that allows
/// this server only).
#[tokio::test]
async fn docs_render_the_served_openapi_document_offline_without_a_token() {
    let app = test_app();
    for path in ["/docs", "/docs/"] {
        let (s, h, body) = raw(&app.router, "GET", path, &[], None).await;
        assert_eq!(s, StatusCode::OK, "{path}");
        assert_eq!(header(&h, "content-type"), Some("text/html; charset=utf-8"));
        let csp = header(&h, "content-security-policy").unwrap();
        assert!(csp.contains("default-src 'self'") && csp.contains("connect-src 'self'"), "{csp}");
        let html = String::from_utf8(body).unwrap();
        assert!(html.contains("<base href=\"/docs/\">"), "{html}");
        assert!(html.contains("swagger-ui-bundle.js") && html.contains("id=\"swagger-ui\""), "{html}");
        for attr in html.split(['"', '\'']).filter(|a| a.contains("://")) {
            panic!("{path} loads {attr}");
        }
    }
    let (s, h, js) = raw(&app.router, "GET", "/docs/swagger-ui-bundle.js", &[], None).await;
    assert_eq!(s, StatusCode::OK);
    assert!(header(&h, "content-type").unwrap().contains("javascript"));
    assert!(String::from_utf8_lossy(&js).contains("SwaggerUIBundle"));
    let (_, _, init) = raw(&app.router, "GET", "/docs/swagger-initializer.js", &[], None).await;
    let init = String::from_utf8(init).unwrap();
    assert!(init.contains("\"url\": \"/docs/openapi.json\""), "{init}");
    assert!(init.contains("\"validatorUrl\": \"none\""), "{init}");
    let (s, h, spec) = raw(&app.router, "GET", "/docs/openapi.json", &[], None).await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(header(&h, "content-type"), Some("application/json"));
    let spec: serde_json::Value = serde_json::from_slice(&spec).unwrap();
    assert_eq!(&spec, common::spec());
    assert!(spec["paths"]["/v1/predictions"]["post"].is_object());
    let (s, h, body) = raw(&app.router, "GET", "/docs/no-such-file.js", &[], None).await;
    assert_eq!(s, StatusCode::NOT_FOUND);
    assert_eq!(header(&h, "content-type"), Some("application/problem+json"), "{}", String::from_utf8_lossy(&body));
}

/// `/`: the results page from the binary, open, its script and style from this server only.
#[tokio::test]
async fn the_results_page_is_served_from_the_binary_without_a_token() {
    let app = test_app();
    let (s, h, body) = raw(&app.router, "GET", "/", &[], None).await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(header(&h, "content-type"), Some("text/html; charset=utf-8"));
    assert!(header(&h, "content-security-policy").unwrap().contains("script-src 'self'"));
    let html = String::from_utf8(body).unwrap();
    assert!(html.contains("<script src=\"/web/app.js\"></script>") && html.contains("href=\"/web/style.css\""), "{html}");
    for attr in html.split(['"', '\'']).filter(|a| a.contains("://")) {
        panic!("/ loads {attr}");
    }
    let (s, h, js) = raw(&app.router, "GET", "/web/app.js", &[], None).await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(header(&h, "content-type"), Some("text/javascript; charset=utf-8"));
    let js = String::from_utf8(js).unwrap();
    // The page calls this server's API by path only; the one URL in it is SVG's namespace.
    assert!(js.contains("'/v1/predictions'") && js.contains("'/v1/leg-geometry'"));
    let urls: Vec<&str> = js.split('\'').filter(|a| a.contains("://")).collect();
    assert_eq!(urls, ["http://www.w3.org/2000/svg"]);
    // The README's example, prefilled.
    for v in ["74.4", "603.1", "one_foot_braking", "121.5"] {
        assert!(js.contains(v), "{v}");
    }
    let (s, _, _) = raw(&app.router, "GET", "/web/style.css", &[], None).await;
    assert_eq!(s, StatusCode::OK);
    let (s, h, _) = raw(&app.router, "GET", "/web/secret.txt", &[], None).await;
    assert_eq!(s, StatusCode::NOT_FOUND);
    assert_eq!(header(&h, "content-type"), Some("application/problem+json"));
}

/// The side view's geometry: the hip at the pelvis's hip joint, bodies chained hip to toes,
/// every muscle's path ends where its length says (the path's polyline length is the
/// moment-arms length), scaled with the segment lengths; bad input names the field.
#[tokio::test]
async fn leg_geometry_is_the_models_kinematics_at_the_posture() {
    let app = test_app();
    let posture = serde_json::json!({"hip_flexion": 60, "hip_adduction": -5, "hip_rotation": 0, "knee_angle": -40, "ankle_angle": 10, "subtalar_angle": 0});
    let seg = serde_json::json!({"hip_to_hip_m": 0.167, "femur_m": 0.428, "leg_m": 0.412});
    let body = serde_json::json!({"side": "right", "segment_lengths_m": seg, "posture_deg": posture});
    let r = app.call("POST", "/v1/leg-geometry", Some(READ), Some(&body.to_string())).await;
    assert_eq!(r.status, 200, "{}", r.text);
    let bodies = r.body["bodies"].as_array().unwrap();
    let names: Vec<&str> = bodies.iter().map(|b| b["name"].as_str().unwrap()).collect();
    assert_eq!(names[0], "pelvis");
    assert!(names.contains(&"femur_r") && names.contains(&"tibia_r") && names.contains(&"calcn_r"), "{names:?}");
    let at = |n: &str| -> Vec<f64> { bodies.iter().find(|b| b["name"] == n).unwrap()["origin_m"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect() };
    let dist = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>().sqrt();
    // Hip to knee is the femur's length give or take the knee's coupled translation (a few mm).
    let thigh = dist(&at("femur_r"), &at("tibia_r"));
    assert!((thigh - 0.428).abs() < 0.02, "hip to knee {thigh} m");
    // Flexed hip: the knee is forward of and below the hip (x forward, y up).
    assert!(at("tibia_r")[0] > at("femur_r")[0] + 0.2 && at("tibia_r")[1] < at("femur_r")[1], "{:?} {:?}", at("femur_r"), at("tibia_r"));
    let muscles = r.body["muscles"].as_array().unwrap();
    assert_eq!(muscles.len(), 35);
    // Each muscle's strength-weighted element length is the moment-arms route's length.
    let req: legforce::tasks::moment_arms::MomentArmRequest = legforce::input::from_value(serde_json::json!({"side": "right", "segment_lengths": seg, "postures": [posture]})).unwrap();
    let lengths = req.compute(&model()).unwrap();
    let mut checked = 0;
    for m in muscles {
        let name = m["name"].as_str().unwrap();
        let paths = m["paths_m"].as_array().unwrap();
        if paths.len() != 1 {
            continue;
        }
        let pts: Vec<Vec<f64>> = paths[0].as_array().unwrap().iter().map(|p| p.as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect()).collect();
        let l: f64 = pts.windows(2).map(|w| dist(&w[0], &w[1])).sum();
        assert!((l - lengths.results[0].length_m[name]).abs() < 1e-12, "{name}: path {l} m, moment-arms {} m", lengths.results[0].length_m[name]);
        checked += 1;
    }
    assert!(checked >= 20, "{checked} single-element muscles checked");
    for (body, status, field) in [
        (r#"{"side":"right"}"#, 422, "posture_deg"),
        (&serde_json::json!({"side": "right", "posture_deg": {"hip_flexion": 60, "hip_adduction": -5, "hip_rotation": 0, "knee_angle": 40, "ankle_angle": 10, "subtalar_angle": 0}}).to_string()[..], 422, "posture_deg.knee_angle"),
        (&serde_json::json!({"side": "right", "posture_deg": posture, "segment_lengths_m": {"hip_to_hip_m": 0.167, "femur_m": 5.0, "leg_m": 0.412}}).to_string()[..], 422, "segment_lengths_m.femur_m"),
        (&serde_json::json!({"side": "up", "posture_deg": posture}).to_string()[..], 422, "side"),
    ] {
        let r = app.call("POST", "/v1/leg-geometry", Some(READ), Some(body)).await;
        assert_eq!(r.status, status, "{body}: {}", r.text);
        assert!(is_problem(&r));
        assert_eq!(r.body["field"], field, "{body}: {}", r.text);
    }
    assert_eq!(app.call("POST", "/v1/leg-geometry", None, Some(&body.to_string())).await.status, 401);
}
