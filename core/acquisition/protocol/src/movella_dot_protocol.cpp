// Movella DOT payloads, control writes and timestamps.
#include "rehab/acquisition/movella_dot_protocol.h"

#include <bit>
#include <cmath>
#include <limits>
#include <numbers>

namespace rehab::acquisition::movella_dot {

namespace {
std::uint32_t readU32(protocol::Bytes b, std::size_t at) {
    return static_cast<std::uint32_t>(b[at]) | (static_cast<std::uint32_t>(b[at + 1]) << 8) |
           (static_cast<std::uint32_t>(b[at + 2]) << 16) |
           (static_cast<std::uint32_t>(b[at + 3]) << 24);
}
/// IEEE-754 binary32, little-endian (spec 1.3 and the note under table 17).
float readF32(protocol::Bytes b, std::size_t at) {
    return std::bit_cast<float>(readU32(b, at));
}
std::int16_t readI16(protocol::Bytes b, std::size_t at) {
    return static_cast<std::int16_t>(static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8)));
}
bool finite(const std::array<float, 3>& v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}
/// Where acceleration starts: after the timestamp, and in custom mode 5 after the quaternion.
std::size_t accelerationOffset(PayloadMode mode) {
    return mode == PayloadMode::CustomMode5 ? 4 + 16 : 4;
}
} // namespace

std::size_t payloadBytes(PayloadMode mode) {
    switch (mode) {
    case PayloadMode::RateQuantitiesWithMag:
        return 34;
    case PayloadMode::RateQuantities:
        return 28;
    case PayloadMode::CustomMode5:
        return 44;
    }
    return 0;
}

std::string_view payloadCharacteristicUuid(PayloadMode mode) {
    return mode == PayloadMode::CustomMode5 ? kLongPayloadUuid : kMediumPayloadUuid;
}

bool hasMagnetometer(PayloadMode mode) {
    return mode == PayloadMode::RateQuantitiesWithMag;
}

tl::expected<Measurement, protocol::DropReason> decodePayload(PayloadMode mode,
                                                              protocol::Bytes bytes) {
    using protocol::DropReason;
    const std::size_t used = payloadBytes(mode);
    const std::size_t full =
        mode == PayloadMode::CustomMode5 ? kLongPayloadBytes : kMediumPayloadBytes;
    if (used == 0 || (bytes.size() != used && bytes.size() != full)) {
        return tl::unexpected(DropReason::DotWrongLength);
    }
    for (std::size_t i = used; i < bytes.size(); ++i) {
        if (bytes[i] != 0) {
            return tl::unexpected(DropReason::DotBadPadding);
        }
    }
    Measurement m;
    m.timestampUs = readU32(bytes, 0);
    const std::size_t acc = accelerationOffset(mode);
    for (std::size_t i = 0; i < 3; ++i) {
        m.accMPerS2[i] = readF32(bytes, acc + 4 * i);
        m.gyrDegPerS[i] = readF32(bytes, acc + 12 + 4 * i);
    }
    if (hasMagnetometer(mode)) {
        for (std::size_t i = 0; i < 3; ++i) {
            m.magRaw[i] = readI16(bytes, acc + 24 + 2 * i);
        }
        m.hasMag = true;
    }
    if (!finite(m.accMPerS2) || !finite(m.gyrDegPerS)) {
        return tl::unexpected(DropReason::DotNotFinite);
    }
    return m;
}

motion::ImuSample toImuSample(const Measurement& m, double magMicroTPerUnit) {
    motion::ImuSample s;
    constexpr double kDegToRad = std::numbers::pi / 180.0;
    constexpr double kMagUnitsPerCount = 1.0 / 4096.0; // 12 fraction bits
    for (Eigen::Index i = 0; i < 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        s.accMPerS2[i] = m.accMPerS2[k];
        s.gyrRadPerS[i] = m.gyrDegPerS[k] * kDegToRad;
        // Without a field the six-axis filters still run; a nine-axis one sees NaN and says so.
        s.magMicroT[i] = m.hasMag ? m.magRaw[k] * kMagUnitsPerCount * magMicroTPerUnit
                                  : std::numeric_limits<double>::quiet_NaN();
    }
    return s;
}

std::vector<std::uint8_t> startCommand(PayloadMode mode) {
    return {kControlTypeMeasurement, 0x01, static_cast<std::uint8_t>(mode)};
}

std::vector<std::uint8_t> stopCommand(PayloadMode mode) {
    return {kControlTypeMeasurement, 0x00, static_cast<std::uint8_t>(mode)};
}

std::vector<std::uint8_t> outputRateCommand(std::uint16_t rateHz) {
    std::vector<std::uint8_t> out(kDeviceControlBytes, 0x00);
    out[0] = 0x10; // visit index b4: output rate
    out[24] = static_cast<std::uint8_t>(rateHz & 0xFFU);
    out[25] = static_cast<std::uint8_t>(rateHz >> 8);
    return out;
}

std::vector<std::uint8_t> identifyCommand() {
    std::vector<std::uint8_t> out(kDeviceControlBytes, 0x00);
    out[0] = 0x01; // visit index b0: identifying
    out[1] = 0x01;
    return out;
}

tl::expected<DeviceInfo, std::string_view> decodeDeviceInfo(protocol::Bytes bytes) {
    if (bytes.size() != kDeviceInfoBytes) {
        return tl::unexpected(std::string_view("the device info is not 34 bytes long"));
    }
    // MAC (6), firmware major, minor, revision (3), build date and time (7), SoftDevice (4),
    // serial number (8), short product code (6)
    DeviceInfo info;
    info.firmwareMajor = bytes[6];
    info.firmwareMinor = bytes[7];
    info.firmwareRevision = bytes[8];
    for (std::size_t i = 0; i < 8; ++i) {
        info.serialNumber |= static_cast<std::uint64_t>(bytes[20 + i]) << (8 * i);
    }
    for (std::size_t i = 28; i < 34 && bytes[i] != 0; ++i) {
        if (bytes[i] < 0x20 || bytes[i] > 0x7E) {
            return tl::unexpected(std::string_view("the product code is not printable text"));
        }
        info.productCode.push_back(static_cast<char>(bytes[i]));
    }
    return info;
}

std::optional<Battery> decodeBattery(protocol::Bytes bytes) {
    if (bytes.size() != 2 || bytes[0] > 100 || bytes[1] > 1) {
        return std::nullopt;
    }
    return Battery{bytes[0], bytes[1] == 1};
}

std::int64_t TimestampUnwrapper::unwrap(std::uint32_t timestampUs) {
    if (!m_started) {
        m_started = true;
        m_unwrappedUs = timestampUs;
    } else {
        // The difference modulo 2^32, read as signed: forward across the wrap, or slightly back
        // for a reordered packet.
        m_unwrappedUs += static_cast<std::int32_t>(timestampUs - m_last);
    }
    m_last = timestampUs;
    return m_unwrappedUs;
}

std::uint16_t sequenceOf(std::int64_t unwrappedUs, double rateHz) {
    const auto periods = std::llround(static_cast<double>(unwrappedUs) * rateHz * 1e-6);
    return static_cast<std::uint16_t>(static_cast<std::uint64_t>(periods) & 0xFFFFU);
}

} // namespace rehab::acquisition::movella_dot
