// The controller runs the simulated suit into the pipeline on its worker thread and turns a
// recording into a summary, all through real threads and queued connections.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/pose_estimator.h"
#include "rehab/motion/units.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"
#include "simulated_suit_for_tests.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

using namespace rehab;

namespace {

std::unique_ptr<acquisition::SimulatedSuit> fastSuit() {
    return test::fastSimulatedSuit();
}

/// A patient in `db` for a recording test; 0 (with a test failure) if it cannot be stored.
std::int64_t addTestPatient(storage::Database& db, const QString& clinicId) {
    storage::PatientRecord patient;
    patient.clinicId = clinicId;
    patient.displayName = QStringLiteral("Test Patient");
    patient.heightM = 1.75;
    auto patientId = db.patients().add(patient);
    EXPECT_TRUE(patientId.has_value()) << patientId.error().message;
    return patientId.value_or(0);
}

/// The session header the capture page writes for the controller's nodes.
storage::SessionRecord sessionHeaderFor(const session::SessionController& controller,
                                        std::int64_t patientId, const QString& exercise) {
    storage::SessionRecord header;
    header.patientId = patientId;
    header.startedAtUtc = QDateTime::currentDateTimeUtc();
    header.exercise = exercise;
    header.sourceDescription = QStringLiteral("Simulated sensor suit");
    header.simulated = true;
    header.sampleRateHz = 100.0;
    for (const auto& node : controller.source().nodes()) {
        const auto name = motion::segmentName(node.segment);
        header.nodes.push_back(
            {node.nodeId,
             session::SessionController::nodeKeyOf(controller.source(), node.nodeId),
             QString::fromLatin1(name.data(), qsizetype(name.size())),
             {},
             {}});
    }
    return header;
}

} // namespace

TEST(SessionController, StreamsFramesFromTheSimulatedSuit) {
    session::SessionController controller(fastSuit(), 1.75);
    controller.start();
    EXPECT_TRUE(controller.isStreaming());
    const auto output = controller.output();
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            const auto frame = output->latestFrame();
            return frame && frame->timeS > 2.0;
        },
        10000));
    controller.stop();
    EXPECT_FALSE(controller.isStreaming());
}

TEST(SessionController, RecordingGivesTheRangeOfTheExercise) {
    session::SessionController controller(fastSuit(), 1.75);
    controller.start();
    const auto output = controller.output();
    // Skip the first simulated second (filter settling), then record at least one full 4 s cycle.
    ASSERT_TRUE(QTest::qWaitFor([&] { return output->angleEndIndex() > 100; }, 10000));
    controller.startRecording();
    EXPECT_TRUE(controller.isRecording());
    const std::uint64_t startIndex = output->angleEndIndex();
    ASSERT_TRUE(QTest::qWaitFor([&] { return output->angleEndIndex() > startIndex + 600; }, 20000));
    const auto summary = controller.stopRecording();
    EXPECT_FALSE(controller.isRecording());
    ASSERT_EQ(summary.ranges.size(), motion::kAngleChannelCount);
    const auto& elbow = summary.ranges[motion::index(motion::AngleChannel::ElbowRFlexion)];
    EXPECT_GE(elbow.sampleCount, 600);
    // The elbow exercise flexes to 120 deg; a full cycle was recorded, so the range must be most of
    // it (10 deg for the filter's error at the extremes).
    EXPECT_GT(motion::radToDeg(elbow.rangeRad()), 110.0);
    EXPECT_TRUE(summary.startedAtUtc.isValid());
}

TEST(SessionController, RefusesAnImpossibleHeightAndKeepsTheOldOne) {
    session::SessionController controller(fastSuit(), 1.75);
    EXPECT_FALSE(controller.setSubjectHeight(4.0));
    EXPECT_DOUBLE_EQ(controller.subjectHeightM(), 1.75);
    EXPECT_TRUE(controller.setSubjectHeight(1.60));
    EXPECT_DOUBLE_EQ(controller.subjectHeightM(), 1.60);
}

TEST(SessionController, NamesNodesByOneRule) {
    session::SessionController controller(fastSuit(), 1.75);
    const auto nodes = controller.source().nodes();
    ASSERT_FALSE(nodes.empty());
    EXPECT_EQ(session::SessionController::nodeKeyOf(controller.source(), nodes[0].nodeId),
              QStringLiteral("sim-%1").arg(nodes[0].nodeId));
    EXPECT_TRUE(session::SessionController::nodeKeyOf(controller.source(), 9999).isEmpty());
}

TEST(SessionController, HandsStoredCalibrationsToTheMatchingNodes) {
    session::SessionController controller(fastSuit(), 1.75);
    const auto nodes = controller.source().nodes();
    ASSERT_GE(nodes.size(), 2u);
    const QString key = session::SessionController::nodeKeyOf(controller.source(), nodes[1].nodeId);
    motion::SensorCalibration stored;
    stored.nodeKey = key.toStdString();
    stored.calibratedAtUnixMs = 1234;
    stored.gyro.estimated = true;
    stored.gyro.biasRadPerS = Eigen::Vector3d(0.001, -0.002, 0.003);
    motion::SensorCalibration unknown;
    unknown.nodeKey = "no-such-node";
    unknown.calibratedAtUnixMs = 99;
    controller.setNodeCalibrations({unknown, stored});

    const auto findKey = [](const std::vector<motion::SensorCalibration>& all,
                            const std::string& nodeKey) -> const motion::SensorCalibration* {
        for (const auto& c : all) {
            if (c.nodeKey == nodeKey) {
                return &c;
            }
        }
        return nullptr;
    };
    // Queued to the pipeline thread: it arrives shortly.
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            const auto current = controller.currentCalibrations(); // findKey points into it
            const auto* c = findKey(current, stored.nodeKey);
            return c != nullptr && c->calibratedAtUnixMs == 1234;
        },
        5000));
    const auto all = controller.currentCalibrations();
    EXPECT_EQ(all.size(), nodes.size());
    EXPECT_EQ(findKey(all, unknown.nodeKey), nullptr);
    EXPECT_TRUE(findKey(all, stored.nodeKey)->gyro.biasRadPerS.isApprox(stored.gyro.biasRadPerS));
    // Every other node has an empty calibration with its key.
    const QString firstKey =
        session::SessionController::nodeKeyOf(controller.source(), nodes[0].nodeId);
    ASSERT_NE(findKey(all, firstKey.toStdString()), nullptr);
    EXPECT_FALSE(findKey(all, firstKey.toStdString())->gyro.estimated);

    motion::MagCalibration mag;
    mag.fitted = true;
    mag.hardIronMicroT = Eigen::Vector3d(4.0, 5.0, 6.0);
    controller.setMagCalibration(nodes[0].nodeId, mag);
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            const auto current = controller.currentCalibrations(); // findKey points into it
            const auto* c = findKey(current, firstKey.toStdString());
            return c != nullptr && c->mag.fitted;
        },
        5000));

    // A reconfiguration (new filter) keeps the stored calibrations.
    EXPECT_TRUE(controller.setOrientationFilter(motion::FilterKind::Complementary, true));
    EXPECT_EQ(controller.orientationFilterKind(), motion::FilterKind::Complementary);
    const auto afterReconfigure = controller.currentCalibrations(); // findKey points into it
    const auto* kept = findKey(afterReconfigure, stored.nodeKey);
    ASSERT_NE(kept, nullptr);
    EXPECT_EQ(kept->calibratedAtUnixMs, 1234);
    const auto* first = findKey(afterReconfigure, firstKey.toStdString());
    ASSERT_NE(first, nullptr);
    EXPECT_TRUE(first->mag.fitted);
}

TEST(SessionController, PublishesTheTrackedGyroBiasWhileStreaming) {
    session::SessionController controller(fastSuit(), 1.75);
    controller.start();
    // The simulated exercise starts at rest, so the calibrators estimate every node's bias; the
    // snapshot follows at most a second later.
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            for (const auto& c : controller.currentCalibrations()) {
                if (c.gyro.estimated) {
                    return true;
                }
            }
            return false;
        },
        10000));
    controller.stop();
}

TEST(SessionController, StoresTheReprocessedResultAfterStopOffTheUiThread) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("controller.sqlite"));
    auto db = storage::Database::open(path);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    const std::int64_t patientId = addTestPatient(**db, QStringLiteral("P-STOP"));
    ASSERT_GT(patientId, 0);

    session::SessionController controller(fastSuit(), 1.75);
    controller.start();
    const auto output = controller.output();
    ASSERT_TRUE(QTest::qWaitFor([&] { return output->angleEndIndex() > 100; }, 10000));
    const storage::SessionRecord header =
        sessionHeaderFor(controller, patientId, QStringLiteral("Elbow flexion"));
    auto writer =
        std::make_unique<storage::RecordingWriter>(storage::ConnectionSettings::sqlite(path));
    ASSERT_TRUE(writer->start(header).has_value());
    controller.startRecording(std::move(writer));
    const std::uint64_t startIndex = output->angleEndIndex();
    ASSERT_TRUE(QTest::qWaitFor([&] { return output->angleEndIndex() > startIndex + 300; }, 20000));

    QSignalSpy finished(&controller, &session::SessionController::storedResultFinished);
    const auto summary = controller.stopRecording();
    ASSERT_GT(summary.storedSessionId, 0)
        << (summary.storageError ? summary.storageError->message : std::string());
    EXPECT_TRUE(summary.storedResultPending);
    // Stop returns before the result is there: the worker thread reports it.
    ASSERT_TRUE(finished.count() == 1 || finished.wait(60000));
    const QList<QVariant> arguments = finished.takeFirst();
    EXPECT_EQ(arguments.at(0).toLongLong(), summary.storedSessionId);
    EXPECT_TRUE(arguments.at(1).toBool()) << arguments.at(2).toString().toStdString();

    auto stored = (*db)->sessions().get(summary.storedSessionId);
    ASSERT_TRUE(stored.has_value()) << stored.error().message;
    ASSERT_TRUE(stored->result.has_value());
    EXPECT_EQ(stored->result->status, storage::StoredResultStatus::Stored);
    EXPECT_EQ(stored->result->estimatorVersion, motion::kEstimatorVersion);
    EXPECT_GT(stored->result->frameCount, 300);
    const auto elbow = std::find_if(
        stored->summaries.begin(), stored->summaries.end(),
        [](const storage::AngleSummary& a) { return a.channelName() == "elbow_r_flexion"; });
    ASSERT_NE(elbow, stored->summaries.end());
    // The live output was past 300 frames after Record when Stop came. The stored result frames
    // the stored samples again, and its last frame is the last instant every node has reached, so
    // it may end one frame before the live one did (seen in about one run of five: 300).
    EXPECT_GE(elbow->sampleCount, 300);
}

TEST(SessionController, ASixAxisSessionKeepsItsLiveHeadingsInTheStoredResult) {
    // Six-axis (no magnetometer): each node's filter has a heading of its own, and the stored
    // result is computed again from the stored samples by filters that start cold at Record. The
    // heading anchors taken live at Record and Stop carry the live headings over, so the hip
    // ranges of the stored result are those the clinician saw live.
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("six.sqlite"));
    auto db = storage::Database::open(path);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    const std::int64_t patientId = addTestPatient(**db, QStringLiteral("P-SIX"));
    ASSERT_GT(patientId, 0);

    auto config = acquisition::SimulatedSuitConfig::fullBody();
    config.simulator.exercise = motion::Exercise::TurningKicking; // turns 90 deg, kicks to 70 deg
    // Twice real time: the suit runs on its own clock, and at 10x a loaded machine under the
    // sanitizers fell behind it (a fresh-clone CI run compared the stored hip ranges with a live
    // curve that was off by up to 135 deg). The checks below say so if it ever does again.
    config.timeScale = 2.0;
    session::SessionController controller(std::make_unique<acquisition::SimulatedSuit>(config),
                                          1.75);
    ASSERT_TRUE(controller.setOrientationFilter(motion::FilterKind::Default, false));
    controller.start();
    const auto output = controller.output();
    ASSERT_TRUE(QTest::qWaitFor([&] { return output->angleEndIndex() > 100; }, 10000));
    controller.captureNeutralPose();
    // Record from mid-exercise on: a few simulated seconds later, after the subject turned.
    ASSERT_TRUE(QTest::qWaitFor([&] { return output->angleEndIndex() > 600; }, 20000));
    const storage::SessionRecord header =
        sessionHeaderFor(controller, patientId, QStringLiteral("turning_kicking"));
    auto writer =
        std::make_unique<storage::RecordingWriter>(storage::ConnectionSettings::sqlite(path));
    ASSERT_TRUE(writer->start(header).has_value());
    controller.startRecording(std::move(writer));
    const std::uint64_t startIndex = output->angleEndIndex();
    // Two of the exercise's 8 s periods.
    ASSERT_TRUE(
        QTest::qWaitFor([&] { return output->angleEndIndex() > startIndex + 1600; }, 60000));
    QSignalSpy finished(&controller, &session::SessionController::storedResultFinished);
    const auto summary = controller.stopRecording();
    ASSERT_GT(summary.storedSessionId, 0)
        << (summary.storageError ? summary.storageError->message : std::string());
    ASSERT_TRUE(finished.count() == 1 || finished.wait(60000));
    EXPECT_TRUE(finished.takeFirst().at(1).toBool());

    // Record and Stop: one anchor per node each.
    auto anchors = (*db)->recordings().headingAnchors(summary.storedSessionId);
    ASSERT_TRUE(anchors.has_value()) << anchors.error().message;
    EXPECT_EQ(anchors->size(), 2 * controller.source().nodes().size());

    // The live curve (the pipeline's ring) against the stored series, both from 5 s after Record
    // (a six-axis filter started cold settles within that: docs/validation.md) to Stop, by their
    // extremes: the two clocks differ by the session's zero, so samples are not paired by time.
    std::vector<session::AngleFrame> liveSamples;
    std::uint64_t cursor = startIndex;
    output->anglesSince(cursor, liveSamples);
    ASSERT_FALSE(liveSamples.empty());
    // What the comparison needs: every sample reached the pipeline, and the live ring still holds
    // the whole recording.
    ASSERT_EQ(controller.droppedQueueSamples(), 0U) << "the pipeline fell behind the suit";
    ASSERT_GE(liveSamples.size(), 1600U) << "the live ring no longer holds the recording's start";
    constexpr double kSettledS = 5.0;
    for (const motion::AngleChannel c :
         {motion::AngleChannel::HipRFlexion, motion::AngleChannel::HipLFlexion,
          motion::AngleChannel::HipRAbduction, motion::AngleChannel::HipLAbduction}) {
        const auto name = motion::angleChannelInfo(c).name;
        auto series = (*db)->recordings().angleSeries(
            summary.storedSessionId, QString::fromLatin1(name.data(), qsizetype(name.size())));
        ASSERT_TRUE(series.has_value()) << series.error().message;
        ASSERT_FALSE(series->timeS.empty()) << name;
        const double storedStartS = series->timeS.front();
        const double storedEndS = series->timeS.back();
        double storedMin = 1e9;
        double storedMax = -1e9;
        for (std::size_t k = 0; k < series->timeS.size(); ++k) {
            if (series->timeS[k] >= storedStartS + kSettledS &&
                std::isfinite(series->valuesRad[k])) {
                storedMin = std::min(storedMin, series->valuesRad[k]);
                storedMax = std::max(storedMax, series->valuesRad[k]);
            }
        }
        const double liveStartS = liveSamples.front().timeS;
        double liveMin = 1e9;
        double liveMax = -1e9;
        for (const session::AngleFrame& sample : liveSamples) {
            const double t = sample.timeS - liveStartS;
            const double v = sample.anglesRad[motion::index(c)];
            if (t >= kSettledS && t <= storedEndS - storedStartS && std::isfinite(v)) {
                liveMin = std::min(liveMin, v);
                liveMax = std::max(liveMax, v);
            }
        }
        ASSERT_LT(storedMin, storedMax) << name;
        ASSERT_LT(liveMin, liveMax) << name;
        // 1 deg: the ends of the two windows may fall one frame apart (a kick turns the hip about
        // 1 deg per frame); the values themselves agree within 0.5 deg after 5 s.
        EXPECT_NEAR(motion::radToDeg(storedMin), motion::radToDeg(liveMin), 1.0) << name;
        EXPECT_NEAR(motion::radToDeg(storedMax), motion::radToDeg(liveMax), 1.0) << name;
    }
    controller.stop();
}

// Issue 18, item 6: samples of a node id the setup does not assign are ignored and said once per
// id ("unknown node 4711 ignored"), for at most UnknownNodeTally::kMaxTrackedIds ids and then
// once for all further ones, however many ids a crafted stream makes up.
TEST(SessionController, SaysOncePerUnknownNodeAndBoundsWhatItTracks) {
    auto suit = fastSuit();
    acquisition::SimulatedSuit* source = suit.get();
    const auto declared = source->nodes();
    ASSERT_FALSE(declared.empty());
    session::SessionController controller(std::move(suit), 1.75);
    QSignalSpy said(&controller, &session::SessionController::unknownNodeIgnored);

    auto sampleOf = [](motion::NodeId id) {
        motion::NodeSample s;
        s.nodeId = id;
        s.sample.timeS = 1.0;
        s.sample.accMPerS2 = {0.0, 0.0, 9.81};
        return s;
    };
    acquisition::SampleBatch batch;
    batch.push_back(sampleOf(declared.front().nodeId)); // assigned: accepted silently
    batch.push_back(sampleOf(4711));
    batch.push_back(sampleOf(4711));
    Q_EMIT source->samplesReady(batch);
    ASSERT_EQ(said.count(), 1);
    EXPECT_EQ(said.at(0).at(0).value<quint16>(), 4711);
    EXPECT_FALSE(said.at(0).at(1).toBool());
    Q_EMIT source->samplesReady(batch);
    EXPECT_EQ(said.count(), 1) << "4711 is said once";

    // Every other id (65,534 of them): 15 more said one by one, then one "further" message.
    batch.clear();
    for (std::uint32_t id = 0; id <= 65535; ++id) {
        const bool assigned = std::any_of(declared.begin(), declared.end(),
                                          [&](const auto& n) { return n.nodeId == id; });
        if (!assigned && id != 4711)
            batch.push_back(sampleOf(static_cast<motion::NodeId>(id)));
    }
    Q_EMIT source->samplesReady(batch);
    ASSERT_EQ(said.count(), static_cast<int>(storage::UnknownNodeTally::kMaxTrackedIds) + 1);
    for (int i = 1; i < said.count() - 1; ++i)
        EXPECT_FALSE(said.at(i).at(1).toBool()) << i;
    EXPECT_TRUE(said.back().at(1).toBool());
    Q_EMIT source->samplesReady(batch);
    EXPECT_EQ(said.count(), static_cast<int>(storage::UnknownNodeTally::kMaxTrackedIds) + 1);
}
