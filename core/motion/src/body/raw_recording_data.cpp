// The raw recording's queries (raw_recording_data.h).
#include "rehab/motion/raw_recording_data.h"

#include <algorithm>

namespace rehab::motion {

std::optional<NodeId> RawRecording::nodeOnSegment(Segment segment) const {
    for (const RawNode& node : nodes) {
        if (node.segment == segment) {
            return node.id;
        }
    }
    return std::nullopt;
}

const RawNode* RawRecording::findNode(NodeId id) const {
    for (const RawNode& node : nodes) {
        if (node.id == id) {
            return &node;
        }
    }
    return nullptr;
}

double RawRecording::startTimeS() const {
    return samples.empty() ? 0.0 : samples.front().sample.timeS;
}

double RawRecording::endTimeS() const {
    return samples.empty() ? 0.0 : samples.back().sample.timeS;
}

std::vector<ImuSample> RawRecording::samplesOfNode(NodeId id) const {
    std::vector<ImuSample> out;
    for (const NodeSample& s : samples) {
        if (s.nodeId == id) {
            out.push_back(s.sample);
        }
    }
    return out;
}

} // namespace rehab::motion
