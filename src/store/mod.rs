//! Persistence for the HTTP service: the [`Store`] trait, its error, and row types.
//!
//! The service talks to storage only through [`Store`] (atuin's `Database` trait).
//! Two implementations: [`sqlite::SqliteStore`] (embedded SQLite, WAL, migrations
//! embedded from `migrations/`; the default, for one machine) and
//! [`postgres::PostgresStore`] (a shared PostgreSQL server, migrations from
//! `migrations/postgres/`; for several replicas). [`open`] picks one from `--db`.
//! Calls are synchronous; the API runs them on tokio's blocking pool.

pub mod postgres;
pub mod sqlite;

use std::path::Path;
use std::sync::Arc;

/// Whether `--db` names a PostgreSQL server (`postgres://` or `postgresql://`) rather
/// than a SQLite file.
pub fn is_postgres_url(db: &str) -> bool {
    db.starts_with("postgres://") || db.starts_with("postgresql://")
}

/// Opens the store `--db` names: a `postgres://` URL is PostgreSQL, anything else a
/// SQLite file path (created and migrated if missing). Migrations are applied either way.
pub fn open(db: &Path) -> Result<Arc<dyn Store>, StoreError> {
    match db.to_str().filter(|s| is_postgres_url(s)) {
        Some(url) => Ok(Arc::new(postgres::PostgresStore::connect(url)?)),
        None => Ok(Arc::new(sqlite::SqliteStore::open(db)?)),
    }
}

/// `--db` for logs and messages: a URL without its password.
pub fn display_db(db: &Path) -> String {
    match db.to_str().filter(|s| is_postgres_url(s)) {
        Some(url) => postgres::redact_url(url),
        None => db.display().to_string(),
    }
}

use serde_json::Value;
use thiserror::Error;

#[derive(Debug, Error)]
pub enum StoreError {
    #[error("{what} {id} not found")]
    NotFound { what: &'static str, id: i64 },
    /// The same Idempotency-Key was used before with a different request body.
    #[error("Idempotency-Key {key:?} was already used with a different request body")]
    IdempotencyMismatch { key: String },
    #[error("conflict: {0}")]
    Conflict(String),
    /// The database cannot be reached (connection refused or lost, pool exhausted
    /// past its wait): the request may succeed later (503, not 500).
    #[error("database unavailable: {0}")]
    Unavailable(String),
    #[error("storage: {0}")]
    Other(String),
}

impl From<rusqlite::Error> for StoreError {
    fn from(e: rusqlite::Error) -> StoreError {
        StoreError::Other(e.to_string())
    }
}

impl From<serde_json::Error> for StoreError {
    fn from(e: serde_json::Error) -> StoreError {
        StoreError::Other(format!("stored JSON: {e}"))
    }
}

/// Anthropometry of a subject: the prediction request's `subject`, one type and one rule.
pub use crate::tasks::Anthropometry;

#[derive(Clone, Debug, PartialEq)]
pub struct NewSubject {
    pub name: Option<String>,
    pub label: Option<String>,
    pub anthropometry: Anthropometry,
}

#[derive(Clone, Debug, PartialEq)]
pub struct SubjectRow {
    pub id: i64,
    pub name: Option<String>,
    pub label: Option<String>,
    pub anthropometry: Anthropometry,
    pub created_at: String,
    pub updated_at: String,
}

#[derive(Clone, Debug, PartialEq)]
pub struct SessionRow {
    pub id: i64,
    pub subject_id: i64,
    pub session_date: Option<String>,
    /// The validated session body: mvc_forces_N, trials, emg, emg_max.
    pub body: Value,
    pub created_at: String,
    /// For a session uploaded as raw EMG: the processed session (trials, channel_max,
    /// sources with each raw file's SHA-256, notes); `None` for sessions posted as values.
    pub emg_processing: Option<Value>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ProfileRow {
    pub id: i64,
    pub subject_id: i64,
    /// 1, 2, ... per subject; never reused.
    pub version: i64,
    /// Sessions whose data the tuning used.
    pub session_ids: Vec<i64>,
    /// The subject's newest session when the profile was computed; a session
    /// with a larger id makes the profile stale for the tuning run.
    pub basis_session_id: i64,
    /// `{"knee_flexors":..,"knee_extensors":..,"hip_abductors":..,"hip_adductors":..}`.
    pub group_factors: Value,
    /// The whole tune_value output (channels, group_factors, warnings).
    pub tuning: Value,
    pub tuning_run_id: Option<i64>,
    pub created_at: String,
}

#[derive(Clone, Debug, PartialEq)]
pub struct NewProfile {
    pub session_ids: Vec<i64>,
    pub basis_session_id: i64,
    pub group_factors: Value,
    pub tuning: Value,
    pub tuning_run_id: Option<i64>,
}

/// Token scopes; each implies the ones below it.
#[derive(Copy, Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Scope {
    Read,
    Write,
    Admin,
}

impl Scope {
    pub fn as_str(self) -> &'static str {
        match self {
            Scope::Read => "read",
            Scope::Write => "write",
            Scope::Admin => "admin",
        }
    }
    pub fn parse(s: &str) -> Option<Scope> {
        match s {
            "read" => Some(Scope::Read),
            "write" => Some(Scope::Write),
            "admin" => Some(Scope::Admin),
            _ => None,
        }
    }
    /// Whether a token of this scope may do what `needed` requires.
    pub fn allows(self, needed: Scope) -> bool {
        self >= needed
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct RunSubject {
    pub subject_id: i64,
    /// "pending", "succeeded", "failed", "skipped" (already up to date) or "held"
    /// (held back by an earlier failure on the same data; `error` is its reason).
    pub status: String,
    pub profile_id: Option<i64>,
    pub error: Option<String>,
    /// For "held": when the failure that holds the subject back happened.
    pub held_since: Option<String>,
}

/// The data a subject's tuning read; a failure is held against exactly these.
#[derive(Clone, Debug, PartialEq)]
pub struct DataStamp {
    pub subject_updated_at: String,
    /// Tuning reads it; kept beside `subject_updated_at` so that an edit is seen even
    /// when it leaves the millisecond timestamp unchanged.
    pub anthropometry: Anthropometry,
    /// The newest session's id (`None`: the subject had no session).
    pub session_id: Option<i64>,
}

/// A tuning failure to record: the subject stays out of tuning runs while its data
/// still match `stamp`.
#[derive(Clone, Debug, PartialEq)]
pub struct NewHold {
    pub subject_id: i64,
    pub reason: String,
    pub run_id: Option<i64>,
    pub stamp: DataStamp,
}

#[derive(Clone, Debug, PartialEq)]
pub struct TuningHold {
    pub subject_id: i64,
    pub reason: String,
    pub failed_at: String,
    pub run_id: Option<i64>,
    pub stamp: DataStamp,
}

#[derive(Clone, Debug, PartialEq)]
pub struct RunRow {
    pub id: i64,
    /// "running", "succeeded", "failed" (some subject failed) or "interrupted" (process died).
    pub status: String,
    pub created_at: String,
    pub finished_at: Option<String>,
    pub subjects: Vec<RunSubject>,
}

/// What [`Store::claim_run_subject`] found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Claim {
    /// This subject is the caller's until its lease expires.
    Subject(i64),
    /// Pending subjects remain, all leased by other workers: ask again later (one of
    /// them may die, and its lease then expires).
    Wait,
    /// Nothing is pending (or the run is no longer running); a running run has been
    /// given its final status ("failed" if any subject failed, else "succeeded").
    Done,
}

/// What [`Store::seed_if_empty`] did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SeedOutcome {
    /// Stored this many subjects, each with its session.
    Seeded(usize),
    /// The database already had this many subjects; nothing stored.
    AlreadyHas(i64),
}

/// `last_used_at` is written only when older than this, seconds.
pub const LAST_USED_RESOLUTION_S: i64 = 60;

/// A token as stored, without its hash.
#[derive(Clone, Debug, PartialEq)]
pub struct TokenRow {
    pub id: i64,
    pub scope: Scope,
    pub label: Option<String>,
    pub created_at: String,
    pub expires_at: Option<String>,
    pub last_used_at: Option<String>,
    pub revoked_at: Option<String>,
}

/// The verdict on a presented token.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TokenCheck {
    Unknown,
    Revoked,
    Expired,
    Valid { id: i64, scope: Scope },
}

/// An Idempotency-Key with the hash of the request it came with.
#[derive(Clone, Debug)]
pub struct Idempotency {
    pub scope: String,
    pub key: String,
    pub request_hash: String,
}

/// What the HTTP service stores. Every method is one transaction.
pub trait Store: Send + Sync {
    /// A trivial query: the database answers.
    fn ping(&self) -> Result<(), StoreError>;

    fn create_subject(&self, s: &NewSubject) -> Result<SubjectRow, StoreError>;
    /// Subjects with id > `after`, ascending, at most `limit`.
    fn list_subjects(&self, after: i64, limit: usize) -> Result<Vec<SubjectRow>, StoreError>;
    fn get_subject(&self, id: i64) -> Result<SubjectRow, StoreError>;
    fn update_subject(&self, id: i64, s: &NewSubject) -> Result<SubjectRow, StoreError>;
    /// Deletes the subject with its sessions and profiles.
    fn delete_subject(&self, id: i64) -> Result<(), StoreError>;
    fn count_subjects(&self) -> Result<i64, StoreError>;

    /// Stores a session (with the EMG processing it came from, if any); with an
    /// idempotency key already seen for the same request, returns the stored session
    /// and `true` (a replay) instead.
    fn create_session(
        &self,
        subject_id: i64,
        session_date: Option<&str>,
        body: &Value,
        emg_processing: Option<&Value>,
        idempotency: Option<&Idempotency>,
    ) -> Result<(SessionRow, bool), StoreError>;
    fn list_sessions(&self, subject_id: i64, after: i64, limit: usize) -> Result<Vec<SessionRow>, StoreError>;
    fn get_session(&self, subject_id: i64, session_id: i64) -> Result<SessionRow, StoreError>;
    /// The most recently stored session of the subject.
    fn newest_session(&self, subject_id: i64) -> Result<Option<SessionRow>, StoreError>;

    /// Stores the next profile version. With `only_if_stale`, stores nothing
    /// (returns `None`) unless the subject's current profile is older than
    /// `p.basis_session_id`, so a repeated tuning run never duplicates a profile.
    fn insert_profile(&self, subject_id: i64, p: &NewProfile, only_if_stale: bool) -> Result<Option<ProfileRow>, StoreError>;
    fn list_profiles(&self, subject_id: i64, after: i64, limit: usize) -> Result<Vec<ProfileRow>, StoreError>;
    fn current_profile(&self, subject_id: i64) -> Result<Option<ProfileRow>, StoreError>;
    fn get_profile_version(&self, subject_id: i64, version: i64) -> Result<ProfileRow, StoreError>;
    /// Subjects having a session newer than their current profile (or sessions and no
    /// profile), leaving out those held back (see [`Store::held_subjects`]).
    fn stale_subjects(&self) -> Result<Vec<i64>, StoreError>;

    /// Records a tuning failure, replacing the subject's earlier one.
    fn hold_subject(&self, hold: &NewHold) -> Result<TuningHold, StoreError>;
    /// The holds in force: subjects whose `updated_at` and newest session are still
    /// those of their recorded failure. A PUT or a new session voids a hold; a stored
    /// profile deletes it.
    fn held_subjects(&self) -> Result<Vec<TuningHold>, StoreError>;

    /// Loads the study's subjects, each with its session, in one transaction, if the
    /// database has no subjects; otherwise stores nothing. Concurrent seeders are
    /// serialised by the transaction, so exactly one of them stores the set.
    fn seed_if_empty(&self, subjects: &[(NewSubject, Value)]) -> Result<SeedOutcome, StoreError>;

    /// Stores the token's SHA-256 (hex), never the token; never expires.
    fn create_token(&self, sha256_hex: &str, scope: Scope, label: Option<&str>) -> Result<i64, StoreError> {
        self.create_token_with(sha256_hex, scope, label, None).map(|t| t.id)
    }
    /// Stores the token's SHA-256 (hex); `expires_in_s` from now (None: never expires).
    fn create_token_with(&self, sha256_hex: &str, scope: Scope, label: Option<&str>, expires_in_s: Option<i64>) -> Result<TokenRow, StoreError>;
    /// The scope of a live token (not revoked, not expired); records no use.
    fn token_scope(&self, sha256_hex: &str) -> Result<Option<Scope>, StoreError>;
    /// Checks a token for a request and records its use (`last_used_at`) when the stored
    /// time is more than [`LAST_USED_RESOLUTION_S`] old: at most one write per token per minute.
    fn authenticate(&self, sha256_hex: &str) -> Result<TokenCheck, StoreError>;
    /// Every token, revoked and expired ones included, by id.
    fn list_tokens(&self) -> Result<Vec<TokenRow>, StoreError>;
    /// Revokes a token (effective on its next request); revoking a revoked token keeps
    /// the first revocation time. NotFound for an unknown id.
    fn revoke_token(&self, id: i64) -> Result<TokenRow, StoreError>;

    fn create_run(&self, subject_ids: &[i64]) -> Result<RunRow, StoreError>;
    /// A run over the stale subjects ("pending") with the held-back ones recorded as
    /// "held", chosen in the run's own transaction so that no subject is both.
    fn create_run_for_stale(&self) -> Result<RunRow, StoreError>;
    /// Records a subject's outcome, if it is still pending (a worker whose lease
    /// expired and whose subject another worker finished changes nothing).
    fn finish_run_subject(&self, run_id: i64, subject: &RunSubject) -> Result<(), StoreError>;
    /// Takes one pending subject of a running run whose lease is free or expired, for
    /// `worker`, leased for `lease_s` seconds from now. Concurrent callers never get the
    /// same subject while its lease lasts.
    fn claim_run_subject(&self, run_id: i64, worker: &str, lease_s: f64) -> Result<Claim, StoreError>;
    /// The newest running run, or (none running) a new run over the stale subjects as
    /// [`Store::create_run_for_stale`]; serialised so that workers starting at once
    /// all get the same run.
    fn join_or_create_run(&self) -> Result<RunRow, StoreError>;
    fn finish_run(&self, run_id: i64, status: &str) -> Result<(), StoreError>;
    fn get_run(&self, run_id: i64) -> Result<RunRow, StoreError>;
    /// A run's (done, total) over the subjects it tunes (not the held ones): the
    /// progress count, without reading every subject row.
    fn run_progress(&self, run_id: i64) -> Result<(usize, usize), StoreError>;
    /// Marks runs left "running" by a process that died as "interrupted"; returns how
    /// many. Only for a store one process owns: on a shared store another replica may
    /// be working on the run.
    fn interrupt_stale_runs(&self) -> Result<usize, StoreError>;
}
