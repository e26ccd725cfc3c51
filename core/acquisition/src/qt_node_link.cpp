// QLowEnergyController-backed link: connect, discover, enable notifications, read device info and
// battery, write the control commands.
#include "qt_node_link.h"

#include "rehab/acquisition/movella_dot_protocol.h"
#include "rehab/acquisition/node_protocol.h"
#include "rehab/acquisition/witmotion_protocol.h"

#include <QLowEnergyDescriptor>

namespace rehab::acquisition {

namespace {
QByteArray bytesOf(const std::vector<std::uint8_t>& v) {
    return QByteArray(reinterpret_cast<const char*>(v.data()), static_cast<qsizetype>(v.size()));
}
/// WitMotion's rate register (0x03) codes, from the vendor's register table.
std::uint8_t witRateCode(std::uint16_t rateHz) {
    switch (rateHz) {
    case 50:
        return 0x08;
    case 200:
        return 0x0B;
    default:
        return 0x09; // 100 Hz
    }
}
} // namespace

QtNodeLink::QtNodeLink(const QBluetoothDeviceInfo& device, LinkProtocol protocol, QObject* parent)
    : NodeLink(parent)
    , m_device(device)
    , m_protocol(protocol)
    , m_magTimer(this) { // a child, so that it moves with the link to the acquisition thread
    switch (protocol) {
    case LinkProtocol::RehabSensor:
        m_serviceUuid = uuid(protocol::kSensorServiceUuid);
        m_streamUuid = uuid(protocol::kSensorStreamUuid);
        m_controlUuid = uuid(protocol::kSensorControlUuid);
        m_infoUuid = uuid(protocol::kSensorInfoUuid);
        break;
    case LinkProtocol::RehabSink:
        m_serviceUuid = uuid(protocol::kSinkServiceUuid);
        m_streamUuid = uuid(protocol::kSinkStreamUuid);
        m_controlUuid = uuid(protocol::kSinkControlUuid);
        m_infoUuid = uuid(protocol::kSinkInfoUuid);
        break;
    case LinkProtocol::WitMotion:
        m_serviceUuid = uuid(witmotion::kServiceUuid);
        m_streamUuid = uuid(witmotion::kNotifyUuid);
        m_controlUuid = uuid(witmotion::kWriteUuid);
        break;
    case LinkProtocol::MovellaDot:
        m_serviceUuid = uuid(movella_dot::kMeasurementServiceUuid);
        m_streamUuid = uuid(movella_dot::payloadCharacteristicUuid(movella_dot::kStreamingMode));
        m_controlUuid = uuid(movella_dot::kControlUuid);
        break;
    }
    m_magTimer.setInterval(100);
    connect(&m_magTimer, &QTimer::timeout, this,
            [this] { write(bytesOf(witmotion::readRegisterCommand(witmotion::kRegisterMagX))); });
}

QtNodeLink::~QtNodeLink() {
    if (m_controller) {
        m_controller->disconnect(this);
        m_controller->disconnectFromDevice();
    }
}

QString QtNodeLink::deviceNameOf(const QBluetoothDeviceInfo& device) {
    const QString name = device.name();
    const QString address =
        device.address().isNull() ? device.deviceUuid().toString() : device.address().toString();
    return name.isEmpty() ? address : QStringLiteral("%1 (%2)").arg(name, address);
}

void QtNodeLink::open() {
    close();
    m_open = true;
    m_controller = QLowEnergyController::createCentral(m_device, this);
    connect(m_controller, &QLowEnergyController::connected, m_controller,
            &QLowEnergyController::discoverServices);
    connect(m_controller, &QLowEnergyController::discoveryFinished, this,
            &QtNodeLink::onServicesDiscovered);
    connect(m_controller, &QLowEnergyController::disconnected, this,
            [this] { fail(tr("the device disconnected")); });
    connect(m_controller, &QLowEnergyController::errorOccurred, this,
            [this](QLowEnergyController::Error) { fail(m_controller->errorString()); });
    m_controller->connectToDevice();
}

void QtNodeLink::close() {
    m_open = false;
    m_magTimer.stop();
    if (m_service) {
        m_service->deleteLater();
    }
    if (m_battery) {
        m_battery->deleteLater();
    }
    if (m_dotConfig) {
        m_dotConfig->deleteLater();
    }
    m_dotPartsReady = 0;
    if (m_controller) {
        m_controller->disconnect(this);
        m_controller->disconnectFromDevice();
        m_controller->deleteLater();
    }
}

void QtNodeLink::fail(const QString& reason) {
    if (!m_open) {
        return;
    }
    m_open = false;
    m_magTimer.stop();
    Q_EMIT disconnected(reason);
}

QLowEnergyService* QtNodeLink::openService(const QBluetoothUuid& serviceUuid) {
    if (!m_controller->services().contains(serviceUuid)) {
        fail(tr("the device does not offer the expected service %1").arg(serviceUuid.toString()));
        return nullptr;
    }
    QLowEnergyService* service = m_controller->createServiceObject(serviceUuid, this);
    if (service == nullptr) {
        fail(tr("the service could not be opened"));
        return nullptr;
    }
    connect(service, &QLowEnergyService::errorOccurred, this,
            [this](QLowEnergyService::ServiceError e) {
                fail(tr("GATT error %1").arg(static_cast<int>(e)));
            });
    return service;
}

void QtNodeLink::onServicesDiscovered() {
    m_service = openService(m_serviceUuid);
    if (!m_service) {
        return;
    }
    connect(m_service, &QLowEnergyService::stateChanged, this, &QtNodeLink::onServiceState);
    connect(m_service, &QLowEnergyService::characteristicChanged, this,
            &QtNodeLink::onCharacteristicChanged);
    connect(m_service, &QLowEnergyService::characteristicRead, this,
            &QtNodeLink::onCharacteristicRead);
    m_service->discoverDetails();

    const QBluetoothUuid batteryUuid =
        m_protocol == LinkProtocol::MovellaDot
            ? uuid(movella_dot::kBatteryServiceUuid)
            : QBluetoothUuid(QBluetoothUuid::ServiceClassUuid::BatteryService);
    if (m_controller->services().contains(batteryUuid)) {
        m_battery = m_controller->createServiceObject(batteryUuid, this);
        if (m_battery) {
            connect(m_battery, &QLowEnergyService::characteristicRead, this,
                    [this](const QLowEnergyCharacteristic&, const QByteArray& value) {
                        onBatteryRead(value);
                    });
            m_battery->discoverDetails();
        }
    }
    if (m_protocol == LinkProtocol::MovellaDot) {
        openDotConfiguration();
    }
}

void QtNodeLink::onBatteryRead(const QByteArray& value) {
    if (m_protocol == LinkProtocol::MovellaDot) {
        const auto battery =
            movella_dot::decodeBattery({reinterpret_cast<const std::uint8_t*>(value.constData()),
                                        static_cast<std::size_t>(value.size())});
        if (battery) {
            Q_EMIT batteryRead(battery->percent);
        }
    } else if (value.size() == 1) {
        Q_EMIT batteryRead(static_cast<unsigned char>(value.at(0)));
    }
}

void QtNodeLink::openDotConfiguration() {
    m_dotConfig = openService(uuid(movella_dot::kConfigServiceUuid));
    if (!m_dotConfig) {
        return;
    }
    connect(m_dotConfig, &QLowEnergyService::stateChanged, this,
            [this](QLowEnergyService::ServiceState state) {
                if (state != QLowEnergyService::RemoteServiceDiscovered) {
                    return;
                }
                const QLowEnergyCharacteristic info =
                    m_dotConfig->characteristic(uuid(movella_dot::kDeviceInfoUuid));
                if (!info.isValid()) {
                    fail(tr("the device info characteristic is missing"));
                    return;
                }
                m_dotConfig->readCharacteristic(info);
            });
    connect(m_dotConfig, &QLowEnergyService::characteristicRead, this,
            [this](const QLowEnergyCharacteristic& c, const QByteArray& value) {
                if (c.uuid() == uuid(movella_dot::kDeviceInfoUuid)) {
                    m_dotInfo = value;
                    dotPartReady();
                }
            });
    m_dotConfig->discoverDetails();
}

void QtNodeLink::dotPartReady() {
    if (++m_dotPartsReady == 2 && m_open) {
        Q_EMIT ready(m_dotInfo); // the decoder needs none of it: the specification's units apply
    }
}

void QtNodeLink::writeDotDeviceControl(const QByteArray& bytes) {
    if (!m_dotConfig) {
        return;
    }
    const QLowEnergyCharacteristic control =
        m_dotConfig->characteristic(uuid(movella_dot::kDeviceControlUuid));
    if (control.isValid()) {
        m_dotConfig->writeCharacteristic(control, bytes);
    }
}

void QtNodeLink::onServiceState(QLowEnergyService::ServiceState state) {
    if (state != QLowEnergyService::RemoteServiceDiscovered) {
        return;
    }
    const QLowEnergyCharacteristic stream = m_service->characteristic(m_streamUuid);
    if (!stream.isValid()) {
        fail(tr("the stream characteristic is missing"));
        return;
    }
    const QLowEnergyDescriptor cccd = stream.clientCharacteristicConfiguration();
    if (!cccd.isValid()) {
        fail(tr("the stream characteristic cannot notify"));
        return;
    }
    m_service->writeDescriptor(cccd, QLowEnergyCharacteristic::CCCDEnableNotification);
    if (m_protocol == LinkProtocol::WitMotion) {
        Q_EMIT ready({}); // no device info characteristic: the documented scales apply
        return;
    }
    if (m_protocol == LinkProtocol::MovellaDot) {
        dotPartReady();
        return;
    }
    const QLowEnergyCharacteristic info = m_service->characteristic(m_infoUuid);
    if (!info.isValid()) {
        fail(tr("the device info characteristic is missing"));
        return;
    }
    m_service->readCharacteristic(info);
}

void QtNodeLink::onCharacteristicRead(const QLowEnergyCharacteristic& c, const QByteArray& value) {
    if (c.uuid() == m_infoUuid && m_open) {
        Q_EMIT ready(value);
    }
}

void QtNodeLink::onCharacteristicChanged(const QLowEnergyCharacteristic& c,
                                         const QByteArray& value) {
    if (c.uuid() == m_streamUuid && m_open) {
        Q_EMIT notification(value);
    }
}

void QtNodeLink::write(const QByteArray& bytes) {
    if (!m_service) {
        return;
    }
    const QLowEnergyCharacteristic control = m_service->characteristic(m_controlUuid);
    if (control.isValid()) {
        m_service->writeCharacteristic(control, bytes);
    }
}

bool QtNodeLink::sendControl(const QByteArray& bytes) {
    if (!m_service || m_protocol == LinkProtocol::WitMotion) {
        return false;
    }
    if (m_protocol == LinkProtocol::MovellaDot) {
        if (!m_dotConfig) {
            return false;
        }
        writeDotDeviceControl(bytes); // identify is a device control write
        return true;
    }
    write(bytes);
    return true;
}

void QtNodeLink::startStreaming(std::uint16_t rateHz) {
    if (m_protocol == LinkProtocol::WitMotion) {
        write(QByteArray::fromHex("ffaa03") +
              QByteArray(1, static_cast<char>(witRateCode(rateHz))) + QByteArray(1, '\0'));
        m_magTimer.start();
        return;
    }
    if (m_protocol == LinkProtocol::MovellaDot) {
        // Stop (a DOT that measured on while the link was down refuses a new rate), the rate
        // (it cannot change once measuring, table 7), then start; notifications are on already,
        // as the specification's best practice (section 3.8) asks.
        write(bytesOf(movella_dot::stopCommand(movella_dot::kStreamingMode)));
        writeDotDeviceControl(bytesOf(movella_dot::outputRateCommand(rateHz)));
        write(bytesOf(movella_dot::startCommand(movella_dot::kStreamingMode)));
        return;
    }
    protocol::ControlCommand rate;
    rate.opcode = protocol::ControlOpcode::SetRate;
    rate.rateHz = rateHz;
    write(bytesOf(protocol::encodeControl(rate)));
    protocol::ControlCommand start;
    start.opcode = protocol::ControlOpcode::Start;
    write(bytesOf(protocol::encodeControl(start)));
}

void QtNodeLink::requestBattery() {
    if (!m_battery) {
        return;
    }
    const QLowEnergyCharacteristic level = m_battery->characteristic(
        m_protocol == LinkProtocol::MovellaDot
            ? uuid(movella_dot::kBatteryUuid)
            : QBluetoothUuid(QBluetoothUuid::CharacteristicType::BatteryLevel));
    if (level.isValid()) {
        m_battery->readCharacteristic(level);
    }
}

void QtNodeLink::requestRssi() {
    // Qt 6.4 reads no RSSI on a connected link; the advertising RSSI of the scan is what we know.
    if (m_device.rssi() != 0) {
        Q_EMIT rssiRead(m_device.rssi());
    }
}

} // namespace rehab::acquisition
