// Magnetometer hard/soft-iron fit, its checks and the capture collector.
#include "rehab/motion/mag_calibration.h"

#include "rehab/motion/ellipsoid_fit.h"
#include "rehab/motion/units.h"
#include "text_fields.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace rehab::motion {
namespace {

using DirectionLattice = std::array<Eigen::Vector3d, kDirectionBinCount>;

// A Fibonacci lattice: kDirectionBinCount nearly evenly spaced points on the unit sphere, so each
// nearest-point cell covers about the same solid angle (4 pi / 100 sr, about 20 deg across).
const DirectionLattice& directionLattice() {
    static const DirectionLattice lattice = [] {
        DirectionLattice points;
        const double goldenAngle = kPi * (3.0 - std::sqrt(5.0));
        const double n = static_cast<double>(kDirectionBinCount);
        for (std::size_t i = 0; i < kDirectionBinCount; ++i) {
            const double z = 1.0 - (2.0 * static_cast<double>(i) + 1.0) / n;
            const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
            const double phi = goldenAngle * static_cast<double>(i);
            points[i] = Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z);
        }
        return points;
    }();
    return lattice;
}

std::string percent(double fraction) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.0f %%", 100.0 * fraction);
    return buffer;
}

constexpr const char* kRefused = "Magnetometer calibration refused: ";
constexpr const char* kRotate =
    " Rotate the sensor around all axes (turn it slowly through every direction, upside down "
    "too), away from metal and electronics, and capture again.";
constexpr const char* kKept = " The previous calibration is kept.";

tl::unexpected<Error> refuse(const std::string& why, bool adviseRotation) {
    return fail(kRefused + why + (adviseRotation ? kRotate : "") + kKept);
}

// Coverage of the readings as seen from `centre`, each direction first mapped by `correction`.
double coverageAbout(std::span<const Eigen::Vector3d> samples, const Eigen::Vector3d& centre,
                     const Eigen::Matrix3d& correction, std::size_t minSamplesPerBin) {
    std::array<std::size_t, kDirectionBinCount> counts{};
    for (const Eigen::Vector3d& s : samples) {
        const Eigen::Vector3d d = correction * (s - centre);
        const double n = d.norm();
        if (n > 0.0) {
            ++counts[directionBin(d / n)];
        }
    }
    const auto seen = std::count_if(counts.begin(), counts.end(), [&](std::size_t c) {
        return c >= std::max<std::size_t>(minSamplesPerBin, 1);
    });
    return static_cast<double>(seen) / static_cast<double>(kDirectionBinCount);
}

} // namespace

std::size_t directionBin(const Eigen::Vector3d& unitDirection) {
    const DirectionLattice& lattice = directionLattice();
    std::size_t best = 0;
    double bestDot = -2.0;
    for (std::size_t i = 0; i < kDirectionBinCount; ++i) {
        const double dot = lattice[i].dot(unitDirection);
        if (dot > bestDot) {
            bestDot = dot;
            best = i;
        }
    }
    return best;
}

double directionCoverage(std::span<const Eigen::Vector3d> unitDirections,
                         std::size_t minSamplesPerBin) {
    return coverageAbout(unitDirections, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(),
                         minSamplesPerBin);
}

double normSpreadPercent(std::span<const Eigen::Vector3d> values) {
    if (values.size() < 2) {
        return 0.0;
    }
    double sum = 0.0;
    for (const Eigen::Vector3d& v : values) {
        sum += v.norm();
    }
    const double mean = sum / static_cast<double>(values.size());
    double sumSq = 0.0;
    for (const Eigen::Vector3d& v : values) {
        sumSq += (v.norm() - mean) * (v.norm() - mean);
    }
    if (!(mean > 0.0)) {
        return 0.0;
    }
    return 100.0 * std::sqrt(sumSq / static_cast<double>(values.size())) / mean;
}

double correctedNormSpreadPercent(std::span<const Eigen::Vector3d> rawMagMicroT,
                                  const MagCalibration& mag) {
    if (rawMagMicroT.size() < 2) {
        return 0.0;
    }
    double sum = 0.0;
    double sumSq = 0.0;
    for (const Eigen::Vector3d& raw : rawMagMicroT) {
        const double n = (mag.softIron * (raw - mag.hardIronMicroT)).norm();
        sum += n;
        sumSq += n * n;
    }
    const double count = static_cast<double>(rawMagMicroT.size());
    const double mean = sum / count;
    if (!(mean > 0.0)) {
        return 0.0;
    }
    return 100.0 * std::sqrt(std::max(0.0, sumSq / count - mean * mean)) / mean;
}

MagCalibrationCollector::MagCalibrationCollector(MagFitParams params, std::size_t maxSamples)
    : m_params(params)
    , m_maxSamples(maxSamples) {
    m_samples.reserve(m_maxSamples);
}

void MagCalibrationCollector::reset() {
    m_samples.clear(); // keeps the capacity
    m_nonFinite = 0;
}

bool MagCalibrationCollector::add(const Eigen::Vector3d& magMicroT) {
    if (!magMicroT.allFinite()) {
        ++m_nonFinite;
        return false;
    }
    if (isFull()) {
        return false;
    }
    if (!m_samples.empty() && (magMicroT - m_samples.back()).norm() < m_params.minStepMicroT) {
        return false;
    }
    m_samples.push_back(magMicroT);
    return true;
}

double MagCalibrationCollector::coverageFraction() const {
    if (m_samples.empty()) {
        return 0.0;
    }
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    if (const auto sphere = fitSphere(m_samples)) {
        centre = sphere->centre;
    } else {
        // A planar capture has no sphere centre yet; the mean is good enough to show progress.
        for (const Eigen::Vector3d& s : m_samples) {
            centre += s;
        }
        centre /= static_cast<double>(m_samples.size());
    }
    return coverageAbout(m_samples, centre, Eigen::Matrix3d::Identity(), m_params.minSamplesPerBin);
}

double MagCalibrationCollector::progress() const {
    const double bySamples = static_cast<double>(m_samples.size()) /
                             static_cast<double>(std::max<std::size_t>(m_params.minSampleCount, 1));
    const double byCoverage = m_params.minCoverageFraction > 0.0
                                  ? coverageFraction() / m_params.minCoverageFraction
                                  : 1.0;
    return std::clamp(std::min(bySamples, byCoverage), 0.0, 1.0);
}

Result<MagCalibration> MagCalibrationCollector::fit() const {
    const auto candidate = fitMagEllipsoid(m_samples, m_params);
    if (!candidate) {
        return candidate;
    }
    return checkMagCalibration(*candidate, m_params);
}

Result<MagCalibration> fitMagEllipsoid(std::span<const Eigen::Vector3d> samples,
                                       const MagFitParams& p) {
    const std::size_t n = samples.size();
    if (n < p.minSampleCount) {
        return refuse("only " + std::to_string(n) + " distinct readings were captured (at least " +
                          std::to_string(p.minSampleCount) + " are needed).",
                      true);
    }
    const auto ellipsoid = fitEllipsoid(samples, EllipsoidModel::General);
    if (!ellipsoid) {
        return refuse(ellipsoid.error().message + ".", true);
    }
    if (!ellipsoid->positiveDefinite) {
        return refuse("the readings do not lie on an ellipsoid, so the capture does not cover "
                      "enough directions (or something magnetic moved with the sensor).",
                      true);
    }
    MagCalibration mag;
    mag.fieldStrengthMicroT = equalVolumeRadius(*ellipsoid);
    mag.hardIronMicroT = ellipsoid->centre;
    mag.softIron = sphereCorrection(*ellipsoid, mag.fieldStrengthMicroT);
    mag.conditionNumber = ellipsoid->conditionNumber;
    mag.sampleCount = static_cast<int>(n);
    mag.coverageFraction =
        coverageAbout(samples, mag.hardIronMicroT, mag.softIron, p.minSamplesPerBin);
    mag.residualPercent = correctedNormSpreadPercent(samples, mag);
    mag.rawResidualPercent = normSpreadPercent(samples);
    return mag;
}

Result<MagCalibration> checkMagCalibration(const MagCalibration& candidate, const MagFitParams& p) {
    MagCalibration mag = candidate;
    if (mag.coverageFraction < p.minCoverageFraction) {
        return refuse("the capture covers only " + percent(mag.coverageFraction) +
                          " of all directions (" + percent(p.minCoverageFraction) + " are needed).",
                      true);
    }
    if (!(mag.conditionNumber <= p.maxConditionNumber)) {
        return refuse("the readings leave the fit undetermined (condition number " +
                          text::fixed(mag.conditionNumber, 0) + ", at most " +
                          text::fixed(p.maxConditionNumber, 0) + ").",
                      true);
    }
    if (!(mag.fieldStrengthMicroT >= p.minFieldMicroT &&
          mag.fieldStrengthMicroT <= p.maxFieldMicroT)) {
        return refuse("the fitted field strength is " + text::fixed(mag.fieldStrengthMicroT, 1) +
                          " uT, not the earth's field (" + text::fixed(p.minFieldMicroT, 0) + "-" +
                          text::fixed(p.maxFieldMicroT, 0) +
                          " uT): a magnet, iron or electronics near the sensor distort it.",
                      true);
    }
    // Semi-axes of the fitted ellipsoid are the inverse singular values of softIron / field.
    const Eigen::Vector3d gains =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(mag.softIron).eigenvalues();
    const double axisRatio = gains.maxCoeff() / gains.minCoeff();
    if (!(axisRatio <= p.maxAxisRatio)) {
        return refuse("the readings are distorted " + text::fixed(axisRatio, 2) + ":1 (at most " +
                          text::fixed(p.maxAxisRatio, 1) +
                          ":1), more than the sensor's own iron can cause: move it away from "
                          "metal and magnets.",
                      true);
    }
    if (mag.residualPercent > mag.rawResidualPercent) {
        return refuse("the correction would make the field strength vary more (" +
                          text::fixed(mag.residualPercent, 2) + " % instead of " +
                          text::fixed(mag.rawResidualPercent, 2) +
                          " % uncorrected), so the capture does not describe the sensor well.",
                      true);
    }
    mag.fitted = true;
    return mag;
}

Result<MagCalibration> fitMagCalibration(std::span<const Eigen::Vector3d> magMicroT,
                                         const MagFitParams& params) {
    MagCalibrationCollector collector(params, magMicroT.size());
    for (const Eigen::Vector3d& m : magMicroT) {
        collector.add(m);
    }
    return collector.fit();
}

const Result<MagCalibration>& acceptMagCalibration(SensorCalibration& calibration,
                                                   const Result<MagCalibration>& result) {
    if (result) {
        calibration.mag = *result;
    }
    return result;
}

} // namespace rehab::motion
