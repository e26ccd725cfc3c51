// The clinical joint angles: per joint of the body model the named anatomical angles a
// physiotherapist writes down, from the relative rotation of the joint (the paper's eq. 8), with
// their Table 1 activity limits.
//
// Every angle is 0 in the neutral standing pose and signed. The decomposition follows the joint
// coordinate systems of the ISB recommendations (Wu et al. 2002, J Biomech 35:543, for hip, ankle
// and spine; Wu et al. 2005, J Biomech 38:981, for shoulder, elbow and wrist), written in this
// project's segment frames (x anterior, y superior, z to the subject's right):
//
// - Universal joints (spine, neck, shoulders, hips): Cardan sequence Z-X'-Y'' of q_ParentFromChild,
//   R = Rz(a) Rx(b) Ry(c): flexion about the parent's z axis, then ab/adduction (lateral bending)
//   about the floating x axis, then axial rotation about the child's own y axis. This is Wu 2002's
//   sequence for hip and spine; for the shoulder it is the Z-X-Y alternative to Wu 2005's Y-X-Y
//   globe sequence (which is singular in the neutral pose, so useless for 0-based clinical angles);
//   it is singular at 90 deg abduction, where flexion and axial rotation cannot be told apart.
//   Signs: shoulder and hip flexion = +a; spine and neck flexion (bending forward) = -a; abduction
//   = -b on the right side and +b on the left (moving the limb away from the midline is positive on
//   both sides); lateral bending = +b (towards the subject's right positive); internal rotation =
//   +c on the right and -c on the left; spine and neck axial rotation = -c (turning to the
//   subject's right positive).
// - Hinge joints (elbows, knees, ankles, wrists): the twist of q_ParentFromChild about the hinge
//   axis (swing-twist decomposition), which equals the first Cardan angle when the motion is about
//   the axis only and ignores small off-axis motion of soft tissue. Elbow flexion and ankle
//   dorsiflexion are positive rotations about z, knee flexion a negative one; with the palms
//   facing the thighs the right wrist flexes about +x, the left about -x.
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
    ShoulderLFlexion,
    ShoulderLAbduction,
    ShoulderLInternalRotation,
    ShoulderRFlexion,
    ShoulderRAbduction,
    ShoulderRInternalRotation,
    ElbowLFlexion,
    ElbowRFlexion,
    WristLFlexion,
    WristRFlexion,
    HipLFlexion,
    HipLAbduction,
    HipLInternalRotation,
    HipRFlexion,
    HipRAbduction,
    HipRInternalRotation,
    KneeLFlexion,
    KneeRFlexion,
    AnkleLDorsiflexion,
    AnkleRDorsiflexion,
};
inline constexpr std::size_t kAngleChannelCount = 26;

/// Which anatomical movement an angle measures.
enum class AngleKind : std::uint8_t {
    Flexion,        ///< flexion/extension (dorsi/plantar flexion at the ankle)
    Abduction,      ///< abduction/adduction
    LateralBending, ///< lateral bending of the spine or neck
    AxialRotation,  ///< internal/external rotation of a limb, axial rotation of spine or neck
};

struct AngleChannelInfo {
    AngleChannel channel;
    std::string_view name; ///< `<joint>_<side>_<angle>`, e.g. "elbow_r_flexion", "spine_flexion"
    Joint joint;
    AngleKind kind;
    /// Default activity limits (from Table 1, see resources/skeleton/skeleton.txt for how each
    /// angle's limits follow from its joint's row).
    double limitMinRad;
    double limitMaxRad;
};

constexpr std::size_t index(AngleChannel c) {
    return static_cast<std::size_t>(c);
}

const std::array<AngleChannelInfo, kAngleChannelCount>& angleChannelTable();
const AngleChannelInfo& angleChannelInfo(AngleChannel c);
std::optional<AngleChannel> angleChannelFromName(std::string_view name);

using AngleValues = std::array<double, kAngleChannelCount>; ///< radians, by AngleChannel

/// The activity limits of every angle, radians.
struct AngleLimit {
    double minRad = 0.0;
    double maxRad = 0.0;
};
using AngleLimits = std::array<AngleLimit, kAngleChannelCount>;
/// The limits of angleChannelTable().
AngleLimits defaultAngleLimits();

/// The rotation of a joint's child segment relative to its parent, q_ParentFromChild (eq. 8).
Eigen::Quaterniond relativeRotation(const Pose& pose, Joint joint);

/// Cardan angles (a, b, c) of R = Rz(a) Rx(b) Ry(c), b in [-pi/2, pi/2]. At b = +-pi/2 (gimbal
/// lock) c is set to 0 and a carries the whole rotation about the common axis.
Eigen::Vector3d cardanZxyRad(const Eigen::Quaterniond& q);

/// Every clinical angle of a pose, radians, by AngleChannel.
AngleValues clinicalAngles(const Pose& pose);

/// How far past a limit an angle must go to be flagged: the measurement uncertainty of the system
/// (its accuracy targets are 1-3 deg), so that a joint resting at a limit of 0 (an extended knee,
/// a hanging arm) is not flagged for its noise.
inline constexpr double kLimitToleranceRad = 3.0 * 3.14159265358979323846 / 180.0;

/// True if the angle lies further than kLimitToleranceRad outside its limits (a non-finite angle
/// is never flagged).
inline bool isOutOfRange(double angleRad, const AngleLimit& limit) {
    return angleRad < limit.minRad - kLimitToleranceRad ||
           angleRad > limit.maxRad + kLimitToleranceRad;
}

/// A change of a range of motion is given in percent only when the range before was at least this
/// wide. Below it the percentage mostly measures noise: with angles accurate to 1-3 deg, a joint
/// that barely moved (0.1 deg before, 0.13 deg after) would read "+30 %". The change in degrees
/// is always given.
inline constexpr double kMinRangeForRelativeChangeDeg = 5.0;

} // namespace rehab::motion
