// The reconnection state machine, driven by a fake link: connect, stream, lose the link, back off
// (growing while attempts fail), reconnect, stall detection, and a stop that ends it for good.
// Waits on signals with a timeout; the backoff intervals are short so that the waits are too.
#include "fake_node_link.h"

#include <QSignalSpy>
#include <QTest>
#include <gtest/gtest.h>

using rehab::acquisition::NodeConnection;
using rehab::acquisition::NodeLinkState;
using rehab::acquisition::ReconnectPolicy;

namespace {

ReconnectPolicy fastPolicy() {
    ReconnectPolicy p;
    p.firstBackoffMs = 20;
    p.maxBackoffMs = 80;
    p.stallTimeoutMs = 150;
    p.connectTimeoutMs = 5000;
    return p;
}

/// Waits until the connection reaches `state` (5 s at most).
bool reaches(NodeConnection& c, NodeLinkState state) {
    if (c.state() == state) {
        return true;
    }
    QSignalSpy spy(&c, &NodeConnection::stateChanged);
    while (spy.wait(5000)) {
        if (c.state() == state) {
            return true;
        }
    }
    return c.state() == state;
}

} // namespace

TEST(NodeConnection, ConnectsStartsStreamingAndReadsBatteryAndRssi) {
    auto* link = new FakeNodeLink(QStringLiteral("node 1"));
    NodeConnection c(link, 200, fastPolicy());
    EXPECT_EQ(c.state(), NodeLinkState::Discovered);
    c.connectToNode();
    EXPECT_EQ(c.state(), NodeLinkState::Connecting);
    EXPECT_EQ(link->opens, 1);
    QSignalSpy notes(&c, &NodeConnection::notification);
    link->send("ignored before streaming");
    EXPECT_EQ(notes.count(), 0);
    link->comeUp();
    EXPECT_EQ(c.state(), NodeLinkState::Streaming);
    EXPECT_EQ(link->startedAtHz, (std::vector<std::uint16_t>{200}));
    EXPECT_EQ(c.batteryPercent(), 87);
    EXPECT_EQ(c.rssiDbm(), -61);
    link->send("bytes");
    ASSERT_EQ(notes.count(), 1);
    EXPECT_EQ(notes.front().front().toByteArray(), QByteArray("bytes"));
    EXPECT_EQ(c.reconnects(), 0);
}

TEST(NodeConnection, ALostLinkIsReconnectedWithGrowingBackoffAndTheCountResets) {
    auto* link = new FakeNodeLink(QStringLiteral("node 2"));
    NodeConnection c(link, 100, fastPolicy());
    c.connectToNode();
    link->comeUp();
    ASSERT_EQ(c.state(), NodeLinkState::Streaming);

    link->drop();
    EXPECT_EQ(c.state(), NodeLinkState::Lost);
    EXPECT_EQ(c.lastError(), QStringLiteral("out of range"));
    EXPECT_EQ(c.nextBackoffMs(), 20); // the first attempt after a loss comes quickly
    ASSERT_TRUE(reaches(c, NodeLinkState::Reconnecting));
    EXPECT_EQ(link->opens, 2);

    // The attempts fail: the wait doubles up to the maximum.
    link->drop();
    EXPECT_EQ(c.nextBackoffMs(), 40);
    ASSERT_TRUE(reaches(c, NodeLinkState::Reconnecting));
    link->drop();
    EXPECT_EQ(c.nextBackoffMs(), 80);
    ASSERT_TRUE(reaches(c, NodeLinkState::Reconnecting));
    link->drop();
    EXPECT_EQ(c.nextBackoffMs(), 80); // capped
    EXPECT_EQ(c.failedAttempts(), 3);
    ASSERT_TRUE(reaches(c, NodeLinkState::Reconnecting));

    // Back in range: streaming again, counted as a reconnection, the backoff starts over.
    link->comeUp();
    EXPECT_EQ(c.state(), NodeLinkState::Streaming);
    EXPECT_EQ(c.reconnects(), 1);
    EXPECT_EQ(c.failedAttempts(), 0);
    EXPECT_EQ(c.nextBackoffMs(), 20);
    EXPECT_EQ(link->startedAtHz.size(), 2u); // the rate is asked for again on every connection
}

TEST(NodeConnection, ASilentLinkCountsAsLost) {
    auto* link = new FakeNodeLink(QStringLiteral("node 3"));
    NodeConnection c(link, 100, fastPolicy());
    c.connectToNode();
    link->comeUp();
    link->send("one");
    // Nothing for 150 ms: lost, and the link is closed before it is opened again.
    ASSERT_TRUE(reaches(c, NodeLinkState::Lost));
    EXPECT_GE(link->closes, 1);
    EXPECT_TRUE(c.lastError().contains(QStringLiteral("no data")));
    ASSERT_TRUE(reaches(c, NodeLinkState::Reconnecting));
}

TEST(NodeConnection, StoppingEndsTheConnectionForGood) {
    auto* link = new FakeNodeLink(QStringLiteral("node 4"));
    NodeConnection c(link, 100, fastPolicy());
    c.connectToNode();
    link->comeUp();
    link->drop();
    ASSERT_EQ(c.state(), NodeLinkState::Lost);
    c.disconnectFromNode();
    EXPECT_EQ(c.state(), NodeLinkState::Disconnected);
    const int opens = link->opens;
    // Longer than the backoff: no reconnection attempt follows a stop.
    QSignalSpy spy(&c, &NodeConnection::stateChanged);
    EXPECT_FALSE(spy.wait(200));
    EXPECT_EQ(link->opens, opens);
    // A late "ready" from the abandoned attempt changes nothing.
    link->comeUp();
    EXPECT_EQ(c.state(), NodeLinkState::Disconnected);
}
