// Range-of-motion accumulation against the normal ranges (AAOS, resources/normative).
#include "allocation_counter.h"
#include "rehab/motion/normative_ranges.h"
#include "rehab/motion/range_of_motion.h"
#include "rehab/motion/units.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <optional>
#include <string>

namespace rehab::motion {
namespace {

AngleValues allChannels(double angleRad) {
    AngleValues v;
    v.fill(angleRad);
    return v;
}

TEST(RangeOfMotion, StartsEmpty) {
    const RangeAccumulator acc;
    for (std::size_t i = 0; i < kAngleChannelCount; ++i) {
        const AngleSummary& s = acc.summaries()[i];
        ASSERT_TRUE(s.channel.has_value());
        EXPECT_EQ(index(*s.channel), i);
        EXPECT_EQ(s.channelName(), angleChannelTable()[i].name);
        EXPECT_EQ(s.sampleCount, 0);
        EXPECT_EQ(s.outOfRangeCount, 0);
        EXPECT_EQ(s.rangeRad(), 0.0);
        // Nothing measured: no extremes, no share, no time outside (the live path has no times).
        EXPECT_FALSE(s.minDeg().has_value());
        EXPECT_FALSE(s.shareOfNormalRange().has_value());
        EXPECT_FALSE(s.outOfRangeS.has_value());
    }
}

TEST(RangeOfMotion, TracksExtremesAndCountsOutOfRange) {
    RangeAccumulator acc;
    // AAOS: elbow 0-150 deg, knee 0-135 deg, ankle 50 plantarflexion to 20 dorsiflexion, wrist
    // 70 extension to 80 flexion.
    for (double deg : {10.0, 120.0, -5.0, 150.0, 60.0}) {
        acc.add(allChannels(degToRad(deg)));
    }
    const AngleSummary& elbow = acc.summary(AngleChannel::ElbowRFlexion);
    EXPECT_EQ(elbow.sampleCount, 5);
    EXPECT_EQ(elbow.minRad, degToRad(-5.0));
    EXPECT_EQ(elbow.maxRad, degToRad(150.0));
    EXPECT_EQ(elbow.outOfRangeCount, 1); // -5 (150 is the normal maximum)
    EXPECT_NEAR(radToDeg(elbow.peakPositiveRad()), 150.0, 1e-12);
    EXPECT_NEAR(radToDeg(elbow.peakNegativeRad()), 5.0, 1e-12);
    // (150 - -5) / 150, two roundings.
    EXPECT_NEAR(elbow.shareOfNormalRange().value_or(0.0), 155.0 / 150.0, 1e-15);
    const AngleSummary& ankle = acc.summary(AngleChannel::AnkleLDorsiflexion);
    EXPECT_EQ(ankle.outOfRangeCount, 3); // 60, 120 and 150 are past 20 deg of dorsiflexion
    // Two roundings of ~2.2.
    EXPECT_NEAR(ankle.shareOfNormalRange().value_or(0.0), 155.0 / 70.0, 1e-14);
    const AngleSummary& wrist = acc.summary(AngleChannel::WristLFlexion);
    EXPECT_EQ(wrist.outOfRangeCount, 2); // 120 and 150 are past 80 deg of flexion

    // Exactly on the limits is inside.
    const AngleLimit knee = normativeRange(AngleChannel::KneeLFlexion).normal;
    RangeAccumulator edges;
    edges.add(allChannels(knee.minRad));
    edges.add(allChannels(knee.maxRad));
    EXPECT_EQ(edges.summary(AngleChannel::KneeLFlexion).outOfRangeCount, 0);
    EXPECT_EQ(edges.summary(AngleChannel::KneeLFlexion).shareOfNormalRange(), 1.0);
}

// The share of the normal range against the published values themselves (AAOS 1965 as tabulated
// by Norkin & White, the source resources/normative/rom_normative.txt cites), typed in here from
// that table rather than read from the program's copy: shoulder elevation 0-180 deg, shoulder
// flexion 60 extension to 180 flexion, elbow 0-150, knee 0-135, wrist 70 extension to 80 flexion;
// shoulder abduction has no published adduction value, so no arc. Over the whole range a joint
// reaches: from rest (0) through the middle to the end of the arc and past it. Tolerance 1e-12:
// the degrees go through two conversions to radians and one division, a few ulp of a share ~1.
TEST(RangeOfMotion, ShareOfTheNormalRangeIsThePublishedArcCovered) {
    struct Case {
        AngleChannel channel;
        double fromDeg;
        double toDeg;
        double publishedArcDeg;
    };
    const Case cases[] = {
        {AngleChannel::ShoulderRElevation, 0.0, 0.0, 180.0},
        {AngleChannel::ShoulderRElevation, 0.0, 90.0, 180.0},
        {AngleChannel::ShoulderLElevation, 0.0, 180.0, 180.0},
        {AngleChannel::ShoulderRFlexion, -60.0, 180.0, 240.0},
        {AngleChannel::ShoulderRFlexion, 0.0, 90.0, 240.0},
        {AngleChannel::ElbowLFlexion, 0.0, 150.0, 150.0},
        {AngleChannel::ElbowRFlexion, -10.0, 150.0, 150.0}, // hyperextension: past the arc
        {AngleChannel::KneeRFlexion, 5.0, 140.0, 135.0},
        {AngleChannel::WristLFlexion, -70.0, 80.0, 150.0},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(std::string(angleChannelInfo(c.channel).name));
        const double expected = (c.toDeg - c.fromDeg) / c.publishedArcDeg;
        // From the live accumulator...
        RangeAccumulator acc;
        AngleValues v = allChannels(std::numeric_limits<double>::quiet_NaN());
        for (double deg : {c.fromDeg, 0.5 * (c.fromDeg + c.toDeg), c.toDeg}) {
            v[index(c.channel)] = degToRad(deg);
            acc.add(v);
        }
        ASSERT_TRUE(acc.summary(c.channel).shareOfNormalRange().has_value());
        EXPECT_NEAR(*acc.summary(c.channel).shareOfNormalRange(), expected, 1e-12);
        // ...and from a summary known by its stored name only, as storage reads it back.
        AngleSummary stored = AngleSummary::named(angleChannelInfo(c.channel).name);
        ASSERT_EQ(stored.channel, std::optional(c.channel));
        stored.sampleCount = 3;
        stored.minRad = degToRad(c.fromDeg);
        stored.maxRad = degToRad(c.toDeg);
        ASSERT_TRUE(stored.shareOfNormalRange().has_value());
        EXPECT_NEAR(*stored.shareOfNormalRange(), expected, 1e-12);
    }

    // No published adduction value: no arc, no share (the same for the whole recording).
    RangeAccumulator abduction;
    for (double deg : {0.0, 90.0, 180.0}) {
        abduction.add(allChannels(degToRad(deg)));
    }
    EXPECT_EQ(abduction.summary(AngleChannel::ShoulderRAbduction).sampleCount, 3);
    EXPECT_FALSE(abduction.summary(AngleChannel::ShoulderRAbduction).shareOfNormalRange());
    EXPECT_FALSE(abduction.summary(AngleChannel::KneeRVarus).shareOfNormalRange());

    // A channel a newer body model adds keeps its name and extremes but has no normal range here.
    AngleSummary newer = AngleSummary::named("tail_r_wag");
    newer.sampleCount = 2;
    newer.maxRad = degToRad(90.0);
    EXPECT_FALSE(newer.channel.has_value());
    EXPECT_EQ(newer.channelName(), "tail_r_wag");
    EXPECT_NEAR(newer.rangeDeg(), 90.0, 1e-12);
    EXPECT_FALSE(newer.shareOfNormalRange().has_value());
}

TEST(RangeOfMotion, IgnoresNonFiniteAnglesAndResets) {
    RangeAccumulator acc;
    AngleValues v = allChannels(degToRad(30.0));
    v[index(AngleChannel::KneeRFlexion)] = std::numeric_limits<double>::quiet_NaN();
    v[index(AngleChannel::KneeLFlexion)] = std::numeric_limits<double>::infinity();
    acc.add(v);
    acc.add(allChannels(std::numeric_limits<double>::quiet_NaN()));
    EXPECT_EQ(acc.summary(AngleChannel::KneeRFlexion).sampleCount, 0);
    EXPECT_EQ(acc.summary(AngleChannel::KneeLFlexion).sampleCount, 0);
    EXPECT_EQ(acc.summary(AngleChannel::ElbowLFlexion).sampleCount, 1);
    EXPECT_EQ(acc.summary(AngleChannel::ElbowLFlexion).maxRad, degToRad(30.0));
    acc.reset();
    for (const AngleSummary& s : acc.summaries()) {
        EXPECT_EQ(s.sampleCount, 0);
        EXPECT_EQ(s.outOfRangeCount, 0);
    }
    EXPECT_EQ(acc.summary(AngleChannel::AnkleRDorsiflexion).channel,
              std::optional(AngleChannel::AnkleRDorsiflexion));
}

TEST(RangeOfMotion, AddDoesNotAllocate) {
    RangeAccumulator acc;
    const AngleValues a = allChannels(degToRad(20.0));
    const AngleValues b = allChannels(degToRad(200.0));
    acc.add(a); // lets any first-use initialisation happen outside the measured region
    std::int64_t allocations = 0;
    {
        test::AllocationCounter counter;
        for (int i = 0; i < 1000; ++i) {
            acc.add(i % 2 == 0 ? a : b);
        }
        allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0);
    EXPECT_EQ(acc.summary(AngleChannel::ElbowLFlexion).sampleCount, 1001);
}

TEST(RangeOfMotion, AllocationCounterSeesAllocations) {
    // Guards the test above against a counter that never counts.
    std::int64_t allocations = 0;
    {
        test::AllocationCounter counter;
        // A direct call, not a new-expression, so the optimiser may not elide it.
        void* volatile p = ::operator new(16);
        ::operator delete(p);
        allocations = counter.count();
    }
    EXPECT_EQ(allocations, 1);
}

} // namespace
} // namespace rehab::motion
