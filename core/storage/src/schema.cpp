// The DDL of every schema version, as migration steps (see schema.h and docs/data-model.md).
// Released steps never change: a file written by an older release must migrate exactly as it did.
#include "schema.h"

#include "audit_chain.h"

#include <array>

namespace rehab::storage::schema {
namespace {

// Schema 1 (RehabMotion 0.1). Counts are NOT NULL and non-negative even though the core could never
// produce anything else: the file outlives this program and may be edited by other tools.
constexpr std::array<std::string_view, 4> kCreateVersion1 = {
    R"sql(CREATE TABLE patients (
    id {id},
    clinic_id TEXT NOT NULL UNIQUE,
    display_name TEXT NOT NULL,
    date_of_birth TEXT NULL,
    height_m {real} NOT NULL,
    notes TEXT NOT NULL DEFAULT '',
    created_at_utc TEXT NOT NULL
))sql",
    R"sql(CREATE TABLE sessions (
    id {id},
    patient_id {int} NOT NULL REFERENCES patients(id) ON DELETE CASCADE,
    started_at_utc TEXT NOT NULL,
    duration_s {real} NOT NULL,
    kind TEXT NOT NULL
        CHECK (kind IN ('baseline', 'pre-treatment', 'post-treatment', 'follow-up')),
    exercise TEXT NOT NULL,
    source_description TEXT NOT NULL,
    simulated {int} NOT NULL CHECK (simulated IN (0, 1))
))sql",
    // The index serves SessionRepository::ofPatient() (newest first) and the foreign key's ON
    // DELETE CASCADE.
    R"sql(CREATE INDEX sessions_by_patient ON sessions (patient_id, started_at_utc))sql",
    R"sql(CREATE TABLE range_summaries (
    session_id {int} NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
    angle TEXT NOT NULL,
    sample_count {int} NOT NULL CHECK (sample_count >= 0),
    min_deg {real},
    max_deg {real},
    out_of_range_count {int} NOT NULL CHECK (out_of_range_count >= 0),
    PRIMARY KEY (session_id, angle)
))sql",
};

// Schema 2: the clinical data store. Only additions (ADD COLUMN, new tables), so that schema 1 data
// stays where it was and the step is cheap on a large file.
constexpr std::array<std::string_view, 24> kVersion2 = {
    // Patients: the rest of the clinical record.
    R"sql(ALTER TABLE patients ADD COLUMN sex TEXT NOT NULL DEFAULT 'unknown'
    CHECK (sex IN ('unknown', 'female', 'male', 'diverse')))sql",
    R"sql(ALTER TABLE patients ADD COLUMN weight_kg {real} NULL)sql",
    R"sql(ALTER TABLE patients ADD COLUMN affected_side TEXT NOT NULL DEFAULT 'unknown'
    CHECK (affected_side IN ('unknown', 'left', 'right', 'both', 'none')))sql",
    R"sql(ALTER TABLE patients ADD COLUMN diagnosis TEXT NOT NULL DEFAULT '')sql",
    // Sessions: who, notes, state of the recording. Schema 1 sessions were stored when complete.
    R"sql(ALTER TABLE sessions ADD COLUMN clinician TEXT NOT NULL DEFAULT '')sql",
    R"sql(ALTER TABLE sessions ADD COLUMN notes TEXT NOT NULL DEFAULT '')sql",
    R"sql(ALTER TABLE sessions ADD COLUMN status TEXT NOT NULL DEFAULT 'complete'
    CHECK (status IN ('recording', 'complete', 'interrupted')))sql",
    R"sql(ALTER TABLE sessions ADD COLUMN sample_rate_hz {real} NULL)sql",
    // "<host>:<pid>" of the process writing a session still "recording", and the time of its last
    // commit: how the next open tells a crashed recording from one still running elsewhere.
    R"sql(ALTER TABLE sessions ADD COLUMN recorder TEXT NULL)sql",
    R"sql(ALTER TABLE sessions ADD COLUMN last_commit_utc TEXT NULL)sql",
    R"sql(CREATE INDEX sessions_by_status ON sessions (status))sql",
    // Summaries: share of the Table 1 range and time outside it.
    R"sql(ALTER TABLE range_summaries ADD COLUMN share_of_normal_range {real} NULL)sql",
    R"sql(ALTER TABLE range_summaries ADD COLUMN out_of_range_s {real} NULL)sql",
    // Sensor calibrations per node; the history is kept. `data` is JSON (docs/data-model.md).
    R"sql(CREATE TABLE node_calibrations (
    id {id},
    node_key TEXT NOT NULL CHECK (node_key <> ''),
    calibrated_at_unix_ms {int} NOT NULL,
    stored_at_utc TEXT NOT NULL,
    data TEXT NOT NULL
))sql",
    R"sql(CREATE INDEX node_calibrations_by_node
    ON node_calibrations (node_key, calibrated_at_unix_ms))sql",
    // The node-to-segment setup of a session, with the calibrations used.
    R"sql(CREATE TABLE session_nodes (
    session_id {int} NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
    node_id {int} NOT NULL CHECK (node_id >= 0 AND node_id <= 65535),
    node_key TEXT NOT NULL,
    segment TEXT NOT NULL,
    calibration_id {int} NULL REFERENCES node_calibrations(id) ON DELETE SET NULL,
    posture_qw {real} NULL,
    posture_qx {real} NULL,
    posture_qy {real} NULL,
    posture_qz {real} NULL,
    PRIMARY KEY (session_id, node_id)
))sql",
    // Raw samples: one compressed blob per node and commit (at most 1 s of session time).
    R"sql(CREATE TABLE sample_chunks (
    session_id {int} NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
    node_id {int} NOT NULL,
    chunk_index {int} NOT NULL,
    start_time_s {real} NOT NULL,
    end_time_s {real} NOT NULL,
    sample_count {int} NOT NULL CHECK (sample_count > 0),
    data {blob} NOT NULL,
    PRIMARY KEY (session_id, node_id, chunk_index)
))sql",
    R"sql(CREATE TABLE recording_gaps (
    session_id {int} NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
    node_id {int} NOT NULL,
    from_s {real} NOT NULL,
    to_s {real} NOT NULL
))sql",
    R"sql(CREATE INDEX recording_gaps_by_session ON recording_gaps (session_id, node_id))sql",
    // Derived joint angles: one compressed blob per channel and commit.
    R"sql(CREATE TABLE angle_chunks (
    session_id {int} NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
    channel TEXT NOT NULL,
    chunk_index {int} NOT NULL,
    start_time_s {real} NOT NULL,
    end_time_s {real} NOT NULL,
    sample_count {int} NOT NULL CHECK (sample_count > 0),
    data {blob} NOT NULL,
    PRIMARY KEY (session_id, channel, chunk_index)
))sql",
    R"sql(CREATE TABLE markers (
    id {id},
    session_id {int} NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
    time_s {real} NOT NULL,
    label TEXT NOT NULL,
    created_at_utc TEXT NOT NULL
))sql",
    R"sql(CREATE INDEX markers_by_session ON markers (session_id, time_s))sql",
    // The audit log outlives the patients it names: no foreign key, and only the clinic id.
    R"sql(CREATE TABLE audit_log (
    id {id},
    at_utc TEXT NOT NULL,
    clinician TEXT NOT NULL,
    action TEXT NOT NULL
        CHECK (action IN ('view', 'export', 'delete', 'create', 'update', 'recover')),
    patient_id {int} NULL,
    patient_clinic_id TEXT NOT NULL DEFAULT '',
    detail TEXT NOT NULL DEFAULT ''
))sql",
    R"sql(CREATE INDEX audit_log_by_patient ON audit_log (patient_id, id))sql",
};

// Full-text search over patients: SQLite's FTS5 as an external-content index kept in step by
// triggers (the patients table stays the only copy of the text).
constexpr std::array<std::string_view, 5> kVersion2Sqlite = {
    R"sql(CREATE VIRTUAL TABLE patients_fts USING fts5(
    clinic_id, display_name, diagnosis, notes,
    content='patients', content_rowid='id', tokenize='unicode61'))sql",
    R"sql(CREATE TRIGGER patients_fts_insert AFTER INSERT ON patients BEGIN
    INSERT INTO patients_fts (rowid, clinic_id, display_name, diagnosis, notes)
    VALUES (new.id, new.clinic_id, new.display_name, new.diagnosis, new.notes);
END)sql",
    R"sql(CREATE TRIGGER patients_fts_delete AFTER DELETE ON patients BEGIN
    INSERT INTO patients_fts (patients_fts, rowid, clinic_id, display_name, diagnosis, notes)
    VALUES ('delete', old.id, old.clinic_id, old.display_name, old.diagnosis, old.notes);
END)sql",
    R"sql(CREATE TRIGGER patients_fts_update AFTER UPDATE ON patients BEGIN
    INSERT INTO patients_fts (patients_fts, rowid, clinic_id, display_name, diagnosis, notes)
    VALUES ('delete', old.id, old.clinic_id, old.display_name, old.diagnosis, old.notes);
    INSERT INTO patients_fts (rowid, clinic_id, display_name, diagnosis, notes)
    VALUES (new.id, new.clinic_id, new.display_name, new.diagnosis, new.notes);
END)sql",
    // Index the patients a schema 1 file already holds.
    R"sql(INSERT INTO patients_fts (patients_fts) VALUES ('rebuild'))sql",
};

// PostgreSQL searches with to_tsvector('simple', ...) over the text with ASCII punctuation made
// blanks, so that "P-2026-0107" has the words p, 2026 and 0107 as in SQLite's unicode61 tokenizer
// (PostgreSQL's own parser would read "-0107" as a signed number). The expression must stay the one
// database.cpp searches with, or the index is not used.
constexpr std::array<std::string_view, 1> kVersion2Postgres = {
    R"sql(CREATE INDEX patients_text_search ON patients USING GIN (to_tsvector('simple',
    regexp_replace(clinic_id || ' ' || display_name || ' ' || diagnosis || ' ' || notes,
                   '[[:punct:][:space:]]+', ' ', 'g'))))sql",
};

// Version 3: the node setup remembered per patient (which node on which segment), restored when
// the patient is chosen again. Keyed by the node's stable key (SessionController::nodeKeyOf), so
// that the same physical node finds its segment again whatever id it gets.
constexpr std::array<std::string_view, 1> kVersion3 = {
    R"sql(CREATE TABLE patient_node_setups (
    patient_id {int} NOT NULL REFERENCES patients(id) ON DELETE CASCADE,
    node_key TEXT NOT NULL,
    node_id {int} NOT NULL CHECK (node_id >= 0 AND node_id <= 65535),
    segment TEXT NOT NULL,
    updated_at_utc TEXT NOT NULL,
    PRIMARY KEY (patient_id, node_key)
))sql",
};

// Version 4: every stored time is on the session's own clock, zero at its first stored sample.
// Sessions recorded in the workstation before kept the source's clock (seconds since streaming
// began, e.g. 760-880 s for a 20 s session), so their curves, markers and exports did not start at
// 0. Each session's zero is the earliest start of its sample or angle chunks; the chunks' samples
// are stored as offsets from the chunk's start, so moving start_time_s moves all of them.
constexpr std::array<std::string_view, 6> kVersion4 = {
    R"sql(CREATE TEMPORARY TABLE session_time_zero AS
    SELECT session_id, min(first_s) AS zero_s FROM (
        SELECT session_id, min(start_time_s) AS first_s FROM sample_chunks GROUP BY session_id
        UNION ALL
        SELECT session_id, min(start_time_s) AS first_s FROM angle_chunks GROUP BY session_id
    ) AS firsts GROUP BY session_id)sql",
    R"sql(UPDATE sample_chunks SET
    start_time_s = start_time_s - (SELECT zero_s FROM session_time_zero z
                                   WHERE z.session_id = sample_chunks.session_id),
    end_time_s = end_time_s - (SELECT zero_s FROM session_time_zero z
                               WHERE z.session_id = sample_chunks.session_id))sql",
    R"sql(UPDATE angle_chunks SET
    start_time_s = start_time_s - (SELECT zero_s FROM session_time_zero z
                                   WHERE z.session_id = angle_chunks.session_id),
    end_time_s = end_time_s - (SELECT zero_s FROM session_time_zero z
                               WHERE z.session_id = angle_chunks.session_id))sql",
    R"sql(UPDATE markers SET time_s = time_s - (SELECT zero_s FROM session_time_zero z
                                         WHERE z.session_id = markers.session_id)
    WHERE session_id IN (SELECT session_id FROM session_time_zero))sql",
    R"sql(UPDATE recording_gaps SET
    from_s = from_s - (SELECT zero_s FROM session_time_zero z
                       WHERE z.session_id = recording_gaps.session_id),
    to_s = to_s - (SELECT zero_s FROM session_time_zero z
                   WHERE z.session_id = recording_gaps.session_id)
    WHERE session_id IN (SELECT session_id FROM session_time_zero))sql",
    R"sql(DROP TABLE session_time_zero)sql",
};

// Version 5: the stored result. A session's angle_chunks and range_summaries are replaced by the
// offline estimator's result over its raw samples after Stop and import; this row says which
// estimator produced them, or that processing failed (then the session has no summary). Sessions
// of older files have no row: their angles are those the live pipeline wrote. And the six-axis
// heading anchors of a session recorded live.
constexpr std::array<std::string_view, 2> kVersion5 = {
    R"sql(CREATE TABLE session_results (
    session_id {int} NOT NULL PRIMARY KEY REFERENCES sessions(id) ON DELETE CASCADE,
    status TEXT NOT NULL CHECK (status IN ('stored', 'failed')),
    estimator_version {int} NOT NULL CHECK (estimator_version >= 0),
    estimator TEXT NOT NULL,
    frame_count {int} NOT NULL CHECK (frame_count >= 0),
    message TEXT NOT NULL DEFAULT '',
    processed_at_utc TEXT NOT NULL
))sql",
    // Six-axis sessions recorded live: each node's live orientation at each start and end of a
    // recorded stretch (motion::HeadingAnchor), so that processing the session again gives every
    // node the heading it had live (a six-axis filter's heading is its own).
    R"sql(CREATE TABLE session_heading_anchors (
    session_id {int} NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
    node_id {int} NOT NULL CHECK (node_id >= 0),
    time_s {real} NOT NULL,
    qw {real} NOT NULL,
    qx {real} NOT NULL,
    qy {real} NOT NULL,
    qz {real} NOT NULL
))sql",
};

// Version 6: the audit log becomes append-only and a hash chain (audit_chain.h has the canonical
// form; docs/data-model.md "Audit log"). The table is rebuilt: its entries gain prev_hash and
// row_hash, the action list gains "search" and "import", and the clinic id leaves the entry (an
// entry that can never change must not name a patient who may later be deleted; the log shows the
// clinic id of a patient who still exists by a join). The id is no longer auto-numbered: the
// writer of the chain's next entry numbers it, under the write lock, so that order and chain agree.
constexpr std::array<std::string_view, 2> kVersion6 = {
    R"sql(ALTER TABLE audit_log RENAME TO audit_log_v5)sql",
    R"sql(CREATE TABLE audit_log (
    id {int} NOT NULL PRIMARY KEY,
    at_utc TEXT NOT NULL,
    clinician TEXT NOT NULL,
    action TEXT NOT NULL CHECK (action IN
        ('view', 'search', 'export', 'import', 'delete', 'create', 'update', 'recover')),
    patient_id {int} NULL,
    detail TEXT NOT NULL DEFAULT '',
    prev_hash TEXT NOT NULL CHECK (length(prev_hash) = 64),
    row_hash TEXT NOT NULL CHECK (length(row_hash) = 64)
))sql",
};

// SQLite: the old entries were copied with their hashes (sealLegacyAuditRows); triggers refuse
// every change and deletion, whoever asks.
constexpr std::array<std::string_view, 3> kVersion6Sqlite = {
    R"sql(CREATE INDEX audit_log_by_patient ON audit_log (patient_id, id))sql",
    R"sql(CREATE TRIGGER audit_log_no_update BEFORE UPDATE ON audit_log BEGIN
    SELECT RAISE(ABORT, 'The audit log is append-only: its entries cannot be changed.');
END)sql",
    R"sql(CREATE TRIGGER audit_log_no_delete BEFORE DELETE ON audit_log BEGIN
    SELECT RAISE(ABORT, 'The audit log is append-only: its entries cannot be deleted.');
END)sql",
};

// PostgreSQL: the server chains every entry in its insert trigger, with its own clock, so that no
// workstation can choose an entry's time or hash; UPDATE, DELETE and TRUNCATE are refused by
// triggers and revoked from PUBLIC. A clinic that wants the refusal to hold against the
// workstation's own login too lets another role own the tables (docs/reliability.md, "Audit
// trail").
constexpr std::array<std::string_view, 11> kVersion6Postgres = {
    R"sql(CREATE FUNCTION rehab_audit_field(value text) RETURNS text
    LANGUAGE sql IMMUTABLE AS $f$
    SELECT chr(10) || octet_length(convert_to(value, 'UTF8'))::text || ':' || value
$f$)sql",
    R"sql(CREATE FUNCTION rehab_audit_hash(prev text, row_id bigint, at text, who text, act text,
                                 patient bigint, what text) RETURNS text
    LANGUAGE sql IMMUTABLE AS $f$
    SELECT encode(sha256(convert_to(prev || 'rehabmotion-audit-1'
        || rehab_audit_field(row_id::text) || rehab_audit_field(at) || rehab_audit_field(who)
        || rehab_audit_field(act) || rehab_audit_field(coalesce(patient::text, ''))
        || rehab_audit_field(what), 'UTF8')), 'hex')
$f$)sql",
    R"sql(DO $d$
DECLARE
    r record;
    prev text := repeat('0', 64);
    h text;
BEGIN
    FOR r IN SELECT id, at_utc, clinician, action, patient_id, detail
             FROM audit_log_v5 ORDER BY id LOOP
        h := rehab_audit_hash(prev, r.id, r.at_utc, r.clinician, r.action, r.patient_id, r.detail);
        INSERT INTO audit_log (id, at_utc, clinician, action, patient_id, detail, prev_hash,
                               row_hash)
        VALUES (r.id, r.at_utc, r.clinician, r.action, r.patient_id, r.detail, prev, h);
        prev := h;
    END LOOP;
END
$d$)sql",
    R"sql(DROP TABLE audit_log_v5)sql",
    R"sql(CREATE INDEX audit_log_by_patient ON audit_log (patient_id, id))sql",
    // One writer at a time extends the chain: the advisory lock ('RHM2') lasts until the inserting
    // transaction ends, and each statement of a READ COMMITTED transaction sees what committed
    // before it, so the end read below is the chain's real end.
    R"sql(CREATE FUNCTION rehab_audit_append() RETURNS trigger LANGUAGE plpgsql AS $f$
DECLARE
    last_id bigint;
    last_hash text;
BEGIN
    PERFORM pg_advisory_xact_lock(1380470066);
    SELECT id, row_hash INTO last_id, last_hash FROM audit_log ORDER BY id DESC LIMIT 1;
    NEW.id := coalesce(last_id, 0) + 1;
    NEW.prev_hash := coalesce(last_hash, repeat('0', 64));
    NEW.at_utc := to_char(clock_timestamp() AT TIME ZONE 'UTC', 'YYYY-MM-DD"T"HH24:MI:SS.MS"Z"');
    NEW.row_hash := rehab_audit_hash(NEW.prev_hash, NEW.id, NEW.at_utc, NEW.clinician,
                                     NEW.action, NEW.patient_id, NEW.detail);
    RETURN NEW;
END
$f$)sql",
    R"sql(CREATE TRIGGER audit_log_append BEFORE INSERT ON audit_log
    FOR EACH ROW EXECUTE FUNCTION rehab_audit_append())sql",
    R"sql(CREATE FUNCTION rehab_audit_refuse() RETURNS trigger LANGUAGE plpgsql AS $f$
BEGIN
    RAISE EXCEPTION 'The audit log is append-only: its entries cannot be changed or deleted (%).',
        TG_OP USING ERRCODE = 'insufficient_privilege';
END
$f$)sql",
    R"sql(CREATE TRIGGER audit_log_refuse BEFORE UPDATE OR DELETE ON audit_log
    FOR EACH ROW EXECUTE FUNCTION rehab_audit_refuse())sql",
    R"sql(CREATE TRIGGER audit_log_refuse_truncate BEFORE TRUNCATE ON audit_log
    FOR EACH STATEMENT EXECUTE FUNCTION rehab_audit_refuse())sql",
    R"sql(REVOKE UPDATE, DELETE, TRUNCATE ON audit_log FROM PUBLIC)sql",
};

// Version 7: the recording protocol (issue 20). A session's protocol steps, each the movement
// (angle channel name) asked for and the stretch of the session clock in which it was performed
// (empty when the recording stopped before the step was reached); and the protocol remembered per
// patient, offered again at the next recording. Additions only: older sessions have no protocol.
constexpr std::array<std::string_view, 2> kVersion7 = {
    R"sql(CREATE TABLE session_protocol_steps (
    session_id {int} NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
    step_index {int} NOT NULL CHECK (step_index >= 0),
    movement TEXT NOT NULL CHECK (movement <> ''),
    start_s {real} NULL,
    end_s {real} NULL,
    CHECK (end_s IS NULL OR (start_s IS NOT NULL AND end_s >= start_s)),
    PRIMARY KEY (session_id, step_index)
))sql",
    R"sql(CREATE TABLE patient_protocols (
    patient_id {int} NOT NULL REFERENCES patients(id) ON DELETE CASCADE,
    step_index {int} NOT NULL CHECK (step_index >= 0),
    movement TEXT NOT NULL CHECK (movement <> ''),
    updated_at_utc TEXT NOT NULL,
    PRIMARY KEY (patient_id, step_index)
))sql",
};

constexpr std::array<MigrationStep, 7> kSteps = {
    MigrationStep{0, kCreateVersion1, {}, {}},
    MigrationStep{1, kVersion2, kVersion2Sqlite, kVersion2Postgres},
    MigrationStep{2, kVersion3, {}, {}},
    MigrationStep{3, kVersion4, {}, {}},
    MigrationStep{4, kVersion5, {}, {}},
    MigrationStep{5, kVersion6, kVersion6Sqlite, kVersion6Postgres, &detail::sealLegacyAuditRows},
    MigrationStep{6, kVersion7, {}, {}},
};

static_assert(kSteps.size() == kCurrentVersion, "one migration step per schema version");

} // namespace

std::span<const MigrationStep> migrationSteps() {
    return kSteps;
}

} // namespace rehab::storage::schema
