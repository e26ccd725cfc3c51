// The timeline: counter wrap-around, clock offset and drift, jitter, loss, reordering,
// duplicates, late packets, short gaps filled and marked, long gaps left as gaps.
#include "rehab/acquisition/timeline.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <random>

using rehab::acquisition::NodeTimeline;
using rehab::acquisition::Timeline;
using rehab::acquisition::TimelineConfig;
using rehab::acquisition::protocol::DropReason;
using rehab::motion::ImuSample;
using rehab::motion::NodeSample;

namespace {

/// A node's clock: nodeUs = (trueUs * (1 + drift)) + offset, truncated to 32 bits on the air.
struct NodeClock {
    double offsetUs = 0.0;
    double driftPpm = 0.0;
    std::uint32_t onAir(double trueUs) const {
        const double us = trueUs * (1.0 + driftPpm * 1e-6) + offsetUs;
        return static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::llround(us)) &
                                          0xFFFFFFFFULL);
    }
};

ImuSample reading(double value) {
    ImuSample s;
    s.gyrRadPerS = {value, 2.0 * value, -value};
    s.accMPerS2 = {0.0, 0.0, 9.81 + value};
    s.magMicroT = {value, 21.0, -42.0};
    return s;
}

} // namespace

TEST(Timeline, InOrderSamplesAreReleasedAtOnceAcrossTheSequenceWrap) {
    TimelineConfig config;
    NodeTimeline node(3, config);
    std::vector<NodeSample> out;
    const std::uint16_t seq0 = 65500; // wraps after 36 samples
    for (int i = 0; i < 200; ++i) {
        const auto seq = static_cast<std::uint16_t>(seq0 + i);
        const double trueUs = i * 10000.0;
        out.clear();
        node.push(seq, static_cast<std::uint32_t>(trueUs), reading(i), 5000 + i * 10000, out);
        // No waiting in the normal case: the sample comes out with the call that delivers it.
        ASSERT_EQ(out.size(), 1u) << "sample " << i;
        EXPECT_FALSE(out[0].interpolated);
        EXPECT_FALSE(out[0].afterGap);
        EXPECT_DOUBLE_EQ(out[0].sample.gyrRadPerS.x(), i);
    }
    EXPECT_EQ(node.stats().released, 200u);
    EXPECT_EQ(node.stats().missing, 0u);
}

TEST(Timeline, TimestampWrapKeepsTimeGoingForward) {
    NodeTimeline node(1, TimelineConfig{});
    std::vector<NodeSample> out;
    const NodeClock clock{4294967295.0 - 500000.0, 0.0}; // wraps after half a second
    for (int i = 0; i < 150; ++i) {
        node.push(static_cast<std::uint16_t>(i), clock.onAir(i * 10000.0), reading(0), i * 10000,
                  out);
    }
    ASSERT_EQ(out.size(), 150u);
    for (std::size_t i = 1; i < out.size(); ++i) {
        // Exactly one period apart to the microsecond (no jitter, no drift here).
        EXPECT_NEAR(out[i].sample.timeS - out[i - 1].sample.timeS, 0.01, 1.5e-6) << i;
    }
}

TEST(Timeline, TwoNodesWithDifferentOffsetsAndDriftsAlignWithinOneMillisecond) {
    TimelineConfig config;
    Timeline timeline(config);
    // Offsets of seconds and drifts of +-80 ppm (crystals are specified to +-50 ppm, aged and
    // warm ones drift further). Arrivals: 4 ms of radio latency plus up to 20 ms of jitter, 10 %
    // loss, and the jitter reorders packets.
    const std::map<std::uint16_t, NodeClock> clocks = {{1, {1.234e6, 80.0}}, {2, {7.5e6, -60.0}}};
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> jitter(0.0, 20000.0);
    std::bernoulli_distribution lost(0.10);
    struct Packet {
        std::int64_t arrivalUs;
        std::uint16_t node;
        int index;
    };
    std::vector<Packet> packets;
    const int samples = 100 * 60; // one minute at 100 Hz
    for (int i = 0; i < samples; ++i) {
        for (const auto& [id, clock] : clocks) {
            if (!lost(rng)) {
                packets.push_back(
                    {static_cast<std::int64_t>(i * 10000.0 + 4000.0 + jitter(rng)), id, i});
            }
        }
    }
    std::stable_sort(packets.begin(), packets.end(),
                     [](const Packet& a, const Packet& b) { return a.arrivalUs < b.arrivalUs; });
    // session time of each released measured sample, by node and true index
    std::map<std::uint16_t, std::map<int, double>> sessionS;
    std::vector<NodeSample> out;
    for (const Packet& p : packets) {
        out.clear();
        const double trueUs = p.index * 10000.0;
        ImuSample r = reading(p.index); // the index rides in the reading to identify samples
        timeline.push(p.node, static_cast<std::uint16_t>(p.index), clocks.at(p.node).onAir(trueUs),
                      r, p.arrivalUs, out);
        for (const auto& s : out) {
            if (!s.interpolated) {
                sessionS[s.nodeId][static_cast<int>(s.sample.gyrRadPerS.x())] = s.sample.timeS;
            }
        }
    }
    // After 10 s of warm-up, the same true instant maps to the same session time on both nodes,
    // and to the true time plus the least radio latency (4 ms) with a constant bias below the
    // jitter's lowest values. 1 ms: a tenth of the sample period at 100 Hz; the bias of a block
    // minimum of 20 ms uniform jitter over ~45 samples is ~0.45 ms, the same for both nodes.
    double worstBetween = 0.0;
    double worstTrue = 0.0;
    int compared = 0;
    for (const auto& [index, t1] : sessionS[1]) {
        if (index < 1000) {
            continue;
        }
        const double trueS = index * 0.01 + 0.004;
        worstTrue = std::max(worstTrue, std::abs(t1 - trueS));
        const auto other = sessionS[2].find(index);
        if (other != sessionS[2].end()) {
            worstBetween = std::max(worstBetween, std::abs(t1 - other->second));
            ++compared;
        }
    }
    EXPECT_GT(compared, 3000);
    EXPECT_LT(worstBetween, 0.001);
    EXPECT_LT(worstTrue, 0.001);
    const auto* n1 = timeline.node(1);
    ASSERT_NE(n1, nullptr);
    // The drift estimate: 80 ppm to within 20 ppm. The block minima scatter by about 0.45 ms,
    // which over 60 blocks spread across 30 s gives a slope standard error of about 6 ppm; 20 is
    // three of those. (What matters is the alignment above: 20 ppm over the 15 s half-window is
    // 0.3 ms.)
    EXPECT_NEAR(n1->clock().driftPpm, -80.0 / (1.0 + 80e-6), 20.0);
    EXPECT_NEAR(n1->stats().lossFraction(), 0.10, 0.02); // 6000 samples: binomial sd 0.4 %
}

TEST(Timeline, ShortGapsAreInterpolatedAndMarkedLongGapsAreNot) {
    TimelineConfig config; // fill up to 50 ms at 100 Hz: 5 samples
    NodeTimeline node(4, config);
    std::vector<NodeSample> out;
    std::int64_t nowUs = 0;
    const auto send = [&](int i) {
        nowUs = i * 10000 + 3000;
        node.push(static_cast<std::uint16_t>(i), static_cast<std::uint32_t>(i * 10000), reading(i),
                  nowUs, out);
    };
    for (int i = 0; i <= 10; ++i) {
        send(i);
    }
    // Samples 11..13 are lost (30 ms): filled.
    for (int i = 14; i <= 30; ++i) {
        send(i);
    }
    // Samples 31..45 are lost (150 ms): a gap.
    for (int i = 46; i <= 60; ++i) {
        send(i);
    }
    node.advance(nowUs + 100000, out);

    std::vector<int> interpolated;
    std::vector<int> afterGap;
    for (const auto& s : out) {
        const int index = static_cast<int>(std::lround(s.sample.timeS * 100.0 - 0.3));
        if (s.interpolated) {
            interpolated.push_back(index);
            // Linear between sample 10 and sample 14: the reading's value is its index.
            EXPECT_NEAR(s.sample.gyrRadPerS.x(), index, 1e-9);
            EXPECT_NEAR(s.sample.accMPerS2.z(), 9.81 + index, 1e-9);
        }
        if (s.afterGap) {
            afterGap.push_back(index);
        }
    }
    EXPECT_EQ(interpolated, (std::vector<int>{11, 12, 13}));
    EXPECT_EQ(afterGap, (std::vector<int>{46}));
    for (std::size_t i = 1; i < out.size(); ++i) {
        EXPECT_GT(out[i].sample.timeS, out[i - 1].sample.timeS);
    }
    EXPECT_EQ(node.stats().interpolated, 3u);
    EXPECT_EQ(node.stats().missing, 18u);
    EXPECT_EQ(node.stats().longGaps, 1u);
    EXPECT_EQ(node.stats().released, 61u - 18u);
}

TEST(Timeline, ReorderedSamplesComeOutInOrderDuplicatesAndLateOnesAreDropped) {
    NodeTimeline node(2, TimelineConfig{});
    std::vector<NodeSample> out;
    const auto send = [&](int i, std::int64_t arrivalUs) {
        node.push(static_cast<std::uint16_t>(i), static_cast<std::uint32_t>(i * 10000), reading(i),
                  arrivalUs, out);
    };
    send(0, 1000);
    send(2, 21000); // 1 is late: 2 waits
    EXPECT_EQ(out.size(), 1u);
    send(1, 22000); // 1 arrives within the reorder window: both come out, in order
    ASSERT_EQ(out.size(), 3u);
    EXPECT_DOUBLE_EQ(out[1].sample.gyrRadPerS.x(), 1.0);
    EXPECT_DOUBLE_EQ(out[2].sample.gyrRadPerS.x(), 2.0);
    send(2, 23000); // a duplicate
    EXPECT_EQ(node.stats().drops[DropReason::DuplicateSample], 1u);
    send(4, 41000);
    node.advance(41000 + 70000, out); // 3 never came within 60 ms: filled (one sample, 10 ms)
    send(3, 200000);                  // ... and when it turns up, it is late
    EXPECT_EQ(node.stats().drops[DropReason::LateSample], 1u);
    EXPECT_EQ(out.size(), 5u);
    EXPECT_TRUE(out[3].interpolated);
}

TEST(Timeline, AGapLongerThanTheSequenceRangeIsUnwrappedByTime) {
    TimelineConfig config;
    config.sampleRateHz = 200.0;
    NodeTimeline node(7, config);
    std::vector<NodeSample> out;
    for (int i = 0; i < 10; ++i) {
        node.push(static_cast<std::uint16_t>(i), static_cast<std::uint32_t>(i * 5000), reading(0),
                  i * 5000, out);
    }
    // 80000 samples later (400 s, more than 65536 samples): the counter wrapped once.
    const int later = 80010;
    node.push(static_cast<std::uint16_t>(later), static_cast<std::uint32_t>(later * 5000LL),
              reading(0), later * 5000LL, out);
    EXPECT_EQ(out.size(), 10u); // the first sample after the hole waits for the reorder window
    node.advance(later * 5000LL + 100000, out);
    ASSERT_EQ(out.size(), 11u);
    EXPECT_TRUE(out.back().afterGap);
    EXPECT_EQ(node.stats().missing, 80000u);
    EXPECT_NEAR(out.back().sample.timeS - out[9].sample.timeS, 80001 * 0.005, 1e-5);
}

TEST(Timeline, ANodeThatRestartsItsCountersStartsAfreshAfterAGap) {
    NodeTimeline node(8, TimelineConfig{});
    std::vector<NodeSample> out;
    for (int i = 0; i < 6000; ++i) {
        node.push(static_cast<std::uint16_t>(i), static_cast<std::uint32_t>(i * 10000), reading(0),
                  i * 10000, out);
    }
    const std::int64_t rebootUs = 6000 * 10000 + 2000000;
    for (int i = 0; i < 10; ++i) {
        node.push(static_cast<std::uint16_t>(i), static_cast<std::uint32_t>(i * 10000), reading(0),
                  rebootUs + i * 10000, out);
    }
    ASSERT_EQ(out.size(), 6010u);
    EXPECT_TRUE(out[6000].afterGap);
    EXPECT_GT(out[6000].sample.timeS, out[5999].sample.timeS);
    // The new clock is fitted from scratch: the samples land at their arrival times.
    EXPECT_NEAR(out[6009].sample.timeS, static_cast<double>(rebootUs + 90000) * 1e-6, 1e-3);
}

// A radio (or an attacker) sending every node id there is: the first Timeline::kMaxNodes ids get
// a timeline, the rest are dropped and counted, so memory and work stay bounded; the declared
// nodes' samples still come through.
TEST(Timeline, AStreamOfNodeIdsCreatesAtMostSixtyFourTimelines) {
    Timeline timeline(TimelineConfig{});
    std::vector<NodeSample> out;
    for (int id = 1; id <= 65534; ++id) {
        timeline.push(static_cast<rehab::motion::NodeId>(id), 0, 0, reading(0), 0, out);
    }
    EXPECT_EQ(timeline.nodes().size(), 64u);
    EXPECT_EQ(timeline.refusedSamples(), 65534u - 64u);
    EXPECT_EQ(timeline.node(4711), nullptr);
    // A known node goes on as before.
    timeline.push(1, 1, 10000, reading(0), 10000, out);
    EXPECT_EQ(timeline.node(1)->stats().received, 2u);
}

TEST(Timeline, ANodeWithItsOwnRateIsCountedAndFilledAtThatRate) {
    // A 60 Hz node (a Movella DOT) in a 100 Hz session: four lost samples are 66.7 ms, longer
    // than the 50 ms that may be filled, so they stay a gap (at the session's 10 ms period they
    // would count as 40 ms and be invented); one lost sample is filled between its neighbours.
    TimelineConfig config; // 100 Hz
    Timeline timeline(config);
    ASSERT_TRUE(timeline.addNode(101, 60.0));
    EXPECT_TRUE(timeline.addNode(101, 60.0));   // again at the same rate: fine
    EXPECT_FALSE(timeline.addNode(101, 120.0)); // not at another
    std::vector<NodeSample> out;
    const double periodUs = 1e6 / 60.0;
    for (int k = 0; k < 30; ++k) {
        if ((k >= 12 && k <= 15) || k == 20) {
            continue; // lost
        }
        const double trueUs = k * periodUs;
        timeline.push(101, static_cast<std::uint16_t>(k), static_cast<std::uint32_t>(trueUs),
                      reading(k), static_cast<std::int64_t>(trueUs) + 3000, out);
    }
    timeline.advance(static_cast<std::int64_t>(40 * periodUs), out);
    const auto* node = timeline.node(101);
    ASSERT_NE(node, nullptr);
    EXPECT_DOUBLE_EQ(node->periodUs(), periodUs);
    EXPECT_EQ(node->stats().missing, 5u);
    EXPECT_EQ(node->stats().interpolated, 1u);
    EXPECT_EQ(node->stats().longGaps, 1u);
    ASSERT_EQ(out.size(), 26u);
    EXPECT_TRUE(
        std::any_of(out.begin(), out.end(), [](const NodeSample& s) { return s.afterGap; }));
    const auto filled =
        std::find_if(out.begin(), out.end(), [](const NodeSample& s) { return s.interpolated; });
    ASSERT_NE(filled, out.end());
    // linear interpolation of readings 19 and 21 (1e-9: double arithmetic on small values)
    EXPECT_NEAR(filled->sample.gyrRadPerS.x(), 20.0, 1e-9);
    // and the node that was not given a rate keeps the session's
    timeline.push(7, 0, 0, reading(0), 0, out);
    EXPECT_DOUBLE_EQ(timeline.node(7)->periodUs(), 10000.0);
}
