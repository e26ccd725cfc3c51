// WitMotion BWT901BLE frames.
#include "rehab/acquisition/witmotion_protocol.h"

#include <numbers>

namespace rehab::acquisition::witmotion {

namespace {
constexpr double kGravityMPerS2 = 9.80665;

std::int16_t readI16(protocol::Bytes b, std::size_t at) {
    return static_cast<std::int16_t>(static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8)));
}
} // namespace

tl::expected<Frame, protocol::DropReason> decodeFrame(protocol::Bytes bytes) {
    using protocol::DropReason;
    if (bytes.size() < kFrameBytes) {
        return tl::unexpected(DropReason::WitTooShort);
    }
    if (bytes.size() > kFrameBytes) {
        return tl::unexpected(DropReason::TooLong);
    }
    if (bytes[0] != kHeader || (bytes[1] != kFlagData && bytes[1] != kFlagRegister)) {
        return tl::unexpected(DropReason::WitBadHeader);
    }
    Frame frame;
    if (bytes[1] == kFlagData) {
        frame.kind = Frame::Kind::Data;
        for (std::size_t i = 0; i < 3; ++i) {
            frame.data.accG[i] = readI16(bytes, 2 + 2 * i) / 32768.0 * 16.0;
            frame.data.gyrDegPerS[i] = readI16(bytes, 8 + 2 * i) / 32768.0 * 2000.0;
            frame.data.angleDeg[i] = readI16(bytes, 14 + 2 * i) / 32768.0 * 180.0;
        }
    } else {
        frame.kind = Frame::Kind::Register;
        frame.registers.firstRegister = static_cast<std::uint16_t>(bytes[2] | (bytes[3] << 8));
        for (std::size_t i = 0; i < 8; ++i) {
            frame.registers.values[i] = readI16(bytes, 4 + 2 * i);
        }
    }
    return frame;
}

void decodeNotification(protocol::Bytes bytes, std::vector<Frame>& out,
                        protocol::DropCounters& drops) {
    if (bytes.size() < kFrameBytes) {
        drops.add(protocol::DropReason::WitTooShort);
        return;
    }
    for (std::size_t at = 0; at + kFrameBytes <= bytes.size(); at += kFrameBytes) {
        auto frame = decodeFrame(bytes.subspan(at, kFrameBytes));
        if (frame) {
            out.push_back(*frame);
        } else {
            drops.add(frame.error());
        }
    }
    if (bytes.size() % kFrameBytes != 0) {
        drops.add(protocol::DropReason::WitTooShort); // a trailing partial frame
    }
}

std::vector<std::uint8_t> readRegisterCommand(std::uint8_t reg) {
    return {0xFF, 0xAA, 0x27, reg, 0x00};
}

std::vector<std::uint8_t> encodeDataFrame(const std::array<std::int16_t, 9>& counts) {
    std::vector<std::uint8_t> out{kHeader, kFlagData};
    for (const std::int16_t c : counts) {
        const auto u = static_cast<std::uint16_t>(c);
        out.push_back(static_cast<std::uint8_t>(u & 0xFFU));
        out.push_back(static_cast<std::uint8_t>(u >> 8));
    }
    return out;
}

motion::ImuSample toImuSample(const DataFrame& data, const std::array<std::int16_t, 3>& magCounts,
                              double magMicroTPerCount) {
    motion::ImuSample s;
    const double degToRad = std::numbers::pi / 180.0;
    for (Eigen::Index i = 0; i < 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        s.accMPerS2[i] = data.accG[k] * kGravityMPerS2;
        s.gyrRadPerS[i] = data.gyrDegPerS[k] * degToRad;
        s.magMicroT[i] = magCounts[k] * magMicroTPerCount;
    }
    return s;
}

} // namespace rehab::acquisition::witmotion
