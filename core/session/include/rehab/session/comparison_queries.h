// What the Compare page reads: two sessions compared angle by angle (whole sessions or by
// protocol step), one angle's trend over a patient's sessions, a session's curve of one angle
// (whole, or a step's window), the range of an angle in a step's window, a session's protocol,
// and the patient's sessions to choose from. A small handle on the window's connection: copy it
// freely; the database must outlive every copy.
//
// These reads run on the calling (GUI) thread today; a comparison of two long sessions reads
// their summaries and, for the curves, their angle chunks. Moving them onto a worker thread (as
// PatientService::sessionsOf does) is the next step of issue 21 item 2.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/session/records.h"

#include <QString>
#include <cstdint>
#include <vector>

namespace rehab::storage {
class Database;
}

namespace rehab::session {

class ComparisonQueries {
public:
    explicit ComparisonQueries(storage::Database& database)
        : m_database(&database) {}

    /// The patient's sessions, newest first, with setup and summaries (audited as a view).
    Result<std::vector<SessionRecord>> sessionsOf(std::int64_t patientId) const;
    Result<SessionComparison> compare(std::int64_t beforeSessionId,
                                      std::int64_t afterSessionId) const;
    /// One angle over all of a patient's sessions, oldest first.
    Result<std::vector<TrendPoint>> trend(std::int64_t patientId, const QString& channel) const;
    /// The range of `channel` from fromS to toS of the session clock (a step's window).
    Result<AngleSummary> rangeInWindow(std::int64_t sessionId, const QString& channel, double fromS,
                                       double toS) const;
    /// The session's curve of `channel`, whole.
    Result<AngleSeries> angleSeries(std::int64_t sessionId, const QString& channel) const;
    /// The part of the curve from fromS to toS of the session clock, times from fromS.
    Result<AngleSeries> angleSeriesInWindow(std::int64_t sessionId, const QString& channel,
                                            double fromS, double toS) const;
    /// The session's protocol steps with their times (empty without a protocol).
    Result<std::vector<ProtocolStep>> protocol(std::int64_t sessionId) const;

private:
    storage::Database* m_database;
};

} // namespace rehab::session
