// The one place where SQLite and PostgreSQL differ: a named QtSql connection to either, that runs
// statements with bound parameters only, expands the schema's type placeholders for its dialect,
// identifies a database, migrates it and configures each connection. Private to rehab_storage.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/storage/connection_settings.h"

#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <QVariant>
#include <QVariantList>
#include <cstdint>
#include <string_view>

namespace rehab::storage::detail {

tl::unexpected<Error> failWith(const QString& message);

/// std::int64_t is long here, which QtSql would bind as text; qlonglong binds as an integer.
inline QVariant sqlInteger(std::int64_t value) {
    return QVariant(static_cast<qlonglong>(value));
}

/// One named QtSql connection; like every QtSql connection it belongs to the thread that opened it.
class SqlConnection {
public:
    explicit SqlConnection(ConnectionSettings settings);
    ~SqlConnection();
    SqlConnection(const SqlConnection&) = delete;
    SqlConnection& operator=(const SqlConnection&) = delete;

    Result<void> open();
    void close();

    const ConnectionSettings& settings() const { return m_settings; }
    bool isSqlite() const { return m_settings.backend == Backend::Sqlite; }
    /// The file or the server, for messages.
    QString where() const { return m_settings.description(); }

    /// Prepares `sql`, binds `values` to its placeholders in order and runs it. Values only ever
    /// reach the database as bound parameters.
    Result<QSqlQuery> run(const QString& what, const QString& sql,
                          const QVariantList& values = {}) const;
    /// The single value of a one-row query (an invalid QVariant when there is no row).
    Result<QVariant> value(const QString& what, const QString& sql,
                           const QVariantList& values = {}) const;
    /// Runs an INSERT ... RETURNING id and returns the id.
    Result<std::int64_t> insertReturningId(const QString& what, const QString& sql,
                                           const QVariantList& values) const;

    /// A schema statement with {id}, {int}, {real} and {blob} spelt for this dialect.
    QString ddl(std::string_view statement) const;
    /// Begins a transaction: SQLite takes the write lock up front for writers (BEGIN IMMEDIATE) so
    /// that a check followed by an insert cannot interleave with another writer.
    QString beginStatement(bool forWriting) const;

    Error failure(const QString& what, const QSqlError& error) const;

    /// True while a Transaction on this connection is open.
    bool inTransaction() const { return m_openTransactions > 0; }

private:
    friend class Transaction;
    ConnectionSettings m_settings;
    QString m_name;
    bool m_added = false;
    mutable int m_openTransactions = 0;
};

/// A transaction that rolls back unless committed, so that every early error return leaves the
/// database as it was.
class Transaction {
public:
    explicit Transaction(const SqlConnection& connection)
        : m_connection(connection) {}
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;

    Result<void> begin(bool forWriting);
    Result<void> commit();

private:
    const SqlConnection& m_connection;
    bool m_open = false;
};

/// What a database says about itself, read without writing anything.
struct SchemaIdentity {
    std::int64_t applicationId = 0;
    std::int64_t version = 0;
    std::int64_t objectCount = 0; ///< tables, indexes, ... already there

    bool isEmpty() const { return applicationId == 0 && version == 0 && objectCount == 0; }
};

Result<SchemaIdentity> identify(const SqlConnection& connection);
/// Refuses a database this program must not touch; the messages say what to do.
Result<void> checkIdentity(const SchemaIdentity& identity, const QString& where);
/// Brings the database to the current schema in one transaction: every step and the new version
/// are stored, or nothing is.
Result<void> migrate(const SqlConnection& connection);
/// Settings applied on every open: WAL, synchronous FULL, secure_delete, foreign keys (SQLite);
/// UTC and quiet notices (PostgreSQL).
Result<void> configure(const SqlConnection& connection);
/// Opens, identifies and configures a connection for a writer or second reader: the database must
/// already have the current schema.
Result<void> openExisting(SqlConnection& connection);

} // namespace rehab::storage::detail
