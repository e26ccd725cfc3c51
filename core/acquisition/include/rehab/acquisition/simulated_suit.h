// The simulated sensor suit: nodes strapped to a simulated person (rehab::motion::MotionSimulator),
// emitting noisy nine-axis samples at the real rate on a thread of their own. It lets a clinician
// try every workflow without hardware; everything it produces is labelled as simulated.
#pragma once

#include "rehab/acquisition/sensor_source.h"
#include "rehab/motion/motion_simulator.h"

#include <QThread>
#include <memory>
#include <vector>

namespace rehab::acquisition {

struct SimulatedSuitConfig {
    motion::SimulatorParams simulator;
    /// The segments that carry a node; node ids are 1, 2, ... in this order.
    std::vector<motion::Segment> segments;
    double sampleRateHz = 100.0;
    /// 1 = real time; larger values run the simulated clock faster (for soak tests and benchmarks).
    double timeScale = 1.0;
    /// How often the suit wakes up to emit the samples that are due (a radio also delivers in
    /// bursts).
    int tickIntervalMs = 10;
    bool noise = true;

    /// Every segment except the neck (which carries no sensor in the paper's model): 15 nodes.
    static SimulatedSuitConfig fullBody();
};

class SimulatedSuitWorker;

class SimulatedSuit : public SensorSource {
    Q_OBJECT
public:
    explicit SimulatedSuit(SimulatedSuitConfig config, QObject* parent = nullptr);
    ~SimulatedSuit() override;

    QString description() const override;
    bool isSimulated() const override { return true; }
    std::vector<NodeDescriptor> nodes() const override;
    double sampleRateHz() const override { return m_config.sampleRateHz; }
    const SimulatedSuitConfig& config() const { return m_config; }

public Q_SLOTS:
    void start() override;
    void stop() override;

private:
    SimulatedSuitConfig m_config;
    QThread m_thread;
    SimulatedSuitWorker* m_worker = nullptr; // lives on m_thread; deleted when the thread finishes
};

} // namespace rehab::acquisition
