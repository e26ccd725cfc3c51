// The database schema of RehabMotion: its identity (application id, version) and the steps that
// bring a file from one schema version to the next. Private to rehab_storage.
//
// File format (schema 1), for anyone reading the file with other tools:
// - patients: one row per patient; date_of_birth is an ISO 8601 date (yyyy-MM-dd) or NULL, height_m
//   in metres, created_at_utc an ISO 8601 UTC timestamp with milliseconds.
// - sessions: started_at_utc is ISO 8601 UTC with milliseconds ("2024-05-01T09:30:00.000Z"), so it
//   sorts as text; duration_s in seconds; kind is one of the keys of sessionKindKey(); simulated
//   0/1.
// - range_summaries: one row per session and angle channel; angle is the channel name of the motion
//   core ("elbow_r_flexion"); angles are in DEGREES (the core works in radians; degrees are what a
//   clinician reading the file expects); min_deg and max_deg are NULL when no sample was recorded.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace rehab::storage::schema {

/// PRAGMA application_id of every RehabMotion database: 'RHM1'. Lets us tell our files from the
/// SQLite files of other programs, which we refuse to touch.
inline constexpr std::int32_t kApplicationId = 0x52484d31;

/// The version (PRAGMA user_version) this program writes.
inline constexpr int kCurrentVersion = 1;

/// The statements that migrate a database from `fromVersion` to `fromVersion + 1`. Version 0 is the
/// empty file, so the first step creates schema 1. Steps run inside one transaction together with
/// the update of user_version, with foreign keys off (as SQLite recommends for table rebuilds).
struct MigrationStep {
    int fromVersion;
    std::span<const std::string_view> statements;
};

/// All steps in order: migrationSteps()[k].fromVersion == k, and its size == kCurrentVersion.
std::span<const MigrationStep> migrationSteps();

} // namespace rehab::storage::schema
