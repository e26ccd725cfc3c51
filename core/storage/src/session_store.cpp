// Session rows, summaries and recovery; see session_store.h.
#include "session_store.h"

#include "audit_chain.h"
#include "chunk_codec.h"
#include "rehab/motion/input_limits.h"
#include "rehab/motion/units.h"

#include <QCoreApplication>
#include <QSysInfo>
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <limits>
#include <map>
#include <unistd.h>

using namespace Qt::StringLiterals;

namespace rehab::storage::detail {
namespace {

// A recording on another machine (PostgreSQL) commits at least every second; one silent for this
// long is taken to be dead. Long enough for a busy server, short enough for the next day's start.
constexpr qint64 kForeignRecorderSilenceS = 120;

// A session may start a little "in the future" when clocks of workstations disagree.
constexpr qint64 kClockSkewAllowanceS = 300;

bool isKnownChannel(const std::optional<motion::AngleChannel>& channel) {
    return channel && motion::index(*channel) < motion::kAngleChannelCount;
}

/// True when the recorder named in a session row is certainly not running any more.
bool recorderIsGone(const QString& recorder, const QString& lastCommitUtc) {
    if (recorder.isEmpty())
        return true;
    const qsizetype colon = recorder.lastIndexOf(u':');
    const QString host = recorder.left(colon);
    bool pidOk = false;
    const qint64 pid = recorder.mid(colon + 1).toLongLong(&pidOk);
    if (colon > 0 && pidOk && host == QSysInfo::machineHostName()) {
        if (pid == QCoreApplication::applicationPid())
            return false; // our own writer, still at work
        return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
    }
    const QDateTime last = utcFromText(lastCommitUtc);
    return !last.isValid() ||
           last.secsTo(QDateTime::currentDateTimeUtc()) > kForeignRecorderSilenceS;
}

} // namespace

QString utcText(const QDateTime& time) {
    return time.toUTC().toString(Qt::ISODateWithMs);
}

QDateTime utcFromText(const QString& text) {
    return QDateTime::fromString(text, Qt::ISODateWithMs).toUTC();
}

QString nonNull(const QString& text) {
    return text.isNull() ? u""_s : text;
}

QVariant optionalReal(const std::optional<double>& value) {
    return value ? QVariant(*value) : QVariant();
}

QString angleName(motion::AngleChannel channel) {
    const std::string_view name = motion::angleChannelInfo(channel).name;
    return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

std::optional<motion::AngleChannel> angleFromName(const QString& name) {
    for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
        if (name == QString::fromUtf8(info.name.data(), static_cast<qsizetype>(info.name.size())))
            return info.channel;
    }
    return std::nullopt;
}

QString recorderIdentity() {
    return u"%1:%2"_s.arg(QSysInfo::machineHostName()).arg(QCoreApplication::applicationPid());
}

Result<void> validateSession(const SessionRecord& session) {
    if (!session.startedAtUtc.isValid())
        return failWith(u"The session's start time is required."_s);
    if (utcText(session.startedAtUtc).isEmpty() || session.startedAtUtc.date().year() < 1900)
        return failWith(u"The session's start time is out of range."_s);
    if (session.startedAtUtc > QDateTime::currentDateTimeUtc().addSecs(kClockSkewAllowanceS))
        return failWith(u"The session's start time cannot be in the future."_s);
    if (!std::isfinite(session.durationS) || session.durationS < 0.0)
        return failWith(u"The session's duration must be zero or more seconds."_s);
    if (!std::isfinite(session.sampleRateHz) || session.sampleRateHz < 0.0)
        return failWith(u"The session's sample rate must be zero (unknown) or positive."_s);
    if (session.sampleRateHz != 0.0) {
        if (const auto implausible = motion::limits::checkSampleRate(session.sampleRateHz))
            return failWith(
                u"The session's %1"_s.arg(QString::fromStdString(implausible->message)));
    }
    if (session.nodes.size() > motion::limits::kMaxNodes)
        return failWith(u"The session's setup lists more than %1 nodes."_s.arg(
            static_cast<int>(motion::limits::kMaxNodes)));
    if (session.kind == SessionKind::Unknown)
        return failWith(u"The session has no kind: choose baseline, pre-treatment, "
                        u"post-treatment or follow-up."_s);

    std::vector<motion::NodeId> nodeIds;
    for (const SessionNode& node : session.nodes) {
        if (std::find(nodeIds.begin(), nodeIds.end(), node.nodeId) != nodeIds.end())
            return failWith(u"The session's setup lists node %1 twice."_s.arg(node.nodeId));
        nodeIds.push_back(node.nodeId);
        if (node.qSegmentFromSensor) {
            const auto& q = *node.qSegmentFromSensor;
            const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            // A stored unit quaternion is exact to ~1e-15; 1e-6 lets float-derived ones through
            // and refuses anything that is not a rotation.
            if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-6)
                return failWith(
                    u"The posture calibration of node %1 is not a unit quaternion."_s.arg(
                        node.nodeId));
        }
    }

    if (const auto problem = protocolProblem(session.protocol))
        return failWith(*problem);

    std::array<bool, motion::kAngleChannelCount> seen{};
    for (const AngleSummary& range : session.ranges) {
        if (!isKnownChannel(range.channel))
            return failWith(u"The session contains a range of an unknown angle channel."_s);
        const QString name = angleName(*range.channel);
        if (seen[motion::index(*range.channel)])
            return failWith(u"The session lists the angle %1 twice."_s.arg(name));
        seen[motion::index(*range.channel)] = true;
        const bool countsValid = range.sampleCount >= 0 && range.outOfRangeCount >= 0 &&
                                 range.outOfRangeCount <= range.sampleCount;
        const bool limitsValid =
            range.sampleCount == 0 || (std::isfinite(range.minRad) && std::isfinite(range.maxRad) &&
                                       range.minRad <= range.maxRad);
        if (!countsValid || !limitsValid)
            return failWith(u"The range of the angle %1 is not valid."_s.arg(name));
    }
    return {};
}

Result<std::int64_t> insertSession(const SqlConnection& connection, const SessionRecord& session,
                                   SessionStatus status, const QString& recorder) {
    Result<QVariant> patientFound =
        connection.value(u"look up the patient"_s, u"SELECT 1 FROM patients WHERE id = ?"_s,
                         {sqlInteger(session.patientId)});
    if (!patientFound)
        return tl::unexpected(patientFound.error());
    if (!patientFound->isValid()) {
        return failWith(u"There is no patient with the id %1; the session was not stored."_s.arg(
            session.patientId));
    }
    Result<std::int64_t> id = connection.insertReturningId(
        u"store the session"_s,
        u"INSERT INTO sessions (patient_id, started_at_utc, duration_s, kind, exercise, "
        u"source_description, simulated, clinician, notes, status, sample_rate_hz, recorder, "
        u"last_commit_utc) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"_s,
        {sqlInteger(session.patientId), utcText(session.startedAtUtc), session.durationS,
         sessionKindKey(session.kind), nonNull(session.exercise),
         nonNull(session.sourceDescription), session.simulated ? 1 : 0, nonNull(session.clinician),
         nonNull(session.notes), sessionStatusKey(status),
         session.sampleRateHz > 0.0 ? QVariant(session.sampleRateHz) : QVariant(),
         recorder.isEmpty() ? QVariant() : QVariant(recorder),
         utcText(QDateTime::currentDateTimeUtc())});
    if (!id)
        return tl::unexpected(id.error());

    for (const SessionNode& node : session.nodes) {
        const auto& q = node.qSegmentFromSensor;
        Result<QSqlQuery> stored = connection.run(
            u"store the setup of node %1"_s.arg(node.nodeId),
            u"INSERT INTO session_nodes (session_id, node_id, node_key, segment, calibration_id, "
            u"posture_qw, posture_qx, posture_qy, posture_qz) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)"_s,
            {sqlInteger(*id), sqlInteger(node.nodeId), nonNull(node.nodeKey), nonNull(node.segment),
             node.calibrationId ? sqlInteger(*node.calibrationId) : QVariant(),
             q ? QVariant((*q)[0]) : QVariant(), q ? QVariant((*q)[1]) : QVariant(),
             q ? QVariant((*q)[2]) : QVariant(), q ? QVariant((*q)[3]) : QVariant()});
        if (!stored)
            return tl::unexpected(stored.error());
    }
    if (Result<void> r = replaceProtocolSteps(connection, *id, session.protocol); !r)
        return tl::unexpected(r.error());
    return *id;
}

std::optional<QString> protocolProblem(const std::vector<ProtocolStep>& steps) {
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const ProtocolStep& step = steps[i];
        const QString which = u"Step %1 of the protocol"_s.arg(i + 1);
        if (step.movement.trimmed().isEmpty())
            return which + u" names no movement."_s;
        const auto valid = [](const std::optional<double>& t) {
            return !t || (std::isfinite(*t) && *t >= 0.0);
        };
        if (!valid(step.startS) || !valid(step.endS))
            return which + u" has a time that is not a session time (0 s or later)."_s;
        if (step.endS && (!step.startS || *step.endS < *step.startS))
            return which + u" ends before it starts."_s;
    }
    return std::nullopt;
}

Result<void> replaceProtocolSteps(const SqlConnection& connection, std::int64_t sessionId,
                                  const std::vector<ProtocolStep>& steps) {
    if (const auto problem = protocolProblem(steps))
        return failWith(*problem);
    if (Result<QSqlQuery> r = connection.run(
            u"replace the protocol"_s, u"DELETE FROM session_protocol_steps WHERE session_id = ?"_s,
            {sqlInteger(sessionId)});
        !r)
        return tl::unexpected(r.error());
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const ProtocolStep& step = steps[i];
        if (Result<QSqlQuery> r = connection.run(
                u"store protocol step %1"_s.arg(i + 1),
                u"INSERT INTO session_protocol_steps (session_id, step_index, movement, start_s, "
                u"end_s) VALUES (?, ?, ?, ?, ?)"_s,
                {sqlInteger(sessionId), sqlInteger(static_cast<std::int64_t>(i)),
                 step.movement.trimmed(), optionalReal(step.startS), optionalReal(step.endS)});
            !r)
            return tl::unexpected(r.error());
    }
    return {};
}

Result<void> insertSummaries(const SqlConnection& connection, std::int64_t sessionId,
                             const std::vector<AngleSummary>& ranges, double sampleRateHz) {
    for (const AngleSummary& range : ranges) {
        // No samples, no extremes: NULL says so, where 0 would read as a measured neutral angle.
        const bool measured = range.measured();
        // Written for other readers of the file; this program takes the share from the extremes
        // (AngleSummary::shareOfNormalRange) when it reads them back.
        const std::optional<double> share = range.shareOfNormalRange();
        const QString name = channelNameOf(range);
        Result<QSqlQuery> stored = connection.run(
            u"store the range of %1"_s.arg(name),
            u"INSERT INTO range_summaries (session_id, angle, sample_count, min_deg, max_deg, "
            u"out_of_range_count, share_of_normal_range, out_of_range_s) "
            u"VALUES (?, ?, ?, ?, ?, ?, ?, ?)"_s,
            {sqlInteger(sessionId), name, sqlInteger(range.sampleCount),
             measured ? QVariant(motion::radToDeg(range.minRad)) : QVariant(),
             measured ? QVariant(motion::radToDeg(range.maxRad)) : QVariant(),
             sqlInteger(range.outOfRangeCount), share ? QVariant(*share) : QVariant(),
             sampleRateHz > 0.0
                 ? QVariant(static_cast<double>(range.outOfRangeCount) / sampleRateHz)
                 : QVariant()});
        if (!stored)
            return tl::unexpected(stored.error());
    }
    return {};
}

Result<void> markInterrupted(const SqlConnection& connection, std::int64_t sessionId) {
    Result<QSqlQuery> updated = connection.run(
        u"mark the session interrupted"_s,
        u"UPDATE sessions SET status = 'interrupted', recorder = NULL WHERE id = ?"_s,
        {sqlInteger(sessionId)});
    if (!updated)
        return tl::unexpected(updated.error());
    return {};
}

namespace {

/// Rebuilds the ranges of a session from its stored angle chunks (frames were written for all
/// channels at once, so the k-th value of every channel belongs to the same frame).
Result<std::vector<AngleSummary>> rangesFromStoredAngles(const SqlConnection& connection,
                                                         std::int64_t sessionId) {
    Result<QSqlQuery> query =
        connection.run(u"read the recorded angles"_s,
                       u"SELECT channel, start_time_s, data FROM angle_chunks WHERE session_id = ? "
                       u"ORDER BY channel, chunk_index"_s,
                       {sqlInteger(sessionId)});
    if (!query)
        return tl::unexpected(query.error());
    std::map<motion::AngleChannel, std::vector<double>> valuesDeg;
    std::vector<double> times;
    while (query->next()) {
        const std::optional<motion::AngleChannel> channel =
            angleFromName(query->value(0).toString());
        if (!channel)
            continue;
        times.clear();
        if (Result<void> r =
                decodeAngleChunk(query->value(2).toByteArray(), query->value(1).toDouble(), times,
                                 valuesDeg[*channel]);
            !r)
            return tl::unexpected(r.error());
    }
    std::vector<AngleSummary> ranges;
    if (valuesDeg.empty())
        return ranges;
    std::size_t frames = std::numeric_limits<std::size_t>::max();
    for (const auto& [channel, values] : valuesDeg)
        frames = std::min(frames, values.size());
    motion::RangeAccumulator accumulator;
    for (std::size_t k = 0; k < frames; ++k) {
        motion::AngleValues angles{};
        for (const auto& [channel, values] : valuesDeg)
            angles[motion::index(channel)] = motion::degToRad(values[k]);
        accumulator.add(angles);
    }
    for (const auto& [channel, values] : valuesDeg)
        ranges.push_back(accumulator.summary(channel));
    return ranges;
}

} // namespace

Result<std::vector<std::int64_t>> recoverInterruptedSessions(const SqlConnection& connection,
                                                             const QString& clinician) {
    struct Candidate {
        std::int64_t id;
        std::int64_t patientId;
        double sampleRateHz;
    };
    std::vector<Candidate> candidates;
    {
        Result<QSqlQuery> query = connection.run(
            u"look for interrupted recordings"_s,
            u"SELECT id, patient_id, recorder, last_commit_utc, sample_rate_hz, status FROM "
            u"sessions WHERE status = 'recording' OR (status = 'interrupted' AND NOT EXISTS "
            u"(SELECT 1 FROM range_summaries r WHERE r.session_id = sessions.id) AND EXISTS "
            u"(SELECT 1 FROM angle_chunks a WHERE a.session_id = sessions.id))"_s);
        if (!query)
            return tl::unexpected(query.error());
        while (query->next()) {
            // An interrupted session without summaries: its writer failed or was destroyed
            // unfinished (markInterrupted), so nobody computed its ranges yet.
            const bool withoutSummary = query->value(5).toString() == u"interrupted"_s;
            if (withoutSummary ||
                recorderIsGone(query->value(2).toString(), query->value(3).toString())) {
                candidates.push_back({query->value(0).toLongLong(), query->value(1).toLongLong(),
                                      query->value(4).toDouble()});
            }
        }
    }
    std::vector<std::int64_t> recovered;
    for (const Candidate& candidate : candidates) {
        Transaction transaction(connection);
        if (Result<void> r = transaction.begin(true); !r)
            return tl::unexpected(r.error());
        // Under the write lock: the session may have been recovered by another process meanwhile.
        Result<QVariant> status = connection.value(u"look for interrupted recordings"_s,
                                                   u"SELECT status FROM sessions WHERE id = ?"_s,
                                                   {sqlInteger(candidate.id)});
        if (!status)
            return tl::unexpected(status.error());
        if (status->toString() != u"recording"_s && status->toString() != u"interrupted"_s)
            continue;
        Result<QSqlQuery> extent = connection.run(
            u"measure the interrupted recording"_s,
            u"SELECT min(start_time_s), max(end_time_s) FROM sample_chunks WHERE session_id = ? "
            u"UNION ALL SELECT min(start_time_s), max(end_time_s) FROM angle_chunks "
            u"WHERE session_id = ?"_s,
            {sqlInteger(candidate.id), sqlInteger(candidate.id)});
        if (!extent)
            return tl::unexpected(extent.error());
        double firstS = std::numeric_limits<double>::infinity();
        double lastS = -std::numeric_limits<double>::infinity();
        while (extent->next()) {
            if (!extent->value(0).isNull())
                firstS = std::min(firstS, extent->value(0).toDouble());
            if (!extent->value(1).isNull())
                lastS = std::max(lastS, extent->value(1).toDouble());
        }
        const double durationS = lastS >= firstS ? lastS - firstS : 0.0;

        Result<std::vector<AngleSummary>> ranges = rangesFromStoredAngles(connection, candidate.id);
        if (!ranges)
            return tl::unexpected(ranges.error());
        if (Result<QSqlQuery> r = connection.run(
                u"replace the summaries"_s, u"DELETE FROM range_summaries WHERE session_id = ?"_s,
                {sqlInteger(candidate.id)});
            !r)
            return tl::unexpected(r.error());
        if (Result<void> r =
                insertSummaries(connection, candidate.id, *ranges, candidate.sampleRateHz);
            !r)
            return tl::unexpected(r.error());
        if (Result<QSqlQuery> r = connection.run(
                u"mark the session interrupted"_s,
                u"UPDATE sessions SET status = 'interrupted', recorder = NULL, duration_s = ? "
                u"WHERE id = ?"_s,
                {durationS, sqlInteger(candidate.id)});
            !r)
            return tl::unexpected(r.error());
        if (Result<void> r = writeAudit(connection, clinician, u"recover"_s, candidate.patientId,
                                        u"session %1 marked interrupted"_s.arg(candidate.id));
            !r)
            return tl::unexpected(r.error());
        if (Result<void> r = transaction.commit(); !r)
            return tl::unexpected(r.error());
        recovered.push_back(candidate.id);
    }
    return recovered;
}

} // namespace rehab::storage::detail
