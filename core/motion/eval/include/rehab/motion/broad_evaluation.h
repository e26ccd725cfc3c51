// Running an orientation filter over BROAD trials and scoring it with the benchmark's metric
// (broad_trial.h), nine-axis and six-axis; and writing an orientation track as CSV. The CLI's
// `orientation` and `eval-broad` commands are thin wrappers over these.
#pragma once

#include "rehab/motion/broad_metric.h"
#include "rehab/motion/broad_trial.h"
#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/result.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace rehab::motion {

/// The estimate of `kind` for every sample of `trial` (NaN before the filter has initialised).
std::vector<Eigen::Quaterniond> estimateBroadTrial(const BroadTrial& trial, FilterKind kind,
                                                   bool useMagnetometer);

struct BroadTrialScore {
    std::string name;
    bool disturbed = false;  ///< one of the disturbed trials (tapping, vibration, magnets)
    BroadErrorRmse nineAxis; ///< total, heading and inclination of the nine-axis estimate
    BroadErrorRmse sixAxis;  ///< the six-axis estimate; only its inclination is meaningful
};

/// Runs `kind` nine-axis and six-axis over the trial and scores both.
Result<BroadTrialScore> scoreBroadTrial(const BroadTrial& trial, FilterKind kind);

/// The same with filters made by `makeFilter(useMagnetometer)` (for non-default parameters).
using FilterMaker = std::function<std::unique_ptr<OrientationFilter>(bool useMagnetometer)>;
Result<BroadTrialScore> scoreBroadTrial(const BroadTrial& trial, const FilterMaker& makeFilter);

/// True for BROAD's disturbed trials, whose names contain "_disturbed_" ("undisturbed" does not).
bool isDisturbedBroadTrial(const std::string& name);

/// Means of the per-trial RMSEs (the benchmark's data-set figure) over a group of trials.
struct BroadMeans {
    std::size_t trialCount = 0;
    double nineAxisTotalDeg = 0.0;
    double nineAxisHeadingDeg = 0.0;
    double nineAxisInclinationDeg = 0.0;
    double sixAxisInclinationDeg = 0.0;
    double worstNineAxisTotalDeg = 0.0;
};
BroadMeans broadMeans(std::span<const BroadTrialScore> scores);

/// BROAD's motion groups, from the trial names: "slow rotation", "fast rotation", "slow
/// translation", "fast translation", "combined", "tapping", "vibration", "stationary magnet",
/// "attached magnet" (a trial "with breaks" belongs to its motion's group); an unknown name is its
/// own group.
std::string broadMotionGroup(const std::string& trialName);

/// A parameter set to choose from, with a label for the tables.
struct BroadCandidate {
    std::string label;
    FilterMaker makeFilter;
};

/// The candidates cross-validation chooses among for a filter kind: its defaults first, then its
/// correction time constants halved and doubled (the trade-offs a user tunes: inclination against
/// linear acceleration and drift, heading against magnetic disturbances and drift). Kinds without
/// such parameters have their defaults only.
std::vector<BroadCandidate> broadCandidates(FilterKind kind);

/// Leave-one-motion-group-out cross-validation of a choice among candidates. For each group, the
/// candidate with the lowest mean over the other groups' trials is chosen (separately for the
/// nine-axis total and for the six-axis inclination: the two modes are used apart) and its scores
/// on the held-out group's trials are kept. `scores[c][t]` is candidate c on trial t; every
/// candidate has the same trials in the same order.
struct BroadFold {
    std::string group;
    std::size_t nineAxisCandidate = 0;
    std::size_t sixAxisCandidate = 0;
    std::vector<std::size_t> trials; ///< indices of the held-out trials
};
struct BroadCrossValidation {
    std::vector<BroadFold> folds;         ///< in the order the groups first appear
    std::vector<BroadTrialScore> heldOut; ///< per trial: the chosen candidates' scores on it
};
BroadCrossValidation crossValidateBroad(const std::vector<std::vector<BroadTrialScore>>& scores);

/// Writes `t,qw,qx,qy,qz` (seconds, scalar-first unit quaternion q_EnuFromSensor), one row per
/// sample, to `path`.
Result<void> writeOrientationCsv(const std::filesystem::path& path,
                                 std::span<const ImuSample> samples,
                                 std::span<const Eigen::Quaterniond> qWorldFromSensor);

} // namespace rehab::motion
