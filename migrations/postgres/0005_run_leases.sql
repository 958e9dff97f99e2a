-- legforce service schema, version 5 (PostgreSQL; see ../0005_run_leases.sql). Claims
-- take pending subjects with SELECT ... FOR UPDATE SKIP LOCKED (src/store/postgres.rs).
CREATE FUNCTION lf_after(seconds DOUBLE PRECISION) RETURNS text LANGUAGE sql VOLATILE AS
$$ SELECT to_char((clock_timestamp() + make_interval(secs => seconds)) AT TIME ZONE 'UTC', 'YYYY-MM-DD"T"HH24:MI:SS.MS"Z"') $$;

ALTER TABLE tuning_run_subjects ADD COLUMN claimed_by TEXT;
ALTER TABLE tuning_run_subjects ADD COLUMN lease_until TEXT;
CREATE INDEX tuning_run_subjects_pending ON tuning_run_subjects(run_id, subject_id) WHERE status = 'pending';
