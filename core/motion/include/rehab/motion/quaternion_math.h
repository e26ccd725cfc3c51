// Quaternion helpers shared by the filters, the simulator and the joint-angle code.
//
// Convention: a quaternion q_AFromB maps vectors given in frame B into frame A, v_A = q_AFromB *
// v_B; composition reads right to left, q_AFromC = q_AFromB * q_BFromC. Written out scalar first
// (w, x, y, z).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rehab::motion {

/// The rotation by the rotation vector `rotVecRad` (axis times angle), exact for any angle.
Eigen::Quaterniond quaternionFromRotationVector(const Eigen::Vector3d& rotVecRad);
/// The rotation vector of q, angle in [0, pi].
Eigen::Vector3d rotationVectorFromQuaternion(const Eigen::Quaterniond& q);

/// One exact step of gyroscope integration: q_WorldFromSensor(t+dt) for a constant body rate over
/// dt.
Eigen::Quaterniond integrateGyro(const Eigen::Quaterniond& qWorldFromSensor,
                                 const Eigen::Vector3d& gyrRadPerS, double dtS);

/// One first-order (Taylor) step of gyroscope integration, q + dt/2 q (0, omega), renormalised: the
/// paper's §3.2 Step 2. Its error per step grows as (|omega| dt)^3 (the norm error, removed by the
/// renormalisation, is second order); prefer integrateGyro except where the paper is followed.
Eigen::Quaterniond integrateGyroFirstOrder(const Eigen::Quaterniond& qWorldFromSensor,
                                           const Eigen::Vector3d& gyrRadPerS, double dtS);

/// The angle in (-pi, pi] of the twist of q about the unit axis (swing-twist decomposition); for a
/// rotation purely about that axis it is the rotation angle itself.
double twistAngleRad(const Eigen::Quaterniond& q, const Eigen::Vector3d& unitAxis);

/// The angle of the rotation between two orientations, in [0, pi].
double angleBetweenRad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

} // namespace rehab::motion
