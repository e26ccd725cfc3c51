// The live pipeline's per-sample work.
#include "rehab/session/pipeline.h"

#include <algorithm>

namespace rehab::session {

using motion::Segment;

Pipeline::Pipeline(std::shared_ptr<PipelineOutput> output, QObject* parent)
    : QObject(parent)
    , m_output(std::move(output)) {
    m_nodeOfSegment.fill(-1);
}

bool Pipeline::configure(const std::vector<acquisition::NodeDescriptor>& nodes, double sampleRateHz,
                         double subjectHeightM) {
    auto body = motion::BodyModel::fromHeight(subjectHeightM);
    if (!body || !(sampleRateHz > 0.0)) {
        return false;
    }
    m_body = *body;
    m_sampleRateHz = sampleRateHz;
    m_nodes.clear();
    m_nodeOfSegment.fill(-1);
    for (const auto& node : nodes) {
        if (m_nodeOfSegment[motion::index(node.segment)] >= 0) {
            continue;
        }
        m_nodeOfSegment[motion::index(node.segment)] = static_cast<int>(m_nodes.size());
        NodeState state;
        state.nodeId = node.nodeId;
        state.segment = node.segment;
        m_nodes.push_back(state);
    }

    // Stand the subject on the floor: the pelvis goes as high above the floor as its lowest point
    // lies below it in the neutral pose.
    const motion::SkeletonPoints neutral =
        motion::forwardKinematics(*m_body, motion::Pose::neutral());
    double lowestZ = 0.0;
    for (std::size_t i = 0; i < motion::kSegmentCount; ++i) {
        lowestZ = std::min({lowestZ, neutral.originM[i].z(), neutral.distalEndM[i].z()});
    }
    m_pelvisHeightM = -lowestZ;

    m_frameSequence = 0;
    m_droppedSamples = 0;
    m_range.reset();
    m_output->clear();
    return true;
}

void Pipeline::beginRecording() {
    m_range.reset();
    m_recording = true;
}

motion::RangeAccumulator Pipeline::endRecording() {
    m_recording = false;
    return m_range;
}

Pipeline::NodeState* Pipeline::findNode(motion::NodeId id) {
    // A handful of nodes: a linear scan beats a hash map and never allocates.
    for (auto& node : m_nodes) {
        if (node.nodeId == id) {
            return &node;
        }
    }
    return nullptr;
}

void Pipeline::processBatch(const acquisition::SampleBatch& batch) {
    if (!m_body) {
        m_droppedSamples += batch.size();
        return;
    }
    // Samples of one instant arrive together; a frame is complete when time moves on.
    std::optional<double> frameTimeS;
    bool published = false;
    for (const auto& nodeSample : batch) {
        NodeState* node = findNode(nodeSample.nodeId);
        const double timeS = nodeSample.sample.timeS;
        if (node == nullptr || (node->lastTimeS && timeS <= *node->lastTimeS)) {
            ++m_droppedSamples;
            continue;
        }
        if (frameTimeS && timeS > *frameTimeS) {
            finishFrame(*frameTimeS);
            published = true;
        }
        frameTimeS = timeS;
        const double dtS = node->lastTimeS ? timeS - *node->lastTimeS : 1.0 / m_sampleRateHz;
        node->filter.update(nodeSample.sample, dtS);
        node->lastTimeS = timeS;
    }
    if (frameTimeS) {
        finishFrame(*frameTimeS);
        published = true;
    }
    if (published) {
        m_output->publishFrame(m_frame);
    }
}

motion::Pose Pipeline::assemblePose(double timeS) const {
    motion::Pose pose = motion::Pose::neutral({0.0, 0.0, m_pelvisHeightM});
    pose.timeS = timeS;
    // A node counts once its filter has an estimate; until then its segment moves with its parent.
    const auto trackedNode = [this](Segment s) -> const NodeState* {
        const int node = m_nodeOfSegment[motion::index(s)];
        const NodeState* state = node >= 0 ? &m_nodes[static_cast<std::size_t>(node)] : nullptr;
        return state != nullptr && state->filter.isInitialised() ? state : nullptr;
    };
    const bool headTracked = trackedNode(Segment::Head) != nullptr;
    // Segments in table order visit parents before children, so a segment without a tracked node
    // takes its parent's orientation (it moves rigidly with it). The neck has no node of its own:
    // it moves with a tracked head (Table 1 has no joint between them), filled in below.
    for (const auto& info : motion::segmentTable()) {
        auto& q = pose.qWorldFromSegment[motion::index(info.segment)];
        if (const NodeState* node = trackedNode(info.segment)) {
            // Identity mounting in the walking skeleton: the posture calibration (body-model
            // issue) will insert q_SensorFromSegment here.
            q = node->filter.qWorldFromSensor();
        } else if (info.parent && !(info.segment == Segment::Neck && headTracked)) {
            q = pose.qWorldFromSegment[motion::index(*info.parent)];
        }
    }
    if (headTracked) {
        pose.qWorldFromSegment[motion::index(Segment::Neck)] =
            pose.qWorldFromSegment[motion::index(Segment::Head)];
    }
    return pose;
}

void Pipeline::finishFrame(double timeS) {
    m_frame.sequence = ++m_frameSequence;
    m_frame.timeS = timeS;
    m_frame.pose = assemblePose(timeS);
    m_frame.points = motion::forwardKinematics(*m_body, m_frame.pose);
    m_frame.anglesRad = motion::hingeAngles(m_frame.pose);
    m_output->pushAngles(AngleSample{timeS, m_frame.anglesRad});
    if (m_recording) {
        m_range.add(m_frame.anglesRad);
    }
}

} // namespace rehab::session
