//! `legforce serve`, `legforce retune`, `legforce token create`, `legforce openapi`.

use crate::api::dto::{from_value, SessionInput, SubjectInput};
use crate::api::extract::token_hash;
use crate::api::{self, tuning, AppState, Limits};
use crate::model::Model;
use crate::store::{RunSubject, Scope, SeedOutcome, Store, TokenRow};
use serde_json::{json, Map, Value};
use std::io::Write;
use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

/// `--db`, else `$LEGFORCE_DB`, else `./legforce.db`.
pub fn db_path(arg: Option<&Path>) -> PathBuf {
    arg.map(Path::to_path_buf)
        .or_else(|| std::env::var_os("LEGFORCE_DB").filter(|v| !v.is_empty()).map(PathBuf::from))
        .unwrap_or_else(|| PathBuf::from("legforce.db"))
}

/// The store `--db` names: a `postgres://` (or `postgresql://`) URL is PostgreSQL,
/// anything else a SQLite file.
pub fn open_store(db: &Path) -> Result<Arc<dyn Store>, String> {
    crate::store::open(db).map_err(|e| format!("{}: {e}", crate::store::display_db(db)))
}

fn init_tracing() {
    let filter = tracing_subscriber::EnvFilter::try_from_env("LEGFORCE_LOG")
        .or_else(|_| tracing_subscriber::EnvFilter::try_from_default_env())
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info,tower_http=info"));
    let _ = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .with_writer(std::io::stderr)
        .try_init();
}

pub struct ServeOptions {
    pub addr: SocketAddr,
    pub db: PathBuf,
    pub seed_subjects: bool,
    pub request_timeout: Duration,
    pub conn: api::ConnLimits,
    pub cors: api::web::CorsOrigins,
}

/// Runs the service until SIGTERM / ctrl-c. Prints `listening on ADDR` on stdout once bound.
pub fn serve(opts: ServeOptions) -> Result<String, String> {
    init_tracing();
    let shared = opts.db.to_str().is_some_and(crate::store::is_postgres_url);
    let existed = shared || opts.db.exists();
    let store = open_store(&opts.db)?;
    let exposed = if shared { vec![] } else { crate::store::sqlite::exposed_db_files(&opts.db) };
    for (file, mode) in exposed {
        tracing::warn!(
            file = %file.display(),
            mode = %format!("{mode:04o}"),
            "database file readable or writable by other users (it holds named subjects' data); chmod 600 it"
        );
    }
    if !existed {
        tracing::info!(db = %opts.db.display(), "database created (mode 0600)");
    }
    let mut conn = opts.conn.clone();
    let (cap, line) = api::fit_connection_cap(conn.max_connections);
    conn.max_connections = cap;
    tracing::info!("{line}");
    // A running run in a shared store may be another replica's: it is left to its
    // leases (a dead worker's subjects are taken over by `retune --join`).
    let interrupted = if shared { 0 } else { store.interrupt_stale_runs().map_err(|e| e.to_string())? };
    if interrupted > 0 {
        tracing::warn!(interrupted, "tuning runs left running by a stopped process marked interrupted (re-run POST /v1/tuning-runs or legforce retune)");
    }
    if opts.seed_subjects {
        let msg = seed_subjects(store.as_ref())?;
        tracing::info!("{msg}");
    }
    let limits = Limits { request_timeout: opts.request_timeout, ..Limits::default() };
    if opts.cors != api::web::CorsOrigins::Off {
        tracing::info!(origins = ?opts.cors, "CORS: browsers let pages from these origins call the API");
    }
    let state = AppState::new(Arc::new(Model::embedded()), store, limits).with_cors(opts.cors.clone());
    let db_shown = crate::store::display_db(&opts.db);
    let rt = tokio::runtime::Builder::new_multi_thread().enable_all().build().map_err(|e| format!("tokio: {e}"))?;
    rt.block_on(async move {
        let shutdown = api::shutdown_signal();
        let listener = tokio::net::TcpListener::bind(opts.addr).await.map_err(|e| format!("{}: {e}", opts.addr))?;
        let local = listener.local_addr().map_err(|e| e.to_string())?;
        println!("listening on {local}");
        let _ = std::io::stdout().flush();
        tracing::info!(addr = %local, db = %db_shown, "legforce serving");
        tracing::info!(
            header_timeout_s = conn.header_timeout.as_secs_f64(),
            max_connections = conn.max_connections,
            shutdown_drain_s = conn.shutdown_drain.as_secs_f64(),
            shutdown_grace_s = conn.shutdown_grace.as_secs_f64(),
            "connection limits"
        );
        api::serve_with(listener, state, conn, shutdown).await.map_err(|e| format!("serve: {e}"))
    })?;
    tracing::info!("stopped");
    Ok(String::new())
}

/// Tunes every stale subject, one committed profile at a time, printing progress and
/// one line per subject held back by an earlier failure on unchanged data. Fails
/// (non-zero exit) only when a subject failed in this run: a held subject was reported
/// by the run that failed it, and failing every night for it would bury new failures.
///
/// With `join`, works on the newest running run if there is one (started by another
/// `retune --join` or a replica), beside its other workers, else starts one; N such
/// processes share one run, each subject claimed with a lease of `lease_s` seconds.
pub fn retune(db: &Path, join: bool, lease_s: Option<f64>) -> Result<String, String> {
    let lease_s = lease_s.unwrap_or(tuning::DEFAULT_LEASE_S);
    if !(lease_s.is_finite() && (1.0..=86_400.0).contains(&lease_s)) {
        return Err(format!("--lease-secs must be from 1 to 86400 seconds, got {lease_s}"));
    }
    let store = open_store(db)?;
    let store = store.as_ref();
    let model = Model::embedded();
    let run = if join { store.join_or_create_run() } else { tuning::start_run(store) }.map_err(|e| e.to_string())?;
    let held: Vec<&RunSubject> = run.subjects.iter().filter(|s| s.status == "held").collect();
    if join {
        let pending = run.subjects.iter().filter(|s| s.status == "pending").count();
        println!("tuning run {} (joined): {} subjects to tune, {pending} pending, {} held back", run.id, run.subjects.len() - held.len(), held.len());
    } else {
        println!("tuning run {}: {} subjects to tune, {} held back", run.id, run.subjects.len() - held.len(), held.len());
    }
    for s in &held {
        let since = s.held_since.as_deref().unwrap_or("(time not recorded)");
        let reason = s.error.as_deref().unwrap_or("(reason not recorded)");
        println!("subject {}: held back since {since}: {reason}; re-tuned when its data change", s.subject_id);
    }
    let _ = std::io::stdout().flush();
    let tuner = |v: &crate::tuning::TuningRequest| crate::tuning::tune_request(&model, v);
    let worker = tuning::Worker::new(lease_s);
    let done = tuning::work_run(store, &tuner, run.id, &worker, &mut |done, total, s| {
        match (&s.profile_id, &s.error) {
            (Some(p), _) => println!("[{done}/{total}] subject {}: {} (profile {p})", s.subject_id, s.status),
            (None, Some(e)) => println!("[{done}/{total}] subject {}: {}: {e}", s.subject_id, s.status),
            (None, None) => println!("[{done}/{total}] subject {}: {}", s.subject_id, s.status),
        }
        let _ = std::io::stdout().flush();
    }, &|| false)
    .map_err(|e| {
        // Alone on the run, this worker's failure ends it; beside others, they finish it.
        if !join {
            let _ = store.finish_run(run.id, "interrupted");
        }
        e.to_string()
    })?;
    let failed: Vec<String> = done.subjects.iter().filter(|s| s.status == "failed").map(|s| format!("subject {}", s.subject_id)).collect();
    let tried = done.subjects.len() - held.len();
    if !failed.is_empty() {
        return Err(format!(
            "tuning run {}: {} of {tried} subjects failed in this run ({}); held back from later runs until their data change",
            done.id,
            failed.len(),
            failed.join(", ")
        ));
    }
    Ok(format!("tuning run {}: {} ({tried} subjects tried, {} held back)", done.id, done.status, held.len()))
}

/// Creates a token; the only time it is shown. The database keeps its SHA-256.
/// `expires_in`: a duration such as `30d`, `12h`, `90m`, `3600s` (none: never expires).
pub fn token_create(db: &Path, scope: &str, label: Option<&str>, expires_in: Option<&str>) -> Result<String, String> {
    let scope = Scope::parse(scope).ok_or_else(|| format!("--scope must be read, write or admin, not {scope:?}"))?;
    let expires_in_s = expires_in.map(|e| parse_duration(e).map_err(|r| format!("--expires-in: {r}"))).transpose()?;
    let store = open_store(db)?;
    let token = new_token()?;
    store.create_token_with(&token_hash(&token), scope, label, expires_in_s).map_err(|e| e.to_string())?;
    Ok(token)
}

/// A new token: `lf_` and 64 hex digits (32 bytes from the OS random source).
pub fn new_token() -> Result<String, String> {
    let mut bytes = [0u8; 32];
    getrandom::fill(&mut bytes).map_err(|e| format!("random: {e}"))?;
    Ok(format!("lf_{}", crate::util::hex(&bytes)))
}

/// Longest token lifetime `--expires-in` and `expires_in` accept: ten years.
pub const MAX_EXPIRES_IN_S: i64 = 10 * 365 * 86_400;

/// `30d`, `12h`, `90m`, `3600s` (also `2w`) as seconds, 1 s to ten years; the reason
/// when it is not one.
pub fn parse_duration(text: &str) -> Result<i64, String> {
    let t = text.trim();
    let unit = t.chars().last().ok_or_else(|| "must be a duration such as 30d, 12h, 90m or 3600s, got an empty string".to_string())?;
    let scale = match unit {
        's' => 1,
        'm' => 60,
        'h' => 3600,
        'd' => 86_400,
        'w' => 7 * 86_400,
        _ => return Err(format!("must be a number with a unit s, m, h, d or w (e.g. 30d, 12h), got {text:?}")),
    };
    let n: i64 = t[..t.len() - 1]
        .parse()
        .ok()
        .filter(|n| *n > 0)
        .ok_or_else(|| format!("must be a positive whole number followed by s, m, h, d or w (e.g. 30d), got {text:?}"))?;
    let s = n.checked_mul(scale).filter(|s| *s <= MAX_EXPIRES_IN_S).ok_or_else(|| format!("must be at most ten years (3650d), got {text:?}"))?;
    Ok(s)
}

/// `legforce token list`: one line per token, never the secret (the database has only its hash).
pub fn token_list(db: &Path) -> Result<String, String> {
    let store = open_store(db)?;
    let rows = store.list_tokens().map_err(|e| e.to_string())?;
    let mut out = format!("{:>4}  {:<5}  {:<24}  {:<24}  {:<24}  {:<24}  {}", "id", "scope", "created", "last used", "expires", "revoked", "label");
    for t in &rows {
        out.push('\n');
        out.push_str(&token_line(t));
    }
    Ok(out)
}

fn token_line(t: &TokenRow) -> String {
    let or = |v: &Option<String>, none: &str| v.clone().unwrap_or_else(|| none.to_string());
    format!(
        "{:>4}  {:<5}  {:<24}  {:<24}  {:<24}  {:<24}  {}",
        t.id,
        t.scope.as_str(),
        t.created_at,
        or(&t.last_used_at, "never"),
        or(&t.expires_at, "never"),
        or(&t.revoked_at, "-"),
        t.label.as_deref().unwrap_or("")
    )
}

/// `legforce token revoke ID`: refused from the token's next request on.
pub fn token_revoke(db: &Path, id: i64) -> Result<String, String> {
    let store = open_store(db)?;
    let t = store.revoke_token(id).map_err(|e| match e {
        crate::store::StoreError::NotFound { .. } => format!("token {id}: no such token (see legforce token list)"),
        e => e.to_string(),
    })?;
    Ok(format!("token {} revoked at {}", t.id, t.revoked_at.unwrap_or_default()))
}

pub fn openapi() -> Result<String, String> {
    Ok(api::openapi::yaml().trim_end().to_string())
}

/// The study's 12 subject files, embedded so the binary seeds without the source tree.
pub const STUDY_SUBJECTS: [(&str, &str); 12] = [
    ("subject01", include_str!("../../subjects/subject01.json")),
    ("subject02", include_str!("../../subjects/subject02.json")),
    ("subject03", include_str!("../../subjects/subject03.json")),
    ("subject04", include_str!("../../subjects/subject04.json")),
    ("subject05", include_str!("../../subjects/subject05.json")),
    ("subject06", include_str!("../../subjects/subject06.json")),
    ("subject07", include_str!("../../subjects/subject07.json")),
    ("subject08", include_str!("../../subjects/subject08.json")),
    ("subject09", include_str!("../../subjects/subject09.json")),
    ("subject10", include_str!("../../subjects/subject10.json")),
    ("subject11", include_str!("../../subjects/subject11.json")),
    ("subject12", include_str!("../../subjects/subject12.json")),
];

/// A subject file as the API's subject and session bodies.
pub fn study_subject_bodies(id: &str, text: &str) -> Result<(Value, Value), String> {
    crate::subjects::from_json_str(text, Path::new(id)).map_err(|e| e.to_string())?;
    let f: Value = serde_json::from_str(text).map_err(|e| format!("{id}: {e}"))?;
    let subject = json!({
        "name": id,
        "label": "study subject (subjects/README.md)",
        "anthropometry": {
            "mass_kg": f["anthropometry"]["mass_kg"], "stature_cm": f["anthropometry"]["stature_cm"],
            "hip_to_hip_cm": f["segments"]["hip_to_hip_cm"], "femur_cm": f["segments"]["femur_cm"], "leg_cm": f["segments"]["leg_cm"],
        }
    });
    let mut trials = vec![];
    let mut emg = Map::new();
    for c in f["conditions"].as_array().into_iter().flatten() {
        trials.push(json!({"test": c["test"], "pedal": c["pedal"], "posture": c["posture"]}));
        if let (Some(t), Some(e)) = (c["test"].as_str(), c.get("emg")) {
            emg.insert(t.to_string(), e.clone());
        }
    }
    let mut emg_max = Map::new();
    for (ch, m) in f["emg_max"].as_object().into_iter().flatten() {
        emg_max.insert(ch.clone(), json!({"test": m["test"], "activation": m["activation"]}));
    }
    let session = json!({"mvc_forces_N": f["mvc_forces_N"], "trials": trials, "emg": emg, "emg_max": emg_max});
    Ok((subject, session))
}

/// Loads the study's 12 subjects (each with one session) into an empty database, all
/// in one transaction (`Store::seed_if_empty`): two seeders at once store one set, and
/// a process killed mid-way stores nothing, so the next start seeds the whole set.
/// Does nothing on a database that has subjects.
pub fn seed_subjects(store: &dyn Store) -> Result<String, String> {
    let mut rows = Vec::with_capacity(STUDY_SUBJECTS.len());
    for (id, text) in STUDY_SUBJECTS {
        let (subject, session) = study_subject_bodies(id, text)?;
        let s: SubjectInput = from_value(subject).map_err(|e| format!("{id}: {:?}", e.problem()))?;
        let new = s.validate().map_err(|e| format!("{id}: {e}"))?;
        let sess: SessionInput = from_value(session).map_err(|e| format!("{id}: {:?}", e.problem()))?;
        sess.validate().map_err(|e| format!("{id}: {e}"))?;
        rows.push((new, sess.body()));
    }
    match store.seed_if_empty(&rows).map_err(|e| format!("--seed-subjects: {e}"))? {
        SeedOutcome::Seeded(n) => Ok(format!("--seed-subjects: stored the study's {n} subjects")),
        SeedOutcome::AlreadyHas(n) => Ok(format!("--seed-subjects: the database already has {n} subjects; nothing seeded")),
    }
}
