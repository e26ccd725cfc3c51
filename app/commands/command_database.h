// The database of rehabmotion-cli's session commands (patient, sessions, report, import, export):
// `--database PATH` (an SQLite file), or else the workstation's own database, so that the batch
// tool and the window see the same patients.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/storage/database.h"

#include <QString>
#include <QStringList>
#include <memory>

namespace rehab::cli {

/// The database a command opens: the SQLite file `databasePath` if it is not empty, otherwise the
/// workstation's database as its settings name it (the settings file `settingsPath`, or the
/// workstation's own settings when empty; by default storage::Database::defaultFilePath()).
storage::ConnectionSettings commandConnection(const QString& databasePath,
                                              const QString& settingsPath = {});

/// Opens (creating if needed) the database commandConnection() names, or the PostgreSQL database
/// of a connection URI (postgresql://user@host/db?sslmode=verify-full) given as `databasePath`;
/// the message says which could not be opened and why. Its clinician() is
/// session::ClinicianIdentity's (--clinician, REHAB_CLINICIAN, the settings, the login).
Result<std::unique_ptr<storage::Database>> openCommandDatabase(const QString& databasePath,
                                                               const QString& settingsPath = {});

/// The database id of the patient with this clinic id, or a message naming the id and database.
Result<std::int64_t> patientIdByClinicId(storage::Database& database, const QString& clinicId);

} // namespace rehab::cli
