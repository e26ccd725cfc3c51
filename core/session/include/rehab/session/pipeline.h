// The live pipeline: a thin Qt wrapper over motion::PoseEstimator in its causal mode (calibration
// and fusion per node, frames of segment orientations, forward kinematics, clinical angles), which
// publishes every frame into a PipelineOutput and accumulates the range while recording. It is a
// QObject so that it can live on a worker thread and receive batches through queued connections,
// but processBatch() itself is plain computation and is called directly by the tests. A finished
// recording is processed again by the same estimator in its offline mode (stored_result.h).
#pragma once

#include "rehab/acquisition/sensor_source.h"
#include "rehab/motion/body_model.h"
#include "rehab/motion/node_calibrator.h"
#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/pose_estimator.h"
#include "rehab/motion/range_of_motion.h"
#include "rehab/session/node_setup.h"
#include "rehab/session/pipeline_output.h"
#include "rehab/storage/recording_writer.h"

#include <QObject>
#include <QPointer>
#include <array>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

class QSocketNotifier;

namespace rehab::session {

class SampleQueue;

/// One node's stored calibration, by node id.
struct NodeCalibrationEntry {
    motion::NodeId nodeId = 0;
    motion::SensorCalibration calibration;
};

struct PipelineSettings {
    motion::FilterKind filterKind = motion::FilterKind::Default;
    /// False: six-axis fusion (the heading is not observable).
    bool useMagnetometer = true;
    /// Nodes without an entry start from an empty calibration keyed "node-<id>".
    std::vector<NodeCalibrationEntry> calibrations;
    /// Nodes without an entry are taken to be aligned with their segment (identity mounting).
    std::vector<NodeMountingEntry> mountings;
    /// The hinge heading correction (motion/joint_heading.h, Laidig et al. 2017) of the elbows,
    /// knees and ankles, causal, in six-axis and nine-axis mode.
    bool hingeHeadingCorrection = true;
    motion::HingeHeadingParams hingeHeading;
};

/// The estimator's setup for these nodes and settings: the assigned nodes, each with its stored
/// calibration (an empty one keyed "node-<id>" without an entry) and mounting (identity without).
/// The estimator's settings for these pipeline settings (filter, six/nine-axis, hinge correction).
motion::EstimatorSettings estimatorSettingsOf(const PipelineSettings& settings);

std::vector<motion::EstimatorNode>
estimatorNodesOf(const std::vector<acquisition::NodeDescriptor>& nodes,
                 const PipelineSettings& settings);

class Pipeline : public QObject {
    Q_OBJECT
public:
    explicit Pipeline(std::shared_ptr<PipelineOutput> output, QObject* parent = nullptr);

    /// Sets which node sits on which segment, the subject's body, the filter and each node's
    /// calibration; resets every calibrator, filter and the output. Nodes on the same segment: the
    /// first one wins; nodes not `assigned` are ignored (their samples are dropped), and an angle
    /// whose joint lacks a node on either of its segments is not measured (NaN). Everything the
    /// per-sample path needs is allocated here. Returns false (and keeps the previous setup) for an
    /// invalid body height or sample rate.
    bool configure(const std::vector<acquisition::NodeDescriptor>& nodes, double sampleRateHz,
                   double subjectHeightM, const PipelineSettings& settings = {});

    /// Replaces one configured node's calibration from the next sample (the tracked bias and the
    /// calibrator's filter restart; the orientation filter keeps its state). False for a node that
    /// is not configured.
    bool setNodeCalibration(motion::NodeId nodeId, const motion::SensorCalibration& calibration);
    /// Sets one configured node's mounting (q_SegmentFromSensor) from the next frame on; the filter
    /// keeps its state. False for a node that is not configured.
    bool setNodeMounting(motion::NodeId nodeId, const Eigen::Quaterniond& qSegmentFromSensor);
    /// Six-axis mode: the subject stands in the neutral pose now. Keeps every node's current
    /// orientation; with the mountings (now or set later) each node's filter frame is turned about
    /// the vertical so that its segment faces the same way as every other one in that pose (each
    /// six-axis filter has a heading of its own). Does nothing in nine-axis mode, where the field
    /// gives all nodes one heading. Allocates nothing.
    void captureNeutralPose();
    /// Which angles this setup measures, by AngleChannel.
    const std::array<bool, motion::kAngleChannelCount>& measuredAngles() const {
        return m_estimator.measuredAngles();
    }
    /// Replaces one node's magnetometer calibration, keeping the tracked bias and filter state.
    bool setMagCalibration(motion::NodeId nodeId, const motion::MagCalibration& mag);
    /// Every configured node's calibration with the gyroscope bias tracked so far, in node order.
    /// Republished by processBatch() at most once a second of wall time, and at once by
    /// configure() and the setters. Safe to call from any thread.
    std::vector<motion::SensorCalibration> calibrationSnapshot() const;
    /// Publishes the snapshot now (pipeline thread; allocates nothing once configured).
    void publishCalibrationSnapshot();

    /// The orientation filter of a configured node (nullptr otherwise); for tests and displays on
    /// the pipeline thread.
    const motion::OrientationFilter* filterOf(motion::NodeId nodeId) const;
    const PipelineSettings& settings() const { return m_settings; }

    /// Starts accumulating the range of motion of every angle; clears any previous accumulation.
    void beginRecording();
    /// Stops accumulating and returns what was accumulated since beginRecording().
    motion::RangeAccumulator endRecording();
    bool isRecording() const { return m_recording; }
    /// Six-axis: the heading anchors taken at every beginRecording() and endRecording() since the
    /// last call (motion::PoseEstimator::headingAnchors(), on the samples' clock), handed over and
    /// cleared. Empty in nine-axis mode.
    std::vector<motion::HeadingAnchor> takeHeadingAnchors();

    /// Samples with unknown node ids or going backwards in time for their node are dropped and
    /// counted.
    ///
    /// Frames: each node's filter runs on its own samples as they come; a frame is published at
    /// the newest time every live node has reached, about once per sample period, and takes each
    /// node's orientation at that instant (interpolated between its two nearest samples), so nodes
    /// whose samples arrive late, out of order or on drifting clocks never mix one node's present
    /// with another's past. A node silent for 0.25 s while others go on stops holding frames back;
    /// frames after its newest sample leave its joints unmeasured (NaN) rather than show its last
    /// orientation. After a gap of over 0.5 s (a dropout) a nine-axis filter starts again from
    /// gravity and the field, and the node's joints count as measured again 2 s later. A sample
    /// flagged afterGap is integrated over one nominal period, not over the gap.
    std::uint64_t droppedSampleCount() const { return m_estimator.droppedSampleCount(); }

    // The live path (pipeline thread) -------------------------------------------------------
    /// Takes its samples from `queue` from now on: woken by the queue (once whenever it goes from
    /// empty to holding samples), it drains everything queued. Call on the pipeline thread.
    void attachQueue(std::shared_ptr<SampleQueue> queue);
    /// Processes every sample queued so far (also what the writer is fed). Returns how many.
    std::size_t drainQueue();
    /// From now on the raw samples and angle frames at or after `originS` (stream clock) go to
    /// `writer` directly from this thread, on the session's clock (time - originS); older ones
    /// are not part of the session. With `catchUp` (at Record) the samples since originS processed
    /// already (the last half second is kept) go first, so that with the newest frame's time as
    /// the origin every node starts at it; without (at Resume) only what comes next is stored.
    /// nullptr: nothing is stored.
    void setWriter(storage::RecordingWriter* writer, double originS, bool catchUp = false);
    /// The newest frame's time, if a frame was published since configure().
    std::optional<double> latestFrameTimeS() const;

public Q_SLOTS:
    void processBatch(const rehab::acquisition::SampleBatch& batch);

Q_SIGNALS:
    /// The queue from the acquisition thread was full and dropped samples: `droppedTotal` so far
    /// (pipeline thread; at most once a second while it goes on).
    void queueOverflowed(quint64 droppedTotal);
    /// drainQueue() has processed (and published the poses of) the next `count` samples queued
    /// (pipeline thread; for measurements: the latency bench notes when each sample was posed).
    void queueDrained(quint64 count);

private:
    class OutputSink;
    void processSample(const motion::NodeSample& sample, motion::FrameSink& sink);
    /// Hands what was collected for the writer over to it (after every batch or drain).
    void feedWriter();
    void reportOverflow(bool now);

    motion::PoseEstimator m_estimator;
    std::shared_ptr<PipelineOutput> m_output;
    PipelineSettings m_settings;
    // The calibration snapshot for other threads; its strings are sized in configure(), so the
    // periodic refresh only copies numbers.
    mutable std::mutex m_snapshotMutex;
    std::vector<motion::SensorCalibration> m_snapshot;
    std::chrono::steady_clock::time_point m_nextSnapshot;
    bool m_recording = false;
    motion::RangeAccumulator m_range;
    std::vector<motion::HeadingAnchor> m_headingAnchors;
    double m_latestFrameTimeS = 0.0;
    bool m_hasFrame = false;
    /// The samples processed last (half a second of every node, sized by configure()), in a ring.
    std::vector<motion::NodeSample> m_recent;
    std::size_t m_recentNext = 0;
    std::size_t m_recentCount = 0;

    std::shared_ptr<SampleQueue> m_queue;
    QPointer<QSocketNotifier> m_queueNotifier;
    std::uint64_t m_reportedOverflow = 0;
    std::chrono::steady_clock::time_point m_nextOverflowReport;
    storage::RecordingWriter* m_writer = nullptr;
    double m_writerOriginS = 0.0;
    // What the writer gets next; sized once, cleared (capacity kept) after each hand-over.
    std::vector<motion::NodeSample> m_writerSamples;
    std::vector<storage::AngleFrame> m_writerFrames;
};

} // namespace rehab::session
