// Every orientation filter behind the OrientationFilter interface: names, tracking with exact
// readings, robustness to non-finite input, determinism, no allocation; and the default filter on a
// simulated node with gyro bias, noise, linear-acceleration bursts and a magnetic disturbance.
#include "allocation_counter.h"
#include "motion_test_support.h"
#include "rehab/motion/default_orientation_filter.h"
#include "rehab/motion/legacy_orientation_filter.h"
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/paper_orientation_filter.h"
#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/units.h"
#include "test_rotations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

namespace rehab::motion {
namespace {

using test::inclinationDifferenceRad;
using test::randomQuaternion;
using test::randomUnitVector;
using test::staticReading;

constexpr double kDtS = 0.01;

using testsupport::headingDifferenceRad;

TEST(FusionFilters, NamesRoundTrip) {
    ASSERT_EQ(allFilterKinds().size(), 6U);
    for (FilterKind kind : allFilterKinds()) {
        EXPECT_EQ(filterKindFromName(filterKindName(kind)), kind);
        for (bool mag : {true, false}) {
            const auto filter = makeOrientationFilter(kind, mag);
            ASSERT_NE(filter, nullptr);
            EXPECT_EQ(filter->kind(), kind);
            EXPECT_EQ(filter->usesMagnetometer(), mag);
            EXPECT_EQ(filter->headingIsObservable(), mag);
            EXPECT_FALSE(filter->isInitialised());
        }
    }
    EXPECT_EQ(filterKindName(FilterKind::Default), "default");
    EXPECT_EQ(filterKindName(FilterKind::Paper), "paper");
    EXPECT_FALSE(filterKindFromName("Default").has_value());
    EXPECT_FALSE(filterKindFromName("").has_value());
}

TEST(FusionFilters, EveryFilterTracksAConstantRateRotation) {
    std::mt19937_64 rng(501);
    for (FilterKind kind : allFilterKinds()) {
        if (kind == FilterKind::Paper) {
            continue;
        }
        for (bool mag : {true, false}) {
            for (int trial = 0; trial < 3; ++trial) {
                const Eigen::Quaterniond q0 = randomQuaternion(rng);
                const Eigen::Vector3d gyrRadPerS =
                    test::uniform(rng, 0.5, 3.0) * randomUnitVector(rng);
                const auto filter = makeOrientationFilter(kind, mag);
                double worstRad = 0.0;
                for (int k = 0; k <= 1000; ++k) {
                    const Eigen::Quaterniond qTrue =
                        q0 * quaternionFromRotationVector(gyrRadPerS * (k * kDtS));
                    filter->update(staticReading(qTrue, gyrRadPerS), kDtS);
                    ASSERT_TRUE(filter->isInitialised());
                    // Six-axis filters start at an arbitrary heading: only the inclination counts.
                    const Eigen::Quaterniond q = filter->qWorldFromSensor();
                    worstRad = std::max(worstRad, mag ? angleBetweenRad(q, qTrue)
                                                      : inclinationDifferenceRad(q, qTrue));
                }
                // Exact readings: the exact-map filters keep only rounding over 1000 steps. The
                // paper filter's high-pass takes a constant rate for a bias and removes it (by
                // design: Step 2), so it is tested apart below. VQF's bias Kalman filter takes the
                // first sample's full inclination correction for bias, clipped to 2 deg/s and
                // weighted by P0 / (P0 + W_motion) = 0.25 %: a bias error below 0.005 deg/s per
                // axis, which over these 10 s turns the estimate by less than 0.1 deg.
                const double tolRad = degToRad(kind == FilterKind::Vqf ? 0.1 : 0.01);
                EXPECT_LT(worstRad, tolRad) << filterKindName(kind) << (mag ? " 9" : " 6");
            }
        }
    }
}

TEST(FusionFilters, NonFiniteSamplesAndBadStepsLeaveTheStateUntouched) {
    std::mt19937_64 rng(502);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (FilterKind kind : allFilterKinds()) {
        const auto filter = makeOrientationFilter(kind, true);
        const Eigen::Quaterniond qTrue = randomQuaternion(rng);
        for (int k = 0; k < 50; ++k) {
            filter->update(staticReading(qTrue), kDtS);
        }
        const Eigen::Quaterniond before = filter->qWorldFromSensor();
        const FusionDiagnostics diagBefore = filter->diagnostics();
        ImuSample good = staticReading(qTrue);
        good.accMPerS2 *= 3.0; // would change the diagnostics if it were processed
        std::vector<std::pair<ImuSample, double>> bad;
        for (int field = 0; field < 3; ++field) {
            for (double v : {nan, inf, -inf}) {
                ImuSample b = good;
                Eigen::Vector3d& vec = field == 0   ? b.gyrRadPerS
                                       : field == 1 ? b.accMPerS2
                                                    : b.magMicroT;
                vec.z() = v;
                bad.emplace_back(b, kDtS);
            }
        }
        for (double dtS : {0.0, -kDtS, nan, inf}) {
            bad.emplace_back(good, dtS);
        }
        for (const auto& [sample, dtS] : bad) {
            filter->update(sample, dtS);
            const Eigen::Quaterniond after = filter->qWorldFromSensor();
            // Bit for bit: a rejected sample must not even renormalise.
            EXPECT_EQ(
                std::memcmp(after.coeffs().data(), before.coeffs().data(), 4 * sizeof(double)), 0)
                << filterKindName(kind);
            EXPECT_EQ(filter->diagnostics().accRejected, diagBefore.accRejected);
            EXPECT_EQ(filter->diagnostics().magDisturbed, diagBefore.magDisturbed);
        }
        // And it goes on tracking.
        for (int k = 0; k < 10; ++k) {
            filter->update(staticReading(qTrue), kDtS);
        }
        EXPECT_TRUE(filter->qWorldFromSensor().coeffs().allFinite());
        // Exact readings of a node at rest: the estimate stays where it was, up to rounding
        // (VQF: up to the first correction's bias error, above, over these 0.6 s: 2e-4 rad).
        EXPECT_LT(angleBetweenRad(filter->qWorldFromSensor(), qTrue),
                  kind == FilterKind::Vqf ? 2e-4 : 1e-6)
            << filterKindName(kind);
    }
    // A six-axis filter does not need the magnetometer to be finite.
    const auto sixAxis = makeOrientationFilter(FilterKind::Default, false);
    ImuSample s = staticReading(Eigen::Quaterniond::Identity());
    s.magMicroT.setConstant(nan);
    sixAxis->update(s, kDtS);
    EXPECT_TRUE(sixAxis->isInitialised());
}

/// A 60 s recording of a node that rests, turns and accelerates, from a seeded generator.
std::vector<ImuSample> wobblingRecording(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    Eigen::Quaterniond q = randomQuaternion(rng);
    std::vector<ImuSample> samples;
    for (int k = 0; k < 6000; ++k) {
        const double t = k * kDtS;
        const Eigen::Vector3d w(std::sin(0.9 * t), 0.7 * std::cos(1.3 * t),
                                0.5 * std::sin(0.4 * t));
        q = integrateGyro(q, w, kDtS);
        ImuSample s = staticReading(q, w);
        s.timeS = t;
        for (int i = 0; i < 3; ++i) {
            s.gyrRadPerS[i] += 0.01 * noise(rng);
            s.accMPerS2[i] += 0.05 * noise(rng);
            s.magMicroT[i] += 0.3 * noise(rng);
        }
        samples.push_back(s);
    }
    return samples;
}

TEST(FusionFilters, SameInputGivesTheSameBits) {
    const std::vector<ImuSample> samples = wobblingRecording(503);
    for (FilterKind kind : allFilterKinds()) {
        for (bool mag : {true, false}) {
            const auto a = makeOrientationFilter(kind, mag);
            const auto b = makeOrientationFilter(kind, mag);
            const auto qa = runOrientationFilter(*a, samples, kDtS);
            // b runs a different recording first, then is reset: reset must forget everything.
            runOrientationFilter(*b, wobblingRecording(504), kDtS);
            b->reset();
            const auto qb = runOrientationFilter(*b, samples, kDtS);
            ASSERT_EQ(qa.size(), qb.size());
            EXPECT_EQ(std::memcmp(qa.data(), qb.data(), qa.size() * sizeof(Eigen::Quaterniond)), 0)
                << filterKindName(kind);
        }
    }
}

TEST(FusionFilters, UpdateDoesNotAllocate) {
    const std::vector<ImuSample> samples = wobblingRecording(505);
    for (FilterKind kind : allFilterKinds()) {
        for (bool mag : {true, false}) {
            const auto filter = makeOrientationFilter(kind, mag);
            std::int64_t allocations = 0;
            {
                test::AllocationCounter counter;
                for (std::size_t i = 0; i < samples.size(); ++i) {
                    ImuSample s = samples[i];
                    if (i % 50 == 7) {
                        s.accMPerS2 *= 3.0; // the rejection branches too
                        s.magMicroT *= 2.0;
                    }
                    filter->update(s, kDtS);
                    (void)filter->qWorldFromSensor();
                    (void)filter->diagnostics();
                }
                allocations = counter.count();
            }
            EXPECT_TRUE(filter->isInitialised());
            EXPECT_EQ(allocations, 0) << filterKindName(kind);
        }
    }
}

/// The simulated node of the issue: 5 s rest, then 115 s of turning with linear-acceleration
/// bursts, a gyro bias of 0.5 deg/s, white noise, and a magnetic disturbance from 50 s to 70 s.
struct SimulatedNode {
    std::vector<ImuSample> samples;
    std::vector<Eigen::Quaterniond> truth;
};

constexpr double kDisturbanceStartS = 50.0;
constexpr double kDisturbanceEndS = 70.0;

SimulatedNode simulateNode(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    const Eigen::Vector3d biasRadPerS(degToRad(0.5), degToRad(-0.3), degToRad(0.4));
    const Eigen::Vector3d fieldWorld = test::kEarthFieldMicroT;
    SimulatedNode node;
    Eigen::Quaterniond q = randomQuaternion(rng);
    for (int k = 0; k < 12000; ++k) {
        const double t = k * kDtS;
        Eigen::Vector3d w = Eigen::Vector3d::Zero();
        Eigen::Vector3d linAccWorld = Eigen::Vector3d::Zero();
        if (t > 5.0) {
            w = Eigen::Vector3d(1.2 * std::sin(0.8 * t), 0.9 * std::cos(1.1 * t + 0.3),
                                0.7 * std::sin(0.5 * t + 1.0));
            // Bursts: one full period of a 1 Hz, 4 m/s^2 sine every 8 s (a reach and return: the
            // velocity change over the burst is zero, as for any movement of a limb).
            const double phase = std::fmod(t - 5.0, 8.0);
            if (phase < 1.0) {
                linAccWorld = 4.0 * std::sin(2.0 * kPi * phase) * Eigen::Vector3d(0.6, 0.0, 0.8);
            }
        }
        q = integrateGyro(q, w, kDtS);
        Eigen::Vector3d field = fieldWorld;
        if (t >= kDisturbanceStartS && t < kDisturbanceEndS) {
            // A magnet near the node: 25 uT more field pointing east and up.
            field += Eigen::Vector3d(20.0, 0.0, 15.0);
        }
        ImuSample s;
        s.timeS = t;
        s.gyrRadPerS = w + biasRadPerS;
        s.accMPerS2 =
            q.conjugate() * (Eigen::Vector3d(0.0, 0.0, kStandardGravityMPerS2) + linAccWorld);
        s.magMicroT = q.conjugate() * field;
        for (int i = 0; i < 3; ++i) {
            s.gyrRadPerS[i] += 0.005 * noise(rng); // MPU-9250 class at ~100 Hz
            s.accMPerS2[i] += 0.04 * noise(rng);
            s.magMicroT[i] += 0.3 * noise(rng);
        }
        node.samples.push_back(s);
        node.truth.push_back(q);
    }
    return node;
}

TEST(DefaultFilter, SimulatedNodeWithBiasBurstsAndAMagneticDisturbance) {
    const SimulatedNode node = simulateNode(506);
    VqfOrientationFilter filter(defaultFilterParams(true), FilterKind::Default);
    double worstInclinationRad = 0.0;
    double worstHeadingBeforeRad = 0.0;
    double worstHeadingDuringRad = 0.0;
    double worstHeadingAfterRad = 0.0;
    int disturbedDuring = 0;
    int disturbedOutside = 0;
    for (std::size_t i = 0; i < node.samples.size(); ++i) {
        filter.update(node.samples[i], kDtS);
        const double t = node.samples[i].timeS;
        const Eigen::Quaterniond q = filter.qWorldFromSensor();
        worstInclinationRad =
            std::max(worstInclinationRad, inclinationDifferenceRad(q, node.truth[i]));
        const double headingRad = headingDifferenceRad(q, node.truth[i]);
        const bool during = t >= kDisturbanceStartS && t < kDisturbanceEndS;
        if (during) {
            worstHeadingDuringRad = std::max(worstHeadingDuringRad, headingRad);
            disturbedDuring += filter.diagnostics().magDisturbed ? 1 : 0;
        } else {
            disturbedOutside += filter.diagnostics().magDisturbed ? 1 : 0;
        }
        if (t > 20.0 && t < kDisturbanceStartS) {
            worstHeadingBeforeRad = std::max(worstHeadingBeforeRad, headingRad);
        }
        if (t > kDisturbanceEndS + 30.0) {
            worstHeadingAfterRad = std::max(worstHeadingAfterRad, headingRad);
        }
    }
    // The bound on inclination, from the first sample on, through bursts and disturbance.
    EXPECT_LT(worstInclinationRad, degToRad(1.0)) << radToDeg(worstInclinationRad);
    // The bias was learned (0.5, -0.3, 0.4 deg/s): within 0.05 deg/s after rest and motion.
    EXPECT_LT(
        (filter.state().biasRadPerS - Eigen::Vector3d(degToRad(0.5), degToRad(-0.3), degToRad(0.4)))
            .norm(),
        degToRad(0.05));
    // The disturbance was seen for nearly all of its 20 s (2000 samples), and hardly outside it.
    EXPECT_GT(disturbedDuring, 1900);
    EXPECT_LT(disturbedOutside, 100);
    // Heading: good before; during the disturbance the gyro holds it (the disturbed field would
    // pull it by about 40 deg); and it is good again after it. 2 deg bounds noise plus residual
    // bias drift over 20 s.
    EXPECT_LT(worstHeadingBeforeRad, degToRad(2.0)) << radToDeg(worstHeadingBeforeRad);
    EXPECT_LT(worstHeadingDuringRad, degToRad(2.0)) << radToDeg(worstHeadingDuringRad);
    EXPECT_LT(worstHeadingAfterRad, degToRad(2.0)) << radToDeg(worstHeadingAfterRad);
}

TEST(DefaultFilter, WithoutDisturbanceRejectionTheSameNodeLosesItsHeading) {
    // The control for the test above: the disturbance really would have mattered.
    const SimulatedNode node = simulateNode(506);
    VqfParams p = defaultFilterParams(true);
    p.magDisturbanceRejection = false;
    VqfOrientationFilter filter(p);
    double worstHeadingDuringRad = 0.0;
    for (std::size_t i = 0; i < node.samples.size(); ++i) {
        filter.update(node.samples[i], kDtS);
        const double t = node.samples[i].timeS;
        if (t >= kDisturbanceStartS && t < kDisturbanceEndS) {
            worstHeadingDuringRad =
                std::max(worstHeadingDuringRad,
                         headingDifferenceRad(filter.qWorldFromSensor(), node.truth[i]));
        }
    }
    EXPECT_GT(worstHeadingDuringRad, degToRad(10.0));
}

TEST(DefaultFilter, ARestartDuringAMagneticDisturbanceKeepsTheFieldsReference) {
    // After a dropout the pipeline starts a node's orientation again (restartOrientation). Here it
    // happens 5 s into the simulated node's 20 s magnetic disturbance. The radio dropout changed
    // neither the sensor nor the room, so the filter keeps its bias and the field's reference:
    // when the disturbance ends, the matching field takes over the heading at once. The control
    // forgets everything (reset()): it learns the disturbed field as its reference, then rejects
    // the real one. Measured from 2 s after the disturbance's end to the end of the run (48 s):
    // within 2 deg of the truth (noise plus residual bias drift, as in the test above), the control
    // beyond 10 deg.
    const SimulatedNode node = simulateNode(506);
    const auto worstHeadingAfterRad = [&](bool keepKnowledge) {
        VqfOrientationFilter filter(defaultFilterParams(true), FilterKind::Default);
        double worstRad = 0.0;
        bool restarted = false;
        for (std::size_t i = 0; i < node.samples.size(); ++i) {
            const double t = node.samples[i].timeS;
            if (!restarted && t >= kDisturbanceStartS + 5.0) {
                if (keepKnowledge) {
                    filter.restartOrientation();
                } else {
                    filter.reset();
                }
                restarted = true;
            }
            filter.update(node.samples[i], kDtS);
            if (t > kDisturbanceEndS + 2.0) {
                worstRad = std::max(worstRad,
                                    headingDifferenceRad(filter.qWorldFromSensor(), node.truth[i]));
            }
        }
        return worstRad;
    };
    const double keptRad = worstHeadingAfterRad(true);
    const double forgottenRad = worstHeadingAfterRad(false);
    EXPECT_LT(keptRad, degToRad(2.0)) << radToDeg(keptRad) << " deg";
    EXPECT_GT(forgottenRad, degToRad(10.0)) << radToDeg(forgottenRad) << " deg";
    std::printf("restart during a disturbance: heading after it within %.2f deg (reset: %.2f)\n",
                radToDeg(keptRad), radToDeg(forgottenRad));
}

TEST(DefaultFilter, StartedWhileTheLimbMovesItIsRightTwoSecondsLater) {
    // After a dropout the pipeline starts a node's filter again while the limb moves, and counts
    // its joints as measured again 2 s later. Here the right forearm of a walking subject, whose
    // sensor accelerates by up to about 1 g with the arm swing; the filter is started at eight
    // phases of one swing (1.1 s) and runs 8 s each time.
    //
    // From 2 s after the start: within 5 deg of the truth. The start's gravity is then a 2 s
    // window's weighted mean, which leaves a few degrees of the swing's linear acceleration
    // (measured 4.2 deg, 3.2 of them inclination). From 3 s, when the low-pass has taken over:
    // within 3 deg (measured 2.4; a filter running since the walk began is off by up to 1.2 deg
    // over the same stretch, and the pipeline test of a dropout in motion shows what reaches the
    // joint angles). The start as it was (a mean of each sample's heading, seen through the tilt
    // of the first second) was 26 deg off at 2 s and 18 deg at 3 s.
    SimulatorParams params;
    params.exercise = Exercise::Walking;
    params.headingRad = degToRad(30.0);
    params.seed = 3;
    MotionSimulator simulator(params);
    const SensorNoise noise = SensorNoise::mpu9150(100.0);
    std::vector<ImuSample> samples;
    std::vector<Eigen::Quaterniond> truth;
    for (int i = 0; i < 3000; ++i) { // 30 s at 100 Hz
        const double timeS = i * kDtS;
        samples.push_back(simulator.noisyReading(Segment::ForearmR, timeS, noise));
        truth.push_back(simulator.poseAt(timeS).qWorldFromSegment[index(Segment::ForearmR)] *
                        params.qSegmentFromSensor[index(Segment::ForearmR)]);
    }
    const auto worstErrors = [&](const VqfParams& p) {
        double worstFrom2sRad = 0.0;
        double worstFrom3sRad = 0.0;
        for (int phase = 0; phase < 8; ++phase) {
            const int start = 2000 + 14 * phase; // 20 s into the walk, 0.14 s apart
            VqfOrientationFilter filter(p);
            for (int i = start; i < start + 800; ++i) {
                filter.update(samples[static_cast<std::size_t>(i)], kDtS);
                const double errorRad =
                    angleBetweenRad(filter.qWorldFromSensor(), truth[static_cast<std::size_t>(i)]);
                if (i >= start + 200) {
                    worstFrom2sRad = std::max(worstFrom2sRad, errorRad);
                }
                if (i >= start + 300) {
                    worstFrom3sRad = std::max(worstFrom3sRad, errorRad);
                }
            }
        }
        return std::pair{worstFrom2sRad, worstFrom3sRad};
    };
    const auto [worstFrom2sRad, worstFrom3sRad] = worstErrors(defaultFilterParams(true));
    EXPECT_LT(worstFrom2sRad, degToRad(5.0)) << radToDeg(worstFrom2sRad) << " deg";
    EXPECT_LT(worstFrom3sRad, degToRad(3.0)) << radToDeg(worstFrom3sRad) << " deg";
    // The control: the same filter with the paper's start.
    VqfParams paperStart = defaultFilterParams(true);
    paperStart.startInMotion = false;
    const auto [paperFrom2sRad, paperFrom3sRad] = worstErrors(paperStart);
    EXPECT_GT(paperFrom2sRad, degToRad(5.0)) << radToDeg(paperFrom2sRad) << " deg";
    std::printf("started in motion: worst error %.2f deg from 2 s on, %.2f deg from 3 s on; with "
                "the paper's start %.2f / %.2f deg\n",
                radToDeg(worstFrom2sRad), radToDeg(worstFrom3sRad), radToDeg(paperFrom2sRad),
                radToDeg(paperFrom3sRad));
}

TEST(DefaultFilter, SixAxisModeKeepsTheInclinationAndIgnoresTheMagnetometer) {
    SimulatedNode node = simulateNode(507);
    VqfOrientationFilter filter(defaultFilterParams(false), FilterKind::Default);
    double worstInclinationRad = 0.0;
    for (std::size_t i = 0; i < node.samples.size(); ++i) {
        ImuSample s = node.samples[i];
        s.magMicroT = Eigen::Vector3d(1e6, -3.0, 0.0); // garbage: must not matter
        filter.update(s, kDtS);
        worstInclinationRad =
            std::max(worstInclinationRad,
                     inclinationDifferenceRad(filter.qWorldFromSensor(), node.truth[i]));
        EXPECT_FALSE(filter.diagnostics().magDisturbed);
    }
    EXPECT_FALSE(filter.headingIsObservable());
    EXPECT_LT(worstInclinationRad, degToRad(1.0)) << radToDeg(worstInclinationRad);
}

TEST(PaperFilter, TracksAConstantRateWithTheHighPassOffAndRemovesABiasWithItOn) {
    std::mt19937_64 rng(508);
    for (bool mag : {true, false}) {
        PaperFilterParams p;
        p.useMagnetometer = mag;
        p.gyrHighPassTimeConstantS = 0.0;
        PaperOrientationFilter filter(p);
        const Eigen::Quaterniond q0 = randomQuaternion(rng);
        const Eigen::Vector3d gyrRadPerS = 2.0 * randomUnitVector(rng);
        double worstRad = 0.0;
        for (int k = 0; k <= 1000; ++k) {
            const Eigen::Quaterniond qTrue =
                q0 * quaternionFromRotationVector(gyrRadPerS * (k * kDtS));
            filter.update(staticReading(qTrue, gyrRadPerS), kDtS);
            const Eigen::Quaterniond q = filter.qWorldFromSensor();
            worstRad = std::max(worstRad, mag ? angleBetweenRad(q, qTrue)
                                              : inclinationDifferenceRad(q, qTrue));
        }
        // The first-order step loses (|w| dt)^3 / 12 = 7e-7 rad per step at 2 rad/s; 1000 steps
        // without any correction would be 0.04 deg, and the blend pulls it back: 0.05 deg.
        EXPECT_LT(worstRad, degToRad(0.05)) << mag;
    }
    // With the high-pass on, a node at rest with a 1 deg/s bias stays put: the first rate is
    // taken for the high-pass's settled input.
    PaperOrientationFilter filter;
    const Eigen::Quaterniond qTrue = randomQuaternion(rng);
    const Eigen::Vector3d biasRadPerS(degToRad(1.0), 0.0, degToRad(-1.0));
    for (int k = 0; k < 2000; ++k) {
        filter.update(staticReading(qTrue, biasRadPerS), kDtS);
    }
    // Without the high-pass the bias would turn it 28 deg in 20 s, less the blend's pull; with it,
    // only rounding and the blend remain.
    EXPECT_LT(angleBetweenRad(filter.qWorldFromSensor(), qTrue), degToRad(0.01));
}

TEST(PaperFilter, WeightsFallToZeroUnderLinearAccelerationAndMagneticDisturbance) {
    const Eigen::Quaterniond qTrue(
        Eigen::AngleAxisd(0.4, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()));
    PaperOrientationFilter filter;
    for (int k = 0; k < 10; ++k) {
        filter.update(staticReading(qTrue), kDtS);
    }
    EXPECT_FALSE(filter.diagnostics().accRejected);
    EXPECT_FALSE(filter.diagnostics().magDisturbed);
    // Quiet: the full base weight 1 - exp(-dt / tau).
    const double base = -std::expm1(-kDtS / filter.params().blendTimeConstantS);
    EXPECT_NEAR(filter.diagnostics().accWeight, base, 1e-12);
    EXPECT_NEAR(filter.diagnostics().magWeight, base, 1e-12);
    // Half the accelerometer tolerance away from g: half the weight.
    ImuSample s = staticReading(qTrue);
    s.accMPerS2 *= (kStandardGravityMPerS2 + 0.5 * filter.params().accToleranceMPerS2) /
                   kStandardGravityMPerS2;
    filter.update(s, kDtS);
    EXPECT_NEAR(filter.diagnostics().accWeight, 0.5 * base, 1e-9);
    // Strong linear acceleration: gyro only.
    s = staticReading(qTrue);
    s.accMPerS2 *= 1.5;
    filter.update(s, kDtS);
    EXPECT_TRUE(filter.diagnostics().accRejected);
    EXPECT_EQ(filter.diagnostics().accWeight, 0.0);
    // A field 30% too strong: disturbed, gyro only.
    s = staticReading(qTrue);
    s.magMicroT *= 1.3;
    filter.update(s, kDtS);
    EXPECT_TRUE(filter.diagnostics().magDisturbed);
    EXPECT_EQ(filter.diagnostics().magWeight, 0.0);
    // The same norm but the dip turned by 20 deg: disturbed too.
    s = staticReading(qTrue);
    const Eigen::Vector3d tilted =
        Eigen::AngleAxisd(degToRad(20.0), Eigen::Vector3d::UnitX()) * test::kEarthFieldMicroT;
    s.magMicroT = qTrue.conjugate() * tilted;
    filter.update(s, kDtS);
    EXPECT_TRUE(filter.diagnostics().magDisturbed);
}

} // namespace
} // namespace rehab::motion
