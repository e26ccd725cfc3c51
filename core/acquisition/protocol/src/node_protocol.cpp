// The RehabMotion node protocol codec: little-endian fields, CRC-16/CCITT-FALSE, fragmentation.
#include "rehab/acquisition/node_protocol.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

namespace rehab::acquisition::protocol {

namespace {

constexpr double kGravityMPerS2 = 9.80665; // standard gravity: the accelerometer's "g"

std::uint16_t readU16(Bytes b, std::size_t at) {
    return static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
}
std::int16_t readI16(Bytes b, std::size_t at) {
    return static_cast<std::int16_t>(readU16(b, at));
}
std::uint32_t readU32(Bytes b, std::size_t at) {
    return static_cast<std::uint32_t>(b[at]) | (static_cast<std::uint32_t>(b[at + 1]) << 8) |
           (static_cast<std::uint32_t>(b[at + 2]) << 16) |
           (static_cast<std::uint32_t>(b[at + 3]) << 24);
}
float readF32(Bytes b, std::size_t at) {
    return std::bit_cast<float>(readU32(b, at));
}

void putU16(std::vector<std::uint8_t>& out, std::uint16_t v) {
    out.push_back(static_cast<std::uint8_t>(v & 0xFFU));
    out.push_back(static_cast<std::uint8_t>(v >> 8));
}
void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8) {
        out.push_back(static_cast<std::uint8_t>((v >> shift) & 0xFFU));
    }
}
void putF32(std::vector<std::uint8_t>& out, float v) {
    putU32(out, std::bit_cast<std::uint32_t>(v));
}

void appendCrc(std::vector<std::uint8_t>& out) {
    putU16(out, crc16CcittFalse(out));
}

bool crcMatches(Bytes bytes) {
    if (bytes.size() < kCrcBytes) {
        return false;
    }
    const Bytes body = bytes.first(bytes.size() - kCrcBytes);
    return crc16CcittFalse(body) == readU16(bytes, bytes.size() - kCrcBytes);
}

RawSample readRecord(Bytes b, std::size_t at) {
    RawSample s;
    s.nodeId = readU16(b, at);
    s.sequence = readU16(b, at + 2);
    s.timestampUs = readU32(b, at + 4);
    for (std::size_t i = 0; i < 3; ++i) {
        s.gyr[i] = readI16(b, at + 8 + 2 * i);
        s.acc[i] = readI16(b, at + 14 + 2 * i);
        s.mag[i] = readI16(b, at + 20 + 2 * i);
    }
    s.status = b[at + 26];
    return s;
}

bool hasInvalidCount(const RawSample& s) {
    const auto bad = [](const std::array<std::int16_t, 3>& v) {
        return std::find(v.begin(), v.end(), kInvalidCount) != v.end();
    };
    return bad(s.gyr) || bad(s.acc) || bad(s.mag);
}

std::int16_t saturate(double counts, bool& saturated) {
    if (!std::isfinite(counts)) {
        saturated = true;
        return 0;
    }
    const double rounded = std::round(counts);
    if (rounded > 32767.0 || rounded < -32767.0) {
        saturated = true;
        return rounded > 0.0 ? std::int16_t{32767} : std::int16_t{-32767};
    }
    return static_cast<std::int16_t>(rounded);
}

} // namespace

std::string_view describe(DropReason reason) {
    switch (reason) {
    case DropReason::TooShort:
        return "payload shorter than a frame header, one sample and a CRC";
    case DropReason::TooLong:
        return "payload longer than the largest frame (512 bytes)";
    case DropReason::UnknownFrameType:
        return "unknown frame type";
    case DropReason::UnsupportedVersion:
        return "unsupported protocol version";
    case DropReason::BadSampleCount:
        return "sample count is zero or larger than 18";
    case DropReason::LengthMismatch:
        return "payload length does not match its sample count";
    case DropReason::BadCrc:
        return "integrity check (CRC-16/CCITT-FALSE) failed";
    case DropReason::ReservedNodeId:
        return "node id 0 or 65535 is reserved";
    case DropReason::ReservedStatusBits:
        return "reserved status bits are set";
    case DropReason::InvalidCount:
        return "a reading holds the invalid value -32768";
    case DropReason::MixedNodesInSensorFrame:
        return "a sensor frame carries samples of other nodes";
    case DropReason::SequenceNotConsecutive:
        return "samples of one node in a frame are not consecutive";
    case DropReason::TimestampNotIncreasing:
        return "samples of one node in a frame go back in time";
    case DropReason::FragmentLost:
        return "a fragment of the frame was lost";
    case DropReason::FragmentOverflow:
        return "fragments add up to more than the largest frame";
    case DropReason::BadFragmentHeader:
        return "malformed fragment header";
    case DropReason::DuplicateSample:
        return "duplicate sample (sequence number already seen)";
    case DropReason::LateSample:
        return "sample arrived too late for its place on the timeline";
    case DropReason::WitBadHeader:
        return "WitMotion frame does not start with 0x55 and a known flag";
    case DropReason::WitTooShort:
        return "WitMotion frame is shorter than 20 bytes";
    case DropReason::DotWrongLength:
        return "Movella DOT payload does not have the length of the payload mode that was started";
    case DropReason::DotBadPadding:
        return "Movella DOT payload has non-zero unused bytes (the sensor streams another mode)";
    case DropReason::DotNotFinite:
        return "Movella DOT payload holds a value that is not a finite number";
    case DropReason::Count_:
        break;
    }
    return "unknown reason";
}

std::string_view name(DropReason reason) {
    switch (reason) {
    case DropReason::TooShort:
        return "too_short";
    case DropReason::TooLong:
        return "too_long";
    case DropReason::UnknownFrameType:
        return "unknown_frame_type";
    case DropReason::UnsupportedVersion:
        return "unsupported_version";
    case DropReason::BadSampleCount:
        return "bad_sample_count";
    case DropReason::LengthMismatch:
        return "length_mismatch";
    case DropReason::BadCrc:
        return "bad_crc";
    case DropReason::ReservedNodeId:
        return "reserved_node_id";
    case DropReason::ReservedStatusBits:
        return "reserved_status_bits";
    case DropReason::InvalidCount:
        return "invalid_count";
    case DropReason::MixedNodesInSensorFrame:
        return "mixed_nodes";
    case DropReason::SequenceNotConsecutive:
        return "sequence_not_consecutive";
    case DropReason::TimestampNotIncreasing:
        return "timestamp_not_increasing";
    case DropReason::FragmentLost:
        return "fragment_lost";
    case DropReason::FragmentOverflow:
        return "fragment_overflow";
    case DropReason::BadFragmentHeader:
        return "bad_fragment_header";
    case DropReason::DuplicateSample:
        return "duplicate";
    case DropReason::LateSample:
        return "late";
    case DropReason::WitBadHeader:
        return "wit_bad_header";
    case DropReason::WitTooShort:
        return "wit_too_short";
    case DropReason::DotWrongLength:
        return "dot_wrong_length";
    case DropReason::DotBadPadding:
        return "dot_bad_padding";
    case DropReason::DotNotFinite:
        return "dot_not_finite";
    case DropReason::Count_:
        break;
    }
    return "unknown";
}

std::uint64_t DropCounters::total() const {
    std::uint64_t sum = 0;
    for (const auto n : byReason) {
        sum += n;
    }
    return sum;
}

void DropCounters::merge(const DropCounters& other) {
    for (std::size_t i = 0; i < kDropReasonCount; ++i) {
        byReason[i] += other.byReason[i];
    }
}

std::uint16_t crc16CcittFalse(Bytes bytes) {
    std::uint16_t crc = 0xFFFF;
    for (const std::uint8_t byte : bytes) {
        crc = static_cast<std::uint16_t>(crc ^ (byte << 8));
        for (int bit = 0; bit < 8; ++bit) {
            crc = (crc & 0x8000U) != 0 ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021U)
                                       : static_cast<std::uint16_t>(crc << 1);
        }
    }
    return crc;
}

std::vector<std::uint8_t> encodeFrame(FrameType type, std::span<const RawSample> samples) {
    std::vector<std::uint8_t> out;
    out.reserve(kFrameHeaderBytes + samples.size() * kSampleRecordBytes + kCrcBytes);
    out.push_back(static_cast<std::uint8_t>(type));
    out.push_back(kProtocolVersion);
    out.push_back(static_cast<std::uint8_t>(samples.size()));
    for (const RawSample& s : samples) {
        putU16(out, s.nodeId);
        putU16(out, s.sequence);
        putU32(out, s.timestampUs);
        for (const auto* v : {&s.gyr, &s.acc, &s.mag}) {
            for (const std::int16_t c : *v) {
                putU16(out, static_cast<std::uint16_t>(c));
            }
        }
        out.push_back(s.status);
    }
    appendCrc(out);
    return out;
}

tl::expected<Frame, DropReason> decodeFrame(Bytes bytes) {
    using tl::unexpected;
    if (bytes.size() < kFrameHeaderBytes + kSampleRecordBytes + kCrcBytes) {
        return unexpected(DropReason::TooShort);
    }
    if (bytes.size() > kMaxFrameBytes) {
        return unexpected(DropReason::TooLong);
    }
    // The CRC first: a corrupted header must not be reported as something more specific.
    if (!crcMatches(bytes)) {
        return unexpected(DropReason::BadCrc);
    }
    const std::uint8_t type = bytes[0];
    if (type != static_cast<std::uint8_t>(FrameType::Sensor) &&
        type != static_cast<std::uint8_t>(FrameType::Sink)) {
        return unexpected(DropReason::UnknownFrameType);
    }
    if (bytes[1] != kProtocolVersion) {
        return unexpected(DropReason::UnsupportedVersion);
    }
    const std::size_t count = bytes[2];
    if (count == 0 || count > kMaxSamplesPerFrame) {
        return unexpected(DropReason::BadSampleCount);
    }
    if (bytes.size() != kFrameHeaderBytes + count * kSampleRecordBytes + kCrcBytes) {
        return unexpected(DropReason::LengthMismatch);
    }
    Frame frame;
    frame.type = static_cast<FrameType>(type);
    frame.count = static_cast<std::uint8_t>(count);
    for (std::size_t i = 0; i < count; ++i) {
        const RawSample s = readRecord(bytes, kFrameHeaderBytes + i * kSampleRecordBytes);
        if (s.nodeId == 0 || s.nodeId == 0xFFFF) {
            return unexpected(DropReason::ReservedNodeId);
        }
        if ((s.status & kStatusReservedMask) != 0) {
            return unexpected(DropReason::ReservedStatusBits);
        }
        if (hasInvalidCount(s)) {
            return unexpected(DropReason::InvalidCount);
        }
        if (frame.type == FrameType::Sensor && i > 0 && s.nodeId != frame.samples[0].nodeId) {
            return unexpected(DropReason::MixedNodesInSensorFrame);
        }
        // The previous record of the same node in this frame (a sink interleaves its sub-nodes).
        for (std::size_t j = i; j-- > 0;) {
            const RawSample& prev = frame.samples[j];
            if (prev.nodeId != s.nodeId) {
                continue;
            }
            if (static_cast<std::uint16_t>(prev.sequence + 1U) != s.sequence) {
                return unexpected(DropReason::SequenceNotConsecutive);
            }
            // Modulo 2^32: a difference in the upper half means the clock went backwards.
            const std::uint32_t dt = s.timestampUs - prev.timestampUs;
            if (dt == 0 || dt >= 0x80000000U) {
                return unexpected(DropReason::TimestampNotIncreasing);
            }
            break;
        }
        frame.samples[i] = s;
    }
    return frame;
}

std::vector<std::vector<std::uint8_t>> fragmentFrame(Bytes frame, std::size_t attMtu,
                                                     std::uint8_t& counter) {
    const std::size_t capacity = notificationCapacity(std::max<std::size_t>(attMtu, 23));
    const std::size_t chunk = capacity - 1; // one byte of fragment header
    std::vector<std::vector<std::uint8_t>> out;
    std::size_t offset = 0;
    do {
        const std::size_t n = std::min(chunk, frame.size() - offset);
        std::vector<std::uint8_t> note;
        note.reserve(n + 1);
        std::uint8_t header = counter & kFragmentCounterMask;
        counter = static_cast<std::uint8_t>((counter + 1U) & kFragmentCounterMask);
        if (offset == 0) {
            header |= kFragmentFirst;
        }
        if (offset + n == frame.size()) {
            header |= kFragmentLast;
        }
        note.push_back(header);
        note.insert(note.end(), frame.begin() + static_cast<std::ptrdiff_t>(offset),
                    frame.begin() + static_cast<std::ptrdiff_t>(offset + n));
        out.push_back(std::move(note));
        offset += n;
    } while (offset < frame.size());
    return out;
}

void FrameAssembler::reset() {
    m_size = 0;
    m_inFrame = false;
    m_haveCounter = false;
}

FrameAssembler::Result FrameAssembler::push(Bytes notification) {
    using Kind = Result::Kind;
    if (notification.empty()) {
        return {Kind::Dropped, DropReason::BadFragmentHeader, {}, false};
    }
    const std::uint8_t header = notification[0];
    const std::uint8_t counter = header & kFragmentCounterMask;
    const bool counterJumped =
        m_haveCounter &&
        counter != static_cast<std::uint8_t>((m_lastCounter + 1U) & kFragmentCounterMask);
    m_haveCounter = true;
    m_lastCounter = counter;
    const Bytes body = notification.subspan(1);
    const bool first = (header & kFragmentFirst) != 0;
    const bool last = (header & kFragmentLast) != 0;

    Result result;
    if (first) {
        // A new frame: whatever was pending is incomplete and lost; the caller counts it.
        result.previousLost = m_inFrame;
        m_size = 0;
        m_inFrame = true;
    } else {
        if (!m_inFrame) {
            return {Kind::Dropped, DropReason::BadFragmentHeader, {}, false};
        }
        if (counterJumped) {
            m_inFrame = false;
            m_size = 0;
            return {Kind::Dropped, DropReason::FragmentLost, {}, false};
        }
    }
    if (m_size + body.size() > m_buffer.size()) {
        m_inFrame = false;
        m_size = 0;
        result.kind = Kind::Dropped;
        result.reason = DropReason::FragmentOverflow;
        return result;
    }
    std::copy(body.begin(), body.end(), m_buffer.begin() + static_cast<std::ptrdiff_t>(m_size));
    m_size += body.size();
    if (!last) {
        return result;
    }
    m_inFrame = false;
    result.kind = Kind::Frame;
    result.frame = Bytes(m_buffer.data(), m_size);
    return result;
}

bool isValidRateHz(std::uint16_t rateHz) {
    return rateHz == 50 || rateHz == 100 || rateHz == 200;
}

std::vector<std::uint8_t> encodeControl(const ControlCommand& command) {
    std::vector<std::uint8_t> out;
    out.push_back(static_cast<std::uint8_t>(command.opcode));
    switch (command.opcode) {
    case ControlOpcode::Start:
    case ControlOpcode::Stop:
        break;
    case ControlOpcode::SetRate:
        putU16(out, command.rateHz);
        break;
    case ControlOpcode::SetRanges:
        putU16(out, command.gyroRangeDegPerS);
        out.push_back(command.accRangeG);
        break;
    case ControlOpcode::Identify:
        out.push_back(command.identifySeconds);
        break;
    }
    return out;
}

tl::expected<ControlCommand, std::string_view> decodeControl(Bytes bytes) {
    using tl::unexpected;
    if (bytes.empty()) {
        return unexpected(std::string_view("empty control command"));
    }
    ControlCommand c;
    const auto needs = [&](std::size_t n) {
        return bytes.size() == n;
    };
    switch (bytes[0]) {
    case 0x01:
    case 0x02:
        if (!needs(1)) {
            return unexpected(std::string_view("start/stop take no argument"));
        }
        c.opcode = static_cast<ControlOpcode>(bytes[0]);
        return c;
    case 0x03:
        if (!needs(3)) {
            return unexpected(std::string_view("set-rate takes a 16-bit rate"));
        }
        c.opcode = ControlOpcode::SetRate;
        c.rateHz = readU16(bytes, 1);
        if (!isValidRateHz(c.rateHz)) {
            return unexpected(std::string_view("rate must be 50, 100 or 200 Hz"));
        }
        return c;
    case 0x04: {
        if (!needs(4)) {
            return unexpected(std::string_view("set-ranges takes a 16-bit and an 8-bit range"));
        }
        c.opcode = ControlOpcode::SetRanges;
        c.gyroRangeDegPerS = readU16(bytes, 1);
        c.accRangeG = bytes[3];
        const auto g = c.gyroRangeDegPerS;
        const auto a = c.accRangeG;
        if ((g != 250 && g != 500 && g != 1000 && g != 2000) ||
            (a != 2 && a != 4 && a != 8 && a != 16)) {
            return unexpected(std::string_view("unsupported full-scale range"));
        }
        return c;
    }
    case 0x05:
        if (!needs(2) || bytes[1] < 1 || bytes[1] > 30) {
            return unexpected(std::string_view("identify takes 1 to 30 seconds"));
        }
        c.opcode = ControlOpcode::Identify;
        c.identifySeconds = bytes[1];
        return c;
    default:
        return unexpected(std::string_view("unknown control opcode"));
    }
}

DeviceInfo DeviceInfo::mpu9150(std::uint16_t nodeId, std::uint16_t rateHz,
                               std::uint16_t gyroRangeDegPerS, std::uint8_t accRangeG) {
    DeviceInfo info;
    info.nodeId = nodeId;
    info.sensorType = SensorType::Mpu9150;
    info.rateHz = rateHz;
    info.gyroRangeDegPerS = gyroRangeDegPerS;
    info.accRangeG = accRangeG;
    // Full scale maps to 32768 counts (131 LSB/(deg/s) at 250 deg/s, 16384 LSB/g at 2 g).
    const double degToRad = std::numbers::pi / 180.0;
    info.gyrRadPerSPerCount = static_cast<float>(gyroRangeDegPerS / 32768.0 * degToRad);
    info.accMPerS2PerCount = static_cast<float>(accRangeG / 32768.0 * kGravityMPerS2);
    info.magMicroTPerCount = 0.3F;
    return info;
}

std::vector<std::uint8_t> encodeDeviceInfo(const DeviceInfo& info) {
    std::vector<std::uint8_t> out;
    out.reserve(kDeviceInfoBytes);
    out.push_back(1); // device info layout version
    out.push_back(static_cast<std::uint8_t>(info.sensorType));
    putU16(out, info.nodeId);
    out.push_back(info.firmwareMajor);
    out.push_back(info.firmwareMinor);
    putU16(out, info.rateHz);
    putU16(out, info.gyroRangeDegPerS);
    out.push_back(info.accRangeG);
    out.push_back(info.subNodeCount);
    putF32(out, info.gyrRadPerSPerCount);
    putF32(out, info.accMPerS2PerCount);
    putF32(out, info.magMicroTPerCount);
    appendCrc(out);
    return out;
}

tl::expected<DeviceInfo, std::string_view> decodeDeviceInfo(Bytes bytes) {
    using tl::unexpected;
    if (bytes.size() != kDeviceInfoBytes) {
        return unexpected(std::string_view("device info must be 26 bytes"));
    }
    if (!crcMatches(bytes)) {
        return unexpected(std::string_view("device info integrity check failed"));
    }
    if (bytes[0] != 1) {
        return unexpected(std::string_view("unsupported device info version"));
    }
    DeviceInfo info;
    const std::uint8_t type = bytes[1];
    if (type != 1 && type != 2 && type != 3 && type != 0x7F) {
        return unexpected(std::string_view("unknown sensor type"));
    }
    info.sensorType = static_cast<SensorType>(type);
    info.nodeId = readU16(bytes, 2);
    info.firmwareMajor = bytes[4];
    info.firmwareMinor = bytes[5];
    info.rateHz = readU16(bytes, 6);
    info.gyroRangeDegPerS = readU16(bytes, 8);
    info.accRangeG = bytes[10];
    info.subNodeCount = bytes[11];
    info.gyrRadPerSPerCount = readF32(bytes, 12);
    info.accMPerS2PerCount = readF32(bytes, 16);
    info.magMicroTPerCount = readF32(bytes, 20);
    if (info.nodeId == 0 || info.nodeId == 0xFFFF) {
        return unexpected(std::string_view("node id 0 or 65535 is reserved"));
    }
    if (!isValidRateHz(info.rateHz)) {
        return unexpected(std::string_view("rate must be 50, 100 or 200 Hz"));
    }
    const auto validScale = [](float s, float maxScale) {
        return std::isfinite(s) && s > 0.0F && s <= maxScale;
    };
    // Upper bounds far above any real sensor's resolution: a scale beyond them is corruption.
    if (!validScale(info.gyrRadPerSPerCount, 0.01F) || !validScale(info.accMPerS2PerCount, 0.1F) ||
        !validScale(info.magMicroTPerCount, 10.0F)) {
        return unexpected(std::string_view("scale factors out of range"));
    }
    return info;
}

motion::ImuSample toImuSample(const RawSample& raw, const DeviceInfo& info) {
    motion::ImuSample s;
    for (Eigen::Index i = 0; i < 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        s.gyrRadPerS[i] = raw.gyr[k] * static_cast<double>(info.gyrRadPerSPerCount);
        s.accMPerS2[i] = raw.acc[k] * static_cast<double>(info.accMPerS2PerCount);
        s.magMicroT[i] = raw.mag[k] * static_cast<double>(info.magMicroTPerCount);
    }
    return s;
}

RawSample fromImuSample(const motion::ImuSample& sample, const DeviceInfo& info) {
    RawSample raw;
    raw.nodeId = info.nodeId;
    bool gyrSat = false;
    bool accSat = false;
    bool magSat = false;
    for (Eigen::Index i = 0; i < 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        raw.gyr[k] = saturate(sample.gyrRadPerS[i] / info.gyrRadPerSPerCount, gyrSat);
        raw.acc[k] = saturate(sample.accMPerS2[i] / info.accMPerS2PerCount, accSat);
        raw.mag[k] = saturate(sample.magMicroT[i] / info.magMicroTPerCount, magSat);
    }
    raw.status = static_cast<std::uint8_t>((gyrSat ? kStatusGyroSaturated : 0) |
                                           (accSat ? kStatusAccSaturated : 0) |
                                           (magSat ? kStatusMagSaturated : 0));
    return raw;
}

} // namespace rehab::acquisition::protocol
