// The RehabMotion node protocol (docs/protocol.md): encoding and decoding of the bytes that sensor
// and sink nodes exchange with the workstation over Bluetooth LE. Pure functions and small value
// types only, no Qt and no Bluetooth types, so the codec runs under the fuzzer and in the simulated
// suit exactly as it runs for real nodes. Every rejected payload comes back with its reason.
#pragma once

#include "rehab/motion/imu_sample.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <tl/expected.hpp>
#include <vector>

namespace rehab::acquisition::protocol {

using Bytes = std::span<const std::uint8_t>;

// --- GATT identifiers (128-bit UUIDs as text, as Qt's QBluetoothUuid parses them) ---------------
inline constexpr std::string_view kSensorServiceUuid = "7e1a1000-5c2f-4b8e-9d3a-2f6b1c0e8a41";
inline constexpr std::string_view kSensorStreamUuid = "7e1a1001-5c2f-4b8e-9d3a-2f6b1c0e8a41";
inline constexpr std::string_view kSensorControlUuid = "7e1a1002-5c2f-4b8e-9d3a-2f6b1c0e8a41";
inline constexpr std::string_view kSensorInfoUuid = "7e1a1003-5c2f-4b8e-9d3a-2f6b1c0e8a41";
inline constexpr std::string_view kSinkServiceUuid = "7e1a2000-5c2f-4b8e-9d3a-2f6b1c0e8a41";
inline constexpr std::string_view kSinkStreamUuid = "7e1a2001-5c2f-4b8e-9d3a-2f6b1c0e8a41";
inline constexpr std::string_view kSinkControlUuid = "7e1a2002-5c2f-4b8e-9d3a-2f6b1c0e8a41";
inline constexpr std::string_view kSinkInfoUuid = "7e1a2003-5c2f-4b8e-9d3a-2f6b1c0e8a41";

// --- Sizes -----------------------------------------------------------------------------------
inline constexpr std::uint8_t kProtocolVersion = 1;
inline constexpr std::size_t kFrameHeaderBytes = 3;   ///< type, version, sample count
inline constexpr std::size_t kSampleRecordBytes = 27; ///< one sample of one node
inline constexpr std::size_t kCrcBytes = 2;
/// A frame never exceeds 512 bytes (the largest ATT attribute value): 18 samples of 27 bytes.
inline constexpr std::size_t kMaxSamplesPerFrame = 18;
inline constexpr std::size_t kMaxFrameBytes =
    kFrameHeaderBytes + kMaxSamplesPerFrame * kSampleRecordBytes + kCrcBytes;
inline constexpr std::size_t kDeviceInfoBytes = 26;
/// The int16 value no sensor produces (the ranges are symmetric); a node never sends it.
inline constexpr std::int16_t kInvalidCount = -32768;
/// Status bits 6 and 7 are reserved and must be zero in protocol version 1.
inline constexpr std::uint8_t kStatusReservedMask = 0xC0;

enum class FrameType : std::uint8_t {
    Sensor = 0x01, ///< samples of the node that sends the frame (all records carry its id)
    Sink = 0x02,   ///< samples of several sub-nodes collected by a sink node
};

/// Status byte of a sample record.
enum StatusBit : std::uint8_t {
    kStatusGyroSaturated = 0x01,
    kStatusAccSaturated = 0x02,
    kStatusMagSaturated = 0x04,
    kStatusMagStale = 0x08,   ///< the magnetometer (slower than the rest) repeats its last reading
    kStatusLowBattery = 0x10, ///< below 10 %
    kStatusClockResync = 0x20 ///< the node's clock was adjusted before this sample
};

/// One sample of one node, exactly as on the air (raw counts; scales from DeviceInfo).
struct RawSample {
    std::uint16_t nodeId = 0;
    std::uint16_t sequence = 0;    ///< +1 per sample, wraps 65535 -> 0
    std::uint32_t timestampUs = 0; ///< the node's clock, wraps after 2^32 us (71.6 min)
    std::array<std::int16_t, 3> gyr{};
    std::array<std::int16_t, 3> acc{};
    std::array<std::int16_t, 3> mag{};
    std::uint8_t status = 0;

    friend bool operator==(const RawSample&, const RawSample&) = default;
};

/// A decoded frame. A fixed array, so decoding never allocates.
struct Frame {
    FrameType type = FrameType::Sensor;
    std::uint8_t count = 0;
    std::array<RawSample, kMaxSamplesPerFrame> samples{};

    std::span<const RawSample> view() const { return {samples.data(), count}; }
};

/// Why a payload was dropped. Each has a counter (DropCounters) and a sentence (describe()).
enum class DropReason : std::uint8_t {
    TooShort, ///< fewer bytes than a header, one record and a CRC
    TooLong,  ///< more than kMaxFrameBytes
    UnknownFrameType,
    UnsupportedVersion,
    BadSampleCount, ///< zero or more than kMaxSamplesPerFrame
    LengthMismatch, ///< the length does not match the sample count
    BadCrc,
    ReservedNodeId, ///< node id 0 or 0xFFFF
    ReservedStatusBits,
    InvalidCount, ///< a reading of -32768
    MixedNodesInSensorFrame,
    SequenceNotConsecutive, ///< two records of one node in a frame are not consecutive
    TimestampNotIncreasing, ///< two records of one node in a frame go back in time (modulo 2^32)
    FragmentLost,           ///< a fragment of a frame went missing (fragment counter jumped)
    FragmentOverflow,       ///< the fragments add up to more than kMaxFrameBytes
    BadFragmentHeader,      ///< reserved bits set, or a continuation without a start
    DuplicateSample,        ///< timeline: a sequence number already delivered
    LateSample,             ///< timeline: arrived after its gap had been closed
    WitBadHeader,           ///< WitMotion: not 0x55 followed by a known flag
    WitTooShort,
    DotWrongLength, ///< Movella DOT: not the length of the payload mode that was started
    DotBadPadding,  ///< Movella DOT: the unused trailing bytes are not zero (another mode)
    DotNotFinite,   ///< Movella DOT: a float that is NaN or infinite
    Count_
};
inline constexpr std::size_t kDropReasonCount = static_cast<std::size_t>(DropReason::Count_);

/// A sentence for the user and the log, e.g. "integrity check (CRC-16) failed".
std::string_view describe(DropReason reason);
/// A stable short name (for counters in docs and the CLI), e.g. "bad_crc".
std::string_view name(DropReason reason);

/// How many payloads were dropped, by reason.
struct DropCounters {
    std::array<std::uint64_t, kDropReasonCount> byReason{};
    void add(DropReason reason) { ++byReason[static_cast<std::size_t>(reason)]; }
    std::uint64_t operator[](DropReason reason) const {
        return byReason[static_cast<std::size_t>(reason)];
    }
    std::uint64_t total() const;
    void merge(const DropCounters& other);
};

/// CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no reflection, no final XOR;
/// check value 0x29B1 for the ASCII bytes "123456789".
std::uint16_t crc16CcittFalse(Bytes bytes);

// --- Stream frames ------------------------------------------------------------------------------
/// Encodes a frame (1..kMaxSamplesPerFrame samples) with its CRC. The caller keeps the samples
/// valid; encode does not check them (the fuzzer and the malformed-payload tests need bad frames).
std::vector<std::uint8_t> encodeFrame(FrameType type, std::span<const RawSample> samples);
/// Decodes and validates one whole frame.
tl::expected<Frame, DropReason> decodeFrame(Bytes bytes);

// --- Fragmentation (MTU 23) ---------------------------------------------------------------------
/// Every notification starts with one fragment header byte: bit 7 = first fragment of a frame,
/// bit 6 = last fragment, bits 0-5 = a notification counter modulo 64 (+1 per notification).
inline constexpr std::uint8_t kFragmentFirst = 0x80;
inline constexpr std::uint8_t kFragmentLast = 0x40;
inline constexpr std::uint8_t kFragmentCounterMask = 0x3F;

/// The largest notification value for an ATT MTU: MTU - 3 (opcode and handle).
constexpr std::size_t notificationCapacity(std::size_t attMtu) {
    return attMtu > 3 ? attMtu - 3 : 0;
}

/// Splits an encoded frame into notifications of at most notificationCapacity(attMtu) bytes each,
/// each with its fragment header; `counter` is the sender's notification counter (advanced).
/// An MTU below 23 is treated as 23.
std::vector<std::vector<std::uint8_t>> fragmentFrame(Bytes frame, std::size_t attMtu,
                                                     std::uint8_t& counter);

/// Reassembles frames from notifications, one assembler per characteristic. Stateful but
/// allocation-free after construction.
class FrameAssembler {
public:
    /// What one notification produced: nothing yet, a complete frame's bytes, or a drop reason.
    struct Result {
        enum class Kind { Incomplete, Frame, Dropped } kind = Kind::Incomplete;
        DropReason reason = DropReason::TooShort;
        Bytes frame; ///< valid until the next push(); only for Kind::Frame
        /// A frame that was still being assembled was abandoned (its last fragment was lost).
        bool previousLost = false;
    };
    Result push(Bytes notification);
    void reset();

private:
    std::array<std::uint8_t, kMaxFrameBytes> m_buffer{};
    std::size_t m_size = 0;
    bool m_inFrame = false;
    bool m_haveCounter = false;
    std::uint8_t m_lastCounter = 0;
};

// --- Control characteristic ---------------------------------------------------------------------
enum class ControlOpcode : std::uint8_t {
    Start = 0x01,
    Stop = 0x02,
    SetRate = 0x03,   ///< u16 rate in Hz: 50, 100 or 200
    SetRanges = 0x04, ///< u16 gyro full scale deg/s (250/500/1000/2000), u8 acc full scale g
                      ///< (2/4/8/16)
    Identify = 0x05,  ///< u8 seconds (1..30): blink the LED so the clinician finds the node
};

struct ControlCommand {
    ControlOpcode opcode = ControlOpcode::Start;
    std::uint16_t rateHz = 0;
    std::uint16_t gyroRangeDegPerS = 0;
    std::uint8_t accRangeG = 0;
    std::uint8_t identifySeconds = 0;

    friend bool operator==(const ControlCommand&, const ControlCommand&) = default;
};

bool isValidRateHz(std::uint16_t rateHz);
std::vector<std::uint8_t> encodeControl(const ControlCommand& command);
/// For the node side (the simulated suit and firmware tests): validates every field.
tl::expected<ControlCommand, std::string_view> decodeControl(Bytes bytes);

// --- Device info characteristic -----------------------------------------------------------------
/// The wire values 1-3 and 0x7F; Unknown (0, never sent: decodeDeviceInfo refuses it) is a node
/// that does not say, such as a Movella DOT or a WitMotion sensor.
enum class SensorType : std::uint8_t {
    Unknown = 0,
    Mpu9150 = 1,
    Mpu9250 = 2,
    Icm20948 = 3,
    Simulated = 0x7F
};

/// What a node says about itself (read once after connecting). The scales turn counts into SI.
struct DeviceInfo {
    std::uint16_t nodeId = 0;
    SensorType sensorType = SensorType::Unknown;
    std::uint8_t firmwareMajor = 1;
    std::uint8_t firmwareMinor = 0;
    std::uint16_t rateHz = 100;
    std::uint16_t gyroRangeDegPerS = 2000;
    std::uint8_t accRangeG = 16;
    std::uint8_t subNodeCount = 0; ///< sinks: how many sub-nodes they collect; sensors: 0
    float gyrRadPerSPerCount = 0.0F;
    float accMPerS2PerCount = 0.0F;
    float magMicroTPerCount = 0.0F;

    /// The MPU-9150 at the given ranges (gyro 131 LSB/(deg/s) at 250 deg/s, accelerometer
    /// 16384 LSB/g at 2 g, magnetometer 0.3 uT/LSB: InvenSense PS-MPU-9150A-00 rev 4.3).
    static DeviceInfo mpu9150(std::uint16_t nodeId, std::uint16_t rateHz,
                              std::uint16_t gyroRangeDegPerS = 2000, std::uint8_t accRangeG = 16);
};

std::vector<std::uint8_t> encodeDeviceInfo(const DeviceInfo& info);
tl::expected<DeviceInfo, std::string_view> decodeDeviceInfo(Bytes bytes);

// --- Conversion -------------------------------------------------------------------------------
/// The reading in SI units in the sensor frame; timeS is left at 0 (the timeline sets it).
motion::ImuSample toImuSample(const RawSample& raw, const DeviceInfo& info);
/// The counts closest to an SI reading, saturated at +-32767 with the status bits set.
RawSample fromImuSample(const motion::ImuSample& sample, const DeviceInfo& info);

} // namespace rehab::acquisition::protocol
