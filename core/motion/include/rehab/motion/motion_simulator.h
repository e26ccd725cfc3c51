// A motion simulator: the ground-truth pose of a moving person and the readings that inertial
// sensors strapped to the segments would give (gravity, the earth's field, angular velocity, linear
// acceleration of the sensor site, sensor noise and gyro bias). It drives the simulated sensor suit and
// the ground-truth tests.
#pragma once

#include "rehab/motion/body_model.h"
#include "rehab/motion/imu_sample.h"
#include "rehab/motion/pose.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <random>
#include <string_view>

namespace rehab::motion {

enum class Exercise : std::uint8_t {
    ElbowFlexion,       ///< both elbows flex and extend, 0-120 deg, period 4 s
    ShoulderAbduction,  ///< both arms abduct to 90 deg and back, period 5 s
    KneeFlexion,        ///< standing knee flexion (shank swings back), 0-90 deg, alternating sides
    Walking,            ///< walking-like gait at about 1 m/s: hip, knee, ankle and arm swing
    Circuit,            ///< the four above in turn, 20 s each, repeated: the demo of the workstation
};

std::string_view exerciseName(Exercise e);

struct SensorNoise {
    double gyrNoiseRadPerS = 0.0;     ///< white noise standard deviation per sample
    double accNoiseMPerS2 = 0.0;
    double magNoiseMicroT = 0.0;
    Eigen::Vector3d gyrBiasRadPerS = Eigen::Vector3d::Zero();

    /// Noise of an MPU-9150-class node sampled at rateHz (the paper's sensor, §3.1): gyro
    /// 0.005 deg/s/sqrt(Hz), accelerometer 400 ug/sqrt(Hz), magnetometer 0.3 uT rms.
    static SensorNoise mpu9150(double rateHz);
};

struct SimulatorParams {
    Exercise exercise = Exercise::Circuit;
    double heightM = 1.75;
    double headingRad = 0.0;  ///< direction the subject faces: 0 = north, positive towards west (CCW)
    Eigen::Vector3d earthFieldMicroT{0.0, 21.0, -42.0};  ///< ENU; dip about 63 deg (central Europe)
    double gravityMPerS2 = 9.81;
    /// Sensor-to-segment mounting of each segment's node, q_SegmentFromSensor (identity = aligned).
    std::array<Eigen::Quaterniond, kSegmentCount> qSegmentFromSensor;
    std::uint64_t seed = 1;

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

private:
    SimulatorParams m_params;
    BodyModel m_body;
    std::mt19937_64 m_rng;
};

} // namespace rehab::motion
