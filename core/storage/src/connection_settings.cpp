// Connection settings: SQLite file or PostgreSQL server; never a password (see the header).
#include "rehab/storage/connection_settings.h"

#include <QSettings>

using namespace Qt::StringLiterals;

namespace rehab::storage {

ConnectionSettings ConnectionSettings::sqlite(const QString& filePath) {
    ConnectionSettings settings;
    settings.backend = Backend::Sqlite;
    settings.filePath = filePath;
    return settings;
}

ConnectionSettings ConnectionSettings::postgreSql(const QString& host, int port,
                                                  const QString& databaseName,
                                                  const QString& userName) {
    ConnectionSettings settings;
    settings.backend = Backend::PostgreSql;
    settings.host = host;
    settings.port = port;
    settings.databaseName = databaseName;
    settings.userName = userName;
    return settings;
}

QString ConnectionSettings::description() const {
    if (backend == Backend::Sqlite)
        return filePath;
    return u"PostgreSQL %1@%2:%3/%4"_s.arg(userName, host).arg(port).arg(databaseName);
}

ConnectionSettings ConnectionSettings::fromSettings(const QSettings& settings,
                                                    const QString& defaultFilePath) {
    ConnectionSettings result;
    const QString backend = settings.value(u"database/backend"_s, u"sqlite"_s).toString();
    result.backend = backend.compare(u"postgresql"_s, Qt::CaseInsensitive) == 0
                         ? Backend::PostgreSql
                         : Backend::Sqlite;
    result.filePath = settings.value(u"database/file"_s, defaultFilePath).toString();
    result.host = settings.value(u"database/host"_s).toString();
    result.port = settings.value(u"database/port"_s, 5432).toInt();
    result.databaseName = settings.value(u"database/name"_s).toString();
    result.userName = settings.value(u"database/user"_s).toString();
    return result;
}

void ConnectionSettings::toSettings(QSettings& settings) const {
    settings.setValue(u"database/backend"_s,
                      backend == Backend::Sqlite ? u"sqlite"_s : u"postgresql"_s);
    settings.setValue(u"database/file"_s, filePath);
    settings.setValue(u"database/host"_s, host);
    settings.setValue(u"database/port"_s, port);
    settings.setValue(u"database/name"_s, databaseName);
    settings.setValue(u"database/user"_s, userName);
}

} // namespace rehab::storage
