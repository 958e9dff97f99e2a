-- legforce service schema, version 5: leases on a tuning run's subjects, so that
-- several workers (`legforce retune --join`, or a replica's run) share one run.
--
-- claimed_by:  the worker that took the subject (host, pid and a random part).
-- lease_until: UTC RFC 3339; past it, another worker may take the subject over (its
--              worker is taken to have died). NULL: never claimed.
ALTER TABLE tuning_run_subjects ADD COLUMN claimed_by TEXT;
ALTER TABLE tuning_run_subjects ADD COLUMN lease_until TEXT;
