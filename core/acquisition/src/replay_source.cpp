// Replay: checks the recording once, then hands on what is due at each tick.
#include "rehab/acquisition/replay_source.h"

#include "rehab/motion/raw_recording.h"

#include <QFileInfo>
#include <cmath>
#include <map>

namespace rehab::acquisition {

ReplayRecording ReplayRecording::fromRaw(const motion::RawRecording& raw, QString name) {
    ReplayRecording r;
    r.sampleRateHz = raw.sampleRateHz;
    r.samples = raw.samples;
    r.name = std::move(name);
    for (const auto& node : raw.nodes) {
        NodeDescriptor d;
        d.nodeId = node.id;
        d.segment = node.segment;
        const auto segment = motion::segmentName(node.segment);
        d.label =
            ReplaySource::tr("Node %1 (%2)")
                .arg(node.id)
                .arg(QString::fromUtf8(segment.data(), static_cast<qsizetype>(segment.size())));
        r.nodes.push_back(d);
    }
    return r;
}

ReplaySource::ReplaySource(ReplayRecording recording, double speedFactor, QObject* parent)
    : SensorSource(parent)
    , m_recording(std::move(recording))
    , m_speedFactor(speedFactor)
    , m_timer(this) { // a child, so that it moves with the source to the acquisition thread
    m_timer.setTimerType(Qt::PreciseTimer);
    m_timer.setInterval(10);
    connect(&m_timer, &QTimer::timeout, this, &ReplaySource::emitDue);
}

ReplaySource::~ReplaySource() = default;

Result<std::unique_ptr<ReplaySource>> ReplaySource::fromRawCsvFile(const std::string& path,
                                                                   double speedFactor) {
    auto raw = motion::readRawCsvFile(path);
    if (!raw) {
        return tl::unexpected(raw.error());
    }
    const QString name = QFileInfo(QString::fromStdString(path)).fileName();
    return std::make_unique<ReplaySource>(ReplayRecording::fromRaw(*raw, name), speedFactor);
}

QString ReplaySource::description() const {
    QString text =
        tr("Replay of %1 (%n nodes, x%2)", nullptr, static_cast<int>(m_recording.nodes.size()))
            .arg(m_recording.name.isEmpty() ? tr("a recording") : m_recording.name)
            .arg(m_speedFactor);
    if (m_recording.simulated) {
        text += tr(", simulated data");
    }
    return text;
}

double ReplaySource::durationS() const {
    if (m_recording.samples.empty()) {
        return 0.0;
    }
    return m_recording.samples.back().sample.timeS - m_recording.samples.front().sample.timeS;
}

double ReplaySource::positionS() const {
    const std::size_t next = m_next.load();
    if (next == 0 || m_recording.samples.empty()) {
        return 0.0;
    }
    return m_recording.samples[next - 1].sample.timeS - m_recording.samples.front().sample.timeS;
}

void ReplaySource::start() {
    if (state() == SourceState::Streaming) {
        return;
    }
    const auto refuse = [this](const Error& error) {
        setState(SourceState::Failed);
        Q_EMIT errorOccurred(error);
    };
    if (!(m_speedFactor > 0.0) || !std::isfinite(m_speedFactor)) {
        refuse(makeError(ErrorCode::InvalidInput,
                         REHAB_TR_NOOP("rehab::acquisition::ReplaySource",
                                       "The replay speed must be a positive factor (1 = as "
                                       "recorded).")));
        return;
    }
    if (m_recording.samples.empty()) {
        refuse(makeError(ErrorCode::InvalidInput,
                         REHAB_TR_NOOP("rehab::acquisition::ReplaySource",
                                       "The recording holds no samples to replay.")));
        return;
    }
    // Every sample's node must be declared, and each node's time must go forward.
    std::map<motion::NodeId, double> lastTimeS;
    for (const auto& n : m_recording.nodes) {
        lastTimeS.emplace(n.nodeId, -INFINITY);
    }
    for (std::size_t i = 0; i < m_recording.samples.size(); ++i) {
        const auto& s = m_recording.samples[i];
        const auto node = lastTimeS.find(s.nodeId);
        if (node == lastTimeS.end()) {
            refuse(makeError(ErrorCode::InvalidInput,
                             REHAB_TR_NOOP("rehab::acquisition::ReplaySource",
                                           "Sample %1 belongs to node %2, which the recording "
                                           "does not declare."),
                             i + 1, s.nodeId));
            return;
        }
        if (!std::isfinite(s.sample.timeS) || s.sample.timeS <= node->second ||
            (i > 0 && s.sample.timeS < m_recording.samples[i - 1].sample.timeS)) {
            refuse(makeError(ErrorCode::InvalidInput,
                             REHAB_TR_NOOP("rehab::acquisition::ReplaySource",
                                           "Sample %1 (node %2) is out of time order; the "
                                           "recording cannot be replayed."),
                             i + 1, s.nodeId));
            return;
        }
        node->second = s.sample.timeS;
    }
    if (state() != SourceState::Stopped) {
        m_next = 0; // a stopped replay resumes where it stopped; a new one starts at the start
    }
    m_clock.start();
    m_startPositionS = positionS();
    m_timer.start();
    setState(SourceState::Streaming);
    emitDue();
}

void ReplaySource::stop() {
    if (state() != SourceState::Streaming) {
        return;
    }
    m_timer.stop();
    setState(SourceState::Stopped);
}

void ReplaySource::emitDue() {
    const auto& samples = m_recording.samples;
    const double t0 = samples.front().sample.timeS;
    const double dueS =
        m_startPositionS + static_cast<double>(m_clock.nsecsElapsed()) * 1e-9 * m_speedFactor;
    m_batch.clear();
    std::size_t next = m_next.load();
    while (next < samples.size() && samples[next].sample.timeS - t0 <= dueS) {
        m_batch.push_back(samples[next]);
        ++next;
    }
    m_next.store(next);
    if (!m_batch.empty()) {
        Q_EMIT samplesReady(m_batch);
    }
    if (m_next >= samples.size()) {
        m_timer.stop();
        setState(SourceState::Stopped);
        m_next = 0; // the next start() replays from the beginning
        Q_EMIT finished();
    }
}

} // namespace rehab::acquisition
