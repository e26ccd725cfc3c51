-- The schema of RehabMotion 0.1 (schema version 1), exactly as that release created it, for the
-- migration tests. Statements end with a semicolon at the end of a line.
CREATE TABLE patients (
    id INTEGER PRIMARY KEY,
    clinic_id TEXT NOT NULL UNIQUE,
    display_name TEXT NOT NULL,
    date_of_birth TEXT NULL,
    height_m REAL NOT NULL,
    notes TEXT NOT NULL DEFAULT '',
    created_at_utc TEXT NOT NULL
);
CREATE TABLE sessions (
    id INTEGER PRIMARY KEY,
    patient_id INTEGER NOT NULL REFERENCES patients(id) ON DELETE CASCADE,
    started_at_utc TEXT NOT NULL,
    duration_s REAL NOT NULL,
    kind TEXT NOT NULL
        CHECK (kind IN ('baseline', 'pre-treatment', 'post-treatment', 'follow-up')),
    exercise TEXT NOT NULL,
    source_description TEXT NOT NULL,
    simulated INTEGER NOT NULL CHECK (simulated IN (0, 1))
);
CREATE INDEX sessions_by_patient ON sessions (patient_id, started_at_utc);
CREATE TABLE range_summaries (
    session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
    angle TEXT NOT NULL,
    sample_count INTEGER NOT NULL CHECK (sample_count >= 0),
    min_deg REAL,
    max_deg REAL,
    out_of_range_count INTEGER NOT NULL CHECK (out_of_range_count >= 0),
    PRIMARY KEY (session_id, angle)
);
PRAGMA application_id = 1380470065;
PRAGMA user_version = 1;
