// rehab-fake-bluez: org.bluez.Adapter1 (discovery, power), org.bluez.Device1 (connect,
// disconnect) and the GATT calls (read, write, notify).
#include "fake_bluez.h"

namespace rehab::fakebluez {

void FakeBluez::exportGatt(Peripheral& p) {
    const QStringList notify{QStringLiteral("notify")};
    switch (p.kind) {
    case Kind::Sensor:
        addObject(p.servicePath(), serviceObject(p, text(protocol::kSensorServiceUuid)));
        addObject(p.streamPath(),
                  charObject(p.servicePath(), text(protocol::kSensorStreamUuid), notify, {}));
        addObject(p.streamCccdPath(), cccdObject(p.streamPath()));
        addObject(p.controlPath(), charObject(p.servicePath(), text(protocol::kSensorControlUuid),
                                              {QStringLiteral("write")}, {}));
        addObject(p.infoPath(), charObject(p.servicePath(), text(protocol::kSensorInfoUuid),
                                           {QStringLiteral("read")}, {}));
        addObject(p.batteryServicePath(), serviceObject(p, kBatteryServiceUuid));
        addObject(p.batteryPath(),
                  charObject(p.batteryServicePath(), kBatteryLevelUuid,
                             {QStringLiteral("read"), QStringLiteral("notify")}, {}));
        addObject(p.batteryCccdPath(), cccdObject(p.batteryPath()));
        break;
    case Kind::WitMotion:
        addObject(p.servicePath(), serviceObject(p, text(witmotion::kServiceUuid)));
        addObject(p.streamPath(),
                  charObject(p.servicePath(), text(witmotion::kNotifyUuid), notify, {}));
        addObject(p.streamCccdPath(), cccdObject(p.streamPath()));
        addObject(p.controlPath(),
                  charObject(p.servicePath(), text(witmotion::kWriteUuid),
                             {QStringLiteral("write-without-response"), QStringLiteral("write")},
                             {}));
        break;
    case Kind::MovellaDot:
        for (const auto& service : rehab::fake_dot::gattDatabase(p.path)) {
            addObject(service.path, serviceObject(p, service.uuid));
            for (const auto& c : service.characteristics) {
                addObject(c.path, charObject(service.path, c.uuid, c.flags, {}));
                if (c.notifies) {
                    addObject(rehab::fake_dot::cccdPath(c), cccdObject(c.path));
                }
            }
        }
        break;
    case Kind::Unknown:
        addObject(p.servicePath(), serviceObject(p, kHeartRateServiceUuid));
        addObject(p.heartRatePath(),
                  charObject(p.servicePath(),
                             QStringLiteral("00002a37-0000-1000-8000-00805f9b34fb"), notify, {}));
        addObject(p.streamCccdPath(), cccdObject(p.heartRatePath()));
        break;
    }
}

Peripheral* FakeBluez::byPath(const QString& path) {
    for (auto& p : m_peripherals) {
        if (path == p->path || path.startsWith(p->path + QLatin1Char('/'))) {
            return p.get();
        }
    }
    return nullptr;
}

Peripheral* FakeBluez::byAddress(const QString& address) {
    for (auto& p : m_peripherals) {
        if (p->address.compare(address, Qt::CaseInsensitive) == 0) {
            return p.get();
        }
    }
    return nullptr;
}

QDBusMessage FakeBluez::handleAdapter(const QDBusMessage& m) {
    const QString member = m.member();
    if (member == QStringLiteral("StartDiscovery")) {
        if (!m_powered) {
            return m.createErrorReply(QStringLiteral("org.bluez.Error.NotReady"),
                                      QStringLiteral("Resource Not Ready"));
        }
        m_discovering = true;
        setProperty(kAdapterPath, kAdapterIface, QStringLiteral("Discovering"), true);
        // the advertisements are "heard" after the reply, as on the air
        QTimer::singleShot(0, [this] { advertiseAll(); });
        return m.createReply();
    }
    if (member == QStringLiteral("StopDiscovery")) {
        if (!m_discovering) {
            return m.createErrorReply(QStringLiteral("org.bluez.Error.Failed"),
                                      QStringLiteral("No discovery started"));
        }
        m_discovering = false;
        setProperty(kAdapterPath, kAdapterIface, QStringLiteral("Discovering"), false);
        return m.createReply();
    }
    if (member == QStringLiteral("SetDiscoveryFilter")) {
        return m.createReply();
    }
    if (member == QStringLiteral("GetDiscoveryFilters")) {
        return m.createReply(QStringList{QStringLiteral("UUIDs"), QStringLiteral("RSSI"),
                                         QStringLiteral("Transport"),
                                         QStringLiteral("DuplicateData")});
    }
    if (member == QStringLiteral("RemoveDevice")) {
        const auto args = m.arguments();
        const QString path =
            args.isEmpty() ? QString() : qvariant_cast<QDBusObjectPath>(args.at(0)).path();
        Peripheral* p = byPath(path);
        if (p == nullptr || !p->present) {
            return m.createErrorReply(QStringLiteral("org.bluez.Error.DoesNotExist"),
                                      QStringLiteral("Does Not Exist"));
        }
        disconnectPeripheral(*p);
        p->present = false;
        removeObjects(p->path);
        return m.createReply();
    }
    return m.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.UnknownMethod"), member);
}

void FakeBluez::advertiseAll() {
    if (!m_discovering || !m_powered) {
        return;
    }
    for (auto& p : m_peripherals) {
        advertise(*p);
    }
}

void FakeBluez::advertise(Peripheral& p) {
    if (p.present || (p.refuseUntilMs > nowMs() && p.removeWhileAway)) {
        return;
    }
    p.present = true;
    addObject(p.path, {{kDeviceIface, deviceProperties(p)}});
}

void FakeBluez::setPowered(bool on) {
    if (on == m_powered) {
        return;
    }
    m_powered = on;
    if (!on) {
        for (auto& p : m_peripherals) {
            disconnectPeripheral(*p);
        }
        if (m_discovering) {
            m_discovering = false;
            setProperty(kAdapterPath, kAdapterIface, QStringLiteral("Discovering"), false);
        }
    }
    setProperty(kAdapterPath, kAdapterIface, QStringLiteral("Powered"), on);
}

QDBusMessage FakeBluez::handleDevice(const QDBusMessage& m) {
    Peripheral* p = byPath(m.path());
    if (p == nullptr) {
        return m.createErrorReply(QStringLiteral("org.bluez.Error.DoesNotExist"), m.path());
    }
    const QString member = m.member();
    if (member == QStringLiteral("Connect")) {
        if (!m_powered) {
            return m.createErrorReply(QStringLiteral("org.bluez.Error.NotReady"),
                                      QStringLiteral("Resource Not Ready"));
        }
        if (p->refuseUntilMs > nowMs()) {
            return m.createErrorReply(QStringLiteral("org.bluez.Error.Failed"),
                                      QStringLiteral("le-connection-abort-by-local"));
        }
        if (!p->connected) {
            p->connected = true;
            ++p->connects;
            setProperty(p->path, kDeviceIface, QStringLiteral("Connected"), true);
            exportGatt(*p);
            setProperty(p->path, kDeviceIface, QStringLiteral("ServicesResolved"), true);
        }
        return m.createReply();
    }
    if (member == QStringLiteral("Disconnect")) {
        disconnectPeripheral(*p);
        return m.createReply();
    }
    if (member == QStringLiteral("Pair") || member == QStringLiteral("ConnectProfile")) {
        return m.createErrorReply(QStringLiteral("org.bluez.Error.NotSupported"),
                                  QStringLiteral("Operation is not supported"));
    }
    if (member == QStringLiteral("CancelPairing")) {
        return m.createErrorReply(QStringLiteral("org.bluez.Error.DoesNotExist"),
                                  QStringLiteral("Does Not Exist"));
    }
    return m.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.UnknownMethod"), member);
}

void FakeBluez::disconnectPeripheral(Peripheral& p) {
    p.streaming = false;
    p.notifying = false;
    if (!p.connected) {
        return;
    }
    p.connected = false;
    // BlueZ reports the link down first, then forgets the remote GATT database
    setProperty(p.path, kDeviceIface, QStringLiteral("ServicesResolved"), false);
    setProperty(p.path, kDeviceIface, QStringLiteral("Connected"), false);
    QStringList services;
    for (const auto& [path, ifaces] : m_objects) {
        if (path.startsWith(p.path + QLatin1Char('/')) && ifaces.contains(kServiceIface)) {
            services << path;
        }
    }
    for (const auto& service : services) {
        removeObjects(service);
    }
    std::erase_if(m_delayed, [&p](const Pending& d) { return d.peripheral == &p; });
    m_heldBack.erase(&p);
}

QDBusMessage FakeBluez::handleGatt(const QDBusMessage& m) {
    Peripheral* p = byPath(m.path());
    if (p == nullptr || !p->connected) {
        return m.createErrorReply(QStringLiteral("org.bluez.Error.NotConnected"),
                                  QStringLiteral("Not Connected"));
    }
    const QString member = m.member();
    const QString path = m.path();
    const auto args = m.arguments();
    const QString charUuid = m_objects[path][kCharIface].value(QStringLiteral("UUID")).toString();
    if (p->kind == Kind::MovellaDot && member == QStringLiteral("ReadValue") &&
        !charUuid.isEmpty()) {
        const auto value = rehab::fake_dot::read(p->dot, charUuid, p->address, p->batteryPercent);
        return value ? m.createReply(*value)
                     : m.createErrorReply(QStringLiteral("org.bluez.Error.NotPermitted"),
                                          QStringLiteral("Read not permitted"));
    }
    if (p->kind == Kind::MovellaDot && member == QStringLiteral("WriteValue")) {
        const QString refused = rehab::fake_dot::write(
            p->dot, charUuid, args.isEmpty() ? QByteArray() : args.at(0).toByteArray(), p->address);
        if (!refused.isEmpty()) {
            return m.createErrorReply(QStringLiteral("org.bluez.Error.Failed"), refused);
        }
        if (!p->streaming && p->dot.measuring) {
            p->nextSampleS = std::max(p->nextSampleS, elapsedS());
        }
        p->streaming = p->dot.measuring;
        p->info.rateHz = p->dot.outputRateHz;
        return m.createReply();
    }
    if (member == QStringLiteral("ReadValue")) {
        QByteArray value;
        if (path == p->infoPath() && p->kind == Kind::Sensor) {
            value = bytesOf(protocol::encodeDeviceInfo(p->info));
        } else if (path == p->batteryPath()) {
            value = QByteArray(1, static_cast<char>(p->batteryPercent));
        } else if (path.endsWith(QStringLiteral("/desc0013"))) {
            value = p->notifying ? QByteArray::fromHex("0100") : QByteArray::fromHex("0000");
        } else if (m_objects[path].contains(kDescIface)) {
            value = QByteArray::fromHex("0000");
        } else {
            return m.createErrorReply(QStringLiteral("org.bluez.Error.NotPermitted"),
                                      QStringLiteral("Read not permitted"));
        }
        return m.createReply(value);
    }
    if (member == QStringLiteral("WriteValue")) {
        const QByteArray value = args.isEmpty() ? QByteArray() : args.at(0).toByteArray();
        if (path != p->controlPath()) {
            return m.createErrorReply(QStringLiteral("org.bluez.Error.NotPermitted"),
                                      QStringLiteral("Write not permitted"));
        }
        if (p->kind == Kind::WitMotion) {
            witMotionWrite(*p, value);
            return m.createReply();
        }
        const auto command = protocol::decodeControl(viewOf(value));
        if (!command) {
            // the node refuses it (docs/protocol.md); an ATT error reaches the central
            return m.createErrorReply(
                QStringLiteral("org.bluez.Error.Failed"),
                QString::fromLatin1(command.error().data(),
                                    static_cast<qsizetype>(command.error().size())));
        }
        applyControl(*p, *command);
        return m.createReply();
    }
    if (member == QStringLiteral("StartNotify") || member == QStringLiteral("StopNotify")) {
        const bool on = member == QStringLiteral("StartNotify");
        if (path == p->streamPath()) {
            p->notifying = on;
            if (p->kind == Kind::WitMotion) {
                p->streaming = on; // these stream whenever notifications are on
            }
        }
        setProperty(path, kCharIface, QStringLiteral("Notifying"), on);
        return m.createReply();
    }
    return m.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.UnknownMethod"), member);
}

void FakeBluez::applyControl(Peripheral& p, const protocol::ControlCommand& command) {
    switch (command.opcode) {
    case protocol::ControlOpcode::Start:
        p.streaming = true;
        p.nextSampleS = std::max(p.nextSampleS, elapsedS());
        break;
    case protocol::ControlOpcode::Stop:
        p.streaming = false;
        break;
    case protocol::ControlOpcode::SetRate:
        p.info.rateHz = command.rateHz;
        break;
    case protocol::ControlOpcode::SetRanges:
        p.info = [&] {
            auto info = protocol::DeviceInfo::mpu9150(p.info.nodeId, p.info.rateHz,
                                                      command.gyroRangeDegPerS, command.accRangeG);
            info.sensorType = p.info.sensorType;
            return info;
        }();
        break;
    case protocol::ControlOpcode::Identify:
        std::printf("identify %s %d s\n", qPrintable(p.address), command.identifySeconds);
        std::fflush(stdout);
        break;
    }
}

void FakeBluez::witMotionWrite(Peripheral& p, const QByteArray& value) {
    // FF AA <register> <low> <high>: 0x03 the rate code, 0x27 a register read
    if (value.size() != 5 || static_cast<std::uint8_t>(value[0]) != 0xFF ||
        static_cast<std::uint8_t>(value[1]) != 0xAA) {
        return;
    }
    const auto reg = static_cast<std::uint8_t>(value[2]);
    const auto arg = static_cast<std::uint8_t>(value[3]);
    if (reg == 0x03) {
        p.info.rateHz = arg == 0x08 ? 50 : (arg == 0x0B ? 200 : 100);
    } else if (reg == 0x27 && p.notifying) {
        // the reply: 55 71, the first register (u16), eight registers (i16)
        QByteArray reply(20, '\0');
        reply[0] = char(0x55);
        reply[1] = char(0x71);
        reply[2] = char(arg);
        for (std::size_t i = 0; i < 3; ++i) {
            const auto v = static_cast<std::uint16_t>(
                arg == witmotion::kRegisterMagX ? p.witMag[i] : std::int16_t{0});
            reply[static_cast<qsizetype>(4 + 2 * i)] = static_cast<char>(v & 0xFF);
            reply[static_cast<qsizetype>(5 + 2 * i)] = static_cast<char>(v >> 8);
        }
        sendNotification(p, p.streamPath(), reply);
    }
}

} // namespace rehab::fakebluez
