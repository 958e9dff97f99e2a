-- legforce service schema, version 3: tuning holds (the nightly job survives bad rows).
--
-- One row per subject whose last tuning in a run failed: the reason, when, and a stamp
-- of the data it failed on (the subject's updated_at and anthropometry, and its newest
-- session id, NULL when it had none). The anthropometry is in the stamp because
-- updated_at has millisecond resolution and an edit by hand may not touch it. Tuning runs hold such a subject back while the stamp still matches
-- its data, so a refused row is reported once and not retried every night; a PUT of the
-- subject or a new session changes the data and so voids the hold (compared in the
-- code, src/store/sqlite.rs, not by triggers), and a stored profile deletes it.
CREATE TABLE tuning_holds (
    subject_id          INTEGER PRIMARY KEY REFERENCES subjects(id) ON DELETE CASCADE,
    reason              TEXT NOT NULL,
    failed_at           TEXT NOT NULL,
    run_id              INTEGER,
    subject_updated_at  TEXT NOT NULL,
    mass_kg             REAL NOT NULL,
    stature_cm          REAL NOT NULL,
    hip_to_hip_cm       REAL NOT NULL,
    femur_cm            REAL NOT NULL,
    leg_cm              REAL NOT NULL,
    session_id          INTEGER
);

-- A run's record of a subject it held back: since when (the hold's failed_at; the
-- reason goes in `error`). NULL for every other status.
ALTER TABLE tuning_run_subjects ADD COLUMN held_since TEXT;
