// Connection settings: SQLite file or PostgreSQL server; never a password (see the header).
#include "rehab/storage/connection_settings.h"

#include <QSettings>
#include <QUrl>
#include <QUrlQuery>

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

QStringList ConnectionSettings::sslModes() {
    return {u"disable"_s, u"allow"_s, u"prefer"_s, u"require"_s, u"verify-ca"_s, u"verify-full"_s};
}

bool ConnectionSettings::isUri(const QString& text) {
    return text.startsWith(u"postgresql://"_s) || text.startsWith(u"postgres://"_s);
}

Result<ConnectionSettings> ConnectionSettings::fromUri(const QString& uri) {
    const QUrl url(uri, QUrl::StrictMode);
    if (!isUri(uri) || !url.isValid())
        return fail(u"'%1' is not a PostgreSQL connection URI (postgresql://user@host:port/"
                    u"database?sslmode=verify-full)."_s.arg(uri)
                        .toStdString());
    if (!url.password().isEmpty())
        return fail("The connection URI holds a password; RehabMotion never takes one there. "
                    "Put it in ~/.pgpass (mode 0600) or the file PGPASSFILE names.");
    ConnectionSettings result =
        postgreSql(url.host(), url.port(5432), url.path().mid(1), url.userName());
    const QUrlQuery query(url);
    for (const auto& [key, value] : query.queryItems(QUrl::FullyDecoded)) {
        if (key == u"sslmode"_s)
            result.sslMode = value;
        else if (key == u"sslrootcert"_s)
            result.sslRootCertPath = value;
        else if (key == u"host"_s)
            result.host = value;
        else
            return fail(
                u"The connection URI's parameter '%1' is not one RehabMotion uses (sslmode, "
                u"sslrootcert, host)."_s.arg(key)
                    .toStdString());
    }
    if (const QString p = result.problem(); !p.isEmpty())
        return fail(p.toStdString());
    return result;
}

QString ConnectionSettings::problem() const {
    if (backend == Backend::Sqlite)
        return {};
    if (!sslMode.isEmpty() && !sslModes().contains(sslMode))
        return u"'%1' is not a PostgreSQL sslmode (one of %2)."_s.arg(sslMode,
                                                                      sslModes().join(u", "_s));
    // QtSql's connect options are separated by semicolons; a path holding one would be cut.
    if (sslRootCertPath.contains(u';'))
        return u"The certificate path '%1' holds a semicolon, which the PostgreSQL driver cannot "
               u"pass on."_s.arg(sslRootCertPath);
    if (databaseName.isEmpty())
        return u"No PostgreSQL database name is given."_s;
    return {};
}

QString ConnectionSettings::description() const {
    if (backend == Backend::Sqlite)
        return filePath;
    QString text = u"PostgreSQL %1@%2:%3/%4"_s.arg(userName, host).arg(port).arg(databaseName);
    if (!sslMode.isEmpty())
        text += u" (sslmode %1)"_s.arg(sslMode);
    return text;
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
    result.sslMode = settings.value(u"database/sslmode"_s).toString().trimmed();
    result.sslRootCertPath = settings.value(u"database/sslrootcert"_s).toString();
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
    settings.setValue(u"database/sslmode"_s, sslMode);
    settings.setValue(u"database/sslrootcert"_s, sslRootCertPath);
}

} // namespace rehab::storage
