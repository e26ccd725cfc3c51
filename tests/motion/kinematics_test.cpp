// Forward kinematics of the neutral pose and of hand-built poses.
#include "motion_test_support.h"
#include "rehab/motion/pose.h"
#include "rehab/motion/units.h"
#include "test_rotations.h"

#include <gtest/gtest.h>

namespace rehab::motion {
namespace {

constexpr double kH = 1.75;
// Sums and rotations of a handful of decimetre offsets: rounding only.
constexpr double kExactTolM = 1e-9;

using testsupport::aboutAxis;

class Kinematics : public ::testing::Test {
protected:
    BodyModel m_body = *BodyModel::fromHeight(kH);
    // Hip-joint centres at 0.530 H (Winter, Fig. 4.1) put the ground at z = 0.
    Pose m_neutral = Pose::neutral(Eigen::Vector3d(0.0, 0.0, 0.530 * kH));
};

TEST_F(Kinematics, BodyFrameMapsToEastNorthUpWhenFacingNorth) {
    const Eigen::Quaterniond q = qWorldFromBodyFacingNorth();
    EXPECT_LT((q * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
    EXPECT_LT((q * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
    EXPECT_LT((q * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(), 1e-15);
    for (const Eigen::Quaterniond& qSegment : m_neutral.qWorldFromSegment) {
        EXPECT_EQ(qSegment.coeffs(), q.coeffs());
    }
}

TEST_F(Kinematics, NeutralPoseStandsAsTallAsTheSubject) {
    const SkeletonPoints p = forwardKinematics(m_body, m_neutral);
    const double headTopM = p.distalEndM[index(Segment::Head)].z();
    for (Segment foot : {Segment::FootL, Segment::FootR}) {
        // The ankle is 0.039 H above the sole (Winter, Fig. 4.1).
        const double soleM = p.originM[index(foot)].z() - 0.039 * kH;
        // The segment lengths are chosen to stack exactly to H (body_model.cpp), so only rounding
        // is left; a missing or doubled segment would be off by >= 9 cm.
        EXPECT_NEAR(headTopM - soleM, kH, kExactTolM);
        EXPECT_NEAR(soleM, 0.0, kExactTolM);
    }
    // Landmarks that the model does not stack to: Winter's segment lengths and landmark heights
    // are rounded independently (e.g. shoulder 0.818 H - upper arm 0.186 H = 0.632 H vs the elbow's
    // 0.630 H), a few millimetres at 1.75 m; 1 cm bounds that and still catches a wrong segment.
    constexpr double kLandmarkTolM = 0.01;
    EXPECT_NEAR(p.originM[index(Segment::ForearmR)].z(), 0.630 * kH, kLandmarkTolM); // elbow
    EXPECT_NEAR(p.originM[index(Segment::HandR)].z(), 0.485 * kH, kLandmarkTolM);    // wrist
    EXPECT_NEAR(p.originM[index(Segment::ShankL)].z(), 0.285 * kH, kLandmarkTolM);   // knee
    EXPECT_NEAR(p.originM[index(Segment::Head)].z(), 0.870 * kH, kLandmarkTolM);     // chin
}

TEST_F(Kinematics, NeutralPoseHasHandsBelowShouldersAndTheRightSideEast) {
    const SkeletonPoints p = forwardKinematics(m_body, m_neutral);
    for (auto [hand, upperArm] : {std::pair{Segment::HandL, Segment::UpperArmL},
                                  std::pair{Segment::HandR, Segment::UpperArmR}}) {
        EXPECT_LT(p.distalEndM[index(hand)].z(), p.originM[index(upperArm)].z() - 0.5);
    }
    // z (right) maps to east when facing north: the left side is west (x < 0).
    for (Segment s : {Segment::UpperArmL, Segment::HandL, Segment::ThighL, Segment::FootL}) {
        EXPECT_LT(p.originM[index(s)].x(), -0.1) << segmentName(s);
    }
    for (Segment s : {Segment::UpperArmR, Segment::HandR, Segment::ThighR, Segment::FootR}) {
        EXPECT_GT(p.originM[index(s)].x(), 0.1) << segmentName(s);
    }
    // Toes point north, the head is above the neck.
    EXPECT_NEAR(p.distalEndM[index(Segment::FootR)].y() - p.originM[index(Segment::FootR)].y(),
                m_body.segmentLengthM(Segment::FootR), kExactTolM);
    EXPECT_GT(p.distalEndM[index(Segment::Head)].z(), p.originM[index(Segment::Head)].z());
}

TEST_F(Kinematics, RightElbowFlexedNinetyDegreesPutsTheWristInFront) {
    Pose pose = m_neutral;
    const Eigen::Quaterniond qForearm = pose.qWorldFromSegment[index(Segment::UpperArmR)] *
                                        aboutAxis(kPi / 2.0, Eigen::Vector3d::UnitZ());
    pose.qWorldFromSegment[index(Segment::ForearmR)] = qForearm;
    pose.qWorldFromSegment[index(Segment::HandR)] = qForearm;
    const SkeletonPoints p = forwardKinematics(m_body, pose);
    const Eigen::Vector3d elbow = p.originM[index(Segment::ForearmR)];
    const Eigen::Vector3d wrist = p.distalEndM[index(Segment::ForearmR)];
    const double forearmM = m_body.segmentLengthM(Segment::ForearmR);
    EXPECT_NEAR(wrist.z(), elbow.z(), kExactTolM);
    EXPECT_NEAR(wrist.x(), elbow.x(), kExactTolM);
    EXPECT_NEAR(wrist.y() - elbow.y(), forearmM, kExactTolM); // north, in front
    EXPECT_NEAR((wrist - elbow).norm(), forearmM, kExactTolM);
    EXPECT_LT((p.originM[index(Segment::HandR)] - wrist).norm(), kExactTolM);
    // The elbow itself did not move.
    EXPECT_LT(
        (elbow - forwardKinematics(m_body, m_neutral).originM[index(Segment::ForearmR)]).norm(),
        kExactTolM);
}

TEST_F(Kinematics, RandomPoseFollowsTheChainFormula) {
    std::mt19937_64 rng(424242);
    Pose pose;
    for (Eigen::Quaterniond& q : pose.qWorldFromSegment) {
        q = test::randomQuaternion(rng);
    }
    pose.pelvisPositionM = Eigen::Vector3d(1.0, -2.0, 0.9);
    const SkeletonPoints p = forwardKinematics(m_body, pose);
    // Written out by hand for the chain pelvis -> thorax -> upper arm -> forearm -> hand.
    const auto& q = pose.qWorldFromSegment;
    Eigen::Vector3d expected = pose.pelvisPositionM;
    expected += q[index(Segment::Pelvis)] *
                Eigen::Vector3d(0.0, m_body.segmentLengthM(Segment::Pelvis), 0.0);
    expected += q[index(Segment::Thorax)] * m_body.originInParentM(Segment::UpperArmL);
    expected += q[index(Segment::UpperArmL)] *
                Eigen::Vector3d(0.0, -m_body.segmentLengthM(Segment::UpperArmL), 0.0);
    expected += q[index(Segment::ForearmL)] *
                Eigen::Vector3d(0.0, -m_body.segmentLengthM(Segment::ForearmL), 0.0);
    EXPECT_LT((p.originM[index(Segment::HandL)] - expected).norm(), kExactTolM);
    const Eigen::Vector3d fingertips =
        expected + q[index(Segment::HandL)] *
                       Eigen::Vector3d(0.0, -m_body.segmentLengthM(Segment::HandL), 0.0);
    EXPECT_LT((p.distalEndM[index(Segment::HandL)] - fingertips).norm(), kExactTolM);
    // Whatever the orientations, every bone keeps its length.
    for (const SegmentInfo& info : segmentTable()) {
        const std::size_t i = index(info.segment);
        EXPECT_NEAR((p.distalEndM[i] - p.originM[i]).norm(), m_body.segmentLengthM(info.segment),
                    kExactTolM);
    }
}

TEST_F(Kinematics, FacingWestPutsTheRightSideNorth) {
    Pose pose = m_neutral;
    const Eigen::Quaterniond qWest = aboutAxis(kPi / 2.0, Eigen::Vector3d::UnitZ());
    for (Eigen::Quaterniond& q : pose.qWorldFromSegment) {
        q = qWest * q;
    }
    const SkeletonPoints p = forwardKinematics(m_body, pose);
    const Eigen::Vector3d pelvis = pose.pelvisPositionM;
    EXPECT_GT(p.originM[index(Segment::UpperArmR)].y() - pelvis.y(), 0.1);
    EXPECT_LT(p.originM[index(Segment::UpperArmL)].y() - pelvis.y(), -0.1);
    EXPECT_LT(p.distalEndM[index(Segment::FootR)].x() - p.originM[index(Segment::FootR)].x(),
              -0.2); // toes west
}

} // namespace
} // namespace rehab::motion
