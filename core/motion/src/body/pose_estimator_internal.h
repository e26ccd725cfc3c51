// What the estimator's causal mode (pose_estimator.cpp) and its offline mode
// (pose_estimator_offline.cpp) share. Private to the motion library.
#pragma once

#include "rehab/motion/body_model.h"
#include "rehab/motion/joint_heading.h"
#include "rehab/motion/posture_calibration.h"
#include "rehab/motion/units.h"

#include <Eigen/Geometry>
#include <cmath>
#include <optional>

namespace rehab::motion::estimator_detail {

/// The turn about the vertical (its angle) that makes a segment of a node seen at qNeutralSensor
/// in the neutral pose face bodyHeadingRad (joint_heading.h, step 1).
inline double neutralHeadingOffsetRad(const Eigen::Quaterniond& qNeutralSensor,
                                      const Eigen::Quaterniond& qSensorFromSegment,
                                      double bodyHeadingRad) {
    return std::remainder(bodyHeadingRad - headingOfRad(qNeutralSensor * qSensorFromSegment),
                          2.0 * kPi);
}

/// Whether the segment's proximal joint is a hinge whose heading the correction aligns, with
/// its parent segment.
/// The parent of a segment whose heading the hinge correction keeps to its parent's: below the
/// elbows and knees always, below the ankles in six-axis mode only. The ankle moves about two axes
/// (dorsiflexion and inversion), so a hinge constraint takes inversion for heading drift (1 deg
/// RMSE of inversion in the full-range test); with the field every heading is observed and the
/// constraint is not needed there, without it the foot has no other heading information.
inline std::optional<Segment> correctedHingeParent(const SegmentInfo& info, bool useMagnetometer) {
    const std::optional<Joint> joint = proximalJoint(info.segment);
    if (!joint || !hasAlignableHingeAxis(*joint)) {
        return std::nullopt;
    }
    if (useMagnetometer && (*joint == Joint::AnkleL || *joint == Joint::AnkleR)) {
        return std::nullopt;
    }
    const Segment parent = jointInfo(*joint).parent;
    return parent != info.segment ? std::optional<Segment>(parent) : std::nullopt;
}

} // namespace rehab::motion::estimator_detail
