// Issue 21 item 1: acquisition does not pass through the GUI thread. The simulated suit runs on
// the session's acquisition thread on its own clock, its samples reach the pipeline thread through
// the SampleQueue, and the pipeline thread feeds the recording writer. A slot on the GUI (test)
// thread that keeps it busy for 500 ms of the suit's clock and then stops the recording must
// neither hold the pipeline back nor lose or delay a stored sample.
//
// Truth: what the source emitted, tapped on the source's own thread (a direct connection, made
// after the session's own, so a tapped sample is already in the queue), compared with what a real
// SQLite file holds afterwards. Nothing here measures a duration: the GUI thread waits for the
// pipeline's clock, with a generous guard that only decides failure.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/session/pipeline_output.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <mutex>

using namespace rehab;

namespace {

/// Every sample the source emitted, in order, recorded on the source's thread.
struct EmittedSamples {
    std::mutex mutex;
    std::vector<motion::NodeSample> samples;

    std::size_t count() {
        const std::lock_guard lock(mutex);
        return samples.size();
    }
};

constexpr int kGuardMs = 60000; // decides failure only; a loaded machine is slow, never wrong

} // namespace

TEST(AcquisitionThread, ABlockedGuiThreadNeitherLosesNorDelaysAStoredSample) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("blocked-gui.sqlite"));
    auto db = storage::Database::open(path);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    storage::PatientRecord patient;
    patient.clinicId = QStringLiteral("P-BLOCKED-GUI");
    patient.displayName = QStringLiteral("Test Patient");
    patient.heightM = 1.75;
    const auto patientId = (*db)->patients().add(patient);
    ASSERT_TRUE(patientId.has_value()) << patientId.error().message;

    // Fifteen nodes at 100 Hz in real time over an ideal radio: every sample the nodes take
    // arrives, so the stored session must hold each one.
    auto config = acquisition::SimulatedSuitConfig::fullBody();
    config.simulator.exercise = motion::Exercise::ElbowFlexion;
    const double periodS = 1.0 / config.sampleRateHz;
    session::SessionController controller(std::make_unique<acquisition::SimulatedSuit>(config),
                                          1.75);
    EmittedSamples emitted;
    QObject::connect(
        &controller.source(), &acquisition::SensorSource::samplesReady, &controller,
        [&emitted](const acquisition::SampleBatch& batch) {
            const std::lock_guard lock(emitted.mutex);
            emitted.samples.insert(emitted.samples.end(), batch.begin(), batch.end());
        },
        Qt::DirectConnection);
    const auto output = controller.output();
    controller.start();
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            const auto frame = output->latestFrame();
            return frame && frame->timeS > 0.5;
        },
        kGuardMs));

    storage::SessionRecord header;
    header.patientId = *patientId;
    header.startedAtUtc = QDateTime::currentDateTimeUtc();
    header.exercise = QStringLiteral("simulated_circuit");
    header.sourceDescription = controller.source().description();
    header.simulated = true;
    header.sampleRateHz = config.sampleRateHz;
    for (const auto& node : controller.source().nodes()) {
        const auto name = motion::segmentName(node.segment);
        header.nodes.push_back(
            {node.nodeId,
             session::SessionController::nodeKeyOf(controller.source(), node.nodeId),
             QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size())),
             {},
             {}});
    }
    auto writer =
        std::make_unique<storage::RecordingWriter>(storage::ConnectionSettings::sqlite(path));
    ASSERT_TRUE(writer->start(header).has_value());
    controller.startRecording(std::move(writer));
    // The stream time that is the session's zero (toRecordingTimeS subtracts it).
    constexpr double kLateStreamS = 1e6;
    const double originS = kLateStreamS - controller.toRecordingTimeS(kLateStreamS).value_or(0.0);
    ASSERT_TRUE(
        QTest::qWaitFor([&] { return controller.recordingTimeS().value_or(0.0) > 1.0; }, kGuardMs));

    // The GUI thread busy in a slot, processing no event, until the pipeline's newest frame is
    // 500 ms of the suit's clock later than when it began; then Stop, still inside the slot.
    bool ran = false;
    bool pipelineWentOn = false;
    std::size_t emittedBeforeStop = 0;
    session::RecordingSummary summary;
    QObject gui;
    QTimer::singleShot(0, &gui, [&] {
        const double blockedAtS = output->latestFrame()->timeS;
        QElapsedTimer guard;
        guard.start();
        while (output->latestFrame()->timeS < blockedAtS + 0.5 && guard.elapsed() < kGuardMs) {
            QThread::yieldCurrentThread();
        }
        pipelineWentOn = output->latestFrame()->timeS >= blockedAtS + 0.5;
        emittedBeforeStop = emitted.count();
        summary = controller.stopRecording();
        ran = true;
    });
    ASSERT_TRUE(QTest::qWaitFor([&] { return ran; }, 2 * kGuardMs));
    EXPECT_TRUE(pipelineWentOn) << "the pipeline waited for the blocked GUI thread";
    ASSERT_GT(summary.storedSessionId, 0)
        << (summary.storageError ? summary.storageError->message : std::string());
    EXPECT_EQ(controller.droppedQueueSamples(), 0U);

    // What the source emitted before Stop, by node, on the session's clock.
    std::map<motion::NodeId, std::vector<motion::NodeSample>> sent;
    {
        const std::lock_guard lock(emitted.mutex);
        for (std::size_t i = 0; i < emittedBeforeStop; ++i) {
            sent[emitted.samples[i].nodeId].push_back(emitted.samples[i]);
        }
    }
    ASSERT_EQ(sent.size(), config.segments.size());
    for (const auto& [nodeId, samples] : sent) {
        SCOPED_TRACE(testing::Message() << "node " << nodeId);
        const auto stored = (*db)->recordings().rawSamples(summary.storedSessionId, nodeId);
        ASSERT_TRUE(stored.has_value()) << stored.error().message;
        ASSERT_FALSE(stored->empty());
        // The first stored sample: the node's first at or after the session's zero (the newest
        // frame at Record; the pipeline keeps the samples of nodes ahead of it), within one period
        // of it. Tolerance 1.5 us: the database stores times to the microsecond.
        constexpr double kStoredTimeToleranceS = 1.5e-6;
        std::size_t first = 0;
        while (first < samples.size() && samples[first].sample.timeS - originS <
                                             stored->front().sample.timeS - kStoredTimeToleranceS) {
            ++first;
        }
        ASSERT_LT(first, samples.size());
        EXPECT_GE(samples[first].sample.timeS - originS, -kStoredTimeToleranceS);
        EXPECT_LT(samples[first].sample.timeS - originS, periodS - kStoredTimeToleranceS);
        ASSERT_GT(first, 0U);
        EXPECT_LT(samples[first - 1].sample.timeS - originS, -kStoredTimeToleranceS)
            << "a sample at or after the session's zero was not stored";
        // Every sample emitted before Stop is stored, in order, at its own time: none lost, none
        // left behind in a queue. Stop may come while a later batch is being emitted; what is
        // stored after the last one counted here must still be the source's next samples.
        const std::size_t expected = samples.size() - first;
        ASSERT_GE(stored->size(), expected);
        for (std::size_t i = 0; i < expected; ++i) {
            const motion::NodeSample& s = samples[first + i];
            const motion::NodeSample& r = (*stored)[i];
            ASSERT_NEAR(r.sample.timeS, s.sample.timeS - originS, kStoredTimeToleranceS) << i;
            ASSERT_FALSE(r.interpolated) << i;
            // Stored as float32: 1e-6 relative, and the gyroscope reads up to a few rad/s.
            ASSERT_NEAR(r.sample.gyrRadPerS.x(), s.sample.gyrRadPerS.x(), 1e-5) << i;
            if (i > 0) {
                // Gap-free: one sample period after the previous one (the ideal radio and clock
                // leave nothing to fill; the tolerance is the storage's microsecond).
                ASSERT_NEAR(r.sample.timeS - (*stored)[i - 1].sample.timeS, periodS,
                            2 * kStoredTimeToleranceS)
                    << i;
            }
        }
        // The stored run covers the 500 ms of the block, and more.
        EXPECT_GT(stored->back().sample.timeS, 1.5);
    }
    controller.stop();
}
