// The simulated suit streams like a real suit: on its own thread, at its rate, one sample per node
// per instant, labelled as simulated.
#include "rehab/acquisition/simulated_suit.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <QThread>
#include <gtest/gtest.h>
#include <set>

using rehab::acquisition::SampleBatch;
using rehab::acquisition::SimulatedSuit;
using rehab::acquisition::SimulatedSuitConfig;
using rehab::acquisition::SourceState;
using rehab::motion::Segment;

namespace {

SimulatedSuitConfig twoNodeArm(double timeScale) {
    SimulatedSuitConfig config;
    config.segments = {Segment::UpperArmR, Segment::ForearmR};
    config.sampleRateHz = 100.0;
    config.timeScale = timeScale;
    return config;
}

/// Collects batches until `sampleCount` samples have arrived or 10 s have passed.
SampleBatch collect(SimulatedSuit& suit, std::size_t sampleCount) {
    SampleBatch all;
    QThread* producerThread = nullptr;
    QObject::connect(&suit, &SimulatedSuit::samplesReady, &suit, [&](const SampleBatch& batch) {
        all.insert(all.end(), batch.begin(), batch.end());
        producerThread = QThread::currentThread();
    });
    suit.start();
    const bool arrived = QTest::qWaitFor([&] { return all.size() >= sampleCount; }, 10000);
    suit.stop();
    EXPECT_TRUE(arrived) << "only " << all.size() << " samples arrived";
    // The receiving lambda runs on the suit object's (this) thread: batches cross threads queued.
    EXPECT_EQ(producerThread, QThread::currentThread());
    return all;
}

} // namespace

TEST(SimulatedSuit, DescribesItselfAsSimulated) {
    SimulatedSuit suit(twoNodeArm(1.0));
    EXPECT_TRUE(suit.isSimulated());
    EXPECT_TRUE(suit.description().contains(QStringLiteral("simulated"), Qt::CaseInsensitive));
    const auto nodes = suit.nodes();
    ASSERT_EQ(nodes.size(), 2u);
    EXPECT_EQ(nodes[0].nodeId, 1);
    EXPECT_EQ(nodes[1].segment, Segment::ForearmR);
    EXPECT_TRUE(nodes[1].label.contains(QStringLiteral("forearm_r")));
}

TEST(SimulatedSuit, FullBodyHasFifteenNodesWithoutTheNeck) {
    const auto config = SimulatedSuitConfig::fullBody();
    EXPECT_EQ(config.segments.size(), 15u);
    EXPECT_EQ(std::count(config.segments.begin(), config.segments.end(), Segment::Neck), 0);
}

TEST(SimulatedSuit, StreamsEveryNodeAtEveryInstantInTimeOrder) {
    SimulatedSuit suit(twoNodeArm(20.0)); // 20x real time keeps the test short
    const SampleBatch samples = collect(suit, 400);
    ASSERT_GE(samples.size(), 400u);
    EXPECT_EQ(suit.state(), SourceState::Stopped);
    for (std::size_t i = 0; i + 1 < samples.size(); i += 2) {
        EXPECT_EQ(samples[i].nodeId, 1);
        EXPECT_EQ(samples[i + 1].nodeId, 2);
        EXPECT_DOUBLE_EQ(samples[i].sample.timeS, samples[i + 1].sample.timeS);
        // Exactly 1/rate apart: sample times are computed as index / rate, not from the wall clock.
        EXPECT_NEAR(samples[i].sample.timeS, static_cast<double>(i / 2) * 0.01, 1e-12);
    }
    // A resting-or-moving arm still feels gravity: the accelerometer norm stays near 9.81 m/s^2
    // (within 5 m/s^2: the exercise's linear accelerations and sensor noise are well below that).
    for (const auto& s : samples) {
        EXPECT_NEAR(s.sample.accMPerS2.norm(), 9.81, 5.0);
        EXPECT_NEAR(s.sample.magMicroT.norm(), std::hypot(21.0, 42.0), 2.0);
    }
}

TEST(SimulatedSuit, RunsAtTheRealRate) {
    SimulatedSuit suit(twoNodeArm(1.0));
    QElapsedTimer clock;
    clock.start();
    const SampleBatch samples = collect(suit, 2 * 50); // half a second of two nodes at 100 Hz
    const double wallS = static_cast<double>(clock.elapsed()) / 1000.0;
    const double simulatedS = samples.back().sample.timeS;
    // The simulated clock cannot run ahead of the wall clock (samples are emitted when due); a busy
    // machine may deliver late, so only the lower bound is strict.
    EXPECT_LE(simulatedS, wallS + 0.02);
}

TEST(SimulatedSuit, RefusesAnEmptySuitWithAMessage) {
    SimulatedSuitConfig config;
    SimulatedSuit suit(config);
    QSignalSpy errors(&suit, &SimulatedSuit::errorOccurred);
    suit.start();
    ASSERT_EQ(errors.count(), 1);
    EXPECT_FALSE(errors.front().front().toString().isEmpty());
    EXPECT_EQ(suit.state(), SourceState::Failed);
}
