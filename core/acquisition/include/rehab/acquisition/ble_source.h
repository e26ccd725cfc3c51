// Bluetooth LE nodes as a sensor source: scans for RehabMotion sensor and sink nodes (by their
// service UUIDs), WitMotion BWT901BLE and Movella DOT devices, connects to every one found, keeps
// each link up for the whole session (NodeConnection reconnects with backoff), decodes the
// notifications and puts the samples on one timeline. With no Bluetooth adapter it says so in a
// sentence the user can act on; the simulated suit and replay work without one. No Qt Bluetooth
// type appears here.
#pragma once

#include "rehab/acquisition/node_connection.h"
#include "rehab/acquisition/node_protocol.h"
#include "rehab/acquisition/sensor_source.h"
#include "rehab/acquisition/timeline.h"

#include <QElapsedTimer>
#include <QTimer>
#include <memory>
#include <mutex>
#include <vector>

class QBluetoothDeviceDiscoveryAgent;

namespace rehab::acquisition {

struct BleSourceConfig {
    std::uint16_t sampleRateHz = 100; ///< 50, 100 or 200
    /// The segment of each node id (from the session's setup). Nodes not listed still stream and
    /// show in the status; the pipeline ignores them until they are assigned.
    std::vector<NodeDescriptor> nodes;
    bool scan = true;               ///< false: only the links given to attach()
    int discoveryTimeoutMs = 10000; ///< how long a scan runs
    bool includeWitMotion = true;
    bool includeMovellaDot = true;
    /// WitMotion and Movella DOT devices carry no node id: they get ids from this one upwards, in
    /// the order found.
    motion::NodeId firstWitMotionNodeId = 101;
    ReconnectPolicy reconnect;
    /// 0: every notification's samples go to the pipeline at once (the lowest latency); more:
    /// they are collected and sent this often. Gaps are declared on a 10 ms timer either way.
    int batchIntervalMs = 0;
};

/// Lives on one thread (the session's acquisition thread) with every Bluetooth object it makes:
/// the discovery agent and the links' controllers are created by start() and attach() there.
/// description(), isSimulated(), nodes() and nodeStatus() read a snapshot when called from
/// another thread (refreshed on every status change and ten times a second while streaming).
class BleSource : public SensorSource {
    Q_OBJECT
public:
    enum class Protocol { RehabSensor, RehabSink, WitMotion, MovellaDot };

    explicit BleSource(BleSourceConfig config, QObject* parent = nullptr);
    ~BleSource() override;

    QString description() const override;
    /// True once a node has said in its device info that it is simulated (sensor type 0x7F: the
    /// simulated suit's nodes and the BlueZ look-alike's), so that its data is labelled so.
    bool isSimulated() const override;
    /// The configured nodes, then every node found that the configuration does not list
    /// (WitMotion and Movella DOT sensors from firstWitMotionNodeId, nodes outside the setup),
    /// unassigned.
    std::vector<NodeDescriptor> nodes() const override;
    double sampleRateHz() const override { return m_config.sampleRateHz; }
    NodeStatusList nodeStatus() const override;
    /// Sends the identify command (0x05) to the node's link; a Movella DOT blinks for its fixed
    /// 10 s; WitMotion sensors cannot blink.
    bool identifyNode(motion::NodeId nodeId, int seconds) override;

    /// Adds a link the scan did not find (a known device, or a fake one in tests); takes
    /// ownership. While streaming it is connected at once.
    void attach(NodeLink* link, Protocol protocol);
    /// Payloads dropped by the decoders, by reason (all links).
    const protocol::DropCounters& codecDrops() const { return m_codecDrops; }
    const Timeline& timeline() const { return m_timeline; }
    std::size_t linkCount() const { return m_peers.size(); }

public Q_SLOTS:
    void start() override;
    void stop() override;

private:
    struct Peer;
    void startScan();
    /// Scans again (if the source scans at all and no scan runs) after a node was lost.
    void rescan();
    void onNotification(Peer& peer, const QByteArray& bytes);
    void decode(Peer& peer, const QByteArray& bytes, std::int64_t arrivalUs);
    void decodeWitMotion(Peer& peer, const QByteArray& bytes, std::int64_t arrivalUs);
    void decodeMovellaDot(Peer& peer, const QByteArray& bytes, std::int64_t arrivalUs);
    void onDeviceInfo(Peer& peer, const QByteArray& bytes);
    void flush();
    std::int64_t nowUs() const;
    bool onOwnThread() const;
    std::vector<NodeDescriptor> currentNodes() const;
    NodeStatusList currentStatus() const;
    bool currentlySimulated() const;
    /// Refreshes the snapshot other threads read (the source's thread).
    void publishSnapshot();

    BleSourceConfig m_config;
    std::vector<std::unique_ptr<Peer>> m_peers;
    QBluetoothDeviceDiscoveryAgent* m_agent = nullptr;
    QElapsedTimer m_clock; ///< the session clock: arrival times are measured on it
    QTimer m_flushTimer;
    Timeline m_timeline;
    SampleBatch m_pending;
    protocol::DropCounters m_codecDrops;
    motion::NodeId m_nextWitMotionId;
    bool m_failedDuringStart = false;
    bool m_inStart = false;    ///< inside start(): a scan error there fails the source
    bool m_rescanning = false; ///< the running scan looks for lost nodes; its errors are not fatal
    std::uint64_t m_flushCount = 0;
    struct Snapshot {
        std::vector<NodeDescriptor> nodes;
        NodeStatusList status;
        bool simulated = false;
        int linkCount = 0;
    };
    mutable std::mutex m_snapshotMutex;
    Snapshot m_snapshot;
};

} // namespace rehab::acquisition
