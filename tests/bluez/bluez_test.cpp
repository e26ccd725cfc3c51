// Bluetooth through Qt Bluetooth's own Linux backend: each test starts a private dbus-daemon as
// the system bus and rehab-fake-bluez on it (a BlueZ look-alike with simulated nodes), and runs
// the workstation's BleSource -- QBluetoothDeviceDiscoveryAgent, QLowEnergyController and
// QLowEnergyService over D-Bus, the codec, the timeline -- against it: discovery of a full suit,
// connection, GATT discovery, notifications into the timeline and the pipeline, dropouts and
// reconnection, a WitMotion unit, Movella DOTs, an unrelated device, the adapter switched off and
// on.
// The truth is the look-alike's own account of what it sent (its Stats), never BleSource's.
// Every wait is on a signal with a timeout; none sleeps.
#include "private_bus.h"
#include "rehab/acquisition/ble_source.h"
#include "rehab/session/pipeline.h"

#include <Eigen/Geometry>
#include <QCoreApplication>
#include <QDBusConnection>
#include <QEventLoop>
#include <QSignalSpy>
#include <QTimer>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <gtest/gtest.h>
#include <map>
#include <numbers>

using namespace rehab::acquisition;
using rehab::bluez_test::FakeBluez;
using rehab::bluez_test::PrivateBus;

namespace {

PrivateBus* g_bus = nullptr;

/// Runs the event loop until `done()` holds, re-checking it whenever `sender` emits `signal`
/// (and once a second, for conditions that change without a signal); false on timeout.
template <typename Sender, typename Signal>
bool waitUntil(const Sender* sender, Signal signal, const std::function<bool()>& done,
               int timeoutMs) {
    if (done()) {
        return true;
    }
    QEventLoop loop;
    QTimer timeout;
    timeout.setSingleShot(true);
    QObject::connect(&timeout, &QTimer::timeout, &loop, [&loop] { loop.exit(1); });
    QTimer recheck;
    recheck.setInterval(1000);
    const auto check = [&] {
        if (done()) {
            loop.exit(0);
        }
    };
    QObject::connect(&recheck, &QTimer::timeout, &loop, check);
    const auto connection = QObject::connect(sender, signal, &loop, check);
    timeout.start(timeoutMs);
    recheck.start();
    const int result = loop.exec();
    QObject::disconnect(connection);
    return result == 0;
}

const NodeStatus* statusOf(const NodeStatusList& list, rehab::motion::NodeId id) {
    for (const auto& s : list) {
        if (s.nodeId == id) {
            return &s;
        }
    }
    return nullptr;
}

int streamingCount(const BleSource& source) {
    int n = 0;
    for (const auto& s : source.nodeStatus()) {
        n += s.state == NodeLinkState::Streaming ? 1 : 0;
    }
    return n;
}

/// The tests' source: the full-body setup, a short scan, quick retries.
BleSourceConfig testConfig() {
    BleSourceConfig config;
    config.nodes = fullBodyNodeSetup();
    config.discoveryTimeoutMs = 3000;
    config.reconnect.firstBackoffMs = 100;
    config.reconnect.maxBackoffMs = 500;
    config.reconnect.batteryIntervalMs = 300;
    return config;
}

/// Collects what the source releases, per node.
struct Collector {
    std::map<rehab::motion::NodeId, std::vector<rehab::motion::NodeSample>> byNode;
    void attach(BleSource& source) {
        QObject::connect(&source, &BleSource::samplesReady, &source,
                         [this](const SampleBatch& batch) {
                             for (const auto& s : batch) {
                                 byNode[s.nodeId].push_back(s);
                             }
                         });
    }
    std::size_t count(rehab::motion::NodeId id) const {
        const auto it = byNode.find(id);
        return it == byNode.end() ? 0 : it->second.size();
    }
};

/// A pipeline fed by the source (a 100 Hz session, a 1.75 m subject), as a session runs it.
struct FusingPipeline {
    std::shared_ptr<rehab::session::PipelineOutput> output =
        std::make_shared<rehab::session::PipelineOutput>();
    rehab::session::Pipeline pipeline{output};
    bool feed(BleSource& source, const std::vector<NodeDescriptor>& nodes) {
        if (!pipeline.configure(nodes, 100.0, 1.75)) {
            return false;
        }
        QObject::connect(&source, &BleSource::samplesReady, &pipeline,
                         &rehab::session::Pipeline::processBatch);
        return true;
    }
};

class Bluez : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_NE(g_bus, nullptr);
        ASSERT_TRUE(g_bus->isRunning()) << g_bus->error().toStdString();
    }
    void startFake(const QStringList& arguments) {
        ASSERT_TRUE(m_fake.start(arguments)) << m_fake.error().toStdString();
    }
    FakeBluez m_fake;
};

} // namespace

TEST_F(Bluez, DiscoversAndStreamsAFullSuitOfFifteenNodesWithoutLosingASample) {
    startFake({QStringLiteral("--sensors"), QStringLiteral("15")});
    BleSource source(testConfig());
    Collector collected;
    collected.attach(source);
    QStringList errors;
    QObject::connect(&source, &BleSource::errorOccurred, [&errors](const rehab::Error& e) {
        errors << QString::fromStdString(e.message);
    });
    source.start();
    ASSERT_EQ(source.state(), SourceState::Streaming)
        << errors.join(QLatin1Char('\n')).toStdString();
    ASSERT_TRUE(waitUntil(
        &source, &BleSource::nodeStatusChanged, [&] { return streamingCount(source) == 15; },
        30000))
        << "streaming: " << streamingCount(source) << " of 15 "
        << errors.join(QLatin1Char('\n')).toStdString();
    EXPECT_EQ(source.linkCount(), 15U);

    // What the look-alike has sent by now must all arrive, in order, with nothing missing.
    std::map<int, quint64> sent;
    ASSERT_TRUE(waitUntil(
        &source, &BleSource::samplesReady,
        [&] {
            for (int id = 1; id <= 15; ++id) {
                if (collected.count(static_cast<rehab::motion::NodeId>(id)) < 100) {
                    return false;
                }
            }
            return true;
        },
        20000));
    for (int id = 1; id <= 15; ++id) {
        sent[id] = m_fake.stats(FakeBluez::sensorAddress(id)).samplesSent;
    }
    ASSERT_TRUE(waitUntil(
        &source, &BleSource::samplesReady,
        [&] {
            for (int id = 1; id <= 15; ++id) {
                const NodeTimeline* t =
                    source.timeline().node(static_cast<rehab::motion::NodeId>(id));
                if (t == nullptr || t->stats().received < sent[id]) {
                    return false;
                }
            }
            return true;
        },
        10000));
    const auto status = source.nodeStatus();
    for (int id = 1; id <= 15; ++id) {
        const NodeStatus* s = statusOf(status, static_cast<rehab::motion::NodeId>(id));
        ASSERT_NE(s, nullptr) << id;
        EXPECT_EQ(s->state, NodeLinkState::Streaming);
        EXPECT_EQ(s->missing, 0U) << "node " << id;
        EXPECT_EQ(s->dropped, 0U) << "node " << id;
        EXPECT_EQ(s->reconnects, 0);
        // the look-alike's battery level (95 - id) read through the Battery Service
        EXPECT_EQ(s->batteryPercent, 95 - id);
        EXPECT_LT(s->rssiDbm, 0);
        // times strictly increasing, readings those of a body on earth (1 g, a field of tens of uT)
        const auto& samples = collected.byNode[static_cast<rehab::motion::NodeId>(id)];
        for (std::size_t i = 1; i < samples.size(); ++i) {
            ASSERT_GT(samples[i].sample.timeS, samples[i - 1].sample.timeS) << id;
            EXPECT_FALSE(samples[i].interpolated);
        }
        const auto& last = samples.back().sample;
        EXPECT_NEAR(last.accMPerS2.norm(), 9.81, 4.0) << id;
        EXPECT_GT(last.magMicroT.norm(), 10.0) << id;
    }
    EXPECT_EQ(source.codecDrops().total(), 0U);
    source.stop();
    EXPECT_EQ(source.state(), SourceState::Stopped);
}

TEST_F(Bluez, LeavesAnUnrelatedDeviceAlone) {
    startFake({QStringLiteral("--sensors"), QStringLiteral("1"), QStringLiteral("--unknown"),
               QStringLiteral("2")});
    // the scan's end shows as the adapter's Discovering property going false
    rehab::bluez_test::AdapterWatcher adapter;
    BleSourceConfig config = testConfig();
    config.discoveryTimeoutMs = 1500;
    BleSource source(config);
    source.start();
    ASSERT_TRUE(waitUntil(
        &source, &BleSource::nodeStatusChanged, [&] { return streamingCount(source) == 1; },
        20000));
    ASSERT_TRUE(waitUntil(
        &adapter, &rehab::bluez_test::AdapterWatcher::changed,
        [&] { return adapter.discoveryRuns() >= 1; }, 20000));
    EXPECT_EQ(source.linkCount(), 1U);
    EXPECT_EQ(m_fake.stats(FakeBluez::unknownAddress(1)).connects, 0U);
    EXPECT_EQ(m_fake.stats(FakeBluez::unknownAddress(2)).connects, 0U);
}

namespace {

/// Starts the source and waits until `count` nodes stream.
::testing::AssertionResult streams(BleSource& source, int count, int timeoutMs = 20000) {
    QStringList errors;
    const auto c =
        QObject::connect(&source, &BleSource::errorOccurred, [&errors](const rehab::Error& e) {
            errors << QString::fromStdString(e.message);
        });
    if (source.state() != SourceState::Streaming) {
        source.start();
    }
    const bool ok = waitUntil(
        &source, &BleSource::nodeStatusChanged, [&] { return streamingCount(source) == count; },
        timeoutMs);
    QObject::disconnect(c);
    if (!ok) {
        return ::testing::AssertionFailure()
               << streamingCount(source) << " of " << count << " nodes stream; "
               << errors.join(QLatin1Char('\n')).toStdString();
    }
    return ::testing::AssertionSuccess();
}

bool hasSampleAfterGap(const std::vector<rehab::motion::NodeSample>& samples) {
    return std::any_of(samples.begin(), samples.end(),
                       [](const rehab::motion::NodeSample& s) { return s.afterGap; });
}

/// Drops node `id` in the look-alike (its link, or the whole device with `remove`) for
/// `durationMs`, waits until the source has it streaming again after one reconnection and 20 more
/// of its samples arrived.
::testing::AssertionResult dropAndRecover(FakeBluez& fake, BleSource& source, Collector& collected,
                                          rehab::motion::NodeId id, unsigned durationMs,
                                          bool remove) {
    if (!waitUntil(
            &source, &BleSource::samplesReady, [&] { return collected.count(id) >= 20; }, 10000)) {
        return ::testing::AssertionFailure() << "node " << id << " does not stream";
    }
    const auto reply =
        fake.call(QStringLiteral("DropNode"), {FakeBluez::sensorAddress(id), durationMs, remove});
    if (reply.type() != QDBusMessage::ReplyMessage) {
        return ::testing::AssertionFailure() << reply.errorMessage().toStdString();
    }
    if (!waitUntil(
            &source, &BleSource::nodeStatusChanged,
            [&] {
                const auto list = source.nodeStatus();
                const NodeStatus* s = statusOf(list, id);
                return s != nullptr && s->reconnects == 1 && s->state == NodeLinkState::Streaming;
            },
            20000)) {
        return ::testing::AssertionFailure() << "node " << id << " did not come back";
    }
    const std::size_t before = collected.count(id);
    if (!waitUntil(
            &source, &BleSource::samplesReady, [&] { return collected.count(id) >= before + 20; },
            10000)) {
        return ::testing::AssertionFailure() << "node " << id << " came back silent";
    }
    return ::testing::AssertionSuccess();
}

} // namespace

TEST_F(Bluez, NodesThatDropReconnectAndTheGapIsMarked) {
    startFake({QStringLiteral("--sensors"), QStringLiteral("3")});
    BleSource source(testConfig());
    Collector collected;
    collected.attach(source);
    ASSERT_TRUE(streams(source, 3));
    // node 2's link drops (Connected=false) and its connection attempts fail for 1.5 s
    ASSERT_TRUE(dropAndRecover(m_fake, source, collected, 2, 1500, false));
    // node 1 leaves the bus (InterfacesRemoved), as BlueZ does with a device out of reach for a
    // while; it is advertised again after 1 s, heard only while somebody scans
    ASSERT_TRUE(dropAndRecover(m_fake, source, collected, 1, 1000, true));
    EXPECT_EQ(source.linkCount(), 3U); // the same links, no new nodes
    const auto list = source.nodeStatus();
    for (const rehab::motion::NodeId id : {rehab::motion::NodeId{1}, rehab::motion::NodeId{2}}) {
        // the first sample after the dropout says so; the samples not sent are missing
        EXPECT_TRUE(hasSampleAfterGap(collected.byNode[id])) << id;
        const NodeStatus* dropped = statusOf(list, id);
        ASSERT_NE(dropped, nullptr);
        // 1 s at 100 Hz at least (the node's counter runs on while it is away)
        EXPECT_GE(dropped->missing, 100U) << id;
        EXPECT_EQ(m_fake.stats(FakeBluez::sensorAddress(id)).connects, 2U) << id;
    }
    // the other node never noticed
    const NodeStatus* other = statusOf(list, 3);
    ASSERT_NE(other, nullptr);
    EXPECT_EQ(other->reconnects, 0);
    EXPECT_EQ(other->missing, 0U);
    EXPECT_FALSE(hasSampleAfterGap(collected.byNode[3]));
}

TEST_F(Bluez, TheAdapterSwitchedOffAndOnAgainBringsEveryNodeBack) {
    startFake({QStringLiteral("--sensors"), QStringLiteral("3")});
    BleSource source(testConfig());
    ASSERT_TRUE(streams(source, 3));
    ASSERT_EQ(m_fake.call(QStringLiteral("SetPowered"), {false}).type(),
              QDBusMessage::ReplyMessage);
    ASSERT_TRUE(waitUntil(
        &source, &BleSource::nodeStatusChanged, [&] { return streamingCount(source) == 0; },
        10000));
    EXPECT_EQ(source.state(), SourceState::Streaming); // the session goes on
    ASSERT_EQ(m_fake.call(QStringLiteral("SetPowered"), {true}).type(), QDBusMessage::ReplyMessage);
    ASSERT_TRUE(waitUntil(
        &source, &BleSource::nodeStatusChanged,
        [&] {
            const auto list = source.nodeStatus();
            return std::all_of(list.begin(), list.end(), [](const NodeStatus& s) {
                return s.state == NodeLinkState::Streaming && s.reconnects == 1;
            });
        },
        20000));
    EXPECT_EQ(source.nodeStatus().size(), 3U);
}

TEST_F(Bluez, AnAdapterSwitchedOffAtTheStartIsReportedAsSuch) {
    startFake({QStringLiteral("--sensors"), QStringLiteral("1")});
    ASSERT_EQ(m_fake.call(QStringLiteral("SetPowered"), {false}).type(),
              QDBusMessage::ReplyMessage);
    BleSource source(testConfig());
    QStringList errors;
    QObject::connect(&source, &BleSource::errorOccurred, [&errors](const rehab::Error& e) {
        errors << QString::fromStdString(e.message);
    });
    source.start();
    EXPECT_EQ(source.state(), SourceState::Failed);
    ASSERT_EQ(errors.size(), 1);
    EXPECT_TRUE(errors.front().contains(QStringLiteral("switched off")))
        << errors.front().toStdString();
}

TEST_F(Bluez, BatteryLevelChangesReachTheNodeStatus) {
    startFake({QStringLiteral("--sensors"), QStringLiteral("1")});
    BleSource source(testConfig());
    ASSERT_TRUE(streams(source, 1));
    ASSERT_TRUE(waitUntil(
        &source, &BleSource::nodeStatusChanged,
        [&] { return source.nodeStatus().front().batteryPercent == 94; }, 10000));
    ASSERT_EQ(m_fake.call(QStringLiteral("SetBattery"), {FakeBluez::sensorAddress(1), 7U}).type(),
              QDBusMessage::ReplyMessage);
    // read again on the source's battery interval (300 ms here)
    EXPECT_TRUE(waitUntil(
        &source, &BleSource::nodeStatusChanged,
        [&] { return source.nodeStatus().front().batteryPercent == 7; }, 10000));
}

TEST_F(Bluez, LostAndReorderedNotificationsAreCountedExactlyAndShortGapsFilled) {
    startFake({QStringLiteral("--sensors"), QStringLiteral("3"), QStringLiteral("--seed"),
               QStringLiteral("11")});
    BleSource source(testConfig());
    ASSERT_TRUE(streams(source, 3));
    // 3 % lost, 10 % swapped with the next one, all 4 ms late
    ASSERT_EQ(m_fake.call(QStringLiteral("SetImpairments"), {0.03, 0.10, 4U}).type(),
              QDBusMessage::ReplyMessage);
    const auto received = [&](rehab::motion::NodeId id) {
        const NodeTimeline* t = source.timeline().node(id);
        return t == nullptr ? std::uint64_t{0} : t->stats().received;
    };
    const std::uint64_t start = received(1);
    ASSERT_TRUE(waitUntil(
        &source, &BleSource::samplesReady, [&] { return received(1) >= start + 400; }, 20000));
    // the impairments stop; what was lost by then is known to the look-alike
    ASSERT_EQ(m_fake.call(QStringLiteral("SetImpairments"), {0.0, 0.0, 0U}).type(),
              QDBusMessage::ReplyMessage);
    std::map<int, FakeBluez::Stats> truth;
    for (int id = 1; id <= 3; ++id) {
        truth[id] = m_fake.stats(FakeBluez::sensorAddress(id));
    }
    // once everything sent until then has been accounted for (received or declared missing) ...
    ASSERT_TRUE(waitUntil(
        &source, &BleSource::samplesReady,
        [&] {
            for (int id = 1; id <= 3; ++id) {
                const auto* t = source.timeline().node(static_cast<rehab::motion::NodeId>(id));
                // 20 samples more: any hole left then is older than the
                // timeline's 60 ms reorder window, so declared
                if (t == nullptr ||
                    t->stats().received + t->stats().missing < truth[id].samplesSent + 20) {
                    return false;
                }
            }
            return true;
        },
        10000));
    for (int id = 1; id <= 3; ++id) {
        const auto& stats = source.timeline().node(static_cast<rehab::motion::NodeId>(id))->stats();
        std::string reasons;
        for (std::size_t r = 0; r < protocol::kDropReasonCount; ++r) {
            if (stats.drops.byReason[r] > 0) {
                reasons += std::string(protocol::name(static_cast<protocol::DropReason>(r))) + " ";
            }
        }
        // ... every lost notification (one sample each at this MTU) is one missing sample. A
        // swapped notification normally arrives within the timeline's 60 ms reorder window; on a
        // loaded machine one may be delivered after the window closed and is dropped as late
        // (and may have been declared missing). So: lost <= missing <= lost + late, and with
        // nothing late, missing = lost exactly.
        const auto late = stats.drops[protocol::DropReason::LateSample];
        EXPECT_GE(stats.missing, truth[id].notificationsLost) << "node " << id;
        EXPECT_LE(stats.missing, truth[id].notificationsLost + late) << "node " << id;
        EXPECT_GT(truth[id].notificationsLost, 0U) << "node " << id;
        // rare (the delay is 4 ms, the window 60 ms): under 1 % of what arrived
        EXPECT_LT(late * 100, stats.received) << reasons;
        EXPECT_EQ(stats.drops.total(), late) << "nothing duplicated: " << reasons;
        EXPECT_EQ(stats.interpolated, stats.missing) << "single losses are short gaps";
    }
    EXPECT_EQ(source.codecDrops().total(), 0U);
}

TEST_F(Bluez, FramesSplitIntoNotificationsAtTheSmallestMtuAreReassembled) {
    startFake({QStringLiteral("--sensors"), QStringLiteral("3"), QStringLiteral("--mtu"),
               QStringLiteral("23")});
    BleSource source(testConfig());
    Collector collected;
    collected.attach(source);
    ASSERT_TRUE(streams(source, 3));
    ASSERT_TRUE(waitUntil(
        &source, &BleSource::samplesReady, [&] { return collected.count(3) >= 100; }, 10000));
    const auto sent = m_fake.stats(FakeBluez::sensorAddress(3));
    // two notifications per sample at MTU 23 (19 + 13 bytes of a 32-byte frame)
    EXPECT_EQ(sent.notificationsSent, 2 * sent.samplesSent);
    for (const auto& s : source.nodeStatus()) {
        EXPECT_EQ(s.missing, 0U);
        EXPECT_EQ(s.dropped, 0U);
    }
    EXPECT_EQ(source.codecDrops().total(), 0U);
}

TEST_F(Bluez, TheSuitsNotificationsDriveThePipeline) {
    startFake({QStringLiteral("--sensors"), QStringLiteral("15")});
    BleSource source(testConfig());
    auto output = std::make_shared<rehab::session::PipelineOutput>();
    rehab::session::Pipeline pipeline(output);
    ASSERT_TRUE(pipeline.configure(fullBodyNodeSetup(), 100.0, 1.75));
    QObject::connect(&source, &BleSource::samplesReady, &pipeline,
                     &rehab::session::Pipeline::processBatch);
    ASSERT_TRUE(streams(source, 15, 30000));
    // Every channel is measured; each has a value except the shoulder readouts, which are "not
    // measured" by definition in some arm positions (clinical_angles.h: e.g. abduction while the
    // arm moves in the sagittal plane), so only their elevation must always have one.
    const auto alwaysDefined = [](const rehab::motion::AngleChannelInfo& info) {
        return !info.name.starts_with("shoulder_") ||
               (info.name.ends_with("_elevation") && !info.name.ends_with("plane_of_elevation"));
    };
    // A frame in which every node is live: under a sanitizer on a loaded machine the nodes'
    // first notifications may come seconds apart, and a node not yet heard from leaves its
    // joints without a value (docs/architecture.md), so the test waits for the frame rather than
    // taking frame 200 whatever it holds. The 20 s bound fails the test if one never comes.
    const auto everyNodeLive = [&](const rehab::session::BodyFrame& frame) {
        for (std::size_t c = 0; c < rehab::motion::kAngleChannelCount; ++c) {
            if (alwaysDefined(rehab::motion::angleChannelTable()[c]) &&
                !std::isfinite(frame.anglesRad[c])) {
                return false;
            }
        }
        return true;
    };
    ASSERT_TRUE(waitUntil(
        &source, &BleSource::samplesReady,
        [&] {
            const auto frame = output->latestFrame();
            return frame && frame->sequence >= 200 && everyNodeLive(*frame);
        },
        20000))
        << "no frame with every node live within 20 s";
    EXPECT_EQ(pipeline.droppedSampleCount(), 0U);
    int measured = 0;
    for (std::size_t c = 0; c < rehab::motion::kAngleChannelCount; ++c) {
        if (pipeline.measuredAngles()[c]) {
            ++measured;
        }
    }
    EXPECT_EQ(measured, static_cast<int>(rehab::motion::kAngleChannelCount));
}

TEST_F(Bluez, AWitMotionUnitStreamsAndIsFusedLikeANode) {
    startFake({QStringLiteral("--sensors"), QStringLiteral("0"), QStringLiteral("--witmotion"),
               QStringLiteral("1")});
    BleSourceConfig config = testConfig();
    NodeDescriptor wit;
    wit.nodeId = 101; // the first WitMotion unit found
    wit.segment = rehab::motion::Segment::Thorax;
    wit.label = QStringLiteral("WitMotion on the thorax");
    config.nodes = {wit};
    BleSource source(config);
    Collector collected;
    collected.attach(source);
    FusingPipeline fusing;
    ASSERT_TRUE(fusing.feed(source, config.nodes));
    auto& pipeline = fusing.pipeline;
    const auto& output = fusing.output;
    ASSERT_TRUE(streams(source, 1));
    ASSERT_TRUE(waitUntil(
        &source, &BleSource::samplesReady, [&] { return collected.count(101) >= 200; }, 10000));
    const auto& samples = collected.byNode[101];
    // the magnetometer arrives by register read (ten a second); the last sample carries it
    EXPECT_GT(samples.back().sample.magMicroT.norm(), 10.0);
    EXPECT_NEAR(samples.back().sample.accMPerS2.norm(), 9.81, 4.0);
    EXPECT_EQ(pipeline.droppedSampleCount(), 0U);
    ASSERT_NE(pipeline.filterOf(101), nullptr);
    const auto frame = output->latestFrame();
    ASSERT_TRUE(frame.has_value());
    EXPECT_GT(frame->sequence, 100U);
}

TEST_F(Bluez, MovellaDotsAreFoundStreamedAndFusedAgainstTheSimulatorsTruth) {
    const std::array<rehab::motion::NodeId, 2> dots{101, 102};
    // Two DOTs (on the forearms in the look-alike), a RehabMotion node and a heart-rate
    // belt: the DOTs are found by name and company identifier, started in payload mode 20 at
    // 60 Hz, and fused; the belt is left alone. Their clocks wrap 5 s after the look-alike starts.
    startFake({QStringLiteral("--sensors"), QStringLiteral("1"), QStringLiteral("--movella-dot"),
               QStringLiteral("2"), QStringLiteral("--unknown"), QStringLiteral("1")});
    BleSourceConfig config = testConfig();
    config.nodes.resize(1); // node 1, on the pelvis
    for (const auto& [id, segment] :
         {std::pair{rehab::motion::NodeId{101}, rehab::motion::Segment::ForearmR},
          std::pair{rehab::motion::NodeId{102}, rehab::motion::Segment::ForearmL}}) {
        NodeDescriptor dot;
        dot.nodeId = id;
        dot.segment = segment;
        dot.label = QStringLiteral("Movella DOT");
        config.nodes.push_back(dot);
    }
    BleSource source(config);
    FusingPipeline fusing;
    ASSERT_TRUE(fusing.feed(source, config.nodes));
    const auto& pipeline = fusing.pipeline;
    Collector collected;
    collected.attach(source);
    ASSERT_TRUE(streams(source, 3, 30000));
    EXPECT_EQ(source.linkCount(), 3U);
    EXPECT_EQ(m_fake.stats(FakeBluez::unknownAddress(1)).connects, 0U);
    // Past the clocks' wrap and long enough for the fusion to settle: 8 s of samples each.
    ASSERT_TRUE(waitUntil(
        &source, &BleSource::samplesReady,
        [&] { return collected.count(101) >= 480 && collected.count(102) >= 480; }, 20000));

    // The rate is the DOT's 60 Hz: successive samples 1/60 s apart on the session clock (within
    // 2 ms: the timeline's clock fit against arrival jitter), nothing missing across the wrap.
    for (const rehab::motion::NodeId id : dots) {
        const auto& samples = collected.byNode[id];
        const double spanS = samples.back().sample.timeS - samples.front().sample.timeS;
        EXPECT_NEAR(spanS / static_cast<double>(samples.size() - 1), 1.0 / 60.0, 0.002) << id;
        EXPECT_FALSE(hasSampleAfterGap(samples)) << id;
        EXPECT_TRUE(std::none_of(samples.begin(), samples.end(),
                                 [](const rehab::motion::NodeSample& s) { return s.interpolated; }))
            << id;
        EXPECT_NEAR(samples.back().sample.magMicroT.norm(), 47.0, 0.1) << id; // |(0, 21, -42)| uT
    }
    EXPECT_EQ(source.codecDrops().total(), 0U);
    EXPECT_EQ(pipeline.droppedSampleCount(), 0U);

    // Orientation against the simulator's pose: after a batch the pipeline has fused, the
    // look-alike is asked for the true q_WorldFromSensor of its latest sample; compared when that
    // is the sample the pipeline fused last (the counts agree), 20 times per DOT.
    std::map<rehab::motion::NodeId, double> worstDeg;
    std::map<rehab::motion::NodeId, int> compared;
    std::map<rehab::motion::NodeId, double> fastestRadPerS; // that the arm moved meanwhile
    const auto compare = [&] {
        for (const rehab::motion::NodeId id : dots) {
            const auto reply =
                m_fake.call(QStringLiteral("Truth"), {FakeBluez::movellaDotAddress(id - 100)});
            const auto* filter = pipeline.filterOf(id);
            if (reply.type() != QDBusMessage::ReplyMessage || filter == nullptr ||
                reply.arguments().at(0).toULongLong() != collected.count(id)) {
                continue;
            }
            const auto a = reply.arguments();
            const Eigen::Quaterniond truth(a.at(1).toDouble(), a.at(2).toDouble(),
                                           a.at(3).toDouble(), a.at(4).toDouble());
            const double deg =
                truth.angularDistance(filter->qWorldFromSensor()) * 180.0 / std::numbers::pi;
            worstDeg[id] = std::max(worstDeg[id], deg);
            fastestRadPerS[id] =
                std::max(fastestRadPerS[id], collected.byNode[id].back().sample.gyrRadPerS.norm());
            ++compared[id];
        }
    };
    const auto c = QObject::connect(&source, &BleSource::samplesReady, &source, compare);
    EXPECT_TRUE(waitUntil(
        &source, &BleSource::samplesReady,
        [&] { return compared[101] >= 300 && compared[102] >= 300; }, 30000));
    QObject::disconnect(c);
    // 5 deg: the nine-axis fusion of noise-free readings tracks within a few degrees (the
    // accelerometer's share sees the arm's own acceleration); a wrong axis, unit, scale or byte
    // offset in the decoder puts it tens of degrees off or makes it diverge.
    for (const rehab::motion::NodeId id : dots) {
        EXPECT_LT(worstDeg[id], 5.0) << "DOT " << id << ", " << compared[id] << " compared";
        EXPECT_GT(fastestRadPerS[id], 0.5) << "DOT " << id << " hardly moved";
        std::printf("DOT %d: worst orientation error %.2f deg over %d comparisons, up to %.0f "
                    "deg/s\n",
                    id, worstDeg[id], compared[id], fastestRadPerS[id] * 180.0 / std::numbers::pi);
    }
    // The battery through the DOT's own battery service (0x3001: percent, charging): the
    // look-alike gives DOT n 95 - n percent.
    EXPECT_TRUE(waitUntil(
        &source, &BleSource::nodeStatusChanged,
        [&] {
            const auto list = source.nodeStatus();
            const NodeStatus* a = statusOf(list, 101);
            const NodeStatus* b = statusOf(list, 102);
            return a != nullptr && b != nullptr && a->batteryPercent == 94 &&
                   b->batteryPercent == 93;
        },
        5000));
    // A dropout: DOT 1's link goes down for 300 ms; the look-alike's DOT measures on meanwhile
    // (what a real one does is not specified), so the workstation stops it before setting the
    // rate again. It comes back with one reconnection and its gap marked.
    const std::size_t before = collected.count(101);
    const auto drop =
        m_fake.call(QStringLiteral("DropNode"), {FakeBluez::movellaDotAddress(1), 300U, false});
    ASSERT_EQ(drop.type(), QDBusMessage::ReplyMessage) << drop.errorMessage().toStdString();
    ASSERT_TRUE(waitUntil(
        &source, &BleSource::samplesReady,
        [&] {
            const auto list = source.nodeStatus();
            const NodeStatus* s = statusOf(list, 101);
            return s != nullptr && s->reconnects == 1 && s->state == NodeLinkState::Streaming &&
                   collected.count(101) >= before + 60;
        },
        20000));
    EXPECT_TRUE(hasSampleAfterGap(collected.byNode[101]));
    // Identify: the DOT blinks for its own 10 s, whatever was asked.
    QSignalSpy identifying(&source, &SensorSource::nodeIdentifying);
    EXPECT_TRUE(source.identifyNode(101, 5));
    ASSERT_EQ(identifying.count(), 1);
    EXPECT_EQ(identifying.at(0).at(1).toInt(), 10);
    source.stop();
}

int main(int argc, char* argv[]) {
    ::testing::InitGoogleTest(&argc, argv);
    QCoreApplication app(argc, argv);
    if (::testing::GTEST_FLAG(list_tests)) {
        return RUN_ALL_TESTS();
    }
    PrivateBus bus; // before anything touches the system bus
    g_bus = &bus;
    const int result = RUN_ALL_TESTS();
    g_bus = nullptr;
    return result;
}
