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

#include <QElapsedTimer>
#include <QTimer>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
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

    /// Straps every node on at a random angle (about a random axis, up to maxAngleRad; see
    /// motion::randomMountings), as a clinician's hands do, so that the posture calibration
    /// matters. The default is every sensor aligned with its segment (identity mounting).
    void randomiseMounting(double maxAngleRad, std::uint64_t seed);
};

/// What the simulated patient does, so that the calibration wizard can ask for each step and the
/// patient performs it.
enum class SimulatedActivityKind : std::uint8_t {
    Exercise,           ///< the configured exercise (the default, from t = 0)
    StaticPose,         ///< stands still in the neutral pose (N-pose), until told otherwise
    FunctionalMovement, ///< stands still for kFunctionalLeadS, then turns the segment about its
                        ///< flexion axis and back twice over kFunctionalPhaseS, then stands still
    MagCalibration,     ///< every node taken off and tumbled slowly through all directions
    Walk, ///< stands still for kWalkLeadS, walks walkDistanceM straight ahead (a few steps,
          ///< speeding up and slowing down smoothly) and stands still there until told otherwise
};

struct SimulatedActivity {
    SimulatedActivityKind kind = SimulatedActivityKind::Exercise;
    motion::Segment segment = motion::Segment::Pelvis; ///< for FunctionalMovement
    /// For Exercise: which one (the configured one when empty).
    std::optional<motion::Exercise> exercise;
    /// For Walk: how far (motion::CalibrationScript::walkDistanceM).
    double walkDistanceM = kWalkDistanceM;
    /// The simulated patient first finishes the repetition of the exercise in progress, as a
    /// person asked for the next movement does: the activity starts at the next instant the
    /// exercise is back in its neutral pose (motion::exerciseRestPeriodS). At once when the
    /// activity in progress is not an exercise or never rests. Without it the pose jumps to the
    /// new activity's start, which no body does and which the orientation filters take seconds
    /// to follow.
    bool afterRepetition = false;

    static SimulatedActivity doing(SimulatedActivityKind kind) {
        SimulatedActivity a;
        a.kind = kind;
        return a;
    }
    static SimulatedActivity functional(motion::Segment segment) {
        SimulatedActivity a = doing(SimulatedActivityKind::FunctionalMovement);
        a.segment = segment;
        return a;
    }
    static SimulatedActivity walking(double distanceM = kWalkDistanceM) {
        SimulatedActivity a = doing(SimulatedActivityKind::Walk);
        a.walkDistanceM = distanceM;
        return a;
    }
    static SimulatedActivity exercising(std::optional<motion::Exercise> exercise = std::nullopt) {
        SimulatedActivity a = doing(SimulatedActivityKind::Exercise);
        a.exercise = exercise;
        return a;
    }

    static constexpr double kFunctionalLeadS = 1.0;
    static constexpr double kFunctionalPhaseS = 4.0;
    static constexpr double kWalkLeadS = 1.0;
    /// Four steps or so; the walk then takes 3.5 s.
    static constexpr double kWalkDistanceM = 2.5;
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
    /// From the next sample on (or, with SimulatedActivity::afterRepetition, from the end of the
    /// repetition in progress), the simulated patient does `activity` (its time starts then).
    /// Returns the instant it starts (suit time, s).
    double setActivity(const SimulatedActivity& activity);
    /// How far the simulated patient moves (motion::SimulatorParams::reach, clamped to 0.05-1).
    /// An exercise in progress starts again from the next sample with the new reach; the
    /// calibration movements keep theirs.
    void setReach(double reach);
    /// The motion of the patient doing `activity` from startS on (what setActivity() simulates;
    /// tests take their ground truth from it).
    static motion::SimulatorParams activityParams(const SimulatedSuitConfig& config,
                                                  const SimulatedActivity& activity, double startS,
                                                  std::uint64_t seedOffset = 0);
    const SimulatedActivity& activity() const { return m_activity; }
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
    motion::ImuSample tumblingReading(std::size_t node, double timeS);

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
    /// Starts `activity` at startS (a sample's time or later).
    void startActivity(const SimulatedActivity& activity, double startS);

    SimulatedActivity m_activity;
    double m_activityStartS = 0.0;
    /// An activity asked for after the repetition in progress, and when it starts.
    std::optional<SimulatedActivity> m_pendingActivity;
    double m_pendingStartS = 0.0;
    std::uint64_t m_activityCount = 0;
};

/// The suit as a sensor source: the engine runs on a timer of the thread the suit lives on (the
/// session's acquisition thread, acquisition_thread.h), so its samples go straight from there to
/// their receivers. Every public method is safe to call from any thread.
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
    /// The simulated node "blinks": it accepts the command (decoded as a node would) and the
    /// suit reports nodeIdentifying(); nodeBlinking() tells until when.
    bool identifyNode(motion::NodeId nodeId, int seconds) override;
    /// True while the node's (simulated) LED blinks.
    bool nodeBlinking(motion::NodeId nodeId) const;

    /// The simulated patient does this from now on (safe to call from the UI thread, while
    /// streaming or before).
    void setActivity(const SimulatedActivity& activity);
    SimulatedActivity activity() const;
    /// How far the simulated patient moves from now on, as a share of each exercise's full
    /// amplitude (SimulatedSuitEngine::setReach); safe to call from the UI thread.
    void setReach(double reach);
    double reach() const { return m_reach.load(); }

Q_SIGNALS:
    /// The activity set last started at this instant of the suit's clock (sample time, s): from
    /// then on the samples show it.
    void activityStarted(double startS);

public Q_SLOTS:
    void start() override;
    void stop() override;

private:
    /// The suit's thread: runs the engine up to now and emits what has arrived.
    void emitDueSamples();
    void beginStreaming();
    void applyActivity(const SimulatedActivity& activity);

    SimulatedSuitConfig m_config; ///< as constructed (the reach lives in m_reach)
    std::atomic<double> m_reach;
    /// The activity and the blinking LEDs, set from any thread.
    mutable std::mutex m_requestMutex;
    SimulatedActivity m_activity;
    std::vector<std::int64_t> m_blinkUntilMs; ///< per node, on m_blinkClock
    QElapsedTimer m_blinkClock;
    // The suit's own thread only:
    std::unique_ptr<SimulatedSuitEngine> m_engine;
    std::optional<SimulatedActivity> m_requestedActivity; ///< set before the engine existed
    QTimer m_timer;
    QElapsedTimer m_clock;
    std::uint64_t m_ticks = 0;
    SampleBatch m_batch; ///< reused for every tick, so that streaming does not allocate it
    /// Written after each status tick, read by nodeStatus() from any thread.
    mutable std::mutex m_statusMutex;
    NodeStatusList m_status;
};

} // namespace rehab::acquisition
