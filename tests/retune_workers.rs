//! Distributed re-tuning: three `legforce retune --join` processes share one run of
//! 200 synthetic subjects on one database, one of them is SIGKILLed while it holds a
//! subject's lease, and the other two finish: every subject tuned exactly once (one
//! profile each, one progress line each), the killed worker's subject taken over
//! after its lease expired, the run's progress at 200 of 200. On SQLite and on
//! PostgreSQL (tests/store_common; the PostgreSQL run needs LEGFORCE_TEST_PG).

mod store_common;

use legforce::api::dto::{from_value, SessionInput, SubjectInput};
use legforce::cli::service::{study_subject_bodies, STUDY_SUBJECTS};
use legforce::store::Store;
use std::collections::BTreeMap;
use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};
use store_common::Db;

both_backends!(three_workers_share_a_run_and_take_over_a_killed_workers_subject);

const SUBJECTS: usize = 200;
/// Short, so the test waits seconds for the takeover; far above one subject's tuning.
const LEASE_S: &str = "3";

/// 200 subjects made from the study's 12 (each with its session), the copies' masses
/// moved by up to ±5 kg so that no two inputs are the same.
fn synthetic_subjects(store: &dyn Store) -> Vec<i64> {
    let mut ids = vec![];
    for i in 0..SUBJECTS {
        let (name, text) = STUDY_SUBJECTS[i % STUDY_SUBJECTS.len()];
        let (mut subject, session) = study_subject_bodies(name, text).unwrap();
        let mass = subject["anthropometry"]["mass_kg"].as_f64().unwrap() + ((i * 37) % 101) as f64 / 10.0 - 5.0;
        subject["anthropometry"]["mass_kg"] = mass.into();
        subject["name"] = format!("synthetic-{i:03}").into();
        let new = from_value::<SubjectInput>(subject).unwrap().validate().unwrap();
        let sess: SessionInput = from_value(session).unwrap();
        sess.validate().unwrap();
        let id = store.create_subject(&new).unwrap().id;
        store.create_session(id, None, &sess.body(), None, None).unwrap();
        ids.push(id);
    }
    ids
}

struct Worker {
    child: Child,
    lines: mpsc::Receiver<String>,
}

fn spawn_worker(db: &Db) -> Worker {
    let exe = env!("CARGO_BIN_EXE_legforce");
    let mut child = Command::new(exe)
        .env_remove("LEGFORCE_DB")
        .args(["retune", "--join", "--lease-secs", LEASE_S, "--db", &db.spec()])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let out = BufReader::new(child.stdout.take().unwrap());
    let (tx, lines) = mpsc::channel();
    std::thread::spawn(move || {
        for line in out.lines().map_while(Result::ok) {
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    Worker { child, lines }
}

/// "[k/n] subject S: succeeded (profile P)" as (k, n, S, status).
fn progress(line: &str) -> Option<(usize, usize, i64, String)> {
    let (counts, rest) = line.strip_prefix('[')?.split_once("] subject ")?;
    let (k, n) = counts.split_once('/')?;
    let (s, status) = rest.split_once(": ")?;
    let status = status.split([' ', ':']).next()?.to_string();
    Some((k.parse().ok()?, n.parse().ok()?, s.parse().ok()?, status))
}

fn three_workers_share_a_run_and_take_over_a_killed_workers_subject(db: &Db) {
    let ids = synthetic_subjects(db.store.as_ref());
    let mut workers: Vec<Worker> = (0..3).map(|_| spawn_worker(db)).collect();
    let mut seen: Vec<Vec<String>> = vec![vec![]; 3];

    // The first line of each: the run it joined; all three the same run.
    let mut runs = vec![];
    for (w, s) in workers.iter().zip(seen.iter_mut()) {
        let first = w.lines.recv_timeout(Duration::from_secs(60)).expect("a worker printed nothing");
        runs.push(first.split_whitespace().nth(2).unwrap().parse::<i64>().unwrap());
        s.push(first);
    }
    assert!(runs.iter().all(|r| *r == runs[0]), "one run: {runs:?}");
    let run = runs[0];
    assert_eq!(db.query_i64("SELECT count(*) FROM tuning_runs"), 1);

    // Kill worker 0 while it holds a lease on a pending subject (after a few results,
    // so it has done work that must be kept). It is stopped (SIGSTOP) before the lease
    // is checked, so that it cannot finish that subject between the check and the kill;
    // a commit it had already sent gets 100 ms to land before the check.
    let victim = workers[0].child.id();
    let mine = format!("SELECT count(*) FROM tuning_run_subjects WHERE run_id = {run} AND status = 'pending' AND claimed_by LIKE '%:{victim}:%'");
    let signal = |sig| {
        // SAFETY: kill(2) on our own child's pid; it has not been waited for, so the pid is its.
        assert_eq!(unsafe { libc::kill(victim as libc::pid_t, sig) }, 0);
    };
    let t = Instant::now();
    loop {
        while let Ok(l) = workers[0].lines.try_recv() {
            seen[0].push(l);
        }
        let done0 = seen[0].iter().filter(|l| l.starts_with('[')).count();
        if done0 >= 3 && db.query_i64(&mine) == 1 {
            signal(libc::SIGSTOP);
            std::thread::sleep(Duration::from_millis(100));
            if db.query_i64(&mine) == 1 {
                break;
            }
            signal(libc::SIGCONT);
        }
        assert!(t.elapsed() < Duration::from_secs(120), "worker 0 never held a lease after 3 results");
        std::thread::sleep(Duration::from_millis(2));
    }
    workers[0].child.kill().unwrap(); // SIGKILL (also of a stopped process): no chance to release its claim
    workers[0].child.wait().unwrap();
    let orphan = db.query_i64(&format!(
        "SELECT subject_id FROM tuning_run_subjects WHERE run_id = {run} AND status = 'pending' AND claimed_by LIKE '%:{victim}:%'"
    ));
    while let Ok(l) = workers[0].lines.try_recv() {
        seen[0].push(l);
    }

    for (w, s) in workers.iter_mut().zip(seen.iter_mut()).skip(1) {
        let status = w.child.wait().unwrap();
        s.extend(w.lines.iter());
        assert!(status.success(), "worker failed: {:?}", s.last());
    }

    // Every subject once across the workers' progress lines; the orphan by a survivor.
    let mut by_subject: BTreeMap<i64, Vec<usize>> = BTreeMap::new();
    let mut last = 0;
    for (w, lines) in seen.iter().enumerate() {
        for p in lines.iter().filter_map(|l| progress(l)) {
            assert_eq!(p.1, SUBJECTS, "progress counts the whole run");
            assert_eq!(p.3, "succeeded", "subject {}", p.2);
            by_subject.entry(p.2).or_default().push(w);
            last = last.max(p.0);
        }
    }
    assert!(by_subject.values().all(|w| w.len() == 1), "a subject reported twice: {:?}", by_subject.iter().filter(|(_, w)| w.len() > 1).collect::<Vec<_>>());
    assert_ne!(by_subject.get(&orphan), Some(&vec![0]), "the killed worker's subject");
    assert!(by_subject.get(&orphan).is_some(), "subject {orphan} was not taken over");
    assert_eq!(last, SUBJECTS, "the run's progress ends at 200");
    // The killed worker may have stored one result it had no time to print.
    assert!(by_subject.len() >= SUBJECTS - 1, "{} reported", by_subject.len());

    let r = db.store.get_run(run).unwrap();
    assert_eq!(r.status, "succeeded");
    assert_eq!(r.subjects.len(), SUBJECTS);
    assert!(r.subjects.iter().all(|s| s.status == "succeeded" && s.profile_id.is_some()));
    for id in ids {
        let profiles = db.store.list_profiles(id, 0, 10).unwrap();
        assert_eq!(profiles.len(), 1, "subject {id}: one profile, tuned once");
        assert_eq!(profiles[0].tuning_run_id, Some(run));
    }
    assert!(db.store.stale_subjects().unwrap().is_empty());
    // The survivors used all three workers' share: the killed one did some of it.
    assert!(by_subject.values().filter(|w| w[0] == 0).count() >= 3);
}
