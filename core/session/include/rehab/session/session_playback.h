// Offline playback of a recording: its raw samples run through the one estimator's offline mode
// (motion::estimateRecording: the live pipeline's calibration, fusion and framing, with the start
// smoothed by a backward pass) into a timeline of every frame (time, segment orientations, joint
// points, clinical angles). The replay page scrubs through it; the exports (BVH, C3D, OpenSim)
// write it out. For a stored session these are the frames of its stored result (stored_result.h):
// the same input through the same deterministic code.
//
// Frames and times: a frame is what the estimator completes (the live pipeline publishes the same
// frames), on the session clock of the recording (the samples' own times, in
// seconds; a stored session's markers use the same clock). Orientations are qWorldFromSegment in
// the East-North-Up world frame, joint points are in metres in that frame (docs/architecture.md).
//
// No Qt types in the frames, so that a file writer needs nothing but this header and Eigen.
#pragma once

#include "rehab/acquisition/replay_source.h"
#include "rehab/motion/body_frame.h"
#include "rehab/motion/joint_angles.h"
#include "rehab/motion/pose.h"
#include "rehab/motion/pose_estimator.h"
#include "rehab/motion/result.h"
#include "rehab/session/database_connection.h"
#include "rehab/session/pipeline.h"
#include "rehab/storage/records.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace rehab::storage {
class Database;
}

namespace rehab::session {

using motion::BodyFrame;

/// How to run the pipeline over a recording.
struct PlaybackOptions {
    /// The subject's height, which sizes the skeleton. 0: the patient's stored height for a stored
    /// session (1.75 m when unknown), 1.75 m for playRecording().
    double subjectHeightM = 0.0;
    /// Filter kind, magnetometer use, per-node calibrations and mountings. For a stored session the
    /// sensor calibrations (SessionNode::calibrationId) and posture calibrations
    /// (SessionNode::qSegmentFromSensor) recorded with its nodes are filled in unless the caller
    /// gives that node's entry here.
    PipelineSettings pipeline;
    /// The offline mode: smoothStart false gives exactly the live pipeline's frames.
    motion::OfflineParams offline;
    /// Six-axis: when the subject stood in the neutral pose (the samples' clock); every node's
    /// heading is aligned there (motion::EstimatorInput::neutralPoseS). Empty for a stored session:
    /// the end of its first N-pose phase line (as the import stores a file's header), else none.
    std::optional<double> neutralPoseS;
    /// Six-axis, a session recorded live: the live estimator's heading anchors (session clock;
    /// motion::EstimatorInput::headingAnchors). Empty for a stored session: those stored with it.
    std::vector<motion::HeadingAnchor> headingAnchors;
    /// Called now and then with the share done (0-1); return false to cancel (the result is then an
    /// error saying so). May be empty.
    std::function<bool(double shareDone)> progress;
};

/// A whole recording as frames, in time order, with what the store knows about it.
struct SessionTimeline {
    std::int64_t sessionId = 0;  ///< 0 for a recording that is not a stored session
    bool simulated = false;      ///< from the simulated suit: every view and export must say so
    QString name;                ///< what the user sees, e.g. "session 12 of 2026-12-15T10:00:00"
    double sampleRateHz = 100.0; ///< nominal rate of the nodes
    double subjectHeightM = 1.75;
    std::vector<acquisition::NodeDescriptor> nodes; ///< which node sat on which segment
    std::vector<BodyFrame> frames;
    std::vector<storage::Marker> markers;    ///< session clock, time order (stored sessions)
    std::vector<storage::RecordingGap> gaps; ///< where nodes delivered nothing (stored sessions)
    /// The recording protocol's steps, session clock (stored sessions; empty without one).
    std::vector<storage::ProtocolStep> protocol;
    /// Samples the pipeline dropped (unknown node, time going backwards).
    std::uint64_t droppedSampleCount = 0;

    bool empty() const { return frames.empty(); }
    /// Time of the first and the last frame (0 for an empty timeline).
    double startS() const;
    double endS() const;
    double durationS() const { return endS() - startS(); }
    /// The index of the last frame at or before `timeS` (the first frame before the start, the
    /// last after the end); nullopt for an empty timeline. Binary search: cheap for scrubbing.
    std::optional<std::size_t> frameIndexAt(double timeS) const;
    /// The frame frameIndexAt(timeS) names, or nullptr for an empty timeline.
    const BodyFrame* frameAt(double timeS) const;
};

/// Runs `recording` through the estimator's offline mode, the samples in recorded order (without
/// options.offline.smoothStart exactly what the live pipeline publishes for the same samples,
/// whatever batches they came in), and collects every frame. Fails with a readable message for an
/// invalid height or rate, a recording without nodes or samples, or when cancelled.
Result<SessionTimeline> playRecording(const acquisition::ReplayRecording& recording,
                                      const PlaybackOptions& options = {});

/// What playing a stored session needs, read from the database: the recording, the options with
/// the session's calibrations and its patient's height filled in, and its markers and gaps.
struct StoredSessionInput {
    std::int64_t sessionId = 0;
    acquisition::ReplayRecording recording;
    PlaybackOptions options;
    std::vector<storage::Marker> markers; ///< time order
    std::vector<storage::RecordingGap> gaps;
    std::vector<storage::ProtocolStep> protocol; ///< step order
};

/// Reads a stored session (replayRecordingOfSession), its calibrations, its patient's height,
/// markers, gaps and protocol steps from `database`. Call on the database's thread.
Result<StoredSessionInput> readStoredSession(storage::Database& database, std::int64_t sessionId,
                                             PlaybackOptions options = {});
/// The same on a connection of its own, opened (and closed) by the calling thread: for a replay
/// that reads and plays on a thread of its own.
Result<StoredSessionInput> readStoredSession(const JobConnection& connection,
                                             std::int64_t sessionId, PlaybackOptions options = {});
/// Plays what readStoredSession() read; touches no database, so it may run on any thread (a long
/// session takes seconds).
Result<SessionTimeline> playStoredSession(const StoredSessionInput& input);
/// Both in one: reads the session and plays it. Call on the database's thread.
Result<SessionTimeline> playStoredSession(storage::Database& database, std::int64_t sessionId,
                                          PlaybackOptions options = {});

} // namespace rehab::session
