// A NodeLink the test drives by hand: it records what the state machine asks of it and emits what
// a real controller would (ready, notifications, disconnection) when told to.
#pragma once

#include "rehab/acquisition/node_connection.h"
#include "rehab/acquisition/node_protocol.h"

#include <QByteArray>
#include <vector>

class FakeNodeLink : public rehab::acquisition::NodeLink {
    Q_OBJECT
public:
    explicit FakeNodeLink(QString name, QByteArray deviceInfo = {})
        : m_name(std::move(name))
        , m_deviceInfo(std::move(deviceInfo)) {}

    QString deviceName() const override { return m_name; }
    void open() override { ++opens; }
    void close() override { ++closes; }
    void startStreaming(std::uint16_t rateHz) override { startedAtHz.push_back(rateHz); }
    void requestBattery() override { Q_EMIT batteryRead(87); }
    void requestRssi() override { Q_EMIT rssiRead(-61); }

    // What the radio does:
    void comeUp() { Q_EMIT ready(m_deviceInfo); }
    void drop() { Q_EMIT disconnected(QStringLiteral("out of range")); }
    void send(const QByteArray& bytes) { Q_EMIT notification(bytes); }

    int opens = 0;
    int closes = 0;
    std::vector<std::uint16_t> startedAtHz;

private:
    QString m_name;
    QByteArray m_deviceInfo;
};

/// A fake link that also keeps the control commands written to it.
class ControlRecordingLink : public FakeNodeLink {
public:
    using FakeNodeLink::FakeNodeLink;
    bool sendControl(const QByteArray& bytes) override {
        written.push_back(bytes);
        return true;
    }
    std::vector<QByteArray> written;
};

/// The device-info characteristic of a RehabMotion node (docs/protocol.md) with this id, 100 Hz,
/// and `subNodes` nodes behind it when it is a sink.
inline QByteArray deviceInfoOf(std::uint16_t nodeId, std::uint8_t subNodes = 0) {
    auto info = rehab::acquisition::protocol::DeviceInfo::mpu9150(nodeId, 100);
    info.subNodeCount = subNodes;
    const auto bytes = rehab::acquisition::protocol::encodeDeviceInfo(info);
    return QByteArray(reinterpret_cast<const char*>(bytes.data()),
                      static_cast<qsizetype>(bytes.size()));
}
