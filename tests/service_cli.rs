//! The real binary: `token create`, `serve` (logs, graceful shutdown), `retune`
//! (exit status, progress, SIGKILL midway and a re-run, held-back subjects).

#[path = "http_common/mod.rs"]
mod common;

use common::*;
use legforce::api::extract::token_hash;
use legforce::store::sqlite::SqliteStore;
use legforce::store::{Scope, Store};
use std::io::{BufRead, BufReader, Read};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_legforce"));
    c.env_remove("LEGFORCE_DB");
    c
}

fn file_bytes(paths: &[std::path::PathBuf]) -> Vec<u8> {
    paths.iter().filter_map(|p| std::fs::read(p).ok()).flatten().collect()
}

fn contains(hay: &[u8], needle: &str) -> bool {
    hay.windows(needle.len()).any(|w| w == needle.as_bytes())
}

#[test]
fn token_create_prints_the_token_once_and_the_database_holds_only_its_hash() {
    let dir = temp_dir("token");
    let db = dir.join("t.db");
    let out = bin().args(["token", "create", "--scope", "write", "--db"]).arg(&db).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let token = String::from_utf8(out.stdout).unwrap().trim().to_string();
    assert!(token.starts_with("lf_") && token.len() == 3 + 64, "{token}");
    let store = SqliteStore::open(&db).unwrap();
    assert_eq!(store.token_scope(&token_hash(&token)).unwrap(), Some(Scope::Write));
    let raw = file_bytes(&[db.clone(), dir.join("t.db-wal")]);
    assert!(!contains(&raw, &token), "the token is stored in clear");
    assert!(!contains(&raw, &token[3..]), "the token's random part is stored in clear");
    // A bad scope is refused, and the env var is the fallback database.
    let out = bin().args(["token", "create", "--scope", "root"]).env("LEGFORCE_DB", &db).output().unwrap();
    assert!(!out.status.success());
    let out = bin().args(["token", "create", "--scope", "read"]).env("LEGFORCE_DB", &db).output().unwrap();
    assert!(out.status.success());
    let t2 = String::from_utf8(out.stdout).unwrap().trim().to_string();
    assert_eq!(store.token_scope(&token_hash(&t2)).unwrap(), Some(Scope::Read));
    // Neither --db nor LEGFORCE_DB: ./legforce.db.
    let out = bin().args(["token", "create", "--scope", "admin"]).current_dir(&dir).output().unwrap();
    assert!(out.status.success());
    let t3 = String::from_utf8(out.stdout).unwrap().trim().to_string();
    let local = SqliteStore::open(&dir.join("legforce.db")).unwrap();
    assert_eq!(local.token_scope(&token_hash(&t3)).unwrap(), Some(Scope::Admin));
}

struct Serving {
    child: Child,
    addr: std::net::SocketAddr,
}

fn spawn_serve(db: &Path, extra: &[&str]) -> Serving {
    let mut child = bin()
        .args(["serve", "--addr", "127.0.0.1:0", "--db"])
        .arg(db)
        .args(extra)
        .env("LEGFORCE_LOG", "trace")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(child.stdout.as_mut().unwrap()).read_line(&mut line).unwrap();
    let addr = line.trim().strip_prefix("listening on ").unwrap_or_else(|| panic!("{line:?}")).parse().unwrap();
    Serving { child, addr }
}

fn sigterm(child: &Child) {
    let ok = Command::new("kill").args(["-TERM", &child.id().to_string()]).status().unwrap().success();
    assert!(ok);
}

#[test]
fn serve_seeds_once_never_logs_tokens_and_stops_gracefully_on_sigterm() {
    let dir = temp_dir("serve");
    let db = dir.join("s.db");
    store_with_tokens(&db);
    let mut s = spawn_serve(&db, &["--seed-subjects"]);
    let list = http(s.addr, "GET", "/v1/subjects", Some(READ), None);
    assert_eq!(list.body["subjects"].as_array().unwrap().len(), 12);
    assert_eq!(list.body["subjects"][0]["name"], "subject01");
    let sessions = http(s.addr, "GET", "/v1/subjects/1/sessions", Some(READ), None);
    assert_eq!(sessions.body["sessions"][0]["trials"].as_array().unwrap().len(), 12);
    assert_eq!(http(s.addr, "POST", "/v1/subjects", Some(WRITE), Some(&subject_body().to_string())).status, 201);
    assert_eq!(http(s.addr, "GET", "/v1/subjects", Some("lf_wrong_token_value"), None).status, 401);
    sigterm(&s.child);
    let status = s.child.wait().unwrap();
    assert!(status.success(), "{status:?}");
    let mut logs = String::new();
    s.child.stderr.take().unwrap().read_to_string(&mut logs).unwrap();
    assert!(logs.contains("/v1/subjects"), "requests are logged: {logs}");
    assert!(logs.contains("stored the study's 12 subjects"));
    for t in [READ, WRITE, "lf_wrong_token_value"] {
        assert!(!logs.contains(t), "a token appears in the log");
    }
    // Second start on the same database: nothing seeded, still 13 subjects.
    let mut s = spawn_serve(&db, &["--seed-subjects"]);
    let list = http(s.addr, "GET", "/v1/subjects", Some(READ), None);
    assert_eq!(list.body["subjects"].as_array().unwrap().len(), 13);
    sigterm(&s.child);
    assert!(s.child.wait().unwrap().success());
    let mut logs = String::new();
    s.child.stderr.take().unwrap().read_to_string(&mut logs).unwrap();
    assert!(logs.contains("nothing seeded"), "{logs}");
}

/// Seeds the 12 study subjects, then `extra` copies of subject 1 (one session each), in bulk.
fn seeded_db(dir: &Path, extra: usize) -> std::path::PathBuf {
    let db = dir.join("r.db");
    let store = SqliteStore::open(&db).unwrap();
    legforce::cli::service::seed_subjects(&store).unwrap();
    drop(store);
    let c = rusqlite::Connection::open(&db).unwrap();
    c.execute_batch("BEGIN").unwrap();
    for _ in 0..extra {
        c.execute_batch(
            "INSERT INTO subjects (name, label, mass_kg, stature_cm, hip_to_hip_cm, femur_cm, leg_cm, created_at, updated_at)
               SELECT name || '-copy', label, mass_kg, stature_cm, hip_to_hip_cm, femur_cm, leg_cm, created_at, updated_at FROM subjects WHERE id = 1;
             INSERT INTO sessions (subject_id, session_date, body, created_at)
               SELECT last_insert_rowid(), session_date, body, created_at FROM sessions WHERE subject_id = 1;",
        )
        .unwrap();
    }
    c.execute_batch("COMMIT").unwrap();
    db
}

fn run_retune(db: &Path) -> (bool, String) {
    let out = bin().args(["retune", "--db"]).arg(db).output().unwrap();
    (out.status.success(), String::from_utf8(out.stdout).unwrap())
}

#[test]
fn retune_prints_progress_and_exits_nonzero_exactly_when_a_subject_failed() {
    let dir = temp_dir("retune");
    let db = seeded_db(&dir, 0);
    let (ok, out) = run_retune(&db);
    assert!(out.contains("12 subjects to tune"), "{out}");
    let progress: Vec<&str> = out.lines().filter(|l| l.starts_with('[')).collect();
    assert_eq!(progress.len(), 12, "{out}");
    assert!(progress[11].starts_with("[12/12]"));
    let failed = progress.iter().any(|l| l.contains(": failed"));
    assert_eq!(ok, !failed, "{out}");
    let store = SqliteStore::open(&db).unwrap();
    let stale = store.stale_subjects().unwrap().len();
    if ok {
        assert_eq!(stale, 0);
        let (ok2, out2) = run_retune(&db);
        assert!(ok2 && out2.contains("0 subjects to tune"), "{out2}");
    } else {
        // The failed subjects are held back, not stale.
        assert_eq!(stale, 0);
        assert_eq!(store.held_subjects().unwrap().len(), progress.iter().filter(|l| l.contains(": failed")).count());
    }
}

fn run_retune_full(db: &Path) -> (Option<i32>, String, String) {
    let out = bin().args(["retune", "--db"]).arg(db).output().unwrap();
    (out.status.code(), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

/// A 10 kg subject (which the API refuses today, but an older version stored) written
/// by SQL: reported once as a new failure, then held back night after night without
/// failing the job, and tried again when a new session or an edit changes its data.
#[test]
fn retune_reports_a_bad_subject_once_then_holds_it_back_until_its_data_change() {
    let dir = temp_dir("retune-hold");
    let db = seeded_db(&dir, 0);
    let c = rusqlite::Connection::open(&db).unwrap();
    c.execute_batch(
        "INSERT INTO subjects (name, label, mass_kg, stature_cm, hip_to_hip_cm, femur_cm, leg_cm, created_at, updated_at)
           SELECT 'ten-kg', label, 10, stature_cm, hip_to_hip_cm, femur_cm, leg_cm, created_at, updated_at FROM subjects WHERE id = 1;
         INSERT INTO sessions (subject_id, session_date, body, created_at)
           SELECT last_insert_rowid(), session_date, body, created_at FROM sessions WHERE subject_id = 1;",
    )
    .unwrap();
    let bad: i64 = c.query_row("SELECT id FROM subjects WHERE name = 'ten-kg'", [], |r| r.get(0)).unwrap();
    let store = SqliteStore::open(&db).unwrap();

    // First night: a new failure; exit 1 naming the subject; the others are tuned.
    let (code, out, err) = run_retune_full(&db);
    assert_eq!(code, Some(1), "{out}{err}");
    assert!(out.contains("13 subjects to tune, 0 held back"), "{out}");
    assert!(out.contains(&format!("subject {bad}: failed: ")) && out.contains("mass_kg"), "the reason names the field: {out}");
    let err_lines: Vec<&str> = err.lines().collect();
    assert_eq!(err_lines.len(), 1, "{err}");
    assert!(err_lines[0].contains(&format!("(subject {bad})")), "{err}");
    for s in store.list_subjects(0, 100).unwrap() {
        assert_eq!(store.current_profile(s.id).unwrap().is_some(), s.id != bad, "subject {}", s.id);
    }

    // The next nights: exit 0, the subject listed as held back with the time and reason.
    let hold = store.held_subjects().unwrap();
    assert_eq!(hold.len(), 1);
    let expected = format!("subject {bad}: held back since {}: {}; re-tuned when its data change", hold[0].failed_at, hold[0].reason);
    for _ in 0..2 {
        let (code, out, err) = run_retune_full(&db);
        assert_eq!(code, Some(0), "{out}{err}");
        assert!(out.lines().any(|l| l == expected), "{expected:?} not in\n{out}");
        assert!(out.contains("0 subjects to tune, 1 held back"), "{out}");
        assert!(!out.lines().any(|l| l.starts_with('[')), "a held subject is not tuned: {out}");
    }

    // A new session: tried again; still 10 kg, so a new failure on new data.
    c.execute(
        "INSERT INTO sessions (subject_id, session_date, body, created_at) SELECT ?1, session_date, body, created_at FROM sessions WHERE subject_id = 1",
        [bad],
    )
    .unwrap();
    let (code, out, _) = run_retune_full(&db);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("1 subjects to tune, 0 held back") && out.contains(&format!("[1/1] subject {bad}: failed: ")), "{out}");
    assert_eq!(run_retune_full(&db).0, Some(0));

    // An edit of the row that fixes the mass: tuned, and no longer held.
    c.execute("UPDATE subjects SET mass_kg = 70 WHERE id = ?1", [bad]).unwrap();
    let (code, out, err) = run_retune_full(&db);
    assert_eq!(code, Some(0), "{out}{err}");
    assert!(out.contains(&format!("[1/1] subject {bad}: succeeded (profile ")), "{out}");
    assert!(store.held_subjects().unwrap().is_empty());
    let (code, out, _) = run_retune_full(&db);
    assert!(code == Some(0) && out.contains("0 subjects to tune, 0 held back"), "{out}");
}

/// kill -9 mid-run (the SQLite file must stay sound and the run resumable), then a
/// re-run; the server marks the killed run interrupted. Works with or without the engine.
#[test]
fn retune_killed_midway_leaves_a_sound_database_and_a_resumable_run() {
    let dir = temp_dir("retune-kill");
    // Enough subjects that the progress output overflows the pipe: the child cannot finish unread.
    let db = seeded_db(&dir, 5000);
    let (killed_run, _) = kill_retune_after(&db, 3);
    let store = SqliteStore::open(&db).unwrap();
    let c = rusqlite::Connection::open(&db).unwrap();
    let check: String = c.query_row("PRAGMA integrity_check", [], |r| r.get(0)).unwrap();
    assert_eq!(check, "ok");
    // Every subject has at most one profile, never one per attempt.
    let dup: i64 = c.query_row("SELECT count(*) FROM (SELECT subject_id FROM strength_profiles GROUP BY subject_id HAVING count(*) > 1)", [], |r| r.get(0)).unwrap();
    assert_eq!(dup, 0);
    let run = killed_run.expect("retune finished before the kill");
    let r = store.get_run(run).unwrap();
    assert_eq!(r.status, "running");
    assert!(r.subjects.iter().any(|s| s.status == "pending"), "killed midway");
    let mut s = spawn_serve(&db, &[]);
    sigterm(&s.child);
    assert!(s.child.wait().unwrap().success());
    assert_eq!(store.get_run(run).unwrap().status, "interrupted");
    // What the killed run finished stays done; everything else is left for the next run.
    let succeeded = r.subjects.iter().filter(|s| s.status == "succeeded").count();
    // Without the engine every finished subject failed and is held back, not stale.
    let failed = r.subjects.iter().filter(|s| s.status == "failed").count();
    assert_eq!(store.stale_subjects().unwrap().len(), 12 + 5000 - succeeded - failed);
    let next = legforce::api::tuning::start_run(&store).unwrap();
    assert_eq!(next.subjects.len(), 12 + 5000 - succeeded);
}

/// Spawns `retune`, SIGKILLs it after `after` progress lines; returns the run id (None
/// if it finished first) and the subjects reported succeeded before the kill.
fn kill_retune_after(db: &Path, after: usize) -> (Option<i64>, Vec<(i64, i64)>) {
    let mut child = bin().args(["retune", "--db"]).arg(db).stdout(Stdio::piped()).stderr(Stdio::null()).spawn().unwrap();
    let mut reader = BufReader::new(child.stdout.take().unwrap());
    let mut line = String::new();
    reader.read_line(&mut line).unwrap();
    let run: i64 = line.split_whitespace().nth(2).unwrap().trim_end_matches(':').parse().unwrap();
    let mut succeeded = vec![];
    let mut seen = 0;
    let start = Instant::now();
    while seen < after && start.elapsed() < Duration::from_secs(60) {
        line.clear();
        if reader.read_line(&mut line).unwrap() == 0 {
            break;
        }
        if line.starts_with('[') {
            seen += 1;
            // "[k/n] subject S: succeeded (profile P)"
            if let Some(rest) = line.split("subject ").nth(1) {
                let sid: i64 = rest.split(':').next().unwrap().parse().unwrap();
                if let Some(p) = rest.split("(profile ").nth(1) {
                    succeeded.push((sid, p.trim().trim_end_matches(')').parse().unwrap()));
                }
            }
        }
    }
    let finished = child.try_wait().unwrap().is_some();
    child.kill().unwrap(); // SIGKILL
    let status = child.wait().unwrap();
    let killed = !finished && !status.success();
    (killed.then_some(run), succeeded)
}

/// kill -9 during `retune`, re-run: every profile reported before the kill is kept, the
/// re-run tunes the rest, and no subject ends with two profiles. Needs tune_value.
#[test]
fn retune_sigkill_midway_loses_and_duplicates_no_profile_with_the_engine() {
    let dir = temp_dir("retune-kill-engine");
    let db = seeded_db(&dir, 300);
    let (killed, succeeded) = kill_retune_after(&db, 20);
    assert!(killed.is_some(), "the run finished before the kill; add subjects");
    assert!(!succeeded.is_empty(), "no subject succeeded before the kill (is tune_value implemented?)");
    let store = SqliteStore::open(&db).unwrap();
    for &(sid, pid) in &succeeded {
        assert_eq!(store.current_profile(sid).unwrap().unwrap().id, pid, "profile of subject {sid} lost");
    }
    let (ok, out) = run_retune(&db);
    assert!(ok, "{out}");
    assert!(store.stale_subjects().unwrap().is_empty());
    let subjects = store.list_subjects(0, 1000).unwrap();
    assert_eq!(subjects.len(), 312);
    for s in subjects {
        let profiles = store.list_profiles(s.id, 0, 10).unwrap();
        assert_eq!(profiles.len(), 1, "subject {}", s.id);
        let newest = store.newest_session(s.id).unwrap().unwrap();
        assert_eq!(profiles[0].session_ids, vec![newest.id]);
    }
    for &(sid, pid) in &succeeded {
        assert_eq!(store.current_profile(sid).unwrap().unwrap().id, pid);
    }
}
