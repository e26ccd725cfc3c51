// Offline playback: the recording's samples through the estimator's offline mode, frame by frame.
#include "rehab/session/session_playback.h"

#include "rehab/acquisition/timeline.h"
#include "rehab/session/pipeline.h"
#include "rehab/session/session_export.h"
#include "rehab/session/stored_replay.h"
#include "rehab/storage/database.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <utility>

namespace rehab::session {

namespace {

constexpr double kDefaultHeightM = 1.75;

} // namespace

double SessionTimeline::startS() const {
    return frames.empty() ? 0.0 : frames.front().timeS;
}

double SessionTimeline::endS() const {
    return frames.empty() ? 0.0 : frames.back().timeS;
}

std::optional<std::size_t> SessionTimeline::frameIndexAt(double timeS) const {
    if (frames.empty()) {
        return std::nullopt;
    }
    const auto after =
        std::upper_bound(frames.begin(), frames.end(), timeS,
                         [](double t, const BodyFrame& frame) { return t < frame.timeS; });
    if (after == frames.begin()) {
        return 0;
    }
    return static_cast<std::size_t>(after - frames.begin()) - 1;
}

const BodyFrame* SessionTimeline::frameAt(double timeS) const {
    const auto i = frameIndexAt(timeS);
    return i ? &frames[*i] : nullptr;
}

Result<SessionTimeline> playRecording(const acquisition::ReplayRecording& recording,
                                      const PlaybackOptions& options) {
    const double heightM = options.subjectHeightM > 0.0 ? options.subjectHeightM : kDefaultHeightM;
    if (recording.nodes.empty() || recording.samples.empty()) {
        return fail(
            ErrorCode::InvalidInput,
            REHAB_TR_NOOP(
                "rehab::session::SessionPlayback",
                "The recording holds no sensor nodes or no samples; there is nothing to play."));
    }
    motion::EstimatorInput input;
    input.nodes = estimatorNodesOf(recording.nodes, options.pipeline);
    input.sampleRateHz = recording.sampleRateHz;
    input.subjectHeightM = heightM;
    input.settings = estimatorSettingsOf(options.pipeline);
    input.samples = recording.samples;
    input.neutralPoseS = options.neutralPoseS;
    input.headingAnchors = options.headingAnchors;
    if (!(recording.sampleRateHz > 0.0) || !std::isfinite(recording.sampleRateHz) ||
        !motion::BodyModel::fromHeight(heightM)) {
        return fail(
            ErrorCode::InvalidInput,
            REHAB_TR_NOOP("rehab::session::SessionPlayback",
                          "The recording cannot be played for a subject of %1 m at %2 Hz: the "
                          "height must lie between 0.5 and 2.5 m and the rate must be positive."),
            QString::number(heightM, 'f', 2), QString::number(recording.sampleRateHz));
    }
    motion::OfflineParams offline = options.offline;
    bool cancelled = false;
    offline.progress = [&](double share) {
        if (options.progress && !options.progress(share)) {
            cancelled = true;
            return false;
        }
        return true;
    };
    auto estimate = motion::estimateRecording(input, offline);
    if (!estimate) {
        if (cancelled) {
            return fail(ErrorCode::Cancelled,
                        REHAB_TR_NOOP("rehab::session::SessionPlayback",
                                      "Playing the recording was cancelled."));
        }
        return fail(ErrorCode::InvalidInput,
                    REHAB_TR_NOOP("rehab::session::SessionPlayback",
                                  "No sample of the recording belongs to one of its nodes; there "
                                  "is nothing to play."));
    }

    SessionTimeline timeline;
    timeline.simulated = recording.simulated;
    timeline.name = recording.name;
    timeline.sampleRateHz = recording.sampleRateHz;
    timeline.subjectHeightM = heightM;
    timeline.nodes = recording.nodes;
    timeline.droppedSampleCount = estimate->droppedSampleCount;
    timeline.frames = std::move(estimate->frames);
    return timeline;
}

Result<StoredSessionInput> readStoredSession(storage::Database& database, std::int64_t sessionId,
                                             PlaybackOptions options) {
    auto recording = replayRecordingOfSession(database, sessionId);
    if (!recording) {
        return tl::unexpected(recording.error());
    }
    auto session = database.sessions().get(sessionId);
    if (!session) {
        return tl::unexpected(session.error());
    }
    if (!(options.subjectHeightM > 0.0)) {
        options.subjectHeightM = kDefaultHeightM;
        if (auto patient = database.patients().get(session->patientId);
            patient && patient->heightM > 0.0) {
            options.subjectHeightM = patient->heightM;
        }
    }
    // The calibrations the session was recorded with, unless the caller chose others.
    for (const storage::SessionNode& node : session->nodes) {
        const bool given = std::any_of(
            options.pipeline.calibrations.begin(), options.pipeline.calibrations.end(),
            [&](const NodeCalibrationEntry& entry) { return entry.nodeId == node.nodeId; });
        if (given || !node.calibrationId) {
            continue;
        }
        if (auto stored = database.calibrations().get(*node.calibrationId)) {
            options.pipeline.calibrations.push_back({node.nodeId, stored->calibration});
        }
    }
    // And the posture calibration (q_SegmentFromSensor, stored scalar first) each node had.
    for (const storage::SessionNode& node : session->nodes) {
        const bool given = std::any_of(
            options.pipeline.mountings.begin(), options.pipeline.mountings.end(),
            [&](const NodeMountingEntry& entry) { return entry.nodeId == node.nodeId; });
        if (given || !node.qSegmentFromSensor) {
            continue;
        }
        const auto& q = *node.qSegmentFromSensor;
        options.pipeline.mountings.push_back(
            {node.nodeId, Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized()});
    }

    // Six-axis: the headings each node had live (a live session's anchors; none for an import).
    if (options.headingAnchors.empty()) {
        if (auto anchors = database.recordings().headingAnchors(sessionId)) {
            for (const storage::HeadingAnchorRecord& a : *anchors) {
                const auto& q = a.qWorldFromSensor;
                options.headingAnchors.push_back(
                    {a.nodeId, a.timeS, Eigen::Quaterniond(q[0], q[1], q[2], q[3])});
            }
        } else {
            return tl::unexpected(anchors.error());
        }
    }

    StoredSessionInput input;
    input.sessionId = sessionId;
    input.recording = std::move(*recording);
    input.options = std::move(options);
    if (auto markers = database.recordings().markers(sessionId)) {
        input.markers = std::move(*markers);
        std::stable_sort(
            input.markers.begin(), input.markers.end(),
            [](const storage::Marker& a, const storage::Marker& b) { return a.timeS < b.timeS; });
    }
    if (auto gaps = database.recordings().gaps(sessionId)) {
        input.gaps = std::move(*gaps);
    }
    Result<std::vector<storage::ProtocolStep>> protocol = database.sessions().protocol(sessionId);
    if (!protocol) {
        return tl::unexpected(protocol.error());
    }
    input.protocol = std::move(*protocol);
    // The first sample after a gap longer than the acquisition timeline fills was flagged afterGap
    // when it came live (the filter then starts again); the store keeps the gap, not the flag.
    const double kTimelineMaxFillS = acquisition::TimelineConfig{}.maxFillGapS;
    constexpr double kSameTimeS = 1e-6; // the store's time step
    std::vector<motion::NodeSample>& samples = input.recording.samples;
    for (const storage::RecordingGap& gap : input.gaps) {
        if (gap.toS - gap.fromS <= kTimelineMaxFillS) {
            continue;
        }
        auto it = std::lower_bound(
            samples.begin(), samples.end(), gap.toS - kSameTimeS,
            [](const motion::NodeSample& s, double t) { return s.sample.timeS < t; });
        for (; it != samples.end() && it->sample.timeS <= gap.toS + kSameTimeS; ++it) {
            if (it->nodeId == gap.nodeId) {
                it->afterGap = true;
                break;
            }
        }
    }
    return input;
}

Result<SessionTimeline> playStoredSession(const StoredSessionInput& input) {
    PlaybackOptions options = input.options;
    if (!options.neutralPoseS && !options.pipeline.useMagnetometer) {
        for (const storage::Marker& marker : input.markers) {
            // "# phase <t0> <t1> npose", as the import stores a header's phase line.
            std::istringstream fields(marker.label.toStdString());
            std::string hash;
            std::string word;
            double t0S = 0.0;
            double t1S = 0.0;
            std::string kind;
            if (fields >> hash >> word >> t0S >> t1S >> kind && hash == "#" && word == "phase" &&
                kind == "npose") {
                options.neutralPoseS = t1S;
                break;
            }
        }
    }
    auto timeline = playRecording(input.recording, options);
    if (!timeline) {
        return timeline;
    }
    timeline->sessionId = input.sessionId;
    // The header lines an import stored as markers are the file's, not moments anyone marked.
    for (const storage::Marker& marker : input.markers) {
        if (!isHeaderLineMarker(marker.label)) {
            timeline->markers.push_back(marker);
        }
    }
    timeline->gaps = input.gaps;
    timeline->protocol = input.protocol;
    return timeline;
}

Result<SessionTimeline> playStoredSession(storage::Database& database, std::int64_t sessionId,
                                          PlaybackOptions options) {
    auto input = readStoredSession(database, sessionId, std::move(options));
    if (!input) {
        return tl::unexpected(input.error());
    }
    return playStoredSession(*input);
}

Result<StoredSessionInput> readStoredSession(const JobConnection& connection,
                                             std::int64_t sessionId, PlaybackOptions options) {
    auto database = openJobConnection(connection);
    if (!database) {
        return tl::unexpected(database.error());
    }
    return readStoredSession(**database, sessionId, std::move(options));
}

} // namespace rehab::session
