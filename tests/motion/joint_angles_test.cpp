// Hinge angles of hand-built poses, and their anatomical meaning checked through the skeleton.
#include "motion_test_support.h"
#include "rehab/motion/joint_angles.h"
#include "rehab/motion/units.h"
#include "test_rotations.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace rehab::motion {
namespace {

// One quaternion product and one atan2 per angle: rounding only.
constexpr double kAngleTolRad = 1e-9;

using testsupport::aboutAxis;

/// Rotates the child of a joint (and, rigidly, everything below it) by q_ParentFromChild.
void setJoint(Pose& pose, Joint joint, const Eigen::Quaterniond& qParentFromChild) {
    const JointInfo& info = jointInfo(joint);
    const Eigen::Quaterniond qOld = pose.qWorldFromSegment[index(info.child)];
    const Eigen::Quaterniond qNew = pose.qWorldFromSegment[index(info.parent)] * qParentFromChild;
    const Eigen::Quaterniond delta = qNew * qOld.conjugate();
    // Descendants come after their ancestors in the table.
    for (const SegmentInfo& s : segmentTable()) {
        for (std::optional<Segment> a = s.segment; a; a = segmentInfo(*a).parent) {
            if (*a == info.child) {
                pose.qWorldFromSegment[index(s.segment)] =
                    delta * pose.qWorldFromSegment[index(s.segment)];
                break;
            }
        }
    }
}

/// The hinge channels with the axis (parent frame) and sign of their flexion, as the header says.
struct HingeAxis {
    AngleChannel channel;
    Eigen::Vector3d axisInParent;
    double sign;
};
const std::array<HingeAxis, 8> kHinges{{
    {AngleChannel::ElbowLFlexion, Eigen::Vector3d::UnitZ(), 1.0},
    {AngleChannel::ElbowRFlexion, Eigen::Vector3d::UnitZ(), 1.0},
    {AngleChannel::WristLFlexion, -Eigen::Vector3d::UnitX(), 1.0},
    {AngleChannel::WristRFlexion, Eigen::Vector3d::UnitX(), 1.0},
    {AngleChannel::KneeLFlexion, Eigen::Vector3d::UnitZ(), -1.0},
    {AngleChannel::KneeRFlexion, Eigen::Vector3d::UnitZ(), -1.0},
    {AngleChannel::AnkleLDorsiflexion, Eigen::Vector3d::UnitZ(), 1.0},
    {AngleChannel::AnkleRDorsiflexion, Eigen::Vector3d::UnitZ(), 1.0},
}};

TEST(JointAngles, ChannelTableNamesEveryJointAngle) {
    for (std::size_t i = 0; i < kAngleChannelCount; ++i) {
        const AngleChannelInfo& info = angleChannelTable()[i];
        EXPECT_EQ(index(info.channel), i);
        EXPECT_EQ(&angleChannelInfo(info.channel), &info);
        EXPECT_EQ(angleChannelFromName(info.name), info.channel);
        // `<joint>_<side>_<angle>`: the joint's name (the cervical joint is "neck") starts it.
        // Pronation is the forearm's, measured at the elbow joint.
        const std::string_view joint =
            info.joint == Joint::Cervical ? std::string_view("neck") : jointInfo(info.joint).name;
        EXPECT_TRUE(info.name.starts_with(joint) ||
                    (info.kind == AngleKind::Pronation && info.name.starts_with("forearm_")))
            << info.name;
        EXPECT_LT(info.limitMinRad, info.limitMaxRad);
    }
    // The goniometry table's motions per joint: spine and neck 3 (flexion, lateral bending,
    // rotation); shoulder 6 (elevation, its plane, flexion, abduction, horizontal abduction,
    // rotation); elbow 2 (flexion, forearm pronation); wrist 2 (flexion, deviation); hip and knee
    // 3; ankle 2 (dorsiflexion, inversion).
    std::array<int, kJointCount> perJoint{};
    for (const AngleChannelInfo& info : angleChannelTable()) {
        ++perJoint[index(info.joint)];
    }
    const std::array<int, kJointCount> expected{3, 3, 6, 6, 2, 2, 2, 2, 3, 3, 3, 3, 2, 2};
    for (const JointInfo& j : jointTable()) {
        EXPECT_EQ(perJoint[index(j.joint)], expected[index(j.joint)]) << j.name;
    }
    EXPECT_EQ(angleChannelInfo(AngleChannel::ElbowRFlexion).name, "elbow_r_flexion");
    EXPECT_EQ(angleChannelInfo(AngleChannel::SpineLateralBending).name, "spine_lateral_bending");
    EXPECT_EQ(angleChannelInfo(AngleChannel::ShoulderRAbduction).name, "shoulder_r_abduction");
    EXPECT_EQ(angleChannelInfo(AngleChannel::AnkleRDorsiflexion).name, "ankle_r_dorsiflexion");
    EXPECT_FALSE(angleChannelFromName("elbow_flexion").has_value());
}

/// The readouts that are not defined in the neutral pose (the arm hangs: it has no plane of
/// elevation and is not horizontal).
bool undefinedAtNeutral(AngleChannel c) {
    const AngleKind kind = angleChannelInfo(c).kind;
    return kind == AngleKind::PlaneOfElevation || kind == AngleKind::HorizontalAbduction;
}

TEST(JointAngles, NeutralPoseGivesZeroEverywhere) {
    const AngleValues angles = hingeAngles(Pose::neutral());
    for (const AngleChannelInfo& info : angleChannelTable()) {
        if (undefinedAtNeutral(info.channel)) {
            EXPECT_TRUE(std::isnan(angles[index(info.channel)])) << info.name;
        } else {
            EXPECT_NEAR(angles[index(info.channel)], 0.0, kAngleTolRad) << info.name;
        }
    }
}

TEST(JointAngles, KnownPosesGiveTheirAngles) {
    struct Case {
        AngleChannel channel;
        Eigen::Vector3d axis;
        double rotationDeg;
        double expectedDeg;
    };
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    const std::array<Case, 12> cases{{
        {AngleChannel::ElbowRFlexion, z, 90.0, 90.0},
        {AngleChannel::ElbowLFlexion, z, 90.0, 90.0},
        {AngleChannel::ElbowLFlexion, z, -10.0, -10.0}, // hyperextension is negative
        {AngleChannel::KneeLFlexion, z, -45.0, 45.0},   // knee flexion is a negative rotation
        {AngleChannel::KneeRFlexion, z, -120.0, 120.0},
        {AngleChannel::KneeRFlexion, z, 5.0, -5.0},
        {AngleChannel::AnkleLDorsiflexion, z, 20.0, 20.0},
        {AngleChannel::AnkleRDorsiflexion, z, -30.0, -30.0}, // plantarflexion
        {AngleChannel::WristRFlexion, x, 60.0, 60.0},
        {AngleChannel::WristLFlexion, -x, 60.0, 60.0},
        {AngleChannel::WristLFlexion, x, 25.0, -25.0}, // extension
        {AngleChannel::ElbowRFlexion, z, 145.0, 145.0},
    }};
    for (const Case& c : cases) {
        Pose pose = Pose::neutral();
        setJoint(pose, angleChannelInfo(c.channel).joint,
                 aboutAxis(degToRad(c.rotationDeg), c.axis));
        const AngleValues angles = hingeAngles(pose);
        for (std::size_t i = 0; i < kAngleChannelCount; ++i) {
            if (undefinedAtNeutral(static_cast<AngleChannel>(i))) {
                continue;
            }
            const double expected = i == index(c.channel) ? degToRad(c.expectedDeg) : 0.0;
            EXPECT_NEAR(angles[i], expected, kAngleTolRad) << angleChannelTable()[i].name;
        }
    }
}

TEST(JointAngles, PositiveAnglesMoveTheSegmentsTheAnatomicalWay) {
    const BodyModel body = *BodyModel::fromHeight(1.75);
    const SkeletonPoints neutral = forwardKinematics(body, Pose::neutral());
    auto distalAfter = [&](AngleChannel channel, double angleRad, Segment s) {
        const HingeAxis& hinge =
            *std::find_if(kHinges.begin(), kHinges.end(),
                          [&](const HingeAxis& h) { return h.channel == channel; });
        Pose pose = Pose::neutral();
        setJoint(pose, angleChannelInfo(channel).joint,
                 aboutAxis(hinge.sign * angleRad, hinge.axisInParent));
        EXPECT_NEAR(hingeAngles(pose)[index(channel)], angleRad, kAngleTolRad);
        return Eigen::Vector3d(forwardKinematics(body, pose).distalEndM[index(s)] -
                               neutral.distalEndM[index(s)]);
    };
    // Facing north: x east (the subject's right), y north (anterior), z up.
    const double flexRad = degToRad(30.0);
    EXPECT_GT(distalAfter(AngleChannel::ElbowLFlexion, flexRad, Segment::ForearmL).y(), 0.05);
    EXPECT_GT(distalAfter(AngleChannel::ElbowRFlexion, flexRad, Segment::ForearmR).y(), 0.05);
    EXPECT_LT(distalAfter(AngleChannel::KneeLFlexion, flexRad, Segment::ShankL).y(), -0.05);
    EXPECT_GT(distalAfter(AngleChannel::AnkleRDorsiflexion, flexRad, Segment::FootR).z(), 0.05);
    // With the palms facing the thighs the wrists flex medially: the right hand west, the left
    // east.
    EXPECT_LT(distalAfter(AngleChannel::WristRFlexion, flexRad, Segment::HandR).x(), -0.03);
    EXPECT_GT(distalAfter(AngleChannel::WristLFlexion, flexRad, Segment::HandL).x(), 0.03);
}

TEST(JointAngles, ElbowFlexionAndPronationAreRecoveredWithTheCarryingAngle) {
    // ISB's elbow (Wu et al. 2005): flexion about the upper arm's z, the carrying angle about the
    // floating x, pronation about the forearm's own y; right side pronation is +y (the palm turns
    // from medial to posterior), the left side's the mirror image.
    std::mt19937_64 rng(77);
    for (int i = 0; i < 200; ++i) {
        const double flexionRad = test::uniform(rng, 0.0, degToRad(145.0));
        const double carryingRad = test::uniform(rng, -degToRad(20.0), degToRad(20.0));
        const double pronationRad = test::uniform(rng, -degToRad(85.0), degToRad(85.0));
        for (const double side : {1.0, -1.0}) {
            Pose pose = Pose::neutral();
            setJoint(pose, side > 0 ? Joint::ElbowR : Joint::ElbowL,
                     aboutAxis(flexionRad, Eigen::Vector3d::UnitZ()) *
                         aboutAxis(side * carryingRad, Eigen::Vector3d::UnitX()) *
                         aboutAxis(side * pronationRad, Eigen::Vector3d::UnitY()));
            const AngleValues angles = hingeAngles(pose);
            EXPECT_NEAR(
                angles[index(side > 0 ? AngleChannel::ElbowRFlexion : AngleChannel::ElbowLFlexion)],
                flexionRad, kAngleTolRad);
            EXPECT_NEAR(angles[index(side > 0 ? AngleChannel::ForearmRPronation
                                              : AngleChannel::ForearmLPronation)],
                        pronationRad, kAngleTolRad);
        }
    }
}

TEST(JointAngles, AnglesDoNotDependOnHowTheWholeBodyIsOriented) {
    std::mt19937_64 rng(78);
    Pose pose = Pose::neutral();
    setJoint(pose, Joint::KneeR, aboutAxis(-degToRad(70.0), Eigen::Vector3d::UnitZ()));
    setJoint(pose, Joint::ElbowL, aboutAxis(degToRad(40.0), Eigen::Vector3d::UnitZ()));
    const AngleValues reference = hingeAngles(pose);
    for (int i = 0; i < 100; ++i) {
        const Eigen::Quaterniond q = test::randomQuaternion(rng);
        Pose turned = pose;
        for (Eigen::Quaterniond& s : turned.qWorldFromSegment) {
            s = q * s;
        }
        const AngleValues angles = hingeAngles(turned);
        for (std::size_t c = 0; c < kAngleChannelCount; ++c) {
            if (std::isnan(reference[c])) {
                EXPECT_TRUE(std::isnan(angles[c]));
            } else {
                EXPECT_NEAR(angles[c], reference[c], kAngleTolRad);
            }
        }
        const Eigen::Quaterniond rel = relativeRotation(turned, Joint::KneeR);
        EXPECT_NEAR(std::abs(rel.dot(relativeRotation(pose, Joint::KneeR))), 1.0, 1e-12);
    }
}

} // namespace
} // namespace rehab::motion
