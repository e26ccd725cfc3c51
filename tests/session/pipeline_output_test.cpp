// The mailbox keeps the newest frame; the ring keeps the newest samples and readers never miss one
// that is still kept.
#include "rehab/session/pipeline_output.h"

#include <gtest/gtest.h>

using rehab::session::AngleFrame;
using rehab::session::BodyFrame;
using rehab::session::PipelineOutput;

TEST(PipelineOutput, MailboxHoldsTheNewestFrame) {
    PipelineOutput output(8);
    EXPECT_FALSE(output.latestFrame().has_value());
    BodyFrame frame;
    frame.sequence = 1;
    output.publishFrame(frame);
    frame.sequence = 2;
    output.publishFrame(frame);
    ASSERT_TRUE(output.latestFrame().has_value());
    EXPECT_EQ(output.latestFrame()->sequence, 2u);
    output.clear();
    EXPECT_FALSE(output.latestFrame().has_value());
}

TEST(PipelineOutput, ReaderGetsEverySampleInOrder) {
    PipelineOutput output(8);
    std::uint64_t cursor = 0;
    std::vector<AngleFrame> seen;
    for (int i = 0; i < 5; ++i) {
        output.pushAngles(AngleFrame{static_cast<double>(i), {}});
    }
    EXPECT_EQ(output.anglesSince(cursor, seen), 5u);
    EXPECT_EQ(output.anglesSince(cursor, seen), 0u);
    output.pushAngles(AngleFrame{5.0, {}});
    EXPECT_EQ(output.anglesSince(cursor, seen), 1u);
    ASSERT_EQ(seen.size(), 6u);
    for (std::size_t i = 0; i < seen.size(); ++i) {
        EXPECT_EQ(seen[i].timeS, static_cast<double>(i));
    }
}

TEST(PipelineOutput, ASlowReaderSkipsToTheOldestKeptSample) {
    PipelineOutput output(4);
    for (int i = 0; i < 10; ++i) {
        output.pushAngles(AngleFrame{static_cast<double>(i), {}});
    }
    std::uint64_t cursor = 0;
    std::vector<AngleFrame> seen;
    EXPECT_EQ(output.anglesSince(cursor, seen), 4u);
    ASSERT_EQ(seen.size(), 4u);
    EXPECT_EQ(seen.front().timeS, 6.0);
    EXPECT_EQ(seen.back().timeS, 9.0);
    EXPECT_EQ(cursor, 10u);
}
