// The simulated sensor suit: nodes strapped to a simulated person (rehab::motion::MotionSimulator)
// that behave like real RehabMotion nodes. Each node samples at the configured rate on its own
// (offset, drifting) clock, encodes its samples in the protocol's byte payloads, and sends them
// over a simulated radio (latency, jitter, loss, duplicates, dropouts, MTU fragmentation); the
// workstation side reassembles, decodes and puts them on the timeline with the same code as for
// real nodes. It lets a clinician try every workflow without hardware; everything it produces is
// labelled as simulated.
#pragma once

#include "rehab/acquisition/node_protocol.h"
#include "rehab/acquisition/sensor_source.h"
#include "rehab/acquisition/timeline.h"
#include "rehab/motion/motion_simulator.h"

#include <QThread>
#include <memory>
#include <mutex>
#include <random>
#include <vector>

namespace rehab::acquisition {

/// What the simulated radio does to the nodes' notifications. The defaults are an ideal radio.
struct SimulatedRadio {
    double latencyS = 0.0;          ///< fixed delay from sampling to arrival
    double jitterS = 0.0;           ///< extra delay, uniform in [0, jitterS]; it reorders packets
    double lossFraction = 0.0;      ///< each notification is lost with this probability
    double duplicateFraction = 0.0; ///< each notification arrives twice with this probability
    double clockOffsetMaxS = 0.0;   ///< each node's clock starts at a random offset in [0, this]
    double clockDriftMaxPpm = 0.0;  ///< and runs fast or slow by a random amount up to this
    std::size_t attMtu = 247;       ///< 23 splits every frame into fragments
    int samplesPerFrame = 1;        ///< samples a node packs into one frame (1..18)
    /// 0: every node talks to the workstation itself. n: the nodes are shared round-robin among
    /// n sink nodes (the paper uses two), each forwarding one sink frame per instant with the
    /// samples of its sub-nodes; loss and jitter then apply to the sinks' links.
    int sinkCount = 0;
    /// A node whose link drops for durationS every everyS, the first time at firstAtS (its
    /// samples in between are lost; its counters run on, as a real node's do).
    struct Dropout {
        std::size_t nodeIndex = 0;
        double firstAtS = 60.0;
        double everyS = 60.0;
        double durationS = 5.0;
    };
    std::vector<Dropout> dropouts;
    std::uint64_t seed = 7;
};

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
    SimulatedRadio radio;

    /// Every segment except the neck (which carries no sensor in the paper's model): 15 nodes.
    static SimulatedSuitConfig fullBody();
};

/// The suit without threads or timers: advance it to a simulated instant and it returns what the
/// workstation would have received by then. The SimulatedSuit drives it from a timer; benchmarks
/// and tests drive it directly, as fast as they like.
class SimulatedSuitEngine {
public:
    explicit SimulatedSuitEngine(SimulatedSuitConfig config);

    /// Generates the samples due up to nowS, sends them, and appends what has arrived and left
    /// the timeline by then (in time order) to `out`.
    void advanceTo(double nowS, SampleBatch& out);
    NodeStatusList status() const;
    /// Payloads dropped by the codec (all nodes).
    const protocol::DropCounters& codecDrops() const { return m_codecDrops; }
    const Timeline& timeline() const { return m_timeline; }

private:
    struct Node {
        motion::Segment segment = motion::Segment::Pelvis;
        protocol::DeviceInfo info;
        double clockOffsetUs = 0.0;
        double clockDriftPpm = 0.0;
        std::uint16_t firstSequence = 0;
        std::uint8_t fragmentCounter = 0;
        std::vector<protocol::RawSample> frame;
        protocol::FrameAssembler assembler;
        double lastArrivalS = -1.0;
        bool lost = false;
        int reconnects = 0;
        std::uint64_t dropped = 0;
    };
    struct Sink {
        std::uint8_t fragmentCounter = 0;
        std::vector<protocol::RawSample> frame;
        protocol::FrameAssembler assembler;
        std::uint64_t dropped = 0;
    };
    struct InFlight {
        std::int64_t arrivalUs = 0;
        std::uint64_t order = 0; ///< ties broken by sending order
        std::size_t node = 0;    ///< the link: a node's own (0..n-1) or a sink's (n..)
        std::vector<std::uint8_t> bytes;
    };

    bool inDropout(std::size_t node, double timeS) const;
    void send(std::size_t node, double sampledS);
    void transmit(std::size_t link, protocol::FrameType type,
                  std::vector<protocol::RawSample>& samples, std::uint8_t& fragmentCounter,
                  double sampledS, bool down);
    void deliver(const InFlight& packet, SampleBatch& out);

    SimulatedSuitConfig m_config;
    motion::MotionSimulator m_simulator;
    motion::SensorNoise m_noise;
    std::mt19937_64 m_rng;
    std::vector<Node> m_nodes;
    std::vector<Sink> m_sinks;
    std::vector<InFlight> m_inFlight; ///< a min-heap on arrival time
    std::uint64_t m_sendOrder = 0;
    std::int64_t m_nextSampleIndex = 0;
    Timeline m_timeline;
    protocol::DropCounters m_codecDrops;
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
    NodeStatusList nodeStatus() const override;

public Q_SLOTS:
    void start() override;
    void stop() override;

private:
    SimulatedSuitConfig m_config;
    QThread m_thread;
    SimulatedSuitWorker* m_worker = nullptr; // lives on m_thread; deleted when the thread finishes
    /// Written by the worker after each tick, read by nodeStatus() from any thread.
    struct StatusBox {
        mutable std::mutex mutex;
        NodeStatusList status;
    };
    std::shared_ptr<StatusBox> m_status;
};

} // namespace rehab::acquisition
