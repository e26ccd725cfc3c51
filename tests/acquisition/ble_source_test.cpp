// The Bluetooth source: with no adapter (this machine) the real discovery agent fails inside
// start() and the user gets a sentence to act on; with fake links, several nodes and a sink
// stream through the codec and the timeline, and a node that drops comes back without stopping
// the session.
#include "fake_node_link.h"
#include "rehab/acquisition/ble_source.h"
#include "rehab/acquisition/simulated_suit.h"

#include <QBluetoothLocalDevice>
#include <QSignalSpy>
#include <QTest>
#include <gtest/gtest.h>

using namespace rehab::acquisition;

namespace {

QByteArray qbytes(const std::vector<std::uint8_t>& v) {
    return QByteArray(reinterpret_cast<const char*>(v.data()), static_cast<qsizetype>(v.size()));
}

/// One notification (MTU 247: the whole frame) of the given samples.
QByteArray notificationOf(protocol::FrameType type, const std::vector<protocol::RawSample>& s,
                          std::uint8_t& counter) {
    const auto frame = protocol::encodeFrame(type, s);
    return qbytes(protocol::fragmentFrame(frame, 247, counter).front());
}

protocol::RawSample sample(std::uint16_t node, std::uint16_t seq) {
    protocol::RawSample s;
    s.nodeId = node;
    s.sequence = seq;
    s.timestampUs = static_cast<std::uint32_t>(seq) * 10000U;
    s.acc = {0, 0, 2048}; // 1 g up
    s.mag = {0, 70, -140};
    return s;
}

} // namespace

TEST(BleSource, WithoutAnAdapterTheUserIsToldWhatToDoAndTheSimulatedSuitStillWorks) {
    if (QBluetoothLocalDevice::allDevices().size() > 0) {
        GTEST_SKIP() << "this machine has a Bluetooth adapter; the no-adapter path cannot run";
    }
    BleSource source(BleSourceConfig{});
    QSignalSpy errors(&source, &BleSource::errorOccurred);
    source.start(); // the real QBluetoothDeviceDiscoveryAgent
    if (errors.isEmpty()) {
        ASSERT_TRUE(errors.wait(5000));
    }
    const QString message =
        QString::fromStdString(qvariant_cast<rehab::Error>(errors.front().front()).message);
    EXPECT_TRUE(message.contains(QStringLiteral("No Bluetooth adapter"))) << message.toStdString();
    EXPECT_TRUE(message.contains(QStringLiteral("simulated suit"))) << message.toStdString();
    EXPECT_EQ(source.state(), SourceState::Failed);
    EXPECT_FALSE(source.isSimulated());

    // The program carries on: the simulated suit streams as before.
    SimulatedSuitConfig config;
    config.segments = {rehab::motion::Segment::Pelvis};
    config.timeScale = 10.0;
    SimulatedSuit suit(config);
    QSignalSpy batches(&suit, &SimulatedSuit::samplesReady);
    suit.start();
    EXPECT_TRUE(batches.wait(5000));
    suit.stop();
}

TEST(BleSource, StreamsSensorsAndASinkAndKeepsGoingWhenANodeDrops) {
    BleSourceConfig config;
    config.scan = false;
    config.reconnect.firstBackoffMs = 10;
    config.reconnect.stallTimeoutMs = 5000;
    config.batchIntervalMs = 5;
    BleSource source(config);
    auto* a = new FakeNodeLink(QStringLiteral("node A"), deviceInfoOf(1));
    auto* sink = new FakeNodeLink(QStringLiteral("sink"), deviceInfoOf(50, 2));
    source.attach(a, BleSource::Protocol::RehabSensor);
    source.attach(sink, BleSource::Protocol::RehabSink);

    SampleBatch received;
    QObject::connect(&source, &BleSource::samplesReady, &source, [&](const SampleBatch& b) {
        received.insert(received.end(), b.begin(), b.end());
    });
    source.start();
    ASSERT_EQ(source.state(), SourceState::Streaming);
    a->comeUp();
    sink->comeUp();

    std::uint8_t counterA = 0;
    std::uint8_t counterSink = 0;
    for (std::uint16_t seq = 0; seq < 20; ++seq) {
        a->send(notificationOf(protocol::FrameType::Sensor, {sample(1, seq)}, counterA));
        // The sink forwards its two sub-nodes in one frame.
        sink->send(notificationOf(protocol::FrameType::Sink, {sample(2, seq), sample(3, seq)},
                                  counterSink));
    }
    ASSERT_TRUE(QTest::qWaitFor([&] { return received.size() >= 60; }, 5000));
    EXPECT_NEAR(received.front().sample.accMPerS2.z(), 9.80665, 0.01);

    // Node A drops: the session goes on with the sink's nodes; A comes back by itself.
    a->drop();
    auto status = source.nodeStatus();
    ASSERT_EQ(status.size(), 3u); // A, and the sink's two sub-nodes
    EXPECT_EQ(status[0].state, NodeLinkState::Lost);
    EXPECT_EQ(status[1].state, NodeLinkState::Streaming);
    EXPECT_EQ(source.state(), SourceState::Streaming);
    QSignalSpy statusChanged(&source, &BleSource::nodeStatusChanged);
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return source.nodeStatus()[0].state == NodeLinkState::Reconnecting; }, 5000));
    a->comeUp();
    EXPECT_EQ(source.nodeStatus()[0].state, NodeLinkState::Streaming);
    EXPECT_EQ(source.nodeStatus()[0].reconnects, 1);
    // It missed 30 samples (300 ms) while away: a long gap, marked, nothing invented.
    a->send(notificationOf(protocol::FrameType::Sensor, {sample(1, 50)}, counterA));
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            return std::any_of(received.begin(), received.end(),
                               [](const auto& s) { return s.nodeId == 1 && s.afterGap; });
        },
        5000));
    EXPECT_EQ(source.nodeStatus()[0].missing, 30u);
    EXPECT_GT(statusChanged.count(), 0);

    // A corrupted notification is dropped and counted with its reason.
    auto bad = notificationOf(protocol::FrameType::Sensor, {sample(1, 51)}, counterA);
    bad[10] = static_cast<char>(bad[10] ^ 0x40);
    a->send(bad);
    EXPECT_EQ(source.codecDrops()[protocol::DropReason::BadCrc], 1u);
    source.stop();
    EXPECT_EQ(source.nodeStatus()[0].state, NodeLinkState::Disconnected);
}
