// "Identify" over Bluetooth: the source writes protocol command 0x05 with the seconds to the node's
// link (docs/protocol.md), refuses WitMotion sensors (they have no light to blink) and unknown
// nodes with a message; nodes found but not in the session's setup are listed unassigned.
#include "fake_node_link.h"
#include "rehab/acquisition/ble_source.h"
#include "rehab/acquisition/node_protocol.h"

#include <QSignalSpy>
#include <QTest>
#include <gtest/gtest.h>

using namespace rehab::acquisition;

TEST(BleIdentify, SendsTheIdentifyCommandAndRefusesWhatCannotBlink) {
    BleSourceConfig config;
    config.scan = false;
    config.nodes = {{7, rehab::motion::Segment::ForearmR, QStringLiteral("Node 07"), true}};
    BleSource source(config);
    auto* node = new ControlRecordingLink(QStringLiteral("node seven"), deviceInfoOf(7));
    auto* wit = new ControlRecordingLink(QStringLiteral("WT901BLE"));
    source.attach(node, BleSource::Protocol::RehabSensor);
    source.attach(wit, BleSource::Protocol::WitMotion);
    source.start();
    node->comeUp();
    wit->comeUp();

    // The WitMotion sensor is listed from id 101 on, not yet on a segment.
    const auto nodes = source.nodes();
    const auto found = std::find_if(nodes.begin(), nodes.end(),
                                    [](const NodeDescriptor& n) { return n.nodeId == 101; });
    ASSERT_NE(found, nodes.end());
    EXPECT_FALSE(found->assigned);

    QSignalSpy identifying(&source, &SensorSource::nodeIdentifying);
    QSignalSpy errors(&source, &SensorSource::errorOccurred);
    ASSERT_TRUE(QTest::qWaitFor([&] { return source.identifyNode(7, 5); }, 5000));
    ASSERT_EQ(node->written.size(), 1U);
    const auto command = protocol::decodeControl(
        {reinterpret_cast<const std::uint8_t*>(node->written[0].constData()),
         static_cast<std::size_t>(node->written[0].size())});
    ASSERT_TRUE(command.has_value());
    EXPECT_EQ(command->opcode, protocol::ControlOpcode::Identify);
    EXPECT_EQ(command->identifySeconds, 5);
    ASSERT_EQ(identifying.count(), 1);
    EXPECT_EQ(identifying.at(0).at(1).toInt(), 5);

    errors.clear();
    EXPECT_FALSE(source.identifyNode(101, 5));
    EXPECT_TRUE(wit->written.empty());
    ASSERT_EQ(errors.count(), 1);
    EXPECT_TRUE(QString::fromStdString(qvariant_cast<rehab::Error>(errors.at(0).at(0)).message)
                    .contains(QStringLiteral("WitMotion")));
    EXPECT_FALSE(source.identifyNode(42, 5));
    EXPECT_FALSE(source.identifyNode(7, 60)); // 1-30 s only
    EXPECT_EQ(node->written.size(), 1U);
    source.stop();
}
