// The neutral pose and forward kinematics of the body model.
#include "rehab/motion/pose.h"

namespace rehab::motion {

Eigen::Quaterniond qWorldFromBodyFacingNorth() {
    // Columns are the body axes in the world: anterior -> north, superior -> up, right -> east.
    Eigen::Matrix3d rWorldFromBody;
    rWorldFromBody << 0.0, 0.0, 1.0, //
        1.0, 0.0, 0.0,               //
        0.0, 1.0, 0.0;
    return Eigen::Quaterniond(rWorldFromBody);
}

Pose Pose::neutral(const Eigen::Vector3d& pelvisPositionM) {
    Pose pose;
    pose.qWorldFromSegment.fill(qWorldFromBodyFacingNorth());
    pose.pelvisPositionM = pelvisPositionM;
    return pose;
}

SkeletonPoints forwardKinematics(const BodyModel& body, const Pose& pose) {
    SkeletonPoints points;
    // The segment table lists every parent before its children, so one pass suffices.
    for (const SegmentInfo& info : segmentTable()) {
        const std::size_t i = index(info.segment);
        if (info.parent) {
            const std::size_t p = index(*info.parent);
            points.originM[i] =
                points.originM[p] + pose.qWorldFromSegment[p] * body.originInParentM(info.segment);
        } else {
            points.originM[i] = pose.pelvisPositionM;
        }
        points.distalEndM[i] =
            points.originM[i] + pose.qWorldFromSegment[i] * body.distalEndInSegmentM(info.segment);
    }
    return points;
}

} // namespace rehab::motion
