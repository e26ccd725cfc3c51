// The per-node calibration stage of the live pipeline and its batch form.
#include "rehab/motion/node_calibrator.h"

#include <algorithm>
#include <utility>

namespace rehab::motion {
namespace {

GyroBiasEstimatorParams biasParams(const NodeCalibratorParams& p) {
    GyroBiasEstimatorParams b = p.gyroBias;
    b.rest.sampleRateHz = p.sampleRateHz;
    return b;
}

AccFilterParams filterParams(const NodeCalibratorParams& p) {
    AccFilterParams f = p.accFilter;
    f.sampleRateHz = p.sampleRateHz;
    return f;
}

} // namespace

NodeCalibrator::NodeCalibrator(SensorCalibration calibration, NodeCalibratorParams params)
    : m_calibration(std::move(calibration))
    , m_params(params)
    , m_gyroBias(biasParams(params))
    , m_accFilter(filterParams(params))
    , m_magFilter(filterParams(params)) {
    reset();
}

void NodeCalibrator::reset() {
    m_gyroBias.setPrior(m_calibration.gyro, m_params.storedBiasWeightS);
    m_accFilter.reset();
    m_magFilter.reset();
}

void NodeCalibrator::restartSignalFilters() {
    m_accFilter.reset();
    m_magFilter.reset();
}

ImuSample NodeCalibrator::process(const ImuSample& raw) {
    // Stored corrections first: the rest detector judges the corrected accelerometer.
    ImuSample out = raw;
    if (m_calibration.acc.fitted) {
        out.accMPerS2 = m_calibration.acc.scale * (raw.accMPerS2 - m_calibration.acc.offsetMPerS2);
    }
    if (m_calibration.mag.fitted) {
        out.magMicroT =
            m_calibration.mag.softIron * (raw.magMicroT - m_calibration.mag.hardIronMicroT);
    }
    Eigen::Vector3d biasRadPerS =
        m_calibration.gyro.estimated ? m_calibration.gyro.biasRadPerS : Eigen::Vector3d::Zero();
    if (m_params.trackGyroBias) {
        m_gyroBias.update(raw.gyrRadPerS, out.accMPerS2);
        if (m_gyroBias.hasEstimate()) {
            biasRadPerS = m_gyroBias.biasRadPerS();
        }
    }
    out.gyrRadPerS = raw.gyrRadPerS - biasRadPerS;
    out.accMPerS2 = m_accFilter.update(out.accMPerS2);
    if (m_params.filterMag) {
        out.magMicroT = m_magFilter.update(out.magMicroT);
    }
    return out;
}

SensorCalibration NodeCalibrator::calibration() const {
    SensorCalibration c = m_calibration;
    if (m_params.trackGyroBias && m_gyroBias.hasEstimate()) {
        c.gyro = m_gyroBias.calibration();
    }
    return c;
}

void NodeCalibrator::setMagCalibration(const MagCalibration& mag) {
    m_calibration.mag = mag;
}

std::vector<ImuSample> calibrateSequence(const SensorCalibration& calibration,
                                         std::span<const ImuSample> raw,
                                         const BatchCalibrationOptions& options) {
    SensorCalibration start = calibration;
    if (options.estimateGyroBiasFirst) {
        GyroBiasEstimatorParams params = options.node.gyroBias;
        params.rest.sampleRateHz = options.node.sampleRateHz;
        params.trackingTimeConstantS = 0.0; // the whole sequence is one estimate
        // The rest detector sees the accelerometer corrected by the stored calibration.
        std::vector<ImuSample> accCorrected(raw.begin(), raw.end());
        if (calibration.acc.fitted) {
            for (ImuSample& s : accCorrected) {
                s.accMPerS2 = calibration.acc.scale * (s.accMPerS2 - calibration.acc.offsetMPerS2);
            }
        }
        const GyroBiasCalibration bias = estimateGyroBias(accCorrected, params);
        if (bias.estimated) {
            start.gyro = bias;
        }
    }
    NodeCalibratorParams nodeParams = options.node;
    if (options.estimateGyroBiasFirst && start.gyro.estimated) {
        // The look-ahead estimate is worth all the rest it was made from.
        nodeParams.storedBiasWeightS =
            std::max(nodeParams.storedBiasWeightS, start.gyro.restDurationS);
    }
    NodeCalibrator calibrator(start, nodeParams);
    std::vector<ImuSample> out;
    out.reserve(raw.size());
    for (const ImuSample& s : raw) {
        out.push_back(calibrator.process(s));
    }
    return out;
}

} // namespace rehab::motion
