// Measuring the sensor calibration on a real recording with an optical reference (a BROAD trial):
// the magnetometer fit on the trial's first minute (accepted or refused, and what it does to the
// spread of the field norm over the whole trial), and the gyroscope bias from the rest before the
// movement (and how much it lowers the drift of pure gyroscope integration). The figures of
// docs/validation.md ("Sensor calibration") come from here, through `rehabmotion-cli
// calibration-report`, and the real-data test asserts on them.
#pragma once

#include "rehab/motion/broad_trial.h"
#include "rehab/motion/gyro_bias_estimator.h"
#include "rehab/motion/mag_calibration.h"
#include "rehab/motion/sensor_calibration.h"

#include <optional>
#include <string>

namespace rehab::motion {

struct CalibrationEvaluationParams {
    /// The magnetometer capture: this many seconds from the start of the trial.
    double magCaptureS = 60.0;
    MagFitParams mag;
    /// The gyro bias comes from the samples before the first movement sample.
    GyroBiasEstimatorParams gyroBias;
    /// Gyroscope integration runs this long from the first movement sample with a reference.
    double driftWindowS = 20.0;
};

struct TrialCalibrationFigures {
    std::string trialName;

    // Magnetometer.
    int magCaptureSampleCount = 0; ///< readings in the capture (before decimation)
    bool magAccepted = false;
    std::string magRefusal; ///< the refusal message when not accepted
    /// The unchecked least-squares ellipsoid fit, when the readings gave an ellipsoid at all.
    std::optional<MagCalibration> magFit;
    double magTrialRawSpreadPercent = 0.0; ///< |mag| spread over the whole trial, uncorrected
    /// The same spread after the unchecked fit (if any) and after the accepted calibration.
    std::optional<double> magTrialFitSpreadPercent;
    std::optional<double> magTrialAcceptedSpreadPercent;

    // Gyroscope.
    double restBeforeMovementS = 0.0;
    GyroBiasCalibration gyroBias;
    /// Orientation error of pure gyroscope integration from the reference at the first movement
    /// sample, over driftWindowS: RMS and at the end, without and with the bias subtracted.
    double driftRawRmsDeg = 0.0;
    double driftRawEndDeg = 0.0;
    double driftCorrectedRmsDeg = 0.0;
    double driftCorrectedEndDeg = 0.0;
    int driftSampleCount = 0;
    /// The angle the gyroscope turned through in that window (integral of |rate|), degrees: with
    /// a gyroscope scale or alignment error of 0.1 % it alone drifts by a thousandth of this.
    double driftWindowTurnedDeg = 0.0;
};

/// Evaluates the calibration on one trial. Fails if the trial has no reference, no movement, no
/// finite reference at the start of the movement or no rest before it.
rehab::Result<TrialCalibrationFigures>
evaluateCalibrationOnTrial(const BroadTrial& trial, const CalibrationEvaluationParams& params = {});

} // namespace rehab::motion
