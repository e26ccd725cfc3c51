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
#include "fake_bluez.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <cstdio>

namespace rehab::fakebluez {

FakeBluez::FakeBluez(Options options, QDBusConnection bus)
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

QString FakeBluez::introspect(const QString& path) const {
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

bool FakeBluez::handleMessage(const QDBusMessage& message, const QDBusConnection& connection) {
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
        reply = message.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.UnknownObject"),
                                         QStringLiteral("No such object %1").arg(path));
    } else if (iface == kAdapterIface) {
        reply = handleAdapter(message);
    } else if (iface == kDeviceIface) {
        reply = handleDevice(message);
    } else if (iface == kCharIface || iface == kDescIface) {
        reply = handleGatt(message);
    } else {
        reply = message.createErrorReply(QStringLiteral("org.freedesktop.DBus.Error.UnknownMethod"),
                                         QStringLiteral("%1.%2 is not offered").arg(iface, member));
    }
    connection.send(reply);
    return true;
}

} // namespace rehab::fakebluez

using namespace rehab::fakebluez;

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
