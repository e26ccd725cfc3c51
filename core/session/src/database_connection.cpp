// The database as the settings dialog chooses it (database_connection.h).
#include "rehab/session/database_connection.h"

#include "rehab/storage/database.h"

namespace rehab::session {

QString defaultDatabaseFilePath() {
    return storage::Database::defaultFilePath();
}

Result<void> checkDatabaseConnection(const ConnectionSettings& connection) {
    auto database = storage::Database::open(connection);
    if (!database) {
        return tl::unexpected(database.error());
    }
    return {};
}

Result<std::unique_ptr<storage::Database>> openJobConnection(const JobConnection& connection) {
    auto database = storage::Database::open(connection.settings);
    if (!database) {
        return tl::unexpected(database.error());
    }
    (*database)->setClinician(connection.clinician);
    return std::move(*database);
}

} // namespace rehab::session
