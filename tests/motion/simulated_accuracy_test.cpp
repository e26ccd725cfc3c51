// Ground truth first: simulated recordings (random mountings, the paper's calibration movements,
// MPU-9150 noise, gyroscope bias, linear accelerations, magnetic disturbances) run through the
// whole batch path, against the accuracy targets.
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/recording_angles.h"
#include "rehab/motion/units.h"

#include <cmath>
#include <gtest/gtest.h>
#include <iostream>
#include <limits>

namespace rehab::motion {
namespace {

/// RMSE of one channel over the exercise, degrees, over the samples where both the truth and the
/// estimate are defined (the shoulder's plane of elevation, say, is not defined while the arm
/// hangs); NaN if there are none.
double rmseDeg(const RecordingAngles& angles, const SimulatedRecording& sim, AngleChannel c) {
    double sum = 0.0;
    std::size_t n = 0;
    // Both time bases are the sample times k / rate, so frame k is truth sample k.
    for (std::size_t k = 0; k < angles.timesS.size() && k < sim.truthRad.size(); ++k) {
        if (angles.timesS[k] < sim.exerciseStartS) {
            continue;
        }
        const double e = angles.anglesRad[index(c)][k] - sim.truthRad[k][index(c)];
        if (std::isfinite(e)) {
            sum += e * e;
            ++n;
        }
    }
    return n > 0 ? radToDeg(std::sqrt(sum / static_cast<double>(n)))
                 : std::numeric_limits<double>::quiet_NaN();
}

SimulatedRecordingParams scenario(Exercise exercise, double durationS, std::uint64_t seed,
                                  std::vector<Segment> segments) {
    SimulatedRecordingParams p;
    p.simulator.exercise = exercise;
    p.simulator.seed = seed;
    p.simulator.headingRad = degToRad(30.0);
    p.simulator.qSegmentFromSensor = randomMountings(seed * 7919 + 13, degToRad(60.0));
    p.simulator.calibration.enabled = true;
    if (segments.empty()) {
        // The full suit: every segment but the neck (the head node stands for it).
        for (const SegmentInfo& info : segmentTable()) {
            if (info.segment != Segment::Neck) {
                segments.push_back(info.segment);
            }
        }
    }
    for (Segment s : segments) {
        if (s != Segment::HandL && s != Segment::HandR) {
            p.simulator.calibration.functionalSegments.push_back(s);
        }
    }
    p.segments = std::move(segments);
    p.exerciseDurationS = durationS;
    return p;
}

const std::vector<Segment> kRightArm{Segment::Pelvis, Segment::Thorax, Segment::UpperArmR,
                                     Segment::ForearmR};

TEST(SimulatedAccuracy, ElbowFlexionOverSixtySecondsIsWithinOneDegree) {
    const SimulatedRecording sim =
        simulateRecording(scenario(Exercise::ElbowFlexion, 60.0, 3, kRightArm));
    const Result<RecordingAngles> angles = computeRecordingAngles(sim.raw);
    ASSERT_TRUE(angles) << angles.error().message;
    const double rmse = rmseDeg(*angles, sim, AngleChannel::ElbowRFlexion);
    std::cout << "elbow_r_flexion RMSE " << rmse << " deg\n";
    // The target (the paper reports below 1 deg against video).
    EXPECT_LT(rmse, 1.0);
}

TEST(SimulatedAccuracy, ElbowFlexionSurvivesTenSecondsOfMagneticDisturbance) {
    SimulatedRecordingParams p = scenario(Exercise::ElbowFlexion, 60.0, 4, kRightArm);
    MagneticDisturbance d;
    d.segment = Segment::ForearmR;
    d.startS = p.simulator.calibration.exerciseStartS() + 20.0;
    d.endS = d.startS + 10.0;
    p.simulator.magneticDisturbances.push_back(d);
    const SimulatedRecording sim = simulateRecording(p);
    const Result<RecordingAngles> angles = computeRecordingAngles(sim.raw);
    ASSERT_TRUE(angles) << angles.error().message;
    const double rmse = rmseDeg(*angles, sim, AngleChannel::ElbowRFlexion);
    std::cout << "elbow_r_flexion RMSE with disturbance " << rmse << " deg\n";
    // The target for a 10 s disturbance episode on one forearm node.
    EXPECT_LT(rmse, 3.0);
}

struct FullBodyCase {
    Exercise exercise;
    double durationS;
};

class SimulatedFullBody : public ::testing::TestWithParam<FullBodyCase> {};

TEST_P(SimulatedFullBody, HingeAnglesWithinTwoAndUniversalWithinThreeDegrees) {
    const SimulatedRecording sim =
        simulateRecording(scenario(GetParam().exercise, GetParam().durationS, 5, {}));
    ASSERT_EQ(sim.raw.nodes.size(), 15U);
    const Result<RecordingAngles> angles = computeRecordingAngles(sim.raw);
    ASSERT_TRUE(angles) << angles.error().message;
    ASSERT_EQ(angles->channels.size(), kAngleChannelCount);
    for (AngleChannel c : angles->channels) {
        const AngleChannelInfo& info = angleChannelInfo(c);
        const double rmse = rmseDeg(*angles, sim, c);
        const bool hinge = jointInfo(info.joint).type == JointType::Hinge;
        std::cout << exerciseName(GetParam().exercise) << ' ' << info.name << " RMSE " << rmse
                  << " deg\n";
        // The targets: hinge joints below 2 deg, universal joints below 3 deg.
        // NaN: the channel is not defined in this exercise (nothing to score).
        EXPECT_FALSE(rmse >= (hinge ? 2.0 : 3.0)) << info.name;
    }
}

TEST(SimulatedAccuracy, SixAxisTwoMinuteCircuitKeepsHingesAndHipFlexionWithinTwoDegrees) {
    // Issue 17: six-axis fusion (no magnetometer), random mountings, functional calibration and a
    // two-minute circuit (elbows, shoulders, knees, walking). Each filter's heading is its own;
    // the N-pose alignment and the hinge heading correction (joint_heading.h) make them one.
    const SimulatedRecording sim = simulateRecording(scenario(Exercise::Circuit, 120.0, 8, {}));
    RecordingAnglesParams params;
    params.useMagnetometer = false;
    const Result<RecordingAngles> angles = computeRecordingAngles(sim.raw, params);
    ASSERT_TRUE(angles) << angles.error().message;
    // The correction ran and says how much it turned (what `angles` prints per node).
    for (Segment s : {Segment::ForearmR, Segment::ShankL, Segment::ShankR}) {
        EXPECT_GT(angles->hingeOffsetMaxRad[index(s)], 0.0) << segmentName(s);
        EXPECT_LE(angles->hingeOffsetRmsRad[index(s)], angles->hingeOffsetMaxRad[index(s)]);
    }
    for (AngleChannel c : angles->channels) {
        const AngleChannelInfo& info = angleChannelInfo(c);
        const bool hinge = jointInfo(info.joint).type == JointType::Hinge;
        const bool hipFlexion = c == AngleChannel::HipLFlexion || c == AngleChannel::HipRFlexion;
        const double rmse = rmseDeg(*angles, sim, c);
        std::cout << "six-axis circuit " << info.name << " RMSE " << rmse << " deg\n";
        if (hinge || hipFlexion) {
            // The target for six-axis mode.
            EXPECT_LT(rmse, 2.0) << info.name;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Exercises, SimulatedFullBody,
                         ::testing::Values(FullBodyCase{Exercise::Squat, 25.0},
                                           FullBodyCase{Exercise::Walking, 20.0},
                                           FullBodyCase{Exercise::TurningKicking, 24.0},
                                           FullBodyCase{Exercise::ShoulderFlexion, 20.0},
                                           FullBodyCase{Exercise::ShoulderAbduction, 20.0},
                                           FullBodyCase{Exercise::KneeFlexion, 16.0}),
                         [](const auto& p) { return std::string(exerciseName(p.param.exercise)); });

} // namespace
} // namespace rehab::motion
