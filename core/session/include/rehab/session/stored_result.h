// The stored result of a session: after Stop and after an import the session is processed again
// from its stored raw samples by the one estimator's offline mode (motion::estimateRecording, the
// live pipeline's calibration, fusion and framing with the start smoothed backwards), and that
// result replaces the angles and summaries the live pipeline wrote while recording
// (storage::SessionRepository::storeResult, marked with the estimator's version). Replay, Compare,
// the report, the exports and `rehabmotion-cli angles` all read or compute that same result.
#pragma once

#include "rehab/motion/range_of_motion.h"
#include "rehab/motion/result.h"
#include "rehab/session/session_playback.h"
#include "rehab/storage/connection_settings.h"
#include "rehab/storage/database.h"
#include "rehab/storage/records.h"

#include <QObject>
#include <QString>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace rehab::session {

struct StoredResultOptions {
    /// How to play the session (filter, magnetometer, offline mode); the calibrations, mountings
    /// and the patient's height recorded with the session are filled in (readStoredSession).
    PlaybackOptions playback;
    motion::AngleLimits limits = motion::defaultAngleLimits();
    motion::RepetitionParams repetitions;
};

/// The end of the last calibration phase among a stored session's markers ("# phase t0 t1 ..."
/// lines of an imported recording's header), or its first sample's time without any: where the
/// summary starts, as in motion::computeRecordingAngles.
double exerciseStartOf(const std::vector<storage::Marker>& markers, double firstSampleS);

/// The ranges of every channel, in AngleChannel order, from their summaries.
std::vector<motion::AngleSummary>
rangeSummariesOf(const std::array<motion::AngleSummary, motion::kAngleChannelCount>& summaries);

/// The result of the frames of a played session: every channel's series and the summary from
/// exerciseStartS on.
storage::ProcessedSessionResult resultOfTimeline(const SessionTimeline& timeline,
                                                 double exerciseStartS,
                                                 const StoredResultOptions& options);

/// Reads the session (on the database's thread), processes it and stores the result. When the
/// processing fails the session is marked so (raw samples kept, no summary) and the failure is
/// returned; when storing fails nothing changes.
Result<storage::ProcessedSessionResult>
reprocessStoredSession(storage::Database& database, std::int64_t sessionId,
                       const StoredResultOptions& options = {});

/// Processes stored sessions on a worker thread with its own database connection, one after
/// another; reports each with finished(). Its destructor waits for the work queued.
class StoredResultWorker : public QObject {
    Q_OBJECT
public:
    explicit StoredResultWorker(storage::ConnectionSettings settings, QObject* parent = nullptr);
    ~StoredResultWorker() override;
    StoredResultWorker(const StoredResultWorker&) = delete;
    StoredResultWorker& operator=(const StoredResultWorker&) = delete;

    /// Queues the session; returns at once.
    void process(std::int64_t sessionId, const StoredResultOptions& options = {});

Q_SIGNALS:
    /// On the worker's owner thread: the session's result is stored (empty message), or why not.
    void finished(qint64 sessionId, bool stored, const QString& message);

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace rehab::session
