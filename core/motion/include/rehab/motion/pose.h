// A pose of the whole body: one world orientation per segment plus the pelvis position, and the
// joint positions forward kinematics derives from it.
//
// The world frame is East-North-Up (x east, y north, z up), the frame the sensor fusion estimates in.
#pragma once

#include "rehab/motion/body_model.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace rehab::motion {

struct Pose {
    double timeS = 0.0;
    std::array<Eigen::Quaterniond, kSegmentCount> qWorldFromSegment;
    Eigen::Vector3d pelvisPositionM = Eigen::Vector3d::Zero();

    /// Every segment in the neutral standing pose, facing north, pelvis at `pelvisPositionM`.
    static Pose neutral(const Eigen::Vector3d& pelvisPositionM = Eigen::Vector3d::Zero());
};

/// Segment frame -> world frame rotation of the neutral pose when the subject faces north:
/// anterior (x) to north, superior (y) to up, right (z) to east.
Eigen::Quaterniond qWorldFromBodyFacingNorth();

/// Joint positions of a pose, in the world frame, metres.
struct SkeletonPoints {
    std::array<Eigen::Vector3d, kSegmentCount> originM;  ///< each segment's proximal joint
    std::array<Eigen::Vector3d, kSegmentCount> distalEndM;
};

/// Forward kinematics down the tree from the pelvis (the paper's eq. 10-13, written as rotations and
/// offsets): a child's origin is its parent's origin plus the parent's rotation applied to the offset.
SkeletonPoints forwardKinematics(const BodyModel& body, const Pose& pose);

} // namespace rehab::motion
