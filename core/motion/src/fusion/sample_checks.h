// Checks on one reading that every orientation filter makes before it fuses the reading.
#pragma once

#include "rehab/motion/imu_sample.h"

namespace rehab::motion {

/// Every value the filter uses is finite (the magnetometer only where the filter uses it).
inline bool isFiniteFor(const ImuSample& s, bool useMagnetometer) {
    return s.gyrRadPerS.allFinite() && s.accMPerS2.allFinite() &&
           (!useMagnetometer || s.magMicroT.allFinite());
}

} // namespace rehab::motion
