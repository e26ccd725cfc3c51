// The walking skeleton's entry point for joint angles, now the full clinical set.
#include "rehab/motion/joint_angles.h"

namespace rehab::motion {

AngleValues hingeAngles(const Pose& pose) {
    return clinicalAngles(pose);
}

} // namespace rehab::motion
