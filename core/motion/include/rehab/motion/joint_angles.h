// Clinical joint angles from a pose. The walking skeleton provides the hinge joints of Table 1
// (elbow, wrist, knee, ankle, both sides); the universal joints follow with the body-model work.
//
// Angles are zero in the neutral standing pose and signed: flexion (dorsiflexion at the ankle) is
// positive. Elbow flexion and ankle dorsiflexion are positive rotations of the child segment about
// the parent's z axis, knee flexion a negative one. With the palms facing the thighs the wrist flexes
// about the forearm's x axis: positive for the right hand, negative for the left.
#pragma once

#include "rehab/motion/body_model.h"
#include "rehab/motion/pose.h"

#include <array>
#include <cstddef>
#include <string_view>

namespace rehab::motion {

enum class AngleChannel : std::uint8_t {
    ElbowLFlexion,
    ElbowRFlexion,
    WristLFlexion,
    WristRFlexion,
    KneeLFlexion,
    KneeRFlexion,
    AnkleLDorsiflexion,
    AnkleRDorsiflexion,
};
inline constexpr std::size_t kAngleChannelCount = 8;

struct AngleChannelInfo {
    AngleChannel channel;
    std::string_view name;     ///< `<joint>_<side>_<angle>`, e.g. "elbow_r_flexion"
    Joint joint;
    Eigen::Vector3d axisInParent;  ///< unit axis of the hinge in the parent segment's frame
    double sign;               ///< +1 if a positive rotation about the axis is the positive angle
};

constexpr std::size_t index(AngleChannel c) { return static_cast<std::size_t>(c); }

const std::array<AngleChannelInfo, kAngleChannelCount>& angleChannelTable();
const AngleChannelInfo& angleChannelInfo(AngleChannel c);

using AngleValues = std::array<double, kAngleChannelCount>;  ///< radians, by AngleChannel

/// The rotation of a joint's child segment relative to its parent, q_ParentFromChild (eq. 8).
Eigen::Quaterniond relativeRotation(const Pose& pose, Joint joint);

/// All hinge angles of a pose, in radians, by AngleChannel.
AngleValues hingeAngles(const Pose& pose);

} // namespace rehab::motion
