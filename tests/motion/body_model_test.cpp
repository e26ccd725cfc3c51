// The body model's tables against the paper's Table 1 and its lengths against Winter's ratios.
#include "rehab/motion/body_model.h"
#include "rehab/motion/units.h"

#include <cmath>
#include <gtest/gtest.h>
#include <set>
#include <string>

namespace rehab::motion {
namespace {

// Products of a ratio and a height, compared with the same product: rounding only.
constexpr double kLengthTolM = 1e-12;

TEST(BodyModel, HasSixteenSegmentsAndFourteenJointsInEnumOrder) {
    ASSERT_EQ(segmentTable().size(), 16u);
    ASSERT_EQ(jointTable().size(), 14u);
    for (std::size_t i = 0; i < kSegmentCount; ++i) {
        EXPECT_EQ(index(segmentTable()[i].segment), i);
    }
    for (std::size_t i = 0; i < kJointCount; ++i) {
        EXPECT_EQ(index(jointTable()[i].joint), i);
    }
}

TEST(BodyModel, SegmentNamesRoundTrip) {
    const std::array<std::string_view, kSegmentCount> expected{
        "pelvis",    "thorax",    "neck",   "head",   "upper_arm_l", "upper_arm_r",
        "forearm_l", "forearm_r", "hand_l", "hand_r", "thigh_l",     "thigh_r",
        "shank_l",   "shank_r",   "foot_l", "foot_r"};
    std::set<std::string_view> seen;
    for (const SegmentInfo& info : segmentTable()) {
        EXPECT_EQ(info.name, expected[index(info.segment)]);
        EXPECT_EQ(segmentName(info.segment), info.name);
        EXPECT_EQ(segmentFromName(info.name), info.segment);
        seen.insert(info.name);
    }
    EXPECT_EQ(seen.size(), kSegmentCount);
    EXPECT_FALSE(segmentFromName("elbow").has_value());
    EXPECT_FALSE(segmentFromName("Pelvis").has_value()); // names are case-sensitive
    EXPECT_FALSE(segmentFromName("").has_value());
}

TEST(BodyModel, SegmentParentsFormThePaperHierarchy) {
    EXPECT_FALSE(segmentInfo(Segment::Pelvis).parent.has_value());
    const std::array<std::pair<Segment, Segment>, 15> childParent{{
        {Segment::Thorax, Segment::Pelvis},
        {Segment::Neck, Segment::Thorax},
        {Segment::Head, Segment::Neck},
        {Segment::UpperArmL, Segment::Thorax},
        {Segment::UpperArmR, Segment::Thorax},
        {Segment::ForearmL, Segment::UpperArmL},
        {Segment::ForearmR, Segment::UpperArmR},
        {Segment::HandL, Segment::ForearmL},
        {Segment::HandR, Segment::ForearmR},
        {Segment::ThighL, Segment::Pelvis},
        {Segment::ThighR, Segment::Pelvis},
        {Segment::ShankL, Segment::ThighL},
        {Segment::ShankR, Segment::ThighR},
        {Segment::FootL, Segment::ShankL},
        {Segment::FootR, Segment::ShankR},
    }};
    for (const auto& [child, parent] : childParent) {
        EXPECT_EQ(segmentInfo(child).parent, parent) << segmentName(child);
    }
}

struct ExpectedJoint {
    Joint joint;
    std::string_view name;
    Segment parent;
    Segment child;
    JointType type;
    int dof;
    double limitMaxDeg;
};

TEST(BodyModel, JointTableMatchesTable1) {
    using enum Segment;
    const std::array<ExpectedJoint, kJointCount> expected{{
        {Joint::Spine, "spine", Pelvis, Thorax, JointType::Universal, 2, 50.0},
        {Joint::Cervical, "cervical", Thorax, Neck, JointType::Universal, 2, 70.0},
        {Joint::ShoulderL, "shoulder_l", Thorax, UpperArmL, JointType::Universal, 2, 180.0},
        {Joint::ShoulderR, "shoulder_r", Thorax, UpperArmR, JointType::Universal, 2, 180.0},
        {Joint::ElbowL, "elbow_l", UpperArmL, ForearmL, JointType::Hinge, 1, 145.0},
        {Joint::ElbowR, "elbow_r", UpperArmR, ForearmR, JointType::Hinge, 1, 145.0},
        {Joint::WristL, "wrist_l", ForearmL, HandL, JointType::Hinge, 1, 80.0},
        {Joint::WristR, "wrist_r", ForearmR, HandR, JointType::Hinge, 1, 80.0},
        {Joint::HipL, "hip_l", Pelvis, ThighL, JointType::Universal, 2, 180.0},
        {Joint::HipR, "hip_r", Pelvis, ThighR, JointType::Universal, 2, 180.0},
        {Joint::KneeL, "knee_l", ThighL, ShankL, JointType::Hinge, 1, 140.0},
        {Joint::KneeR, "knee_r", ThighR, ShankR, JointType::Hinge, 1, 140.0},
        {Joint::AnkleL, "ankle_l", ShankL, FootL, JointType::Hinge, 1, 45.0},
        {Joint::AnkleR, "ankle_r", ShankR, FootR, JointType::Hinge, 1, 45.0},
    }};
    for (const ExpectedJoint& e : expected) {
        const JointInfo& info = jointInfo(e.joint);
        EXPECT_EQ(info.name, e.name);
        EXPECT_EQ(info.parent, e.parent) << e.name;
        EXPECT_EQ(info.child, e.child) << e.name;
        EXPECT_EQ(info.type, e.type) << e.name;
        EXPECT_EQ(info.degreesOfFreedom, e.dof) << e.name;
        // Table 1's limits, converted by the same expression: exactly equal.
        EXPECT_EQ(info.limitMinRad, 0.0) << e.name;
        EXPECT_EQ(info.limitMaxRad, degToRad(e.limitMaxDeg)) << e.name;
        EXPECT_EQ(proximalJoint(e.child), e.joint) << e.name;
    }
    EXPECT_FALSE(proximalJoint(Segment::Pelvis).has_value());
    EXPECT_FALSE(proximalJoint(Segment::Head).has_value()); // rigid on the neck
}

TEST(BodyModel, LengthsFollowDrillisAndContini) {
    constexpr double kH = 1.75;
    const Result<BodyModel> body = BodyModel::fromHeight(kH);
    ASSERT_TRUE(body.has_value()) << body.error().message;
    EXPECT_EQ(body->heightM(), kH);
    const std::array<std::pair<Segment, double>, 12> limbs{{
        {Segment::UpperArmL, 0.186},
        {Segment::UpperArmR, 0.186},
        {Segment::ForearmL, 0.146},
        {Segment::ForearmR, 0.146},
        {Segment::HandL, 0.108},
        {Segment::HandR, 0.108},
        {Segment::ThighL, 0.245},
        {Segment::ThighR, 0.245},
        {Segment::ShankL, 0.246},
        {Segment::ShankR, 0.246},
        {Segment::FootL, 0.152},
        {Segment::FootR, 0.152},
    }};
    for (const auto& [segment, ratio] : limbs) {
        EXPECT_NEAR(body->segmentLengthM(segment), ratio * kH, kLengthTolM) << segmentName(segment);
    }
    // The trunk spans the hip-joint line (0.530 H) to the shoulder line (0.818 H), the neck reaches
    // the chin (0.870 H) and the head the top (1.0 H).
    EXPECT_NEAR(body->segmentLengthM(Segment::Pelvis) + body->segmentLengthM(Segment::Thorax),
                (0.818 - 0.530) * kH, kLengthTolM);
    EXPECT_NEAR(body->segmentLengthM(Segment::Neck), (0.870 - 0.818) * kH, kLengthTolM);
    EXPECT_NEAR(body->segmentLengthM(Segment::Head), (1.0 - 0.870) * kH, kLengthTolM);
    // Shoulder width 0.259 H and hip width 0.191 H, left on -z, right on +z.
    EXPECT_NEAR(body->originInParentM(Segment::UpperArmR).z(), 0.5 * 0.259 * kH, kLengthTolM);
    EXPECT_NEAR(body->originInParentM(Segment::UpperArmL).z(), -0.5 * 0.259 * kH, kLengthTolM);
    EXPECT_NEAR(body->originInParentM(Segment::ThighR).z(), 0.5 * 0.191 * kH, kLengthTolM);
    EXPECT_NEAR(body->originInParentM(Segment::ThighL).z(), -0.5 * 0.191 * kH, kLengthTolM);
}

TEST(BodyModel, OffsetsFollowTheSegmentFrames) {
    const BodyModel body = *BodyModel::fromHeight(1.6);
    EXPECT_EQ(body.originInParentM(Segment::Pelvis), Eigen::Vector3d::Zero());
    EXPECT_EQ(body.originInParentM(Segment::Thorax),
              Eigen::Vector3d(0.0, body.segmentLengthM(Segment::Pelvis), 0.0));
    EXPECT_EQ(body.originInParentM(Segment::UpperArmR).y(), body.segmentLengthM(Segment::Thorax));
    EXPECT_EQ(body.originInParentM(Segment::Neck),
              Eigen::Vector3d(0.0, body.segmentLengthM(Segment::Thorax), 0.0));
    EXPECT_EQ(body.originInParentM(Segment::Head),
              Eigen::Vector3d(0.0, body.segmentLengthM(Segment::Neck), 0.0));
    EXPECT_EQ(body.originInParentM(Segment::ForearmL),
              Eigen::Vector3d(0.0, -body.segmentLengthM(Segment::UpperArmL), 0.0));
    EXPECT_EQ(body.originInParentM(Segment::FootR),
              Eigen::Vector3d(0.0, -body.segmentLengthM(Segment::ShankR), 0.0));
    EXPECT_EQ(body.distalEndInSegmentM(Segment::FootL),
              Eigen::Vector3d(body.segmentLengthM(Segment::FootL), 0.0, 0.0));
    EXPECT_EQ(body.distalEndInSegmentM(Segment::HandR),
              Eigen::Vector3d(0.0, -body.segmentLengthM(Segment::HandR), 0.0));
    EXPECT_EQ(body.distalEndInSegmentM(Segment::Head),
              Eigen::Vector3d(0.0, body.segmentLengthM(Segment::Head), 0.0));
    // Limb nodes sit mid-segment; the trunk nodes sit on the back (posterior, -x).
    EXPECT_EQ(body.sensorSiteInSegmentM(Segment::ShankL),
              0.5 * body.distalEndInSegmentM(Segment::ShankL));
    EXPECT_EQ(body.sensorSiteInSegmentM(Segment::FootR),
              0.5 * body.distalEndInSegmentM(Segment::FootR));
    EXPECT_LT(body.sensorSiteInSegmentM(Segment::Pelvis).x(), 0.0);
    EXPECT_LT(body.sensorSiteInSegmentM(Segment::Thorax).x(), 0.0);
    EXPECT_EQ(body.sensorSiteInSegmentM(Segment::Thorax).y(),
              0.5 * body.segmentLengthM(Segment::Thorax));
}

TEST(BodyModel, FromHeightRefusesImpossibleHeights) {
    for (double heightM : {0.3, 3.0, 0.0, -1.75, std::nan(""), HUGE_VAL}) {
        const Result<BodyModel> body = BodyModel::fromHeight(heightM);
        ASSERT_FALSE(body.has_value()) << heightM;
        EXPECT_NE(body.error().message.find("height"), std::string::npos) << body.error().message;
    }
    EXPECT_TRUE(BodyModel::fromHeight(0.5).has_value());
    EXPECT_TRUE(BodyModel::fromHeight(2.5).has_value());
}

TEST(BodyModel, SetSegmentLengthValidates) {
    BodyModel body = *BodyModel::fromHeight(1.75);
    const double before = body.segmentLengthM(Segment::ForearmR);
    for (double lengthM : {0.005, 1.6, -0.2, std::nan("")}) {
        const Result<void> r = body.setSegmentLengthM(Segment::ForearmR, lengthM);
        ASSERT_FALSE(r.has_value()) << lengthM;
        EXPECT_NE(r.error().message.find("forearm_r"), std::string::npos) << r.error().message;
        EXPECT_EQ(body.segmentLengthM(Segment::ForearmR), before);
    }
    ASSERT_TRUE(body.setSegmentLengthM(Segment::UpperArmR, 0.31).has_value());
    EXPECT_EQ(body.segmentLengthM(Segment::UpperArmR), 0.31);
    EXPECT_EQ(body.segmentLengthM(Segment::UpperArmL), 0.186 * 1.75); // the other side is untouched
    // The forearm hangs from the new elbow.
    EXPECT_EQ(body.originInParentM(Segment::ForearmR), Eigen::Vector3d(0.0, -0.31, 0.0));
    EXPECT_TRUE(body.setSegmentLengthM(Segment::HandL, 0.01).has_value());
    EXPECT_TRUE(body.setSegmentLengthM(Segment::HandL, 1.5).has_value());
}

} // namespace
} // namespace rehab::motion
