// Magnetometer hard- and soft-iron calibration (the paper's §3.2 Step 1): readings taken while the
// node is rotated in all directions lie on an ellipsoid; its centre is the hard-iron offset and its
// shape gives the soft-iron correction that maps the readings back onto a sphere of the local field
// strength. A fit is accepted only when the capture and the result can be trusted: enough
// directions covered, a true ellipsoid, a plausible earth field, a well-conditioned fit, and a
// corrected norm spread no worse than the uncorrected one. A refused fit says what to do, and the
// caller keeps the previous calibration.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/motion/sensor_calibration.h"

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace rehab::motion {

struct MagFitParams {
    /// Fewer usable (decimated) samples than this are refused.
    std::size_t minSampleCount = 100;
    /// The share of direction bins (kDirectionBinCount cells over the sphere) that must hold at
    /// least minSamplesPerBin corrected readings. One half means the node was turned through at
    /// least every direction of a hemisphere's worth of the sphere; a rotation in one plane covers
    /// about 15 %.
    double minCoverageFraction = 0.5;
    std::size_t minSamplesPerBin = 3;
    /// Plausible strength of the earth's field anywhere on the surface, microtesla.
    double minFieldMicroT = 25.0;
    double maxFieldMicroT = 65.0;
    /// A fit more sensitive to noise than this is refused (EllipsoidFit::conditionNumber).
    double maxConditionNumber = 1e4;
    /// Largest to smallest semi-axis: beyond it the node sits next to iron or a magnet that no
    /// fixed correction can follow.
    double maxAxisRatio = 2.0;
    /// A sample is kept only if it differs from the last kept one by at least this much, so that a
    /// node lying still for a while does not outweigh the directions it was turned through.
    double minStepMicroT = 1.5;
};

/// The number of direction cells of the coverage measure (a Fibonacci lattice on the unit sphere,
/// each sample counted in the cell of the nearest lattice point; cells are about 20 deg across).
inline constexpr std::size_t kDirectionBinCount = 100;

/// The share of the kDirectionBinCount direction cells holding at least minSamplesPerBin of the
/// given unit directions.
double directionCoverage(std::span<const Eigen::Vector3d> unitDirections,
                         std::size_t minSamplesPerBin);
/// The cell of a unit direction, 0 .. kDirectionBinCount - 1.
std::size_t directionBin(const Eigen::Vector3d& unitDirection);

/// Standard deviation over mean of the norms, in percent (0 for fewer than 2 values).
double normSpreadPercent(std::span<const Eigen::Vector3d> values);
/// The same for the readings corrected by `mag` (softIron * (raw - hardIron)).
double correctedNormSpreadPercent(std::span<const Eigen::Vector3d> rawMagMicroT,
                                  const MagCalibration& mag);

/// Collects magnetometer readings while the user turns the node, and reports how far the capture
/// has come (for a progress bar). Memory for maxSamples readings is reserved at construction.
class MagCalibrationCollector {
public:
    explicit MagCalibrationCollector(MagFitParams params = {}, std::size_t maxSamples = 20000);

    void reset();
    /// Offers one reading; returns true if it was kept (finite, far enough from the last kept one,
    /// and room left). Does not allocate.
    bool add(const Eigen::Vector3d& magMicroT);

    std::size_t sampleCount() const { return m_samples.size(); }
    std::size_t rejectedNonFiniteCount() const { return m_nonFinite; }
    bool isFull() const { return m_samples.size() >= m_maxSamples; }
    /// Share of directions seen so far, measured from the least-squares sphere centre of the
    /// samples (the final fit measures it again after the soft-iron correction). Costs one pass
    /// over the kept samples: call it at display rate, not per sample.
    double coverageFraction() const;
    /// 0..1 for a progress bar: how close coverage and sample count are to what a fit needs
    /// (the smaller of the two ratios).
    double progress() const;
    std::span<const Eigen::Vector3d> samples() const { return m_samples; }
    const MagFitParams& params() const { return m_params; }

    /// Fits the calibration to the kept samples and checks it (see fitMagCalibration).
    rehab::Result<MagCalibration> fit() const;

private:
    MagFitParams m_params;
    std::size_t m_maxSamples = 0;
    std::vector<Eigen::Vector3d> m_samples;
    std::size_t m_nonFinite = 0;
};

/// The least-squares ellipsoid fit and its quality figures, unchecked (`fitted` stays false): fails
/// only when there are too few readings or they do not lie on an ellipsoid at all. For reports
/// that show what a refused fit would have done.
rehab::Result<MagCalibration> fitMagEllipsoid(std::span<const Eigen::Vector3d> decimatedMagMicroT,
                                              const MagFitParams& params = {});
/// Checks a fit against the limits of `params` (coverage, conditioning, field strength, axis
/// ratio, spread no worse than uncorrected); returns it with `fitted` set, or the refusal.
rehab::Result<MagCalibration> checkMagCalibration(const MagCalibration& candidate,
                                                  const MagFitParams& params = {});

/// Fits and checks a magnetometer calibration from readings (microtesla, sensor frame) taken while
/// the node is rotated. The readings are decimated as the collector does. A refusal explains what
/// to do ("rotate the sensor around all axes ..."); the caller keeps its previous calibration.
rehab::Result<MagCalibration> fitMagCalibration(std::span<const Eigen::Vector3d> magMicroT,
                                                const MagFitParams& params = {});

/// Replaces `calibration.mag` by the result if it is a success and leaves it as it was otherwise;
/// returns the result so that the caller can show the refusal.
const rehab::Result<MagCalibration>&
acceptMagCalibration(SensorCalibration& calibration, const rehab::Result<MagCalibration>& result);

} // namespace rehab::motion
