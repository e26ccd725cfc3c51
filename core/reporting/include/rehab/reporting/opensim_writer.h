// OpenSim exports (docs/formats.md, "OpenSim exports"):
//
// - Orientations (.sto) for OpenSense's IMU inverse kinematics: the header fields OpenSense reads
//   (DataRate, DataType=Quaternion, version=3, OpenSimVersion, endheader), then a tab-separated
//   table `time` plus one column per measured segment named `<OpenSim body>_imu` (pelvis_imu,
//   torso_imu, head_imu, humerus_r_imu, radius_r_imu, hand_r_imu, femur_r_imu, tibia_r_imu,
//   calcn_r_imu and the _l ones), each cell the quaternion `w,x,y,z` of that segment's calibrated
//   orientation (a virtual IMU aligned with the segment frame, which is OpenSim's body frame: x
//   forward, y up, z right) in the East-North-Up world. That world is Z up while OpenSim's ground
//   is Y up: IMU IK needs sensor_to_opensim_rotations = -1.5707963 0 0 (the header says so).
// - Motion (.mot) of the clinical angles, inDegrees=yes: OpenSim coordinate names where the
//   coordinate exists with the same meaning (opensimCoordinateOf), this program's angle names
//   otherwise.
#pragma once

#include "rehab/reporting/export_data.h"

#include <QByteArray>
#include <optional>

namespace rehab::reporting {

/// The `<body>_imu` column of a segment ("humerus_r_imu" for upper_arm_r); empty for the neck,
/// which OpenSim models have no body for.
QString openSenseImuName(motion::Segment segment);

/// An OpenSim coordinate (Rajagopal et al. 2016 full-body model, whose hip, knee, ankle, lumbar
/// and shoulder coordinates follow gait2392's names) a clinical angle is written as, and the sign
/// that turns the angle into it (e.g. hip_adduction_r = -hip_r_abduction).
struct OpenSimCoordinate {
    QString name;
    double sign = 1.0;
};
/// The coordinate of a channel; for angles without an OpenSim coordinate of the same meaning,
/// the channel's own name with sign +1.
OpenSimCoordinate opensimCoordinateOf(motion::AngleChannel channel);

QByteArray writeOpenSenseOrientations(const MotionExport& motion);
QByteArray writeOpenSimMotion(const MotionExport& motion);

} // namespace rehab::reporting
