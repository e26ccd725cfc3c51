// The repository API on both backends: every test runs on a fresh SQLite file and on a fresh
// database of the PostgreSQL test server. Round trips of every entity, validation, SQL injection
// through every text field, search, comparison and trend, deletion with its preview, the audit log,
// pseudonymised export, and the recording writer with the recovery of a session it did not finish.
#include "rehab/motion/units.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"
#include "test_backends.h"

#include <QDateTime>
#include <QSignalSpy>
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>

using namespace Qt::StringLiterals;

namespace {

using namespace rehab::storage;
using rehab::motion::AngleChannel;
using rehab::motion::degToRad;
using rehab::storage::testing::TestDatabase;

// Degrees are stored as 8-byte doubles after one multiplication each way: exact to ~1e-14 deg;
// 1e-9 deg is far above that and far below anything clinical.
constexpr double kDoubleRoundTripDeg = 1e-9;
// Raw samples are stored as float32: relative error below 2^-24 (6e-8); 1e-6 of
// the value (plus 1e-6 absolute for values near 0) leaves room for the double -> float rounding.
constexpr double kFloatRelative = 1e-6;
// Angle series are stored in whole hundredths of a degree (chunk_codec.h, kAngleStepDeg): within
// half a step, 0.005 deg, plus 1e-9 deg of double arithmetic.
constexpr double kAngleToleranceRad = (0.005 + 1e-9) * rehab::motion::kRadPerDeg;
// Times are stored as microsecond offsets from the chunk start: within 0.5 us plus rounding.
constexpr double kTimeToleranceS = 0.6e-6;

bool nearFloat(double expected, double actual) {
    return std::abs(expected - actual) <= kFloatRelative * std::abs(expected) + 1e-6;
}

class StoreTest : public ::testing::TestWithParam<Backend> {
protected:
    void SetUp() override {
        m_database = std::make_unique<TestDatabase>(GetParam());
        if (const auto error = m_database->create())
            FAIL() << "No " << rehab::storage::testing::backendName(GetParam())
                   << " database for this test: " << *error;
        auto db = Database::open(settings());
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_db = std::move(*db);
        m_db->setClinician(u"Dr. Test"_s);
    }

    const ConnectionSettings& settings() const { return m_database->settings(); }

    PatientRecord patient(const QString& clinicId) const {
        PatientRecord p;
        p.clinicId = clinicId;
        p.displayName = u"Anna Example"_s;
        p.dateOfBirth = QDate(1961, 4, 23);
        p.sex = Sex::Female;
        p.heightM = 1.68;
        p.weightKg = 64.5;
        p.affectedSide = AffectedSide::Left;
        p.diagnosis = u"Distal radius fracture, left"_s;
        p.notes = u"Ümlauts and 中文 survive."_s;
        return p;
    }

    std::int64_t addPatient(const QString& clinicId) {
        auto id = m_db->patients().add(patient(clinicId));
        EXPECT_TRUE(id.has_value()) << id.error().message;
        return id.value_or(0);
    }

    static rehab::motion::AngleSummary range(AngleChannel channel, std::int64_t samples,
                                             double minDeg, double maxDeg, std::int64_t out) {
        rehab::motion::AngleSummary r = rehab::motion::AngleSummary::of(channel);
        r.sampleCount = samples;
        r.minRad = degToRad(minDeg);
        r.maxRad = degToRad(maxDeg);
        r.outOfRangeCount = out;
        return r;
    }

    SessionRecord session(std::int64_t patientId, const QDateTime& start,
                          double elbowMaxDeg) const {
        SessionRecord s;
        s.patientId = patientId;
        s.startedAtUtc = start;
        s.durationS = 61.5;
        s.kind = SessionKind::PreTreatment;
        s.exercise = u"Elbow flexion"_s;
        s.sourceDescription = u"Simulated sensor suit (2 nodes, simulated data)"_s;
        s.simulated = true;
        s.clinician = u"Dr. Test"_s;
        s.notes = u"Patient tired."_s;
        s.sampleRateHz = 100.0;
        SessionNode upper;
        upper.nodeId = 3;
        upper.nodeKey = u"AA:BB:CC:DD:EE:03"_s;
        upper.segment = u"upper_arm_r"_s;
        upper.qSegmentFromSensor = std::array<double, 4>{std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0};
        SessionNode fore;
        fore.nodeId = 4;
        fore.nodeKey = u"AA:BB:CC:DD:EE:04"_s;
        fore.segment = u"forearm_r"_s;
        s.nodes = {upper, fore};
        s.ranges = {range(AngleChannel::ElbowRFlexion, 6150, 2.5, elbowMaxDeg, 30),
                    range(AngleChannel::KneeLFlexion, 0, 0.0, 0.0, 0)};
        return s;
    }

    std::unique_ptr<TestDatabase> m_database;
    std::unique_ptr<Database> m_db;
};

QDateTime at(int day, int hour = 9) {
    return QDateTime(QDate(2026, 3, day), QTime(hour, 30, 0, 125), Qt::UTC);
}

TEST_P(StoreTest, OpensWithTheCurrentSchemaAndAgain) {
    EXPECT_EQ(m_db->schemaVersion(), Database::currentSchemaVersion());
    m_db.reset();
    auto again = Database::open(settings());
    ASSERT_TRUE(again.has_value()) << again.error().message;
    EXPECT_EQ((*again)->schemaVersion(), Database::currentSchemaVersion());
    EXPECT_TRUE((*again)->backupFilePath().isEmpty()); // nothing was migrated
}

TEST_P(StoreTest, PatientRoundTripWithEveryFieldAndUpdate) {
    const std::int64_t id = addPatient(u"P-0001"_s);
    auto read = m_db->patients().get(id);
    ASSERT_TRUE(read.has_value()) << read.error().message;
    const PatientRecord expected = patient(u"P-0001"_s);
    EXPECT_EQ(read->clinicId, expected.clinicId);
    EXPECT_EQ(read->displayName, expected.displayName);
    EXPECT_EQ(read->dateOfBirth, expected.dateOfBirth);
    EXPECT_EQ(read->sex, Sex::Female);
    EXPECT_DOUBLE_EQ(read->heightM, 1.68);
    ASSERT_TRUE(read->weightKg.has_value());
    EXPECT_DOUBLE_EQ(*read->weightKg, 64.5);
    EXPECT_EQ(read->affectedSide, AffectedSide::Left);
    EXPECT_EQ(read->diagnosis, expected.diagnosis);
    EXPECT_EQ(read->notes, expected.notes);

    PatientRecord changed = *read;
    changed.displayName = u"Anna Changed"_s;
    changed.weightKg.reset();
    changed.sex = Sex::Diverse;
    changed.affectedSide = AffectedSide::Both;
    changed.dateOfBirth = QDate();
    ASSERT_TRUE(m_db->patients().update(changed).has_value());
    auto reread = m_db->patients().get(id);
    ASSERT_TRUE(reread.has_value());
    EXPECT_EQ(reread->displayName, u"Anna Changed"_s);
    EXPECT_FALSE(reread->weightKg.has_value());
    EXPECT_FALSE(reread->dateOfBirth.isValid());
    EXPECT_EQ(reread->sex, Sex::Diverse);
    EXPECT_EQ(reread->affectedSide, AffectedSide::Both);

    auto all = m_db->patients().all();
    ASSERT_TRUE(all.has_value());
    ASSERT_EQ(all->size(), 1U);
    EXPECT_EQ(all->front().id, id);
}

TEST_P(StoreTest, RefusesInvalidPatientsNamingTheField) {
    const auto refused = [&](PatientRecord p, const std::string& message) {
        auto added = m_db->patients().add(p);
        ASSERT_FALSE(added.has_value());
        EXPECT_EQ(added.error().message, message);
    };
    PatientRecord p = patient(u"P-1"_s);
    p.clinicId = u"   "_s;
    refused(p, "Clinic ID is required.");
    p = patient(u"P-1"_s);
    p.displayName.clear();
    refused(p, "Name is required.");
    p = patient(u"P-1"_s);
    p.heightM = 2.6;
    refused(p, "Height must be between 0.5 and 2.5 m.");
    p.heightM = 0.49;
    refused(p, "Height must be between 0.5 and 2.5 m.");
    p = patient(u"P-1"_s);
    p.weightKg = 1.0;
    refused(p, "Weight must be between 2 and 400 kg.");
    p.weightKg = 401.0;
    refused(p, "Weight must be between 2 and 400 kg.");
    p = patient(u"P-1"_s);
    p.dateOfBirth = QDate::currentDate().addDays(1);
    refused(p, "Date of birth cannot be in the future.");
    p.dateOfBirth = QDate(1899, 12, 31);
    refused(p, "Date of birth cannot be before 1900.");
    auto all = m_db->patients().all();
    ASSERT_TRUE(all.has_value());
    EXPECT_TRUE(all->empty());

    addPatient(u"P-1"_s);
    auto again = m_db->patients().add(patient(u" P-1 "_s));
    ASSERT_FALSE(again.has_value());
    EXPECT_EQ(again.error().message, "A patient with clinic ID P-1 already exists.");
}

TEST_P(StoreTest, SessionRoundTripWithSetupCalibrationsAndSummaries) {
    const std::int64_t patientId = addPatient(u"P-2"_s);
    rehab::motion::SensorCalibration calibration;
    calibration.nodeKey = "AA:BB:CC:DD:EE:03";
    calibration.calibratedAtUnixMs = 1767225600123;
    auto calibrationId = m_db->calibrations().add(calibration);
    ASSERT_TRUE(calibrationId.has_value()) << calibrationId.error().message;

    SessionRecord s = session(patientId, at(2), 118.25);
    s.nodes[0].calibrationId = *calibrationId;
    auto id = m_db->sessions().add(s);
    ASSERT_TRUE(id.has_value()) << id.error().message;
    auto read = m_db->sessions().get(*id);
    ASSERT_TRUE(read.has_value()) << read.error().message;
    EXPECT_EQ(read->startedAtUtc, s.startedAtUtc);
    EXPECT_DOUBLE_EQ(read->durationS, 61.5);
    EXPECT_EQ(read->kind, SessionKind::PreTreatment);
    EXPECT_EQ(read->exercise, s.exercise);
    EXPECT_EQ(read->sourceDescription, s.sourceDescription);
    EXPECT_TRUE(read->simulated);
    EXPECT_EQ(read->clinician, s.clinician);
    EXPECT_EQ(read->notes, s.notes);
    EXPECT_EQ(read->status, SessionStatus::Complete);
    EXPECT_DOUBLE_EQ(read->sampleRateHz, 100.0);
    ASSERT_EQ(read->nodes.size(), 2U);
    EXPECT_EQ(read->nodes[0].nodeId, 3);
    EXPECT_EQ(read->nodes[0].nodeKey, s.nodes[0].nodeKey);
    EXPECT_EQ(read->nodes[0].segment, u"upper_arm_r"_s);
    EXPECT_EQ(read->nodes[0].calibrationId, *calibrationId);
    ASSERT_TRUE(read->nodes[0].qSegmentFromSensor.has_value());
    EXPECT_DOUBLE_EQ((*read->nodes[0].qSegmentFromSensor)[0], std::sqrt(0.5));
    EXPECT_FALSE(read->nodes[1].calibrationId.has_value());
    EXPECT_FALSE(read->nodes[1].qSegmentFromSensor.has_value());

    ASSERT_EQ(read->ranges.size(), 2U);
    EXPECT_EQ(read->ranges[0].channel, AngleChannel::ElbowRFlexion);
    EXPECT_NEAR(rehab::motion::radToDeg(read->ranges[0].maxRad), 118.25, kDoubleRoundTripDeg);
    ASSERT_EQ(read->summaries.size(), 2U);
    const AngleSummary& elbow = read->summaries[0];
    EXPECT_EQ(channelNameOf(elbow), u"elbow_r_flexion"_s);
    ASSERT_TRUE(elbow.minDeg() && elbow.maxDeg() && elbow.shareOfNormalRange() &&
                elbow.outOfRangeS);
    EXPECT_NEAR(elbow.rangeDeg(), 118.25 - 2.5, kDoubleRoundTripDeg);
    // The column keeps the share as written; the share read back is the extremes' (118.25 - 2.5
    // of AAOS elbow 0-150), the same number.
    EXPECT_NEAR(*elbow.shareOfNormalRange(), (118.25 - 2.5) / 150.0, 1e-12);
    EXPECT_NEAR(*elbow.outOfRangeS, 30.0 / 100.0, 1e-12);
    const AngleSummary& knee = read->summaries[1];
    EXPECT_EQ(channelNameOf(knee), u"knee_l_flexion"_s);
    EXPECT_FALSE(knee.minDeg().has_value()); // nothing recorded: NULL, not 0
}

TEST_P(StoreTest, NodeCalibrationsKeepTheirHistoryAndTheLatestIsFound) {
    rehab::motion::SensorCalibration older;
    older.nodeKey = "sim-3";
    older.calibratedAtUnixMs = 1000;
    older.gyro.estimated = true;
    older.gyro.biasRadPerS = {0.0123456789012345, -1e-5, 3.0 / 7.0};
    older.gyro.restDurationS = 5.25;
    older.gyro.residualStdRadPerS = {1e-4, 2e-4, 3e-4};
    older.acc.fitted = true;
    older.acc.offsetMPerS2 = {0.1, -0.2, 0.3};
    older.acc.scale << 1.01, 0.002, -0.003, 0.004, 0.99, 0.006, -0.007, 0.008, 1.0 / 3.0;
    older.acc.staticPoseCount = 6;
    older.acc.residualMPerS2 = 0.021;
    older.mag.fitted = true;
    older.mag.hardIronMicroT = {12.5, -3.25, 7.0};
    older.mag.softIron = Eigen::Matrix3d::Identity() * 1.1;
    older.mag.fieldStrengthMicroT = 48.7;
    older.mag.residualPercent = 1.5;
    older.mag.coverageFraction = 0.83;
    older.mag.conditionNumber = 12.0;
    older.mag.sampleCount = 4321;
    rehab::motion::SensorCalibration newer = older;
    newer.calibratedAtUnixMs = 2000;
    newer.gyro.biasRadPerS.x() = -0.5;
    rehab::motion::SensorCalibration otherNode = older;
    otherNode.nodeKey = "sim-4";
    otherNode.calibratedAtUnixMs = 5000;
    ASSERT_TRUE(m_db->calibrations().add(newer).has_value());
    auto olderId = m_db->calibrations().add(older);
    ASSERT_TRUE(olderId.has_value());
    ASSERT_TRUE(m_db->calibrations().add(otherNode).has_value());

    auto latest = m_db->calibrations().latest(u"sim-3"_s);
    ASSERT_TRUE(latest.has_value()) << latest.error().message;
    ASSERT_TRUE(latest->has_value());
    EXPECT_EQ((*latest)->calibration.calibratedAtUnixMs, 2000);
    EXPECT_EQ((*latest)->calibration.gyro.biasRadPerS.x(), -0.5);

    auto stored = m_db->calibrations().get(*olderId);
    ASSERT_TRUE(stored.has_value()) << stored.error().message;
    const rehab::motion::SensorCalibration& c = stored->calibration;
    // JSON keeps doubles exactly (shortest round-trip text), so equality, not a tolerance.
    EXPECT_EQ(c.nodeKey, "sim-3");
    EXPECT_EQ(c.gyro.biasRadPerS, older.gyro.biasRadPerS);
    EXPECT_EQ(c.gyro.residualStdRadPerS, older.gyro.residualStdRadPerS);
    EXPECT_EQ(c.gyro.restDurationS, older.gyro.restDurationS);
    EXPECT_EQ(c.acc.scale, older.acc.scale);
    EXPECT_EQ(c.acc.offsetMPerS2, older.acc.offsetMPerS2);
    EXPECT_EQ(c.acc.staticPoseCount, 6);
    EXPECT_EQ(c.mag.softIron, older.mag.softIron);
    EXPECT_EQ(c.mag.hardIronMicroT, older.mag.hardIronMicroT);
    EXPECT_EQ(c.mag.sampleCount, 4321);
    EXPECT_EQ(c.mag.coverageFraction, 0.83);
    EXPECT_TRUE(c.gyro.estimated && c.acc.fitted && c.mag.fitted);

    auto history = m_db->calibrations().history(u"sim-3"_s);
    ASSERT_TRUE(history.has_value());
    ASSERT_EQ(history->size(), 2U);
    EXPECT_EQ((*history)[0].calibration.calibratedAtUnixMs, 2000);
    EXPECT_EQ((*history)[1].calibration.calibratedAtUnixMs, 1000);
    auto none = m_db->calibrations().latest(u"unknown-node"_s);
    ASSERT_TRUE(none.has_value());
    EXPECT_FALSE(none->has_value());
    rehab::motion::SensorCalibration nameless;
    EXPECT_FALSE(m_db->calibrations().add(nameless).has_value());
}

std::vector<rehab::motion::NodeSample> samplesOf(rehab::motion::NodeId node, double fromS,
                                                 int count, double rateHz) {
    std::vector<rehab::motion::NodeSample> out;
    for (int i = 0; i < count; ++i) {
        rehab::motion::NodeSample s;
        s.nodeId = node;
        s.sample.timeS = fromS + i / rateHz;
        const double t = s.sample.timeS;
        s.sample.gyrRadPerS = {std::sin(t), 0.1 * node, -0.01 * i};
        s.sample.accMPerS2 = {0.05, 9.81 + 0.01 * std::cos(t), -0.2};
        s.sample.magMicroT = {20.0 + node, -5.0, 40.0 + t};
        out.push_back(s);
    }
    return out;
}

TEST_P(StoreTest, RecordingWriterStoresSamplesAnglesMarkersAndGaps) {
    const std::int64_t patientId = addPatient(u"P-3"_s);
    SessionRecord header = session(patientId, QDateTime::currentDateTimeUtc(), 90.0);
    header.ranges.clear();
    RecordingWriter writer(settings());
    QSignalSpy committed(&writer, &RecordingWriter::batchCommitted);
    auto sessionId = writer.start(header);
    ASSERT_TRUE(sessionId.has_value()) << sessionId.error().message;

    // Node 3: 2.5 s at 100 Hz, then 0.5 s missing (a gap), then 1 s more; node 4: 3 s.
    auto first = samplesOf(3, 10.0, 250, 100.0);
    auto later = samplesOf(3, 13.0, 100, 100.0);
    auto other = samplesOf(4, 10.0, 300, 100.0);
    writer.addSamples(first);
    writer.addSamples(other);
    std::vector<AngleFrame> frames;
    for (int i = 0; i < 300; ++i) {
        AngleFrame frame;
        frame.timeS = 10.0 + i / 100.0;
        frame.anglesRad[rehab::motion::index(AngleChannel::ElbowRFlexion)] =
            degToRad(10.0 + 100.0 * std::sin(i / 50.0));
        frames.push_back(frame);
    }
    writer.addAngleFrames(frames);
    writer.addMarker(11.0, u"start of flexion"_s);
    ASSERT_TRUE(writer.flush().has_value());
    writer.addSamples(later);
    writer.addMarker(12.5, u"pain reported"_s);
    EXPECT_EQ(m_db->sessions().get(*sessionId)->status, SessionStatus::Recording);
    // Six-axis heading anchors (stored by finish); the one with a NaN is left out.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    writer.setHeadingAnchors({{3, 14.0, {0.5, 0.5, 0.5, 0.5}},
                              {4, 10.0, {0.0, 0.0, 0.0, 1.0}},
                              {4, 14.0, {nan, 0.0, 0.0, 0.0}}});
    auto finished = writer.finish(4.0, {range(AngleChannel::ElbowRFlexion, 300, -90.0, 110.0, 0)});
    ASSERT_TRUE(finished.has_value()) << finished.error().message;
    EXPECT_EQ(writer.state(), RecordingWriter::State::Finished);
    EXPECT_GE(committed.count(), 2);
    EXPECT_EQ(writer.stats().committedSamples, 650);

    auto read = m_db->sessions().get(*sessionId);
    ASSERT_TRUE(read.has_value());
    EXPECT_EQ(read->status, SessionStatus::Complete);
    EXPECT_DOUBLE_EQ(read->durationS, 4.0);
    ASSERT_EQ(read->ranges.size(), 1U);

    auto node3 = m_db->recordings().rawSamples(*sessionId, 3);
    ASSERT_TRUE(node3.has_value()) << node3.error().message;
    ASSERT_EQ(node3->size(), 350U);
    for (std::size_t i = 0; i < node3->size(); ++i) {
        const auto& expected = i < 250 ? first[i].sample : later[i - 250].sample;
        const auto& got = (*node3)[i].sample;
        ASSERT_NEAR(got.timeS, expected.timeS, kTimeToleranceS) << i;
        for (int axis = 0; axis < 3; ++axis) {
            ASSERT_TRUE(nearFloat(expected.gyrRadPerS[axis], got.gyrRadPerS[axis])) << i;
            ASSERT_TRUE(nearFloat(expected.accMPerS2[axis], got.accMPerS2[axis])) << i;
            ASSERT_TRUE(nearFloat(expected.magMicroT[axis], got.magMicroT[axis])) << i;
        }
    }
    auto info = m_db->recordings().info(*sessionId);
    ASSERT_TRUE(info.has_value());
    ASSERT_EQ(info->size(), 2U);
    EXPECT_EQ((*info)[1].sampleCount, 300);
    // Chunks hold at most 1 s of session time: 3 s of node 4 need at least 3 chunks.
    EXPECT_GE((*info)[1].chunkCount, 3);

    auto gaps = m_db->recordings().gaps(*sessionId);
    ASSERT_TRUE(gaps.has_value());
    ASSERT_EQ(gaps->size(), 1U);
    EXPECT_EQ(gaps->front().nodeId, 3);
    EXPECT_NEAR(gaps->front().fromS, 12.49, 1e-9);
    EXPECT_NEAR(gaps->front().toS, 13.0, 1e-9);

    auto markers = m_db->recordings().markers(*sessionId);
    ASSERT_TRUE(markers.has_value());
    ASSERT_EQ(markers->size(), 2U);
    EXPECT_EQ(markers->at(1).label, u"pain reported"_s);
    EXPECT_DOUBLE_EQ(markers->at(0).timeS, 11.0);

    auto anchors = m_db->recordings().headingAnchors(*sessionId);
    ASSERT_TRUE(anchors.has_value()) << anchors.error().message;
    ASSERT_EQ(anchors->size(), 2U); // in time order
    EXPECT_EQ(anchors->at(0).nodeId, 4);
    EXPECT_DOUBLE_EQ(anchors->at(0).qWorldFromSensor[3], 1.0);
    EXPECT_EQ(anchors->at(1).nodeId, 3);
    EXPECT_DOUBLE_EQ(anchors->at(1).timeS, 14.0);
    EXPECT_DOUBLE_EQ(anchors->at(1).qWorldFromSensor[0], 0.5);

    auto elbow = m_db->recordings().angleSeries(*sessionId, u"elbow_r_flexion"_s);
    ASSERT_TRUE(elbow.has_value()) << elbow.error().message;
    ASSERT_EQ(elbow->valuesRad.size(), 300U);
    for (std::size_t i = 0; i < 300; ++i) {
        ASSERT_NEAR(elbow->timeS[i], frames[i].timeS, kTimeToleranceS);
        ASSERT_NEAR(elbow->valuesRad[i],
                    frames[i].anglesRad[rehab::motion::index(AngleChannel::ElbowRFlexion)],
                    kAngleToleranceRad);
    }
}

TEST_P(StoreTest, AWriterFedFasterThanRealTimeCommitsWithoutWaitingForItsInterval) {
    // An hour-long interval: only a full queue (20,000 samples; a 500 ms interval of real time
    // holds at most 1,500) can make it commit before finish(). Below that it waits.
    const std::int64_t patientId = addPatient(u"P-7"_s);
    RecordingWriterOptions options;
    options.commitIntervalMs = 3600 * 1000;
    RecordingWriter writer(settings(), options);
    QSignalSpy committed(&writer, &RecordingWriter::batchCommitted);
    ASSERT_TRUE(writer.start(session(patientId, QDateTime::currentDateTimeUtc(), 90.0)));
    writer.addSamples(samplesOf(3, 0.0, 19000, 100.0));
    EXPECT_FALSE(committed.wait(500)) << "committed before its interval with a small queue";
    writer.addSamples(samplesOf(4, 0.0, 1000, 100.0));
    ASSERT_TRUE(committed.wait(10000)) << "a full queue waited for the interval";
    EXPECT_EQ(writer.stats().committedSamples, 20000U);
    ASSERT_TRUE(writer.finish(190.0, {}).has_value());
}

TEST_P(StoreTest, AWriterStoppedWithoutFinishingLeavesAnInterruptedSessionWithItsData) {
    const std::int64_t patientId = addPatient(u"P-4"_s);
    SessionRecord header = session(patientId, QDateTime::currentDateTimeUtc(), 90.0);
    std::int64_t sessionId = 0;
    {
        RecordingWriter writer(settings());
        auto id = writer.start(header);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        sessionId = *id;
        writer.addSamples(samplesOf(3, 0.0, 120, 100.0));
        ASSERT_TRUE(writer.flush().has_value());
    } // destroyed while recording
    auto read = m_db->sessions().get(sessionId);
    ASSERT_TRUE(read.has_value());
    EXPECT_EQ(read->status, SessionStatus::Interrupted);
    auto samples = m_db->recordings().rawSamples(sessionId, 3);
    ASSERT_TRUE(samples.has_value());
    EXPECT_EQ(samples->size(), 120U);
}

TEST_P(StoreTest, SqlInjectionThroughEveryTextFieldIsStoredAsText) {
    const QString evil = u"x'); DROP TABLE patients; --"_s;
    const QString evil2 = u"\" OR 1=1; DELETE FROM sessions; /*"_s;
    PatientRecord p = patient(evil);
    p.displayName = evil2;
    p.diagnosis = evil;
    p.notes = evil2;
    auto patientId = m_db->patients().add(p);
    ASSERT_TRUE(patientId.has_value()) << patientId.error().message;
    SessionRecord s = session(*patientId, at(3), 100.0);
    s.exercise = evil;
    s.sourceDescription = evil2;
    s.clinician = evil;
    s.notes = evil2;
    s.nodes[0].nodeKey = evil;
    s.nodes[0].segment = evil2;
    auto sessionId = m_db->sessions().add(s);
    ASSERT_TRUE(sessionId.has_value()) << sessionId.error().message;
    rehab::motion::SensorCalibration calibration;
    calibration.nodeKey = evil.toStdString();
    ASSERT_TRUE(m_db->calibrations().add(calibration).has_value());
    m_db->setClinician(evil2);

    RecordingWriter writer(settings());
    SessionRecord recorded = session(*patientId, QDateTime::currentDateTimeUtc(), 90.0);
    recorded.notes = evil;
    auto recordedId = writer.start(recorded);
    ASSERT_TRUE(recordedId.has_value()) << recordedId.error().message;
    writer.addMarker(1.0, evil);
    ASSERT_TRUE(writer.finish(1.0, {}).has_value());

    auto read = m_db->patients().get(*patientId);
    ASSERT_TRUE(read.has_value()) << read.error().message;
    EXPECT_EQ(read->clinicId, evil);
    EXPECT_EQ(read->displayName, evil2);
    EXPECT_EQ(read->diagnosis, evil);
    EXPECT_EQ(read->notes, evil2);
    auto sessions = m_db->sessions().ofPatient(*patientId);
    ASSERT_TRUE(sessions.has_value()) << sessions.error().message;
    ASSERT_EQ(sessions->size(), 2U);
    const SessionRecord& stored = sessions->at(1);
    EXPECT_EQ(stored.exercise, evil);
    EXPECT_EQ(stored.sourceDescription, evil2);
    EXPECT_EQ(stored.clinician, evil);
    EXPECT_EQ(stored.notes, evil2);
    EXPECT_EQ(stored.nodes[0].nodeKey, evil);
    EXPECT_EQ(stored.nodes[0].segment, evil2);
    EXPECT_EQ(sessions->at(0).notes, evil);
    auto markers = m_db->recordings().markers(*recordedId);
    ASSERT_TRUE(markers.has_value());
    EXPECT_EQ(markers->at(0).label, evil);
    EXPECT_TRUE(m_db->calibrations().latest(evil)->has_value());
    EXPECT_TRUE(m_db->queries().trend(*patientId, evil).has_value());
    EXPECT_TRUE(m_db->patients().search(evil).has_value());
    EXPECT_TRUE(m_db->patients().search(evil2).has_value());
    auto audit = m_db->audit().entries(*patientId);
    ASSERT_TRUE(audit.has_value());
    EXPECT_EQ(audit->front().clinician, evil2);
    EXPECT_EQ(audit->front().patientClinicId, evil);
    // Every table is still there and whole.
    auto all = m_db->patients().all();
    ASSERT_TRUE(all.has_value());
    EXPECT_EQ(all->size(), 1U);
}

TEST_P(StoreTest, SearchFindsPatientsByWordPrefixesOfEveryTextField) {
    PatientRecord a = patient(u"P-2026-0042"_s);
    a.displayName = u"Maria Gonzalez"_s;
    a.diagnosis = u"Frozen shoulder"_s;
    a.notes = u"Prefers mornings"_s;
    PatientRecord b = patient(u"P-2026-0107"_s);
    b.displayName = u"Mario Rossi"_s;
    b.diagnosis = u"Knee replacement"_s;
    b.notes = QString();
    auto idA = m_db->patients().add(a);
    auto idB = m_db->patients().add(b);
    ASSERT_TRUE(idA && idB);
    const auto ids = [&](const QString& text) {
        auto found = m_db->patients().search(text);
        EXPECT_TRUE(found.has_value()) << (found ? std::string() : found.error().message);
        std::vector<std::int64_t> out;
        for (const PatientRecord& p : found.value_or(std::vector<PatientRecord>{}))
            out.push_back(p.id);
        std::sort(out.begin(), out.end());
        return out;
    };
    EXPECT_EQ(ids(u"mari"_s), (std::vector<std::int64_t>{*idA, *idB}));
    EXPECT_EQ(ids(u"MARIA"_s), std::vector<std::int64_t>{*idA});
    EXPECT_EQ(ids(u"mar gonz"_s), std::vector<std::int64_t>{*idA});
    EXPECT_EQ(ids(u"shoulder"_s), std::vector<std::int64_t>{*idA});
    EXPECT_EQ(ids(u"morn"_s), std::vector<std::int64_t>{*idA});
    EXPECT_EQ(ids(u"knee rossi"_s), std::vector<std::int64_t>{*idB});
    EXPECT_EQ(ids(u"0107"_s), std::vector<std::int64_t>{*idB});
    EXPECT_TRUE(ids(u"maria rossi"_s).empty());
    EXPECT_TRUE(ids(u"  "_s).empty());
    // The index follows updates and deletions.
    PatientRecord renamed = *m_db->patients().get(*idB);
    renamed.displayName = u"Luigi Verdi"_s;
    ASSERT_TRUE(m_db->patients().update(renamed).has_value());
    EXPECT_EQ(ids(u"mari"_s), std::vector<std::int64_t>{*idA});
    EXPECT_EQ(ids(u"luigi"_s), std::vector<std::int64_t>{*idB});
    ASSERT_TRUE(m_db->patients().remove(*idA).has_value());
    EXPECT_TRUE(ids(u"maria"_s).empty());
}

TEST_P(StoreTest, AJointThatBarelyMovedGetsNoPercentageChange) {
    // 0.1 deg of range before and 0.13 after is measurement noise; "+30 %" would mislead. The
    // threshold is motion::kMinRangeForRelativeChangeDeg (5 deg); just above it, a percentage.
    const std::int64_t patientId = addPatient(u"P-6"_s);
    auto before = m_db->sessions().add(session(patientId, at(1), 2.6)); // range 0.1 deg
    auto after = m_db->sessions().add(session(patientId, at(2), 2.63)); // range 0.13 deg
    auto wider = m_db->sessions().add(session(patientId, at(3), 7.6));  // range 5.1 deg
    ASSERT_TRUE(before && after && wider);
    auto noise = m_db->queries().compare(*before, *after);
    ASSERT_TRUE(noise.has_value()) << noise.error().message;
    ASSERT_EQ(noise->angles.size(), 1U);
    EXPECT_NEAR(noise->angles.front().rangeChangeDeg, 0.03, kDoubleRoundTripDeg);
    EXPECT_FALSE(noise->angles.front().rangeChangePercent.has_value());
    auto measured = m_db->queries().compare(*wider, *after);
    ASSERT_TRUE(measured.has_value()) << measured.error().message;
    ASSERT_TRUE(measured->angles.front().rangeChangePercent.has_value());
    EXPECT_NEAR(*measured->angles.front().rangeChangePercent, 100.0 * (0.13 - 5.1) / 5.1, 1e-6);
}

TEST_P(StoreTest, ComparesTwoSessionsAndDrawsTheTrendOfOneAngle) {
    const std::int64_t patientId = addPatient(u"P-5"_s);
    auto before = m_db->sessions().add(session(patientId, at(1), 90.0));
    SessionRecord laterSession = session(patientId, at(8), 120.0);
    laterSession.kind = SessionKind::PostTreatment;
    laterSession.ranges[0].minRad = degToRad(0.5);
    auto after = m_db->sessions().add(laterSession);
    auto middle = m_db->sessions().add(session(patientId, at(4), 100.0));
    ASSERT_TRUE(before && after && middle);

    auto comparison = m_db->queries().compare(*before, *after);
    ASSERT_TRUE(comparison.has_value()) << comparison.error().message;
    ASSERT_EQ(comparison->angles.size(), 1U); // the knee was not measured
    const AngleComparison& elbow = comparison->angles.front();
    EXPECT_EQ(elbow.channel, u"elbow_r_flexion"_s);
    // Before: 2.5-90 (87.5 deg); after: 0.5-120 (119.5 deg); +32 deg = +36.571...%.
    EXPECT_NEAR(elbow.rangeChangeDeg, 32.0, kDoubleRoundTripDeg);
    ASSERT_TRUE(elbow.rangeChangePercent.has_value());
    EXPECT_NEAR(*elbow.rangeChangePercent, 100.0 * 32.0 / 87.5, 1e-9);
    EXPECT_NEAR(elbow.minChangeDeg, -2.0, kDoubleRoundTripDeg);
    EXPECT_NEAR(elbow.maxChangeDeg, 30.0, kDoubleRoundTripDeg);

    auto trend = m_db->queries().trend(patientId, u"elbow_r_flexion"_s);
    ASSERT_TRUE(trend.has_value()) << trend.error().message;
    ASSERT_EQ(trend->size(), 3U);
    EXPECT_EQ((*trend)[0].sessionId, *before);
    EXPECT_EQ((*trend)[1].sessionId, *middle);
    EXPECT_EQ((*trend)[2].sessionId, *after);
    EXPECT_EQ((*trend)[2].kind, SessionKind::PostTreatment);
    EXPECT_NEAR(*(*trend)[1].summary.maxDeg(), 100.0, kDoubleRoundTripDeg);
    auto knee = m_db->queries().trend(patientId, u"knee_l_flexion"_s);
    ASSERT_TRUE(knee.has_value());
    EXPECT_TRUE(knee->empty()); // never measured

    const std::int64_t otherPatient = addPatient(u"P-6"_s);
    auto foreign = m_db->sessions().add(session(otherPatient, at(2), 80.0));
    ASSERT_TRUE(foreign.has_value());
    EXPECT_FALSE(m_db->queries().compare(*before, *foreign).has_value());
    EXPECT_FALSE(m_db->queries().compare(*before, 987654).has_value());
}

TEST_P(StoreTest, DeletingAPatientSaysWhatFirstThenDeletesAllOfTheirData) {
    const std::int64_t patientId = addPatient(u"P-7"_s);
    const std::int64_t keptPatient = addPatient(u"P-8"_s);
    ASSERT_TRUE(m_db->sessions().add(session(patientId, at(1), 90.0)).has_value());
    auto kept = m_db->sessions().add(session(keptPatient, at(1), 90.0));
    ASSERT_TRUE(kept.has_value());
    RecordingWriter writer(settings());
    auto recorded = writer.start(session(patientId, QDateTime::currentDateTimeUtc(), 90.0));
    ASSERT_TRUE(recorded.has_value());
    writer.addSamples(samplesOf(3, 0.0, 150, 100.0));
    writer.addMarker(0.5, u"m"_s);
    ASSERT_TRUE(writer.finish(1.5, {}).has_value());

    auto preview = m_db->patients().deletionPreview(patientId);
    ASSERT_TRUE(preview.has_value()) << preview.error().message;
    EXPECT_EQ(preview->clinicId, u"P-7"_s);
    EXPECT_EQ(preview->sessionCount, 2);
    EXPECT_EQ(preview->sampleCount, 150);
    EXPECT_GE(preview->sampleChunkCount, 2);
    EXPECT_EQ(preview->markerCount, 1);
    // The preview deletes nothing.
    EXPECT_TRUE(m_db->patients().get(patientId).has_value());

    auto deleted = m_db->patients().remove(patientId);
    ASSERT_TRUE(deleted.has_value()) << deleted.error().message;
    EXPECT_EQ(deleted->sessionCount, 2);
    EXPECT_FALSE(m_db->patients().get(patientId).has_value());
    EXPECT_FALSE(m_db->sessions().get(*recorded).has_value());
    auto samples = m_db->recordings().info(*recorded);
    ASSERT_TRUE(samples.has_value());
    EXPECT_TRUE(samples->empty());
    EXPECT_EQ(
        rehab::storage::testing::rawValue(settings(), u"SELECT count(*) FROM markers"_s).toInt(),
        0);
    EXPECT_EQ(rehab::storage::testing::rawValue(settings(), u"SELECT count(*) FROM session_nodes"_s)
                  .toInt(),
              2); // P-8's
    EXPECT_TRUE(m_db->sessions().get(*kept).has_value());

    auto audit = m_db->audit().entries(patientId);
    ASSERT_TRUE(audit.has_value());
    ASSERT_FALSE(audit->empty());
    EXPECT_EQ(audit->front().action, u"delete"_s);
    // Only the internal number stays (issue 18): the clinic id identifies the patient outside
    // this database, so it is blanked in every entry of theirs.
    EXPECT_EQ(audit->front().patientId, patientId);
    for (const auto& entry : *audit) {
        EXPECT_TRUE(entry.patientClinicId.isEmpty()) << entry.detail.toStdString();
    }
    EXPECT_EQ(audit->front().clinician, u"Dr. Test"_s);
    EXPECT_FALSE(m_db->patients().remove(patientId).has_value());
}

TEST_P(StoreTest, EveryViewAndExportIsAuditedAndAnExportCanBePseudonymised) {
    const std::int64_t patientId = addPatient(u"P-9"_s);
    SessionRecord s = session(patientId, at(2), 95.0);
    auto sessionId = m_db->sessions().add(s);
    ASSERT_TRUE(sessionId.has_value());
    auto before = m_db->audit().entries(patientId);
    ASSERT_TRUE(before.has_value());
    const std::size_t initial = before->size();

    m_db->setClinician(u"Dr. Audit"_s);
    ASSERT_TRUE(m_db->patients().get(patientId).has_value());
    ASSERT_TRUE(m_db->sessions().ofPatient(patientId).has_value());
    ASSERT_TRUE(m_db->queries().trend(patientId, u"elbow_r_flexion"_s).has_value());
    auto exported = m_db->queries().exportPatient(patientId, ExportPrivacy::Pseudonymised);
    ASSERT_TRUE(exported.has_value()) << exported.error().message;
    auto identified = m_db->queries().exportPatient(patientId, ExportPrivacy::Identified);
    ASSERT_TRUE(identified.has_value());

    auto after = m_db->audit().entries(patientId);
    ASSERT_TRUE(after.has_value());
    ASSERT_EQ(after->size(), initial + 5);
    QStringList actions;
    for (std::size_t i = 0; i < 5; ++i) {
        const AuditEntry& e = (*after)[i];
        actions << e.action;
        EXPECT_EQ(e.clinician, u"Dr. Audit"_s);
        EXPECT_EQ(e.patientClinicId, u"P-9"_s);
        EXPECT_LE(std::abs(e.atUtc.secsTo(QDateTime::currentDateTimeUtc())), 60);
    }
    EXPECT_EQ(actions, (QStringList{u"export"_s, u"export"_s, u"view"_s, u"view"_s, u"view"_s}));

    EXPECT_EQ(exported->patient.clinicId, u"P-9"_s);
    EXPECT_TRUE(exported->patient.displayName.isEmpty());
    EXPECT_FALSE(exported->patient.dateOfBirth.isValid());
    EXPECT_TRUE(exported->patient.notes.isEmpty());
    EXPECT_TRUE(exported->patient.diagnosis.isEmpty());
    ASSERT_EQ(exported->sessions.size(), 1U);
    EXPECT_TRUE(exported->sessions[0].notes.isEmpty());
    EXPECT_EQ(exported->sessions[0].summaries.size(), 2U); // the measurements do leave
    EXPECT_EQ(identified->patient.displayName, u"Anna Example"_s);
    EXPECT_EQ(identified->patient.dateOfBirth, QDate(1961, 4, 23));
}

TEST_P(StoreTest, RefusesADatabaseOfANewerVersion) {
    m_db.reset();
    const int newer = Database::currentSchemaVersion() + 1;
    ASSERT_TRUE(rehab::storage::testing::runRawSql(
        settings(),
        {GetParam() == Backend::Sqlite ? u"PRAGMA user_version = %1"_s.arg(newer)
                                       : u"UPDATE rehab_schema SET version = %1"_s.arg(newer)}));
    auto db = Database::open(settings());
    ASSERT_FALSE(db.has_value());
    EXPECT_NE(db.error().message.find("newer version of RehabMotion"), std::string::npos)
        << db.error().message;
    RecordingWriter writer(settings());
    EXPECT_FALSE(writer.start(session(1, at(1), 90.0)).has_value());
}

TEST_P(StoreTest, ASessionWithADamagedKindOrStatusIsListedAndAskedForAKindWhenCorrected) {
    // The schema's CHECKs allow no other kind or status: a damaged or hand-edited file, made here
    // by lifting them. The sessions read as Unknown instead of failing the patient's whole list.
    const std::int64_t patientId = addPatient(u"P-13"_s);
    auto known = m_db->sessions().add(session(patientId, at(1), 90.0));
    auto badKind = m_db->sessions().add(session(patientId, at(2), 100.0));
    auto badStatus = m_db->sessions().add(session(patientId, at(3), 110.0));
    ASSERT_TRUE(known.has_value() && badKind.has_value() && badStatus.has_value());
    const QStringList lift =
        GetParam() == Backend::Sqlite
            ? QStringList{u"PRAGMA ignore_check_constraints = ON"_s}
            : QStringList{u"ALTER TABLE sessions DROP CONSTRAINT sessions_kind_check"_s,
                          u"ALTER TABLE sessions DROP CONSTRAINT sessions_status_check"_s};
    ASSERT_TRUE(rehab::storage::testing::runRawSql(
        settings(),
        lift +
            QStringList{u"UPDATE sessions SET kind = 'telehealth' WHERE id = %1"_s.arg(*badKind),
                        u"UPDATE sessions SET status = 'paused' WHERE id = %1"_s.arg(*badStatus)}));

    auto listed = m_db->sessions().ofPatient(patientId);
    ASSERT_TRUE(listed.has_value()) << listed.error().message;
    ASSERT_EQ(listed->size(), 3U); // newest first
    EXPECT_EQ(listed->at(0).id, *badStatus);
    EXPECT_EQ(listed->at(0).kind, SessionKind::PreTreatment);
    EXPECT_EQ(listed->at(0).status, SessionStatus::Unknown);
    EXPECT_EQ(listed->at(1).id, *badKind);
    EXPECT_EQ(listed->at(1).kind, SessionKind::Unknown);
    EXPECT_EQ(listed->at(1).status, SessionStatus::Complete);
    EXPECT_EQ(listed->at(2).kind, SessionKind::PreTreatment);
    auto trend = m_db->queries().trend(patientId, u"elbow_r_flexion"_s);
    ASSERT_TRUE(trend.has_value());
    ASSERT_EQ(trend->size(), 3U);
    EXPECT_EQ(trend->at(1).kind, SessionKind::Unknown); // not silently "baseline"

    // A correction must name a kind; with one, the row is whole again.
    const QString kindSql = u"SELECT kind FROM sessions WHERE id = %1"_s.arg(*badKind);
    auto unnamed =
        m_db->sessions().updateDetails(*badKind, SessionKind::Unknown, u"Elbow"_s, u"Seen."_s);
    ASSERT_FALSE(unnamed.has_value());
    EXPECT_NE(unnamed.error().message.find("Choose the session's kind"), std::string::npos)
        << unnamed.error().message;
    EXPECT_EQ(rehab::storage::testing::rawValue(settings(), kindSql).toString(), u"telehealth"_s);
    ASSERT_TRUE(m_db->sessions()
                    .updateDetails(*badKind, SessionKind::FollowUp, u"Elbow"_s, u"Seen."_s)
                    .has_value());
    EXPECT_EQ(rehab::storage::testing::rawValue(settings(), kindSql).toString(), u"follow-up"_s);

    // A new session must have a kind: refused, said why, nothing stored.
    SessionRecord unset = session(patientId, at(4), 95.0);
    unset.kind = SessionKind::Unknown;
    auto refused = m_db->sessions().add(unset);
    ASSERT_FALSE(refused.has_value());
    EXPECT_NE(refused.error().message.find("no kind"), std::string::npos)
        << refused.error().message;
    EXPECT_EQ(m_db->sessions().ofPatient(patientId)->size(), 3U);
}

TEST_P(StoreTest, ASessionsDetailsCanBeCorrectedAndASessionDeletedBothAudited) {
    const std::int64_t patientId = addPatient(u"P-12"_s);
    auto kept = m_db->sessions().add(session(patientId, at(1), 90.0));
    auto wrong = m_db->sessions().add(session(patientId, at(2), 100.0));
    ASSERT_TRUE(kept.has_value() && wrong.has_value());
    m_db->setClinician(u"Dr. Fix"_s);

    ASSERT_TRUE(m_db->sessions()
                    .updateDetails(*wrong, SessionKind::PostTreatment, u"  elbow_flexion "_s,
                                   u"Kind corrected."_s)
                    .has_value());
    auto corrected = m_db->sessions().get(*wrong);
    ASSERT_TRUE(corrected.has_value());
    EXPECT_EQ(corrected->kind, SessionKind::PostTreatment);
    EXPECT_EQ(corrected->exercise, u"elbow_flexion"_s);
    EXPECT_EQ(corrected->notes, u"Kind corrected."_s);
    ASSERT_EQ(corrected->summaries.size(), 2U); // the measurement is untouched
    auto audit = m_db->audit().entries(patientId);
    ASSERT_TRUE(audit.has_value());
    auto entry = std::find_if(audit->begin(), audit->end(),
                              [](const AuditEntry& e) { return e.action == u"update"_s; });
    ASSERT_NE(entry, audit->end());
    EXPECT_EQ(entry->clinician, u"Dr. Fix"_s);
    EXPECT_TRUE(entry->detail.contains(u"session %1"_s.arg(*wrong)));

    ASSERT_TRUE(m_db->sessions().remove(*wrong).has_value());
    EXPECT_FALSE(m_db->sessions().get(*wrong).has_value());
    auto left = m_db->sessions().ofPatient(patientId);
    ASSERT_TRUE(left.has_value());
    ASSERT_EQ(left->size(), 1U);
    EXPECT_EQ(left->front().id, *kept);
    EXPECT_EQ(
        rehab::storage::testing::rawValue(
            settings(), u"SELECT count(*) FROM range_summaries WHERE session_id = %1"_s.arg(*wrong))
            .toInt(),
        0);
    audit = m_db->audit().entries(patientId);
    ASSERT_TRUE(audit.has_value());
    // Newest first; the reads since (views) come before it.
    entry = std::find_if(audit->begin(), audit->end(),
                         [](const AuditEntry& e) { return e.action == u"delete"_s; });
    ASSERT_NE(entry, audit->end());
    EXPECT_TRUE(entry->detail.contains(u"session %1"_s.arg(*wrong)));
    EXPECT_EQ(entry->patientClinicId, u"P-12"_s);
    EXPECT_EQ(entry->clinician, u"Dr. Fix"_s);
    EXPECT_FALSE(m_db->sessions().remove(*wrong).has_value()); // gone already: refused, said so
    EXPECT_FALSE(m_db->sessions()
                     .updateDetails(*wrong, SessionKind::Baseline, QString(), QString())
                     .has_value());

    // A session still being recorded is not deleted.
    RecordingWriter writer(settings());
    auto recording = writer.start(session(patientId, at(3), 90.0));
    ASSERT_TRUE(recording.has_value()) << recording.error().message;
    const auto refused = m_db->sessions().remove(*recording);
    ASSERT_FALSE(refused.has_value());
    EXPECT_NE(refused.error().message.find("being recorded"), std::string::npos);
    ASSERT_TRUE(writer.finish(1.0, {}).has_value());
}

std::string backendParamName(const ::testing::TestParamInfo<Backend>& info) {
    return rehab::storage::testing::backendName(info.param);
}

INSTANTIATE_TEST_SUITE_P(Sqlite, StoreTest, ::testing::Values(Backend::Sqlite), backendParamName);
INSTANTIATE_TEST_SUITE_P(PostgreSql, StoreTest, ::testing::Values(Backend::PostgreSql),
                         backendParamName);

} // namespace
