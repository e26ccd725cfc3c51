// The segment and joint tables of the paper's body model (§4.1, Table 1) and the anthropometric
// segment lengths of one subject.
#include "rehab/motion/body_model.h"

#include "rehab/motion/units.h"

#include <cmath>
#include <string>

namespace rehab::motion {
namespace {

// Drillis & Contini ratios as drawn in Winter (2009), Fig. 4.1, as fractions of the height H.
constexpr double kUpperArmPerHeight = 0.186;
constexpr double kForearmPerHeight = 0.146;
constexpr double kHandPerHeight = 0.108;
constexpr double kThighPerHeight = 0.245;
constexpr double kShankPerHeight = 0.246;
constexpr double kFootLengthPerHeight = 0.152;
constexpr double kHipWidthPerHeight = 0.191;
constexpr double kShoulderWidthPerHeight = 0.259;
// Landmark heights of the same figure: hip-joint centre line, shoulder line, chin, top of the head.
constexpr double kHipHeightPerHeight = 0.530;
constexpr double kAnkleHeightPerHeight = 0.039;
constexpr double kShoulderHeightPerHeight = 0.818;
constexpr double kChinHeightPerHeight = 0.870;
// Winter's figure gives no landmark between the hip line and the shoulder line. We put the
// lumbosacral joint (the spine joint, the top of the pelvis segment) 0.060 H above the hip-joint
// centres, about 10 cm in an adult; the thorax (lumbar and thoracic spine together) takes the rest
// up to the shoulder line. The neck runs from the shoulder line to the chin, the head from the chin
// to the top, so that ankle height + shank + thigh + pelvis + thorax + neck + head = 1.0 H exactly.
constexpr double kPelvisPerHeight = 0.060;
constexpr double kThoraxPerHeight =
    kShoulderHeightPerHeight - kHipHeightPerHeight - kPelvisPerHeight;
constexpr double kNeckPerHeight = kChinHeightPerHeight - kShoulderHeightPerHeight;
constexpr double kHeadPerHeight = 1.0 - kChinHeightPerHeight;
// Pelvis and thorax nodes sit on the back (sacrum, between the shoulder blades), where straps hold
// them still; 0.05 H (about 9 cm) behind the segment axis, half-way up the segment.
constexpr double kBackSensorDepthPerHeight = 0.05;

constexpr double kMinSegmentLengthM = 0.01;
constexpr double kMaxSegmentLengthM = 1.5;

constexpr std::array<SegmentInfo, kSegmentCount> kSegments{{
    {Segment::Pelvis, "pelvis", std::nullopt},
    {Segment::Thorax, "thorax", Segment::Pelvis},
    {Segment::Neck, "neck", Segment::Thorax},
    {Segment::Head, "head", Segment::Neck},
    {Segment::UpperArmL, "upper_arm_l", Segment::Thorax},
    {Segment::UpperArmR, "upper_arm_r", Segment::Thorax},
    {Segment::ForearmL, "forearm_l", Segment::UpperArmL},
    {Segment::ForearmR, "forearm_r", Segment::UpperArmR},
    {Segment::HandL, "hand_l", Segment::ForearmL},
    {Segment::HandR, "hand_r", Segment::ForearmR},
    {Segment::ThighL, "thigh_l", Segment::Pelvis},
    {Segment::ThighR, "thigh_r", Segment::Pelvis},
    {Segment::ShankL, "shank_l", Segment::ThighL},
    {Segment::ShankR, "shank_r", Segment::ThighR},
    {Segment::FootL, "foot_l", Segment::ShankL},
    {Segment::FootR, "foot_r", Segment::ShankR},
}};

// Table 1 gives the spinal joint no type ('/'). We model it as a universal joint with two degrees
// of freedom (flexion-extension and lateral bending, axial rotation left out) like the cervical
// joint, so that the trunk can bend in both planes the clinic measures; its 0-50 deg limit is Table
// 1's.
constexpr std::array<JointInfo, kJointCount> kJoints{{
    {Joint::Spine, "spine", Segment::Pelvis, Segment::Thorax, JointType::Universal, 2, 0.0,
     degToRad(50.0)},
    {Joint::Cervical, "cervical", Segment::Thorax, Segment::Neck, JointType::Universal, 2, 0.0,
     degToRad(70.0)},
    {Joint::ShoulderL, "shoulder_l", Segment::Thorax, Segment::UpperArmL, JointType::Universal, 2,
     0.0, degToRad(180.0)},
    {Joint::ShoulderR, "shoulder_r", Segment::Thorax, Segment::UpperArmR, JointType::Universal, 2,
     0.0, degToRad(180.0)},
    {Joint::ElbowL, "elbow_l", Segment::UpperArmL, Segment::ForearmL, JointType::Hinge, 1, 0.0,
     degToRad(145.0)},
    {Joint::ElbowR, "elbow_r", Segment::UpperArmR, Segment::ForearmR, JointType::Hinge, 1, 0.0,
     degToRad(145.0)},
    {Joint::WristL, "wrist_l", Segment::ForearmL, Segment::HandL, JointType::Hinge, 1, 0.0,
     degToRad(80.0)},
    {Joint::WristR, "wrist_r", Segment::ForearmR, Segment::HandR, JointType::Hinge, 1, 0.0,
     degToRad(80.0)},
    {Joint::HipL, "hip_l", Segment::Pelvis, Segment::ThighL, JointType::Universal, 2, 0.0,
     degToRad(180.0)},
    {Joint::HipR, "hip_r", Segment::Pelvis, Segment::ThighR, JointType::Universal, 2, 0.0,
     degToRad(180.0)},
    {Joint::KneeL, "knee_l", Segment::ThighL, Segment::ShankL, JointType::Hinge, 1, 0.0,
     degToRad(140.0)},
    {Joint::KneeR, "knee_r", Segment::ThighR, Segment::ShankR, JointType::Hinge, 1, 0.0,
     degToRad(140.0)},
    {Joint::AnkleL, "ankle_l", Segment::ShankL, Segment::FootL, JointType::Hinge, 1, 0.0,
     degToRad(45.0)},
    {Joint::AnkleR, "ankle_r", Segment::ShankR, Segment::FootR, JointType::Hinge, 1, 0.0,
     degToRad(45.0)},
}};

// Lookups index the tables by enum value and forward kinematics walks segments in enum order, so
// the order is part of the contract.
constexpr bool tablesAreConsistent() {
    for (std::size_t i = 0; i < kSegmentCount; ++i) {
        if (index(kSegments[i].segment) != i) {
            return false;
        }
        if (kSegments[i].parent && index(*kSegments[i].parent) >= i) {
            return false;
        }
    }
    for (std::size_t i = 0; i < kJointCount; ++i) {
        if (index(kJoints[i].joint) != i ||
            kSegments[index(kJoints[i].child)].parent != kJoints[i].parent) {
            return false;
        }
    }
    return true;
}
static_assert(tablesAreConsistent());

} // namespace

const std::array<SegmentInfo, kSegmentCount>& segmentTable() {
    return kSegments;
}
const std::array<JointInfo, kJointCount>& jointTable() {
    return kJoints;
}

const SegmentInfo& segmentInfo(Segment s) {
    return kSegments[index(s)];
}
const JointInfo& jointInfo(Joint j) {
    return kJoints[index(j)];
}
std::string_view segmentName(Segment s) {
    return kSegments[index(s)].name;
}

std::optional<Segment> segmentFromName(std::string_view name) {
    for (const SegmentInfo& info : kSegments) {
        if (info.name == name) {
            return info.segment;
        }
    }
    return std::nullopt;
}

std::optional<Joint> proximalJoint(Segment s) {
    for (const JointInfo& info : kJoints) {
        if (info.child == s) {
            return info.joint;
        }
    }
    return std::nullopt;
}

Result<BodyModel> BodyModel::fromHeight(double heightM) {
    if (!std::isfinite(heightM) || heightM < kMinHeightM || heightM > kMaxHeightM) {
        return fail("The subject's height must be between 0.5 m and 2.5 m (got " +
                    std::to_string(heightM) + " m).");
    }
    BodyModel body;
    body.m_heightM = heightM;
    auto set = [&](Segment s, double ratio) {
        body.m_lengthM[index(s)] = ratio * heightM;
    };
    set(Segment::Pelvis, kPelvisPerHeight);
    set(Segment::Thorax, kThoraxPerHeight);
    set(Segment::Neck, kNeckPerHeight);
    set(Segment::Head, kHeadPerHeight);
    for (Segment s : {Segment::UpperArmL, Segment::UpperArmR}) {
        set(s, kUpperArmPerHeight);
    }
    for (Segment s : {Segment::ForearmL, Segment::ForearmR}) {
        set(s, kForearmPerHeight);
    }
    for (Segment s : {Segment::HandL, Segment::HandR}) {
        set(s, kHandPerHeight);
    }
    for (Segment s : {Segment::ThighL, Segment::ThighR}) {
        set(s, kThighPerHeight);
    }
    for (Segment s : {Segment::ShankL, Segment::ShankR}) {
        set(s, kShankPerHeight);
    }
    for (Segment s : {Segment::FootL, Segment::FootR}) {
        set(s, kFootLengthPerHeight);
    }
    // Winter's hip width is the breadth across the hips; we use it for the hip-joint centres too,
    // which keeps the model to one published figure per dimension.
    body.m_hipHalfWidthM = 0.5 * kHipWidthPerHeight * heightM;
    body.m_shoulderHalfWidthM = 0.5 * kShoulderWidthPerHeight * heightM;
    body.m_ankleHeightM = kAnkleHeightPerHeight * heightM;
    return body;
}

namespace {
Result<void> checkDimension(const char* what, double valueM) {
    if (!std::isfinite(valueM) || valueM < kMinSegmentLengthM || valueM > kMaxSegmentLengthM) {
        return fail(std::string("The ") + what + " must be between 1 cm and 1.5 m (got " +
                    std::to_string(valueM) + " m).");
    }
    return {};
}
} // namespace

Result<void> BodyModel::setHipWidthM(double widthM) {
    if (Result<void> ok = checkDimension("hip width", widthM); !ok) {
        return ok;
    }
    m_hipHalfWidthM = 0.5 * widthM;
    return {};
}

Result<void> BodyModel::setShoulderWidthM(double widthM) {
    if (Result<void> ok = checkDimension("shoulder width", widthM); !ok) {
        return ok;
    }
    m_shoulderHalfWidthM = 0.5 * widthM;
    return {};
}

Result<void> BodyModel::setAnkleHeightM(double heightM) {
    if (Result<void> ok = checkDimension("ankle height", heightM); !ok) {
        return ok;
    }
    m_ankleHeightM = heightM;
    return {};
}

Result<void> BodyModel::setSegmentLengthM(Segment s, double lengthM) {
    if (index(s) >= kSegmentCount) {
        return fail("Unknown body segment.");
    }
    if (!std::isfinite(lengthM) || lengthM < kMinSegmentLengthM || lengthM > kMaxSegmentLengthM) {
        return fail("The length of the " + std::string(segmentName(s)) +
                    " must be between 1 cm and 1.5 m (got " + std::to_string(lengthM) + " m).");
    }
    m_lengthM[index(s)] = lengthM;
    return {};
}

Eigen::Vector3d BodyModel::originInParentM(Segment s) const {
    const double trunkM = segmentLengthM(Segment::Thorax);
    switch (s) {
    case Segment::Pelvis:
        return Eigen::Vector3d::Zero();
    case Segment::Thorax:
        return {0.0, segmentLengthM(Segment::Pelvis), 0.0};
    case Segment::Neck:
        return {0.0, trunkM, 0.0};
    case Segment::Head:
        return {0.0, segmentLengthM(Segment::Neck), 0.0};
    case Segment::UpperArmL:
        return {0.0, trunkM, -m_shoulderHalfWidthM};
    case Segment::UpperArmR:
        return {0.0, trunkM, m_shoulderHalfWidthM};
    case Segment::ThighL:
        return {0.0, 0.0, -m_hipHalfWidthM};
    case Segment::ThighR:
        return {0.0, 0.0, m_hipHalfWidthM};
    case Segment::ForearmL:
    case Segment::ForearmR:
    case Segment::HandL:
    case Segment::HandR:
    case Segment::ShankL:
    case Segment::ShankR:
    case Segment::FootL:
    case Segment::FootR:
        // Limb segments start at their parent's distal end.
        return distalEndInSegmentM(*segmentInfo(s).parent);
    }
    return Eigen::Vector3d::Zero();
}

Eigen::Vector3d BodyModel::distalEndInSegmentM(Segment s) const {
    const double lengthM = segmentLengthM(s);
    switch (s) {
    case Segment::Pelvis:
    case Segment::Thorax:
    case Segment::Neck:
    case Segment::Head:
        return {0.0, lengthM, 0.0};
    case Segment::FootL:
    case Segment::FootR:
        return {lengthM, 0.0, 0.0};
    default:
        return {0.0, -lengthM, 0.0};
    }
}

Eigen::Vector3d BodyModel::sensorSiteInSegmentM(Segment s) const {
    const Eigen::Vector3d middle = 0.5 * distalEndInSegmentM(s);
    if (s == Segment::Pelvis || s == Segment::Thorax) {
        return middle + Eigen::Vector3d(-kBackSensorDepthPerHeight * m_heightM, 0.0, 0.0);
    }
    return middle;
}

double BodyModel::ankleHeightM() const {
    return m_ankleHeightM;
}

} // namespace rehab::motion
