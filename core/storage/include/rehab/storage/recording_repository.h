// What was recorded in a session, read back: the raw samples per node, the recording's extent and
// gaps, the joint angle series (whole or a window), the markers and the six-axis heading anchors.
// Reached through Database::recordings(); written by RecordingWriter.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/storage/records.h"

#include <QString>
#include <cstdint>
#include <vector>

namespace rehab::storage {

namespace detail {
struct StoreContext;
}

/// Reads of samples, angles and markers are audited as views of the session's patient.
class RecordingRepository {
public:
    explicit RecordingRepository(detail::StoreContext& context)
        : m_context(context) {}
    RecordingRepository(const RecordingRepository&) = delete;
    RecordingRepository& operator=(const RecordingRepository&) = delete;

    /// The raw samples of one node in time order (times to the microsecond, values as float32).
    Result<std::vector<motion::NodeSample>> rawSamples(std::int64_t sessionId,
                                                       motion::NodeId nodeId);
    /// Per node: chunks, samples and the first and last sample time.
    Result<std::vector<NodeRecordingInfo>> info(std::int64_t sessionId);
    Result<std::vector<RecordingGap>> gaps(std::int64_t sessionId);
    Result<AngleSeries> angleSeries(std::int64_t sessionId, const QString& channel);
    /// The part of `channel` from fromS to toS of the session clock (a protocol step's window),
    /// times from fromS: what a step's curve shows.
    Result<AngleSeries> angleSeriesInWindow(std::int64_t sessionId, const QString& channel,
                                            double fromS, double toS);
    Result<std::vector<Marker>> markers(std::int64_t sessionId);
    /// The six-axis heading anchors stored with a session recorded live, in time order (schema 5;
    /// empty for a nine-axis or imported session).
    Result<std::vector<HeadingAnchorRecord>> headingAnchors(std::int64_t sessionId);

private:
    detail::StoreContext& m_context;
};

} // namespace rehab::storage
