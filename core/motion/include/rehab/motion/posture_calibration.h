// Posture initialisation calibration (the paper's §3.3.1, eq. 1-6): the constant rotation between
// each node's sensor frame and the frame of the segment it is strapped to, q_SegmentFromSensor,
// from a static neutral pose (N-pose) and, where recorded, a functional movement of the segment;
// then the segment attitudes of every instant (eq. 7).
//
// Static pose (eq. 1): in the neutral pose every segment's y axis points up, so the accelerometer's
// mean reading, seen in the sensor frame, is the segment's y axis. Functional movement (eq. 2, 4):
// the segment is turned back and forth about its own z axis, so the principal axis of the gyroscope
// readings is the segment's z axis, its sign fixed by the direction the movement starts in. The
// frame is completed by cross products (eq. 3, 6): x = y x z, with z made orthogonal to y (gravity
// is the better measured of the two). The paper does this for the lower limb; the same two steps
// calibrate every segment (arms, trunk, head) with the movements of docs/formats.md.
//
// Quick N-pose calibration (no functional movement): the segment's whole neutral orientation is
// taken to be the body's, qWorldFromSegment = Rz(heading) * qWorldFromBodyFacingNorth, with the
// body's heading from the pelvis (or thorax) node: from its functional calibration if it has one,
// else from the assumption that its x axis points forward (horizontally projected).
//
// Every step checks its input and refuses with a message a user can act on: the subject moved
// during the static pose, the functional movement was too small or not about one axis.
#pragma once

#include "rehab/motion/body_model.h"
#include "rehab/motion/imu_sample.h"
#include "rehab/motion/movement_calibration.h"
#include "rehab/motion/pose.h"
#include "rehab/motion/raw_recording_data.h"
#include "rehab/motion/result.h"

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace rehab::motion {

struct PostureCalibrationParams {
    /// Standing still: the rms of the gyroscope about its mean (which is the bias) must stay below
    /// this. Sensor noise is ~0.05 deg/s per sample; postural sway of a person standing still is
    /// 0.5-1 deg/s; 4 deg/s is a visible movement.
    double maxStaticGyroRmsRadPerS = 4.0 * 3.14159265358979323846 / 180.0;
    /// Standing still: the direction of gravity must not change by more than this between the
    /// first and the last quarter of the pose.
    double maxStaticTiltChangeRad = 3.0 * 3.14159265358979323846 / 180.0;
    /// Standing still: the accelerometer's norm must stay within this of gravity on average.
    double maxStaticAccNormErrorMPerS2 = 0.5;
    /// A static pose needs at least this long of data.
    double minStaticDurationS = 0.5;
    /// A functional movement must sweep at least this angle about its axis (peak to peak).
    double minFunctionalRangeRad = 20.0 * 3.14159265358979323846 / 180.0;
    /// ... and at least this share of its angular-rate energy must be about the one axis.
    double minFunctionalAxisShare = 0.85;
    /// The axis must lie within this of the horizontal plane of the neutral pose (the segment's z
    /// axis is horizontal when standing).
    double maxAxisTiltFromHorizontalRad = 25.0 * 3.14159265358979323846 / 180.0;
    WalkHeadingParams walk;
    HingeAxisParams hingeAxis;
    /// A functional movement that fails its checks refuses the whole calibration (true), or only
    /// that movement: the node is then calibrated by the N-pose and a note asks to repeat it.
    bool refuseFailedFunctional = true;
};

/// What a static pose shows of one node.
struct StaticPoseStats {
    Eigen::Vector3d meanAccMPerS2 = Eigen::Vector3d::Zero();
    Eigen::Vector3d meanMagMicroT = Eigen::Vector3d::Zero();
    /// The mean gyroscope reading: the node's gyroscope bias while it rests.
    Eigen::Vector3d meanGyrRadPerS = Eigen::Vector3d::Zero();
    double gyroRmsRadPerS = 0.0; ///< rms of the gyroscope about its mean
    double tiltChangeRad = 0.0;
    double durationS = 0.0;
    std::size_t sampleCount = 0;
};

/// Checks that the node stood still and returns its statistics; refuses (naming the segment) when
/// the subject moved.
Result<StaticPoseStats> analyseStaticPose(std::span<const ImuSample> samples, Segment segment,
                                          const PostureCalibrationParams& params = {});

/// What a functional movement shows of one node.
struct FunctionalAxis {
    Eigen::Vector3d axisInSensor = Eigen::Vector3d::UnitZ(); ///< signed: the segment's +z
    double rangeRad = 0.0;  ///< peak-to-peak angle swept about the axis
    double axisShare = 0.0; ///< share of the rate energy about the axis, 0-1
};

/// +1 if the functional movement of the segment starts with a positive rotation about its z axis
/// (shoulder, elbow, hip flexion; ankle dorsiflexion; hand forward), -1 if with a negative one
/// (knee flexion; forward bending of the trunk and the head).
double functionalStartSign(Segment segment);

/// The signed flexion axis of a functional movement (eq. 2, 4), from gyroscope readings with the
/// bias removed; refuses a movement that is too small or not about one axis.
Result<FunctionalAxis> analyseFunctionalMovement(std::span<const ImuSample> samples,
                                                 const Eigen::Vector3d& gyrBiasRadPerS,
                                                 Segment segment,
                                                 const PostureCalibrationParams& params = {});

/// eq. 3 / 6: the mounting from the segment's y axis (up in the neutral pose) and z axis, both
/// seen in the sensor frame. z is made orthogonal to y first.
Eigen::Quaterniond mountingFromAxes(const Eigen::Vector3d& yInSensor,
                                    const Eigen::Vector3d& zInSensor);

/// The mounting of a node whose neutral-pose orientation qWorldFromSensor is known, if the
/// segment's neutral orientation is qWorldFromSegmentNeutral.
Eigen::Quaterniond mountingFromNeutralPose(const Eigen::Quaterniond& qWorldFromSensor,
                                           const Eigen::Quaterniond& qWorldFromSegmentNeutral);

/// The neutral orientation of every segment of a subject facing `headingRad` (0 = north,
/// positive counter-clockwise seen from above, towards west).
Eigen::Quaterniond neutralSegmentOrientation(double headingRad);

/// The heading (as above) of a segment orientation: the direction its x axis points, projected on
/// the horizontal plane.
double headingOfRad(const Eigen::Quaterniond& qWorldFromSegment);

/// The orientation the mean accelerometer and magnetometer readings of a static pose give.
std::optional<Eigen::Quaterniond> orientationFromStaticPose(const StaticPoseStats& stats);

enum class MountingMethod : std::uint8_t {
    Identity,   ///< `# mounting identity`
    NPose,      ///< quick static calibration, heading from the body
    Functional, ///< static pose and functional movement (the paper's procedure)
    Walk,       ///< static pose and the walking direction (the pelvis; movement_calibration.h)
    HingeAxis,  ///< static pose and a hinge axis estimated from free movement (Seel et al. 2014)
};

/// True for mountings whose heading about the segment's vertical comes from a movement (not
/// from the body's heading in the N-pose).
constexpr bool mountingFromMovement(MountingMethod method) {
    return method == MountingMethod::Functional || method == MountingMethod::Walk ||
           method == MountingMethod::HingeAxis;
}

struct NodeMounting {
    NodeId node = 0;
    Segment segment = Segment::Pelvis;
    MountingMethod method = MountingMethod::Identity;
    Eigen::Quaterniond qSegmentFromSensor = Eigen::Quaterniond::Identity();
    /// Gyroscope bias seen in the static pose (zero without one).
    Eigen::Vector3d gyrBiasRadPerS = Eigen::Vector3d::Zero();
    bool hasStaticPose = false;
    /// Functional movements: the angle swept and the share of it about one axis. Walk: the
    /// distance walked (in metres, in functionalRangeRad) and its straightness (in
    /// functionalAxisShare). Hinge axis: the joint's flexion range and the fit's excitation.
    double functionalRangeRad = 0.0;
    double functionalAxisShare = 0.0;
    /// Hinge axis: the fit's residual against the rms rate.
    double hingeRelativeResidual = 0.0;
    /// How far the N-pose orientation of the segment is from the body's neutral orientation (for
    /// identity and functional mountings a check of the pose and the calibration; 0 for N-pose).
    double neutralPoseDeviationRad = 0.0;
};

struct PostureCalibration {
    std::vector<NodeMounting> nodes; ///< in the order of the recording's node list
    double bodyHeadingRad = 0.0;
    /// Remarks a user may want to see (e.g. a node whose pose deviates from the neutral one).
    std::vector<std::string> notes;

    const NodeMounting* find(NodeId id) const;
};

/// The posture calibration of a raw recording from the phases in its header: identity mountings for
/// `# mounting identity`; otherwise the first N-pose phase for every node, and for each node with a
/// functional phase of its segment the paper's static + functional procedure. Then, for segments
/// without a functional phase: a walk phase gives the pelvis's heading (the walking direction) and
/// the knees' flexion axes, a hinge_axis phase the axis of its knee or elbow
/// (movement_calibration.h), each with the N-pose's gravity for the segment's vertical. Refuses a
/// recording with neither an N-pose nor identity mounting, a subject who moved in the N-pose, and
/// functional movements that fail their checks, each with its message.
Result<PostureCalibration> calibratePosture(const RawRecording& recording,
                                            const PostureCalibrationParams& params = {});

/// eq. 7: the segment's attitude from its node's, qWorldFromSegment = qWorldFromSensor *
/// qSensorFromSegment.
inline Eigen::Quaterniond segmentAttitude(const Eigen::Quaterniond& qWorldFromSensor,
                                          const Eigen::Quaterniond& qSegmentFromSensor) {
    return (qWorldFromSensor * qSegmentFromSensor.conjugate()).normalized();
}

/// eq. 10-13 written as the paper writes them: 4x4 transformation matrices Q from each bone to its
/// child, multiplied down the tree from the pelvis. Gives the same points as forwardKinematics()
/// (which composes rotations and offsets); kept as the paper's form and to check it.
SkeletonPoints forwardKinematicsByTransforms(const BodyModel& body, const Pose& pose);

} // namespace rehab::motion
