// Joint angles of a pose: the walking skeleton's name for the clinical angles. The angle channels,
// their decomposition and their limits live in clinical_angles.h; this header keeps the older entry
// point for code written against the hinge-only version.
#pragma once

#include "rehab/motion/clinical_angles.h"

namespace rehab::motion {

/// Every clinical angle of a pose (the hinge angles among them), radians, by AngleChannel; the
/// same as clinicalAngles().
AngleValues hingeAngles(const Pose& pose);

} // namespace rehab::motion
