// Node setup presets and the rules that map them onto a source's nodes.
#include "rehab/session/node_setup.h"

#include "rehab/motion/pose_estimator.h"

#include <algorithm>
#include <string_view>

namespace rehab::session {

using motion::Segment;

namespace {

constexpr std::array kFullBody{
    Segment::Pelvis,   Segment::Thorax,   Segment::Head,   Segment::UpperArmL, Segment::UpperArmR,
    Segment::ForearmL, Segment::ForearmR, Segment::HandL,  Segment::HandR,     Segment::ThighL,
    Segment::ThighR,   Segment::ShankL,   Segment::ShankR, Segment::FootL,     Segment::FootR};
constexpr std::array kRightArm{Segment::Thorax, Segment::UpperArmR, Segment::ForearmR,
                               Segment::HandR};
constexpr std::array kLeftLeg{Segment::Pelvis, Segment::ThighL, Segment::ShankL, Segment::FootL};
constexpr std::array kBothLegs{Segment::Pelvis, Segment::ThighL, Segment::ThighR, Segment::ShankL,
                               Segment::ShankR, Segment::FootL,  Segment::FootR};

// The English names are marked for translation in the UI's context.
const std::array<NodeSetupPresetInfo, 4> kPresets{{
    {NodeSetupPreset::FullBody, "full_body", "Full body (15 nodes)", kFullBody},
    {NodeSetupPreset::RightArm, "right_arm", "Right arm", kRightArm},
    {NodeSetupPreset::LeftLeg, "left_leg", "Left leg", kLeftLeg},
    {NodeSetupPreset::BothLegs, "both_legs", "Both legs", kBothLegs},
}};

void sortBySegment(std::vector<NodeAssignment>& setup) {
    std::sort(setup.begin(), setup.end(), [](const NodeAssignment& a, const NodeAssignment& b) {
        return motion::index(a.segment) < motion::index(b.segment);
    });
}

} // namespace

std::span<const NodeSetupPresetInfo> nodeSetupPresets() {
    return kPresets;
}

const NodeSetupPresetInfo& nodeSetupPresetInfo(NodeSetupPreset preset) {
    return kPresets[static_cast<std::size_t>(preset)];
}

std::optional<NodeSetupPreset> nodeSetupPresetFromKey(std::string_view key) {
    for (const auto& info : kPresets) {
        if (key == info.key) {
            return info.preset;
        }
    }
    return std::nullopt;
}

std::vector<NodeAssignment> applyPreset(NodeSetupPreset preset,
                                        const std::vector<acquisition::NodeDescriptor>& nodes) {
    const auto segments = nodeSetupPresetInfo(preset).segments;
    std::vector<NodeAssignment> setup;
    std::vector<bool> used(nodes.size(), false);
    std::array<bool, motion::kSegmentCount> filled{};
    // First the nodes that already sit on one of the preset's segments.
    for (const Segment segment : segments) {
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            if (!used[i] && nodes[i].assigned && nodes[i].segment == segment) {
                setup.push_back({nodes[i].nodeId, segment});
                used[i] = true;
                filled[motion::index(segment)] = true;
                break;
            }
        }
    }
    // Then the remaining segments, to the remaining nodes in id order.
    std::vector<std::size_t> free;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (!used[i]) {
            free.push_back(i);
        }
    }
    std::sort(free.begin(), free.end(),
              [&](std::size_t a, std::size_t b) { return nodes[a].nodeId < nodes[b].nodeId; });
    auto next = free.begin();
    for (const Segment segment : segments) {
        if (filled[motion::index(segment)] || next == free.end()) {
            continue;
        }
        setup.push_back({nodes[*next].nodeId, segment});
        ++next;
    }
    sortBySegment(setup);
    return setup;
}

std::array<bool, motion::kSegmentCount> trackedSegments(std::span<const NodeAssignment> setup) {
    std::array<bool, motion::kSegmentCount> tracked{};
    for (const auto& a : setup) {
        tracked[motion::index(a.segment)] = true;
    }
    return tracked;
}

bool isAngleMeasured(motion::AngleChannel channel,
                     const std::array<bool, motion::kSegmentCount>& segmentTracked) {
    return motion::angleMeasurable(channel, segmentTracked);
}

std::vector<acquisition::NodeDescriptor>
applyAssignments(const std::vector<acquisition::NodeDescriptor>& sourceNodes,
                 std::span<const NodeAssignment> setup) {
    std::vector<acquisition::NodeDescriptor> nodes = sourceNodes;
    for (auto& node : nodes) {
        node.assigned = false;
    }
    for (const auto& a : setup) {
        auto it = std::find_if(nodes.begin(), nodes.end(),
                               [&](const auto& n) { return n.nodeId == a.nodeId; });
        if (it == nodes.end()) {
            acquisition::NodeDescriptor added;
            added.nodeId = a.nodeId;
            added.label = QStringLiteral("node-%1").arg(a.nodeId);
            nodes.push_back(added);
            it = nodes.end() - 1;
        }
        it->segment = a.segment;
        it->assigned = true;
    }
    return nodes;
}

std::vector<Segment> functionalCalibrationSegments(std::span<const NodeAssignment> setup) {
    // Trunk first (the pelvis gives the body's heading), then the arms and the legs, proximal
    // before distal, left before right: the order a clinician walks round the patient.
    static constexpr std::array kOrder{Segment::Pelvis,    Segment::Thorax,   Segment::Head,
                                       Segment::UpperArmL, Segment::ForearmL, Segment::UpperArmR,
                                       Segment::ForearmR,  Segment::ThighL,   Segment::ShankL,
                                       Segment::FootL,     Segment::ThighR,   Segment::ShankR,
                                       Segment::FootR};
    const auto tracked = trackedSegments(setup);
    std::vector<Segment> out;
    for (const Segment s : kOrder) {
        if (tracked[motion::index(s)]) {
            out.push_back(s);
        }
    }
    return out;
}

} // namespace rehab::session
