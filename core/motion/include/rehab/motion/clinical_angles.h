// The clinical joint angles: every motion of a standard goniometry table (AAOS 1965 / Norkin &
// White) from the relative rotation of the joint's two segments (the paper's eq. 8), with the
// paper's Table 1 activity limits and the published normal ranges (normative_ranges.h).
//
// Every angle is 0 in the neutral standing pose (arms hanging, palms facing the thighs) and signed:
// positive in the direction its channel is named after (flexion, abduction, internal rotation,
// pronation, radial deviation, varus, inversion, bending or turning to the subject's right),
// negative in the opposite one (extension, adduction, external rotation, supination, ulnar
// deviation, valgus, eversion, to the left). AngleChannelInfo names both directions, so one signed
// channel gives both peaks ("hip extension 12 deg", "hip flexion 95 deg"). Segment frames: x
// anterior, y superior, z to the subject's right. A left-side joint is mirrored into a right-side
// one (R -> M R M, M = diag(1, 1, -1)) before its angles are taken, so both sides share one
// definition and its signs. docs/angles.md lists every motion with its nodes and pose.
//
// - Spine, neck, hip, knee, ankle: Cardan sequence Z-X'-Y'' of q_ParentFromChild (Wu et al. 2002,
//   J Biomech 35:543): flexion about the parent's z axis, then ab/adduction (lateral bending, knee
//   varus/valgus, ankle inversion/eversion) about the floating x axis, then axial rotation about
//   the child's y axis. Singular only at 90 deg of the second angle, which these joints do not
//   reach. Knee varus/valgus and rotation are marked secondary: a knee moves a few degrees that
//   way, less than the soft-tissue motion of the sensors, so they are shown as less reliable.
// - Elbow and forearm: Z-X'-Y'' of q_UpperArmFromForearm (Wu et al. 2005, J Biomech 38:981, elbow):
//   flexion about z, then the carrying angle (not reported), then pronation/supination as the
//   forearm node's twist about its own long axis. Pronation/supination needs a forearm node: the
//   hand node does not stand in for it.
// - Wrist: X-Z'-Y'' of q_ForearmFromHand: with the palms facing the thighs the wrist flexes about
//   the forearm's x axis, then deviates radially (towards the thumb, anterior) about z.
// - Shoulder: the thoracohumeral rotation (humerus relative to thorax, Wu et al. 2005, §2.4),
//   read from the humerus's long axis d (pointing distally, in the thorax frame) and its twist:
//   * elevation: the angle between d and the thorax's downward axis, 0-180 deg, always defined. It
//     is the second angle of ISB's Y-X'-Y'' (plane of elevation, elevation, axial rotation).
//   * plane of elevation: ISB's first angle, the azimuth of d about the thorax's vertical axis, 0
//     in the frontal plane (abduction), +90 deg forward (flexion), -90 deg backward; kept in
//     [-135, 225) deg so that horizontal adduction across the body stays continuous. Not defined
//     (NaN) within 15 deg of the vertical, where the azimuth of a vertical arm has no meaning.
//   * flexion/extension: the arm's elevation in the sagittal plane, the angle of d's projection
//     onto it from the downward axis, kept in [-150, 210) deg (continuous through 90 and 180 deg).
//     Defined while the arm is nearer the sagittal plane than the frontal one (|d_x| >= |d_z|) or
//     within 15 deg of the vertical, NaN otherwise (abduction then reads the arm).
//   * abduction/adduction: the same in the frontal plane (|d_z| >= |d_x| or near the vertical).
//     Together every arm position has flexion or abduction, and elevation always; in between
//     (scaption, 30-40 deg from the frontal plane) the elevation is the clinical number.
//   * horizontal abduction/adduction: the arm's movement in the transverse plane from the frontal
//     plane (AAOS: 0 at 90 deg of abduction), i.e. minus the plane of elevation; defined while the
//     arm is within 45 deg of horizontal (elevation 45-135 deg).
//   * internal/external rotation: the humerus's twist about its long axis relative to the position
//     the arm reaches from the neutral pose by the shortest (single-axis) swing. With the arm at
//     the side, at 90 deg of abduction and at 90 deg of flexion this is exactly the goniometric
//     rotation (forearm forward at 90 deg of elbow flexion = 0). It equals ISB's plane of elevation
//     plus axial rotation, which unlike ISB's third angle alone stays defined at 0 deg of elevation
//     (Y-X'-Y'' is singular there, Doorenbosch et al. 2003, J Biomech 36:1121; Senk & Cheze 2006,
//     Clin Biomech 21:S3). Not defined above 135 deg of elevation: towards the vertical the
//     shortest swing loses its direction and sensor error is amplified (by tan(elevation / 2)).
//   Every shoulder readout is continuous wherever it is defined; the old Cardan Z-X'-Y'' folded
//   back above 90 deg of abduction.
#pragma once

#include "rehab/motion/body_model.h"
#include "rehab/motion/pose.h"

#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace rehab::motion {

enum class AngleChannel : std::uint8_t {
    SpineFlexion,
    SpineLateralBending,
    SpineAxialRotation,
    NeckFlexion,
    NeckLateralBending,
    NeckAxialRotation,
    ShoulderLElevation,
    ShoulderLPlaneOfElevation,
    ShoulderLFlexion,
    ShoulderLAbduction,
    ShoulderLHorizontalAbduction,
    ShoulderLInternalRotation,
    ShoulderRElevation,
    ShoulderRPlaneOfElevation,
    ShoulderRFlexion,
    ShoulderRAbduction,
    ShoulderRHorizontalAbduction,
    ShoulderRInternalRotation,
    ElbowLFlexion,
    ElbowRFlexion,
    ForearmLPronation,
    ForearmRPronation,
    WristLFlexion,
    WristLRadialDeviation,
    WristRFlexion,
    WristRRadialDeviation,
    HipLFlexion,
    HipLAbduction,
    HipLInternalRotation,
    HipRFlexion,
    HipRAbduction,
    HipRInternalRotation,
    KneeLFlexion,
    KneeLVarus,
    KneeLInternalRotation,
    KneeRFlexion,
    KneeRVarus,
    KneeRInternalRotation,
    AnkleLDorsiflexion,
    AnkleLInversion,
    AnkleRDorsiflexion,
    AnkleRInversion,
};
inline constexpr std::size_t kAngleChannelCount = 42;

/// Which anatomical movement an angle measures.
enum class AngleKind : std::uint8_t {
    Flexion,             ///< flexion/extension (dorsi/plantar flexion at the ankle)
    Abduction,           ///< abduction/adduction
    LateralBending,      ///< lateral bending of the spine or neck
    AxialRotation,       ///< internal/external rotation of a limb, axial rotation of spine or neck
    Elevation,           ///< shoulder elevation, 0-180 deg in any plane
    PlaneOfElevation,    ///< the plane the arm is raised in (0 frontal, 90 deg sagittal)
    HorizontalAbduction, ///< shoulder horizontal abduction/adduction
    Pronation,           ///< forearm pronation/supination
    Deviation,           ///< wrist radial/ulnar deviation
    Varus,               ///< knee varus/valgus
    Inversion,           ///< ankle inversion/eversion
};

struct AngleChannelInfo {
    AngleChannel channel;
    std::string_view name; ///< `<joint>_<side>_<angle>`, e.g. "elbow_r_flexion", "spine_flexion"
    Joint joint;           ///< the joint whose two segments (and nodes) the angle needs
    AngleKind kind;
    /// The paper's activity limits (Table 1, see resources/skeleton/skeleton.txt for how each
    /// angle's limits follow from its joint's row). Flags use the normal ranges instead
    /// (defaultAngleLimits()).
    double limitMinRad;
    double limitMaxRad;
    std::string_view positiveName; ///< the movement of positive values, e.g. "flexion"
    std::string_view negativeName; ///< the movement of negative values, e.g. "extension"
    /// Less reliable: the movement is small next to the soft-tissue motion of the sensors (knee
    /// varus/valgus and rotation); shown as secondary.
    bool secondary = false;
};

constexpr std::size_t index(AngleChannel c) {
    return static_cast<std::size_t>(c);
}

const std::array<AngleChannelInfo, kAngleChannelCount>& angleChannelTable();
const AngleChannelInfo& angleChannelInfo(AngleChannel c);
std::optional<AngleChannel> angleChannelFromName(std::string_view name);

using AngleValues = std::array<double, kAngleChannelCount>; ///< radians, by AngleChannel

/// The limits of an angle, radians. A NaN bound is no bound (a direction without a published
/// normal value is never flagged).
struct AngleLimit {
    double minRad = 0.0;
    double maxRad = 0.0;
};
using AngleLimits = std::array<AngleLimit, kAngleChannelCount>;
/// The limits flags use unless a clinician sets others: the published normal ranges of adults
/// (normative_ranges.h, resources/normative/rom_normative.txt).
AngleLimits defaultAngleLimits();
/// The paper's Table 1 activity limits of angleChannelTable() (shown as such, not used to flag).
AngleLimits tableOneAngleLimits();

/// The rotation of a joint's child segment relative to its parent, q_ParentFromChild (eq. 8).
Eigen::Quaterniond relativeRotation(const Pose& pose, Joint joint);

/// Cardan angles (a, b, c) of R = Ri(a) Rj(b) Rk(c) about the distinct frame axes i, j, k (0 = x,
/// 1 = y, 2 = z), b in [-pi/2, pi/2]. At b = +-pi/2 (gimbal lock) c is set to 0 and a carries the
/// whole rotation about the common axis.
Eigen::Vector3d cardanRad(const Eigen::Quaterniond& q, int i, int j, int k);
/// cardanRad(q, 2, 0, 1): R = Rz(a) Rx(b) Ry(c).
Eigen::Vector3d cardanZxyRad(const Eigen::Quaterniond& q);

/// The thoracohumeral readouts of one shoulder (see the header comment), radians; NaN where a
/// readout is not defined.
struct ShoulderAngles {
    double elevationRad = 0.0;
    double planeOfElevationRad = 0.0;
    double flexionRad = 0.0;
    double abductionRad = 0.0;
    double horizontalAbductionRad = 0.0;
    double internalRotationRad = 0.0;
};
/// The readouts of q_ThoraxFromHumerus of a right shoulder (mirror a left one first).
ShoulderAngles rightShoulderAngles(const Eigen::Quaterniond& qThoraxFromHumerus);
/// The mirror image of a rotation in the sagittal plane (z -> -z): a left joint's rotation as the
/// right one's.
Eigen::Quaterniond mirroredSagittally(const Eigen::Quaterniond& q);

/// Every clinical angle of a pose, radians, by AngleChannel.
AngleValues clinicalAngles(const Pose& pose);

/// How far past a limit an angle must go to be flagged: the measurement uncertainty of the system
/// (its accuracy targets are 1-3 deg), so that a joint resting at a limit of 0 (an extended knee,
/// a hanging arm) is not flagged for its noise.
inline constexpr double kLimitToleranceRad = 3.0 * 3.14159265358979323846 / 180.0;

/// True if the angle lies further than kLimitToleranceRad outside its limits (a non-finite angle
/// is never flagged, nor is a direction whose bound is NaN: no published normal value).
inline bool isOutOfRange(double angleRad, const AngleLimit& limit) {
    return angleRad < limit.minRad - kLimitToleranceRad ||
           angleRad > limit.maxRad + kLimitToleranceRad;
}

/// A change of a range of motion is given in percent only when the range before was at least this
/// wide. Below it the percentage mostly measures noise: with angles accurate to 1-3 deg, a joint
/// that barely moved (0.1 deg before, 0.13 deg after) would read "+30 %". The change in degrees
/// is always given.
inline constexpr double kMinRangeForRelativeChangeDeg = 5.0;
/// Whether a range of motion shows a movement rather than a joint held still (noise and sway):
/// the rule the comparisons, the report and its headline share.
inline constexpr bool isMovementRange(double rangeDeg) {
    return rangeDeg >= kMinRangeForRelativeChangeDeg;
}

/// How one angle was exercised in two sessions set side by side.
enum class PairedMovement {
    Unknown = 0,    ///< the zero value; pairedMovement() never returns it
    HeldStill,      ///< held still (or not measured) in both: nothing to compare
    Both,           ///< moved in both: a change between them compares like with like
    OneSessionOnly, ///< moved in one, not measured or held still in the other: "not performed"
};

/// The rule Compare, the report's table and the headline share (issue 20): an angle's ranges in
/// the session before and after, nullopt where that session did not measure it.
inline constexpr PairedMovement pairedMovement(std::optional<double> beforeRangeDeg,
                                               std::optional<double> afterRangeDeg) {
    const bool before = beforeRangeDeg && isMovementRange(*beforeRangeDeg);
    const bool after = afterRangeDeg && isMovementRange(*afterRangeDeg);
    if (before && after) {
        return PairedMovement::Both;
    }
    return before || after ? PairedMovement::OneSessionOnly : PairedMovement::HeldStill;
}

} // namespace rehab::motion
