// The node setup: which sensor node sits on which body segment. The presets for the setups a
// clinic uses most (full body, one arm, one or both legs), the rule that maps a preset onto the
// nodes a source offers, and which joint angles a setup can measure (a joint needs a node on both
// of the segments it connects).
#pragma once

#include "rehab/acquisition/sensor_source.h"
#include "rehab/motion/body_model.h"
#include "rehab/motion/clinical_angles.h"

#include <Eigen/Geometry>
#include <QString>
#include <array>
#include <optional>
#include <span>
#include <vector>

namespace rehab::session {

/// One node on one segment.
struct NodeAssignment {
    motion::NodeId nodeId = 0;
    motion::Segment segment = motion::Segment::Pelvis;

    friend bool operator==(const NodeAssignment&, const NodeAssignment&) = default;
};

/// One node's posture calibration: the constant rotation from its sensor frame to the frame of
/// the segment it is strapped to (motion/posture_calibration.h).
struct NodeMountingEntry {
    motion::NodeId nodeId = 0;
    Eigen::Quaterniond qSegmentFromSensor = Eigen::Quaterniond::Identity();
};

enum class NodeSetupPreset : std::uint8_t { FullBody, RightArm, LeftLeg, BothLegs };

struct NodeSetupPresetInfo {
    NodeSetupPreset preset;
    const char* key; ///< stable name for settings and the command line, e.g. "right_arm"
    const char*
        name; ///< English name for the UI (translated there, context rehab::session::NodeSetup)
    std::span<const motion::Segment> segments; ///< in body-model table order
};

/// Every preset, in enum order:
/// - full body: the 15 segments of a full suit (every one but the neck, which moves with the head);
/// - right arm: thorax, right upper arm, forearm and hand (shoulder, elbow and wrist);
/// - left leg: pelvis, left thigh, shank and foot (hip, knee and ankle);
/// - both legs: pelvis, both thighs, shanks and feet.
std::span<const NodeSetupPresetInfo> nodeSetupPresets();
const NodeSetupPresetInfo& nodeSetupPresetInfo(NodeSetupPreset preset);
std::optional<NodeSetupPreset> nodeSetupPresetFromKey(std::string_view key);

/// The preset applied to the nodes a source offers: a node already on one of the preset's segments
/// keeps it (a simulated suit or a labelled suit then comes out unchanged), the preset's remaining
/// segments go to the remaining nodes in id order. Segments without a node and nodes without a
/// segment stay unassigned. The result is in segment-table order.
std::vector<NodeAssignment> applyPreset(NodeSetupPreset preset,
                                        const std::vector<acquisition::NodeDescriptor>& nodes);

/// Whether the angle can be measured with nodes on `segments`: its joint's parent and child
/// segments both carry a node (the neck counts as tracked with the head).
bool isAngleMeasured(motion::AngleChannel channel,
                     const std::array<bool, motion::kSegmentCount>& segmentTracked);
/// The segments the assignments cover.
std::array<bool, motion::kSegmentCount> trackedSegments(std::span<const NodeAssignment> setup);

/// The source's nodes with the assignments applied: assigned nodes get their segment and
/// `assigned` = true, all others `assigned` = false. Assigned ids the source does not (yet) list
/// are added, labelled "node-<id>".
std::vector<acquisition::NodeDescriptor>
applyAssignments(const std::vector<acquisition::NodeDescriptor>& sourceNodes,
                 std::span<const NodeAssignment> setup);

/// The segments whose functional movement the posture calibration asks for, in the order the
/// wizard goes through them (trunk, arms, legs; the hands have none: the wrist turns about the
/// hand's x axis, so they are calibrated by the static pose).
std::vector<motion::Segment> functionalCalibrationSegments(std::span<const NodeAssignment> setup);

} // namespace rehab::session
