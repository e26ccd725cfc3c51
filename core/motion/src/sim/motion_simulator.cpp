// Ground-truth motion of the exercises and the inertial readings it produces.
//
// Every joint-angle trajectory is C-infinity in time (sinusoids, and a C-infinity smooth step for
// the alternating and ramped parts), so the readings obtained by differentiating the pose
// numerically are exact to far below sensor noise at every instant.
#include "rehab/motion/motion_simulator.h"

#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/units.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <utility>

namespace rehab::motion {
namespace {

constexpr double kDefaultHeightM = 1.75;

// Step of the central difference for the angular velocity: the truncation error, h^2/6 times the
// second derivative of the rate, stays below 1e-6 rad/s in every exercise (measured against
// h = 1e-5), rounding (1e-16 / 2h) is ~5e-13 rad/s; the gyro noise is ~1e-3 rad/s per sample.
constexpr double kRateStepS = 1e-4;
// Step of the second difference for the linear acceleration: the truncation error, h^2/12 times the
// fourth derivative of the position, stays below 5e-4 m/s^2 even for the feet when walking
// (measured against h = 2.5e-4), rounding (1e-16 * |p| / h^2) below 1e-7 m/s^2 for positions within
// 1 km; the accelerometer noise is 0.04 m/s^2 per sample at 100 Hz.
constexpr double kAccelerationStepS = 1e-3;

constexpr double kElbowPeriodS = 4.0;
constexpr double kElbowAmplitudeRad = degToRad(120.0);
constexpr double kShoulderPeriodS = 5.0;
constexpr double kShoulderAmplitudeRad = degToRad(90.0);
constexpr double kKneeCycleS = 4.0; // one side's flexion; the sides alternate
constexpr double kKneeAmplitudeRad = degToRad(90.0);

constexpr double kStrideFrequencyHz = 1.0;
constexpr double kWalkingSpeedMPerS = 1.0;
constexpr double kHipAmplitudeRad = degToRad(25.0);
constexpr double kKneeHalfRangeRad = degToRad(30.0); // 0-60 deg
constexpr double kAnkleAmplitudeRad = degToRad(15.0);
constexpr double kArmSwingRad = degToRad(20.0);
constexpr double kElbowCarryRad = degToRad(20.0);
constexpr double kElbowSwingRad = degToRad(10.0);
constexpr double kPelvisAxialRad = degToRad(5.0);
constexpr double kPelvisObliquityRad = degToRad(3.0);
constexpr double kPelvisDropM = 0.02;
constexpr double kPelvisSwayM = 0.02;

constexpr double kCircuitBlockS = 20.0;
// Long enough (> 1 s) for the transitions through the neutral pose to look natural.
constexpr double kCircuitRampS = 1.5;

/// exp(-1/x) for x > 0, else 0: the building block of C-infinity steps.
double smoothFloor(double x) {
    return x > 0.0 ? std::exp(-1.0 / x) : 0.0;
}

/// 0 for x <= 0, 1 for x >= 1, C-infinity everywhere (all derivatives vanish at both ends).
double smoothStep(double x) {
    if (x <= 0.0) {
        return 0.0;
    }
    if (x >= 1.0) {
        return 1.0;
    }
    const double a = smoothFloor(x);
    return a / (a + smoothFloor(1.0 - x));
}

/// A C-infinity bump on [0, 1]: rises over the first half, falls over the second, zero outside.
double smoothBump(double x) {
    return smoothStep(2.0 * x) * smoothStep(2.0 - 2.0 * x);
}

/// 0 -> 1 -> 0 over each period, starting at rest at t = 0.
double raisedCosine(double timeS, double periodS) {
    return 0.5 * (1.0 - std::cos(2.0 * kPi * timeS / periodS));
}

/// The floor-based remainder in [0, periodS), also for negative times.
double wrap(double timeS, double periodS) {
    return timeS - periodS * std::floor(timeS / periodS);
}

/// What an exercise does at one instant: one rotation vector per joint (q_ParentFromChild =
/// exp(rotVec), in the parent frame) and the pelvis' deviation from standing.
struct Articulation {
    std::array<Eigen::Vector3d, kJointCount> jointRotVecRad;
    Eigen::Vector3d pelvisRotVecRad = Eigen::Vector3d::Zero(); ///< in the pelvis frame
    /// Pelvis displacement from standing, in the frame of a subject facing north (x right, y
    /// forward, z up).
    Eigen::Vector3d pelvisOffsetM = Eigen::Vector3d::Zero();

    Articulation() { jointRotVecRad.fill(Eigen::Vector3d::Zero()); }

    void scale(double factor) {
        for (Eigen::Vector3d& v : jointRotVecRad) {
            v *= factor;
        }
        pelvisRotVecRad *= factor;
        pelvisOffsetM *= factor;
    }
    Eigen::Vector3d& joint(Joint j) { return jointRotVecRad[index(j)]; }
};

Articulation elbowFlexion(double timeS) {
    Articulation a;
    const double flexionRad = kElbowAmplitudeRad * raisedCosine(timeS, kElbowPeriodS);
    a.joint(Joint::ElbowL) = flexionRad * Eigen::Vector3d::UnitZ();
    a.joint(Joint::ElbowR) = flexionRad * Eigen::Vector3d::UnitZ();
    return a;
}

Articulation shoulderAbduction(double timeS) {
    Articulation a;
    const double abductionRad = kShoulderAmplitudeRad * raisedCosine(timeS, kShoulderPeriodS);
    // The arms rise sideways: the right one (+z) by a rotation about -x, the left one about +x.
    a.joint(Joint::ShoulderL) = abductionRad * Eigen::Vector3d::UnitX();
    a.joint(Joint::ShoulderR) = -abductionRad * Eigen::Vector3d::UnitX();
    return a;
}

Articulation kneeFlexion(double timeS) {
    Articulation a;
    // Standing on one leg and bending the other knee backwards (knee flexion is a negative rotation
    // about z), left then right; the hips stay straight so the pose stays physical.
    const double cycleS = wrap(timeS, 2.0 * kKneeCycleS);
    const double leftRad = kKneeAmplitudeRad * smoothBump(cycleS / kKneeCycleS);
    const double rightRad = kKneeAmplitudeRad * smoothBump(cycleS / kKneeCycleS - 1.0);
    a.joint(Joint::KneeL) = -leftRad * Eigen::Vector3d::UnitZ();
    a.joint(Joint::KneeR) = -rightRad * Eigen::Vector3d::UnitZ();
    return a;
}

/// A sinusoidal gait; the phase is 0 at the left leg's mid-swing, the left hip flexes most at pi/2.
Articulation walking(double timeS, bool onTreadmill) {
    Articulation a;
    const double phase = 2.0 * kPi * kStrideFrequencyHz * timeS;
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    for (int side = 0; side < 2; ++side) {
        const double p = phase + (side == 0 ? 0.0 : kPi);
        const bool left = side == 0;
        a.joint(left ? Joint::HipL : Joint::HipR) = kHipAmplitudeRad * std::sin(p) * z;
        // The knee bends most in early swing and is straight in mid-stance.
        a.joint(left ? Joint::KneeL : Joint::KneeR) =
            -kKneeHalfRangeRad * (1.0 - std::cos(p - 0.75 * kPi)) * z;
        a.joint(left ? Joint::AnkleL : Joint::AnkleR) = kAnkleAmplitudeRad * std::cos(p) * z;
        // Each arm swings with the opposite leg, flexing the elbow as it comes forward.
        const double swing = -std::sin(p);
        a.joint(left ? Joint::ShoulderL : Joint::ShoulderR) = kArmSwingRad * swing * z;
        a.joint(left ? Joint::ElbowL : Joint::ElbowR) =
            (kElbowCarryRad + kElbowSwingRad * swing) * z;
    }
    // The pelvis turns towards the swinging leg and tilts twice per stride; the spine takes the
    // opposite rotation so the thorax keeps facing the walking direction.
    a.pelvisRotVecRad = Eigen::Vector3d(kPelvisObliquityRad * std::sin(2.0 * phase),
                                        -kPelvisAxialRad * std::sin(phase), 0.0);
    a.joint(Joint::Spine) = -a.pelvisRotVecRad;
    const double forwardM = onTreadmill ? 0.0 : kWalkingSpeedMPerS * timeS;
    a.pelvisOffsetM = Eigen::Vector3d(kPelvisSwayM * std::sin(phase), forwardM,
                                      -kPelvisDropM * 0.5 * (1.0 - std::cos(2.0 * phase)));
    return a;
}

Articulation circuit(double timeS) {
    // The walking block runs on a treadmill so that the circuit repeats in place (in view of the 3D
    // scene); every block starts and ends at rest in the neutral pose, all derivatives zero.
    const double blockTimeS = wrap(timeS, kCircuitBlockS);
    const auto block = static_cast<long long>(std::floor(timeS / kCircuitBlockS)) % 4;
    Articulation a;
    switch ((block + 4) % 4) {
    case 0:
        a = elbowFlexion(blockTimeS);
        break;
    case 1:
        a = shoulderAbduction(blockTimeS);
        break;
    case 2:
        a = kneeFlexion(blockTimeS);
        break;
    default:
        a = walking(blockTimeS, true);
        break;
    }
    a.scale(smoothStep(blockTimeS / kCircuitRampS) *
            smoothStep((kCircuitBlockS - blockTimeS) / kCircuitRampS));
    return a;
}

constexpr double kShoulderFlexionPeriodS = 5.0;
constexpr double kShoulderFlexionAmplitudeRad = degToRad(150.0);

constexpr double kSquatPeriodS = 5.0;
constexpr double kSquatPelvisTiltRad = degToRad(15.0);
constexpr double kSquatHipRad = degToRad(90.0);
constexpr double kSquatKneeRad = degToRad(110.0);
constexpr double kSquatSpineRad = degToRad(20.0);
constexpr double kSquatArmsRad = degToRad(70.0);

constexpr double kTurnHalfPeriodS = 4.0;
constexpr double kTurnS = 1.5;
constexpr double kTurnRad = degToRad(90.0);
constexpr double kKickStartS = 1.5;
constexpr double kKickS = 2.0;
constexpr double kKickHipRad = degToRad(70.0);
constexpr double kKickKneeRad = degToRad(60.0);
constexpr double kKickKneeS = 1.0;
constexpr double kKickAnkleRad = degToRad(20.0);
constexpr double kKickArmRad = degToRad(30.0);
constexpr double kKickElbowRad = degToRad(20.0);

// An exercise that follows the calibration movements is faded in from the neutral pose over this
// long, so the pose stays smooth where the two meet.
constexpr double kExerciseRampS = 1.5;
// Functional movements: still at both ends of the phase for this long, two flexions in between.
constexpr double kFunctionalMarginS = 0.3;

Articulation shoulderFlexion(double timeS) {
    Articulation a;
    const double flexionRad =
        kShoulderFlexionAmplitudeRad * raisedCosine(timeS, kShoulderFlexionPeriodS);
    a.joint(Joint::ShoulderL) = flexionRad * Eigen::Vector3d::UnitZ();
    a.joint(Joint::ShoulderR) = flexionRad * Eigen::Vector3d::UnitZ();
    return a;
}

/// Squats with the feet flat and still on the floor: the pelvis tilts forward and moves back and
/// down exactly as the leg chain requires.
Articulation squat(double timeS, const BodyModel& body) {
    Articulation a;
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    const double depth = raisedCosine(timeS, kSquatPeriodS);
    const double tiltRad = -kSquatPelvisTiltRad * depth; // anterior tilt: a negative rotation
    const double hipRad = kSquatHipRad * depth;
    const double kneeRad = kSquatKneeRad * depth;
    // The foot stays level: pelvis tilt + hip - knee + ankle = 0 about z.
    const double ankleRad = kneeRad - hipRad - tiltRad;
    a.pelvisRotVecRad = tiltRad * z;
    for (Joint hip : {Joint::HipL, Joint::HipR}) {
        a.joint(hip) = hipRad * z;
    }
    for (Joint knee : {Joint::KneeL, Joint::KneeR}) {
        a.joint(knee) = -kneeRad * z;
    }
    for (Joint ankle : {Joint::AnkleL, Joint::AnkleR}) {
        a.joint(ankle) = ankleRad * z;
    }
    a.joint(Joint::Spine) = -kSquatSpineRad * depth * z;
    for (Joint shoulder : {Joint::ShoulderL, Joint::ShoulderR}) {
        a.joint(shoulder) = kSquatArmsRad * depth * z;
    }
    // Thigh and shank inclinations in the world, and where that puts the hips over the ankles.
    const double thighRad = tiltRad + hipRad;
    const double shankRad = thighRad - kneeRad;
    const double thighM = body.segmentLengthM(Segment::ThighL);
    const double shankM = body.segmentLengthM(Segment::ShankL);
    const double forwardM = thighM * std::sin(thighRad) + shankM * std::sin(shankRad);
    const double dropM =
        thighM + shankM - thighM * std::cos(thighRad) - shankM * std::cos(shankRad);
    a.pelvisOffsetM = Eigen::Vector3d(0.0, -forwardM, -dropM);
    return a;
}

/// The paper's turning-and-kicking sequence: turn 90 deg to the left and kick with the right leg,
/// turn back and kick with the left one.
Articulation turningKicking(double timeS) {
    Articulation a;
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    const double u = wrap(timeS, kTurnHalfPeriodS);
    const bool first = wrap(timeS, 2.0 * kTurnHalfPeriodS) < kTurnHalfPeriodS;
    const double turned = smoothStep(u / kTurnS);
    const double headingRad = kTurnRad * (first ? turned : 1.0 - turned);
    a.pelvisRotVecRad = Eigen::Vector3d(0.0, headingRad, 0.0);
    const double kick = smoothBump((u - kKickStartS) / kKickS);
    const double knee = smoothBump((u - kKickStartS) / kKickKneeS);
    const Joint hip = first ? Joint::HipR : Joint::HipL;
    a.joint(hip) = kKickHipRad * kick * z;
    a.joint(first ? Joint::KneeR : Joint::KneeL) = -kKickKneeRad * knee * z;
    a.joint(first ? Joint::AnkleR : Joint::AnkleL) = -kKickAnkleRad * kick * z;
    // The arm opposite the kicking leg swings forward, the other one back.
    a.joint(first ? Joint::ShoulderL : Joint::ShoulderR) = kKickArmRad * kick * z;
    a.joint(first ? Joint::ShoulderR : Joint::ShoulderL) = -0.5 * kKickArmRad * kick * z;
    a.joint(Joint::ElbowL) = kKickElbowRad * kick * z;
    a.joint(Joint::ElbowR) = kKickElbowRad * kick * z;
    return a;
}

/// The functional movement of one segment: its proximal joint flexes by angleRad (the pelvis tilts
/// forward with the thighs kept still).
void addFunctionalMovement(Articulation& a, Segment segment, double angleRad) {
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    switch (segment) {
    case Segment::Pelvis:
        a.pelvisRotVecRad = -angleRad * z;
        a.joint(Joint::HipL) = angleRad * z;
        a.joint(Joint::HipR) = angleRad * z;
        break;
    case Segment::Thorax:
        a.joint(Joint::Spine) = -angleRad * z;
        break;
    case Segment::Neck:
    case Segment::Head:
        a.joint(Joint::Cervical) = -angleRad * z;
        break;
    case Segment::ShankL:
    case Segment::ShankR:
        a.joint(*proximalJoint(segment)) = -angleRad * z;
        break;
    case Segment::HandL:
    case Segment::HandR:
        // The wrist is a hinge about x in this model; a hand's turn about z has no joint to carry
        // it, so hands are calibrated by the N-pose only.
        break;
    default:
        a.joint(*proximalJoint(segment)) = angleRad * z;
        break;
    }
}

/// How far a segment turns in its functional movement, relative to the script's amplitude: the
/// trunk and the head bend less far than a limb swings.
double functionalAmplitudeShare(Segment segment) {
    switch (segment) {
    case Segment::Pelvis:
        return 0.5;
    case Segment::Thorax:
    case Segment::Neck:
    case Segment::Head:
        return 0.75;
    default:
        return 1.0;
    }
}

/// The speed profile of the calibration's short walk: the share of its top speed at time t, and
/// the distance covered by then. Speeding up and slowing down follow the quintic smoothstep
/// 6u^5 - 15u^4 + 10u^3, whose integral u^6 - 3u^5 + 2.5u^4 gives the distance in closed form, so
/// that the velocity, acceleration and jerk of the pelvis are continuous and zero at both ends.
struct WalkProfile {
    double speedShare = 0.0;
    double distanceM = 0.0;
};

WalkProfile walkProfile(const CalibrationScript& script, double timeS) {
    const double rampS = CalibrationScript::kWalkRampS;
    const double durationS = script.walkDurationS();
    const double topSpeedMPerS = std::min(kWalkingSpeedMPerS, script.walkDistanceM / rampS);
    const auto rise = [](double u) {
        return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
    };
    const auto risen = [](double u) {
        return u * u * u * u * (2.5 + u * (-3.0 + u));
    };
    const double t = timeS - script.walkStartS;
    WalkProfile out;
    if (durationS <= 0.0 || t <= 0.0) {
        return out;
    }
    if (t >= durationS) {
        out.distanceM = script.walkDistanceM;
        return out;
    }
    if (t < rampS) {
        out.speedShare = rise(t / rampS);
        out.distanceM = topSpeedMPerS * rampS * risen(t / rampS);
    } else if (t > durationS - rampS) {
        const double u = (durationS - t) / rampS;
        out.speedShare = rise(u);
        out.distanceM = script.walkDistanceM - topSpeedMPerS * rampS * risen(u);
    } else {
        out.speedShare = 1.0;
        out.distanceM = topSpeedMPerS * (0.5 * rampS + (t - rampS));
    }
    // Slower walking (a short walk never reaches 1 m/s) takes smaller steps.
    out.speedShare *= topSpeedMPerS / kWalkingSpeedMPerS;
    return out;
}

Articulation calibrationArticulation(const CalibrationScript& script, double timeS) {
    Articulation a;
    if (script.walkDistanceM > 0.0 && timeS > script.walkStartS) {
        // The gait in place, scaled by the speed, carried forward by the profile's distance.
        const WalkProfile walk = walkProfile(script, timeS);
        a = walking(timeS - script.walkStartS, true);
        a.scale(walk.speedShare);
        a.pelvisOffsetM.y() += walk.distanceM;
    }
    for (std::size_t i = 0; i < script.functionalSegments.size(); ++i) {
        const double startS =
            script.functionalStartS + static_cast<double>(i) * script.functionalPhaseS;
        const double cycleS = 0.5 * (script.functionalPhaseS - 2.0 * kFunctionalMarginS);
        const double u = (timeS - startS - kFunctionalMarginS) / cycleS;
        if (u <= 0.0 || u >= 2.0) {
            continue;
        }
        const Segment segment = script.functionalSegments[i];
        const double angleRad = script.functionalAmplitudeRad * functionalAmplitudeShare(segment) *
                                smoothBump(u - std::floor(u));
        addFunctionalMovement(a, segment, angleRad);
    }
    return a;
}

Articulation exerciseArticulation(Exercise exercise, double timeS, const BodyModel& body) {
    switch (exercise) {
    case Exercise::ShoulderFlexion:
        return shoulderFlexion(timeS);
    case Exercise::Squat:
        return squat(timeS, body);
    case Exercise::TurningKicking:
        return turningKicking(timeS);
    default:
        break;
    }
    switch (exercise) {
    case Exercise::ElbowFlexion:
        return elbowFlexion(timeS);
    case Exercise::ShoulderAbduction:
        return shoulderAbduction(timeS);
    case Exercise::KneeFlexion:
        return kneeFlexion(timeS);
    case Exercise::Walking:
        return walking(timeS, false);
    case Exercise::Circuit:
        return circuit(timeS);
    default:
        return {};
    }
}

/// The caller's movement (SimulatorParams::jointMotion), unscaled: its truth is the caller's.
Articulation customArticulation(const SimulatorParams& params, double exerciseTimeS) {
    Articulation a;
    const std::array<Eigen::Quaterniond, kJointCount> q = params.jointMotion(exerciseTimeS);
    for (std::size_t j = 0; j < kJointCount; ++j) {
        a.jointRotVecRad[j] = rotationVectorFromQuaternion(q[j]);
    }
    return a;
}

Articulation articulationAt(const SimulatorParams& params, const BodyModel& body, double timeS) {
    if (params.jointMotion) {
        const double exerciseTimeS = timeS - params.calibration.exerciseStartS();
        if (exerciseTimeS <= 0.0 && params.calibration.enabled) {
            return calibrationArticulation(params.calibration, timeS);
        }
        return customArticulation(params, std::max(exerciseTimeS, 0.0));
    }
    const double reach = std::clamp(params.reach, 0.0, 1.0);
    if (!params.calibration.enabled) {
        Articulation a = exerciseArticulation(params.exercise, timeS, body);
        a.scale(reach);
        return a;
    }
    const double exerciseTimeS = timeS - params.calibration.exerciseStartS();
    if (exerciseTimeS <= 0.0) {
        return calibrationArticulation(params.calibration, timeS);
    }
    Articulation a = exerciseArticulation(params.exercise, exerciseTimeS, body);
    a.scale(reach * smoothStep(exerciseTimeS / kExerciseRampS));
    return a;
}

/// The world position of a segment's sensor site: forward kinematics along its chain only, which
/// keeps the three positions each reading needs cheap.
Eigen::Vector3d sensorSiteM(const BodyModel& body, const Pose& pose, Segment s) {
    Eigen::Vector3d positionM = pose.qWorldFromSegment[index(s)] * body.sensorSiteInSegmentM(s);
    Segment child = s;
    while (const std::optional<Segment> parent = segmentInfo(child).parent) {
        positionM += pose.qWorldFromSegment[index(*parent)] * body.originInParentM(child);
        child = *parent;
    }
    return positionM + pose.pelvisPositionM;
}

/// The constructor cannot fail, so an impossible height is brought into BodyModel's range.
BodyModel bodyForHeight(double heightM) {
    const double validM = std::isfinite(heightM)
                              ? std::clamp(heightM, BodyModel::kMinHeightM, BodyModel::kMaxHeightM)
                              : kDefaultHeightM;
    return *BodyModel::fromHeight(validM);
}

Eigen::Vector3d addNoise(const Eigen::Vector3d& v, double stdDev, std::mt19937_64& rng) {
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::Vector3d noisy = v;
    for (Eigen::Index i = 0; i < 3; ++i) {
        noisy[i] += stdDev * normal(rng);
    }
    return noisy;
}

} // namespace

std::optional<double> exerciseRestPeriodS(Exercise e) {
    switch (e) {
    case Exercise::ElbowFlexion:
        return kElbowPeriodS;
    case Exercise::ShoulderAbduction:
        return kShoulderPeriodS;
    case Exercise::KneeFlexion:
        return kKneeCycleS; // one side's flexion, then the other's: at rest between the two
    case Exercise::ShoulderFlexion:
        return kShoulderFlexionPeriodS;
    case Exercise::Squat:
        return kSquatPeriodS;
    case Exercise::Circuit:
        return kCircuitBlockS;
    case Exercise::Walking:
    case Exercise::TurningKicking:
        return std::nullopt;
    }
    return std::nullopt;
}

std::string_view exerciseName(Exercise e) {
    switch (e) {
    case Exercise::ElbowFlexion:
        return "elbow_flexion";
    case Exercise::ShoulderAbduction:
        return "shoulder_abduction";
    case Exercise::KneeFlexion:
        return "knee_flexion";
    case Exercise::Walking:
        return "walking";
    case Exercise::Circuit:
        return "circuit";
    case Exercise::ShoulderFlexion:
        return "shoulder_flexion";
    case Exercise::Squat:
        return "squat";
    case Exercise::TurningKicking:
        return "turning_kicking";
    }
    return "unknown";
}

std::span<const Exercise> allExercises() {
    static constexpr std::array<Exercise, 8> kAll{
        Exercise::ElbowFlexion, Exercise::ShoulderAbduction, Exercise::KneeFlexion,
        Exercise::Walking,      Exercise::Circuit,           Exercise::ShoulderFlexion,
        Exercise::Squat,        Exercise::TurningKicking};
    return kAll;
}

std::optional<Exercise> exerciseFromName(std::string_view name) {
    for (Exercise e : allExercises()) {
        if (exerciseName(e) == name) {
            return e;
        }
    }
    return std::nullopt;
}

double CalibrationScript::walkDurationS() const {
    if (!(walkDistanceM > 0.0)) {
        return 0.0;
    }
    // The two ramps cover kWalkingSpeedMPerS * kWalkRampS together; a shorter walk is slower.
    const double rampsM = kWalkingSpeedMPerS * kWalkRampS;
    return 2.0 * kWalkRampS + std::max(0.0, walkDistanceM - rampsM) / kWalkingSpeedMPerS;
}

double CalibrationScript::exerciseStartS() const {
    if (!enabled) {
        return 0.0;
    }
    double lastS =
        std::max(nposeEndS, functionalStartS +
                                static_cast<double>(functionalSegments.size()) * functionalPhaseS);
    if (walkDistanceM > 0.0) {
        lastS = std::max(lastS, walkStartS + walkDurationS());
    }
    return lastS + restBeforeExerciseS;
}

std::vector<RawPhase> CalibrationScript::phases() const {
    std::vector<RawPhase> out;
    if (!enabled) {
        return out;
    }
    out.push_back({nposeStartS, nposeEndS, RawPhaseKind::NPose, std::nullopt});
    for (std::size_t i = 0; i < functionalSegments.size(); ++i) {
        const double startS = functionalStartS + static_cast<double>(i) * functionalPhaseS;
        out.push_back(
            {startS, startS + functionalPhaseS, RawPhaseKind::Functional, functionalSegments[i]});
    }
    if (walkDistanceM > 0.0) {
        out.push_back({walkStartS, walkStartS + walkDurationS(), RawPhaseKind::Walk, std::nullopt});
    }
    return out;
}

SensorNoise SensorNoise::mpu9150(double rateHz) {
    // White-noise densities become per-sample deviations over the sampling bandwidth.
    const double sqrtRate = std::sqrt(std::max(rateHz, 0.0));
    SensorNoise noise;
    noise.gyrNoiseRadPerS = degToRad(0.005) * sqrtRate;
    noise.accNoiseMPerS2 = 400e-6 * kStandardGravityMPerS2 * sqrtRate;
    noise.magNoiseMicroT = 0.3;
    return noise;
}

SimulatorParams::SimulatorParams() {
    qSegmentFromSensor.fill(Eigen::Quaterniond::Identity());
    gyrBiasRadPerS.fill(Eigen::Vector3d::Zero());
}

MotionSimulator::MotionSimulator(SimulatorParams params)
    : m_params(std::move(params))
    , m_body(bodyForHeight(m_params.heightM))
    , m_rng(m_params.seed) {}

Pose MotionSimulator::poseAt(double timeS) const {
    const Articulation a = articulationAt(m_params, m_body, timeS);
    const Eigen::Quaterniond qHeading(
        Eigen::AngleAxisd(m_params.headingRad, Eigen::Vector3d::UnitZ()));

    Pose pose;
    pose.timeS = timeS;
    pose.qWorldFromSegment[index(Segment::Pelvis)] =
        (qHeading * qWorldFromBodyFacingNorth() * quaternionFromRotationVector(a.pelvisRotVecRad))
            .normalized();
    for (const SegmentInfo& info : segmentTable()) {
        if (!info.parent) {
            continue;
        }
        const std::optional<Joint> joint = proximalJoint(info.segment);
        const Eigen::Quaterniond qParentFromChild =
            joint ? quaternionFromRotationVector(a.jointRotVecRad[index(*joint)])
                  : Eigen::Quaterniond::Identity();
        pose.qWorldFromSegment[index(info.segment)] =
            (pose.qWorldFromSegment[index(*info.parent)] * qParentFromChild).normalized();
    }

    const double hipHeightM = m_body.segmentLengthM(Segment::ThighL) +
                              m_body.segmentLengthM(Segment::ShankL) + m_body.ankleHeightM();
    pose.pelvisPositionM = Eigen::Vector3d(0.0, 0.0, hipHeightM) + qHeading * a.pelvisOffsetM;
    return pose;
}

Eigen::Vector3d MotionSimulator::sensorPositionM(Segment s, double timeS) const {
    return sensorSiteM(m_body, poseAt(timeS), s);
}

ImuSample MotionSimulator::exactReading(Segment s, double timeS) const {
    const Eigen::Quaterniond& qSegmentFromSensor = m_params.qSegmentFromSensor[index(s)];
    auto qWorldFromSensorIn = [&](const Pose& pose) {
        return (pose.qWorldFromSegment[index(s)] * qSegmentFromSensor).normalized();
    };
    const Pose pose = poseAt(timeS);
    const Eigen::Quaterniond qWorldFromSensor = qWorldFromSensorIn(pose);
    // The rotation between the two neighbouring instants, seen in the sensor frame, is the body
    // rate times 2h.
    const Eigen::Quaterniond qStep = qWorldFromSensorIn(poseAt(timeS - kRateStepS)).conjugate() *
                                     qWorldFromSensorIn(poseAt(timeS + kRateStepS));

    const double h = kAccelerationStepS;
    const Eigen::Vector3d accelerationWorld =
        (sensorPositionM(s, timeS + h) - 2.0 * sensorSiteM(m_body, pose, s) +
         sensorPositionM(s, timeS - h)) /
        (h * h);
    const Eigen::Vector3d specificForceWorld =
        accelerationWorld + Eigen::Vector3d(0.0, 0.0, m_params.gravityMPerS2);

    ImuSample sample;
    sample.timeS = timeS;
    sample.gyrRadPerS = rotationVectorFromQuaternion(qStep) / (2.0 * kRateStepS);
    sample.accMPerS2 = qWorldFromSensor.conjugate() * specificForceWorld;
    sample.magMicroT = qWorldFromSensor.conjugate() * fieldWorldMicroT(s, timeS);
    return sample;
}

Eigen::Vector3d MotionSimulator::fieldWorldMicroT(Segment s, double timeS) const {
    Eigen::Vector3d field = m_params.earthFieldMicroT;
    for (const MagneticDisturbance& d : m_params.magneticDisturbances) {
        if (d.segment != s || timeS <= d.startS || timeS >= d.endS) {
            continue;
        }
        const double rampS = std::max(d.rampS, 1e-3);
        field += d.offsetWorldMicroT * smoothStep((timeS - d.startS) / rampS) *
                 smoothStep((d.endS - timeS) / rampS);
    }
    return field;
}

ImuSample MotionSimulator::noisyReading(Segment s, double timeS, const SensorNoise& noise) {
    ImuSample sample = exactReading(s, timeS);
    sample.gyrRadPerS = addNoise(sample.gyrRadPerS, noise.gyrNoiseRadPerS, m_rng) +
                        noise.gyrBiasRadPerS + m_params.gyrBiasRadPerS[index(s)];
    sample.accMPerS2 = addNoise(sample.accMPerS2, noise.accNoiseMPerS2, m_rng);
    sample.magMicroT = addNoise(sample.magMicroT, noise.magNoiseMicroT, m_rng);
    return sample;
}

std::array<Eigen::Quaterniond, kSegmentCount> randomMountings(std::uint64_t seed,
                                                              double maxAngleRad) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(0.0, maxAngleRad);
    std::array<Eigen::Quaterniond, kSegmentCount> out;
    for (Eigen::Quaterniond& q : out) {
        Eigen::Vector3d axis(normal(rng), normal(rng), normal(rng));
        if (axis.norm() < 1e-9) {
            axis = Eigen::Vector3d::UnitX();
        }
        q = Eigen::Quaterniond(Eigen::AngleAxisd(uniform(rng), axis.normalized()));
    }
    return out;
}

SimulatedRecording simulateRecording(const SimulatedRecordingParams& params) {
    SimulatorParams simParams = params.simulator;
    std::vector<Segment> segments = params.segments;
    if (segments.empty()) {
        for (const SegmentInfo& info : segmentTable()) {
            if (info.segment != Segment::Neck) {
                segments.push_back(info.segment);
            }
        }
    }
    // Each node's own bias, drawn from a generator of its own so that the noise sequence does not
    // depend on it.
    std::mt19937_64 biasRng(simParams.seed ^ 0x5eedb1a5ULL);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (Segment s : segments) {
        Eigen::Vector3d direction(normal(biasRng), normal(biasRng), normal(biasRng));
        direction = direction.norm() > 1e-9 ? direction.normalized() : Eigen::Vector3d::UnitX();
        const double magnitude = params.maxGyroBiasRadPerS * uniform(biasRng);
        if (params.noise) {
            simParams.gyrBiasRadPerS[index(s)] += magnitude * direction;
        }
    }
    MotionSimulator sim(simParams);
    const SensorNoise noise =
        params.noise ? SensorNoise::mpu9150(params.sampleRateHz) : SensorNoise{};

    SimulatedRecording out;
    out.exerciseStartS = simParams.calibration.exerciseStartS();
    RawRecording& raw = out.raw;
    raw.sampleRateHz = params.sampleRateHz;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        raw.nodes.push_back({static_cast<NodeId>(i + 1), segments[i]});
    }
    raw.phases = simParams.calibration.phases();
    raw.mountingIdentity = params.declareIdentityMounting;
    raw.otherHeaderLines.push_back("# simulated " + std::string(exerciseName(simParams.exercise)) +
                                   " seed " + std::to_string(simParams.seed));

    const auto frames =
        static_cast<std::size_t>(std::floor(
            (out.exerciseStartS + params.exerciseDurationS) * params.sampleRateHz + 1e-9)) +
        1;
    raw.samples.reserve(frames * segments.size());
    out.truthTimesS.reserve(frames);
    out.truthRad.reserve(frames);
    for (std::size_t k = 0; k < frames; ++k) {
        const double timeS = static_cast<double>(k) / params.sampleRateHz;
        for (std::size_t i = 0; i < segments.size(); ++i) {
            NodeSample row;
            row.nodeId = raw.nodes[i].id;
            row.sample = params.noise ? sim.noisyReading(segments[i], timeS, noise)
                                      : sim.exactReading(segments[i], timeS);
            raw.samples.push_back(row);
        }
        out.truthTimesS.push_back(timeS);
        out.truthRad.push_back(clinicalAngles(sim.poseAt(timeS)));
    }
    return out;
}

void writeTruthCsv(std::ostream& out, const SimulatedRecording& recording) {
    std::array<char, 64> buffer{};
    std::snprintf(buffer.data(), buffer.size(), "# exercise_start %.6g\n",
                  recording.exerciseStartS);
    out << buffer.data() << "time_s";
    for (const AngleChannelInfo& info : angleChannelTable()) {
        out << ',' << info.name;
    }
    out << '\n';
    for (std::size_t k = 0; k < recording.truthTimesS.size(); ++k) {
        std::snprintf(buffer.data(), buffer.size(), "%.4f", recording.truthTimesS[k]);
        out << buffer.data();
        for (double angleRad : recording.truthRad[k]) {
            std::snprintf(buffer.data(), buffer.size(), ",%.4f", radToDeg(angleRad));
            out << buffer.data();
        }
        out << '\n';
    }
}

} // namespace rehab::motion
