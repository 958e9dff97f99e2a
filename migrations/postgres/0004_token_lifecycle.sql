-- legforce service schema, version 4 (PostgreSQL; see ../0004_token_lifecycle.sql).
ALTER TABLE tokens ADD COLUMN expires_at TEXT;
ALTER TABLE tokens ADD COLUMN last_used_at TEXT;
ALTER TABLE tokens ADD COLUMN revoked_at TEXT;
