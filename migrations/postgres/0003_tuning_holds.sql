-- legforce service schema, version 3 (PostgreSQL; see ../0003_tuning_holds.sql for what
-- a hold is and why its data stamp carries the anthropometry).
CREATE TABLE tuning_holds (
    subject_id          BIGINT PRIMARY KEY REFERENCES subjects(id) ON DELETE CASCADE,
    reason              TEXT NOT NULL,
    failed_at           TEXT NOT NULL,
    run_id              BIGINT,
    subject_updated_at  TEXT NOT NULL,
    mass_kg             DOUBLE PRECISION NOT NULL,
    stature_cm          DOUBLE PRECISION NOT NULL,
    hip_to_hip_cm       DOUBLE PRECISION NOT NULL,
    femur_cm            DOUBLE PRECISION NOT NULL,
    leg_cm              DOUBLE PRECISION NOT NULL,
    session_id          BIGINT
);

ALTER TABLE tuning_run_subjects ADD COLUMN held_since TEXT;
