// A private D-Bus daemon standing in for the system bus, and the BlueZ look-alike on it: what the
// Bluetooth integration tests and benchmarks start so that Qt Bluetooth's own BlueZ backend runs
// without an adapter and without touching the machine's real bus.
#pragma once

#include <QDBusMessage>
#include <QObject>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QVariantMap>

namespace rehab::bluez_test {

/// Starts `dbus-daemon` with tests/bluez/private-bus.conf and points DBUS_SYSTEM_BUS_ADDRESS at
/// it (and BLUETOOTH_FORCE_DBUS_LE_VERSION at BlueZ 5.64, so that Qt takes its D-Bus LE backend).
/// Call before anything in the process touches the system bus.
class PrivateBus {
public:
    PrivateBus();
    ~PrivateBus();
    PrivateBus(const PrivateBus&) = delete;
    PrivateBus& operator=(const PrivateBus&) = delete;
    bool isRunning() const { return !m_address.isEmpty(); }
    QString address() const { return m_address; }
    QString error() const { return m_error; }

private:
    QProcess m_daemon;
    QString m_address;
    QString m_error;
};

/// rehab-fake-bluez as a child process on the private bus, steered through
/// org.rehabmotion.FakeBluez1.
class FakeBluez {
public:
    /// Starts it and waits (up to 10 s) until it owns org.bluez; false with error() otherwise.
    bool start(const QStringList& arguments);
    ~FakeBluez();
    QString error() const { return m_error; }

    /// A method of org.rehabmotion.FakeBluez1, synchronously; the reply (an error reply says why).
    QDBusMessage call(const QString& method, const QVariantList& arguments = {}) const;
    struct Stats {
        quint64 samplesSent = 0;
        quint64 notificationsSent = 0;
        quint64 notificationsLost = 0;
        quint32 connects = 0;
    };
    Stats stats(const QString& address) const;

    /// The addresses it gives its devices (docs/protocol.md, "Trying it without hardware").
    static QString sensorAddress(int nodeId);
    static QString witMotionAddress(int index);
    static QString movellaDotAddress(int index);
    static QString unknownAddress(int index);

private:
    QProcess m_process;
    QString m_error;
};

/// Watches the adapter's properties on the bus as any client would (PropertiesChanged), so that a
/// test can wait for the scan to end (Discovering false) or the adapter to power up.
class AdapterWatcher : public QObject {
    Q_OBJECT
public:
    AdapterWatcher();
    bool discovering() const { return m_discovering; }
    int discoveryRuns() const { return m_discoveryRuns; }

Q_SIGNALS:
    void changed();

private Q_SLOTS:
    void onPropertiesChanged(const QString& interface, const QVariantMap& changed,
                             const QStringList& invalidated);

private:
    bool m_discovering = false;
    int m_discoveryRuns = 0; ///< scans that ended
};

} // namespace rehab::bluez_test
