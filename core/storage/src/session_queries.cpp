// Queries across sessions: the before/after comparison (per angle, or per protocol movement over
// its steps' windows), the trend of one angle, the range in a window and the export of a patient.
#include "rehab/storage/session_queries.h"

#include "rehab/motion/range_of_motion.h"
#include "rehab/storage/session_repository.h"
#include "store_context.h"

#include <algorithm>

using namespace Qt::StringLiterals;

namespace rehab::storage {

using detail::failWith;
using detail::kPatientColumns;
using detail::kSummaryColumns;
using detail::patientFromRow;
using detail::readProtocol;
using detail::readStepRanges;
using detail::SqlConnection;
using detail::sqlInteger;
using detail::summaryFromRow;
using detail::windowSummary;

namespace {

AngleComparison comparisonRow(const QString& channel, const AngleSummary& before,
                              const AngleSummary& after) {
    AngleComparison row;
    row.channel = channel;
    row.before = before;
    row.after = after;
    if (before.sampleCount == 0 || after.sampleCount == 0)
        return row; // performed in one session only: no change to speak of
    row.rangeChangeDeg = after.rangeDeg() - before.rangeDeg();
    if (motion::isMovementRange(before.rangeDeg()))
        row.rangeChangePercent = 100.0 * row.rangeChangeDeg / before.rangeDeg();
    row.minChangeDeg = after.minDeg().value_or(0.0) - before.minDeg().value_or(0.0);
    row.maxChangeDeg = after.maxDeg().value_or(0.0) - before.maxDeg().value_or(0.0);
    return row;
}

/// The window a step's range was taken over; empty for a step not performed.
std::optional<StepWindow> windowOf(const ProtocolStepRange* step) {
    if (step == nullptr || !step->step.startS || !step->step.endS)
        return std::nullopt;
    return StepWindow{step->stepIndex, *step->step.startS, *step->step.endS};
}

/// One row per movement of either protocol, the before session's order first. A movement asked
/// for twice in one protocol is measured over its first step there.
Result<std::vector<AngleComparison>> compareByStep(const SqlConnection& connection,
                                                   const SessionRecord& before,
                                                   const SessionRecord& after) {
    Result<std::vector<ProtocolStepRange>> b =
        readStepRanges(connection, before.id, before.sampleRateHz);
    if (!b)
        return tl::unexpected(b.error());
    Result<std::vector<ProtocolStepRange>> a =
        readStepRanges(connection, after.id, after.sampleRateHz);
    if (!a)
        return tl::unexpected(a.error());
    const auto find = [](const std::vector<ProtocolStepRange>& steps, const QString& movement) {
        const auto it = std::find_if(steps.begin(), steps.end(),
                                     [&](const auto& s) { return s.step.movement == movement; });
        return it == steps.end() ? nullptr : &*it;
    };
    std::vector<AngleComparison> rows;
    QStringList seen;
    for (const auto* list : {&*b, &*a}) {
        for (const ProtocolStepRange& step : *list) {
            if (seen.contains(step.step.movement))
                continue;
            seen << step.step.movement;
            const AngleSummary missing = AngleSummary::named(step.step.movement.toStdString());
            const ProtocolStepRange* inBefore = find(*b, step.step.movement);
            const ProtocolStepRange* inAfter = find(*a, step.step.movement);
            AngleComparison row =
                comparisonRow(step.step.movement, inBefore ? inBefore->summary : missing,
                              inAfter ? inAfter->summary : missing);
            row.beforeStep = windowOf(inBefore);
            row.afterStep = windowOf(inAfter);
            rows.push_back(std::move(row));
        }
    }
    return rows;
}

} // namespace

Result<SessionComparison> SessionQueries::compare(std::int64_t beforeSessionId,
                                                  std::int64_t afterSessionId) {
    Result<std::vector<SessionRecord>> sessions = m_context.loadSessions(
        u"s.id IN (?, ?)"_s, {sqlInteger(beforeSessionId), sqlInteger(afterSessionId)});
    if (!sessions)
        return tl::unexpected(sessions.error());
    const auto find = [&](std::int64_t id) -> const SessionRecord* {
        for (const SessionRecord& s : *sessions)
            if (s.id == id)
                return &s;
        return nullptr;
    };
    const SessionRecord* before = find(beforeSessionId);
    const SessionRecord* after = find(afterSessionId);
    if (before == nullptr || after == nullptr) {
        return failWith(u"There is no session with the id %1."_s.arg(
            before == nullptr ? beforeSessionId : afterSessionId));
    }
    if (before->patientId != after->patientId)
        return failWith(u"Sessions %1 and %2 belong to different patients; only a patient's own "
                        u"sessions are compared."_s.arg(beforeSessionId)
                            .arg(afterSessionId));
    SessionComparison comparison;
    comparison.beforeSessionId = beforeSessionId;
    comparison.afterSessionId = afterSessionId;
    Result<std::vector<ProtocolStep>> beforeProtocol =
        readProtocol(m_context.connection, beforeSessionId);
    Result<std::vector<ProtocolStep>> afterProtocol =
        readProtocol(m_context.connection, afterSessionId);
    if (!beforeProtocol)
        return tl::unexpected(beforeProtocol.error());
    if (!afterProtocol)
        return tl::unexpected(afterProtocol.error());
    if (!beforeProtocol->empty() && !afterProtocol->empty()) {
        Result<std::vector<AngleComparison>> rows =
            compareByStep(m_context.connection, *before, *after);
        if (!rows)
            return tl::unexpected(rows.error());
        comparison.byProtocolStep = true;
        comparison.angles = std::move(*rows);
    } else {
        for (const AngleSummary& b : before->summaries) {
            const auto a = std::find_if(
                after->summaries.begin(), after->summaries.end(),
                [&](const AngleSummary& s) { return s.channelName() == b.channelName(); });
            if (a == after->summaries.end() || b.sampleCount == 0 || a->sampleCount == 0)
                continue;
            comparison.angles.push_back(comparisonRow(channelNameOf(b), b, *a));
        }
    }
    if (Result<void> r = m_context.audit(
            u"view"_s, before->patientId,
            u"comparison of sessions %1 and %2"_s.arg(beforeSessionId).arg(afterSessionId));
        !r)
        return tl::unexpected(r.error());
    return comparison;
}

Result<std::vector<TrendPoint>> SessionQueries::trend(std::int64_t patientId,
                                                      const QString& channel) {
    Result<QSqlQuery> query = m_context.connection.run(
        u"read the trend of %1"_s.arg(channel),
        u"SELECT s.id, s.started_at_utc, s.kind, "_s + kSummaryColumns +
            u" FROM sessions s JOIN range_summaries r ON r.session_id = s.id "
            u"WHERE s.patient_id = ? AND r.angle = ? AND r.sample_count > 0 "
            u"ORDER BY s.started_at_utc, s.id"_s,
        {sqlInteger(patientId), channel});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<TrendPoint> trend;
    while (query->next()) {
        TrendPoint point;
        point.sessionId = query->value(0).toLongLong();
        point.startedAtUtc = detail::utcFromText(query->value(1).toString());
        (void)sessionKindFromKey(query->value(2).toString(), point.kind);
        point.summary = summaryFromRow(*query, 3);
        trend.push_back(std::move(point));
    }
    query->finish();
    if (Result<void> r = m_context.audit(u"view"_s, patientId, u"trend of %1"_s.arg(channel)); !r)
        return tl::unexpected(r.error());
    return trend;
}

Result<PatientExport> SessionQueries::exportPatient(std::int64_t patientId, ExportPrivacy privacy) {
    Result<QSqlQuery> query = m_context.connection.run(u"read the patient"_s,
                                                       u"SELECT "_s + kPatientColumns +
                                                           u" FROM patients p WHERE p.id = ?"_s,
                                                       {sqlInteger(patientId)});
    if (!query)
        return tl::unexpected(query.error());
    if (!query->next())
        return failWith(u"There is no patient with the id %1."_s.arg(patientId));
    PatientExport result;
    result.privacy = privacy;
    result.patient = patientFromRow(*query);
    query->finish();
    Result<std::vector<SessionRecord>> sessions =
        m_context.loadSessions(u"s.patient_id = ?"_s, {sqlInteger(patientId)});
    if (!sessions)
        return tl::unexpected(sessions.error());
    result.sessions = std::move(*sessions);
    if (privacy == ExportPrivacy::Pseudonymised) {
        // Free text may name the patient; only the clinic id and the measurements leave.
        result.patient.displayName.clear();
        result.patient.dateOfBirth = QDate();
        result.patient.diagnosis.clear();
        result.patient.notes.clear();
        for (SessionRecord& s : result.sessions)
            s.notes.clear();
    }
    if (Result<void> r =
            m_context.audit(u"export"_s, patientId,
                            privacy == ExportPrivacy::Pseudonymised ? u"pseudonymised export"_s
                                                                    : u"identified export"_s);
        !r)
        return tl::unexpected(r.error());
    return result;
}

Result<AngleSummary> SessionQueries::rangeInWindow(std::int64_t sessionId, const QString& channel,
                                                   double fromS, double toS) {
    Result<SessionRecord> record = m_sessions.get(sessionId); // audited as a view of the session
    if (!record)
        return tl::unexpected(record.error());
    return windowSummary(m_context.connection, sessionId, channel, fromS, toS,
                         record->sampleRateHz);
}

} // namespace rehab::storage
