// The look-alike's Movella DOT, from the specification's tables.
#include "fake_movella_dot.h"

#include <QRegularExpression>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace rehab::fake_dot {

namespace {
constexpr double kRadToDeg = 57.29577951308232;
constexpr std::uint8_t kModeRateQuantitiesWithMag = 20;

void putU32(QByteArray& out, std::uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8) {
        out.append(static_cast<char>((v >> shift) & 0xFFU));
    }
}
void putF32(QByteArray& out, double v) {
    const auto f = static_cast<float>(v);
    std::uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof bits);
    putU32(out, bits);
}
void putI16(QByteArray& out, double v) {
    const auto i = static_cast<std::int16_t>(std::clamp(std::lround(v), -32768L, 32767L));
    const auto u = static_cast<std::uint16_t>(i);
    out.append(static_cast<char>(u & 0xFFU));
    out.append(static_cast<char>(u >> 8));
}
std::uint8_t byteAt(const QByteArray& v, int i) {
    return static_cast<std::uint8_t>(v.at(i));
}
} // namespace

QString uuid(std::uint16_t shortId) {
    return QStringLiteral("1517%1-4947-11e9-8646-d663bd873d93")
        .arg(shortId, 4, 16, QLatin1Char('0'));
}

QString cccdPath(const Characteristic& c) {
    // the handle after the characteristic's value: charNNNN -> desc(NNNN + 2)
    static const QRegularExpression handle(QStringLiteral("char([0-9a-f]{4})$"));
    const auto m = handle.match(c.path);
    const int h = m.captured(1).toInt(nullptr, 16) + 2;
    return c.path + QStringLiteral("/desc%1").arg(h, 4, 16, QLatin1Char('0'));
}

std::vector<Service> gattDatabase(const QString& devicePath) {
    const QStringList read{QStringLiteral("read")};
    const QStringList readWrite{QStringLiteral("read"), QStringLiteral("write")};
    const QStringList notify{QStringLiteral("notify")};
    const QStringList readNotify{QStringLiteral("read"), QStringLiteral("notify")};
    const auto path = [&](const char* service, const char* characteristic) {
        return devicePath + QLatin1Char('/') + QLatin1String(service) + QLatin1Char('/') +
               QLatin1String(characteristic);
    };
    return {
        {devicePath + QStringLiteral("/service0010"),
         uuid(0x2000),
         {{path("service0010", "char0011"), uuid(0x2003), notify, true},     // medium payload
          {path("service0010", "char0014"), uuid(0x2001), readWrite, false}, // control
          {path("service0010", "char0016"), uuid(0x2002), notify, true},     // long payload
          {path("service0010", "char0019"), uuid(0x2004), notify, true},     // short payload
          {path("service0010", "char001c"), uuid(0x2006), readWrite, false},
          {path("service0010", "char001e"), uuid(0x2007), read, false}}},
        {devicePath + QStringLiteral("/service0020"),
         uuid(0x3000),
         {{path("service0020", "char0021"), uuid(0x3001), readNotify, true}}},
        {devicePath + QStringLiteral("/service0030"),
         uuid(0x1000),
         {{path("service0030", "char0031"), uuid(0x1001), read, false},
          {path("service0030", "char0033"), uuid(0x1002), readWrite, false},
          {path("service0030", "char0035"), uuid(0x1004), notify, true}}},
        {devicePath + QStringLiteral("/service0040"),
         uuid(0x7000),
         {{path("service0040", "char0041"), uuid(0x7001), {QStringLiteral("write")}, false},
          {path("service0040", "char0043"), uuid(0x7002), read, false},
          {path("service0040", "char0045"), uuid(0x7003), notify, true}}},
    };
}

QByteArray batteryValue(const State& state, std::uint8_t batteryPercent) {
    QByteArray v;
    v.append(static_cast<char>(batteryPercent));
    v.append(static_cast<char>(state.charging ? 1 : 0));
    return v;
}

std::optional<QByteArray> read(const State& state, const QString& charUuid, const QString& address,
                               std::uint8_t batteryPercent) {
    if (charUuid == uuid(0x2001)) {
        QByteArray v;
        v.append(char(1));
        v.append(static_cast<char>(state.measuring ? 1 : 0));
        v.append(static_cast<char>(state.payloadMode));
        return v;
    }
    if (charUuid == uuid(0x1001)) {
        // table 6: MAC (6), firmware 2.6.0, build 2023-07-01 12:00:00, SoftDevice (4), serial (8),
        // short product code (6): not a Movella one, so that the workstation labels it simulated
        QByteArray v;
        for (const auto& part : address.split(QLatin1Char(':'))) {
            v.prepend(static_cast<char>(part.toUInt(nullptr, 16))); // BD_ADDR, little-endian
        }
        v.append(char(2));
        v.append(char(6));
        v.append(char(0));
        v.append(static_cast<char>(2023 & 0xFF));
        v.append(static_cast<char>(2023 >> 8));
        v.append(char(7));
        v.append(char(1));
        v.append(char(12));
        v.append(char(0));
        v.append(char(0));
        putU32(v, 7002000);
        v.append(QByteArray(8, '\x01'));
        v.append("XS-SIM", 6);
        return v;
    }
    if (charUuid == uuid(0x1002)) {
        QByteArray v(32, '\0'); // table 7: tag name at 8, output rate at 24
        v[3] = char(10);
        v[5] = char(30);
        const QByteArray tag = kName.toLatin1();
        v[7] = static_cast<char>(tag.size());
        v.replace(8, static_cast<int>(tag.size()), tag);
        v[24] = static_cast<char>(state.outputRateHz & 0xFF);
        v[25] = static_cast<char>(state.outputRateHz >> 8);
        return v;
    }
    if (charUuid == uuid(0x2006)) {
        return QByteArray::fromHex("0800"); // table 18: default status
    }
    if (charUuid == uuid(0x2007)) {
        return QByteArray(1, '\0');
    }
    if (charUuid == uuid(0x7002)) {
        return QByteArray();
    }
    if (charUuid == uuid(0x3001)) {
        return batteryValue(state, batteryPercent);
    }
    return std::nullopt;
}

QString write(State& state, const QString& charUuid, const QByteArray& value,
              const QString& address) {
    if (charUuid == uuid(0x2001)) {
        if (value.size() != 3 || byteAt(value, 0) != 1 || byteAt(value, 1) > 1) {
            return QStringLiteral("control: not type 1 with action 0 or 1");
        }
        if (byteAt(value, 1) == 0) {
            state.measuring = false;
            return {};
        }
        if (byteAt(value, 2) != kModeRateQuantitiesWithMag) {
            return QStringLiteral("payload mode %1 is not simulated").arg(byteAt(value, 2));
        }
        state.payloadMode = byteAt(value, 2);
        state.measuring = true;
        return {};
    }
    if (charUuid == uuid(0x1002)) {
        if (value.size() != 32) {
            return QStringLiteral("device control is 32 bytes");
        }
        const std::uint8_t visit = byteAt(value, 0);
        if ((visit & 0x10U) != 0) {
            const auto rate =
                static_cast<std::uint16_t>(byteAt(value, 24) | (byteAt(value, 25) << 8));
            constexpr std::array<std::uint16_t, 9> kRates{1, 4, 10, 12, 15, 20, 30, 60, 120};
            if (state.measuring || std::find(kRates.begin(), kRates.end(), rate) == kRates.end()) {
                return QStringLiteral("output rate %1 Hz refused").arg(rate);
            }
            state.outputRateHz = rate;
        }
        if ((visit & 0x01U) != 0 && byteAt(value, 1) == 1) {
            std::printf("identify %s 10 s\n", qPrintable(address));
            std::fflush(stdout);
        }
        return {};
    }
    if (charUuid == uuid(0x2006)) {
        return value.size() == 2 ? QString() : QStringLiteral("orientation reset is 2 bytes");
    }
    return QStringLiteral("not writable in the look-alike");
}

QByteArray rateQuantitiesWithMag(std::uint32_t timestampUs, const motion::ImuSample& reading) {
    QByteArray v;
    putU32(v, timestampUs);
    for (int i = 0; i < 3; ++i) {
        putF32(v, reading.accMPerS2[i]); // m/s^2, specific force as the DOT's accelerometer
    }
    for (int i = 0; i < 3; ++i) {
        putF32(v, reading.gyrRadPerS[i] * kRadToDeg); // deg/s
    }
    for (int i = 0; i < 3; ++i) {
        putI16(v, reading.magMicroT[i] / kMicroTPerUnit * 4096.0); // 12 fraction bits
    }
    v.append(QByteArray(40 - v.size(), '\0'));
    return v;
}

} // namespace rehab::fake_dot
