// The default orientation filter of RehabMotion's estimator versions 1-3 (until 21 Dec 2026), kept
// as `--filter legacy` so that results computed with it can be reproduced and compared; the
// default is now VQF (default_orientation_filter.h). It fitted the 20 BROAD development trials
// better than VQF (1.92 / 0.79 deg against 2.26 / 0.77) but did worse on held-out trials (2.56 /
// 0.69 against 2.30 / 0.64): its deviations from VQF were chosen on those 20 trials.
//
// Gyroscope integration with online bias estimation,
// an inclination correction from the accelerometer low-pass filtered in a quasi-inertial frame, and
// a heading-only correction from the magnetometer with magnetic disturbance detection.
//
// Source: the structure is VQF's (D. Laidig and T. Seel, "VQF: Highly accurate IMU orientation
// estimation with bias estimation and magnetic disturbance rejection", Information Fusion
// 91:187-204, 2023; `--filter vqf`, vqf_orientation_filter.h): the factorisation into gyroscope
// strapdown, an inclination correction from the accelerometer low-passed in the almost-inertial
// frame with tauAcc = 3 s, and a heading-only correction; rest detection with VQF's thresholds
// (1.5 s, 0.5 s filter, 2 deg/s, 0.5 m/s^2) and bias clip (2 deg/s); disturbance detection from
// the field's norm (10 %) and dip (10 deg) against a reference following with 20 s. Where it
// differs from VQF: two cascaded first-order stages instead of the Butterworth low-pass; the
// gyroscope bias from a running mean at rest and an integral term on the inclination corrections
// in motion (below 30 deg/s) instead of VQF's Kalman filter; tauMag 15 s instead of 9 s; a
// disturbed field is rejected without VQF's 60 s timeout, and a new field is accepted after 30 s
// and 180 deg of turning instead of 20 s above 20 deg/s; the weighted-mean start described below.
// Those deviations were chosen on the 20 BROAD development trials; docs/validation.md ("BROAD")
// compares both filters, cross-validated.
//
// Design (the reasons, in short; docs/validation.md has the measurements):
// - The estimate is factored as q_WorldFromSensor = q_heading * q_incl * q_gyro. q_gyro integrates
//   the bias-corrected gyroscope exactly from the first sample on, so in its frame ("I", almost
//   inertial) gravity is nearly constant while a linear acceleration of a moving limb comes and
//   goes with zero mean (it is the derivative of a bounded velocity). Low-pass filtering the
//   accelerometer *in frame I* therefore removes linear acceleration without the lag that filtering
//   in the sensor frame would add during rotation. q_incl is the smallest rotation that makes the
//   filtered vector vertical; q_heading turns about the world vertical only, so the magnetometer
//   never tilts.
// - The filter starts with averages of the accelerometer and of the magnetometer in frame I over
//   its first time constants (3 s and 15 s), so it is in ENU from the first sample and converges
//   at once instead of exponentially. A start may happen in motion (after a dropout the pipeline
//   starts a node's filter again), so the start is built for it: gravity is a weighted mean that
//   cancels a swinging limb's linear acceleration much faster than a plain mean; the heading is
//   that of the mean field levelled by the current inclination, not a mean of the headings each
//   sample gave, which would keep the first second's wrong inclination (through the field's dip a
//   few degrees of tilt are tens of degrees of heading) for the whole start; and the low-pass that
//   takes over after the start has the memory of the movement that the other nodes' filters have
//   (startInclination in the .cpp says how and what each part measured).
// - The gyroscope bias is estimated at rest (the mean rate while gyro and accelerometer are steady
//   for a while: a running mean over the rest) and, slowly, in motion: the inclination corrections
//   the filter keeps needing are the bias seen through the current orientation (an integral term,
//   used only below 30 deg/s, where gyroscope scale-factor errors do not dominate). The heading
//   corrections can feed it too, off by default (biasFromHeading).
// - The magnetometer is trusted while the field's norm and dip angle match a reference learned at
//   the start; a disturbed field is ignored (the gyroscope carries the heading) and, if it stays
//   steady over a long stretch of motion, accepted as the new reference.
// - Linear acceleration is rejected by that averaging, not by leaving samples out: a limb's linear
//   acceleration integrates to zero only over a whole movement, peaks included, so dropping the
//   samples whose norm is far from 1 g biases the average (on BROAD's fast translations, with
//   peaks of 8 g, a 0.5 g gate made the inclination diverge). Only free fall (|a| < 0.1 g) and,
//   optionally, an explicit norm gate leave samples out.
#pragma once

#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/start_gravity_mean.h"
#include "rehab/motion/units.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>

namespace rehab::motion {

struct LegacyFilterParams {
    /// False: six-axis mode (no magnetometer; heading relative to the start).
    bool useMagnetometer = true;

    // Inclination.
    /// Mean delay of the (two-stage) low-pass on the inertial-frame accelerometer: the time over
    /// which linear acceleration is averaged away. Gyro drift errs the inclination by about
    /// drift rate times this.
    double accTimeConstantS = 3.0;
    /// Samples whose accelerometer norm is further than this from gravity are left out. Off by
    /// default (see the design notes above); for accelerometers that clip, set it below the
    /// clipping level minus g.
    double accRejectionMPerS2 = std::numeric_limits<double>::infinity();

    // Heading.
    /// Time constant of the heading correction towards magnetic north.
    double magTimeConstantS = 15.0;
    /// The field is disturbed while its norm differs from the reference by more than this share,
    double magNormTolerance = 0.1;
    /// ... or its dip angle by more than this.
    double magDipToleranceRad = degToRad(10.0);
    /// Time constant with which the reference norm and dip follow an undisturbed field.
    double magReferenceTimeConstantS = 20.0;
    /// A disturbed field that stays steady (within the tolerances of itself) this long while the
    /// node turns at least magNewFieldMinRotationRad is taken as the new reference.
    double magNewFieldAcceptS = 30.0;
    double magNewFieldMinRotationRad = degToRad(180.0);

    // Gyroscope bias.
    bool estimateBias = true;
    /// The bias estimate never exceeds this (MEMS gyroscopes of this class stay far below it).
    double maxBiasRadPerS = degToRad(2.0);
    /// Time constant of the bias estimate in motion (from the inclination corrections).
    double biasMotionTimeConstantS = 100.0;
    /// Whether the heading corrections also feed the bias estimate in motion. Off by default: the
    /// heading a magnetometer gives has orientation-dependent errors (residual soft and hard iron,
    /// small disturbances below the detection tolerances) that would masquerade as bias, whereas
    /// gravity is exact.
    bool biasFromHeading = false;
    /// In-motion bias updates only while the rate is below this: at high rates the corrections
    /// are dominated by the gyroscope's scale-factor and axis errors, which are not bias.
    double biasMotionMaxRateRadPerS = degToRad(30.0);
    /// At rest the bias is the mean rate since the rest began, a moving average with this time
    /// constant once the rest is longer.
    double biasRestTimeConstantS = 10.0;
    /// Rest: for at least restMinDurationS the rate and the accelerometer stay within these of
    /// their low-pass values (time constant restFilterTimeConstantS) and the rate below
    /// restMaxRateRadPerS.
    double restMinDurationS = 1.5;
    double restFilterTimeConstantS = 0.5;
    double restMaxGyrDeviationRadPerS = degToRad(2.0);
    double restMaxAccDeviationMPerS2 = 0.5;
    double restMaxRateRadPerS = degToRad(3.0);
};

/// The per-sample gains 1 - exp(-dt / tau) of the filter's time constants, for one dt.
struct FilterGains {
    double dtS = 0.0; ///< the interval they are for (0: not derived yet)
    double rest = 0.0;
    double biasRest = 0.0;
    double accStage = 0.0;
    double magReference = 0.0;
    double heading = 0.0;
    double cosDipTolerance = 1.0; ///< not a gain, but derived with them
    double twoOverDtS = 0.0;      ///< 2 / dtS (turns a correction's vector part into a rate)
    double biasMotionStep = 0.0;  ///< dtS / biasMotionTimeConstantS
};

/// The state: plain values, reset() restores the defaults.
struct LegacyFilterState {
    bool initialised = false;
    Eigen::Quaterniond qGyro = Eigen::Quaterniond::Identity();    ///< q_IFromSensor
    Eigen::Quaterniond qIncl = Eigen::Quaterniond::Identity();    ///< q_LevelFromI
    Eigen::Quaterniond qHeading = Eigen::Quaterniond::Identity(); ///< q_WorldFromLevel
    Eigen::Quaterniond qWorld = Eigen::Quaterniond::Identity();   ///< their product, normalised
    FilterGains gains;
    Eigen::Vector3d biasRadPerS = Eigen::Vector3d::Zero();
    double rateRadPerS = 0.0; ///< norm of the bias-corrected rate of the last sample
    // Two-stage low-pass of the accelerometer in frame I.
    Eigen::Vector3d accLp1I = Eigen::Vector3d::Zero();
    Eigen::Vector3d accLp2I = Eigen::Vector3d::Zero();
    double accStartS = 0.0; ///< time the accelerometer filter has run (up to its time constant)
    // During the start: gravity in frame I from the weighted sums of the accelerometer there
    // (weights t (T - t), from sum(t a dt), sum(t^2 a dt) and the same sums of 1), and the
    // low-pass's response to a unit start state.
    Eigen::Vector3d gravityStartI = Eigen::Vector3d::Zero();
    StartGravityMean accStart;
    double accStartResponse1 = 1.0;
    double accStartResponse2 = 1.0;
    double headingStartS = 0.0; ///< time the heading has been corrected (up to its time constant)
    /// During the heading's start: the running mean of the magnetometer in frame I.
    Eigen::Vector3d magMeanI = Eigen::Vector3d::Zero();
    // Rest detection.
    Eigen::Vector3d restGyrLp = Eigen::Vector3d::Zero();
    Eigen::Vector3d restAccLp = Eigen::Vector3d::Zero();
    double restS = 0.0;
    // Magnetic reference and a candidate for a new one.
    double magRefNormMicroT = 0.0;
    Eigen::Vector2d magRefDip = Eigen::Vector2d(1.0, 0.0); ///< (cos, sin) of the dip angle
    bool magRefValid = false;
    double magCandNormMicroT = 0.0;
    Eigen::Vector2d magCandDip = Eigen::Vector2d(1.0, 0.0);
    double magCandS = 0.0;
    double magCandRotationRad = 0.0;
    FusionDiagnostics diagnostics;
};

class LegacyOrientationFilter final : public OrientationFilter {
public:
    explicit LegacyOrientationFilter(LegacyFilterParams params = {});

    FilterKind kind() const override { return FilterKind::Legacy; }
    void reset() override;
    void update(const ImuSample& sample, double dtS) override;
    Eigen::Quaterniond qWorldFromSensor() const override;
    bool isInitialised() const override { return m_state.initialised; }
    bool usesMagnetometer() const override { return m_params.useMagnetometer; }
    FusionDiagnostics diagnostics() const override { return m_state.diagnostics; }

    const LegacyFilterParams& params() const { return m_params; }
    const LegacyFilterState& state() const { return m_state; }

private:
    void initialise(const ImuSample& sample);
    void updateRestDetection(const ImuSample& sample, double dtS);
    void correctInclination(const Eigen::Vector3d& accMPerS2, double dtS);
    void correctHeading(const Eigen::Vector3d& magMicroT,
                        const Eigen::Quaterniond& qLevelFromSensor, double dtS);
    void startInclination(const Eigen::Vector3d& accI, double dtS);
    void startHeading(const Eigen::Vector3d& magMicroT, double dtS);
    bool magneticFieldUsable(const Eigen::Vector3d& magWorld, double rateRadPerS, double dtS);
    void adjustBias(const Eigen::Vector3d& rateErrorSensorRadPerS);

    LegacyFilterParams m_params;
    LegacyFilterState m_state;
};

} // namespace rehab::motion
