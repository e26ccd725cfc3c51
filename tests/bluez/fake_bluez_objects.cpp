// rehab-fake-bluez: the object tree, the GATT databases and the Properties interface.
#include "fake_bluez.h"

namespace rehab::fakebluez {

ManagedObjects FakeBluez::managedObjects() const {
    ManagedObjects result;
    for (const auto& [path, ifaces] : m_objects) {
        if (path != kControlPath) {
            result.insert(QDBusObjectPath(path), ifaces);
        }
    }
    return result;
}

void FakeBluez::addObject(const QString& path, const PropertyMap& ifaces) {
    m_objects[path] = ifaces;
    QDBusMessage signal = QDBusMessage::createSignal(QStringLiteral("/"), kObjectManagerIface,
                                                     QStringLiteral("InterfacesAdded"));
    signal << QVariant::fromValue(QDBusObjectPath(path)) << QVariant::fromValue(ifaces);
    m_bus.send(signal);
}

void FakeBluez::removeObjects(const QString& prefix) {
    // deepest first, as BlueZ does when a device goes away
    std::vector<QString> gone;
    for (const auto& [path, ifaces] : m_objects) {
        if (path == prefix || path.startsWith(prefix + QLatin1Char('/'))) {
            gone.push_back(path);
        }
    }
    for (auto it = gone.rbegin(); it != gone.rend(); ++it) {
        const QStringList names = m_objects[*it].keys();
        m_objects.erase(*it);
        QDBusMessage signal = QDBusMessage::createSignal(QStringLiteral("/"), kObjectManagerIface,
                                                         QStringLiteral("InterfacesRemoved"));
        signal << QVariant::fromValue(QDBusObjectPath(*it)) << names;
        m_bus.send(signal);
    }
}

void FakeBluez::setProperty(const QString& path, const QString& iface, const QString& name,
                            const QVariant& value) {
    auto it = m_objects.find(path);
    if (it == m_objects.end()) {
        return;
    }
    it->second[iface][name] = value;
    emitChanged(path, iface, {{name, value}});
}

void FakeBluez::emitChanged(const QString& path, const QString& iface, const QVariantMap& changed) {
    QDBusMessage signal =
        QDBusMessage::createSignal(path, kPropsIface, QStringLiteral("PropertiesChanged"));
    signal << iface << changed << QStringList();
    m_bus.send(signal);
}

QVariantMap FakeBluez::adapterProperties() const {
    return {
        {QStringLiteral("Address"), QStringLiteral("C0:FF:EE:AD:00:01")},
        {QStringLiteral("AddressType"), QStringLiteral("public")},
        {QStringLiteral("Name"), QStringLiteral("rehab-fake-bluez")},
        {QStringLiteral("Alias"), QStringLiteral("rehab-fake-bluez")},
        {QStringLiteral("Class"), QVariant::fromValue(quint32(0))},
        {QStringLiteral("Powered"), m_powered},
        {QStringLiteral("Discoverable"), false},
        {QStringLiteral("Pairable"), false},
        {QStringLiteral("DiscoverableTimeout"), QVariant::fromValue(quint32(180))},
        {QStringLiteral("PairableTimeout"), QVariant::fromValue(quint32(0))},
        {QStringLiteral("Discovering"), m_discovering},
        {QStringLiteral("UUIDs"), QStringList()},
        {QStringLiteral("Modalias"), QStringLiteral("usb:v1D6Bp0246d0540")},
    };
}

void FakeBluez::buildPeripherals() {
    const auto setup = rehab::acquisition::fullBodyNodeSetup();
    std::uniform_real_distribution<double> offset(0.0, 2.0e6);
    const auto add = [&](Kind kind, int index, int addressGroup) {
        auto p = std::make_unique<Peripheral>();
        p->kind = kind;
        p->index = index;
        p->address = QStringLiteral("C0:FF:EE:%1:00:%2")
                         .arg(addressGroup, 2, 16, QLatin1Char('0'))
                         .arg(index, 2, 16, QLatin1Char('0'))
                         .toUpper();
        p->path = kAdapterPath + QStringLiteral("/dev_") +
                  QString(p->address).replace(QLatin1Char(':'), QLatin1Char('_'));
        p->rssi = static_cast<qint16>(-45 - (index % 7) * 4);
        p->clockOffsetUs = offset(m_rng);
        p->sequence = static_cast<std::uint16_t>(m_rng() & 0xFFFF);
        p->batteryPercent = static_cast<std::uint8_t>(95 - index);
        m_peripherals.push_back(std::move(p));
        return m_peripherals.back().get();
    };
    for (int i = 1; i <= m_options.sensors; ++i) {
        Peripheral* p = add(Kind::Sensor, i, 0);
        p->name = QStringLiteral("RehabMotion %1").arg(i, 2, 10, QLatin1Char('0'));
        p->segment =
            setup[static_cast<std::size_t>((i - 1) % static_cast<int>(setup.size()))].segment;
        p->info = protocol::DeviceInfo::mpu9150(static_cast<std::uint16_t>(i), 100);
        p->info.sensorType = protocol::SensorType::Simulated;
    }
    for (int i = 1; i <= m_options.witmotion; ++i) {
        Peripheral* p = add(Kind::WitMotion, i, 1);
        p->name = QStringLiteral("WT901BLE%1").arg(i, 2, 10, QLatin1Char('0'));
        // the WitMotion units sit on the segments after the suit's, thorax first
        p->segment = setup[static_cast<std::size_t>(i % static_cast<int>(setup.size()))].segment;
        p->info = protocol::DeviceInfo::mpu9150(0, 100);
    }
    for (int i = 1; i <= m_options.movellaDot; ++i) {
        Peripheral* p = add(Kind::MovellaDot, i, 3);
        p->name = rehab::fake_dot::kName;
        // on the forearms, right first; the sensor's clock wraps (2^32 us) 5 s in
        p->segment = i % 2 == 1 ? Segment::ForearmR : Segment::ForearmL;
        p->clockOffsetUs = 4294967296.0 - 5.0e6 + 1.0e5 * i;
        p->info = protocol::DeviceInfo::mpu9150(0, p->dot.outputRateHz);
    }
    for (int i = 1; i <= m_options.unknown; ++i) {
        Peripheral* p = add(Kind::Unknown, i, 2);
        p->name = QStringLiteral("HRM belt %1").arg(i);
        p->info.rateHz = 1;
    }
}

QVariantMap FakeBluez::deviceProperties(const Peripheral& p) const {
    QStringList uuids;
    ManufacturerData manufacturer;
    switch (p.kind) {
    case Kind::Sensor: {
        uuids << text(protocol::kSensorServiceUuid) << kBatteryServiceUuid;
        // docs/protocol.md: layout 1, node id (u16), battery percent
        QByteArray adv;
        adv.append(char(1));
        adv.append(char(p.info.nodeId & 0xFF));
        adv.append(char(p.info.nodeId >> 8));
        adv.append(char(p.batteryPercent));
        manufacturer.insert(kTestCompanyId, QDBusVariant(adv));
        break;
    }
    case Kind::WitMotion:
        uuids << text(witmotion::kServiceUuid);
        break;
    case Kind::MovellaDot: // by name and company identifier (section 1.2), with no UUIDs
        manufacturer.insert(rehab::fake_dot::kCompanyId, QDBusVariant(QByteArray(2, '\0')));
        break;
    case Kind::Unknown:
        uuids << kHeartRateServiceUuid;
        break;
    }
    return {
        {QStringLiteral("Address"), p.address},
        {QStringLiteral("AddressType"), QStringLiteral("random")},
        {QStringLiteral("Name"), p.name},
        {QStringLiteral("Alias"), p.name},
        {QStringLiteral("Appearance"), QVariant::fromValue(quint16(0))},
        {QStringLiteral("Paired"), false},
        {QStringLiteral("Bonded"), false},
        {QStringLiteral("Trusted"), false},
        {QStringLiteral("Blocked"), false},
        {QStringLiteral("LegacyPairing"), false},
        {QStringLiteral("RSSI"), QVariant::fromValue(p.rssi)},
        {QStringLiteral("Connected"), p.connected},
        {QStringLiteral("UUIDs"), uuids},
        {QStringLiteral("Adapter"), QVariant::fromValue(QDBusObjectPath(kAdapterPath))},
        {QStringLiteral("ManufacturerData"), QVariant::fromValue(manufacturer)},
        {QStringLiteral("ServicesResolved"), false},
    };
}

PropertyMap FakeBluez::serviceObject(const Peripheral& p, const QString& uuid) const {
    return {{kServiceIface,
             {{QStringLiteral("UUID"), uuid},
              {QStringLiteral("Device"), QVariant::fromValue(QDBusObjectPath(p.path))},
              {QStringLiteral("Primary"), true},
              {QStringLiteral("Includes"), QVariant::fromValue(QList<QDBusObjectPath>())}}}};
}

PropertyMap FakeBluez::charObject(const QString& service, const QString& uuid,
                                  const QStringList& flags, const QByteArray& value) const {
    return {{kCharIface,
             {{QStringLiteral("UUID"), uuid},
              {QStringLiteral("Service"), QVariant::fromValue(QDBusObjectPath(service))},
              {QStringLiteral("Value"), value},
              {QStringLiteral("Notifying"), false},
              {QStringLiteral("Flags"), flags}}}};
}

PropertyMap FakeBluez::cccdObject(const QString& characteristic) const {
    return {
        {kDescIface,
         {{QStringLiteral("UUID"), kCccdUuid},
          {QStringLiteral("Characteristic"), QVariant::fromValue(QDBusObjectPath(characteristic))},
          {QStringLiteral("Value"), QByteArray::fromHex("0000")}}}};
}

QDBusMessage FakeBluez::handleProperties(const QDBusMessage& m) {
    const auto args = m.arguments();
    const auto it = m_objects.find(m.path());
    if (it == m_objects.end() || args.isEmpty()) {
        return m.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.UnknownObject"),
                                  m.path());
    }
    const QString iface = args.at(0).toString();
    if (!it->second.contains(iface)) {
        return m.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.UnknownInterface"),
                                  iface);
    }
    const QVariantMap& props = it->second[iface];
    if (m.member() == QStringLiteral("GetAll")) {
        return m.createReply(QVariant::fromValue(props));
    }
    if (args.size() < 2) {
        return m.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.InvalidArgs"),
                                  QStringLiteral("missing property name"));
    }
    const QString name = args.at(1).toString();
    if (m.member() == QStringLiteral("Get")) {
        if (!props.contains(name)) {
            return m.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.InvalidArgs"),
                                      QStringLiteral("No such property '%1'").arg(name));
        }
        return m.createReply(QVariant::fromValue(QDBusVariant(props.value(name))));
    }
    if (m.member() == QStringLiteral("Set") && args.size() >= 3) {
        const QVariant value = qvariant_cast<QDBusVariant>(args.at(2)).variant();
        if (iface == kAdapterIface && name == QStringLiteral("Powered")) {
            setPowered(value.toBool());
        } else if (name == QStringLiteral("Alias") || name == QStringLiteral("Trusted") ||
                   name == QStringLiteral("Pairable") || name == QStringLiteral("Discoverable")) {
            setProperty(m.path(), iface, name, value);
        } else {
            return m.createErrorReply(QStringLiteral("org.bluez.Error.NotSupported"),
                                      QStringLiteral("%1 is read-only").arg(name));
        }
        return m.createReply();
    }
    return m.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.UnknownMethod"),
                              m.member());
}

} // namespace rehab::fakebluez
