// Hinge angles of Table 1's one-degree-of-freedom joints from a pose, by swing-twist decomposition.
#include "rehab/motion/joint_angles.h"

#include "rehab/motion/quaternion_math.h"

namespace rehab::motion {

const std::array<AngleChannelInfo, kAngleChannelCount>& angleChannelTable() {
    // Every segment frame has z to the subject's right, so elbow, knee and ankle share the z axis
    // on both sides. The wrist axis x is anterior; with the palms facing the thighs the right hand
    // flexes towards -z (medial) by a positive rotation about +x, the left towards +z by a positive
    // rotation about -x.
    static const std::array<AngleChannelInfo, kAngleChannelCount> kTable{{
        {AngleChannel::ElbowLFlexion, "elbow_l_flexion", Joint::ElbowL, Eigen::Vector3d::UnitZ(),
         1.0},
        {AngleChannel::ElbowRFlexion, "elbow_r_flexion", Joint::ElbowR, Eigen::Vector3d::UnitZ(),
         1.0},
        {AngleChannel::WristLFlexion, "wrist_l_flexion", Joint::WristL, -Eigen::Vector3d::UnitX(),
         1.0},
        {AngleChannel::WristRFlexion, "wrist_r_flexion", Joint::WristR, Eigen::Vector3d::UnitX(),
         1.0},
        {AngleChannel::KneeLFlexion, "knee_l_flexion", Joint::KneeL, Eigen::Vector3d::UnitZ(),
         -1.0},
        {AngleChannel::KneeRFlexion, "knee_r_flexion", Joint::KneeR, Eigen::Vector3d::UnitZ(),
         -1.0},
        {AngleChannel::AnkleLDorsiflexion, "ankle_l_dorsiflexion", Joint::AnkleL,
         Eigen::Vector3d::UnitZ(), 1.0},
        {AngleChannel::AnkleRDorsiflexion, "ankle_r_dorsiflexion", Joint::AnkleR,
         Eigen::Vector3d::UnitZ(), 1.0},
    }};
    return kTable;
}

const AngleChannelInfo& angleChannelInfo(AngleChannel c) {
    return angleChannelTable()[index(c)];
}

Eigen::Quaterniond relativeRotation(const Pose& pose, Joint joint) {
    const JointInfo& info = jointInfo(joint);
    return pose.qWorldFromSegment[index(info.parent)].conjugate() *
           pose.qWorldFromSegment[index(info.child)];
}

AngleValues hingeAngles(const Pose& pose) {
    AngleValues angles{};
    for (const AngleChannelInfo& info : angleChannelTable()) {
        angles[index(info.channel)] =
            info.sign * twistAngleRad(relativeRotation(pose, info.joint), info.axisInParent);
    }
    return angles;
}

} // namespace rehab::motion
