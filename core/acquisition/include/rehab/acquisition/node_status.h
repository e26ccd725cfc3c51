// What the workstation shows about each node while it streams: its link state, packet loss and
// battery. A plain value: sources hand out copies (snapshots) that the UI polls, plus a signal
// when something changed.
#pragma once

#include "rehab/motion/imu_sample.h"

#include <QMetaType>
#include <QString>
#include <cstdint>
#include <vector>

namespace rehab::acquisition {

enum class NodeLinkState : std::uint8_t {
    Discovered,   ///< seen by the scan, not connected yet
    Connecting,   ///< connecting, discovering services, enabling notifications
    Streaming,    ///< samples arriving
    Lost,         ///< the link dropped (or nothing arrived for a while); reconnection pending
    Reconnecting, ///< connecting again after a loss
    Disconnected, ///< given up or stopped
};

/// A word for the user ("streaming", "lost", ...), translated by the caller's context.
QString linkStateName(NodeLinkState state);

struct NodeStatus {
    motion::NodeId nodeId = 0;
    QString label;
    NodeLinkState state = NodeLinkState::Discovered;
    std::uint64_t received = 0;     ///< samples that arrived and were accepted
    std::uint64_t missing = 0;      ///< samples that never arrived
    std::uint64_t interpolated = 0; ///< of the missing, filled into short gaps
    std::uint64_t dropped = 0;      ///< payloads dropped (malformed, duplicate, late)
    double lossFraction = 0.0;      ///< missing / expected, 0..1
    int batteryPercent = -1;        ///< -1: unknown
    int rssiDbm = 0;                ///< 0: unknown
    int reconnects = 0;             ///< how often the link came back after a loss
};

using NodeStatusList = std::vector<NodeStatus>;

} // namespace rehab::acquisition

Q_DECLARE_METATYPE(rehab::acquisition::NodeStatusList)
