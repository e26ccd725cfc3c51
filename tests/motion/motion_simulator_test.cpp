// The motion simulator as ground truth: its readings must be physically consistent with its poses
// (gravity, field, integrated rate, acceleration), its exercises must do what they promise, and the
// whole chain simulator -> filter -> joint angle must recover the true angle from noisy data.
#include "motion_test_support.h"
#include "rehab/motion/joint_angles.h"
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/units.h"

#include <cmath>
#include <gtest/gtest.h>
#include <iostream>

namespace rehab::motion {
namespace {

const Eigen::Vector3d kGravityWorld(0.0, 0.0, 9.81);

SimulatorParams paramsFor(Exercise exercise, std::uint64_t seed = 1) {
    SimulatorParams p;
    p.exercise = exercise;
    p.seed = seed;
    return p;
}

Eigen::Quaterniond qWorldFromSensor(const MotionSimulator& sim, Segment s, double timeS) {
    return sim.poseAt(timeS).qWorldFromSegment[index(s)] *
           sim.params().qSegmentFromSensor[index(s)];
}

double hinge(const MotionSimulator& sim, AngleChannel c, double timeS) {
    return hingeAngles(sim.poseAt(timeS))[index(c)];
}

TEST(MotionSimulator, StaticSegmentReadsGravityAndTheEarthField) {
    // During the elbow exercise the trunk and the legs do not move.
    const MotionSimulator sim(paramsFor(Exercise::ElbowFlexion));
    for (Segment s : {Segment::Pelvis, Segment::Thorax, Segment::ThighL, Segment::ShankR,
                      Segment::FootL, Segment::UpperArmR}) {
        for (double t : {0.0, 0.7, 1.9, 3.3}) {
            const ImuSample r = sim.exactReading(s, t);
            const Eigen::Quaterniond q = qWorldFromSensor(sim, s, t);
            // A static site differences to exactly zero; what remains is rounding of ~10 m/s^2.
            EXPECT_NEAR(r.accMPerS2.norm(), 9.81, 1e-6) << segmentName(s);
            EXPECT_LT((r.accMPerS2 - q.conjugate() * kGravityWorld).norm(), 1e-9);
            EXPECT_LT((r.magMicroT - q.conjugate() * test::kEarthFieldMicroT).norm(), 1e-9);
            EXPECT_LT(r.gyrRadPerS.norm(), 1e-9); // rounding of q / 2h
            EXPECT_EQ(r.timeS, t);
        }
    }
    // Standing neutral, every segment's superior axis (y) points up, so +g reads on y.
    const ImuSample thigh = sim.exactReading(Segment::ThighR, 1.0);
    EXPECT_LT((thigh.accMPerS2 - Eigen::Vector3d(0.0, 9.81, 0.0)).norm(), 1e-9);
}

TEST(MotionSimulator, NeutralCircuitStartReadsGravityOnEverySegment) {
    SimulatorParams params = paramsFor(Exercise::Circuit);
    params.headingRad = kPi / 2.0; // facing west
    const MotionSimulator sim(params);
    for (const SegmentInfo& info : segmentTable()) {
        const ImuSample r = sim.exactReading(info.segment, 0.0);
        // Every block starts at rest with all derivatives zero: rounding only.
        EXPECT_LT((r.accMPerS2 - Eigen::Vector3d(0.0, 9.81, 0.0)).norm(), 1e-6) << info.name;
        // Facing west the right side (+z) points north, anterior (+x) west: the field's horizontal
        // 21 uT appears on +z, its downward 42 uT on -y.
        EXPECT_LT((r.magMicroT - Eigen::Vector3d(0.0, -42.0, 21.0)).norm(), 1e-9) << info.name;
        EXPECT_LT(r.gyrRadPerS.norm(), 1e-9) << info.name;
    }
    // Standing at hip height puts the soles on the ground: ankle 0.039 H above z = 0.
    const SkeletonPoints p = forwardKinematics(sim.body(), sim.poseAt(0.0));
    EXPECT_NEAR(p.originM[index(Segment::FootL)].z(), 0.039 * 1.75, 1e-12);
}

TEST(MotionSimulator, ExercisesReachTheirAngles) {
    const double tol = 1e-9; // the pose is built from these angles: rounding only
    const MotionSimulator elbow(paramsFor(Exercise::ElbowFlexion));
    EXPECT_NEAR(hinge(elbow, AngleChannel::ElbowRFlexion, 0.0), 0.0, tol);
    EXPECT_NEAR(hinge(elbow, AngleChannel::ElbowRFlexion, 2.0), degToRad(120.0), tol);
    EXPECT_NEAR(hinge(elbow, AngleChannel::ElbowLFlexion, 6.0), degToRad(120.0), tol);
    EXPECT_NEAR(hinge(elbow, AngleChannel::ElbowLFlexion, 4.0), 0.0, tol);
    double maxRad = 0.0;
    for (double t = 0.0; t < 8.0; t += 0.01) {
        maxRad = std::max(maxRad, hinge(elbow, AngleChannel::ElbowRFlexion, t));
    }
    EXPECT_NEAR(maxRad, degToRad(120.0), tol);

    // Knee flexion alternates: left at 2 s, right at 6 s, the other knee straight.
    const MotionSimulator knee(paramsFor(Exercise::KneeFlexion));
    EXPECT_NEAR(hinge(knee, AngleChannel::KneeLFlexion, 2.0), degToRad(90.0), tol);
    EXPECT_NEAR(hinge(knee, AngleChannel::KneeRFlexion, 2.0), 0.0, tol);
    EXPECT_NEAR(hinge(knee, AngleChannel::KneeRFlexion, 6.0), degToRad(90.0), tol);
    EXPECT_NEAR(hinge(knee, AngleChannel::KneeLFlexion, 6.0), 0.0, tol);
    const SkeletonPoints kp = forwardKinematics(knee.body(), knee.poseAt(2.0));
    // Flexed behind: the left ankle is south of (behind) the knee, at its height.
    EXPECT_NEAR(kp.originM[index(Segment::FootL)].z(), kp.originM[index(Segment::ShankL)].z(),
                1e-9);
    EXPECT_LT(kp.originM[index(Segment::FootL)].y(), kp.originM[index(Segment::ShankL)].y() - 0.3);

    // Abduction to 90 deg at 2.5 s: the arms are horizontal, hands out to the sides.
    const MotionSimulator abduction(paramsFor(Exercise::ShoulderAbduction));
    const SkeletonPoints ap = forwardKinematics(abduction.body(), abduction.poseAt(2.5));
    for (auto [upperArm, hand, side] : {std::tuple{Segment::UpperArmR, Segment::HandR, 1.0},
                                        std::tuple{Segment::UpperArmL, Segment::HandL, -1.0}}) {
        const Eigen::Vector3d shoulder = ap.originM[index(upperArm)];
        const Eigen::Vector3d fingertips = ap.distalEndM[index(hand)];
        EXPECT_NEAR(fingertips.z(), shoulder.z(), 1e-9);
        EXPECT_GT(side * (fingertips.x() - shoulder.x()), 0.7); // east for the right, west left
    }

    // Walking: knee 0-60 deg, ankle +-15 deg, about 1 m/s northwards.
    const MotionSimulator walk(paramsFor(Exercise::Walking));
    double kneeMin = 1.0;
    double kneeMax = -1.0;
    double ankleMax = 0.0;
    for (double t = 0.0; t < 2.0; t += 0.001) {
        const AngleValues a = hingeAngles(walk.poseAt(t));
        kneeMin = std::min(kneeMin, a[index(AngleChannel::KneeLFlexion)]);
        kneeMax = std::max(kneeMax, a[index(AngleChannel::KneeLFlexion)]);
        ankleMax = std::max(ankleMax, std::abs(a[index(AngleChannel::AnkleRDorsiflexion)]));
    }
    // Sampled every millisecond: the extremes are missed by at most ~1e-5 rad.
    EXPECT_NEAR(kneeMin, 0.0, 1e-4);
    EXPECT_NEAR(kneeMax, degToRad(60.0), 1e-4);
    EXPECT_NEAR(ankleMax, degToRad(15.0), 1e-4);
    const Eigen::Vector3d travelled =
        walk.poseAt(10.0).pelvisPositionM - walk.poseAt(0.0).pelvisPositionM;
    EXPECT_NEAR(travelled.y(), 10.0, 1e-9); // whole strides: the sway and bob return to zero
    EXPECT_NEAR(travelled.x(), 0.0, 1e-9);
}

TEST(MotionSimulator, APatientWithLessReachMovesThroughAShareOfTheRange) {
    const double tol = 1e-9; // the pose is built from these angles: rounding only
    SimulatorParams params = paramsFor(Exercise::ElbowFlexion);
    params.reach = 0.6;
    const MotionSimulator limited(params);
    EXPECT_NEAR(hinge(limited, AngleChannel::ElbowRFlexion, 2.0), degToRad(0.6 * 120.0), tol);
    EXPECT_NEAR(hinge(limited, AngleChannel::ElbowRFlexion, 0.0), 0.0, tol);
    // The calibration movements keep their amplitude: they are the clinician's instructions.
    params.calibration.enabled = true;
    params.calibration.functionalSegments = {Segment::ForearmR};
    const MotionSimulator calibrated(params);
    SimulatorParams full = params;
    full.reach = 1.0;
    const MotionSimulator fullReach(full);
    const double inFunctionalPhaseS = params.calibration.functionalStartS + 1.0;
    EXPECT_GT(hinge(fullReach, AngleChannel::ElbowRFlexion, inFunctionalPhaseS), degToRad(10.0));
    EXPECT_NEAR(hinge(calibrated, AngleChannel::ElbowRFlexion, inFunctionalPhaseS),
                hinge(fullReach, AngleChannel::ElbowRFlexion, inFunctionalPhaseS), tol);
}

TEST(MotionSimulator, CircuitPassesThroughNeutralBetweenExercises) {
    const MotionSimulator sim(paramsFor(Exercise::Circuit));
    const Pose neutral = Pose::neutral();
    for (double t : {0.0, 20.0, 40.0, 60.0, 80.0, 160.0}) {
        const Pose pose = sim.poseAt(t);
        for (std::size_t i = 0; i < kSegmentCount; ++i) {
            // The envelope is exactly zero at the boundaries: rounding only.
            EXPECT_LT(angleBetweenRad(pose.qWorldFromSegment[i], neutral.qWorldFromSegment[i]),
                      1e-12)
                << t;
        }
    }
    // Mid-block each exercise is active: elbows at 10 s, shoulders at 32.5 s, a knee at 42 s,
    // walking at 70 s (in place, on a treadmill).
    EXPECT_GT(hinge(sim, AngleChannel::ElbowLFlexion, 10.0), degToRad(100.0));
    EXPECT_GT(angleBetweenRad(sim.poseAt(32.5).qWorldFromSegment[index(Segment::UpperArmR)],
                              neutral.qWorldFromSegment[index(Segment::UpperArmR)]),
              degToRad(80.0));
    EXPECT_GT(hinge(sim, AngleChannel::KneeLFlexion, 42.0), degToRad(80.0));
    EXPECT_GT(std::abs(hinge(sim, AngleChannel::KneeRFlexion, 70.3)) +
                  std::abs(hinge(sim, AngleChannel::KneeLFlexion, 70.3)),
              degToRad(20.0));
    EXPECT_LT(sim.poseAt(70.0).pelvisPositionM.head<2>().norm(), 0.05);
    // Angular velocity stays continuous into and out of walking, whose arm swing starts and ends
    // fast (a hard cut to neutral would jump by ~2 rad/s): no jump between neighbouring samples.
    for (double boundaryS : {60.0, 80.0}) {
        double worstJumpRadPerS = 0.0;
        double fastestRadPerS = 0.0;
        Eigen::Vector3d previous = sim.exactReading(Segment::ForearmL, boundaryS - 2.0).gyrRadPerS;
        for (int k = 1; k < 4000; ++k) {
            const double t = boundaryS - 2.0 + 1e-3 * k;
            const Eigen::Vector3d w = sim.exactReading(Segment::ForearmL, t).gyrRadPerS;
            worstJumpRadPerS = std::max(worstJumpRadPerS, (w - previous).norm());
            fastestRadPerS = std::max(fastestRadPerS, w.norm());
            previous = w;
        }
        // The arm's angular acceleration stays below ~25 rad/s^2, i.e. < 0.025 rad/s per 1 ms.
        EXPECT_LT(worstJumpRadPerS, 0.05) << boundaryS;
        EXPECT_GT(fastestRadPerS, 1.0) << boundaryS; // the window does contain fast motion
    }
}

/// Integrates consecutive gyro readings with the trapezoidal rate, which is second order in dt.
template <typename ReadingAt>
Eigen::Quaterniond integrate(const Eigen::Quaterniond& q0, ReadingAt readingAt, double t0,
                             double durationS, double dtS) {
    const int steps = static_cast<int>(std::lround(durationS / dtS));
    Eigen::Quaterniond q = q0;
    Eigen::Vector3d previous = readingAt(t0);
    for (int k = 1; k <= steps; ++k) {
        const Eigen::Vector3d current = readingAt(t0 + k * dtS);
        q = integrateGyro(q, 0.5 * (previous + current), dtS);
        previous = current;
    }
    return q;
}

TEST(MotionSimulator, IntegratedExactGyroReproducesTheOrientationChange) {
    // Stretches where the rotation axis itself moves, so that the order of the increments matters:
    // the circuit's elbow-to-shoulder transition (hinge about z, then abduction about x), the
    // knee-to-walking one, and walking, whose pelvis turns and tilts under the leg.
    struct Case {
        Exercise exercise;
        Segment segment;
        double t0S;
    };
    constexpr double kDurationS = 5.0;
    constexpr double kSimStepS = 1e-3;
    for (const Case& c : {Case{Exercise::Circuit, Segment::ForearmL, 17.5},
                          Case{Exercise::Circuit, Segment::ShankR, 57.5},
                          Case{Exercise::Walking, Segment::FootR, 0.37}}) {
        const MotionSimulator sim(paramsFor(c.exercise));
        const Segment s = c.segment;
        const Eigen::Quaterniond q0 = qWorldFromSensor(sim, s, c.t0S);
        const Eigen::Quaterniond qEnd = qWorldFromSensor(sim, s, c.t0S + kDurationS);
        const int steps = static_cast<int>(std::lround(kDurationS / kSimStepS));
        Eigen::Quaterniond q = q0;
        Eigen::Quaterniond qWrongFrame = q0; // the rate taken as a world-frame rate
        Eigen::Vector3d previous = sim.exactReading(s, c.t0S).gyrRadPerS;
        for (int k = 1; k <= steps; ++k) {
            const Eigen::Vector3d current = sim.exactReading(s, c.t0S + k * kSimStepS).gyrRadPerS;
            // The trapezoidal rate makes the integration second order in dt.
            const Eigen::Vector3d meanRadPerS = 0.5 * (previous + current);
            q = integrateGyro(q, meanRadPerS, kSimStepS);
            qWrongFrame = quaternionFromRotationVector(meanRadPerS * kSimStepS) * qWrongFrame;
            previous = current;
        }
        const double errorDeg = radToDeg(angleBetweenRad(q, qEnd));
        const double wrongFrameDeg = radToDeg(angleBetweenRad(qWrongFrame, qEnd));
        std::cout << "[ info ] " << segmentName(s) << ": exact gyro integration error " << errorDeg
                  << " deg (world-frame mistake: " << wrongFrameDeg << " deg)\n";
        // The trapezoidal rule's error is ~dt^2/12 times the rate's second derivative times T,
        // plus a coning term of the same order: ~1e-3 deg for these rates (up to ~10 rad/s^3). The
        // brief's 0.05 deg bounds that with margin while it stays far below a frame mistake.
        EXPECT_LT(errorDeg, 0.05) << segmentName(s);
        EXPECT_GT(wrongFrameDeg, 1.0) << segmentName(s); // the stretch does tell frames apart
    }
}

TEST(MotionSimulator, IntegratedNoisyGyroStaysWithinTheRandomWalk) {
    MotionSimulator sim(paramsFor(Exercise::Circuit, 7));
    constexpr double kRateHz = 1000.0;
    const SensorNoise noise = SensorNoise::mpu9150(kRateHz);
    constexpr double kT0 = 17.5; // the elbow-to-shoulder transition
    const Segment s = Segment::ForearmL;
    const Eigen::Quaterniond q0 = qWorldFromSensor(sim, s, kT0);
    const Eigen::Quaterniond q = integrate(
        q0, [&](double t) { return sim.noisyReading(s, t, noise).gyrRadPerS; }, kT0, 5.0,
        1.0 / kRateHz);
    const double errorDeg = radToDeg(angleBetweenRad(q, qWorldFromSensor(sim, s, kT0 + 5.0)));
    std::cout << "[ info ] noisy gyro integration error " << errorDeg << " deg\n";
    // White gyro noise integrates to a random walk of 0.005 deg/s/sqrt(Hz) * sqrt(5 s) = 0.011 deg
    // per axis; 0.1 deg is over 5 sigma of its 3D magnitude.
    EXPECT_LT(errorDeg, 0.1);
}

TEST(MotionSimulator, NoiseHasTheStatedStatisticsAndBias) {
    MotionSimulator sim(paramsFor(Exercise::ElbowFlexion, 11));
    SensorNoise noise = SensorNoise::mpu9150(100.0);
    noise.gyrBiasRadPerS = Eigen::Vector3d(degToRad(0.3), degToRad(-0.2), degToRad(0.1));
    constexpr int kN = 4000;
    Eigen::Vector3d gyrSum = Eigen::Vector3d::Zero();
    Eigen::Vector3d accSqSum = Eigen::Vector3d::Zero();
    const ImuSample exact = sim.exactReading(Segment::ThighL, 1.0); // a static segment
    for (int k = 0; k < kN; ++k) {
        const ImuSample r = sim.noisyReading(Segment::ThighL, 1.0, noise);
        gyrSum += r.gyrRadPerS;
        accSqSum += (r.accMPerS2 - exact.accMPerS2).cwiseAbs2();
    }
    const Eigen::Vector3d gyrMean = gyrSum / kN;
    const Eigen::Vector3d accStd = (accSqSum / kN).cwiseSqrt();
    for (Eigen::Index i = 0; i < 3; ++i) {
        // The mean of N samples is within 5 sigma / sqrt(N) of the bias.
        EXPECT_NEAR(gyrMean[i], noise.gyrBiasRadPerS[i],
                    5.0 * noise.gyrNoiseRadPerS / std::sqrt(kN));
        // The sample deviation of 4000 normals is within 5% (its own spread is 1.1%).
        EXPECT_NEAR(accStd[i], noise.accNoiseMPerS2, 0.05 * noise.accNoiseMPerS2);
    }
}

TEST(MotionSimulator, Mpu9150NoiseFollowsTheDatasheetDensities) {
    const SensorNoise n = SensorNoise::mpu9150(100.0);
    // Same expressions as the densities times sqrt(bandwidth): rounding only.
    EXPECT_NEAR(n.gyrNoiseRadPerS, degToRad(0.005) * 10.0, 1e-15);
    EXPECT_NEAR(n.accNoiseMPerS2, 400e-6 * 9.81 * 10.0, 1e-15);
    EXPECT_EQ(n.magNoiseMicroT, 0.3);
    EXPECT_EQ(n.gyrBiasRadPerS, Eigen::Vector3d::Zero());
    EXPECT_NEAR(SensorNoise::mpu9150(400.0).gyrNoiseRadPerS, 2.0 * n.gyrNoiseRadPerS, 1e-15);
}

TEST(MotionSimulator, AccelerometerMinusGravityIsTheSiteAcceleration) {
    const MotionSimulator sim(paramsFor(Exercise::Walking));
    std::mt19937_64 rng(12);
    for (int i = 0; i < 50; ++i) {
        const double t = test::uniform(rng, 0.0, 10.0);
        for (Segment s :
             {Segment::FootR, Segment::HandL, Segment::Pelvis, Segment::Head, Segment::ShankL}) {
            const ImuSample r = sim.exactReading(s, t);
            const Eigen::Vector3d measured =
                qWorldFromSensor(sim, s, t) * r.accMPerS2 - kGravityWorld;
            constexpr double kFineStepS = 5e-4; // finer than the simulator's 1e-3
            const Eigen::Vector3d fd =
                (sim.sensorPositionM(s, t + kFineStepS) - 2.0 * sim.sensorPositionM(s, t) +
                 sim.sensorPositionM(s, t - kFineStepS)) /
                (kFineStepS * kFineStepS);
            // The two second differences differ by (h1^2 - h2^2) / 12 times the fourth derivative
            // of the position (a few thousand m/s^4 for the foot): up to ~3e-4 m/s^2; 1e-3 m/s^2
            // bounds that and is a fortieth of the accelerometer noise per sample at 100 Hz.
            EXPECT_LT((measured - fd).norm(), 1e-3) << segmentName(s) << " at " << t;
        }
    }
}

TEST(MotionSimulator, SensorPositionIsTheSiteOnTheSkeleton) {
    const MotionSimulator sim(paramsFor(Exercise::Circuit));
    for (double t : {5.0, 31.0, 47.0, 66.6}) {
        const Pose pose = sim.poseAt(t);
        const SkeletonPoints p = forwardKinematics(sim.body(), pose);
        for (const SegmentInfo& info : segmentTable()) {
            const std::size_t i = index(info.segment);
            const Eigen::Vector3d expected =
                p.originM[i] +
                pose.qWorldFromSegment[i] * sim.body().sensorSiteInSegmentM(info.segment);
            // The same offsets summed in another order: rounding only.
            EXPECT_LT((sim.sensorPositionM(info.segment, t) - expected).norm(), 1e-12) << info.name;
        }
    }
}

TEST(MotionSimulator, ForearmAccelerationMatchesTheCircularMotionAboutTheElbow) {
    // The upper arm hangs still during the elbow exercise, so the forearm node moves on a circle of
    // radius r about the elbow in the north-up plane: tangential r theta'', centripetal r theta'^2.
    const MotionSimulator sim(paramsFor(Exercise::ElbowFlexion));
    const double r = 0.5 * sim.body().segmentLengthM(Segment::ForearmR);
    constexpr double kA = degToRad(120.0);
    constexpr double kW = 2.0 * kPi / 4.0;
    for (double t = 0.05; t < 8.0; t += 0.25) {
        const double theta = 0.5 * kA * (1.0 - std::cos(kW * t));
        const double thetaDot = 0.5 * kA * kW * std::sin(kW * t);
        const double thetaDdot = 0.5 * kA * kW * kW * std::cos(kW * t);
        // Position north = r sin(theta), up = -r cos(theta).
        const double northAcc =
            r * (thetaDdot * std::cos(theta) - thetaDot * thetaDot * std::sin(theta));
        const double upAcc =
            r * (thetaDdot * std::sin(theta) + thetaDot * thetaDot * std::cos(theta));
        const ImuSample reading = sim.exactReading(Segment::ForearmR, t);
        const Eigen::Vector3d measured =
            qWorldFromSensor(sim, Segment::ForearmR, t) * reading.accMPerS2 - kGravityWorld;
        // Second-difference truncation h^2/12 * r w^4 ~ 1e-8 m/s^2 plus rounding ~1e-9: 1e-6.
        EXPECT_LT((measured - Eigen::Vector3d(0.0, northAcc, upAcc)).norm(), 1e-6) << t;
        // The rate is theta' about the forearm's z axis (parallel to the elbow's).
        EXPECT_LT((reading.gyrRadPerS - Eigen::Vector3d(0.0, 0.0, thetaDot)).norm(), 1e-6) << t;
    }
}

TEST(MotionSimulator, MountingRotatesTheReadingsIntoTheSensorFrame) {
    std::mt19937_64 rng(13);
    SimulatorParams mounted = paramsFor(Exercise::Walking);
    for (Eigen::Quaterniond& q : mounted.qSegmentFromSensor) {
        q = test::randomQuaternion(rng);
    }
    const MotionSimulator aligned(paramsFor(Exercise::Walking));
    const MotionSimulator rotated(mounted);
    for (const SegmentInfo& info : segmentTable()) {
        const double t = test::uniform(rng, 0.0, 5.0);
        const Eigen::Quaterniond m = mounted.qSegmentFromSensor[index(info.segment)];
        const ImuSample a = aligned.exactReading(info.segment, t);
        const ImuSample b = rotated.exactReading(info.segment, t);
        // The mounting is a fixed rotation of the same physical quantities: differencing the
        // rotated poses gives the same rate, up to ~1e-12 rad/s of rounding, and the same site.
        EXPECT_LT((b.gyrRadPerS - m.conjugate() * a.gyrRadPerS).norm(), 1e-9) << info.name;
        EXPECT_LT((b.accMPerS2 - m.conjugate() * a.accMPerS2).norm(), 1e-9) << info.name;
        EXPECT_LT((b.magMicroT - m.conjugate() * a.magMicroT).norm(), 1e-9) << info.name;
    }
}

TEST(MotionSimulator, IsDeterministicForAGivenSeed) {
    const SensorNoise noise = SensorNoise::mpu9150(100.0);
    MotionSimulator a(paramsFor(Exercise::Circuit, 42));
    MotionSimulator b(paramsFor(Exercise::Circuit, 42));
    MotionSimulator c(paramsFor(Exercise::Circuit, 43));
    bool anyDifferent = false;
    for (int k = 0; k < 200; ++k) {
        const double t = 0.05 * k;
        const ImuSample ra = a.noisyReading(Segment::HandR, t, noise);
        const ImuSample rb = b.noisyReading(Segment::HandR, t, noise);
        const ImuSample rc = c.noisyReading(Segment::HandR, t, noise);
        EXPECT_EQ(ra.gyrRadPerS, rb.gyrRadPerS);
        EXPECT_EQ(ra.accMPerS2, rb.accMPerS2);
        EXPECT_EQ(ra.magMicroT, rb.magMicroT);
        anyDifferent = anyDifferent || ra.gyrRadPerS != rc.gyrRadPerS;
    }
    EXPECT_TRUE(anyDifferent);
    EXPECT_EQ(exerciseName(Exercise::ElbowFlexion), "elbow_flexion");
    EXPECT_EQ(exerciseName(Exercise::Circuit), "circuit");
}

TEST(MotionSimulator, ElbowAngleFromNoisySensorsMatchesTheTruth) {
    // The whole chain on the paper's sensor: two nodes (upper arm, forearm) at 100 Hz with MPU-9150
    // noise and a different gyro bias each, one complementary filter per node, the hinge angle from
    // the two estimates.
    SimulatorParams params = paramsFor(Exercise::ElbowFlexion, 2024);
    params.headingRad = degToRad(37.0);
    MotionSimulator sim(params);
    constexpr double kRateHz = 100.0;
    constexpr double kSimStepS = 1.0 / kRateHz;
    SensorNoise upperNoise = SensorNoise::mpu9150(kRateHz);
    SensorNoise foreNoise = upperNoise;
    upperNoise.gyrBiasRadPerS = Eigen::Vector3d(0.3, -0.2, 0.25) * kRadPerDeg;
    foreNoise.gyrBiasRadPerS = Eigen::Vector3d(-0.25, 0.3, 0.2) * kRadPerDeg;

    ComplementaryFilter upperFilter;
    ComplementaryFilter foreFilter;
    double sumSqRad = 0.0;
    double worstRad = 0.0;
    int count = 0;
    for (int k = 0; k < static_cast<int>(30.0 * kRateHz); ++k) {
        const double t = k * kSimStepS;
        upperFilter.update(sim.noisyReading(Segment::UpperArmR, t, upperNoise), kSimStepS);
        foreFilter.update(sim.noisyReading(Segment::ForearmR, t, foreNoise), kSimStepS);
        if (t < 2.0) {
            continue; // settling from the first sample's TRIAD
        }
        const Eigen::Quaterniond qUpperFromFore =
            upperFilter.qWorldFromSensor().conjugate() * foreFilter.qWorldFromSensor();
        const double estimatedRad = twistAngleRad(qUpperFromFore, Eigen::Vector3d::UnitZ());
        const double errorRad = estimatedRad - hinge(sim, AngleChannel::ElbowRFlexion, t);
        sumSqRad += errorRad * errorRad;
        worstRad = std::max(worstRad, std::abs(errorRad));
        ++count;
    }
    const double rmseDeg = radToDeg(std::sqrt(sumSqRad / count));
    std::cout << "[ info ] elbow flexion from noisy sensors: RMSE " << rmseDeg << " deg, max "
              << radToDeg(worstRad) << " deg\n";
    RecordProperty("elbowRmseDeg", std::to_string(rmseDeg));
    // The clinical target: the paper's optical comparison and common IMU practice quote a few
    // degrees; 2 deg RMSE leaves room for the forearm's 0.35 m/s^2 centripetal and tangential
    // acceleration, which the accelerometer mistakes for tilt.
    EXPECT_LT(rmseDeg, 2.0);
    EXPECT_LT(radToDeg(worstRad), 5.0); // no excursion beyond what a clinician would notice
}

TEST(MotionSimulator, TheCalibrationWalkGoesItsDistanceStraightAheadFromRestToRest) {
    // The calibration script's short walk (the wizard's walk step): standing still until it
    // starts, walkDistanceM straight ahead (north, the way the subject faces), standing still at
    // the end. Checked against the poses' own positions and the readings' own physics.
    for (const double distanceM : {2.5, 0.4}) {
        SimulatorParams params = paramsFor(Exercise::Walking);
        params.calibration.enabled = true;
        params.calibration.nposeStartS = 0.0;
        params.calibration.nposeEndS = 1.0;
        params.calibration.functionalStartS = 1.0;
        params.calibration.walkStartS = 1.5;
        params.calibration.walkDistanceM = distanceM;
        params.calibration.restBeforeExerciseS = 100.0;
        const MotionSimulator sim(params);
        const double endS = 1.5 + params.calibration.walkDurationS();
        const auto phases = params.calibration.phases();
        ASSERT_EQ(phases.size(), 2U);
        EXPECT_EQ(phases[1].kind, RawPhaseKind::Walk);
        EXPECT_DOUBLE_EQ(phases[1].t0S, 1.5);
        EXPECT_DOUBLE_EQ(phases[1].t1S, endS);
        const Eigen::Vector3d start = sim.poseAt(1.5).pelvisPositionM;
        const Eigen::Vector3d end = sim.poseAt(endS).pelvisPositionM;
        // The walk's own distance, to rounding; straight ahead (north is +y in ENU).
        EXPECT_NEAR((end - start).norm(), distanceM, 1e-9);
        EXPECT_NEAR((end - start).y(), distanceM, 1e-9);
        // At rest before and after: the pelvis does not move, every segment is in the neutral
        // pose, and the accelerometer reads gravity alone (1e-6 m/s^2: rounding of the
        // simulator's finite differences).
        for (const double t : {0.5, 1.4, endS + 0.1, endS + 3.0}) {
            const Pose pose = sim.poseAt(t);
            EXPECT_NEAR((pose.pelvisPositionM - (t < 1.5 ? start : end)).norm(), 0.0, 1e-9) << t;
            const ImuSample r = sim.exactReading(Segment::Pelvis, t);
            EXPECT_NEAR(
                (qWorldFromSensor(sim, Segment::Pelvis, t) * r.accMPerS2 - kGravityWorld).norm(),
                0.0, 1e-6)
                << t;
            EXPECT_LT(r.gyrRadPerS.norm(), 1e-6) << t;
        }
        // While walking the knees bend (the hinge-axis fit needs 20 deg of flexion at 2.5 m).
        double kneeMaxRad = 0.0;
        for (double t = 1.5; t < endS; t += 0.01) {
            const Pose pose = sim.poseAt(t);
            const Eigen::Quaterniond knee =
                pose.qWorldFromSegment[index(Segment::ThighL)].conjugate() *
                pose.qWorldFromSegment[index(Segment::ShankL)];
            kneeMaxRad = std::max(kneeMaxRad, knee.angularDistance(Eigen::Quaterniond::Identity()));
        }
        if (distanceM > 2.0) {
            EXPECT_GT(radToDeg(kneeMaxRad), 20.0);
        }
    }
}

} // namespace
} // namespace rehab::motion
