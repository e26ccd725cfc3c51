// Offline playback: the recording's samples through the live Pipeline, frame by frame.
#include "rehab/session/session_playback.h"

#include "rehab/session/pipeline_output.h"
#include "rehab/session/stored_replay.h"
#include "rehab/storage/database.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <memory>

namespace rehab::session {

namespace {

constexpr double kDefaultHeightM = 1.75;
// How many samples between two progress reports: often enough for a progress bar, rarely enough
// to cost nothing.
constexpr std::size_t kProgressEverySamples = 4096;

// The texts are marked with QT_TRANSLATE_NOOP at each use so that lupdate finds them.
QString translated(const char* text) {
    return QCoreApplication::translate("rehab::session::SessionPlayback", text);
}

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
                         [](double t, const PlaybackFrame& frame) { return t < frame.timeS; });
    if (after == frames.begin()) {
        return 0;
    }
    return static_cast<std::size_t>(after - frames.begin()) - 1;
}

const PlaybackFrame* SessionTimeline::frameAt(double timeS) const {
    const auto i = frameIndexAt(timeS);
    return i ? &frames[*i] : nullptr;
}

Result<SessionTimeline> playRecording(const acquisition::ReplayRecording& recording,
                                      const PlaybackOptions& options) {
    const double heightM = options.subjectHeightM > 0.0 ? options.subjectHeightM : kDefaultHeightM;
    if (recording.nodes.empty() || recording.samples.empty()) {
        return fail(translated(QT_TRANSLATE_NOOP("rehab::session::SessionPlayback",
                                                 "The recording holds no sensor nodes or no "
                                                 "samples; there is nothing to play."))
                        .toStdString());
    }
    // The pipeline's ring buffer is not read here (frames come from the one-slot mailbox after each
    // sample), so it needs no capacity to speak of.
    auto output = std::make_shared<PipelineOutput>(1);
    Pipeline pipeline(output);
    if (!pipeline.configure(recording.nodes, recording.sampleRateHz, heightM, options.pipeline)) {
        return fail(
            translated(QT_TRANSLATE_NOOP("rehab::session::SessionPlayback",
                                         "The recording cannot be played for a subject of %1 m at "
                                         "%2 Hz: the height must lie between 0.5 and 2.5 m and the "
                                         "rate must be positive."))
                .arg(heightM, 0, 'f', 2)
                .arg(recording.sampleRateHz)
                .toStdString());
    }

    SessionTimeline timeline;
    timeline.simulated = recording.simulated;
    timeline.name = recording.name;
    timeline.sampleRateHz = recording.sampleRateHz;
    timeline.subjectHeightM = heightM;
    timeline.nodes = recording.nodes;
    // About one frame per sample period: the sample count over the node count is a close upper
    // bound.
    timeline.frames.reserve(recording.samples.size() / recording.nodes.size() + 1);

    // One sample per batch: the pipeline publishes at most one frame per sample it takes in (a
    // sample closes the open frame, or completes its own), so reading the mailbox after every
    // sample sees every frame. The pipeline's framing does not depend on how samples are batched.
    acquisition::SampleBatch batch(1);
    std::uint64_t lastSequence = 0;
    const auto collect = [&] {
        auto frame = output->latestFrame();
        if (frame && frame->sequence != lastSequence) {
            lastSequence = frame->sequence;
            timeline.frames.push_back(
                PlaybackFrame{frame->timeS, frame->pose, frame->points, frame->anglesRad});
        }
    };
    const std::size_t total = recording.samples.size();
    for (std::size_t i = 0; i < total; ++i) {
        batch[0] = recording.samples[i];
        pipeline.processBatch(batch);
        collect();
        if (options.progress && i % kProgressEverySamples == 0 &&
            !options.progress(static_cast<double>(i) / static_cast<double>(total))) {
            return fail(translated(QT_TRANSLATE_NOOP("rehab::session::SessionPlayback",
                                                     "Playing the recording was cancelled."))
                            .toStdString());
        }
    }
    if (options.progress) {
        options.progress(1.0);
    }
    timeline.droppedSampleCount = pipeline.droppedSampleCount();
    if (timeline.frames.empty()) {
        return fail(translated(QT_TRANSLATE_NOOP("rehab::session::SessionPlayback",
                                                 "No sample of the recording belongs to one of "
                                                 "its nodes; there is nothing to play."))
                        .toStdString());
    }
    return timeline;
}

Result<StoredSessionInput> readStoredSession(storage::Database& database, std::int64_t sessionId,
                                             PlaybackOptions options) {
    auto recording = replayRecordingOfSession(database, sessionId);
    if (!recording) {
        return tl::unexpected(recording.error());
    }
    auto session = database.session(sessionId);
    if (!session) {
        return tl::unexpected(session.error());
    }
    if (!(options.subjectHeightM > 0.0)) {
        options.subjectHeightM = kDefaultHeightM;
        if (auto patient = database.patient(session->patientId);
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
        if (auto stored = database.nodeCalibration(*node.calibrationId)) {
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

    StoredSessionInput input;
    input.sessionId = sessionId;
    input.recording = std::move(*recording);
    input.options = std::move(options);
    if (auto markers = database.markers(sessionId)) {
        input.markers = std::move(*markers);
        std::stable_sort(
            input.markers.begin(), input.markers.end(),
            [](const storage::Marker& a, const storage::Marker& b) { return a.timeS < b.timeS; });
    }
    if (auto gaps = database.recordingGaps(sessionId)) {
        input.gaps = std::move(*gaps);
    }
    return input;
}

Result<SessionTimeline> playStoredSession(const StoredSessionInput& input) {
    auto timeline = playRecording(input.recording, input.options);
    if (!timeline) {
        return timeline;
    }
    timeline->sessionId = input.sessionId;
    timeline->markers = input.markers;
    timeline->gaps = input.gaps;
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

} // namespace rehab::session
