// Reads a stored session back into a replayable recording.
#include "rehab/session/stored_replay.h"

#include "rehab/motion/input_limits.h"

#include <QCoreApplication>
#include <algorithm>
#include <limits>
#include <optional>
#include <string>

namespace rehab::session {

namespace {

// The texts are marked with QT_TRANSLATE_NOOP at each use so that lupdate finds them.
QString trStoredReplay(const char* text) {
    return QCoreApplication::translate("rehab::session::StoredReplay", text);
}

/// The checks of a raw CSV import (input_limits.h) once more on what the database returns: a
/// session stored by an older version, or a database edited by hand, must not size the replay's
/// buffers or reach the pipeline either. Empty when plausible.
std::optional<Error> implausibleStoredSamples(motion::NodeId nodeId,
                                              const std::vector<motion::NodeSample>& samples) {
    double lastTimeS = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const motion::ImuSample& sample = samples[i].sample;
        const auto where = [&](const Error& problem) {
            return makeError(
                ErrorCode::InvalidInput,
                REHAB_TR_NOOP("rehab::session::StoredReplay", "stored sample %1 of node %2: %3"),
                i + 1, nodeId, problem);
        };
        if (auto bad = motion::limits::checkSampleValues(sample)) {
            return where(*bad);
        }
        if (!(sample.timeS > lastTimeS)) {
            return where(makeError(ErrorCode::InvalidInput,
                                   REHAB_TR_NOOP("rehab::session::StoredReplay",
                                                 "its time is not after the sample before it.")));
        }
        if (sample.timeS - samples.front().sample.timeS > motion::limits::kMaxDurationS) {
            return where(makeError(ErrorCode::InvalidInput,
                                   REHAB_TR_NOOP("rehab::session::StoredReplay",
                                                 "it lies more than 24 hours after the node's "
                                                 "first sample.")));
        }
        lastTimeS = sample.timeS;
    }
    return std::nullopt;
}

} // namespace

Result<acquisition::ReplayRecording> replayRecordingOfSession(storage::Database& database,
                                                              std::int64_t sessionId) {
    auto session = database.sessions().get(sessionId);
    if (!session) {
        return fail(session.error().code,
                    REHAB_TR_NOOP("rehab::session::StoredReplay", "Cannot replay session %1: %2"),
                    sessionId, session.error());
    }
    const auto cannotReplay = [sessionId](const Error& why) {
        return fail(why.code,
                    REHAB_TR_NOOP("rehab::session::StoredReplay", "Cannot replay session %1: %2"),
                    sessionId, why);
    };
    // 0 is what sessions stored before the rate was kept say; anything else must be plausible.
    if (session->sampleRateHz != 0.0) {
        if (auto bad = motion::limits::checkSampleRate(session->sampleRateHz)) {
            return cannotReplay(
                makeError(ErrorCode::InvalidInput,
                          REHAB_TR_NOOP("rehab::session::StoredReplay", "the session's %1"), *bad));
        }
    }
    if (session->nodes.size() > motion::limits::kMaxNodes) {
        return cannotReplay(makeError(ErrorCode::InvalidInput,
                                      REHAB_TR_NOOP("rehab::session::StoredReplay",
                                                    "the session has %1 nodes, more than the %2 "
                                                    "of a suit."),
                                      session->nodes.size(), motion::limits::kMaxNodes));
    }
    acquisition::ReplayRecording recording;
    recording.sampleRateHz = session->sampleRateHz > 0.0 ? session->sampleRateHz : 100.0;
    recording.simulated = session->simulated;
    recording.name =
        trStoredReplay(QT_TRANSLATE_NOOP("rehab::session::StoredReplay", "session %1 of %2"))
            .arg(sessionId)
            .arg(session->startedAtUtc.toLocalTime().toString(Qt::ISODate));
    for (const storage::SessionNode& node : session->nodes) {
        const auto segment = motion::segmentFromName(node.segment.toStdString());
        if (!segment) {
            return fail(ErrorCode::Unsupported,
                        REHAB_TR_NOOP("rehab::session::StoredReplay",
                                      "Cannot replay session %1: node %2 sits on '%3', a segment "
                                      "this program does not know."),
                        sessionId, node.nodeId, node.segment);
        }
        auto samples = database.recordings().rawSamples(sessionId, node.nodeId);
        if (!samples) {
            return cannotReplay(samples.error());
        }
        if (auto bad = implausibleStoredSamples(node.nodeId, *samples)) {
            return cannotReplay(*bad);
        }
        recording.nodes.push_back({node.nodeId, *segment, node.nodeKey});
        recording.samples.insert(recording.samples.end(), samples->begin(), samples->end());
    }
    if (recording.samples.empty()) {
        return fail(ErrorCode::NotFound,
                    REHAB_TR_NOOP("rehab::session::StoredReplay",
                                  "Session %1 holds no raw samples to replay (it was recorded "
                                  "before recordings kept them, or nothing was committed)."),
                    sessionId);
    }
    // Each node's samples are in time order; interleave them as a live source delivers them.
    std::stable_sort(recording.samples.begin(), recording.samples.end(),
                     [](const motion::NodeSample& a, const motion::NodeSample& b) {
                         return a.sample.timeS < b.sample.timeS;
                     });
    return recording;
}

} // namespace rehab::session
