// The reads more than one repository makes, and the session lookups of StoreContext.
#include "store_context.h"

#include "chunk_codec.h"
#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/range_of_motion.h"
#include "rehab/motion/units.h"
#include "session_store.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

using namespace Qt::StringLiterals;

namespace rehab::storage::detail {

const QString kPatientColumns =
    u"p.id, p.clinic_id, p.display_name, p.date_of_birth, p.height_m, p.notes, p.sex, "
    u"p.weight_kg, p.affected_side, p.diagnosis"_s;

PatientRecord patientFromRow(const QSqlQuery& query) {
    PatientRecord patient;
    patient.id = query.value(0).toLongLong();
    patient.clinicId = query.value(1).toString();
    patient.displayName = query.value(2).toString();
    if (!query.value(3).isNull())
        patient.dateOfBirth = QDate::fromString(query.value(3).toString(), Qt::ISODate);
    patient.heightM = query.value(4).toDouble();
    patient.notes = query.value(5).toString();
    (void)sexFromKey(query.value(6).toString(), patient.sex);
    if (!query.value(7).isNull())
        patient.weightKg = query.value(7).toDouble();
    (void)affectedSideFromKey(query.value(8).toString(), patient.affectedSide);
    patient.diagnosis = query.value(9).toString();
    return patient;
}

AngleSummary summaryFromRow(const QSqlQuery& query, int first) {
    AngleSummary s = AngleSummary::named(query.value(first).toString().toStdString());
    // A row without both extremes measured nothing that can be shown (a range without extremes
    // would be no range); the program writes NULL extremes only with no samples.
    if (!query.value(first + 2).isNull() && !query.value(first + 3).isNull()) {
        s.sampleCount = query.value(first + 1).toLongLong();
        s.minRad = motion::degToRad(query.value(first + 2).toDouble());
        s.maxRad = motion::degToRad(query.value(first + 3).toDouble());
    }
    s.outOfRangeCount = query.value(first + 4).toLongLong();
    // The stored share_of_normal_range (first + 5) is not read back: the share follows from the
    // extremes and the published normal range in one place, AngleSummary::shareOfNormalRange().
    if (!query.value(first + 6).isNull())
        s.outOfRangeS = query.value(first + 6).toDouble();
    return s;
}

const QString kSummaryColumns =
    u"r.angle, r.sample_count, r.min_deg, r.max_deg, r.out_of_range_count, "
    u"r.share_of_normal_range, r.out_of_range_s"_s;

Result<std::int64_t> StoreContext::patientOfSession(std::int64_t sessionId) const {
    Result<QVariant> patientId = connection.value(u"look up the session"_s,
                                                  u"SELECT patient_id FROM sessions WHERE id = ?"_s,
                                                  {sqlInteger(sessionId)});
    if (!patientId)
        return tl::unexpected(patientId.error());
    if (!patientId->isValid())
        return failWith(u"There is no session with the id %1."_s.arg(sessionId));
    return patientId->toLongLong();
}

Result<std::vector<SessionRecord>> StoreContext::loadSessions(const QString& where,
                                                              const QVariantList& values) const {
    // One snapshot for all queries, so a session written in between cannot lose its parts.
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(false); !r)
        return tl::unexpected(r.error());

    std::vector<SessionRecord> sessions;
    std::unordered_map<std::int64_t, std::size_t> indexOfSession;
    {
        Result<QSqlQuery> query = connection.run(
            u"read the sessions"_s,
            u"SELECT s.id, s.patient_id, s.started_at_utc, s.duration_s, s.kind, s.exercise, "
            u"s.source_description, s.simulated, s.clinician, s.notes, s.status, "
            u"s.sample_rate_hz, res.status, res.estimator_version, res.estimator, "
            u"res.frame_count, res.message, res.processed_at_utc FROM sessions s "
            u"LEFT JOIN session_results res ON res.session_id = s.id WHERE "_s +
                where + u" ORDER BY s.started_at_utc DESC, s.id DESC"_s,
            values);
        if (!query)
            return tl::unexpected(query.error());
        while (query->next()) {
            SessionRecord session;
            session.id = query->value(0).toLongLong();
            session.patientId = query->value(1).toLongLong();
            session.startedAtUtc = detail::utcFromText(query->value(2).toString());
            session.durationS = query->value(3).toDouble();
            // A kind or status the schema does not allow (a damaged row) reads as Unknown: the
            // session is listed with what it holds instead of hiding the patient's others.
            (void)sessionKindFromKey(query->value(4).toString(), session.kind);
            session.exercise = query->value(5).toString();
            session.sourceDescription = query->value(6).toString();
            session.simulated = query->value(7).toInt() != 0;
            session.clinician = query->value(8).toString();
            session.notes = query->value(9).toString();
            (void)sessionStatusFromKey(query->value(10).toString(), session.status);
            session.sampleRateHz = query->value(11).toDouble();
            if (!query->value(12).isNull()) {
                StoredResultInfo result;
                const QString resultStatus = query->value(12).toString();
                result.status = resultStatus == u"stored"_s   ? StoredResultStatus::Stored
                                : resultStatus == u"failed"_s ? StoredResultStatus::Failed
                                                              : StoredResultStatus::Unknown;
                result.estimatorVersion = query->value(13).toInt();
                result.estimator = query->value(14).toString();
                result.frameCount = query->value(15).toLongLong();
                result.message = query->value(16).toString();
                result.processedAtUtc = detail::utcFromText(query->value(17).toString());
                session.result = std::move(result);
            }
            indexOfSession.emplace(session.id, sessions.size());
            sessions.push_back(std::move(session));
        }
    }
    if (sessions.empty()) {
        (void)transaction.commit();
        return sessions;
    }
    {
        Result<QSqlQuery> query = connection.run(
            u"read the ranges of motion"_s,
            u"SELECT r.session_id, "_s + kSummaryColumns +
                u" FROM range_summaries r JOIN sessions s ON s.id = r.session_id WHERE "_s + where,
            values);
        if (!query)
            return tl::unexpected(query.error());
        while (query->next()) {
            const auto session = indexOfSession.find(query->value(0).toLongLong());
            if (session == indexOfSession.end())
                continue;
            SessionRecord& record = sessions[session->second];
            AngleSummary summary = summaryFromRow(*query, 1);
            // A channel a later version added means nothing to the enum; it stays in summaries.
            if (summary.channel)
                record.ranges.push_back(summary);
            record.summaries.push_back(std::move(summary));
        }
    }
    {
        Result<QSqlQuery> query = connection.run(
            u"read the node setup"_s,
            u"SELECT n.session_id, n.node_id, n.node_key, n.segment, n.calibration_id, "
            u"n.posture_qw, n.posture_qx, n.posture_qy, n.posture_qz FROM session_nodes n "
            u"JOIN sessions s ON s.id = n.session_id WHERE "_s +
                where + u" ORDER BY n.node_id"_s,
            values);
        if (!query)
            return tl::unexpected(query.error());
        while (query->next()) {
            const auto session = indexOfSession.find(query->value(0).toLongLong());
            if (session == indexOfSession.end())
                continue;
            SessionNode node;
            node.nodeId = static_cast<motion::NodeId>(query->value(1).toInt());
            node.nodeKey = query->value(2).toString();
            node.segment = query->value(3).toString();
            if (!query->value(4).isNull())
                node.calibrationId = query->value(4).toLongLong();
            if (!query->value(5).isNull()) {
                node.qSegmentFromSensor =
                    std::array<double, 4>{query->value(5).toDouble(), query->value(6).toDouble(),
                                          query->value(7).toDouble(), query->value(8).toDouble()};
            }
            sessions[session->second].nodes.push_back(std::move(node));
        }
    }
    for (SessionRecord& session : sessions) {
        std::sort(session.ranges.begin(), session.ranges.end(),
                  [](const AngleSummary& a, const AngleSummary& b) {
                      return motion::index(*a.channel) < motion::index(*b.channel);
                  });
        std::sort(session.summaries.begin(), session.summaries.end(),
                  [](const AngleSummary& a, const AngleSummary& b) {
                      return channelNameOf(a) < channelNameOf(b);
                  });
    }
    if (Result<void> r = transaction.commit(); !r)
        return tl::unexpected(r.error());
    return sessions;
}

/// One channel's stored angle series, radians (no audit entry: the callers write theirs).
Result<AngleSeries> readAngleSeries(const SqlConnection& connection, std::int64_t sessionId,
                                    const QString& channel) {
    Result<QSqlQuery> query = connection.run(
        u"read the joint angle"_s,
        u"SELECT start_time_s, data FROM angle_chunks WHERE session_id = ? AND channel = ? "
        u"ORDER BY chunk_index"_s,
        {sqlInteger(sessionId), channel});
    if (!query)
        return tl::unexpected(query.error());
    AngleSeries series;
    series.channel = channel;
    while (query->next()) {
        if (Result<void> r =
                detail::decodeAngleChunk(query->value(1).toByteArray(), query->value(0).toDouble(),
                                         series.timeS, series.valuesRad);
            !r)
            return tl::unexpected(r.error());
    }
    query->finish();
    for (double& value : series.valuesRad)
        value = motion::degToRad(value); // decoded in degrees, the file's unit
    return series;
}

Result<std::vector<ProtocolStep>> readProtocol(const SqlConnection& connection,
                                               std::int64_t sessionId) {
    Result<QSqlQuery> query =
        connection.run(u"read the protocol"_s,
                       u"SELECT movement, start_s, end_s FROM session_protocol_steps "
                       u"WHERE session_id = ? ORDER BY step_index"_s,
                       {sqlInteger(sessionId)});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<ProtocolStep> steps;
    const auto optional = [&](int column) -> std::optional<double> {
        const QVariant v = query->value(column);
        return v.isNull() ? std::nullopt : std::optional<double>(v.toDouble());
    };
    while (query->next())
        steps.push_back({query->value(0).toString(), optional(1), optional(2)});
    return steps;
}

/// The range of `step`'s angle over its window with the accumulator every session summary uses
/// (motion::RangeAccumulator: non-finite samples skipped, out-of-range counted against the
/// default limits), as a stored summary would show it.
Result<AngleSummary> windowSummary(const SqlConnection& connection, std::int64_t sessionId,
                                   const QString& name, double fromS, double toS,
                                   double sampleRateHz) {
    const std::optional<motion::AngleChannel> channel = detail::angleFromName(name);
    if (!channel)
        return AngleSummary::named(name.toStdString());
    Result<AngleSeries> series = readAngleSeries(connection, sessionId, name);
    if (!series)
        return tl::unexpected(series.error());
    motion::RangeAccumulator accumulator;
    motion::AngleValues values;
    values.fill(std::nan(""));
    for (std::size_t k = 0; k < series->timeS.size() && k < series->valuesRad.size(); ++k) {
        if (series->timeS[k] < fromS || series->timeS[k] > toS)
            continue;
        values[motion::index(*channel)] = series->valuesRad[k];
        accumulator.add(values);
    }
    AngleSummary summary = accumulator.summary(*channel);
    if (summary.measured() && sampleRateHz > 0.0)
        summary.outOfRangeS = static_cast<double>(summary.outOfRangeCount) / sampleRateHz;
    return summary;
}

namespace {

Result<AngleSummary> stepSummary(const SqlConnection& connection, std::int64_t sessionId,
                                 const ProtocolStep& step, double sampleRateHz) {
    if (!step.startS || !step.endS) {
        return AngleSummary::named(step.movement.toStdString());
    }
    return windowSummary(connection, sessionId, step.movement, *step.startS, *step.endS,
                         sampleRateHz);
}

} // namespace

Result<std::vector<ProtocolStepRange>> readStepRanges(const SqlConnection& connection,
                                                      std::int64_t sessionId, double sampleRateHz) {
    Result<std::vector<ProtocolStep>> steps = readProtocol(connection, sessionId);
    if (!steps)
        return tl::unexpected(steps.error());
    std::vector<ProtocolStepRange> ranges;
    for (std::size_t i = 0; i < steps->size(); ++i) {
        Result<AngleSummary> summary =
            stepSummary(connection, sessionId, (*steps)[i], sampleRateHz);
        if (!summary)
            return tl::unexpected(summary.error());
        ranges.push_back({static_cast<int>(i), (*steps)[i], std::move(*summary)});
    }
    return ranges;
}

} // namespace rehab::storage::detail
