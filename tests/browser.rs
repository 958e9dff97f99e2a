//! The results page and /docs in a real browser: Debian's headless Chromium driven
//! through chromium-driver (WebDriver, fantoccini). It loads `/`, enters a token and the
//! README's example (prefilled), and checks that the 35 bars and the leg drawing carry
//! the API's own numbers, then that /docs shows the prediction endpoint. Screenshots:
//! `UPDATE_SCREENSHOTS=1` writes them to docs/screenshots/ (otherwise to a temp dir).
//!
//! Without /usr/bin/chromium and /usr/bin/chromedriver it fails under CI=true (.ci/run
//! installs both) and says it did not run elsewhere.

#[path = "http_common/mod.rs"]
mod common;

use common::*;
use fantoccini::{ClientBuilder, Locator};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

const CHROMIUM: &str = "/usr/bin/chromium";
const DRIVER: &str = "/usr/bin/chromedriver";

struct Driver(Child);

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port()
}

fn start_driver() -> (Driver, u16) {
    let port = free_port();
    let child = Command::new(DRIVER).arg(format!("--port={port}")).stdout(Stdio::null()).stderr(Stdio::null()).spawn().expect("chromedriver starts");
    let t = Instant::now();
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        assert!(t.elapsed() < Duration::from_secs(20), "chromedriver did not listen on {port}");
        std::thread::sleep(Duration::from_millis(100));
    }
    (Driver(child), port)
}

fn shots_dir() -> PathBuf {
    if std::env::var_os("UPDATE_SCREENSHOTS").is_some() {
        let d = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/screenshots");
        std::fs::create_dir_all(&d).unwrap();
        d
    } else {
        temp_dir("browser-shots")
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * b.abs().max(1.0)
}

#[test]
fn results_page_and_docs_in_headless_chromium() {
    if !Path::new(CHROMIUM).exists() || !Path::new(DRIVER).exists() {
        let msg = format!("{CHROMIUM} or {DRIVER} missing: apt-get install chromium chromium-driver (.ci/run does)");
        if std::env::var("CI").is_ok_and(|v| v == "true") {
            panic!("{msg}");
        }
        eprintln!("browser test NOT RUN: {msg}");
        return;
    }
    let dir = temp_dir("browser");
    let server = Server::start(&dir.join("t.db"));
    let base = format!("http://{}", server.addr);
    // What the API answers for the README's example (the page's prefilled request).
    let api = http(server.addr, "POST", "/v1/predictions", Some(READ), Some(&prediction_request().to_string()));
    assert_eq!(api.status, 200, "{}", api.text);
    let p = api.body;
    let posture = p["model_posture_deg"]["right"].clone();
    let geo_req = json!({"side": "right", "posture_deg": posture, "segment_lengths_m": p["subject"]["segment_lengths_m"]});
    let geo = http(server.addr, "POST", "/v1/leg-geometry", Some(READ), Some(&geo_req.to_string()));
    assert_eq!(geo.status, 200, "{}", geo.text);
    // A stored subject with a session and two profile versions, for the page's second view.
    let created = http(server.addr, "POST", "/v1/subjects", Some(WRITE), Some(&subject_body().to_string()));
    assert_eq!(created.status, 201, "{}", created.text);
    let sid = created.body["id"].as_i64().unwrap();
    let mut profiles = Vec::new();
    for date in ["2026-01-31", "2026-02-14"] {
        let r = http(server.addr, "POST", &format!("/v1/subjects/{sid}/sessions"), Some(WRITE), Some(&session_body(date).to_string()));
        assert_eq!(r.status, 201, "{}", r.text);
        let t = http(server.addr, "POST", &format!("/v1/subjects/{sid}/strength-tuning"), Some(WRITE), None);
        assert_eq!(t.status, 201, "{}", t.text);
        profiles.push(t.body);
    }
    let shots = shots_dir();
    let (_driver, port) = start_driver();
    let profile = temp_dir("chromium-profile");
    let rt = tokio::runtime::Builder::new_current_thread().enable_all().build().unwrap();
    rt.block_on(async {
        let mut caps = serde_json::Map::new();
        caps.insert(
            "goog:chromeOptions".into(),
            json!({"binary": CHROMIUM, "args": ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-dev-shm-usage", "--window-size=1280,1800",
                format!("--user-data-dir={}", profile.display())]}),
        );
        let c = ClientBuilder::new(hyper_util::client::legacy::connect::HttpConnector::new())
            .capabilities(caps)
            .connect(&format!("http://127.0.0.1:{port}"))
            .await
            .expect("a chromium session");
        c.goto(&format!("{base}/")).await.unwrap();
        c.find(Locator::Id("token")).await.unwrap().send_keys(READ).await.unwrap();
        c.find(Locator::Id("save-token")).await.unwrap().click().await.unwrap();
        // The token is in session storage, not in the URL or the field.
        let stored = c.execute("return sessionStorage.getItem('legforce.token')", vec![]).await.unwrap();
        assert_eq!(stored, json!(READ));
        assert!(!c.current_url().await.unwrap().as_str().contains(READ));
        c.find(Locator::Id("predict")).await.unwrap().click().await.unwrap();
        let t = Instant::now();
        loop {
            let state = c.execute("return document.body.getAttribute('data-state')", vec![]).await.unwrap();
            if state == json!("done") {
                break;
            }
            if state == json!("error") {
                let s = c.find(Locator::Id("status")).await.unwrap().text().await.unwrap();
                panic!("the page failed: {s}");
            }
            assert!(t.elapsed() < Duration::from_secs(60), "the page did not finish");
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
        let bars = c
            .execute(
                "return [...document.querySelectorAll('svg.bars rect.force-bar')].map(r => [r.dataset.side, r.dataset.muscle, Number(r.dataset.forceN), r.dataset.group, Number(r.getAttribute('width'))])",
                vec![],
            )
            .await
            .unwrap();
        let bars = bars.as_array().unwrap();
        assert_eq!(bars.len(), 35, "one-foot braking solves the right leg: 35 bars");
        let muscles: Vec<&Value> = p["muscles"].as_array().unwrap().iter().collect();
        let mut last = f64::INFINITY;
        for b in bars {
            let (side, name, force) = (b[0].as_str().unwrap(), b[1].as_str().unwrap(), b[2].as_f64().unwrap());
            let m = muscles.iter().find(|m| m["side"] == side && m["name"] == name).unwrap_or_else(|| panic!("bar {name} is not in the answer"));
            assert!(close(force, m["force_N"].as_f64().unwrap()), "{name}: bar {force} N, API {}", m["force_N"]);
            assert_eq!(b[3].as_str().unwrap(), m["group"].as_str().unwrap_or("none"), "{name}");
            assert!(force <= last, "bars sorted by force");
            last = force;
        }
        // Bar widths are proportional to the forces.
        let (f0, w0) = (bars[0][2].as_f64().unwrap(), bars[0][4].as_f64().unwrap());
        for b in bars.iter().filter(|b| b[2].as_f64().unwrap() > 1.0) {
            assert!((b[4].as_f64().unwrap() / w0 - b[2].as_f64().unwrap() / f0).abs() < 1e-6, "{b}");
        }
        let acts = c.execute("return [...document.querySelectorAll('svg.bars rect.activation-bar')].map(r => [r.dataset.muscle, Number(r.dataset.activation)])", vec![]).await.unwrap();
        assert_eq!(acts.as_array().unwrap().len(), 35);
        for a in acts.as_array().unwrap() {
            let m = muscles.iter().find(|m| m["side"] == "right" && m["name"] == a[0]).unwrap();
            assert!(close(a[1].as_f64().unwrap(), m["activation"].as_f64().unwrap()), "{a}");
        }
        let level = c.execute("return Number(document.querySelector('svg.bars line.minmax-level').dataset.level)", vec![]).await.unwrap();
        assert!(close(level.as_f64().unwrap(), p["max_activation"].as_f64().unwrap()));
        // The leg drawing: body origins from /v1/leg-geometry, every muscle drawn with its activation.
        let joints = c.execute("return [...document.querySelectorAll('svg.leg-view circle.joint')].map(e => [e.dataset.body, Number(e.dataset.xM), Number(e.dataset.yM)])", vec![]).await.unwrap();
        let gb = geo.body["bodies"].as_array().unwrap();
        assert_eq!(joints.as_array().unwrap().len(), gb.len());
        for (j, b) in joints.as_array().unwrap().iter().zip(gb) {
            assert_eq!(j[0], b["name"]);
            assert!(close(j[1].as_f64().unwrap(), b["origin_m"][0].as_f64().unwrap()) && close(j[2].as_f64().unwrap(), b["origin_m"][1].as_f64().unwrap()), "{j} vs {b}");
        }
        let paths = c.execute("return [...document.querySelectorAll('svg.leg-view polyline.muscle-path')].map(e => [e.dataset.muscle, Number(e.dataset.activation), e.getAttribute('points').split(' ').length])", vec![]).await.unwrap();
        let paths = paths.as_array().unwrap();
        let drawn: std::collections::BTreeSet<&str> = paths.iter().map(|x| x[0].as_str().unwrap()).collect();
        assert_eq!(drawn.len(), 35, "every muscle drawn");
        let elements: usize = geo.body["muscles"].as_array().unwrap().iter().map(|m| m["paths_m"].as_array().unwrap().len()).sum();
        assert_eq!(paths.len(), elements, "one polyline per OpenSim element");
        for x in paths {
            let m = muscles.iter().find(|m| m["side"] == "right" && m["name"] == x[0]).unwrap();
            assert!(close(x[1].as_f64().unwrap(), m["activation"].as_f64().unwrap()), "{x}");
            assert!(x[2].as_u64().unwrap() >= 2);
        }
        let summary = c.find(Locator::Id("max-activation")).await.unwrap().attr("data-value").await.unwrap().unwrap();
        assert!(close(summary.parse().unwrap(), p["max_activation"].as_f64().unwrap()));
        c.execute("document.getElementById('results').scrollIntoView()", vec![]).await.unwrap();
        let png = c.screenshot().await.unwrap();
        std::fs::write(shots.join("results.png"), &png).unwrap();

        // The second view: the stored subject's profile history and the report's figures.
        c.find(Locator::Id("load-subjects")).await.unwrap().click().await.unwrap();
        let t = Instant::now();
        let points = loop {
            let v = c.execute("return [...document.querySelectorAll('svg.profile-chart circle.profile-point')].map(e => [e.dataset.group, Number(e.dataset.version), Number(e.dataset.value)])", vec![]).await.unwrap();
            if v.as_array().is_some_and(|a| !a.is_empty()) {
                break v;
            }
            assert!(t.elapsed() < Duration::from_secs(20), "no profile chart: {}", c.find(Locator::Id("subjects-status")).await.unwrap().text().await.unwrap());
            tokio::time::sleep(Duration::from_millis(100)).await;
        };
        let points = points.as_array().unwrap();
        assert_eq!(points.len(), 4 * profiles.len(), "a point per group and version: {points:?}");
        for pt in points {
            let (g, version, value) = (pt[0].as_str().unwrap(), pt[1].as_i64().unwrap(), pt[2].as_f64().unwrap());
            let api = profiles.iter().find(|p| p["version"] == version).unwrap_or_else(|| panic!("version {version} drawn but not stored"));
            assert!(close(value, api["group_factors"][g].as_f64().unwrap()), "{g} v{version}: drawn {value}, API {}", api["group_factors"][g]);
        }
        let rows = c.execute("return document.querySelectorAll('#profile-table tr').length", vec![]).await.unwrap();
        assert_eq!(rows.as_u64(), Some(1 + profiles.len() as u64), "a header and a row per version");
        let figures = c.execute("return [...document.querySelectorAll('#figures img.figure')].map(i => [i.getAttribute('src'), i.complete && i.naturalWidth > 0])", vec![]).await.unwrap();
        let figures = figures.as_array().unwrap();
        assert_eq!(figures.len(), 4, "{figures:?}");
        for f in figures {
            assert_eq!(f[1], json!(true), "figure {} did not load", f[0]);
        }
        // The stored subject in the request, predicted by its current profile (version 2).
        c.find(Locator::Id("use-subject")).await.unwrap().click().await.unwrap();
        let body: Value = serde_json::from_str(c.find(Locator::Id("body")).await.unwrap().prop("value").await.unwrap().unwrap().as_str()).unwrap();
        assert_eq!((body["subject_id"].as_i64(), body["profile"].as_str()), (Some(sid), Some("current")));
        assert!(body.get("subject").is_none() && body.get("strength").is_none(), "{body}");
        c.execute("document.body.removeAttribute('data-state')", vec![]).await.unwrap();
        c.find(Locator::Id("predict")).await.unwrap().click().await.unwrap();
        let t = Instant::now();
        loop {
            let state = c.execute("return document.body.getAttribute('data-state')", vec![]).await.unwrap();
            if state == json!("done") {
                break;
            }
            assert!(state != json!("error") && t.elapsed() < Duration::from_secs(20), "prediction by profile: {}", c.find(Locator::Id("status")).await.unwrap().text().await.unwrap());
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
        let by_profile = http(server.addr, "POST", "/v1/predictions", Some(READ), Some(&body.to_string()));
        assert_eq!(by_profile.status, 200, "{}", by_profile.text);
        let shown = c.find(Locator::Id("max-activation")).await.unwrap().attr("data-value").await.unwrap().unwrap();
        assert!(close(shown.parse().unwrap(), by_profile.body["max_activation"].as_f64().unwrap()), "{shown}");
        c.execute("document.getElementById('subjects').scrollIntoView()", vec![]).await.unwrap();
        let png = c.screenshot().await.unwrap();
        std::fs::write(shots.join("profiles.png"), &png).unwrap();

        // /docs renders the reference from the served document (offline: the CSP allows this server only).
        c.goto(&format!("{base}/docs")).await.unwrap();
        let t = Instant::now();
        loop {
            let found = c.execute("return [...document.querySelectorAll('.opblock-summary-path')].map(e => e.textContent)", vec![]).await.unwrap();
            let paths: Vec<String> = found.as_array().unwrap().iter().map(|v| v.as_str().unwrap().replace('\u{200b}', "")).collect();
            if paths.iter().any(|s| s == "/v1/predictions") {
                assert!(paths.iter().any(|s| s == "/v1/leg-geometry"), "{paths:?}");
                break;
            }
            assert!(t.elapsed() < Duration::from_secs(30), "/docs did not render the prediction endpoint: {paths:?}");
            tokio::time::sleep(Duration::from_millis(200)).await;
        }
        let png = c.screenshot().await.unwrap();
        std::fs::write(shots.join("docs.png"), &png).unwrap();
        c.close().await.unwrap();
    });
    server.stop();
}
