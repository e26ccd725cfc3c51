// Movella DOT payloads, from the byte tables of "Movella DOT BLE Service Specification" (XD0506P
// rev. C, 2023; no hardware). Every vector below is written out by hand: little-endian fields
// (section 1.3), floats as IEEE-754 binary32 (note under table 17), the magnetic field as int16
// with 12 fraction bits (the DOT SDK's description of the same field).
#include "rehab/acquisition/movella_dot_protocol.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <numbers>

using namespace rehab::acquisition;
namespace dot = rehab::acquisition::movella_dot;

namespace {
// Binary32 patterns, little-endian: 0.5 = 3F000000, -1.5 = BFC00000, 9.75 = 411C0000,
// 90 = 42B40000, -180 = C3340000, 2 = 40000000, 1 = 3F800000.
#define F_0_5 0x00, 0x00, 0x00, 0x3F
#define F_M1_5 0x00, 0x00, 0xC0, 0xBF
#define F_9_75 0x00, 0x00, 0x1C, 0x41
#define F_90 0x00, 0x00, 0xB4, 0x42
#define F_M180 0x00, 0x00, 0x34, 0xC3
#define F_2 0x00, 0x00, 0x00, 0x40
#define F_1 0x00, 0x00, 0x80, 0x3F
#define F_0 0x00, 0x00, 0x00, 0x00

// Table 15, "Rate quantities (with mag)": timestamp 0x12345678 us, acceleration (0.5, -1.5, 9.75)
// m/s^2, angular velocity (90, -180, 2) deg/s, field (1, -0.5, 2) units = 4096, -2048, 8192.
const std::vector<std::uint8_t> kRateWithMag = {0x78,   0x56, 0x34,   0x12, F_0_5, F_M1_5,
                                                F_9_75, F_90, F_M180, F_2,  0x00,  0x10,
                                                0x00,   0xF8, 0x00,   0x20};
// Table 14, "Custom mode 5": timestamp 1000 us, quaternion (1, 0, 0, 0), the same rates.
const std::vector<std::uint8_t> kCustom5 = {0xE8, 0x03,  0x00,   0x00,   F_1,  F_0,    F_0,
                                            F_0,  F_0_5, F_M1_5, F_9_75, F_90, F_M180, F_2};

void expectRates(const dot::Measurement& m) {
    // exactly representable in binary32, so exact
    EXPECT_EQ(m.accMPerS2[0], 0.5F);
    EXPECT_EQ(m.accMPerS2[1], -1.5F);
    EXPECT_EQ(m.accMPerS2[2], 9.75F);
    EXPECT_EQ(m.gyrDegPerS[0], 90.0F);
    EXPECT_EQ(m.gyrDegPerS[1], -180.0F);
    EXPECT_EQ(m.gyrDegPerS[2], 2.0F);
}
} // namespace

TEST(MovellaDot, TheModesHaveTheSpecifiedSizesAndCharacteristics) {
    ASSERT_EQ(kRateWithMag.size(), 34u); // table 15
    ASSERT_EQ(kCustom5.size(), 44u);     // table 14
    EXPECT_EQ(dot::payloadBytes(dot::PayloadMode::RateQuantitiesWithMag), 34u);
    EXPECT_EQ(dot::payloadBytes(dot::PayloadMode::RateQuantities), 28u);
    EXPECT_EQ(dot::payloadBytes(dot::PayloadMode::CustomMode5), 44u);
    EXPECT_EQ(dot::payloadCharacteristicUuid(dot::PayloadMode::RateQuantitiesWithMag),
              "15172003-4947-11e9-8646-d663bd873d93");
    EXPECT_EQ(dot::payloadCharacteristicUuid(dot::PayloadMode::CustomMode5),
              "15172002-4947-11e9-8646-d663bd873d93");
}

TEST(MovellaDot, DecodesRateQuantitiesWithMag) {
    const auto m = dot::decodePayload(dot::PayloadMode::RateQuantitiesWithMag, kRateWithMag);
    ASSERT_TRUE(m.has_value()) << protocol::describe(m.error());
    EXPECT_EQ(m->timestampUs, 0x12345678u);
    expectRates(*m);
    ASSERT_TRUE(m->hasMag);
    EXPECT_EQ(m->magRaw[0], 4096);
    EXPECT_EQ(m->magRaw[1], -2048);
    EXPECT_EQ(m->magRaw[2], 8192);

    // SI: deg/s * pi/180; one field unit = the scale given (here 40 uT). Tolerance 1e-12: the
    // conversion is one multiplication in double.
    const auto s = dot::toImuSample(*m, 40.0);
    EXPECT_NEAR(s.accMPerS2.z(), 9.75, 1e-12);
    EXPECT_NEAR(s.gyrRadPerS.x(), std::numbers::pi / 2.0, 1e-12);
    EXPECT_NEAR(s.gyrRadPerS.y(), -std::numbers::pi, 1e-12);
    EXPECT_NEAR(s.magMicroT.x(), 40.0, 1e-12);
    EXPECT_NEAR(s.magMicroT.y(), -20.0, 1e-12);
    EXPECT_NEAR(s.magMicroT.z(), 80.0, 1e-12);
}

TEST(MovellaDot, TheFullCharacteristicWithZeroPaddingIsAccepted) {
    // The medium characteristic is 40 bytes long (table 12); unused bytes are 0x00 (3.3).
    auto padded = kRateWithMag;
    padded.resize(40, 0x00);
    const auto m = dot::decodePayload(dot::PayloadMode::RateQuantitiesWithMag, padded);
    ASSERT_TRUE(m.has_value());
    expectRates(*m);
    padded[38] = 0x01;
    const auto other = dot::decodePayload(dot::PayloadMode::RateQuantitiesWithMag, padded);
    ASSERT_FALSE(other.has_value());
    EXPECT_EQ(other.error(), protocol::DropReason::DotBadPadding);
}

TEST(MovellaDot, DecodesRateQuantitiesWithoutMagAndCustomMode5) {
    const std::vector<std::uint8_t> rate(kRateWithMag.begin(), kRateWithMag.begin() + 28);
    const auto m = dot::decodePayload(dot::PayloadMode::RateQuantities, rate);
    ASSERT_TRUE(m.has_value());
    expectRates(*m);
    EXPECT_FALSE(m->hasMag);
    EXPECT_TRUE(std::isnan(dot::toImuSample(*m).magMicroT.x()));

    auto longPayload = kCustom5;
    longPayload.resize(63, 0x00); // the long characteristic's length (table 12)
    for (const auto& bytes : {kCustom5, longPayload}) {
        const auto c = dot::decodePayload(dot::PayloadMode::CustomMode5, bytes);
        ASSERT_TRUE(c.has_value());
        EXPECT_EQ(c->timestampUs, 1000u);
        expectRates(*c); // after the 16 quaternion bytes, which are skipped
    }
}

TEST(MovellaDot, WrongLengthsAreRefusedWithTheirReason) {
    for (const std::size_t n : {0, 1, 4, 28, 33, 35, 39, 41, 63}) {
        auto bytes = kRateWithMag;
        bytes.resize(n, 0x00);
        const auto m = dot::decodePayload(dot::PayloadMode::RateQuantitiesWithMag, bytes);
        ASSERT_FALSE(m.has_value()) << n;
        EXPECT_EQ(m.error(), protocol::DropReason::DotWrongLength) << n;
    }
    // a mode-20 payload where custom mode 5 is expected
    const auto c = dot::decodePayload(dot::PayloadMode::CustomMode5, kRateWithMag);
    ASSERT_FALSE(c.has_value());
    EXPECT_EQ(c.error(), protocol::DropReason::DotWrongLength);
    EXPECT_FALSE(protocol::describe(protocol::DropReason::DotWrongLength).empty());
}

TEST(MovellaDot, NonFiniteFloatsAreRefused) {
    auto bytes = kRateWithMag;
    // acceleration y := 0x7FC00000, a quiet NaN
    bytes[8] = 0x00;
    bytes[9] = 0x00;
    bytes[10] = 0xC0;
    bytes[11] = 0x7F;
    const auto m = dot::decodePayload(dot::PayloadMode::RateQuantitiesWithMag, bytes);
    ASSERT_FALSE(m.has_value());
    EXPECT_EQ(m.error(), protocol::DropReason::DotNotFinite);
    bytes = kRateWithMag;
    bytes[27] = 0x7F; // angular velocity z := 0x7F800000, +infinity
    bytes[26] = 0x80;
    EXPECT_FALSE(dot::decodePayload(dot::PayloadMode::RateQuantitiesWithMag, bytes).has_value());
}

TEST(MovellaDot, ControlWritesFollowTables7And13) {
    // Type 1 (measurement), action 1 (start) / 0 (stop), payload mode 20 = 0x14.
    EXPECT_EQ(dot::startCommand(dot::PayloadMode::RateQuantitiesWithMag),
              (std::vector<std::uint8_t>{0x01, 0x01, 0x14}));
    EXPECT_EQ(dot::stopCommand(dot::PayloadMode::RateQuantitiesWithMag),
              (std::vector<std::uint8_t>{0x01, 0x00, 0x14}));
    EXPECT_EQ(dot::startCommand(dot::PayloadMode::CustomMode5)[2], 26);
    // Device control: visit index (1), identify (1), power off (1), power-saving X min/s and Y
    // min/s (4), tag length (1), tag (16) put the output rate (u16) at offset 24, 32 bytes in
    // all; visit bit 4 selects the output rate.
    const auto rate = dot::outputRateCommand(60);
    ASSERT_EQ(rate.size(), 32u);
    EXPECT_EQ(rate[0], 0x10);
    EXPECT_EQ(rate[24], 60);
    EXPECT_EQ(rate[25], 0);
    for (std::size_t i = 1; i < 32; ++i) {
        if (i != 24) {
            EXPECT_EQ(rate[i], 0) << i;
        }
    }
    EXPECT_EQ(dot::outputRateCommand(120)[24], 120);
    // Identify: visit bit 0 and the identifying field (offset 1) set to 0x01.
    const auto identify = dot::identifyCommand();
    ASSERT_EQ(identify.size(), 32u);
    EXPECT_EQ(identify[0], 0x01);
    EXPECT_EQ(identify[1], 0x01);
    EXPECT_EQ(std::count(identify.begin(), identify.end(), 0), 30);
}

TEST(MovellaDot, BatteryCharacteristic) {
    const std::vector<std::uint8_t> charging = {0x55, 0x01};
    const auto b = dot::decodeBattery(charging);
    ASSERT_TRUE(b.has_value());
    EXPECT_EQ(b->percent, 85);
    EXPECT_TRUE(b->charging);
    EXPECT_FALSE(dot::decodeBattery(std::vector<std::uint8_t>{0x55}).has_value());
    EXPECT_FALSE(dot::decodeBattery(std::vector<std::uint8_t>{101, 0}).has_value());
    EXPECT_FALSE(dot::decodeBattery(std::vector<std::uint8_t>{50, 2}).has_value());
}

TEST(MovellaDot, TheTimestampKeepsGoingAcrossItsWrap) {
    // uint32 microseconds wrap after 2^32 us; 60 Hz samples straddling it must stay 1/60 s apart.
    dot::TimestampUnwrapper clock;
    const std::int64_t start = 4294967296LL - 5 * 16667; // five periods before the wrap
    std::int64_t previous = 0;
    std::uint16_t previousSeq = 0;
    for (int k = 0; k < 12; ++k) {
        const std::int64_t trueUs = start + 16667LL * k;
        const auto raw = static_cast<std::uint32_t>(trueUs & 0xFFFFFFFFLL);
        const std::int64_t unwrapped = clock.unwrap(raw);
        EXPECT_EQ(unwrapped, trueUs) << k;
        const std::uint16_t seq = dot::sequenceOf(unwrapped, 60.0);
        if (k > 0) {
            EXPECT_EQ(unwrapped - previous, 16667);
            EXPECT_EQ(static_cast<std::uint16_t>(seq - previousSeq), 1) << k;
        }
        previous = unwrapped;
        previousSeq = seq;
    }
    // a packet that arrives late goes back a little, not forward by 71 minutes
    EXPECT_EQ(clock.unwrap(static_cast<std::uint32_t>((start + 16667LL * 10) & 0xFFFFFFFFLL)),
              start + 16667LL * 10);
    clock.reset();
    EXPECT_EQ(clock.unwrap(7u), 7);
}

TEST(MovellaDot, DeviceInfoFollowsTable6) {
    // MAC D4:22:CD:01:02:03 (BD_ADDR, least significant byte first), firmware 2.6.1, built
    // 2023-07-14 09:30:05, SoftDevice 7002000 (0x006AD690), serial 0x0102030405060708, "XS-T02".
    const std::vector<std::uint8_t> bytes = {0x03, 0x02, 0x01, 0xCD, 0x22, 0xD4, 0x02, 0x06, 0x01,
                                             0xE7, 0x07, 0x07, 0x0E, 0x09, 0x1E, 0x05, 0x90, 0xD6,
                                             0x6A, 0x00, 0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02,
                                             0x01, 'X',  'S',  '-',  'T',  '0',  '2'};
    ASSERT_EQ(bytes.size(), 34u);
    const auto info = dot::decodeDeviceInfo(bytes);
    ASSERT_TRUE(info.has_value()) << info.error();
    EXPECT_EQ(info->firmwareMajor, 2);
    EXPECT_EQ(info->firmwareMinor, 6);
    EXPECT_EQ(info->firmwareRevision, 1);
    EXPECT_EQ(info->serialNumber, 0x0102030405060708ULL);
    EXPECT_EQ(info->productCode, "XS-T02");
    EXPECT_FALSE(dot::decodeDeviceInfo(std::vector<std::uint8_t>(bytes.begin(), bytes.end() - 1))
                     .has_value());
    auto binary = bytes;
    binary[30] = 0x01;
    EXPECT_FALSE(dot::decodeDeviceInfo(binary).has_value());
}
