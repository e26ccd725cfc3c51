// rehab-fake-bluez's parts (see fake_bluez.cpp): the peripherals it plays and the FakeBluez
// object that answers BlueZ's D-Bus API for them. fake_bluez_objects.cpp holds the object tree and
// the GATT databases, fake_bluez_bus.cpp the Adapter1, Device1 and GATT calls,
// fake_bluez_streaming.cpp the notifications and what a test steers.
#pragma once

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

namespace rehab::fakebluez {

namespace protocol = rehab::acquisition::protocol;
namespace witmotion = rehab::acquisition::witmotion;
using rehab::motion::Segment;

using PropertyMap = QMap<QString, QVariantMap>;            // a{sa{sv}}
using ManagedObjects = QMap<QDBusObjectPath, PropertyMap>; // a{oa{sa{sv}}}
using ManufacturerData = QMap<quint16, QDBusVariant>;      // a{qv}

inline const QString kBluez = QStringLiteral("org.bluez");
inline const QString kAdapterIface = QStringLiteral("org.bluez.Adapter1");
inline const QString kDeviceIface = QStringLiteral("org.bluez.Device1");
inline const QString kServiceIface = QStringLiteral("org.bluez.GattService1");
inline const QString kCharIface = QStringLiteral("org.bluez.GattCharacteristic1");
inline const QString kDescIface = QStringLiteral("org.bluez.GattDescriptor1");
inline const QString kPropsIface = QStringLiteral("org.freedesktop.DBus.Properties");
inline const QString kObjectManagerIface = QStringLiteral("org.freedesktop.DBus.ObjectManager");
inline const QString kControlIface = QStringLiteral("org.rehabmotion.FakeBluez1");
inline const QString kControlPath = QStringLiteral("/org/rehabmotion/FakeBluez");
inline const QString kAdapterPath = QStringLiteral("/org/bluez/hci0");
inline const QString kCccdUuid = QStringLiteral("00002902-0000-1000-8000-00805f9b34fb");
inline const QString kBatteryServiceUuid = QStringLiteral("0000180f-0000-1000-8000-00805f9b34fb");
inline const QString kBatteryLevelUuid = QStringLiteral("00002a19-0000-1000-8000-00805f9b34fb");
/// The unknown device: a heart-rate belt (Heart Rate service 0x180D), which the workstation must
/// leave alone.
inline const QString kHeartRateServiceUuid = QStringLiteral("0000180d-0000-1000-8000-00805f9b34fb");
/// Bluetooth SIG company identifier 0xFFFF: "for internal and interoperability tests".
inline constexpr quint16 kTestCompanyId = 0xFFFF;
inline constexpr double kStandardGravity = 9.80665;
inline constexpr double kRadToDeg = 57.29577951308232;

inline QString text(std::string_view v) {
    return QString::fromLatin1(v.data(), static_cast<qsizetype>(v.size()));
}
inline QByteArray bytesOf(const std::vector<std::uint8_t>& v) {
    return QByteArray(reinterpret_cast<const char*>(v.data()), static_cast<qsizetype>(v.size()));
}
inline protocol::Bytes viewOf(const QByteArray& a) {
    return {reinterpret_cast<const std::uint8_t*>(a.constData()),
            static_cast<std::size_t>(a.size())};
}
inline std::int16_t saturate(double counts) {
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
    FakeBluez(Options options, QDBusConnection bus);

    QString introspect(const QString& path) const override;

    bool handleMessage(const QDBusMessage& message, const QDBusConnection& connection) override;

private:
    // --- the object tree ----------------------------------------------------------------------
    ManagedObjects managedObjects() const;

    void addObject(const QString& path, const PropertyMap& ifaces);

    void removeObjects(const QString& prefix);

    void setProperty(const QString& path, const QString& iface, const QString& name,
                     const QVariant& value);

    void emitChanged(const QString& path, const QString& iface, const QVariantMap& changed);

    QVariantMap adapterProperties() const;

    void buildPeripherals();

    QVariantMap deviceProperties(const Peripheral& p) const;

    PropertyMap serviceObject(const Peripheral& p, const QString& uuid) const;
    PropertyMap charObject(const QString& service, const QString& uuid, const QStringList& flags,
                           const QByteArray& value) const;
    PropertyMap cccdObject(const QString& characteristic) const;

    /// The GATT database appears once a connection is up, as BlueZ resolves it.
    void exportGatt(Peripheral& p);

    Peripheral* byPath(const QString& path);
    Peripheral* byAddress(const QString& address);

    std::int64_t nowMs() const { return m_clock.elapsed(); }

    // --- org.freedesktop.DBus.Properties ---------------------------------------------------------
    QDBusMessage handleProperties(const QDBusMessage& m);

    // --- org.bluez.Adapter1
    // ------------------------------------------------------------------------
    QDBusMessage handleAdapter(const QDBusMessage& m);

    void advertiseAll();
    void advertise(Peripheral& p);

    void setPowered(bool on);

    // --- org.bluez.Device1
    // -------------------------------------------------------------------------
    QDBusMessage handleDevice(const QDBusMessage& m);

    void disconnectPeripheral(Peripheral& p);

    // --- GATT ---------------------------------------------------------------------------------
    QDBusMessage handleGatt(const QDBusMessage& m);

    void applyControl(Peripheral& p, const protocol::ControlCommand& command);

    void witMotionWrite(Peripheral& p, const QByteArray& value);

    // --- streaming ----------------------------------------------------------------------------
    double elapsedS() const { return static_cast<double>(m_clock.nsecsElapsed()) * 1e-9; }

    void tick();

    void emitSample(Peripheral& p, double t, std::uint16_t sequence);

    /// One notification through the simulated air: lost, held back (reordered), delayed or sent.
    void sendNotification(Peripheral& p, const QString& charPath, const QByteArray& value);

    void queue(Peripheral& p, const QString& charPath, const QByteArray& value);

    void emitValue(const QString& charPath, const QByteArray& value);

    // --- org.rehabmotion.FakeBluez1: what the test steers
    // -----------------------------------------
    QDBusMessage handleControl(const QDBusMessage& m);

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

} // namespace rehab::fakebluez
