// The error metric of the BROAD orientation benchmark (Laidig et al., "BROAD - A Benchmark for
// Robust Inertial Orientation Estimation", Data 6(7):72, 2021), exactly as the README of
// ../shared/datasets/broad defines it: the three error angles of one estimate and their RMSE over
// a trial's movement phase.
#pragma once

#include "rehab/motion/broad_trial.h"
#include "rehab/motion/result.h"

#include <Eigen/Geometry>
#include <cstddef>
#include <span>

namespace rehab::motion {

/// The benchmark's three error angles of one estimate against one reference, in radians:
/// e = q_est * conj(q_ref); total = 2 acos|e_w|, heading = 2 atan|e_z / e_w|,
/// inclination = 2 acos sqrt(e_w^2 + e_z^2).
struct OrientationErrorRad {
    double totalRad = 0.0;
    double headingRad = 0.0;
    double inclinationRad = 0.0;
};
OrientationErrorRad broadOrientationError(const Eigen::Quaterniond& qEstEnuFromImu,
                                          const Eigen::Quaterniond& qRefEnuFromImu);

/// Per-trial RMSE of the three angles over the samples with movement and a finite reference, in
/// degrees (the benchmark's unit).
struct BroadErrorRmse {
    double totalDeg = 0.0;
    double headingDeg = 0.0;
    double inclinationDeg = 0.0;
    std::size_t sampleCount = 0; ///< samples that entered the RMSE
};

/// Evaluates one estimate per trial sample. An estimate with a non-finite coefficient counts as
/// the largest possible error (180 deg) rather than being skipped, so a filter cannot improve its
/// score by giving up. Fails if the sizes differ, the trial has no reference or no sample counts.
Result<BroadErrorRmse> evaluateBroadTrial(const BroadTrial& trial,
                                          std::span<const Eigen::Quaterniond> qEstEnuFromImu);

} // namespace rehab::motion
