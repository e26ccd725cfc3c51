// The session controller: threads, start/stop, and recordings.
#include "rehab/session/session_controller.h"

#include "rehab/session/pipeline.h"
#include "rehab/session/sample_queue.h"
#include "rehab/session/stored_result.h"

#include <QDateTime>
#include <algorithm>
#include <climits>
#include <limits>
#include <string>

namespace rehab::session {

SessionController::SessionController(std::unique_ptr<acquisition::SensorSource> source,
                                     double subjectHeightM, QObject* parent)
    : QObject(parent)
    , m_source(std::move(source))
    , m_output(std::make_shared<PipelineOutput>()) {
    m_pipelineThread.setObjectName(QStringLiteral("pipeline"));
    m_pipeline = new Pipeline(m_output);
    m_pipeline->moveToThread(&m_pipelineThread);
    connect(&m_pipelineThread, &QThread::finished, m_pipeline, &QObject::deleteLater);
    connect(m_pipeline, &Pipeline::queueOverflowed, this, &SessionController::onQueueOverflowed,
            Qt::QueuedConnection);
    // The queue is sized for the session now; the source (on its thread) copies every batch
    // into it, and the pipeline thread takes them from there, neither waiting for the UI.
    m_queue = std::make_shared<SampleQueue>(
        SampleQueue::capacityFor(m_source->nodes().size(), m_source->sampleRateHz()));
    connect(
        m_source.get(), &acquisition::SensorSource::samplesReady, this,
        [queue = m_queue](const acquisition::SampleBatch& batch) { queue->push(batch); },
        Qt::DirectConnection);
    connect(m_source.get(), &acquisition::SensorSource::errorOccurred, this,
            &SessionController::errorOccurred);
    // Direct, on the source's thread: the watch only reads ids under a short lock, and says so
    // once per stranger (issue 18, item 6). The pipeline and the writer refuse them themselves.
    connect(
        m_source.get(), &acquisition::SensorSource::samplesReady, this,
        [this, watch = m_nodeWatch](const acquisition::SampleBatch& batch) {
            std::vector<std::pair<motion::NodeId, bool>> firstSeen;
            {
                const std::lock_guard lock(watch->mutex);
                for (const motion::NodeSample& sample : batch) {
                    if (watch->tally.isAllowed(sample.nodeId) || !watch->tally.note(sample.nodeId))
                        continue;
                    firstSeen.emplace_back(sample.nodeId, watch->tally.untrackedSampleCount() > 0);
                }
            }
            for (const auto& [id, more] : firstSeen)
                Q_EMIT unknownNodeIgnored(id, more);
        },
        Qt::DirectConnection);
    m_pipelineThread.start();
    QMetaObject::invokeMethod(
        m_pipeline, [pipeline = m_pipeline, queue = m_queue] { pipeline->attachQueue(queue); },
        Qt::BlockingQueuedConnection);
    if (!configurePipeline(subjectHeightM)) {
        configurePipeline(m_subjectHeightM);
    }
    m_acquisition.adopt(*m_source);
}

SessionController::~SessionController() {
    // A program that ends while recording (a quit nobody was asked about) still stores the
    // session complete, with its summary, rather than leaving it for recovery.
    if (m_recording) {
        stopRecording();
    }
    // Stopped and deleted on its own thread, where its Bluetooth objects and timers live.
    m_acquisition.run([this] {
        m_source->stop();
        m_source.reset();
    });
    m_pipelineThread.quit();
    m_pipelineThread.wait();
}

QString SessionController::nodeKeyOf(const acquisition::SensorSource& source,
                                     motion::NodeId nodeId) {
    for (const auto& node : source.nodes()) {
        if (node.nodeId != nodeId) {
            continue;
        }
        if (source.isSimulated()) {
            return QStringLiteral("sim-%1").arg(nodeId);
        }
        return node.label.isEmpty() ? QStringLiteral("node-%1").arg(nodeId) : node.label;
    }
    return {};
}

namespace {

/// The ranges of two stretches of one recording as one: extremes over both, counts added.
std::vector<motion::AngleSummary>
mergedRanges(const std::vector<motion::AngleSummary>& before,
             const std::array<motion::AngleSummary, motion::kAngleChannelCount>& after) {
    std::vector<motion::AngleSummary> merged(after.begin(), after.end());
    for (std::size_t i = 0; i < before.size() && i < merged.size(); ++i) {
        const motion::AngleSummary& a = before[i];
        motion::AngleSummary& m = merged[i];
        if (a.sampleCount == 0) {
            continue;
        }
        if (m.sampleCount == 0) {
            m = a;
            continue;
        }
        m.minRad = std::min(m.minRad, a.minRad);
        m.maxRad = std::max(m.maxRad, a.maxRad);
        m.sampleCount += a.sampleCount;
        m.outOfRangeCount += a.outOfRangeCount;
    }
    return merged;
}

/// The calibration of `key` among `calibrations`, or an empty one carrying the key.
motion::SensorCalibration calibrationFor(const std::vector<motion::SensorCalibration>& calibrations,
                                         const QString& key) {
    const std::string keyUtf8 = key.toStdString();
    for (const auto& calibration : calibrations) {
        if (calibration.nodeKey == keyUtf8) {
            return calibration;
        }
    }
    motion::SensorCalibration empty;
    empty.nodeKey = keyUtf8;
    return empty;
}

} // namespace

bool SessionController::configurePipeline(double subjectHeightM) {
    return configurePipeline(subjectHeightM, m_filterKind, m_useMagnetometer);
}

bool SessionController::configurePipeline(double subjectHeightM, motion::FilterKind kind,
                                          bool useMagnetometer) {
    bool ok = false;
    const auto nodes = configuredNodes();
    const double rateHz = m_source->sampleRateHz();
    PipelineSettings settings;
    settings.filterKind = kind;
    settings.useMagnetometer = useMagnetometer;
    for (const auto& node : nodes) {
        settings.calibrations.push_back(
            {node.nodeId, calibrationFor(m_storedCalibrations, nodeKeyOf(*m_source, node.nodeId))});
        if (const auto q = nodeMounting(node.nodeId)) {
            settings.mountings.push_back({node.nodeId, *q});
        }
    }
    // Blocking: the caller may read the output right after, and the pipeline thread never waits on
    // this one, so this cannot deadlock.
    QMetaObject::invokeMethod(
        m_pipeline, [&] { ok = m_pipeline->configure(nodes, rateHz, subjectHeightM, settings); },
        Qt::BlockingQueuedConnection);
    if (ok) {
        m_subjectHeightM = subjectHeightM;
        m_filterKind = kind;
        m_useMagnetometer = useMagnetometer;
        std::vector<motion::NodeId> assigned;
        for (const auto& node : nodes) {
            if (node.assigned)
                assigned.push_back(node.nodeId);
        }
        // A setup with no node assigned would accept every id (UnknownNodeTally); it fuses
        // nothing, so it accepts none: 65535, which the protocol reserves, stands in.
        if (assigned.empty())
            assigned.push_back(std::numeric_limits<motion::NodeId>::max());
        const std::lock_guard lock(m_nodeWatch->mutex);
        m_nodeWatch->tally.setAllowed(assigned);
    }
    return ok;
}

bool SessionController::applyNodeSetup(const std::vector<NodeAssignment>& setup) {
    if (m_recording) {
        return false;
    }
    const auto previous = m_nodeSetup;
    m_nodeSetup = setup;
    if (!configurePipeline(m_subjectHeightM)) {
        m_nodeSetup = previous;
        return false;
    }
    Q_EMIT nodeSetupChanged();
    return true;
}

std::vector<NodeAssignment> SessionController::nodeSetup() const {
    if (m_nodeSetup) {
        return *m_nodeSetup;
    }
    std::vector<NodeAssignment> setup;
    for (const auto& node : m_source->nodes()) {
        if (node.assigned) {
            setup.push_back({node.nodeId, node.segment});
        }
    }
    return setup;
}

std::vector<acquisition::NodeDescriptor> SessionController::configuredNodes() const {
    const auto nodes = m_source->nodes();
    return m_nodeSetup ? applyAssignments(nodes, *m_nodeSetup) : nodes;
}

std::array<bool, motion::kAngleChannelCount> SessionController::measuredAngles() const {
    const auto setup = nodeSetup();
    const auto tracked = trackedSegments(setup);
    std::array<bool, motion::kAngleChannelCount> measured{};
    for (const auto& info : motion::angleChannelTable()) {
        measured[motion::index(info.channel)] = isAngleMeasured(info.channel, tracked);
    }
    return measured;
}

void SessionController::setNodeMountings(const std::vector<NodeMountingEntry>& mountings) {
    const qint64 nowMs = QDateTime::currentMSecsSinceEpoch();
    for (const auto& entry : mountings) {
        const QString key = nodeKeyOf(*m_source, entry.nodeId);
        if (key.isEmpty()) {
            continue;
        }
        const auto same = std::find_if(m_storedMountings.begin(), m_storedMountings.end(),
                                       [&](const StoredMounting& m) { return m.nodeKey == key; });
        if (same != m_storedMountings.end()) {
            same->qSegmentFromSensor = entry.qSegmentFromSensor;
            same->calibratedAtUnixMs = nowMs;
        } else {
            m_storedMountings.push_back({key, entry.qSegmentFromSensor, nowMs});
        }
    }
    Pipeline* pipeline = m_pipeline;
    QMetaObject::invokeMethod(
        pipeline,
        [pipeline, mountings] {
            for (const auto& entry : mountings) {
                pipeline->setNodeMounting(entry.nodeId, entry.qSegmentFromSensor);
            }
        },
        Qt::QueuedConnection);
    Q_EMIT nodeSetupChanged();
    Q_EMIT calibrationChanged();
}

std::optional<qint64> SessionController::mountingCalibratedAtUnixMs(const QString& nodeKey) const {
    for (const auto& m : m_storedMountings) {
        if (m.nodeKey == nodeKey) {
            return m.calibratedAtUnixMs;
        }
    }
    return std::nullopt;
}

void SessionController::captureNeutralPose() {
    Pipeline* pipeline = m_pipeline;
    QMetaObject::invokeMethod(
        pipeline, [pipeline] { pipeline->captureNeutralPose(); }, Qt::QueuedConnection);
}

std::optional<Eigen::Quaterniond> SessionController::nodeMounting(motion::NodeId nodeId) const {
    const QString key = nodeKeyOf(*m_source, nodeId);
    for (const auto& m : m_storedMountings) {
        if (!key.isEmpty() && m.nodeKey == key) {
            return m.qSegmentFromSensor;
        }
    }
    return std::nullopt;
}

std::vector<storage::SessionNode> SessionController::sessionNodes() const {
    std::vector<storage::SessionNode> out;
    for (const auto& node : configuredNodes()) {
        if (!node.assigned) {
            continue;
        }
        storage::SessionNode setup;
        setup.nodeId = node.nodeId;
        setup.nodeKey = nodeKeyOf(*m_source, node.nodeId);
        if (setup.nodeKey.isEmpty()) {
            setup.nodeKey = QStringLiteral("node-%1").arg(node.nodeId);
        }
        const std::string_view segment = motion::segmentName(node.segment);
        setup.segment = QString::fromUtf8(segment.data(), static_cast<qsizetype>(segment.size()));
        if (const auto q = nodeMounting(node.nodeId)) {
            setup.qSegmentFromSensor = std::array<double, 4>{q->w(), q->x(), q->y(), q->z()};
        }
        out.push_back(std::move(setup));
    }
    return out;
}

bool SessionController::identifyNode(motion::NodeId nodeId, int seconds) {
    bool sent = false;
    int blinkSeconds = seconds;
    m_acquisition.run([&] {
        // Direct, on this thread: the source says how long the node blinks.
        const QMetaObject::Connection said = connect(
            m_source.get(), &acquisition::SensorSource::nodeIdentifying, m_source.get(),
            [&](motion::NodeId, int s) { blinkSeconds = s; }, Qt::DirectConnection);
        sent = m_source->identifyNode(nodeId, seconds);
        disconnect(said);
    });
    if (sent) {
        Q_EMIT nodeIdentifying(nodeId, blinkSeconds);
    }
    return sent;
}

void SessionController::setNodeCalibrations(
    const std::vector<motion::SensorCalibration>& calibrations) {
    // Keep them (merged by key) so that a reconfiguration starts from them too.
    for (const auto& calibration : calibrations) {
        const auto same = std::find_if(
            m_storedCalibrations.begin(), m_storedCalibrations.end(),
            [&](const motion::SensorCalibration& c) { return c.nodeKey == calibration.nodeKey; });
        if (same != m_storedCalibrations.end()) {
            *same = calibration;
        } else {
            m_storedCalibrations.push_back(calibration);
        }
    }
    std::vector<NodeCalibrationEntry> matched;
    for (const auto& node : m_source->nodes()) {
        const std::string key = nodeKeyOf(*m_source, node.nodeId).toStdString();
        for (const auto& calibration : calibrations) {
            if (calibration.nodeKey == key) {
                matched.push_back({node.nodeId, calibration});
                break;
            }
        }
    }
    if (matched.empty()) {
        return;
    }
    Pipeline* pipeline = m_pipeline;
    QMetaObject::invokeMethod(
        pipeline,
        [pipeline, matched = std::move(matched)] {
            for (const auto& entry : matched) {
                pipeline->setNodeCalibration(entry.nodeId, entry.calibration);
            }
        },
        Qt::QueuedConnection);
}

void SessionController::setMagCalibration(motion::NodeId nodeId,
                                          const motion::MagCalibration& mag) {
    const std::string key = nodeKeyOf(*m_source, nodeId).toStdString();
    if (key.empty()) {
        return;
    }
    const auto same =
        std::find_if(m_storedCalibrations.begin(), m_storedCalibrations.end(),
                     [&](const motion::SensorCalibration& c) { return c.nodeKey == key; });
    if (same != m_storedCalibrations.end()) {
        same->mag = mag;
    } else {
        motion::SensorCalibration calibration;
        calibration.nodeKey = key;
        calibration.mag = mag;
        m_storedCalibrations.push_back(std::move(calibration));
    }
    Pipeline* pipeline = m_pipeline;
    QMetaObject::invokeMethod(
        pipeline, [pipeline, nodeId, mag] { pipeline->setMagCalibration(nodeId, mag); },
        Qt::QueuedConnection);
    Q_EMIT calibrationChanged();
}

std::vector<motion::SensorCalibration> SessionController::currentCalibrations() const {
    return m_pipeline->calibrationSnapshot();
}

bool SessionController::setOrientationFilter(motion::FilterKind kind, bool useMagnetometer) {
    if (m_recording) {
        return false;
    }
    return configurePipeline(m_subjectHeightM, kind, useMagnetometer);
}

void SessionController::start() {
    m_acquisition.run([this] { m_source->start(); });
}

void SessionController::stop() {
    // Blocking: no batch is emitted after this returns.
    m_acquisition.run([this] { m_source->stop(); });
}

std::uint64_t SessionController::droppedQueueSamples() const {
    return m_queue->overflowCount();
}

void SessionController::onQueueOverflowed(quint64 droppedTotal) {
    Q_EMIT errorOccurred(makeCountedError(
        ErrorCode::Busy,
        REHAB_TR_N_NOOP("rehab::session::SessionController",
                        "The computer could not keep up with the sensors: %n sample(s) were lost "
                        "before processing. Close other programs; the recording shows the gap."),
        static_cast<int>(std::min<quint64>(droppedTotal, INT_MAX))));
}

bool SessionController::isStreaming() const {
    return m_source->state() == acquisition::SourceState::Streaming;
}

bool SessionController::setSubjectHeight(double heightM) {
    if (m_recording) {
        return false;
    }
    return configurePipeline(heightM);
}

void SessionController::startRecording(std::unique_ptr<storage::RecordingWriter> writer) {
    if (m_recording) {
        return;
    }
    m_writer = std::move(writer);
    if (m_writer) {
        connect(m_writer.get(), &storage::RecordingWriter::errorOccurred, this,
                &SessionController::recordingFailed, Qt::QueuedConnection);
    }
    // Anchors left from an earlier recording are dropped; this one's first are taken now. The
    // pipeline thread feeds the writer from here on. Everything stored is on the session's clock:
    // the stream's time of the newest frame at Record is the session's zero (a source's clock
    // runs from when it started streaming).
    QMetaObject::invokeMethod(
        m_pipeline,
        [this, writer = m_writer.get()] {
            m_pipeline->drainQueue();
            m_pipeline->takeHeadingAnchors();
            m_pipeline->beginRecording();
            m_recordingOriginS = m_pipeline->latestFrameTimeS().value_or(0.0);
            m_pipeline->setWriter(writer, m_recordingOriginS, true);
        },
        Qt::BlockingQueuedConnection);
    m_recording = true;
    m_paused = false;
    m_pausedTotalMs = 0;
    m_rangesBeforePause.clear();
    m_recordingStartUtc = QDateTime::currentDateTimeUtc();
    m_recordingClock.start();
    Q_EMIT recordingChanged(true);
}

void SessionController::processStoredResult(std::int64_t sessionId,
                                            const storage::ConnectionSettings& database) {
    if (!m_resultWorker || m_resultWorkerDatabase != database.description()) {
        m_resultWorker = std::make_unique<StoredResultWorker>(database);
        m_resultWorkerDatabase = database.description();
        connect(m_resultWorker.get(), &StoredResultWorker::finished, this,
                &SessionController::storedResultFinished);
    }
    StoredResultOptions options;
    options.playback.subjectHeightM = m_subjectHeightM;
    options.playback.pipeline.filterKind = m_filterKind;
    options.playback.pipeline.useMagnetometer = m_useMagnetometer;
    m_resultWorker->process(sessionId, options);
}

RecordingSummary SessionController::stopRecording() {
    RecordingSummary summary;
    if (!m_recording) {
        return summary;
    }
    motion::RangeAccumulator range;
    std::vector<motion::HeadingAnchor> anchors;
    QMetaObject::invokeMethod(
        m_pipeline,
        [&] {
            // Stopped while paused: the pause already took this stretch's closing anchors, and
            // the session ends where the pause began.
            if (m_pipeline->isRecording()) {
                // Every sample the source emitted before Stop is in the queue: it is stored.
                m_pipeline->drainQueue();
                range = m_pipeline->endRecording();
            }
            anchors = m_pipeline->takeHeadingAnchors();
            m_pipeline->setWriter(nullptr, 0.0);
        },
        Qt::BlockingQueuedConnection);
    summary.startedAtUtc = m_recordingStartUtc;
    summary.durationS = recordingElapsedS();
    // Stopped while paused: the pipeline's accumulator still holds the stretch before the pause,
    // already merged into m_rangesBeforePause.
    summary.ranges =
        m_paused ? m_rangesBeforePause : mergedRanges(m_rangesBeforePause, range.summaries());
    if (m_writer) {
        // Six-axis: the live headings, so that processing the session again keeps them
        // (motion::HeadingAnchor), on the session's clock like everything stored.
        std::vector<storage::HeadingAnchorRecord> records;
        records.reserve(anchors.size());
        for (const motion::HeadingAnchor& anchor : anchors) {
            const Eigen::Quaterniond& q = anchor.qWorldFromSensor;
            records.push_back(
                {anchor.nodeId, anchor.timeS - m_recordingOriginS, {q.w(), q.x(), q.y(), q.z()}});
        }
        m_writer->setHeadingAnchors(std::move(records));
        if (auto finished = m_writer->finish(summary.durationS, summary.ranges); finished) {
            summary.storedSessionId = m_writer->sessionId();
            processStoredResult(summary.storedSessionId, m_writer->connectionSettings());
            summary.storedResultPending = true;
        } else {
            summary.storageError = finished.error();
        }
        m_writer.reset();
    }
    m_recording = false;
    if (m_paused) {
        m_paused = false;
        Q_EMIT pausedChanged(false);
    }
    Q_EMIT recordingChanged(false);
    return summary;
}

bool SessionController::pauseRecording() {
    if (!m_recording || m_paused) {
        return false;
    }
    motion::RangeAccumulator range;
    QMetaObject::invokeMethod(
        m_pipeline,
        [&] {
            // What the source emitted before the pause is still part of the session.
            m_pipeline->drainQueue();
            range = m_pipeline->endRecording();
            m_pipeline->setWriter(nullptr, 0.0);
        },
        Qt::BlockingQueuedConnection);
    m_rangesBeforePause = mergedRanges(m_rangesBeforePause, range.summaries());
    if (m_writer) {
        if (const auto t = recordingTimeS()) {
            m_writer->addMarker(*t, QString::fromLatin1(kPauseMarkerLabel));
        }
    }
    m_paused = true;
    m_pauseClock.start();
    Q_EMIT pausedChanged(true);
    return true;
}

bool SessionController::resumeRecording() {
    if (!m_recording || !m_paused) {
        return false;
    }
    QMetaObject::invokeMethod(
        m_pipeline,
        [this, writer = m_writer.get()] {
            // The samples and frames of the pause are skipped: processed, not stored.
            m_pipeline->drainQueue();
            m_pipeline->beginRecording();
            m_pipeline->setWriter(writer, m_recordingOriginS);
        },
        Qt::BlockingQueuedConnection);
    if (m_writer) {
        if (const auto t = recordingTimeS()) {
            m_writer->addMarker(*t, QString::fromLatin1(kResumeMarkerLabel));
        }
    }
    m_pausedTotalMs += m_pauseClock.elapsed();
    m_paused = false;
    Q_EMIT pausedChanged(false);
    return true;
}

double SessionController::recordingActiveS() const {
    if (!m_recording) {
        return 0.0;
    }
    const qint64 pausedMs = m_pausedTotalMs + (m_paused ? m_pauseClock.elapsed() : 0);
    return static_cast<double>(m_recordingClock.elapsed() - pausedMs) / 1000.0;
}

std::optional<double> SessionController::currentSessionTimeS() const {
    if (const auto frame = m_output->latestFrame()) {
        return frame->timeS;
    }
    return std::nullopt;
}

std::optional<double> SessionController::addMarker(const QString& label) {
    if (!m_recording || !m_writer) {
        return std::nullopt;
    }
    const auto t = recordingTimeS();
    if (!t) {
        return std::nullopt;
    }
    m_writer->addMarker(*t, label);
    Q_EMIT markerAdded(*t, label);
    return t;
}

std::optional<double> SessionController::recordingTimeS() const {
    if (!m_recording) {
        return std::nullopt;
    }
    if (const auto t = currentSessionTimeS()) {
        return std::max(0.0, *t - m_recordingOriginS);
    }
    return std::nullopt;
}

std::optional<double> SessionController::toRecordingTimeS(double streamTimeS) const {
    if (!m_recording) {
        return std::nullopt;
    }
    return std::max(0.0, streamTimeS - m_recordingOriginS);
}

bool SessionController::setRecordingProtocol(std::vector<storage::ProtocolStep> steps) {
    if (!m_recording || !m_writer) {
        return false;
    }
    m_writer->setProtocolSteps(std::move(steps));
    return true;
}

double SessionController::recordingElapsedS() const {
    return m_recording ? static_cast<double>(m_recordingClock.elapsed()) / 1000.0 : 0.0;
}

} // namespace rehab::session
