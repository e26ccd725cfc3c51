// The workstation database through QtSql on SQLite or PostgreSQL: opening and identifying it,
// migrating its schema (after a backup), and the repository of patients, sessions, recordings,
// calibrations and the audit log. One QtSql connection per Database instance; like every QtSql
// connection it must be used from the thread that opened it.
#include "rehab/storage/database.h"

#include "audit_chain.h"
#include "calibration_json.h"
#include "chunk_codec.h"
#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/units.h"
#include "schema.h"
#include "session_store.h"
#include "sql_connection.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QVariant>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <unordered_map>
#include <utility>

using namespace Qt::StringLiterals;

namespace rehab::storage {

using detail::failWith;
using detail::nonNull;
using detail::SqlConnection;
using detail::sqlInteger;
using detail::Transaction;

namespace {

constexpr double kMinHeightM = 0.5;
constexpr double kMaxHeightM = 2.5;
// From a premature newborn to the heaviest patients a clinic's scales weigh.
constexpr double kMinWeightKg = 2.0;
constexpr double kMaxWeightKg = 400.0;
constexpr int kEarliestBirthYear = 1900;
// Search words beyond this many add nothing but cost.
constexpr qsizetype kMaxSearchWords = 8;

constexpr std::array<SessionKind, 4> kAllSessionKinds = {
    SessionKind::Baseline, SessionKind::PreTreatment, SessionKind::PostTreatment,
    SessionKind::FollowUp};
constexpr std::array<SessionStatus, 3> kAllStatuses = {
    SessionStatus::Recording, SessionStatus::Complete, SessionStatus::Interrupted};
constexpr std::array<Sex, 4> kAllSexes = {Sex::Unknown, Sex::Female, Sex::Male, Sex::Diverse};
constexpr std::array<AffectedSide, 5> kAllSides = {AffectedSide::Unknown, AffectedSide::Left,
                                                   AffectedSide::Right, AffectedSide::Both,
                                                   AffectedSide::None};

template <typename Enum, std::size_t N>
bool enumFromKey(const std::array<Enum, N>& all, QString (*keyOf)(Enum), const QString& key,
                 Enum& out) {
    for (const Enum candidate : all) {
        if (keyOf(candidate) == key) {
            out = candidate;
            return true;
        }
    }
    return false;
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
            return failWith(u"Could not create the backup %1 before updating the database: %2. "
                            u"The database was not changed."_s.arg(path, file.errorString()));
        }
    }
    if (Result<QSqlQuery> r = connection.run(u"write a backup before the schema update"_s,
                                             u"VACUUM INTO ?"_s, {path});
        !r) {
        QFile::remove(path);
        return tl::unexpected(r.error());
    }
    if (!QFile::setPermissions(path, kOwnerOnly))
        return failWith(u"Could not restrict the permissions of the backup %1."_s.arg(path));
    return path;
}

/// After a deletion, nothing of the deleted rows may stay readable in the files (issue 18,
/// docs/data-model.md "Deleting a patient"): secure_delete (set on every connection) has zeroed the
/// cells and freed pages as they were written to the WAL; the full-text index still holds the
/// words in its old segments until they are merged ('optimize'); the WAL still holds the frames
/// written before the deletion until a checkpoint copies the file's pages back and truncates it;
/// VACUUM then rewrites the file without free pages; and the migration backups beside the file
/// hold every patient as of their migration, so they go too.
Result<void> wipeDeletedContent(const SqlConnection& connection) {
    const QString what = u"wipe the deleted patient from the database file"_s;
    for (const QString& statement :
         {u"INSERT INTO patients_fts (patients_fts) VALUES ('optimize')"_s,
          u"PRAGMA wal_checkpoint(TRUNCATE)"_s, u"VACUUM"_s,
          u"PRAGMA wal_checkpoint(TRUNCATE)"_s}) {
        Result<QSqlQuery> r = connection.run(what, statement);
        if (!r)
            return tl::unexpected(r.error());
        // A checkpoint that another connection's reader blocked says so in its first column
        // instead of failing: the WAL would keep the old frames.
        if (statement.startsWith(u"PRAGMA wal_checkpoint"_s) && r->next() &&
            r->value(0).toInt() != 0)
            return failWith(u"another program is reading the database; close it and delete "
                            u"again"_s);
    }
    const QFileInfo file(connection.settings().filePath);
    QDir folder = file.absoluteDir();
    const QStringList backups =
        folder.entryList({file.fileName() + u".schema*-backup-*"_s}, QDir::Files | QDir::Hidden);
    for (const QString& backup : backups) {
        if (!folder.remove(backup))
            return failWith(
                u"the migration backup %1 could not be removed"_s.arg(folder.filePath(backup)));
    }
    return {};
}

// The column list every patient query reads, in the order patientFromRow() expects.
const QString kPatientColumns =
    u"p.id, p.clinic_id, p.display_name, p.date_of_birth, p.height_m, p.notes, p.sex, "
    u"p.weight_kg, p.affected_side, p.diagnosis"_s;

PatientRecord patientFromRow(const QSqlQuery& query) {
    PatientRecord patient;
    patient.id = query.value(0).toLongLong();
    patient.clinicId = query.value(1).toString();
    patient.displayName = query.value(2).toString();
    if (!query.value(3).isNull())
        patient.dateOfBirth = QDate::fromString(query.value(3).toString(), Qt::ISODate);
    patient.heightM = query.value(4).toDouble();
    patient.notes = query.value(5).toString();
    (void)sexFromKey(query.value(6).toString(), patient.sex);
    if (!query.value(7).isNull())
        patient.weightKg = query.value(7).toDouble();
    (void)affectedSideFromKey(query.value(8).toString(), patient.affectedSide);
    patient.diagnosis = query.value(9).toString();
    return patient;
}

Result<void> validatePatient(const PatientRecord& patient) {
    const std::vector<PatientProblem> problems = patientProblems(patient);
    if (!problems.empty())
        return failWith(problems.front().message);
    return {};
}

QVariantList patientValues(const PatientRecord& patient) {
    return {patient.clinicId.trimmed(),
            patient.displayName.trimmed(),
            patient.dateOfBirth.isValid() ? QVariant(patient.dateOfBirth.toString(Qt::ISODate))
                                          : QVariant(),
            patient.heightM,
            nonNull(patient.notes),
            sexKey(patient.sex),
            detail::optionalReal(patient.weightKg),
            affectedSideKey(patient.affectedSide),
            nonNull(patient.diagnosis)};
}

AngleSummary summaryFromRow(const QSqlQuery& query, int first) {
    AngleSummary s;
    s.channel = query.value(first).toString();
    s.sampleCount = query.value(first + 1).toLongLong();
    if (!query.value(first + 2).isNull())
        s.minDeg = query.value(first + 2).toDouble();
    if (!query.value(first + 3).isNull())
        s.maxDeg = query.value(first + 3).toDouble();
    s.outOfRangeCount = query.value(first + 4).toLongLong();
    if (!query.value(first + 5).isNull())
        s.shareOfNormalRange = query.value(first + 5).toDouble();
    if (!query.value(first + 6).isNull())
        s.outOfRangeS = query.value(first + 6).toDouble();
    return s;
}

const QString kSummaryColumns =
    u"r.angle, r.sample_count, r.min_deg, r.max_deg, r.out_of_range_count, "
    u"r.share_of_normal_range, r.out_of_range_s"_s;

/// The words of a search text: letters and digits only, lower case, so that they can be neither
/// FTS5 nor tsquery syntax.
QStringList searchWords(const QString& text) {
    static const QRegularExpression separators(u"[^\\p{L}\\p{N}]+"_s);
    QStringList words = text.toLower().split(separators, Qt::SkipEmptyParts);
    if (words.size() > kMaxSearchWords)
        words.resize(kMaxSearchWords);
    return words;
}

} // namespace

std::vector<PatientProblem> patientProblems(const PatientRecord& patient) {
    std::vector<PatientProblem> problems;
    const auto refuse = [&](PatientField field, const QString& message) {
        problems.push_back({field, message});
    };
    if (patient.clinicId.trimmed().isEmpty())
        refuse(PatientField::ClinicId, u"Clinic ID is required."_s);
    if (patient.displayName.trimmed().isEmpty())
        refuse(PatientField::DisplayName, u"Name is required."_s);
    if (patient.dateOfBirth.isValid() && patient.dateOfBirth > QDate::currentDate())
        refuse(PatientField::DateOfBirth, u"Date of birth cannot be in the future."_s);
    if (patient.dateOfBirth.isValid() && patient.dateOfBirth.year() < kEarliestBirthYear)
        refuse(PatientField::DateOfBirth, u"Date of birth cannot be before 1900."_s);
    if (!(patient.heightM >= kMinHeightM && patient.heightM <= kMaxHeightM))
        refuse(PatientField::Height, u"Height must be between 0.5 and 2.5 m."_s);
    if (patient.weightKg &&
        !(*patient.weightKg >= kMinWeightKg && *patient.weightKg <= kMaxWeightKg))
        refuse(PatientField::Weight, u"Weight must be between 2 and 400 kg."_s);
    if (sexKey(patient.sex).isEmpty())
        refuse(PatientField::Sex, u"Sex is not one of the known values."_s);
    if (affectedSideKey(patient.affectedSide).isEmpty())
        refuse(PatientField::AffectedSide, u"Affected side is not one of the known values."_s);
    return problems;
}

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
    return enumFromKey(kAllSessionKinds, &sessionKindKey, key, kind);
}

QString sessionStatusKey(SessionStatus status) {
    switch (status) {
    case SessionStatus::Recording:
        return u"recording"_s;
    case SessionStatus::Complete:
        return u"complete"_s;
    case SessionStatus::Interrupted:
        return u"interrupted"_s;
    }
    return {};
}

bool sessionStatusFromKey(const QString& key, SessionStatus& status) {
    return enumFromKey(kAllStatuses, &sessionStatusKey, key, status);
}

QString sexKey(Sex sex) {
    switch (sex) {
    case Sex::Unknown:
        return u"unknown"_s;
    case Sex::Female:
        return u"female"_s;
    case Sex::Male:
        return u"male"_s;
    case Sex::Diverse:
        return u"diverse"_s;
    }
    return {};
}

bool sexFromKey(const QString& key, Sex& sex) {
    return enumFromKey(kAllSexes, &sexKey, key, sex);
}

QString affectedSideKey(AffectedSide side) {
    switch (side) {
    case AffectedSide::Unknown:
        return u"unknown"_s;
    case AffectedSide::Left:
        return u"left"_s;
    case AffectedSide::Right:
        return u"right"_s;
    case AffectedSide::Both:
        return u"both"_s;
    case AffectedSide::None:
        return u"none"_s;
    }
    return {};
}

bool affectedSideFromKey(const QString& key, AffectedSide& side) {
    return enumFromKey(kAllSides, &affectedSideKey, key, side);
}

/// "3 patients (ids 1, 4, 9)" for the audit log: internal numbers only, never names.
static QString patientIdList(const std::vector<PatientRecord>& patients) {
    constexpr std::size_t kMaxListed = 50;
    QStringList ids;
    for (std::size_t i = 0; i < patients.size() && i < kMaxListed; ++i)
        ids << QString::number(patients[i].id);
    if (patients.size() > kMaxListed)
        ids << u"..."_s;
    return u"%1 patients (ids %2)"_s.arg(patients.size()).arg(ids.join(u", "_s));
}

struct Database::Impl {
    explicit Impl(ConnectionSettings settings)
        : connection(std::move(settings))
        , clinician(qEnvironmentVariable("USER")) {}

    Result<void> audit(const QString& action, std::optional<std::int64_t> patientId,
                       const QString& detailText) const {
        return detail::writeAudit(connection, clinician, action, patientId, detailText);
    }

    Result<std::vector<SessionRecord>> loadSessions(const QString& where,
                                                    const QVariantList& values) const;
    Result<std::int64_t> patientOfSession(std::int64_t sessionId) const;

    SqlConnection connection;
    QString clinician;
    int schemaVersion = 0;
    QString backupFilePath;
    std::vector<std::int64_t> recovered;
};

Result<std::int64_t> Database::Impl::patientOfSession(std::int64_t sessionId) const {
    Result<QVariant> patientId = connection.value(u"look up the session"_s,
                                                  u"SELECT patient_id FROM sessions WHERE id = ?"_s,
                                                  {sqlInteger(sessionId)});
    if (!patientId)
        return tl::unexpected(patientId.error());
    if (!patientId->isValid())
        return failWith(u"There is no session with the id %1."_s.arg(sessionId));
    return patientId->toLongLong();
}

Result<std::vector<SessionRecord>> Database::Impl::loadSessions(const QString& where,
                                                                const QVariantList& values) const {
    // One snapshot for all queries, so a session written in between cannot lose its parts.
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(false); !r)
        return tl::unexpected(r.error());

    std::vector<SessionRecord> sessions;
    std::unordered_map<std::int64_t, std::size_t> indexOfSession;
    {
        Result<QSqlQuery> query = connection.run(
            u"read the sessions"_s,
            u"SELECT s.id, s.patient_id, s.started_at_utc, s.duration_s, s.kind, s.exercise, "
            u"s.source_description, s.simulated, s.clinician, s.notes, s.status, "
            u"s.sample_rate_hz, res.status, res.estimator_version, res.estimator, "
            u"res.frame_count, res.message, res.processed_at_utc FROM sessions s "
            u"LEFT JOIN session_results res ON res.session_id = s.id WHERE "_s +
                where + u" ORDER BY s.started_at_utc DESC, s.id DESC"_s,
            values);
        if (!query)
            return tl::unexpected(query.error());
        while (query->next()) {
            SessionRecord session;
            session.id = query->value(0).toLongLong();
            session.patientId = query->value(1).toLongLong();
            session.startedAtUtc = detail::utcFromText(query->value(2).toString());
            session.durationS = query->value(3).toDouble();
            const QString kindKey = query->value(4).toString();
            if (!sessionKindFromKey(kindKey, session.kind)) {
                return failWith(u"Session %1 in the database %2 has the unknown kind \"%3\"."_s.arg(
                    QString::number(session.id), connection.where(), kindKey));
            }
            session.exercise = query->value(5).toString();
            session.sourceDescription = query->value(6).toString();
            session.simulated = query->value(7).toInt() != 0;
            session.clinician = query->value(8).toString();
            session.notes = query->value(9).toString();
            const QString statusKey = query->value(10).toString();
            if (!sessionStatusFromKey(statusKey, session.status)) {
                return failWith(
                    u"Session %1 in the database %2 has the unknown status \"%3\"."_s.arg(
                        QString::number(session.id), connection.where(), statusKey));
            }
            session.sampleRateHz = query->value(11).toDouble();
            if (!query->value(12).isNull()) {
                StoredResultInfo result;
                result.status = query->value(12).toString() == u"failed"_s
                                    ? StoredResultStatus::Failed
                                    : StoredResultStatus::Stored;
                result.estimatorVersion = query->value(13).toInt();
                result.estimator = query->value(14).toString();
                result.frameCount = query->value(15).toLongLong();
                result.message = query->value(16).toString();
                result.processedAtUtc = detail::utcFromText(query->value(17).toString());
                session.result = std::move(result);
            }
            indexOfSession.emplace(session.id, sessions.size());
            sessions.push_back(std::move(session));
        }
    }
    if (sessions.empty()) {
        (void)transaction.commit();
        return sessions;
    }
    {
        Result<QSqlQuery> query = connection.run(
            u"read the ranges of motion"_s,
            u"SELECT r.session_id, "_s + kSummaryColumns +
                u" FROM range_summaries r JOIN sessions s ON s.id = r.session_id WHERE "_s + where,
            values);
        if (!query)
            return tl::unexpected(query.error());
        while (query->next()) {
            const auto session = indexOfSession.find(query->value(0).toLongLong());
            if (session == indexOfSession.end())
                continue;
            SessionRecord& record = sessions[session->second];
            const AngleSummary summary = summaryFromRow(*query, 1);
            record.summaries.push_back(summary);
            // A channel a later version added means nothing to the enum; it stays in summaries.
            const std::optional<motion::AngleChannel> channel =
                detail::angleFromName(summary.channel);
            if (!channel)
                continue;
            motion::RangeSummary range;
            range.channel = *channel;
            range.sampleCount = summary.sampleCount;
            range.minRad = motion::degToRad(summary.minDeg.value_or(0.0));
            range.maxRad = motion::degToRad(summary.maxDeg.value_or(0.0));
            range.outOfRangeCount = summary.outOfRangeCount;
            record.ranges.push_back(range);
        }
    }
    {
        Result<QSqlQuery> query = connection.run(
            u"read the node setup"_s,
            u"SELECT n.session_id, n.node_id, n.node_key, n.segment, n.calibration_id, "
            u"n.posture_qw, n.posture_qx, n.posture_qy, n.posture_qz FROM session_nodes n "
            u"JOIN sessions s ON s.id = n.session_id WHERE "_s +
                where + u" ORDER BY n.node_id"_s,
            values);
        if (!query)
            return tl::unexpected(query.error());
        while (query->next()) {
            const auto session = indexOfSession.find(query->value(0).toLongLong());
            if (session == indexOfSession.end())
                continue;
            SessionNode node;
            node.nodeId = static_cast<motion::NodeId>(query->value(1).toInt());
            node.nodeKey = query->value(2).toString();
            node.segment = query->value(3).toString();
            if (!query->value(4).isNull())
                node.calibrationId = query->value(4).toLongLong();
            if (!query->value(5).isNull()) {
                node.qSegmentFromSensor =
                    std::array<double, 4>{query->value(5).toDouble(), query->value(6).toDouble(),
                                          query->value(7).toDouble(), query->value(8).toDouble()};
            }
            sessions[session->second].nodes.push_back(std::move(node));
        }
    }
    for (SessionRecord& session : sessions) {
        std::sort(session.ranges.begin(), session.ranges.end(),
                  [](const motion::RangeSummary& a, const motion::RangeSummary& b) {
                      return motion::index(a.channel) < motion::index(b.channel);
                  });
        std::sort(
            session.summaries.begin(), session.summaries.end(),
            [](const AngleSummary& a, const AngleSummary& b) { return a.channel < b.channel; });
    }
    if (Result<void> r = transaction.commit(); !r)
        return tl::unexpected(r.error());
    return sessions;
}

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
            return failWith(u"No database file was given."_s);
        const QFileInfo info(settings.filePath);
        settings.filePath = info.absoluteFilePath();
        const QString& path = settings.filePath;
        if (info.isDir())
            return failWith(u"%1 is a folder, not a database file."_s.arg(path));
        // A file we create ourselves is removed again if it cannot be set up, so that a failed
        // first start leaves no empty file behind.
        if (!info.exists()) {
            const QString folder = info.absolutePath();
            if (!QDir().mkpath(folder))
                return failWith(u"Could not create the folder %1 for the database."_s.arg(folder));
            // Patient data: readable by its owner only, from the first byte on. SQLite gives its
            // -wal and -shm files the permissions of the database file.
            QFile file(path);
            if (!file.open(QIODevice::WriteOnly | QIODevice::NewOnly, kOwnerOnly)) {
                return failWith(
                    u"Could not create the database file %1: %2"_s.arg(path, file.errorString()));
            }
            file.close();
            createdHere = true;
        } else {
            if (Result<void> r = checkIsSqliteFile(path); !r)
                return tl::unexpected(r.error());
            if (!info.isWritable()) {
                return failWith(u"The database file %1 is read-only; RehabMotion needs to write "
                                u"to it (check its permissions, or copy it). It was not "
                                u"changed."_s.arg(path));
            }
        }
    } else if (settings.databaseName.isEmpty()) {
        return failWith(u"No PostgreSQL database name was given."_s);
    }

    Result<std::unique_ptr<Database>> opened = [&]() -> Result<std::unique_ptr<Database>> {
        auto impl = std::make_unique<Impl>(settings);
        const SqlConnection& connection = impl->connection;
        if (Result<void> r = impl->connection.open(); !r)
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
            return failWith(
                u"Could not restrict the permissions of the new database file %1."_s.arg(
                    settings.filePath));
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
            detail::recoverInterruptedSessions(connection, impl->clinician);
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
    return m_impl->connection.settings();
}

QString Database::filePath() const {
    return m_impl->connection.where();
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
    m_impl->clinician = clinician;
}

QString Database::clinician() const {
    return m_impl->clinician;
}

Result<std::int64_t> Database::addPatient(const PatientRecord& patient) {
    if (Result<void> r = validatePatient(patient); !r)
        return tl::unexpected(r.error());
    // Leading and trailing blanks are typing accidents; they must not make "P-17 " a new patient.
    const QString clinicId = patient.clinicId.trimmed();
    const SqlConnection& connection = m_impl->connection;
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return tl::unexpected(r.error());

    Result<QVariant> existing = connection.value(
        u"look up the clinic ID"_s, u"SELECT id FROM patients WHERE clinic_id = ?"_s, {clinicId});
    if (!existing)
        return tl::unexpected(existing.error());
    if (existing->isValid())
        return failWith(u"A patient with clinic ID %1 already exists."_s.arg(clinicId));

    QVariantList values = patientValues(patient);
    values.append(detail::utcText(QDateTime::currentDateTimeUtc()));
    Result<std::int64_t> id = connection.insertReturningId(
        u"store the patient"_s,
        u"INSERT INTO patients (clinic_id, display_name, date_of_birth, height_m, notes, sex, "
        u"weight_kg, affected_side, diagnosis, created_at_utc) "
        u"VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"_s,
        values);
    if (!id)
        return tl::unexpected(id.error());
    if (Result<void> r = m_impl->audit(u"create"_s, *id, u"patient created"_s); !r)
        return tl::unexpected(r.error());
    if (Result<void> r = transaction.commit(); !r)
        return tl::unexpected(r.error());
    return *id;
}

Result<void> Database::updatePatient(const PatientRecord& patient) {
    if (Result<void> r = validatePatient(patient); !r)
        return r;
    const QString clinicId = patient.clinicId.trimmed();
    const SqlConnection& connection = m_impl->connection;
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return r;
    Result<QVariant> existing = connection.value(
        u"look up the clinic ID"_s, u"SELECT id FROM patients WHERE clinic_id = ? AND id <> ?"_s,
        {clinicId, sqlInteger(patient.id)});
    if (!existing)
        return tl::unexpected(existing.error());
    if (existing->isValid())
        return failWith(u"A patient with clinic ID %1 already exists."_s.arg(clinicId));
    QVariantList values = patientValues(patient);
    values.append(sqlInteger(patient.id));
    Result<QSqlQuery> updated = connection.run(
        u"update the patient"_s,
        u"UPDATE patients SET clinic_id = ?, display_name = ?, date_of_birth = ?, height_m = ?, "
        u"notes = ?, sex = ?, weight_kg = ?, affected_side = ?, diagnosis = ? WHERE id = ?"_s,
        values);
    if (!updated)
        return tl::unexpected(updated.error());
    if (updated->numRowsAffected() != 1)
        return failWith(u"There is no patient with the id %1."_s.arg(patient.id));
    if (Result<void> r = m_impl->audit(u"update"_s, patient.id, u"patient record changed"_s); !r)
        return r;
    return transaction.commit();
}

Result<std::vector<PatientRecord>> Database::patients() {
    Result<QSqlQuery> query =
        m_impl->connection.run(u"read the patients"_s, u"SELECT "_s + kPatientColumns +
                                                           u" FROM patients p ORDER BY p.id"_s);
    if (!query)
        return tl::unexpected(query.error());
    std::vector<PatientRecord> result;
    while (query->next())
        result.push_back(patientFromRow(*query));
    query->finish();
    // The list shows names: a read of patient records like any other.
    if (Result<void> r = m_impl->audit(u"view"_s, std::nullopt,
                                       u"list of patients: %1"_s.arg(patientIdList(result)));
        !r)
        return tl::unexpected(r.error());
    return result;
}

std::optional<std::int64_t> Database::findPatientId(const QString& clinicId) {
    Result<QVariant> id = m_impl->connection.value(u"look up the clinic ID"_s,
                                                   u"SELECT id FROM patients WHERE clinic_id = ?"_s,
                                                   {clinicId.trimmed()});
    if (!id || !id->isValid())
        return std::nullopt;
    return id->toLongLong();
}

Result<PatientRecord> Database::patient(std::int64_t id) {
    Result<QSqlQuery> query = m_impl->connection.run(
        u"read the patient"_s,
        u"SELECT "_s + kPatientColumns + u" FROM patients p WHERE p.id = ?"_s, {sqlInteger(id)});
    if (!query)
        return tl::unexpected(query.error());
    if (!query->next())
        return failWith(u"There is no patient with the id %1."_s.arg(id));
    PatientRecord record = patientFromRow(*query);
    query->finish();
    if (Result<void> r = m_impl->audit(u"view"_s, id, u"patient record"_s); !r)
        return tl::unexpected(r.error());
    return record;
}

Result<std::vector<PatientRecord>> Database::searchPatients(const QString& text) {
    const QStringList words = searchWords(text);
    std::vector<PatientRecord> result;
    if (words.isEmpty())
        return result;
    const SqlConnection& connection = m_impl->connection;
    Result<QSqlQuery> query = [&] {
        if (connection.isSqlite()) {
            // Each word as an FTS5 prefix query ("word"*); words are letters and digits only.
            QStringList terms;
            for (const QString& word : words)
                terms << u"\"%1\"*"_s.arg(word);
            return connection.run(u"search the patients"_s,
                                  u"SELECT "_s + kPatientColumns +
                                      u" FROM patients_fts f JOIN patients p ON p.id = f.rowid "
                                      u"WHERE patients_fts MATCH ? ORDER BY f.rank, p.id"_s,
                                  {terms.join(u' ')});
        }
        QStringList terms;
        for (const QString& word : words)
            terms << word + u":*"_s;
        // The expression of the index patients_text_search (schema.cpp).
        const QString document =
            u"to_tsvector('simple', regexp_replace(p.clinic_id || ' ' || p.display_name || ' ' || "
            u"p.diagnosis || ' ' || p.notes, '[[:punct:][:space:]]+', ' ', 'g'))"_s;
        return connection.run(u"search the patients"_s,
                              u"SELECT "_s + kPatientColumns + u" FROM patients p WHERE "_s +
                                  document + u" @@ to_tsquery('simple', ?) ORDER BY ts_rank("_s +
                                  document + u", to_tsquery('simple', ?)) DESC, p.id"_s,
                              {terms.join(u" & "_s), terms.join(u" & "_s)});
    }();
    if (!query)
        return tl::unexpected(query.error());
    while (query->next())
        result.push_back(patientFromRow(*query));
    query->finish();
    // Not the words searched for: they may be a name, and the entry outlives the patient.
    if (Result<void> r = m_impl->audit(
            u"search"_s, std::nullopt,
            u"search for %1 words found: %2"_s.arg(words.size()).arg(patientIdList(result)));
        !r)
        return tl::unexpected(r.error());
    return result;
}

Result<DeletionPreview> Database::deletionPreview(std::int64_t patientId) {
    const SqlConnection& connection = m_impl->connection;
    Result<QSqlQuery> patientRow = connection.run(
        u"read the patient"_s, u"SELECT clinic_id, display_name FROM patients WHERE id = ?"_s,
        {sqlInteger(patientId)});
    if (!patientRow)
        return tl::unexpected(patientRow.error());
    if (!patientRow->next())
        return failWith(u"There is no patient with the id %1."_s.arg(patientId));
    DeletionPreview preview;
    preview.patientId = patientId;
    preview.clinicId = patientRow->value(0).toString();
    preview.displayName = patientRow->value(1).toString();
    patientRow->finish();
    Result<QSqlQuery> counts = connection.run(
        u"count the patient's data"_s,
        u"SELECT (SELECT count(*) FROM sessions WHERE patient_id = ?), "
        u"(SELECT count(*) FROM sample_chunks c JOIN sessions s ON s.id = c.session_id "
        u" WHERE s.patient_id = ?), "
        u"(SELECT coalesce(sum(c.sample_count), 0) FROM sample_chunks c JOIN sessions s "
        u" ON s.id = c.session_id WHERE s.patient_id = ?), "
        u"(SELECT count(*) FROM angle_chunks c JOIN sessions s ON s.id = c.session_id "
        u" WHERE s.patient_id = ?), "
        u"(SELECT count(*) FROM markers m JOIN sessions s ON s.id = m.session_id "
        u" WHERE s.patient_id = ?)"_s,
        {sqlInteger(patientId), sqlInteger(patientId), sqlInteger(patientId), sqlInteger(patientId),
         sqlInteger(patientId)});
    if (!counts)
        return tl::unexpected(counts.error());
    if (counts->next()) {
        preview.sessionCount = counts->value(0).toLongLong();
        preview.sampleChunkCount = counts->value(1).toLongLong();
        preview.sampleCount = counts->value(2).toLongLong();
        preview.angleChunkCount = counts->value(3).toLongLong();
        preview.markerCount = counts->value(4).toLongLong();
    }
    return preview;
}

Result<DeletionPreview> Database::deletePatient(std::int64_t patientId) {
    const SqlConnection& connection = m_impl->connection;
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return tl::unexpected(r.error());
    Result<DeletionPreview> preview = deletionPreview(patientId);
    if (!preview)
        return preview;
    if (Result<void> r =
            m_impl->audit(u"delete"_s, patientId,
                          u"patient deleted with %1 sessions, %2 raw samples, %3 markers"_s
                              .arg(preview->sessionCount)
                              .arg(preview->sampleCount)
                              .arg(preview->markerCount));
        !r)
        return tl::unexpected(r.error());
    // Foreign keys cascade to sessions, their setup, chunks, gaps, markers and summaries.
    if (Result<QSqlQuery> r =
            connection.run(u"delete the patient"_s, u"DELETE FROM patients WHERE id = ?"_s,
                           {sqlInteger(patientId)});
        !r)
        return tl::unexpected(r.error());
    // The audit log keeps what was done, when and by whom, and the patient's internal number; the
    // clinic id was never in its entries (schema 6), only joined while the patient exists.
    if (Result<void> r = transaction.commit(); !r)
        return tl::unexpected(r.error());
    if (connection.isSqlite()) {
        if (Result<void> r = wipeDeletedContent(connection); !r) {
            return failWith(u"The patient %1 was deleted, but the database file could not be "
                            u"wiped of what the deletion freed: %2"_s.arg(
                                preview->clinicId, QString::fromStdString(r.error().message)));
        }
    }
    return preview;
}

Result<std::int64_t> Database::addSession(const SessionRecord& session) {
    if (Result<void> r = detail::validateSession(session); !r)
        return tl::unexpected(r.error());
    const SqlConnection& connection = m_impl->connection;
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return tl::unexpected(r.error());
    Result<std::int64_t> id =
        detail::insertSession(connection, session, SessionStatus::Complete, QString());
    if (!id)
        return id;
    if (Result<void> r =
            detail::insertSummaries(connection, *id, session.ranges, session.sampleRateHz);
        !r)
        return tl::unexpected(r.error());
    if (Result<void> r =
            m_impl->audit(u"create"_s, session.patientId, u"session %1 stored"_s.arg(*id));
        !r)
        return tl::unexpected(r.error());
    if (Result<void> r = transaction.commit(); !r)
        return tl::unexpected(r.error());
    return id;
}

Result<void> Database::updateSessionDetails(std::int64_t sessionId, SessionKind kind,
                                            const QString& exercise, const QString& notes) {
    Result<std::int64_t> patientId = m_impl->patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    const SqlConnection& connection = m_impl->connection;
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return r;
    Result<QSqlQuery> updated =
        connection.run(u"correct the session"_s,
                       u"UPDATE sessions SET kind = ?, exercise = ?, notes = ? WHERE id = ?"_s,
                       {sessionKindKey(kind), detail::nonNull(exercise.trimmed()),
                        detail::nonNull(notes), sqlInteger(sessionId)});
    if (!updated)
        return tl::unexpected(updated.error());
    if (Result<void> r =
            m_impl->audit(u"update"_s, *patientId,
                          u"session %1 corrected: kind %2, exercise, notes"_s.arg(sessionId).arg(
                              sessionKindKey(kind)));
        !r)
        return r;
    return transaction.commit();
}

Result<void> Database::deleteSession(std::int64_t sessionId) {
    Result<std::int64_t> patientId = m_impl->patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    const SqlConnection& connection = m_impl->connection;
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return r;
    Result<QVariant> status =
        connection.value(u"look up the session"_s, u"SELECT status FROM sessions WHERE id = ?"_s,
                         {sqlInteger(sessionId)});
    if (!status)
        return tl::unexpected(status.error());
    if (status->toString() == u"recording"_s)
        return failWith(
            u"Session %1 is being recorded; stop the recording before deleting it."_s.arg(
                sessionId));
    Result<QVariant> samples = connection.value(
        u"count the session's samples"_s,
        u"SELECT coalesce(sum(sample_count), 0) FROM sample_chunks WHERE session_id = ?"_s,
        {sqlInteger(sessionId)});
    if (!samples)
        return tl::unexpected(samples.error());
    if (Result<void> r = m_impl->audit(
            u"delete"_s, *patientId,
            u"session %1 deleted with %2 raw samples"_s.arg(sessionId).arg(samples->toLongLong()));
        !r)
        return r;
    // Foreign keys cascade to the session's setup, chunks, gaps, markers and summaries.
    if (Result<QSqlQuery> r =
            connection.run(u"delete the session"_s, u"DELETE FROM sessions WHERE id = ?"_s,
                           {sqlInteger(sessionId)});
        !r)
        return tl::unexpected(r.error());
    return transaction.commit();
}

Result<std::vector<SessionRecord>> Database::sessionsOfPatient(std::int64_t patientId) {
    Result<QVariant> exists =
        m_impl->connection.value(u"look up the patient"_s, u"SELECT 1 FROM patients WHERE id = ?"_s,
                                 {sqlInteger(patientId)});
    if (!exists)
        return tl::unexpected(exists.error());
    if (!exists->isValid())
        return failWith(u"There is no patient with the id %1."_s.arg(patientId));
    Result<std::vector<SessionRecord>> sessions =
        m_impl->loadSessions(u"s.patient_id = ?"_s, {sqlInteger(patientId)});
    if (!sessions)
        return sessions;
    if (Result<void> r = m_impl->audit(u"view"_s, patientId, u"list of sessions"_s); !r)
        return tl::unexpected(r.error());
    return sessions;
}

Result<SessionRecord> Database::session(std::int64_t sessionId) {
    Result<std::vector<SessionRecord>> sessions =
        m_impl->loadSessions(u"s.id = ?"_s, {sqlInteger(sessionId)});
    if (!sessions)
        return tl::unexpected(sessions.error());
    if (sessions->empty())
        return failWith(u"There is no session with the id %1."_s.arg(sessionId));
    if (Result<void> r =
            m_impl->audit(u"view"_s, sessions->front().patientId, u"session %1"_s.arg(sessionId));
        !r)
        return tl::unexpected(r.error());
    return std::move(sessions->front());
}

Result<std::int64_t> Database::addNodeCalibration(const motion::SensorCalibration& calibration) {
    const QString nodeKey = QString::fromStdString(calibration.nodeKey).trimmed();
    if (nodeKey.isEmpty())
        return failWith(u"A node calibration needs the node's key."_s);
    return m_impl->connection.insertReturningId(
        u"store the calibration of node %1"_s.arg(nodeKey),
        u"INSERT INTO node_calibrations (node_key, calibrated_at_unix_ms, stored_at_utc, data) "
        u"VALUES (?, ?, ?, ?)"_s,
        {nodeKey, sqlInteger(calibration.calibratedAtUnixMs),
         detail::utcText(QDateTime::currentDateTimeUtc()), detail::calibrationToJson(calibration)});
}

namespace {

Result<std::vector<StoredCalibration>> readCalibrations(const SqlConnection& connection,
                                                        const QString& where,
                                                        const QVariantList& values,
                                                        const QString& limit) {
    Result<QSqlQuery> query = connection.run(
        u"read node calibrations"_s,
        u"SELECT id, node_key, calibrated_at_unix_ms, stored_at_utc, data FROM node_calibrations "
        u"WHERE "_s +
            where + u" ORDER BY calibrated_at_unix_ms DESC, id DESC"_s + limit,
        values);
    if (!query)
        return tl::unexpected(query.error());
    std::vector<StoredCalibration> result;
    while (query->next()) {
        StoredCalibration stored;
        stored.id = query->value(0).toLongLong();
        stored.calibration.nodeKey = query->value(1).toString().toStdString();
        stored.calibration.calibratedAtUnixMs = query->value(2).toLongLong();
        stored.storedAtUtc = detail::utcFromText(query->value(3).toString());
        if (Result<void> r =
                detail::calibrationFromJson(query->value(4).toString(), stored.calibration);
            !r)
            return tl::unexpected(r.error());
        result.push_back(std::move(stored));
    }
    return result;
}

} // namespace

Result<std::optional<StoredCalibration>> Database::latestNodeCalibration(const QString& nodeKey) {
    Result<std::vector<StoredCalibration>> found =
        readCalibrations(m_impl->connection, u"node_key = ?"_s, {nodeKey.trimmed()}, u" LIMIT 1"_s);
    if (!found)
        return tl::unexpected(found.error());
    if (found->empty())
        return std::optional<StoredCalibration>();
    return std::optional<StoredCalibration>(std::move(found->front()));
}

Result<std::vector<StoredCalibration>> Database::nodeCalibrationHistory(const QString& nodeKey) {
    return readCalibrations(m_impl->connection, u"node_key = ?"_s, {nodeKey.trimmed()}, QString());
}

Result<StoredCalibration> Database::nodeCalibration(std::int64_t calibrationId) {
    Result<std::vector<StoredCalibration>> found =
        readCalibrations(m_impl->connection, u"id = ?"_s, {sqlInteger(calibrationId)}, QString());
    if (!found)
        return tl::unexpected(found.error());
    if (found->empty())
        return failWith(u"There is no node calibration with the id %1."_s.arg(calibrationId));
    return std::move(found->front());
}

Result<std::vector<motion::NodeSample>> Database::rawSamples(std::int64_t sessionId,
                                                             motion::NodeId nodeId) {
    Result<std::int64_t> patientId = m_impl->patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    Result<QSqlQuery> query = m_impl->connection.run(
        u"read the raw samples"_s,
        u"SELECT start_time_s, data FROM sample_chunks WHERE session_id = ? AND node_id = ? "
        u"ORDER BY chunk_index"_s,
        {sqlInteger(sessionId), sqlInteger(nodeId)});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<motion::NodeSample> samples;
    while (query->next()) {
        if (Result<void> r = detail::decodeSampleChunk(query->value(1).toByteArray(),
                                                       query->value(0).toDouble(), nodeId, samples);
            !r)
            return tl::unexpected(r.error());
    }
    query->finish();
    if (Result<void> r =
            m_impl->audit(u"view"_s, *patientId,
                          u"raw samples of node %1 in session %2"_s.arg(nodeId).arg(sessionId));
        !r)
        return tl::unexpected(r.error());
    return samples;
}

Result<std::vector<NodeRecordingInfo>> Database::recordingInfo(std::int64_t sessionId) {
    Result<QSqlQuery> query = m_impl->connection.run(
        u"read the recording's extent"_s,
        u"SELECT node_id, count(*), sum(sample_count), min(start_time_s), max(end_time_s) "
        u"FROM sample_chunks WHERE session_id = ? GROUP BY node_id ORDER BY node_id"_s,
        {sqlInteger(sessionId)});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<NodeRecordingInfo> result;
    while (query->next()) {
        NodeRecordingInfo info;
        info.nodeId = static_cast<motion::NodeId>(query->value(0).toInt());
        info.chunkCount = query->value(1).toLongLong();
        info.sampleCount = query->value(2).toLongLong();
        info.firstTimeS = query->value(3).toDouble();
        info.lastTimeS = query->value(4).toDouble();
        result.push_back(info);
    }
    return result;
}

Result<std::vector<RecordingGap>> Database::recordingGaps(std::int64_t sessionId) {
    Result<QSqlQuery> query = m_impl->connection.run(
        u"read the recording's gaps"_s,
        u"SELECT node_id, from_s, to_s FROM recording_gaps WHERE session_id = ? "
        u"ORDER BY node_id, from_s"_s,
        {sqlInteger(sessionId)});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<RecordingGap> result;
    while (query->next()) {
        result.push_back({static_cast<motion::NodeId>(query->value(0).toInt()),
                          query->value(1).toDouble(), query->value(2).toDouble()});
    }
    return result;
}

Result<std::vector<HeadingAnchorRecord>> Database::headingAnchors(std::int64_t sessionId) {
    Result<QSqlQuery> query = m_impl->connection.run(
        u"read the session's heading anchors"_s,
        u"SELECT node_id, time_s, qw, qx, qy, qz FROM session_heading_anchors "
        u"WHERE session_id = ? ORDER BY time_s, node_id"_s,
        {sqlInteger(sessionId)});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<HeadingAnchorRecord> result;
    while (query->next()) {
        HeadingAnchorRecord anchor;
        anchor.nodeId = static_cast<motion::NodeId>(query->value(0).toInt());
        anchor.timeS = query->value(1).toDouble();
        for (int i = 0; i < 4; ++i)
            anchor.qWorldFromSensor[static_cast<std::size_t>(i)] = query->value(2 + i).toDouble();
        result.push_back(anchor);
    }
    return result;
}

namespace {

/// One channel's stored angle series, radians (no audit entry: the callers write theirs).
Result<AngleSeries> readAngleSeries(const SqlConnection& connection, std::int64_t sessionId,
                                    const QString& channel) {
    Result<QSqlQuery> query = connection.run(
        u"read the joint angle"_s,
        u"SELECT start_time_s, data FROM angle_chunks WHERE session_id = ? AND channel = ? "
        u"ORDER BY chunk_index"_s,
        {sqlInteger(sessionId), channel});
    if (!query)
        return tl::unexpected(query.error());
    AngleSeries series;
    series.channel = channel;
    while (query->next()) {
        if (Result<void> r =
                detail::decodeAngleChunk(query->value(1).toByteArray(), query->value(0).toDouble(),
                                         series.timeS, series.valuesRad);
            !r)
            return tl::unexpected(r.error());
    }
    query->finish();
    for (double& value : series.valuesRad)
        value = motion::degToRad(value); // decoded in degrees, the file's unit
    return series;
}

} // namespace

Result<AngleSeries> Database::angleSeries(std::int64_t sessionId, const QString& channel) {
    Result<std::int64_t> patientId = m_impl->patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    Result<AngleSeries> series = readAngleSeries(m_impl->connection, sessionId, channel);
    if (!series)
        return series;
    if (Result<void> r = m_impl->audit(u"view"_s, *patientId,
                                       u"angle %1 of session %2"_s.arg(channel).arg(sessionId));
        !r)
        return tl::unexpected(r.error());
    return series;
}

Result<AngleSeries> Database::angleSeriesInWindow(std::int64_t sessionId, const QString& channel,
                                                  double fromS, double toS) {
    Result<AngleSeries> whole = angleSeries(sessionId, channel);
    if (!whole)
        return whole;
    AngleSeries part;
    part.channel = channel;
    for (std::size_t k = 0; k < whole->timeS.size() && k < whole->valuesRad.size(); ++k) {
        if (whole->timeS[k] >= fromS && whole->timeS[k] <= toS) {
            part.timeS.push_back(whole->timeS[k] - fromS);
            part.valuesRad.push_back(whole->valuesRad[k]);
        }
    }
    return part;
}

namespace {

/// Session time in one chunk of the stored result: ten times the live writer's second, since the
/// result is written once and read whole.
constexpr double kResultChunkDurationS = 10.0;

Result<void> replaceSessionResultRow(const SqlConnection& connection, std::int64_t sessionId,
                                     const QString& status, int estimatorVersion,
                                     const QString& estimator, std::int64_t frameCount,
                                     const QString& message) {
    if (Result<QSqlQuery> r = connection.run(u"replace the stored result"_s,
                                             u"DELETE FROM session_results WHERE session_id = ?"_s,
                                             {sqlInteger(sessionId)});
        !r)
        return tl::unexpected(r.error());
    if (Result<QSqlQuery> r = connection.run(
            u"record the stored result"_s,
            u"INSERT INTO session_results (session_id, status, estimator_version, estimator, "
            u"frame_count, message, processed_at_utc) VALUES (?, ?, ?, ?, ?, ?, ?)"_s,
            {sqlInteger(sessionId), status, sqlInteger(estimatorVersion),
             detail::nonNull(estimator), sqlInteger(frameCount), detail::nonNull(message),
             detail::utcText(QDateTime::currentDateTimeUtc())});
        !r)
        return tl::unexpected(r.error());
    return {};
}

Result<void> deleteDerivedAngles(const SqlConnection& connection, std::int64_t sessionId) {
    if (Result<QSqlQuery> r = connection.run(u"replace the joint angles"_s,
                                             u"DELETE FROM angle_chunks WHERE session_id = ?"_s,
                                             {sqlInteger(sessionId)});
        !r)
        return tl::unexpected(r.error());
    if (Result<QSqlQuery> r = connection.run(u"replace the summaries"_s,
                                             u"DELETE FROM range_summaries WHERE session_id = ?"_s,
                                             {sqlInteger(sessionId)});
        !r)
        return tl::unexpected(r.error());
    return {};
}

/// In one write transaction: removes the session's derived angles and summaries, lets `write` store
/// new ones, records the result row and the audit entry.
Result<void> replaceSessionResult(const SqlConnection& connection, const QString& clinician,
                                  std::int64_t patientId, std::int64_t sessionId,
                                  const QString& status, int estimatorVersion,
                                  const QString& estimator, std::int64_t frameCount,
                                  const QString& message, const QString& auditDetail,
                                  const std::function<Result<void>()>& write) {
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return r;
    if (Result<void> r = deleteDerivedAngles(connection, sessionId); !r)
        return r;
    if (Result<void> r = write(); !r)
        return r;
    if (Result<void> r = replaceSessionResultRow(connection, sessionId, status, estimatorVersion,
                                                 estimator, frameCount, message);
        !r)
        return r;
    if (Result<void> r =
            detail::writeAudit(connection, clinician, u"update"_s, patientId, auditDetail);
        !r)
        return r;
    return transaction.commit();
}

/// Stores the result's angle series in chunks of up to kResultChunkDurationS, every channel.
Result<void> insertResultAngles(const SqlConnection& connection, std::int64_t sessionId,
                                const ProcessedSessionResult& result) {
    std::vector<double> times;
    std::vector<double> valuesDeg;
    std::int64_t chunkIndex = 0;
    for (std::size_t begin = 0; begin < result.timesS.size();) {
        const double startS = result.timesS[begin];
        std::size_t end = begin + 1;
        while (end < result.timesS.size() && result.timesS[end] >= startS &&
               result.timesS[end] - startS <= kResultChunkDurationS)
            ++end;
        times.assign(result.timesS.begin() + static_cast<std::ptrdiff_t>(begin),
                     result.timesS.begin() + static_cast<std::ptrdiff_t>(end));
        for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
            const std::vector<double>& all = result.anglesRad[motion::index(info.channel)];
            valuesDeg.clear();
            for (std::size_t k = begin; k < end; ++k)
                valuesDeg.push_back(motion::radToDeg(all[k]));
            Result<QSqlQuery> stored = connection.run(
                u"store the joint angles"_s,
                u"INSERT INTO angle_chunks (session_id, channel, chunk_index, start_time_s, "
                u"end_time_s, sample_count, data) VALUES (?, ?, ?, ?, ?, ?, ?)"_s,
                {sqlInteger(sessionId), detail::angleName(info.channel), sqlInteger(chunkIndex),
                 startS, times.back(), sqlInteger(static_cast<std::int64_t>(times.size())),
                 detail::encodeAngleChunk(times, valuesDeg, startS)});
            if (!stored)
                return tl::unexpected(stored.error());
        }
        ++chunkIndex;
        begin = end;
    }
    return {};
}

} // namespace

Result<void> Database::storeSessionResult(std::int64_t sessionId,
                                          const ProcessedSessionResult& result) {
    for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
        if (result.anglesRad[motion::index(info.channel)].size() != result.timesS.size())
            return failWith(u"The result for session %1 has %2 frames but %3 values of %4."_s.arg(
                QString::number(sessionId), QString::number(result.timesS.size()),
                QString::number(result.anglesRad[motion::index(info.channel)].size()),
                detail::angleName(info.channel)));
    }
    if (result.timesS.empty())
        return failWith(u"The result for session %1 holds no frame."_s.arg(sessionId));
    Result<std::int64_t> patientId = m_impl->patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    Result<QVariant> rate = m_impl->connection.value(
        u"look up the session"_s, u"SELECT sample_rate_hz FROM sessions WHERE id = ?"_s,
        {sqlInteger(sessionId)});
    if (!rate)
        return tl::unexpected(rate.error());
    const SqlConnection& connection = m_impl->connection;
    return replaceSessionResult(
        connection, m_impl->clinician, *patientId, sessionId, u"stored"_s, result.estimatorVersion,
        result.estimator, static_cast<std::int64_t>(result.timesS.size()), QString(),
        u"stored result of session %1 (%2)"_s.arg(QString::number(sessionId), result.estimator),
        [&]() -> Result<void> {
            if (Result<void> r = insertResultAngles(connection, sessionId, result); !r)
                return r;
            return detail::insertSummaries(connection, sessionId, result.ranges, rate->toDouble());
        });
}

Result<void> Database::markSessionResultFailed(std::int64_t sessionId, int estimatorVersion,
                                               const QString& estimator, const QString& message) {
    Result<std::int64_t> patientId = m_impl->patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    return replaceSessionResult(
        m_impl->connection, m_impl->clinician, *patientId, sessionId, u"failed"_s, estimatorVersion,
        estimator, 0, message,
        u"processing session %1 failed: %2"_s.arg(QString::number(sessionId), message),
        [] { return Result<void>(); });
}

Result<std::vector<Marker>> Database::markers(std::int64_t sessionId) {
    Result<std::int64_t> patientId = m_impl->patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    Result<QSqlQuery> query = m_impl->connection.run(
        u"read the markers"_s,
        u"SELECT time_s, label FROM markers WHERE session_id = ? ORDER BY time_s, id"_s,
        {sqlInteger(sessionId)});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<Marker> result;
    while (query->next())
        result.push_back({query->value(0).toDouble(), query->value(1).toString()});
    query->finish();
    if (Result<void> r =
            m_impl->audit(u"view"_s, *patientId, u"markers of session %1"_s.arg(sessionId));
        !r)
        return tl::unexpected(r.error());
    return result;
}

namespace {

Result<std::vector<ProtocolStep>> readProtocol(const SqlConnection& connection,
                                               std::int64_t sessionId) {
    Result<QSqlQuery> query =
        connection.run(u"read the protocol"_s,
                       u"SELECT movement, start_s, end_s FROM session_protocol_steps "
                       u"WHERE session_id = ? ORDER BY step_index"_s,
                       {sqlInteger(sessionId)});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<ProtocolStep> steps;
    const auto optional = [&](int column) -> std::optional<double> {
        const QVariant v = query->value(column);
        return v.isNull() ? std::nullopt : std::optional<double>(v.toDouble());
    };
    while (query->next())
        steps.push_back({query->value(0).toString(), optional(1), optional(2)});
    return steps;
}

/// The range of `step`'s angle over its window with the accumulator every session summary uses
/// (motion::RangeAccumulator: non-finite samples skipped, out-of-range counted against the
/// default limits), as a stored summary would show it.
Result<AngleSummary> windowSummary(const SqlConnection& connection, std::int64_t sessionId,
                                   const QString& name, double fromS, double toS,
                                   double sampleRateHz) {
    AngleSummary summary;
    summary.channel = name;
    const std::optional<motion::AngleChannel> channel = detail::angleFromName(name);
    if (!channel)
        return summary;
    Result<AngleSeries> series = readAngleSeries(connection, sessionId, name);
    if (!series)
        return tl::unexpected(series.error());
    motion::RangeAccumulator accumulator;
    motion::AngleValues values;
    values.fill(std::nan(""));
    for (std::size_t k = 0; k < series->timeS.size() && k < series->valuesRad.size(); ++k) {
        if (series->timeS[k] < fromS || series->timeS[k] > toS)
            continue;
        values[motion::index(*channel)] = series->valuesRad[k];
        accumulator.add(values);
    }
    const motion::RangeSummary& range = accumulator.summary(*channel);
    summary.sampleCount = range.sampleCount;
    summary.outOfRangeCount = range.outOfRangeCount;
    if (range.sampleCount > 0) {
        summary.minDeg = motion::radToDeg(range.minRad);
        summary.maxDeg = motion::radToDeg(range.maxRad);
        if (const double share = range.shareOfNormalRange(); std::isfinite(share))
            summary.shareOfNormalRange = share;
        if (sampleRateHz > 0.0)
            summary.outOfRangeS = static_cast<double>(range.outOfRangeCount) / sampleRateHz;
    }
    return summary;
}

Result<AngleSummary> stepSummary(const SqlConnection& connection, std::int64_t sessionId,
                                 const ProtocolStep& step, double sampleRateHz) {
    if (!step.startS || !step.endS) {
        AngleSummary summary;
        summary.channel = step.movement;
        return summary;
    }
    return windowSummary(connection, sessionId, step.movement, *step.startS, *step.endS,
                         sampleRateHz);
}

Result<std::vector<ProtocolStepRange>> readStepRanges(const SqlConnection& connection,
                                                      std::int64_t sessionId, double sampleRateHz) {
    Result<std::vector<ProtocolStep>> steps = readProtocol(connection, sessionId);
    if (!steps)
        return tl::unexpected(steps.error());
    std::vector<ProtocolStepRange> ranges;
    for (std::size_t i = 0; i < steps->size(); ++i) {
        Result<AngleSummary> summary =
            stepSummary(connection, sessionId, (*steps)[i], sampleRateHz);
        if (!summary)
            return tl::unexpected(summary.error());
        ranges.push_back({static_cast<int>(i), (*steps)[i], std::move(*summary)});
    }
    return ranges;
}

AngleComparison comparisonRow(const QString& channel, const AngleSummary& before,
                              const AngleSummary& after) {
    AngleComparison row;
    row.channel = channel;
    row.before = before;
    row.after = after;
    if (before.sampleCount == 0 || after.sampleCount == 0)
        return row; // performed in one session only: no change to speak of
    row.rangeChangeDeg = after.rangeDeg() - before.rangeDeg();
    if (motion::isMovementRange(before.rangeDeg()))
        row.rangeChangePercent = 100.0 * row.rangeChangeDeg / before.rangeDeg();
    row.minChangeDeg = after.minDeg.value_or(0.0) - before.minDeg.value_or(0.0);
    row.maxChangeDeg = after.maxDeg.value_or(0.0) - before.maxDeg.value_or(0.0);
    return row;
}

/// The window a step's range was taken over; empty for a step not performed.
std::optional<StepWindow> windowOf(const ProtocolStepRange* step) {
    if (step == nullptr || !step->step.startS || !step->step.endS)
        return std::nullopt;
    return StepWindow{step->stepIndex, *step->step.startS, *step->step.endS};
}

/// One row per movement of either protocol, the before session's order first. A movement asked
/// for twice in one protocol is measured over its first step there.
Result<std::vector<AngleComparison>> compareByStep(const SqlConnection& connection,
                                                   const SessionRecord& before,
                                                   const SessionRecord& after) {
    Result<std::vector<ProtocolStepRange>> b =
        readStepRanges(connection, before.id, before.sampleRateHz);
    if (!b)
        return tl::unexpected(b.error());
    Result<std::vector<ProtocolStepRange>> a =
        readStepRanges(connection, after.id, after.sampleRateHz);
    if (!a)
        return tl::unexpected(a.error());
    const auto find = [](const std::vector<ProtocolStepRange>& steps, const QString& movement) {
        const auto it = std::find_if(steps.begin(), steps.end(),
                                     [&](const auto& s) { return s.step.movement == movement; });
        return it == steps.end() ? nullptr : &*it;
    };
    std::vector<AngleComparison> rows;
    QStringList seen;
    for (const auto* list : {&*b, &*a}) {
        for (const ProtocolStepRange& step : *list) {
            if (seen.contains(step.step.movement))
                continue;
            seen << step.step.movement;
            AngleSummary missing;
            missing.channel = step.step.movement;
            const ProtocolStepRange* inBefore = find(*b, step.step.movement);
            const ProtocolStepRange* inAfter = find(*a, step.step.movement);
            AngleComparison row =
                comparisonRow(step.step.movement, inBefore ? inBefore->summary : missing,
                              inAfter ? inAfter->summary : missing);
            row.beforeStep = windowOf(inBefore);
            row.afterStep = windowOf(inAfter);
            rows.push_back(std::move(row));
        }
    }
    return rows;
}

} // namespace

Result<SessionComparison> Database::compareSessions(std::int64_t beforeSessionId,
                                                    std::int64_t afterSessionId) {
    Result<std::vector<SessionRecord>> sessions = m_impl->loadSessions(
        u"s.id IN (?, ?)"_s, {sqlInteger(beforeSessionId), sqlInteger(afterSessionId)});
    if (!sessions)
        return tl::unexpected(sessions.error());
    const auto find = [&](std::int64_t id) -> const SessionRecord* {
        for (const SessionRecord& s : *sessions)
            if (s.id == id)
                return &s;
        return nullptr;
    };
    const SessionRecord* before = find(beforeSessionId);
    const SessionRecord* after = find(afterSessionId);
    if (before == nullptr || after == nullptr) {
        return failWith(u"There is no session with the id %1."_s.arg(
            before == nullptr ? beforeSessionId : afterSessionId));
    }
    if (before->patientId != after->patientId)
        return failWith(u"Sessions %1 and %2 belong to different patients; only a patient's own "
                        u"sessions are compared."_s.arg(beforeSessionId)
                            .arg(afterSessionId));
    SessionComparison comparison;
    comparison.beforeSessionId = beforeSessionId;
    comparison.afterSessionId = afterSessionId;
    Result<std::vector<ProtocolStep>> beforeProtocol =
        readProtocol(m_impl->connection, beforeSessionId);
    Result<std::vector<ProtocolStep>> afterProtocol =
        readProtocol(m_impl->connection, afterSessionId);
    if (!beforeProtocol)
        return tl::unexpected(beforeProtocol.error());
    if (!afterProtocol)
        return tl::unexpected(afterProtocol.error());
    if (!beforeProtocol->empty() && !afterProtocol->empty()) {
        Result<std::vector<AngleComparison>> rows =
            compareByStep(m_impl->connection, *before, *after);
        if (!rows)
            return tl::unexpected(rows.error());
        comparison.byProtocolStep = true;
        comparison.angles = std::move(*rows);
    } else {
        for (const AngleSummary& b : before->summaries) {
            const auto a =
                std::find_if(after->summaries.begin(), after->summaries.end(),
                             [&](const AngleSummary& s) { return s.channel == b.channel; });
            if (a == after->summaries.end() || b.sampleCount == 0 || a->sampleCount == 0)
                continue;
            comparison.angles.push_back(comparisonRow(b.channel, b, *a));
        }
    }
    if (Result<void> r = m_impl->audit(
            u"view"_s, before->patientId,
            u"comparison of sessions %1 and %2"_s.arg(beforeSessionId).arg(afterSessionId));
        !r)
        return tl::unexpected(r.error());
    return comparison;
}

Result<std::vector<TrendPoint>> Database::angleTrend(std::int64_t patientId,
                                                     const QString& channel) {
    Result<QSqlQuery> query = m_impl->connection.run(
        u"read the trend of %1"_s.arg(channel),
        u"SELECT s.id, s.started_at_utc, s.kind, "_s + kSummaryColumns +
            u" FROM sessions s JOIN range_summaries r ON r.session_id = s.id "
            u"WHERE s.patient_id = ? AND r.angle = ? AND r.sample_count > 0 "
            u"ORDER BY s.started_at_utc, s.id"_s,
        {sqlInteger(patientId), channel});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<TrendPoint> trend;
    while (query->next()) {
        TrendPoint point;
        point.sessionId = query->value(0).toLongLong();
        point.startedAtUtc = detail::utcFromText(query->value(1).toString());
        (void)sessionKindFromKey(query->value(2).toString(), point.kind);
        point.summary = summaryFromRow(*query, 3);
        trend.push_back(std::move(point));
    }
    query->finish();
    if (Result<void> r = m_impl->audit(u"view"_s, patientId, u"trend of %1"_s.arg(channel)); !r)
        return tl::unexpected(r.error());
    return trend;
}

Result<PatientExport> Database::exportPatient(std::int64_t patientId, ExportPrivacy privacy) {
    Result<QSqlQuery> query = m_impl->connection.run(u"read the patient"_s,
                                                     u"SELECT "_s + kPatientColumns +
                                                         u" FROM patients p WHERE p.id = ?"_s,
                                                     {sqlInteger(patientId)});
    if (!query)
        return tl::unexpected(query.error());
    if (!query->next())
        return failWith(u"There is no patient with the id %1."_s.arg(patientId));
    PatientExport result;
    result.privacy = privacy;
    result.patient = patientFromRow(*query);
    query->finish();
    Result<std::vector<SessionRecord>> sessions =
        m_impl->loadSessions(u"s.patient_id = ?"_s, {sqlInteger(patientId)});
    if (!sessions)
        return tl::unexpected(sessions.error());
    result.sessions = std::move(*sessions);
    if (privacy == ExportPrivacy::Pseudonymised) {
        // Free text may name the patient; only the clinic id and the measurements leave.
        result.patient.displayName.clear();
        result.patient.dateOfBirth = QDate();
        result.patient.diagnosis.clear();
        result.patient.notes.clear();
        for (SessionRecord& s : result.sessions)
            s.notes.clear();
    }
    if (Result<void> r =
            m_impl->audit(u"export"_s, patientId,
                          privacy == ExportPrivacy::Pseudonymised ? u"pseudonymised export"_s
                                                                  : u"identified export"_s);
        !r)
        return tl::unexpected(r.error());
    return result;
}

Result<std::vector<AuditEntry>> Database::auditLog(std::optional<std::int64_t> patientId) {
    // A patient created after an entry cannot be its subject: SQLite may give a deleted patient's
    // id to a new one, whose clinic id must not appear on the old entries.
    Result<QSqlQuery> query = m_impl->connection.run(
        u"read the audit log"_s,
        u"SELECT a.id, a.at_utc, a.clinician, a.action, a.patient_id, p.clinic_id, a.detail, "
        u"a.prev_hash, a.row_hash FROM audit_log a LEFT JOIN patients p "
        u"ON p.id = a.patient_id AND p.created_at_utc <= a.at_utc"_s +
            (patientId ? u" WHERE a.patient_id = ?"_s : QString()) + u" ORDER BY a.id DESC"_s,
        patientId ? QVariantList{sqlInteger(*patientId)} : QVariantList{});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<AuditEntry> entries;
    while (query->next()) {
        AuditEntry entry;
        entry.id = query->value(0).toLongLong();
        entry.atUtc = detail::utcFromText(query->value(1).toString());
        entry.clinician = query->value(2).toString();
        entry.action = query->value(3).toString();
        if (!query->value(4).isNull())
            entry.patientId = query->value(4).toLongLong();
        entry.patientClinicId = query->value(5).toString();
        entry.detail = query->value(6).toString();
        entry.prevHash = query->value(7).toString();
        entry.rowHash = query->value(8).toString();
        entries.push_back(std::move(entry));
    }
    return entries;
}

Result<void> Database::logAudit(const QString& action, std::optional<std::int64_t> patientId,
                                const QString& detailText) {
    static const QStringList kActions = {u"view"_s,   u"search"_s, u"export"_s, u"import"_s,
                                         u"delete"_s, u"create"_s, u"update"_s, u"recover"_s};
    if (!kActions.contains(action))
        return failWith(
            u"'%1' is not an audit action (one of %2)."_s.arg(action, kActions.join(u", "_s)));
    return m_impl->audit(action, patientId, detailText);
}

Result<void> Database::logSessionAudit(const QString& action, std::int64_t sessionId,
                                       const QString& detailText) {
    Result<std::int64_t> patientId = m_impl->patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    return logAudit(action, *patientId, detailText);
}

Result<AuditVerification> Database::verifyAuditChain() {
    return detail::verifyAuditChain(m_impl->connection);
}

Result<QString> Database::integrityCheck() {
    if (!m_impl->connection.isSqlite())
        return u"ok"_s;
    Result<QSqlQuery> query =
        m_impl->connection.run(u"check the database's integrity"_s, u"PRAGMA integrity_check"_s);
    if (!query)
        return tl::unexpected(query.error());
    QStringList lines;
    while (query->next())
        lines << query->value(0).toString();
    return lines.join(u'\n');
}

namespace {

/// Replaces every row a per-patient table holds for the patient, in one transaction with its
/// audit entry: `insertRows` writes the new rows (given the time of the change). Refuses an
/// unknown patient, changing nothing.
Result<void> replacePatientRows(const SqlConnection& connection, std::int64_t patientId,
                                const QString& table, const QString& what,
                                const std::function<Result<void>(const QString&)>& insertRows,
                                const std::function<Result<void>()>& audit) {
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return r;
    Result<QVariant> exists =
        connection.value(u"look up the patient"_s, u"SELECT id FROM patients WHERE id = ?"_s,
                         {sqlInteger(patientId)});
    if (!exists)
        return tl::unexpected(exists.error());
    if (!exists->isValid())
        return failWith(u"There is no patient with the id %1."_s.arg(patientId));
    if (Result<QSqlQuery> r = connection.run(u"replace the "_s + what,
                                             u"DELETE FROM "_s + table + u" WHERE patient_id = ?"_s,
                                             {sqlInteger(patientId)});
        !r)
        return tl::unexpected(r.error());
    if (Result<void> r = insertRows(detail::utcText(QDateTime::currentDateTimeUtc())); !r)
        return r;
    if (Result<void> r = audit(); !r)
        return r;
    return transaction.commit();
}

} // namespace

Result<void> Database::setPatientNodeSetup(std::int64_t patientId,
                                           const std::vector<NodeSetupEntry>& setup) {
    QStringList keys;
    for (const NodeSetupEntry& entry : setup) {
        const QString key = entry.nodeKey.trimmed();
        if (key.isEmpty())
            return failWith(u"Every node of a setup needs its key."_s);
        if (keys.contains(key))
            return failWith(u"Node %1 is listed twice in the setup."_s.arg(key));
        if (!motion::segmentFromName(entry.segment.toStdString()))
            return failWith(u"\"%1\" is not a body segment."_s.arg(entry.segment));
        keys << key;
    }
    const SqlConnection& connection = m_impl->connection;
    return replacePatientRows(
        connection, patientId, u"patient_node_setups"_s, u"node setup"_s,
        [&](const QString& now) -> Result<void> {
            for (const NodeSetupEntry& entry : setup) {
                if (Result<QSqlQuery> r = connection.run(
                        u"store the node setup"_s,
                        u"INSERT INTO patient_node_setups (patient_id, node_key, node_id, "
                        u"segment, updated_at_utc) VALUES (?, ?, ?, ?, ?)"_s,
                        {sqlInteger(patientId), entry.nodeKey.trimmed(), sqlInteger(entry.nodeId),
                         entry.segment, now});
                    !r)
                    return tl::unexpected(r.error());
            }
            return {};
        },
        [&] { return m_impl->audit(u"update"_s, patientId, u"node setup changed"_s); });
}

Result<std::vector<NodeSetupEntry>> Database::patientNodeSetup(std::int64_t patientId) {
    Result<QSqlQuery> query = m_impl->connection.run(
        u"read the node setup"_s,
        u"SELECT node_id, node_key, segment FROM patient_node_setups WHERE patient_id = ? "
        u"ORDER BY node_id, node_key"_s,
        {sqlInteger(patientId)});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<NodeSetupEntry> setup;
    while (query->next()) {
        NodeSetupEntry entry;
        entry.nodeId = static_cast<motion::NodeId>(query->value(0).toInt());
        entry.nodeKey = query->value(1).toString();
        entry.segment = query->value(2).toString();
        setup.push_back(std::move(entry));
    }
    return setup;
}

Result<void> Database::setPatientProtocol(std::int64_t patientId, const QStringList& movements) {
    QStringList keys;
    for (const QString& movement : movements) {
        const QString key = movement.trimmed();
        if (key.isEmpty())
            return failWith(u"Every step of a protocol needs its movement."_s);
        if (keys.contains(key))
            return failWith(u"The movement %1 is listed twice in the protocol."_s.arg(key));
        keys << key;
    }
    const SqlConnection& connection = m_impl->connection;
    return replacePatientRows(
        connection, patientId, u"patient_protocols"_s, u"protocol"_s,
        [&](const QString& now) -> Result<void> {
            for (qsizetype i = 0; i < keys.size(); ++i) {
                if (Result<QSqlQuery> r = connection.run(
                        u"store the protocol"_s,
                        u"INSERT INTO patient_protocols (patient_id, step_index, movement, "
                        u"updated_at_utc) VALUES (?, ?, ?, ?)"_s,
                        {sqlInteger(patientId), sqlInteger(static_cast<std::int64_t>(i)), keys[i],
                         now});
                    !r)
                    return tl::unexpected(r.error());
            }
            return {};
        },
        [&] { return m_impl->audit(u"update"_s, patientId, u"recording protocol changed"_s); });
}

Result<QStringList> Database::patientProtocol(std::int64_t patientId) {
    Result<QSqlQuery> query = m_impl->connection.run(
        u"read the protocol"_s,
        u"SELECT movement FROM patient_protocols WHERE patient_id = ? ORDER BY step_index"_s,
        {sqlInteger(patientId)});
    if (!query)
        return tl::unexpected(query.error());
    QStringList movements;
    while (query->next())
        movements << query->value(0).toString();
    return movements;
}

Result<std::vector<ProtocolStep>> Database::sessionProtocol(std::int64_t sessionId) {
    Result<std::int64_t> patientId = m_impl->patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    return readProtocol(m_impl->connection, sessionId);
}

Result<AngleSummary> Database::rangeInWindow(std::int64_t sessionId, const QString& channel,
                                             double fromS, double toS) {
    Result<SessionRecord> record = session(sessionId); // audited as a view of the session
    if (!record)
        return tl::unexpected(record.error());
    return windowSummary(m_impl->connection, sessionId, channel, fromS, toS, record->sampleRateHz);
}

Result<std::vector<ProtocolStepRange>> Database::protocolStepRanges(std::int64_t sessionId) {
    Result<SessionRecord> record = session(sessionId); // audited as a view of the session
    if (!record)
        return tl::unexpected(record.error());
    return readStepRanges(m_impl->connection, sessionId, record->sampleRateHz);
}

} // namespace rehab::storage
