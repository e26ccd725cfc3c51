// Posture initialisation calibration (eq. 1-7) and the paper's transformation-matrix kinematics
// (eq. 10-13): known mountings recovered from simulated calibration movements, the quality checks
// refusing bad movements with their messages, and the matrices agreeing with direct kinematics.
#include "motion_test_support.h"
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/posture_calibration.h"
#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/units.h"

#include <gtest/gtest.h>
#include <iostream>

namespace rehab::motion {
namespace {

SimulatedRecordingParams calibrationScenario(std::uint64_t seed, bool noise) {
    SimulatedRecordingParams p;
    p.simulator.exercise = Exercise::ElbowFlexion;
    p.simulator.seed = seed;
    p.simulator.headingRad = degToRad(-70.0);
    p.simulator.qSegmentFromSensor = randomMountings(seed, degToRad(60.0));
    p.simulator.calibration.enabled = true;
    for (const SegmentInfo& info : segmentTable()) {
        if (info.segment != Segment::Neck && info.segment != Segment::HandL &&
            info.segment != Segment::HandR) {
            p.simulator.calibration.functionalSegments.push_back(info.segment);
        }
    }
    p.exerciseDurationS = 0.5;
    p.noise = noise;
    return p;
}

TEST(PostureCalibration, RecoversKnownMountingsWithinOneDegree) {
    for (const bool noise : {false, true}) {
        const SimulatedRecordingParams p = calibrationScenario(11, noise);
        const SimulatedRecording sim = simulateRecording(p);
        const Result<PostureCalibration> calibration = calibratePosture(sim.raw);
        ASSERT_TRUE(calibration) << calibration.error().message;
        ASSERT_EQ(calibration->nodes.size(), 15U);
        EXPECT_NEAR(calibration->bodyHeadingRad, p.simulator.headingRad, degToRad(1.0));
        for (const NodeMounting& m : calibration->nodes) {
            const double errorDeg = radToDeg(angleBetweenRad(
                m.qSegmentFromSensor, p.simulator.qSegmentFromSensor[index(m.segment)]));
            std::cout << (noise ? "noisy " : "exact ") << segmentName(m.segment) << " method "
                      << static_cast<int>(m.method) << " error " << errorDeg << " deg\n";
            // The target. Hands have no functional movement: their N-pose mounting takes
            // the body's heading, which is exact here because the hands hang aligned with it.
            EXPECT_LT(errorDeg, 1.0) << segmentName(m.segment) << (noise ? " (noisy)" : " (exact)");
            const bool hand = m.segment == Segment::HandL || m.segment == Segment::HandR;
            EXPECT_EQ(m.method, hand ? MountingMethod::NPose : MountingMethod::Functional);
        }
    }
}

TEST(PostureCalibration, IdentityMountingGivesIdentityAndChecksTheNPose) {
    SimulatedRecordingParams p = calibrationScenario(12, true);
    p.simulator.qSegmentFromSensor.fill(Eigen::Quaterniond::Identity());
    p.simulator.calibration.functionalSegments.clear();
    p.declareIdentityMounting = true;
    const SimulatedRecording sim = simulateRecording(p);
    const Result<PostureCalibration> calibration = calibratePosture(sim.raw);
    ASSERT_TRUE(calibration) << calibration.error().message;
    for (const NodeMounting& m : calibration->nodes) {
        EXPECT_EQ(m.method, MountingMethod::Identity);
        EXPECT_EQ(m.qSegmentFromSensor.coeffs(), Eigen::Quaterniond::Identity().coeffs());
        // The N-pose agrees with identity mounting to the noise of the static pose (~0.1 deg).
        EXPECT_LT(radToDeg(m.neutralPoseDeviationRad), 1.0) << segmentName(m.segment);
    }
    EXPECT_TRUE(calibration->notes.empty());
}

TEST(PostureCalibration, NPoseOnlyCalibrationUsesTheBodyHeading) {
    SimulatedRecordingParams p = calibrationScenario(13, true);
    // Mountings that tilt the nodes but keep their x axis forward, as the quick N-pose assumes for
    // the pelvis; every other node may be mounted any way.
    p.simulator.qSegmentFromSensor = randomMountings(13, degToRad(60.0));
    p.simulator.qSegmentFromSensor[index(Segment::Pelvis)] =
        Eigen::Quaterniond(Eigen::AngleAxisd(degToRad(25.0), Eigen::Vector3d::UnitZ()));
    p.simulator.calibration.functionalSegments.clear();
    const SimulatedRecording sim = simulateRecording(p);
    const Result<PostureCalibration> calibration = calibratePosture(sim.raw);
    ASSERT_TRUE(calibration) << calibration.error().message;
    EXPECT_NEAR(calibration->bodyHeadingRad, p.simulator.headingRad, degToRad(1.0));
    for (const NodeMounting& m : calibration->nodes) {
        EXPECT_EQ(m.method, MountingMethod::NPose);
        // Static readings only: within 1 deg as for the functional calibration.
        EXPECT_LT(radToDeg(angleBetweenRad(m.qSegmentFromSensor,
                                           p.simulator.qSegmentFromSensor[index(m.segment)])),
                  1.0)
            << segmentName(m.segment);
    }
}

TEST(PostureCalibration, RefusesASubjectWhoMovedDuringTheNPose) {
    SimulatedRecordingParams p = calibrationScenario(14, true);
    p.simulator.calibration.functionalSegments.clear();
    p.simulator.calibration.nposeStartS = 0.5;
    p.simulator.calibration.nposeEndS = 3.5;
    SimulatedRecording sim = simulateRecording(p);
    // The raw recording claims an N-pose over a stretch where the elbow exercise is running.
    sim.raw.phases = {
        {sim.exerciseStartS - 1.0, sim.exerciseStartS + 0.5, RawPhaseKind::NPose, std::nullopt}};
    const Result<PostureCalibration> calibration = calibratePosture(sim.raw);
    ASSERT_FALSE(calibration);
    EXPECT_NE(calibration.error().message.find("The subject moved during the static N-pose"),
              std::string::npos)
        << calibration.error().message;
    EXPECT_NE(calibration.error().message.find("forearm"), std::string::npos);
    EXPECT_NE(calibration.error().message.find("repeat the N-pose"), std::string::npos);
}

TEST(PostureCalibration, RefusesARecordingWithoutNPoseOrIdentity) {
    SimulatedRecordingParams p = calibrationScenario(15, false);
    SimulatedRecording sim = simulateRecording(p);
    sim.raw.phases.clear();
    const Result<PostureCalibration> calibration = calibratePosture(sim.raw);
    ASSERT_FALSE(calibration);
    EXPECT_NE(calibration.error().message.find("no static N-pose"), std::string::npos);
}

/// Gyroscope readings of a node turning about `axis` by angle(t), plus a turn about `other`.
std::vector<ImuSample> turning(const Eigen::Vector3d& axis, double amplitudeRad,
                               const Eigen::Vector3d& other, double otherAmplitudeRad) {
    std::vector<ImuSample> samples;
    for (int k = 0; k < 400; ++k) {
        const double t = 0.01 * k;
        ImuSample s;
        s.timeS = t;
        const double w = 2.0 * kPi / 2.0;
        s.gyrRadPerS = axis * amplitudeRad * 0.5 * w * std::sin(w * t) +
                       other * otherAmplitudeRad * 0.5 * w * std::sin(2.0 * w * t + 0.3);
        s.accMPerS2 = Eigen::Vector3d(0.0, 9.81, 0.0);
        samples.push_back(s);
    }
    return samples;
}

TEST(PostureCalibration, FunctionalMovementGivesTheSignedAxis) {
    const Eigen::Vector3d axis = Eigen::Vector3d(0.3, 0.1, -0.9).normalized();
    const std::vector<ImuSample> samples =
        turning(axis, degToRad(60.0), Eigen::Vector3d::UnitY(), 0.0);
    // The elbow's movement starts with a positive turn about z; the knee's with a negative one.
    const Result<FunctionalAxis> forearm =
        analyseFunctionalMovement(samples, Eigen::Vector3d::Zero(), Segment::ForearmR);
    ASSERT_TRUE(forearm) << forearm.error().message;
    EXPECT_LT((forearm->axisInSensor - axis).norm(), 1e-6);
    EXPECT_NEAR(forearm->rangeRad, degToRad(60.0), degToRad(0.5)); // trapezoid rule at 100 Hz
    const Result<FunctionalAxis> shank =
        analyseFunctionalMovement(samples, Eigen::Vector3d::Zero(), Segment::ShankL);
    ASSERT_TRUE(shank);
    EXPECT_LT((shank->axisInSensor + axis).norm(), 1e-6);
}

TEST(PostureCalibration, RefusesAFunctionalMovementTooSmallOrNotAboutOneAxis) {
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    const Result<FunctionalAxis> small =
        analyseFunctionalMovement(turning(z, degToRad(8.0), Eigen::Vector3d::UnitX(), 0.0),
                                  Eigen::Vector3d::Zero(), Segment::ThighL);
    ASSERT_FALSE(small);
    EXPECT_NE(small.error().message.find("The functional movement of the thigh_l was too small"),
              std::string::npos)
        << small.error().message;
    EXPECT_NE(small.error().message.find("repeat that step"), std::string::npos);

    const Result<FunctionalAxis> wobbly = analyseFunctionalMovement(
        turning(z, degToRad(50.0), Eigen::Vector3d::UnitX(), degToRad(40.0)),
        Eigen::Vector3d::Zero(), Segment::UpperArmR);
    ASSERT_FALSE(wobbly);
    EXPECT_NE(wobbly.error().message.find("was not about one axis"), std::string::npos)
        << wobbly.error().message;
}

TEST(PostureCalibration, MountingFromAxesCompletesTheFrameByCrossProducts) {
    std::mt19937_64 rng(21);
    for (int i = 0; i < 100; ++i) {
        const Eigen::Quaterniond qSegmentFromSensor = test::randomQuaternion(rng);
        const Eigen::Quaterniond qSensorFromSegment = qSegmentFromSensor.conjugate();
        // A z axis off by a few degrees towards y is made orthogonal to y, not trusted.
        const Eigen::Vector3d y = qSensorFromSegment * Eigen::Vector3d::UnitY();
        const Eigen::Vector3d z = qSensorFromSegment * Eigen::Vector3d::UnitZ() + 0.05 * y;
        EXPECT_LT(angleBetweenRad(mountingFromAxes(3.0 * y, z), qSegmentFromSensor), 1e-9);
    }
}

TEST(ForwardKinematics, TransformationMatricesMatchDirectKinematics) {
    std::mt19937_64 rng(22);
    const BodyModel body = *BodyModel::fromHeight(1.68);
    for (int i = 0; i < 50; ++i) {
        Pose pose;
        for (Eigen::Quaterniond& q : pose.qWorldFromSegment) {
            q = test::randomQuaternion(rng);
        }
        pose.pelvisPositionM = Eigen::Vector3d(test::uniform(rng, -3, 3), test::uniform(rng, -3, 3),
                                               test::uniform(rng, 0, 2));
        const SkeletonPoints direct = forwardKinematics(body, pose);
        const SkeletonPoints paper = forwardKinematicsByTransforms(body, pose);
        for (std::size_t s = 0; s < kSegmentCount; ++s) {
            // Products of a few 4x4 matrices of metre-sized entries: rounding, ~1e-15 m each.
            EXPECT_LT((direct.originM[s] - paper.originM[s]).norm(), 1e-12);
            EXPECT_LT((direct.distalEndM[s] - paper.distalEndM[s]).norm(), 1e-12);
        }
    }
}

} // namespace
} // namespace rehab::motion

namespace rehab::motion {
namespace {

TEST(PostureCalibration, AFailedFunctionalMovementRefusesOrFallsBackToTheNPose) {
    const SimulatedRecordingParams p = calibrationScenario(16, true);
    SimulatedRecording sim = simulateRecording(p);
    // The forearm's functional phase is said to be during the N-pose, where nothing moves.
    for (RawPhase& phase : sim.raw.phases) {
        if (phase.segment == Segment::ForearmR) {
            phase.t0S = 1.0;
            phase.t1S = 3.0;
        }
    }
    const Result<PostureCalibration> strict = calibratePosture(sim.raw);
    ASSERT_FALSE(strict);
    EXPECT_NE(strict.error().message.find("The functional movement of the forearm_r was too small"),
              std::string::npos)
        << strict.error().message;

    PostureCalibrationParams lenient;
    lenient.refuseFailedFunctional = false;
    const Result<PostureCalibration> fallback = calibratePosture(sim.raw, lenient);
    ASSERT_TRUE(fallback) << fallback.error().message;
    const NodeMounting* forearm = nullptr;
    for (const NodeMounting& m : fallback->nodes) {
        if (m.segment == Segment::ForearmR) {
            forearm = &m;
        }
    }
    ASSERT_NE(forearm, nullptr);
    EXPECT_EQ(forearm->method, MountingMethod::NPose);
    ASSERT_FALSE(fallback->notes.empty());
    EXPECT_NE(fallback->notes.front().find("calibrated by the N-pose alone"), std::string::npos);
}

} // namespace
} // namespace rehab::motion
