// C3D export of a session for clinical gait and biomechanics software (docs/formats.md, "C3D
// export"), written from the format's specification: Motion Lab Systems, "The C3D File Format -
// A Technical User Guide" (c3d.org, https://www.c3d.org/docs/C3D_User_Guide.pdf). Intel byte
// order (processor type 84), floating-point data (negative POINT:SCALE), no analog data.
//
// Points, in millimetres in the East-North-Up world (X east, Y north, Z up):
// - the joint centres: every segment's origin (MidHip for the pelvis, SpineJC, NeckJC, HeadBase,
//   L/RShoulderJC, L/RElbowJC, L/RWristJC, L/RHipJC, L/RKneeJC, L/RAnkleJC) and the distal ends
//   of the head, hands and feet (HeadTop, L/RHandEnd, L/RToe);
// - the clinical angles stored the way clinical gait software stores model outputs: as points
//   listed in POINT:ANGLES with POINT:ANGLE_UNITS "deg", labelled SpineAngles, NeckAngles,
//   L/RShoulderAngles, L/RElbowAngles, L/RWristAngles, L/RHipAngles, L/RKneeAngles,
//   L/RAnkleAngles, with X = flexion (dorsiflexion), Y = abduction (lateral bending), Z = internal
//   (axial) rotation in this program's signs; hinge joints have Y = Z = 0. A frame in which an
//   angle has no value has the point's residual -1 (invalid), as the specification says.
// Metadata: MANUFACTURER (RehabMotion and its version), SUBJECTS:NAMES (the clinic identifier),
// and a SESSION group (id, date, kind, exercise, SIMULATED flag and text; the patient's name and
// date of birth only when not pseudonymised).
#pragma once

#include "rehab/reporting/export_data.h"

#include <QByteArray>
#include <optional>
#include <vector>

namespace rehab::reporting {

/// One angle point: its label and the channel written as its X, Y and Z.
struct C3dAnglePoint {
    const char* label;
    motion::Joint joint;
    std::optional<motion::AngleChannel> x;
    std::optional<motion::AngleChannel> y;
    std::optional<motion::AngleChannel> z;
};
const std::vector<C3dAnglePoint>& c3dAnglePoints();

/// The label of a segment's origin (joint centre) and, for the head, hands and feet, of its
/// distal end (empty otherwise).
const char* c3dOriginLabel(motion::Segment segment);
const char* c3dEndLabel(motion::Segment segment);

/// The whole file. Fails for a motion without frames.
Result<QByteArray> writeC3d(const MotionExport& motion);

} // namespace rehab::reporting
