// Accelerometer offset and scale from static poses (beyond the paper's Step 1): a node held still
// in several orientations reads gravity, so the pose means lie on an ellipsoid whose centre is the
// offset and whose shape is the scale error. Six poses (each axis up and down) fit an axis-aligned
// scale; twelve or more well-spread poses (more than the nine parameters, so that the fit is
// checked by its residual) fit a full symmetric scale matrix (cross-axis sensitivity).
// The poses are found in a capture by the same rest detector as the gyroscope bias.
#pragma once

#include "rehab/motion/gyro_bias_estimator.h"
#include "rehab/motion/imu_sample.h"
#include "rehab/motion/result.h"
#include "rehab/motion/sensor_calibration.h"
#include "rehab/motion/units.h"

#include <Eigen/Core>
#include <span>
#include <vector>

namespace rehab::motion {

/// One orientation the node was held still in.
struct StaticPose {
    double startTimeS = 0.0;
    double durationS = 0.0;
    int sampleCount = 0;
    Eigen::Vector3d accMeanMPerS2 = Eigen::Vector3d::Zero();
    Eigen::Vector3d gyrMeanRadPerS = Eigen::Vector3d::Zero();
};

struct StaticPoseParams {
    /// The rest detector; its accelerometer-norm check is widened internally, because an
    /// uncalibrated accelerometer may be off by several percent.
    RestDetectorParams rest;
    /// Rests shorter than this are not poses.
    double minPoseS = 1.0;
};

/// The static poses of a capture (every rest of at least minPoseS), in time order.

std::vector<StaticPose> detectStaticPoses(std::span<const ImuSample> samples,
                                          const StaticPoseParams& params);

struct AccFitParams {
    double gravityMPerS2 = kStandardGravityMPerS2;
    /// Poses whose gravity directions are closer than this count as one orientation for
    /// minPoses and fullModelMinPoses (every pose still enters the fit: each is a point on the
    /// ellipsoid).
    double minSeparationRad = degToRad(20.0);
    /// Fewer distinct orientations are refused; with fewer than fullModelMinPoses the scale is
    /// axis-aligned.
    int minPoses = 6;
    int fullModelMinPoses = 12;
    /// Offsets beyond this or scale factors outside [1 - maxScaleError, 1 + maxScaleError] are
    /// not a miscalibrated MEMS accelerometer (datasheets give about 0.15 m/s^2 and 3 %) but a
    /// capture that went wrong.
    double maxOffsetMPerS2 = 1.5;
    double maxScaleError = 0.15;
};

/// Fits offset and scale to the pose means: corrected = scale * (raw - offset) has norm g.
rehab::Result<AccCalibration> fitAccCalibration(std::span<const StaticPose> poses,
                                                const AccFitParams& params = {});

/// detectStaticPoses followed by fitAccCalibration.
rehab::Result<AccCalibration> calibrateAccFromCapture(std::span<const ImuSample> samples,
                                                      const StaticPoseParams& poseParams,
                                                      const AccFitParams& fitParams = {});

} // namespace rehab::motion
