// The connection owner: opening and identifying an SQLite file or a PostgreSQL database,
// migrating its schema (after a backup), recovering what a dead writer left, and the repositories
// that share its one QtSql connection; like every QtSql connection it must be used from the
// thread that opened it.
#include "rehab/storage/database.h"

#include "schema.h"
#include "session_store.h"
#include "sql_connection.h"
#include "store_context.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <utility>

using namespace Qt::StringLiterals;

namespace rehab::storage {

using detail::SqlConnection;

namespace {

/// The first 16 bytes of every SQLite 3 database file, terminating NUL included.
constexpr char kSqliteMagic[] = "SQLite format 3";
static_assert(sizeof(kSqliteMagic) == 16);

// Reads the file's first bytes ourselves rather than letting SQLite try: a file that is not SQLite
// is refused without SQLite ever opening (and possibly creating journals beside) it.
Result<void> checkIsSqliteFile(const QString& filePath) {
    QFile file(filePath);
    if (!file.open(QIODevice::ReadOnly))
        return fail(file.exists() ? ErrorCode::Io : ErrorCode::NotFound,
                    REHAB_TR_NOOP("rehab::storage", "Could not read %1: %2"), filePath,
                    file.errorString());
    if (file.size() == 0)
        return {}; // SQLite treats an empty file as an empty database; so do we.
    const QByteArray head = file.read(sizeof(kSqliteMagic));
    if (head != QByteArray(kSqliteMagic, sizeof(kSqliteMagic))) {
        return fail(ErrorCode::Database,
                    REHAB_TR_NOOP("rehab::storage", "%1 is not a RehabMotion database (it is not "
                                                    "an SQLite file). The file was not changed."),
                    filePath);
    }
    return {};
}

constexpr QFileDevice::Permissions kOwnerOnly = QFileDevice::ReadOwner | QFileDevice::WriteOwner;

/// A consistent copy of the whole database (WAL content included) beside it, readable by its owner
/// alone, before a migration changes anything. VACUUM INTO needs a file that does not exist or is
/// empty, so we create it empty with mode 0600 first: the copy is never readable by others.
Result<QString> writeBackup(const SqlConnection& connection, std::int64_t fromVersion) {
    const QString path =
        u"%1.schema%2-backup-%3"_s.arg(connection.settings().filePath)
            .arg(fromVersion)
            .arg(QDateTime::currentDateTimeUtc().toString(u"yyyyMMddTHHmmsszzzZ"_s));
    {
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly | QIODevice::NewOnly, kOwnerOnly)) {
            return fail(ErrorCode::Io,
                        REHAB_TR_NOOP("rehab::storage",
                                      "Could not create the backup %1 before updating the "
                                      "database: %2. The database was not changed."),
                        path, file.errorString());
        }
    }
    if (Result<QSqlQuery> r = connection.run(u"write a backup before the schema update"_s,
                                             u"VACUUM INTO ?"_s, {path});
        !r) {
        QFile::remove(path);
        return tl::unexpected(r.error());
    }
    if (!QFile::setPermissions(path, kOwnerOnly))
        return fail(
            ErrorCode::Io,
            REHAB_TR_NOOP("rehab::storage", "Could not restrict the permissions of the backup %1."),
            path);
    return path;
}

} // namespace

struct Database::Impl {
    explicit Impl(ConnectionSettings settings)
        : context(std::move(settings)) {}

    detail::StoreContext context;
    PatientRepository patients{context};
    SessionRepository sessions{context};
    CalibrationRepository calibrations{context};
    RecordingRepository recordings{context};
    SessionQueries queries{context, sessions};
    AuditLog audit{context};
    int schemaVersion = 0;
    QString backupFilePath;
    std::vector<std::int64_t> recovered;
};

Database::Database(std::unique_ptr<Impl> impl)
    : m_impl(std::move(impl)) {}

Database::~Database() = default;

int Database::currentSchemaVersion() {
    return schema::kCurrentVersion;
}

QString Database::defaultFilePath() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           u"/rehabmotion.sqlite"_s;
}

Result<std::unique_ptr<Database>> Database::open(const QString& filePath) {
    return open(ConnectionSettings::sqlite(filePath));
}

Result<std::unique_ptr<Database>> Database::open(const ConnectionSettings& requested) {
    ConnectionSettings settings = requested;
    bool createdHere = false;
    if (settings.backend == Backend::Sqlite) {
        if (settings.filePath.trimmed().isEmpty())
            return fail(ErrorCode::InvalidInput,
                        REHAB_TR_NOOP("rehab::storage", "No database file was given."));
        const QFileInfo info(settings.filePath);
        settings.filePath = info.absoluteFilePath();
        const QString& path = settings.filePath;
        if (info.isDir())
            return fail(ErrorCode::InvalidInput,
                        REHAB_TR_NOOP("rehab::storage", "%1 is a folder, not a database file."),
                        path);
        // A file we create ourselves is removed again if it cannot be set up, so that a failed
        // first start leaves no empty file behind.
        if (!info.exists()) {
            const QString folder = info.absolutePath();
            if (!QDir().mkpath(folder))
                return fail(ErrorCode::Io,
                            REHAB_TR_NOOP("rehab::storage",
                                          "Could not create the folder %1 for the database."),
                            folder);
            // Patient data: readable by its owner only, from the first byte on. SQLite gives its
            // -wal and -shm files the permissions of the database file.
            QFile file(path);
            if (!file.open(QIODevice::WriteOnly | QIODevice::NewOnly, kOwnerOnly)) {
                return fail(ErrorCode::Io,
                            REHAB_TR_NOOP("rehab::storage", "Could not create the database file "
                                                            "%1: %2"),
                            path, file.errorString());
            }
            file.close();
            createdHere = true;
        } else {
            if (Result<void> r = checkIsSqliteFile(path); !r)
                return tl::unexpected(r.error());
            if (!info.isWritable()) {
                return fail(ErrorCode::Io,
                            REHAB_TR_NOOP("rehab::storage",
                                          "The database file %1 is read-only; RehabMotion needs "
                                          "to write to it (check its permissions, or copy it). "
                                          "It was not changed."),
                            path);
            }
        }
    } else if (settings.databaseName.isEmpty()) {
        return fail(ErrorCode::InvalidInput,
                    REHAB_TR_NOOP("rehab::storage", "No PostgreSQL database name was given."));
    }

    Result<std::unique_ptr<Database>> opened = [&]() -> Result<std::unique_ptr<Database>> {
        auto impl = std::make_unique<Impl>(settings);
        const SqlConnection& connection = impl->context.connection;
        if (Result<void> r = impl->context.connection.open(); !r)
            return tl::unexpected(r.error());

        // Identify before changing anything: a refused file must stay exactly as it was, and even
        // PRAGMA journal_mode would rewrite its header.
        Result<detail::SchemaIdentity> identity = detail::identify(connection);
        if (!identity)
            return tl::unexpected(identity.error());
        if (Result<void> r = detail::checkIdentity(*identity, connection.where()); !r)
            return tl::unexpected(r.error());

        if (connection.isSqlite() && identity->isEmpty() &&
            !QFile::setPermissions(settings.filePath, kOwnerOnly)) {
            return fail(ErrorCode::Io,
                        REHAB_TR_NOOP("rehab::storage",
                                      "Could not restrict the permissions of the new database "
                                      "file %1."),
                        settings.filePath);
        }
        if (identity->version < schema::kCurrentVersion) {
            // A database with data gets a backup first; PostgreSQL's backups are the server's
            // business (pg_dump), and its migration is one transaction that either happens or not.
            if (connection.isSqlite() && identity->version > 0) {
                Result<QString> backup = writeBackup(connection, identity->version);
                if (!backup)
                    return tl::unexpected(backup.error());
                impl->backupFilePath = *backup;
            }
            if (Result<void> r = detail::migrate(connection); !r)
                return tl::unexpected(r.error());
        }
        if (Result<void> r = detail::configure(connection); !r)
            return tl::unexpected(r.error());
        impl->schemaVersion = schema::kCurrentVersion;
        Result<std::vector<std::int64_t>> recovered =
            detail::recoverInterruptedSessions(connection, impl->context.clinician);
        if (!recovered)
            return tl::unexpected(recovered.error());
        impl->recovered = std::move(*recovered);
        return std::unique_ptr<Database>(new Database(std::move(impl)));
    }();

    if (!opened && createdHere)
        QFile::remove(settings.filePath);
    return opened;
}

const ConnectionSettings& Database::settings() const {
    return m_impl->context.connection.settings();
}

QString Database::filePath() const {
    return m_impl->context.connection.where();
}

int Database::schemaVersion() const {
    return m_impl->schemaVersion;
}

QString Database::backupFilePath() const {
    return m_impl->backupFilePath;
}

const std::vector<std::int64_t>& Database::recoveredSessionIds() const {
    return m_impl->recovered;
}

void Database::setClinician(const QString& clinician) {
    m_impl->context.clinician = clinician;
}

QString Database::clinician() const {
    return m_impl->context.clinician;
}

PatientRepository& Database::patients() {
    return m_impl->patients;
}

SessionRepository& Database::sessions() {
    return m_impl->sessions;
}

CalibrationRepository& Database::calibrations() {
    return m_impl->calibrations;
}

RecordingRepository& Database::recordings() {
    return m_impl->recordings;
}

SessionQueries& Database::queries() {
    return m_impl->queries;
}

AuditLog& Database::audit() {
    return m_impl->audit;
}

Result<QString> Database::integrityCheck() {
    if (!m_impl->context.connection.isSqlite())
        return u"ok"_s;
    Result<QSqlQuery> query = m_impl->context.connection.run(u"check the database's integrity"_s,
                                                             u"PRAGMA integrity_check"_s);
    if (!query)
        return tl::unexpected(query.error());
    QStringList lines;
    while (query->next())
        lines << query->value(0).toString();
    return lines.join(u'\n');
}

} // namespace rehab::storage
