// The two records of motion that travel from the estimator to the screen, storage and exports:
// the body at one instant (BodyFrame) and its clinical angles alone (AngleFrame). The live
// pipeline, replay, the offline estimator and the BVH, C3D and OpenSim writers all use these two;
// no layer has its own copy (issue 21 item 4).
#pragma once

#include "rehab/motion/body_model.h"
#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/pose.h"

#include <array>
#include <cstdint>

namespace rehab::motion {

/// One frame: every segment's orientation at one instant, the joint positions and the angles.
struct BodyFrame {
    /// Counts the frames since the estimator was configured, from 1; 0 for a frame that did not
    /// come from a running estimator (a test's, an export's).
    std::uint64_t sequence = 0;
    double timeS = 0.0;      ///< the samples' clock (for a stored session: from its start)
    Pose pose;               ///< qWorldFromSegment (ENU world); the pelvis stands on the floor
    SkeletonPoints points;   ///< each segment's proximal joint and distal end, metres, world
    AngleValues anglesRad{}; ///< by AngleChannel; NaN where the angle is not measured
    /// Segments whose node had an orientation for this frame (the others move with their parent).
    std::array<bool, kSegmentCount> segmentLive{};
};

/// The clinical angles of one instant: what the recording stores and the curves draw.
struct AngleFrame {
    double timeS = 0.0;
    AngleValues anglesRad{}; ///< by AngleChannel, radians; NaN where not measured
};

} // namespace rehab::motion
