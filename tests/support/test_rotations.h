// Rotations the tests build their truth from, written with Eigen only (no project code), shared so
// that each test file does not define its own copy.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

namespace rehab::testsupport {

inline const Eigen::Vector3d kX = Eigen::Vector3d::UnitX();
inline const Eigen::Vector3d kY = Eigen::Vector3d::UnitY();
inline const Eigen::Vector3d kZ = Eigen::Vector3d::UnitZ();

/// The rotation by angleRad about axis (normalised here).
inline Eigen::Quaterniond aboutAxis(double angleRad, const Eigen::Vector3d& axis) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(angleRad, axis.normalized()));
}

/// The heading difference of two orientations as BROAD measures it: the angle about up of their
/// error e = a b^-1, 2 atan |e_z / e_w|.
inline double headingDifferenceRad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    const Eigen::Quaterniond e = a * b.conjugate();
    return 2.0 * std::atan2(std::abs(e.z()), std::abs(e.w()));
}

} // namespace rehab::testsupport
