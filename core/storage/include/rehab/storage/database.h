// The workstation's clinical data store: opens (creating or migrating) an SQLite file or a
// PostgreSQL database with a versioned schema, owns the connection, recovers sessions a dead
// writer left, and gives access to the repositories that keep patients, sessions, node
// calibrations, recordings, the queries across sessions and the audit log. No QtSql type appears
// in this header.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/storage/audit_log.h"
#include "rehab/storage/calibration_repository.h"
#include "rehab/storage/connection_settings.h"
#include "rehab/storage/patient_repository.h"
#include "rehab/storage/recording_repository.h"
#include "rehab/storage/records.h"
#include "rehab/storage/session_queries.h"
#include "rehab/storage/session_repository.h"

#include <QString>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace rehab::storage {

/// The connection owner. A Database, and every repository it gives, must be used from the thread
/// that opened it (a QtSql rule). Every repository method that shows a patient's data, exports or
/// deletes it writes an audit entry with the time and clinician().
class Database {
public:
    /// The schema version this program writes.
    static int currentSchemaVersion();
    /// <AppDataLocation>/rehabmotion.sqlite (QStandardPaths), e.g. ~/.local/share/RehabMotion/.
    static QString defaultFilePath();

    /// Opens the SQLite file, creating it (and its folder, mode 0600) with the current schema if it
    /// does not exist; see open(const ConnectionSettings&).
    static Result<std::unique_ptr<Database>> open(const QString& filePath);
    /// Opens the database. An older schema is migrated forward, after writing a backup copy of an
    /// SQLite file (backupFilePath()). A database that is not RehabMotion's, or one written by a
    /// newer program, is refused with a message and left untouched. Sessions left "recording" by a
    /// writer that no longer runs are marked interrupted, and interrupted sessions without
    /// summaries get them computed from their stored angles (recoveredSessionIds()).
    static Result<std::unique_ptr<Database>> open(const ConnectionSettings& settings);

    ~Database();
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;

    const ConnectionSettings& settings() const;
    /// The SQLite file, or the description of the PostgreSQL connection.
    QString filePath() const;
    int schemaVersion() const;
    /// The backup written before this open migrated an SQLite file; empty if none was needed.
    QString backupFilePath() const;
    /// Sessions this open found left "recording" by a dead writer and marked interrupted, or
    /// found interrupted without summaries, and completed with the summaries of what was stored.
    const std::vector<std::int64_t>& recoveredSessionIds() const;

    /// The name written into audit entries; defaults to the operating system's user name.
    void setClinician(const QString& clinician);
    QString clinician() const;

    // The repositories, one per purpose; each lives as long as this Database and uses its
    // connection (and so its thread).
    PatientRepository& patients();
    SessionRepository& sessions();
    CalibrationRepository& calibrations();
    RecordingRepository& recordings();
    SessionQueries& queries();
    AuditLog& audit();

    /// SQLite: PRAGMA integrity_check ("ok" when sound). PostgreSQL: "ok" (the server keeps its
    /// own integrity).
    Result<QString> integrityCheck();

private:
    struct Impl;
    explicit Database(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> m_impl;
};

} // namespace rehab::storage
