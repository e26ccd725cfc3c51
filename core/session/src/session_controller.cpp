// The session controller: threads, start/stop, and recordings.
#include "rehab/session/session_controller.h"

#include "rehab/session/pipeline.h"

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
    connect(m_source.get(), &acquisition::SensorSource::samplesReady, m_pipeline,
            &Pipeline::processBatch, Qt::QueuedConnection);
    connect(m_source.get(), &acquisition::SensorSource::errorOccurred, this,
            &SessionController::errorOccurred);
    m_pipelineThread.start();
    if (!configurePipeline(subjectHeightM)) {
        configurePipeline(m_subjectHeightM);
    }
}

SessionController::~SessionController() {
    m_source->stop();
    m_pipelineThread.quit();
    m_pipelineThread.wait();
}

bool SessionController::configurePipeline(double subjectHeightM) {
    bool ok = false;
    const auto nodes = m_source->nodes();
    const double rateHz = m_source->sampleRateHz();
    // Blocking: the caller may read the output right after, and the pipeline thread never waits on
    // this one, so this cannot deadlock.
    QMetaObject::invokeMethod(
        m_pipeline, [&] { ok = m_pipeline->configure(nodes, rateHz, subjectHeightM); },
        Qt::BlockingQueuedConnection);
    if (ok) {
        m_subjectHeightM = subjectHeightM;
    }
    return ok;
}

void SessionController::start() {
    m_source->start();
}

void SessionController::stop() {
    m_source->stop();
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

void SessionController::startRecording() {
    if (m_recording) {
        return;
    }
    QMetaObject::invokeMethod(
        m_pipeline, [this] { m_pipeline->beginRecording(); }, Qt::BlockingQueuedConnection);
    m_recording = true;
    m_recordingStartUtc = QDateTime::currentDateTimeUtc();
    m_recordingClock.start();
    Q_EMIT recordingChanged(true);
}

RecordingSummary SessionController::stopRecording() {
    RecordingSummary summary;
    if (!m_recording) {
        return summary;
    }
    motion::RangeAccumulator range;
    QMetaObject::invokeMethod(
        m_pipeline, [&] { range = m_pipeline->endRecording(); }, Qt::BlockingQueuedConnection);
    summary.startedAtUtc = m_recordingStartUtc;
    summary.durationS = recordingElapsedS();
    summary.ranges.assign(range.summaries().begin(), range.summaries().end());
    m_recording = false;
    Q_EMIT recordingChanged(false);
    return summary;
}

double SessionController::recordingElapsedS() const {
    return m_recording ? static_cast<double>(m_recordingClock.elapsed()) / 1000.0 : 0.0;
}

} // namespace rehab::session
