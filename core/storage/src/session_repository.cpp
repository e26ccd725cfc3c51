// The sessions: storing a complete one, reading them with their parts, the clinician's
// corrections, deletion, protocol steps with their ranges, and replacing the derived angles and
// summaries by a stored result. Every read and every change is audited.
#include "rehab/storage/session_repository.h"

#include "chunk_codec.h"
#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/units.h"
#include "session_store.h"
#include "store_context.h"

#include <QDateTime>
#include <functional>

using namespace Qt::StringLiterals;

namespace rehab::storage {

using detail::failWith;
using detail::nonNull;
using detail::readProtocol;
using detail::readStepRanges;
using detail::SqlConnection;
using detail::sqlInteger;
using detail::Transaction;

Result<std::int64_t> SessionRepository::add(const SessionRecord& session) {
    if (Result<void> r = detail::validateSession(session); !r)
        return tl::unexpected(r.error());
    const SqlConnection& connection = m_context.connection;
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return tl::unexpected(r.error());
    Result<std::int64_t> id =
        detail::insertSession(connection, session, SessionStatus::Complete, QString());
    if (!id)
        return id;
    if (Result<void> r =
            detail::insertSummaries(connection, *id, session.ranges, session.sampleRateHz);
        !r)
        return tl::unexpected(r.error());
    if (Result<void> r =
            m_context.audit(u"create"_s, session.patientId, u"session %1 stored"_s.arg(*id));
        !r)
        return tl::unexpected(r.error());
    if (Result<void> r = transaction.commit(); !r)
        return tl::unexpected(r.error());
    return id;
}

Result<void> SessionRepository::updateDetails(std::int64_t sessionId, SessionKind kind,
                                              const QString& exercise, const QString& notes) {
    // The schema allows the four kinds only: a damaged row's unknown kind is replaced, not kept.
    if (kind == SessionKind::Unknown)
        return failWith(u"Choose the session's kind: baseline, pre-treatment, post-treatment or "
                        u"follow-up."_s);
    Result<std::int64_t> patientId = m_context.patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    const SqlConnection& connection = m_context.connection;
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return r;
    Result<QSqlQuery> updated =
        connection.run(u"correct the session"_s,
                       u"UPDATE sessions SET kind = ?, exercise = ?, notes = ? WHERE id = ?"_s,
                       {sessionKindKey(kind), detail::nonNull(exercise.trimmed()),
                        detail::nonNull(notes), sqlInteger(sessionId)});
    if (!updated)
        return tl::unexpected(updated.error());
    if (Result<void> r =
            m_context.audit(u"update"_s, *patientId,
                            u"session %1 corrected: kind %2, exercise, notes"_s.arg(sessionId).arg(
                                sessionKindKey(kind)));
        !r)
        return r;
    return transaction.commit();
}

Result<void> SessionRepository::remove(std::int64_t sessionId) {
    Result<std::int64_t> patientId = m_context.patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    const SqlConnection& connection = m_context.connection;
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return r;
    Result<QVariant> status =
        connection.value(u"look up the session"_s, u"SELECT status FROM sessions WHERE id = ?"_s,
                         {sqlInteger(sessionId)});
    if (!status)
        return tl::unexpected(status.error());
    if (status->toString() == u"recording"_s)
        return failWith(
            u"Session %1 is being recorded; stop the recording before deleting it."_s.arg(
                sessionId));
    Result<QVariant> samples = connection.value(
        u"count the session's samples"_s,
        u"SELECT coalesce(sum(sample_count), 0) FROM sample_chunks WHERE session_id = ?"_s,
        {sqlInteger(sessionId)});
    if (!samples)
        return tl::unexpected(samples.error());
    if (Result<void> r = m_context.audit(
            u"delete"_s, *patientId,
            u"session %1 deleted with %2 raw samples"_s.arg(sessionId).arg(samples->toLongLong()));
        !r)
        return r;
    // Foreign keys cascade to the session's setup, chunks, gaps, markers and summaries.
    if (Result<QSqlQuery> r =
            connection.run(u"delete the session"_s, u"DELETE FROM sessions WHERE id = ?"_s,
                           {sqlInteger(sessionId)});
        !r)
        return tl::unexpected(r.error());
    return transaction.commit();
}

Result<std::vector<SessionRecord>> SessionRepository::ofPatient(std::int64_t patientId) {
    Result<QVariant> exists = m_context.connection.value(u"look up the patient"_s,
                                                         u"SELECT 1 FROM patients WHERE id = ?"_s,
                                                         {sqlInteger(patientId)});
    if (!exists)
        return tl::unexpected(exists.error());
    if (!exists->isValid())
        return failWith(u"There is no patient with the id %1."_s.arg(patientId));
    Result<std::vector<SessionRecord>> sessions =
        m_context.loadSessions(u"s.patient_id = ?"_s, {sqlInteger(patientId)});
    if (!sessions)
        return sessions;
    if (Result<void> r = m_context.audit(u"view"_s, patientId, u"list of sessions"_s); !r)
        return tl::unexpected(r.error());
    return sessions;
}

Result<SessionRecord> SessionRepository::get(std::int64_t sessionId) {
    Result<std::vector<SessionRecord>> sessions =
        m_context.loadSessions(u"s.id = ?"_s, {sqlInteger(sessionId)});
    if (!sessions)
        return tl::unexpected(sessions.error());
    if (sessions->empty())
        return failWith(u"There is no session with the id %1."_s.arg(sessionId));
    if (Result<void> r =
            m_context.audit(u"view"_s, sessions->front().patientId, u"session %1"_s.arg(sessionId));
        !r)
        return tl::unexpected(r.error());
    return std::move(sessions->front());
}

Result<std::vector<ProtocolStep>> SessionRepository::protocol(std::int64_t sessionId) {
    Result<std::int64_t> patientId = m_context.patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    return readProtocol(m_context.connection, sessionId);
}

Result<std::vector<ProtocolStepRange>> SessionRepository::stepRanges(std::int64_t sessionId) {
    Result<SessionRecord> record = get(sessionId); // audited as a view of the session
    if (!record)
        return tl::unexpected(record.error());
    return readStepRanges(m_context.connection, sessionId, record->sampleRateHz);
}

namespace {

/// Session time in one chunk of the stored result: ten times the live writer's second, since the
/// result is written once and read whole.
constexpr double kResultChunkDurationS = 10.0;

Result<void> replaceSessionResultRow(const SqlConnection& connection, std::int64_t sessionId,
                                     const QString& status, int estimatorVersion,
                                     const QString& estimator, std::int64_t frameCount,
                                     const QString& message) {
    if (Result<QSqlQuery> r = connection.run(u"replace the stored result"_s,
                                             u"DELETE FROM session_results WHERE session_id = ?"_s,
                                             {sqlInteger(sessionId)});
        !r)
        return tl::unexpected(r.error());
    if (Result<QSqlQuery> r = connection.run(
            u"record the stored result"_s,
            u"INSERT INTO session_results (session_id, status, estimator_version, estimator, "
            u"frame_count, message, processed_at_utc) VALUES (?, ?, ?, ?, ?, ?, ?)"_s,
            {sqlInteger(sessionId), status, sqlInteger(estimatorVersion),
             detail::nonNull(estimator), sqlInteger(frameCount), detail::nonNull(message),
             detail::utcText(QDateTime::currentDateTimeUtc())});
        !r)
        return tl::unexpected(r.error());
    return {};
}

Result<void> deleteDerivedAngles(const SqlConnection& connection, std::int64_t sessionId) {
    if (Result<QSqlQuery> r = connection.run(u"replace the joint angles"_s,
                                             u"DELETE FROM angle_chunks WHERE session_id = ?"_s,
                                             {sqlInteger(sessionId)});
        !r)
        return tl::unexpected(r.error());
    if (Result<QSqlQuery> r = connection.run(u"replace the summaries"_s,
                                             u"DELETE FROM range_summaries WHERE session_id = ?"_s,
                                             {sqlInteger(sessionId)});
        !r)
        return tl::unexpected(r.error());
    return {};
}

/// In one write transaction: removes the session's derived angles and summaries, lets `write` store
/// new ones, records the result row and the audit entry.
Result<void> replaceSessionResult(const SqlConnection& connection, const QString& clinician,
                                  std::int64_t patientId, std::int64_t sessionId,
                                  const QString& status, int estimatorVersion,
                                  const QString& estimator, std::int64_t frameCount,
                                  const QString& message, const QString& auditDetail,
                                  const std::function<Result<void>()>& write) {
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return r;
    if (Result<void> r = deleteDerivedAngles(connection, sessionId); !r)
        return r;
    if (Result<void> r = write(); !r)
        return r;
    if (Result<void> r = replaceSessionResultRow(connection, sessionId, status, estimatorVersion,
                                                 estimator, frameCount, message);
        !r)
        return r;
    if (Result<void> r =
            detail::writeAudit(connection, clinician, u"update"_s, patientId, auditDetail);
        !r)
        return r;
    return transaction.commit();
}

/// Stores the result's angle series in chunks of up to kResultChunkDurationS, every channel.
Result<void> insertResultAngles(const SqlConnection& connection, std::int64_t sessionId,
                                const ProcessedSessionResult& result) {
    std::vector<double> times;
    std::vector<double> valuesDeg;
    std::int64_t chunkIndex = 0;
    for (std::size_t begin = 0; begin < result.timesS.size();) {
        const double startS = result.timesS[begin];
        std::size_t end = begin + 1;
        while (end < result.timesS.size() && result.timesS[end] >= startS &&
               result.timesS[end] - startS <= kResultChunkDurationS)
            ++end;
        times.assign(result.timesS.begin() + static_cast<std::ptrdiff_t>(begin),
                     result.timesS.begin() + static_cast<std::ptrdiff_t>(end));
        for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
            const std::vector<double>& all = result.anglesRad[motion::index(info.channel)];
            valuesDeg.clear();
            for (std::size_t k = begin; k < end; ++k)
                valuesDeg.push_back(motion::radToDeg(all[k]));
            Result<QSqlQuery> stored = connection.run(
                u"store the joint angles"_s,
                u"INSERT INTO angle_chunks (session_id, channel, chunk_index, start_time_s, "
                u"end_time_s, sample_count, data) VALUES (?, ?, ?, ?, ?, ?, ?)"_s,
                {sqlInteger(sessionId), detail::angleName(info.channel), sqlInteger(chunkIndex),
                 startS, times.back(), sqlInteger(static_cast<std::int64_t>(times.size())),
                 detail::encodeAngleChunk(times, valuesDeg, startS)});
            if (!stored)
                return tl::unexpected(stored.error());
        }
        ++chunkIndex;
        begin = end;
    }
    return {};
}

} // namespace

Result<void> SessionRepository::storeResult(std::int64_t sessionId,
                                            const ProcessedSessionResult& result) {
    for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
        if (result.anglesRad[motion::index(info.channel)].size() != result.timesS.size())
            return failWith(u"The result for session %1 has %2 frames but %3 values of %4."_s.arg(
                QString::number(sessionId), QString::number(result.timesS.size()),
                QString::number(result.anglesRad[motion::index(info.channel)].size()),
                detail::angleName(info.channel)));
    }
    if (result.timesS.empty())
        return failWith(u"The result for session %1 holds no frame."_s.arg(sessionId));
    Result<std::int64_t> patientId = m_context.patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    Result<QVariant> rate = m_context.connection.value(
        u"look up the session"_s, u"SELECT sample_rate_hz FROM sessions WHERE id = ?"_s,
        {sqlInteger(sessionId)});
    if (!rate)
        return tl::unexpected(rate.error());
    const SqlConnection& connection = m_context.connection;
    return replaceSessionResult(
        connection, m_context.clinician, *patientId, sessionId, u"stored"_s,
        result.estimatorVersion, result.estimator, static_cast<std::int64_t>(result.timesS.size()),
        QString(),
        u"stored result of session %1 (%2)"_s.arg(QString::number(sessionId), result.estimator),
        [&]() -> Result<void> {
            if (Result<void> r = insertResultAngles(connection, sessionId, result); !r)
                return r;
            return detail::insertSummaries(connection, sessionId, result.ranges, rate->toDouble());
        });
}

Result<void> SessionRepository::markResultFailed(std::int64_t sessionId, int estimatorVersion,
                                                 const QString& estimator, const QString& message) {
    Result<std::int64_t> patientId = m_context.patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    return replaceSessionResult(
        m_context.connection, m_context.clinician, *patientId, sessionId, u"failed"_s,
        estimatorVersion, estimator, 0, message,
        u"processing session %1 failed: %2"_s.arg(QString::number(sessionId), message),
        [] { return Result<void>(); });
}

} // namespace rehab::storage
