// Reading trials of the BROAD orientation benchmark (Laidig et al., "BROAD - A Benchmark for Robust
// Inertial Orientation Estimation", Data 6(7):72, 2021) in the CSV(.gz) form of
// ../shared/datasets/broad. The benchmark's error metric is in rehab_motion_eval
// (broad_metric.h); calibration work uses the trials as real recordings.
#pragma once

#include "rehab/motion/imu_sample.h"
#include "rehab/motion/result.h"

#include <Eigen/Geometry>
#include <filesystem>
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

} // namespace rehab::motion
