// The paper's hierarchical body model (§4.1, Table 1): 16 bones rooted at the pelvis, 14 joints
// with their types, degrees of freedom and activity limits, and segment lengths from the subject's
// height.
//
// Segment frame convention (also part of the raw recording format, docs/formats.md): in the neutral
// standing pose every segment frame is aligned with the body: x anterior, y superior (along the
// limb segments towards their proximal end), z to the subject's right. A segment's origin is its
// proximal joint; the pelvis origin is the midpoint between the hip joints.
#pragma once

#include "rehab/motion/result.h"

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace rehab::motion {

enum class Segment : std::uint8_t {
    Pelvis,
    Thorax,
    Neck,
    Head,
    UpperArmL,
    UpperArmR,
    ForearmL,
    ForearmR,
    HandL,
    HandR,
    ThighL,
    ThighR,
    ShankL,
    ShankR,
    FootL,
    FootR,
};
inline constexpr std::size_t kSegmentCount = 16;

enum class Joint : std::uint8_t {
    Spine,
    Cervical,
    ShoulderL,
    ShoulderR,
    ElbowL,
    ElbowR,
    WristL,
    WristR,
    HipL,
    HipR,
    KneeL,
    KneeR,
    AnkleL,
    AnkleR,
};
inline constexpr std::size_t kJointCount = 14;

enum class JointType : std::uint8_t { Universal, Hinge };

/// One row of the paper's Table 1, attached to the two segments it connects.
struct JointInfo {
    Joint joint;
    std::string_view name; ///< e.g. "elbow_r"; the spine and the neck have no side.
    Segment parent;        ///< the segment whose frame the joint rotation is expressed in
    Segment child;         ///< the segment whose origin is this joint
    JointType type;
    int degreesOfFreedom;
    double limitMinRad; ///< activity limits of Table 1
    double limitMaxRad;
};

struct SegmentInfo {
    Segment segment;
    std::string_view name; ///< as in the raw recording format: "upper_arm_r", "shank_l", ...
    std::optional<Segment> parent;
};

constexpr std::size_t index(Segment s) {
    return static_cast<std::size_t>(s);
}
constexpr std::size_t index(Joint j) {
    return static_cast<std::size_t>(j);
}

const std::array<SegmentInfo, kSegmentCount>& segmentTable();
const std::array<JointInfo, kJointCount>& jointTable();

const SegmentInfo& segmentInfo(Segment s);
const JointInfo& jointInfo(Joint j);
std::string_view segmentName(Segment s);
std::optional<Segment> segmentFromName(std::string_view name);
/// The joint at the proximal end of a segment; none for the pelvis (the root) and the head, which
/// is rigidly attached to the neck (Table 1 has no joint between them).
std::optional<Joint> proximalJoint(Segment s);

/// Segment lengths and joint offsets of one subject, in metres.
class BodyModel {
public:
    static constexpr double kMinHeightM = 0.5;
    static constexpr double kMaxHeightM = 2.5;

    /// Lengths from the subject's height by the anthropometric ratios of Drillis & Contini (1966)
    /// as given in Winter, "Biomechanics and Motor Control of Human Movement", 4th ed. 2009,
    /// Fig. 4.1. Heights outside 0.5-2.5 m are refused.
    static Result<BodyModel> fromHeight(double heightM);

    double heightM() const { return m_heightM; }
    /// The distance from a segment's origin to its distal end (along -y of its frame, except the
    /// foot, whose length runs along +x, and the pelvis and thorax, which run along +y).
    double segmentLengthM(Segment s) const { return m_lengthM[index(s)]; }
    /// Changes one segment's length (e.g. measured on the patient); refuses lengths outside 1
    /// cm-1.5 m.
    Result<void> setSegmentLengthM(Segment s, double lengthM);

    /// Changes the breadth across the hip-joint centres, the breadth across the shoulders and the
    /// ankle height (e.g. from a per-patient skeleton file); each must lie within 1 cm-1.5 m.
    Result<void> setHipWidthM(double widthM);
    Result<void> setShoulderWidthM(double widthM);
    Result<void> setAnkleHeightM(double heightM);

    /// Where a segment's origin sits in its parent's frame in the neutral pose (zero for the
    /// pelvis).
    Eigen::Vector3d originInParentM(Segment s) const;
    /// The segment's distal end (the point a bone is drawn to) in its own frame.
    Eigen::Vector3d distalEndInSegmentM(Segment s) const;
    /// Height of the ankle joint above the ground in the neutral stance (0.039 H, Winter 2009).
    double ankleHeightM() const;
    /// Where a sensor strapped to the middle of the segment sits, in the segment frame.
    Eigen::Vector3d sensorSiteInSegmentM(Segment s) const;

private:
    double m_heightM = 1.75;
    std::array<double, kSegmentCount> m_lengthM{};
    double m_hipHalfWidthM = 0.0;
    double m_shoulderHalfWidthM = 0.0;
    double m_ankleHeightM = 0.0;
};

} // namespace rehab::motion
