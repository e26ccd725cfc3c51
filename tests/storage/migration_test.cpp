// Migration of every released schema to the current one: a schema 1 file (RehabMotion 0.1, its DDL
// kept verbatim in data/schema_v1.sql) with data is opened, a 0600 backup of it appears first, and
// every row is still there afterwards, searchable and with the new columns' defaults.
#include "rehab/motion/units.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"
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
    auto patient = (*db)->patients().get(7);
    ASSERT_TRUE(patient.has_value()) << patient.error().message;
    EXPECT_EQ(patient->clinicId, u"P-OLD-1"_s);
    EXPECT_EQ(patient->dateOfBirth, QDate(1950, 2, 3));
    EXPECT_EQ(patient->sex, Sex::Unknown);
    EXPECT_EQ(patient->affectedSide, AffectedSide::Unknown);
    EXPECT_FALSE(patient->weightKg.has_value());
    EXPECT_TRUE(patient->diagnosis.isEmpty());
    auto sessions = (*db)->sessions().ofPatient(7);
    ASSERT_TRUE(sessions.has_value()) << sessions.error().message;
    ASSERT_EQ(sessions->size(), 1U);
    EXPECT_EQ(sessions->front().status, SessionStatus::Complete);
    EXPECT_DOUBLE_EQ(sessions->front().durationS, 95.5);
    ASSERT_EQ(sessions->front().summaries.size(), 1U);
    // Within a few ulp: the core keeps radians, so the stored degrees come back through them.
    EXPECT_DOUBLE_EQ(sessions->front().summaries[0].maxDeg().value_or(0.0), 97.25);
    // Schema 1 stored no share of the normal range; it follows from the extremes all the same:
    // 95.75 deg of the AAOS knee's 0-135 deg.
    ASSERT_TRUE(sessions->front().summaries[0].shareOfNormalRange().has_value());
    EXPECT_NEAR(*sessions->front().summaries[0].shareOfNormalRange(), (97.25 - 1.5) / 135.0, 1e-12);
    EXPECT_TRUE(
        rawValue(settings, u"SELECT share_of_normal_range FROM range_summaries"_s).isNull());
    // Schema 4: a session of an older file has no stored result (its angles are the live ones).
    EXPECT_FALSE(sessions->front().result.has_value());
    // Patients of schema 1 are in the new search index.
    auto found = (*db)->patients().search(u"otto surg"_s);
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

TEST(MigrationTest, ASchema4SessionTakesAStoredResultInPlaceOfItsOldSummary) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(u"v4.sqlite"_s);
    std::int64_t sessionId = 0;
    {
        auto db = Database::open(file);
        ASSERT_TRUE(db.has_value()) << db.error().message;
        PatientRecord patient;
        patient.clinicId = u"P-V3"_s;
        patient.displayName = u"Vera Three"_s;
        patient.heightM = 1.62;
        auto patientId = (*db)->patients().add(patient);
        ASSERT_TRUE(patientId.has_value()) << patientId.error().message;
        SessionRecord session;
        session.patientId = *patientId;
        session.startedAtUtc = QDateTime::currentDateTimeUtc();
        session.exercise = u"Elbow"_s;
        session.sourceDescription = u"Suit"_s;
        session.sampleRateHz = 100.0;
        auto old = rehab::motion::AngleSummary::of(rehab::motion::AngleChannel::ElbowRFlexion);
        old.sampleCount = 200;
        old.minRad = rehab::motion::degToRad(3.0);
        old.maxRad = rehab::motion::degToRad(80.0);
        session.ranges = {old};
        auto id = (*db)->sessions().add(session);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        sessionId = *id;
    }
    // Schema 4 is the current schema without the results and anchors tables (5) and the protocol
    // tables (7): take them away again and mark the file 4.
    const ConnectionSettings settings = ConnectionSettings::sqlite(file);
    ASSERT_TRUE(runRawSql(settings,
                          {u"DROP TABLE session_results"_s, u"DROP TABLE session_heading_anchors"_s,
                           u"DROP TABLE session_protocol_steps"_s,
                           u"DROP TABLE patient_protocols"_s, u"PRAGMA user_version = 4"_s}));
    auto db = Database::open(file);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    ASSERT_EQ((*db)->schemaVersion(), Database::currentSchemaVersion());
    EXPECT_TRUE((*db)->backupFilePath().startsWith(file + u".schema4-backup-"_s))
        << (*db)->backupFilePath().toStdString();
    auto migrated = (*db)->sessions().get(sessionId);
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
    auto range = rehab::motion::AngleSummary::of(elbow);
    range.sampleCount = 2;
    range.minRad = rehab::motion::degToRad(10.0);
    range.maxRad = rehab::motion::degToRad(20.0);
    result.ranges = {range};
    ASSERT_TRUE((*db)->sessions().storeResult(sessionId, result).has_value());

    auto session = (*db)->sessions().get(sessionId);
    ASSERT_TRUE(session.has_value()) << session.error().message;
    ASSERT_TRUE(session->result.has_value());
    EXPECT_EQ(session->result->status, StoredResultStatus::Stored);
    EXPECT_EQ(session->result->estimator, u"estimator 1, test"_s);
    EXPECT_EQ(session->result->frameCount, 2);
    // The old summary is replaced, not kept beside the new one.
    ASSERT_EQ(session->summaries.size(), 1U);
    EXPECT_NEAR(*session->summaries[0].maxDeg(), 20.0, 1e-9);
    // The share column is written as before for other readers of the file: 10 deg of the AAOS
    // elbow's 0-150 deg.
    EXPECT_NEAR(
        rawValue(settings, u"SELECT share_of_normal_range FROM range_summaries"_s).toDouble(),
        10.0 / 150.0, 1e-12);
    auto series = (*db)->recordings().angleSeries(sessionId, u"elbow_r_flexion"_s);
    ASSERT_TRUE(series.has_value()) << series.error().message;
    ASSERT_EQ(series->valuesRad.size(), 2U);
    // 0.005 deg: the store keeps angles in steps of 0.01 deg.
    EXPECT_NEAR(rehab::motion::radToDeg(series->valuesRad[1]), 20.0, 0.005);
    // A result whose series do not match its frames is refused and changes nothing.
    ProcessedSessionResult broken = result;
    broken.anglesRad[rehab::motion::index(elbow)].pop_back();
    EXPECT_FALSE((*db)->sessions().storeResult(sessionId, broken).has_value());
    EXPECT_EQ((*db)->sessions().get(sessionId)->summaries.size(), 1U);

    // A failed processing removes the derived figures and says why.
    ASSERT_TRUE(
        (*db)->sessions().markResultFailed(sessionId, 1, u"estimator 1, test"_s, u"no nodes"_s));
    session = (*db)->sessions().get(sessionId);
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

/// A session recorded through a RecordingWriter with its times from `fromS` on: node 1 at 100 Hz
/// for 2 s with a 0.5 s gap after 1 s, the elbow angle at the same times, a marker 0.75 s in.
std::int64_t recordSessionFrom(const ConnectionSettings& settings, std::int64_t patientId,
                               double fromS) {
    SessionRecord header;
    header.patientId = patientId;
    header.startedAtUtc = QDateTime::currentDateTimeUtc();
    header.sampleRateHz = 100.0;
    RecordingWriter writer(settings);
    const auto id = writer.start(header);
    EXPECT_TRUE(id.has_value()) << id.error().message;
    std::vector<rehab::motion::NodeSample> samples;
    std::vector<AngleFrame> frames;
    for (int i = 0; i < 200; ++i) {
        const double t = fromS + (i < 100 ? i : i + 50) / 100.0; // the gap: 1.0-1.5 s missing
        rehab::motion::NodeSample s;
        s.nodeId = 1;
        s.sample.timeS = t;
        s.sample.accMPerS2 = {0.0, 0.0, 9.81};
        samples.push_back(s);
        AngleFrame frame;
        frame.timeS = t;
        frame.anglesRad[rehab::motion::index(rehab::motion::AngleChannel::ElbowRFlexion)] =
            rehab::motion::degToRad(30.0 + i);
        frames.push_back(frame);
    }
    writer.addSamples(samples);
    writer.addAngleFrames(frames);
    writer.addMarker(fromS + 0.75, u"start of flexion"_s);
    EXPECT_TRUE(writer.finish(2.5, {}).has_value());
    return id.value_or(0);
}

TEST(MigrationTest, Schema3SessionsOnTheSourcesClockMoveToTheirOwnStart) {
    // A schema 3 file: one session recorded 760 s after the source began streaming (the
    // workstation's clock before schema 4) and one that already starts at 0 (an import).
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(u"v4.sqlite"_s);
    const ConnectionSettings settings = ConnectionSettings::sqlite(file);
    std::int64_t late = 0;
    std::int64_t imported = 0;
    {
        auto db = Database::open(file);
        ASSERT_TRUE(db.has_value()) << db.error().message;
        PatientRecord patient;
        patient.clinicId = u"P-V3"_s;
        patient.displayName = u"Vera Three"_s;
        patient.heightM = 1.7;
        const auto patientId = (*db)->patients().add(patient);
        ASSERT_TRUE(patientId.has_value()) << patientId.error().message;
        late = recordSessionFrom(settings, *patientId, 760.25);
        imported = recordSessionFrom(settings, *patientId, 0.0);
    }
    // Schema 3 had neither the stored results nor the heading anchors (schema 5) nor the
    // protocol tables (schema 7).
    ASSERT_TRUE(runRawSql(settings,
                          {u"DROP TABLE session_results"_s, u"DROP TABLE session_heading_anchors"_s,
                           u"DROP TABLE session_protocol_steps"_s,
                           u"DROP TABLE patient_protocols"_s, u"PRAGMA user_version = 3"_s}));

    auto db = Database::open(file);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    EXPECT_EQ((*db)->schemaVersion(), Database::currentSchemaVersion());
    EXPECT_TRUE((*db)->backupFilePath().startsWith(file + u".schema3-backup-"_s));
    // Times are stored to the microsecond (chunk offsets), the start as a double.
    constexpr double kToleranceS = 1e-6;
    for (const std::int64_t id : {late, imported}) {
        SCOPED_TRACE(id);
        const auto samples = (*db)->recordings().rawSamples(id, 1);
        ASSERT_TRUE(samples.has_value()) << samples.error().message;
        ASSERT_EQ(samples->size(), 200U);
        EXPECT_NEAR(samples->front().sample.timeS, 0.0, kToleranceS);
        EXPECT_NEAR(samples->back().sample.timeS, 2.49, kToleranceS);
        const auto elbow = (*db)->recordings().angleSeries(id, u"elbow_r_flexion"_s);
        ASSERT_TRUE(elbow.has_value()) << elbow.error().message;
        ASSERT_EQ(elbow->timeS.size(), 200U);
        EXPECT_NEAR(elbow->timeS.front(), 0.0, kToleranceS);
        EXPECT_NEAR(elbow->timeS[150], 2.0, kToleranceS);
        EXPECT_NEAR(rehab::motion::radToDeg(elbow->valuesRad[150]), 180.0, 1e-3);
        const auto markers = (*db)->recordings().markers(id);
        ASSERT_TRUE(markers.has_value());
        ASSERT_EQ(markers->size(), 1U);
        EXPECT_NEAR(markers->front().timeS, 0.75, kToleranceS);
        const auto gaps = (*db)->recordings().gaps(id);
        ASSERT_TRUE(gaps.has_value());
        ASSERT_EQ(gaps->size(), 1U);
        EXPECT_NEAR(gaps->front().fromS, 0.99, kToleranceS);
        EXPECT_NEAR(gaps->front().toS, 1.5, kToleranceS);
        const auto info = (*db)->recordings().info(id);
        ASSERT_TRUE(info.has_value());
        ASSERT_EQ(info->size(), 1U);
        EXPECT_NEAR(info->front().firstTimeS, 0.0, kToleranceS);
    }
    EXPECT_EQ((*db)->integrityCheck().value_or(QString()).toStdString(), "ok");
}

} // namespace

namespace {

/// How often `word` (lower case) occurs in the file, case-insensitively: the full-text index
/// stores its tokens folded to lower case.
qsizetype occurrences(const QString& path, const QByteArray& word) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return 0;
    return file.readAll().toLower().count(word);
}

/// The occurrences of `word` in every file of the folder (the database, its -wal and -shm, any
/// backup beside it).
qsizetype occurrencesInFolder(const QDir& folder, const QByteArray& word) {
    qsizetype count = 0;
    for (const QString& name : folder.entryList(QDir::Files | QDir::Hidden))
        count += occurrences(folder.filePath(name), word);
    return count;
}

} // namespace

// Deletion that deletes (issue 18): a patient's name, clinic id, diagnosis, notes and session texts
// are in the files (table rows, the full-text index, the WAL, the migration backup) before the
// deletion, and after it not one of their words is left in any file of the folder, whether the
// database is still open or closed; the backups are gone; the other patient stays, and the audit
// log keeps only the internal number of the deleted one.
TEST(MigrationTest, DeletingAPatientLeavesNoneOfTheirWordsInTheFilesAndRemovesTheBackups) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(u"clinic.sqlite"_s);
    {
        QFile create(file);
        ASSERT_TRUE(create.open(QIODevice::WriteOnly));
    }
    // A schema 1 file with the patient to delete, so that the migration's backup holds them too.
    QStringList statements = statementsOf(QStringLiteral(REHAB_TEST_DATA_DIR "/schema_v1.sql"));
    statements << u"INSERT INTO patients (id, clinic_id, display_name, date_of_birth, height_m, "
                  u"notes, created_at_utc) VALUES (7, 'QZ-31415', 'Quentin Zweistein', "
                  u"'1950-02-03', 1.81, 'speaks only Esperanto', '2026-01-02T03:04:05.006Z')"_s
               << u"INSERT INTO sessions (id, patient_id, started_at_utc, duration_s, kind, "
                  u"exercise, source_description, simulated) VALUES (11, 7, "
                  u"'2026-01-05T10:00:00.000Z', 95.5, 'baseline', 'Zweistein knee bends', "
                  u"'Imported raw recording Zweistein_Quentin.csv', 0)"_s;
    ASSERT_TRUE(runRawSql(ConnectionSettings::sqlite(file), statements));
    auto db = Database::open(file);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    const QString backup = (*db)->backupFilePath();
    ASSERT_TRUE(QFileInfo::exists(backup));

    PatientRecord other;
    other.clinicId = u"KEEP-1"_s;
    other.displayName = u"Berta Bleibtreu"_s;
    other.heightM = 1.6;
    ASSERT_TRUE((*db)->patients().add(other).has_value());
    auto patients = (*db)->patients().all();
    ASSERT_TRUE(patients.has_value());
    PatientRecord quentin;
    for (const PatientRecord& p : *patients)
        if (p.clinicId == u"QZ-31415"_s)
            quentin = p;
    ASSERT_EQ(quentin.id, 7);
    // Edited (the index gets a delete and an insert) and searched for, as a clinic would.
    quentin.diagnosis = u"Chondromalacia patellae"_s;
    ASSERT_TRUE((*db)->patients().update(quentin).has_value());
    ASSERT_EQ((*db)->patients().search(u"Zweistein"_s)->size(), 1u);
    ASSERT_TRUE((*db)->patients().get(quentin.id).has_value()); // an audited view

    const QDir folder(dir.path());
    const QList<QByteArray> words = {"quentin",   "zweistein",      "qz-31415",
                                     "esperanto", "chondromalacia", "patellae"};
    for (const QByteArray& word : words)
        EXPECT_GT(occurrencesInFolder(folder, word), 0) << word.toStdString() << " never stored";

    auto deleted = (*db)->patients().remove(quentin.id);
    ASSERT_TRUE(deleted.has_value()) << deleted.error().message;
    EXPECT_EQ(deleted->sessionCount, 1);
    EXPECT_FALSE(QFileInfo::exists(backup));
    for (const QByteArray& word : words)
        EXPECT_EQ(occurrencesInFolder(folder, word), 0) << word.toStdString() << " (open)";
    auto log = (*db)->audit().entries();
    ASSERT_TRUE(log.has_value());
    ASSERT_FALSE(log->empty());
    EXPECT_EQ(log->front().action, u"delete"_s);
    for (const AuditEntry& entry : *log) {
        if (entry.patientId == quentin.id) {
            EXPECT_TRUE(entry.patientClinicId.isEmpty()) << entry.detail.toStdString();
        }
    }
    db->reset();
    for (const QByteArray& word : words)
        EXPECT_EQ(occurrencesInFolder(folder, word), 0) << word.toStdString() << " (closed)";

    auto again = Database::open(file);
    ASSERT_TRUE(again.has_value()) << again.error().message;
    auto left = (*again)->patients().all();
    ASSERT_TRUE(left.has_value());
    ASSERT_EQ(left->size(), 1u);
    EXPECT_EQ(left->front().displayName, u"Berta Bleibtreu"_s);
    EXPECT_EQ((*again)->patients().search(u"Bleibtreu"_s)->size(), 1u);
    EXPECT_TRUE((*again)->patients().search(u"Zweistein"_s)->empty());
}
