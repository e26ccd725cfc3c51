// The database schema of RehabMotion: its identity (application id, version) and the steps that
// bring a database from one schema version to the next, written once for both SQLite and
// PostgreSQL. Private to rehab_storage; the file format is documented in docs/data-model.md.
//
// The statements use placeholders for the few types the two dialects spell differently
// (sql_dialect.h expands them): {id} an auto-numbered 64-bit primary key, {int} a 64-bit integer,
// {real} a double, {blob} a byte string. Angles in summaries are in DEGREES; times of day are ISO
// 8601 UTC text with milliseconds, so they sort as text.
#pragma once

#include "rehab/motion/result.h"

#include <cstdint>
#include <span>
#include <string_view>

namespace rehab::storage::detail {
class SqlConnection;
}

namespace rehab::storage::schema {

/// PRAGMA application_id of every RehabMotion SQLite database: 'RHM1'. Lets us tell our files from
/// the SQLite files of other programs, which we refuse to touch. PostgreSQL keeps it in the table
/// rehab_schema.
inline constexpr std::int32_t kApplicationId = 0x52484d31;

/// The version this program writes.
inline constexpr int kCurrentVersion = 7;

/// The statements that migrate a database from `fromVersion` to `fromVersion + 1`. Version 0 is the
/// empty database, so the first step creates schema 1. Steps run inside one transaction together
/// with the update of the version, with SQLite's foreign keys off (as SQLite recommends for table
/// rebuilds). `sqliteOnly` and `postgresOnly` run after `statements` on that dialect only.
/// `sqliteRewrite`, when set, runs on SQLite between `statements` and `sqliteOnly`: row rewrites
/// SQL cannot express there (SQLite has no SHA-256; PostgreSQL does them in SQL).
struct MigrationStep {
    int fromVersion;
    std::span<const std::string_view> statements;
    std::span<const std::string_view> sqliteOnly;
    std::span<const std::string_view> postgresOnly;
    Result<void> (*sqliteRewrite)(const detail::SqlConnection&) = nullptr;
};

/// All steps in order: migrationSteps()[k].fromVersion == k, and its size == kCurrentVersion.
std::span<const MigrationStep> migrationSteps();

} // namespace rehab::storage::schema
