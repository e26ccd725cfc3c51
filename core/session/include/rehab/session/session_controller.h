// Ties one sensor source to the live pipeline, and turns a recording into a session summary. The
// source lives on the acquisition thread (acquisition_thread.h), the pipeline on its own worker
// thread; samples go from one to the other through a SampleQueue, and the pipeline thread feeds
// the recording writer. The controller itself lives on the UI (main) thread; everything it starts
// it also stops.
#pragma once

#include "rehab/acquisition/sensor_source.h"
#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/range_of_motion.h"
#include "rehab/motion/sensor_calibration.h"
#include "rehab/session/acquisition_thread.h"
#include "rehab/session/node_setup.h"
#include "rehab/session/pipeline_output.h"
#include "rehab/storage/recording_writer.h"
#include "rehab/storage/unknown_nodes.h"

#include <Eigen/Geometry>
#include <QDateTime>
#include <QElapsedTimer>
#include <QObject>
#include <QThread>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace rehab::session {

class Pipeline;
class SampleQueue;
class StoredResultWorker;

struct RecordingSummary {
    QDateTime startedAtUtc;
    double durationS = 0.0;
    std::vector<motion::AngleSummary> ranges; ///< every angle channel, in AngleChannel order
    /// The session the recording writer stored (0 when recording without a writer, or failed).
    std::int64_t storedSessionId = 0;
    /// Why the writer could not store all of it (none when it did).
    std::optional<Error> storageError;
    /// The stored session is being processed again on a worker thread; storedResultFinished()
    /// says when its stored result is there (or why not).
    bool storedResultPending = false;
};

class SessionController : public QObject {
    Q_OBJECT
public:
    /// Takes ownership of the source (which must have no parent) and moves it to the acquisition
    /// thread. The pipeline thread starts at once; streaming starts with start().
    SessionController(std::unique_ptr<acquisition::SensorSource> source, double subjectHeightM,
                      QObject* parent = nullptr);
    ~SessionController() override;

    /// The source; its samplesReady, nodeStatusChanged and errorOccurred signals are reachable
    /// through it. It lives on the acquisition thread: its signals arrive queued at receivers on
    /// other threads, and only its thread-safe methods (SensorSource) may be called from here.
    const acquisition::SensorSource& source() const { return *m_source; }
    /// The source for requests that change it (the simulated patient's activity).
    acquisition::SensorSource& source() { return *m_source; }
    std::shared_ptr<const PipelineOutput> output() const { return m_output; }
    double subjectHeightM() const { return m_subjectHeightM; }

    /// The one rule that names a node for calibration storage and the UI: "sim-<id>" for a node of
    /// a simulated source, otherwise the node's NodeDescriptor label (the device's identity, e.g.
    /// its Bluetooth name or address), or "node-<id>" when that label is empty. Empty for an id
    /// the source does not declare.
    static QString nodeKeyOf(const acquisition::SensorSource& source, motion::NodeId nodeId);

    /// Hands the pipeline the stored calibration of its nodes, matched to nodes by nodeKey
    /// (nodeKeyOf); calibrations of unknown keys are ignored, nodes without one keep theirs.
    /// Call before or during streaming; applies from the next sample. Resets the tracked bias of
    /// the nodes it replaces.
    void setNodeCalibrations(const std::vector<rehab::motion::SensorCalibration>& calibrations);
    /// Replaces one node's magnetometer calibration (after a recalibration) keeping its bias and
    /// filter state; from the next sample.
    void setMagCalibration(rehab::motion::NodeId nodeId, const rehab::motion::MagCalibration& mag);
    /// Every configured node's calibration with the gyroscope bias tracked so far, in node order.
    /// A snapshot that the pipeline republishes at most once a second (and at every
    /// reconfiguration); safe to call from any thread.
    std::vector<rehab::motion::SensorCalibration> currentCalibrations() const;

    /// Which orientation filter every node runs, nine-axis (magnetometer) or six-axis; reconfigures
    /// the pipeline (filters restart). Refused (false) while recording.
    bool setOrientationFilter(rehab::motion::FilterKind kind, bool useMagnetometer);
    rehab::motion::FilterKind orientationFilterKind() const { return m_filterKind; }
    bool usesMagnetometer() const { return m_useMagnetometer; }

    // Node setup and posture calibration -------------------------------------------------------
    /// Puts the nodes on these segments (nodes not listed are not fused) and reconfigures the
    /// live pipeline at once, streaming on (filters restart). Refused (false) while recording.
    /// Until called, the source's own setup applies.
    bool applyNodeSetup(const std::vector<NodeAssignment>& setup);
    /// The setup in use: the source's assigned nodes, or the one applyNodeSetup() set.
    std::vector<NodeAssignment> nodeSetup() const;
    /// The source's nodes with the setup in use applied (assigned or not).
    std::vector<acquisition::NodeDescriptor> configuredNodes() const;
    /// Which angles the setup in use measures (both segments of the joint carry a node).
    std::array<bool, motion::kAngleChannelCount> measuredAngles() const;
    /// Sets the posture calibration (q_SegmentFromSensor) of these nodes in the live pipeline from
    /// the next frame on, and keeps it (by node key) for reconfigurations and sessionNodes().
    void setNodeMountings(const std::vector<NodeMountingEntry>& mountings);
    /// The subject stands in the neutral pose now (the calibration's static pose): in six-axis
    /// mode the pipeline aligns every node's heading to it (Pipeline::captureNeutralPose()).
    void captureNeutralPose();
    /// The node's mounting if a posture calibration set one.
    std::optional<Eigen::Quaterniond> nodeMounting(motion::NodeId nodeId) const;
    /// When setNodeMountings() last set the mounting of the node with this key (ms since the
    /// epoch, UTC); nullopt if no posture calibration did this run.
    std::optional<qint64> mountingCalibratedAtUnixMs(const QString& nodeKey) const;
    /// The setup as a session stores it: each assigned node's id, key, segment and mounting (the
    /// caller fills in calibrationId).
    std::vector<storage::SessionNode> sessionNodes() const;
    /// Asks the source to make the node blink (SensorSource::identifyNode, on the acquisition
    /// thread); nodeIdentifying() follows before this returns when it did.
    bool identifyNode(motion::NodeId nodeId, int seconds);

    /// Starts the source streaming into the pipeline (on the acquisition thread; returns once it
    /// has started or failed).
    void start();
    void stop();
    bool isStreaming() const;
    /// Samples dropped because the pipeline fell so far behind that the queue from the
    /// acquisition thread was full (errorOccurred says so when it happens); 0 normally.
    std::uint64_t droppedQueueSamples() const;

    /// The subject's height sets the segment lengths; refuses heights outside 0.5-2.5 m.
    bool setSubjectHeight(double heightM);

    /// Starts recording. With a started writer, the source's raw samples and the pipeline's angle
    /// frames go through it into the database while recording; stopRecording() finishes it.
    void startRecording(std::unique_ptr<storage::RecordingWriter> writer = nullptr);
    /// Ends the recording and returns its summary (empty ranges if nothing was recording).
    RecordingSummary stopRecording();
    bool isRecording() const { return m_recording; }
    /// Seconds since startRecording(), 0 when not recording.
    double recordingElapsedS() const;

    // Pause and markers (capture page) ---------------------------------------------------------
    /// Pauses the recording: from now until resumeRecording() nothing is stored (no raw samples,
    /// no angle frames) and nothing counts towards the range summary, while the live view goes
    /// on. The stored session shows the pause twice: a marker kPauseMarkerLabel at the session
    /// time the pause began and kResumeMarkerLabel where it ended, and the raw samples' gap
    /// between them (RecordingRepository::gaps). False when not recording or already paused.
    bool pauseRecording();
    bool resumeRecording();
    bool isPaused() const { return m_paused; }
    /// Seconds recorded so far, pauses left out (0 when not recording).
    double recordingActiveS() const;
    /// Stores a marker with `label` at the session time of the newest frame (recordingTimeS())
    /// and returns that time; nullopt when not recording with a writer
    /// or no frame has arrived yet. Allowed while paused.
    std::optional<double> addMarker(const QString& label);
    /// The newest frame's time on the stream's clock (which runs from when the source started
    /// streaming), if any.
    std::optional<double> currentSessionTimeS() const;
    /// While recording: the newest frame's time on the session's clock, which starts at 0 at
    /// Record. Every time a recording stores (raw samples, angle frames, markers, gaps) is on this
    /// clock, so that a session's curves, markers and exports run from its own start.
    std::optional<double> recordingTimeS() const;
    /// While recording: an instant on the stream's clock (e.g. when the simulated patient began
    /// an activity, SimulatedSuit::activityStarted) on the session's clock, 0 at Record; nullopt
    /// when not recording.
    std::optional<double> toRecordingTimeS(double streamTimeS) const;
    /// While recording with a writer: the protocol's steps with their times (session clock), which
    /// stopRecording() stores with the session. False when not recording with a writer.
    bool setRecordingProtocol(std::vector<storage::ProtocolStep> steps);
    /// The labels of the pause markers (stored untranslated so that any program can find them).
    static constexpr const char* kPauseMarkerLabel = "pause";
    static constexpr const char* kResumeMarkerLabel = "resume";

Q_SIGNALS:
    void recordingChanged(bool recording);
    /// pauseRecording() / resumeRecording() took effect.
    void pausedChanged(bool paused);
    /// addMarker() stored a marker.
    void markerAdded(double timeS, const QString& label);
    /// applyNodeSetup() or setNodeMountings() changed what the pipeline fuses.
    void nodeSetupChanged();
    /// setNodeMountings() or setMagCalibration() calibrated nodes: "last calibrated" is newer.
    void calibrationChanged();
    /// The source's errors and the session's own (samples lost before processing); show them with
    /// rehab::session::userMessage().
    void errorOccurred(const rehab::Error& error);
    /// identifyNode() made the node blink for `seconds` (the source's own figure: a Movella DOT
    /// blinks for its fixed time).
    void nodeIdentifying(rehab::motion::NodeId nodeId, int seconds);
    /// The recording writer failed (full disk, read-only file, lost server); call stopRecording().
    void recordingFailed(const rehab::Error& error);
    /// After stopRecording(): the stored session was processed again and its result stored
    /// (stored true), or why not (the session keeps its raw samples; stored_result.h).
    void storedResultFinished(qint64 sessionId, bool stored, const QString& message);
    /// Samples of a node id the setup in use does not assign arrived, and are ignored (not fused,
    /// not stored). Emitted from the source's thread once per id, for the first
    /// storage::UnknownNodeTally::kMaxTrackedIds ids, and once more (moreIds true) when ids past
    /// those arrive, so that a stream of made-up ids cannot flood the window.
    void unknownNodeIgnored(quint16 nodeId, bool moreIds);

private:
    bool configurePipeline(double subjectHeightM);
    bool configurePipeline(double subjectHeightM, motion::FilterKind kind, bool useMagnetometer);
    void onQueueOverflowed(quint64 droppedTotal);
    /// Queues the stopped session on the stored-result worker (made for `database` if needed).
    void processStoredResult(std::int64_t sessionId, const storage::ConnectionSettings& database);

    /// The ids the setup in use assigns, and the samples of others, shared with the source's
    /// thread (the watch runs there, on every batch).
    struct NodeWatch {
        std::mutex mutex;
        storage::UnknownNodeTally tally;
    };

    /// Declared first: it outlives the source, which the destructor deletes on it.
    AcquisitionThread m_acquisition;
    std::unique_ptr<acquisition::SensorSource> m_source;
    std::shared_ptr<SampleQueue> m_queue;
    std::shared_ptr<NodeWatch> m_nodeWatch = std::make_shared<NodeWatch>();
    std::shared_ptr<PipelineOutput> m_output;
    motion::FilterKind m_filterKind = motion::FilterKind::Default;
    bool m_useMagnetometer = true;
    /// Calibrations handed in by setNodeCalibrations, kept so a reconfiguration keeps them.
    std::vector<motion::SensorCalibration> m_storedCalibrations;
    /// The setup applyNodeSetup() set; empty optional: the source's own.
    std::optional<std::vector<NodeAssignment>> m_nodeSetup;
    struct StoredMounting {
        QString nodeKey;
        Eigen::Quaterniond qSegmentFromSensor;
        qint64 calibratedAtUnixMs = 0;
    };
    std::vector<StoredMounting> m_storedMountings;
    QThread m_pipelineThread;
    Pipeline* m_pipeline = nullptr; // lives on m_pipelineThread
    double m_subjectHeightM = 1.75;
    bool m_recording = false;
    QDateTime m_recordingStartUtc;
    QElapsedTimer m_recordingClock;
    /// The stream time that is the recording's zero (see recordingTimeS()).
    double m_recordingOriginS = 0.0;
    std::unique_ptr<storage::RecordingWriter> m_writer;
    /// Processes stopped recordings again off the UI thread; made for the writer's database.
    std::unique_ptr<StoredResultWorker> m_resultWorker;
    QString m_resultWorkerDatabase;
    bool m_paused = false;
    QElapsedTimer m_pauseClock;
    qint64 m_pausedTotalMs = 0;
    /// The ranges accumulated before the latest pause (merged over every pause).
    std::vector<motion::AngleSummary> m_rangesBeforePause;
};

} // namespace rehab::session
