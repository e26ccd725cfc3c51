// Rest detection and the weighted-average gyroscope bias.
#include "rehab/motion/gyro_bias_estimator.h"

#include <algorithm>
#include <cmath>

namespace rehab::motion {
namespace {

std::size_t windowLength(const RestDetectorParams& p) {
    const double n = std::round(std::max(p.windowS, 0.0) * std::max(p.sampleRateHz, 0.0));
    return std::max<std::size_t>(static_cast<std::size_t>(n), 2);
}

bool allFinite(const Eigen::Vector3d& v) {
    return v.allFinite();
}

// Smallest total weight kept before decay stops: the estimate stays usable (its mean is a ratio of
// sums) even after days without rest.
constexpr double kMinDecayedWeight = 1e-200;

} // namespace

RestDetector::RestDetector(RestDetectorParams params)
    : m_params(params)
    , m_gyr(windowLength(params))
    , m_acc(windowLength(params)) {}

void RestDetector::reset() {
    m_next = 0;
    m_fill = 0;
    m_resting = false;
    m_gyrMean.setZero();
    m_gyrStd.setZero();
}

const Eigen::Vector3d& RestDetector::windowGyr(std::size_t i) const {
    const std::size_t n = m_gyr.size();
    return m_gyr[(m_next + n - m_fill + i) % n];
}

bool RestDetector::update(const Eigen::Vector3d& gyrRadPerS, const Eigen::Vector3d& accMPerS2) {
    if (!allFinite(gyrRadPerS) || !allFinite(accMPerS2)) {
        // A gap: the window no longer describes one continuous stretch of time.
        reset();
        return false;
    }
    const std::size_t n = m_gyr.size();
    m_gyr[m_next] = gyrRadPerS;
    m_acc[m_next] = accMPerS2;
    m_next = (m_next + 1) % n;
    m_fill = std::min(m_fill + 1, n);
    if (m_fill < n) {
        m_resting = false;
        return false;
    }
    // Two passes over the window (mean, then spread): exact, and cheap for windows of a few hundred
    // samples; running sums would lose precision over hours.
    Eigen::Vector3d gyrSum = Eigen::Vector3d::Zero();
    Eigen::Vector3d accSum = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
        gyrSum += m_gyr[i];
        accSum += m_acc[i];
    }
    const double invN = 1.0 / static_cast<double>(n);
    const Eigen::Vector3d gyrMean = gyrSum * invN;
    const Eigen::Vector3d accMean = accSum * invN;
    Eigen::Vector3d gyrVar = Eigen::Vector3d::Zero();
    Eigen::Vector3d accVar = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
        gyrVar += (m_gyr[i] - gyrMean).cwiseAbs2();
        accVar += (m_acc[i] - accMean).cwiseAbs2();
    }
    m_gyrMean = gyrMean;
    m_gyrStd = (gyrVar * invN).cwiseSqrt();
    const double accStdNorm = (accVar * invN).cwiseSqrt().norm();
    m_resting = m_gyrStd.norm() <= m_params.maxGyrStdRadPerS &&
                accStdNorm <= m_params.maxAccStdMPerS2 &&
                gyrMean.norm() <= m_params.maxGyrMeanRadPerS &&
                std::abs(accMean.norm() - kStandardGravityMPerS2) <= m_params.maxAccNormErrorMPerS2;
    return m_resting;
}

GyroBiasEstimator::GyroBiasEstimator(GyroBiasEstimatorParams params)
    : m_params(params)
    , m_rest(params.rest) {
    const double rateHz = std::max(m_params.rest.sampleRateHz, 1e-9);
    m_decayPerSample = m_params.trackingTimeConstantS > 0.0
                           ? std::exp(-1.0 / (rateHz * m_params.trackingTimeConstantS))
                           : 1.0;
}

void GyroBiasEstimator::reset() {
    m_rest.reset();
    m_sumWeight = 0.0;
    m_sumWeightedGyr.setZero();
    m_sumWeightedGyrSq.setZero();
    m_restDurationS = 0.0;
}

void GyroBiasEstimator::setPrior(const GyroBiasCalibration& prior, double priorWeightS) {
    reset();
    if (!prior.estimated || !prior.biasRadPerS.allFinite() || priorWeightS <= 0.0) {
        return;
    }
    const Eigen::Vector3d residualVar = prior.residualStdRadPerS.allFinite()
                                            ? Eigen::Vector3d(prior.residualStdRadPerS.cwiseAbs2())
                                            : Eigen::Vector3d::Zero();
    const double perSampleWeight =
        1.0 / std::max(residualVar.mean(), m_params.minWeightVarianceRad2PerS2);
    const double weight = perSampleWeight * priorWeightS * m_params.rest.sampleRateHz;
    m_sumWeight = weight;
    m_sumWeightedGyr = weight * prior.biasRadPerS;
    m_sumWeightedGyrSq = weight * (prior.biasRadPerS.cwiseAbs2() + residualVar);
    m_restDurationS = prior.restDurationS;
}

void GyroBiasEstimator::addRestSample(const Eigen::Vector3d& gyrRadPerS, double weight) {
    m_sumWeight += weight;
    m_sumWeightedGyr += weight * gyrRadPerS;
    m_sumWeightedGyrSq += weight * gyrRadPerS.cwiseAbs2();
}

void GyroBiasEstimator::update(const Eigen::Vector3d& gyrRadPerS,
                               const Eigen::Vector3d& accMPerS2) {
    if (!gyrRadPerS.allFinite() || !accMPerS2.allFinite()) {
        m_rest.update(gyrRadPerS, accMPerS2); // breaks the rest window
        return;
    }
    if (m_sumWeight > kMinDecayedWeight) {
        m_sumWeight *= m_decayPerSample;
        m_sumWeightedGyr *= m_decayPerSample;
        m_sumWeightedGyrSq *= m_decayPerSample;
    }
    const bool wasResting = m_rest.isResting();
    if (!m_rest.update(gyrRadPerS, accMPerS2)) {
        return;
    }
    const double weight = 1.0 / std::max(m_rest.windowGyrStd().cwiseAbs2().mean(),
                                         m_params.minWeightVarianceRad2PerS2);
    const double dtS = 1.0 / m_params.rest.sampleRateHz;
    if (!wasResting) {
        // The whole window has just been recognised as rest: all of it counts, not only the
        // newest sample.
        for (std::size_t i = 0; i < m_rest.fill(); ++i) {
            addRestSample(m_rest.windowGyr(i), weight);
        }
        m_restDurationS += static_cast<double>(m_rest.fill()) * dtS;
    } else {
        addRestSample(gyrRadPerS, weight);
        m_restDurationS += dtS;
    }
}

Eigen::Vector3d GyroBiasEstimator::biasRadPerS() const {
    if (m_sumWeight <= 0.0) {
        return Eigen::Vector3d::Zero();
    }
    return m_sumWeightedGyr / m_sumWeight;
}

GyroBiasCalibration GyroBiasEstimator::calibration() const {
    GyroBiasCalibration c;
    if (m_sumWeight <= 0.0) {
        return c;
    }
    c.estimated = true;
    c.biasRadPerS = biasRadPerS();
    c.restDurationS = m_restDurationS;
    const Eigen::Vector3d var =
        (m_sumWeightedGyrSq / m_sumWeight - c.biasRadPerS.cwiseAbs2()).cwiseMax(0.0);
    c.residualStdRadPerS = var.cwiseSqrt();
    return c;
}

GyroBiasCalibration estimateGyroBias(std::span<const ImuSample> samples,
                                     const GyroBiasEstimatorParams& params) {
    GyroBiasEstimator estimator(params);
    for (const ImuSample& s : samples) {
        estimator.update(s.gyrRadPerS, s.accMPerS2);
    }
    return estimator.calibration();
}

} // namespace rehab::motion
