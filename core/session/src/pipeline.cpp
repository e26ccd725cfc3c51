// The live pipeline: the causal estimator's frames into the PipelineOutput.
#include "rehab/session/pipeline.h"

#include "rehab/motion/posture_calibration.h"
#include "rehab/session/node_setup.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace rehab::session {

/// Publishes each frame the estimator completes; reuses the pipeline's frame, so no allocation.
class Pipeline::OutputSink final : public motion::FrameSink {
public:
    explicit OutputSink(Pipeline& pipeline)
        : m_pipeline(pipeline) {}
    void onFrame(const motion::EstimatedFrame& frame) override {
        LiveFrame& live = m_pipeline.m_frame;
        live.sequence = frame.sequence;
        live.timeS = frame.timeS;
        live.pose = frame.pose;
        live.points = frame.points;
        live.anglesRad = frame.anglesRad;
        m_pipeline.m_output->publishFrame(live);
        m_pipeline.m_output->pushAngles(AngleSample{frame.timeS, frame.anglesRad});
        if (m_pipeline.m_recording) {
            m_pipeline.m_range.add(frame.anglesRad);
        }
    }

private:
    Pipeline& m_pipeline;
};

Pipeline::Pipeline(std::shared_ptr<PipelineOutput> output, QObject* parent)
    : QObject(parent)
    , m_output(std::move(output)) {}

std::vector<motion::EstimatorNode>
estimatorNodesOf(const std::vector<acquisition::NodeDescriptor>& nodes,
                 const PipelineSettings& settings) {
    std::vector<motion::EstimatorNode> setup;
    for (const auto& node : nodes) {
        if (!node.assigned) {
            continue;
        }
        motion::EstimatorNode entry;
        entry.nodeId = node.nodeId;
        entry.segment = node.segment;
        entry.calibration.nodeKey = "node-" + std::to_string(node.nodeId);
        for (const auto& stored : settings.calibrations) {
            if (stored.nodeId == node.nodeId) {
                entry.calibration = stored.calibration;
                break;
            }
        }
        for (const auto& mounting : settings.mountings) {
            if (mounting.nodeId == node.nodeId) {
                entry.qSegmentFromSensor = mounting.qSegmentFromSensor;
                break;
            }
        }
        setup.push_back(std::move(entry));
    }
    return setup;
}

motion::EstimatorSettings estimatorSettingsOf(const PipelineSettings& settings) {
    motion::EstimatorSettings out;
    out.filterKind = settings.filterKind;
    out.useMagnetometer = settings.useMagnetometer;
    out.hingeHeadingCorrection = settings.hingeHeadingCorrection;
    out.hingeHeading = settings.hingeHeading;
    return out;
}

bool Pipeline::configure(const std::vector<acquisition::NodeDescriptor>& nodes, double sampleRateHz,
                         double subjectHeightM, const PipelineSettings& settings) {
    const std::vector<motion::EstimatorNode> setup = estimatorNodesOf(nodes, settings);
    if (!m_estimator.configure(setup, sampleRateHz, subjectHeightM,
                               estimatorSettingsOf(settings))) {
        return false;
    }
    m_settings = settings;
    m_range.reset();
    m_output->clear();
    {
        const std::lock_guard lock(m_snapshotMutex);
        m_snapshot.clear();
        for (std::size_t i = 0; i < m_estimator.nodeCount(); ++i) {
            m_snapshot.push_back(m_estimator.fusionAt(i).calibrator().calibration());
        }
    }
    m_nextSnapshot = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    return true;
}

bool Pipeline::setNodeCalibration(motion::NodeId nodeId,
                                  const motion::SensorCalibration& calibration) {
    motion::NodeFusion* fusion = m_estimator.fusionOf(nodeId);
    if (fusion == nullptr) {
        return false;
    }
    fusion->setCalibration(calibration);
    const std::lock_guard lock(m_snapshotMutex);
    for (std::size_t i = 0; i < m_estimator.nodeCount(); ++i) {
        if (m_estimator.nodeIdAt(i) == nodeId) {
            m_snapshot[i] = fusion->calibrator().calibration();
        }
    }
    return true;
}

bool Pipeline::setNodeMounting(motion::NodeId nodeId,
                               const Eigen::Quaterniond& qSegmentFromSensor) {
    return m_estimator.setMounting(nodeId, qSegmentFromSensor);
}

void Pipeline::captureNeutralPose() {
    m_estimator.captureNeutralPose();
}

bool Pipeline::setMagCalibration(motion::NodeId nodeId, const motion::MagCalibration& mag) {
    motion::NodeFusion* fusion = m_estimator.fusionOf(nodeId);
    if (fusion == nullptr) {
        return false;
    }
    fusion->calibrator().setMagCalibration(mag);
    const std::lock_guard lock(m_snapshotMutex);
    for (std::size_t i = 0; i < m_estimator.nodeCount(); ++i) {
        if (m_estimator.nodeIdAt(i) == nodeId) {
            m_snapshot[i].mag = mag;
        }
    }
    return true;
}

std::vector<motion::SensorCalibration> Pipeline::calibrationSnapshot() const {
    const std::lock_guard lock(m_snapshotMutex);
    return m_snapshot;
}

void Pipeline::publishCalibrationSnapshot() {
    const std::lock_guard lock(m_snapshotMutex);
    // Only the tracked gyroscope part changes while streaming; copying it allocates nothing.
    for (std::size_t i = 0; i < m_estimator.nodeCount() && i < m_snapshot.size(); ++i) {
        const motion::GyroBiasEstimator& bias =
            m_estimator.fusionAt(i).calibrator().gyroBiasEstimator();
        if (bias.hasEstimate()) {
            m_snapshot[i].gyro = bias.calibration();
        }
    }
}

const motion::OrientationFilter* Pipeline::filterOf(motion::NodeId nodeId) const {
    const motion::NodeFusion* fusion = m_estimator.fusionOf(nodeId);
    return fusion != nullptr ? &fusion->filter() : nullptr;
}

void Pipeline::beginRecording() {
    m_range.reset();
    m_recording = true;
    const std::vector<motion::HeadingAnchor> anchors = m_estimator.headingAnchors();
    m_headingAnchors.insert(m_headingAnchors.end(), anchors.begin(), anchors.end());
}

motion::RangeAccumulator Pipeline::endRecording() {
    m_recording = false;
    const std::vector<motion::HeadingAnchor> anchors = m_estimator.headingAnchors();
    m_headingAnchors.insert(m_headingAnchors.end(), anchors.begin(), anchors.end());
    return m_range;
}

std::vector<motion::HeadingAnchor> Pipeline::takeHeadingAnchors() {
    return std::exchange(m_headingAnchors, {});
}

void Pipeline::processBatch(const acquisition::SampleBatch& batch) {
    OutputSink sink(*this);
    for (const auto& nodeSample : batch) {
        m_estimator.process(nodeSample, sink);
    }
    if (const auto now = std::chrono::steady_clock::now(); now >= m_nextSnapshot) {
        publishCalibrationSnapshot();
        m_nextSnapshot = now + std::chrono::seconds(1);
    }
}

} // namespace rehab::session
