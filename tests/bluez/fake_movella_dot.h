// The Movella DOT in the BlueZ look-alike (rehab-fake-bluez): its GATT database and how it
// answers reads and writes and encodes its notifications, written from "Movella DOT BLE Service
// Specification" (XD0506P rev. C, 2023) on its own -- it shares no code or constant with the
// workstation's decoder (core/acquisition's movella_dot_protocol), so that a wrong offset, scale
// or UUID there shows up as a test failure rather than agreeing with itself.
#pragma once

#include "rehab/motion/imu_sample.h"

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <optional>
#include <vector>

namespace rehab::fake_dot {

/// Movella's Bluetooth company identifier (table 3) and the advertised name (section 1.2).
inline constexpr quint16 kCompanyId = 2182;
inline const QString kName = QStringLiteral("Movella DOT");
/// The look-alike's magnetometer scale: one of the specification's arbitrary units is this many
/// microtesla (the decoder's default; the fusion uses the direction).
inline constexpr double kMicroTPerUnit = 50.0;

/// "1517xxxx-4947-11e9-8646-d663bd873d93" with `shortId` for xxxx (section 1.1).
QString uuid(std::uint16_t shortId);

struct Characteristic {
    QString path;
    QString uuid;
    QStringList flags;
    bool notifies = false; ///< has a client characteristic configuration descriptor at path + cccd
};
struct Service {
    QString path;
    QString uuid;
    std::vector<Characteristic> characteristics;
};
/// The descriptor path of a notifying characteristic.
QString cccdPath(const Characteristic& c);

/// Tables 2, 5, 12, 20 and 22, under `devicePath`. The medium payload characteristic (0x2003) sits
/// at service0010/char0011 and the control characteristic (0x2001) at service0010/char0014, the
/// battery (0x3001) at service0020/char0021: where the look-alike keeps every device's stream,
/// control and battery.
std::vector<Service> gattDatabase(const QString& devicePath);

struct State {
    bool measuring = false;
    std::uint8_t payloadMode = 0;
    std::uint16_t outputRateHz = 60; ///< table 7's default
    bool charging = false;
};

/// The value of a read of `charUuid`; nullopt when it cannot be read.
std::optional<QByteArray> read(const State& state, const QString& charUuid, const QString& address,
                               std::uint8_t batteryPercent);
/// A write to `charUuid`: empty when accepted, else the reason it was refused. A device control
/// write with the identify bit prints "identify <address> 10 s" on stdout, as the node does.
QString write(State& state, const QString& charUuid, const QByteArray& value,
              const QString& address);
/// The battery characteristic's value (table 21).
QByteArray batteryValue(const State& state, std::uint8_t batteryPercent);

/// One sample as the medium payload characteristic notifies it in payload mode 20, "Rate
/// quantities (with mag)" (tables 15, 17): 34 bytes of data and 6 unused bytes set to 0x00.
QByteArray rateQuantitiesWithMag(std::uint32_t timestampUs, const motion::ImuSample& reading);

} // namespace rehab::fake_dot
