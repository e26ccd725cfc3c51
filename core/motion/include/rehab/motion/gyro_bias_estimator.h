// Gyroscope zero offset (the paper's §3.2 Step 1): a rest detector that watches the spread of the
// gyroscope and accelerometer over a short window, and a bias estimator that takes a weighted
// average of the samples seen at rest and keeps tracking it, slowly, every time the node rests
// again during a session. Both are real-time objects: their buffers are sized at construction and
// update() does not allocate.
#pragma once

#include "rehab/motion/imu_sample.h"
#include "rehab/motion/sensor_calibration.h"
#include "rehab/motion/units.h"

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

namespace rehab::motion {

struct RestDetectorParams {
    double sampleRateHz = 100.0;
    /// The node counts as resting once every sample of a window this long is quiet.
    double windowS = 1.0;
    /// Largest spread of the gyroscope over the window: the norm of the per-axis standard
    /// deviations. MPU-9150 noise at 200 Hz gives about 0.12 deg/s; a hand holding a node still
    /// trembles at 0.5-2 deg/s, which must not count as rest.
    double maxGyrStdRadPerS = degToRad(0.5);
    /// Largest spread of the accelerometer over the window (norm of per-axis standard deviations).
    /// MPU-9150 noise at 200 Hz gives about 0.1 m/s^2.
    double maxAccStdMPerS2 = 0.25;
    /// A window whose mean rate is larger than this is a slow steady turn, not a bias.
    double maxGyrMeanRadPerS = degToRad(5.0);
    /// The accelerometer norm must be within this of gravity (a node in free fall or on a moving
    /// vehicle is not at rest).
    double maxAccNormErrorMPerS2 = 1.0;
};

/// Decides, sample by sample, whether the node is at rest: low variance of gyroscope and
/// accelerometer over the last windowS seconds. A non-finite sample breaks the window.
class RestDetector {
public:
    explicit RestDetector(RestDetectorParams params = {});

    void reset();
    /// Pushes one sample; returns isResting(). Does not allocate.
    bool update(const Eigen::Vector3d& gyrRadPerS, const Eigen::Vector3d& accMPerS2);

    bool isResting() const { return m_resting; }
    /// Number of samples in a full window.
    std::size_t windowSize() const { return m_gyr.size(); }
    /// How many samples the window holds now (it fills after a reset or a non-finite sample).
    std::size_t fill() const { return m_fill; }
    /// The i-th gyroscope sample of the window, 0 the oldest; i < fill().
    const Eigen::Vector3d& windowGyr(std::size_t i) const;
    /// Mean and per-axis standard deviation of the gyroscope over the window (valid once full).
    const Eigen::Vector3d& windowGyrMean() const { return m_gyrMean; }
    const Eigen::Vector3d& windowGyrStd() const { return m_gyrStd; }
    const RestDetectorParams& params() const { return m_params; }

private:
    RestDetectorParams m_params;
    std::vector<Eigen::Vector3d> m_gyr;
    std::vector<Eigen::Vector3d> m_acc;
    std::size_t m_next = 0;
    std::size_t m_fill = 0;
    bool m_resting = false;
    Eigen::Vector3d m_gyrMean = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_gyrStd = Eigen::Vector3d::Zero();
};

struct GyroBiasEstimatorParams {
    RestDetectorParams rest;
    /// Old rest periods fade with this time constant (counted in session time, moving or not), so
    /// that the estimate follows the slow drift of the bias with temperature while a fresh rest
    /// soon outweighs one from long ago. Zero or less: no fading (every rest counts alike).
    double trackingTimeConstantS = 120.0;
    /// Floor of the variance used in the weights, (rad/s)^2: keeps one extremely quiet window from
    /// outweighing everything else.
    double minWeightVarianceRad2PerS2 = 1e-8;
};

/// The weighted average of the gyroscope readings taken at rest. Each rest sample is weighted by
/// the inverse of its window's gyroscope variance (quiet windows count more), and all weights decay
/// with trackingTimeConstantS so that the estimate tracks a slowly changing bias.
class GyroBiasEstimator {
public:
    explicit GyroBiasEstimator(GyroBiasEstimatorParams params = {});

    /// Forgets everything, including any prior.
    void reset();
    /// Starts from a stored estimate (e.g. the node's last calibration), worth `priorWeightS`
    /// seconds of rest. A prior that is not `estimated` is ignored.
    void setPrior(const GyroBiasCalibration& prior, double priorWeightS = 5.0);

    /// Pushes one raw sample (gyroscope uncorrected, accelerometer in m/s^2). Non-finite samples
    /// are skipped and break the rest window. Does not allocate.
    void update(const Eigen::Vector3d& gyrRadPerS, const Eigen::Vector3d& accMPerS2);

    bool hasEstimate() const { return m_sumWeight > 0.0; }
    /// The current estimate (zero before any rest has been seen and without a prior).
    Eigen::Vector3d biasRadPerS() const;
    /// The estimate with its confidence figures: rest time that went into it (seconds, not
    /// decayed) and the weighted standard deviation of the rest samples about it.
    GyroBiasCalibration calibration() const;
    bool isResting() const { return m_rest.isResting(); }
    const RestDetector& restDetector() const { return m_rest; }

private:
    void addRestSample(const Eigen::Vector3d& gyrRadPerS, double weight);

    GyroBiasEstimatorParams m_params;
    RestDetector m_rest;
    double m_decayPerSample = 1.0;
    double m_sumWeight = 0.0;
    Eigen::Vector3d m_sumWeightedGyr = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_sumWeightedGyrSq = Eigen::Vector3d::Zero();
    double m_restDurationS = 0.0;
};

/// The bias from every rest period of a recorded sequence (batch use: the whole capture is at
/// hand). Returns an estimate with `estimated == false` if the node never rested.
GyroBiasCalibration estimateGyroBias(std::span<const ImuSample> samples,
                                     const GyroBiasEstimatorParams& params);

} // namespace rehab::motion
