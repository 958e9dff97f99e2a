//! [`Store`] on a PostgreSQL server, shared by several `serve` replicas and `retune`
//! workers: the synchronous `postgres` client (the trait is synchronous and runs on
//! tokio's blocking pool) in r2d2's bounded pool.
//!
//! Same semantics as [`super::sqlite`], where SQLite gets them from its single writer
//! and PostgreSQL needs a lock:
//! - idempotency keys: the key's advisory transaction lock, so two replicas given the
//!   same key at once store one session;
//! - profile versions: the subject's row lock (`FOR UPDATE`), so versions are
//!   consecutive and `only_if_stale` sees the other writer's profile;
//! - seeding: a self-conflicting table lock on `subjects`;
//! - a run over the stale subjects: one REPEATABLE READ snapshot for stale and held;
//! - run leases: `FOR UPDATE SKIP LOCKED`.
//!
//! Migrations (`migrations/postgres/`) are applied once under `pg_advisory_lock`
//! however many processes start at once, and recorded in `legforce_schema`.
//! Errors that mean the server cannot be reached map to [`StoreError::Unavailable`].

use super::*;
use ::postgres::types::ToSql;
use ::postgres::{Client, NoTls, Row, Transaction};
use r2d2_postgres::r2d2;
use r2d2_postgres::PostgresConnectionManager;
use std::time::Duration;

/// Schema migrations, in order; migration `i` is version `i + 1` (the same numbering
/// as SQLite's, so one version means one schema).
const MIGRATIONS: &[&str] = &[
    include_str!("../../migrations/postgres/0001_init.sql"),
    include_str!("../../migrations/postgres/0002_emg_processing.sql"),
    include_str!("../../migrations/postgres/0003_tuning_holds.sql"),
    include_str!("../../migrations/postgres/0004_token_lifecycle.sql"),
    include_str!("../../migrations/postgres/0005_run_leases.sql"),
];

/// The advisory lock key of migrations (any constant; "legf" in ASCII).
const MIGRATION_LOCK: i64 = 0x6c65_6766;
/// The advisory lock key that serialises [`Store::join_or_create_run`].
const RUN_LOCK: i64 = 0x6c65_6767;

/// Connections per process, unless `LEGFORCE_PG_POOL_SIZE` says otherwise.
pub const DEFAULT_POOL_SIZE: u32 = 8;
/// How long a call waits for a pooled connection (or a new one) before answering
/// Unavailable: long enough for a burst (a query here takes about a millisecond, so
/// the pool turns over hundreds of times in it), short enough that a lost server gives
/// a 503 within the request rather than a hang.
pub const CONNECT_WAIT: Duration = Duration::from_secs(1);
/// The wait of [`Store::ping`] (`/readyz`): a load balancer's probe learns of a lost
/// server within half a second.
pub const PING_WAIT: Duration = Duration::from_millis(500);

type Pool = r2d2::Pool<PostgresConnectionManager<NoTls>>;

pub struct PostgresStore {
    /// `Some` until drop.
    pool: Option<Pool>,
}

impl Drop for PostgresStore {
    /// The synchronous client closes a connection by blocking on its own runtime, which
    /// tokio forbids on an async worker (where the service's last handle on the store
    /// may go, at shutdown): there, the pool is closed on a plain thread.
    fn drop(&mut self) {
        if let Some(pool) = self.pool.take() {
            if tokio::runtime::Handle::try_current().is_ok() {
                let _ = std::thread::spawn(move || drop(pool)).join();
            }
        }
    }
}

/// The URL with its password replaced by `***`, for logs.
pub fn redact_url(url: &str) -> String {
    let Some((scheme, rest)) = url.split_once("://") else { return url.to_string() };
    let (auth, host) = match rest.split_once('@') {
        Some((a, h)) if !a.contains('/') => (a, h),
        _ => return url.to_string(),
    };
    match auth.split_once(':') {
        Some((user, _)) => format!("{scheme}://{user}:***@{host}"),
        None => url.to_string(),
    }
}

fn pool_size() -> Result<u32, StoreError> {
    match std::env::var("LEGFORCE_PG_POOL_SIZE") {
        Err(_) => Ok(DEFAULT_POOL_SIZE),
        Ok(v) => v
            .trim()
            .parse::<u32>()
            .ok()
            .filter(|n| (1..=1000).contains(n))
            .ok_or_else(|| StoreError::Other(format!("LEGFORCE_PG_POOL_SIZE must be a whole number from 1 to 1000, got {v:?}"))),
    }
}

/// Whether an error means the server is out of reach (or going away) rather than a
/// refusal of this statement.
fn unreachable(e: &::postgres::Error) -> bool {
    if e.is_closed() {
        return true;
    }
    match e.code() {
        // Class 08 (connection exception), 57P01-57P03 (admin/crash shutdown, cannot connect now).
        Some(code) => code.code().starts_with("08") || matches!(code.code(), "57P01" | "57P02" | "57P03"),
        // No SQLSTATE: an I/O error, a timeout, or a protocol failure on the socket.
        None => e.as_db_error().is_none(),
    }
}

impl From<::postgres::Error> for StoreError {
    fn from(e: ::postgres::Error) -> StoreError {
        if unreachable(&e) {
            return StoreError::Unavailable(e.to_string());
        }
        match e.as_db_error() {
            Some(db) => StoreError::Other(format!("{}: {}", db.code().code(), db.message())),
            None => StoreError::Other(e.to_string()),
        }
    }
}

impl From<r2d2::Error> for StoreError {
    fn from(e: r2d2::Error) -> StoreError {
        StoreError::Unavailable(format!("no database connection in time: {e}"))
    }
}

fn json_text(v: &Value) -> Result<String, StoreError> {
    Ok(serde_json::to_string(v)?)
}

fn json_col(r: &Row, i: usize) -> Result<Value, StoreError> {
    let s: String = r.try_get(i)?;
    Ok(serde_json::from_str(&s)?)
}

const SUBJECT_COLS: &str = "id, name, label, mass_kg, stature_cm, hip_to_hip_cm, femur_cm, leg_cm, created_at, updated_at";

fn subject_row(r: &Row) -> Result<SubjectRow, StoreError> {
    Ok(SubjectRow {
        id: r.try_get(0)?,
        name: r.try_get(1)?,
        label: r.try_get(2)?,
        anthropometry: Anthropometry {
            mass_kg: r.try_get(3)?,
            stature_cm: r.try_get(4)?,
            hip_to_hip_cm: r.try_get(5)?,
            femur_cm: r.try_get(6)?,
            leg_cm: r.try_get(7)?,
        },
        created_at: r.try_get(8)?,
        updated_at: r.try_get(9)?,
    })
}

const SESSION_COLS: &str = "id, subject_id, session_date, body::text, created_at, emg_processing::text";

fn session_row(r: &Row) -> Result<SessionRow, StoreError> {
    let emg_processing = match r.try_get::<_, Option<String>>(5)? {
        None => None,
        Some(s) => Some(serde_json::from_str(&s)?),
    };
    Ok(SessionRow {
        id: r.try_get(0)?,
        subject_id: r.try_get(1)?,
        session_date: r.try_get(2)?,
        body: json_col(r, 3)?,
        created_at: r.try_get(4)?,
        emg_processing,
    })
}

const PROFILE_COLS: &str =
    "id, subject_id, version, session_ids::text, basis_session_id, group_factors::text, tuning::text, tuning_run_id, created_at";

fn profile_row(r: &Row) -> Result<ProfileRow, StoreError> {
    let ids = json_col(r, 3)?;
    Ok(ProfileRow {
        id: r.try_get(0)?,
        subject_id: r.try_get(1)?,
        version: r.try_get(2)?,
        session_ids: ids.as_array().map(|a| a.iter().filter_map(Value::as_i64).collect()).unwrap_or_default(),
        basis_session_id: r.try_get(4)?,
        group_factors: json_col(r, 5)?,
        tuning: json_col(r, 6)?,
        tuning_run_id: r.try_get(7)?,
        created_at: r.try_get(8)?,
    })
}

/// A hold `h` is in force while the subject's data are those it failed on (as in
/// sqlite.rs; `IS NOT DISTINCT FROM` is SQLite's `IS`).
const HOLD_IN_FORCE: &str = "EXISTS (SELECT 1 FROM subjects WHERE id = h.subject_id AND updated_at = h.subject_updated_at
       AND mass_kg = h.mass_kg AND stature_cm = h.stature_cm AND hip_to_hip_cm = h.hip_to_hip_cm
       AND femur_cm = h.femur_cm AND leg_cm = h.leg_cm)
     AND h.session_id IS NOT DISTINCT FROM (SELECT max(id) FROM sessions WHERE subject_id = h.subject_id)";
const HOLD_COLS: &str =
    "subject_id, reason, failed_at, run_id, subject_updated_at, mass_kg, stature_cm, hip_to_hip_cm, femur_cm, leg_cm, session_id";

fn hold_row(r: &Row) -> Result<TuningHold, StoreError> {
    Ok(TuningHold {
        subject_id: r.try_get(0)?,
        reason: r.try_get(1)?,
        failed_at: r.try_get(2)?,
        run_id: r.try_get(3)?,
        stamp: DataStamp {
            subject_updated_at: r.try_get(4)?,
            anthropometry: Anthropometry {
                mass_kg: r.try_get(5)?,
                stature_cm: r.try_get(6)?,
                hip_to_hip_cm: r.try_get(7)?,
                femur_cm: r.try_get(8)?,
                leg_cm: r.try_get(9)?,
            },
            session_id: r.try_get(10)?,
        },
    })
}

const TOKEN_COLS: &str = "id, scope, label, created_at, expires_at, last_used_at, revoked_at";

fn token_row(r: &Row) -> Result<TokenRow, StoreError> {
    let scope: String = r.try_get(1)?;
    let scope = Scope::parse(&scope).ok_or_else(|| StoreError::Other(format!("stored scope {scope:?} is not read, write or admin")))?;
    Ok(TokenRow {
        id: r.try_get(0)?,
        scope,
        label: r.try_get(2)?,
        created_at: r.try_get(3)?,
        expires_at: r.try_get(4)?,
        last_used_at: r.try_get(5)?,
        revoked_at: r.try_get(6)?,
    })
}

/// What `Client` and `Transaction` both do, so helpers take either.
trait Q {
    fn q(&mut self, sql: &str, p: &[&(dyn ToSql + Sync)]) -> Result<Vec<Row>, ::postgres::Error>;
    fn q1(&mut self, sql: &str, p: &[&(dyn ToSql + Sync)]) -> Result<Option<Row>, ::postgres::Error>;
}
impl Q for Client {
    fn q(&mut self, sql: &str, p: &[&(dyn ToSql + Sync)]) -> Result<Vec<Row>, ::postgres::Error> {
        self.query(sql, p)
    }
    fn q1(&mut self, sql: &str, p: &[&(dyn ToSql + Sync)]) -> Result<Option<Row>, ::postgres::Error> {
        self.query_opt(sql, p)
    }
}
impl Q for Transaction<'_> {
    fn q(&mut self, sql: &str, p: &[&(dyn ToSql + Sync)]) -> Result<Vec<Row>, ::postgres::Error> {
        self.query(sql, p)
    }
    fn q1(&mut self, sql: &str, p: &[&(dyn ToSql + Sync)]) -> Result<Option<Row>, ::postgres::Error> {
        self.query_opt(sql, p)
    }
}

fn subject_exists(c: &mut impl Q, id: i64, lock: bool) -> Result<(), StoreError> {
    let sql = if lock { "SELECT id FROM subjects WHERE id = $1 FOR UPDATE" } else { "SELECT id FROM subjects WHERE id = $1" };
    c.q1(sql, &[&id])?.map(|_| ()).ok_or(StoreError::NotFound { what: "subject", id })
}

fn current_profile_in(c: &mut impl Q, subject_id: i64) -> Result<Option<ProfileRow>, StoreError> {
    c.q1(&format!("SELECT {PROFILE_COLS} FROM strength_profiles WHERE subject_id = $1 ORDER BY version DESC LIMIT 1"), &[&subject_id])?
        .as_ref()
        .map(profile_row)
        .transpose()
}

fn holds_in(c: &mut impl Q) -> Result<Vec<TuningHold>, StoreError> {
    c.q(&format!("SELECT {HOLD_COLS} FROM tuning_holds h WHERE {HOLD_IN_FORCE} ORDER BY h.subject_id"), &[])?.iter().map(hold_row).collect()
}

fn stale_in(c: &mut impl Q) -> Result<Vec<i64>, StoreError> {
    let rows = c.q(
        &format!(
            "SELECT s.subject_id FROM (SELECT subject_id, max(id) AS newest FROM sessions GROUP BY subject_id) s
             LEFT JOIN (SELECT subject_id, max(basis_session_id) AS basis FROM strength_profiles GROUP BY subject_id) p
               ON p.subject_id = s.subject_id
             WHERE (p.basis IS NULL OR p.basis < s.newest)
               AND NOT EXISTS (SELECT 1 FROM tuning_holds h WHERE h.subject_id = s.subject_id AND {HOLD_IN_FORCE})
             ORDER BY s.subject_id"
        ),
        &[],
    )?;
    Ok(rows.iter().map(|r| r.get(0)).collect())
}

fn insert_run(tx: &mut Transaction, pending: &[i64], held: &[TuningHold]) -> Result<i64, StoreError> {
    let id: i64 = tx.query_one("INSERT INTO tuning_runs (status, created_at) VALUES ('running', lf_now()) RETURNING id", &[])?.get(0);
    if !pending.is_empty() {
        tx.execute(
            "INSERT INTO tuning_run_subjects (run_id, subject_id, status) SELECT $1, s, 'pending' FROM unnest($2::bigint[]) AS s",
            &[&id, &pending],
        )?;
    }
    for h in held {
        tx.execute(
            "INSERT INTO tuning_run_subjects (run_id, subject_id, status, error, held_since) VALUES ($1, $2, 'held', $3, $4)",
            &[&id, &h.subject_id, &h.reason, &h.failed_at],
        )?;
    }
    Ok(id)
}

fn run_in(c: &mut impl Q, run_id: i64) -> Result<RunRow, StoreError> {
    let head = c
        .q1("SELECT status, created_at, finished_at FROM tuning_runs WHERE id = $1", &[&run_id])?
        .ok_or(StoreError::NotFound { what: "tuning run", id: run_id })?;
    let subjects = c
        .q("SELECT subject_id, status, profile_id, error, held_since FROM tuning_run_subjects WHERE run_id = $1 ORDER BY subject_id", &[&run_id])?
        .iter()
        .map(|r| {
            Ok(RunSubject { subject_id: r.try_get(0)?, status: r.try_get(1)?, profile_id: r.try_get(2)?, error: r.try_get(3)?, held_since: r.try_get(4)? })
        })
        .collect::<Result<Vec<_>, StoreError>>()?;
    Ok(RunRow { id: run_id, status: head.try_get(0)?, created_at: head.try_get(1)?, finished_at: head.try_get(2)?, subjects })
}

/// Applies the migrations after the recorded version, each in its own transaction
/// with its `legforce_schema` row, holding the session-level advisory lock so that
/// of several processes starting at once one migrates and the others wait, then find
/// the schema current. A crash mid-way leaves the previous version, whole (DDL is
/// transactional in PostgreSQL), and the lock goes with the dead session.
fn migrate(c: &mut Client) -> Result<(), StoreError> {
    c.execute("SELECT pg_advisory_lock($1)", &[&MIGRATION_LOCK])?;
    let result = migrate_locked(c);
    let unlocked = c.execute("SELECT pg_advisory_unlock($1)", &[&MIGRATION_LOCK]);
    result?;
    unlocked?;
    Ok(())
}

fn migrate_locked(c: &mut Client) -> Result<(), StoreError> {
    c.batch_execute(
        "CREATE TABLE IF NOT EXISTS legforce_schema (
             version    INTEGER PRIMARY KEY,
             applied_at TIMESTAMPTZ NOT NULL DEFAULT now()
         )",
    )?;
    let version: i32 = c.query_one("SELECT coalesce(max(version), 0) FROM legforce_schema", &[])?.get(0);
    if version as usize > MIGRATIONS.len() {
        return Err(StoreError::Other(format!("database schema version {version} is newer than this program's ({})", MIGRATIONS.len())));
    }
    for (i, sql) in MIGRATIONS.iter().enumerate().skip(version as usize) {
        let v = i as i32 + 1;
        let mut tx = c.transaction()?;
        tx.batch_execute(sql).map_err(|e| match StoreError::from(e) {
            StoreError::Other(m) => StoreError::Other(format!("migration {v}: {m}")),
            e => e,
        })?;
        tx.execute("INSERT INTO legforce_schema (version) VALUES ($1)", &[&v])?;
        tx.commit()?;
    }
    Ok(())
}

impl PostgresStore {
    /// Connects to the server the URL names (libpq's URL form, e.g.
    /// `postgres://legforce:secret@db.example:5432/legforce`), builds the pool and
    /// applies pending migrations. Fails when the server cannot be reached within
    /// [`CONNECT_WAIT`].
    pub fn connect(url: &str) -> Result<PostgresStore, StoreError> {
        let mut config: ::postgres::Config =
            url.parse().map_err(|e| StoreError::Other(format!("{}: not a PostgreSQL URL: {e}", redact_url(url))))?;
        if config.get_connect_timeout().is_none() {
            config.connect_timeout(CONNECT_WAIT);
        }
        if config.get_application_name().is_none() {
            config.application_name("legforce");
        }
        let manager = PostgresConnectionManager::new(config, NoTls);
        // min_idle 1: a replica keeps one connection warm; the rest open on demand and
        // close after idle_timeout, so idle replicas hold few of the server's slots.
        let pool = r2d2::Pool::builder()
            .max_size(pool_size()?)
            .min_idle(Some(1))
            .connection_timeout(CONNECT_WAIT)
            .idle_timeout(Some(Duration::from_secs(300)))
            // A connection that broke while idle (server restarted) is found and
            // replaced at checkout rather than failing the request that drew it.
            .test_on_check_out(true)
            .error_handler(Box::new(LogErrors))
            .build(manager)
            .map_err(|e| StoreError::Unavailable(format!("{}: {e}", redact_url(url))))?;
        let store = PostgresStore { pool: Some(pool) };
        migrate(&mut *store.conn()?)?;
        Ok(store)
    }

    fn pool(&self) -> &Pool {
        self.pool.as_ref().expect("present until drop")
    }

    fn conn(&self) -> Result<r2d2::PooledConnection<PostgresConnectionManager<NoTls>>, StoreError> {
        Ok(self.pool().get()?)
    }
}

/// r2d2's background connection errors into the service's log.
#[derive(Debug)]
struct LogErrors;
impl r2d2::HandleError<::postgres::Error> for LogErrors {
    fn handle_error(&self, error: ::postgres::Error) {
        tracing::warn!(%error, "PostgreSQL connection");
    }
}

/// A REPEATABLE READ transaction: one snapshot for every statement in it.
fn snapshot(c: &mut Client) -> Result<Transaction<'_>, ::postgres::Error> {
    c.build_transaction().isolation_level(::postgres::IsolationLevel::RepeatableRead).start()
}

impl Store for PostgresStore {
    fn ping(&self) -> Result<(), StoreError> {
        let one: i32 = self.pool().get_timeout(PING_WAIT)?.query_one("SELECT 1", &[])?.get(0);
        debug_assert_eq!(one, 1);
        Ok(())
    }

    fn create_subject(&self, s: &NewSubject) -> Result<SubjectRow, StoreError> {
        let a = &s.anthropometry;
        let row = self.conn()?.query_one(
            &format!(
                "INSERT INTO subjects (name, label, mass_kg, stature_cm, hip_to_hip_cm, femur_cm, leg_cm, created_at, updated_at)
                 VALUES ($1, $2, $3, $4, $5, $6, $7, lf_now(), lf_now()) RETURNING {SUBJECT_COLS}"
            ),
            &[&s.name, &s.label, &a.mass_kg, &a.stature_cm, &a.hip_to_hip_cm, &a.femur_cm, &a.leg_cm],
        )?;
        subject_row(&row)
    }

    fn list_subjects(&self, after: i64, limit: usize) -> Result<Vec<SubjectRow>, StoreError> {
        let limit = limit as i64;
        self.conn()?
            .query(&format!("SELECT {SUBJECT_COLS} FROM subjects WHERE id > $1 ORDER BY id LIMIT $2"), &[&after, &limit])?
            .iter()
            .map(subject_row)
            .collect()
    }

    fn get_subject(&self, id: i64) -> Result<SubjectRow, StoreError> {
        self.conn()?
            .query_opt(&format!("SELECT {SUBJECT_COLS} FROM subjects WHERE id = $1"), &[&id])?
            .as_ref()
            .map(subject_row)
            .transpose()?
            .ok_or(StoreError::NotFound { what: "subject", id })
    }

    fn update_subject(&self, id: i64, s: &NewSubject) -> Result<SubjectRow, StoreError> {
        let a = &s.anthropometry;
        self.conn()?
            .query_opt(
                &format!(
                    "UPDATE subjects SET name = $2, label = $3, mass_kg = $4, stature_cm = $5, hip_to_hip_cm = $6, femur_cm = $7,
                     leg_cm = $8, updated_at = lf_now() WHERE id = $1 RETURNING {SUBJECT_COLS}"
                ),
                &[&id, &s.name, &s.label, &a.mass_kg, &a.stature_cm, &a.hip_to_hip_cm, &a.femur_cm, &a.leg_cm],
            )?
            .as_ref()
            .map(subject_row)
            .transpose()?
            .ok_or(StoreError::NotFound { what: "subject", id })
    }

    fn delete_subject(&self, id: i64) -> Result<(), StoreError> {
        let mut c = self.conn()?;
        let mut tx = c.transaction()?;
        tx.execute("DELETE FROM idempotency_keys WHERE resource_id IN (SELECT id FROM sessions WHERE subject_id = $1)", &[&id])?;
        let n = tx.execute("DELETE FROM subjects WHERE id = $1", &[&id])?;
        tx.commit()?;
        if n == 0 {
            return Err(StoreError::NotFound { what: "subject", id });
        }
        Ok(())
    }

    fn count_subjects(&self) -> Result<i64, StoreError> {
        Ok(self.conn()?.query_one("SELECT count(*) FROM subjects", &[])?.get(0))
    }

    fn create_session(
        &self,
        subject_id: i64,
        session_date: Option<&str>,
        body: &Value,
        emg_processing: Option<&Value>,
        idempotency: Option<&Idempotency>,
    ) -> Result<(SessionRow, bool), StoreError> {
        let mut c = self.conn()?;
        let mut tx = c.transaction()?;
        if let Some(k) = idempotency {
            // Two replicas given the same key at once: the second waits here for the
            // first's commit, then finds its key (READ COMMITTED sees it).
            tx.execute("SELECT pg_advisory_xact_lock(hashtextextended($1 || chr(10) || $2, 0))", &[&k.scope, &k.key])?;
        }
        subject_exists(&mut tx, subject_id, false)?;
        if let Some(k) = idempotency {
            let seen = tx.query_opt("SELECT request_hash, resource_id FROM idempotency_keys WHERE scope = $1 AND key = $2", &[&k.scope, &k.key])?;
            if let Some(r) = seen {
                let (hash, session_id): (String, i64) = (r.try_get(0)?, r.try_get(1)?);
                if hash != k.request_hash {
                    return Err(StoreError::IdempotencyMismatch { key: k.key.clone() });
                }
                let row = tx.query_one(&format!("SELECT {SESSION_COLS} FROM sessions WHERE id = $1 AND subject_id = $2"), &[&session_id, &subject_id])?;
                return Ok((session_row(&row)?, true));
            }
        }
        let body = json_text(body)?;
        let emg = emg_processing.map(json_text).transpose()?;
        let row = tx.query_one(
            &format!(
                "INSERT INTO sessions (subject_id, session_date, body, emg_processing, created_at)
                 VALUES ($1, $2, $3::text::json, $4::text::json, lf_now()) RETURNING {SESSION_COLS}"
            ),
            &[&subject_id, &session_date, &body, &emg],
        )?;
        let row = session_row(&row)?;
        if let Some(k) = idempotency {
            tx.execute(
                "INSERT INTO idempotency_keys (scope, key, request_hash, resource_id, created_at) VALUES ($1, $2, $3, $4, lf_now())",
                &[&k.scope, &k.key, &k.request_hash, &row.id],
            )?;
        }
        tx.commit()?;
        Ok((row, false))
    }

    fn list_sessions(&self, subject_id: i64, after: i64, limit: usize) -> Result<Vec<SessionRow>, StoreError> {
        let mut c = self.conn()?;
        subject_exists(&mut *c, subject_id, false)?;
        let limit = limit as i64;
        c.query(
            &format!("SELECT {SESSION_COLS} FROM sessions WHERE subject_id = $1 AND id > $2 ORDER BY id LIMIT $3"),
            &[&subject_id, &after, &limit],
        )?
        .iter()
        .map(session_row)
        .collect()
    }

    fn get_session(&self, subject_id: i64, session_id: i64) -> Result<SessionRow, StoreError> {
        let mut c = self.conn()?;
        subject_exists(&mut *c, subject_id, false)?;
        c.query_opt(&format!("SELECT {SESSION_COLS} FROM sessions WHERE id = $1 AND subject_id = $2"), &[&session_id, &subject_id])?
            .as_ref()
            .map(session_row)
            .transpose()?
            .ok_or(StoreError::NotFound { what: "session", id: session_id })
    }

    fn newest_session(&self, subject_id: i64) -> Result<Option<SessionRow>, StoreError> {
        let mut c = self.conn()?;
        subject_exists(&mut *c, subject_id, false)?;
        c.query_opt(&format!("SELECT {SESSION_COLS} FROM sessions WHERE subject_id = $1 ORDER BY id DESC LIMIT 1"), &[&subject_id])?
            .as_ref()
            .map(session_row)
            .transpose()
    }

    fn insert_profile(&self, subject_id: i64, p: &NewProfile, only_if_stale: bool) -> Result<Option<ProfileRow>, StoreError> {
        let mut c = self.conn()?;
        let mut tx = c.transaction()?;
        // The subject's row lock orders concurrent writers of its profiles: the second
        // reads the first's version (and basis) after it commits.
        subject_exists(&mut tx, subject_id, true)?;
        let current = current_profile_in(&mut tx, subject_id)?;
        if only_if_stale && current.as_ref().is_some_and(|cur| cur.basis_session_id >= p.basis_session_id) {
            return Ok(None);
        }
        let version = current.map_or(1, |cur| cur.version + 1);
        tx.execute("DELETE FROM tuning_holds WHERE subject_id = $1", &[&subject_id])?;
        let ids = serde_json::to_string(&p.session_ids)?;
        let gf = json_text(&p.group_factors)?;
        let tuning = json_text(&p.tuning)?;
        let row = tx.query_one(
            &format!(
                "INSERT INTO strength_profiles (subject_id, version, session_ids, basis_session_id, group_factors, tuning, tuning_run_id, created_at)
                 VALUES ($1, $2, $3::text::json, $4, $5::text::json, $6::text::json, $7, lf_now()) RETURNING {PROFILE_COLS}"
            ),
            &[&subject_id, &version, &ids, &p.basis_session_id, &gf, &tuning, &p.tuning_run_id],
        )?;
        let row = profile_row(&row)?;
        tx.commit()?;
        Ok(Some(row))
    }

    fn list_profiles(&self, subject_id: i64, after: i64, limit: usize) -> Result<Vec<ProfileRow>, StoreError> {
        let mut c = self.conn()?;
        subject_exists(&mut *c, subject_id, false)?;
        let limit = limit as i64;
        c.query(
            &format!("SELECT {PROFILE_COLS} FROM strength_profiles WHERE subject_id = $1 AND version > $2 ORDER BY version LIMIT $3"),
            &[&subject_id, &after, &limit],
        )?
        .iter()
        .map(profile_row)
        .collect()
    }

    fn current_profile(&self, subject_id: i64) -> Result<Option<ProfileRow>, StoreError> {
        let mut c = self.conn()?;
        subject_exists(&mut *c, subject_id, false)?;
        current_profile_in(&mut *c, subject_id)
    }

    fn get_profile_version(&self, subject_id: i64, version: i64) -> Result<ProfileRow, StoreError> {
        let mut c = self.conn()?;
        subject_exists(&mut *c, subject_id, false)?;
        c.query_opt(&format!("SELECT {PROFILE_COLS} FROM strength_profiles WHERE subject_id = $1 AND version = $2"), &[&subject_id, &version])?
            .as_ref()
            .map(profile_row)
            .transpose()?
            .ok_or(StoreError::NotFound { what: "strength profile version", id: version })
    }

    fn stale_subjects(&self) -> Result<Vec<i64>, StoreError> {
        let mut c = self.conn()?;
        let mut tx = snapshot(&mut c)?;
        let ids = stale_in(&mut tx)?;
        tx.commit()?;
        Ok(ids)
    }

    fn hold_subject(&self, h: &NewHold) -> Result<TuningHold, StoreError> {
        let mut c = self.conn()?;
        let mut tx = c.transaction()?;
        subject_exists(&mut tx, h.subject_id, true)?;
        let a = &h.stamp.anthropometry;
        let row = tx.query_one(
            &format!(
                "INSERT INTO tuning_holds (subject_id, reason, failed_at, run_id, subject_updated_at,
                   mass_kg, stature_cm, hip_to_hip_cm, femur_cm, leg_cm, session_id)
                 VALUES ($1, $2, lf_now(), $3, $4, $5, $6, $7, $8, $9, $10)
                 ON CONFLICT (subject_id) DO UPDATE SET reason = excluded.reason, failed_at = excluded.failed_at,
                   run_id = excluded.run_id, subject_updated_at = excluded.subject_updated_at,
                   mass_kg = excluded.mass_kg, stature_cm = excluded.stature_cm, hip_to_hip_cm = excluded.hip_to_hip_cm,
                   femur_cm = excluded.femur_cm, leg_cm = excluded.leg_cm, session_id = excluded.session_id
                 RETURNING {HOLD_COLS}"
            ),
            &[
                &h.subject_id,
                &h.reason,
                &h.run_id,
                &h.stamp.subject_updated_at,
                &a.mass_kg,
                &a.stature_cm,
                &a.hip_to_hip_cm,
                &a.femur_cm,
                &a.leg_cm,
                &h.stamp.session_id,
            ],
        )?;
        let row = hold_row(&row)?;
        tx.commit()?;
        Ok(row)
    }

    fn held_subjects(&self) -> Result<Vec<TuningHold>, StoreError> {
        holds_in(&mut *self.conn()?)
    }

    fn seed_if_empty(&self, subjects: &[(NewSubject, Value)]) -> Result<SeedOutcome, StoreError> {
        let mut c = self.conn()?;
        let mut tx = c.transaction()?;
        // SHARE ROW EXCLUSIVE conflicts with itself and with inserts: a second seeder
        // waits here and then counts the first one's subjects.
        tx.batch_execute("LOCK TABLE subjects IN SHARE ROW EXCLUSIVE MODE")?;
        let n: i64 = tx.query_one("SELECT count(*) FROM subjects", &[])?.get(0);
        if n > 0 {
            return Ok(SeedOutcome::AlreadyHas(n));
        }
        for (s, session) in subjects {
            let a = &s.anthropometry;
            let id: i64 = tx
                .query_one(
                    "INSERT INTO subjects (name, label, mass_kg, stature_cm, hip_to_hip_cm, femur_cm, leg_cm, created_at, updated_at)
                     VALUES ($1, $2, $3, $4, $5, $6, $7, lf_now(), lf_now()) RETURNING id",
                    &[&s.name, &s.label, &a.mass_kg, &a.stature_cm, &a.hip_to_hip_cm, &a.femur_cm, &a.leg_cm],
                )?
                .get(0);
            let body = json_text(session)?;
            tx.execute("INSERT INTO sessions (subject_id, session_date, body, created_at) VALUES ($1, NULL, $2::text::json, lf_now())", &[&id, &body])?;
        }
        tx.commit()?;
        Ok(SeedOutcome::Seeded(subjects.len()))
    }

    fn create_token_with(&self, sha256_hex: &str, scope: Scope, label: Option<&str>, expires_in_s: Option<i64>) -> Result<TokenRow, StoreError> {
        let secs = expires_in_s.map(|s| s as f64);
        let row = self.conn()?.query_one(
            &format!(
                "INSERT INTO tokens (sha256, scope, label, created_at, expires_at)
                 VALUES ($1, $2, $3, lf_now(), CASE WHEN $4::float8 IS NULL THEN NULL ELSE lf_after($4::float8) END)
                 RETURNING {TOKEN_COLS}"
            ),
            &[&sha256_hex, &scope.as_str(), &label, &secs],
        )?;
        token_row(&row)
    }

    fn token_scope(&self, sha256_hex: &str) -> Result<Option<Scope>, StoreError> {
        let row = self.conn()?.query_opt(
            "SELECT scope FROM tokens WHERE sha256 = $1 AND revoked_at IS NULL AND (expires_at IS NULL OR expires_at > lf_now())",
            &[&sha256_hex],
        )?;
        Ok(row.and_then(|r| Scope::parse(r.get::<_, &str>(0))))
    }

    fn authenticate(&self, sha256_hex: &str) -> Result<TokenCheck, StoreError> {
        let mut c = self.conn()?;
        let resolution = -(LAST_USED_RESOLUTION_S as f64);
        let found = c.query_opt(
            "SELECT id, scope, revoked_at IS NOT NULL, expires_at IS NOT NULL AND expires_at <= lf_now(),
                    last_used_at IS NULL OR last_used_at < lf_after($2)
             FROM tokens WHERE sha256 = $1",
            &[&sha256_hex, &resolution],
        )?;
        let Some(r) = found else { return Ok(TokenCheck::Unknown) };
        let (id, scope, revoked, expired, stale_use): (i64, String, bool, bool, bool) = (r.try_get(0)?, r.try_get(1)?, r.try_get(2)?, r.try_get(3)?, r.try_get(4)?);
        if revoked {
            return Ok(TokenCheck::Revoked);
        }
        if expired {
            return Ok(TokenCheck::Expired);
        }
        let scope = Scope::parse(&scope).ok_or_else(|| StoreError::Other(format!("token {id}: stored scope {scope:?} is not read, write or admin")))?;
        if stale_use {
            // Best effort, as in sqlite.rs: recording the use must not fail the request.
            if let Err(e) = c.execute("UPDATE tokens SET last_used_at = lf_now() WHERE id = $1", &[&id]) {
                tracing::warn!(token = id, error = %e, "could not record the token's last use");
            }
        }
        Ok(TokenCheck::Valid { id, scope })
    }

    fn list_tokens(&self) -> Result<Vec<TokenRow>, StoreError> {
        self.conn()?.query(&format!("SELECT {TOKEN_COLS} FROM tokens ORDER BY id"), &[])?.iter().map(token_row).collect()
    }

    fn revoke_token(&self, id: i64) -> Result<TokenRow, StoreError> {
        self.conn()?
            .query_opt(&format!("UPDATE tokens SET revoked_at = coalesce(revoked_at, lf_now()) WHERE id = $1 RETURNING {TOKEN_COLS}"), &[&id])?
            .as_ref()
            .map(token_row)
            .transpose()?
            .ok_or(StoreError::NotFound { what: "token", id })
    }

    fn create_run(&self, subject_ids: &[i64]) -> Result<RunRow, StoreError> {
        let mut c = self.conn()?;
        let mut tx = c.transaction()?;
        let id = insert_run(&mut tx, subject_ids, &[])?;
        let run = run_in(&mut tx, id)?;
        tx.commit()?;
        Ok(run)
    }

    fn create_run_for_stale(&self) -> Result<RunRow, StoreError> {
        let mut c = self.conn()?;
        let mut tx = snapshot(&mut c)?;
        let stale = stale_in(&mut tx)?;
        let held = holds_in(&mut tx)?;
        let id = insert_run(&mut tx, &stale, &held)?;
        let run = run_in(&mut tx, id)?;
        tx.commit()?;
        Ok(run)
    }

    fn finish_run_subject(&self, run_id: i64, s: &RunSubject) -> Result<(), StoreError> {
        self.conn()?.execute(
            "UPDATE tuning_run_subjects SET status = $3, profile_id = $4, error = $5, lease_until = NULL
             WHERE run_id = $1 AND subject_id = $2 AND status = 'pending'",
            &[&run_id, &s.subject_id, &s.status, &s.profile_id, &s.error],
        )?;
        Ok(())
    }

    fn claim_run_subject(&self, run_id: i64, worker: &str, lease_s: f64) -> Result<Claim, StoreError> {
        let mut c = self.conn()?;
        let claimed = c.query_opt(
            "UPDATE tuning_run_subjects SET claimed_by = $2, lease_until = lf_after($3)
             WHERE run_id = $1 AND subject_id = (
                 SELECT t.subject_id FROM tuning_run_subjects t JOIN tuning_runs r ON r.id = t.run_id
                 WHERE t.run_id = $1 AND r.status = 'running' AND t.status = 'pending'
                   AND (t.lease_until IS NULL OR t.lease_until < lf_now())
                 ORDER BY t.subject_id LIMIT 1
                 FOR UPDATE OF t SKIP LOCKED)
             RETURNING subject_id",
            &[&run_id, &worker, &lease_s],
        )?;
        if let Some(r) = claimed {
            return Ok(Claim::Subject(r.try_get(0)?));
        }
        let pending: i64 = c
            .query_one(
                "SELECT count(*) FROM tuning_run_subjects t JOIN tuning_runs r ON r.id = t.run_id
                 WHERE t.run_id = $1 AND r.status = 'running' AND t.status = 'pending'",
                &[&run_id],
            )?
            .get(0);
        if pending > 0 {
            return Ok(Claim::Wait);
        }
        // Every worker that finds nothing pending runs this; the status guard makes the
        // first one's the only change.
        c.execute(
            "UPDATE tuning_runs SET finished_at = lf_now(),
                 status = CASE WHEN EXISTS (SELECT 1 FROM tuning_run_subjects WHERE run_id = $1 AND status = 'failed') THEN 'failed' ELSE 'succeeded' END
             WHERE id = $1 AND status = 'running'
               AND NOT EXISTS (SELECT 1 FROM tuning_run_subjects WHERE run_id = $1 AND status = 'pending')",
            &[&run_id],
        )?;
        Ok(Claim::Done)
    }

    fn join_or_create_run(&self) -> Result<RunRow, StoreError> {
        let mut c = self.conn()?;
        // A session lock taken before the transaction: a REPEATABLE READ snapshot is
        // taken at its first statement, so a lock taken inside it would leave a waiter
        // looking at a snapshot from before the first worker's run.
        c.execute("SELECT pg_advisory_lock($1)", &[&RUN_LOCK])?;
        let result = (|| {
            let mut tx = snapshot(&mut c)?;
            let running = tx.query_opt("SELECT id FROM tuning_runs WHERE status = 'running' ORDER BY id DESC LIMIT 1", &[])?;
            let id = match running {
                Some(r) => r.try_get(0)?,
                None => {
                    let stale = stale_in(&mut tx)?;
                    let held = holds_in(&mut tx)?;
                    insert_run(&mut tx, &stale, &held)?
                }
            };
            let run = run_in(&mut tx, id)?;
            tx.commit()?;
            Ok::<_, StoreError>(run)
        })();
        let unlocked = c.execute("SELECT pg_advisory_unlock($1)", &[&RUN_LOCK]);
        let run = result?;
        unlocked?;
        Ok(run)
    }

    fn finish_run(&self, run_id: i64, status: &str) -> Result<(), StoreError> {
        self.conn()?.execute("UPDATE tuning_runs SET status = $2, finished_at = lf_now() WHERE id = $1", &[&run_id, &status])?;
        Ok(())
    }

    fn run_progress(&self, run_id: i64) -> Result<(usize, usize), StoreError> {
        let row = self.conn()?.query_one(
            "SELECT coalesce(sum(CASE WHEN status <> 'pending' THEN 1 ELSE 0 END), 0), count(*) FROM tuning_run_subjects WHERE run_id = $1 AND status <> 'held'",
            &[&run_id],
        )?;
        Ok((row.get::<_, i64>(0) as usize, row.get::<_, i64>(1) as usize))
    }

    fn get_run(&self, run_id: i64) -> Result<RunRow, StoreError> {
        let mut c = self.conn()?;
        let mut tx = snapshot(&mut c)?;
        let run = run_in(&mut tx, run_id)?;
        tx.commit()?;
        Ok(run)
    }

    fn interrupt_stale_runs(&self) -> Result<usize, StoreError> {
        Ok(self.conn()?.execute("UPDATE tuning_runs SET status = 'interrupted', finished_at = lf_now() WHERE status = 'running'", &[])? as usize)
    }
}
