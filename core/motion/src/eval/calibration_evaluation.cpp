// The calibration measured on a BROAD trial.
#include "rehab/motion/calibration_evaluation.h"

#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/units.h"

#include <cmath>
#include <vector>

namespace rehab::motion {
namespace {

struct Drift {
    double rmsDeg = 0.0;
    double endDeg = 0.0;
    int count = 0;
};

Drift gyroDrift(const BroadTrial& trial, std::size_t start, std::size_t end,
                const Eigen::Vector3d& biasRadPerS) {
    const double dtS = 1.0 / trial.sampleRateHz;
    Eigen::Quaterniond q = trial.qRefEnuFromImu[start];
    Drift d;
    double sumSq = 0.0;
    for (std::size_t i = start; i + 1 < end; ++i) {
        const Eigen::Vector3d w = trial.samples[i].gyrRadPerS - biasRadPerS;
        if (w.allFinite()) {
            q = integrateGyro(q, w, dtS).normalized();
        }
        const Eigen::Quaterniond& ref = trial.qRefEnuFromImu[i + 1];
        if (ref.coeffs().allFinite()) {
            const double e = radToDeg(angleBetweenRad(q, ref));
            sumSq += e * e;
            d.endDeg = e;
            ++d.count;
        }
    }
    d.rmsDeg = d.count > 0 ? std::sqrt(sumSq / d.count) : 0.0;
    return d;
}

} // namespace

Result<TrialCalibrationFigures> evaluateCalibrationOnTrial(const BroadTrial& trial,
                                                           const CalibrationEvaluationParams& p) {
    if (!trial.hasReference || trial.samples.empty() || !(trial.sampleRateHz > 0.0)) {
        return fail("trial '" + trial.name + "' has no reference orientation");
    }
    TrialCalibrationFigures f;
    f.trialName = trial.name;
    const std::size_t n = trial.samples.size();

    // Magnetometer: fit on the first minute, judge over the whole trial.
    const double t0 = trial.samples.front().timeS;
    std::vector<Eigen::Vector3d> capture;
    std::vector<Eigen::Vector3d> all;
    all.reserve(n);
    for (const ImuSample& s : trial.samples) {
        if (!s.magMicroT.allFinite()) {
            continue;
        }
        all.push_back(s.magMicroT);
        if (s.timeS - t0 < p.magCaptureS) {
            capture.push_back(s.magMicroT);
        }
    }
    f.magCaptureSampleCount = static_cast<int>(capture.size());
    f.magTrialRawSpreadPercent = normSpreadPercent(all);
    MagCalibrationCollector collector(p.mag, capture.size());
    for (const Eigen::Vector3d& m : capture) {
        collector.add(m);
    }
    if (const auto candidate = fitMagEllipsoid(collector.samples(), p.mag)) {
        f.magFit = *candidate;
        f.magTrialFitSpreadPercent = correctedNormSpreadPercent(all, *candidate);
    }
    const auto accepted = collector.fit();
    if (accepted) {
        f.magAccepted = true;
        f.magTrialAcceptedSpreadPercent = correctedNormSpreadPercent(all, *accepted);
    } else {
        f.magRefusal = accepted.error().message;
    }

    // Gyroscope: bias from the rest before the movement, drift over the first seconds of it.
    std::size_t firstMove = n;
    for (std::size_t i = 0; i < n; ++i) {
        if (trial.movement[i] && trial.qRefEnuFromImu[i].coeffs().allFinite()) {
            firstMove = i;
            break;
        }
    }
    if (firstMove == n || firstMove == 0) {
        return fail("trial '" + trial.name + "' has no rest followed by movement with reference");
    }
    f.restBeforeMovementS = trial.samples[firstMove].timeS - t0;
    GyroBiasEstimatorParams biasParams = p.gyroBias;
    biasParams.rest.sampleRateHz = trial.sampleRateHz;
    biasParams.trackingTimeConstantS = 0.0; // one rest, every sample alike
    f.gyroBias = estimateGyroBias(std::span(trial.samples).first(firstMove), biasParams);
    const std::size_t windowEnd = std::min(
        n, firstMove + static_cast<std::size_t>(std::lround(p.driftWindowS * trial.sampleRateHz)));
    const Drift raw = gyroDrift(trial, firstMove, windowEnd, Eigen::Vector3d::Zero());
    const Drift corrected = gyroDrift(trial, firstMove, windowEnd, f.gyroBias.biasRadPerS);
    f.driftRawRmsDeg = raw.rmsDeg;
    f.driftRawEndDeg = raw.endDeg;
    f.driftCorrectedRmsDeg = corrected.rmsDeg;
    f.driftCorrectedEndDeg = corrected.endDeg;
    f.driftSampleCount = raw.count;
    for (std::size_t i = firstMove; i < windowEnd; ++i) {
        if (trial.samples[i].gyrRadPerS.allFinite()) {
            f.driftWindowTurnedDeg +=
                radToDeg(trial.samples[i].gyrRadPerS.norm()) / trial.sampleRateHz;
        }
    }
    return f;
}

} // namespace rehab::motion
