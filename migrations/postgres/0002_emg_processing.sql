-- legforce service schema, version 2 (PostgreSQL; see ../0002_emg_processing.sql): the
-- processed session of a session uploaded as raw EMG; NULL for sessions posted as values.
ALTER TABLE sessions ADD COLUMN emg_processing JSON;
