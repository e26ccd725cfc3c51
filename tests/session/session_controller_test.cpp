// The controller runs the simulated suit into the pipeline on its worker thread and turns a
// recording into a summary, all through real threads and queued connections.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/units.h"
#include "rehab/session/session_controller.h"

#include <QTest>
#include <gtest/gtest.h>

using namespace rehab;

namespace {

std::unique_ptr<acquisition::SimulatedSuit> fastSuit() {
    auto config = acquisition::SimulatedSuitConfig::fullBody();
    config.simulator.exercise = motion::Exercise::ElbowFlexion;
    config.timeScale = 10.0; // ten simulated seconds per second keep the test short
    return std::make_unique<acquisition::SimulatedSuit>(config);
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
