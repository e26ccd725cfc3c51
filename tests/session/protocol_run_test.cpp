// A protocol being performed: Record starts the first step, Next step ends one and starts the
// next, Previous step abandons the current one and performs the one before again, Stop ends the
// step in progress, and the steps never reached have no times.
#include "rehab/session/protocol_run.h"

#include <gtest/gtest.h>

using namespace rehab;
using motion::AngleChannel;

namespace {

session::ProtocolRun upperLimbRight() {
    return session::ProtocolRun(
        motion::protocolPresetMovements(motion::ProtocolPreset::UpperLimbRight));
}

} // namespace

TEST(ProtocolRun, StepsTakeTheTimesOfRecordNextAndStop) {
    session::ProtocolRun run = upperLimbRight();
    ASSERT_EQ(run.stepCount(), 3);
    EXPECT_FALSE(run.currentStep().has_value());
    EXPECT_FALSE(run.next(1.0)); // nothing in progress before Record
    run.start(0.0);
    EXPECT_EQ(run.currentStep(), 0);
    run.setCurrentStartS(0.04); // the simulated movement began two samples later
    ASSERT_TRUE(run.next(6.0));
    run.setCurrentStartS(6.03);
    ASSERT_TRUE(run.next(12.5));
    EXPECT_EQ(run.currentStep(), 2);
    run.finish(15.0);
    EXPECT_TRUE(run.finished());
    const auto steps = run.steps();
    ASSERT_EQ(steps.size(), 3U);
    EXPECT_EQ(steps[0].movement, QStringLiteral("shoulder_r_flexion"));
    EXPECT_EQ(steps[0].startS, 0.04);
    EXPECT_EQ(steps[0].endS, 6.0);
    EXPECT_EQ(steps[1].startS, 6.03);
    EXPECT_EQ(steps[1].endS, 12.5);
    EXPECT_EQ(steps[2].startS, 12.5);
    EXPECT_EQ(steps[2].endS, 15.0);
}

TEST(ProtocolRun, PreviousPerformsTheStepBeforeAgainAndStopLeavesTheRestNotReached) {
    session::ProtocolRun run = upperLimbRight();
    run.start(0.0);
    EXPECT_FALSE(run.previous(1.0)); // nothing before the first step
    ASSERT_TRUE(run.next(5.0));
    ASSERT_TRUE(run.previous(7.0)); // step 2 abandoned, step 1 again from 7 s
    EXPECT_EQ(run.currentStep(), 0);
    auto steps = run.steps();
    EXPECT_EQ(steps[0].startS, 7.0);
    EXPECT_FALSE(steps[0].endS.has_value());
    EXPECT_FALSE(steps[1].startS.has_value());
    // A start reported once the protocol is done changes nothing.
    ASSERT_TRUE(run.next(11.0));
    run.finish(11.0);
    run.setCurrentStartS(20.0);
    steps = run.steps();
    EXPECT_EQ(steps[0].endS, 11.0);
    EXPECT_EQ(steps[1].startS, 11.0);
    EXPECT_EQ(steps[1].endS, 11.0);
    EXPECT_FALSE(steps[2].startS.has_value());
    EXPECT_FALSE(steps[2].endS.has_value());
    // Once every step is done, Previous performs the last one again.
    session::ProtocolRun all = upperLimbRight();
    all.start(0.0);
    all.next(1.0);
    all.next(2.0);
    all.next(3.0);
    EXPECT_TRUE(all.finished());
    EXPECT_FALSE(all.currentStep().has_value());
    ASSERT_TRUE(all.previous(4.0));
    EXPECT_EQ(all.currentStep(), 2);
    EXPECT_EQ(all.steps()[2].startS, 4.0);
    EXPECT_FALSE(all.steps()[2].endS.has_value());
}

TEST(ProtocolRun, AnEmptyProtocolHasNoStep) {
    session::ProtocolRun run;
    run.start(0.0);
    EXPECT_FALSE(run.currentStep().has_value());
    EXPECT_FALSE(run.next(1.0));
    EXPECT_TRUE(run.steps().empty());
}
