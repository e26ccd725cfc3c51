// The node protocol codec: round trips on random payloads, every malformed class rejected with
// its reason, fragmentation at MTU 23 and larger, control and device-info fields validated.
#include "rehab/acquisition/node_protocol.h"

#include <gtest/gtest.h>
#include <limits>
#include <random>
#include <set>
#include <string>

using namespace rehab::acquisition::protocol;

namespace {

RawSample randomSample(std::mt19937& rng, std::uint16_t nodeId, std::uint16_t seq,
                       std::uint32_t ts) {
    std::uniform_int_distribution<int> count(-32767, 32767);
    std::uniform_int_distribution<int> status(0, 0x3F);
    RawSample s;
    s.nodeId = nodeId;
    s.sequence = seq;
    s.timestampUs = ts;
    for (std::size_t i = 0; i < 3; ++i) {
        s.gyr[i] = static_cast<std::int16_t>(count(rng));
        s.acc[i] = static_cast<std::int16_t>(count(rng));
        s.mag[i] = static_cast<std::int16_t>(count(rng));
    }
    s.status = static_cast<std::uint8_t>(status(rng));
    return s;
}

std::vector<RawSample> consecutive(std::mt19937& rng, std::uint16_t nodeId, std::size_t n,
                                   std::uint16_t seq0, std::uint32_t ts0) {
    std::vector<RawSample> out;
    for (std::size_t i = 0; i < n; ++i) {
        out.push_back(randomSample(rng, nodeId, static_cast<std::uint16_t>(seq0 + i),
                                   ts0 + static_cast<std::uint32_t>(i * 10000)));
    }
    return out;
}

/// Re-seals a frame after a deliberate change, so that the check under test is not the CRC.
void reseal(std::vector<std::uint8_t>& bytes) {
    bytes.resize(bytes.size() - 2);
    const std::uint16_t crc = crc16CcittFalse(bytes);
    bytes.push_back(static_cast<std::uint8_t>(crc & 0xFF));
    bytes.push_back(static_cast<std::uint8_t>(crc >> 8));
}

DropReason rejection(const std::vector<std::uint8_t>& bytes) {
    const auto r = decodeFrame(bytes);
    EXPECT_FALSE(r.has_value());
    return r ? DropReason::Count_ : r.error();
}

} // namespace

TEST(NodeProtocol, CrcIsCcittFalse) {
    const std::string check = "123456789";
    const std::vector<std::uint8_t> bytes(check.begin(), check.end());
    EXPECT_EQ(crc16CcittFalse(bytes), 0x29B1); // the catalogue's check value
    EXPECT_EQ(crc16CcittFalse({}), 0xFFFF);    // the initial value, no final XOR
}

TEST(NodeProtocol, RandomSensorAndSinkFramesRoundTrip) {
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> countDist(1, static_cast<int>(kMaxSamplesPerFrame));
    std::uniform_int_distribution<int> idDist(1, 0xFFFE);
    std::uniform_int_distribution<std::uint32_t> u32;
    for (int trial = 0; trial < 2000; ++trial) {
        const auto n = static_cast<std::size_t>(countDist(rng));
        const bool sink = trial % 2 == 1;
        std::vector<RawSample> samples;
        if (sink) {
            // Sub-nodes interleaved, each consecutive on its own.
            const auto a = static_cast<std::uint16_t>(idDist(rng));
            const auto b = static_cast<std::uint16_t>(a == 0xFFFE ? 1 : a + 1);
            const auto seqA = static_cast<std::uint16_t>(u32(rng));
            const auto seqB = static_cast<std::uint16_t>(u32(rng));
            const std::uint32_t ts = u32(rng);
            for (std::size_t i = 0; i < n; ++i) {
                const bool first = i % 2 == 0;
                samples.push_back(randomSample(
                    rng, first ? a : b, static_cast<std::uint16_t>((first ? seqA : seqB) + i / 2),
                    ts + static_cast<std::uint32_t>(i / 2 * 5000)));
            }
        } else {
            // Start near the wrap of both counters now and then.
            const auto seq0 = static_cast<std::uint16_t>(trial % 7 == 0 ? 65530 : u32(rng));
            const std::uint32_t ts0 = trial % 5 == 0 ? 0xFFFFFFF0U : u32(rng);
            samples = consecutive(rng, static_cast<std::uint16_t>(idDist(rng)), n, seq0, ts0);
        }
        const auto type = sink ? FrameType::Sink : FrameType::Sensor;
        const auto bytes = encodeFrame(type, samples);
        ASSERT_EQ(bytes.size(), kFrameHeaderBytes + n * kSampleRecordBytes + kCrcBytes);
        const auto frame = decodeFrame(bytes);
        ASSERT_TRUE(frame.has_value()) << "trial " << trial << ": " << describe(frame.error());
        EXPECT_EQ(frame->type, type);
        ASSERT_EQ(frame->count, n);
        for (std::size_t i = 0; i < n; ++i) {
            EXPECT_EQ(frame->samples[i], samples[i]);
        }
    }
}

TEST(NodeProtocol, EveryMalformedClassIsRejectedWithItsReason) {
    std::mt19937 rng(7);
    const auto good = encodeFrame(FrameType::Sensor, consecutive(rng, 5, 3, 100, 1000));
    ASSERT_TRUE(decodeFrame(good).has_value());

    EXPECT_EQ(rejection({good.begin(), good.begin() + 10}), DropReason::TooShort);
    EXPECT_EQ(rejection(std::vector<std::uint8_t>(kMaxFrameBytes + 1, 0)), DropReason::TooLong);

    auto flipped = good;
    flipped[12] ^= 0x01;
    EXPECT_EQ(rejection(flipped), DropReason::BadCrc);

    auto type = good;
    type[0] = 0x09;
    reseal(type);
    EXPECT_EQ(rejection(type), DropReason::UnknownFrameType);

    auto version = good;
    version[1] = 2;
    reseal(version);
    EXPECT_EQ(rejection(version), DropReason::UnsupportedVersion);

    auto zero = good;
    zero[2] = 0;
    reseal(zero);
    EXPECT_EQ(rejection(zero), DropReason::BadSampleCount);

    auto count = good;
    count[2] = 2;
    reseal(count);
    EXPECT_EQ(rejection(count), DropReason::LengthMismatch);

    const auto withSample = [&](auto change) {
        auto samples = consecutive(rng, 5, 3, 100, 1000);
        change(samples);
        return encodeFrame(FrameType::Sensor, samples);
    };
    EXPECT_EQ(rejection(withSample([](auto& s) {
                  for (auto& x : s)
                      x.nodeId = 0;
              })),
              DropReason::ReservedNodeId);
    EXPECT_EQ(rejection(withSample([](auto& s) {
                  for (auto& x : s)
                      x.nodeId = 0xFFFF;
              })),
              DropReason::ReservedNodeId);
    EXPECT_EQ(rejection(withSample([](auto& s) { s[1].status = 0x80; })),
              DropReason::ReservedStatusBits);
    EXPECT_EQ(rejection(withSample([](auto& s) { s[2].mag[1] = kInvalidCount; })),
              DropReason::InvalidCount);
    EXPECT_EQ(rejection(withSample([](auto& s) { s[1].nodeId = 6; })),
              DropReason::MixedNodesInSensorFrame);
    EXPECT_EQ(rejection(withSample([](auto& s) { s[2].sequence = 105; })),
              DropReason::SequenceNotConsecutive);
    EXPECT_EQ(rejection(withSample([](auto& s) { s[2].timestampUs = s[1].timestampUs; })),
              DropReason::TimestampNotIncreasing);
    EXPECT_EQ(rejection(withSample([](auto& s) { s[2].timestampUs = s[1].timestampUs - 5; })),
              DropReason::TimestampNotIncreasing);

    // Every reason has a sentence and a distinct name.
    std::set<std::string_view> names;
    for (std::size_t i = 0; i < kDropReasonCount; ++i) {
        const auto r = static_cast<DropReason>(i);
        EXPECT_FALSE(describe(r).empty());
        EXPECT_TRUE(names.insert(name(r)).second) << name(r);
    }
}

TEST(NodeProtocol, CountersWrapInsideAFrame) {
    std::mt19937 rng(3);
    // Sequence 65535 -> 0 and timestamp 2^32 - 5000 -> +5000 are consecutive and increasing.
    auto samples = consecutive(rng, 9, 2, 65535, 0xFFFFFFFFU - 4999U);
    const auto frame = decodeFrame(encodeFrame(FrameType::Sensor, samples));
    ASSERT_TRUE(frame.has_value()) << describe(frame.error());
    EXPECT_EQ(frame->samples[1].sequence, 0);
    EXPECT_EQ(frame->samples[1].timestampUs, 5000U);
}

TEST(NodeProtocol, FragmentsAtMtu23AndWholeFramesAtLargerMtus) {
    std::mt19937 rng(11);
    for (const std::size_t mtu : {std::size_t{23}, std::size_t{185}, std::size_t{247}}) {
        for (std::size_t n : {std::size_t{1}, std::size_t{4}, kMaxSamplesPerFrame}) {
            const auto bytes = encodeFrame(FrameType::Sensor, consecutive(rng, 2, n, 1, 1));
            std::uint8_t counter = 60; // wraps modulo 64 along the way
            const auto notes = fragmentFrame(bytes, mtu, counter);
            for (const auto& note : notes) {
                EXPECT_LE(note.size(), notificationCapacity(mtu));
            }
            if (bytes.size() + 1 <= notificationCapacity(mtu)) {
                EXPECT_EQ(notes.size(), 1u);
            }
            FrameAssembler assembler;
            std::size_t frames = 0;
            for (const auto& note : notes) {
                const auto r = assembler.push(note);
                ASSERT_NE(r.kind, FrameAssembler::Result::Kind::Dropped);
                if (r.kind == FrameAssembler::Result::Kind::Frame) {
                    ++frames;
                    EXPECT_TRUE(
                        std::equal(r.frame.begin(), r.frame.end(), bytes.begin(), bytes.end()));
                }
            }
            EXPECT_EQ(frames, 1u) << "mtu " << mtu << " n " << n;
        }
    }
}

TEST(NodeProtocol, ALostFragmentDropsOnlyItsFrame) {
    std::mt19937 rng(12);
    const auto a = encodeFrame(FrameType::Sensor, consecutive(rng, 2, 2, 1, 1));
    const auto b = encodeFrame(FrameType::Sensor, consecutive(rng, 2, 2, 3, 30000));
    std::uint8_t counter = 0;
    auto notesA = fragmentFrame(a, 23, counter);
    auto notesB = fragmentFrame(b, 23, counter);
    ASSERT_GE(notesA.size(), 3u);
    FrameAssembler assembler;
    EXPECT_EQ(assembler.push(notesA[0]).kind, FrameAssembler::Result::Kind::Incomplete);
    // notesA[1] is lost: the counter jumps.
    const auto r = assembler.push(notesA[2]);
    EXPECT_EQ(r.kind, FrameAssembler::Result::Kind::Dropped);
    EXPECT_EQ(r.reason, DropReason::FragmentLost);
    for (std::size_t i = 3; i < notesA.size(); ++i) {
        EXPECT_EQ(assembler.push(notesA[i]).kind, FrameAssembler::Result::Kind::Dropped);
    }
    // The next frame comes through whole.
    FrameAssembler::Result last;
    for (const auto& note : notesB) {
        last = assembler.push(note);
    }
    ASSERT_EQ(last.kind, FrameAssembler::Result::Kind::Frame);
    EXPECT_TRUE(decodeFrame(last.frame).has_value());

    // A frame whose last fragment is lost is reported when the next frame starts.
    FrameAssembler second;
    std::uint8_t c2 = 0;
    auto notesC = fragmentFrame(a, 23, c2);
    second.push(notesC[0]);
    const auto notesD = fragmentFrame(b, 247, c2);
    ASSERT_EQ(notesD.size(), 1u);
    const auto rd = second.push(notesD[0]);
    EXPECT_TRUE(rd.previousLost);
    EXPECT_EQ(rd.kind, FrameAssembler::Result::Kind::Frame);

    EXPECT_EQ(FrameAssembler().push(std::vector<std::uint8_t>{0x01, 0x02}).reason,
              DropReason::BadFragmentHeader); // a continuation without a start
}

TEST(NodeProtocol, ControlCommandsRoundTripAndBadOnesAreRefused) {
    const std::vector<ControlCommand> commands = {
        {ControlOpcode::Start, 0, 0, 0, 0},     {ControlOpcode::Stop, 0, 0, 0, 0},
        {ControlOpcode::SetRate, 200, 0, 0, 0}, {ControlOpcode::SetRanges, 0, 500, 4, 0},
        {ControlOpcode::Identify, 0, 0, 0, 5},
    };
    for (const auto& c : commands) {
        const auto decoded = decodeControl(encodeControl(c));
        ASSERT_TRUE(decoded.has_value()) << decoded.error();
        EXPECT_EQ(*decoded, c);
    }
    EXPECT_FALSE(decodeControl(encodeControl({ControlOpcode::SetRate, 120, 0, 0, 0})));
    EXPECT_FALSE(decodeControl(encodeControl({ControlOpcode::SetRanges, 0, 300, 4, 0})));
    EXPECT_FALSE(decodeControl(encodeControl({ControlOpcode::Identify, 0, 0, 0, 31})));
    EXPECT_FALSE(decodeControl(std::vector<std::uint8_t>{0x01, 0x00}));
    EXPECT_FALSE(decodeControl(std::vector<std::uint8_t>{0x77}));
    EXPECT_FALSE(decodeControl({}));
}

TEST(NodeProtocol, DeviceInfoRoundTripsAndScalesConvertCounts) {
    const DeviceInfo info = DeviceInfo::mpu9150(12, 100);
    const auto decoded = decodeDeviceInfo(encodeDeviceInfo(info));
    ASSERT_TRUE(decoded.has_value()) << decoded.error();
    EXPECT_EQ(decoded->nodeId, 12);
    EXPECT_EQ(decoded->rateHz, 100);
    EXPECT_FLOAT_EQ(decoded->gyrRadPerSPerCount, info.gyrRadPerSPerCount);

    // 2000 deg/s full scale: 16.4 counts per deg/s (the datasheet's figure), to 0.1 %.
    EXPECT_NEAR(1.0 / (info.gyrRadPerSPerCount * 180.0 / 3.14159265358979), 16.384, 0.02);
    // 16 g full scale: 2048 counts per g.
    EXPECT_NEAR(9.80665 / info.accMPerS2PerCount, 2048.0, 0.01);

    // SI -> counts -> SI is exact to half a count.
    rehab::motion::ImuSample s;
    s.gyrRadPerS = {1.0, -2.0, 0.5};
    s.accMPerS2 = {0.1, 9.81, -3.0};
    s.magMicroT = {20.0, -5.0, 42.0};
    const RawSample raw = fromImuSample(s, info);
    EXPECT_EQ(raw.status, 0);
    const auto back = toImuSample(raw, info);
    EXPECT_LE((back.gyrRadPerS - s.gyrRadPerS).cwiseAbs().maxCoeff(),
              0.5 * info.gyrRadPerSPerCount + 1e-9);
    EXPECT_LE((back.accMPerS2 - s.accMPerS2).cwiseAbs().maxCoeff(),
              0.5 * info.accMPerS2PerCount + 1e-9);
    EXPECT_LE((back.magMicroT - s.magMicroT).cwiseAbs().maxCoeff(),
              0.5 * info.magMicroTPerCount + 1e-6);

    // Beyond full scale: saturated and flagged, never wrapped.
    s.gyrRadPerS.x() = 100.0;
    const RawSample sat = fromImuSample(s, info);
    EXPECT_EQ(sat.gyr[0], 32767);
    EXPECT_NE(sat.status & kStatusGyroSaturated, 0);

    auto bytes = encodeDeviceInfo(info);
    bytes[5] ^= 0xFF;
    EXPECT_FALSE(decodeDeviceInfo(bytes)); // CRC
    DeviceInfo bad = info;
    bad.rateHz = 120;
    EXPECT_FALSE(decodeDeviceInfo(encodeDeviceInfo(bad)));
    bad = info;
    bad.gyrRadPerSPerCount = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(decodeDeviceInfo(encodeDeviceInfo(bad)));
    // Type 0 is the program's Unknown, never a node's word: a node sending it is refused.
    EXPECT_EQ(DeviceInfo{}.sensorType, SensorType::Unknown);
    bad = info;
    bad.sensorType = SensorType::Unknown;
    EXPECT_FALSE(decodeDeviceInfo(encodeDeviceInfo(bad)));
}
