// A Movella DOT behind BleSource with a fake link: it is started at its own 60 Hz, gets a node id
// from 101 on, its payload-mode-20 notifications become samples on the timeline (bad ones counted
// with their reason), a look-alike DOT is labelled simulated, and identify is the device control
// write. Payloads are written out by hand from the specification's tables (XD0506P rev. C).
#include "fake_node_link.h"
#include "rehab/acquisition/ble_source.h"

#include <QSignalSpy>
#include <QTest>
#include <gtest/gtest.h>

using namespace rehab::acquisition;

namespace {

/// Table 6 with the given product code (MAC, firmware 2.6.0, build time, SoftDevice, serial).
QByteArray deviceInfo(const char (&productCode)[7]) {
    QByteArray v = QByteArray::fromHex("030201cd22d4020600e707070e091e0590d66a000807060504030201");
    v.append(productCode, 6);
    return v;
}

/// Mode 20 with timestamp `us`, acceleration (0, 0, 9.75) m/s^2 (0x411C0000), angular velocity
/// (90, 0, 0) deg/s (0x42B40000) and field (1, 0, 0) units (4096), padded to 40 bytes.
QByteArray payload(std::uint32_t us) {
    QByteArray v;
    for (int shift = 0; shift < 32; shift += 8) {
        v.append(static_cast<char>((us >> shift) & 0xFFU));
    }
    v.append(QByteArray::fromHex("0000000000000000"
                                 "00001c41"
                                 "0000b442"
                                 "0000000000000000"
                                 "0010"
                                 "0000"
                                 "0000"
                                 "000000000000"));
    return v;
}

} // namespace

TEST(BleMovellaDot, StreamsAt60HzIsLabelledSimulatedAndBlinksForTenSeconds) {
    BleSourceConfig config;
    config.scan = false;
    config.reconnect.stallTimeoutMs = 5000;
    BleSource source(config); // a 100 Hz session
    auto* dot = new ControlRecordingLink(QStringLiteral("Movella DOT (D4:22:CD:01:02:03)"),
                                         deviceInfo("XS-SIM"));
    source.attach(dot, BleSource::Protocol::MovellaDot);
    SampleBatch received;
    QObject::connect(&source, &BleSource::samplesReady, &source, [&](const SampleBatch& b) {
        received.insert(received.end(), b.begin(), b.end());
    });
    source.start();
    dot->comeUp();
    ASSERT_EQ(dot->startedAtHz, std::vector<std::uint16_t>{60});
    EXPECT_TRUE(source.isSimulated());

    // 30 samples 1/60 s apart, starting 0.25 s before the 32-bit clock wraps; sample 10 is lost.
    const std::int64_t first = 4294967296LL - 250000;
    for (int k = 0; k < 30; ++k) {
        if (k != 10) {
            const auto us = static_cast<std::uint32_t>((first + k * 16667LL) & 0xFFFFFFFFLL);
            dot->send(payload(us));
        }
    }
    dot->send(payload(0).left(33)); // one byte short
    EXPECT_EQ(source.codecDrops()[protocol::DropReason::DotWrongLength], 1u);
    ASSERT_TRUE(QTest::qWaitFor([&] { return received.size() >= 30; }, 5000));
    for (const auto& s : received) {
        EXPECT_EQ(s.nodeId, 101);
        EXPECT_FALSE(s.afterGap);
        EXPECT_NEAR(s.sample.accMPerS2.z(), 9.75, 1e-12);
        EXPECT_NEAR(s.sample.gyrRadPerS.x(), 1.5707963267948966, 1e-9);
        EXPECT_NEAR(s.sample.magMicroT.x(), 50.0, 1e-12); // one unit at the default 50 uT
    }
    // The lost one is filled (one DOT period, 16.7 ms, is well within the 50 ms fill limit).
    EXPECT_EQ(std::count_if(received.begin(), received.end(),
                            [](const auto& s) { return s.interpolated; }),
              1);
    const auto status = source.nodeStatus();
    ASSERT_EQ(status.size(), 1u);
    EXPECT_EQ(status[0].missing, 1u);
    EXPECT_EQ(status[0].state, NodeLinkState::Streaming);

    QSignalSpy identifying(&source, &SensorSource::nodeIdentifying);
    ASSERT_TRUE(source.identifyNode(101, 3));
    ASSERT_EQ(dot->written.size(), 1u);
    // device control: visit index bit 0, identifying 0x01, the rest zero (32 bytes)
    EXPECT_EQ(dot->written[0], QByteArray::fromHex("0101") + QByteArray(30, '\0'));
    ASSERT_EQ(identifying.count(), 1);
    EXPECT_EQ(identifying.at(0).at(1).toInt(), 10);
    source.stop();
}

TEST(BleMovellaDot, ARealProductCodeIsNotSimulated) {
    BleSourceConfig config;
    config.scan = false;
    BleSource source(config);
    auto* dot = new ControlRecordingLink(QStringLiteral("Movella DOT"), deviceInfo("XS-T02"));
    source.attach(dot, BleSource::Protocol::MovellaDot);
    source.start();
    dot->comeUp();
    EXPECT_FALSE(source.isSimulated());
    source.stop();
}
