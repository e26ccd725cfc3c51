// A motion simulator: the ground-truth pose of a moving person and the readings that inertial
// sensors strapped to the segments would give (gravity, the earth's field, angular velocity, linear
// acceleration of the sensor site, sensor noise and gyro bias). It drives the simulated sensor suit
// and the ground-truth tests.
#pragma once

#include "rehab/motion/body_model.h"
#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/exercise.h"
#include "rehab/motion/imu_sample.h"
#include "rehab/motion/pose.h"
#include "rehab/motion/raw_recording.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <random>
#include <span>
#include <string_view>
#include <vector>

namespace rehab::motion {

/// The exercise named `name` as exerciseName() writes it ("elbow_flexion", "squat", ...).
std::optional<Exercise> exerciseFromName(std::string_view name);
/// Every exercise, in enum order.
std::span<const Exercise> allExercises();

std::string_view exerciseName(Exercise e);

/// The exercise is back in the neutral pose at every multiple of this time from its start (the
/// end of each repetition; of each 20 s block of the circuit); empty for walking and turning,
/// which never rest.
std::optional<double> exerciseRestPeriodS(Exercise e);

struct SensorNoise {
    double gyrNoiseRadPerS = 0.0; ///< white noise standard deviation per sample
    double accNoiseMPerS2 = 0.0;
    double magNoiseMicroT = 0.0;
    Eigen::Vector3d gyrBiasRadPerS = Eigen::Vector3d::Zero();

    /// Noise of an MPU-9150-class node sampled at rateHz (the paper's sensor, §3.1): gyro
    /// 0.005 deg/s/sqrt(Hz), accelerometer 400 ug/sqrt(Hz), magnetometer 0.3 uT rms.
    static SensorNoise mpu9150(double rateHz);
};

/// The calibration movements of issue 5 performed before the exercise: a static N-pose, then one
/// functional movement per listed segment (the segment flexes about its z axis and back, twice,
/// starting in the direction of flexion of its proximal joint), optionally a short straight walk
/// from rest to rest (issue 17's walk calibration), then the exercise. The phases it produces are
/// those a raw recording's header marks.
struct CalibrationScript {
    bool enabled = false;
    double nposeStartS = 0.5;
    double nposeEndS = 3.5;
    /// Supported: pelvis, thorax, neck, head, upper arms, forearms, thighs, shanks, feet.
    std::vector<Segment> functionalSegments;
    double functionalStartS = 4.0;
    double functionalPhaseS = 4.0;
    double functionalAmplitudeRad = 0.7; ///< 40 deg
    /// A short straight walk after the functional phases (none when walkDistanceM is 0): from
    /// standing at walkStartS the subject walks walkDistanceM straight ahead, speeding up and
    /// slowing down smoothly (kWalkRampS each, 1 m/s between), and stands still again there.
    double walkStartS = 0.0;
    double walkDistanceM = 0.0;
    static constexpr double kWalkRampS = 1.0;
    /// Still time between the last phase and the exercise.
    double restBeforeExerciseS = 1.0;

    /// How long the walk takes (0 without one).
    double walkDurationS() const;

    /// Where the exercise's own time 0 lies (0 when disabled).
    double exerciseStartS() const;
    /// The N-pose, functional and walk phases as a raw recording's header marks them.
    std::vector<RawPhase> phases() const;
};

/// A magnetic disturbance at one node (a steel object near the sensor): the field it reads is
/// offset by `offsetWorldMicroT` (world frame) between startS and endS, ramped in and out over
/// rampS.
struct MagneticDisturbance {
    Segment segment = Segment::ForearmR;
    double startS = 0.0;
    double endS = 0.0;
    double rampS = 0.5;
    Eigen::Vector3d offsetWorldMicroT{15.0, -10.0, 20.0};
};

struct SimulatorParams {
    Exercise exercise = Exercise::Circuit;
    double heightM = 1.75;
    double headingRad =
        0.0; ///< direction the subject faces: 0 = north, positive towards west (CCW)
    Eigen::Vector3d earthFieldMicroT{0.0, 21.0, -42.0}; ///< ENU; dip about 63 deg (central Europe)
    double gravityMPerS2 = 9.81;
    /// Sensor-to-segment mounting of each segment's node, q_SegmentFromSensor (identity = aligned).
    std::array<Eigen::Quaterniond, kSegmentCount> qSegmentFromSensor;
    std::uint64_t seed = 1;
    /// Calibration movements before the exercise (off: the exercise starts at t = 0).
    CalibrationScript calibration;
    std::vector<MagneticDisturbance> magneticDisturbances;
    /// How far the simulated patient moves: the share of every exercise's full amplitude they
    /// reach, 1 = all of it (the elbow to 120 deg), 0.6 = a patient with a limited range of motion
    /// (the elbow to 72 deg). 0 < reach <= 1; the calibration movements are not affected.
    double reach = 1.0;
    /// Each segment's node's own gyroscope bias, added to SensorNoise::gyrBiasRadPerS.
    std::array<Eigen::Vector3d, kSegmentCount> gyrBiasRadPerS;
    /// A movement given by the caller instead of `exercise`: every joint's q_ParentFromChild at the
    /// exercise's time t (smooth in t, the neutral pose at t = 0), the pelvis still. A test builds
    /// it from an anatomical definition, independent of the angle code, and keeps its own truth.
    std::function<std::array<Eigen::Quaterniond, kJointCount>(double exerciseTimeS)> jointMotion;

    SimulatorParams();
};

class MotionSimulator {
public:
    explicit MotionSimulator(SimulatorParams params);

    const SimulatorParams& params() const { return m_params; }
    const BodyModel& body() const { return m_body; }

    /// The true pose at time t (deterministic, smooth in t).
    Pose poseAt(double timeS) const;
    /// World position of the sensor site of a segment at time t.
    Eigen::Vector3d sensorPositionM(Segment s, double timeS) const;
    /// The exact (noise-free) reading of the node on segment s at time t.
    ImuSample exactReading(Segment s, double timeS) const;
    /// A reading with noise and bias added; advances the simulator's random generator.
    ImuSample noisyReading(Segment s, double timeS, const SensorNoise& noise);

    /// The world field the node on segment s sees at time t (earth field plus disturbances).
    Eigen::Vector3d fieldWorldMicroT(Segment s, double timeS) const;

private:
    SimulatorParams m_params;
    BodyModel m_body;
    std::mt19937_64 m_rng;
};

/// Random mounting rotations: each segment's q_SegmentFromSensor about a random axis by an angle
/// uniform in [0, maxAngleRad].
std::array<Eigen::Quaterniond, kSegmentCount> randomMountings(std::uint64_t seed,
                                                              double maxAngleRad);

/// A raw recording made by the simulator, with its ground truth.
struct SimulatedRecordingParams {
    SimulatorParams simulator;
    /// The segments carrying a node (ids 1, 2, ... in this order); empty = the 15 of a full suit
    /// (every segment but the neck).
    std::vector<Segment> segments;
    double sampleRateHz = 100.0;
    /// Length of the exercise after the calibration movements.
    double exerciseDurationS = 60.0;
    bool noise = true;
    /// Each node's gyroscope bias: a random direction, a magnitude uniform up to this.
    double maxGyroBiasRadPerS = 0.0175; ///< 1 deg/s
    /// Write `# mounting identity` (the mountings must then be the identity).
    bool declareIdentityMounting = false;
};

struct SimulatedRecording {
    RawRecording raw;
    double exerciseStartS = 0.0;
    /// The true clinical angles at every sample time, radians.
    std::vector<double> truthTimesS;
    std::vector<AngleValues> truthRad;
};

SimulatedRecording simulateRecording(const SimulatedRecordingParams& params);

/// The truth CSV beside a simulated raw recording: `# exercise_start <s>`, then `time_s` and every
/// clinical angle in degrees (4 decimals).
void writeTruthCsv(std::ostream& out, const SimulatedRecording& recording);

} // namespace rehab::motion
