// Applying a node's calibration to one raw sample.
#include "rehab/motion/sensor_calibration.h"

namespace rehab::motion {

ImuSample applyCalibration(const SensorCalibration& calibration, const ImuSample& raw) {
    ImuSample out = raw;
    if (calibration.gyro.estimated) {
        out.gyrRadPerS = raw.gyrRadPerS - calibration.gyro.biasRadPerS;
    }
    if (calibration.acc.fitted) {
        out.accMPerS2 = calibration.acc.scale * (raw.accMPerS2 - calibration.acc.offsetMPerS2);
    }
    if (calibration.mag.fitted) {
        out.magMicroT = calibration.mag.softIron * (raw.magMicroT - calibration.mag.hardIronMicroT);
    }
    return out;
}

} // namespace rehab::motion
