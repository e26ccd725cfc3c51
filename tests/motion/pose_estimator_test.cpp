// The one estimator: its offline mode without the start's smoothing is the causal mode frame for
// frame, it is deterministic, the causal update allocates nothing, and the backward smoothing of
// the start brings the first settle time closer to the simulator's truth.
#include "allocation_counter.h"
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/pose_estimator.h"
#include "rehab/motion/recording_angles.h"
#include "rehab/motion/units.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <gtest/gtest.h>
#include <vector>

namespace rehab::motion {
namespace {

SimulatedRecording elbowRecording(double exerciseS, std::uint64_t seed) {
    SimulatedRecordingParams params;
    params.simulator.exercise = Exercise::ElbowFlexion;
    params.simulator.seed = seed;
    params.segments = {Segment::Pelvis,   Segment::Thorax,    Segment::UpperArmR,
                       Segment::ForearmR, Segment::UpperArmL, Segment::ForearmL};
    params.exerciseDurationS = exerciseS;
    params.declareIdentityMounting = true;
    return simulateRecording(params);
}

EstimatorInput inputOf(const RawRecording& raw) {
    EstimatorInput input;
    input.sampleRateHz = raw.sampleRateHz;
    for (const RawNode& node : raw.nodes) {
        EstimatorNode entry;
        entry.nodeId = node.id;
        entry.segment = node.segment;
        input.nodes.push_back(entry);
    }
    input.samples = raw.samples;
    return input;
}

class Collect final : public FrameSink {
public:
    void onFrame(const EstimatedFrame& frame) override { frames.push_back(frame); }
    std::vector<EstimatedFrame> frames;
};

/// Same bits: NaN where the other has NaN, every other value exactly equal.
bool sameBits(const AngleValues& a, const AngleValues& b) {
    return std::memcmp(a.data(), b.data(), sizeof(AngleValues)) == 0;
}

TEST(PoseEstimator, OfflineWithoutSmoothingIsTheCausalEstimatorFrameForFrame) {
    const SimulatedRecording sim = elbowRecording(8.0, 3);
    const EstimatorInput input = inputOf(sim.raw);
    PoseEstimator causal;
    ASSERT_TRUE(causal.configure(input.nodes, input.sampleRateHz, input.subjectHeightM));
    Collect live;
    for (const NodeSample& s : input.samples) {
        causal.process(s, live);
    }
    OfflineParams params;
    params.smoothStart = false;
    params.hingeBothSides = false;
    auto offline = estimateRecording(input, params);
    ASSERT_TRUE(offline.has_value()) << offline.error().message;
    // Tolerance 0: the same calibration, filter and framing code on the same samples.
    ASSERT_EQ(offline->frames.size(), live.frames.size());
    for (std::size_t f = 0; f < live.frames.size(); ++f) {
        ASSERT_EQ(offline->frames[f].timeS, live.frames[f].timeS) << f;
        ASSERT_TRUE(sameBits(offline->frames[f].anglesRad, live.frames[f].anglesRad)) << f;
    }
    EXPECT_EQ(offline->measured, causal.measuredAngles());
}

TEST(PoseEstimator, TheOfflineModeIsReproducibleBitForBit) {
    const SimulatedRecording sim = elbowRecording(6.0, 4);
    const EstimatorInput input = inputOf(sim.raw);
    auto first = estimateRecording(input);
    auto second = estimateRecording(input);
    ASSERT_TRUE(first.has_value() && second.has_value());
    ASSERT_EQ(first->frames.size(), second->frames.size());
    for (std::size_t f = 0; f < first->frames.size(); ++f) {
        ASSERT_EQ(first->frames[f].timeS, second->frames[f].timeS);
        ASSERT_TRUE(sameBits(first->frames[f].anglesRad, second->frames[f].anglesRad)) << f;
    }
}

TEST(PoseEstimator, TheCausalUpdateDoesNotAllocate) {
    const SimulatedRecording sim = elbowRecording(4.0, 5);
    const EstimatorInput input = inputOf(sim.raw);
    PoseEstimator causal;
    ASSERT_TRUE(causal.configure(input.nodes, input.sampleRateHz, input.subjectHeightM));
    class Count final : public FrameSink {
    public:
        void onFrame(const EstimatedFrame&) override { ++frames; }
        std::size_t frames = 0;
    } sink;
    const test::AllocationCounter counter;
    for (const NodeSample& s : input.samples) {
        causal.process(s, sink);
    }
    EXPECT_EQ(counter.count(), 0);
    EXPECT_GT(sink.frames, 300U);
}

TEST(PoseEstimator, RefusesAnImpossibleSetup) {
    PoseEstimator causal;
    const std::vector<EstimatorNode> nodes(1);
    EXPECT_FALSE(causal.configure(nodes, 100.0, 4.0).has_value());
    EXPECT_FALSE(causal.configure(nodes, 0.0, 1.75).has_value());
    EXPECT_FALSE(estimateRecording(EstimatorInput{}).has_value());
}

TEST(PoseEstimator, SmoothingTheStartBackwardsBringsItCloserToTheTruth) {
    // A recording started while the patient moves, with no stored calibration (the gyroscope
    // bias unknown at first): what a stored session's first samples are when recording began in
    // the middle of an exercise. The live filter was warm then; processed again from the first
    // stored sample, the forward pass starts cold. Over several simulated subjects, the elbow
    // angles of the first settle time against the simulator's truth, with and without the
    // backward pass.
    double forwardSq = 0.0;
    double smoothedSq = 0.0;
    std::size_t n = 0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const SimulatedRecording sim = elbowRecording(8.0, seed);
        EstimatorInput input = inputOf(sim.raw);
        const double startS = sim.exerciseStartS + 1.0;
        std::erase_if(input.samples, [&](const NodeSample& s) { return s.sample.timeS < startS; });
        OfflineParams params;
        params.smoothStart = false;
        auto forward = estimateRecording(input, params);
        params.smoothStart = true;
        auto smoothed = estimateRecording(input, params);
        ASSERT_TRUE(forward.has_value()) << forward.error().message;
        ASSERT_TRUE(smoothed.has_value()) << smoothed.error().message;
        ASSERT_EQ(forward->frames.size(), smoothed->frames.size());
        std::size_t truth = 0;
        for (std::size_t f = 0; f < forward->frames.size(); ++f) {
            const double t = forward->frames[f].timeS;
            if (t >= startS + kFilterSettleS) {
                break;
            }
            while (truth + 1 < sim.truthTimesS.size() && sim.truthTimesS[truth + 1] <= t) {
                ++truth;
            }
            for (AngleChannel c : {AngleChannel::ElbowRFlexion, AngleChannel::ElbowLFlexion}) {
                const double a = forward->frames[f].anglesRad[index(c)];
                const double b = smoothed->frames[f].anglesRad[index(c)];
                const double want = sim.truthRad[truth][index(c)];
                if (std::isfinite(a) && std::isfinite(b)) {
                    forwardSq += (a - want) * (a - want);
                    smoothedSq += (b - want) * (b - want);
                    ++n;
                }
            }
        }
    }
    ASSERT_GT(n, 1000U);
    const double forwardRmsDeg = radToDeg(std::sqrt(forwardSq / static_cast<double>(n)));
    const double smoothedRmsDeg = radToDeg(std::sqrt(smoothedSq / static_cast<double>(n)));
    std::printf("[ start    ] first %.1f s, %zu values: RMSE forward %.3f deg, smoothed %.3f deg\n",
                kFilterSettleS, n, forwardRmsDeg, smoothedRmsDeg);
    EXPECT_LE(smoothedRmsDeg, forwardRmsDeg);
}

} // namespace
} // namespace rehab::motion
