// Where the storage tests keep their databases: a fresh SQLite file in a temporary folder, or a
// fresh database on the PostgreSQL server that the ctest fixture started (postgres_server.sh). A
// PostgreSQL test whose server is missing FAILS with the reason; it never skips silently.
#pragma once

#include "rehab/storage/connection_settings.h"

#include <QFile>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QVariant>
#include <atomic>
#include <gtest/gtest.h>
#include <optional>
#include <ostream>
#include <string>
#include <unistd.h>

namespace rehab::storage::testing {

inline std::string backendName(Backend backend) {
    return backend == Backend::Sqlite ? "Sqlite" : "PostgreSql";
}

/// The server the fixture started, read from $REHAB_TEST_PG_STATE/connection; an error text when
/// there is none.
struct PostgresServer {
    QString socketDir;
    int port = 0;
    QString user;
    /// The fixture's folder: pgpass, and the TLS test's CA certificates ca.crt and other-ca.crt.
    QString stateDir;
    QString error;
};

inline PostgresServer postgresServer() {
    PostgresServer server;
    const QString state = qEnvironmentVariable("REHAB_TEST_PG_STATE");
    if (state.isEmpty()) {
        server.error = QStringLiteral(
            "REHAB_TEST_PG_STATE is not set: run the PostgreSQL tests through ctest, whose "
            "fixture storage.postgres_start starts the server (tests/storage/postgres_server.sh)");
        return server;
    }
    // The password is found by libpq in the file PGPASSFILE names, as on a clinic's workstation.
    if (qEnvironmentVariableIsEmpty("PGPASSFILE"))
        qputenv("PGPASSFILE", (state + QStringLiteral("/pgpass")).toLocal8Bit());
    server.stateDir = state;
    QFile file(state + QStringLiteral("/connection"));
    if (!file.open(QIODevice::ReadOnly)) {
        server.error = QStringLiteral("The PostgreSQL test server is not running (%1 is missing): "
                                      "see the output of the test storage.postgres_start")
                           .arg(file.fileName());
        return server;
    }
    for (const QByteArray& line : file.readAll().split('\n')) {
        const QString text = QString::fromUtf8(line);
        const qsizetype eq = text.indexOf(u'=');
        if (eq < 0)
            continue;
        const QString key = text.left(eq);
        const QString value = text.mid(eq + 1);
        if (key == QStringLiteral("socket"))
            server.socketDir = value;
        else if (key == QStringLiteral("port"))
            server.port = value.toInt();
        else if (key == QStringLiteral("user"))
            server.user = value;
    }
    if (server.socketDir.isEmpty() || server.port == 0)
        server.error = QStringLiteral("%1 is incomplete").arg(file.fileName());
    return server;
}

/// A QtSql connection of the test's own to the database of `settings` (not opened yet).
inline QSqlDatabase addRawConnection(const ConnectionSettings& settings, const QString& name) {
    QSqlDatabase db = QSqlDatabase::addDatabase(
        settings.backend == Backend::Sqlite ? QStringLiteral("QSQLITE") : QStringLiteral("QPSQL"),
        name);
    if (settings.backend == Backend::Sqlite) {
        db.setDatabaseName(settings.filePath);
    } else {
        db.setHostName(settings.host);
        db.setPort(settings.port);
        db.setDatabaseName(settings.databaseName);
        db.setUserName(settings.userName);
    }
    return db;
}

/// Runs statements through a connection of the test's own, behind the library's back.
inline bool runRawSql(const ConnectionSettings& settings, const QStringList& statements,
                      QVariant* lastValue = nullptr) {
    static std::atomic<int> number{0};
    const QString name = QStringLiteral("test-raw-sql-%1").arg(++number);
    bool ok = true;
    {
        QSqlDatabase db = addRawConnection(settings, name);
        ok = db.open();
        EXPECT_TRUE(ok) << db.lastError().text().toStdString();
        for (const QString& statement : statements) {
            if (!ok)
                break;
            QSqlQuery query(db);
            ok = query.exec(statement);
            EXPECT_TRUE(ok) << statement.toStdString() << ": "
                            << query.lastError().text().toStdString();
            if (ok && lastValue != nullptr && query.next())
                *lastValue = query.value(0);
        }
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return ok;
}

inline QVariant rawValue(const ConnectionSettings& settings, const QString& sql) {
    QVariant value;
    (void)runRawSql(settings, {sql}, &value);
    return value;
}

/// A fresh, empty database of one backend for one test; dropped again afterwards.
class TestDatabase {
public:
    explicit TestDatabase(Backend backend)
        : m_backend(backend) {}
    ~TestDatabase() {
        if (m_created)
            (void)runRawSql(m_maintenance,
                            {QStringLiteral("DROP DATABASE IF EXISTS %1 WITH (FORCE)")
                                 .arg(m_settings.databaseName)});
    }
    TestDatabase(const TestDatabase&) = delete;
    TestDatabase& operator=(const TestDatabase&) = delete;

    /// Creates the database; an error text when that is impossible.
    std::optional<std::string> create() {
        if (m_backend == Backend::Sqlite) {
            if (!m_dir.isValid())
                return "could not create a temporary folder";
            m_settings = ConnectionSettings::sqlite(m_dir.filePath(QStringLiteral("test.sqlite")));
            return std::nullopt;
        }
        const PostgresServer server = postgresServer();
        if (!server.error.isEmpty())
            return server.error.toStdString();
        static std::atomic<int> number{0};
        // Unquoted lower-case letters, digits and underscores: safe as an identifier.
        const QString name = QStringLiteral("rehab_test_%1_%2").arg(::getpid()).arg(++number);
        m_maintenance = ConnectionSettings::postgreSql(server.socketDir, server.port,
                                                       QStringLiteral("postgres"), server.user);
        if (!runRawSql(m_maintenance, {QStringLiteral("CREATE DATABASE %1").arg(name)}))
            return "could not create a database on the PostgreSQL test server";
        m_created = true;
        m_settings =
            ConnectionSettings::postgreSql(server.socketDir, server.port, name, server.user);
        return std::nullopt;
    }

    const ConnectionSettings& settings() const { return m_settings; }
    QString folder() const { return m_dir.path(); }

private:
    Backend m_backend;
    QTemporaryDir m_dir;
    ConnectionSettings m_settings;
    ConnectionSettings m_maintenance;
    bool m_created = false;
};

} // namespace rehab::storage::testing

namespace rehab::storage {
/// Test names read "... GetParam() = Sqlite" instead of a byte dump.
inline void PrintTo(Backend backend, std::ostream* out) {
    *out << testing::backendName(backend);
}
} // namespace rehab::storage
