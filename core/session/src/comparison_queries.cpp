// What the Compare page reads (comparison_queries.h).
#include "rehab/session/comparison_queries.h"

#include "rehab/storage/database.h"

namespace rehab::session {

Result<std::vector<SessionRecord>> ComparisonQueries::sessionsOf(std::int64_t patientId) const {
    return m_database->sessions().ofPatient(patientId);
}

Result<SessionComparison> ComparisonQueries::compare(std::int64_t beforeSessionId,
                                                     std::int64_t afterSessionId) const {
    return m_database->queries().compare(beforeSessionId, afterSessionId);
}

Result<std::vector<TrendPoint>> ComparisonQueries::trend(std::int64_t patientId,
                                                         const QString& channel) const {
    return m_database->queries().trend(patientId, channel);
}

Result<AngleSummary> ComparisonQueries::rangeInWindow(std::int64_t sessionId,
                                                      const QString& channel, double fromS,
                                                      double toS) const {
    return m_database->queries().rangeInWindow(sessionId, channel, fromS, toS);
}

Result<AngleSeries> ComparisonQueries::angleSeries(std::int64_t sessionId,
                                                   const QString& channel) const {
    return m_database->recordings().angleSeries(sessionId, channel);
}

Result<AngleSeries> ComparisonQueries::angleSeriesInWindow(std::int64_t sessionId,
                                                           const QString& channel, double fromS,
                                                           double toS) const {
    return m_database->recordings().angleSeriesInWindow(sessionId, channel, fromS, toS);
}

Result<std::vector<ProtocolStep>> ComparisonQueries::protocol(std::int64_t sessionId) const {
    return m_database->sessions().protocol(sessionId);
}

} // namespace rehab::session
