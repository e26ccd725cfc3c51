// The clinical angle table and the decomposition of joint rotations into anatomical angles (see the
// header for the sequences and signs and why).
#include "rehab/motion/clinical_angles.h"

#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/units.h"

#include <algorithm>
#include <cmath>

namespace rehab::motion {
namespace {

// Limits: Table 1 gives one range per joint, 0 to X degrees. The joint's flexion (and the limb's
// abduction, which like flexion starts at the neutral pose and moves one way) takes [0, X]
// literally; the side-to-side movements (lateral bending, axial rotation), which go both ways from
// neutral, take [-X, X]. resources/skeleton/skeleton.txt carries the same numbers and may be edited
// per patient.
constexpr AngleChannelInfo row(AngleChannel c, std::string_view name, Joint j, AngleKind kind,
                               double minDeg, double maxDeg) {
    return {c, name, j, kind, degToRad(minDeg), degToRad(maxDeg)};
}

constexpr std::array<AngleChannelInfo, kAngleChannelCount> kChannels{{
    row(AngleChannel::SpineFlexion, "spine_flexion", Joint::Spine, AngleKind::Flexion, 0, 50),
    row(AngleChannel::SpineLateralBending, "spine_lateral_bending", Joint::Spine,
        AngleKind::LateralBending, -50, 50),
    row(AngleChannel::SpineAxialRotation, "spine_axial_rotation", Joint::Spine,
        AngleKind::AxialRotation, -50, 50),
    row(AngleChannel::NeckFlexion, "neck_flexion", Joint::Cervical, AngleKind::Flexion, 0, 70),
    row(AngleChannel::NeckLateralBending, "neck_lateral_bending", Joint::Cervical,
        AngleKind::LateralBending, -70, 70),
    row(AngleChannel::NeckAxialRotation, "neck_axial_rotation", Joint::Cervical,
        AngleKind::AxialRotation, -70, 70),
    row(AngleChannel::ShoulderLFlexion, "shoulder_l_flexion", Joint::ShoulderL, AngleKind::Flexion,
        0, 180),
    row(AngleChannel::ShoulderLAbduction, "shoulder_l_abduction", Joint::ShoulderL,
        AngleKind::Abduction, 0, 180),
    row(AngleChannel::ShoulderLInternalRotation, "shoulder_l_internal_rotation", Joint::ShoulderL,
        AngleKind::AxialRotation, -180, 180),
    row(AngleChannel::ShoulderRFlexion, "shoulder_r_flexion", Joint::ShoulderR, AngleKind::Flexion,
        0, 180),
    row(AngleChannel::ShoulderRAbduction, "shoulder_r_abduction", Joint::ShoulderR,
        AngleKind::Abduction, 0, 180),
    row(AngleChannel::ShoulderRInternalRotation, "shoulder_r_internal_rotation", Joint::ShoulderR,
        AngleKind::AxialRotation, -180, 180),
    row(AngleChannel::ElbowLFlexion, "elbow_l_flexion", Joint::ElbowL, AngleKind::Flexion, 0, 145),
    row(AngleChannel::ElbowRFlexion, "elbow_r_flexion", Joint::ElbowR, AngleKind::Flexion, 0, 145),
    row(AngleChannel::WristLFlexion, "wrist_l_flexion", Joint::WristL, AngleKind::Flexion, 0, 80),
    row(AngleChannel::WristRFlexion, "wrist_r_flexion", Joint::WristR, AngleKind::Flexion, 0, 80),
    row(AngleChannel::HipLFlexion, "hip_l_flexion", Joint::HipL, AngleKind::Flexion, 0, 180),
    row(AngleChannel::HipLAbduction, "hip_l_abduction", Joint::HipL, AngleKind::Abduction, 0, 180),
    row(AngleChannel::HipLInternalRotation, "hip_l_internal_rotation", Joint::HipL,
        AngleKind::AxialRotation, -180, 180),
    row(AngleChannel::HipRFlexion, "hip_r_flexion", Joint::HipR, AngleKind::Flexion, 0, 180),
    row(AngleChannel::HipRAbduction, "hip_r_abduction", Joint::HipR, AngleKind::Abduction, 0, 180),
    row(AngleChannel::HipRInternalRotation, "hip_r_internal_rotation", Joint::HipR,
        AngleKind::AxialRotation, -180, 180),
    row(AngleChannel::KneeLFlexion, "knee_l_flexion", Joint::KneeL, AngleKind::Flexion, 0, 140),
    row(AngleChannel::KneeRFlexion, "knee_r_flexion", Joint::KneeR, AngleKind::Flexion, 0, 140),
    row(AngleChannel::AnkleLDorsiflexion, "ankle_l_dorsiflexion", Joint::AnkleL, AngleKind::Flexion,
        0, 45),
    row(AngleChannel::AnkleRDorsiflexion, "ankle_r_dorsiflexion", Joint::AnkleR, AngleKind::Flexion,
        0, 45),
}};

constexpr bool channelTableIsConsistent() {
    for (std::size_t i = 0; i < kAngleChannelCount; ++i) {
        if (index(kChannels[i].channel) != i) {
            return false;
        }
    }
    return true;
}
static_assert(channelTableIsConsistent());

/// +1 for joints on the subject's right, -1 on the left, +1 for the midline joints.
double sideSign(Joint j) {
    switch (j) {
    case Joint::ShoulderL:
    case Joint::ElbowL:
    case Joint::WristL:
    case Joint::HipL:
    case Joint::KneeL:
    case Joint::AnkleL:
        return -1.0;
    default:
        return 1.0;
    }
}

/// The three angles of a universal joint in channel order (flexion, ab/adduction or lateral
/// bending, axial rotation) with the signs of the header.
Eigen::Vector3d universalAngles(const Pose& pose, Joint joint) {
    const Eigen::Vector3d zxy = cardanZxyRad(relativeRotation(pose, joint));
    if (joint == Joint::Spine || joint == Joint::Cervical) {
        return {-zxy[0], zxy[1], -zxy[2]};
    }
    const double side = sideSign(joint);
    return {zxy[0], -side * zxy[1], side * zxy[2]};
}

} // namespace

const std::array<AngleChannelInfo, kAngleChannelCount>& angleChannelTable() {
    return kChannels;
}

const AngleChannelInfo& angleChannelInfo(AngleChannel c) {
    return kChannels[index(c)];
}

std::optional<AngleChannel> angleChannelFromName(std::string_view name) {
    for (const AngleChannelInfo& info : kChannels) {
        if (info.name == name) {
            return info.channel;
        }
    }
    return std::nullopt;
}

AngleLimits defaultAngleLimits() {
    AngleLimits limits{};
    for (const AngleChannelInfo& info : kChannels) {
        limits[index(info.channel)] = {info.limitMinRad, info.limitMaxRad};
    }
    return limits;
}

Eigen::Quaterniond relativeRotation(const Pose& pose, Joint joint) {
    const JointInfo& info = jointInfo(joint);
    return pose.qWorldFromSegment[index(info.parent)].conjugate() *
           pose.qWorldFromSegment[index(info.child)];
}

Eigen::Vector3d cardanZxyRad(const Eigen::Quaterniond& q) {
    // R = Rz(a) Rx(b) Ry(c) has third row (-cos b sin c, sin b, cos b cos c) and second column
    // (-sin a cos b, cos a cos b, sin b).
    const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
    const double sinB = std::clamp(r(2, 1), -1.0, 1.0);
    const double cosB = std::hypot(r(2, 0), r(2, 2));
    // Below this cos b the other two angles are numerically meaningless (1e-10 rad of the pose
    // moves them by ~1 rad); at the lock Rz(a) Rx(+-pi/2) has first column (cos a, sin a, 0).
    constexpr double kGimbalLockCos = 1e-9;
    const double b = std::atan2(sinB, cosB);
    if (cosB < kGimbalLockCos) {
        return {std::atan2(r(1, 0), r(0, 0)), b, 0.0};
    }
    return {std::atan2(-r(0, 1), r(1, 1)), b, std::atan2(-r(2, 0), r(2, 2))};
}

AngleValues clinicalAngles(const Pose& pose) {
    AngleValues angles{};
    auto set = [&](AngleChannel c, double value) {
        angles[index(c)] = value;
    };
    auto setUniversal = [&](Joint j, AngleChannel flexion, AngleChannel second,
                            AngleChannel third) {
        const Eigen::Vector3d a = universalAngles(pose, j);
        set(flexion, a[0]);
        set(second, a[1]);
        set(third, a[2]);
    };
    setUniversal(Joint::Spine, AngleChannel::SpineFlexion, AngleChannel::SpineLateralBending,
                 AngleChannel::SpineAxialRotation);
    setUniversal(Joint::Cervical, AngleChannel::NeckFlexion, AngleChannel::NeckLateralBending,
                 AngleChannel::NeckAxialRotation);
    setUniversal(Joint::ShoulderL, AngleChannel::ShoulderLFlexion, AngleChannel::ShoulderLAbduction,
                 AngleChannel::ShoulderLInternalRotation);
    setUniversal(Joint::ShoulderR, AngleChannel::ShoulderRFlexion, AngleChannel::ShoulderRAbduction,
                 AngleChannel::ShoulderRInternalRotation);
    setUniversal(Joint::HipL, AngleChannel::HipLFlexion, AngleChannel::HipLAbduction,
                 AngleChannel::HipLInternalRotation);
    setUniversal(Joint::HipR, AngleChannel::HipRFlexion, AngleChannel::HipRAbduction,
                 AngleChannel::HipRInternalRotation);

    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
    auto hinge = [&](Joint j, const Eigen::Vector3d& axis, double sign) {
        return sign * twistAngleRad(relativeRotation(pose, j), axis);
    };
    set(AngleChannel::ElbowLFlexion, hinge(Joint::ElbowL, z, 1.0));
    set(AngleChannel::ElbowRFlexion, hinge(Joint::ElbowR, z, 1.0));
    set(AngleChannel::WristLFlexion, hinge(Joint::WristL, -x, 1.0));
    set(AngleChannel::WristRFlexion, hinge(Joint::WristR, x, 1.0));
    set(AngleChannel::KneeLFlexion, hinge(Joint::KneeL, z, -1.0));
    set(AngleChannel::KneeRFlexion, hinge(Joint::KneeR, z, -1.0));
    set(AngleChannel::AnkleLDorsiflexion, hinge(Joint::AnkleL, z, 1.0));
    set(AngleChannel::AnkleRDorsiflexion, hinge(Joint::AnkleR, z, 1.0));
    return angles;
}

} // namespace rehab::motion
