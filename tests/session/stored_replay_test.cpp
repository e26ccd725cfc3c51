// A session stored through the recording writer comes back as a replayable recording: its node
// setup, every raw sample in time order, and the simulated flag; a missing or empty session is
// refused with a message.
#include "rehab/session/stored_replay.h"
#include "rehab/storage/recording_writer.h"

#include <QDateTime>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <cmath>
#include <gtest/gtest.h>

using namespace rehab;

namespace {

std::vector<motion::NodeSample> samplesOf(motion::NodeId node, double t0S, int count) {
    std::vector<motion::NodeSample> out;
    for (int i = 0; i < count; ++i) {
        motion::NodeSample s;
        s.nodeId = node;
        s.sample.timeS = t0S + i / 100.0;
        s.sample.gyrRadPerS = {0.01 * node, std::sin(s.sample.timeS), 0.0};
        s.sample.accMPerS2 = {0.0, 9.81, 0.0};
        s.sample.magMicroT = {20.0, -5.0, 40.0};
        out.push_back(s);
    }
    return out;
}

class StoredReplayTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        m_path = m_dir.filePath(QStringLiteral("replay.sqlite"));
        auto db = storage::Database::open(m_path);
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_db = std::move(*db);
        storage::PatientRecord patient;
        patient.clinicId = QStringLiteral("R-1");
        patient.displayName = QStringLiteral("Replay Patient");
        patient.heightM = 1.70;
        auto id = m_db->patients().add(patient);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        m_patientId = *id;
    }

    storage::SessionRecord header() const {
        storage::SessionRecord s;
        s.patientId = m_patientId;
        s.startedAtUtc = QDateTime::currentDateTimeUtc();
        s.exercise = QStringLiteral("Elbow flexion");
        s.sourceDescription = QStringLiteral("Simulated sensor suit (2 nodes)");
        s.simulated = true;
        s.sampleRateHz = 100.0;
        s.nodes = {{3, QStringLiteral("sim-3"), QStringLiteral("upper_arm_r"), {}, {}},
                   {4, QStringLiteral("sim-4"), QStringLiteral("forearm_r"), {}, {}}};
        return s;
    }

    QTemporaryDir m_dir;
    QString m_path;
    std::unique_ptr<storage::Database> m_db;
    std::int64_t m_patientId = 0;
};

} // namespace

TEST_F(StoredReplayTest, GivesBackTheSetupAndEverySampleInTimeOrder) {
    storage::RecordingWriter writer(storage::ConnectionSettings::sqlite(m_path));
    auto sessionId = writer.start(header());
    ASSERT_TRUE(sessionId.has_value()) << sessionId.error().message;
    writer.addSamples(samplesOf(3, 10.0, 150));
    writer.addSamples(samplesOf(4, 10.005, 150));
    ASSERT_TRUE(writer.finish(1.5, {}).has_value());

    auto recording = session::replayRecordingOfSession(*m_db, *sessionId);
    ASSERT_TRUE(recording.has_value()) << recording.error().message;
    EXPECT_TRUE(recording->simulated);
    EXPECT_DOUBLE_EQ(recording->sampleRateHz, 100.0);
    ASSERT_EQ(recording->nodes.size(), 2u);
    EXPECT_EQ(recording->nodes[0].segment, motion::Segment::UpperArmR);
    EXPECT_EQ(recording->nodes[1].segment, motion::Segment::ForearmR);
    ASSERT_EQ(recording->samples.size(), 300u);
    for (std::size_t i = 1; i < recording->samples.size(); ++i) {
        EXPECT_LE(recording->samples[i - 1].sample.timeS, recording->samples[i].sample.timeS);
    }
    // The nodes interleave: node 4's samples sit 5 ms after node 3's.
    EXPECT_EQ(recording->samples[0].nodeId, 3);
    EXPECT_EQ(recording->samples[1].nodeId, 4);
    // Values are stored as float32 (about 6e-8 relative) and times to the microsecond (sin moves
    // at most 1e-6 in 1 us): 1e-5 is ten times what both together can cost.
    EXPECT_NEAR(recording->samples[2].sample.gyrRadPerS.y(), std::sin(10.01), 1e-5);
}

TEST_F(StoredReplayTest, RefusesAMissingOrEmptySessionWithAMessage) {
    auto missing = session::replayRecordingOfSession(*m_db, 4242);
    ASSERT_FALSE(missing.has_value());
    EXPECT_NE(missing.error().message.find("4242"), std::string::npos) << missing.error().message;

    storage::RecordingWriter writer(storage::ConnectionSettings::sqlite(m_path));
    auto sessionId = writer.start(header());
    ASSERT_TRUE(sessionId.has_value()) << sessionId.error().message;
    ASSERT_TRUE(writer.finish(0.0, {}).has_value());
    auto empty = session::replayRecordingOfSession(*m_db, *sessionId);
    ASSERT_FALSE(empty.has_value());
    EXPECT_NE(empty.error().message.find("no raw samples"), std::string::npos)
        << empty.error().message;
}

// What the database returns passes the same plausibility checks as a raw CSV import
// (input_limits.h): a session stored by an older version or edited by hand with a crafted rate
// (the 1e12 Hz that once sized the rest detector's buffers) or with samples past the sensor's full
// scale is refused with a message, not handed to the pipeline.
TEST_F(StoredReplayTest, RefusesAStoredRateOrSamplesOutsideThePlausibleRange) {
    storage::RecordingWriter writer(storage::ConnectionSettings::sqlite(m_path));
    auto sessionId = writer.start(header());
    ASSERT_TRUE(sessionId.has_value()) << sessionId.error().message;
    writer.addSamples(samplesOf(3, 0.0, 50));
    writer.addSamples(samplesOf(4, 0.0, 50));
    ASSERT_TRUE(writer.finish(0.5, {}).has_value());
    ASSERT_TRUE(session::replayRecordingOfSession(*m_db, *sessionId).has_value());
    {
        // The writer refuses such a rate, so it is put there behind the program's back.
        QSqlDatabase sql =
            QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("crafted"));
        sql.setDatabaseName(m_path);
        ASSERT_TRUE(sql.open());
        QSqlQuery update(sql);
        ASSERT_TRUE(
            update.exec(QStringLiteral("UPDATE sessions SET sample_rate_hz = 1e12 WHERE id = %1")
                            .arg(*sessionId)));
        sql.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("crafted"));
    auto crafted = session::replayRecordingOfSession(*m_db, *sessionId);
    ASSERT_FALSE(crafted.has_value());
    EXPECT_NE(crafted.error().message.find("1e+12 Hz is outside 10-2000 Hz"), std::string::npos)
        << crafted.error().message;

    // +-2000 deg/s is 34.9 rad/s; 100 rad/s is past it and past the 10 % calibration margin.
    storage::RecordingWriter second(storage::ConnectionSettings::sqlite(m_path));
    auto secondId = second.start(header());
    ASSERT_TRUE(secondId.has_value()) << secondId.error().message;
    auto samples = samplesOf(3, 0.0, 50);
    samples[20].sample.gyrRadPerS.x() = 100.0;
    second.addSamples(samples);
    second.addSamples(samplesOf(4, 0.0, 50));
    ASSERT_TRUE(second.finish(0.5, {}).has_value());
    auto saturated = session::replayRecordingOfSession(*m_db, *secondId);
    ASSERT_FALSE(saturated.has_value());
    EXPECT_NE(saturated.error().message.find("stored sample 21 of node 3"), std::string::npos)
        << saturated.error().message;
    EXPECT_NE(saturated.error().message.find("gyr_x = 100"), std::string::npos)
        << saturated.error().message;
}

TEST_F(StoredReplayTest, TheWriterRefusesAnImplausibleRateBeforeStoringAnything) {
    storage::SessionRecord s = header();
    s.sampleRateHz = 1e12;
    storage::RecordingWriter writer(storage::ConnectionSettings::sqlite(m_path));
    auto sessionId = writer.start(s);
    ASSERT_FALSE(sessionId.has_value());
    EXPECT_NE(sessionId.error().message.find("outside 10-2000 Hz"), std::string::npos)
        << sessionId.error().message;
    auto sessions = m_db->sessions().ofPatient(m_patientId);
    ASSERT_TRUE(sessions.has_value()) << sessions.error().message;
    EXPECT_TRUE(sessions->empty());
}
