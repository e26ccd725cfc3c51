// Opening the database of rehabmotion-cli's session commands.
#include "commands/command_database.h"

#include "rehab/session/app_settings.h"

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
    return storage::Database::open(commandConnection(databasePath, settingsPath));
}

Result<std::int64_t> patientIdByClinicId(storage::Database& database, const QString& clinicId) {
    const auto patients = database.patients();
    if (!patients)
        return tl::unexpected(patients.error());
    for (const storage::PatientRecord& p : *patients) {
        if (p.clinicId == clinicId.trimmed())
            return p.id;
    }
    return fail(QStringLiteral("no patient with the clinic id '%1' in %2")
                    .arg(clinicId, database.filePath())
                    .toStdString());
}

bool takeOptionValue(const QStringList& arguments, qsizetype& i, QString& value) {
    if (i + 1 >= arguments.size())
        return false;
    value = arguments[++i];
    return true;
}

} // namespace rehab::cli
