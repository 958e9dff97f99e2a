-- legforce service schema, version 2: the provenance of a session uploaded as raw EMG
-- (POST /v1/subjects/{id}/emg-sessions): the processed session JSON (trials,
-- channel_max, sources with the SHA-256 of every raw file, notes). NULL for sessions
-- posted as values.
ALTER TABLE sessions ADD COLUMN emg_processing TEXT;
