// WitMotion BWT901BLE frames, from the vendor documentation's layout and scales (no hardware).
#include "rehab/acquisition/witmotion_protocol.h"

#include <gtest/gtest.h>
#include <random>

using namespace rehab::acquisition;

TEST(WitMotion, DecodesADataFrameWithTheDocumentedScales) {
    // 55 61, then ax ay az wx wy wz roll pitch yaw as int16 LE. 2048 counts = 1 g (16 g full
    // scale), 16384 = 1000 deg/s (2000 deg/s full scale), 16384 = 90 deg (180 deg full scale).
    const std::vector<std::uint8_t> bytes = {0x55, 0x61, 0x00, 0x00, 0x00, 0x00, 0x00,
                                             0x08, 0x00, 0x40, 0x00, 0xC0, 0x00, 0x00,
                                             0x00, 0x40, 0x00, 0x00, 0x00, 0xE0};
    const auto frame = witmotion::decodeFrame(bytes);
    ASSERT_TRUE(frame.has_value());
    ASSERT_EQ(frame->kind, witmotion::Frame::Kind::Data);
    EXPECT_DOUBLE_EQ(frame->data.accG[2], 1.0);
    EXPECT_DOUBLE_EQ(frame->data.gyrDegPerS[0], 1000.0);
    EXPECT_DOUBLE_EQ(frame->data.gyrDegPerS[1], -1000.0);
    EXPECT_DOUBLE_EQ(frame->data.angleDeg[0], 90.0);
    EXPECT_DOUBLE_EQ(frame->data.angleDeg[2], -45.0);
    const auto si = witmotion::toImuSample(frame->data, {100, 0, -400}, 0.1);
    EXPECT_NEAR(si.accMPerS2.z(), 9.80665, 1e-12);
    EXPECT_NEAR(si.gyrRadPerS.x(), 1000.0 * 3.14159265358979323846 / 180.0, 1e-9);
    EXPECT_NEAR(si.magMicroT.z(), -40.0, 1e-12);
}

TEST(WitMotion, EncodesAndDecodesRandomFrames) {
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> c(-32768, 32767);
    for (int trial = 0; trial < 500; ++trial) {
        std::array<std::int16_t, 9> counts{};
        for (auto& v : counts) {
            v = static_cast<std::int16_t>(c(rng));
        }
        const auto frame = witmotion::decodeFrame(witmotion::encodeDataFrame(counts));
        ASSERT_TRUE(frame.has_value());
        for (std::size_t i = 0; i < 3; ++i) {
            EXPECT_DOUBLE_EQ(frame->data.accG[i], counts[i] / 32768.0 * 16.0);
            EXPECT_DOUBLE_EQ(frame->data.gyrDegPerS[i], counts[3 + i] / 32768.0 * 2000.0);
            EXPECT_DOUBLE_EQ(frame->data.angleDeg[i], counts[6 + i] / 32768.0 * 180.0);
        }
    }
}

TEST(WitMotion, RegisterReplyCarriesTheMagnetometer) {
    // Reply to FF AA 27 3A 00: 55 71, register 0x003A, then HX HY HZ and five more registers.
    EXPECT_EQ(witmotion::readRegisterCommand(witmotion::kRegisterMagX),
              (std::vector<std::uint8_t>{0xFF, 0xAA, 0x27, 0x3A, 0x00}));
    std::vector<std::uint8_t> bytes = {0x55, 0x71, 0x3A, 0x00, 0x2C, 0x01, 0xD4, 0xFE, 0x00, 0x00};
    bytes.resize(20, 0x00);
    const auto frame = witmotion::decodeFrame(bytes);
    ASSERT_TRUE(frame.has_value());
    ASSERT_EQ(frame->kind, witmotion::Frame::Kind::Register);
    EXPECT_EQ(frame->registers.firstRegister, 0x3A);
    EXPECT_EQ(frame->registers.values[0], 300);
    EXPECT_EQ(frame->registers.values[1], -300);
}

TEST(WitMotion, BadFramesAreCountedWithTheirReason) {
    protocol::DropCounters drops;
    std::vector<witmotion::Frame> frames;
    const auto good = witmotion::encodeDataFrame({});
    std::vector<std::uint8_t> two = good;
    two.insert(two.end(), good.begin(), good.end());
    witmotion::decodeNotification(two, frames, drops);
    EXPECT_EQ(frames.size(), 2u);
    EXPECT_EQ(drops.total(), 0u);

    auto badFlag = good;
    badFlag[1] = 0x52;
    witmotion::decodeNotification(badFlag, frames, drops);
    EXPECT_EQ(drops[protocol::DropReason::WitBadHeader], 1u);
    witmotion::decodeNotification(std::vector<std::uint8_t>(good.begin(), good.begin() + 12),
                                  frames, drops);
    EXPECT_EQ(drops[protocol::DropReason::WitTooShort], 1u);
    std::vector<std::uint8_t> partial = good;
    partial.push_back(0x55);
    witmotion::decodeNotification(partial, frames, drops);
    EXPECT_EQ(drops[protocol::DropReason::WitTooShort], 2u);
    EXPECT_EQ(frames.size(), 3u);
}
