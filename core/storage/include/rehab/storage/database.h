// The workstation's database: opens or creates an SQLite file with a versioned schema and stores
// patients and the joint-angle summaries of their sessions. No QtSql type appears in this header.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/storage/records.h"

#include <QString>
#include <cstdint>
#include <memory>
#include <vector>

namespace rehab::storage {

/// A Database must be used from the thread that opened it (a QtSql rule).
class Database {
public:
    /// The schema version this program writes.
    static int currentSchemaVersion();
    /// <AppDataLocation>/rehabmotion.sqlite (QStandardPaths), e.g. ~/.local/share/RehabMotion/.
    static QString defaultFilePath();

    /// Opens the database file, creating it (and its folder) with the current schema if it does not
    /// exist. A file that is not a RehabMotion database, or one written by a newer program, is
    /// refused with a message and left untouched.
    static Result<std::unique_ptr<Database>> open(const QString& filePath);

    ~Database();
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;

    QString filePath() const;
    int schemaVersion() const;

    /// Validates and stores a new patient; returns its id. Refuses an empty clinic id or name, a
    /// duplicate clinic id, or a height outside 0.5-2.5 m, with a message naming the field.
    Result<std::int64_t> addPatient(const PatientRecord& patient);
    Result<std::vector<PatientRecord>> patients() const;
    Result<PatientRecord> patient(std::int64_t id) const;

    /// Stores a session with its range summaries in one transaction; returns its id.
    Result<std::int64_t> addSession(const SessionRecord& session);
    /// A patient's sessions, newest first, with their range summaries.
    Result<std::vector<SessionRecord>> sessionsOfPatient(std::int64_t patientId) const;

private:
    struct Impl;
    explicit Database(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> m_impl;
};

} // namespace rehab::storage
