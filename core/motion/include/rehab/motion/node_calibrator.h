// Applying a node's calibration to its samples, live and in batch. The live path is one
// NodeCalibrator per node: it applies the stored accelerometer and magnetometer corrections, keeps
// tracking the gyroscope bias whenever the node rests, and runs the accelerometer (and
// magnetometer) jitter filter. The batch path runs the same object over a whole sequence, after
// optionally estimating the bias from every rest period of that sequence first.
//
// Order per sample: raw -> applyCalibration (acc offset/scale, mag hard/soft iron) -> gyro bias
// estimator (fed the raw gyro and the corrected acc) -> gyro minus the current bias ->
// AccFilter on acc and mag -> the orientation filter.
#pragma once

#include "rehab/motion/acc_filter.h"
#include "rehab/motion/gyro_bias_estimator.h"
#include "rehab/motion/imu_sample.h"
#include "rehab/motion/sensor_calibration.h"

#include <span>
#include <vector>

namespace rehab::motion {

struct NodeCalibratorParams {
    double sampleRateHz = 100.0;
    /// Rest detection and bias tracking; its sample rate is taken from sampleRateHz.
    GyroBiasEstimatorParams gyroBias;
    /// Jitter filter of the accelerometer; its sample rate is taken from sampleRateHz.
    AccFilterParams accFilter;
    /// Runs the same filter on the magnetometer (the paper low-passes both).
    bool filterMag = true;
    /// Keeps tracking the bias during the session; off, the stored bias is used as it is.
    bool trackGyroBias = true;
    /// Weight of the stored bias against new rest periods, in seconds of rest.
    double storedBiasWeightS = 5.0;
};

/// The live, per-node calibration stage. Allocates only at construction.
class NodeCalibrator {
public:
    NodeCalibrator(SensorCalibration calibration, NodeCalibratorParams params = {});

    /// Forgets the tracked bias and the filter state; starts again from the stored calibration.
    void reset();
    /// Forgets only the accelerometer and magnetometer filter state, keeping the tracked bias:
    /// after a dropout the filtered readings must not blend the present with seconds ago.
    void restartSignalFilters();
    /// Calibrates one raw sample. Non-finite parts of the sample stay non-finite in the output (the
    /// orientation filter skips such samples) and do not disturb the bias or filter state.
    /// Does not allocate.
    ImuSample process(const ImuSample& raw);

    /// The stored calibration with the gyroscope part replaced by the tracked bias, if tracking
    /// has produced one: what to store back at the end of a session.
    SensorCalibration calibration() const;
    bool isResting() const { return m_gyroBias.isResting(); }
    const GyroBiasEstimator& gyroBiasEstimator() const { return m_gyroBias; }
    /// Replaces the stored magnetometer calibration (after a successful recalibration), keeping
    /// the filter and bias state.
    void setMagCalibration(const MagCalibration& mag);

private:
    SensorCalibration m_calibration;
    NodeCalibratorParams m_params;
    GyroBiasEstimator m_gyroBias;
    AccFilter m_accFilter;
    AccFilter m_magFilter;
};

struct BatchCalibrationOptions {
    NodeCalibratorParams node;
    /// Estimates the bias from every rest period of the whole sequence before processing, and
    /// uses that as the stored bias (batch work can look ahead; the live path cannot).
    bool estimateGyroBiasFirst = true;
};

/// Calibrates a whole sequence of one node's samples; the result has one sample per input.
std::vector<ImuSample> calibrateSequence(const SensorCalibration& calibration,
                                         std::span<const ImuSample> raw,
                                         const BatchCalibrationOptions& options = {});

} // namespace rehab::motion
