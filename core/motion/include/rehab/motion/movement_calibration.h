// Calibration from how people move (issue 17, item 3): the body's heading from a few steps of
// walking, and the flexion axis of a knee or an elbow from free movement of its two segments.
//
// Walking heading. The subject stands still, walks a few steps straight ahead and stops. The
// pelvis node's orientation is integrated from its gyroscope (bias of the N-pose removed) from the
// end of the N-pose, starting from the N-pose's gravity direction; its free acceleration (gravity
// removed) is integrated twice over the walk with the velocity brought to zero at both ends (the
// subject stands at both ends, so a constant acceleration error is removed exactly). The horizontal
// displacement is the walking direction, the body's forward axis, seen in the pelvis sensor's
// frame of the N-pose. This is the idea of Xsens's "N-pose + walk" calibration; the double
// integration with zero velocity at both ends is ours. It refuses a walk shorter than minDistanceM
// or not straight (displacement against path length).
//
// Hinge axis (Seel, Raisch & Schauer, "IMU-based joint angle measurement for gait analysis",
// Sensors 14:6891-6909, 2014, section 2.1): for a hinge joint with axis j1 in the parent sensor's
// frame and j2 in the child's, the angular rates g1, g2 satisfy |g1 x j1| = |g2 x j2| at every
// instant (the rates' components orthogonal to the axis are the same rotation seen from both
// sides). The axes minimise sum_k (|g1_k x j1| - |g2_k x j2|)^2, solved by Gauss-Newton. Where we
// differ: Seel et al. parametrise each axis by spherical coordinates; we step in two tangent
// directions at the current estimate and renormalise (the same cost, without the coordinate
// singularity at the poles), with Levenberg damping and starts from the principal axes of both
// rates, and after a zero-phase low-pass of the rates at 2.5 Hz (soft-tissue wobble at 2-10 Hz is
// not joint motion and biases the fit otherwise). The signs (which Seel et al. leave to the user)
// are chosen so that the joint angle integrated from the start of the phase lies on the side the
// joint flexes to (knee flexion is a negative, elbow flexion a positive rotation about the
// segments' z axis).
//
// Quality: the rms residual against the rms rate, and the excitation: the smallest singular value
// of the cost's Jacobian (per sample, in rad/s per rad) against the rms rate. A movement that does
// not excite the axes (one segment still, or both turning about the axis only with a constant ratio
// of rates) leaves a direction of the axes undetermined and is refused with its figure.
#pragma once

#include "rehab/motion/body_model.h"
#include "rehab/motion/imu_sample.h"
#include "rehab/motion/result.h"

#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <string>

namespace rehab::motion {

struct WalkHeadingParams {
    double minDistanceM = 1.0;
    /// Displacement / path length of the horizontal track; below this the walk was not straight.
    double minStraightness = 0.7;
};

struct WalkHeading {
    /// The walking direction (horizontal, unit) in the pelvis sensor's frame at the end of the
    /// N-pose.
    Eigen::Vector3d forwardInSensor = Eigen::Vector3d::UnitX();
    double distanceM = 0.0;
    double straightness = 0.0;
};

/// Why a walk was refused, for a caller that gives its own advice in its own words (the
/// workstation's calibration wizard): estimateWalkHeading()'s message speaks of a recorded file's
/// walk phase.
enum class WalkRefusal : std::uint8_t {
    TooFewSamples,     ///< under ten pelvis samples after the walk began
    TooShort,          ///< the walk lasted less than half a second
    TooLittleDistance, ///< the pelvis moved less than WalkHeadingParams::minDistanceM
    NotStraight,       ///< displacement / path under WalkHeadingParams::minStraightness
};

struct WalkRefused {
    WalkRefusal reason = WalkRefusal::TooFewSamples;
    double distanceM = 0.0;    ///< the horizontal displacement (where it was measured)
    double straightness = 0.0; ///< displacement / path (where it was measured)
    std::string message;       ///< worded for a recorded file (the CLI's)
};

/// estimateWalkHeading() with the reason of a refusal.
tl::expected<WalkHeading, WalkRefused> measureWalkHeading(std::span<const ImuSample> fromNPoseEnd,
                                                          std::size_t walkStartIndex,
                                                          const Eigen::Vector3d& accAtRestInSensor,
                                                          const Eigen::Vector3d& gyrBias,
                                                          const WalkHeadingParams& params = {});

/// `fromNPoseEnd`: the pelvis node's samples from the end of the N-pose to the end of the walk,
/// `walkStartIndex`: where in them the walk starts; `accAtRestInSensor`: the N-pose's mean
/// accelerometer reading; `gyrBias`: its mean gyroscope reading.
Result<WalkHeading> estimateWalkHeading(std::span<const ImuSample> fromNPoseEnd,
                                        std::size_t walkStartIndex,
                                        const Eigen::Vector3d& accAtRestInSensor,
                                        const Eigen::Vector3d& gyrBias,
                                        const WalkHeadingParams& params = {});

struct HingeAxisParams {
    int maxIterations = 60;
    /// The rates are low-passed (zero phase, 2nd-order Butterworth) at this frequency before the
    /// fit: soft-tissue wobble (2-10 Hz) is no rotation about the joint. 0 turns it off.
    double lowPassHz = 2.5;
    /// Refuse when the residual's rms exceeds this share of the rms rate.
    double maxRelativeResidual = 0.25;
    /// Refuse when the excitation (see above) is below this.
    double minExcitation = 0.08;
    /// The rms rate of each segment must reach this (a still segment says nothing).
    double minRmsRateRadPerS = 0.3;
    /// The joint angle must sweep at least this (peak to peak) during the phase.
    double minFlexionRangeRad = 0.35;
};

struct HingeAxisEstimate {
    Eigen::Vector3d axisInParentSensor = Eigen::Vector3d::UnitZ(); ///< the segments' +z
    Eigen::Vector3d axisInChildSensor = Eigen::Vector3d::UnitZ();
    double residualRmsRadPerS = 0.0;
    double relativeResidual = 0.0;
    double excitation = 0.0;
    double flexionRangeRad = 0.0;
};

/// gyrParent[k] and gyrChild[k] (bias removed) at the same instants, dtS apart; `joint` is one of
/// the knees or elbows (it fixes the signs and names the joint in messages).
Result<HingeAxisEstimate> estimateHingeAxes(std::span<const Eigen::Vector3d> gyrParent,
                                            std::span<const Eigen::Vector3d> gyrChild, double dtS,
                                            Joint joint, const HingeAxisParams& params = {});

} // namespace rehab::motion
