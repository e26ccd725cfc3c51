// Replay of a recorded session as a sensor source: the recorded samples go to the pipeline at
// their recorded pace (or a multiple of it), through the same pipeline as live data. The samples
// come from a raw CSV file (rehab::motion::readRawCsvFile) or from any other store (the session
// layer hands over the samples it read from the database).
#pragma once

#include "rehab/acquisition/sensor_source.h"
#include "rehab/motion/result.h"

#include <QElapsedTimer>
#include <QTimer>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace rehab::motion {
struct RawRecording;
}

namespace rehab::acquisition {

/// A recording as replay needs it: the node -> segment map, the rate and every sample in time
/// order (rows of different nodes interleaved).
struct ReplayRecording {
    double sampleRateHz = 100.0;
    std::vector<NodeDescriptor> nodes;
    std::vector<motion::NodeSample> samples;
    bool simulated = false; ///< recorded from the simulated suit: replay says so
    QString name;           ///< what the user sees, e.g. the file name

    static ReplayRecording fromRaw(const motion::RawRecording& raw, QString name);
};

class ReplaySource : public SensorSource {
    Q_OBJECT
public:
    /// speedFactor 1 replays at the recorded pace, 10 ten times faster.
    ReplaySource(ReplayRecording recording, double speedFactor = 1.0, QObject* parent = nullptr);
    ~ReplaySource() override;

    /// Reads a raw CSV recording; the error says which line is wrong and why.
    static Result<std::unique_ptr<ReplaySource>> fromRawCsvFile(const std::string& path,
                                                                double speedFactor = 1.0);

    QString description() const override;
    bool isSimulated() const override { return m_recording.simulated; }
    std::vector<NodeDescriptor> nodes() const override { return m_recording.nodes; }
    double sampleRateHz() const override { return m_recording.sampleRateHz; }
    double speedFactor() const { return m_speedFactor; }
    /// Recorded time of the last sample handed on, from the first sample (from any thread).
    double positionS() const;
    double durationS() const;

public Q_SLOTS:
    void start() override;
    void stop() override;

Q_SIGNALS:
    /// Every sample has been replayed (the source is Stopped).
    void finished();

private:
    void emitDue();

    ReplayRecording m_recording;
    double m_speedFactor;
    QTimer m_timer;
    QElapsedTimer m_clock;
    std::atomic<std::size_t> m_next{0}; ///< written on the source's thread, read by positionS()
    SampleBatch m_batch;                ///< reused for every tick
    double m_startPositionS = 0.0;      ///< where this run of the clock started, recorded seconds
};

} // namespace rehab::acquisition
