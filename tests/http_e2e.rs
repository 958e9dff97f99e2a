//! End to end over real HTTP on 127.0.0.1 (port 0): the service in this process on a
//! real listener, stopped gracefully and restarted on the same database.

#[path = "http_common/mod.rs"]
mod common;

use common::*;
use serde_json::{json, Value};

fn create_subject_with_two_sessions(addr: std::net::SocketAddr) -> (i64, Vec<i64>) {
    let r = http(addr, "POST", "/v1/subjects", Some(WRITE), Some(&subject_body().to_string()));
    assert_eq!(r.status, 201, "{}", r.text);
    let id = r.body["id"].as_i64().unwrap();
    let mut sessions = vec![];
    for date in ["2026-01-31", "2026-02-14"] {
        let r = http(addr, "POST", &format!("/v1/subjects/{id}/sessions"), Some(WRITE), Some(&session_body(date).to_string()));
        assert_eq!(r.status, 201, "{}", r.text);
        sessions.push(r.body["id"].as_i64().unwrap());
    }
    (id, sessions)
}

fn by_subject(id: i64) -> Value {
    let mut req = prediction_request();
    let o = req.as_object_mut().unwrap();
    o.remove("subject");
    o.remove("strength");
    o.insert("subject_id".into(), json!(id));
    o.insert("profile".into(), json!("current"));
    req
}

/// Storage survives a restart: the subject, its sessions and the profile tuned before it.
#[test]
fn stored_data_survives_a_restart_over_real_http() {
    let dir = temp_dir("e2e");
    let db = dir.join("e2e.db");
    let server = Server::start(&db);
    let addr = server.addr;
    assert_eq!(http(addr, "GET", "/healthz", None, None).status, 200);
    let (id, sessions) = create_subject_with_two_sessions(addr);
    let tune = http(addr, "POST", &format!("/v1/subjects/{id}/strength-tuning"), Some(WRITE), None);
    assert_eq!(tune.status, 201, "{}", tune.text);
    let before_subject = http(addr, "GET", &format!("/v1/subjects/{id}"), Some(READ), None).body;
    let before_sessions = http(addr, "GET", &format!("/v1/subjects/{id}/sessions"), Some(READ), None).body;
    let before_profiles = http(addr, "GET", &format!("/v1/subjects/{id}/strength-profiles"), Some(READ), None).body;
    server.stop();

    let server = Server::start(&db);
    let addr = server.addr;
    assert_eq!(http(addr, "GET", "/readyz", None, None).status, 200);
    assert_eq!(http(addr, "GET", &format!("/v1/subjects/{id}"), Some(READ), None).body, before_subject);
    let after_sessions = http(addr, "GET", &format!("/v1/subjects/{id}/sessions"), Some(READ), None).body;
    assert_eq!(after_sessions, before_sessions);
    let ids: Vec<i64> = after_sessions["sessions"].as_array().unwrap().iter().map(|s| s["id"].as_i64().unwrap()).collect();
    assert_eq!(ids, sessions);
    assert_eq!(http(addr, "GET", &format!("/v1/subjects/{id}/strength-profiles"), Some(READ), None).body, before_profiles);
    server.stop();
}

/// The whole flow: subject, two sessions, tune, predict with profile current, restart,
/// and the same prediction again. Needs predict_value and tune_value.
#[test]
fn tune_predict_restart_gives_the_identical_prediction_with_the_engine() {
    let dir = temp_dir("e2e-engine");
    let db = dir.join("e2e.db");
    let server = Server::start(&db);
    let addr = server.addr;
    let (id, sessions) = create_subject_with_two_sessions(addr);
    let tune = http(addr, "POST", &format!("/v1/subjects/{id}/strength-tuning"), Some(WRITE), None);
    assert_eq!(tune.status, 201, "{}", tune.text);
    assert_eq!(tune.body["version"], 1);
    assert_eq!(tune.body["session_ids"], json!([sessions[1]]), "tuned from the newest session");
    for g in ["knee_flexors", "knee_extensors", "hip_abductors", "hip_adductors"] {
        assert!(tune.body["group_factors"][g].as_f64().unwrap() > 0.0);
    }
    let current = http(addr, "GET", &format!("/v1/subjects/{id}/strength-profiles/current"), Some(READ), None);
    assert_eq!(current.body, tune.body);
    let p1 = http(addr, "POST", "/v1/predictions", Some(READ), Some(&by_subject(id).to_string()));
    assert_eq!(p1.status, 200, "{}", p1.text);
    assert_eq!(p1.body["profile_used"], json!({"subject_id": id, "profile_id": tune.body["id"], "version": 1}));
    assert_eq!(p1.body["muscles"].as_array().unwrap().len() % 35, 0);
    // The same request inline gives the same forces.
    let mut inline = prediction_request();
    inline["strength"] = json!({"groups": tune.body["group_factors"]});
    let p_inline = http(addr, "POST", "/v1/predictions", Some(READ), Some(&inline.to_string()));
    let mut p1_plain = p1.body.clone();
    p1_plain.as_object_mut().unwrap().remove("profile_used");
    assert_eq!(without_timings(p_inline.body), without_timings(p1_plain));
    // Nothing new to do for the tuning run.
    let run = http(addr, "POST", "/v1/tuning-runs", Some(ADMIN), None);
    assert_eq!(run.status, 202);
    assert_eq!(run.body["progress"]["total"], 0);
    server.stop();

    let server = Server::start(&db);
    let addr = server.addr;
    let again = http(addr, "GET", &format!("/v1/subjects/{id}/strength-profiles/current"), Some(READ), None);
    assert_eq!(again.body, tune.body);
    let p2 = http(addr, "POST", "/v1/predictions", Some(READ), Some(&by_subject(id).to_string()));
    assert_eq!(p2.status, 200);
    assert_eq!(without_timings(p2.body), without_timings(p1.body));
    let batch = http(addr, "POST", "/v1/predictions:batch", Some(READ), Some(&json!({"requests": [by_subject(id), {"task": 1}]}).to_string()));
    assert_eq!(batch.body["results"][0]["status"], 200);
    assert_eq!(batch.body["results"][1]["status"], 422);
    server.stop();
}

/// Health checks answer while the CPU pool is saturated with solves.
#[test]
fn health_answers_while_solves_run() {
    let dir = temp_dir("e2e-busy");
    let server = Server::start(&dir.join("busy.db"));
    let addr = server.addr;
    let reqs = json!({"requests": vec![prediction_request(); 1000]}).to_string();
    let busy = std::thread::spawn(move || http(addr, "POST", "/v1/predictions:batch", Some(READ), Some(&reqs)));
    for _ in 0..5 {
        let t = std::time::Instant::now();
        assert_eq!(http(addr, "GET", "/healthz", None, None).status, 200);
        assert!(t.elapsed() < std::time::Duration::from_secs(2), "healthz took {:?}", t.elapsed());
    }
    let r = busy.join().unwrap();
    assert_eq!(r.status, 200);
    assert_eq!(r.body["results"].as_array().unwrap().len(), 1000);
    server.stop();
}

/// Graceful shutdown: a request whose body is still arriving when shutdown starts is
/// answered (and stored) before the server stops.
#[test]
fn shutdown_finishes_an_in_flight_request() {
    use std::io::{Read, Write};
    let dir = temp_dir("e2e-shutdown");
    let db = dir.join("s.db");
    let server = Server::start(&db);
    let body = subject_body().to_string();
    let (first, rest) = body.split_at(body.len() / 2);
    let mut s = std::net::TcpStream::connect(server.addr).unwrap();
    write!(
        s,
        "POST /v1/subjects HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer {WRITE}\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n{first}",
        body.len()
    )
    .unwrap();
    s.flush().unwrap();
    std::thread::sleep(std::time::Duration::from_millis(200));
    let stopper = std::thread::spawn(move || server.stop());
    std::thread::sleep(std::time::Duration::from_millis(300));
    assert!(!stopper.is_finished(), "the server stopped with a request in flight");
    s.write_all(rest.as_bytes()).unwrap();
    let mut reply = String::new();
    s.read_to_string(&mut reply).unwrap();
    assert!(reply.starts_with("HTTP/1.1 201"), "{reply}");
    stopper.join().unwrap();
    let store = legforce::store::sqlite::SqliteStore::open(&db).unwrap();
    assert_eq!(legforce::store::Store::count_subjects(&store).unwrap(), 1);
}

/// The per-request time limit: a request still unfinished after it (here a body that
/// arrives too slowly) is answered 503 problem+json.
#[test]
fn a_request_over_the_time_limit_is_a_503_problem() {
    use std::io::{Read, Write};
    let dir = temp_dir("e2e-timeout");
    let limits = legforce::api::Limits { request_timeout: std::time::Duration::from_millis(300), ..Default::default() };
    let server = Server::start_with(&dir.join("t.db"), limits);
    let body = subject_body().to_string();
    let mut s = std::net::TcpStream::connect(server.addr).unwrap();
    write!(
        s,
        "POST /v1/subjects HTTP/1.1\r\nHost: x\r\nConnection: close\r\nAuthorization: Bearer {WRITE}\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n{}",
        body.len(),
        &body[..10]
    )
    .unwrap();
    let mut reply = String::new();
    s.read_to_string(&mut reply).unwrap();
    assert!(reply.starts_with("HTTP/1.1 503"), "{reply}");
    assert!(reply.contains("application/problem+json") && reply.contains("/problems/timeout"), "{reply}");
    assert_eq!(http(server.addr, "GET", "/v1/subjects", Some(READ), None).body["subjects"], json!([]));
    server.stop();
}

/// Issue 11, finding 4: a half-sent request head used to hold its connection (and a
/// file descriptor) forever. It is closed after the header-read timeout; so is a
/// connection that sends nothing, and an idle keep-alive connection.
#[test]
fn a_half_sent_request_is_closed_after_the_header_timeout() {
    use std::io::{Read, Write};
    use std::time::{Duration, Instant};
    let dir = temp_dir("e2e-header-timeout");
    let conn = legforce::api::ConnLimits { header_timeout: Duration::from_millis(500), ..Default::default() };
    let server = Server::start_conn(&dir.join("h.db"), conn);
    let closed_after = |send: &[u8]| {
        let mut s = std::net::TcpStream::connect(server.addr).unwrap();
        s.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
        s.write_all(send).unwrap();
        let t = Instant::now();
        let mut buf = Vec::new();
        let r = s.read_to_end(&mut buf);
        (t.elapsed(), r.is_ok(), String::from_utf8_lossy(&buf).to_string())
    };
    for send in [&b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Slow: "[..], b"", b"GET /heal"] {
        let (t, eof, _) = closed_after(send);
        assert!(eof, "{:?}: not closed within 10 s", String::from_utf8_lossy(send));
        assert!(t >= Duration::from_millis(400) && t < Duration::from_secs(3), "{:?}: closed after {t:?}", String::from_utf8_lossy(send));
    }
    // Keep-alive: answered, then closed after the same time idle.
    let (t, eof, reply) = closed_after(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n");
    assert!(reply.starts_with("HTTP/1.1 200"), "{reply}");
    assert!(eof && t >= Duration::from_millis(400) && t < Duration::from_secs(3), "idle keep-alive closed after {t:?}");
    // The server still answers.
    assert_eq!(http(server.addr, "GET", "/healthz", None, None).status, 200);
    server.stop();
}

/// The connection cap (`max_connections` 4). Four connections without a request in
/// flight (half-open heads) cannot lock a fifth client out: it takes the oldest one's
/// slot and is answered. Four connections each with a request in flight (a body still
/// arriving) make a fifth wait until one of them finishes.
#[test]
fn connections_over_the_cap_replace_idle_ones_and_wait_for_busy_ones() {
    use std::io::{Read, Write};
    use std::time::{Duration, Instant};
    let dir = temp_dir("e2e-cap");
    let conn = legforce::api::ConnLimits { max_connections: 4, header_timeout: Duration::from_secs(30), ..Default::default() };
    let server = Server::start_conn(&dir.join("c.db"), conn);
    let addr = server.addr;
    let get = move || {
        let mut s = std::net::TcpStream::connect(addr).unwrap();
        s.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
        s.write_all(b"GET /healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n").unwrap();
        let mut out = String::new();
        let _ = s.read_to_string(&mut out);
        out
    };
    // Half-open: the fifth is answered at once, and the oldest half-open one is closed.
    let mut half: Vec<std::net::TcpStream> = (0..4)
        .map(|_| {
            let mut s = std::net::TcpStream::connect(addr).unwrap();
            s.write_all(b"GET /healthz HTTP/1.1\r\nHost: x\r\n").unwrap();
            std::thread::sleep(Duration::from_millis(20));
            s
        })
        .collect();
    std::thread::sleep(Duration::from_millis(200));
    let t = Instant::now();
    assert!(get().starts_with("HTTP/1.1 200"));
    assert!(t.elapsed() < Duration::from_secs(2), "{:?}", t.elapsed());
    half[0].set_read_timeout(Some(Duration::from_secs(5))).unwrap();
    let mut buf = [0u8; 16];
    assert_eq!(half[0].read(&mut buf).unwrap_or(0), 0, "the oldest half-open connection was closed");
    half.clear();
    std::thread::sleep(Duration::from_millis(200));

    // Busy: four uploads in flight; the fifth waits until one completes.
    let body = subject_body().to_string();
    let mut busy: Vec<std::net::TcpStream> = (0..4)
        .map(|_| {
            let mut s = std::net::TcpStream::connect(addr).unwrap();
            write!(s, "POST /v1/subjects HTTP/1.1\r\nHost: x\r\nConnection: close\r\nAuthorization: Bearer {WRITE}\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n{}", body.len(), &body[..5]).unwrap();
            s
        })
        .collect();
    std::thread::sleep(Duration::from_millis(300));
    let fifth = std::thread::spawn(move || (get(), Instant::now()));
    std::thread::sleep(Duration::from_millis(500));
    assert!(!fifth.is_finished(), "a fifth connection was served while four requests were in flight");
    let freed = Instant::now();
    busy[0].write_all(body[5..].as_bytes()).unwrap();
    let mut reply = String::new();
    busy[0].read_to_string(&mut reply).unwrap();
    assert!(reply.starts_with("HTTP/1.1 201"), "{reply}");
    let (reply, answered) = fifth.join().unwrap();
    assert!(reply.starts_with("HTTP/1.1 200"), "{reply:?}");
    assert!(answered >= freed);
    drop(busy);
    server.stop();
}

/// The batch answer is streamed (chunked): on a kept-alive connection, as HTTP clients
/// use it, each batch arrives whole, gzipped or not, and the connection serves the next
/// request. (A body stream that panicked when polled after its end passed without gzip
/// and broke every gzipped batch.)
#[test]
fn streamed_batches_arrive_whole_on_a_kept_alive_connection() {
    use http_body_util::{BodyExt, Full};
    let dir = temp_dir("e2e-stream");
    let server = Server::start(&dir.join("stream.db"));
    let addr = server.addr;
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let client = hyper_util::client::legacy::Client::builder(hyper_util::rt::TokioExecutor::new()).build_http::<Full<axum::body::Bytes>>();
        let batch = json!({"requests": vec![prediction_request(); 40], "fields": ["max_activation"]}).to_string();
        let single = prediction_request().to_string();
        let calls = [("/v1/predictions:batch", &batch, Some(40), "gzip"), ("/v1/predictions:batch", &batch, Some(40), "identity"), ("/v1/predictions:batch", &batch, Some(40), "gzip"), ("/v1/predictions?fields=max_activation", &single, None, "gzip")];
        for (path, body, results, encoding) in calls {
            let req = axum::http::Request::post(format!("http://{addr}{path}"))
                .header("authorization", format!("Bearer {READ}"))
                .header("content-type", "application/json")
                .header("accept-encoding", encoding)
                .body(Full::new(axum::body::Bytes::from(body.clone())))
                .unwrap();
            let resp = client.request(req).await.unwrap();
            assert_eq!(resp.status(), 200, "{path}");
            let gzipped = resp.headers().get("content-encoding").is_some_and(|v| v == "gzip");
            assert_eq!(gzipped, encoding == "gzip", "{path} {encoding}");
            let raw = resp.into_body().collect().await.expect("a whole body").to_bytes();
            let bytes = if gzipped {
                let mut out = Vec::new();
                std::io::Read::read_to_end(&mut flate2::read::GzDecoder::new(&raw[..]), &mut out).expect("a whole gzip stream");
                out
            } else {
                raw.to_vec()
            };
            let v: Value = serde_json::from_slice(&bytes).unwrap();
            match results {
                Some(n) => {
                    let items = v["results"].as_array().unwrap();
                    assert_eq!(items.len(), n);
                    assert!(items.iter().all(|r| r["status"] == 200 && r["body"]["max_activation"].is_number()));
                }
                None => assert!(v["max_activation"].is_number()),
            }
        }
    });
    server.stop();
}
