//! [`Store`] on embedded SQLite (rusqlite, bundled): WAL journal, foreign keys,
//! migrations from `migrations/` applied on open (tracked in `PRAGMA user_version`).
//!
//! Connections come from a small pool (a stack of open connections; a new one is
//! opened when the stack is empty). SQLite serialises writers; `busy_timeout`
//! makes a second writer wait instead of failing.

use super::*;
use rusqlite::{params, Connection, OptionalExtension, TransactionBehavior};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Schema migrations, in order; migration `i` brings `user_version` to `i + 1`.
const MIGRATIONS: &[&str] = &[
    include_str!("../../migrations/0001_init.sql"),
    include_str!("../../migrations/0002_emg_processing.sql"),
    include_str!("../../migrations/0003_tuning_holds.sql"),
    include_str!("../../migrations/0004_token_lifecycle.sql"),
    include_str!("../../migrations/0005_run_leases.sql"),
];

const NOW: &str = "strftime('%Y-%m-%dT%H:%M:%fZ','now')";
const MAX_IDLE: usize = 8;

pub struct SqliteStore {
    path: PathBuf,
    idle: Mutex<Vec<Connection>>,
}

struct Pooled<'a> {
    store: &'a SqliteStore,
    conn: Option<Connection>,
}

impl std::ops::Deref for Pooled<'_> {
    type Target = Connection;
    fn deref(&self) -> &Connection {
        self.conn.as_ref().expect("present until drop")
    }
}
impl std::ops::DerefMut for Pooled<'_> {
    fn deref_mut(&mut self) -> &mut Connection {
        self.conn.as_mut().expect("present until drop")
    }
}
impl Drop for Pooled<'_> {
    fn drop(&mut self) {
        if let Some(c) = self.conn.take() {
            let mut idle = self.store.idle.lock().unwrap_or_else(|p| p.into_inner());
            if idle.len() < MAX_IDLE {
                idle.push(c);
            }
        }
    }
}

fn open_connection(path: &Path) -> Result<Connection, StoreError> {
    let c = Connection::open(path).map_err(|e| StoreError::Other(format!("{}: {e}", path.display())))?;
    c.busy_timeout(std::time::Duration::from_secs(10))?;
    // WAL survives a killed process without losing committed transactions; FULL
    // also keeps them through a power loss (the cost is one fsync per commit).
    c.execute_batch("PRAGMA foreign_keys = ON; PRAGMA synchronous = FULL;")?;
    Ok(c)
}

/// The mode of database files this program creates: owner read and write only (they
/// hold named volunteers' anthropometry and EMG).
pub const DB_FILE_MODE: u32 = 0o600;

/// The database file and SQLite's companions of it (`-wal`, `-shm`, `-journal`).
pub fn db_files(path: &Path) -> Vec<PathBuf> {
    let mut out = vec![path.to_path_buf()];
    for suffix in ["-wal", "-shm", "-journal"] {
        let mut p = path.as_os_str().to_owned();
        p.push(suffix);
        out.push(PathBuf::from(p));
    }
    out
}

/// The database files that exist and that users other than the owner may read or
/// write, with their modes (for the warning `serve` logs at start).
pub fn exposed_db_files(path: &Path) -> Vec<(PathBuf, u32)> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        db_files(path)
            .into_iter()
            .filter_map(|p| std::fs::metadata(&p).ok().map(|m| (p, m.permissions().mode() & 0o777)))
            .filter(|(_, mode)| mode & 0o077 != 0)
            .collect()
    }
    #[cfg(not(unix))]
    {
        let _ = path;
        Vec::new()
    }
}

/// Creates a missing database file with [`DB_FILE_MODE`] before SQLite opens it;
/// SQLite then gives its `-wal` and `-shm` files the database file's mode.
fn create_private(path: &Path) -> Result<(), StoreError> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        match std::fs::OpenOptions::new().write(true).create_new(true).mode(DB_FILE_MODE).open(path) {
            Ok(_) => Ok(()),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => Ok(()),
            Err(e) => Err(StoreError::Other(format!("{}: cannot create the database file: {e}", path.display()))),
        }
    }
    #[cfg(not(unix))]
    {
        let _ = path;
        Ok(())
    }
}

/// Narrows the `-wal`/`-shm` files of a database this program created to
/// [`DB_FILE_MODE`] (SQLite copies the database's mode; this covers a umask that
/// widened nothing and a file left by an older version).
fn narrow_companions(path: &Path, created: bool) {
    #[cfg(unix)]
    if created {
        use std::os::unix::fs::PermissionsExt;
        for p in db_files(path).into_iter().skip(1) {
            if p.exists() {
                let _ = std::fs::set_permissions(&p, std::fs::Permissions::from_mode(DB_FILE_MODE));
            }
        }
    }
    #[cfg(not(unix))]
    let _ = (path, created);
}

impl SqliteStore {
    /// Opens (creating if needed, mode 0600) the database file and applies pending
    /// migrations. Safe against a concurrent opener: migrations run in one
    /// `BEGIN IMMEDIATE` transaction that re-reads the schema version, so a second
    /// process waits (busy timeout) and then finds the schema current.
    pub fn open(path: &Path) -> Result<SqliteStore, StoreError> {
        let created = !path.exists();
        if created {
            create_private(path)?;
        }
        let mut c = open_connection(path)?;
        // Switching a new file to WAL and taking the migration lock can meet another
        // process doing the same: SQLite then answers SQLITE_BUSY at once, without the
        // busy handler (it would otherwise deadlock on the lock upgrade). Retried with a
        // short random pause until OPEN_WAIT has passed.
        let deadline = std::time::Instant::now() + OPEN_WAIT;
        let mut tries = 0u32;
        loop {
            match wal_and_migrate(&mut c, path) {
                Ok(r) => {
                    r?;
                    break;
                }
                Err(e) if is_busy(&e) && std::time::Instant::now() < deadline => {
                    tries += 1;
                    let mut b = [0u8; 1];
                    let _ = getrandom::fill(&mut b);
                    std::thread::sleep(std::time::Duration::from_millis(5 + u64::from(b[0] % 20)));
                }
                Err(e) => {
                    return Err(StoreError::Other(format!("{}: {e}{}", path.display(), if tries > 0 { format!(" (after {tries} retries)") } else { String::new() })))
                }
            }
        }
        narrow_companions(path, created);
        Ok(SqliteStore { path: path.to_path_buf(), idle: Mutex::new(vec![c]) })
    }

    fn conn(&self) -> Result<Pooled<'_>, StoreError> {
        let pooled = self.idle.lock().unwrap_or_else(|p| p.into_inner()).pop();
        let conn = match pooled {
            Some(c) => c,
            None => open_connection(&self.path)?,
        };
        Ok(Pooled { store: self, conn: Some(conn) })
    }
}

/// How long [`SqliteStore::open`] retries a database another process is opening.
const OPEN_WAIT: std::time::Duration = std::time::Duration::from_secs(10);

fn is_busy(e: &rusqlite::Error) -> bool {
    matches!(e.sqlite_error_code(), Some(rusqlite::ErrorCode::DatabaseBusy | rusqlite::ErrorCode::DatabaseLocked))
}

/// WAL on, then [`migrate`]. The outer error is SQLite's (retried when busy), the inner
/// one a database this program cannot use.
fn wal_and_migrate(c: &mut Connection, path: &Path) -> Result<Result<(), StoreError>, rusqlite::Error> {
    let mode: String = c.query_row("PRAGMA journal_mode = WAL", [], |r| r.get(0))?;
    if !mode.eq_ignore_ascii_case("wal") {
        return Ok(Err(StoreError::Other(format!("{}: could not enable WAL (journal_mode is {mode})", path.display()))));
    }
    migrate(c)
}

/// Applies the migrations after the database's `user_version`, all in one transaction.
///
/// The version is read inside a `BEGIN IMMEDIATE` transaction (the write lock is
/// taken first), so of two processes opening a new database at once one migrates and
/// the other waits on the lock (`busy_timeout`), then reads the new version and has
/// nothing to do; neither sees "table already exists". A crash mid-way leaves the
/// previous version, whole.
fn migrate(c: &mut Connection) -> Result<Result<(), StoreError>, rusqlite::Error> {
    let current = |c: &Connection| -> rusqlite::Result<i64> { c.query_row("PRAGMA user_version", [], |r| r.get(0)) };
    let newer = |version: i64| {
        StoreError::Other(format!("database schema version {version} is newer than this program's ({})", MIGRATIONS.len()))
    };
    let version = current(c)?;
    if version as usize > MIGRATIONS.len() {
        return Ok(Err(newer(version)));
    }
    if version as usize == MIGRATIONS.len() {
        return Ok(Ok(()));
    }
    let tx = c.transaction_with_behavior(TransactionBehavior::Immediate)?;
    let version = current(&tx)?;
    if version as usize > MIGRATIONS.len() {
        return Ok(Err(newer(version)));
    }
    for (i, sql) in MIGRATIONS.iter().enumerate().skip(version as usize) {
        if let Err(e) = tx.execute_batch(sql) {
            return if is_busy(&e) { Err(e) } else { Ok(Err(StoreError::Other(format!("migration {}: {e}", i + 1)))) };
        }
    }
    tx.execute_batch(&format!("PRAGMA user_version = {}", MIGRATIONS.len()))?;
    tx.commit()?;
    Ok(Ok(()))
}

fn subject_row(r: &rusqlite::Row) -> rusqlite::Result<SubjectRow> {
    Ok(SubjectRow {
        id: r.get(0)?,
        name: r.get(1)?,
        label: r.get(2)?,
        anthropometry: Anthropometry {
            mass_kg: r.get(3)?,
            stature_cm: r.get(4)?,
            hip_to_hip_cm: r.get(5)?,
            femur_cm: r.get(6)?,
            leg_cm: r.get(7)?,
        },
        created_at: r.get(8)?,
        updated_at: r.get(9)?,
    })
}
const SUBJECT_COLS: &str = "id, name, label, mass_kg, stature_cm, hip_to_hip_cm, femur_cm, leg_cm, created_at, updated_at";

fn json_col(r: &rusqlite::Row, i: usize) -> rusqlite::Result<Value> {
    let s: String = r.get(i)?;
    serde_json::from_str(&s).map_err(|e| rusqlite::Error::FromSqlConversionFailure(i, rusqlite::types::Type::Text, Box::new(e)))
}

fn session_row(r: &rusqlite::Row) -> rusqlite::Result<SessionRow> {
    let emg_processing = match r.get::<_, Option<String>>(5)? {
        None => None,
        Some(_) => Some(json_col(r, 5)?),
    };
    Ok(SessionRow { id: r.get(0)?, subject_id: r.get(1)?, session_date: r.get(2)?, body: json_col(r, 3)?, created_at: r.get(4)?, emg_processing })
}
const SESSION_COLS: &str = "id, subject_id, session_date, body, created_at, emg_processing";

fn profile_row(r: &rusqlite::Row) -> rusqlite::Result<ProfileRow> {
    let ids = json_col(r, 3)?;
    Ok(ProfileRow {
        id: r.get(0)?,
        subject_id: r.get(1)?,
        version: r.get(2)?,
        session_ids: ids.as_array().map(|a| a.iter().filter_map(Value::as_i64).collect()).unwrap_or_default(),
        basis_session_id: r.get(4)?,
        group_factors: json_col(r, 5)?,
        tuning: json_col(r, 6)?,
        tuning_run_id: r.get(7)?,
        created_at: r.get(8)?,
    })
}
const PROFILE_COLS: &str = "id, subject_id, version, session_ids, basis_session_id, group_factors, tuning, tuning_run_id, created_at";

/// A hold `h` is in force while the subject's data are those it failed on. Compared
/// here rather than by triggers on PUT and session insert, so that every path that
/// changes the data (including SQL written by hand) voids the hold.
const HOLD_IN_FORCE: &str = "EXISTS (SELECT 1 FROM subjects WHERE id = h.subject_id AND updated_at = h.subject_updated_at
       AND mass_kg = h.mass_kg AND stature_cm = h.stature_cm AND hip_to_hip_cm = h.hip_to_hip_cm
       AND femur_cm = h.femur_cm AND leg_cm = h.leg_cm)
     AND h.session_id IS (SELECT max(id) FROM sessions WHERE subject_id = h.subject_id)";
const HOLD_COLS: &str =
    "subject_id, reason, failed_at, run_id, subject_updated_at, mass_kg, stature_cm, hip_to_hip_cm, femur_cm, leg_cm, session_id";

fn hold_row(r: &rusqlite::Row) -> rusqlite::Result<TuningHold> {
    Ok(TuningHold {
        subject_id: r.get(0)?,
        reason: r.get(1)?,
        failed_at: r.get(2)?,
        run_id: r.get(3)?,
        stamp: DataStamp {
            subject_updated_at: r.get(4)?,
            anthropometry: Anthropometry {
                mass_kg: r.get(5)?,
                stature_cm: r.get(6)?,
                hip_to_hip_cm: r.get(7)?,
                femur_cm: r.get(8)?,
                leg_cm: r.get(9)?,
            },
            session_id: r.get(10)?,
        },
    })
}

fn holds_in(c: &Connection) -> Result<Vec<TuningHold>, StoreError> {
    let mut st = c.prepare_cached(&format!("SELECT {HOLD_COLS} FROM tuning_holds h WHERE {HOLD_IN_FORCE} ORDER BY h.subject_id"))?;
    let rows = st.query_map([], hold_row)?.collect::<Result<Vec<_>, _>>()?;
    Ok(rows)
}

fn stale_in(c: &Connection) -> Result<Vec<i64>, StoreError> {
    let mut st = c.prepare_cached(&format!(
        "SELECT s.subject_id FROM (SELECT subject_id, max(id) AS newest FROM sessions GROUP BY subject_id) s
         LEFT JOIN (SELECT subject_id, max(basis_session_id) AS basis FROM strength_profiles GROUP BY subject_id) p
           ON p.subject_id = s.subject_id
         WHERE (p.basis IS NULL OR p.basis < s.newest)
           AND NOT EXISTS (SELECT 1 FROM tuning_holds h WHERE h.subject_id = s.subject_id AND {HOLD_IN_FORCE})
         ORDER BY s.subject_id"
    ))?;
    let ids = st.query_map([], |r| r.get(0))?.collect::<Result<Vec<i64>, _>>()?;
    Ok(ids)
}

/// Inserts a running run with `pending` to tune and `held` recorded as held back.
fn insert_run(tx: &Connection, pending: &[i64], held: &[TuningHold]) -> Result<i64, StoreError> {
    let id: i64 = tx.query_row(
        &format!("INSERT INTO tuning_runs (status, created_at) VALUES ('running', {NOW}) RETURNING id"),
        [],
        |r| r.get(0),
    )?;
    for s in pending {
        tx.execute("INSERT INTO tuning_run_subjects (run_id, subject_id, status) VALUES (?1, ?2, 'pending')", params![id, s])?;
    }
    for h in held {
        tx.execute(
            "INSERT INTO tuning_run_subjects (run_id, subject_id, status, error, held_since) VALUES (?1, ?2, 'held', ?3, ?4)",
            params![id, h.subject_id, h.reason, h.failed_at],
        )?;
    }
    Ok(id)
}

const TOKEN_COLS: &str = "id, scope, label, created_at, expires_at, last_used_at, revoked_at";

fn token_row(r: &rusqlite::Row) -> rusqlite::Result<TokenRow> {
    let scope: String = r.get(1)?;
    let scope = Scope::parse(&scope).ok_or_else(|| {
        rusqlite::Error::FromSqlConversionFailure(1, rusqlite::types::Type::Text, format!("scope {scope:?} is not read, write or admin").into())
    })?;
    Ok(TokenRow { id: r.get(0)?, scope, label: r.get(2)?, created_at: r.get(3)?, expires_at: r.get(4)?, last_used_at: r.get(5)?, revoked_at: r.get(6)? })
}

fn subject_exists(c: &Connection, id: i64) -> Result<(), StoreError> {
    let found: Option<i64> = c.query_row("SELECT id FROM subjects WHERE id = ?1", [id], |r| r.get(0)).optional()?;
    found.map(|_| ()).ok_or(StoreError::NotFound { what: "subject", id })
}

fn current_profile_in(c: &Connection, subject_id: i64) -> Result<Option<ProfileRow>, StoreError> {
    Ok(c
        .query_row(
            &format!("SELECT {PROFILE_COLS} FROM strength_profiles WHERE subject_id = ?1 ORDER BY version DESC LIMIT 1"),
            [subject_id],
            profile_row,
        )
        .optional()?)
}

impl Store for SqliteStore {
    fn ping(&self) -> Result<(), StoreError> {
        let one: i64 = self.conn()?.query_row("SELECT 1 FROM sqlite_master LIMIT 1", [], |r| r.get(0))?;
        debug_assert_eq!(one, 1);
        Ok(())
    }

    fn create_subject(&self, s: &NewSubject) -> Result<SubjectRow, StoreError> {
        let c = self.conn()?;
        let a = &s.anthropometry;
        let row = c.query_row(
            &format!(
                "INSERT INTO subjects (name, label, mass_kg, stature_cm, hip_to_hip_cm, femur_cm, leg_cm, created_at, updated_at)
                 VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, {NOW}, {NOW}) RETURNING {SUBJECT_COLS}"
            ),
            params![s.name, s.label, a.mass_kg, a.stature_cm, a.hip_to_hip_cm, a.femur_cm, a.leg_cm],
            subject_row,
        )?;
        Ok(row)
    }

    fn list_subjects(&self, after: i64, limit: usize) -> Result<Vec<SubjectRow>, StoreError> {
        let c = self.conn()?;
        let mut st = c.prepare_cached(&format!("SELECT {SUBJECT_COLS} FROM subjects WHERE id > ?1 ORDER BY id LIMIT ?2"))?;
        let rows = st.query_map(params![after, limit as i64], subject_row)?.collect::<Result<Vec<_>, _>>()?;
        Ok(rows)
    }

    fn get_subject(&self, id: i64) -> Result<SubjectRow, StoreError> {
        let c = self.conn()?;
        c.query_row(&format!("SELECT {SUBJECT_COLS} FROM subjects WHERE id = ?1"), [id], subject_row)
            .optional()?
            .ok_or(StoreError::NotFound { what: "subject", id })
    }

    fn update_subject(&self, id: i64, s: &NewSubject) -> Result<SubjectRow, StoreError> {
        let c = self.conn()?;
        let a = &s.anthropometry;
        c.query_row(
            &format!(
                "UPDATE subjects SET name = ?2, label = ?3, mass_kg = ?4, stature_cm = ?5, hip_to_hip_cm = ?6, femur_cm = ?7,
                 leg_cm = ?8, updated_at = {NOW} WHERE id = ?1 RETURNING {SUBJECT_COLS}"
            ),
            params![id, s.name, s.label, a.mass_kg, a.stature_cm, a.hip_to_hip_cm, a.femur_cm, a.leg_cm],
            subject_row,
        )
        .optional()?
        .ok_or(StoreError::NotFound { what: "subject", id })
    }

    fn delete_subject(&self, id: i64) -> Result<(), StoreError> {
        let mut c = self.conn()?;
        let tx = c.transaction_with_behavior(TransactionBehavior::Immediate)?;
        tx.execute(
            "DELETE FROM idempotency_keys WHERE resource_id IN (SELECT id FROM sessions WHERE subject_id = ?1)",
            [id],
        )?;
        let n = tx.execute("DELETE FROM subjects WHERE id = ?1", [id])?;
        tx.commit()?;
        if n == 0 {
            return Err(StoreError::NotFound { what: "subject", id });
        }
        Ok(())
    }

    fn count_subjects(&self) -> Result<i64, StoreError> {
        Ok(self.conn()?.query_row("SELECT count(*) FROM subjects", [], |r| r.get(0))?)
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
        let tx = c.transaction_with_behavior(TransactionBehavior::Immediate)?;
        subject_exists(&tx, subject_id)?;
        if let Some(k) = idempotency {
            let seen: Option<(String, i64)> = tx
                .query_row(
                    "SELECT request_hash, resource_id FROM idempotency_keys WHERE scope = ?1 AND key = ?2",
                    params![k.scope, k.key],
                    |r| Ok((r.get(0)?, r.get(1)?)),
                )
                .optional()?;
            if let Some((hash, session_id)) = seen {
                if hash != k.request_hash {
                    return Err(StoreError::IdempotencyMismatch { key: k.key.clone() });
                }
                let row = tx.query_row(
                    &format!("SELECT {SESSION_COLS} FROM sessions WHERE id = ?1 AND subject_id = ?2"),
                    params![session_id, subject_id],
                    session_row,
                )?;
                return Ok((row, true));
            }
        }
        let row = tx.query_row(
            &format!(
                "INSERT INTO sessions (subject_id, session_date, body, emg_processing, created_at) VALUES (?1, ?2, ?3, ?4, {NOW})
                 RETURNING {SESSION_COLS}"
            ),
            params![subject_id, session_date, serde_json::to_string(body)?, emg_processing.map(serde_json::to_string).transpose()?],
            session_row,
        )?;
        if let Some(k) = idempotency {
            tx.execute(
                &format!("INSERT INTO idempotency_keys (scope, key, request_hash, resource_id, created_at) VALUES (?1, ?2, ?3, ?4, {NOW})"),
                params![k.scope, k.key, k.request_hash, row.id],
            )?;
        }
        tx.commit()?;
        Ok((row, false))
    }

    fn list_sessions(&self, subject_id: i64, after: i64, limit: usize) -> Result<Vec<SessionRow>, StoreError> {
        let c = self.conn()?;
        subject_exists(&c, subject_id)?;
        let mut st = c.prepare_cached(&format!(
            "SELECT {SESSION_COLS} FROM sessions WHERE subject_id = ?1 AND id > ?2 ORDER BY id LIMIT ?3"
        ))?;
        let rows = st.query_map(params![subject_id, after, limit as i64], session_row)?.collect::<Result<Vec<_>, _>>()?;
        Ok(rows)
    }

    fn get_session(&self, subject_id: i64, session_id: i64) -> Result<SessionRow, StoreError> {
        let c = self.conn()?;
        subject_exists(&c, subject_id)?;
        c.query_row(
            &format!("SELECT {SESSION_COLS} FROM sessions WHERE id = ?1 AND subject_id = ?2"),
            params![session_id, subject_id],
            session_row,
        )
        .optional()?
        .ok_or(StoreError::NotFound { what: "session", id: session_id })
    }

    fn newest_session(&self, subject_id: i64) -> Result<Option<SessionRow>, StoreError> {
        let c = self.conn()?;
        subject_exists(&c, subject_id)?;
        Ok(c
            .query_row(
                &format!("SELECT {SESSION_COLS} FROM sessions WHERE subject_id = ?1 ORDER BY id DESC LIMIT 1"),
                [subject_id],
                session_row,
            )
            .optional()?)
    }

    fn insert_profile(&self, subject_id: i64, p: &NewProfile, only_if_stale: bool) -> Result<Option<ProfileRow>, StoreError> {
        let mut c = self.conn()?;
        let tx = c.transaction_with_behavior(TransactionBehavior::Immediate)?;
        subject_exists(&tx, subject_id)?;
        let current = current_profile_in(&tx, subject_id)?;
        if only_if_stale && current.as_ref().is_some_and(|cur| cur.basis_session_id >= p.basis_session_id) {
            return Ok(None);
        }
        let version = current.map_or(1, |cur| cur.version + 1);
        // A success ends any hold, whatever data it was stamped with.
        tx.execute("DELETE FROM tuning_holds WHERE subject_id = ?1", [subject_id])?;
        let row = tx.query_row(
            &format!(
                "INSERT INTO strength_profiles (subject_id, version, session_ids, basis_session_id, group_factors, tuning, tuning_run_id, created_at)
                 VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, {NOW}) RETURNING {PROFILE_COLS}"
            ),
            params![
                subject_id,
                version,
                serde_json::to_string(&p.session_ids)?,
                p.basis_session_id,
                serde_json::to_string(&p.group_factors)?,
                serde_json::to_string(&p.tuning)?,
                p.tuning_run_id
            ],
            profile_row,
        )?;
        tx.commit()?;
        Ok(Some(row))
    }

    fn list_profiles(&self, subject_id: i64, after: i64, limit: usize) -> Result<Vec<ProfileRow>, StoreError> {
        let c = self.conn()?;
        subject_exists(&c, subject_id)?;
        let mut st = c.prepare_cached(&format!(
            "SELECT {PROFILE_COLS} FROM strength_profiles WHERE subject_id = ?1 AND version > ?2 ORDER BY version LIMIT ?3"
        ))?;
        let rows = st.query_map(params![subject_id, after, limit as i64], profile_row)?.collect::<Result<Vec<_>, _>>()?;
        Ok(rows)
    }

    fn current_profile(&self, subject_id: i64) -> Result<Option<ProfileRow>, StoreError> {
        let c = self.conn()?;
        subject_exists(&c, subject_id)?;
        current_profile_in(&c, subject_id)
    }

    fn get_profile_version(&self, subject_id: i64, version: i64) -> Result<ProfileRow, StoreError> {
        let c = self.conn()?;
        subject_exists(&c, subject_id)?;
        c.query_row(
            &format!("SELECT {PROFILE_COLS} FROM strength_profiles WHERE subject_id = ?1 AND version = ?2"),
            params![subject_id, version],
            profile_row,
        )
        .optional()?
        .ok_or(StoreError::NotFound { what: "strength profile version", id: version })
    }

    fn stale_subjects(&self) -> Result<Vec<i64>, StoreError> {
        stale_in(&*self.conn()?)
    }

    fn hold_subject(&self, h: &NewHold) -> Result<TuningHold, StoreError> {
        let mut c = self.conn()?;
        let tx = c.transaction_with_behavior(TransactionBehavior::Immediate)?;
        subject_exists(&tx, h.subject_id)?;
        let a = &h.stamp.anthropometry;
        let row = tx.query_row(
            &format!(
                "INSERT INTO tuning_holds (subject_id, reason, failed_at, run_id, subject_updated_at,
                   mass_kg, stature_cm, hip_to_hip_cm, femur_cm, leg_cm, session_id)
                 VALUES (?1, ?2, {NOW}, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)
                 ON CONFLICT (subject_id) DO UPDATE SET reason = excluded.reason, failed_at = excluded.failed_at,
                   run_id = excluded.run_id, subject_updated_at = excluded.subject_updated_at,
                   mass_kg = excluded.mass_kg, stature_cm = excluded.stature_cm, hip_to_hip_cm = excluded.hip_to_hip_cm,
                   femur_cm = excluded.femur_cm, leg_cm = excluded.leg_cm, session_id = excluded.session_id
                 RETURNING {HOLD_COLS}"
            ),
            params![
                h.subject_id,
                h.reason,
                h.run_id,
                h.stamp.subject_updated_at,
                a.mass_kg,
                a.stature_cm,
                a.hip_to_hip_cm,
                a.femur_cm,
                a.leg_cm,
                h.stamp.session_id
            ],
            hold_row,
        )?;
        tx.commit()?;
        Ok(row)
    }

    fn held_subjects(&self) -> Result<Vec<TuningHold>, StoreError> {
        holds_in(&*self.conn()?)
    }

    fn seed_if_empty(&self, subjects: &[(NewSubject, Value)]) -> Result<SeedOutcome, StoreError> {
        let mut c = self.conn()?;
        let tx = c.transaction_with_behavior(TransactionBehavior::Immediate)?;
        let n: i64 = tx.query_row("SELECT count(*) FROM subjects", [], |r| r.get(0))?;
        if n > 0 {
            return Ok(SeedOutcome::AlreadyHas(n));
        }
        for (s, session) in subjects {
            let a = &s.anthropometry;
            let id: i64 = tx.query_row(
                &format!(
                    "INSERT INTO subjects (name, label, mass_kg, stature_cm, hip_to_hip_cm, femur_cm, leg_cm, created_at, updated_at)
                     VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, {NOW}, {NOW}) RETURNING id"
                ),
                params![s.name, s.label, a.mass_kg, a.stature_cm, a.hip_to_hip_cm, a.femur_cm, a.leg_cm],
                |r| r.get(0),
            )?;
            tx.execute(
                &format!("INSERT INTO sessions (subject_id, session_date, body, created_at) VALUES (?1, NULL, ?2, {NOW})"),
                params![id, serde_json::to_string(session)?],
            )?;
        }
        tx.commit()?;
        Ok(SeedOutcome::Seeded(subjects.len()))
    }

    fn create_token_with(&self, sha256_hex: &str, scope: Scope, label: Option<&str>, expires_in_s: Option<i64>) -> Result<TokenRow, StoreError> {
        let c = self.conn()?;
        let modifier = expires_in_s.map(|s| format!("+{s} seconds"));
        Ok(c.query_row(
            &format!(
                "INSERT INTO tokens (sha256, scope, label, created_at, expires_at)
                 VALUES (?1, ?2, ?3, {NOW}, CASE WHEN ?4 IS NULL THEN NULL ELSE strftime('%Y-%m-%dT%H:%M:%fZ', 'now', ?4) END)
                 RETURNING {TOKEN_COLS}"
            ),
            params![sha256_hex, scope.as_str(), label, modifier],
            token_row,
        )?)
    }

    fn token_scope(&self, sha256_hex: &str) -> Result<Option<Scope>, StoreError> {
        let c = self.conn()?;
        let s: Option<String> = c
            .query_row(
                &format!("SELECT scope FROM tokens WHERE sha256 = ?1 AND revoked_at IS NULL AND (expires_at IS NULL OR expires_at > {NOW})"),
                [sha256_hex],
                |r| r.get(0),
            )
            .optional()?;
        Ok(s.and_then(|s| Scope::parse(&s)))
    }

    fn authenticate(&self, sha256_hex: &str) -> Result<TokenCheck, StoreError> {
        let c = self.conn()?;
        let found: Option<(i64, String, bool, bool, bool)> = c
            .query_row(
                &format!(
                    "SELECT id, scope, revoked_at IS NOT NULL, expires_at IS NOT NULL AND expires_at <= {NOW},
                            last_used_at IS NULL OR last_used_at < strftime('%Y-%m-%dT%H:%M:%fZ', 'now', '-{LAST_USED_RESOLUTION_S} seconds')
                     FROM tokens WHERE sha256 = ?1"
                ),
                [sha256_hex],
                |r| Ok((r.get(0)?, r.get(1)?, r.get(2)?, r.get(3)?, r.get(4)?)),
            )
            .optional()?;
        let Some((id, scope, revoked, expired, stale_use)) = found else { return Ok(TokenCheck::Unknown) };
        if revoked {
            return Ok(TokenCheck::Revoked);
        }
        if expired {
            return Ok(TokenCheck::Expired);
        }
        let scope = Scope::parse(&scope).ok_or_else(|| StoreError::Other(format!("token {id}: stored scope {scope:?} is not read, write or admin")))?;
        if stale_use {
            // Best effort: a busy database must not fail the request it authorises.
            if let Err(e) = c.execute(&format!("UPDATE tokens SET last_used_at = {NOW} WHERE id = ?1"), [id]) {
                tracing::warn!(token = id, error = %e, "could not record the token's last use");
            }
        }
        Ok(TokenCheck::Valid { id, scope })
    }

    fn list_tokens(&self) -> Result<Vec<TokenRow>, StoreError> {
        let c = self.conn()?;
        let mut st = c.prepare_cached(&format!("SELECT {TOKEN_COLS} FROM tokens ORDER BY id"))?;
        let rows = st.query_map([], token_row)?.collect::<Result<Vec<_>, _>>()?;
        Ok(rows)
    }

    fn revoke_token(&self, id: i64) -> Result<TokenRow, StoreError> {
        let c = self.conn()?;
        c.query_row(
            &format!("UPDATE tokens SET revoked_at = coalesce(revoked_at, {NOW}) WHERE id = ?1 RETURNING {TOKEN_COLS}"),
            [id],
            token_row,
        )
        .optional()?
        .ok_or(StoreError::NotFound { what: "token", id })
    }

    fn create_run(&self, subject_ids: &[i64]) -> Result<RunRow, StoreError> {
        let mut c = self.conn()?;
        let tx = c.transaction_with_behavior(TransactionBehavior::Immediate)?;
        let id = insert_run(&tx, subject_ids, &[])?;
        tx.commit()?;
        drop(c);
        self.get_run(id)
    }

    fn create_run_for_stale(&self) -> Result<RunRow, StoreError> {
        let mut c = self.conn()?;
        let tx = c.transaction_with_behavior(TransactionBehavior::Immediate)?;
        let stale = stale_in(&tx)?;
        let held = holds_in(&tx)?;
        let id = insert_run(&tx, &stale, &held)?;
        tx.commit()?;
        drop(c);
        self.get_run(id)
    }

    fn finish_run_subject(&self, run_id: i64, s: &RunSubject) -> Result<(), StoreError> {
        let c = self.conn()?;
        c.execute(
            "UPDATE tuning_run_subjects SET status = ?3, profile_id = ?4, error = ?5, lease_until = NULL
             WHERE run_id = ?1 AND subject_id = ?2 AND status = 'pending'",
            params![run_id, s.subject_id, s.status, s.profile_id, s.error],
        )?;
        Ok(())
    }

    fn claim_run_subject(&self, run_id: i64, worker: &str, lease_s: f64) -> Result<Claim, StoreError> {
        let mut c = self.conn()?;
        // One writer at a time (BEGIN IMMEDIATE) stands in for PostgreSQL's SKIP LOCKED.
        let tx = c.transaction_with_behavior(TransactionBehavior::Immediate)?;
        let running: Option<String> = tx.query_row("SELECT status FROM tuning_runs WHERE id = ?1", [run_id], |r| r.get(0)).optional()?;
        if running.as_deref() != Some("running") {
            return Ok(Claim::Done);
        }
        let free: Option<i64> = tx
            .query_row(
                &format!(
                    "SELECT subject_id FROM tuning_run_subjects WHERE run_id = ?1 AND status = 'pending'
                       AND (lease_until IS NULL OR lease_until < {NOW}) ORDER BY subject_id LIMIT 1"
                ),
                [run_id],
                |r| r.get(0),
            )
            .optional()?;
        if let Some(subject_id) = free {
            tx.execute(
                "UPDATE tuning_run_subjects SET claimed_by = ?3, lease_until = strftime('%Y-%m-%dT%H:%M:%fZ', 'now', ?4)
                 WHERE run_id = ?1 AND subject_id = ?2",
                params![run_id, subject_id, worker, format!("{lease_s:+} seconds")],
            )?;
            tx.commit()?;
            return Ok(Claim::Subject(subject_id));
        }
        let pending: i64 =
            tx.query_row("SELECT count(*) FROM tuning_run_subjects WHERE run_id = ?1 AND status = 'pending'", [run_id], |r| r.get(0))?;
        if pending > 0 {
            return Ok(Claim::Wait);
        }
        tx.execute(
            &format!(
                "UPDATE tuning_runs SET finished_at = {NOW},
                   status = CASE WHEN EXISTS (SELECT 1 FROM tuning_run_subjects WHERE run_id = ?1 AND status = 'failed') THEN 'failed' ELSE 'succeeded' END
                 WHERE id = ?1 AND status = 'running'"
            ),
            [run_id],
        )?;
        tx.commit()?;
        Ok(Claim::Done)
    }

    fn join_or_create_run(&self) -> Result<RunRow, StoreError> {
        let mut c = self.conn()?;
        let tx = c.transaction_with_behavior(TransactionBehavior::Immediate)?;
        let running: Option<i64> =
            tx.query_row("SELECT id FROM tuning_runs WHERE status = 'running' ORDER BY id DESC LIMIT 1", [], |r| r.get(0)).optional()?;
        let id = match running {
            Some(id) => id,
            None => {
                let stale = stale_in(&tx)?;
                let held = holds_in(&tx)?;
                insert_run(&tx, &stale, &held)?
            }
        };
        tx.commit()?;
        drop(c);
        self.get_run(id)
    }

    fn finish_run(&self, run_id: i64, status: &str) -> Result<(), StoreError> {
        let c = self.conn()?;
        c.execute(&format!("UPDATE tuning_runs SET status = ?2, finished_at = {NOW} WHERE id = ?1"), params![run_id, status])?;
        Ok(())
    }

    fn run_progress(&self, run_id: i64) -> Result<(usize, usize), StoreError> {
        let (done, total): (i64, i64) = self.conn()?.query_row(
            "SELECT coalesce(sum(CASE WHEN status <> 'pending' THEN 1 ELSE 0 END), 0), count(*) FROM tuning_run_subjects WHERE run_id = ?1 AND status <> 'held'",
            params![run_id],
            |r| Ok((r.get(0)?, r.get(1)?)),
        )?;
        Ok((done as usize, total as usize))
    }

    fn get_run(&self, run_id: i64) -> Result<RunRow, StoreError> {
        let c = self.conn()?;
        let (status, created_at, finished_at) = c
            .query_row("SELECT status, created_at, finished_at FROM tuning_runs WHERE id = ?1", [run_id], |r| {
                Ok((r.get(0)?, r.get(1)?, r.get(2)?))
            })
            .optional()?
            .ok_or(StoreError::NotFound { what: "tuning run", id: run_id })?;
        let mut st = c.prepare_cached(
            "SELECT subject_id, status, profile_id, error, held_since FROM tuning_run_subjects WHERE run_id = ?1 ORDER BY subject_id",
        )?;
        let subjects = st
            .query_map([run_id], |r| {
                Ok(RunSubject { subject_id: r.get(0)?, status: r.get(1)?, profile_id: r.get(2)?, error: r.get(3)?, held_since: r.get(4)? })
            })?
            .collect::<Result<Vec<_>, _>>()?;
        Ok(RunRow { id: run_id, status, created_at, finished_at, subjects })
    }

    fn interrupt_stale_runs(&self) -> Result<usize, StoreError> {
        let c = self.conn()?;
        Ok(c.execute(&format!("UPDATE tuning_runs SET status = 'interrupted', finished_at = {NOW} WHERE status = 'running'"), [])?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn store() -> (SqliteStore, PathBuf) {
        let dir = std::env::temp_dir().join(format!("legforce-store-{}-{}", std::process::id(), rand_suffix()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("t.db");
        (SqliteStore::open(&path).unwrap(), dir)
    }
    fn rand_suffix() -> u64 {
        let mut b = [0u8; 8];
        getrandom::fill(&mut b).unwrap();
        u64::from_le_bytes(b)
    }

    // The behaviour both backends share is tested on each by tests/store_suite.rs;
    // what is SQLite's own (WAL, user_version, upgrading an old file) is tested here.

    #[test]
    fn migrations_are_applied_once_and_wal_is_on() {
        let (s, dir) = store();
        drop(s);
        let s = SqliteStore::open(&dir.join("t.db")).unwrap();
        let c = s.conn().unwrap();
        let v: i64 = c.query_row("PRAGMA user_version", [], |r| r.get(0)).unwrap();
        assert_eq!(v as usize, MIGRATIONS.len());
        let mode: String = c.query_row("PRAGMA journal_mode", [], |r| r.get(0)).unwrap();
        assert_eq!(mode, "wal");
    }

    fn hold_on_current_data(s: &SqliteStore, subject_id: i64, reason: &str) -> TuningHold {
        let sub = s.get_subject(subject_id).unwrap();
        let session_id = s.newest_session(subject_id).unwrap().map(|x| x.id);
        let stamp = DataStamp { subject_updated_at: sub.updated_at, anthropometry: sub.anthropometry, session_id };
        s.hold_subject(&NewHold { subject_id, reason: reason.into(), run_id: None, stamp }).unwrap()
    }

    #[test]
    fn a_version_2_database_gains_holds_and_keeps_its_runs() {
        let dir = std::env::temp_dir().join(format!("legforce-store-v2-{}-{}", std::process::id(), rand_suffix()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("t.db");
        {
            // Written by the program before holds: schema 2, a 10 kg subject and its failed run.
            let c = Connection::open(&path).unwrap();
            c.execute_batch(MIGRATIONS[0]).unwrap();
            c.execute_batch(MIGRATIONS[1]).unwrap();
            c.execute_batch(
                "PRAGMA user_version = 2;
                 INSERT INTO subjects (id, mass_kg, stature_cm, hip_to_hip_cm, femur_cm, leg_cm, created_at, updated_at)
                   VALUES (1, 10, 175, 16.7, 42, 41, '2026-01-01T00:00:00.000Z', '2026-01-01T00:00:00.000Z');
                 INSERT INTO sessions (subject_id, body, created_at) VALUES (1, '{}', '2026-01-01T00:00:00.000Z');
                 INSERT INTO tuning_runs (id, status, created_at, finished_at) VALUES (1, 'failed', '2026-01-02T00:00:00.000Z', '2026-01-02T00:00:01.000Z');
                 INSERT INTO tuning_run_subjects (run_id, subject_id, status, error) VALUES (1, 1, 'failed', 'mass_kg: 10 kg is outside 20 to 300 kg');",
            )
            .unwrap();
        }
        let s = SqliteStore::open(&path).unwrap();
        let r = s.get_run(1).unwrap();
        assert_eq!((r.subjects[0].status.as_str(), r.subjects[0].held_since.as_deref()), ("failed", None));
        // No hold is made up for the old failure (its data stamp was never recorded):
        // the next run tries the subject once and records the hold itself.
        assert!(s.held_subjects().unwrap().is_empty());
        assert_eq!(s.stale_subjects().unwrap(), vec![1]);
        hold_on_current_data(&s, 1, "mass_kg: 10 kg is outside 20 to 300 kg");
        assert!(s.stale_subjects().unwrap().is_empty());
    }
}
