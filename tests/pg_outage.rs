//! A real PostgreSQL outage under load: the test starts its own server (Debian's
//! PostgreSQL binaries, as `.ci/run` does; as root it runs the server as the `postgres`
//! user), a `legforce serve` process on it, and clients reading subjects and checking
//! /readyz; it stops the server (`pg_ctl stop -m fast`) and starts it again on the same
//! data directory and port. While it is down every answer is 503 problem+json within a
//! second, never a hang or a 500; /readyz is 503 within a second of the stop; after the
//! restart the same process answers 200 again by itself. Needs PostgreSQL's binaries:
//! with CI=true the test fails without them, elsewhere it says it is skipped.

mod cli_common;

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

fn pg_bin() -> Option<PathBuf> {
    let mut dirs: Vec<PathBuf> = std::fs::read_dir("/usr/lib/postgresql").ok()?.filter_map(|e| e.ok()).map(|e| e.path().join("bin")).filter(|d| d.join("initdb").exists() && d.join("pg_ctl").exists()).collect();
    dirs.sort();
    dirs.pop()
}

/// Runs a PostgreSQL binary, as the `postgres` user when this process is root.
fn pg(bin: &Path, tool: &str, args: &[&str]) -> std::process::Output {
    let root = unsafe { libc::geteuid() } == 0;
    let mut c = if root { let mut c = Command::new("runuser"); c.args(["-u", "postgres", "--"]).arg(bin.join(tool)); c } else { Command::new(bin.join(tool)) };
    c.args(args).output().unwrap()
}

fn get(addr: SocketAddr, path: &str, token: &str) -> Option<(u16, String, Duration)> {
    let t = Instant::now();
    let mut s = TcpStream::connect_timeout(&addr, Duration::from_secs(2)).ok()?;
    s.set_read_timeout(Some(Duration::from_secs(5))).ok()?;
    write!(s, "GET {path} HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer {token}\r\nConnection: close\r\n\r\n").ok()?;
    let mut raw = String::new();
    s.read_to_string(&mut raw).ok()?;
    let status = raw.split(' ').nth(1)?.parse().ok()?;
    Some((status, raw, t.elapsed()))
}

#[test]
fn stopping_postgresql_gives_503s_and_restarting_it_restores_service() {
    let Some(bin) = pg_bin() else {
        assert!(std::env::var("CI").map_or(true, |v| v != "true"), "PostgreSQL binaries (/usr/lib/postgresql/*/bin) are missing in CI");
        eprintln!("pg_outage: skipped: no PostgreSQL binaries under /usr/lib/postgresql");
        return;
    };
    let mut b = [0u8; 4];
    getrandom::fill(&mut b).unwrap();
    let dir = std::env::temp_dir().join(format!("legforce-pg-outage-{}-{:x}", std::process::id(), u32::from_le_bytes(b)));
    std::fs::create_dir_all(&dir).unwrap();
    if unsafe { libc::geteuid() } == 0 {
        assert!(Command::new("chown").arg("postgres").arg(&dir).status().unwrap().success(), "chown to postgres");
    }
    let data = dir.join("data");
    let (d, s) = (data.to_str().unwrap(), dir.to_str().unwrap());
    let init = pg(&bin, "initdb", &["-D", d, "-A", "trust", "-U", "postgres", "--no-sync"]);
    assert!(init.status.success(), "initdb: {}", String::from_utf8_lossy(&init.stderr));
    // A port free now (the kernel's choice), for the server to take.
    let port = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
    let opts = format!("-p {port} -k {s} -c listen_addresses=127.0.0.1 -c fsync=off");
    let log = dir.join("server.log");
    let start = || {
        let o = pg(&bin, "pg_ctl", &["-D", d, "-l", log.to_str().unwrap(), "-w", "-o", &opts, "start"]);
        assert!(o.status.success(), "pg_ctl start: {}", String::from_utf8_lossy(&o.stderr));
    };
    let stop = || {
        let o = pg(&bin, "pg_ctl", &["-D", d, "-m", "fast", "-w", "stop"]);
        assert!(o.status.success(), "pg_ctl stop: {}", String::from_utf8_lossy(&o.stderr));
    };
    start();
    let url = format!("postgres://postgres@127.0.0.1:{port}/postgres");
    let out = cli_common::command().args(["token", "create", "--scope", "read", "--db", &url]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let token = String::from_utf8(out.stdout).unwrap().trim().to_string();
    let (mut serve, addr) = cli_common::serve(&url);
    for _ in 0..20 {
        assert_eq!(get(addr, "/v1/subjects", &token).map(|r| r.0), Some(200), "before the outage");
    }

    stop();
    let stopped = Instant::now();
    // /readyz polled on its own, so that the load's answers do not delay the probe.
    let probe = std::thread::spawn(move || {
        while stopped.elapsed() < Duration::from_secs(3) {
            if get(addr, "/readyz", "").map(|r| r.0) == Some(503) {
                return Some(stopped.elapsed());
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        None
    });
    let mut seen = std::collections::BTreeMap::<u16, usize>::new();
    let mut slowest = Duration::ZERO;
    while stopped.elapsed() < Duration::from_secs(3) {
        let (status, raw, took) = get(addr, "/v1/subjects", &token).expect("the replica answers while the database is down");
        *seen.entry(status).or_default() += 1;
        slowest = slowest.max(took);
        assert_ne!(status, 500, "{raw}");
        if status == 503 {
            assert!(raw.contains("application/problem+json"), "{raw}");
        }
    }
    let readyz = probe.join().unwrap().expect("/readyz never answered 503 while the database was down");
    assert!(readyz <= Duration::from_secs(1), "/readyz 503 only after {readyz:?}");
    assert!(seen.get(&503).copied().unwrap_or(0) > 0 && seen.keys().all(|&s| s == 503), "answers while down: {seen:?}");
    assert!(slowest <= Duration::from_millis(1500), "an answer took {slowest:?} while the database was down");

    start();
    let restarted = Instant::now();
    let mut back = None;
    while restarted.elapsed() < Duration::from_secs(15) {
        if get(addr, "/v1/subjects", &token).map(|r| r.0) == Some(200) && get(addr, "/readyz", "").map(|r| r.0) == Some(200) {
            back = Some(restarted.elapsed());
            break;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let back = back.expect("service did not come back within 15 s of the restart");
    eprintln!("pg_outage: /readyz 503 {readyz:?} after the stop; while down {seen:?}, slowest {slowest:?}; 200 again {back:?} after the restart (same process)");
    serve.kill().unwrap();
    serve.wait().unwrap();
    stop();
    let _ = std::fs::remove_dir_all(&dir);
}
