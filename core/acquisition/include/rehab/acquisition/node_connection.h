// One node's link and the state machine that keeps it up for a whole session: connect, start
// streaming, notice a loss (the link drops or falls silent), wait, reconnect with a growing
// backoff, and carry on, without stopping the session. The link itself is behind NodeLink, an
// interface between this state machine and QLowEnergyController, so the state machine is tested
// with a fake link and driven in the workstation by the real one.
#pragma once

#include "rehab/acquisition/node_status.h"

#include <QByteArray>
#include <QObject>
#include <QString>
#include <QTimer>
#include <cstdint>

namespace rehab::acquisition {

/// A connection to one device. open() connects, discovers the services and characteristics and
/// enables notifications, then emits ready() with what the device says about itself (the
/// RehabMotion device info bytes; empty for devices that have none) or disconnected() if any step
/// fails. startStreaming() asks for the sampling rate and starts the stream. A link may be opened
/// again after it was closed or lost.
class NodeLink : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    ~NodeLink() override;

    /// What identifies the device to the user (its Bluetooth address or platform id, or name).
    virtual QString deviceName() const = 0;
    virtual void open() = 0;
    virtual void close() = 0;
    virtual void startStreaming(std::uint16_t rateHz) = 0;
    /// Answers with batteryRead() / rssiRead() when the device or platform can tell.
    virtual void requestBattery() = 0;
    virtual void requestRssi() = 0;
    /// Writes a control command (docs/protocol.md) to the device; false for a link that cannot
    /// (not open, or a device family without that characteristic).
    virtual bool sendControl(const QByteArray& bytes) {
        static_cast<void>(bytes);
        return false;
    }

Q_SIGNALS:
    void ready(const QByteArray& deviceInfo);
    void notification(const QByteArray& bytes);
    void batteryRead(int percent);
    void rssiRead(int dBm);
    /// The link went down or could not be brought up; `reason` is for the log and the user.
    void disconnected(const QString& reason);
};

struct ReconnectPolicy {
    int firstBackoffMs = 250;      ///< wait before the first reconnection attempt
    int maxBackoffMs = 8000;       ///< the wait doubles per failed attempt up to this
    int stallTimeoutMs = 1000;     ///< streaming but silent this long: the link counts as lost
    int connectTimeoutMs = 15000;  ///< opening that takes longer is abandoned and retried
    int batteryIntervalMs = 60000; ///< how often battery and RSSI are read while streaming
};

class NodeConnection : public QObject {
    Q_OBJECT
public:
    /// Takes ownership of the link (it becomes a child).
    NodeConnection(NodeLink* link, std::uint16_t rateHz, ReconnectPolicy policy,
                   QObject* parent = nullptr);

    NodeLinkState state() const { return m_state; }
    NodeLink& link() { return *m_link; }
    int reconnects() const { return m_reconnects; }
    /// The wait before the next reconnection attempt (grows while attempts fail).
    int nextBackoffMs() const { return m_backoffMs; }
    int failedAttempts() const { return m_failedAttempts; }
    int batteryPercent() const { return m_batteryPercent; }
    int rssiDbm() const { return m_rssiDbm; }
    QString lastError() const { return m_lastError; }

public Q_SLOTS:
    void connectToNode();
    /// Ends the connection for good (the session stops); no reconnection follows.
    void disconnectFromNode();

Q_SIGNALS:
    void stateChanged(rehab::acquisition::NodeLinkState state);
    /// Passes on the link's notifications while streaming.
    void notification(const QByteArray& bytes);
    void deviceInfoRead(const QByteArray& deviceInfo);
    void statusChanged();

private:
    void setState(NodeLinkState state);
    void onReady(const QByteArray& deviceInfo);
    void onDisconnected(const QString& reason);
    void onNotification(const QByteArray& bytes);
    void lose(const QString& reason);
    void attemptReconnect();

    NodeLink* m_link;
    std::uint16_t m_rateHz;
    ReconnectPolicy m_policy;
    NodeLinkState m_state = NodeLinkState::Discovered;
    QTimer m_backoffTimer;
    QTimer m_stallTimer;
    QTimer m_connectTimer;
    QTimer m_batteryTimer;
    int m_backoffMs;
    int m_failedAttempts = 0;
    int m_reconnects = 0;
    bool m_everStreamed = false;
    int m_batteryPercent = -1;
    int m_rssiDbm = 0;
    QString m_lastError;
};

} // namespace rehab::acquisition
