//! A fresh database of either backend for the store tests: a SQLite file in a new
//! temporary directory, or a new database on the PostgreSQL server that
//! `LEGFORCE_TEST_PG` names (`.ci/run` starts one and sets it).
//!
//! Without `LEGFORCE_TEST_PG` the PostgreSQL tests fail when `CI=true` (CI must prove
//! the PostgreSQL path) and otherwise print why they did not run.
#![allow(dead_code)]

use legforce::store::postgres::PostgresStore;
use legforce::store::sqlite::SqliteStore;
use legforce::store::Store;
use std::path::PathBuf;
use std::sync::Arc;

pub enum Kind {
    Sqlite(PathBuf),
    Postgres { admin_url: String, name: String, url: String },
}

/// One test's database; dropped (PostgreSQL) or left in the temporary directory (SQLite).
pub struct Db {
    pub kind: Kind,
    pub store: Arc<dyn Store>,
}

pub fn rand_u64() -> u64 {
    let mut b = [0u8; 8];
    getrandom::fill(&mut b).unwrap();
    u64::from_le_bytes(b)
}

pub fn sqlite() -> Db {
    let dir = std::env::temp_dir().join(format!("legforce-suite-{}-{:x}", std::process::id(), rand_u64()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("t.db");
    let store = Arc::new(SqliteStore::open(&path).unwrap());
    Db { kind: Kind::Sqlite(path), store }
}

/// The server for the PostgreSQL tests, or `None` (with the reason printed) when it
/// is not configured outside CI.
pub fn pg_url() -> Option<String> {
    match std::env::var("LEGFORCE_TEST_PG") {
        Ok(u) if !u.is_empty() => Some(u),
        _ if std::env::var("CI").is_ok_and(|v| v == "true") => {
            panic!("LEGFORCE_TEST_PG is not set: CI must run the store tests on PostgreSQL (.ci/run starts a server and sets it)")
        }
        _ => {
            // Straight to stderr, past the test harness's capture, once per test binary.
            static SAID: std::sync::Once = std::sync::Once::new();
            SAID.call_once(|| {
                use std::io::Write;
                let _ = writeln!(
                    std::io::stderr(),
                    "SKIPPED: the PostgreSQL runs of these tests pass without checking anything: LEGFORCE_TEST_PG is not set \
                     (e.g. postgres://postgres@127.0.0.1:55432/postgres; .ci/run starts a server and sets it)"
                );
            });
            None
        }
    }
}

/// `url` naming database `name` instead of its own.
pub fn with_dbname(url: &str, name: &str) -> String {
    let (base, query) = match url.split_once('?') {
        Some((b, q)) => (b, Some(q)),
        None => (url, None),
    };
    let (scheme, rest) = base.split_once("://").expect("a URL with a scheme");
    let host = rest.split_once('/').map_or(rest, |(h, _)| h);
    match query {
        Some(q) => format!("{scheme}://{host}/{name}?{q}"),
        None => format!("{scheme}://{host}/{name}"),
    }
}

/// A new, empty PostgreSQL database (no schema yet), its URL and name.
pub fn pg_database(admin_url: &str) -> (String, String) {
    let name = format!("lf_test_{}_{:x}", std::process::id(), rand_u64() & 0xffff_ffff_ffff);
    let mut admin = postgres::Client::connect(admin_url, postgres::NoTls).expect("LEGFORCE_TEST_PG: connect");
    admin.batch_execute(&format!("CREATE DATABASE {name}")).unwrap();
    (with_dbname(admin_url, &name), name)
}

pub fn postgres() -> Option<Db> {
    let admin_url = pg_url()?;
    let (url, name) = pg_database(&admin_url);
    let store = Arc::new(PostgresStore::connect(&url).unwrap());
    Some(Db { kind: Kind::Postgres { admin_url, name, url }, store })
}

impl Db {
    /// A second store on the same database, as another process or replica would open it.
    pub fn reopen(&self) -> Arc<dyn Store> {
        match &self.kind {
            Kind::Sqlite(p) => Arc::new(SqliteStore::open(p).unwrap()),
            Kind::Postgres { url, .. } => Arc::new(PostgresStore::connect(url).unwrap()),
        }
    }

    /// What `--db` takes for this database.
    pub fn spec(&self) -> String {
        match &self.kind {
            Kind::Sqlite(p) => p.display().to_string(),
            Kind::Postgres { url, .. } => url.clone(),
        }
    }

    pub fn is_postgres(&self) -> bool {
        matches!(self.kind, Kind::Postgres { .. })
    }

    /// Runs SQL on the database outside the store (an edit by hand).
    pub fn exec(&self, sql: &str) {
        match &self.kind {
            Kind::Sqlite(p) => rusqlite::Connection::open(p).unwrap().execute_batch(sql).unwrap(),
            Kind::Postgres { url, .. } => postgres::Client::connect(url, postgres::NoTls).unwrap().batch_execute(sql).unwrap(),
        }
    }

    /// One integer from a query run outside the store.
    pub fn query_i64(&self, sql: &str) -> i64 {
        match &self.kind {
            Kind::Sqlite(p) => rusqlite::Connection::open(p).unwrap().query_row(sql, [], |r| r.get(0)).unwrap(),
            Kind::Postgres { url, .. } => postgres::Client::connect(url, postgres::NoTls).unwrap().query_one(sql, &[]).unwrap().get(0),
        }
    }
}

/// Drops a database made by [`pg_database`] when it goes out of scope.
pub struct PgDrop {
    pub admin_url: String,
    pub name: String,
}

impl Drop for PgDrop {
    fn drop(&mut self) {
        if let Ok(mut admin) = postgres::Client::connect(&self.admin_url, postgres::NoTls) {
            let _ = admin.batch_execute(&format!("DROP DATABASE IF EXISTS {} WITH (FORCE)", self.name));
        }
    }
}

impl Drop for Db {
    fn drop(&mut self) {
        if let Kind::Postgres { admin_url, name, .. } = &self.kind {
            // WITH (FORCE) closes the pools' connections still open (PostgreSQL 13+).
            if let Ok(mut admin) = postgres::Client::connect(admin_url, postgres::NoTls) {
                let _ = admin.batch_execute(&format!("DROP DATABASE IF EXISTS {name} WITH (FORCE)"));
            }
        }
    }
}

/// Defines each listed test twice, `sqlite::NAME` and `postgres::NAME`, calling
/// `NAME(&Db)` on a fresh database of that backend.
#[macro_export]
macro_rules! both_backends {
    ($($name:ident),* $(,)?) => {
        mod sqlite {
            $( #[test] fn $name() { super::$name(&$crate::store_common::sqlite()) } )*
        }
        mod postgres {
            $( #[test] fn $name() { if let Some(db) = $crate::store_common::postgres() { super::$name(&db) } } )*
        }
    };
}
