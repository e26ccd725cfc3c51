// What the Compare page reads (comparison_queries.h).
#include "rehab/session/comparison_queries.h"

#include "rehab/session/patient_service.h"
#include "rehab/storage/database.h"

#include <memory>
#include <utility>

namespace rehab::session {
namespace {

Result<AngleSeries> readCurve(storage::Database& database, const CurveRequest& request) {
    return request.windowed ? database.recordings().angleSeriesInWindow(
                                  request.sessionId, request.channel, request.fromS, request.toS)
                            : database.recordings().angleSeries(request.sessionId, request.channel);
}

} // namespace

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

void ComparisonQueries::curves(std::vector<CurveRequest> requests, QObject* receiver,
                               std::function<void(const CurvesResult&)> done) const {
    m_worker->readOnWorker<std::vector<AngleSeries>>(
        receiver,
        [requests = std::move(requests)](storage::Database& database) -> CurvesResult {
            std::vector<AngleSeries> curves;
            for (const CurveRequest& request : requests) {
                Result<AngleSeries> curve = readCurve(database, request);
                if (!curve) {
                    return tl::unexpected(curve.error());
                }
                curves.push_back(std::move(*curve));
            }
            return curves;
        },
        std::move(done));
}

void ComparisonQueries::trend(std::int64_t patientId, const QString& channel, QObject* receiver,
                              std::function<void(const TrendResult&)> done) const {
    m_worker->readOnWorker<std::vector<TrendPoint>>(
        receiver,
        [patientId, channel](storage::Database& database) {
            return database.queries().trend(patientId, channel);
        },
        std::move(done));
}

} // namespace rehab::session
