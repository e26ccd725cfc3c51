// The simulated sensor suit and the worker that produces its samples on its own thread.
#include "rehab/acquisition/simulated_suit.h"

#include <QElapsedTimer>
#include <QTimer>
#include <cmath>
#include <cstdint>

namespace rehab::acquisition {

SimulatedSuitConfig SimulatedSuitConfig::fullBody() {
    SimulatedSuitConfig config;
    for (const auto& info : motion::segmentTable()) {
        if (info.segment != motion::Segment::Neck) {
            config.segments.push_back(info.segment);
        }
    }
    return config;
}

/// Generates the samples that are due at each tick. It owns its simulator, so the simulator's
/// random generator is only ever touched from the suit's thread.
class SimulatedSuitWorker : public QObject {
    Q_OBJECT
public:
    explicit SimulatedSuitWorker(SimulatedSuitConfig config)
        : m_config(std::move(config))
        , m_simulator(m_config.simulator)
        , m_noise(motion::SensorNoise::mpu9150(m_config.sampleRateHz))
        , m_timer(this) {  // a child, so that it moves to the suit thread with the worker
        m_timer.setTimerType(Qt::PreciseTimer);
        m_timer.setInterval(m_config.tickIntervalMs);
        connect(&m_timer, &QTimer::timeout, this, &SimulatedSuitWorker::emitDueSamples);
    }

public Q_SLOTS:
    void begin() {
        m_nextSampleIndex = 0;
        m_clock.start();
        m_timer.start();
        emitDueSamples();
    }
    void end() { m_timer.stop(); }

Q_SIGNALS:
    void samplesReady(const rehab::acquisition::SampleBatch& batch);

private:
    void emitDueSamples() {
        const double simulatedNowS =
            static_cast<double>(m_clock.nsecsElapsed()) * 1e-9 * m_config.timeScale;
        const auto dueCount =
            static_cast<std::int64_t>(std::floor(simulatedNowS * m_config.sampleRateHz)) + 1 -
            m_nextSampleIndex;
        if (dueCount <= 0) {
            return;
        }
        SampleBatch batch;
        batch.reserve(static_cast<std::size_t>(dueCount) * m_config.segments.size());
        for (std::int64_t i = 0; i < dueCount; ++i, ++m_nextSampleIndex) {
            const double timeS = static_cast<double>(m_nextSampleIndex) / m_config.sampleRateHz;
            for (std::size_t node = 0; node < m_config.segments.size(); ++node) {
                const motion::Segment segment = m_config.segments[node];
                motion::NodeSample sample;
                sample.nodeId = static_cast<motion::NodeId>(node + 1);
                sample.sample = m_config.noise ? m_simulator.noisyReading(segment, timeS, m_noise)
                                               : m_simulator.exactReading(segment, timeS);
                batch.push_back(sample);
            }
        }
        Q_EMIT samplesReady(batch);
    }

    SimulatedSuitConfig m_config;
    motion::MotionSimulator m_simulator;
    motion::SensorNoise m_noise;
    QTimer m_timer;
    QElapsedTimer m_clock;
    std::int64_t m_nextSampleIndex = 0;
};

SimulatedSuit::SimulatedSuit(SimulatedSuitConfig config, QObject* parent)
    : SensorSource(parent)
    , m_config(std::move(config)) {
    m_thread.setObjectName(QStringLiteral("simulated-suit"));
    m_worker = new SimulatedSuitWorker(m_config);
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    connect(m_worker, &SimulatedSuitWorker::samplesReady, this, &SensorSource::samplesReady);
    m_thread.start();
}

SimulatedSuit::~SimulatedSuit() {
    m_thread.quit();
    m_thread.wait();
}

QString SimulatedSuit::description() const {
    return tr("Simulated sensor suit (%n nodes, simulated data)", nullptr,
              static_cast<int>(m_config.segments.size()));
}

std::vector<NodeDescriptor> SimulatedSuit::nodes() const {
    std::vector<NodeDescriptor> result;
    for (std::size_t i = 0; i < m_config.segments.size(); ++i) {
        NodeDescriptor node;
        node.nodeId = static_cast<motion::NodeId>(i + 1);
        node.segment = m_config.segments[i];
        const auto name = motion::segmentName(node.segment);
        node.label = tr("Sim %1 (%2)")
                         .arg(node.nodeId, 2, 10, QLatin1Char('0'))
                         .arg(QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size())));
        result.push_back(node);
    }
    return result;
}

void SimulatedSuit::start() {
    if (state() == SourceState::Streaming) {
        return;
    }
    if (m_config.segments.empty() || !(m_config.sampleRateHz > 0.0) ||
        !(m_config.timeScale > 0.0)) {
        setState(SourceState::Failed);
        Q_EMIT errorOccurred(tr("The simulated suit needs at least one node, a positive sampling "
                                "rate and a positive time scale."));
        return;
    }
    QMetaObject::invokeMethod(m_worker, &SimulatedSuitWorker::begin, Qt::QueuedConnection);
    setState(SourceState::Streaming);
}

void SimulatedSuit::stop() {
    if (state() != SourceState::Streaming) {
        return;
    }
    // Blocking, so that no batch is emitted after stop() returns.
    QMetaObject::invokeMethod(m_worker, &SimulatedSuitWorker::end, Qt::BlockingQueuedConnection);
    setState(SourceState::Stopped);
}

} // namespace rehab::acquisition

#include "simulated_suit.moc"
