// Accelerometer offset and scale from static poses.
#include "rehab/motion/acc_calibration.h"

#include "rehab/motion/ellipsoid_fit.h"
#include "text_fields.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace rehab::motion {
namespace {

struct PoseAccumulator {
    double startTimeS = 0.0;
    int count = 0;
    Eigen::Vector3d accSum = Eigen::Vector3d::Zero();
    Eigen::Vector3d gyrSum = Eigen::Vector3d::Zero();
};

// The number of orientations at least minSeparationRad apart (greedy clustering in time order).
int distinctOrientations(std::span<const StaticPose> poses, double minSeparationRad) {
    const double maxCos = std::cos(minSeparationRad);
    std::vector<Eigen::Vector3d> seen;
    for (const StaticPose& pose : poses) {
        const Eigen::Vector3d d = pose.accMeanMPerS2.normalized();
        const bool isNew = std::none_of(
            seen.begin(), seen.end(), [&](const Eigen::Vector3d& s) { return s.dot(d) >= maxCos; });
        if (isNew) {
            seen.push_back(d);
        }
    }
    return static_cast<int>(seen.size());
}

} // namespace

std::vector<StaticPose> detectStaticPoses(std::span<const ImuSample> samples,
                                          const StaticPoseParams& params) {
    RestDetectorParams restParams = params.rest;
    // An uncalibrated accelerometer may read gravity several percent off.
    restParams.maxAccNormErrorMPerS2 =
        std::max(restParams.maxAccNormErrorMPerS2, 0.25 * kStandardGravityMPerS2);
    RestDetector rest(restParams);
    const double dtS = 1.0 / std::max(restParams.sampleRateHz, 1e-9);

    std::vector<StaticPose> poses;
    PoseAccumulator current;
    auto close = [&] {
        if (current.count > 0 && current.count * dtS >= params.minPoseS) {
            StaticPose pose;
            pose.startTimeS = current.startTimeS;
            pose.sampleCount = current.count;
            pose.durationS = current.count * dtS;
            pose.accMeanMPerS2 = current.accSum / current.count;
            pose.gyrMeanRadPerS = current.gyrSum / current.count;
            poses.push_back(pose);
        }
        current = PoseAccumulator{};
    };
    for (const ImuSample& s : samples) {
        if (rest.update(s.gyrRadPerS, s.accMPerS2)) {
            if (current.count == 0) {
                current.startTimeS = s.timeS;
            }
            ++current.count;
            current.accSum += s.accMPerS2;
            current.gyrSum += s.gyrRadPerS;
        } else {
            close();
        }
    }
    close();
    return poses;
}

Result<AccCalibration> fitAccCalibration(std::span<const StaticPose> poses,
                                         const AccFitParams& params) {
    const int count = distinctOrientations(poses, params.minSeparationRad);
    if (count < params.minPoses) {
        return fail("Accelerometer calibration refused: only " + std::to_string(count) +
                    " distinct still poses were found (at least " +
                    std::to_string(params.minPoses) +
                    " are needed). Hold the sensor still for two seconds with each of its "
                    "axes pointing up and then down.");
    }
    std::vector<Eigen::Vector3d> means;
    means.reserve(poses.size());
    for (const StaticPose& p : poses) {
        means.push_back(p.accMeanMPerS2);
    }
    // The full model when there are poses to spare, the axis-aligned one otherwise or when the
    // full one is not determined by these poses.
    Result<EllipsoidFit> fit = fail("no fit");
    if (count >= params.fullModelMinPoses) {
        fit = fitEllipsoid(means, EllipsoidModel::General);
        if (fit && (!fit->positiveDefinite || !(fit->conditionNumber < 1e4))) {
            fit = fail("the full model is not determined");
        }
    }
    if (!fit) {
        fit = fitEllipsoid(means, EllipsoidModel::AxisAligned);
    }
    if (!fit || !fit->positiveDefinite) {
        return fail("Accelerometer calibration refused: the still poses do not point the axes in "
                    "enough directions. Hold the sensor still with each of its axes pointing up "
                    "and then down.");
    }
    AccCalibration acc;
    acc.offsetMPerS2 = fit->centre;
    acc.scale = sphereCorrection(*fit, params.gravityMPerS2);
    acc.staticPoseCount = count;
    double sumSq = 0.0;
    for (const Eigen::Vector3d& m : means) {
        const double e = (acc.scale * (m - acc.offsetMPerS2)).norm() - params.gravityMPerS2;
        sumSq += e * e;
    }
    acc.residualMPerS2 = std::sqrt(sumSq / static_cast<double>(means.size()));

    const Eigen::Vector3d scaleEig =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(acc.scale).eigenvalues();
    if (acc.offsetMPerS2.norm() > params.maxOffsetMPerS2 ||
        scaleEig.minCoeff() < 1.0 - params.maxScaleError ||
        scaleEig.maxCoeff() > 1.0 + params.maxScaleError) {
        return fail("Accelerometer calibration refused: the fitted offset (" +
                    text::fixed(acc.offsetMPerS2.norm(), 2) + " m/s^2) or scale (" +
                    text::fixed(scaleEig.minCoeff(), 3) + " to " +
                    text::fixed(scaleEig.maxCoeff(), 3) +
                    ") is beyond what a working accelerometer shows; the sensor probably moved "
                    "during a pose. Hold it still against a firm surface in each pose.");
    }
    acc.fitted = true;
    return acc;
}

Result<AccCalibration> calibrateAccFromCapture(std::span<const ImuSample> samples,
                                               const StaticPoseParams& poseParams,
                                               const AccFitParams& fitParams) {
    const std::vector<StaticPose> poses = detectStaticPoses(samples, poseParams);
    return fitAccCalibration(poses, fitParams);
}

} // namespace rehab::motion
