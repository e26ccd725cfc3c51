// SQLite and PostgreSQL behind one connection class; see sql_connection.h.
#include "sql_connection.h"

#include "schema.h"

#include <QSqlDatabase>
#include <QSqlError>
#include <atomic>
#include <optional>

using namespace Qt::StringLiterals;

namespace rehab::storage::detail {
namespace {

// Other connections (the UI, the storage thread, the command-line tool) may hold SQLite's write
// lock briefly; waiting this long turns a momentary clash into a short delay instead of an error.
constexpr int kBusyTimeoutMs = 5000;
constexpr int kPostgresConnectTimeoutS = 10;

// QtSql connections are looked up by name in a process-wide registry; each SqlConnection gets its
// own.
std::atomic<int> nextConnectionNumber{0};

// SQLite's primary result codes (https://www.sqlite.org/rescode.html) that a clinician can act on.
// Qt reports the code as QSqlError::nativeErrorCode(); extended codes carry the primary one in
// their low byte.
constexpr int kSqliteBusy = 5;
constexpr int kSqliteLocked = 6;
constexpr int kSqliteReadOnly = 8;
constexpr int kSqliteIoError = 10;
constexpr int kSqliteCorrupt = 11;
constexpr int kSqliteFull = 13;
constexpr int kSqliteNotADatabase = 26;

/// What the person at the workstation can do about an SQLite error, in their words; nothing for
/// errors a person cannot act on (those keep SQLite's text alone).
std::optional<Error> adviceFor(const QSqlError& error, const QString& where) {
    bool ok = false;
    const int code = error.nativeErrorCode().toInt(&ok) & 0xff;
    if (!ok) {
        return std::nullopt;
    }
    switch (code) {
    case kSqliteBusy:
    case kSqliteLocked:
        return makeError(ErrorCode::Busy,
                         REHAB_TR_NOOP("rehab::storage",
                                       "The database %1 is in use by another program (another "
                                       "RehabMotion window, or rehabmotion-cli). Close that "
                                       "program and try again; nothing was changed."),
                         where);
    case kSqliteCorrupt:
        return makeError(ErrorCode::Database,
                         REHAB_TR_NOOP("rehab::storage",
                                       "The database file %1 is damaged. It was not changed. "
                                       "Restore it from your backup, or give it to your IT "
                                       "support; RehabMotion can start with a new database file "
                                       "meanwhile (Settings, Database)."),
                         where);
    case kSqliteNotADatabase:
        return makeError(ErrorCode::Database,
                         REHAB_TR_NOOP("rehab::storage",
                                       "%1 is not a database file, or its beginning is damaged. "
                                       "It was not changed. Choose the right file in Settings "
                                       "(Database), or restore it from your backup."),
                         where);
    case kSqliteReadOnly:
        return makeError(ErrorCode::Io,
                         REHAB_TR_NOOP("rehab::storage",
                                       "The database file %1 cannot be written (it or its folder "
                                       "is read-only). Nothing was changed; make it writable or "
                                       "choose another file in Settings."),
                         where);
    case kSqliteFull:
        return makeError(ErrorCode::Io,
                         REHAB_TR_NOOP("rehab::storage",
                                       "The disk holding the database %1 is full. What was stored "
                                       "before is kept; free some space and try again."),
                         where);
    case kSqliteIoError:
        // What a full disk or a file size limit gives while writing, as well as a failing or
        // removed disk.
        return makeError(ErrorCode::Io,
                         REHAB_TR_NOOP("rehab::storage",
                                       "The database %1 could not be written to the disk (it may "
                                       "be full, removed or failing). What was stored before is "
                                       "kept; free some space or check the disk, and try again."),
                         where);
    default:
        return std::nullopt;
    }
}

} // namespace

tl::unexpected<Error> failWith(const QString& message) {
    return fail(message.toStdString());
}

SqlConnection::SqlConnection(ConnectionSettings settings)
    : m_settings(std::move(settings))
    , m_name(u"rehab-storage-%1"_s.arg(nextConnectionNumber.fetch_add(1))) {}

SqlConnection::~SqlConnection() {
    close();
}

void SqlConnection::close() {
    if (!m_added)
        return;
    {
        QSqlDatabase db = QSqlDatabase::database(m_name, false);
        db.close();
    } // the last handle must be gone before the connection is removed
    QSqlDatabase::removeDatabase(m_name);
    m_added = false;
}

Result<void> SqlConnection::open() {
    const QString driver = isSqlite() ? u"QSQLITE"_s : u"QPSQL"_s;
    if (!QSqlDatabase::isDriverAvailable(driver)) {
        return fail(ErrorCode::Unsupported,
                    isSqlite() ? REHAB_TR_NOOP("rehab::storage",
                                               "Could not open %1: the SQLite driver of Qt is not "
                                               "installed (Debian package libqt6sql6-sqlite).")
                               : REHAB_TR_NOOP("rehab::storage",
                                               "Could not open %1: the PostgreSQL driver of Qt is "
                                               "not installed (Debian package libqt6sql6-psql)."),
                    where());
    }
    if (const QString problem = m_settings.problem(); !problem.isEmpty())
        return fail(ErrorCode::InvalidInput,
                    REHAB_TR_NOOP("rehab::storage", "Could not open %1: %2"), where(), problem);
    QSqlDatabase db = QSqlDatabase::addDatabase(driver, m_name);
    m_added = true;
    if (isSqlite()) {
        db.setDatabaseName(m_settings.filePath);
        db.setConnectOptions(u"QSQLITE_BUSY_TIMEOUT=%1"_s.arg(kBusyTimeoutMs));
    } else {
        db.setHostName(m_settings.host);
        db.setPort(m_settings.port);
        db.setDatabaseName(m_settings.databaseName);
        db.setUserName(m_settings.userName);
        // No password here: libpq reads PGPASSFILE / ~/.pgpass / PGPASSWORD itself.
        QString options =
            u"connect_timeout=%1;application_name=RehabMotion"_s.arg(kPostgresConnectTimeoutS);
        if (!m_settings.sslMode.isEmpty())
            options += u";sslmode="_s + m_settings.sslMode;
        if (!m_settings.sslRootCertPath.isEmpty())
            options += u";sslrootcert="_s + m_settings.sslRootCertPath;
        db.setConnectOptions(options);
    }
    if (!db.open()) {
        const std::optional<Error> advice =
            isSqlite() ? adviceFor(db.lastError(), where()) : std::nullopt;
        if (advice) {
            return fail(advice->code, REHAB_TR_NOOP("rehab::storage", "%1 (SQLite: %2)"), *advice,
                        db.lastError().text());
        }
        return fail(ErrorCode::Database,
                    REHAB_TR_NOOP("rehab::storage", "Could not open the database %1: %2"), where(),
                    db.lastError().text());
    }
    return {};
}

Result<QSqlQuery> SqlConnection::run(const QString& what, const QString& sql,
                                     const QVariantList& values) const {
    QSqlQuery query(QSqlDatabase::database(m_name, false));
    query.setForwardOnly(true);
    // A statement without values (our own constant SQL: BEGIN, DDL, PRAGMA) runs directly:
    // PostgreSQL cannot PREPARE transaction control or DDL. Anything with a value is prepared and
    // bound.
    if (values.isEmpty()) {
        if (!query.exec(sql))
            return tl::unexpected(failure(what, query.lastError()));
        return query;
    }
    if (!query.prepare(sql))
        return tl::unexpected(failure(what, query.lastError()));
    for (const QVariant& value : values)
        query.addBindValue(value);
    if (!query.exec())
        return tl::unexpected(failure(what, query.lastError()));
    return query;
}

Result<QVariant> SqlConnection::value(const QString& what, const QString& sql,
                                      const QVariantList& values) const {
    Result<QSqlQuery> query = run(what, sql, values);
    if (!query)
        return tl::unexpected(query.error());
    if (!query->next())
        return QVariant();
    return query->value(0);
}

Result<std::int64_t> SqlConnection::insertReturningId(const QString& what, const QString& sql,
                                                      const QVariantList& values) const {
    Result<QVariant> id = value(what, sql + u" RETURNING id"_s, values);
    if (!id)
        return tl::unexpected(id.error());
    if (!id->isValid())
        return failWith(
            u"Could not %1 in the database %2: no id was returned."_s.arg(what, where()));
    return id->toLongLong();
}

QString SqlConnection::ddl(std::string_view statement) const {
    QString sql = QString::fromUtf8(statement.data(), static_cast<qsizetype>(statement.size()));
    if (isSqlite()) {
        // INTEGER PRIMARY KEY is SQLite's rowid alias: 64-bit, numbered automatically.
        sql.replace(u"{id}"_s, u"INTEGER PRIMARY KEY"_s);
        sql.replace(u"{int}"_s, u"INTEGER"_s);
        sql.replace(u"{real}"_s, u"REAL"_s); // 8-byte IEEE in SQLite
        sql.replace(u"{blob}"_s, u"BLOB"_s);
    } else {
        sql.replace(u"{id}"_s, u"BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY"_s);
        sql.replace(u"{int}"_s, u"BIGINT"_s);
        sql.replace(u"{real}"_s, u"DOUBLE PRECISION"_s); // PostgreSQL's REAL is 4 bytes
        sql.replace(u"{blob}"_s, u"BYTEA"_s);
    }
    return sql;
}

QString SqlConnection::beginStatement(bool forWriting) const {
    if (isSqlite())
        return forWriting ? u"BEGIN IMMEDIATE"_s : u"BEGIN"_s;
    return u"BEGIN"_s;
}

Error SqlConnection::failure(const QString& what, const QSqlError& error) const {
    const std::optional<Error> advice = isSqlite() ? adviceFor(error, where()) : std::nullopt;
    if (advice) {
        // The plain words first; what failed, in SQLite's words, for whoever repairs it (the
        // statement's purpose stays English there, as SQLite's text does).
        return makeError(advice->code, REHAB_TR_NOOP("rehab::storage", "%1 (Could not %2: %3)"),
                         *advice, what, error.text());
    }
    return makeError(ErrorCode::Database,
                     REHAB_TR_NOOP("rehab::storage", "Could not %1 in the database %2: %3"), what,
                     where(), error.text());
}

Transaction::~Transaction() {
    if (m_open) {
        (void)m_connection.run(u"undo an unfinished change"_s, u"ROLLBACK"_s);
        --m_connection.m_openTransactions;
    }
}

Result<void> Transaction::begin(bool forWriting) {
    Result<QSqlQuery> begun =
        m_connection.run(u"start a transaction"_s, m_connection.beginStatement(forWriting));
    if (!begun)
        return tl::unexpected(begun.error());
    m_open = true;
    ++m_connection.m_openTransactions;
    return {};
}

Result<void> Transaction::commit() {
    Result<QSqlQuery> committed = m_connection.run(u"save the change"_s, u"COMMIT"_s);
    if (!committed)
        return tl::unexpected(committed.error());
    m_open = false;
    --m_connection.m_openTransactions;
    return {};
}

Result<SchemaIdentity> identify(const SqlConnection& connection) {
    const QString what = u"read the database's identity"_s;
    SchemaIdentity identity;
    if (connection.isSqlite()) {
        Result<QVariant> applicationId = connection.value(what, u"PRAGMA application_id"_s);
        if (!applicationId)
            return tl::unexpected(applicationId.error());
        Result<QVariant> userVersion = connection.value(what, u"PRAGMA user_version"_s);
        if (!userVersion)
            return tl::unexpected(userVersion.error());
        Result<QVariant> objectCount =
            connection.value(what, u"SELECT count(*) FROM sqlite_master"_s);
        if (!objectCount)
            return tl::unexpected(objectCount.error());
        identity.applicationId = applicationId->toLongLong();
        identity.version = userVersion->toLongLong();
        identity.objectCount = objectCount->toLongLong();
        return identity;
    }
    Result<QVariant> objectCount = connection.value(
        what, u"SELECT count(*) FROM information_schema.tables WHERE table_schema = "
              u"current_schema()"_s);
    if (!objectCount)
        return tl::unexpected(objectCount.error());
    identity.objectCount = objectCount->toLongLong();
    Result<QVariant> hasSchemaTable = connection.value(
        what, u"SELECT count(*) FROM information_schema.tables WHERE table_schema = "
              u"current_schema() AND table_name = 'rehab_schema'"_s);
    if (!hasSchemaTable)
        return tl::unexpected(hasSchemaTable.error());
    if (hasSchemaTable->toLongLong() == 0)
        return identity;
    Result<QSqlQuery> row =
        connection.run(what, u"SELECT application_id, version FROM rehab_schema"_s);
    if (!row)
        return tl::unexpected(row.error());
    if (row->next()) {
        identity.applicationId = row->value(0).toLongLong();
        identity.version = row->value(1).toLongLong();
    }
    return identity;
}

Result<void> checkIdentity(const SchemaIdentity& identity, const QString& where) {
    if (identity.applicationId != schema::kApplicationId && !identity.isEmpty()) {
        return fail(ErrorCode::Database,
                    REHAB_TR_NOOP("rehab::storage", "%1 is not a RehabMotion database (it holds "
                                                    "the data of another program). It was not "
                                                    "changed."),
                    where);
    }
    if (identity.version > schema::kCurrentVersion) {
        return fail(ErrorCode::Unsupported,
                    REHAB_TR_NOOP("rehab::storage",
                                  "The database %1 was written by a newer version of RehabMotion "
                                  "(schema %2); this version understands up to %3. Update "
                                  "RehabMotion to open it. It was not changed."),
                    where, identity.version, schema::kCurrentVersion);
    }
    if (identity.version < 0) {
        return fail(ErrorCode::Database,
                    REHAB_TR_NOOP("rehab::storage", "%1 has an invalid schema version (%2); it may "
                                                    "be damaged. It was not changed."),
                    where, identity.version);
    }
    return {};
}

Result<void> migrate(const SqlConnection& connection) {
    const QString what = u"update the database schema"_s;
    // Off while tables may be rebuilt, as SQLite recommends; it cannot change inside a transaction.
    if (connection.isSqlite()) {
        if (Result<QSqlQuery> r = connection.run(what, u"PRAGMA foreign_keys = OFF"_s); !r)
            return tl::unexpected(r.error());
    }

    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return r;
    if (!connection.isSqlite()) {
        // Two workstations starting at once must not both migrate; the lock ends with the
        // transaction. PostgreSQL's DDL is transactional, so a failed step leaves no trace.
        if (Result<QSqlQuery> r = connection.run(what, u"SELECT pg_advisory_xact_lock(?)"_s,
                                                 {sqlInteger(schema::kApplicationId)});
            !r)
            return tl::unexpected(r.error());
    }
    // Read again under the write lock: another process may have created or updated the schema since
    // the first look.
    Result<SchemaIdentity> identity = identify(connection);
    if (!identity)
        return tl::unexpected(identity.error());
    if (Result<void> r = checkIdentity(*identity, connection.where()); !r)
        return r;

    const std::span<const schema::MigrationStep> steps = schema::migrationSteps();
    for (auto version = identity->version; version < schema::kCurrentVersion; ++version) {
        const schema::MigrationStep& step = steps[static_cast<std::size_t>(version)];
        const auto runAll = [&](std::span<const std::string_view> statements) -> Result<void> {
            for (const std::string_view statement : statements) {
                if (Result<QSqlQuery> r = connection.run(what, connection.ddl(statement)); !r)
                    return tl::unexpected(r.error());
            }
            return {};
        };
        if (Result<void> r = runAll(step.statements); !r)
            return r;
        if (connection.isSqlite() && step.sqliteRewrite != nullptr) {
            if (Result<void> r = step.sqliteRewrite(connection); !r)
                return r;
        }
        if (Result<void> r = runAll(connection.isSqlite() ? step.sqliteOnly : step.postgresOnly);
            !r)
            return r;
    }

    if (connection.isSqlite()) {
        Result<QSqlQuery> orphans = connection.run(what, u"PRAGMA foreign_key_check"_s);
        if (!orphans)
            return tl::unexpected(orphans.error());
        if (orphans->next()) {
            return failWith(
                u"Could not update the database schema of %1: rows refer to missing "
                u"rows in table %2."_s.arg(connection.where(), orphans->value(0).toString()));
        }
        orphans->finish();
        // PRAGMAs take no bound parameters; these values are our own integer constants, not input.
        if (Result<QSqlQuery> r =
                connection.run(what, u"PRAGMA application_id = %1"_s.arg(schema::kApplicationId));
            !r)
            return tl::unexpected(r.error());
        if (Result<QSqlQuery> r =
                connection.run(what, u"PRAGMA user_version = %1"_s.arg(schema::kCurrentVersion));
            !r)
            return tl::unexpected(r.error());
    } else {
        if (identity->isEmpty()) {
            if (Result<QSqlQuery> r = connection.run(
                    what, connection.ddl("CREATE TABLE rehab_schema (application_id {int} NOT "
                                         "NULL, version {int} NOT NULL)"));
                !r)
                return tl::unexpected(r.error());
            if (Result<QSqlQuery> r = connection.run(
                    what, u"INSERT INTO rehab_schema (application_id, version) VALUES (?, ?)"_s,
                    {sqlInteger(schema::kApplicationId), sqlInteger(schema::kCurrentVersion)});
                !r)
                return tl::unexpected(r.error());
        } else if (Result<QSqlQuery> r =
                       connection.run(what, u"UPDATE rehab_schema SET version = ?"_s,
                                      {sqlInteger(schema::kCurrentVersion)});
                   !r) {
            return tl::unexpected(r.error());
        }
    }
    return transaction.commit();
}

Result<void> configure(const SqlConnection& connection) {
    const QString what = u"configure the connection"_s;
    if (!connection.isSqlite()) {
        if (Result<QSqlQuery> r = connection.run(what, u"SET client_min_messages = WARNING"_s); !r)
            return tl::unexpected(r.error());
        return {};
    }
    // Write-ahead logging lets the UI read while the storage thread writes. synchronous = FULL
    // syncs the WAL at every commit, so that a commit reported done survives a power cut, not only
    // a killed process: with NORMAL, the WAL is synced only at checkpoints, and a power cut could
    // lose every commit since the last one (about 75 s of recording at SQLite's default
    // checkpoint), patients and audit entries included. The cost is one fsync per commit; the
    // recording writer commits every 500 ms (docs/reliability.md, "Durability").
    if (Result<QSqlQuery> r = connection.run(what, u"PRAGMA journal_mode = WAL"_s); !r)
        return tl::unexpected(r.error());
    if (Result<QSqlQuery> r = connection.run(what, u"PRAGMA synchronous = FULL"_s); !r)
        return tl::unexpected(r.error());
    if (Result<QSqlQuery> r = connection.run(what, u"PRAGMA foreign_keys = ON"_s); !r)
        return tl::unexpected(r.error());
    // Deleted content is overwritten with zeros, in the cells and the freed pages, so that a
    // deleted patient does not stay readable in the file's free space (docs/data-model.md).
    if (Result<QSqlQuery> r = connection.run(what, u"PRAGMA secure_delete = ON"_s); !r)
        return tl::unexpected(r.error());
    // The cascades that delete a patient's data rely on it; a SQLite built without foreign keys
    // ignores the PRAGMA silently.
    Result<QVariant> foreignKeys = connection.value(what, u"PRAGMA foreign_keys"_s);
    if (!foreignKeys)
        return tl::unexpected(foreignKeys.error());
    if (foreignKeys->toInt() != 1) {
        return failWith(u"Could not open %1: the SQLite library in use does not enforce foreign "
                        u"keys."_s.arg(connection.where()));
    }
    return {};
}

Result<void> openExisting(SqlConnection& connection) {
    if (Result<void> r = connection.open(); !r)
        return r;
    Result<SchemaIdentity> identity = identify(connection);
    if (!identity)
        return tl::unexpected(identity.error());
    if (Result<void> r = checkIdentity(*identity, connection.where()); !r)
        return r;
    if (identity->version != schema::kCurrentVersion) {
        return failWith(u"The database %1 has schema %2, not %3; open it with Database::open() "
                        u"first, which migrates it."_s.arg(connection.where())
                            .arg(identity->version)
                            .arg(schema::kCurrentVersion));
    }
    return configure(connection);
}

} // namespace rehab::storage::detail
