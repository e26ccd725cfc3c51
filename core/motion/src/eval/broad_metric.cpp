// The BROAD benchmark's error metric (broad_metric.h).
#include "rehab/motion/broad_metric.h"

#include "rehab/motion/units.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace rehab::motion {
namespace {

double rmsOf(double sumSq, std::size_t n) {
    return n > 0 ? std::sqrt(sumSq / static_cast<double>(n)) : 0.0;
}

} // namespace

OrientationErrorRad broadOrientationError(const Eigen::Quaterniond& qEstEnuFromImu,
                                          const Eigen::Quaterniond& qRefEnuFromImu) {
    const Eigen::Quaterniond e =
        qEstEnuFromImu.normalized() * qRefEnuFromImu.normalized().conjugate();
    const double absW = std::abs(e.w());
    const double absZ = std::abs(e.z());
    OrientationErrorRad out;
    out.totalRad = 2.0 * std::acos(std::min(1.0, absW));
    // atan2 is atan(|z / w|) where w != 0 and stays defined at w = 0.
    out.headingRad = 2.0 * std::atan2(absZ, absW);
    out.inclinationRad = 2.0 * std::acos(std::min(1.0, std::sqrt(e.w() * e.w() + e.z() * e.z())));
    return out;
}

Result<BroadErrorRmse> evaluateBroadTrial(const BroadTrial& trial,
                                          std::span<const Eigen::Quaterniond> qEstEnuFromImu) {
    if (!trial.hasReference) {
        return fail("Trial '" + trial.name + "' has no reference orientation to compare with.");
    }
    if (qEstEnuFromImu.size() != trial.samples.size() ||
        trial.qRefEnuFromImu.size() != trial.samples.size() ||
        trial.movement.size() != trial.samples.size()) {
        return fail("Trial '" + trial.name + "': " + std::to_string(qEstEnuFromImu.size()) +
                    " estimates for " + std::to_string(trial.samples.size()) + " samples.");
    }
    double sumTotal = 0.0;
    double sumHeading = 0.0;
    double sumInclination = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < trial.samples.size(); ++i) {
        if (!trial.movement[i] || !trial.qRefEnuFromImu[i].coeffs().allFinite()) {
            continue;
        }
        OrientationErrorRad e;
        if (qEstEnuFromImu[i].coeffs().allFinite() && qEstEnuFromImu[i].norm() > 0.0) {
            e = broadOrientationError(qEstEnuFromImu[i], trial.qRefEnuFromImu[i]);
        } else {
            e = {kPi, kPi, kPi};
        }
        sumTotal += e.totalRad * e.totalRad;
        sumHeading += e.headingRad * e.headingRad;
        sumInclination += e.inclinationRad * e.inclinationRad;
        ++n;
    }
    if (n == 0) {
        return fail("Trial '" + trial.name +
                    "' has no sample with movement = 1 and a finite reference.");
    }
    BroadErrorRmse out;
    out.totalDeg = radToDeg(rmsOf(sumTotal, n));
    out.headingDeg = radToDeg(rmsOf(sumHeading, n));
    out.inclinationDeg = radToDeg(rmsOf(sumInclination, n));
    out.sampleCount = n;
    return out;
}

} // namespace rehab::motion
