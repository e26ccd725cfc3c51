// The paper's single-node attitude solution (§3.2 Steps 2-4) as faithfully as its text allows:
// gyroscope rates through a first-order high-pass filter, integrated with the first-order Taylor
// step (Step 2); the FQA attitude from accelerometer and magnetometer (Step 3); and a complementary
// filter that blends the two with a weight that falls to zero ("only the angular velocity integral
// works") during linear acceleration (accelerometer norm away from g, high angular rate) or
// magnetic disturbance (field norm or dip angle away from the reference taken at the start)
// (Step 4). The paper gives no numbers; the defaults below are ours and say why.
#pragma once

#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/units.h"

namespace rehab::motion {

struct PaperFilterParams {
    /// False: six-axis mode; the blend then corrects the inclination only.
    bool useMagnetometer = true;
    /// Time constant of the gyroscope high-pass (Step 2). It removes a constant bias within about
    /// this time, and also any rotation slower than it; 0 turns the high-pass off.
    double gyrHighPassTimeConstantS = 30.0;
    /// Time constant of the blend towards the FQA attitude in quiet phases ("the two move
    /// cooperatively"): the weight per sample is 1 - exp(-dt / tau).
    double blendTimeConstantS = 1.0;
    /// Linear acceleration: the weight falls linearly to zero as the accelerometer norm moves this
    /// far from g ...
    double accToleranceMPerS2 = 1.0;
    /// ... and as the angular rate rises to this ("strenuous exercise").
    double maxRateRadPerS = degToRad(200.0);
    /// Magnetic disturbance: the field norm further than this share from the reference, or its dip
    /// angle further than magDipToleranceRad.
    double magNormTolerance = 0.1;
    double magDipToleranceRad = degToRad(10.0);
};

class PaperOrientationFilter final : public OrientationFilter {
public:
    explicit PaperOrientationFilter(PaperFilterParams params = {});

    FilterKind kind() const override { return FilterKind::Paper; }
    void reset() override;
    void update(const ImuSample& sample, double dtS) override;
    Eigen::Quaterniond qWorldFromSensor() const override { return m_q; }
    bool isInitialised() const override { return m_initialised; }
    bool usesMagnetometer() const override { return m_params.useMagnetometer; }
    FusionDiagnostics diagnostics() const override { return m_diagnostics; }

    const PaperFilterParams& params() const { return m_params; }

private:
    void initialise(const ImuSample& sample);

    PaperFilterParams m_params;
    bool m_initialised = false;
    Eigen::Quaterniond m_q = Eigen::Quaterniond::Identity();
    Eigen::Vector3d m_gyrPrevRadPerS = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_gyrHighPassRadPerS = Eigen::Vector3d::Zero();
    double m_magRefNormMicroT = 0.0;
    double m_magRefDipRad = 0.0;
    FusionDiagnostics m_diagnostics;
};

} // namespace rehab::motion
