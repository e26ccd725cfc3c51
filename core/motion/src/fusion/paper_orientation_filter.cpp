// The paper's adaptive complementary filter (§3.2 Steps 2-4).
#include "rehab/motion/paper_orientation_filter.h"

#include "rehab/motion/fqa.h"
#include "rehab/motion/quaternion_math.h"
#include "sample_checks.h"

#include <algorithm>
#include <cmath>

namespace rehab::motion {
namespace {

/// The dip angle of the field below the horizontal, from the accelerometer and magnetometer in
/// the sensor frame: up . m = -|m| sin(dip). Taken from the readings rather than from the
/// estimate, so that a wrong estimate cannot make a clean field look disturbed and lock the
/// filter out of its own correction.
double dipRad(const Eigen::Vector3d& accMPerS2, const Eigen::Vector3d& magMicroT) {
    const double denominator = accMPerS2.norm() * magMicroT.norm();
    if (!(denominator > 0.0)) {
        return 0.0;
    }
    return std::asin(std::clamp(-accMPerS2.dot(magMicroT) / denominator, -1.0, 1.0));
}

/// q turned in the world frame so that the measured up direction is vertical (heading kept).
Eigen::Quaterniond levelled(const Eigen::Quaterniond& qWorldFromSensor,
                            const Eigen::Vector3d& acc) {
    const Eigen::Vector3d up = (qWorldFromSensor * acc).normalized();
    Eigen::Quaterniond c(1.0 + up.z(), up.y(), -up.x(), 0.0);
    const double n = c.norm();
    if (n < 1e-12) {
        c = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);
    } else {
        c.coeffs() /= n;
    }
    return (c * qWorldFromSensor).normalized();
}

} // namespace

PaperOrientationFilter::PaperOrientationFilter(PaperFilterParams params)
    : m_params(params) {}

void PaperOrientationFilter::reset() {
    m_initialised = false;
    m_q = Eigen::Quaterniond::Identity();
    m_gyrPrevRadPerS.setZero();
    m_gyrHighPassRadPerS.setZero();
    m_magRefNormMicroT = 0.0;
    m_magRefDipRad = 0.0;
    m_diagnostics = {};
}

void PaperOrientationFilter::initialise(const ImuSample& sample) {
    const auto q = m_params.useMagnetometer ? fqaOrientation(sample.accMPerS2, sample.magMicroT)
                                            : fqaInclination(sample.accMPerS2);
    if (!q) {
        return;
    }
    m_q = *q;
    // The high-pass starts settled on the first rate, so a constant bias is removed at once.
    m_gyrPrevRadPerS = sample.gyrRadPerS;
    m_gyrHighPassRadPerS.setZero();
    if (m_params.useMagnetometer) {
        m_magRefNormMicroT = sample.magMicroT.norm();
        m_magRefDipRad = dipRad(sample.accMPerS2, sample.magMicroT);
    }
    m_diagnostics = {};
    m_diagnostics.accWeight = 1.0;
    m_diagnostics.magWeight = m_params.useMagnetometer ? 1.0 : 0.0;
    m_initialised = true;
}

void PaperOrientationFilter::update(const ImuSample& sample, double dtS) {
    if (!isFiniteFor(sample, m_params.useMagnetometer) || !std::isfinite(dtS) || !(dtS > 0.0)) {
        return;
    }
    if (!m_initialised) {
        initialise(sample);
        return;
    }
    // Step 2: first-order high-pass, then the first-order Taylor step.
    if (m_params.gyrHighPassTimeConstantS > 0.0) {
        const double alpha =
            m_params.gyrHighPassTimeConstantS / (m_params.gyrHighPassTimeConstantS + dtS);
        m_gyrHighPassRadPerS =
            alpha * (m_gyrHighPassRadPerS + sample.gyrRadPerS - m_gyrPrevRadPerS);
        m_gyrPrevRadPerS = sample.gyrRadPerS;
    } else {
        m_gyrHighPassRadPerS = sample.gyrRadPerS;
    }
    m_q = integrateGyroFirstOrder(m_q, m_gyrHighPassRadPerS, dtS);
    m_diagnostics.gyrBiasRadPerS = sample.gyrRadPerS - m_gyrHighPassRadPerS;

    // Step 4's weight: full in quiet phases, falling to zero with linear acceleration or rate.
    const double accNorm = sample.accMPerS2.norm();
    const double accShare =
        1.0 - std::abs(accNorm - kStandardGravityMPerS2) / m_params.accToleranceMPerS2;
    const double rateShare = 1.0 - m_gyrHighPassRadPerS.norm() / m_params.maxRateRadPerS;
    const double baseWeight = -std::expm1(-dtS / m_params.blendTimeConstantS);
    const double weight = baseWeight * std::max(0.0, accShare) * std::max(0.0, rateShare);
    m_diagnostics.accRejected = !(weight > 0.0) || !(accNorm >= kFqaMinAccMPerS2);

    m_diagnostics.magDisturbed = false;
    if (m_params.useMagnetometer) {
        m_diagnostics.magDisturbed = !(std::abs(sample.magMicroT.norm() - m_magRefNormMicroT) <=
                                       m_params.magNormTolerance * m_magRefNormMicroT) ||
                                     !(std::abs(dipRad(sample.accMPerS2, sample.magMicroT) -
                                                m_magRefDipRad) <= m_params.magDipToleranceRad);
    }
    m_diagnostics.accWeight = 0.0;
    m_diagnostics.magWeight = 0.0;
    if (m_diagnostics.accRejected || m_diagnostics.magDisturbed) {
        return; // "only the attitude information obtained through the angular velocity integral"
    }
    // Step 3 and the blend.
    Eigen::Quaterniond target;
    if (m_params.useMagnetometer) {
        const auto fqa = fqaOrientation(sample.accMPerS2, sample.magMicroT);
        if (!fqa) {
            return;
        }
        target = *fqa;
        m_diagnostics.magWeight = weight;
    } else {
        target = levelled(m_q, sample.accMPerS2);
    }
    m_q = m_q.slerp(weight, target).normalized();
    m_diagnostics.accWeight = weight;
}

} // namespace rehab::motion
