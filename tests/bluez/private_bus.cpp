// The private bus and the look-alike process for the Bluetooth integration tests.
#include "private_bus.h"

#include <QDBusConnection>
#include <QDBusVariant>

namespace rehab::bluez_test {

PrivateBus::PrivateBus() {
    m_daemon.setProgram(QStringLiteral("dbus-daemon"));
    m_daemon.setArguments(
        {QStringLiteral("--config-file=") + QStringLiteral(REHAB_PRIVATE_BUS_CONF),
         QStringLiteral("--print-address=1"), QStringLiteral("--nofork"),
         QStringLiteral("--nopidfile")});
    m_daemon.setProcessChannelMode(QProcess::SeparateChannels);
    m_daemon.start();
    if (!m_daemon.waitForStarted(10000)) {
        m_error = QStringLiteral("dbus-daemon did not start (%1); install the Debian package dbus")
                      .arg(m_daemon.errorString());
        return;
    }
    // the daemon prints its address once it listens
    while (!m_daemon.canReadLine() && m_daemon.waitForReadyRead(10000)) {
    }
    const QString line = QString::fromLocal8Bit(m_daemon.readLine()).trimmed();
    if (line.isEmpty()) {
        m_error = QStringLiteral("dbus-daemon printed no address: %1")
                      .arg(QString::fromLocal8Bit(m_daemon.readAllStandardError()));
        return;
    }
    m_address = line;
    qputenv("DBUS_SYSTEM_BUS_ADDRESS", m_address.toLocal8Bit());
    qputenv("BLUETOOTH_FORCE_DBUS_LE_VERSION", "5.64");
}

PrivateBus::~PrivateBus() {
    if (m_daemon.state() != QProcess::NotRunning) {
        m_daemon.terminate();
        if (!m_daemon.waitForFinished(5000)) {
            m_daemon.kill();
            m_daemon.waitForFinished(5000);
        }
    }
}

bool FakeBluez::start(const QStringList& arguments) {
    m_process.setProgram(QStringLiteral(REHAB_FAKE_BLUEZ));
    m_process.setArguments(arguments);
    m_process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    m_process.start();
    if (!m_process.waitForStarted(10000)) {
        m_error = m_process.errorString();
        return false;
    }
    // it prints "ready ..." once it owns org.bluez
    while (!m_process.canReadLine() && m_process.waitForReadyRead(10000)) {
    }
    const QByteArray line = m_process.readLine();
    if (!line.startsWith("ready")) {
        m_error =
            QStringLiteral("the look-alike did not come up: %1").arg(QString::fromLocal8Bit(line));
        return false;
    }
    return true;
}

FakeBluez::~FakeBluez() {
    if (m_process.state() != QProcess::NotRunning) {
        m_process.terminate();
        if (!m_process.waitForFinished(5000)) {
            m_process.kill();
            m_process.waitForFinished(5000);
        }
    }
}

QDBusMessage FakeBluez::call(const QString& method, const QVariantList& arguments) const {
    QDBusMessage message = QDBusMessage::createMethodCall(
        QStringLiteral("org.bluez"), QStringLiteral("/org/rehabmotion/FakeBluez"),
        QStringLiteral("org.rehabmotion.FakeBluez1"), method);
    message.setArguments(arguments);
    return QDBusConnection::systemBus().call(message, QDBus::Block, 10000);
}

FakeBluez::Stats FakeBluez::stats(const QString& address) const {
    const QDBusMessage reply = call(QStringLiteral("Stats"), {address});
    Stats s;
    const auto args = reply.arguments();
    if (reply.type() == QDBusMessage::ReplyMessage && args.size() == 4) {
        s.samplesSent = args.at(0).toULongLong();
        s.notificationsSent = args.at(1).toULongLong();
        s.notificationsLost = args.at(2).toULongLong();
        s.connects = args.at(3).toUInt();
    }
    return s;
}

QString FakeBluez::sensorAddress(int nodeId) {
    return QStringLiteral("C0:FF:EE:00:00:%1").arg(nodeId, 2, 16, QLatin1Char('0')).toUpper();
}
QString FakeBluez::witMotionAddress(int index) {
    return QStringLiteral("C0:FF:EE:01:00:%1").arg(index, 2, 16, QLatin1Char('0')).toUpper();
}
QString FakeBluez::movellaDotAddress(int index) {
    return QStringLiteral("C0:FF:EE:03:00:%1").arg(index, 2, 16, QLatin1Char('0')).toUpper();
}
QString FakeBluez::unknownAddress(int index) {
    return QStringLiteral("C0:FF:EE:02:00:%1").arg(index, 2, 16, QLatin1Char('0')).toUpper();
}

AdapterWatcher::AdapterWatcher() {
    QDBusConnection::systemBus().connect(
        QStringLiteral("org.bluez"), QStringLiteral("/org/bluez/hci0"),
        QStringLiteral("org.freedesktop.DBus.Properties"), QStringLiteral("PropertiesChanged"),
        this, SLOT(onPropertiesChanged(QString, QVariantMap, QStringList)));
}

void AdapterWatcher::onPropertiesChanged(const QString& interface, const QVariantMap& changed,
                                         const QStringList& invalidated) {
    static_cast<void>(invalidated);
    if (interface != QStringLiteral("org.bluez.Adapter1") ||
        !changed.contains(QStringLiteral("Discovering"))) {
        return;
    }
    const bool now = changed.value(QStringLiteral("Discovering")).toBool();
    if (m_discovering && !now) {
        ++m_discoveryRuns;
    }
    m_discovering = now;
    Q_EMIT this->changed();
}

} // namespace rehab::bluez_test
