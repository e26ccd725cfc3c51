// What the Compare page reads: two sessions compared angle by angle (whole sessions or by
// protocol step), one angle's trend over a patient's sessions, a session's curve of one angle
// (whole, or a step's window), the range of an angle in a step's window, a session's protocol,
// and the patient's sessions to choose from. A small handle on the window's connection and the
// patient service's worker: copy it freely; both must outlive every copy.
//
// The curves and the trend are read on the patient service's worker thread (its own connection)
// and delivered on the asking thread: one 30-minute session's curve of one angle is 180,000
// values, 17 ms to read and decode, and the Curves tab draws two. The rest reads summaries only
// (a comparison of two 30-minute sessions 0.5 ms, docs/performance.md) and stays synchronous.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/session/records.h"

#include <QString>
#include <cstdint>
#include <functional>
#include <vector>

QT_BEGIN_NAMESPACE
class QObject;
QT_END_NAMESPACE

namespace rehab::storage {
class Database;
}

namespace rehab::session {

class PatientService;

/// One curve to read: a session's angle, whole, or from fromS to toS of the session clock (a
/// protocol step's window; its times then count from fromS).
struct CurveRequest {
    std::int64_t sessionId = 0;
    QString channel; ///< e.g. "elbow_r_flexion"
    bool windowed = false;
    double fromS = 0.0;
    double toS = 0.0;
};

class ComparisonQueries {
public:
    /// `database` is the window's connection; `worker` reads the curves and the trend.
    ComparisonQueries(storage::Database& database, PatientService& worker)
        : m_database(&database)
        , m_worker(&worker) {}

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

    // Read on the worker thread; `done` runs on `receiver`'s thread, not at all once `receiver`
    // is gone (PatientService::runOnWorker). ------------------------------------------------
    using CurvesResult = Result<std::vector<AngleSeries>>;
    /// The curves asked for, in their order; an error if any cannot be read.
    void curves(std::vector<CurveRequest> requests, QObject* receiver,
                std::function<void(const CurvesResult&)> done) const;
    using TrendResult = Result<std::vector<TrendPoint>>;
    /// trend() on the worker thread (audited as a view, as trend() is).
    void trend(std::int64_t patientId, const QString& channel, QObject* receiver,
               std::function<void(const TrendResult&)> done) const;

private:
    storage::Database* m_database;
    PatientService* m_worker;
};

} // namespace rehab::session
