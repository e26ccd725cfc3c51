// Questions across sessions for the UI and reports: a before/after comparison, one angle's trend
// over a patient's sessions, the range of an angle in a window, and a patient's data for an
// export. Reached through Database::queries(); read only, except for their audit entries.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/storage/records.h"

#include <QString>
#include <cstdint>
#include <vector>

namespace rehab::storage {

class SessionRepository;
namespace detail {
struct StoreContext;
}

/// Every query is audited as a view (or an export) of the patient whose data it shows.
class SessionQueries {
public:
    SessionQueries(detail::StoreContext& context, SessionRepository& sessions)
        : m_context(context)
        , m_sessions(sessions) {}
    SessionQueries(const SessionQueries&) = delete;
    SessionQueries& operator=(const SessionQueries&) = delete;

    /// Per angle measured in both: before, after, change in degrees and percent. When both
    /// sessions have a protocol, per movement of either protocol over its steps' windows
    /// (SessionComparison::byProtocolStep).
    Result<SessionComparison> compare(std::int64_t beforeSessionId, std::int64_t afterSessionId);
    /// One angle over all of a patient's sessions, oldest first (sessions without it left out).
    Result<std::vector<TrendPoint>> trend(std::int64_t patientId, const QString& channel);
    /// The range of `channel` from fromS to toS of the session clock, taken as a protocol step's
    /// range is (SessionRepository::stepRanges): e.g. the other side's motion during a step.
    Result<AngleSummary> rangeInWindow(std::int64_t sessionId, const QString& channel, double fromS,
                                       double toS);
    /// The patient and their sessions for an export (audited as an export).
    Result<PatientExport> exportPatient(std::int64_t patientId, ExportPrivacy privacy);

private:
    detail::StoreContext& m_context;
    SessionRepository& m_sessions;
};

} // namespace rehab::storage
