// The Movella DOT (formerly Xsens DOT), an off-the-shelf Bluetooth LE IMU, as a third protocol
// behind the same source interface: the measurement service's payload modes that carry calibrated
// inertial data (acceleration in m/s^2, angular velocity in deg/s and, in one of them, the
// magnetic field), the control write that starts streaming, the 32-bit microsecond timestamp and
// the battery characteristic. Pure functions, no Qt. Written from "Movella DOT BLE Service
// Specification", document XD0506P, revision C (Movella, July 2023), tables 2-21; never tested on
// a real sensor (docs/protocol.md, "Movella DOT", says so).
#pragma once

#include "rehab/acquisition/node_protocol.h"
#include "rehab/motion/imu_sample.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <tl/expected.hpp>
#include <vector>

namespace rehab::acquisition::movella_dot {

// Every attribute is 1517xxxx-4947-11e9-8646-d663bd873d93 (spec section 1.1, table 2).
inline constexpr std::string_view kConfigServiceUuid = "15171000-4947-11e9-8646-d663bd873d93";
inline constexpr std::string_view kDeviceInfoUuid = "15171001-4947-11e9-8646-d663bd873d93";
inline constexpr std::string_view kDeviceControlUuid = "15171002-4947-11e9-8646-d663bd873d93";
inline constexpr std::string_view kDeviceReportUuid = "15171004-4947-11e9-8646-d663bd873d93";
inline constexpr std::string_view kMeasurementServiceUuid = "15172000-4947-11e9-8646-d663bd873d93";
inline constexpr std::string_view kControlUuid = "15172001-4947-11e9-8646-d663bd873d93";
inline constexpr std::string_view kLongPayloadUuid = "15172002-4947-11e9-8646-d663bd873d93";
inline constexpr std::string_view kMediumPayloadUuid = "15172003-4947-11e9-8646-d663bd873d93";
inline constexpr std::string_view kShortPayloadUuid = "15172004-4947-11e9-8646-d663bd873d93";
inline constexpr std::string_view kBatteryServiceUuid = "15173000-4947-11e9-8646-d663bd873d93";
inline constexpr std::string_view kBatteryUuid = "15173001-4947-11e9-8646-d663bd873d93";
inline constexpr std::string_view kMessageServiceUuid = "15177000-4947-11e9-8646-d663bd873d93";

/// Movella Technologies B.V.'s Bluetooth company identifier (table 3), in the advertisement's
/// manufacturer data together with the device name.
inline constexpr std::uint16_t kCompanyId = 2182; // 0x0886

inline constexpr std::size_t kControlBytes = 3;        ///< table 13
inline constexpr std::size_t kDeviceInfoBytes = 34;    ///< table 6
inline constexpr std::size_t kDeviceControlBytes = 32; ///< table 7
inline constexpr std::size_t kLongPayloadBytes = 63;   ///< table 12
inline constexpr std::size_t kMediumPayloadBytes = 40;
inline constexpr std::uint8_t kControlTypeMeasurement = 1;
/// Output rates the device control characteristic accepts (table 7); 60 Hz is the default and
/// what the workstation asks for, 120 Hz is for the sensor's own recording.
inline constexpr std::uint16_t kStreamingRateHz = 60;

/// The payload modes with calibrated inertial data in the sensor frame (tables 13-15, 17). The
/// others carry the sensor's own orientation, free acceleration, or increments the workstation
/// does not use, or "can only be parsed through the SDK" (the high-fidelity modes).
enum class PayloadMode : std::uint8_t {
    RateQuantitiesWithMag = 20, ///< medium: timestamp, acceleration, angular velocity, mag (34 B)
    RateQuantities = 21,        ///< medium: timestamp, acceleration, angular velocity (28 B)
    CustomMode5 = 26,           ///< long: timestamp, quaternion, acceleration, angular vel. (44 B)
};

/// The mode the workstation streams: the only one with the magnetic field.
inline constexpr PayloadMode kStreamingMode = PayloadMode::RateQuantitiesWithMag;

/// The bytes a mode's data take (tables 14, 15).
std::size_t payloadBytes(PayloadMode mode);
/// The characteristic that notifies the mode's data: the medium (0x2003) or long (0x2002) one.
std::string_view payloadCharacteristicUuid(PayloadMode mode);
bool hasMagnetometer(PayloadMode mode);

/// One notification, in the units of the specification (table 17).
struct Measurement {
    std::uint32_t timestampUs = 0;        ///< the sensor's clock; wraps after 2^32 us (71.6 min)
    std::array<float, 3> accMPerS2{};     ///< calibrated, sensor frame, gravity included
    std::array<float, 3> gyrDegPerS{};    ///< sensor frame
    std::array<std::int16_t, 3> magRaw{}; ///< fixed point, 12 fraction bits, "a.u." (mode 20)
    bool hasMag = false;
};

/// Decodes one notification of `mode`. It must be the mode's length, or the characteristic's
/// full length with the unused trailing bytes zero, as the specification sets them.
tl::expected<Measurement, protocol::DropReason> decodePayload(PayloadMode mode,
                                                              protocol::Bytes bytes);

/// Turns a measurement into a reading in SI units. The magnetic field comes in arbitrary units
/// (the specification states none): one unit is taken as `magMicroTPerUnit`, a typical
/// mid-latitude field strength by default; the fusion uses the field's direction and checks its
/// size only against the session's own reference.
motion::ImuSample toImuSample(const Measurement& m, double magMicroTPerUnit = 50.0);

/// The control write (0x2001) that starts measuring in `mode` (type 1, action 1, mode), and the
/// one that stops it (action 0).
std::vector<std::uint8_t> startCommand(PayloadMode mode);
std::vector<std::uint8_t> stopCommand(PayloadMode mode);
/// The device control write (0x1002) that sets the output rate (visit index bit 4, the rate as a
/// little-endian u16 at offset 24; every other field is ignored by the sensor).
std::vector<std::uint8_t> outputRateCommand(std::uint16_t rateHz);
/// The device control write that makes the sensor's LED blink (visit index bit 0, identifying
/// 0x01); the specification fixes the blinking at 10 s.
std::vector<std::uint8_t> identifyCommand();
inline constexpr int kIdentifySeconds = 10;

/// The device info characteristic (0x1001, table 6), the parts the workstation uses.
struct DeviceInfo {
    int firmwareMajor = 0;
    int firmwareMinor = 0;
    int firmwareRevision = 0;
    std::uint64_t serialNumber = 0;
    std::string productCode; ///< "XS-T01" (DOT v1), "XS-T02" (v2)
};
tl::expected<DeviceInfo, std::string_view> decodeDeviceInfo(protocol::Bytes bytes);
/// The product code the BlueZ look-alike's simulated DOTs report, so that their data is labelled
/// simulated (the RehabMotion nodes' sensor type 0x7F); not a Movella product code.
inline constexpr std::string_view kSimulatedProductCode = "XS-SIM";

/// The battery characteristic (0x3001): level in percent and whether it charges (table 21).
struct Battery {
    int percent = 0;
    bool charging = false;
};
std::optional<Battery> decodeBattery(protocol::Bytes bytes);

/// Keeps the 32-bit microsecond timestamp going past its wrap: successive samples must be less
/// than 2^31 us (35.8 min) apart, which a streaming sensor always is.
class TimestampUnwrapper {
public:
    std::int64_t unwrap(std::uint32_t timestampUs);
    void reset() { m_started = false; }

private:
    bool m_started = false;
    std::uint32_t m_last = 0;
    std::int64_t m_unwrappedUs = 0;
};

/// The DOT counts no samples; the timeline's sample counter is the unwrapped time in periods of
/// the output rate, modulo 2^16.
std::uint16_t sequenceOf(std::int64_t unwrappedUs, double rateHz);

} // namespace rehab::acquisition::movella_dot
