// The gravity estimate of a filter's start when the limb may be moving (the pipeline starts a
// node's filter again after a dropout): the default filter's start in motion
// (vqf_orientation_filter.h, `startInMotion`) and the legacy filter's start use it.
//
// Gravity in the almost-inertial frame I is the accelerometer's mean there less the mean linear
// acceleration, which is the change of velocity over the window divided by its length. Weights
// w(t) = t (T - t) over the start so far [0, T] vanish at both ends, so what the movement leaves is
// -int(w' v) / int(w): for a limb swinging with a velocity amplitude A at an angular frequency
// omega it falls as 6 A / (omega T^2), where equal weights leave up to 2 A / T (walking, the right
// forearm 2.5 s after a restart: 1.3 deg of tilt instead of 5.9 deg; docs/reliability.md). A
// single change of velocity dv costs at most 1.5 dv / T (equal weights: dv / T). Each sample
// stands for the middle of its interval; four sums give the weights for any T without keeping the
// samples.
#pragma once

#include <Eigen/Core>

namespace rehab::motion {

struct StartGravityMean {
    double windowS = 0.0; ///< T: the time the start has covered
    Eigen::Vector3d sumT = Eigen::Vector3d::Zero();
    Eigen::Vector3d sumTT = Eigen::Vector3d::Zero();
    double weightT = 0.0;
    double weightTT = 0.0;
    Eigen::Vector3d mean = Eigen::Vector3d::UnitZ();

    /// Adds the accelerometer in frame I over the next dtS (> 0) and returns the share of the mean
    /// that sample has (1 for the first one).
    double add(const Eigen::Vector3d& accI, double dtS) {
        const double tMidS = windowS + 0.5 * dtS;
        windowS += dtS;
        sumT += (tMidS * dtS) * accI;
        sumTT += (tMidS * tMidS * dtS) * accI;
        weightT += tMidS * dtS;
        weightTT += tMidS * tMidS * dtS;
        const double norm = windowS * weightT - weightTT;
        if (!(norm > 0.0)) {
            mean = accI;
            return 0.0;
        }
        mean = (windowS * sumT - sumTT) / norm;
        return tMidS * (windowS - tMidS) * dtS / norm;
    }
};

} // namespace rehab::motion
