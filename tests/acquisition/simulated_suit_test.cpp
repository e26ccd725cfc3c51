// The simulated suit streams like a real suit: on its own thread, at its rate, one sample per node
// per instant, labelled as simulated.
#include "rehab/acquisition/simulated_suit.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <QThread>
#include <gtest/gtest.h>
#include <map>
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

TEST(FullBodyNodeSetup, NumbersTheFifteenSegmentsAsTheSimulatedSuitDoes) {
    const auto setup = rehab::acquisition::fullBodyNodeSetup();
    const auto config = SimulatedSuitConfig::fullBody();
    SimulatedSuit suit(config);
    const auto suitNodes = suit.nodes();
    ASSERT_EQ(setup.size(), 15u);
    ASSERT_EQ(suitNodes.size(), setup.size());
    for (std::size_t i = 0; i < setup.size(); ++i) {
        // Real nodes flashed with id N go where simulated node N is, so a recording made with
        // either is processed the same way.
        EXPECT_EQ(setup[i].nodeId, static_cast<rehab::motion::NodeId>(i + 1));
        EXPECT_EQ(setup[i].nodeId, suitNodes[i].nodeId);
        EXPECT_EQ(setup[i].segment, suitNodes[i].segment);
        EXPECT_NE(setup[i].segment, Segment::Neck);
        EXPECT_FALSE(setup[i].label.isEmpty());
    }
    EXPECT_EQ(setup.front().segment, Segment::Pelvis);
    EXPECT_EQ(setup.back().segment, Segment::FootR);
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
    EXPECT_FALSE(QString::fromStdString(qvariant_cast<rehab::Error>(errors.front().front()).message)
                     .isEmpty());
    EXPECT_EQ(suit.state(), SourceState::Failed);
}

// --- The suit's radio, driven directly (no thread, no timer) ----------------------------------

TEST(SimulatedSuitEngine,
     AnImpairedRadioStillGivesEveryNodeAForwardTimelineAndTheDroppedNodeReturns) {
    SimulatedSuitConfig config;
    config.segments = {Segment::UpperArmR, Segment::ForearmR, Segment::Pelvis};
    config.radio.latencyS = 0.004;
    config.radio.jitterS = 0.020;
    config.radio.lossFraction = 0.10;
    config.radio.duplicateFraction = 0.02;
    config.radio.clockOffsetMaxS = 5.0;
    config.radio.clockDriftMaxPpm = 50.0;
    config.radio.attMtu = 23; // every frame in two fragments: a lost fragment loses the sample
    config.radio.dropouts = {{2, 10.0, 20.0, 5.0}}; // the pelvis node: 5 s off at 10 s and 30 s
    rehab::acquisition::SimulatedSuitEngine engine(config);

    std::map<rehab::motion::NodeId, double> lastS;
    std::map<rehab::motion::NodeId, std::size_t> count;
    std::size_t interpolated = 0;
    std::size_t afterGap = 0;
    bool sawLost = false;
    SampleBatch batch;
    for (int tick = 1; tick <= 4000; ++tick) { // 40 s in 10 ms ticks
        batch.clear();
        engine.advanceTo(tick * 0.01, batch);
        for (const auto& s : batch) {
            const auto last = lastS.find(s.nodeId);
            if (last != lastS.end()) {
                ASSERT_GT(s.sample.timeS, last->second) << "node " << s.nodeId;
            }
            lastS[s.nodeId] = s.sample.timeS;
            ++count[s.nodeId];
            interpolated += s.interpolated ? 1 : 0;
            afterGap += s.afterGap ? 1 : 0;
        }
        if (tick == 1300) { // 13 s: the pelvis node is in its first dropout
            const auto status = engine.status();
            sawLost = status[2].state == rehab::acquisition::NodeLinkState::Lost;
            EXPECT_EQ(status[0].state, rehab::acquisition::NodeLinkState::Streaming);
        }
    }
    EXPECT_TRUE(sawLost);
    const auto status = engine.status();
    ASSERT_EQ(status.size(), 3u);
    EXPECT_EQ(status[2].state, rehab::acquisition::NodeLinkState::Streaming); // back by itself
    EXPECT_EQ(status[2].reconnects, 2);
    // With 10 % of fragments lost and two fragments a sample, about 19 % of the samples are lost
    // (1 - 0.9^2); 4000 samples a node give a binomial sd of 0.6 %, so +-3 % is safe.
    EXPECT_NEAR(status[0].lossFraction, 0.19, 0.03);
    EXPECT_GT(status[0].dropped, 0u); // duplicates and lost fragments are counted
    EXPECT_GT(interpolated, 0u);
    EXPECT_GE(afterGap, 2u); // each dropout ends with a marked gap
    // Every node delivers close to one sample per period (measured or filled), apart from the
    // pelvis's 10 s of dropouts and the longer gaps of the lossy radio.
    EXPECT_GT(count[1], 3500u);
    EXPECT_LT(count[3], count[1] - 800u);
}

TEST(SimulatedSuitEngine, AnIdealRadioGivesTheSimulatorsReadingsToTheQuantisation) {
    SimulatedSuitConfig config;
    config.segments = {Segment::ForearmL};
    config.noise = false;
    rehab::acquisition::SimulatedSuitEngine engine(config);
    rehab::motion::MotionSimulator simulator(config.simulator);
    SampleBatch batch;
    engine.advanceTo(2.0, batch);
    ASSERT_EQ(batch.size(), 201u);
    const auto info = rehab::acquisition::protocol::DeviceInfo::mpu9150(1, 100);
    for (const auto& s : batch) {
        const auto exact = simulator.exactReading(Segment::ForearmL, s.sample.timeS);
        // Half a count of each sensor's resolution (plus float rounding of the scale).
        EXPECT_LE((s.sample.gyrRadPerS - exact.gyrRadPerS).cwiseAbs().maxCoeff(),
                  0.5001 * info.gyrRadPerSPerCount);
        EXPECT_LE((s.sample.accMPerS2 - exact.accMPerS2).cwiseAbs().maxCoeff(),
                  0.5001 * info.accMPerS2PerCount);
        EXPECT_LE((s.sample.magMicroT - exact.magMicroT).cwiseAbs().maxCoeff(),
                  0.5001 * info.magMicroTPerCount);
        EXPECT_FALSE(s.interpolated);
    }
}

TEST(SimulatedSuitEngine, APatientWithHalfTheReachTurnsTheForearmAtHalfTheSpeed) {
    // The elbow flexion exercise turns only the forearm, about one axis; at half the amplitude
    // and the same timing its angular velocity is half at every instant. Compared over one whole
    // repetition cycle (8 s); 1 % covers the gyroscope's quantisation at these rates.
    SimulatedSuitConfig config;
    config.segments = {Segment::ForearmR};
    config.noise = false;
    config.simulator.exercise = rehab::motion::Exercise::ElbowFlexion;
    const auto peakGyro = [](rehab::acquisition::SimulatedSuitEngine& engine) {
        SampleBatch batch;
        engine.advanceTo(8.0, batch);
        double peak = 0.0;
        for (const auto& s : batch) {
            peak = std::max(peak, s.sample.gyrRadPerS.norm());
        }
        return peak;
    };
    // Both restarted by setReach(), so both ramp into the exercise the same way.
    rehab::acquisition::SimulatedSuitEngine full(config);
    full.setReach(1.0);
    rehab::acquisition::SimulatedSuitEngine half(config);
    half.setReach(0.5);
    const double fullPeak = peakGyro(full);
    ASSERT_GT(fullPeak, 1.0); // rad/s: the exercise moves
    EXPECT_NEAR(peakGyro(half) / fullPeak, 0.5, 0.01);
    // Out of range: clamped, not refused.
    rehab::acquisition::SimulatedSuitEngine none(config);
    none.setReach(0.0);
    EXPECT_NEAR(peakGyro(none) / fullPeak, 0.05, 0.01);
}

TEST(SimulatedSuit, PublishesNodeStatusForTheUi) {
    SimulatedSuit suit(twoNodeArm(20.0));
    QSignalSpy statusChanged(&suit, &SimulatedSuit::nodeStatusChanged);
    suit.start();
    ASSERT_TRUE(statusChanged.wait(5000));
    // The first status may come before the first packet; wait for the streaming one.
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            const auto s = suit.nodeStatus();
            return s.size() == 2 && s[0].state == rehab::acquisition::NodeLinkState::Streaming;
        },
        5000));
    suit.stop();
    EXPECT_TRUE(suit.nodeStatus()[1].label.contains(QStringLiteral("forearm_r")));
}

TEST(SimulatedSuitEngine, TwoSinksForwardTheirSubNodesInSinkFrames) {
    SimulatedSuitConfig config;
    config.segments = {Segment::UpperArmR, Segment::ForearmR, Segment::HandR,
                       Segment::UpperArmL, Segment::ForearmL, Segment::HandL};
    config.radio.sinkCount = 2; // the paper's network: two sinks
    config.radio.attMtu = 23;   // a sink frame of three sub-nodes takes five notifications
    config.radio.lossFraction = 0.01;
    config.radio.jitterS = 0.005;
    config.radio.dropouts = {{3, 2.0, 100.0, 1.0}}; // node 4 out of its sink's range, 2-3 s
    rehab::acquisition::SimulatedSuitEngine engine(config);
    std::map<rehab::motion::NodeId, std::size_t> count;
    std::map<rehab::motion::NodeId, double> lastS;
    SampleBatch batch;
    for (int tick = 1; tick <= 500; ++tick) { // 5 s
        batch.clear();
        engine.advanceTo(tick * 0.01, batch);
        for (const auto& s : batch) {
            const auto last = lastS.find(s.nodeId);
            if (last != lastS.end()) {
                ASSERT_GT(s.sample.timeS, last->second);
            }
            lastS[s.nodeId] = s.sample.timeS;
            ++count[s.nodeId];
        }
    }
    ASSERT_EQ(count.size(), 6u);
    // Five notifications a frame at 1 % loss each: about 5 % of the frames are lost, most of them
    // filled as short gaps; every node delivers well over 90 % of its 500 samples but node 4,
    // which was away for 1 s (100 samples).
    for (const auto& [id, n] : count) {
        if (id == 4) {
            EXPECT_LT(n, 420u);
            EXPECT_GT(n, 330u);
        } else {
            EXPECT_GT(n, 450u) << "node " << id;
        }
    }
    const auto status = engine.status();
    EXPECT_EQ(status[3].reconnects, 1);
    EXPECT_EQ(status[3].state, rehab::acquisition::NodeLinkState::Streaming);
    EXPECT_EQ(
        engine.codecDrops()[rehab::acquisition::protocol::DropReason::MixedNodesInSensorFrame], 0u);
}

TEST(SimulatedSuitEngine, AfterTheRepetitionTheNextActivityStartsWhereTheExerciseRests) {
    using rehab::acquisition::SimulatedActivity;
    using rehab::acquisition::SimulatedActivityKind;
    SimulatedSuitConfig config;
    config.segments = {Segment::ForearmR};
    config.noise = false;
    config.simulator.exercise = rehab::motion::Exercise::ElbowFlexion;
    rehab::acquisition::SimulatedSuitEngine engine(config);
    SampleBatch batch;
    engine.advanceTo(5.3, batch);
    SimulatedActivity still = SimulatedActivity::doing(SimulatedActivityKind::StaticPose);
    still.afterRepetition = true;
    // The elbow flexes and extends with a 4 s period from 0 (motion_simulator.h): at rest again
    // at 8 s, where the patient stops.
    EXPECT_NEAR(engine.setActivity(still), 8.0, 1e-9);
    EXPECT_EQ(engine.activity().kind, SimulatedActivityKind::Exercise); // not yet
    batch.clear();
    engine.advanceTo(12.0, batch);
    double movingBefore = 0.0;
    double aroundHandOver = 0.0;
    double movingAfter = 0.0;
    for (const auto& s : batch) {
        const double t = s.sample.timeS;
        if (t >= 7.5 && t < 7.95)
            continue;
        double& peak = t < 7.5 ? movingBefore : t <= 8.1 ? aroundHandOver : movingAfter;
        peak = std::max(peak, s.sample.gyrRadPerS.norm());
    }
    EXPECT_EQ(engine.activity().kind, SimulatedActivityKind::StaticPose);
    // rad/s: the forearm turns at up to 120 deg * pi / 4 s = 1.6 rad/s before; it slows to rest
    // (the raised cosine's derivative goes to 0 at the period's end: 0.13 rad/s at 7.95 s) instead
    // of jumping; afterwards it is still, to the gyroscope's quantisation (about 0.001 rad/s).
    EXPECT_GT(movingBefore, 1.0);
    EXPECT_LT(aroundHandOver, 0.2);
    EXPECT_LT(movingAfter, 0.005);
    // An activity in progress that is no exercise: the next one starts with the next sample.
    SimulatedActivity abduction =
        SimulatedActivity::exercising(rehab::motion::Exercise::ShoulderAbduction);
    abduction.afterRepetition = true;
    EXPECT_NEAR(engine.setActivity(abduction), 12.01, 1e-9);
}
