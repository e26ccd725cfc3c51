// Schema 7: the recording protocol. A session's steps and their times round-trip through
// SessionRepository::add() and through a RecordingWriter; the protocol remembered per patient; each
// step's range over its own window of the stored angles; the comparison by protocol step, with a
// movement performed in one session only left without a change; and a schema 6 file migrating.
#include "rehab/motion/units.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"
#include "test_backends.h"

#include <QTemporaryDir>
#include <cmath>
#include <gtest/gtest.h>

using namespace Qt::StringLiterals;

namespace {

using namespace rehab::storage;
using rehab::motion::AngleChannel;
using rehab::motion::degToRad;
using rehab::motion::index;
using rehab::storage::testing::rawValue;
using rehab::storage::testing::runRawSql;

// The store keeps angles in steps of 0.01 deg (chunk codec), so a read-back extreme is within
// half of one step of what was written.
constexpr double kStoredAngleToleranceDeg = 0.005;

std::int64_t addPatient(Database& db, const QString& clinicId) {
    PatientRecord p;
    p.clinicId = clinicId;
    p.displayName = u"Pia Protocol"_s;
    p.heightM = 1.7;
    const auto id = db.patients().add(p);
    EXPECT_TRUE(id.has_value()) << id.error().message;
    return id.value_or(0);
}

/// A session of the patient stored with SessionRepository::add(), without angles.
SessionRecord sessionOf(std::int64_t patientId) {
    SessionRecord session;
    session.patientId = patientId;
    session.startedAtUtc = QDateTime::currentDateTimeUtc();
    session.exercise = u"import"_s;
    session.sourceDescription = u"test"_s;
    return session;
}

/// The elbow's and the knee's angle at time t of a session: the elbow bends 20 -> `elbowTopDeg`
/// and back during 0-4 s and rests at 5 deg afterwards; the knee rests at 3 deg until 4 s, then
/// bends 3 -> `kneeTopDeg` and back during 4-8 s. Each test reads its truth from these formulas.
double elbowDeg(double t, double elbowTopDeg) {
    if (t > 4.0)
        return 5.0;
    return 20.0 + (elbowTopDeg - 20.0) * std::sin(M_PI * t / 4.0);
}
double kneeDeg(double t, double kneeTopDeg) {
    if (t < 4.0)
        return 3.0;
    return 3.0 + (kneeTopDeg - 3.0) * std::sin(M_PI * (t - 4.0) / 4.0);
}

/// Records 8 s at 100 Hz through a RecordingWriter with `steps` as its protocol.
std::int64_t record(const QString& file, std::int64_t patientId, std::vector<ProtocolStep> steps,
                    double elbowTopDeg, double kneeTopDeg) {
    SessionRecord header;
    header.patientId = patientId;
    header.startedAtUtc = QDateTime::currentDateTimeUtc();
    header.sampleRateHz = 100.0;
    header.exercise = u"protocol"_s;
    header.sourceDescription = u"test"_s;
    for (ProtocolStep step : steps)
        header.protocol.push_back({step.movement, std::nullopt, std::nullopt});
    RecordingWriter writer(ConnectionSettings::sqlite(file));
    const auto id = writer.start(header);
    EXPECT_TRUE(id.has_value()) << id.error().message;
    std::vector<AngleFrame> frames;
    for (int i = 0; i <= 800; ++i) {
        const double t = i / 100.0;
        AngleFrame frame;
        frame.timeS = t;
        frame.anglesRad.fill(std::nan(""));
        frame.anglesRad[index(AngleChannel::ElbowRFlexion)] = degToRad(elbowDeg(t, elbowTopDeg));
        frame.anglesRad[index(AngleChannel::KneeRFlexion)] = degToRad(kneeDeg(t, kneeTopDeg));
        frames.push_back(frame);
    }
    writer.addAngleFrames(frames);
    writer.setProtocolSteps(std::move(steps));
    EXPECT_TRUE(writer.finish(8.0, {}).has_value());
    return id.value_or(0);
}

TEST(ProtocolStore, StepsAndTheirTimesRoundTripThroughAddSessionAndTheWriter) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(u"p.sqlite"_s);
    auto db = Database::open(file);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    const std::int64_t patientId = addPatient(**db, u"P-1"_s);

    SessionRecord session = sessionOf(patientId);
    session.protocol = {{u"shoulder_r_flexion"_s, 0.0, 12.5},
                        {u"elbow_r_flexion"_s, 12.5, 30.25},
                        {u"knee_r_flexion"_s, std::nullopt, std::nullopt}};
    const auto id = (*db)->sessions().add(session);
    ASSERT_TRUE(id.has_value()) << id.error().message;
    auto stored = (*db)->sessions().protocol(*id);
    ASSERT_TRUE(stored.has_value()) << stored.error().message;
    EXPECT_EQ(*stored, session.protocol);

    // The writer stores the protocol at start and its times at finish, in place of the first.
    const std::int64_t recorded =
        record(file, patientId, {{u"elbow_r_flexion"_s, 0.0, 4.0}, {u"knee_r_flexion"_s, 4.0, 8.0}},
               110.0, 80.0);
    stored = (*db)->sessions().protocol(recorded);
    ASSERT_TRUE(stored.has_value()) << stored.error().message;
    ASSERT_EQ(stored->size(), 2U);
    EXPECT_EQ((*stored)[1], (ProtocolStep{u"knee_r_flexion"_s, 4.0, 8.0}));

    // A session without a protocol has none; bad steps are refused and nothing is stored.
    session.protocol.clear();
    const auto plain = (*db)->sessions().add(session);
    ASSERT_TRUE(plain.has_value());
    EXPECT_TRUE((*db)->sessions().protocol(*plain)->empty());
    const auto before =
        rawValue(ConnectionSettings::sqlite(file), u"SELECT count(*) FROM sessions"_s);
    for (const ProtocolStep& bad :
         {ProtocolStep{u" "_s, 0.0, 1.0}, ProtocolStep{u"elbow_r_flexion"_s, 3.0, 2.0},
          ProtocolStep{u"elbow_r_flexion"_s, -1.0, 2.0},
          ProtocolStep{u"elbow_r_flexion"_s, std::nullopt, 2.0},
          ProtocolStep{u"elbow_r_flexion"_s, 0.0, std::nan("")}}) {
        session.protocol = {bad};
        const auto refused = (*db)->sessions().add(session);
        ASSERT_FALSE(refused.has_value());
        EXPECT_NE(refused.error().message.find("Step 1 of the protocol"), std::string::npos)
            << refused.error().message;
    }
    EXPECT_EQ(rawValue(ConnectionSettings::sqlite(file), u"SELECT count(*) FROM sessions"_s),
              before);
}

TEST(ProtocolStore, TheProtocolIsRememberedPerPatient) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(u"p.sqlite"_s);
    std::int64_t ada = 0;
    std::int64_t ben = 0;
    {
        auto db = Database::open(file);
        ASSERT_TRUE(db.has_value()) << db.error().message;
        ada = addPatient(**db, u"P-ADA"_s);
        ben = addPatient(**db, u"P-BEN"_s);
        ASSERT_TRUE(
            (*db)->patients().setProtocol(ada, {u"elbow_r_flexion"_s, u"knee_r_flexion"_s}));
        ASSERT_TRUE((*db)->patients().setProtocol(ada, {u"hip_l_flexion"_s, u"elbow_l_flexion"_s}));
        const auto twice =
            (*db)->patients().setProtocol(ben, {u"hip_l_flexion"_s, u"hip_l_flexion"_s});
        ASSERT_FALSE(twice.has_value());
        EXPECT_NE(twice.error().message.find("twice"), std::string::npos);
        EXPECT_FALSE((*db)->patients().setProtocol(ben, {u""_s}).has_value());
        EXPECT_FALSE((*db)->patients().setProtocol(999, {u"hip_l_flexion"_s}).has_value());
    }
    auto db = Database::open(file);
    ASSERT_TRUE(db.has_value());
    EXPECT_EQ((*db)->patients().protocol(ada).value(),
              (QStringList{u"hip_l_flexion"_s, u"elbow_l_flexion"_s}));
    EXPECT_TRUE((*db)->patients().protocol(ben).value().isEmpty());
    ASSERT_TRUE((*db)->patients().setProtocol(ada, {}));
    EXPECT_TRUE((*db)->patients().protocol(ada).value().isEmpty());
}

TEST(ProtocolStore, EachStepsRangeIsItsAngleOverItsOwnWindow) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(u"p.sqlite"_s);
    auto db = Database::open(file);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    const std::int64_t patientId = addPatient(**db, u"P-1"_s);
    // The knee step ends at 6 s: the knee's peak (at 6 s) is its window's last sample. A third
    // step was never reached.
    const std::int64_t id = record(file, patientId,
                                   {{u"elbow_r_flexion"_s, 0.0, 4.0},
                                    {u"knee_r_flexion"_s, 4.0, 6.0},
                                    {u"hip_r_flexion"_s, std::nullopt, std::nullopt}},
                                   110.0, 80.0);
    const auto ranges = (*db)->sessions().stepRanges(id);
    ASSERT_TRUE(ranges.has_value()) << ranges.error().message;
    ASSERT_EQ(ranges->size(), 3U);
    const AngleSummary& elbow = (*ranges)[0].summary;
    EXPECT_EQ(channelNameOf(elbow), u"elbow_r_flexion"_s);
    EXPECT_EQ(elbow.sampleCount, 401); // 0.00 ... 4.00 s at 100 Hz
    // The window holds the elbow's whole movement and not its later rest at 5 deg.
    EXPECT_NEAR(*elbow.minDeg(), 20.0, kStoredAngleToleranceDeg);
    EXPECT_NEAR(*elbow.maxDeg(), 110.0, kStoredAngleToleranceDeg);
    const AngleSummary& knee = (*ranges)[1].summary;
    EXPECT_EQ(knee.sampleCount, 201);
    EXPECT_NEAR(*knee.minDeg(), kneeDeg(4.0, 80.0), kStoredAngleToleranceDeg);
    EXPECT_NEAR(*knee.maxDeg(), 80.0, kStoredAngleToleranceDeg);
    ASSERT_TRUE(knee.shareOfNormalRange().has_value());
    // The step never reached has no range.
    EXPECT_EQ((*ranges)[2].summary.sampleCount, 0);
    EXPECT_FALSE((*ranges)[2].summary.minDeg().has_value());
}

TEST(ProtocolStore, SessionsWithProtocolsCompareByStepAndAMissingStepHasNoChange) {
    // Also: each row's step windows, a step's curve from its start, any angle's range in it.
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(u"p.sqlite"_s);
    auto db = Database::open(file);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    const std::int64_t patientId = addPatient(**db, u"P-1"_s);
    const std::int64_t before =
        record(file, patientId, {{u"elbow_r_flexion"_s, 0.0, 4.0}, {u"knee_r_flexion"_s, 4.0, 8.0}},
               80.0, 60.0);
    // After: the elbow only (the knee step left out of the protocol, though the knee moved).
    const std::int64_t after =
        record(file, patientId, {{u"elbow_r_flexion"_s, 0.0, 4.0}}, 110.0, 90.0);
    const auto comparison = (*db)->queries().compare(before, after);
    ASSERT_TRUE(comparison.has_value()) << comparison.error().message;
    EXPECT_TRUE(comparison->byProtocolStep);
    ASSERT_EQ(comparison->angles.size(), 2U);
    const AngleComparison& elbow = comparison->angles[0];
    EXPECT_EQ(elbow.channel, u"elbow_r_flexion"_s);
    // Ranges 60 -> 90 deg: +30 deg, +50 %. Tolerance: two stored extremes each.
    EXPECT_NEAR(elbow.before.rangeDeg(), 60.0, 2 * kStoredAngleToleranceDeg);
    EXPECT_NEAR(elbow.rangeChangeDeg, 30.0, 4 * kStoredAngleToleranceDeg);
    ASSERT_TRUE(elbow.rangeChangePercent.has_value());
    EXPECT_NEAR(*elbow.rangeChangePercent, 50.0, 0.05);
    const AngleComparison& knee = comparison->angles[1];
    EXPECT_EQ(knee.channel, u"knee_r_flexion"_s);
    EXPECT_NEAR(knee.before.rangeDeg(), 57.0, 2 * kStoredAngleToleranceDeg);
    EXPECT_EQ(knee.after.sampleCount, 0);
    EXPECT_EQ(knee.rangeChangeDeg, 0.0);
    EXPECT_FALSE(knee.rangeChangePercent.has_value());

    // Each row names the step it was measured over; the knee was not performed after.
    ASSERT_TRUE(knee.beforeStep.has_value());
    EXPECT_EQ(knee.beforeStep->stepIndex, 1);
    EXPECT_DOUBLE_EQ(knee.beforeStep->startS, 4.0);
    EXPECT_DOUBLE_EQ(knee.beforeStep->endS, 8.0);
    EXPECT_FALSE(knee.afterStep.has_value());
    ASSERT_TRUE(comparison->angles[0].afterStep.has_value());
    EXPECT_EQ(comparison->angles[0].afterStep->stepIndex, 0);

    // The knee's curve over its step: 4-8 s of the session as 0-4 s, the formula's values.
    const auto curve =
        (*db)->recordings().angleSeriesInWindow(before, u"knee_r_flexion"_s, 4.0, 8.0);
    ASSERT_TRUE(curve.has_value()) << curve.error().message;
    ASSERT_EQ(curve->timeS.size(), 401U); // 4.00 ... 8.00 s at 100 Hz
    // 1e-6 s: the store's time step, far below a sample period.
    EXPECT_NEAR(curve->timeS.front(), 0.0, 1e-6);
    EXPECT_NEAR(curve->timeS.back(), 4.0, 1e-6);
    for (std::size_t k = 0; k < curve->timeS.size(); k += 50) {
        EXPECT_NEAR(rehab::motion::radToDeg(curve->valuesRad[k]),
                    kneeDeg(4.0 + curve->timeS[k], 60.0), kStoredAngleToleranceDeg);
    }
    // Another angle's range during that step: the elbow rests at 5 deg from 4 s on.
    const auto elbowDuringKnee =
        (*db)->queries().rangeInWindow(before, u"elbow_r_flexion"_s, 4.5, 8.0);
    ASSERT_TRUE(elbowDuringKnee.has_value()) << elbowDuringKnee.error().message;
    EXPECT_EQ(elbowDuringKnee->sampleCount, 351);
    EXPECT_NEAR(*elbowDuringKnee->minDeg(), 5.0, kStoredAngleToleranceDeg);
    EXPECT_NEAR(*elbowDuringKnee->maxDeg(), 5.0, kStoredAngleToleranceDeg);
    // A window with no sample: no range.
    const auto empty = (*db)->queries().rangeInWindow(before, u"elbow_r_flexion"_s, 50.0, 60.0);
    ASSERT_TRUE(empty.has_value());
    EXPECT_EQ(empty->sampleCount, 0);
    EXPECT_FALSE(
        (*db)->recordings().angleSeriesInWindow(999, u"knee_r_flexion"_s, 0.0, 1.0).has_value());

    // Without a protocol on one side: the whole-session comparison of before.
    SessionRecord plain = sessionOf(patientId);
    auto elbowRange = rehab::motion::AngleSummary::of(AngleChannel::ElbowRFlexion);
    elbowRange.sampleCount = 10;
    elbowRange.minRad = degToRad(10.0);
    elbowRange.maxRad = degToRad(100.0);
    plain.ranges = {elbowRange};
    const auto plainId = (*db)->sessions().add(plain);
    ASSERT_TRUE(plainId.has_value()) << plainId.error().message;
    const auto mixed = (*db)->queries().compare(*plainId, after);
    ASSERT_TRUE(mixed.has_value()) << mixed.error().message;
    EXPECT_FALSE(mixed->byProtocolStep);
    for (const AngleComparison& angle : mixed->angles) {
        EXPECT_FALSE(angle.beforeStep || angle.afterStep) << angle.channel.toStdString();
    }
}

TEST(ProtocolStore, ASchema6FileMigratesAndItsSessionsHaveNoProtocol) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(u"v6.sqlite"_s);
    std::int64_t patientId = 0;
    std::int64_t sessionId = 0;
    {
        auto db = Database::open(file);
        ASSERT_TRUE(db.has_value()) << db.error().message;
        patientId = addPatient(**db, u"P-V6"_s);
        const auto id = (*db)->sessions().add(sessionOf(patientId));
        ASSERT_TRUE(id.has_value()) << id.error().message;
        sessionId = *id;
    }
    // Schema 6 is the current schema without the two protocol tables.
    const ConnectionSettings settings = ConnectionSettings::sqlite(file);
    ASSERT_TRUE(
        runRawSql(settings, {u"DROP TABLE session_protocol_steps"_s,
                             u"DROP TABLE patient_protocols"_s, u"PRAGMA user_version = 6"_s}));
    auto db = Database::open(file);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    EXPECT_EQ((*db)->schemaVersion(), 7);
    EXPECT_TRUE((*db)->backupFilePath().startsWith(file + u".schema6-backup-"_s));
    EXPECT_TRUE((*db)->sessions().protocol(sessionId).value().empty());
    EXPECT_TRUE((*db)->patients().protocol(patientId).value().isEmpty());
    ASSERT_TRUE((*db)->patients().setProtocol(patientId, {u"elbow_r_flexion"_s}));
    EXPECT_EQ((*db)->patients().protocol(patientId).value(), QStringList{u"elbow_r_flexion"_s});
    // Deleting the patient takes the protocol and the session's steps with it.
    ASSERT_TRUE((*db)->patients().remove(patientId).has_value());
    EXPECT_EQ(rawValue(settings, u"SELECT count(*) FROM patient_protocols"_s).toInt(), 0);
    EXPECT_EQ((*db)->integrityCheck().value_or(QString()).toStdString(), "ok");
}

} // namespace
