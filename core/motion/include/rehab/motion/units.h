// Physical constants and unit conversions. Inside the core everything is SI and radians; degrees appear
// only at the UI, in reports and in documented file formats.
#pragma once

#include <limits>
#include <numbers>

namespace rehab::motion {

inline constexpr double kStandardGravityMPerS2 = 9.81;
/// "No value" in the angle and orientation series (an angle not measured in a frame).
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kPi = std::numbers::pi;
inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kDegPerRad = 180.0 / kPi;

constexpr double degToRad(double deg) { return deg * kRadPerDeg; }
constexpr double radToDeg(double rad) { return rad * kDegPerRad; }

} // namespace rehab::motion
