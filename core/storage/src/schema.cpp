// The DDL of every schema version, as migration steps (see schema.h for the documented format).
#include "schema.h"

#include <array>

namespace rehab::storage::schema {
namespace {

// Counts are NOT NULL and non-negative even though the core could never produce anything else: the
// file outlives this program and may be edited by other tools.
constexpr std::array<std::string_view, 4> kCreateVersion1 = {
    R"sql(CREATE TABLE patients (
    id INTEGER PRIMARY KEY,
    clinic_id TEXT NOT NULL UNIQUE,
    display_name TEXT NOT NULL,
    date_of_birth TEXT NULL,
    height_m REAL NOT NULL,
    notes TEXT NOT NULL DEFAULT '',
    created_at_utc TEXT NOT NULL
))sql",
    R"sql(CREATE TABLE sessions (
    id INTEGER PRIMARY KEY,
    patient_id INTEGER NOT NULL REFERENCES patients(id) ON DELETE CASCADE,
    started_at_utc TEXT NOT NULL,
    duration_s REAL NOT NULL,
    kind TEXT NOT NULL
        CHECK (kind IN ('baseline', 'pre-treatment', 'post-treatment', 'follow-up')),
    exercise TEXT NOT NULL,
    source_description TEXT NOT NULL,
    simulated INTEGER NOT NULL CHECK (simulated IN (0, 1))
))sql",
    // The index serves sessionsOfPatient() (newest first) and the foreign key's ON DELETE CASCADE.
    R"sql(CREATE INDEX sessions_by_patient ON sessions (patient_id, started_at_utc))sql",
    R"sql(CREATE TABLE range_summaries (
    session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
    angle TEXT NOT NULL,
    sample_count INTEGER NOT NULL CHECK (sample_count >= 0),
    min_deg REAL,
    max_deg REAL,
    out_of_range_count INTEGER NOT NULL CHECK (out_of_range_count >= 0),
    PRIMARY KEY (session_id, angle)
))sql",
};

constexpr std::array<MigrationStep, 1> kSteps = {
    MigrationStep{0, kCreateVersion1},
};

static_assert(kSteps.size() == kCurrentVersion, "one migration step per schema version");

} // namespace

std::span<const MigrationStep> migrationSteps() {
    return kSteps;
}

} // namespace rehab::storage::schema
