// VQF, written from its paper: D. Laidig and T. Seel, "VQF: Highly accurate IMU orientation
// estimation with bias estimation and magnetic disturbance rejection", Information Fusion
// 91:187-204, 2023 (doi:10.1016/j.inffus.2022.10.014). The filter `--filter vqf`; the reference
// the project's default filter is measured against (docs/validation.md, "BROAD").
//
// The algorithm, as the paper describes it:
// - The estimate is q_WorldFromSensor = q_heading(delta) * q_incl * q_gyro. q_gyro integrates the
//   bias-corrected gyroscope exactly (frame I, "almost inertial").
// - Inclination: the accelerometer, rotated into frame I, goes through a second-order Butterworth
//   low-pass whose cut-off makes its mean delay tauAcc; q_incl is the smallest rotation that makes
//   the filtered vector vertical, applied in full every sample.
// - Heading: the disagreement between the field's horizontal direction (in the six-axis frame)
//   and north is corrected by a first-order filter with time constant tauMag, about the vertical
//   only. For the first tauMag seconds the gain is at least 1/N (a running mean).
// - Gyroscope bias: a three-state Kalman filter. At rest (gyroscope and accelerometer within
//   thresholds of their low-pass values for restMinT) the measurement is the low-passed rate; in
//   motion it is the rate that the inclination correction undid (seen through the low-passed
//   rotation matrix of the six-axis estimate, which is what the low-pass of the accelerometer does
//   to it), plus a weak pseudo-measurement that the vertical component of the bias is zero. The
//   measurement covariances are set so that the steady-state standard deviation is biasSigmaRest
//   at rest and biasSigmaMotion in motion, given the process noise that takes the standard
//   deviation from 0 to 0.1 deg/s in biasForgettingTime.
// - Magnetic disturbance: the field's norm and dip angle (low-passed with magCurrentTau) against a
//   reference that follows undisturbed fields with magRefTau; a disturbed field is rejected for at
//   most magMaxRejectionTime, after which it is used at a gain divided by magRejectionFactor (the
//   allowance is earned back at magRejectionFactor times real time while undisturbed). A field
//   that stays steady for magNewTime while the sensor turns faster than magNewMinGyr becomes the
//   new reference (the first one after magNewFirstTime).
//
// Where this implementation differs from the paper's description:
// - The coefficients are derived from the sampling interval each update() is given and derived
//   again when it changes (the paper assumes one fixed rate); the filter states are kept.
// - The bias covariance is kept in (rad/s)^2 instead of the paper's scaled units; the gains are
//   the same.
// - A sample with a non-finite value or an accelerometer of (near) zero norm is ignored whole
//   (the OrientationFilter contract), where the paper's per-sensor updates would use its parts.
// - Rest needs the gyroscope and the accelerometer steady in the same sample: one counter, reset
//   by either.
//
// One option that is not in the paper, `startInMotion` (off for `--filter vqf`, on in the product's
// default filter, default_orientation_filter.h): a start built for a start in motion, as after a
// dropout, when the pipeline starts a node's filter again while the limb moves. The paper's start
// (a running mean of the accelerometer over tauAcc, a running mean of each sample's heading over
// tauMag) keeps a swinging limb's linear acceleration as dv / T and, through the field's dip, the
// first second's wrong inclination in the heading for the whole tauMag (docs/reliability.md,
// "The restarted filter's transient", measured these on the soak). With the option:
// - gravity during the first tauAcc is a weighted mean in frame I with weights t (T - t), which
//   cancels a swinging limb's linear acceleration as 1 / T^2 instead of 1 / T;
// - the Butterworth low-pass runs from a zero state meanwhile, and its free response to a unit
//   steady state alongside (the filter is linear); at the end of the start it takes on the start's
//   gravity through that response, so it holds what it would hold had it started from that
//   gravity at the first sample, with the same memory of the movement as the other nodes' filters;
// - the heading during the first tauMag is that of the mean field in frame I, levelled by the
//   inclination as it is now (so an early inclination error does not stay in it); after a
//   restart (restartOrientation(), which keeps the field's reference) only fields that match the
//   reference enter that mean while there are any, so a restart during a magnetic disturbance
//   does not take its heading from the disturbance;
// - the in-motion bias update waits for the end of the inclination start (its corrections are the
//   start's, not bias).
#pragma once

#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/start_gravity_mean.h"
#include "rehab/motion/units.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rehab::motion {

/// The paper's parameters with its default values (its Table 1 names in the comments).
struct VqfParams {
    /// False: six-axis mode (no magnetometer; heading relative to the start).
    bool useMagnetometer = true;
    double tauAccS = 3.0; ///< tauAcc: mean delay of the accelerometer low-pass
    double tauMagS = 9.0; ///< tauMag: time constant of the heading correction

    bool motionBiasEstimation = true;              ///< motionBiasEstEnabled
    bool restBiasEstimation = true;                ///< restBiasEstEnabled
    bool magDisturbanceRejection = true;           ///< magDistRejectionEnabled
    double biasSigmaInitRadPerS = degToRad(0.5);   ///< biasSigmaInit
    double biasForgettingTimeS = 100.0;            ///< biasForgettingTime
    double biasClipRadPerS = degToRad(2.0);        ///< biasClip
    double biasSigmaMotionRadPerS = degToRad(0.1); ///< biasSigmaMotion
    double biasVerticalForgettingFactor = 0.0001;  ///< biasVerticalForgettingFactor
    double biasSigmaRestRadPerS = degToRad(0.03);  ///< biasSigmaRest

    double restMinTimeS = 1.5;               ///< restMinT
    double restFilterTauS = 0.5;             ///< restFilterTau
    double restThGyrRadPerS = degToRad(2.0); ///< restThGyr
    double restThAccMPerS2 = 0.5;            ///< restThAcc

    double magCurrentTauS = 0.05;                ///< magCurrentTau
    double magRefTauS = 20.0;                    ///< magRefTau
    double magNormTh = 0.1;                      ///< magNormTh (share of the reference norm)
    double magDipThRad = degToRad(10.0);         ///< magDipTh
    double magNewTimeS = 20.0;                   ///< magNewTime
    double magNewFirstTimeS = 5.0;               ///< magNewFirstTime
    double magNewMinGyrRadPerS = degToRad(20.0); ///< magNewMinGyr
    double magMinUndisturbedTimeS = 0.5;         ///< magMinUndisturbedTime
    double magMaxRejectionTimeS = 60.0;          ///< magMaxRejectionTime
    double magRejectionFactor = 2.0;             ///< magRejectionFactor

    /// Not in the paper: the start built for a start in motion (see above).
    bool startInMotion = false;
};

/// A second-order Butterworth low-pass (bilinear transform, direct form II transposed).
struct ButterworthCoeffs {
    double b0 = 1.0;
    double b1 = 0.0;
    double b2 = 0.0;
    double a1 = 0.0;
    double a2 = 0.0;
};
/// The coefficients for a mean delay of tauS at sampling interval dtS (cut-off sqrt(2) / (2 pi
/// tau): a second-order Butterworth filter's delay at zero frequency is sqrt(2) / omega_c).
ButterworthCoeffs butterworthLowPass(double tauS, double dtS);

/// One low-pass channel set of N values. For its first tau seconds it outputs the running mean
/// of its input (so that the start does not hang on one sample), then starts the filter from the
/// steady state of that mean.
template <int N>
struct VqfLowPass {
    using Vec = Eigen::Matrix<double, N, 1>;
    Vec s1 = Vec::Zero();
    Vec s2 = Vec::Zero();
    Vec out = Vec::Zero();
    Vec meanSum = Vec::Zero();
    double meanCount = 0.0; ///< samples averaged so far; < 0 once the filter runs
};

/// The coefficients the parameters and the sampling interval give, derived once.
struct VqfCoefficients {
    double dtS = 0.0; ///< the interval they are for (0: not derived yet)
    ButterworthCoeffs accLp;
    ButterworthCoeffs restLp;
    ButterworthCoeffs magCurrentLp;
    double kMag = 0.0;
    double kMagRef = 0.0;
    double biasP0 = 0.0;      ///< initial and largest bias variance, (rad/s)^2
    double biasV = 0.0;       ///< process noise per sample, (rad/s)^2
    double biasMotionW = 0.0; ///< measurement variances, (rad/s)^2
    double biasVerticalW = 0.0;
    double biasRestW = 0.0;
};

/// The state: plain values, reset() restores them.
struct VqfState {
    bool initialised = false;
    Eigen::Quaterniond qGyro = Eigen::Quaterniond::Identity(); ///< q_IFromSensor
    Eigen::Quaterniond qIncl = Eigen::Quaterniond::Identity(); ///< q_LevelFromI
    double deltaRad = 0.0;                                     ///< heading offset about up
    Eigen::Quaterniond qWorld = Eigen::Quaterniond::Identity();
    VqfCoefficients coeffs;
    VqfLowPass<3> accLp; ///< accelerometer in frame I

    Eigen::Vector3d biasRadPerS = Eigen::Vector3d::Zero();
    Eigen::Matrix3d biasP = Eigen::Matrix3d::Zero();
    VqfLowPass<9> rotationLp;    ///< R_LevelFromSensor, column-major
    VqfLowPass<2> rotatedBiasLp; ///< horizontal part of R_LevelFromSensor * bias

    VqfLowPass<3> restGyrLp;
    VqfLowPass<3> restAccLp;
    double restS = 0.0;
    bool atRest = false;

    VqfLowPass<2> magNormDipLp; ///< (norm uT, dip rad) of the field in the six-axis frame
    double magRefNormMicroT = 0.0;
    double magRefDipRad = 0.0;
    double magUndisturbedS = 0.0;
    double magRejectS = 0.0;
    double magCandNormMicroT = -1.0;
    double magCandDipRad = 0.0;
    double magCandS = 0.0;
    bool magDisturbed = true;
    double kMagInit = 1.0; ///< 1/N during the heading's start, then 0

    // The start in motion (VqfParams::startInMotion).
    bool accStartDone = false;
    StartGravityMean accStart;                                  ///< gravity during the start
    Eigen::Vector2d accStartResponse = Eigen::Vector2d::Zero(); ///< free response, unit state
    double magStartS = 0.0;                                     ///< time into the heading start
    double magStartUndisturbedS = 0.0; ///< of it with a field that matched the reference
    Eigen::Vector3d magMeanI = Eigen::Vector3d::Zero();    ///< mean of the matching fields
    Eigen::Vector3d magMeanAllI = Eigen::Vector3d::Zero(); ///< mean of every field
    FusionDiagnostics diagnostics;
};

class VqfOrientationFilter final : public OrientationFilter {
public:
    /// `kind`: the name it is known by (FilterKind::Default when it is the product's default).
    explicit VqfOrientationFilter(VqfParams params = {}, FilterKind kind = FilterKind::Vqf);

    FilterKind kind() const override { return m_kind; }
    void reset() override;
    /// Keeps the bias estimate with its covariance, the coefficients, the field's reference and
    /// the rejection time used up; everything else starts again.
    void restartOrientation() override;
    void update(const ImuSample& sample, double dtS) override;
    Eigen::Quaterniond qWorldFromSensor() const override { return m_state.qWorld; }
    bool isInitialised() const override { return m_state.initialised; }
    bool usesMagnetometer() const override { return m_params.useMagnetometer; }
    FusionDiagnostics diagnostics() const override { return m_state.diagnostics; }

    const VqfParams& params() const { return m_params; }
    const VqfState& state() const { return m_state; }

private:
    void deriveCoefficients(double dtS);
    void integrateGyroscope(const Eigen::Vector3d& gyrRadPerS, double dtS);
    void detectRest(const ImuSample& sample, double dtS);
    /// Returns the normalised low-passed accelerometer in the level frame before the correction.
    Eigen::Vector3d correctInclination(const Eigen::Vector3d& accMPerS2, double dtS);
    /// `r`: R_LevelFromSensor of the six-axis estimate after the inclination correction.
    void estimateBias(const Eigen::Vector3d& accLevelUnit, const Eigen::Matrix3d& r, double dtS);
    void detectMagneticDisturbance(const Eigen::Vector3d& magLevelMicroT, double dtS);
    /// `magLevel`: the field in the six-axis level frame.
    void correctHeading(const Eigen::Vector3d& magLevel, double dtS);
    /// The start in motion: one step of the weighted gravity mean; the vector to align.
    Eigen::Vector3d startInclination(const Eigen::Vector3d& accI, double dtS);
    void startHeading(const Eigen::Vector3d& magLevel, double dtS, bool matchesReference);

    VqfParams m_params;
    FilterKind m_kind;
    VqfState m_state;
};

} // namespace rehab::motion
