// Bluetooth LE discovery, connections and the decoding of their notifications.
#include "rehab/acquisition/ble_source.h"

#include "qt_node_link.h"
#include "rehab/acquisition/movella_dot_protocol.h"
#include "rehab/acquisition/witmotion_protocol.h"

#include <QBluetoothDeviceDiscoveryAgent>
#include <QBluetoothLocalDevice>
#include <QThread>
#include <algorithm>

namespace rehab::acquisition {

namespace {
protocol::Bytes bytesOf(const QByteArray& a) {
    return {reinterpret_cast<const std::uint8_t*>(a.constData()),
            static_cast<std::size_t>(a.size())};
}
/// A Movella DOT by what it advertises: the name the specification gives for its firmware
/// ("Movella DOT" from 2.x, "Xsens DOT" before, section 1.4), or its measurement service, or
/// Movella's company identifier on a device whose name the scan did not get.
bool isMovellaDot(const QBluetoothDeviceInfo& device) {
    const QString name = device.name();
    return name.startsWith(QStringLiteral("Movella DOT"), Qt::CaseInsensitive) ||
           name.startsWith(QStringLiteral("Xsens DOT"), Qt::CaseInsensitive) ||
           device.serviceUuids().contains(uuid(movella_dot::kMeasurementServiceUuid)) ||
           (name.isEmpty() && device.manufacturerIds().contains(movella_dot::kCompanyId));
}
TimelineConfig timelineFor(const BleSourceConfig& config) {
    TimelineConfig t;
    t.sampleRateHz = config.sampleRateHz;
    return t;
}
} // namespace

struct BleSource::Peer {
    NodeConnection* connection = nullptr; // a child of the source
    Protocol protocol = Protocol::RehabSensor;
    protocol::FrameAssembler assembler;
    protocol::DeviceInfo info;
    bool haveInfo = false;
    std::vector<motion::NodeId> nodeIds; ///< the nodes seen on this link (a sink has several)
    std::uint64_t dropped = 0;
    // WitMotion and Movella DOT: no node id; WitMotion no counters or clock either
    motion::NodeId witNodeId = 0;
    movella_dot::TimestampUnwrapper dotClock;
    std::uint16_t witSequence = 0;
    std::array<std::int16_t, 3> witMag{};

    /// True when the id is new on this link.
    bool sawNode(motion::NodeId id) {
        if (std::find(nodeIds.begin(), nodeIds.end(), id) == nodeIds.end()) {
            nodeIds.push_back(id);
            return true;
        }
        return false;
    }
};

BleSource::BleSource(BleSourceConfig config, QObject* parent)
    : SensorSource(parent)
    , m_config(std::move(config))
    , m_flushTimer(this) // a child, so that it moves with the source to another thread
    , m_timeline(timelineFor(m_config))
    , m_nextWitMotionId(m_config.firstWitMotionNodeId) {
    m_flushTimer.setInterval(m_config.batchIntervalMs > 0 ? m_config.batchIntervalMs : 10);
    connect(&m_flushTimer, &QTimer::timeout, this, &BleSource::flush);
    m_pending.reserve(1024);
    m_snapshot.nodes = m_config.nodes;
}

BleSource::~BleSource() = default;

QString BleSource::description() const {
    int links = 0;
    if (onOwnThread()) {
        links = static_cast<int>(m_peers.size());
    } else {
        const std::lock_guard lock(m_snapshotMutex);
        links = m_snapshot.linkCount;
    }
    return tr("Bluetooth LE nodes (%n connected)", nullptr, links);
}

bool BleSource::onOwnThread() const {
    return QThread::currentThread() == thread();
}

bool BleSource::isSimulated() const {
    if (onOwnThread()) {
        return currentlySimulated();
    }
    const std::lock_guard lock(m_snapshotMutex);
    return m_snapshot.simulated;
}

bool BleSource::currentlySimulated() const {
    return std::any_of(m_peers.begin(), m_peers.end(), [](const std::unique_ptr<Peer>& p) {
        return p->haveInfo && p->info.sensorType == protocol::SensorType::Simulated;
    });
}

void BleSource::publishSnapshot() {
    Snapshot fresh;
    fresh.nodes = currentNodes();
    fresh.status = currentStatus();
    fresh.simulated = currentlySimulated();
    fresh.linkCount = static_cast<int>(m_peers.size());
    const std::lock_guard lock(m_snapshotMutex);
    std::swap(m_snapshot, fresh);
}

std::int64_t BleSource::nowUs() const {
    return m_clock.isValid() ? m_clock.nsecsElapsed() / 1000 : 0;
}

void BleSource::attach(NodeLink* link, Protocol protocol) {
    auto peer = std::make_unique<Peer>();
    peer->protocol = protocol;
    // A DOT streams at its own output rate, whatever the session's.
    const std::uint16_t rateHz =
        protocol == Protocol::MovellaDot ? movella_dot::kStreamingRateHz : m_config.sampleRateHz;
    peer->connection = new NodeConnection(link, rateHz, m_config.reconnect, this);
    if (protocol == Protocol::WitMotion || protocol == Protocol::MovellaDot) {
        peer->witNodeId = m_nextWitMotionId++;
        peer->info = protocol::DeviceInfo::mpu9150(peer->witNodeId, rateHz);
        peer->sawNode(peer->witNodeId);
        m_timeline.addNode(peer->witNodeId, rateHz);
    }
    Peer* p = peer.get();
    connect(peer->connection, &NodeConnection::notification, this,
            [this, p](const QByteArray& bytes) { onNotification(*p, bytes); });
    connect(peer->connection, &NodeConnection::deviceInfoRead, this,
            [this, p](const QByteArray& bytes) { onDeviceInfo(*p, bytes); });
    connect(peer->connection, &NodeConnection::stateChanged, this, [this, p](NodeLinkState s) {
        if (s == NodeLinkState::Lost) {
            // A fragment in flight when the link dropped is gone with it.
            p->assembler.reset();
            rescan();
        }
    });
    connect(peer->connection, &NodeConnection::statusChanged, this, [this] {
        publishSnapshot();
        Q_EMIT nodeStatusChanged();
    });
    m_peers.push_back(std::move(peer));
    if (state() == SourceState::Streaming) {
        p->connection->connectToNode();
    }
    publishSnapshot();
    Q_EMIT nodeStatusChanged();
}

void BleSource::start() {
    if (state() == SourceState::Streaming) {
        return;
    }
    if (!protocol::isValidRateHz(m_config.sampleRateHz)) {
        setState(SourceState::Failed);
        Q_EMIT errorOccurred(
            makeError(ErrorCode::InvalidInput,
                      REHAB_TR_NOOP("rehab::acquisition::BleSource",
                                    "Bluetooth nodes sample at 50, 100 or 200 Hz, not %1 Hz."),
                      m_config.sampleRateHz));
        return;
    }
    m_clock.start();
    m_failedDuringStart = false;
    if (m_config.scan) {
        m_inStart = true;
        startScan();
        m_inStart = false;
        if (m_failedDuringStart) {
            return;
        }
    }
    setState(SourceState::Streaming);
    m_flushTimer.start();
    for (auto& peer : m_peers) {
        peer->connection->connectToNode();
    }
}

void BleSource::startScan() {
    if (m_agent == nullptr) {
        m_agent = new QBluetoothDeviceDiscoveryAgent(this);
        // Connected before start(): without an adapter the error comes from inside start().
        connect(m_agent, &QBluetoothDeviceDiscoveryAgent::errorOccurred, this,
                [this](QBluetoothDeviceDiscoveryAgent::Error error) {
                    Error message;
                    switch (error) {
                    case QBluetoothDeviceDiscoveryAgent::PoweredOffError:
                        message = makeError(
                            ErrorCode::Device,
                            REHAB_TR_NOOP("rehab::acquisition::BleSource",
                                          "Bluetooth is switched off. Switch it on to use the "
                                          "sensor nodes; the simulated suit and replay work "
                                          "without it."));
                        break;
                    case QBluetoothDeviceDiscoveryAgent::InputOutputError:
                    case QBluetoothDeviceDiscoveryAgent::InvalidBluetoothAdapterError:
                        message = makeError(
                            ErrorCode::Device,
                            REHAB_TR_NOOP("rehab::acquisition::BleSource",
                                          "No Bluetooth adapter was found (%1). Plug in or enable "
                                          "a Bluetooth LE adapter to use the sensor nodes; the "
                                          "simulated suit and replay work without one."),
                            m_agent->errorString());
                        break;
                    case QBluetoothDeviceDiscoveryAgent::MissingPermissionsError:
                        message = makeError(
                            ErrorCode::Device,
                            REHAB_TR_NOOP("rehab::acquisition::BleSource",
                                          "This program may not use Bluetooth. Allow it in the "
                                          "system's privacy settings."));
                        break;
                    default:
                        message = makeError(ErrorCode::Device,
                                            REHAB_TR_NOOP("rehab::acquisition::BleSource",
                                                          "The Bluetooth scan failed: %1"),
                                            m_agent->errorString());
                        break;
                    }
                    if (m_rescanning || (!m_inStart && !m_peers.empty())) {
                        // A scan failed after nodes were found (the adapter was switched off,
                        // say): the links keep retrying, the next loss scans again, and the
                        // session goes on.
                        m_rescanning = false;
                        return;
                    }
                    m_failedDuringStart = true;
                    m_flushTimer.stop();
                    for (auto& peer : m_peers) {
                        peer->connection->disconnectFromNode();
                    }
                    setState(SourceState::Failed);
                    Q_EMIT errorOccurred(message);
                });
        connect(m_agent, &QBluetoothDeviceDiscoveryAgent::deviceDiscovered, this,
                [this](const QBluetoothDeviceInfo& device) {
                    if (!(device.coreConfigurations() &
                          QBluetoothDeviceInfo::LowEnergyCoreConfiguration)) {
                        return;
                    }
                    const auto services = device.serviceUuids();
                    const QString name = device.name();
                    LinkProtocol linkProtocol;
                    Protocol kind;
                    if (services.contains(uuid(protocol::kSinkServiceUuid))) {
                        linkProtocol = LinkProtocol::RehabSink;
                        kind = Protocol::RehabSink;
                    } else if (services.contains(uuid(protocol::kSensorServiceUuid))) {
                        linkProtocol = LinkProtocol::RehabSensor;
                        kind = Protocol::RehabSensor;
                    } else if (m_config.includeWitMotion &&
                               (services.contains(uuid(witmotion::kServiceUuid)) ||
                                name.startsWith(QStringLiteral("WT901")) ||
                                name.startsWith(QStringLiteral("BWT901")))) {
                        // Many WitMotion units advertise their name but not the service.
                        linkProtocol = LinkProtocol::WitMotion;
                        kind = Protocol::WitMotion;
                    } else if (m_config.includeMovellaDot && isMovellaDot(device)) {
                        linkProtocol = LinkProtocol::MovellaDot;
                        kind = Protocol::MovellaDot;
                    } else {
                        return;
                    }
                    const QString deviceName = QtNodeLink::deviceNameOf(device);
                    for (const auto& peer : m_peers) {
                        if (peer->connection->link().deviceName() == deviceName) {
                            // already known: keep what the scan says now (its RSSI)
                            if (auto* link = qobject_cast<QtNodeLink*>(&peer->connection->link())) {
                                link->updateDevice(device);
                            }
                            return;
                        }
                    }
                    attach(new QtNodeLink(device, linkProtocol), kind);
                });
        connect(m_agent, &QBluetoothDeviceDiscoveryAgent::finished, this, [this] {
            m_rescanning = false;
            if (m_peers.empty() && state() == SourceState::Streaming) {
                Q_EMIT errorOccurred(makeError(
                    ErrorCode::NotFound,
                    REHAB_TR_NOOP("rehab::acquisition::BleSource",
                                  "No sensor nodes were found. Switch the nodes on, keep them "
                                  "within a few metres, and start again.")));
            }
        });
    }
    m_agent->setLowEnergyDiscoveryTimeout(m_config.discoveryTimeoutMs);
    m_agent->start(QBluetoothDeviceDiscoveryAgent::LowEnergyMethod);
}

void BleSource::rescan() {
    // BlueZ forgets a device that has been out of reach for a while (its object leaves the bus)
    // and connects only to devices it knows; a scan while a node is lost lets it find the node
    // again when it comes back.
    if (!m_config.scan || m_agent == nullptr || m_agent->isActive() ||
        state() != SourceState::Streaming) {
        return;
    }
    m_rescanning = true;
    m_agent->start(QBluetoothDeviceDiscoveryAgent::LowEnergyMethod);
}

void BleSource::stop() {
    if (state() != SourceState::Streaming) {
        return;
    }
    if (m_agent != nullptr && m_agent->isActive()) {
        m_agent->stop();
    }
    for (auto& peer : m_peers) {
        peer->connection->disconnectFromNode();
    }
    flush();
    m_flushTimer.stop();
    setState(SourceState::Stopped);
}

void BleSource::onDeviceInfo(Peer& peer, const QByteArray& bytes) {
    if (peer.protocol == Protocol::WitMotion) {
        return;
    }
    if (peer.protocol == Protocol::MovellaDot) {
        // Only to tell the look-alike's simulated DOTs from real ones; the samples need nothing.
        const auto info = movella_dot::decodeDeviceInfo(bytesOf(bytes));
        peer.haveInfo = info.has_value();
        peer.info.sensorType = info && info->productCode == movella_dot::kSimulatedProductCode
                                   ? protocol::SensorType::Simulated
                                   : protocol::DeviceInfo{}.sensorType;
        publishSnapshot();
        return;
    }
    const auto info = protocol::decodeDeviceInfo(bytesOf(bytes));
    if (!info) {
        const std::string reason(info.error());
        Q_EMIT errorOccurred(makeError(ErrorCode::Device,
                                       REHAB_TR_NOOP("rehab::acquisition::BleSource",
                                                     "%1 sent unusable device information (%2); "
                                                     "its samples are ignored."),
                                       peer.connection->link().deviceName(), reason));
        peer.haveInfo = false;
        return;
    }
    peer.info = *info;
    peer.haveInfo = true;
    if (peer.protocol == Protocol::RehabSensor) {
        peer.sawNode(info->nodeId);
    }
    publishSnapshot();
}

void BleSource::onNotification(Peer& peer, const QByteArray& bytes) {
    decode(peer, bytes, nowUs());
    if (m_config.batchIntervalMs <= 0 && !m_pending.empty()) {
        flush();
    }
}

void BleSource::decodeWitMotion(Peer& peer, const QByteArray& bytes, std::int64_t arrivalUs) {
    std::vector<witmotion::Frame> frames;
    protocol::DropCounters drops;
    witmotion::decodeNotification(bytesOf(bytes), frames, drops);
    m_codecDrops.merge(drops);
    peer.dropped += drops.total();
    for (const auto& f : frames) {
        if (f.kind == witmotion::Frame::Kind::Register) {
            if (f.registers.firstRegister == witmotion::kRegisterMagX) {
                peer.witMag = {f.registers.values[0], f.registers.values[1], f.registers.values[2]};
            }
            continue;
        }
        // No node clock: the arrival time is the timestamp, a counter the sequence.
        m_timeline.push(peer.witNodeId, peer.witSequence++,
                        static_cast<std::uint32_t>(arrivalUs & 0xFFFFFFFF),
                        witmotion::toImuSample(f.data, peer.witMag), arrivalUs, m_pending);
    }
}

void BleSource::decodeMovellaDot(Peer& peer, const QByteArray& bytes, std::int64_t arrivalUs) {
    const auto m = movella_dot::decodePayload(movella_dot::kStreamingMode, bytesOf(bytes));
    if (!m) {
        m_codecDrops.add(m.error());
        ++peer.dropped;
        return;
    }
    // The sensor's clock stamps every sample; it counts none, so the counter is the time in
    // periods (the timeline unwraps both again and checks them against each other).
    const std::int64_t us = peer.dotClock.unwrap(m->timestampUs);
    m_timeline.push(peer.witNodeId, movella_dot::sequenceOf(us, movella_dot::kStreamingRateHz),
                    m->timestampUs, movella_dot::toImuSample(*m), arrivalUs, m_pending);
}

void BleSource::decode(Peer& peer, const QByteArray& bytes, std::int64_t arrivalUs) {
    if (peer.protocol == Protocol::WitMotion) {
        decodeWitMotion(peer, bytes, arrivalUs);
        return;
    }
    if (peer.protocol == Protocol::MovellaDot) {
        decodeMovellaDot(peer, bytes, arrivalUs);
        return;
    }
    if (!peer.haveInfo) {
        ++peer.dropped;
        return; // no scales to interpret the counts with
    }
    const auto assembled = peer.assembler.push(bytesOf(bytes));
    if (assembled.previousLost) {
        m_codecDrops.add(protocol::DropReason::FragmentLost);
        ++peer.dropped;
    }
    if (assembled.kind == protocol::FrameAssembler::Result::Kind::Dropped) {
        m_codecDrops.add(assembled.reason);
        ++peer.dropped;
        return;
    }
    if (assembled.kind != protocol::FrameAssembler::Result::Kind::Frame) {
        return;
    }
    const auto frame = protocol::decodeFrame(assembled.frame);
    if (!frame) {
        m_codecDrops.add(frame.error());
        ++peer.dropped;
        return;
    }
    const bool expectedType =
        (peer.protocol == Protocol::RehabSink) == (frame->type == protocol::FrameType::Sink);
    if (!expectedType || (frame->type == protocol::FrameType::Sensor &&
                          frame->samples[0].nodeId != peer.info.nodeId)) {
        m_codecDrops.add(protocol::DropReason::MixedNodesInSensorFrame);
        ++peer.dropped;
        return;
    }
    for (const auto& raw : frame->view()) {
        if (peer.sawNode(raw.nodeId)) {
            publishSnapshot(); // a sink's sub-node, new to the other threads' view
        }
        m_timeline.push(raw.nodeId, raw.sequence, raw.timestampUs,
                        protocol::toImuSample(raw, peer.info), arrivalUs, m_pending);
    }
}

void BleSource::flush() {
    // The loss counters move on with every sample: other threads see them ten times a second.
    if (++m_flushCount % 10 == 0) {
        publishSnapshot();
    }
    m_timeline.advance(nowUs(), m_pending);
    if (m_pending.empty()) {
        return;
    }
    std::stable_sort(m_pending.begin(), m_pending.end(),
                     [](const motion::NodeSample& a, const motion::NodeSample& b) {
                         return a.sample.timeS < b.sample.timeS;
                     });
    // Receivers take the batch by reference (the session's queue copies it into its ring), so
    // the buffer is kept for the next batch rather than reallocated.
    Q_EMIT samplesReady(m_pending);
    m_pending.clear();
}

std::vector<NodeDescriptor> BleSource::nodes() const {
    if (onOwnThread()) {
        return currentNodes();
    }
    const std::lock_guard lock(m_snapshotMutex);
    return m_snapshot.nodes;
}

std::vector<NodeDescriptor> BleSource::currentNodes() const {
    std::vector<NodeDescriptor> result = m_config.nodes;
    for (const auto& peer : m_peers) {
        for (const auto id : peer->nodeIds) {
            const bool listed =
                std::any_of(result.begin(), result.end(),
                            [id](const NodeDescriptor& n) { return n.nodeId == id; });
            if (!listed) {
                NodeDescriptor found;
                found.nodeId = id;
                found.label = peer->connection->link().deviceName();
                found.assigned = false;
                result.push_back(found);
            }
        }
    }
    return result;
}

bool BleSource::identifyNode(motion::NodeId nodeId, int seconds) {
    if (seconds < 1 || seconds > 30) {
        Q_EMIT errorOccurred(makeError(ErrorCode::InvalidInput,
                                       REHAB_TR_NOOP("rehab::acquisition::BleSource",
                                                     "A node blinks for 1 to 30 seconds, not %1."),
                                       seconds));
        return false;
    }
    for (const auto& peer : m_peers) {
        if (std::find(peer->nodeIds.begin(), peer->nodeIds.end(), nodeId) == peer->nodeIds.end()) {
            continue;
        }
        if (peer->protocol == Protocol::WitMotion) {
            Q_EMIT errorOccurred(makeError(ErrorCode::Unsupported,
                                           REHAB_TR_NOOP("rehab::acquisition::BleSource",
                                                         "WitMotion sensors have no light to "
                                                         "blink; find node %1 by moving it and "
                                                         "watching its row."),
                                           nodeId));
            return false;
        }
        std::vector<std::uint8_t> bytes;
        int blinkSeconds = seconds;
        if (peer->protocol == Protocol::MovellaDot) {
            bytes = movella_dot::identifyCommand();
            blinkSeconds = movella_dot::kIdentifySeconds; // the sensor's own, not settable
        } else {
            protocol::ControlCommand command;
            command.opcode = protocol::ControlOpcode::Identify;
            command.identifySeconds = static_cast<std::uint8_t>(seconds);
            bytes = protocol::encodeControl(command);
        }
        const QByteArray payload(reinterpret_cast<const char*>(bytes.data()),
                                 static_cast<qsizetype>(bytes.size()));
        if (!peer->connection->link().sendControl(payload)) {
            Q_EMIT errorOccurred(makeError(ErrorCode::Device,
                                           REHAB_TR_NOOP("rehab::acquisition::BleSource",
                                                         "Node %1 is not connected; it can blink "
                                                         "once it streams."),
                                           nodeId));
            return false;
        }
        Q_EMIT nodeIdentifying(nodeId, blinkSeconds);
        return true;
    }
    Q_EMIT errorOccurred(makeError(
        ErrorCode::NotFound,
        REHAB_TR_NOOP("rehab::acquisition::BleSource", "Node %1 has not been found yet."), nodeId));
    return false;
}

NodeStatusList BleSource::nodeStatus() const {
    if (onOwnThread()) {
        return currentStatus();
    }
    const std::lock_guard lock(m_snapshotMutex);
    return m_snapshot.status;
}

NodeStatusList BleSource::currentStatus() const {
    NodeStatusList list;
    for (const auto& peer : m_peers) {
        const NodeConnection& c = *peer->connection;
        const auto add = [&](motion::NodeId id) {
            NodeStatus s;
            s.nodeId = id;
            s.label = peer->connection->link().deviceName();
            for (const auto& n : m_config.nodes) {
                if (n.nodeId == id && !n.label.isEmpty()) {
                    s.label = n.label;
                }
            }
            s.state = c.state();
            s.batteryPercent = c.batteryPercent();
            s.rssiDbm = c.rssiDbm();
            s.reconnects = c.reconnects();
            s.dropped = peer->dropped;
            if (const NodeTimeline* t = m_timeline.node(id)) {
                s.received = t->stats().received;
                s.missing = t->stats().missing;
                s.interpolated = t->stats().interpolated;
                s.dropped += t->stats().drops.total();
                s.lossFraction = t->stats().lossFraction();
            }
            list.push_back(s);
        };
        if (peer->nodeIds.empty()) {
            add(0); // connected, id not known yet
        }
        for (const auto id : peer->nodeIds) {
            add(id);
        }
    }
    return list;
}

} // namespace rehab::acquisition
