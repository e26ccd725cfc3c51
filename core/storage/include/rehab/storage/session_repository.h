// The sessions of the clinical data store: their records with setup and summaries, the
// clinician's corrections, deletion, the protocol steps they were recorded with and the stored
// result of processing them. Reached through Database::sessions(). (A session being recorded is
// written by RecordingWriter; its samples are read through RecordingRepository.)
#pragma once

#include "rehab/motion/result.h"
#include "rehab/storage/records.h"

#include <QString>
#include <cstdint>
#include <vector>

namespace rehab::storage {

namespace detail {
struct StoreContext;
}

/// Every method that shows a session or changes it writes an audit entry.
class SessionRepository {
public:
    explicit SessionRepository(detail::StoreContext& context)
        : m_context(context) {}
    SessionRepository(const SessionRepository&) = delete;
    SessionRepository& operator=(const SessionRepository&) = delete;

    /// Stores a complete session with its setup and range summaries in one transaction; returns
    /// its id. (A recorded session is stored by RecordingWriter instead.)
    Result<std::int64_t> add(const SessionRecord& session);
    /// A patient's sessions, newest first, with setup and summaries (audited as a view).
    Result<std::vector<SessionRecord>> ofPatient(std::int64_t patientId);
    /// One session with setup and summaries (audited as a view).
    Result<SessionRecord> get(std::int64_t sessionId);
    /// Corrects what the clinician said about a session: its kind, exercise (a key such as
    /// "elbow_flexion", or free text) and notes (audited as an update). The measurement stays.
    Result<void> updateDetails(std::int64_t sessionId, SessionKind kind, const QString& exercise,
                               const QString& notes);
    /// Deletes one session with its recording, markers and summaries (audited as a delete, with
    /// how many raw samples went). Refuses a session that is still being recorded.
    Result<void> remove(std::int64_t sessionId);

    // Protocol steps (schema 7) ---------------------------------------------------------------
    /// The session's protocol steps in step order (empty when recorded without one).
    Result<std::vector<ProtocolStep>> protocol(std::int64_t sessionId);
    /// Each protocol step's range of motion: its movement's angle from the session's stored angle
    /// series (the stored result when there is one) over the step's window, in step order.
    Result<std::vector<ProtocolStepRange>> stepRanges(std::int64_t sessionId);

    // The stored result (schema 4) ------------------------------------------------------------
    /// Replaces the session's angle series and summaries by `result` and records its provenance,
    /// in one transaction: on failure nothing changes. Refuses series whose lengths differ from
    /// the frame times'.
    Result<void> storeResult(std::int64_t sessionId, const ProcessedSessionResult& result);
    /// Records that processing the session failed with `message`: its summaries and angle series
    /// are removed (no figure from another algorithm stands in for the result), its raw samples,
    /// markers and setup stay, so that it can be processed again.
    Result<void> markResultFailed(std::int64_t sessionId, int estimatorVersion,
                                  const QString& estimator, const QString& message);

private:
    detail::StoreContext& m_context;
};

} // namespace rehab::storage
