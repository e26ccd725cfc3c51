// The clinical angle table and the decomposition of joint rotations into anatomical angles (see the
// header for the sequences and signs and why).
#include "rehab/motion/clinical_angles.h"

#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/units.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

namespace rehab::motion {
namespace {

// Limits: Table 1 gives one range per joint, 0 to X degrees. The joint's flexion, the limb's
// abduction and the shoulder's elevation, which start at the neutral pose and move one way, take
// [0, X] literally; the movements that go both ways from neutral take [-X, X], and so do the
// motions Table 1 has no row for (pronation, deviation, varus, inversion, horizontal abduction, the
// plane of elevation), from their joint's row. These are the paper's limits, shown as such; flags
// use the normal ranges (normative_ranges.h).
constexpr AngleChannelInfo row(AngleChannel c, std::string_view name, Joint j, AngleKind kind,
                               double minDeg, double maxDeg, std::string_view positive,
                               std::string_view negative, bool secondary = false) {
    return {c, name, j, kind, degToRad(minDeg), degToRad(maxDeg), positive, negative, secondary};
}

using C = AngleChannel;
using K = AngleKind;

constexpr std::array<AngleChannelInfo, kAngleChannelCount> kChannels{{
    row(C::SpineFlexion, "spine_flexion", Joint::Spine, K::Flexion, 0, 50, "flexion", "extension"),
    row(C::SpineLateralBending, "spine_lateral_bending", Joint::Spine, K::LateralBending, -50, 50,
        "lateral bending right", "lateral bending left"),
    row(C::SpineAxialRotation, "spine_axial_rotation", Joint::Spine, K::AxialRotation, -50, 50,
        "rotation right", "rotation left"),
    row(C::NeckFlexion, "neck_flexion", Joint::Cervical, K::Flexion, 0, 70, "flexion", "extension"),
    row(C::NeckLateralBending, "neck_lateral_bending", Joint::Cervical, K::LateralBending, -70, 70,
        "lateral bending right", "lateral bending left"),
    row(C::NeckAxialRotation, "neck_axial_rotation", Joint::Cervical, K::AxialRotation, -70, 70,
        "rotation right", "rotation left"),
    row(C::ShoulderLElevation, "shoulder_l_elevation", Joint::ShoulderL, K::Elevation, 0, 180,
        "elevation", ""),
    row(C::ShoulderLPlaneOfElevation, "shoulder_l_plane_of_elevation", Joint::ShoulderL,
        K::PlaneOfElevation, -180, 180, "plane of elevation forward", "plane of elevation back"),
    row(C::ShoulderLFlexion, "shoulder_l_flexion", Joint::ShoulderL, K::Flexion, 0, 180, "flexion",
        "extension"),
    row(C::ShoulderLAbduction, "shoulder_l_abduction", Joint::ShoulderL, K::Abduction, 0, 180,
        "abduction", "adduction"),
    row(C::ShoulderLHorizontalAbduction, "shoulder_l_horizontal_abduction", Joint::ShoulderL,
        K::HorizontalAbduction, -180, 180, "horizontal abduction", "horizontal adduction"),
    row(C::ShoulderLInternalRotation, "shoulder_l_internal_rotation", Joint::ShoulderL,
        K::AxialRotation, -180, 180, "internal rotation", "external rotation"),
    row(C::ShoulderRElevation, "shoulder_r_elevation", Joint::ShoulderR, K::Elevation, 0, 180,
        "elevation", ""),
    row(C::ShoulderRPlaneOfElevation, "shoulder_r_plane_of_elevation", Joint::ShoulderR,
        K::PlaneOfElevation, -180, 180, "plane of elevation forward", "plane of elevation back"),
    row(C::ShoulderRFlexion, "shoulder_r_flexion", Joint::ShoulderR, K::Flexion, 0, 180, "flexion",
        "extension"),
    row(C::ShoulderRAbduction, "shoulder_r_abduction", Joint::ShoulderR, K::Abduction, 0, 180,
        "abduction", "adduction"),
    row(C::ShoulderRHorizontalAbduction, "shoulder_r_horizontal_abduction", Joint::ShoulderR,
        K::HorizontalAbduction, -180, 180, "horizontal abduction", "horizontal adduction"),
    row(C::ShoulderRInternalRotation, "shoulder_r_internal_rotation", Joint::ShoulderR,
        K::AxialRotation, -180, 180, "internal rotation", "external rotation"),
    row(C::ElbowLFlexion, "elbow_l_flexion", Joint::ElbowL, K::Flexion, 0, 145, "flexion",
        "extension"),
    row(C::ElbowRFlexion, "elbow_r_flexion", Joint::ElbowR, K::Flexion, 0, 145, "flexion",
        "extension"),
    row(C::ForearmLPronation, "forearm_l_pronation", Joint::ElbowL, K::Pronation, -145, 145,
        "pronation", "supination"),
    row(C::ForearmRPronation, "forearm_r_pronation", Joint::ElbowR, K::Pronation, -145, 145,
        "pronation", "supination"),
    row(C::WristLFlexion, "wrist_l_flexion", Joint::WristL, K::Flexion, 0, 80, "flexion",
        "extension"),
    row(C::WristLRadialDeviation, "wrist_l_radial_deviation", Joint::WristL, K::Deviation, -80, 80,
        "radial deviation", "ulnar deviation"),
    row(C::WristRFlexion, "wrist_r_flexion", Joint::WristR, K::Flexion, 0, 80, "flexion",
        "extension"),
    row(C::WristRRadialDeviation, "wrist_r_radial_deviation", Joint::WristR, K::Deviation, -80, 80,
        "radial deviation", "ulnar deviation"),
    row(C::HipLFlexion, "hip_l_flexion", Joint::HipL, K::Flexion, 0, 180, "flexion", "extension"),
    row(C::HipLAbduction, "hip_l_abduction", Joint::HipL, K::Abduction, 0, 180, "abduction",
        "adduction"),
    row(C::HipLInternalRotation, "hip_l_internal_rotation", Joint::HipL, K::AxialRotation, -180,
        180, "internal rotation", "external rotation"),
    row(C::HipRFlexion, "hip_r_flexion", Joint::HipR, K::Flexion, 0, 180, "flexion", "extension"),
    row(C::HipRAbduction, "hip_r_abduction", Joint::HipR, K::Abduction, 0, 180, "abduction",
        "adduction"),
    row(C::HipRInternalRotation, "hip_r_internal_rotation", Joint::HipR, K::AxialRotation, -180,
        180, "internal rotation", "external rotation"),
    row(C::KneeLFlexion, "knee_l_flexion", Joint::KneeL, K::Flexion, 0, 140, "flexion",
        "extension"),
    row(C::KneeLVarus, "knee_l_varus", Joint::KneeL, K::Varus, -140, 140, "varus", "valgus", true),
    row(C::KneeLInternalRotation, "knee_l_internal_rotation", Joint::KneeL, K::AxialRotation, -140,
        140, "internal rotation", "external rotation", true),
    row(C::KneeRFlexion, "knee_r_flexion", Joint::KneeR, K::Flexion, 0, 140, "flexion",
        "extension"),
    row(C::KneeRVarus, "knee_r_varus", Joint::KneeR, K::Varus, -140, 140, "varus", "valgus", true),
    row(C::KneeRInternalRotation, "knee_r_internal_rotation", Joint::KneeR, K::AxialRotation, -140,
        140, "internal rotation", "external rotation", true),
    row(C::AnkleLDorsiflexion, "ankle_l_dorsiflexion", Joint::AnkleL, K::Flexion, 0, 45,
        "dorsiflexion", "plantarflexion"),
    row(C::AnkleLInversion, "ankle_l_inversion", Joint::AnkleL, K::Inversion, -45, 45, "inversion",
        "eversion"),
    row(C::AnkleRDorsiflexion, "ankle_r_dorsiflexion", Joint::AnkleR, K::Flexion, 0, 45,
        "dorsiflexion", "plantarflexion"),
    row(C::AnkleRInversion, "ankle_r_inversion", Joint::AnkleR, K::Inversion, -45, 45, "inversion",
        "eversion"),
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


/// Below this angle from the vertical the arm's azimuth (plane of elevation) is not defined.
constexpr double kVerticalConeRad = degToRad(15.0);
/// Horizontal abduction is read while the arm is within this of the horizontal.
constexpr double kHorizontalBandRad = degToRad(45.0);
/// Internal/external rotation is read up to this elevation.
constexpr double kMaxRotationElevationRad = degToRad(135.0);

/// `angleRad` moved by whole turns into [lowRad, lowRad + 2 pi).
double wrapFrom(double angleRad, double lowRad) {
    double a = std::fmod(angleRad - lowRad, 2.0 * kPi);
    if (a < 0.0) {
        a += 2.0 * kPi;
    }
    return a + lowRad;
}

bool isLeft(Joint j) {
    switch (j) {
    case Joint::ShoulderL:
    case Joint::ElbowL:
    case Joint::WristL:
    case Joint::HipL:
    case Joint::KneeL:
    case Joint::AnkleL:
        return true;
    default:
        return false;
    }
}

/// q_ParentFromChild of a joint, a left joint mirrored into a right one.
Eigen::Quaterniond rightSideRotation(const Pose& pose, Joint joint) {
    const Eigen::Quaterniond q = relativeRotation(pose, joint);
    return isLeft(joint) ? mirroredSagittally(q) : q;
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

AngleLimits tableOneAngleLimits() {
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

Eigen::Quaterniond mirroredSagittally(const Eigen::Quaterniond& q) {
    // M R M with M = diag(1, 1, -1): the rotation axis (an axial vector) maps to -M axis =
    // (-x, -y, z), the angle is kept; as a quaternion (w, -x, -y, z).
    return Eigen::Quaterniond(q.w(), -q.x(), -q.y(), q.z());
}

Eigen::Vector3d cardanRad(const Eigen::Quaterniond& q, int i, int j, int k) {
    // For R = Ri(a) Rj(b) Rk(c) with e = +1 for a cyclic (i, j, k) and -1 otherwise:
    // R(i, k) = e sin b, and (R(j, k), R(k, k)) = cos b (-e sin a, cos a),
    // (R(i, j), R(i, i)) = cos b (-e sin c, cos c).
    const double e = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
    const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
    const double sinB = std::clamp(e * r(i, k), -1.0, 1.0);
    const double cosB = std::hypot(r(i, i), r(i, j));
    // Below this cos b the other two angles are numerically meaningless (1e-10 rad of the pose
    // moves them by ~1 rad); at the lock Ri(a) Rj(+-pi/2) keeps (R(k, j), R(j, j)) =
    // (e sin a, cos a).
    constexpr double kGimbalLockCos = 1e-9;
    const double b = std::atan2(sinB, cosB);
    if (cosB < kGimbalLockCos) {
        return {std::atan2(e * r(k, j), r(j, j)), b, 0.0};
    }
    return {std::atan2(-e * r(j, k), r(k, k)), b, std::atan2(-e * r(i, j), r(i, i))};
}

Eigen::Vector3d cardanZxyRad(const Eigen::Quaterniond& q) {
    return cardanRad(q, 2, 0, 1);
}

ShoulderAngles rightShoulderAngles(const Eigen::Quaterniond& qThoraxFromHumerus) {
    const Eigen::Quaterniond q = qThoraxFromHumerus.normalized();
    // The humerus's long axis, pointing distally (its -y), in the thorax frame.
    const Eigen::Vector3d d = q * Eigen::Vector3d(0.0, -1.0, 0.0);
    const double horizontal = std::hypot(d.x(), d.z());
    ShoulderAngles out;
    out.elevationRad = std::atan2(horizontal, -d.y());
    const bool nearVertical =
        out.elevationRad < kVerticalConeRad || out.elevationRad > kPi - kVerticalConeRad;
    const double plane = wrapFrom(std::atan2(d.x(), d.z()), degToRad(-135.0));
    out.planeOfElevationRad = nearVertical ? kNaN : plane;
    const bool sagittal = std::abs(d.x()) >= std::abs(d.z());
    const bool frontal = std::abs(d.z()) >= std::abs(d.x());
    out.flexionRad =
        sagittal || nearVertical ? wrapFrom(std::atan2(d.x(), -d.y()), degToRad(-150.0)) : kNaN;
    out.abductionRad =
        frontal || nearVertical ? wrapFrom(std::atan2(d.z(), -d.y()), degToRad(-150.0)) : kNaN;
    out.horizontalAbductionRad =
        std::abs(out.elevationRad - kPi / 2.0) <= kHorizontalBandRad ? -plane : kNaN;
    if (out.elevationRad > kMaxRotationElevationRad) {
        out.internalRotationRad = kNaN;
    } else {
        // The shortest swing from the neutral (hanging) axis to d, then the twist left about the
        // humerus's own y axis.
        const Eigen::Quaterniond swing =
            Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d(0.0, -1.0, 0.0), d);
        out.internalRotationRad = twistAngleRad(swing.conjugate() * q, Eigen::Vector3d::UnitY());
    }
    return out;
}

AngleValues clinicalAngles(const Pose& pose) {
    AngleValues angles{};
    auto set = [&](AngleChannel c, double value) {
        angles[index(c)] = value;
    };
    // Spine and neck: Z-X'-Y''; forward bending is a negative turn about z, turning to the right
    // a negative one about y.
    for (const auto& [joint, flexion, bending, rotation] :
         {std::tuple{Joint::Spine, C::SpineFlexion, C::SpineLateralBending, C::SpineAxialRotation},
          std::tuple{Joint::Cervical, C::NeckFlexion, C::NeckLateralBending,
                     C::NeckAxialRotation}}) {
        const Eigen::Vector3d zxy = cardanZxyRad(relativeRotation(pose, joint));
        set(flexion, -zxy[0]);
        set(bending, zxy[1]);
        set(rotation, -zxy[2]);
    }
    for (const auto& [joint, first] : {std::pair{Joint::ShoulderL, C::ShoulderLElevation},
                                       std::pair{Joint::ShoulderR, C::ShoulderRElevation}}) {
        const ShoulderAngles s = rightShoulderAngles(rightSideRotation(pose, joint));
        const std::size_t i = index(first);
        angles[i] = s.elevationRad;
        angles[i + 1] = s.planeOfElevationRad;
        angles[i + 2] = s.flexionRad;
        angles[i + 3] = s.abductionRad;
        angles[i + 4] = s.horizontalAbductionRad;
        angles[i + 5] = s.internalRotationRad;
    }
    // Elbow: flexion about z, the carrying angle, then the forearm's twist (pronation, which on
    // the right side turns the palm from medial to posterior: +y).
    for (const auto& [joint, flexion, pronation] :
         {std::tuple{Joint::ElbowL, C::ElbowLFlexion, C::ForearmLPronation},
          std::tuple{Joint::ElbowR, C::ElbowRFlexion, C::ForearmRPronation}}) {
        const Eigen::Vector3d zxy = cardanZxyRad(rightSideRotation(pose, joint));
        set(flexion, zxy[0]);
        set(pronation, zxy[2]);
    }
    // Wrist: flexion about x (palm side, medial), then radial deviation about z (anterior).
    for (const auto& [joint, flexion, deviation] :
         {std::tuple{Joint::WristL, C::WristLFlexion, C::WristLRadialDeviation},
          std::tuple{Joint::WristR, C::WristRFlexion, C::WristRRadialDeviation}}) {
        const Eigen::Vector3d xzy = cardanRad(rightSideRotation(pose, joint), 0, 2, 1);
        set(flexion, xzy[0]);
        set(deviation, xzy[1]);
    }
    // Hip: flexion +z, abduction (thigh to the right) -x, internal rotation +y.
    for (const auto& [joint, flexion, abduction, rotation] :
         {std::tuple{Joint::HipL, C::HipLFlexion, C::HipLAbduction, C::HipLInternalRotation},
          std::tuple{Joint::HipR, C::HipRFlexion, C::HipRAbduction, C::HipRInternalRotation}}) {
        const Eigen::Vector3d zxy = cardanZxyRad(rightSideRotation(pose, joint));
        set(flexion, zxy[0]);
        set(abduction, -zxy[1]);
        set(rotation, zxy[2]);
    }
    // Knee: flexion -z, varus (shank towards the midline) +x, internal rotation +y.
    for (const auto& [joint, flexion, varus, rotation] :
         {std::tuple{Joint::KneeL, C::KneeLFlexion, C::KneeLVarus, C::KneeLInternalRotation},
          std::tuple{Joint::KneeR, C::KneeRFlexion, C::KneeRVarus, C::KneeRInternalRotation}}) {
        const Eigen::Vector3d zxy = cardanZxyRad(rightSideRotation(pose, joint));
        set(flexion, -zxy[0]);
        set(varus, zxy[1]);
        set(rotation, zxy[2]);
    }
    // Ankle: dorsiflexion +z, inversion (sole towards the midline) +x.
    for (const auto& [joint, dorsiflexion, inversion] :
         {std::tuple{Joint::AnkleL, C::AnkleLDorsiflexion, C::AnkleLInversion},
          std::tuple{Joint::AnkleR, C::AnkleRDorsiflexion, C::AnkleRInversion}}) {
        const Eigen::Vector3d zxy = cardanZxyRad(rightSideRotation(pose, joint));
        set(dorsiflexion, zxy[0]);
        set(inversion, zxy[1]);
    }
    return angles;
}

} // namespace rehab::motion
