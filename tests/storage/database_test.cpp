// Tests of the workstation database: creating and identifying files, refusing files that are not
// ours (unchanged, byte for byte), validation of patients, and round trips of sessions.
#include "rehab/motion/units.h"
#include "rehab/storage/database.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStringList>
#include <QTemporaryDir>
#include <QVariant>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <sys/stat.h>

using namespace Qt::StringLiterals;

namespace {

using rehab::motion::AngleChannel;
using rehab::motion::AngleSummary;
using rehab::motion::degToRad;
using rehab::storage::Database;
using rehab::storage::PatientRecord;
using rehab::storage::SessionKind;
using rehab::storage::SessionRecord;

// Angles go through one multiplication to degrees and one back, each exact to half an ulp; 1e-9
// degrees is far above that (~1e-14 deg for angles below 360 deg) and far below anything clinical.
constexpr double kRoundTripToleranceRad = 1e-9 * rehab::motion::kRadPerDeg;

QByteArray fileBytes(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll();
}

int connectionNumber = 0;

/// Runs statements on a file through a connection of the test's own, behind Database's back.
bool runRaw(const QString& path, const QStringList& statements) {
    const QString name = u"test-raw-%1"_s.arg(++connectionNumber);
    bool ok = true;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(u"QSQLITE"_s, name);
        db.setDatabaseName(path);
        ok = db.open();
        for (const QString& statement : statements) {
            if (!ok)
                break;
            QSqlQuery query(db);
            ok = query.exec(statement);
            EXPECT_TRUE(ok) << statement.toStdString();
        }
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return ok;
}

/// The single value of one query on a file, through the test's own connection.
QVariant rawValue(const QString& path, const QString& sql) {
    const QString name = u"test-raw-%1"_s.arg(++connectionNumber);
    QVariant value;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(u"QSQLITE"_s, name);
        db.setDatabaseName(path);
        if (db.open()) {
            QSqlQuery query(db);
            if (query.exec(sql) && query.next())
                value = query.value(0);
        }
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return value;
}

PatientRecord patientWithId(const QString& clinicId) {
    PatientRecord patient;
    patient.clinicId = clinicId;
    patient.displayName = u"Anna Example"_s;
    patient.dateOfBirth = QDate(1961, 4, 23);
    patient.heightM = 1.68;
    patient.notes = u"Left elbow, after fracture; ümlauts and 中文 survive."_s;
    return patient;
}

AngleSummary range(AngleChannel channel, std::int64_t samples, double minRad, double maxRad,
                   std::int64_t outOfRange) {
    AngleSummary summary = AngleSummary::of(channel);
    summary.sampleCount = samples;
    summary.minRad = minRad;
    summary.maxRad = maxRad;
    summary.outOfRangeCount = outOfRange;
    return summary;
}

SessionRecord sessionOf(std::int64_t patientId, const QDateTime& startedAtUtc) {
    SessionRecord session;
    session.patientId = patientId;
    session.startedAtUtc = startedAtUtc;
    session.durationS = 63.25;
    session.kind = SessionKind::PostTreatment;
    session.exercise = u"Elbow flexion"_s;
    session.sourceDescription = u"Simulated sensor suit (6 nodes)"_s;
    session.simulated = true;
    // Deliberately not in channel order: reading must sort them. Values are not round in degrees so
    // that the conversion is really exercised.
    session.ranges = {
        range(AngleChannel::KneeLFlexion, 0, 0.0, 0.0, 0),
        range(AngleChannel::ElbowRFlexion, 3790, -0.0523598, 2.4434609527920614, 12),
        range(AngleChannel::ElbowLFlexion, 3790, 0.1, 1.234567890123, 0),
        range(AngleChannel::AnkleRDorsiflexion, 3790, -0.7, 0.3333333333333333, 3790),
    };
    return session;
}

class DatabaseTest : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(m_dir.isValid()); }
    QString path(const QString& name) const { return m_dir.filePath(name); }

    std::unique_ptr<Database> openOrFail(const QString& filePath) {
        auto db = Database::open(filePath);
        EXPECT_TRUE(db.has_value()) << (db ? std::string() : db.error().message);
        return db ? std::move(*db) : nullptr;
    }

    QTemporaryDir m_dir;
};

void expectSamePatient(const PatientRecord& actual, const PatientRecord& expected) {
    EXPECT_EQ(actual.clinicId, expected.clinicId);
    EXPECT_EQ(actual.displayName, expected.displayName);
    EXPECT_EQ(actual.dateOfBirth, expected.dateOfBirth);
    EXPECT_EQ(actual.heightM, expected.heightM); // a REAL column stores the double unchanged
    EXPECT_EQ(actual.notes, expected.notes);
}

void expectSameSession(const SessionRecord& actual, const SessionRecord& expected) {
    EXPECT_EQ(actual.patientId, expected.patientId);
    EXPECT_EQ(actual.startedAtUtc, expected.startedAtUtc);
    EXPECT_EQ(actual.startedAtUtc.timeSpec(), Qt::UTC);
    EXPECT_EQ(actual.durationS, expected.durationS); // a REAL column stores the double unchanged
    EXPECT_EQ(actual.kind, expected.kind);
    EXPECT_EQ(actual.exercise, expected.exercise);
    EXPECT_EQ(actual.sourceDescription, expected.sourceDescription);
    EXPECT_EQ(actual.simulated, expected.simulated);

    std::vector<AngleSummary> sorted = expected.ranges;
    std::sort(sorted.begin(), sorted.end(),
              [](const AngleSummary& a, const AngleSummary& b) { return a.channel < b.channel; });
    ASSERT_EQ(actual.ranges.size(), sorted.size());
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        SCOPED_TRACE(i);
        EXPECT_EQ(actual.ranges[i].channel, sorted[i].channel);
        EXPECT_EQ(actual.ranges[i].sampleCount, sorted[i].sampleCount);
        EXPECT_EQ(actual.ranges[i].outOfRangeCount, sorted[i].outOfRangeCount);
        if (sorted[i].sampleCount > 0) {
            EXPECT_NEAR(actual.ranges[i].minRad, sorted[i].minRad, kRoundTripToleranceRad);
            EXPECT_NEAR(actual.ranges[i].maxRad, sorted[i].maxRad, kRoundTripToleranceRad);
        }
    }
}

TEST_F(DatabaseTest, CreatesFolderAndFileWithCurrentSchemaReadableByOwnerOnly) {
    const QString file = path(u"clinic/data/rehabmotion.sqlite"_s);
    {
        auto db = openOrFail(file);
        ASSERT_NE(db, nullptr);
        EXPECT_EQ(db->schemaVersion(), Database::currentSchemaVersion());
        EXPECT_EQ(db->filePath(), QFileInfo(file).absoluteFilePath());
        ASSERT_TRUE(db->patients().all().has_value());
        EXPECT_TRUE(db->patients().all()->empty());
    }
    struct stat status {};
    ASSERT_EQ(::stat(QFile::encodeName(file).constData(), &status), 0);
    EXPECT_EQ(status.st_mode & 0777, 0600u);
    EXPECT_EQ(rawValue(file, u"PRAGMA user_version"_s).toInt(), Database::currentSchemaVersion());
    EXPECT_EQ(rawValue(file, u"PRAGMA application_id"_s).toLongLong(), 0x52484d31);
    EXPECT_EQ(rawValue(file, u"PRAGMA journal_mode"_s).toString(), u"wal"_s);
}

TEST_F(DatabaseTest, OpensAnExistingFileAgain) {
    const QString file = path(u"again.sqlite"_s);
    ASSERT_NE(openOrFail(file), nullptr);
    auto db = openOrFail(file);
    ASSERT_NE(db, nullptr);
    EXPECT_EQ(db->schemaVersion(), Database::currentSchemaVersion());
}

TEST_F(DatabaseTest, PatientAndSessionRoundTripAndSurviveReopening) {
    const QString file = path(u"roundtrip.sqlite"_s);
    const PatientRecord patient = patientWithId(u"P-0001"_s);
    // Milliseconds are part of the stored format; seconds would lose them.
    const QDateTime start(QDate(2024, 5, 6), QTime(9, 30, 12, 345), Qt::UTC);
    SessionRecord session;
    std::int64_t patientId = 0;
    std::int64_t sessionId = 0;
    {
        auto db = openOrFail(file);
        ASSERT_NE(db, nullptr);
        auto added = db->patients().add(patient);
        ASSERT_TRUE(added.has_value()) << added.error().message;
        patientId = *added;
        EXPECT_GT(patientId, 0);
        session = sessionOf(patientId, start);
        auto addedSession = db->sessions().add(session);
        ASSERT_TRUE(addedSession.has_value()) << addedSession.error().message;
        sessionId = *addedSession;

        auto read = db->patients().get(patientId);
        ASSERT_TRUE(read.has_value()) << read.error().message;
        EXPECT_EQ(read->id, patientId);
        expectSamePatient(*read, patient);
        auto sessions = db->sessions().ofPatient(patientId);
        ASSERT_TRUE(sessions.has_value()) << sessions.error().message;
        ASSERT_EQ(sessions->size(), 1u);
        EXPECT_EQ(sessions->front().id, sessionId);
        expectSameSession(sessions->front(), session);
    }
    auto db = openOrFail(file);
    ASSERT_NE(db, nullptr);
    auto patients = db->patients().all();
    ASSERT_TRUE(patients.has_value()) << patients.error().message;
    ASSERT_EQ(patients->size(), 1u);
    EXPECT_EQ(patients->front().id, patientId);
    expectSamePatient(patients->front(), patient);
    auto sessions = db->sessions().ofPatient(patientId);
    ASSERT_TRUE(sessions.has_value()) << sessions.error().message;
    ASSERT_EQ(sessions->size(), 1u);
    EXPECT_EQ(sessions->front().id, sessionId);
    expectSameSession(sessions->front(), session);
}

TEST_F(DatabaseTest, StoresDegreesInTheFile) {
    const QString file = path(u"degrees.sqlite"_s);
    {
        auto db = openOrFail(file);
        ASSERT_NE(db, nullptr);
        auto patientId = db->patients().add(patientWithId(u"P-1"_s));
        ASSERT_TRUE(patientId.has_value());
        SessionRecord session = sessionOf(*patientId, QDateTime::currentDateTimeUtc());
        session.ranges = {
            range(AngleChannel::ElbowRFlexion, 10, degToRad(-5.0), degToRad(140.0), 0)};
        ASSERT_TRUE(db->sessions().add(session).has_value());
    }
    // The conversion is one multiplication each way; 1e-9 deg covers its rounding.
    EXPECT_NEAR(rawValue(file, u"SELECT max_deg FROM range_summaries"_s).toDouble(), 140.0, 1e-9);
    EXPECT_EQ(rawValue(file, u"SELECT angle FROM range_summaries"_s).toString(),
              u"elbow_r_flexion"_s);
}

TEST_F(DatabaseTest, PatientWithoutDateOfBirthOrNotes) {
    auto db = openOrFail(path(u"minimal.sqlite"_s));
    ASSERT_NE(db, nullptr);
    PatientRecord patient;
    patient.clinicId = u"  P-7 "_s; // blanks around the id are typing accidents and are dropped
    patient.displayName = u"B"_s;
    patient.heightM = 0.5; // the limits themselves are allowed
    auto id = db->patients().add(patient);
    ASSERT_TRUE(id.has_value()) << id.error().message;
    auto read = db->patients().get(*id);
    ASSERT_TRUE(read.has_value());
    EXPECT_EQ(read->clinicId, u"P-7"_s);
    EXPECT_TRUE(read->dateOfBirth.isNull());
    EXPECT_TRUE(read->notes.isEmpty());
    EXPECT_EQ(read->heightM, 0.5);
}

TEST_F(DatabaseTest, RefusesInvalidPatientsNamingTheField) {
    auto db = openOrFail(path(u"validation.sqlite"_s));
    ASSERT_NE(db, nullptr);
    const auto expectRefused = [&](PatientRecord patient, const std::string& message) {
        auto added = db->patients().add(patient);
        ASSERT_FALSE(added.has_value());
        EXPECT_EQ(added.error().message, message);
    };
    PatientRecord p = patientWithId(u"P-1"_s);

    p.clinicId = QString();
    expectRefused(p, "Clinic ID is required.");
    p.clinicId = u" \t "_s;
    expectRefused(p, "Clinic ID is required.");
    p.clinicId = u"P-1"_s;

    p.displayName = QString();
    expectRefused(p, "Name is required.");
    p.displayName = u"   "_s;
    expectRefused(p, "Name is required.");
    p.displayName = u"Anna"_s;

    for (const double heightM : {0.0, 0.49, 2.51, -1.75, std::numeric_limits<double>::quiet_NaN(),
                                 std::numeric_limits<double>::infinity()}) {
        SCOPED_TRACE(heightM);
        p.heightM = heightM;
        expectRefused(p, "Height must be between 0.5 and 2.5 m.");
    }
    p.heightM = 1.7;

    p.dateOfBirth = QDate::currentDate().addDays(1);
    expectRefused(p, "Date of birth cannot be in the future.");
    p.dateOfBirth = QDate::currentDate(); // born today is possible
    EXPECT_TRUE(db->patients().add(p).has_value());

    auto patients = db->patients().all();
    ASSERT_TRUE(patients.has_value());
    EXPECT_EQ(patients->size(), 1u);
}

TEST_F(DatabaseTest, RefusesADuplicateClinicId) {
    auto db = openOrFail(path(u"duplicate.sqlite"_s));
    ASSERT_NE(db, nullptr);
    ASSERT_TRUE(db->patients().add(patientWithId(u"P-0001"_s)).has_value());
    for (const QString& clinicId : {u"P-0001"_s, u" P-0001 "_s}) {
        auto again = db->patients().add(patientWithId(clinicId));
        ASSERT_FALSE(again.has_value());
        EXPECT_EQ(again.error().message, "A patient with clinic ID P-0001 already exists.");
    }
    auto patients = db->patients().all();
    ASSERT_TRUE(patients.has_value());
    EXPECT_EQ(patients->size(), 1u);
}

TEST_F(DatabaseTest, SqlInjectionIsStoredAsPlainText) {
    const QString file = path(u"injection.sqlite"_s);
    const QString attack = u"x'); DROP TABLE patients;--"_s;
    const QString attack2 = u"x\"; DELETE FROM sessions; --"_s;
    auto db = openOrFail(file);
    ASSERT_NE(db, nullptr);
    const int tables =
        rawValue(file, u"SELECT count(*) FROM sqlite_master WHERE type = 'table'"_s).toInt();
    ASSERT_GT(tables, 3);
    PatientRecord patient = patientWithId(attack);
    patient.displayName = attack;
    patient.notes = attack2;
    auto id = db->patients().add(patient);
    ASSERT_TRUE(id.has_value()) << id.error().message;
    SessionRecord session = sessionOf(*id, QDateTime::currentDateTimeUtc());
    session.exercise = attack;
    session.sourceDescription = attack2;
    ASSERT_TRUE(db->sessions().add(session).has_value());

    auto patients = db->patients().all();
    ASSERT_TRUE(patients.has_value()) << patients.error().message;
    ASSERT_EQ(patients->size(), 1u);
    expectSamePatient(patients->front(), patient);
    auto sessions = db->sessions().ofPatient(*id);
    ASSERT_TRUE(sessions.has_value()) << sessions.error().message;
    ASSERT_EQ(sessions->size(), 1u);
    EXPECT_EQ(sessions->front().exercise, attack);
    EXPECT_EQ(sessions->front().sourceDescription, attack2);
    EXPECT_EQ(rawValue(file, u"SELECT count(*) FROM sqlite_master WHERE type = 'table'"_s).toInt(),
              tables);
}

TEST_F(DatabaseTest, SessionsAreListedNewestFirstWithRangesInChannelOrder) {
    auto db = openOrFail(path(u"order.sqlite"_s));
    ASSERT_NE(db, nullptr);
    auto patientId = db->patients().add(patientWithId(u"P-1"_s));
    ASSERT_TRUE(patientId.has_value());
    auto otherId = db->patients().add(patientWithId(u"P-2"_s));
    ASSERT_TRUE(otherId.has_value());

    const QDateTime base(QDate(2024, 1, 10), QTime(8, 0), Qt::UTC);
    // Stored out of order, including two sessions one millisecond apart and one given in local
    // time.
    const std::vector<QDateTime> starts = {base.addDays(7), base, base.addDays(30).toLocalTime(),
                                           base.addMSecs(1), base.addDays(-400)};
    for (const QDateTime& start : starts)
        ASSERT_TRUE(db->sessions().add(sessionOf(*patientId, start)).has_value());
    ASSERT_TRUE(db->sessions().add(sessionOf(*otherId, base.addDays(1))).has_value());

    auto sessions = db->sessions().ofPatient(*patientId);
    ASSERT_TRUE(sessions.has_value()) << sessions.error().message;
    ASSERT_EQ(sessions->size(), starts.size());
    const std::vector<QDateTime> expected = {base.addDays(30), base.addDays(7), base.addMSecs(1),
                                             base, base.addDays(-400)};
    for (std::size_t i = 0; i < expected.size(); ++i) {
        SCOPED_TRACE(i);
        EXPECT_EQ((*sessions)[i].startedAtUtc, expected[i]);
        ASSERT_EQ((*sessions)[i].ranges.size(), 4u);
        for (std::size_t k = 1; k < (*sessions)[i].ranges.size(); ++k)
            EXPECT_LT((*sessions)[i].ranges[k - 1].channel, (*sessions)[i].ranges[k].channel);
    }
}

TEST_F(DatabaseTest, RefusesInvalidSessions) {
    auto db = openOrFail(path(u"sessions.sqlite"_s));
    ASSERT_NE(db, nullptr);
    auto patientId = db->patients().add(patientWithId(u"P-1"_s));
    ASSERT_TRUE(patientId.has_value());
    const QDateTime start = QDateTime::currentDateTimeUtc();

    auto unknownPatient = db->sessions().add(sessionOf(*patientId + 1000, start));
    ASSERT_FALSE(unknownPatient.has_value());
    EXPECT_NE(unknownPatient.error().message.find("no patient"), std::string::npos);

    SessionRecord twice = sessionOf(*patientId, start);
    twice.ranges.push_back(twice.ranges.front());
    auto duplicate = db->sessions().add(twice);
    ASSERT_FALSE(duplicate.has_value());
    EXPECT_NE(duplicate.error().message.find("twice"), std::string::npos);

    SessionRecord noStart = sessionOf(*patientId, QDateTime());
    EXPECT_FALSE(db->sessions().add(noStart).has_value());

    SessionRecord negative = sessionOf(*patientId, start);
    negative.durationS = -1.0;
    EXPECT_FALSE(db->sessions().add(negative).has_value());

    auto sessions = db->sessions().ofPatient(*patientId);
    ASSERT_TRUE(sessions.has_value());
    EXPECT_TRUE(sessions->empty());
    EXPECT_FALSE(db->sessions().ofPatient(*patientId + 1000).has_value());
    EXPECT_FALSE(db->patients().get(*patientId + 1000).has_value());
}

TEST_F(DatabaseTest, SkipsRangesOfAnglesThisVersionDoesNotKnow) {
    const QString file = path(u"future_angles.sqlite"_s);
    std::int64_t patientId = 0;
    {
        auto db = openOrFail(file);
        ASSERT_NE(db, nullptr);
        auto id = db->patients().add(patientWithId(u"P-1"_s));
        ASSERT_TRUE(id.has_value());
        patientId = *id;
        ASSERT_TRUE(db->sessions().add(sessionOf(patientId, QDateTime::currentDateTimeUtc())));
    }
    // As a later version might write it: a channel this one has no name for.
    ASSERT_TRUE(runRaw(file, {u"INSERT INTO range_summaries (session_id, angle, sample_count, "
                              u"min_deg, max_deg, out_of_range_count) SELECT id, "
                              u"'tail_r_wag', 5, 0, 90, 0 FROM sessions"_s}));
    auto db = openOrFail(file);
    ASSERT_NE(db, nullptr);
    auto sessions = db->sessions().ofPatient(patientId);
    ASSERT_TRUE(sessions.has_value()) << sessions.error().message;
    ASSERT_EQ(sessions->size(), 1u);
    EXPECT_EQ(sessions->front().ranges.size(), 4u);
    // The channel keeps its text identity in the summaries, where a newer body model's angles live.
    const auto& summaries = sessions->front().summaries;
    ASSERT_EQ(summaries.size(), 5u);
    EXPECT_TRUE(std::any_of(summaries.begin(), summaries.end(),
                            [](const auto& s) { return s.channelName() == "tail_r_wag"; }));
}

TEST_F(DatabaseTest, RefusesATextFileAndLeavesItUnchanged) {
    const QString file = path(u"notes.sqlite"_s);
    {
        QFile text(file);
        ASSERT_TRUE(text.open(QIODevice::WriteOnly));
        text.write("These are my notes, not a database.\n");
    }
    const QByteArray before = fileBytes(file);
    auto db = Database::open(file);
    ASSERT_FALSE(db.has_value());
    EXPECT_NE(db.error().message.find(file.toStdString()), std::string::npos);
    EXPECT_NE(db.error().message.find("not an SQLite file"), std::string::npos);
    EXPECT_EQ(fileBytes(file), before);
    EXPECT_EQ(QDir(m_dir.path()).entryList(QDir::Files), QStringList{u"notes.sqlite"_s});
}

TEST_F(DatabaseTest, RefusesTheSqliteFileOfAnotherProgramAndLeavesItUnchanged) {
    for (const QString& applicationId : {u"305419896"_s, u"0"_s}) {
        SCOPED_TRACE(applicationId.toStdString());
        const QString file = path(u"other-%1.sqlite"_s.arg(applicationId));
        ASSERT_TRUE(runRaw(file, {u"PRAGMA application_id = "_s + applicationId,
                                  u"CREATE TABLE accounts (id INTEGER PRIMARY KEY, owner TEXT)"_s,
                                  u"INSERT INTO accounts (owner) VALUES ('someone')"_s}));
        const QByteArray before = fileBytes(file);
        ASSERT_FALSE(before.isEmpty());
        auto db = Database::open(file);
        ASSERT_FALSE(db.has_value());
        EXPECT_NE(db.error().message.find("another program"), std::string::npos);
        EXPECT_EQ(fileBytes(file), before);
    }
}

TEST_F(DatabaseTest, RefusesADatabaseOfANewerVersionAndLeavesItUnchanged) {
    const QString file = path(u"newer.sqlite"_s);
    ASSERT_NE(openOrFail(file), nullptr);
    const int newer = Database::currentSchemaVersion() + 1;
    ASSERT_TRUE(runRaw(file, {u"PRAGMA user_version = %1"_s.arg(newer)}));
    const QByteArray before = fileBytes(file);
    auto db = Database::open(file);
    ASSERT_FALSE(db.has_value());
    EXPECT_EQ(db.error().message, "The database " +
                                      QFileInfo(file).absoluteFilePath().toStdString() +
                                      " was written by a newer version of RehabMotion (schema " +
                                      std::to_string(newer) + "); this version understands up to " +
                                      std::to_string(Database::currentSchemaVersion()) +
                                      ". Update RehabMotion to open it. It was not changed.");
    EXPECT_EQ(fileBytes(file), before);
}

TEST_F(DatabaseTest, RefusesAFolderAndAnEmptyPath) {
    auto folder = Database::open(m_dir.path());
    ASSERT_FALSE(folder.has_value());
    EXPECT_NE(folder.error().message.find(m_dir.path().toStdString()), std::string::npos);
    EXPECT_FALSE(Database::open(QString()).has_value());
}

TEST_F(DatabaseTest, TwoInstancesOnOneFileUseTheirOwnConnections) {
    const QString file = path(u"shared.sqlite"_s);
    auto writer = openOrFail(file);
    auto reader = openOrFail(file);
    ASSERT_NE(writer, nullptr);
    ASSERT_NE(reader, nullptr);
    ASSERT_TRUE(writer->patients().add(patientWithId(u"P-1"_s)).has_value());
    auto patients = reader->patients().all();
    ASSERT_TRUE(patients.has_value());
    EXPECT_EQ(patients->size(), 1u);
    writer.reset(); // closing one must leave the other working
    EXPECT_TRUE(reader->patients().all().has_value());
}

TEST(SessionKindTest, KeysRoundTrip) {
    for (const SessionKind kind : {SessionKind::Baseline, SessionKind::PreTreatment,
                                   SessionKind::PostTreatment, SessionKind::FollowUp}) {
        SessionKind back = SessionKind::Baseline;
        ASSERT_TRUE(rehab::storage::sessionKindFromKey(rehab::storage::sessionKindKey(kind), back));
        EXPECT_EQ(back, kind);
    }
    EXPECT_EQ(rehab::storage::sessionKindKey(SessionKind::PreTreatment), u"pre-treatment"_s);
    EXPECT_EQ(rehab::storage::sessionKindKey(SessionKind::FollowUp), u"follow-up"_s);
    // Any other key is a kind this version does not know: Unknown, which is never stored (its
    // key "unknown" is for display and export only, and does not parse back).
    for (const QString& other : {u"Baseline"_s, u"telehealth"_s, u"unknown"_s, QString()}) {
        SessionKind kind = SessionKind::FollowUp;
        EXPECT_FALSE(rehab::storage::sessionKindFromKey(other, kind)) << other.toStdString();
        EXPECT_EQ(kind, SessionKind::Unknown) << other.toStdString();
    }
    EXPECT_EQ(rehab::storage::sessionKindKey(SessionKind::Unknown), u"unknown"_s);
}

TEST(DefaultFilePathTest, IsInTheApplicationDataFolder) {
    QCoreApplication::setApplicationName(u"RehabMotion"_s);
    const QString file = Database::defaultFilePath();
    EXPECT_TRUE(file.endsWith(u"/RehabMotion/rehabmotion.sqlite"_s)) << file.toStdString();
    EXPECT_TRUE(QFileInfo(file).isAbsolute());
}

} // namespace
