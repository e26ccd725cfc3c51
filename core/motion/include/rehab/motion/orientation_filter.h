// A first nine-axis orientation filter: exact gyroscope integration corrected towards the inclination
// seen by the accelerometer and the heading seen by the magnetometer (a complementary filter in the
// spirit of the paper's §3.2 Step 4). The heading correction is a rotation about the vertical only, so
// the magnetometer never tilts the inclination. The fusion work (issue 4) deepens it.
//
// The estimate is q_WorldFromSensor with the world frame East-North-Up.
#pragma once

#include "rehab/motion/imu_sample.h"

#include <Eigen/Geometry>

namespace rehab::motion {

struct ComplementaryFilterParams {
    /// Time constant of the inclination correction: errors decay as exp(-t / tau).
    double accTimeConstantS = 1.5;
    /// Time constant of the heading correction.
    double magTimeConstantS = 3.0;
    /// The accelerometer is ignored while its norm is further than this from gravity.
    double accRejectionMPerS2 = 1.5;
    /// The magnetometer is ignored while its horizontal part is weaker than this.
    double minHorizontalFieldMicroT = 5.0;
};

struct ComplementaryFilterDiagnostics {
    bool accRejected = false;
    bool magRejected = false;
};

class ComplementaryFilter {
public:
    explicit ComplementaryFilter(ComplementaryFilterParams params = {});

    /// Forgets the state; the next update initialises from its accelerometer and magnetometer.
    void reset();
    /// Advances the estimate by one sample taken dtS after the previous one. Samples with a
    /// non-finite value or a non-positive dtS are skipped and leave the state untouched.
    /// Does not allocate.
    void update(const ImuSample& sample, double dtS);

    bool isInitialised() const { return m_initialised; }
    const Eigen::Quaterniond& qWorldFromSensor() const { return m_qWorldFromSensor; }
    const ComplementaryFilterDiagnostics& diagnostics() const { return m_diagnostics; }

    /// The orientation that the accelerometer and magnetometer alone give (TRIAD, gravity exact,
    /// heading from the field's horizontal part); false if either vector is too short.
    static bool orientationFromAccMag(const Eigen::Vector3d& accMPerS2,
                                      const Eigen::Vector3d& magMicroT,
                                      Eigen::Quaterniond& qWorldFromSensor);

private:
    ComplementaryFilterParams m_params;
    Eigen::Quaterniond m_qWorldFromSensor = Eigen::Quaterniond::Identity();
    bool m_initialised = false;
    ComplementaryFilterDiagnostics m_diagnostics;
};

} // namespace rehab::motion
