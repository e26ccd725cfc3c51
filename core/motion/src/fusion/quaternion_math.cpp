// Exact exponential and logarithm maps of unit quaternions and the helpers built on them.
#include "rehab/motion/quaternion_math.h"

#include "rehab/motion/units.h"

#include <cmath>

namespace rehab::motion {
namespace {

// Below this angle (rad) the closed forms divide by nearly zero; the truncated series are exact to
// machine precision there (the first dropped term is ~1e-25 relative at 1e-3 rad).
constexpr double kSeriesAngleRad = 1e-3;

} // namespace

Eigen::Quaterniond quaternionFromRotationVector(const Eigen::Vector3d& rotVecRad) {
    const double angleRad = rotVecRad.norm();
    const double halfAngleRad = 0.5 * angleRad;
    // sin(angle / 2) / angle, the factor that turns the rotation vector into the vector part.
    double vectorScale = 0.0;
    if (angleRad < kSeriesAngleRad) {
        const double angleSq = angleRad * angleRad;
        vectorScale = 0.5 * (1.0 - angleSq / 24.0 + angleSq * angleSq / 1920.0);
    } else {
        vectorScale = std::sin(halfAngleRad) / angleRad;
    }
    Eigen::Quaterniond q;
    q.w() = std::cos(halfAngleRad);
    q.vec() = vectorScale * rotVecRad;
    return q.normalized();
}

Eigen::Vector3d rotationVectorFromQuaternion(const Eigen::Quaterniond& q) {
    // q and -q are the same rotation; the one with w >= 0 has the angle in [0, pi].
    const double sign = q.w() < 0.0 ? -1.0 : 1.0;
    const double w = sign * q.w();
    const Eigen::Vector3d v = sign * q.vec();
    const double vectorNorm = v.norm();
    // atan2 keeps full precision near 0 and near pi, where acos(w) would not, and ignores any
    // deviation of |q| from 1.
    double angleRad = 2.0 * std::atan2(vectorNorm, w);
    if (angleRad < kSeriesAngleRad) {
        // angle / |v| = 2 atan(r) / (r w) with r = |v| / w, by its series.
        const double ratioSq = (vectorNorm / w) * (vectorNorm / w);
        return v * (2.0 / w * (1.0 - ratioSq / 3.0 + ratioSq * ratioSq / 5.0));
    }
    return v * (angleRad / vectorNorm);
}

Eigen::Quaterniond integrateGyro(const Eigen::Quaterniond& qWorldFromSensor,
                                 const Eigen::Vector3d& gyrRadPerS, double dtS) {
    // The rate is measured in the sensor frame, so the increment multiplies on the right.
    return (qWorldFromSensor * quaternionFromRotationVector(gyrRadPerS * dtS)).normalized();
}

Eigen::Quaterniond integrateGyroFirstOrder(const Eigen::Quaterniond& qWorldFromSensor,
                                           const Eigen::Vector3d& gyrRadPerS, double dtS) {
    // dq/dt = 1/2 q (0, omega); one explicit Euler step of it.
    const Eigen::Quaterniond omega(0.0, gyrRadPerS.x(), gyrRadPerS.y(), gyrRadPerS.z());
    Eigen::Quaterniond q = qWorldFromSensor;
    q.coeffs() += (0.5 * dtS) * (qWorldFromSensor * omega).coeffs();
    return q.normalized();
}

double twistAngleRad(const Eigen::Quaterniond& q, const Eigen::Vector3d& unitAxis) {
    // The twist is q's projection onto the axis, (w, (v . a) a); its angle is 2 atan2(v . a, w).
    // Flipping to w >= 0 makes q and -q give the same angle.
    const double sign = q.w() < 0.0 ? -1.0 : 1.0;
    const double w = sign * q.w();
    const double along = sign * q.vec().dot(unitAxis);
    double angleRad = 2.0 * std::atan2(along, w);
    if (angleRad <= -kPi) {
        angleRad += 2.0 * kPi;
    }
    return angleRad;
}

double angleBetweenRad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    const Eigen::Quaterniond d = a.conjugate() * b;
    return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

} // namespace rehab::motion
