// FQA: elevation and roll from the accelerometer, azimuth from the levelled magnetometer.
#include "rehab/motion/fqa.h"

#include <algorithm>
#include <cmath>

namespace rehab::motion {
namespace {

// Beyond |sin(elevation)| = sin 45 deg the solution is computed for a sensor frame turned 90 deg
// about its z axis: there the reading's x component is at most sin 45 deg, so cos(elevation) never
// drops below 0.707 and roll stays well conditioned. Any threshold in (0, 1) would do; 45 deg
// leaves both frames equally far from their singularity.
constexpr double kSwapAboveSinElevation = 0.70710678118654752;

/// cos(a / 2) and sin(a / 2) from cos(a) and sin(a) by the half-angle formulas. sin(a) = 0 takes
/// the + branch, so a = 180 deg gives (0, 1) rather than the zero pair of a plain sign().
Eigen::Vector2d halfAngle(double cosA, double sinA) {
    const double c = std::sqrt(std::clamp(0.5 * (1.0 + cosA), 0.0, 1.0));
    const double s = std::sqrt(std::clamp(0.5 * (1.0 - cosA), 0.0, 1.0));
    return {c, sinA < 0.0 ? -s : s};
}

/// Elevation times roll for a unit up vector with |up.x| <= kSwapAboveSinElevation.
Eigen::Quaterniond elevationRoll(const Eigen::Vector3d& upUnitSensor) {
    // up_sensor = (-sin(theta), sin(phi) cos(theta), cos(phi) cos(theta)) for
    // R = Rz(psi) Ry(theta) Rx(phi).
    const double sinTheta = -upUnitSensor.x();
    const double cosTheta = std::sqrt(std::max(0.0, 1.0 - sinTheta * sinTheta));
    const double sinPhi = upUnitSensor.y() / cosTheta;
    const double cosPhi = upUnitSensor.z() / cosTheta;
    const Eigen::Vector2d e = halfAngle(cosTheta, sinTheta);
    // Renormalising (cosPhi, sinPhi) absorbs the rounding of the division.
    const double phiNorm = std::hypot(cosPhi, sinPhi);
    const Eigen::Vector2d r = halfAngle(cosPhi / phiNorm, sinPhi / phiNorm);
    const Eigen::Quaterniond qElevation(e.x(), 0.0, e.y(), 0.0);
    const Eigen::Quaterniond qRoll(r.x(), r.y(), 0.0, 0.0);
    return qElevation * qRoll;
}

/// FQA in a frame where the elevation is well conditioned; nullopt if the field is too
/// horizontal-weak. `withAzimuth` false leaves the azimuth factor out.
std::optional<Eigen::Quaterniond> solve(const Eigen::Vector3d& upUnit,
                                        const Eigen::Vector3d& magMicroT, bool withAzimuth) {
    const Eigen::Quaterniond qLevelFromSensor = elevationRoll(upUnit);
    if (!withAzimuth) {
        return qLevelFromSensor;
    }
    // In the level frame the field is Rz(-psi) of the world field, whose horizontal part points
    // north (0, 1): so its horizontal part is (sin psi, cos psi).
    const Eigen::Vector3d magLevel = qLevelFromSensor * magMicroT;
    const double horizontal = std::hypot(magLevel.x(), magLevel.y());
    if (!(horizontal >= kFqaMinHorizontalMagMicroT)) {
        return std::nullopt;
    }
    const Eigen::Vector2d a = halfAngle(magLevel.y() / horizontal, magLevel.x() / horizontal);
    const Eigen::Quaterniond qAzimuth(a.x(), 0.0, 0.0, a.y());
    return (qAzimuth * qLevelFromSensor).normalized();
}

std::optional<Eigen::Quaterniond> fqa(const Eigen::Vector3d& accMPerS2,
                                      const Eigen::Vector3d& magMicroT, bool withAzimuth) {
    if (!accMPerS2.allFinite() || (withAzimuth && !magMicroT.allFinite())) {
        return std::nullopt;
    }
    const double accNorm = accMPerS2.norm();
    if (!(accNorm >= kFqaMinAccMPerS2)) {
        return std::nullopt;
    }
    const Eigen::Vector3d up = accMPerS2 / accNorm;
    if (std::abs(up.x()) <= kSwapAboveSinElevation) {
        return solve(up, magMicroT, withAzimuth);
    }
    // Solve for the auxiliary frame A = the sensor frame turned +90 deg about z, in which the old
    // x axis is the new y axis: v_A = q_AFromSensor * v_Sensor = (-v.y, v.x, v.z), so the
    // reading's large x component becomes a y component. q_WorldFromSensor =
    // q_WorldFromA * q_AFromSensor.
    const Eigen::Quaterniond qAFromSensor(std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5));
    const auto qWorldFromA = solve(qAFromSensor * up, qAFromSensor * magMicroT, withAzimuth);
    if (!qWorldFromA) {
        return std::nullopt;
    }
    return (*qWorldFromA * qAFromSensor).normalized();
}

} // namespace

std::optional<Eigen::Quaterniond> fqaOrientation(const Eigen::Vector3d& accMPerS2,
                                                 const Eigen::Vector3d& magMicroT) {
    return fqa(accMPerS2, magMicroT, true);
}

std::optional<Eigen::Quaterniond> fqaInclination(const Eigen::Vector3d& accMPerS2) {
    return fqa(accMPerS2, Eigen::Vector3d::Zero(), false);
}

} // namespace rehab::motion
