// Reading trials of the BROAD orientation benchmark (Laidig et al., "BROAD - A Benchmark for Robust
// Inertial Orientation Estimation", Data 6(7):72, 2021) in the CSV(.gz) form of
// ../shared/datasets/broad, and the benchmark's error metric exactly as that folder's README
// defines it. The fusion code is measured with these; calibration work uses them as real
// recordings.
#pragma once

#include "rehab/motion/imu_sample.h"
#include "rehab/motion/result.h"

#include <Eigen/Geometry>
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace rehab::motion {

/// One trial: the IMU readings (SI units, IMU frame), the optical reference orientation and the
/// benchmark's movement flag, one entry per CSV row.
struct BroadTrial {
    std::string name; ///< the file name without .csv / .csv.gz
    double sampleRateHz = 0.0;
    std::vector<ImuSample> samples;
    /// q_EnuFromImu of the optical reference, normalised; all four coefficients NaN where the
    /// tracking was lost or the file has no reference columns.
    std::vector<Eigen::Quaterniond> qRefEnuFromImu;
    /// True for the samples of the evaluated movement phase.
    std::vector<bool> movement;
    /// False when the file has no gt_q* / movement columns (a plain recording in the same format).
    bool hasReference = false;
};

/// Reads a trial from `path`, gzip-compressed or plain (zlib reads both). The header names the
/// columns (any order): t, gyr_x..z, acc_x..z and mag_x..z are required; gt_qw..gt_qz and movement
/// are optional but come together. Errors name the file and the line.
Result<BroadTrial> readBroadTrial(const std::filesystem::path& path);

/// The trial files (*.csv, *.csv.gz) in `directory`, sorted by name; an error if there are none.
Result<std::vector<std::filesystem::path>> listBroadTrials(const std::filesystem::path& directory);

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
