// The reconnection state machine of one node.
#include "rehab/acquisition/node_connection.h"

#include <algorithm>

namespace rehab::acquisition {

NodeLink::~NodeLink() = default;

NodeConnection::NodeConnection(NodeLink* link, std::uint16_t rateHz, ReconnectPolicy policy,
                               QObject* parent)
    : QObject(parent)
    , m_link(link)
    , m_rateHz(rateHz)
    , m_policy(policy)
    // The timers are children, so that they move with the connection to another thread.
    , m_backoffTimer(this)
    , m_stallTimer(this)
    , m_connectTimer(this)
    , m_batteryTimer(this)
    , m_backoffMs(policy.firstBackoffMs) {
    m_link->setParent(this);
    m_backoffTimer.setSingleShot(true);
    m_stallTimer.setSingleShot(true);
    m_connectTimer.setSingleShot(true);
    connect(&m_backoffTimer, &QTimer::timeout, this, &NodeConnection::attemptReconnect);
    connect(&m_stallTimer, &QTimer::timeout, this,
            [this] { lose(tr("no data for %1 ms").arg(m_policy.stallTimeoutMs)); });
    connect(&m_connectTimer, &QTimer::timeout, this, [this] {
        lose(tr("connecting took longer than %1 s").arg(m_policy.connectTimeoutMs / 1000));
    });
    m_batteryTimer.setInterval(m_policy.batteryIntervalMs);
    connect(&m_batteryTimer, &QTimer::timeout, this, [this] {
        m_link->requestBattery();
        m_link->requestRssi();
    });
    connect(m_link, &NodeLink::ready, this, &NodeConnection::onReady);
    connect(m_link, &NodeLink::disconnected, this, &NodeConnection::onDisconnected);
    connect(m_link, &NodeLink::notification, this, &NodeConnection::onNotification);
    connect(m_link, &NodeLink::batteryRead, this, [this](int percent) {
        m_batteryPercent = percent;
        Q_EMIT statusChanged();
    });
    connect(m_link, &NodeLink::rssiRead, this, [this](int dBm) {
        m_rssiDbm = dBm;
        Q_EMIT statusChanged();
    });
}

void NodeConnection::setState(NodeLinkState state) {
    if (state == m_state) {
        return;
    }
    m_state = state;
    Q_EMIT stateChanged(state);
    Q_EMIT statusChanged();
}

void NodeConnection::connectToNode() {
    if (m_state == NodeLinkState::Connecting || m_state == NodeLinkState::Streaming ||
        m_state == NodeLinkState::Reconnecting) {
        return;
    }
    setState(m_everStreamed ? NodeLinkState::Reconnecting : NodeLinkState::Connecting);
    m_connectTimer.start(m_policy.connectTimeoutMs);
    m_link->open();
}

void NodeConnection::disconnectFromNode() {
    m_backoffTimer.stop();
    m_stallTimer.stop();
    m_connectTimer.stop();
    m_batteryTimer.stop();
    const bool wasUp = m_state != NodeLinkState::Disconnected;
    setState(NodeLinkState::Disconnected);
    if (wasUp) {
        m_link->close();
    }
}

void NodeConnection::onReady(const QByteArray& deviceInfo) {
    if (m_state != NodeLinkState::Connecting && m_state != NodeLinkState::Reconnecting) {
        return; // a late answer to an attempt that was already abandoned
    }
    m_connectTimer.stop();
    if (m_everStreamed) {
        ++m_reconnects;
    }
    m_everStreamed = true;
    m_failedAttempts = 0;
    m_backoffMs = m_policy.firstBackoffMs;
    Q_EMIT deviceInfoRead(deviceInfo);
    m_link->startStreaming(m_rateHz);
    m_link->requestBattery();
    m_link->requestRssi();
    m_batteryTimer.start();
    m_stallTimer.start(m_policy.stallTimeoutMs);
    setState(NodeLinkState::Streaming);
}

void NodeConnection::onNotification(const QByteArray& bytes) {
    if (m_state != NodeLinkState::Streaming) {
        return;
    }
    m_stallTimer.start(m_policy.stallTimeoutMs);
    Q_EMIT notification(bytes);
}

void NodeConnection::onDisconnected(const QString& reason) {
    if (m_state == NodeLinkState::Disconnected || m_state == NodeLinkState::Lost) {
        return;
    }
    lose(reason);
}

void NodeConnection::lose(const QString& reason) {
    m_lastError = reason;
    m_stallTimer.stop();
    m_connectTimer.stop();
    m_batteryTimer.stop();
    if (m_state == NodeLinkState::Connecting || m_state == NodeLinkState::Reconnecting) {
        ++m_failedAttempts;
    }
    const bool attemptFailed = m_state != NodeLinkState::Streaming;
    setState(NodeLinkState::Lost);
    m_link->close();
    // The first attempt after a loss comes quickly; each failed one doubles the wait, so a node
    // out of range does not keep the radio busy, and one back in range is found within seconds.
    if (attemptFailed) {
        m_backoffMs = std::min(m_backoffMs * 2, m_policy.maxBackoffMs);
    } else {
        m_backoffMs = m_policy.firstBackoffMs;
    }
    m_backoffTimer.start(m_backoffMs);
}

void NodeConnection::attemptReconnect() {
    if (m_state != NodeLinkState::Lost) {
        return;
    }
    setState(m_everStreamed ? NodeLinkState::Reconnecting : NodeLinkState::Connecting);
    m_connectTimer.start(m_policy.connectTimeoutMs);
    m_link->open();
}

} // namespace rehab::acquisition
