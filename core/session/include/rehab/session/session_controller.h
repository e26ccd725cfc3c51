// Ties one sensor source to the live pipeline running on its own worker thread, and turns a
// recording into a session summary. Lives on the UI (main) thread; everything it starts it also
// stops.
#pragma once

#include "rehab/acquisition/sensor_source.h"
#include "rehab/motion/range_of_motion.h"
#include "rehab/session/pipeline_output.h"

#include <QDateTime>
#include <QElapsedTimer>
#include <QObject>
#include <QThread>
#include <memory>
#include <vector>

namespace rehab::session {

class Pipeline;

struct RecordingSummary {
    QDateTime startedAtUtc;
    double durationS = 0.0;
    std::vector<motion::RangeSummary> ranges; ///< every angle channel, in AngleChannel order
};

class SessionController : public QObject {
    Q_OBJECT
public:
    /// Takes ownership of the source. The pipeline thread starts at once; streaming starts with
    /// start().
    SessionController(std::unique_ptr<acquisition::SensorSource> source, double subjectHeightM,
                      QObject* parent = nullptr);
    ~SessionController() override;

    const acquisition::SensorSource& source() const { return *m_source; }
    std::shared_ptr<const PipelineOutput> output() const { return m_output; }
    double subjectHeightM() const { return m_subjectHeightM; }

    /// Starts the source streaming into the pipeline.
    void start();
    void stop();
    bool isStreaming() const;

    /// The subject's height sets the segment lengths; refuses heights outside 0.5-2.5 m.
    bool setSubjectHeight(double heightM);

    void startRecording();
    /// Ends the recording and returns its summary (empty ranges if nothing was recording).
    RecordingSummary stopRecording();
    bool isRecording() const { return m_recording; }
    /// Seconds since startRecording(), 0 when not recording.
    double recordingElapsedS() const;

Q_SIGNALS:
    void recordingChanged(bool recording);
    void errorOccurred(const QString& message);

private:
    bool configurePipeline(double subjectHeightM);

    std::unique_ptr<acquisition::SensorSource> m_source;
    std::shared_ptr<PipelineOutput> m_output;
    QThread m_pipelineThread;
    Pipeline* m_pipeline = nullptr; // lives on m_pipelineThread
    double m_subjectHeightM = 1.75;
    bool m_recording = false;
    QDateTime m_recordingStartUtc;
    QElapsedTimer m_recordingClock;
};

} // namespace rehab::session
