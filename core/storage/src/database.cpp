// The workstation database on SQLite through QtSql: opening and identifying the file, migrating its
// schema, and storing patients and their sessions. One QtSql connection per Database instance; like
// every QtSql connection it must be used from the thread that opened it (the storage thread).
#include "rehab/storage/database.h"

#include "rehab/motion/units.h"
#include "schema.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QVariant>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <optional>
#include <unordered_map>
#include <utility>

using namespace Qt::StringLiterals;

namespace rehab::storage {

namespace {

constexpr double kMinHeightM = 0.5;
constexpr double kMaxHeightM = 2.5;

// Other connections (a second window, the command-line tool) may hold the write lock briefly;
// waiting this long turns a momentary clash into a short delay instead of an error.
constexpr int kBusyTimeoutMs = 5000;

constexpr std::array<SessionKind, 4> kAllSessionKinds = {
    SessionKind::Baseline, SessionKind::PreTreatment, SessionKind::PostTreatment,
    SessionKind::FollowUp};

// QtSql connections are looked up by name in a process-wide registry; each Database gets its own.
std::atomic<int> nextConnectionNumber{0};

tl::unexpected<Error> failWith(const QString& message) {
    return fail(message.toStdString());
}

// QtSql binds a null QString as SQL NULL, which the NOT NULL text columns refuse; an empty text is
// what "nothing entered" means for them.
QString nonNull(const QString& text) {
    return text.isNull() ? u""_s : text;
}

// std::int64_t is long here, which QtSql would bind as text; qlonglong binds as an SQLite integer.
QVariant sqlInteger(std::int64_t value) {
    return QVariant(static_cast<qlonglong>(value));
}

QString angleName(motion::AngleChannel channel) {
    const std::string_view name = motion::angleChannelInfo(channel).name;
    return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

std::optional<motion::AngleChannel> angleFromName(const QString& name) {
    for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
        if (name == QString::fromUtf8(info.name.data(), static_cast<qsizetype>(info.name.size())))
            return info.channel;
    }
    return std::nullopt;
}

bool isKnownChannel(motion::AngleChannel channel) {
    return motion::index(channel) < motion::kAngleChannelCount;
}

// Time stamps are stored as ISO 8601 UTC with milliseconds so that they sort correctly as text.
QString utcText(const QDateTime& time) {
    return time.toUTC().toString(Qt::ISODateWithMs);
}

QDateTime utcFromText(const QString& text) {
    return QDateTime::fromString(text, Qt::ISODateWithMs).toUTC();
}

/// The first 16 bytes of every SQLite 3 database file, terminating NUL included.
constexpr char kSqliteMagic[] = "SQLite format 3";
static_assert(sizeof(kSqliteMagic) == 16);

// Reads the file's first bytes ourselves rather than letting SQLite try: a file that is not SQLite
// is refused without SQLite ever opening (and possibly creating journals beside) it.
Result<void> checkIsSqliteFile(const QString& filePath) {
    QFile file(filePath);
    if (!file.open(QIODevice::ReadOnly))
        return failWith(u"Could not read %1: %2"_s.arg(filePath, file.errorString()));
    if (file.size() == 0)
        return {}; // SQLite treats an empty file as an empty database; so do we.
    const QByteArray head = file.read(sizeof(kSqliteMagic));
    if (head != QByteArray(kSqliteMagic, sizeof(kSqliteMagic))) {
        return failWith(
            u"%1 is not a RehabMotion database (it is not an SQLite file). The file was "
            u"not changed."_s.arg(filePath));
    }
    return {};
}

/// One named QtSql connection to one file; words SQL failures for a user (what we were doing, the
/// file, SQLite's own text).
class Connection {
public:
    explicit Connection(QString filePath)
        : m_filePath(std::move(filePath))
        , m_name(u"rehab-storage-%1"_s.arg(nextConnectionNumber.fetch_add(1))) {}

    ~Connection() {
        if (!m_added)
            return;
        {
            QSqlDatabase db = database();
            db.close();
        } // the last handle must be gone before the connection is removed
        QSqlDatabase::removeDatabase(m_name);
    }

    Connection(const Connection&) = delete;
    Connection& operator=(const Connection&) = delete;

    const QString& filePath() const { return m_filePath; }

    Result<void> open() {
        QSqlDatabase db = QSqlDatabase::addDatabase(u"QSQLITE"_s, m_name);
        m_added = true;
        db.setDatabaseName(m_filePath);
        db.setConnectOptions(u"QSQLITE_BUSY_TIMEOUT=%1"_s.arg(kBusyTimeoutMs));
        if (!db.open()) {
            return failWith(
                u"Could not open the database %1: %2"_s.arg(m_filePath, db.lastError().text()));
        }
        return {};
    }

    /// Prepares `sql`, binds `values` to its placeholders in order and runs it. Values only ever
    /// reach SQLite as bound parameters.
    Result<QSqlQuery> run(const QString& what, const QString& sql,
                          const QVariantList& values = {}) const {
        QSqlQuery query(database());
        query.setForwardOnly(true);
        if (!query.prepare(sql))
            return failWith(failure(what, query.lastError()));
        for (const QVariant& value : values)
            query.addBindValue(value);
        if (!query.exec())
            return failWith(failure(what, query.lastError()));
        return query;
    }

    /// The single value of a one-row query such as a PRAGMA.
    Result<QVariant> value(const QString& what, const QString& sql,
                           const QVariantList& values = {}) const {
        Result<QSqlQuery> query = run(what, sql, values);
        if (!query)
            return tl::unexpected(query.error());
        if (!query->next())
            return QVariant();
        return query->value(0);
    }

    QString failure(const QString& what, const QSqlError& error) const {
        return u"Could not %1 in the database %2: %3"_s.arg(what, m_filePath, error.text());
    }

private:
    QSqlDatabase database() const { return QSqlDatabase::database(m_name, false); }

    QString m_filePath;
    QString m_name;
    bool m_added = false;
};

/// A transaction that rolls back unless committed, so that every early error return leaves the
/// file as it was.
class Transaction {
public:
    explicit Transaction(const Connection& connection)
        : m_connection(connection) {}
    ~Transaction() {
        if (m_open)
            (void)m_connection.run(u"undo an unfinished change"_s, u"ROLLBACK"_s);
    }
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;

    /// Writers take the write lock up front (BEGIN IMMEDIATE) so that a check followed by an insert
    /// (e.g. of a unique clinic id) cannot interleave with another writer; readers get one
    /// snapshot.
    Result<void> begin(bool forWriting) {
        Result<QSqlQuery> begun = m_connection.run(u"start a transaction"_s,
                                                   forWriting ? u"BEGIN IMMEDIATE"_s : u"BEGIN"_s);
        if (!begun)
            return tl::unexpected(begun.error());
        m_open = true;
        return {};
    }

    Result<void> commit() {
        Result<QSqlQuery> committed = m_connection.run(u"save the change"_s, u"COMMIT"_s);
        if (!committed)
            return tl::unexpected(committed.error());
        m_open = false;
        return {};
    }

private:
    const Connection& m_connection;
    bool m_open = false;
};

/// What the file says about itself, read without writing anything.
struct FileIdentity {
    std::int64_t applicationId = 0;
    std::int64_t userVersion = 0;
    std::int64_t objectCount = 0; ///< tables, indexes, ... in sqlite_schema

    bool isEmpty() const { return applicationId == 0 && userVersion == 0 && objectCount == 0; }
    bool isOurs() const { return applicationId == schema::kApplicationId; }
};

Result<FileIdentity> identify(const Connection& connection) {
    const QString what = u"read the file header"_s;
    FileIdentity identity;
    Result<QVariant> applicationId = connection.value(what, u"PRAGMA application_id"_s);
    if (!applicationId)
        return tl::unexpected(applicationId.error());
    Result<QVariant> userVersion = connection.value(what, u"PRAGMA user_version"_s);
    if (!userVersion)
        return tl::unexpected(userVersion.error());
    Result<QVariant> objectCount = connection.value(what, u"SELECT count(*) FROM sqlite_master"_s);
    if (!objectCount)
        return tl::unexpected(objectCount.error());
    identity.applicationId = applicationId->toLongLong();
    identity.userVersion = userVersion->toLongLong();
    identity.objectCount = objectCount->toLongLong();
    return identity;
}

/// Refuses a file this program must not touch; the messages say what to do.
Result<void> checkIdentity(const FileIdentity& identity, const QString& filePath) {
    if (!identity.isOurs() && !identity.isEmpty()) {
        return failWith(u"%1 is not a RehabMotion database (it is an SQLite database of another "
                        u"program). The file was not changed."_s.arg(filePath));
    }
    if (identity.userVersion > schema::kCurrentVersion) {
        return failWith(u"This database was written by a newer version of RehabMotion (schema %1); "
                        u"this version understands up to %2. Update RehabMotion to open it."_s
                            .arg(identity.userVersion)
                            .arg(schema::kCurrentVersion));
    }
    if (identity.userVersion < 0) {
        return failWith(u"%1 has an invalid schema version (%2); it may be damaged. The file was "
                        u"not changed."_s.arg(filePath)
                            .arg(identity.userVersion));
    }
    return {};
}

/// Brings the file up to the current schema in one transaction: either every step and the new
/// version are stored, or nothing is.
Result<void> migrate(const Connection& connection) {
    // Off while tables may be rebuilt, as SQLite recommends; it cannot change inside a transaction.
    if (Result<QSqlQuery> r =
            connection.run(u"prepare the schema update"_s, u"PRAGMA foreign_keys = OFF"_s);
        !r)
        return tl::unexpected(r.error());

    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return r;
    // Read again under the write lock: another process may have created or updated the schema since
    // the first look.
    Result<FileIdentity> identity = identify(connection);
    if (!identity)
        return tl::unexpected(identity.error());
    if (Result<void> r = checkIdentity(*identity, connection.filePath()); !r)
        return r;

    const QString what = u"update the database schema"_s;
    const std::span<const schema::MigrationStep> steps = schema::migrationSteps();
    for (auto version = identity->userVersion; version < schema::kCurrentVersion; ++version) {
        for (const std::string_view statement :
             steps[static_cast<std::size_t>(version)].statements) {
            const QString sql =
                QString::fromUtf8(statement.data(), static_cast<qsizetype>(statement.size()));
            if (Result<QSqlQuery> r = connection.run(what, sql); !r)
                return tl::unexpected(r.error());
        }
    }
    Result<QSqlQuery> orphans = connection.run(what, u"PRAGMA foreign_key_check"_s);
    if (!orphans)
        return tl::unexpected(orphans.error());
    if (orphans->next()) {
        return failWith(u"Could not update the database schema of %1: rows refer to missing rows "
                        u"in table %2."_s.arg(connection.filePath(), orphans->value(0).toString()));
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
    return transaction.commit();
}

/// Connection settings applied on every open of one of our files.
Result<void> configure(const Connection& connection) {
    const QString what = u"configure the connection"_s;
    // Write-ahead logging lets the UI read while the storage thread writes; NORMAL sync is safe
    // with WAL (a power cut may lose the last commit but never corrupts the file).
    if (Result<QSqlQuery> r = connection.run(what, u"PRAGMA journal_mode = WAL"_s); !r)
        return tl::unexpected(r.error());
    if (Result<QSqlQuery> r = connection.run(what, u"PRAGMA synchronous = NORMAL"_s); !r)
        return tl::unexpected(r.error());
    if (Result<QSqlQuery> r = connection.run(what, u"PRAGMA foreign_keys = ON"_s); !r)
        return tl::unexpected(r.error());
    // The cascades that delete a patient's sessions rely on it; a SQLite built without foreign keys
    // ignores the PRAGMA silently.
    Result<QVariant> foreignKeys = connection.value(what, u"PRAGMA foreign_keys"_s);
    if (!foreignKeys)
        return tl::unexpected(foreignKeys.error());
    if (foreignKeys->toInt() != 1) {
        return failWith(u"Could not open %1: the SQLite library in use does not enforce foreign "
                        u"keys."_s.arg(connection.filePath()));
    }
    return {};
}

PatientRecord patientFromRow(const QSqlQuery& query) {
    PatientRecord patient;
    patient.id = query.value(0).toLongLong();
    patient.clinicId = query.value(1).toString();
    patient.displayName = query.value(2).toString();
    if (!query.value(3).isNull())
        patient.dateOfBirth = QDate::fromString(query.value(3).toString(), Qt::ISODate);
    patient.heightM = query.value(4).toDouble();
    patient.notes = query.value(5).toString();
    return patient;
}

Result<bool> patientExists(const Connection& connection, std::int64_t id) {
    Result<QVariant> found = connection.value(
        u"look up the patient"_s, u"SELECT 1 FROM patients WHERE id = ?"_s, {sqlInteger(id)});
    if (!found)
        return tl::unexpected(found.error());
    return found->isValid();
}

Result<void> validateSession(const SessionRecord& session) {
    if (!session.startedAtUtc.isValid())
        return failWith(u"The session's start time is required."_s);
    if (utcText(session.startedAtUtc).isEmpty())
        return failWith(u"The session's start time is out of range."_s);
    if (!std::isfinite(session.durationS) || session.durationS < 0.0)
        return failWith(u"The session's duration must be zero or more seconds."_s);
    if (sessionKindKey(session.kind).isEmpty())
        return failWith(u"The session's kind is unknown."_s);

    std::array<bool, motion::kAngleChannelCount> seen{};
    for (const motion::RangeSummary& range : session.ranges) {
        if (!isKnownChannel(range.channel))
            return failWith(u"The session contains a range of an unknown angle channel."_s);
        const QString name = angleName(range.channel);
        if (seen[motion::index(range.channel)])
            return failWith(u"The session lists the angle %1 twice."_s.arg(name));
        seen[motion::index(range.channel)] = true;
        const bool countsValid = range.sampleCount >= 0 && range.outOfRangeCount >= 0 &&
                                 range.outOfRangeCount <= range.sampleCount;
        const bool limitsValid =
            range.sampleCount == 0 || (std::isfinite(range.minRad) && std::isfinite(range.maxRad) &&
                                       range.minRad <= range.maxRad);
        if (!countsValid || !limitsValid)
            return failWith(u"The range of the angle %1 is not valid."_s.arg(name));
    }
    return {};
}

} // namespace

QString sessionKindKey(SessionKind kind) {
    switch (kind) {
    case SessionKind::Baseline:
        return u"baseline"_s;
    case SessionKind::PreTreatment:
        return u"pre-treatment"_s;
    case SessionKind::PostTreatment:
        return u"post-treatment"_s;
    case SessionKind::FollowUp:
        return u"follow-up"_s;
    }
    return {};
}

bool sessionKindFromKey(const QString& key, SessionKind& kind) {
    for (const SessionKind candidate : kAllSessionKinds) {
        if (sessionKindKey(candidate) == key) {
            kind = candidate;
            return true;
        }
    }
    return false;
}

struct Database::Impl {
    explicit Impl(QString filePath)
        : connection(std::move(filePath)) {}
    Connection connection;
    int schemaVersion = 0;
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
    if (filePath.trimmed().isEmpty())
        return failWith(u"No database file was given."_s);
    if (!QSqlDatabase::isDriverAvailable(u"QSQLITE"_s)) {
        return failWith(u"Could not open %1: the SQLite driver of Qt is not installed (Debian "
                        u"package libqt6sql6-sqlite)."_s.arg(filePath));
    }

    const QFileInfo info(filePath);
    const QString path = info.absoluteFilePath();
    if (info.isDir())
        return failWith(u"%1 is a folder, not a database file."_s.arg(path));

    // A file we create ourselves is removed again if it cannot be set up, so that a failed first
    // start leaves no empty file behind.
    bool createdHere = false;
    if (!info.exists()) {
        const QString folder = info.absolutePath();
        if (!QDir().mkpath(folder))
            return failWith(u"Could not create the folder %1 for the database."_s.arg(folder));
        // Patient data: readable by its owner only, from the first byte on. SQLite gives its -wal
        // and -shm files the permissions of the database file.
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly | QIODevice::NewOnly,
                       QFileDevice::ReadOwner | QFileDevice::WriteOwner)) {
            return failWith(
                u"Could not create the database file %1: %2"_s.arg(path, file.errorString()));
        }
        file.close();
        createdHere = true;
    } else if (Result<void> r = checkIsSqliteFile(path); !r) {
        return tl::unexpected(r.error());
    }

    Result<std::unique_ptr<Database>> opened = [&]() -> Result<std::unique_ptr<Database>> {
        auto impl = std::make_unique<Impl>(path);
        const Connection& connection = impl->connection;
        if (Result<void> r = impl->connection.open(); !r)
            return tl::unexpected(r.error());

        // Identify before changing anything: a refused file must stay exactly as it was, and even
        // PRAGMA journal_mode would rewrite its header.
        Result<FileIdentity> identity = identify(connection);
        if (!identity)
            return tl::unexpected(identity.error());
        if (Result<void> r = checkIdentity(*identity, path); !r)
            return tl::unexpected(r.error());

        // Foreign keys are still off here, as migrations need them (see migrate()).
        if (identity->isEmpty() &&
            !QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner)) {
            return failWith(
                u"Could not restrict the permissions of the new database file %1."_s.arg(path));
        }
        if (identity->userVersion < schema::kCurrentVersion) {
            if (Result<void> r = migrate(connection); !r)
                return tl::unexpected(r.error());
        }
        if (Result<void> r = configure(connection); !r)
            return tl::unexpected(r.error());
        impl->schemaVersion = schema::kCurrentVersion;
        return std::unique_ptr<Database>(new Database(std::move(impl)));
    }();

    if (!opened && createdHere)
        QFile::remove(path);
    return opened;
}

QString Database::filePath() const {
    return m_impl->connection.filePath();
}

int Database::schemaVersion() const {
    return m_impl->schemaVersion;
}

Result<std::int64_t> Database::addPatient(const PatientRecord& patient) {
    // Leading and trailing blanks are typing accidents; they must not make "P-17 " a new patient.
    const QString clinicId = patient.clinicId.trimmed();
    const QString displayName = patient.displayName.trimmed();
    if (clinicId.isEmpty())
        return failWith(u"Clinic ID is required."_s);
    if (displayName.isEmpty())
        return failWith(u"Name is required."_s);
    if (!(patient.heightM >= kMinHeightM && patient.heightM <= kMaxHeightM))
        return failWith(u"Height must be between 0.5 and 2.5 m."_s);
    if (patient.dateOfBirth.isValid() && patient.dateOfBirth > QDate::currentDate())
        return failWith(u"Date of birth cannot be in the future."_s);

    const Connection& connection = m_impl->connection;
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return tl::unexpected(r.error());

    Result<QVariant> existing = connection.value(
        u"look up the clinic ID"_s, u"SELECT id FROM patients WHERE clinic_id = ?"_s, {clinicId});
    if (!existing)
        return tl::unexpected(existing.error());
    if (existing->isValid())
        return failWith(u"A patient with clinic ID %1 already exists."_s.arg(clinicId));

    const QVariant dateOfBirth = patient.dateOfBirth.isValid()
                                     ? QVariant(patient.dateOfBirth.toString(Qt::ISODate))
                                     : QVariant();
    Result<QSqlQuery> inserted = connection.run(
        u"store the patient"_s,
        u"INSERT INTO patients (clinic_id, display_name, date_of_birth, height_m, notes, "
        u"created_at_utc) VALUES (?, ?, ?, ?, ?, ?)"_s,
        {clinicId, displayName, dateOfBirth, patient.heightM, nonNull(patient.notes),
         utcText(QDateTime::currentDateTimeUtc())});
    if (!inserted)
        return tl::unexpected(inserted.error());
    const std::int64_t id = inserted->lastInsertId().toLongLong();
    if (Result<void> r = transaction.commit(); !r)
        return tl::unexpected(r.error());
    return id;
}

Result<std::vector<PatientRecord>> Database::patients() const {
    Result<QSqlQuery> query = m_impl->connection.run(
        u"read the patients"_s,
        u"SELECT id, clinic_id, display_name, date_of_birth, height_m, notes "
        u"FROM patients ORDER BY id"_s);
    if (!query)
        return tl::unexpected(query.error());
    std::vector<PatientRecord> result;
    while (query->next())
        result.push_back(patientFromRow(*query));
    return result;
}

Result<PatientRecord> Database::patient(std::int64_t id) const {
    Result<QSqlQuery> query = m_impl->connection.run(
        u"read the patient"_s,
        u"SELECT id, clinic_id, display_name, date_of_birth, height_m, notes "
        u"FROM patients WHERE id = ?"_s,
        {sqlInteger(id)});
    if (!query)
        return tl::unexpected(query.error());
    if (!query->next())
        return failWith(u"There is no patient with the id %1."_s.arg(id));
    return patientFromRow(*query);
}

Result<std::int64_t> Database::addSession(const SessionRecord& session) {
    if (Result<void> r = validateSession(session); !r)
        return tl::unexpected(r.error());

    const Connection& connection = m_impl->connection;
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return tl::unexpected(r.error());

    Result<bool> exists = patientExists(connection, session.patientId);
    if (!exists)
        return tl::unexpected(exists.error());
    if (!*exists) {
        return failWith(u"There is no patient with the id %1; the session was not stored."_s.arg(
            session.patientId));
    }

    Result<QSqlQuery> inserted = connection.run(
        u"store the session"_s,
        u"INSERT INTO sessions (patient_id, started_at_utc, duration_s, kind, exercise, "
        u"source_description, simulated) VALUES (?, ?, ?, ?, ?, ?, ?)"_s,
        {sqlInteger(session.patientId), utcText(session.startedAtUtc), session.durationS,
         sessionKindKey(session.kind), nonNull(session.exercise),
         nonNull(session.sourceDescription), session.simulated ? 1 : 0});
    if (!inserted)
        return tl::unexpected(inserted.error());
    const std::int64_t sessionId = inserted->lastInsertId().toLongLong();

    for (const motion::RangeSummary& range : session.ranges) {
        // No samples, no extremes: NULL says so, where 0 would read as a measured neutral angle.
        const bool measured = range.sampleCount > 0;
        Result<QSqlQuery> stored = connection.run(
            u"store the range of %1"_s.arg(angleName(range.channel)),
            u"INSERT INTO range_summaries (session_id, angle, sample_count, min_deg, max_deg, "
            u"out_of_range_count) VALUES (?, ?, ?, ?, ?, ?)"_s,
            {sqlInteger(sessionId), angleName(range.channel), sqlInteger(range.sampleCount),
             measured ? QVariant(motion::radToDeg(range.minRad)) : QVariant(),
             measured ? QVariant(motion::radToDeg(range.maxRad)) : QVariant(),
             sqlInteger(range.outOfRangeCount)});
        if (!stored)
            return tl::unexpected(stored.error());
    }
    if (Result<void> r = transaction.commit(); !r)
        return tl::unexpected(r.error());
    return sessionId;
}

Result<std::vector<SessionRecord>> Database::sessionsOfPatient(std::int64_t patientId) const {
    const Connection& connection = m_impl->connection;
    // One snapshot for both queries, so a session written in between cannot lose its ranges.
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(false); !r)
        return tl::unexpected(r.error());

    Result<bool> exists = patientExists(connection, patientId);
    if (!exists)
        return tl::unexpected(exists.error());
    if (!*exists)
        return failWith(u"There is no patient with the id %1."_s.arg(patientId));

    std::vector<SessionRecord> sessions;
    std::unordered_map<std::int64_t, std::size_t> indexOfSession;
    {
        Result<QSqlQuery> query = connection.run(
            u"read the sessions"_s,
            u"SELECT id, started_at_utc, duration_s, kind, exercise, source_description, "
            u"simulated FROM sessions WHERE patient_id = ? ORDER BY started_at_utc DESC, id DESC"_s,
            {sqlInteger(patientId)});
        if (!query)
            return tl::unexpected(query.error());
        while (query->next()) {
            SessionRecord session;
            session.id = query->value(0).toLongLong();
            session.patientId = patientId;
            session.startedAtUtc = utcFromText(query->value(1).toString());
            session.durationS = query->value(2).toDouble();
            const QString kindKey = query->value(3).toString();
            if (!sessionKindFromKey(kindKey, session.kind)) {
                return failWith(u"Session %1 in the database %2 has the unknown kind \"%3\"."_s.arg(
                    QString::number(session.id), connection.filePath(), kindKey));
            }
            session.exercise = query->value(4).toString();
            session.sourceDescription = query->value(5).toString();
            session.simulated = query->value(6).toInt() != 0;
            indexOfSession.emplace(session.id, sessions.size());
            sessions.push_back(std::move(session));
        }
    }
    {
        Result<QSqlQuery> query = connection.run(
            u"read the ranges of motion"_s,
            u"SELECT r.session_id, r.angle, r.sample_count, r.min_deg, r.max_deg, "
            u"r.out_of_range_count FROM range_summaries r JOIN sessions s ON s.id = r.session_id "
            u"WHERE s.patient_id = ?"_s,
            {sqlInteger(patientId)});
        if (!query)
            return tl::unexpected(query.error());
        while (query->next()) {
            const auto session = indexOfSession.find(query->value(0).toLongLong());
            // A channel a later version added means nothing to this one; the rest is still useful.
            const std::optional<motion::AngleChannel> channel =
                angleFromName(query->value(1).toString());
            if (session == indexOfSession.end() || !channel)
                continue;
            motion::RangeSummary range;
            range.channel = *channel;
            range.sampleCount = query->value(2).toLongLong();
            range.minRad = motion::degToRad(query->value(3).toDouble());
            range.maxRad = motion::degToRad(query->value(4).toDouble());
            range.outOfRangeCount = query->value(5).toLongLong();
            sessions[session->second].ranges.push_back(range);
        }
    }
    for (SessionRecord& session : sessions) {
        std::sort(session.ranges.begin(), session.ranges.end(),
                  [](const motion::RangeSummary& a, const motion::RangeSummary& b) {
                      return motion::index(a.channel) < motion::index(b.channel);
                  });
    }
    if (Result<void> r = transaction.commit(); !r)
        return tl::unexpected(r.error());
    return sessions;
}

} // namespace rehab::storage
