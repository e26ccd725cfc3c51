// The database as the settings dialog chooses it: where the SQLite file lives by default, and
// whether a connection the user entered can be used (opened once, migrated if older, closed
// again), without the UI reaching storage itself.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/session/records.h"

#include <QString>
#include <memory>

namespace rehab::storage {
class Database;
}

namespace rehab::session {

/// What a job on a thread of its own needs to open a connection of its own (a connection belongs
/// to the thread that opened it) that acts for the window's clinician in the audit log.
struct JobConnection {
    ConnectionSettings settings;
    QString clinician;
};

/// <AppDataLocation>/rehabmotion.sqlite, as storage::Database::defaultFilePath() says.
QString defaultDatabaseFilePath();

/// Opens the database of `connection` once and closes it again: nothing when it can be used,
/// the store's message when not (not RehabMotion's, written by a newer program, unreachable).
Result<void> checkDatabaseConnection(const ConnectionSettings& connection);

/// Opens the job's own connection on the calling thread, acting for the job's clinician.
Result<std::unique_ptr<storage::Database>> openJobConnection(const JobConnection& connection);

} // namespace rehab::session
