// Writes a live recording into the database from its own thread with its own connection (QtSql
// connections belong to one thread). Producers on any thread queue raw sample batches, joint-angle
// frames and markers; the writer thread commits them in batched transactions at least every
// commitIntervalMs (500 ms by default), so a killed program loses at most that much. A failed write
// (full disk, read-only file, lost server) stops the writer with errorOccurred(): everything
// committed before stays, and the session is marked interrupted (or found so on the next open).
#pragma once

#include "rehab/motion/body_frame.h"
#include "rehab/motion/imu_sample.h"
#include "rehab/motion/joint_angles.h"
#include "rehab/motion/range_of_motion.h"
#include "rehab/motion/result.h"
#include "rehab/storage/connection_settings.h"
#include "rehab/storage/records.h"
#include "rehab/storage/unknown_nodes.h"

#include <QObject>
#include <QString>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace rehab::storage {

struct RecordingWriterOptions {
    /// Longest time between two commits, milliseconds. At most this much is lost in a crash.
    int commitIntervalMs = 500;
    /// Longest stretch of session time in one stored chunk per node or channel, seconds.
    double maxChunkDurationS = 1.0;
    /// A node's gap is marked when two samples are further apart than this many nominal periods.
    double gapFactor = 2.5;
};

using motion::AngleFrame;

/// Counters of a writer; read from any thread.
struct RecordingWriterStats {
    std::int64_t committedBatches = 0; ///< transactions committed
    std::int64_t committedSamples = 0; ///< raw samples committed
    std::int64_t committedAngleFrames = 0;
    std::int64_t droppedSamples = 0; ///< samples going back in time for their node
    double lastCommittedTimeS = 0.0; ///< newest session time committed
    double writerCpuS = 0.0;         ///< CPU time used by the writer thread so far
};

class RecordingWriter : public QObject {
    Q_OBJECT
public:
    enum class State : unsigned char { Idle, Recording, Finished, Failed };

    explicit RecordingWriter(ConnectionSettings settings, RecordingWriterOptions options = {},
                             QObject* parent = nullptr);
    /// Stops the thread; a recording not finished is marked interrupted.
    ~RecordingWriter() override;
    RecordingWriter(const RecordingWriter&) = delete;
    RecordingWriter& operator=(const RecordingWriter&) = delete;

    /// Starts the writer thread, opens its connection and stores the session (status "recording")
    /// with its node setup; returns the session id. Blocks until that is done.
    Result<std::int64_t> start(const SessionRecord& session);

    // Producers (any thread; cheap: they only append to the queue). Ignored unless recording.
    /// Samples of a node the session's setup (SessionRecord::nodes) does not list are not stored
    /// but counted (unknownNodes()); a session without a setup takes every node.
    void addSamples(const std::vector<motion::NodeSample>& batch);
    void addAngleFrames(const std::vector<AngleFrame>& frames);
    void addMarker(double timeS, const QString& label);

    /// Blocks until everything queued so far is committed (or the writer failed).
    Result<void> flush();
    /// Commits what is queued, stores the summaries, duration and status "complete", and stops
    /// the thread. After a failure returns the failure.
    Result<void> finish(double durationS, const std::vector<AngleSummary>& ranges);
    /// Six-axis: the live estimator's heading anchors (session clock), stored by finish() in its
    /// last transaction. Call before finish(); anchors with a non-finite value are left out.
    void setHeadingAnchors(std::vector<HeadingAnchorRecord> anchors);
    /// The recording protocol's steps with the times they were performed (session clock),
    /// stored by finish() in its last transaction in place of those start() stored. Call before
    /// finish(); a protocol that cannot be stored (protocol times out of order) fails finish().
    void setProtocolSteps(std::vector<ProtocolStep> steps);

    State state() const;
    std::int64_t sessionId() const;
    /// The database it writes to.
    const ConnectionSettings& connectionSettings() const;
    RecordingWriterStats stats() const;
    /// The samples refused because their node is not in the session's setup, by node id.
    UnknownNodeTally unknownNodes() const;
    /// The first error's English text (logs, the command-line tool), empty while none.
    QString errorMessage() const;
    /// The first error, none while none.
    std::optional<Error> error() const;

Q_SIGNALS:
    /// Emitted from the writer thread after each commit.
    void batchCommitted(qint64 committedSamples, double lastCommittedTimeS);
    /// Emitted once, from the writer thread, when writing failed and the writer stopped.
    void errorOccurred(const rehab::Error& error);

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace rehab::storage
