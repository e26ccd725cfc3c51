// The clinical angles of known poses (exact data), their decomposition, the Table 1 checks and the
// repetition count of the clinical summary.
#include "motion_test_support.h"
#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/range_of_motion.h"
#include "rehab/motion/units.h"
#include "test_rotations.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace rehab::motion {
namespace {

// A few quaternion products, a rotation matrix and an atan2 per angle: rounding only.
constexpr double kExactTolRad = 1e-9;

using test::about;
using test::neutralJoints;
using test::poseFromJoints;

constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();

/// Every channel 0 but the given ones (NaN: expected not defined); the plane of elevation and the
/// horizontal abduction of an arm hanging are not defined, so they default to NaN.
void expectOnly(const AngleValues& angles,
                std::initializer_list<std::pair<AngleChannel, double>> expectedDeg) {
    for (const AngleChannelInfo& info : angleChannelTable()) {
        const bool hanging =
            info.kind == AngleKind::PlaneOfElevation || info.kind == AngleKind::HorizontalAbduction;
        double expected = hanging ? kUndefined : 0.0;
        for (const auto& [c, deg] : expectedDeg) {
            if (c == info.channel) {
                expected = degToRad(deg);
            }
        }
        if (std::isnan(expected)) {
            EXPECT_TRUE(std::isnan(angles[index(info.channel)])) << info.name;
        } else {
            EXPECT_NEAR(angles[index(info.channel)], expected, kExactTolRad) << info.name;
        }
    }
}

using testsupport::kX;
using testsupport::kY;
using testsupport::kZ;

TEST(ClinicalAngles, NeutralStandingIsZeroEverywhere) {
    expectOnly(clinicalAngles(Pose::neutral()), {});
    expectOnly(clinicalAngles(poseFromJoints(neutralJoints(), 123.0)), {});
}

TEST(ClinicalAngles, KnownPosesComeOutExactly) {
    auto joints = neutralJoints();
    joints[index(Joint::ElbowR)] = about(90.0, kZ);
    expectOnly(clinicalAngles(poseFromJoints(joints, 40.0)), {{AngleChannel::ElbowRFlexion, 90.0}});

    // 90 deg abduction of the right arm: the arm rises sideways, towards +z, about -x.
    joints = neutralJoints();
    joints[index(Joint::ShoulderR)] = about(-90.0, kX);
    joints[index(Joint::ShoulderL)] = about(90.0, kX);
    // The arm is horizontal in the frontal plane: elevation 90, plane 0, no flexion reading.
    expectOnly(clinicalAngles(poseFromJoints(joints, -15.0)),
               {{AngleChannel::ShoulderRAbduction, 90.0},
                {AngleChannel::ShoulderLAbduction, 90.0},
                {AngleChannel::ShoulderRElevation, 90.0},
                {AngleChannel::ShoulderLElevation, 90.0},
                {AngleChannel::ShoulderRPlaneOfElevation, 0.0},
                {AngleChannel::ShoulderLPlaneOfElevation, 0.0},
                {AngleChannel::ShoulderRHorizontalAbduction, 0.0},
                {AngleChannel::ShoulderLHorizontalAbduction, 0.0},
                {AngleChannel::ShoulderRFlexion, kUndefined},
                {AngleChannel::ShoulderLFlexion, kUndefined}});

    // 30 deg of right wrist flexion (palm side, about +x) and 15 of radial deviation (towards the
    // thumb, anterior: about +z); the left ankle inverted by 20 (the sole turns to the right, about
    // -x), the right forearm pronated by 70 (about +y).
    joints = neutralJoints();
    joints[index(Joint::WristR)] = about(30.0, kX) * about(15.0, kZ);
    joints[index(Joint::AnkleL)] = about(-20.0, kX);
    joints[index(Joint::ElbowR)] = about(70.0, kY);
    expectOnly(clinicalAngles(poseFromJoints(joints)), {{AngleChannel::WristRFlexion, 30.0},
                                                        {AngleChannel::WristRRadialDeviation, 15.0},
                                                        {AngleChannel::AnkleLInversion, 20.0},
                                                        {AngleChannel::ForearmRPronation, 70.0}});

    joints = neutralJoints();
    joints[index(Joint::HipL)] = about(30.0, kZ);
    expectOnly(clinicalAngles(poseFromJoints(joints)), {{AngleChannel::HipLFlexion, 30.0}});

    joints = neutralJoints();
    joints[index(Joint::KneeR)] = about(-60.0, kZ);
    joints[index(Joint::AnkleL)] = about(-20.0, kZ);
    joints[index(Joint::Spine)] = about(-25.0, kZ);   // bending forward
    joints[index(Joint::Cervical)] = about(12.0, kX); // tilting the head to the right
    expectOnly(clinicalAngles(poseFromJoints(joints)), {{AngleChannel::KneeRFlexion, 60.0},
                                                        {AngleChannel::AnkleLDorsiflexion, -20.0},
                                                        {AngleChannel::SpineFlexion, 25.0},
                                                        {AngleChannel::NeckLateralBending, 12.0}});

    // Internal rotation turns the front of the limb towards the midline: about +y on the right.
    joints = neutralJoints();
    joints[index(Joint::HipR)] = about(15.0, kY);
    joints[index(Joint::ShoulderL)] = about(-35.0, kY);
    joints[index(Joint::Spine)] = about(-20.0, kY); // the trunk turns to the right
    expectOnly(clinicalAngles(poseFromJoints(joints)),
               {{AngleChannel::HipRInternalRotation, 15.0},
                {AngleChannel::ShoulderLInternalRotation, 35.0},
                {AngleChannel::SpineAxialRotation, 20.0}});
}

TEST(ClinicalAngles, CardanZxyRoundTripsAwayFromTheLock) {
    std::mt19937_64 rng(31);
    for (int i = 0; i < 500; ++i) {
        const double a = test::uniform(rng, -kPi, kPi);
        const double b = test::uniform(rng, -1.5, 1.5);
        const double c = test::uniform(rng, -kPi, kPi);
        const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(a, kZ)) *
                                     Eigen::AngleAxisd(b, kX) * Eigen::AngleAxisd(c, kY);
        const Eigen::Vector3d zxy = cardanZxyRad(q);
        // cos b >= 0.07 keeps the conditioning within ~15x of rounding.
        EXPECT_NEAR(zxy[0], a, 1e-10);
        EXPECT_NEAR(zxy[1], b, 1e-10);
        EXPECT_NEAR(zxy[2], c, 1e-10);
    }
    // At the lock the whole rotation about the common axis goes to the first angle.
    const Eigen::Vector3d locked = cardanZxyRad(Eigen::Quaterniond(Eigen::AngleAxisd(0.4, kZ)) *
                                                Eigen::AngleAxisd(kPi / 2, kX));
    EXPECT_NEAR(locked[0], 0.4, 1e-9);
    EXPECT_NEAR(locked[1], kPi / 2, 1e-9);
    EXPECT_NEAR(locked[2], 0.0, 1e-9);
}

TEST(ClinicalAngles, CardanOfEveryAxisOrderRoundTrips) {
    // The plain formula: R = Ri(a) Rj(b) Rk(c) built from three axis-angle rotations.
    std::mt19937_64 rng(32);
    const std::array<Eigen::Vector3d, 3> axes{kX, kY, kZ};
    const std::array<std::array<int, 3>, 6> orders{
        {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};
    for (const auto& [i, j, k] : orders) {
        for (int n = 0; n < 200; ++n) {
            const double a = test::uniform(rng, -kPi, kPi);
            const double b = test::uniform(rng, -1.5, 1.5);
            const double c = test::uniform(rng, -kPi, kPi);
            const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(a, axes[i])) *
                                         Eigen::AngleAxisd(b, axes[j]) *
                                         Eigen::AngleAxisd(c, axes[k]);
            const Eigen::Vector3d abc = cardanRad(q, i, j, k);
            // As the Z-X-Y round trip above.
            EXPECT_NEAR(abc[0], a, 1e-10) << i << j << k;
            EXPECT_NEAR(abc[1], b, 1e-10) << i << j << k;
            EXPECT_NEAR(abc[2], c, 1e-10) << i << j << k;
        }
    }
}

TEST(ClinicalAngles, FlagsUseTheNormalRangesAndExtensionIsNormal) {
    auto joints = neutralJoints();
    joints[index(Joint::ElbowR)] = about(160.0, kZ);    // AAOS: 0-150
    joints[index(Joint::KneeL)] = about(10.0, kZ);      // 10 deg of hyperextension (AAOS: 0)
    joints[index(Joint::HipR)] = about(-20.0, kZ);      // 20 deg of extension (AAOS: 30)
    joints[index(Joint::AnkleR)] = about(-40.0, kZ);    // 40 deg of plantarflexion (AAOS: 50)
    joints[index(Joint::WristL)] = about(60.0, kX);     // 60 deg of extension (AAOS: 70)
    joints[index(Joint::ShoulderL)] = about(-50.0, kZ); // 50 deg of extension (AAOS: 60)
    const AngleValues angles = clinicalAngles(poseFromJoints(joints));
    EXPECT_NEAR(radToDeg(angles[index(AngleChannel::HipRFlexion)]), -20.0, 1e-9);
    EXPECT_NEAR(radToDeg(angles[index(AngleChannel::AnkleRDorsiflexion)]), -40.0, 1e-9);
    EXPECT_NEAR(radToDeg(angles[index(AngleChannel::WristLFlexion)]), -60.0, 1e-9);
    EXPECT_NEAR(radToDeg(angles[index(AngleChannel::ShoulderLFlexion)]), -50.0, 1e-9);
    const AngleLimits limits = defaultAngleLimits();
    auto flagged = [&](AngleChannel c) {
        return isOutOfRange(angles[index(c)], limits[index(c)]);
    };
    EXPECT_TRUE(flagged(AngleChannel::ElbowRFlexion));
    EXPECT_TRUE(flagged(AngleChannel::KneeLFlexion));
    EXPECT_FALSE(flagged(AngleChannel::HipRFlexion));
    EXPECT_FALSE(flagged(AngleChannel::AnkleRDorsiflexion));
    EXPECT_FALSE(flagged(AngleChannel::WristLFlexion));
    EXPECT_FALSE(flagged(AngleChannel::ShoulderLFlexion));
    // Within the tolerance the limit is not flagged (noise about an extended joint).
    EXPECT_FALSE(isOutOfRange(degToRad(151.0), limits[index(AngleChannel::ElbowRFlexion)]));
    EXPECT_FALSE(isOutOfRange(degToRad(-1.0), limits[index(AngleChannel::KneeLFlexion)]));
    // A direction without a published value (the plane of elevation) is never flagged.
    EXPECT_FALSE(
        isOutOfRange(degToRad(200.0), limits[index(AngleChannel::ShoulderRPlaneOfElevation)]));

    RangeAccumulator range;
    range.add(angles);
    range.add(clinicalAngles(Pose::neutral()));
    EXPECT_EQ(range.summary(AngleChannel::ElbowRFlexion).outOfRangeCount, 1);
    EXPECT_EQ(range.summary(AngleChannel::KneeLFlexion).outOfRangeCount, 1);
    EXPECT_EQ(range.summary(AngleChannel::HipRFlexion).outOfRangeCount, 0);
    EXPECT_EQ(range.summary(AngleChannel::ElbowLFlexion).outOfRangeCount, 0);
    // The summary gives each direction's peak and the arc.
    const AngleSummary& hip = range.summary(AngleChannel::HipRFlexion);
    EXPECT_NEAR(radToDeg(hip.peakNegativeRad()), 20.0, 1e-9);
    EXPECT_NEAR(radToDeg(hip.peakPositiveRad()), 0.0, 1e-9);
    EXPECT_NEAR(radToDeg(hip.rangeRad()), 20.0, 1e-9);
    // AAOS hip: 30 extension to 120 flexion, an arc of 150.
    EXPECT_NEAR(hip.shareOfNormalRange().value_or(0.0), 20.0 / 150.0, 1e-9);
}

TEST(ClinicalSummary, CountsRepetitionsWithTheirRangeAndDuration) {
    std::vector<double> times;
    std::vector<double> elbow;
    // Five flexions of 0 -> 100 deg, 4 s each, a pause of 1 s between them, and noise-like wobble
    // of 2 deg that must not count.
    for (int k = 0; k < 2500; ++k) {
        const double t = 0.01 * k;
        const double cycle = std::fmod(t, 5.0);
        const double flexDeg = cycle < 4.0 ? 50.0 * (1.0 - std::cos(2.0 * kPi * cycle / 4.0)) : 0.0;
        times.push_back(t);
        elbow.push_back(degToRad(flexDeg + 2.0 * std::sin(2.0 * kPi * 7.0 * t)));
    }
    const std::vector<Repetition> reps = countRepetitions(times, elbow);
    ASSERT_EQ(reps.size(), 5U);
    for (const Repetition& r : reps) {
        // 100 deg of movement plus up to 2 deg of wobble at either end.
        EXPECT_NEAR(radToDeg(r.rangeRad()), 100.0, 4.5);
        // It leaves and re-enters the rest band (25% of the range) a third of a cycle apart
        // from its start and end: 4 s * (1 - 2 * acos(1 - 2 * 0.25) / 2pi) = 2.67 s, give or take
        // the wobble.
        EXPECT_NEAR(r.durationS(), 2.67, 0.25);
    }
    std::array<std::vector<double>, kAngleChannelCount> all;
    all[index(AngleChannel::ElbowRFlexion)] = elbow;
    const auto summary = summarizeAngles(times, all);
    const AngleSummary& s = summary[index(AngleChannel::ElbowRFlexion)];
    EXPECT_EQ(s.repetitions.size(), 5U);
    // Against the normal range (AAOS elbow: 0-150).
    EXPECT_NEAR(
        shareOfRange(s, defaultAngleLimits()[index(AngleChannel::ElbowRFlexion)]).value_or(0.0),
        s.rangeRad() / degToRad(150.0), 1e-12);
    EXPECT_EQ(summary[index(AngleChannel::KneeRFlexion)].sampleCount, 0);
    // Small movements are no repetitions.
    std::vector<double> still(times.size(), 0.0);
    for (std::size_t k = 0; k < still.size(); ++k) {
        still[k] = degToRad(3.0 * std::sin(times[k]));
    }
    EXPECT_TRUE(countRepetitions(times, still).empty());
}

} // namespace
} // namespace rehab::motion

TEST(PairedMovement, AnAngleIsComparedOnlyWhenItMovedInBothSessions) {
    // The definition: a range under kMinRangeForRelativeChangeDeg (5 deg) is a joint held still;
    // a session that did not measure the angle did not perform it.
    using rehab::motion::PairedMovement;
    using rehab::motion::pairedMovement;
    EXPECT_EQ(pairedMovement(40.0, 60.0), PairedMovement::Both);
    EXPECT_EQ(pairedMovement(5.0, 180.0), PairedMovement::Both); // the limit counts as moved
    EXPECT_EQ(pairedMovement(4.9, 180.0), PairedMovement::OneSessionOnly);
    EXPECT_EQ(pairedMovement(170.0, 0.3), PairedMovement::OneSessionOnly);
    EXPECT_EQ(pairedMovement(std::nullopt, 60.0), PairedMovement::OneSessionOnly);
    EXPECT_EQ(pairedMovement(60.0, std::nullopt), PairedMovement::OneSessionOnly);
    EXPECT_EQ(pairedMovement(1.0, 3.0), PairedMovement::HeldStill);
    EXPECT_EQ(pairedMovement(std::nullopt, 2.0), PairedMovement::HeldStill);
    EXPECT_EQ(pairedMovement(std::nullopt, std::nullopt), PairedMovement::HeldStill);
}
