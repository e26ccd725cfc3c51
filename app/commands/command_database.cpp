// Opening the database of rehabmotion-cli's session commands.
#include "commands/command_database.h"

#include "rehab/session/app_settings.h"
#include "rehab/session/clinician_identity.h"

namespace rehab::cli {

storage::ConnectionSettings commandConnection(const QString& databasePath,
                                              const QString& settingsPath) {
    if (!databasePath.isEmpty())
        return storage::ConnectionSettings::sqlite(databasePath);
    if (!settingsPath.isEmpty())
        return session::AppSettings(settingsPath).database();
    return session::AppSettings().database();
}

Result<std::unique_ptr<storage::Database>> openCommandDatabase(const QString& databasePath,
                                                               const QString& settingsPath) {
    const std::unique_ptr<session::AppSettings> settings =
        settingsPath.isEmpty() ? std::make_unique<session::AppSettings>()
                               : std::make_unique<session::AppSettings>(settingsPath);
    storage::ConnectionSettings connection = settings->database();
    if (storage::ConnectionSettings::isUri(databasePath)) {
        Result<storage::ConnectionSettings> fromUri =
            storage::ConnectionSettings::fromUri(databasePath);
        if (!fromUri)
            return tl::unexpected(fromUri.error());
        connection = *fromUri;
    } else if (!databasePath.isEmpty()) {
        connection = storage::ConnectionSettings::sqlite(databasePath);
    }
    auto database = storage::Database::open(connection);
    if (database) {
        (*database)->setClinician(session::ClinicianIdentity::resolve({}, settings.get()).name);
    }
    return database;
}

Result<std::int64_t> patientIdByClinicId(storage::Database& database, const QString& clinicId) {
    // Not through patients(): that reads (and audits) every patient's name.
    if (const std::optional<std::int64_t> id = database.patients().findId(clinicId))
        return *id;
    return fail(QStringLiteral("no patient with the clinic id '%1' in %2")
                    .arg(clinicId, database.filePath())
                    .toStdString());
}

} // namespace rehab::cli
