// The live pipeline: the causal estimator's frames into the PipelineOutput.
#include "rehab/session/pipeline.h"

#include "rehab/motion/posture_calibration.h"
#include "rehab/session/node_setup.h"
#include "rehab/session/sample_queue.h"

#include <QSocketNotifier>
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
    void onFrame(const motion::BodyFrame& frame) override {
        m_pipeline.m_output->publishFrame(frame);
        m_pipeline.m_latestFrameTimeS = frame.timeS;
        m_pipeline.m_hasFrame = true;
        m_pipeline.m_output->pushAngles(AngleFrame{frame.timeS, frame.anglesRad});
        if (m_pipeline.m_recording) {
            m_pipeline.m_range.add(frame.anglesRad);
        }
        if (m_pipeline.m_writer != nullptr && frame.timeS >= m_pipeline.m_writerOriginS) {
            m_pipeline.m_writerFrames.push_back(
                {frame.timeS - m_pipeline.m_writerOriginS, frame.anglesRad});
        }
    }

private:
    Pipeline& m_pipeline;
};

Pipeline::Pipeline(std::shared_ptr<PipelineOutput> output, QObject* parent)
    : QObject(parent)
    , m_output(std::move(output)) {
    // A drain of a few ticks of a full suit, so that feeding the writer does not allocate.
    m_writerSamples.reserve(4096);
    m_writerFrames.reserve(512);
}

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
    m_hasFrame = false;
    // Half a second of every node: more than a node the others wait for can lag behind the newest
    // frame (0.25 s, see processBatch), so that a recording starting at that frame finds every
    // node's samples since it here.
    m_recent.assign(std::max<std::size_t>(
                        64, setup.size() * static_cast<std::size_t>(std::ceil(sampleRateHz * 0.5))),
                    motion::NodeSample{});
    m_recentNext = 0;
    m_recentCount = 0;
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

void Pipeline::processSample(const motion::NodeSample& sample, motion::FrameSink& sink) {
    m_estimator.process(sample, sink);
    if (!m_recent.empty()) {
        m_recent[m_recentNext] = sample;
        m_recentNext = (m_recentNext + 1) % m_recent.size();
        m_recentCount = std::min(m_recentCount + 1, m_recent.size());
    }
    if (m_writer != nullptr && sample.sample.timeS >= m_writerOriginS) {
        m_writerSamples.push_back(sample);
        m_writerSamples.back().sample.timeS -= m_writerOriginS;
    }
}

void Pipeline::feedWriter() {
    if (m_writer != nullptr) {
        if (!m_writerSamples.empty()) {
            m_writer->addSamples(m_writerSamples);
        }
        if (!m_writerFrames.empty()) {
            m_writer->addAngleFrames(m_writerFrames);
        }
    }
    m_writerSamples.clear();
    m_writerFrames.clear();
    if (const auto now = std::chrono::steady_clock::now(); now >= m_nextSnapshot) {
        publishCalibrationSnapshot();
        m_nextSnapshot = now + std::chrono::seconds(1);
    }
}

void Pipeline::processBatch(const acquisition::SampleBatch& batch) {
    OutputSink sink(*this);
    for (const auto& nodeSample : batch) {
        processSample(nodeSample, sink);
    }
    feedWriter();
}

void Pipeline::attachQueue(std::shared_ptr<SampleQueue> queue) {
    delete m_queueNotifier;
    m_queue = std::move(queue);
    m_reportedOverflow = m_queue ? m_queue->overflowCount() : 0;
    if (m_queue && m_queue->wakeDescriptor() >= 0) {
        m_queueNotifier =
            new QSocketNotifier(m_queue->wakeDescriptor(), QSocketNotifier::Read, this);
        connect(m_queueNotifier, &QSocketNotifier::activated, this, [this] {
            m_queue->acknowledgeWake();
            drainQueue();
        });
    }
}

std::size_t Pipeline::drainQueue() {
    if (!m_queue) {
        return 0;
    }
    OutputSink sink(*this);
    std::size_t total = 0;
    // Samples pushed while this runs are taken too (they may have woken it once more: the next
    // wake-up then finds the queue empty, which costs nothing).
    while (const std::size_t n =
               m_queue->drain([&](const motion::NodeSample& s) { processSample(s, sink); })) {
        total += n;
        feedWriter();
        Q_EMIT queueDrained(n);
    }
    reportOverflow(false);
    return total;
}

void Pipeline::reportOverflow(bool now) {
    const std::uint64_t dropped = m_queue ? m_queue->overflowCount() : 0;
    if (dropped == m_reportedOverflow) {
        return;
    }
    const auto clock = std::chrono::steady_clock::now();
    if (!now && clock < m_nextOverflowReport) {
        return;
    }
    m_reportedOverflow = dropped;
    m_nextOverflowReport = clock + std::chrono::seconds(1);
    Q_EMIT queueOverflowed(dropped);
}

void Pipeline::setWriter(storage::RecordingWriter* writer, double originS, bool catchUp) {
    feedWriter(); // what was collected belongs to the previous writer (or to none)
    m_writer = writer;
    m_writerOriginS = originS;
    if (writer != nullptr && catchUp) {
        // The samples since the origin that were processed before now (a node a little ahead
        // of the newest frame), oldest first, so that every node starts at the origin.
        const std::size_t oldest = (m_recentNext + m_recent.size() - m_recentCount) %
                                   std::max<std::size_t>(1, m_recent.size());
        for (std::size_t k = 0; k < m_recentCount; ++k) {
            const motion::NodeSample& sample = m_recent[(oldest + k) % m_recent.size()];
            if (sample.sample.timeS >= originS) {
                m_writerSamples.push_back(sample);
                m_writerSamples.back().sample.timeS -= originS;
            }
        }
    }
    if (writer == nullptr) {
        reportOverflow(true); // a recording ends: what it lost is said now, not a second later
    }
}

std::optional<double> Pipeline::latestFrameTimeS() const {
    if (!m_hasFrame) {
        return std::nullopt;
    }
    return m_latestFrameTimeS;
}

} // namespace rehab::session
