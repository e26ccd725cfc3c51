// Which database the workstation uses: a local SQLite file (the default) or a clinic's PostgreSQL
// server shared by several workstations. The same repository API (Database, RecordingWriter) sits
// on either.
//
// Passwords are never part of these settings and never written to a settings file: for PostgreSQL
// the driver (libpq) finds the password itself, in the file named by PGPASSFILE or else in
// ~/.pgpass (which libpq ignores unless it is readable by its owner alone), or in the environment
// variable PGPASSWORD. A server that trusts the local user (peer authentication over its Unix
// socket) needs none at all.
//
// TLS to the server is libpq's: `sslMode` is its sslmode (disable, allow, prefer, require,
// verify-ca, verify-full; empty means libpq's default, prefer). A clinic's network wants
// verify-full, which checks the server's certificate against `sslRootCertPath` (libpq's
// sslrootcert; empty means ~/.postgresql/root.crt) and its name against `host`
// (docs/reliability.md, "PostgreSQL over the network").
#pragma once

#include "rehab/motion/result.h"

#include <QString>
#include <QStringList>

QT_BEGIN_NAMESPACE
class QSettings;
QT_END_NAMESPACE

namespace rehab::storage {

enum class Backend : unsigned char { Sqlite, PostgreSql };

struct ConnectionSettings {
    Backend backend = Backend::Sqlite;
    /// SQLite: the database file.
    QString filePath;
    /// PostgreSQL: a host name, an IP address, or a folder holding the server's Unix socket (a
    /// path starting with '/').
    QString host;
    int port = 5432;
    QString databaseName;
    QString userName;
    /// PostgreSQL: libpq's sslmode; empty for libpq's default (see the top of this header).
    QString sslMode;
    /// PostgreSQL: the CA certificates that verify-ca and verify-full check the server against.
    QString sslRootCertPath;

    /// The values sslMode may take (libpq's), besides empty.
    static QStringList sslModes();

    static ConnectionSettings sqlite(const QString& filePath);
    static ConnectionSettings postgreSql(const QString& host, int port, const QString& databaseName,
                                         const QString& userName);

    /// A PostgreSQL connection URI, postgresql://user@host:port/database?sslmode=verify-full
    /// (also sslrootcert=PATH; host=/socket/dir for a Unix socket). Refuses a password in the URI
    /// (see the top of this header), an unknown parameter and an unknown sslmode, with a message.
    static Result<ConnectionSettings> fromUri(const QString& uri);
    /// True for text fromUri() is meant for (starts with postgresql:// or postgres://).
    static bool isUri(const QString& text);

    /// Empty if the settings can be used; otherwise what is wrong (e.g. an unknown sslmode).
    QString problem() const;

    /// What the user sees: the file, or "PostgreSQL user@host:port/database".
    QString description() const;

    /// Reads the group "database" of a settings file: backend ("sqlite" or "postgresql"), file,
    /// host, port, name, user, sslmode, sslrootcert. Missing keys keep their defaults; a missing
    /// file path means `defaultFilePath`. No password key is read (see the top of this header).
    static ConnectionSettings fromSettings(const QSettings& settings,
                                           const QString& defaultFilePath);
    /// Writes the same keys (never a password).
    void toSettings(QSettings& settings) const;
};

} // namespace rehab::storage
