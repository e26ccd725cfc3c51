// The source factory makes the source the command line names without starting the program (or
// the source): the simulated suit at the settings' rate, Bluetooth LE, the replay of a raw
// recording (simulated when its header says so) at the asked pace; every wrong choice refused
// with a message naming it. And the simulated patient the UI drives is available exactly with
// the simulated suit.
#include "rehab/acquisition/ble_source.h"
#include "rehab/acquisition/replay_source.h"
#include "rehab/motion/raw_recording.h"
#include "rehab/session/simulated_patient.h"
#include "rehab/session/source_factory.h"
#include "rehab/storage/database.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace rehab;

namespace {

/// A raw recording of two nodes at 50 Hz for one second, written to `path`.
void writeTwoNodeRecording(const QString& path, bool simulated) {
    motion::RawRecording raw;
    raw.sampleRateHz = 50.0;
    raw.nodes = {{1, motion::Segment::Pelvis}, {2, motion::Segment::ThighR}};
    for (int i = 0; i < 50; ++i) {
        for (motion::NodeId id : {motion::NodeId{1}, motion::NodeId{2}}) {
            motion::NodeSample s;
            s.nodeId = id;
            s.sample.timeS = i / 50.0;
            s.sample.accMPerS2 = Eigen::Vector3d(0.0, 0.0, 9.81);
            raw.samples.push_back(s);
        }
    }
    if (simulated) {
        raw.otherHeaderLines.push_back("# simulated by the source factory test");
    }
    const auto written = motion::writeRawCsvFile(path.toStdString(), raw);
    ASSERT_TRUE(written.has_value()) << written.error().message;
}

} // namespace

TEST(SourceFactory, MakesTheSimulatedSuitAtTheSettingsRate) {
    session::SourceChoice choice;
    choice.sourceName = QStringLiteral("sim");
    choice.sampleRateHz = 50;
    auto source = session::makeSensorSource(choice);
    ASSERT_TRUE(source.has_value()) << source.error().message;
    EXPECT_NE(qobject_cast<acquisition::SimulatedSuit*>(source->get()), nullptr);
    EXPECT_TRUE((*source)->isSimulated());
    EXPECT_DOUBLE_EQ((*source)->sampleRateHz(), 50.0);
    EXPECT_FALSE((*source)->nodes().empty());
}

TEST(SourceFactory, MakesTheBluetoothSourceAtTheSettingsRate) {
    session::SourceChoice choice;
    choice.sourceName = QStringLiteral("ble");
    choice.sampleRateHz = 200;
    auto source = session::makeSensorSource(choice);
    ASSERT_TRUE(source.has_value()) << source.error().message;
    EXPECT_NE(qobject_cast<acquisition::BleSource*>(source->get()), nullptr);
    EXPECT_FALSE((*source)->isSimulated());
    EXPECT_DOUBLE_EQ((*source)->sampleRateHz(), 200.0);
}

TEST(SourceFactory, ReplaysARawRecordingAtTheAskedPaceLabelledAsItsHeaderSays) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    for (const bool simulated : {false, true}) {
        const QString path =
            dir.filePath(simulated ? QStringLiteral("sim.csv") : QStringLiteral("real.csv"));
        writeTwoNodeRecording(path, simulated);
        session::SourceChoice choice;
        choice.sourceName = QStringLiteral("ble"); // a replay wins over the live source
        choice.replayPath = path;
        choice.speedFactor = 4.0;
        auto source = session::makeSensorSource(choice);
        ASSERT_TRUE(source.has_value()) << source.error().message;
        auto* replay = qobject_cast<acquisition::ReplaySource*>(source->get());
        ASSERT_NE(replay, nullptr);
        EXPECT_DOUBLE_EQ(replay->speedFactor(), 4.0);
        EXPECT_DOUBLE_EQ(replay->sampleRateHz(), 50.0);
        EXPECT_EQ(replay->nodes().size(), 2u);
        EXPECT_EQ(replay->isSimulated(), simulated);
    }
}

TEST(SourceFactory, RefusesWhatTheCommandLineGotWrongWithAMessageNamingIt) {
    session::SourceChoice unknown;
    unknown.sourceName = QStringLiteral("usb");
    const auto noSource = session::makeSensorSource(unknown);
    ASSERT_FALSE(noSource.has_value());
    EXPECT_NE(noSource.error().message.find("usb"), std::string::npos) << noSource.error().message;

    session::SourceChoice missing;
    missing.replayPath = QStringLiteral("/nonexistent/recording.csv");
    const auto noFile = session::makeSensorSource(missing);
    ASSERT_FALSE(noFile.has_value());
    EXPECT_NE(noFile.error().message.find("/nonexistent/recording.csv"), std::string::npos)
        << noFile.error().message;

    // The speed's range is (0, 1000]: its ends and what lies outside.
    EXPECT_TRUE(session::parseSpeedFactor(QStringLiteral("1000")).has_value());
    EXPECT_TRUE(session::parseSpeedFactor(QStringLiteral("0.01")).has_value());
    EXPECT_DOUBLE_EQ(session::parseSpeedFactor(QStringLiteral("2.5")).value_or(0.0), 2.5);
    for (const char* bad : {"0", "-1", "1000.5", "abc", "", "nan", "inf"}) {
        const auto speed = session::parseSpeedFactor(QString::fromLatin1(bad));
        ASSERT_FALSE(speed.has_value()) << bad;
        EXPECT_NE(speed.error().message.find("--speed"), std::string::npos);
    }
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("real.csv"));
    writeTwoNodeRecording(path, false);
    session::SourceChoice tooFast;
    tooFast.replayPath = path;
    tooFast.speedFactor = 5000.0;
    EXPECT_FALSE(session::makeSensorSource(tooFast).has_value());
}

TEST(SourceFactory, RefusesTheReplayOfASessionThatIsNotStored) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    auto db = storage::Database::open(dir.filePath(QStringLiteral("factory.sqlite")));
    ASSERT_TRUE(db.has_value()) << db.error().message;
    const auto source = session::makeStoredSessionSource(**db, 4242, 1.0);
    ASSERT_FALSE(source.has_value());
    EXPECT_FALSE(source.error().message.empty());
    EXPECT_FALSE(session::makeStoredSessionSource(**db, 4242, 0.0).has_value());
}

TEST(SimulatedPatient, IsAvailableWithTheSimulatedSuitAndTakesItsReachAndActivity) {
    session::SourceChoice choice;
    auto source = session::makeSensorSource(choice);
    ASSERT_TRUE(source.has_value()) << source.error().message;
    session::SessionController controller(std::move(*source), 1.75);
    session::SimulatedPatient patient(controller);
    ASSERT_TRUE(patient.isAvailable());
    ASSERT_TRUE(patient.setReach(0.6));
    ASSERT_TRUE(patient.reach().has_value());
    EXPECT_DOUBLE_EQ(*patient.reach(), 0.6);
    // Clamped to 0.05-1 by the suit (SimulatorParams::reach).
    ASSERT_TRUE(patient.setReach(3.0));
    EXPECT_DOUBLE_EQ(patient.reach().value_or(0.0), 1.0);
    ASSERT_TRUE(patient.setActivity(session::SimulatedActivity::walking()));
    ASSERT_TRUE(patient.activity().has_value());
    EXPECT_EQ(patient.activity()->kind, session::SimulatedActivityKind::Walk);
}

TEST(SimulatedPatient, IsNotAvailableWithAReplayAndDoesNothing) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("sim.csv"));
    // Even a replay of a simulated recording: there is no simulated patient to ask.
    writeTwoNodeRecording(path, true);
    session::SourceChoice choice;
    choice.replayPath = path;
    auto source = session::makeSensorSource(choice);
    ASSERT_TRUE(source.has_value()) << source.error().message;
    session::SessionController controller(std::move(*source), 1.75);
    session::SimulatedPatient patient(controller);
    EXPECT_FALSE(patient.isAvailable());
    EXPECT_FALSE(patient.reach().has_value());
    EXPECT_FALSE(patient.setReach(0.5));
    EXPECT_FALSE(patient.activity().has_value());
    EXPECT_FALSE(patient.setActivity(session::SimulatedActivity::walking()));
}
