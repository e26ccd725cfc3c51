// The calibration of one sensor node (§3.2 Step 1 of the paper): gyroscope zero offset,
// accelerometer offset and scale, magnetometer hard- and soft-iron correction, with the quality
// figures that say how far each part can be trusted. A value type: stored with the node, exported
// with a recording, and applied to raw samples by applyCalibration().
#pragma once

#include "rehab/motion/imu_sample.h"

#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace rehab::motion {

/// Gyroscope zero offset: corrected = raw - biasRadPerS.
struct GyroBiasCalibration {
    bool estimated = false;
    Eigen::Vector3d biasRadPerS = Eigen::Vector3d::Zero();
    /// How long the node rested for the estimate, seconds.
    double restDurationS = 0.0;
    /// Standard deviation of the rest samples about the estimate, per axis, rad/s.
    Eigen::Vector3d residualStdRadPerS = Eigen::Vector3d::Zero();
};

/// Accelerometer offset and scale from static poses: corrected = scale * (raw - offsetMPerS2).
struct AccCalibration {
    bool fitted = false;
    Eigen::Vector3d offsetMPerS2 = Eigen::Vector3d::Zero();
    Eigen::Matrix3d scale = Eigen::Matrix3d::Identity();
    /// Distinct orientations (at least 20 deg apart) among the still poses of the fit.
    int staticPoseCount = 0;
    /// RMS of |corrected| - g over the poses, m/s^2.
    double residualMPerS2 = 0.0;
};

/// Magnetometer hard and soft iron: corrected = softIron * (raw - hardIronMicroT), so that
/// corrected readings lie on a sphere of radius fieldStrengthMicroT.
struct MagCalibration {
    bool fitted = false;
    Eigen::Vector3d hardIronMicroT = Eigen::Vector3d::Zero();
    Eigen::Matrix3d softIron = Eigen::Matrix3d::Identity();
    double fieldStrengthMicroT = 0.0;
    /// Spread of |corrected| over the capture: standard deviation over mean, percent.
    double residualPercent = 0.0;
    /// The same spread of the uncorrected readings of the capture, percent (what the fit improved).
    double rawResidualPercent = 0.0;
    /// Share of directions seen during the capture, 0..1.
    double coverageFraction = 0.0;
    /// Condition number of the least-squares fit.
    double conditionNumber = 0.0;
    int sampleCount = 0;
};

/// Everything known about one node's calibration.
struct SensorCalibration {
    /// The node's identity as the acquisition layer names it (e.g. a Bluetooth address, or
    /// "sim-<id>" for a simulated node).
    std::string nodeKey;
    /// When the calibration was made, milliseconds since 1970-01-01 UTC.
    std::int64_t calibratedAtUnixMs = 0;
    GyroBiasCalibration gyro;
    AccCalibration acc;
    MagCalibration mag;
};

/// The calibrated sample: every part that is estimated/fitted is applied, the others pass through.
ImuSample applyCalibration(const SensorCalibration& calibration, const ImuSample& raw);

} // namespace rehab::motion
