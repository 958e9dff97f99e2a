-- legforce service schema, version 1. Applied by src/store/sqlite.rs (PRAGMA user_version).
-- Times are UTC RFC 3339 text; JSON columns hold the validated wire form.

CREATE TABLE subjects (
    id            INTEGER PRIMARY KEY AUTOINCREMENT,
    name          TEXT,
    label         TEXT,
    mass_kg       REAL NOT NULL,
    stature_cm    REAL NOT NULL,
    hip_to_hip_cm REAL NOT NULL,
    femur_cm      REAL NOT NULL,
    leg_cm        REAL NOT NULL,
    created_at    TEXT NOT NULL,
    updated_at    TEXT NOT NULL
);

-- Sessions are immutable once stored (no UPDATE anywhere in the code).
CREATE TABLE sessions (
    id            INTEGER PRIMARY KEY AUTOINCREMENT,
    subject_id    INTEGER NOT NULL REFERENCES subjects(id) ON DELETE CASCADE,
    session_date  TEXT,
    body          TEXT NOT NULL,
    created_at    TEXT NOT NULL
);
CREATE INDEX sessions_by_subject ON sessions(subject_id, id);

-- Strength profiles: one row per version, never updated.
-- basis_session_id: the newest session of the subject when the profile was computed.
CREATE TABLE strength_profiles (
    id               INTEGER PRIMARY KEY AUTOINCREMENT,
    subject_id       INTEGER NOT NULL REFERENCES subjects(id) ON DELETE CASCADE,
    version          INTEGER NOT NULL,
    session_ids      TEXT NOT NULL,
    basis_session_id INTEGER NOT NULL,
    group_factors    TEXT NOT NULL,
    tuning           TEXT NOT NULL,
    tuning_run_id    INTEGER,
    created_at       TEXT NOT NULL,
    UNIQUE (subject_id, version)
);

CREATE TABLE idempotency_keys (
    scope         TEXT NOT NULL,
    key           TEXT NOT NULL,
    request_hash  TEXT NOT NULL,
    resource_id   INTEGER NOT NULL,
    created_at    TEXT NOT NULL,
    PRIMARY KEY (scope, key)
);

CREATE TABLE tokens (
    id          INTEGER PRIMARY KEY AUTOINCREMENT,
    sha256      TEXT NOT NULL UNIQUE,
    scope       TEXT NOT NULL CHECK (scope IN ('read', 'write', 'admin')),
    label       TEXT,
    created_at  TEXT NOT NULL
);

CREATE TABLE tuning_runs (
    id           INTEGER PRIMARY KEY AUTOINCREMENT,
    status       TEXT NOT NULL,
    created_at   TEXT NOT NULL,
    finished_at  TEXT
);

CREATE TABLE tuning_run_subjects (
    run_id      INTEGER NOT NULL REFERENCES tuning_runs(id) ON DELETE CASCADE,
    subject_id  INTEGER NOT NULL,
    status      TEXT NOT NULL,
    profile_id  INTEGER,
    error       TEXT,
    PRIMARY KEY (run_id, subject_id)
);
