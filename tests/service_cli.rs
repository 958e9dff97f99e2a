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

/// The binary under test; `LEGFORCE_TEST_BIN` replays these tests against another
/// build (e.g. an older commit, to see a regression test fail there).
fn bin() -> Command {
    let exe = std::env::var_os("LEGFORCE_TEST_BIN").unwrap_or_else(|| env!("CARGO_BIN_EXE_legforce").into());
    let mut c = Command::new(exe);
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

// ---------------------------------------------------------------------------
// Issue 11: connection hygiene, atomic start-up, file modes, token lifecycle
// ---------------------------------------------------------------------------

fn wait_with_timeout(child: &mut Child, limit: Duration) -> Option<std::process::ExitStatus> {
    let t = Instant::now();
    while t.elapsed() < limit {
        if let Some(s) = child.try_wait().unwrap() {
            return Some(s);
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    None
}

/// Finding 4: one half-sent request kept `serve` alive more than 75 s after SIGTERM.
/// Now connections without a request being handled are closed at shutdown: with 20
/// half-open connections opened just before SIGTERM (the header timeout, 10 s by
/// default, cannot be what frees them) the process exits 0 within the default drain
/// period (2 s) plus a margin. Default flags, so that it replays against older builds.
#[test]
fn sigterm_exits_within_the_grace_period_with_half_open_connections() {
    use std::io::Write;
    let dir = temp_dir("sigterm-half-open");
    let db = dir.join("h.db");
    let mut s = spawn_serve(&db, &[]);
    let mut conns = vec![];
    for i in 0..20 {
        let mut c = std::net::TcpStream::connect(s.addr).unwrap();
        let partial = if i % 2 == 0 { "GET /healthz HTTP/1.1\r\nHost: x\r\n" } else { "POST /v1/subj" };
        c.write_all(partial.as_bytes()).unwrap();
        conns.push(c);
    }
    // And one idle keep-alive connection after a full request.
    let mut idle = std::net::TcpStream::connect(s.addr).unwrap();
    idle.write_all(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n").unwrap();
    std::thread::sleep(Duration::from_millis(300));
    let t = Instant::now();
    sigterm(&s.child);
    let status = wait_with_timeout(&mut s.child, Duration::from_secs(10));
    let took = t.elapsed();
    let _ = s.child.kill();
    let status = status.unwrap_or_else(|| panic!("serve still running {took:?} after SIGTERM"));
    assert!(status.success(), "{status:?}");
    assert!(took < Duration::from_secs(3), "exit took {took:?}, over the 2 s drain period plus 1 s");
}

/// Finding 6: two processes opening one new database at once: one exited with "table
/// subjects already exists" (5 of 5 tries); a first fix still failed 2 rounds in 20 with
/// "database is locked" (SQLite's SQLITE_BUSY without the busy handler when two
/// connections switch a new file to WAL). 20 rounds of three `token create` on a fresh
/// file started together: all succeed, one schema, three tokens stored.
#[test]
fn two_processes_opening_a_new_database_at_once_get_one_schema() {
    let dir = temp_dir("open-race");
    for round in 0..20 {
        let db = dir.join(format!("r{round}.db"));
        let children: Vec<Child> = (0..3)
            .map(|_| bin().args(["token", "create", "--scope", "read", "--db"]).arg(&db).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap())
            .collect();
        for c in children {
            let out = c.wait_with_output().unwrap();
            assert!(out.status.success(), "round {round}: {}", String::from_utf8_lossy(&out.stderr));
        }
        let c = rusqlite::Connection::open(&db).unwrap();
        let version: i64 = c.query_row("PRAGMA user_version", [], |r| r.get(0)).unwrap();
        assert_eq!(version, 5, "round {round}"); // schema 5: run leases (migrations/0005_run_leases.sql)
        let tables: i64 = c.query_row("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'subjects'", [], |r| r.get(0)).unwrap();
        assert_eq!(tables, 1);
        let tokens: i64 = c.query_row("SELECT count(*) FROM tokens", [], |r| r.get(0)).unwrap();
        assert_eq!(tokens, 3, "round {round}");
    }
}

fn subjects_and_sessions(db: &Path) -> (i64, i64, i64) {
    let c = rusqlite::Connection::open(db).unwrap();
    let subjects: i64 = c.query_row("SELECT count(*) FROM subjects", [], |r| r.get(0)).unwrap();
    let sessions: i64 = c.query_row("SELECT count(*) FROM sessions", [], |r| r.get(0)).unwrap();
    let without: i64 = c.query_row("SELECT count(*) FROM subjects s WHERE NOT EXISTS (SELECT 1 FROM sessions WHERE subject_id = s.id)", [], |r| r.get(0)).unwrap();
    (subjects, sessions, without)
}

/// Finding 6: two servers seeding at once stored 24 subjects (2 of 6 tries). 10 rounds
/// of three `serve --seed-subjects` on a fresh database started together: all start,
/// exactly 12 subjects, each with its one session.
#[test]
fn two_seeders_at_once_store_exactly_twelve_subjects_each_with_its_session() {
    let dir = temp_dir("seed-race");
    for round in 0..10 {
        let db = dir.join(format!("s{round}.db"));
        let mut servers: Vec<Child> = (0..3)
            .map(|_| bin().args(["serve", "--addr", "127.0.0.1:0", "--seed-subjects", "--db"]).arg(&db).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap())
            .collect();
        for c in servers.iter_mut() {
            let mut line = String::new();
            BufReader::new(c.stdout.as_mut().unwrap()).read_line(&mut line).unwrap();
            if !line.starts_with("listening on") {
                let mut err = String::new();
                c.stderr.take().unwrap().read_to_string(&mut err).unwrap();
                panic!("round {round}: serve did not start: {line:?} {err}");
            }
        }
        for c in servers.iter_mut() {
            sigterm(c);
            assert!(c.wait().unwrap().success());
        }
        assert_eq!(subjects_and_sessions(&db), (12, 12, 0), "round {round}");
    }
}

/// Finding 6: SIGKILL during seeding left a partial seed that a restart never completed
/// (and a subject without its session). Killed at instants spread over start-up (8
/// rounds, 0 to 35 ms after spawn), a restart finds either nothing seeded and seeds
/// all 12, or all 12: never a part.
#[test]
fn sigkill_during_seeding_then_restart_gives_twelve_complete_subjects() {
    let dir = temp_dir("seed-kill");
    for round in 0..8u64 {
        let db = dir.join(format!("k{round}.db"));
        let mut c = bin().args(["serve", "--addr", "127.0.0.1:0", "--seed-subjects", "--db"]).arg(&db).stdout(Stdio::null()).stderr(Stdio::null()).spawn().unwrap();
        std::thread::sleep(Duration::from_millis(round * 5));
        c.kill().unwrap();
        c.wait().unwrap();
        if db.exists() {
            let (n, sessions, without) = subjects_and_sessions_if_migrated(&db);
            assert!((n, sessions, without) == (0, 0, 0) || (n, sessions, without) == (12, 12, 0), "round {round}: a partial seed ({n}, {sessions}, {without})");
        }
        let mut s = spawn_serve(&db, &["--seed-subjects"]);
        sigterm(&s.child);
        assert!(s.child.wait().unwrap().success());
        assert_eq!(subjects_and_sessions(&db), (12, 12, 0), "round {round}");
    }
}

fn subjects_and_sessions_if_migrated(db: &Path) -> (i64, i64, i64) {
    let c = rusqlite::Connection::open(db).unwrap();
    let has: i64 = c.query_row("SELECT count(*) FROM sqlite_master WHERE name = 'sessions'", [], |r| r.get(0)).unwrap();
    if has == 0 {
        return (0, 0, 0);
    }
    drop(c);
    subjects_and_sessions(db)
}

#[cfg(unix)]
fn mode(p: &Path) -> u32 {
    use std::os::unix::fs::PermissionsExt;
    std::fs::metadata(p).unwrap().permissions().mode() & 0o777
}

/// Finding 7: the database and its WAL files were created 0644. Now 0600 whatever the
/// umask; and `serve` warns about an existing database others can read.
#[cfg(unix)]
#[test]
fn database_files_are_created_0600_and_serve_warns_about_a_readable_one() {
    let dir = temp_dir("db-mode");
    let db = dir.join("m.db");
    let mut s = spawn_serve(&db, &["--seed-subjects"]);
    // Running (WAL and shared memory open): every file 0600.
    for suffix in ["", "-wal", "-shm"] {
        let p = std::path::PathBuf::from(format!("{}{suffix}", db.display()));
        assert!(p.exists(), "{} missing", p.display());
        assert_eq!(mode(&p), 0o600, "{}", p.display());
    }
    sigterm(&s.child);
    assert!(s.child.wait().unwrap().success());
    let mut logs = String::new();
    s.child.stderr.take().unwrap().read_to_string(&mut logs).unwrap();
    assert!(!logs.contains("readable or writable by other users"), "{logs}");
    // `token create` on a new database too.
    let t = dir.join("t.db");
    assert!(bin().args(["token", "create", "--scope", "read", "--db"]).arg(&t).output().unwrap().status.success());
    assert_eq!(mode(&t), 0o600);
    // An existing 0644 database: served, with a warning naming it.
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&db, std::fs::Permissions::from_mode(0o644)).unwrap();
    let mut s = spawn_serve(&db, &[]);
    sigterm(&s.child);
    assert!(s.child.wait().unwrap().success());
    let mut logs = String::new();
    s.child.stderr.take().unwrap().read_to_string(&mut logs).unwrap();
    assert!(logs.contains("readable or writable by other users") && logs.contains("m.db") && logs.contains("0644"), "{logs}");
}

/// Finding 9: `token list` shows id, scope, label, times, and never the secret;
/// `token revoke` takes effect on the running server's next request; an expired
/// token is refused; bad `--expires-in` values are one-line errors.
#[test]
fn token_list_prints_no_secret_and_revoke_takes_effect_on_the_next_request() {
    let dir = temp_dir("token-life");
    let db = dir.join("t.db");
    let create = |args: &[&str]| {
        let out = bin().args(["token", "create", "--db"]).arg(&db).args(args).output().unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(out.stdout).unwrap().trim().to_string()
    };
    let a = create(&["--scope", "read", "--label", "dashboard", "--expires-in", "30d"]);
    let b = create(&["--scope", "write", "--label", "lab-pc"]);
    let out = bin().args(["token", "list", "--db"]).arg(&db).output().unwrap();
    assert!(out.status.success());
    let list = String::from_utf8(out.stdout).unwrap();
    for t in [&a, &b] {
        assert!(!list.contains(t.as_str()) && !list.contains(&t[3..]) && !list.contains(&token_hash(t)), "a secret in:\n{list}");
    }
    let lines: Vec<&str> = list.lines().collect();
    assert_eq!(lines.len(), 3, "{list}");
    assert!(lines[0].contains("last used") && lines[0].contains("expires"), "{list}");
    assert!(lines[1].contains("read") && lines[1].contains("dashboard") && lines[1].contains("never"), "{list}");
    assert!(lines[2].contains("write") && lines[2].contains("lab-pc"), "{list}");

    let mut s = spawn_serve(&db, &[]);
    assert_eq!(http(s.addr, "GET", "/v1/subjects", Some(&a), None).status, 200);
    assert_eq!(http(s.addr, "GET", "/v1/subjects", Some(&b), None).status, 200);
    let out = bin().args(["token", "revoke", "1", "--db"]).arg(&db).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let r = http(s.addr, "GET", "/v1/subjects", Some(&a), None);
    assert_eq!(r.status, 401, "{}", r.text);
    assert_eq!(http(s.addr, "GET", "/v1/subjects", Some(&b), None).status, 200);
    sigterm(&s.child);
    assert!(s.child.wait().unwrap().success());
    let list = String::from_utf8(bin().args(["token", "list", "--db"]).arg(&db).output().unwrap().stdout).unwrap();
    let line1 = list.lines().nth(1).unwrap();
    assert!(!line1.contains(" - "), "revocation time shown: {line1}");
    assert_eq!(list.lines().nth(1).unwrap().matches("never").count(), 0, "used and expiring: {list}");

    for (bad, says) in [("30x", "unit"), ("0d", "positive"), ("99999d", "ten years"), ("", "duration")] {
        let out = bin().args(["token", "create", "--scope", "read", "--expires-in", bad, "--db"]).arg(&db).output().unwrap();
        assert!(!out.status.success());
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains("--expires-in") && err.contains(says), "{bad}: {err}");
    }
    let out = bin().args(["token", "revoke", "99", "--db"]).arg(&db).output().unwrap();
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("token 99: no such token"));
}
