//! Two `legforce serve` processes on one PostgreSQL database, as two replicas behind a
//! load balancer: 2,000 subject writes from four clients spread over both, one replica
//! SIGKILLed when half are acknowledged (its clients move to the other, as a balancer
//! would send them), and afterwards every acknowledged write is stored with its name;
//! a write only resent because its answer died with the replica may be stored twice,
//! never more often than writes were resent. Needs LEGFORCE_TEST_PG (`.ci/run` starts a server and sets it).

mod cli_common;
mod store_common;

use cli_common::serve;

use serde_json::Value;
use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

const WRITES: usize = 2000;
const CLIENTS: usize = 4;

/// One request on its own connection; `None` when the replica does not answer.
fn request(addr: SocketAddr, method: &str, path: &str, token: &str, body: &str) -> Option<(u16, Value)> {
    let mut s = TcpStream::connect_timeout(&addr, Duration::from_secs(2)).ok()?;
    s.set_read_timeout(Some(Duration::from_secs(10))).ok()?;
    let req = format!("{method} {path} HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer {token}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}", body.len());
    s.write_all(req.as_bytes()).ok()?;
    let mut raw = Vec::new();
    s.read_to_end(&mut raw).ok()?;
    let text = String::from_utf8_lossy(&raw);
    let status: u16 = text.split(' ').nth(1)?.parse().ok()?;
    let body = text.split_once("\r\n\r\n").map(|x| x.1).unwrap_or("");
    Some((status, serde_json::from_str(body).unwrap_or(Value::Null)))
}

#[test]
fn two_replicas_lose_no_acknowledged_write_when_one_is_killed() {
    let Some(db) = store_common::postgres() else { return };
    let url = db.spec();
    let out = cli_common::command().args(["token", "create", "--scope", "write", "--db", &url]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let token = String::from_utf8(out.stdout).unwrap().trim().to_string();
    let (mut a, addr_a) = serve(&url);
    let (mut b, addr_b) = serve(&url);
    let acked: Arc<Mutex<Vec<(i64, String)>>> = Arc::default();
    let next = Arc::new(AtomicUsize::new(0));
    let b_dead = Arc::new(std::sync::atomic::AtomicBool::new(false));
    let lost_in_flight = Arc::new(AtomicUsize::new(0));
    let workers: Vec<_> = (0..CLIENTS)
        .map(|c| {
            let (acked, next, b_dead, lost, token) = (acked.clone(), next.clone(), b_dead.clone(), lost_in_flight.clone(), token.clone());
            std::thread::spawn(move || loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                if i >= WRITES {
                    break;
                }
                let name = format!("replica-write-{i}");
                let body = format!(r#"{{"name":"{name}","anthropometry":{{"mass_kg":74.4,"stature_cm":178.4,"hip_to_hip_cm":16.7,"femur_cm":42.8,"leg_cm":41.2}}}}"#);
                // Half the clients start on each replica; a client whose replica does not
                // answer moves to the other (and counts the write it could not confirm).
                let mut target = if c % 2 == 0 || b_dead.load(Ordering::SeqCst) { addr_a } else { addr_b };
                loop {
                    match request(target, "POST", "/v1/subjects", &token, &body) {
                        Some((201, v)) => {
                            acked.lock().unwrap().push((v["id"].as_i64().unwrap(), name));
                            break;
                        }
                        Some((status, v)) => panic!("write {i}: {status} {v}"),
                        None => {
                            assert_eq!(target, addr_b, "replica A must keep answering");
                            lost.fetch_add(1, Ordering::SeqCst);
                            target = addr_a;
                        }
                    }
                }
            })
        })
        .collect();
    while acked.lock().unwrap().len() < WRITES / 2 {
        std::thread::sleep(Duration::from_millis(2));
    }
    b.kill().unwrap(); // SIGKILL
    b.wait().unwrap();
    b_dead.store(true, Ordering::SeqCst);
    for w in workers {
        w.join().unwrap();
    }
    let acked = acked.lock().unwrap().clone();
    assert_eq!(acked.len(), WRITES, "every write acknowledged by one replica or the other");
    // What the database holds: every acknowledged id with its name, and nothing twice.
    let stored = db.query_i64("SELECT count(*) FROM subjects");
    let distinct_names = db.query_i64("SELECT count(DISTINCT name) FROM subjects");
    // A write whose answer died with replica B and that was sent again to A may be
    // stored twice (a POST has no Idempotency-Key): never more often than writes moved.
    let retried = lost_in_flight.load(Ordering::SeqCst) as i64;
    assert_eq!(distinct_names, WRITES as i64, "every write stored");
    assert!(stored - distinct_names <= retried, "stored {stored} rows for {distinct_names} writes, {retried} resent");
    for (id, name) in &acked {
        let n = db.query_i64(&format!("SELECT count(*) FROM subjects WHERE id = {id} AND name = '{name}'"));
        assert_eq!(n, 1, "acknowledged write {name} (id {id}) is not stored");
    }

    eprintln!("replicas: {WRITES} writes acknowledged over two replicas, B SIGKILLed after {} ({retried} writes moved to A), {stored} rows stored", WRITES / 2);
    a.kill().unwrap();
    a.wait().unwrap();
}
