// Reads a stored session back into a replayable recording.
#include "rehab/session/stored_replay.h"

#include <QCoreApplication>
#include <algorithm>

namespace rehab::session {

namespace {

// The texts are marked with QT_TRANSLATE_NOOP at each use so that lupdate finds them.
QString translated(const char* text) {
    return QCoreApplication::translate("rehab::session::StoredReplay", text);
}

} // namespace

Result<acquisition::ReplayRecording> replayRecordingOfSession(storage::Database& database,
                                                              std::int64_t sessionId) {
    auto session = database.session(sessionId);
    if (!session) {
        return fail(translated(QT_TRANSLATE_NOOP("rehab::session::StoredReplay",
                                                 "Cannot replay session %1: %2"))
                        .arg(sessionId)
                        .arg(QString::fromStdString(session.error().message))
                        .toStdString());
    }
    acquisition::ReplayRecording recording;
    recording.sampleRateHz = session->sampleRateHz > 0.0 ? session->sampleRateHz : 100.0;
    recording.simulated = session->simulated;
    recording.name =
        translated(QT_TRANSLATE_NOOP("rehab::session::StoredReplay", "session %1 of %2"))
            .arg(sessionId)
            .arg(session->startedAtUtc.toLocalTime().toString(Qt::ISODate));
    for (const storage::SessionNode& node : session->nodes) {
        const auto segment = motion::segmentFromName(node.segment.toStdString());
        if (!segment) {
            return fail(
                translated(QT_TRANSLATE_NOOP(
                               "rehab::session::StoredReplay",
                               "Cannot replay session %1: node %2 sits on '%3', a segment this "
                               "program does not know."))
                    .arg(sessionId)
                    .arg(node.nodeId)
                    .arg(node.segment)
                    .toStdString());
        }
        auto samples = database.rawSamples(sessionId, node.nodeId);
        if (!samples) {
            return fail(translated(QT_TRANSLATE_NOOP("rehab::session::StoredReplay",
                                                     "Cannot replay session %1: %2"))
                            .arg(sessionId)
                            .arg(QString::fromStdString(samples.error().message))
                            .toStdString());
        }
        recording.nodes.push_back({node.nodeId, *segment, node.nodeKey});
        recording.samples.insert(recording.samples.end(), samples->begin(), samples->end());
    }
    if (recording.samples.empty()) {
        return fail(
            translated(QT_TRANSLATE_NOOP(
                           "rehab::session::StoredReplay",
                           "Session %1 holds no raw samples to replay (it was recorded before "
                           "recordings kept them, or nothing was committed)."))
                .arg(sessionId)
                .toStdString());
    }
    // Each node's samples are in time order; interleave them as a live source delivers them.
    std::stable_sort(recording.samples.begin(), recording.samples.end(),
                     [](const motion::NodeSample& a, const motion::NodeSample& b) {
                         return a.sample.timeS < b.sample.timeS;
                     });
    return recording;
}

} // namespace rehab::session
