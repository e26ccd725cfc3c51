// The WitMotion BWT901BLE family (an off-the-shelf Bluetooth LE IMU), as a second protocol behind
// the same source interface: 20-byte frames 0x55 0x61 with acceleration, angular rate and the
// device's own angles, and register-read replies 0x55 0x71 that carry the magnetometer. Pure
// functions, no Qt. Tested against the vendor's documentation only (docs/protocol.md says so).
#pragma once

#include "rehab/acquisition/node_protocol.h"
#include "rehab/motion/imu_sample.h"

#include <array>
#include <cstdint>
#include <string_view>
#include <tl/expected.hpp>
#include <vector>

namespace rehab::acquisition::witmotion {

inline constexpr std::string_view kServiceUuid = "0000ffe5-0000-1000-8000-00805f9a34fb";
inline constexpr std::string_view kNotifyUuid = "0000ffe4-0000-1000-8000-00805f9a34fb";
inline constexpr std::string_view kWriteUuid = "0000ffe9-0000-1000-8000-00805f9a34fb";

inline constexpr std::size_t kFrameBytes = 20;
inline constexpr std::uint8_t kHeader = 0x55;
inline constexpr std::uint8_t kFlagData = 0x61;     ///< acc, gyro, angle
inline constexpr std::uint8_t kFlagRegister = 0x71; ///< reply to a register read
inline constexpr std::uint8_t kRegisterMagX = 0x3A; ///< HX, HY, HZ follow

/// A 0x61 frame in the units of the documentation.
struct DataFrame {
    std::array<double, 3> accG{};       ///< count / 32768 * 16 g
    std::array<double, 3> gyrDegPerS{}; ///< count / 32768 * 2000 deg/s
    std::array<double, 3> angleDeg{};   ///< count / 32768 * 180 deg (roll, pitch, yaw)
};

/// A 0x71 frame: the first register and the eight 16-bit registers from it.
struct RegisterFrame {
    std::uint16_t firstRegister = 0;
    std::array<std::int16_t, 8> values{};
};

struct Frame {
    enum class Kind { Data, Register } kind = Kind::Data;
    DataFrame data;
    RegisterFrame registers;
};

tl::expected<Frame, protocol::DropReason> decodeFrame(protocol::Bytes bytes);

/// A notification may hold one or several frames back to back; each goes to `out`, each bad one
/// to `drops`.
void decodeNotification(protocol::Bytes bytes, std::vector<Frame>& out,
                        protocol::DropCounters& drops);

/// The command that asks for register `reg` (FF AA 27 reg 00): the device answers with 0x71.
std::vector<std::uint8_t> readRegisterCommand(std::uint8_t reg);

/// Encodes a data frame (for tests and the documentation's examples).
std::vector<std::uint8_t> encodeDataFrame(const std::array<std::int16_t, 9>& counts);

/// Turns a data frame into a reading in SI units. The magnetometer comes from the latest register
/// reply (`magCounts`), scaled by `magMicroTPerCount`: the documentation of the family does not
/// state the unit consistently, so the scale is a setting (default 1 count = 1 mG = 0.1 uT); the
/// fusion uses the field's direction, not its size.
motion::ImuSample toImuSample(const DataFrame& data, const std::array<std::int16_t, 3>& magCounts,
                              double magMicroTPerCount = 0.1);

} // namespace rehab::acquisition::witmotion
