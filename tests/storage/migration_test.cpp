// Migration of every released schema to the current one: a schema 1 file (RehabMotion 0.1, its DDL
// kept verbatim in data/schema_v1.sql) with data is opened, a 0600 backup of it appears first, and
// every row is still there afterwards, searchable and with the new columns' defaults.
#include "rehab/motion/units.h"
#include "rehab/storage/database.h"
#include "test_backends.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <cmath>
#include <gtest/gtest.h>
#include <sys/stat.h>

using namespace Qt::StringLiterals;

namespace {

using namespace rehab::storage;
using rehab::storage::testing::rawValue;
using rehab::storage::testing::runRawSql;

/// The statements of a .sql file (each ends with ";" at the end of a line; "--" lines skipped).
QStringList statementsOf(const QString& path) {
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << path.toStdString();
    QStringList statements;
    QString current;
    for (const QByteArray& raw : file.readAll().split('\n')) {
        const QString line = QString::fromUtf8(raw);
        if (line.trimmed().startsWith(u"--"_s))
            continue;
        current += line + u'\n';
        if (line.trimmed().endsWith(u';')) {
            statements << current.trimmed();
            current.clear();
        }
    }
    return statements;
}

TEST(MigrationTest, ASchema1FileMigratesForwardAfterABackupAndKeepsItsData) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(u"v1.sqlite"_s);
    {
        QFile create(file);
        ASSERT_TRUE(create.open(QIODevice::WriteOnly));
    }
    ASSERT_TRUE(QFile::setPermissions(file, QFileDevice::ReadOwner | QFileDevice::WriteOwner));
    QStringList statements = statementsOf(QStringLiteral(REHAB_TEST_DATA_DIR "/schema_v1.sql"));
    ASSERT_EQ(statements.size(), 6);
    statements << u"INSERT INTO patients (id, clinic_id, display_name, date_of_birth, height_m, "
                  u"notes, created_at_utc) VALUES (7, 'P-OLD-1', 'Otto Older', '1950-02-03', 1.81, "
                  u"'knee after surgery', '2026-01-02T03:04:05.006Z')"_s
               << u"INSERT INTO sessions (id, patient_id, started_at_utc, duration_s, kind, "
                  u"exercise, source_description, simulated) VALUES (11, 7, "
                  u"'2026-01-05T10:00:00.000Z', 95.5, 'baseline', 'Knee flexion', 'Suit', 0)"_s
               << u"INSERT INTO range_summaries (session_id, angle, sample_count, min_deg, "
                  u"max_deg, out_of_range_count) VALUES (11, 'knee_l_flexion', 9550, 1.5, 97.25, "
                  u"4)"_s;
    const ConnectionSettings settings = ConnectionSettings::sqlite(file);
    ASSERT_TRUE(runRawSql(settings, statements));
    ASSERT_EQ(rawValue(settings, u"PRAGMA user_version"_s).toInt(), 1);

    auto db = Database::open(file);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    EXPECT_EQ((*db)->schemaVersion(), Database::currentSchemaVersion());

    // The backup: beside the file, owner-only, schema 1 and every row of it.
    const QString backup = (*db)->backupFilePath();
    ASSERT_FALSE(backup.isEmpty());
    EXPECT_TRUE(backup.startsWith(file + u".schema1-backup-"_s)) << backup.toStdString();
    struct stat info {};
    ASSERT_EQ(::stat(backup.toLocal8Bit().constData(), &info), 0);
    EXPECT_EQ(info.st_mode & 0777, 0600U);
    const ConnectionSettings backupSettings = ConnectionSettings::sqlite(backup);
    EXPECT_EQ(rawValue(backupSettings, u"PRAGMA user_version"_s).toInt(), 1);
    EXPECT_EQ(rawValue(backupSettings, u"SELECT display_name FROM patients"_s).toString(),
              u"Otto Older"_s);
    EXPECT_EQ(rawValue(backupSettings, u"SELECT max_deg FROM range_summaries"_s).toDouble(), 97.25);

    // The migrated data.
    auto patient = (*db)->patient(7);
    ASSERT_TRUE(patient.has_value()) << patient.error().message;
    EXPECT_EQ(patient->clinicId, u"P-OLD-1"_s);
    EXPECT_EQ(patient->dateOfBirth, QDate(1950, 2, 3));
    EXPECT_EQ(patient->sex, Sex::Unknown);
    EXPECT_EQ(patient->affectedSide, AffectedSide::Unknown);
    EXPECT_FALSE(patient->weightKg.has_value());
    EXPECT_TRUE(patient->diagnosis.isEmpty());
    auto sessions = (*db)->sessionsOfPatient(7);
    ASSERT_TRUE(sessions.has_value()) << sessions.error().message;
    ASSERT_EQ(sessions->size(), 1U);
    EXPECT_EQ(sessions->front().status, SessionStatus::Complete);
    EXPECT_DOUBLE_EQ(sessions->front().durationS, 95.5);
    ASSERT_EQ(sessions->front().summaries.size(), 1U);
    EXPECT_EQ(*sessions->front().summaries[0].maxDeg, 97.25);
    EXPECT_FALSE(sessions->front().summaries[0].shareOfNormalRange.has_value());
    // Schema 4: a session of an older file has no stored result (its angles are the live ones).
    EXPECT_FALSE(sessions->front().result.has_value());
    // Patients of schema 1 are in the new search index.
    auto found = (*db)->searchPatients(u"otto surg"_s);
    ASSERT_TRUE(found.has_value()) << found.error().message;
    ASSERT_EQ(found->size(), 1U);
    EXPECT_EQ(found->front().id, 7);
    EXPECT_EQ((*db)->integrityCheck().value_or(QString()).toStdString(), "ok");

    // Opened again: current already, no second backup.
    db->reset();
    auto again = Database::open(file);
    ASSERT_TRUE(again.has_value());
    EXPECT_TRUE((*again)->backupFilePath().isEmpty());
    EXPECT_EQ(QDir(dir.path()).entryList({u"*backup*"_s}, QDir::Files).size(), 1);
}

TEST(MigrationTest, ASchema3SessionTakesAStoredResultInPlaceOfItsOldSummary) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(u"v3.sqlite"_s);
    std::int64_t sessionId = 0;
    {
        auto db = Database::open(file);
        ASSERT_TRUE(db.has_value()) << db.error().message;
        PatientRecord patient;
        patient.clinicId = u"P-V3"_s;
        patient.displayName = u"Vera Three"_s;
        patient.heightM = 1.62;
        auto patientId = (*db)->addPatient(patient);
        ASSERT_TRUE(patientId.has_value()) << patientId.error().message;
        SessionRecord session;
        session.patientId = *patientId;
        session.startedAtUtc = QDateTime::currentDateTimeUtc();
        session.exercise = u"Elbow"_s;
        session.sourceDescription = u"Suit"_s;
        session.sampleRateHz = 100.0;
        rehab::motion::RangeSummary old;
        old.channel = rehab::motion::AngleChannel::ElbowRFlexion;
        old.sampleCount = 200;
        old.minRad = rehab::motion::degToRad(3.0);
        old.maxRad = rehab::motion::degToRad(80.0);
        session.ranges = {old};
        auto id = (*db)->addSession(session);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        sessionId = *id;
    }
    // Schema 3 is schema 4 without the results table: take it away again and mark the file 3.
    const ConnectionSettings settings = ConnectionSettings::sqlite(file);
    ASSERT_TRUE(
        runRawSql(settings, {u"DROP TABLE session_results"_s, u"PRAGMA user_version = 3"_s}));
    auto db = Database::open(file);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    ASSERT_EQ((*db)->schemaVersion(), 4);
    EXPECT_TRUE((*db)->backupFilePath().startsWith(file + u".schema3-backup-"_s))
        << (*db)->backupFilePath().toStdString();
    auto migrated = (*db)->session(sessionId);
    ASSERT_TRUE(migrated.has_value()) << migrated.error().message;
    EXPECT_FALSE(migrated->result.has_value()); // its angles are the live ones
    ASSERT_EQ(migrated->summaries.size(), 1U);

    // Two frames of a result: elbow 10 and 20 deg, every other channel not measured.
    ProcessedSessionResult result;
    result.estimatorVersion = 1;
    result.estimator = u"estimator 1, test"_s;
    result.timesS = {0.0, 0.01};
    for (const rehab::motion::AngleChannelInfo& info : rehab::motion::angleChannelTable())
        result.anglesRad[rehab::motion::index(info.channel)].assign(2, std::nan(""));
    const auto elbow = rehab::motion::AngleChannel::ElbowRFlexion;
    result.anglesRad[rehab::motion::index(elbow)] = {rehab::motion::degToRad(10.0),
                                                     rehab::motion::degToRad(20.0)};
    rehab::motion::RangeSummary range;
    range.channel = elbow;
    range.sampleCount = 2;
    range.minRad = rehab::motion::degToRad(10.0);
    range.maxRad = rehab::motion::degToRad(20.0);
    result.ranges = {range};
    ASSERT_TRUE((*db)->storeSessionResult(sessionId, result).has_value());

    auto session = (*db)->session(sessionId);
    ASSERT_TRUE(session.has_value()) << session.error().message;
    ASSERT_TRUE(session->result.has_value());
    EXPECT_EQ(session->result->status, StoredResultStatus::Stored);
    EXPECT_EQ(session->result->estimator, u"estimator 1, test"_s);
    EXPECT_EQ(session->result->frameCount, 2);
    // The old summary is replaced, not kept beside the new one.
    ASSERT_EQ(session->summaries.size(), 1U);
    EXPECT_NEAR(*session->summaries[0].maxDeg, 20.0, 1e-9);
    auto series = (*db)->angleSeries(sessionId, u"elbow_r_flexion"_s);
    ASSERT_TRUE(series.has_value()) << series.error().message;
    ASSERT_EQ(series->valuesRad.size(), 2U);
    // 0.005 deg: the store keeps angles in steps of 0.01 deg.
    EXPECT_NEAR(rehab::motion::radToDeg(series->valuesRad[1]), 20.0, 0.005);
    // A result whose series do not match its frames is refused and changes nothing.
    ProcessedSessionResult broken = result;
    broken.anglesRad[rehab::motion::index(elbow)].pop_back();
    EXPECT_FALSE((*db)->storeSessionResult(sessionId, broken).has_value());
    EXPECT_EQ((*db)->session(sessionId)->summaries.size(), 1U);

    // A failed processing removes the derived figures and says why.
    ASSERT_TRUE(
        (*db)->markSessionResultFailed(sessionId, 1, u"estimator 1, test"_s, u"no nodes"_s));
    session = (*db)->session(sessionId);
    ASSERT_TRUE(session.has_value());
    ASSERT_TRUE(session->result.has_value());
    EXPECT_EQ(session->result->status, StoredResultStatus::Failed);
    EXPECT_EQ(session->result->message, u"no nodes"_s);
    EXPECT_TRUE(session->summaries.empty());
    EXPECT_EQ(rawValue(settings, u"SELECT count(*) FROM session_results"_s).toInt(), 1);
}

TEST(MigrationTest, AFailedMigrationLeavesTheFileAtItsOldVersion) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(u"v1-blocked.sqlite"_s);
    const ConnectionSettings settings = ConnectionSettings::sqlite(file);
    QStringList statements = statementsOf(QStringLiteral(REHAB_TEST_DATA_DIR "/schema_v1.sql"));
    // A table in the way of schema 2's markers table makes the step fail half way.
    statements << u"CREATE TABLE markers (x INTEGER)"_s;
    ASSERT_TRUE(runRawSql(settings, statements));
    auto db = Database::open(file);
    ASSERT_FALSE(db.has_value());
    EXPECT_NE(db.error().message.find("markers"), std::string::npos) << db.error().message;
    EXPECT_EQ(rawValue(settings, u"PRAGMA user_version"_s).toInt(), 1);
    // Nothing of schema 2 was left behind.
    EXPECT_EQ(rawValue(settings, u"SELECT count(*) FROM sqlite_master WHERE name = "
                                 u"'audit_log'"_s)
                  .toInt(),
              0);
}

} // namespace
