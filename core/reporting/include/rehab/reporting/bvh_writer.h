// BVH (Biovision Hierarchy) export of a session's skeleton motion, for animation tools such as
// Blender (docs/formats.md, "BVH export").
//
// HIERARCHY: the 16 segments of the body model as joints rooted at the pelvis, named as in the raw
// format (pelvis, thorax, ..., foot_r), each OFFSET the segment's origin in its parent in the
// patient's neutral standing pose (body model scaled by height), in centimetres, with End Sites at
// the head, hands and feet. The root has 6 channels (Xposition Yposition Zposition Zrotation
// Xrotation Yrotation), every other joint 3 (Zrotation Xrotation Yrotation): local = Rz Rx Ry.
//
// Axes: the BVH convention of Y up. The file's world is the East-North-Up world turned so that
// X = west, Y = up, Z = north; in the rest pose (every rotation 0) the skeleton stands facing +Z
// (north) with its right side towards -X. A joint's rotation is its segment's rotation relative
// to its parent's (q_ParentFromChild of docs/formats.md) written in those axes.
//
// BVH has no comment syntax that readers accept, so simulated data is labelled in the root's
// name: "SIMULATED_pelvis".
#pragma once

#include "rehab/reporting/export_data.h"

#include <QByteArray>

namespace rehab::reporting {

/// The BVH root's name: "pelvis", or "SIMULATED_pelvis" for simulated data.
QString bvhRootName(const MotionExport& motion);

/// Rotation from the East-North-Up world to the file's world (X west, Y up, Z north).
Eigen::Quaterniond qBvhFromEnu();
/// Rotation from a segment's frame (x anterior, y superior, z right) to the BVH rest axes.
Eigen::Quaterniond qBvhRestFromSegment();

/// The whole file.
QByteArray writeBvh(const MotionExport& motion);

} // namespace rehab::reporting
