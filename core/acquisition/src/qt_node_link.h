// The real NodeLink: one QLowEnergyController and its GATT services, for a RehabMotion sensor or
// sink node, a WitMotion BWT901BLE or a Movella DOT. Private to the library: nothing outside
// acquisition sees a Qt Bluetooth type.
#pragma once

#include "rehab/acquisition/node_connection.h"

#include <QBluetoothDeviceInfo>
#include <QBluetoothUuid>
#include <QLowEnergyController>
#include <QLowEnergyService>
#include <QPointer>
#include <QTimer>
#include <string_view>

namespace rehab::acquisition {

enum class LinkProtocol { RehabSensor, RehabSink, WitMotion, MovellaDot };

/// A Bluetooth UUID from its text form (the protocols' UUIDs are kept as text).
inline QBluetoothUuid uuid(std::string_view text) {
    return QBluetoothUuid(QString::fromLatin1(text.data(), static_cast<qsizetype>(text.size())));
}

class QtNodeLink : public NodeLink {
    Q_OBJECT
public:
    QtNodeLink(const QBluetoothDeviceInfo& device, LinkProtocol protocol,
               QObject* parent = nullptr);
    ~QtNodeLink() override;

    QString deviceName() const override { return deviceNameOf(m_device); }
    /// "name (address)", or the address alone: what identifies a device to the user.
    static QString deviceNameOf(const QBluetoothDeviceInfo& device);
    void open() override;
    void close() override;
    void startStreaming(std::uint16_t rateHz) override;
    void requestBattery() override;
    void requestRssi() override;
    bool sendControl(const QByteArray& bytes) override;

    void updateDevice(const QBluetoothDeviceInfo& device) { m_device = device; }

private:
    /// The remote service, its errors failing the link; nullptr (and the link failed) if the
    /// device lacks it.
    QLowEnergyService* openService(const QBluetoothUuid& serviceUuid);
    void onServicesDiscovered();
    void onServiceState(QLowEnergyService::ServiceState state);
    void onCharacteristicRead(const QLowEnergyCharacteristic& c, const QByteArray& value);
    void onCharacteristicChanged(const QLowEnergyCharacteristic& c, const QByteArray& value);
    void fail(const QString& reason);
    void write(const QByteArray& bytes);
    /// Movella DOT: the configuration service (0x1000) sets the output rate and identifies.
    void openDotConfiguration();
    void writeDotDeviceControl(const QByteArray& bytes);
    /// Movella DOT: ready once notifications are on and the device info (0x1001) was read.
    void dotPartReady();
    void onBatteryRead(const QByteArray& value);

    QBluetoothDeviceInfo m_device;
    LinkProtocol m_protocol;
    QBluetoothUuid m_serviceUuid;
    QBluetoothUuid m_streamUuid;
    QBluetoothUuid m_controlUuid;
    QBluetoothUuid m_infoUuid;
    QPointer<QLowEnergyController> m_controller;
    QPointer<QLowEnergyService> m_service;
    QPointer<QLowEnergyService> m_battery;
    QPointer<QLowEnergyService> m_dotConfig;
    int m_dotPartsReady = 0;
    QByteArray m_dotInfo;
    QTimer m_magTimer; ///< WitMotion: the magnetometer is read by register, ten times a second
    bool m_open = false;
};

} // namespace rehab::acquisition
