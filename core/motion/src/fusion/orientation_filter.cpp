// The complementary orientation filter: exact gyro integration, then an inclination correction from
// the accelerometer and a heading-only correction from the magnetometer, both in the world frame.
#include "rehab/motion/orientation_filter.h"

#include "rehab/motion/fqa.h"
#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/units.h"

#include <cmath>

namespace rehab::motion {
namespace {

// orientationFromAccMag only guards against directions that are numerically meaningless: a tenth of
// gravity (free fall) and 1 uT of horizontal field (a few times the sensor noise, about 5% of the
// earth's horizontal field). Plausibility is the update's rejection thresholds' job.
constexpr double kDirectionMinAccNormMPerS2 = 1.0;
constexpr double kDirectionMinHorizontalMagMicroT = 1.0;
// Below this the tilt error has no usable axis (it is zero to rounding, or exactly 180 deg).
constexpr double kMinCrossNorm = 1e-12;

bool isFinite(const ImuSample& sample) {
    return sample.gyrRadPerS.allFinite() && sample.accMPerS2.allFinite() &&
           sample.magMicroT.allFinite();
}

/// The share of an error that a first-order correction with time constant tauS removes in dtS, so
/// that a constant error decays as exp(-t / tau) whatever the sample rate.
double correctionGain(double dtS, double tauS) {
    return tauS > 0.0 ? 1.0 - std::exp(-dtS / tauS) : 1.0;
}

/// Rotates the estimate in the world frame so that the measured up direction moves the fraction
/// `gain` of the way towards the world's up axis.
Eigen::Quaterniond correctInclination(const Eigen::Quaterniond& qWorldFromSensor,
                                      const Eigen::Vector3d& accUnitSensor, double gain) {
    const Eigen::Vector3d upWorld = qWorldFromSensor * accUnitSensor;
    const Eigen::Vector3d cross = upWorld.cross(Eigen::Vector3d::UnitZ());
    const double crossNorm = cross.norm();
    const double dot = upWorld.z();
    Eigen::Vector3d axis;
    if (crossNorm > kMinCrossNorm) {
        axis = cross / crossNorm;
    } else if (dot > 0.0) {
        return qWorldFromSensor;
    } else {
        // Upside down: any horizontal axis turns the estimate back.
        axis = Eigen::Vector3d::UnitX();
    }
    const double errorRad = std::atan2(crossNorm, dot);
    return (quaternionFromRotationVector(gain * errorRad * axis) * qWorldFromSensor).normalized();
}

/// Rotates the estimate about the world vertical only, so that the field's horizontal part moves
/// the fraction `gain` of the way towards north; the inclination is untouched by construction.
Eigen::Quaterniond correctHeading(const Eigen::Quaterniond& qWorldFromSensor,
                                  double headingErrorRad, double gain) {
    // A field seen east of north (positive error) needs a counter-clockwise turn about up.
    const Eigen::Vector3d rotVecRad(0.0, 0.0, gain * headingErrorRad);
    return (quaternionFromRotationVector(rotVecRad) * qWorldFromSensor).normalized();
}

} // namespace

ComplementaryFilter::ComplementaryFilter(ComplementaryFilterParams params)
    : m_params(params) {}

void ComplementaryFilter::reset() {
    m_qWorldFromSensor = Eigen::Quaterniond::Identity();
    m_initialised = false;
    m_diagnostics = {};
}

bool ComplementaryFilter::orientationFromAccMag(const Eigen::Vector3d& accMPerS2,
                                                const Eigen::Vector3d& magMicroT,
                                                Eigen::Quaterniond& qWorldFromSensor) {
    if (!accMPerS2.allFinite() || !magMicroT.allFinite()) {
        return false;
    }
    const double accNorm = accMPerS2.norm();
    if (accNorm < kDirectionMinAccNormMPerS2) {
        return false;
    }
    // TRIAD with gravity as the exact vector: the field only fixes the heading.
    const Eigen::Vector3d up = accMPerS2 / accNorm;
    const Eigen::Vector3d eastUnnormalised = magMicroT.cross(up);
    const double horizontalMag = eastUnnormalised.norm();
    if (horizontalMag < kDirectionMinHorizontalMagMicroT) {
        return false;
    }
    const Eigen::Vector3d east = eastUnnormalised / horizontalMag;
    const Eigen::Vector3d north = up.cross(east);
    // The rows of R_WorldFromSensor are the world axes seen in the sensor frame.
    Eigen::Matrix3d rWorldFromSensor;
    rWorldFromSensor.row(0) = east.transpose();
    rWorldFromSensor.row(1) = north.transpose();
    rWorldFromSensor.row(2) = up.transpose();
    qWorldFromSensor = Eigen::Quaterniond(rWorldFromSensor).normalized();
    return true;
}

void ComplementaryFilter::update(const ImuSample& sample, double dtS) {
    if (!isFinite(sample) || !std::isfinite(dtS)) {
        return;
    }
    if (!m_initialised) {
        // The first sample has no predecessor, so dtS does not matter for it.
        if (m_params.useMagnetometer) {
            if (orientationFromAccMag(sample.accMPerS2, sample.magMicroT, m_qWorldFromSensor)) {
                m_initialised = true;
                m_diagnostics = {};
            }
        } else if (const auto q = fqaInclination(sample.accMPerS2)) {
            m_qWorldFromSensor = *q;
            m_initialised = true;
            m_diagnostics = {};
        }
        return;
    }
    if (dtS <= 0.0) {
        return;
    }

    m_qWorldFromSensor = integrateGyro(m_qWorldFromSensor, sample.gyrRadPerS, dtS);

    const double accNorm = sample.accMPerS2.norm();
    m_diagnostics.accRejected =
        !(std::abs(accNorm - kStandardGravityMPerS2) <= m_params.accRejectionMPerS2);
    if (!m_diagnostics.accRejected) {
        m_qWorldFromSensor = correctInclination(m_qWorldFromSensor, sample.accMPerS2 / accNorm,
                                                correctionGain(dtS, m_params.accTimeConstantS));
    }

    if (!m_params.useMagnetometer) {
        m_diagnostics.magRejected = true;
        return;
    }
    const Eigen::Vector3d magWorld = m_qWorldFromSensor * sample.magMicroT;
    m_diagnostics.magRejected =
        !(std::hypot(magWorld.x(), magWorld.y()) >= m_params.minHorizontalFieldMicroT);
    if (!m_diagnostics.magRejected) {
        // The field should point north (+y); its angle east of north is the heading error.
        const double headingErrorRad = std::atan2(magWorld.x(), magWorld.y());
        m_qWorldFromSensor = correctHeading(m_qWorldFromSensor, headingErrorRad,
                                            correctionGain(dtS, m_params.magTimeConstantS));
    }
}

} // namespace rehab::motion
