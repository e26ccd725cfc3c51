// The Factored Quaternion Algorithm (FQA; X. Yun, E. R. Bachmann, R. B. McGhee, "A Simplified
// Quaternion-Based Algorithm for Orientation Estimation From Earth Gravity and Magnetic Field
// Measurements", IEEE Trans. Instrum. Meas. 57(3), 2008): the orientation that one accelerometer
// and one magnetometer reading give, as the product of an azimuth, an elevation and a roll
// quaternion found by half-angle formulas. Used by the paper's §3.2 Step 3 and to initialise every
// filter.
//
// Written here for the ENU world frame and q_WorldFromSensor = q_azimuth * q_elevation * q_roll
// (rotations about world z, then y, then x). The magnetometer enters only the azimuth, so it never
// changes the inclination. The elevation singularity (sensor x axis vertical, where roll and
// azimuth merge) is avoided by solving for a sensor frame turned 90 deg about z; the roll and
// azimuth 180 deg cases (where sign(sin) = 0 would give a zero quaternion) take the positive
// branch.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

namespace rehab::motion {

/// The full orientation from specific force (any length; it only gives the up direction) and the
/// magnetic field (only its part perpendicular to up is used). Empty if the accelerometer is
/// shorter than kFqaMinAccMPerS2, the horizontal field weaker than kFqaMinHorizontalMagMicroT, or
/// an input is not finite.
std::optional<Eigen::Quaterniond> fqaOrientation(const Eigen::Vector3d& accMPerS2,
                                                 const Eigen::Vector3d& magMicroT);

/// The inclination alone (azimuth factor left out: the sensor's heading is arbitrary but the
/// rotation is the elevation-roll one), for six-axis use. Same conditions on the accelerometer.
std::optional<Eigen::Quaterniond> fqaInclination(const Eigen::Vector3d& accMPerS2);

/// Below a tenth of gravity (free fall) the accelerometer gives no usable direction.
inline constexpr double kFqaMinAccMPerS2 = 1.0;
/// About 5% of the earth's horizontal field, a few times the magnetometer noise.
inline constexpr double kFqaMinHorizontalMagMicroT = 1.0;

} // namespace rehab::motion
