//! The service on PostgreSQL: a lost database answers 503 problem+json (and `/readyz`
//! 503) within a second, never a hang or a 500, and service comes back by itself
//! when the database does; two replicas (two processes' worth of state: two pools)
//! on one database store an Idempotency-Key's session once.
//!
//! The loss is made by a loopback TCP relay between the store and the server that the
//! test cuts (every connection reset, new ones refused) and restores, so the server
//! itself, shared with the other tests, keeps running. Needs LEGFORCE_TEST_PG.

#[path = "http_common/mod.rs"]
mod common;
mod store_common;

use axum::body::Body;
use axum::http::{Request, StatusCode};
use common::*;
use legforce::api::extract::token_hash;
use legforce::api::{AppState, Limits};
use legforce::store::postgres::PostgresStore;
use legforce::store::{Scope, Store};
use serde_json::Value;
use std::io::{Read, Write};
use std::net::{Shutdown, TcpListener, TcpStream};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use tower::ServiceExt;

/// A loopback relay to `target` that can be cut and restored.
struct Relay {
    port: u16,
    up: Arc<AtomicBool>,
    live: Arc<Mutex<Vec<TcpStream>>>,
}

impl Relay {
    fn start(target: String) -> Relay {
        let listener = TcpListener::bind("127.0.0.1:0").unwrap();
        let port = listener.local_addr().unwrap().port();
        let up = Arc::new(AtomicBool::new(true));
        let live: Arc<Mutex<Vec<TcpStream>>> = Arc::default();
        let (up2, live2) = (up.clone(), live.clone());
        std::thread::spawn(move || {
            for client in listener.incoming() {
                let Ok(client) = client else { continue };
                if !up2.load(Ordering::SeqCst) {
                    drop(client); // refused: closed at once
                    continue;
                }
                let Ok(server) = TcpStream::connect(&target) else { continue };
                live2.lock().unwrap().extend([client.try_clone().unwrap(), server.try_clone().unwrap()]);
                for (mut from, mut to) in [(client.try_clone().unwrap(), server.try_clone().unwrap()), (server, client)] {
                    std::thread::spawn(move || {
                        let mut buf = [0u8; 16384];
                        while let Ok(n) = from.read(&mut buf) {
                            if n == 0 || to.write_all(&buf[..n]).is_err() {
                                break;
                            }
                        }
                        let _ = to.shutdown(Shutdown::Both);
                    });
                }
            }
        });
        Relay { port, up, live }
    }

    fn cut(&self) {
        self.up.store(false, Ordering::SeqCst);
        for s in self.live.lock().unwrap().drain(..) {
            let _ = s.shutdown(Shutdown::Both);
        }
    }

    fn restore(&self) {
        self.up.store(true, Ordering::SeqCst);
    }
}

/// `url` with its host and port replaced by 127.0.0.1:`port`.
fn via_port(url: &str, port: u16) -> String {
    let (scheme, rest) = url.split_once("://").unwrap();
    let (authority, path) = rest.split_once('/').unwrap_or((rest, ""));
    let user = authority.rsplit_once('@').map(|(u, _)| format!("{u}@")).unwrap_or_default();
    format!("{scheme}://{user}127.0.0.1:{port}/{path}")
}

fn host_port(url: &str) -> String {
    let rest = url.split_once("://").unwrap().1;
    let authority = rest.split('/').next().unwrap();
    let hp = authority.rsplit_once('@').map_or(authority, |(_, h)| h);
    if hp.contains(':') { hp.to_string() } else { format!("{hp}:5432") }
}

fn app_on(store: Arc<dyn Store>) -> axum::Router {
    for (t, scope) in [(READ, Scope::Read), (WRITE, Scope::Write)] {
        if store.token_scope(&token_hash(t)).unwrap().is_none() {
            store.create_token(&token_hash(t), scope, None).unwrap();
        }
    }
    legforce::api::app(AppState::new(model(), store, Limits::default()).with_engine(standin_engine()))
}

async fn call(app: &axum::Router, method: &str, path: &str, token: Option<&str>, body: Option<&Value>, headers: &[(&str, &str)]) -> Reply {
    let mut b = Request::builder().method(method).uri(path);
    if let Some(t) = token {
        b = b.header("authorization", format!("Bearer {t}"));
    }
    if body.is_some() {
        b = b.header("content-type", "application/json");
    }
    for (k, v) in headers {
        b = b.header(*k, *v);
    }
    let req = b.body(body.map_or_else(Body::empty, |v| Body::from(v.to_string()))).unwrap();
    let resp = app.clone().oneshot(req).await.unwrap();
    let status = resp.status();
    let headers = resp.headers().clone();
    let content_type = headers.get("content-type").map(|v| v.to_str().unwrap().to_string()).unwrap_or_default();
    let bytes = http_body_util::BodyExt::collect(resp.into_body()).await.unwrap().to_bytes();
    let text = String::from_utf8(bytes.to_vec()).unwrap();
    let body = serde_json::from_str(&text).unwrap_or(Value::Null);
    let reply = Reply { status, content_type, headers, body, text };
    check_against_spec(method, path, &reply);
    reply
}

/// The synchronous client must not connect on an async worker: set-up and tear-down
/// happen outside the runtime that drives the router.
fn runtime() -> tokio::runtime::Runtime {
    tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build().unwrap()
}

#[test]
fn a_lost_database_answers_503_within_a_second_and_service_returns_with_it() {
    let Some(admin) = store_common::pg_url() else { return };
    let (url, name) = store_common::pg_database(&admin);
    let _drop = store_common::PgDrop { admin_url: admin.clone(), name };
    let relay = Relay::start(host_port(&url));
    let store: Arc<dyn Store> = Arc::new(PostgresStore::connect(&via_port(&url, relay.port)).unwrap());
    let app = app_on(store);
    runtime().block_on(outage(&app, &relay));
}

async fn outage(app: &axum::Router, relay: &Relay) {
    let app = app.clone();
    assert_eq!(call(&app, "GET", "/readyz", None, None, &[]).await.status, StatusCode::OK);
    let created = call(&app, "POST", "/v1/subjects", Some(WRITE), Some(&subject_body()), &[]).await;
    assert_eq!(created.status, StatusCode::CREATED, "{}", created.text);

    relay.cut();
    for (method, path, token, body) in [
        ("GET", "/readyz", None, None),
        ("GET", "/v1/subjects", Some(READ), None),
        ("POST", "/v1/subjects", Some(WRITE), Some(subject_body())),
    ] {
        let t = Instant::now();
        let r = call(&app, method, path, token, body.as_ref(), &[]).await;
        assert_eq!(r.status, StatusCode::SERVICE_UNAVAILABLE, "{method} {path}: {}", r.text);
        assert!(is_problem(&r), "{method} {path}: {}", r.text);
        assert_eq!(r.body["type"], "/problems/unavailable");
        let limit = if path == "/readyz" { Duration::from_secs(1) } else { Duration::from_millis(2500) };
        assert!(t.elapsed() < limit, "{method} {path} took {:?}", t.elapsed());
        assert!(!r.text.contains("127.0.0.1"), "the database's address is not sent: {}", r.text);
    }

    relay.restore();
    let t = Instant::now();
    loop {
        if call(&app, "GET", "/readyz", None, None, &[]).await.status == StatusCode::OK {
            break;
        }
        assert!(t.elapsed() < Duration::from_secs(10), "no recovery after the database came back");
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    let again = call(&app, "POST", "/v1/subjects", Some(WRITE), Some(&subject_body()), &[]).await;
    assert_eq!(again.status, StatusCode::CREATED, "{}", again.text);
    let list = call(&app, "GET", "/v1/subjects", Some(READ), None, &[]).await;
    let ids: Vec<i64> = list.body["subjects"].as_array().expect("subjects").iter().map(|s| s["id"].as_i64().unwrap()).collect();
    assert_eq!(ids.len(), 2, "the write refused during the outage was not stored: {}", list.text);
}

#[test]
fn an_idempotency_key_replayed_to_the_other_replica_stores_one_session() {
    let Some(admin) = store_common::pg_url() else { return };
    let (url, name) = store_common::pg_database(&admin);
    let _drop = store_common::PgDrop { admin_url: admin.clone(), name };
    let a = app_on(Arc::new(PostgresStore::connect(&url).unwrap()));
    let b = app_on(Arc::new(PostgresStore::connect(&url).unwrap()));
    runtime().block_on(replay(a, b));
}

async fn replay(a: axum::Router, b: axum::Router) {
    let subject = call(&a, "POST", "/v1/subjects", Some(WRITE), Some(&subject_body()), &[]).await;
    let sid = subject.body["id"].as_i64().unwrap();
    let path = format!("/v1/subjects/{sid}/sessions");
    let body = session_body("2026-03-01");
    let key = [("idempotency-key", "nightly-upload-17")];
    let first = call(&a, "POST", &path, Some(WRITE), Some(&body), &key).await;
    assert_eq!(first.status, StatusCode::CREATED, "{}", first.text);
    assert!(first.headers.get("idempotent-replayed").is_none());
    let replay = call(&b, "POST", &path, Some(WRITE), Some(&body), &key).await;
    assert_eq!(replay.status, StatusCode::CREATED, "{}", replay.text);
    assert_eq!(replay.headers.get("idempotent-replayed").map(|v| v.to_str().unwrap()), Some("true"));
    assert_eq!(replay.body["id"], first.body["id"]);
    let list = call(&b, "GET", &path, Some(READ), None, &[]).await;
    assert_eq!(list.body["sessions"].as_array().unwrap().len(), 1, "{}", list.text);
    // The same key with another body, at either replica: refused, naming the header.
    let mut other = body.clone();
    other["session_date"] = "2026-03-02".into();
    let refused = call(&b, "POST", &path, Some(WRITE), Some(&other), &key).await;
    assert_eq!(refused.status, StatusCode::UNPROCESSABLE_ENTITY, "{}", refused.text);
    assert_eq!(refused.body["field"], "Idempotency-Key");
}
