// The simulated sensor suit: the nodes' side (sampling, clocks, encoding, the radio) and the
// workstation's side (reassembly, decoding, the timeline), and the thread that runs them.
#include "rehab/acquisition/simulated_suit.h"

#include "rehab/motion/quaternion_math.h"

#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>

namespace rehab::acquisition {

SimulatedSuitConfig SimulatedSuitConfig::fullBody() {
    SimulatedSuitConfig config;
    for (const auto& node : fullBodyNodeSetup()) {
        config.segments.push_back(node.segment);
    }
    return config;
}

void SimulatedSuitConfig::randomiseMounting(double maxAngleRad, std::uint64_t seed) {
    simulator.qSegmentFromSensor = motion::randomMountings(seed, maxAngleRad);
}

namespace {

/// How a node taken off the body is turned in the hand for the magnetometer calibration: three
/// incommensurate rates, so that within half a minute its axes have pointed in every direction.
Eigen::Quaterniond tumblingOrientation(std::size_t node, double sinceStartS) {
    const double phase = 0.7 * static_cast<double>(node);
    return (Eigen::Quaterniond(
                Eigen::AngleAxisd(0.9 * sinceStartS + phase, Eigen::Vector3d::UnitZ())) *
            Eigen::Quaterniond(
                Eigen::AngleAxisd(0.55 * sinceStartS + 0.5 * phase, Eigen::Vector3d::UnitX())) *
            Eigen::Quaterniond(Eigen::AngleAxisd(0.35 * sinceStartS, Eigen::Vector3d::UnitY())))
        .normalized();
}

TimelineConfig timelineConfigFor(const SimulatedSuitConfig& config) {
    TimelineConfig t;
    t.sampleRateHz = config.sampleRateHz;
    return t;
}

QString nodeLabel(motion::NodeId id, motion::Segment segment) {
    const auto name = motion::segmentName(segment);
    return SimulatedSuit::tr("Sim %1 (%2)")
        .arg(id, 2, 10, QLatin1Char('0'))
        .arg(QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size())));
}

bool heapLater(const auto& a, const auto& b) {
    return a.arrivalUs != b.arrivalUs ? a.arrivalUs > b.arrivalUs : a.order > b.order;
}

/// Below 5 % a "movement" is indistinguishable from standing still.
double clampedReach(double reach) {
    constexpr double kMinReach = 0.05;
    return std::isfinite(reach) ? std::clamp(reach, kMinReach, 1.0) : 1.0;
}

} // namespace

SimulatedSuitEngine::SimulatedSuitEngine(SimulatedSuitConfig config)
    : m_config(std::move(config))
    , m_simulator(m_config.simulator)
    , m_noise(motion::SensorNoise::mpu9150(m_config.sampleRateHz))
    , m_rng(m_config.radio.seed)
    , m_timeline(timelineConfigFor(m_config)) {
    const auto rateHz = static_cast<std::uint16_t>(std::clamp(m_config.sampleRateHz, 1.0, 1000.0));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::uniform_int_distribution<int> sequence(0, 65535);
    for (std::size_t i = 0; i < m_config.segments.size(); ++i) {
        Node node;
        node.segment = m_config.segments[i];
        node.info = protocol::DeviceInfo::mpu9150(static_cast<std::uint16_t>(i + 1), rateHz);
        node.info.sensorType = protocol::SensorType::Simulated;
        node.clockOffsetUs = unit(m_rng) * m_config.radio.clockOffsetMaxS * 1e6;
        node.clockDriftPpm = (2.0 * unit(m_rng) - 1.0) * m_config.radio.clockDriftMaxPpm;
        // An ideal radio keeps the counters at zero, so that sample times are exactly
        // index / rate; an impaired one starts anywhere, so the wrap-around happens too.
        const bool impaired = m_config.radio.clockOffsetMaxS > 0.0 ||
                              m_config.radio.clockDriftMaxPpm > 0.0 ||
                              m_config.radio.lossFraction > 0.0 || m_config.radio.jitterS > 0.0;
        node.firstSequence = impaired ? static_cast<std::uint16_t>(sequence(m_rng)) : 0;
        node.frame.reserve(protocol::kMaxSamplesPerFrame);
        m_nodes.push_back(std::move(node));
    }
    m_sinks.resize(static_cast<std::size_t>(std::max(0, m_config.radio.sinkCount)));
}

double SimulatedSuitEngine::setActivity(const SimulatedActivity& activity) {
    // The new activity starts with the next sample; the patient's motion is a new simulator whose
    // calibration script is placed at that instant (its time is the suit's time throughout).
    const double nextS = static_cast<double>(m_nextSampleIndex) / m_config.sampleRateHz;
    m_pendingActivity.reset();
    if (activity.afterRepetition && m_activity.kind == SimulatedActivityKind::Exercise) {
        const motion::Exercise current = m_activity.exercise.value_or(m_config.simulator.exercise);
        if (const auto periodS = motion::exerciseRestPeriodS(current)) {
            // The exercise rests at multiples of its period from its start (1e-9: an instant
            // that is one already counts).
            const double repetitions = std::ceil((nextS - m_activityStartS) / *periodS - 1e-9);
            m_pendingStartS = m_activityStartS + std::max(0.0, repetitions) * *periodS;
            m_pendingActivity = activity;
            return m_pendingStartS;
        }
    }
    startActivity(activity, nextS);
    return nextS;
}

void SimulatedSuitEngine::startActivity(const SimulatedActivity& activity, double startS) {
    m_simulator =
        motion::MotionSimulator(activityParams(m_config, activity, startS, ++m_activityCount));
    m_activity = activity;
    m_activityStartS = startS;
}

void SimulatedSuitEngine::setReach(double reach) {
    m_config.simulator.reach = clampedReach(reach);
    const double nextS = static_cast<double>(m_nextSampleIndex) / m_config.sampleRateHz;
    if (m_pendingActivity) {
        // The repetition's end moves with the restart: the activity asked for starts now.
        startActivity(*m_pendingActivity, nextS);
        m_pendingActivity.reset();
    } else if (m_activity.kind == SimulatedActivityKind::Exercise) {
        startActivity(m_activity, nextS);
    }
}

motion::SimulatorParams SimulatedSuitEngine::activityParams(const SimulatedSuitConfig& config,
                                                            const SimulatedActivity& activity,
                                                            double startS,
                                                            std::uint64_t seedOffset) {
    motion::SimulatorParams params = config.simulator;
    params.seed = config.simulator.seed + 1000 * seedOffset;
    motion::CalibrationScript script;
    script.enabled = true;
    script.nposeStartS = startS;
    script.nposeEndS = startS;
    script.functionalStartS = startS;
    script.restBeforeExerciseS = 0.0;
    // Long enough never to end in a session: the pose is held until the next activity.
    constexpr double kUntilToldS = 1e7;
    switch (activity.kind) {
    case SimulatedActivityKind::Exercise:
        if (activity.exercise) {
            params.exercise = *activity.exercise;
        }
        break;
    case SimulatedActivityKind::StaticPose:
    case SimulatedActivityKind::MagCalibration:
        script.nposeEndS = startS + kUntilToldS;
        break;
    case SimulatedActivityKind::FunctionalMovement:
        script.functionalSegments = {activity.segment};
        script.functionalStartS = startS + SimulatedActivity::kFunctionalLeadS;
        script.functionalPhaseS = SimulatedActivity::kFunctionalPhaseS;
        script.restBeforeExerciseS = kUntilToldS;
        break;
    case SimulatedActivityKind::Walk:
        script.walkStartS = startS + SimulatedActivity::kWalkLeadS;
        script.walkDistanceM = activity.walkDistanceM;
        script.restBeforeExerciseS = kUntilToldS;
        break;
    }
    params.calibration = script;
    return params;
}

motion::ImuSample SimulatedSuitEngine::tumblingReading(std::size_t node, double timeS) {
    constexpr double kStepS = 1e-4;
    const double u = timeS - m_activityStartS;
    const Eigen::Quaterniond q = tumblingOrientation(node, u);
    const Eigen::Quaterniond qStep =
        tumblingOrientation(node, u - kStepS).conjugate() * tumblingOrientation(node, u + kStepS);
    const motion::SimulatorParams& params = m_simulator.params();
    motion::ImuSample sample;
    sample.timeS = timeS;
    sample.gyrRadPerS = motion::rotationVectorFromQuaternion(qStep) / (2.0 * kStepS);
    sample.accMPerS2 = q.conjugate() * Eigen::Vector3d(0.0, 0.0, params.gravityMPerS2);
    sample.magMicroT = q.conjugate() * params.earthFieldMicroT;
    if (m_config.noise) {
        std::normal_distribution<double> normal(0.0, 1.0);
        for (Eigen::Index k = 0; k < 3; ++k) {
            sample.gyrRadPerS[k] += m_noise.gyrNoiseRadPerS * normal(m_rng);
            sample.accMPerS2[k] += m_noise.accNoiseMPerS2 * normal(m_rng);
            sample.magMicroT[k] += m_noise.magNoiseMicroT * normal(m_rng);
        }
        sample.gyrRadPerS += params.gyrBiasRadPerS[motion::index(m_nodes[node].segment)];
    }
    return sample;
}

bool SimulatedSuitEngine::inDropout(std::size_t node, double timeS) const {
    for (const auto& d : m_config.radio.dropouts) {
        if (d.nodeIndex != node || timeS < d.firstAtS || !(d.everyS > 0.0)) {
            continue;
        }
        const double intoCycleS = std::fmod(timeS - d.firstAtS, d.everyS);
        if (intoCycleS < d.durationS) {
            return true;
        }
    }
    return false;
}

void SimulatedSuitEngine::send(std::size_t index, double sampledS) {
    Node& node = m_nodes[index];
    const bool down = inDropout(index, sampledS); // the link is down: nothing reaches us
    transmit(index, protocol::FrameType::Sensor, node.frame, node.fragmentCounter, sampledS, down);
}

void SimulatedSuitEngine::transmit(std::size_t link, protocol::FrameType type,
                                   std::vector<protocol::RawSample>& samples,
                                   std::uint8_t& fragmentCounter, double sampledS, bool down) {
    const auto bytes = protocol::encodeFrame(type, samples);
    samples.clear();
    const auto notes = protocol::fragmentFrame(bytes, m_config.radio.attMtu, fragmentCounter);
    if (down) {
        return;
    }
    // A BLE link delivers its notifications in order: the fragments of a frame travel together
    // (one delay for the frame); frames can overtake each other only through the jitter, as they
    // do when a sink forwards them or a connection event is missed.
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double arrivalS =
        sampledS + m_config.radio.latencyS + unit(m_rng) * m_config.radio.jitterS;
    const auto arrivalUs = static_cast<std::int64_t>(std::llround(arrivalS * 1e6));
    const int copies = unit(m_rng) < m_config.radio.duplicateFraction ? 2 : 1;
    for (int c = 0; c < copies; ++c) {
        for (const auto& note : notes) {
            if (unit(m_rng) < m_config.radio.lossFraction) {
                continue;
            }
            m_inFlight.push_back({arrivalUs + c, m_sendOrder++, link, note});
            std::push_heap(m_inFlight.begin(), m_inFlight.end(),
                           [](const InFlight& a, const InFlight& b) { return heapLater(a, b); });
        }
    }
}

void SimulatedSuitEngine::deliver(const InFlight& packet, SampleBatch& out) {
    // Links 0..n-1 are the nodes' own, n.. the sinks'.
    const bool viaSink = packet.node >= m_nodes.size();
    protocol::FrameAssembler& assembler =
        viaSink ? m_sinks[packet.node - m_nodes.size()].assembler : m_nodes[packet.node].assembler;
    std::uint64_t& dropped =
        viaSink ? m_sinks[packet.node - m_nodes.size()].dropped : m_nodes[packet.node].dropped;
    const auto assembled = assembler.push(packet.bytes);
    if (assembled.previousLost) {
        m_codecDrops.add(protocol::DropReason::FragmentLost);
        ++dropped;
    }
    if (assembled.kind == protocol::FrameAssembler::Result::Kind::Dropped) {
        m_codecDrops.add(assembled.reason);
        ++dropped;
        return;
    }
    if (assembled.kind != protocol::FrameAssembler::Result::Kind::Frame) {
        return;
    }
    const auto frame = protocol::decodeFrame(assembled.frame);
    if (!frame) {
        m_codecDrops.add(frame.error());
        ++dropped;
        return;
    }
    const double arrivalS = static_cast<double>(packet.arrivalUs) * 1e-6;
    for (const auto& raw : frame->view()) {
        if (raw.nodeId == 0 || raw.nodeId > m_nodes.size()) {
            continue; // not one of ours (cannot happen with our encoder; a real sink may lie)
        }
        Node& node = m_nodes[raw.nodeId - 1U];
        if (node.lost) {
            node.lost = false;
            ++node.reconnects;
        }
        node.lastArrivalS = arrivalS;
        m_timeline.push(raw.nodeId, raw.sequence, raw.timestampUs,
                        protocol::toImuSample(raw, node.info), packet.arrivalUs, out);
    }
}

void SimulatedSuitEngine::advanceTo(double nowS, SampleBatch& out) {
    const std::size_t first = out.size();
    const double rateHz = m_config.sampleRateHz;
    const auto lastDue = static_cast<std::int64_t>(std::floor(nowS * rateHz + 1e-9));
    const auto framing = static_cast<std::size_t>(std::clamp(
        m_config.radio.samplesPerFrame, 1, static_cast<int>(protocol::kMaxSamplesPerFrame)));
    for (; m_nextSampleIndex <= lastDue; ++m_nextSampleIndex) {
        const double trueS = static_cast<double>(m_nextSampleIndex) / rateHz;
        if (m_pendingActivity && trueS >= m_pendingStartS - 1e-9) {
            startActivity(*m_pendingActivity, m_pendingStartS);
            m_pendingActivity.reset();
        }
        for (std::size_t i = 0; i < m_nodes.size(); ++i) {
            Node& node = m_nodes[i];
            const motion::ImuSample reading =
                m_activity.kind == SimulatedActivityKind::MagCalibration ? tumblingReading(i, trueS)
                : m_config.noise ? m_simulator.noisyReading(node.segment, trueS, m_noise)
                                 : m_simulator.exactReading(node.segment, trueS);
            protocol::RawSample raw = protocol::fromImuSample(reading, node.info);
            raw.sequence = static_cast<std::uint16_t>(node.firstSequence + m_nextSampleIndex);
            const double nodeUs =
                trueS * 1e6 * (1.0 + node.clockDriftPpm * 1e-6) + node.clockOffsetUs;
            raw.timestampUs =
                static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::llround(nodeUs)));
            if (m_sinks.empty()) {
                node.frame.push_back(raw);
                if (node.frame.size() >= framing) {
                    send(i, trueS);
                }
            } else if (!inDropout(i, trueS)) {
                // A sub-node out of range of its sink: its samples never reach the sink.
                m_sinks[i % m_sinks.size()].frame.push_back(raw);
            }
        }
        // Each sink forwards what it collected of this instant, 18 records a frame at most.
        for (std::size_t k = 0; k < m_sinks.size(); ++k) {
            Sink& sink = m_sinks[k];
            std::vector<protocol::RawSample> all;
            all.swap(sink.frame);
            for (std::size_t at = 0; at < all.size(); at += protocol::kMaxSamplesPerFrame) {
                const auto n = std::min(protocol::kMaxSamplesPerFrame, all.size() - at);
                sink.frame.assign(all.begin() + static_cast<std::ptrdiff_t>(at),
                                  all.begin() + static_cast<std::ptrdiff_t>(at + n));
                transmit(m_nodes.size() + k, protocol::FrameType::Sink, sink.frame,
                         sink.fragmentCounter, trueS, false);
            }
        }
    }
    const auto nowUs = static_cast<std::int64_t>(std::llround(nowS * 1e6));
    const auto later = [](const InFlight& a, const InFlight& b) {
        return heapLater(a, b);
    };
    while (!m_inFlight.empty() && m_inFlight.front().arrivalUs <= nowUs) {
        std::pop_heap(m_inFlight.begin(), m_inFlight.end(), later);
        const InFlight packet = std::move(m_inFlight.back());
        m_inFlight.pop_back();
        deliver(packet, out);
    }
    m_timeline.advance(nowUs, out);
    // A node silent for a quarter of a second (25 periods at 100 Hz) has lost its link.
    for (auto& node : m_nodes) {
        if (node.lastArrivalS >= 0.0 && nowS - node.lastArrivalS > 0.25) {
            node.lost = true;
        }
    }
    std::stable_sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
                     [](const motion::NodeSample& a, const motion::NodeSample& b) {
                         return a.sample.timeS < b.sample.timeS;
                     });
}

NodeStatusList SimulatedSuitEngine::status() const {
    NodeStatusList list;
    list.reserve(m_nodes.size());
    for (std::size_t i = 0; i < m_nodes.size(); ++i) {
        const Node& node = m_nodes[i];
        NodeStatus s;
        s.nodeId = node.info.nodeId;
        s.label = nodeLabel(s.nodeId, node.segment);
        s.state = node.lastArrivalS < 0.0 ? NodeLinkState::Connecting
                  : node.lost             ? NodeLinkState::Lost
                                          : NodeLinkState::Streaming;
        s.reconnects = node.reconnects;
        s.dropped = node.dropped;
        if (!m_sinks.empty()) {
            s.dropped += m_sinks[i % m_sinks.size()].dropped; // the sink's link is the node's
        }
        s.batteryPercent = 100;
        s.rssiDbm = -48 - static_cast<int>(i % 7); // a simulated, steady signal
        if (const NodeTimeline* t = m_timeline.node(s.nodeId)) {
            const auto& stats = t->stats();
            s.received = stats.received;
            s.missing = stats.missing;
            s.interpolated = stats.interpolated;
            s.dropped += stats.drops.total();
            s.lossFraction = stats.lossFraction();
        }
        list.push_back(s);
    }
    return list;
}

SimulatedSuit::SimulatedSuit(SimulatedSuitConfig config, QObject* parent)
    : SensorSource(parent)
    , m_config(std::move(config))
    , m_reach(m_config.simulator.reach)
    , m_timer(this) { // a child, so that it moves with the suit to the acquisition thread
    m_timer.setTimerType(Qt::PreciseTimer);
    m_timer.setInterval(m_config.tickIntervalMs);
    connect(&m_timer, &QTimer::timeout, this, &SimulatedSuit::emitDueSamples);
    m_blinkUntilMs.assign(m_config.segments.size(), -1);
    m_blinkClock.start();
    m_batch.reserve(1024);
}

SimulatedSuit::~SimulatedSuit() = default;

QString SimulatedSuit::description() const {
    return tr("Simulated sensor suit (%n nodes)", nullptr,
              static_cast<int>(m_config.segments.size()));
}

std::vector<NodeDescriptor> SimulatedSuit::nodes() const {
    std::vector<NodeDescriptor> result;
    for (std::size_t i = 0; i < m_config.segments.size(); ++i) {
        NodeDescriptor node;
        node.nodeId = static_cast<motion::NodeId>(i + 1);
        node.segment = m_config.segments[i];
        node.label = nodeLabel(node.nodeId, node.segment);
        result.push_back(node);
    }
    return result;
}

NodeStatusList SimulatedSuit::nodeStatus() const {
    const std::lock_guard lock(m_statusMutex);
    return m_status;
}

bool SimulatedSuit::identifyNode(motion::NodeId nodeId, int seconds) {
    if (nodeId == 0 || nodeId > m_config.segments.size()) {
        Q_EMIT errorOccurred(makeError(ErrorCode::NotFound,
                                       REHAB_TR_NOOP("rehab::acquisition::SimulatedSuit",
                                                     "The simulated suit has no node %1."),
                                       nodeId));
        return false;
    }
    // The simulated node decodes the command as firmware would: 1..30 s, else refused.
    protocol::ControlCommand command;
    command.opcode = protocol::ControlOpcode::Identify;
    command.identifySeconds = static_cast<std::uint8_t>(std::clamp(seconds, 0, 255));
    const auto bytes = protocol::encodeControl(command);
    const auto decoded = protocol::decodeControl(bytes);
    if (!decoded || seconds < 1 || seconds > 30) {
        Q_EMIT errorOccurred(makeError(ErrorCode::InvalidInput,
                                       REHAB_TR_NOOP("rehab::acquisition::SimulatedSuit",
                                                     "A node blinks for 1 to 30 seconds, not %1."),
                                       seconds));
        return false;
    }
    {
        const std::lock_guard lock(m_requestMutex);
        m_blinkUntilMs[nodeId - 1U] = m_blinkClock.elapsed() + 1000LL * decoded->identifySeconds;
    }
    Q_EMIT nodeIdentifying(nodeId, decoded->identifySeconds);
    return true;
}

bool SimulatedSuit::nodeBlinking(motion::NodeId nodeId) const {
    const std::lock_guard lock(m_requestMutex);
    return nodeId >= 1 && nodeId <= m_blinkUntilMs.size() &&
           m_blinkClock.elapsed() < m_blinkUntilMs[nodeId - 1U];
}

void SimulatedSuit::setActivity(const SimulatedActivity& activity) {
    {
        const std::lock_guard lock(m_requestMutex);
        m_activity = activity;
    }
    // Queued even on the suit's own thread, as before: the caller's code after this runs first.
    QMetaObject::invokeMethod(
        this, [this, activity] { applyActivity(activity); }, Qt::QueuedConnection);
}

void SimulatedSuit::applyActivity(const SimulatedActivity& activity) {
    m_requestedActivity = activity;
    if (m_engine) {
        Q_EMIT activityStarted(m_engine->setActivity(activity));
    }
}

void SimulatedSuit::setReach(double reach) {
    const double clamped = clampedReach(reach);
    m_reach.store(clamped);
    QMetaObject::invokeMethod(
        this,
        [this, clamped] {
            if (m_engine) {
                m_engine->setReach(clamped);
            }
        },
        Qt::QueuedConnection);
}

SimulatedActivity SimulatedSuit::activity() const {
    const std::lock_guard lock(m_requestMutex);
    return m_activity;
}

void SimulatedSuit::start() {
    if (state() == SourceState::Streaming) {
        return;
    }
    if (m_config.segments.empty() || !(m_config.sampleRateHz > 0.0) ||
        !(m_config.timeScale > 0.0)) {
        setState(SourceState::Failed);
        Q_EMIT errorOccurred(makeError(ErrorCode::InvalidInput,
                                       REHAB_TR_NOOP("rehab::acquisition::SimulatedSuit",
                                                     "The simulated suit needs at least one node, "
                                                     "a positive sampling rate and a positive "
                                                     "time scale.")));
        return;
    }
    if (m_config.segments.size() > 0xFFFE || m_config.radio.lossFraction < 0.0 ||
        m_config.radio.lossFraction >= 1.0 || m_config.radio.jitterS < 0.0 ||
        m_config.radio.latencyS < 0.0) {
        setState(SourceState::Failed);
        Q_EMIT errorOccurred(makeError(ErrorCode::InvalidInput,
                                       REHAB_TR_NOOP("rehab::acquisition::SimulatedSuit",
                                                     "The simulated radio needs a packet loss "
                                                     "below 100 % and non-negative latency and "
                                                     "jitter.")));
        return;
    }
    setState(SourceState::Streaming);
    beginStreaming();
}

void SimulatedSuit::beginStreaming() {
    SimulatedSuitConfig config = m_config;
    config.simulator.reach = m_reach.load();
    m_engine = std::make_unique<SimulatedSuitEngine>(std::move(config));
    if (m_requestedActivity) {
        Q_EMIT activityStarted(m_engine->setActivity(*m_requestedActivity));
    }
    m_ticks = 0;
    m_clock.start();
    m_timer.start();
    emitDueSamples();
}

void SimulatedSuit::stop() {
    if (state() != SourceState::Streaming) {
        return;
    }
    // On the suit's thread (a slot): nothing is emitted after this returns.
    m_timer.stop();
    setState(SourceState::Stopped);
}

void SimulatedSuit::emitDueSamples() {
    if (!m_engine) {
        return;
    }
    const double simulatedNowS =
        static_cast<double>(m_clock.nsecsElapsed()) * 1e-9 * m_config.timeScale;
    m_batch.clear();
    m_engine->advanceTo(simulatedNowS, m_batch);
    if (!m_batch.empty()) {
        Q_EMIT samplesReady(m_batch);
    }
    // The status is for people: five times a second is plenty.
    if (m_ticks++ %
            static_cast<std::uint64_t>(std::max(1, 200 / std::max(1, m_config.tickIntervalMs))) ==
        0) {
        NodeStatusList status = m_engine->status();
        {
            const std::lock_guard lock(m_statusMutex);
            m_status.swap(status);
        }
        Q_EMIT nodeStatusChanged();
    }
}

} // namespace rehab::acquisition
