// rehab-fake-bluez: a BlueZ look-alike for tests and demos. It owns org.bluez on the system bus it
// is given (DBUS_SYSTEM_BUS_ADDRESS: a private dbus-daemon, never the machine's own), exports one
// adapter (org.bluez.Adapter1) and peripherals (org.bluez.Device1) through the ObjectManager and
// the Properties interface as BlueZ 5 does (doc/adapter-api.txt, device-api.txt, gatt-api.txt in
// BlueZ), each with the GATT database of docs/protocol.md (RehabMotion sensor nodes) or of the
// WitMotion BWT901BLE (ffe5/ffe4/ffe9) or of the Movella DOT (fake_movella_dot.h), and streams
// notifications of the motion simulator at each node's rate, so that Qt Bluetooth's own Linux
// backend runs end to end without an adapter. A test steers it through org.rehabmotion.FakeBluez1
// at /org/rehabmotion/FakeBluez: drop a node (Connected=false, or the device removed), lose,
// reorder and delay notifications, change a battery level, power the adapter off and on. Written
// from BlueZ's D-Bus API documents and what Qt 6.4's BlueZ backend calls; no BlueZ or Qt code is
// copied.
#include "fake_movella_dot.h"
#include "rehab/acquisition/node_protocol.h"
#include "rehab/acquisition/sensor_source.h"
#include "rehab/acquisition/witmotion_protocol.h"
#include "rehab/motion/motion_simulator.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDBusArgument>
#include <QDBusConnection>
#include <QDBusConnectionInterface>
#include <QDBusMessage>
#include <QDBusMetaType>
#include <QDBusObjectPath>
#include <QDBusVariant>
#include <QDBusVirtualObject>
#include <QElapsedTimer>
#include <QTimer>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <memory>
#include <random>

namespace {

namespace protocol = rehab::acquisition::protocol;
namespace witmotion = rehab::acquisition::witmotion;
using rehab::motion::Segment;

using PropertyMap = QMap<QString, QVariantMap>;            // a{sa{sv}}
using ManagedObjects = QMap<QDBusObjectPath, PropertyMap>; // a{oa{sa{sv}}}
using ManufacturerData = QMap<quint16, QDBusVariant>;      // a{qv}

const QString kBluez = QStringLiteral("org.bluez");
const QString kAdapterIface = QStringLiteral("org.bluez.Adapter1");
const QString kDeviceIface = QStringLiteral("org.bluez.Device1");
const QString kServiceIface = QStringLiteral("org.bluez.GattService1");
const QString kCharIface = QStringLiteral("org.bluez.GattCharacteristic1");
const QString kDescIface = QStringLiteral("org.bluez.GattDescriptor1");
const QString kPropsIface = QStringLiteral("org.freedesktop.DBus.Properties");
const QString kObjectManagerIface = QStringLiteral("org.freedesktop.DBus.ObjectManager");
const QString kControlIface = QStringLiteral("org.rehabmotion.FakeBluez1");
const QString kControlPath = QStringLiteral("/org/rehabmotion/FakeBluez");
const QString kAdapterPath = QStringLiteral("/org/bluez/hci0");
const QString kCccdUuid = QStringLiteral("00002902-0000-1000-8000-00805f9b34fb");
const QString kBatteryServiceUuid = QStringLiteral("0000180f-0000-1000-8000-00805f9b34fb");
const QString kBatteryLevelUuid = QStringLiteral("00002a19-0000-1000-8000-00805f9b34fb");
/// The unknown device: a heart-rate belt (Heart Rate service 0x180D), which the workstation must
/// leave alone.
const QString kHeartRateServiceUuid = QStringLiteral("0000180d-0000-1000-8000-00805f9b34fb");
/// Bluetooth SIG company identifier 0xFFFF: "for internal and interoperability tests".
constexpr quint16 kTestCompanyId = 0xFFFF;
constexpr double kStandardGravity = 9.80665;
constexpr double kRadToDeg = 57.29577951308232;

QString text(std::string_view v) {
    return QString::fromLatin1(v.data(), static_cast<qsizetype>(v.size()));
}
QByteArray bytesOf(const std::vector<std::uint8_t>& v) {
    return QByteArray(reinterpret_cast<const char*>(v.data()), static_cast<qsizetype>(v.size()));
}
protocol::Bytes viewOf(const QByteArray& a) {
    return {reinterpret_cast<const std::uint8_t*>(a.constData()),
            static_cast<std::size_t>(a.size())};
}
std::int16_t saturate(double counts) {
    return static_cast<std::int16_t>(std::clamp(std::lround(counts), -32767L, 32767L));
}

struct Options {
    int sensors = 15;
    int witmotion = 0;
    int movellaDot = 0;
    int unknown = 0;
    std::size_t attMtu = 247;
    std::uint64_t seed = 7;
    /// Node timestamps on CLOCK_MONOTONIC (the µs of the moment each sample is sent), so that a
    /// benchmark in another process can measure notification-to-pose latency.
    bool monotonicTimestamps = false;
};

enum class Kind { Sensor, WitMotion, MovellaDot, Unknown };

struct Peripheral {
    Kind kind = Kind::Sensor;
    int index = 0; ///< within its kind, from 1
    QString path;
    QString address;
    QString name;
    Segment segment = Segment::Pelvis;
    protocol::DeviceInfo info;
    std::uint8_t batteryPercent = 90;
    qint16 rssi = -55;
    bool present = false;   ///< Device1 exported
    bool connected = false; ///< GATT objects exported
    bool streaming = false; ///< RehabMotion: Start written; WitMotion: always once notifying
    bool notifying = false;
    std::int64_t refuseUntilMs = -1; ///< dropped: Connect fails (or the device is away) until then
    bool removeWhileAway = false;
    // the node's own clock and counters: they run from "power-on" and survive reconnections
    double clockOffsetUs = 0.0;
    double nextSampleS = 0.0;
    std::uint16_t sequence = 0;
    std::uint8_t fragmentCounter = 0;
    std::array<std::int16_t, 3> witMag{};
    rehab::fake_dot::State dot;
    double lastSentS = -1.0; ///< simulator time of the latest sample sent (the test's truth)
    // statistics, for the test
    std::uint64_t samplesSent = 0;
    std::uint64_t notificationsSent = 0;
    std::uint64_t notificationsLost = 0;
    std::uint32_t connects = 0;

    QString servicePath() const { return path + QStringLiteral("/service0010"); }
    QString streamPath() const { return servicePath() + QStringLiteral("/char0011"); }
    QString streamCccdPath() const { return streamPath() + QStringLiteral("/desc0013"); }
    QString controlPath() const { return servicePath() + QStringLiteral("/char0014"); }
    QString infoPath() const { return servicePath() + QStringLiteral("/char0016"); }
    QString batteryServicePath() const { return path + QStringLiteral("/service0020"); }
    QString batteryPath() const { return batteryServicePath() + QStringLiteral("/char0021"); }
    QString batteryCccdPath() const { return batteryPath() + QStringLiteral("/desc0023"); }
    QString heartRatePath() const { return servicePath() + QStringLiteral("/char0011"); }
};

struct Pending {
    std::int64_t dueUs = 0;
    QString charPath;
    QByteArray value;
    Peripheral* peripheral = nullptr;
};

class FakeBluez : public QDBusVirtualObject {
public:
    FakeBluez(Options options, QDBusConnection bus)
        : m_options(options)
        , m_bus(std::move(bus))
        , m_simulator(rehab::motion::SimulatorParams{})
        , m_rng(options.seed) {
        m_clock.start();
        buildPeripherals();
        m_objects[kAdapterPath][kAdapterIface] = adapterProperties();
        m_tick.setTimerType(Qt::PreciseTimer);
        m_tick.setInterval(2);
        QObject::connect(&m_tick, &QTimer::timeout, [this] { tick(); });
        m_tick.start();
    }

    QString introspect(const QString& path) const override {
        QString xml;
        const auto it = m_objects.find(path);
        if (it != m_objects.end()) {
            for (auto iface = it->second.constBegin(); iface != it->second.constEnd(); ++iface) {
                xml += QStringLiteral("<interface name=\"%1\"/>").arg(iface.key());
            }
        }
        if (path == QStringLiteral("/")) {
            xml += QStringLiteral("<interface name=\"%1\"/>").arg(kObjectManagerIface);
        }
        // children one level down
        const QString prefix = path.endsWith(QLatin1Char('/')) ? path : path + QLatin1Char('/');
        QStringList children;
        for (const auto& [p, ifaces] : m_objects) {
            if (p.startsWith(prefix)) {
                const QString child = p.mid(prefix.size()).section(QLatin1Char('/'), 0, 0);
                if (!children.contains(child)) {
                    children << child;
                }
            }
        }
        for (const auto& c : children) {
            xml += QStringLiteral("<node name=\"%1\"/>").arg(c);
        }
        return xml;
    }

    bool handleMessage(const QDBusMessage& message, const QDBusConnection& connection) override {
        if (message.type() != QDBusMessage::MethodCallMessage) {
            return false;
        }
        const QString path = message.path();
        const QString iface = message.interface();
        const QString member = message.member();
        QDBusMessage reply;
        if (iface == kObjectManagerIface && member == QStringLiteral("GetManagedObjects")) {
            reply = message.createReply(QVariant::fromValue(managedObjects()));
        } else if (iface == kPropsIface) {
            reply = handleProperties(message);
        } else if (path == kControlPath && iface == kControlIface) {
            reply = handleControl(message);
        } else if (m_objects.count(path) == 0) {
            reply =
                message.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.UnknownObject"),
                                         QStringLiteral("No such object %1").arg(path));
        } else if (iface == kAdapterIface) {
            reply = handleAdapter(message);
        } else if (iface == kDeviceIface) {
            reply = handleDevice(message);
        } else if (iface == kCharIface || iface == kDescIface) {
            reply = handleGatt(message);
        } else {
            reply =
                message.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.UnknownMethod"),
                                         QStringLiteral("%1.%2 is not offered").arg(iface, member));
        }
        connection.send(reply);
        return true;
    }

private:
    // --- the object tree ----------------------------------------------------------------------
    ManagedObjects managedObjects() const {
        ManagedObjects result;
        for (const auto& [path, ifaces] : m_objects) {
            if (path != kControlPath) {
                result.insert(QDBusObjectPath(path), ifaces);
            }
        }
        return result;
    }

    void addObject(const QString& path, const PropertyMap& ifaces) {
        m_objects[path] = ifaces;
        QDBusMessage signal = QDBusMessage::createSignal(QStringLiteral("/"), kObjectManagerIface,
                                                         QStringLiteral("InterfacesAdded"));
        signal << QVariant::fromValue(QDBusObjectPath(path)) << QVariant::fromValue(ifaces);
        m_bus.send(signal);
    }

    void removeObjects(const QString& prefix) {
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
            QDBusMessage signal = QDBusMessage::createSignal(
                QStringLiteral("/"), kObjectManagerIface, QStringLiteral("InterfacesRemoved"));
            signal << QVariant::fromValue(QDBusObjectPath(*it)) << names;
            m_bus.send(signal);
        }
    }

    void setProperty(const QString& path, const QString& iface, const QString& name,
                     const QVariant& value) {
        auto it = m_objects.find(path);
        if (it == m_objects.end()) {
            return;
        }
        it->second[iface][name] = value;
        emitChanged(path, iface, {{name, value}});
    }

    void emitChanged(const QString& path, const QString& iface, const QVariantMap& changed) {
        QDBusMessage signal =
            QDBusMessage::createSignal(path, kPropsIface, QStringLiteral("PropertiesChanged"));
        signal << iface << changed << QStringList();
        m_bus.send(signal);
    }

    QVariantMap adapterProperties() const {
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

    void buildPeripherals() {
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
            p->segment =
                setup[static_cast<std::size_t>(i % static_cast<int>(setup.size()))].segment;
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

    QVariantMap deviceProperties(const Peripheral& p) const {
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

    PropertyMap serviceObject(const Peripheral& p, const QString& uuid) const {
        return {{kServiceIface,
                 {{QStringLiteral("UUID"), uuid},
                  {QStringLiteral("Device"), QVariant::fromValue(QDBusObjectPath(p.path))},
                  {QStringLiteral("Primary"), true},
                  {QStringLiteral("Includes"), QVariant::fromValue(QList<QDBusObjectPath>())}}}};
    }
    PropertyMap charObject(const QString& service, const QString& uuid, const QStringList& flags,
                           const QByteArray& value) const {
        return {{kCharIface,
                 {{QStringLiteral("UUID"), uuid},
                  {QStringLiteral("Service"), QVariant::fromValue(QDBusObjectPath(service))},
                  {QStringLiteral("Value"), value},
                  {QStringLiteral("Notifying"), false},
                  {QStringLiteral("Flags"), flags}}}};
    }
    PropertyMap cccdObject(const QString& characteristic) const {
        return {{kDescIface,
                 {{QStringLiteral("UUID"), kCccdUuid},
                  {QStringLiteral("Characteristic"),
                   QVariant::fromValue(QDBusObjectPath(characteristic))},
                  {QStringLiteral("Value"), QByteArray::fromHex("0000")}}}};
    }

    /// The GATT database appears once a connection is up, as BlueZ resolves it.
    void exportGatt(Peripheral& p) {
        const QStringList notify{QStringLiteral("notify")};
        switch (p.kind) {
        case Kind::Sensor:
            addObject(p.servicePath(), serviceObject(p, text(protocol::kSensorServiceUuid)));
            addObject(p.streamPath(),
                      charObject(p.servicePath(), text(protocol::kSensorStreamUuid), notify, {}));
            addObject(p.streamCccdPath(), cccdObject(p.streamPath()));
            addObject(p.controlPath(),
                      charObject(p.servicePath(), text(protocol::kSensorControlUuid),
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
                      charObject(
                          p.servicePath(), text(witmotion::kWriteUuid),
                          {QStringLiteral("write-without-response"), QStringLiteral("write")}, {}));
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
                                 QStringLiteral("00002a37-0000-1000-8000-00805f9b34fb"), notify,
                                 {}));
            addObject(p.streamCccdPath(), cccdObject(p.heartRatePath()));
            break;
        }
    }

    Peripheral* byPath(const QString& path) {
        for (auto& p : m_peripherals) {
            if (path == p->path || path.startsWith(p->path + QLatin1Char('/'))) {
                return p.get();
            }
        }
        return nullptr;
    }
    Peripheral* byAddress(const QString& address) {
        for (auto& p : m_peripherals) {
            if (p->address.compare(address, Qt::CaseInsensitive) == 0) {
                return p.get();
            }
        }
        return nullptr;
    }

    std::int64_t nowMs() const { return m_clock.elapsed(); }

    // --- org.freedesktop.DBus.Properties ---------------------------------------------------------
    QDBusMessage handleProperties(const QDBusMessage& m) {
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
                       name == QStringLiteral("Pairable") ||
                       name == QStringLiteral("Discoverable")) {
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

    // --- org.bluez.Adapter1
    // ------------------------------------------------------------------------
    QDBusMessage handleAdapter(const QDBusMessage& m) {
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
        return m.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.UnknownMethod"),
                                  member);
    }

    void advertiseAll() {
        if (!m_discovering || !m_powered) {
            return;
        }
        for (auto& p : m_peripherals) {
            advertise(*p);
        }
    }
    void advertise(Peripheral& p) {
        if (p.present || (p.refuseUntilMs > nowMs() && p.removeWhileAway)) {
            return;
        }
        p.present = true;
        addObject(p.path, {{kDeviceIface, deviceProperties(p)}});
    }

    void setPowered(bool on) {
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

    // --- org.bluez.Device1
    // -------------------------------------------------------------------------
    QDBusMessage handleDevice(const QDBusMessage& m) {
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
        return m.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.UnknownMethod"),
                                  member);
    }

    void disconnectPeripheral(Peripheral& p) {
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

    // --- GATT ---------------------------------------------------------------------------------
    QDBusMessage handleGatt(const QDBusMessage& m) {
        Peripheral* p = byPath(m.path());
        if (p == nullptr || !p->connected) {
            return m.createErrorReply(QStringLiteral("org.bluez.Error.NotConnected"),
                                      QStringLiteral("Not Connected"));
        }
        const QString member = m.member();
        const QString path = m.path();
        const auto args = m.arguments();
        const QString charUuid =
            m_objects[path][kCharIface].value(QStringLiteral("UUID")).toString();
        if (p->kind == Kind::MovellaDot && member == QStringLiteral("ReadValue") &&
            !charUuid.isEmpty()) {
            const auto value =
                rehab::fake_dot::read(p->dot, charUuid, p->address, p->batteryPercent);
            return value ? m.createReply(*value)
                         : m.createErrorReply(QStringLiteral("org.bluez.Error.NotPermitted"),
                                              QStringLiteral("Read not permitted"));
        }
        if (p->kind == Kind::MovellaDot && member == QStringLiteral("WriteValue")) {
            const QString refused = rehab::fake_dot::write(
                p->dot, charUuid, args.isEmpty() ? QByteArray() : args.at(0).toByteArray(),
                p->address);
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
        return m.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.UnknownMethod"),
                                  member);
    }

    void applyControl(Peripheral& p, const protocol::ControlCommand& command) {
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
                auto info = protocol::DeviceInfo::mpu9150(
                    p.info.nodeId, p.info.rateHz, command.gyroRangeDegPerS, command.accRangeG);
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

    void witMotionWrite(Peripheral& p, const QByteArray& value) {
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

    // --- streaming ----------------------------------------------------------------------------
    double elapsedS() const { return static_cast<double>(m_clock.nsecsElapsed()) * 1e-9; }

    void tick() {
        const double nowS = elapsedS();
        for (auto& peripheral : m_peripherals) {
            Peripheral& p = *peripheral;
            if (p.kind == Kind::Unknown) {
                continue;
            }
            if (p.refuseUntilMs >= 0 && p.refuseUntilMs <= nowMs()) {
                p.refuseUntilMs = -1;
                if (p.removeWhileAway && m_discovering) {
                    advertise(p); // back in range while the workstation scans
                }
            }
            const double periodS = 1.0 / std::max<double>(p.info.rateHz, 1.0);
            if (p.nextSampleS < nowS - 1.0) {
                // the counters keep running while nobody listens
                const auto skipped = static_cast<std::uint64_t>((nowS - p.nextSampleS) / periodS);
                p.sequence = static_cast<std::uint16_t>(p.sequence + skipped);
                p.nextSampleS += static_cast<double>(skipped) * periodS;
            }
            while (p.nextSampleS <= nowS) {
                const double t = p.nextSampleS;
                p.nextSampleS += periodS;
                const std::uint16_t sequence = p.sequence++;
                if (!(p.connected && p.streaming && p.notifying)) {
                    continue;
                }
                emitSample(p, t, sequence);
            }
        }
        const std::int64_t nowUs = m_clock.nsecsElapsed() / 1000;
        while (!m_delayed.empty() && m_delayed.front().dueUs <= nowUs) {
            const Pending d = m_delayed.front();
            m_delayed.pop_front();
            emitValue(d.charPath, d.value);
            ++d.peripheral->notificationsSent;
        }
    }

    void emitSample(Peripheral& p, double t, std::uint16_t sequence) {
        const rehab::motion::ImuSample reading = m_simulator.exactReading(p.segment, t);
        if (p.kind == Kind::WitMotion) {
            std::array<std::int16_t, 9> counts{};
            for (int i = 0; i < 3; ++i) {
                counts[static_cast<std::size_t>(i)] =
                    saturate(reading.accMPerS2[i] / kStandardGravity / 16.0 * 32768.0);
                counts[static_cast<std::size_t>(3 + i)] =
                    saturate(reading.gyrRadPerS[i] * kRadToDeg / 2000.0 * 32768.0);
                p.witMag[static_cast<std::size_t>(i)] = saturate(reading.magMicroT[i] / 0.1);
            }
            ++p.samplesSent;
            sendNotification(p, p.streamPath(), bytesOf(witmotion::encodeDataFrame(counts)));
            return;
        }
        if (p.kind == Kind::MovellaDot) {
            const auto timestampUs = static_cast<std::uint32_t>(
                static_cast<std::uint64_t>(std::llround(p.clockOffsetUs + t * 1e6)) &
                0xFFFFFFFFULL);
            ++p.samplesSent;
            p.lastSentS = t;
            sendNotification(p, p.streamPath(),
                             rehab::fake_dot::rateQuantitiesWithMag(timestampUs, reading));
            return;
        }
        protocol::RawSample raw = protocol::fromImuSample(reading, p.info);
        raw.nodeId = p.info.nodeId;
        raw.sequence = sequence;
        if (m_options.monotonicTimestamps) {
            // steady clock, the one QElapsedTimer uses on Linux
            timespec ts{};
            clock_gettime(CLOCK_MONOTONIC, &ts);
            const auto us = static_cast<std::uint64_t>(ts.tv_sec) * 1000000ULL +
                            static_cast<std::uint64_t>(ts.tv_nsec / 1000);
            raw.timestampUs = static_cast<std::uint32_t>(us & 0xFFFFFFFFULL);
        } else {
            raw.timestampUs = static_cast<std::uint32_t>(
                static_cast<std::uint64_t>(std::llround(p.clockOffsetUs + t * 1e6)) &
                0xFFFFFFFFULL);
        }
        if (p.batteryPercent < 10) {
            raw.status |= protocol::kStatusLowBattery;
        }
        const std::array<protocol::RawSample, 1> samples{raw};
        const auto frame = protocol::encodeFrame(protocol::FrameType::Sensor, samples);
        ++p.samplesSent;
        for (const auto& fragment :
             protocol::fragmentFrame(frame, m_options.attMtu, p.fragmentCounter)) {
            sendNotification(p, p.streamPath(), bytesOf(fragment));
        }
    }

    /// One notification through the simulated air: lost, held back (reordered), delayed or sent.
    void sendNotification(Peripheral& p, const QString& charPath, const QByteArray& value) {
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        if (m_lossFraction > 0.0 && unit(m_rng) < m_lossFraction) {
            ++p.notificationsLost;
            return;
        }
        if (m_reorderFraction > 0.0) {
            auto held = m_heldBack.find(&p);
            if (held != m_heldBack.end()) {
                // the held-back one follows this one
                const QByteArray earlier = held->second;
                m_heldBack.erase(held);
                queue(p, charPath, value);
                queue(p, charPath, earlier);
                return;
            }
            if (unit(m_rng) < m_reorderFraction) {
                m_heldBack[&p] = value;
                return;
            }
        }
        queue(p, charPath, value);
    }

    void queue(Peripheral& p, const QString& charPath, const QByteArray& value) {
        if (m_delayMs <= 0) {
            emitValue(charPath, value);
            ++p.notificationsSent;
            return;
        }
        m_delayed.push_back(
            {m_clock.nsecsElapsed() / 1000 + std::int64_t{m_delayMs} * 1000, charPath, value, &p});
    }

    void emitValue(const QString& charPath, const QByteArray& value) {
        m_objects[charPath][kCharIface][QStringLiteral("Value")] = value;
        emitChanged(charPath, kCharIface, {{QStringLiteral("Value"), value}});
    }

    // --- org.rehabmotion.FakeBluez1: what the test steers
    // -----------------------------------------
    QDBusMessage handleControl(const QDBusMessage& m) {
        const QString member = m.member();
        const auto args = m.arguments();
        const auto argString = [&](int i) {
            return args.size() > i ? args.at(i).toString() : QString();
        };
        if (member == QStringLiteral("DropNode") && args.size() >= 3) {
            // (s address, u durationMs, b removeDevice)
            Peripheral* p = byAddress(argString(0));
            if (p == nullptr) {
                return m.createErrorReply(QStringLiteral("org.rehabmotion.Error.NoSuchNode"),
                                          argString(0));
            }
            p->refuseUntilMs = nowMs() + args.at(1).toUInt();
            p->removeWhileAway = args.at(2).toBool();
            disconnectPeripheral(*p);
            if (p->removeWhileAway && p->present) {
                p->present = false;
                removeObjects(p->path);
            }
            return m.createReply();
        }
        if (member == QStringLiteral("SetImpairments") && args.size() >= 3) {
            // (d lossFraction, d reorderFraction, u delayMs)
            // what was held back goes out now, so that nothing is lost that is not counted
            for (auto& [peripheral, value] : m_heldBack) {
                queue(*peripheral, peripheral->streamPath(), value);
            }
            m_heldBack.clear();
            m_lossFraction = std::clamp(args.at(0).toDouble(), 0.0, 1.0);
            m_reorderFraction = std::clamp(args.at(1).toDouble(), 0.0, 1.0);
            m_delayMs = static_cast<int>(args.at(2).toUInt());
            return m.createReply();
        }
        if (member == QStringLiteral("SetBattery") && args.size() >= 2) {
            Peripheral* p = byAddress(argString(0));
            if (p == nullptr) {
                return m.createErrorReply(QStringLiteral("org.rehabmotion.Error.NoSuchNode"),
                                          argString(0));
            }
            p->batteryPercent = static_cast<std::uint8_t>(std::min(args.at(1).toUInt(), 100U));
            if (p->connected) {
                emitValue(p->batteryPath(),
                          p->kind == Kind::MovellaDot
                              ? rehab::fake_dot::batteryValue(p->dot, p->batteryPercent)
                              : QByteArray(1, static_cast<char>(p->batteryPercent)));
            }
            return m.createReply();
        }
        if (member == QStringLiteral("SetPowered") && !args.isEmpty()) {
            setPowered(args.at(0).toBool());
            return m.createReply();
        }
        if (member == QStringLiteral("Stats") && !args.isEmpty()) {
            // -> (t samplesSent, t notificationsSent, t notificationsLost, u connects)
            Peripheral* p = byAddress(argString(0));
            if (p == nullptr) {
                return m.createErrorReply(QStringLiteral("org.rehabmotion.Error.NoSuchNode"),
                                          argString(0));
            }
            QDBusMessage reply = m.createReply();
            reply << QVariant::fromValue(quint64(p->samplesSent))
                  << QVariant::fromValue(quint64(p->notificationsSent))
                  << QVariant::fromValue(quint64(p->notificationsLost))
                  << QVariant::fromValue(quint32(p->connects));
            return reply;
        }
        if (member == QStringLiteral("Truth") && !args.isEmpty()) {
            // -> (t samplesSent, d qw, d qx, d qy, d qz): the true q_WorldFromSensor of the
            // device's latest sample, from the simulator's pose (no sensor reading involved)
            Peripheral* p = byAddress(argString(0));
            if (p == nullptr || p->lastSentS < 0.0) {
                return m.createErrorReply(QStringLiteral("org.rehabmotion.Error.NoSuchNode"),
                                          argString(0));
            }
            const auto q =
                m_simulator.poseAt(p->lastSentS)
                    .qWorldFromSegment[rehab::motion::index(p->segment)] *
                m_simulator.params().qSegmentFromSensor[rehab::motion::index(p->segment)];
            QDBusMessage reply = m.createReply();
            reply << QVariant::fromValue(quint64(p->samplesSent)) << q.w() << q.x() << q.y()
                  << q.z();
            return reply;
        }
        if (member == QStringLiteral("Quit")) {
            QTimer::singleShot(0, qApp, &QCoreApplication::quit);
            return m.createReply();
        }
        return m.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.UnknownMethod"),
                                  member);
    }

    Options m_options;
    QDBusConnection m_bus;
    rehab::motion::MotionSimulator m_simulator;
    std::mt19937_64 m_rng;
    QElapsedTimer m_clock;
    QTimer m_tick;
    std::map<QString, PropertyMap> m_objects;
    std::vector<std::unique_ptr<Peripheral>> m_peripherals;
    std::deque<Pending> m_delayed;
    std::map<Peripheral*, QByteArray> m_heldBack;
    bool m_powered = true;
    bool m_discovering = false;
    double m_lossFraction = 0.0;
    double m_reorderFraction = 0.0;
    int m_delayMs = 0;
};

} // namespace

int main(int argc, char* argv[]) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("rehab-fake-bluez"));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "A BlueZ look-alike on a private D-Bus system bus, for tests and demos: "
        "RehabMotion sensor nodes, WitMotion BWT901BLE units, Movella DOTs and an "
        "unrelated device, streaming simulated motion. Never run it on the machine's own "
        "system bus."));
    parser.addHelpOption();
    const QCommandLineOption sensors(QStringLiteral("sensors"),
                                     QStringLiteral("RehabMotion sensor nodes (ids 1..n)."),
                                     QStringLiteral("n"), QStringLiteral("15"));
    const QCommandLineOption wit(QStringLiteral("witmotion"),
                                 QStringLiteral("WitMotion BWT901BLE units."), QStringLiteral("n"),
                                 QStringLiteral("0"));
    const QCommandLineOption dots(QStringLiteral("movella-dot"),
                                  QStringLiteral("Movella DOT sensors (payload mode 20, 60 Hz)."),
                                  QStringLiteral("n"), QStringLiteral("0"));
    const QCommandLineOption unknown(QStringLiteral("unknown"),
                                     QStringLiteral("Unrelated devices (a heart-rate belt)."),
                                     QStringLiteral("n"), QStringLiteral("0"));
    const QCommandLineOption mtu(QStringLiteral("mtu"), QStringLiteral("ATT MTU (23..517)."),
                                 QStringLiteral("bytes"), QStringLiteral("247"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Random seed."),
                                  QStringLiteral("n"), QStringLiteral("7"));
    const QCommandLineOption monotonic(
        QStringLiteral("monotonic-timestamps"),
        QStringLiteral("Node timestamps from CLOCK_MONOTONIC (for latency benchmarks)."));
    parser.addOptions({sensors, wit, dots, unknown, mtu, seed, monotonic});
    parser.process(app);

    if (qEnvironmentVariableIsEmpty("DBUS_SYSTEM_BUS_ADDRESS")) {
        std::fprintf(stderr, "rehab-fake-bluez: DBUS_SYSTEM_BUS_ADDRESS is not set; it runs only "
                             "on a private bus (see docs/protocol.md).\n");
        return 2;
    }
    qDBusRegisterMetaType<PropertyMap>();
    qDBusRegisterMetaType<ManagedObjects>();
    qDBusRegisterMetaType<ManufacturerData>();
    qDBusRegisterMetaType<QList<QDBusObjectPath>>();

    Options options;
    options.sensors = std::clamp(parser.value(sensors).toInt(), 0, 64);
    options.witmotion = std::clamp(parser.value(wit).toInt(), 0, 16);
    options.movellaDot = std::clamp(parser.value(dots).toInt(), 0, 16);
    options.unknown = std::clamp(parser.value(unknown).toInt(), 0, 16);
    options.attMtu = static_cast<std::size_t>(std::clamp(parser.value(mtu).toInt(), 23, 517));
    options.seed = parser.value(seed).toULongLong();
    options.monotonicTimestamps = parser.isSet(monotonic);

    QDBusConnection bus = QDBusConnection::systemBus();
    if (!bus.isConnected()) {
        std::fprintf(stderr, "rehab-fake-bluez: cannot connect to the bus: %s\n",
                     qPrintable(bus.lastError().message()));
        return 1;
    }
    FakeBluez fake(options, bus);
    if (!bus.registerVirtualObject(QStringLiteral("/"), &fake, QDBusConnection::SubPath)) {
        std::fprintf(stderr, "rehab-fake-bluez: cannot export the object tree\n");
        return 1;
    }
    if (!bus.registerService(kBluez)) {
        std::fprintf(stderr, "rehab-fake-bluez: cannot own org.bluez: %s\n",
                     qPrintable(bus.lastError().message()));
        return 1;
    }
    std::printf("ready %d sensors, %d witmotion, %d movella dot, %d unknown\n", options.sensors,
                options.witmotion, options.movellaDot, options.unknown);
    std::fflush(stdout);
    return QCoreApplication::exec();
}
