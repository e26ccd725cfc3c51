// The live pipeline's per-sample work.
#include "rehab/session/pipeline.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace rehab::session {

using motion::Segment;

Pipeline::Pipeline(std::shared_ptr<PipelineOutput> output, QObject* parent)
    : QObject(parent)
    , m_output(std::move(output)) {
    m_nodeOfSegment.fill(-1);
}

motion::NodeCalibratorParams Pipeline::calibratorParams() const {
    motion::NodeCalibratorParams params;
    params.sampleRateHz = m_sampleRateHz;
    return params;
}

bool Pipeline::configure(const std::vector<acquisition::NodeDescriptor>& nodes, double sampleRateHz,
                         double subjectHeightM, const PipelineSettings& settings) {
    auto body = motion::BodyModel::fromHeight(subjectHeightM);
    if (!body || !(sampleRateHz > 0.0) || !std::isfinite(sampleRateHz)) {
        return false;
    }
    m_body = *body;
    m_sampleRateHz = sampleRateHz;
    m_settings = settings;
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
        motion::SensorCalibration calibration;
        calibration.nodeKey = "node-" + std::to_string(node.nodeId);
        for (const auto& entry : settings.calibrations) {
            if (entry.nodeId == node.nodeId) {
                calibration = entry.calibration;
                break;
            }
        }
        state.calibrator.emplace(std::move(calibration), calibratorParams());
        state.filter = motion::makeOrientationFilter(settings.filterKind, settings.useMagnetometer);
        m_nodes.push_back(std::move(state));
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
    m_openFrameStartS.reset();
    m_openFrameNodeCount = 0;
    m_range.reset();
    m_output->clear();
    {
        const std::lock_guard lock(m_snapshotMutex);
        m_snapshot.clear();
        for (const auto& node : m_nodes) {
            m_snapshot.push_back(node.calibrator->calibration());
        }
    }
    m_nextSnapshot = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    return true;
}

bool Pipeline::setNodeCalibration(motion::NodeId nodeId,
                                  const motion::SensorCalibration& calibration) {
    NodeState* node = findNode(nodeId);
    if (node == nullptr) {
        return false;
    }
    node->calibrator.emplace(calibration, calibratorParams());
    const std::size_t i = static_cast<std::size_t>(node - m_nodes.data());
    const std::lock_guard lock(m_snapshotMutex);
    m_snapshot[i] = node->calibrator->calibration();
    return true;
}

bool Pipeline::setMagCalibration(motion::NodeId nodeId, const motion::MagCalibration& mag) {
    NodeState* node = findNode(nodeId);
    if (node == nullptr) {
        return false;
    }
    node->calibrator->setMagCalibration(mag);
    const std::size_t i = static_cast<std::size_t>(node - m_nodes.data());
    const std::lock_guard lock(m_snapshotMutex);
    m_snapshot[i].mag = mag;
    return true;
}

std::vector<motion::SensorCalibration> Pipeline::calibrationSnapshot() const {
    const std::lock_guard lock(m_snapshotMutex);
    return m_snapshot;
}

void Pipeline::publishCalibrationSnapshot() {
    const std::lock_guard lock(m_snapshotMutex);
    // Only the tracked gyroscope part changes while streaming; copying it allocates nothing.
    for (std::size_t i = 0; i < m_nodes.size() && i < m_snapshot.size(); ++i) {
        const motion::GyroBiasEstimator& bias = m_nodes[i].calibrator->gyroBiasEstimator();
        if (bias.hasEstimate()) {
            m_snapshot[i].gyro = bias.calibration();
        }
    }
}

const motion::OrientationFilter* Pipeline::filterOf(motion::NodeId nodeId) const {
    const NodeState* node = findNode(nodeId);
    return node != nullptr ? node->filter.get() : nullptr;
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

const Pipeline::NodeState* Pipeline::findNode(motion::NodeId id) const {
    for (const auto& node : m_nodes) {
        if (node.nodeId == id) {
            return &node;
        }
    }
    return nullptr;
}

void Pipeline::closeOpenFrame() {
    if (!m_openFrameStartS) {
        return;
    }
    finishFrame(m_openFrameLatestS);
    m_output->publishFrame(m_frame);
    m_openFrameStartS.reset();
    m_openFrameNodeCount = 0;
    for (auto& node : m_nodes) {
        node.inOpenFrame = false;
    }
}

void Pipeline::processBatch(const acquisition::SampleBatch& batch) {
    if (!m_body) {
        m_droppedSamples += batch.size();
        return;
    }
    const double periodS = 1.0 / m_sampleRateHz;
    const double halfPeriodS = 0.5 * periodS;
    for (const auto& nodeSample : batch) {
        NodeState* node = findNode(nodeSample.nodeId);
        const double timeS = nodeSample.sample.timeS;
        if (node == nullptr || !std::isfinite(timeS) ||
            (node->lastTimeS && timeS <= *node->lastTimeS)) {
            ++m_droppedSamples;
            continue;
        }
        if (m_openFrameStartS && (node->inOpenFrame || timeS - *m_openFrameStartS >= halfPeriodS)) {
            closeOpenFrame();
        }
        if (!m_openFrameStartS) {
            m_openFrameStartS = timeS;
            m_openFrameLatestS = timeS;
        }
        m_openFrameLatestS = std::max(m_openFrameLatestS, timeS);
        node->inOpenFrame = true;
        ++m_openFrameNodeCount;

        // Across a gap too long to fill the node's motion is unknown: integrating the first rate
        // after it over the whole gap would turn by an invented angle, so it counts as one period.
        const double dtS =
            node->lastTimeS && !nodeSample.afterGap ? timeS - *node->lastTimeS : periodS;
        const motion::ImuSample calibrated = node->calibrator->process(nodeSample.sample);
        node->filter->update(calibrated, dtS);
        node->lastTimeS = timeS;
        if (m_openFrameNodeCount == m_nodes.size()) {
            closeOpenFrame();
        }
    }
    if (const auto now = std::chrono::steady_clock::now(); now >= m_nextSnapshot) {
        publishCalibrationSnapshot();
        m_nextSnapshot = now + std::chrono::seconds(1);
    }
}

motion::Pose Pipeline::assemblePose(double timeS) const {
    motion::Pose pose = motion::Pose::neutral({0.0, 0.0, m_pelvisHeightM});
    pose.timeS = timeS;
    // A node counts once its filter has an estimate; until then its segment moves with its parent.
    const auto trackedNode = [this](Segment s) -> const NodeState* {
        const int node = m_nodeOfSegment[motion::index(s)];
        const NodeState* state = node >= 0 ? &m_nodes[static_cast<std::size_t>(node)] : nullptr;
        return state != nullptr && state->filter->isInitialised() ? state : nullptr;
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
            q = node->filter->qWorldFromSensor();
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
