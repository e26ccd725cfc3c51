// The raw recording in memory: the nodes of a session, every sample of every node and the
// calibration phases (issue 3, with the calibration phases and the mounting line of issue 5). The
// posture calibration, the batch angles and the simulator work on it; reading and writing it as the
// raw CSV format of docs/formats.md is raw_recording.h's business (library rehab_motion_io), so
// that the real-time core holds no file parser.
#pragma once

#include "rehab/motion/body_model.h"
#include "rehab/motion/imu_sample.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rehab::motion {

/// One `# node <id> segment <segment_name>` line.
struct RawNode {
    NodeId id = 0;
    Segment segment = Segment::Pelvis;
};

enum class RawPhaseKind : std::uint8_t {
    /// `# phase <t0_s> <t1_s> npose`: standing still in the neutral pose (arms at the sides, palms
    /// facing the thighs, looking forward).
    NPose,
    /// `# phase <t0_s> <t1_s> functional <segment>`: the segment is rotated back and forth about
    /// the
    /// z axis of its frame, starting in the direction of flexion of its proximal joint.
    Functional,
    /// `# phase <t0_s> <t1_s> walk`: the subject stands still, walks a few steps straight
    /// forward and stops again. The walking direction gives the body's heading (and so the pelvis
    /// node's mounting about the vertical), and the knees' flexion axes are estimated from the
    /// movement of thighs and shanks.
    Walk,
    /// `# phase <t0_s> <t1_s> hinge_axis <joint>` (knee_l, knee_r, elbow_l, elbow_r): the two
    /// segments of that hinge joint move freely (the joint flexing and the limb turning in
    /// several directions); the joint's flexion axis is estimated in both nodes' frames. The
    /// phase's segment is the joint's child (shank or forearm).
    HingeAxis,
};

struct RawPhase {
    double t0S = 0.0;
    double t1S = 0.0;
    RawPhaseKind kind = RawPhaseKind::NPose;
    /// The moved segment of a functional phase, the child segment of a hinge_axis phase's joint;
    /// empty for an N-pose or walk phase.
    std::optional<Segment> segment;
};

struct RawRecording {
    double sampleRateHz = 0.0;
    std::vector<RawNode> nodes;
    /// Every sample of every node, in time order (rows of different nodes interleaved).
    std::vector<NodeSample> samples;
    std::vector<RawPhase> phases;
    /// `# mounting identity`: every sensor frame coincides with its segment's frame.
    bool mountingIdentity = false;
    /// Header lines this code does not interpret, kept verbatim (with their '#') so that a
    /// recording read and written again loses nothing.
    std::vector<std::string> otherHeaderLines;

    /// The node on a segment, if any (the first one when several share a segment).
    std::optional<NodeId> nodeOnSegment(Segment segment) const;
    /// The declared node with this id, or nullptr.
    const RawNode* findNode(NodeId id) const;
    /// Time of the first and last sample; 0 for an empty recording.
    double startTimeS() const;
    double endTimeS() const;
    /// The samples of one node in time order.
    std::vector<ImuSample> samplesOfNode(NodeId id) const;
};

} // namespace rehab::motion
