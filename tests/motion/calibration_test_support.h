// Simulated captures for the sensor-calibration tests: a node resting, tumbling through all
// directions, turning in one plane, or held in a series of still poses, read by a sensor with known
// gyroscope bias, accelerometer offset and scale, magnetometer hard and soft iron, and MPU-9150
// noise (gyroscope 0.005 deg/s/sqrt(Hz), accelerometer 400 ug/sqrt(Hz), magnetometer 0.3 uT rms).
#pragma once

#include "motion_test_support.h"
#include "rehab/motion/imu_sample.h"
#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/units.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

namespace rehab::motion::test {

/// The sensor's errors: raw = accGain * true + accOffset, raw mag = magSoft * true + magHard.
struct SensorErrors {
    Eigen::Vector3d gyrBiasRadPerS = Eigen::Vector3d::Zero();
    Eigen::Vector3d accOffsetMPerS2 = Eigen::Vector3d::Zero();
    Eigen::Matrix3d accGain = Eigen::Matrix3d::Identity();
    Eigen::Vector3d magHardIronMicroT = Eigen::Vector3d::Zero();
    Eigen::Matrix3d magSoftIron = Eigen::Matrix3d::Identity();
    Eigen::Vector3d earthFieldMicroT = kEarthFieldMicroT;
};

struct NoiseLevels {
    double gyrRadPerS = 0.0;
    double accMPerS2 = 0.0;
    double magMicroT = 0.0;

    static NoiseLevels mpu9150(double rateHz) {
        const double sqrtRate = std::sqrt(rateHz);
        return {degToRad(0.005) * sqrtRate, 400e-6 * kStandardGravityMPerS2 * sqrtRate, 0.3};
    }
};

class CaptureGenerator {
public:
    CaptureGenerator(double rateHz, SensorErrors errors, NoiseLevels noise, std::uint64_t seed)
        : m_rateHz(rateHz)
        , m_errors(errors)
        , m_noise(noise)
        , m_rng(seed) {}

    double rateHz() const { return m_rateHz; }
    const std::vector<ImuSample>& samples() const { return m_samples; }
    const Eigen::Quaterniond& qWorldFromSensor() const { return m_q; }
    void setOrientation(const Eigen::Quaterniond& q) { m_q = q.normalized(); }

    /// The node lies still for durationS.
    void rest(double durationS) {
        const int n = count(durationS);
        for (int i = 0; i < n; ++i) {
            emit(Eigen::Vector3d::Zero());
        }
    }

    /// The node turns at the body rate omega(t) (sensor frame), given as a function of time.
    template <typename Rate>
    void turn(double durationS, Rate omegaOfTime) {
        const int n = count(durationS);
        const double dt = 1.0 / m_rateHz;
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d w = omegaOfTime(static_cast<double>(i) * dt);
            m_q = integrateGyro(m_q, w, dt).normalized();
            emit(w);
        }
    }

    /// A tumble through all directions: three incommensurate sinusoidal rates about the sensor
    /// axes, about 1 rad/s each.
    void tumble(double durationS) {
        turn(durationS, [](double t) {
            return Eigen::Vector3d(0.6 + 1.1 * std::sin(0.31 * t), 0.9 * std::sin(0.47 * t + 1.0),
                                   1.3 * std::sin(0.23 * t + 2.0));
        });
    }

    /// A turn at constant rate about one sensor axis (a capture in one plane).
    void spinAbout(const Eigen::Vector3d& axis, double rateRadPerS, double durationS) {
        turn(durationS, [&](double) { return Eigen::Vector3d(axis.normalized() * rateRadPerS); });
    }

    /// Moves to orientation `target` at constant rate in durationS, then rests restS.
    void poseAt(const Eigen::Quaterniond& target, double durationS, double restS) {
        const Eigen::Vector3d rotVec =
            rotationVectorFromQuaternion(m_q.conjugate() * target.normalized());
        turn(durationS, [&](double) { return Eigen::Vector3d(rotVec / durationS); });
        m_q = target.normalized();
        rest(restS);
    }

private:
    int count(double durationS) const {
        return static_cast<int>(std::lround(durationS * m_rateHz));
    }

    void emit(const Eigen::Vector3d& trueGyrRadPerS) {
        std::normal_distribution<double> normal(0.0, 1.0);
        auto noise3 = [&](double sigma) -> Eigen::Vector3d {
            return Eigen::Vector3d(normal(m_rng), normal(m_rng), normal(m_rng)) * sigma;
        };
        const Eigen::Vector3d trueAcc =
            m_q.conjugate() * Eigen::Vector3d(0.0, 0.0, kStandardGravityMPerS2);
        const Eigen::Vector3d trueMag = m_q.conjugate() * m_errors.earthFieldMicroT;
        ImuSample s;
        s.timeS = static_cast<double>(m_samples.size()) / m_rateHz;
        s.gyrRadPerS = trueGyrRadPerS + m_errors.gyrBiasRadPerS + noise3(m_noise.gyrRadPerS);
        s.accMPerS2 =
            m_errors.accGain * trueAcc + m_errors.accOffsetMPerS2 + noise3(m_noise.accMPerS2);
        s.magMicroT =
            m_errors.magSoftIron * trueMag + m_errors.magHardIronMicroT + noise3(m_noise.magMicroT);
        m_samples.push_back(s);
    }

    double m_rateHz;
    SensorErrors m_errors;
    NoiseLevels m_noise;
    std::mt19937_64 m_rng;
    Eigen::Quaterniond m_q = Eigen::Quaterniond::Identity();
    std::vector<ImuSample> m_samples;
};

inline std::vector<Eigen::Vector3d> magOf(const std::vector<ImuSample>& samples) {
    std::vector<Eigen::Vector3d> mag;
    mag.reserve(samples.size());
    for (const ImuSample& s : samples) {
        mag.push_back(s.magMicroT);
    }
    return mag;
}

/// A symmetric soft-iron distortion of a few percent with cross-axis terms, as magnetised steel
/// of a node's battery and circuit board gives.
inline Eigen::Matrix3d typicalSoftIron() {
    Eigen::Matrix3d m;
    m << 1.08, 0.04, -0.03, 0.04, 0.94, 0.05, -0.03, 0.05, 1.02;
    return m;
}

} // namespace rehab::motion::test
