// Reading a recording back: raw sample chunks decoded per node, the extent and gaps, angle
// chunks decoded to radians, markers and heading anchors.
#include "rehab/storage/recording_repository.h"

#include "chunk_codec.h"
#include "store_context.h"

using namespace Qt::StringLiterals;

namespace rehab::storage {

using detail::readAngleSeries;
using detail::sqlInteger;

Result<std::vector<motion::NodeSample>> RecordingRepository::rawSamples(std::int64_t sessionId,
                                                                        motion::NodeId nodeId) {
    Result<std::int64_t> patientId = m_context.patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    Result<QSqlQuery> query = m_context.connection.run(
        u"read the raw samples"_s,
        u"SELECT start_time_s, data FROM sample_chunks WHERE session_id = ? AND node_id = ? "
        u"ORDER BY chunk_index"_s,
        {sqlInteger(sessionId), sqlInteger(nodeId)});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<motion::NodeSample> samples;
    while (query->next()) {
        if (Result<void> r = detail::decodeSampleChunk(query->value(1).toByteArray(),
                                                       query->value(0).toDouble(), nodeId, samples);
            !r)
            return tl::unexpected(r.error());
    }
    query->finish();
    if (Result<void> r =
            m_context.audit(u"view"_s, *patientId,
                            u"raw samples of node %1 in session %2"_s.arg(nodeId).arg(sessionId));
        !r)
        return tl::unexpected(r.error());
    return samples;
}

Result<std::vector<NodeRecordingInfo>> RecordingRepository::info(std::int64_t sessionId) {
    Result<QSqlQuery> query = m_context.connection.run(
        u"read the recording's extent"_s,
        u"SELECT node_id, count(*), sum(sample_count), min(start_time_s), max(end_time_s) "
        u"FROM sample_chunks WHERE session_id = ? GROUP BY node_id ORDER BY node_id"_s,
        {sqlInteger(sessionId)});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<NodeRecordingInfo> result;
    while (query->next()) {
        NodeRecordingInfo info;
        info.nodeId = static_cast<motion::NodeId>(query->value(0).toInt());
        info.chunkCount = query->value(1).toLongLong();
        info.sampleCount = query->value(2).toLongLong();
        info.firstTimeS = query->value(3).toDouble();
        info.lastTimeS = query->value(4).toDouble();
        result.push_back(info);
    }
    return result;
}

Result<std::vector<RecordingGap>> RecordingRepository::gaps(std::int64_t sessionId) {
    Result<QSqlQuery> query = m_context.connection.run(
        u"read the recording's gaps"_s,
        u"SELECT node_id, from_s, to_s FROM recording_gaps WHERE session_id = ? "
        u"ORDER BY node_id, from_s"_s,
        {sqlInteger(sessionId)});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<RecordingGap> result;
    while (query->next()) {
        result.push_back({static_cast<motion::NodeId>(query->value(0).toInt()),
                          query->value(1).toDouble(), query->value(2).toDouble()});
    }
    return result;
}

Result<std::vector<HeadingAnchorRecord>>
RecordingRepository::headingAnchors(std::int64_t sessionId) {
    Result<QSqlQuery> query = m_context.connection.run(
        u"read the session's heading anchors"_s,
        u"SELECT node_id, time_s, qw, qx, qy, qz FROM session_heading_anchors "
        u"WHERE session_id = ? ORDER BY time_s, node_id"_s,
        {sqlInteger(sessionId)});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<HeadingAnchorRecord> result;
    while (query->next()) {
        HeadingAnchorRecord anchor;
        anchor.nodeId = static_cast<motion::NodeId>(query->value(0).toInt());
        anchor.timeS = query->value(1).toDouble();
        for (int i = 0; i < 4; ++i)
            anchor.qWorldFromSensor[static_cast<std::size_t>(i)] = query->value(2 + i).toDouble();
        result.push_back(anchor);
    }
    return result;
}

Result<AngleSeries> RecordingRepository::angleSeries(std::int64_t sessionId,
                                                     const QString& channel) {
    Result<std::int64_t> patientId = m_context.patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    Result<AngleSeries> series = readAngleSeries(m_context.connection, sessionId, channel);
    if (!series)
        return series;
    if (Result<void> r = m_context.audit(u"view"_s, *patientId,
                                         u"angle %1 of session %2"_s.arg(channel).arg(sessionId));
        !r)
        return tl::unexpected(r.error());
    return series;
}

Result<AngleSeries> RecordingRepository::angleSeriesInWindow(std::int64_t sessionId,
                                                             const QString& channel, double fromS,
                                                             double toS) {
    Result<AngleSeries> whole = angleSeries(sessionId, channel);
    if (!whole)
        return whole;
    AngleSeries part;
    part.channel = channel;
    for (std::size_t k = 0; k < whole->timeS.size() && k < whole->valuesRad.size(); ++k) {
        if (whole->timeS[k] >= fromS && whole->timeS[k] <= toS) {
            part.timeS.push_back(whole->timeS[k] - fromS);
            part.valuesRad.push_back(whole->valuesRad[k]);
        }
    }
    return part;
}

Result<std::vector<Marker>> RecordingRepository::markers(std::int64_t sessionId) {
    Result<std::int64_t> patientId = m_context.patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    Result<QSqlQuery> query = m_context.connection.run(
        u"read the markers"_s,
        u"SELECT time_s, label FROM markers WHERE session_id = ? ORDER BY time_s, id"_s,
        {sqlInteger(sessionId)});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<Marker> result;
    while (query->next())
        result.push_back({query->value(0).toDouble(), query->value(1).toString()});
    query->finish();
    if (Result<void> r =
            m_context.audit(u"view"_s, *patientId, u"markers of session %1"_s.arg(sessionId));
        !r)
        return tl::unexpected(r.error());
    return result;
}

} // namespace rehab::storage
