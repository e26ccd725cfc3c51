// The pipeline end to end on simulated sensor data with a known truth: fusion per node, pose
// assembly, forward kinematics, hinge angles and the recording's range summary.
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/units.h"
#include "rehab/session/pipeline.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace rehab;
using motion::AngleChannel;
using motion::Segment;

namespace {

struct Fixture {
    std::vector<acquisition::NodeDescriptor> nodes;
    motion::MotionSimulator simulator;
    motion::SensorNoise noise;
};

Fixture armAndLegSetup(motion::Exercise exercise) {
    motion::SimulatorParams params;
    params.exercise = exercise;
    params.headingRad = motion::degToRad(30.0);
    params.seed = 7;
    Fixture f{{}, motion::MotionSimulator(params), motion::SensorNoise::mpu9150(100.0)};
    f.noise.gyrBiasRadPerS = Eigen::Vector3d(0.2, -0.1, 0.15) * motion::kRadPerDeg;
    motion::NodeId id = 1;
    for (Segment s : {Segment::Pelvis, Segment::Thorax, Segment::UpperArmR, Segment::ForearmR,
                      Segment::ThighR, Segment::ShankR}) {
        f.nodes.push_back({id++, s, QString()});
    }
    return f;
}

acquisition::SampleBatch batchAt(Fixture& f, double timeS) {
    acquisition::SampleBatch batch;
    for (const auto& node : f.nodes) {
        batch.push_back({node.nodeId, f.simulator.noisyReading(node.segment, timeS, f.noise)});
    }
    return batch;
}

} // namespace

TEST(Pipeline, RecoversTheElbowAngleOfASimulatedExercise) {
    Fixture f = armAndLegSetup(motion::Exercise::ElbowFlexion);
    auto output = std::make_shared<session::PipelineOutput>(20000);
    session::Pipeline pipeline(output);
    ASSERT_TRUE(pipeline.configure(f.nodes, 100.0, 1.75));

    double sumSquaredErrorDeg = 0.0;
    int count = 0;
    for (int i = 0; i < 3000; ++i) { // 30 s at 100 Hz, fed in batches of 5 samples per node
        const double timeS = i * 0.01;
        pipeline.processBatch(batchAt(f, timeS));
        if (timeS < 3.0) {
            continue; // let the filters settle from their first-sample initialisation
        }
        const auto frame = output->latestFrame();
        ASSERT_TRUE(frame.has_value());
        const double truth = motion::hingeAngles(
            f.simulator.poseAt(timeS))[motion::index(AngleChannel::ElbowRFlexion)];
        const double errorDeg =
            motion::radToDeg(frame->anglesRad[motion::index(AngleChannel::ElbowRFlexion)] - truth);
        sumSquaredErrorDeg += errorDeg * errorDeg;
        ++count;
    }
    const double rmseDeg = std::sqrt(sumSquaredErrorDeg / count);
    // 3 deg: the walking skeleton's first filter on MPU-9150 noise with a 0.2 deg/s gyro bias; the
    // fusion issue tightens this to the paper's 1 deg.
    EXPECT_LT(rmseDeg, 3.0) << "elbow flexion RMSE " << rmseDeg << " deg";
    EXPECT_EQ(pipeline.droppedSampleCount(), 0u);
}

TEST(Pipeline, PublishesOneFrameAndOneAngleSamplePerInstant) {
    Fixture f = armAndLegSetup(motion::Exercise::KneeFlexion);
    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    ASSERT_TRUE(pipeline.configure(f.nodes, 100.0, 1.75));
    acquisition::SampleBatch batch;
    for (int i = 0; i < 10; ++i) {
        const auto instant = batchAt(f, i * 0.01);
        batch.insert(batch.end(), instant.begin(), instant.end());
    }
    pipeline.processBatch(batch);
    EXPECT_EQ(output->angleEndIndex(), 10u);
    ASSERT_TRUE(output->latestFrame().has_value());
    EXPECT_EQ(output->latestFrame()->sequence, 10u);
    EXPECT_DOUBLE_EQ(output->latestFrame()->timeS, 0.09);
}

TEST(Pipeline, StandsTheSubjectOnTheFloor) {
    Fixture f = armAndLegSetup(motion::Exercise::ElbowFlexion);
    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    ASSERT_TRUE(pipeline.configure(f.nodes, 100.0, 1.75));
    pipeline.processBatch(batchAt(f, 0.0));
    const auto frame = output->latestFrame();
    ASSERT_TRUE(frame.has_value());
    double lowest = 1e9;
    double highest = -1e9;
    for (std::size_t i = 0; i < motion::kSegmentCount; ++i) {
        lowest = std::min({lowest, frame->points.originM[i].z(), frame->points.distalEndM[i].z()});
        highest =
            std::max({highest, frame->points.originM[i].z(), frame->points.distalEndM[i].z()});
    }
    // Standing still at the start, the lowest point touches the floor. 1 cm: each filter starts
    // from one noisy accelerometer sample (0.04 m/s^2 noise, about 0.23 deg of tilt), which moves a
    // foot at the end of a 0.9 m leg by about 4 mm per standard deviation. The head top is near
    // body height (10 cm: the feet stand at ankle height, the head top at the anthropometric
    // table's ratio).
    EXPECT_NEAR(lowest, 0.0, 1e-2);
    EXPECT_NEAR(highest, 1.75, 0.1);
}

TEST(Pipeline, RecordingSummarisesTheRangeOfMotion) {
    Fixture f = armAndLegSetup(motion::Exercise::ElbowFlexion);
    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    ASSERT_TRUE(pipeline.configure(f.nodes, 100.0, 1.75));
    for (int i = 0; i < 300; ++i) {
        pipeline.processBatch(batchAt(f, i * 0.01));
    }
    pipeline.beginRecording();
    EXPECT_TRUE(pipeline.isRecording());
    double trueMax = -1e9;
    double trueMin = 1e9;
    for (int i = 300; i < 1300; ++i) {
        const double timeS = i * 0.01;
        pipeline.processBatch(batchAt(f, timeS));
        const double truth = motion::hingeAngles(
            f.simulator.poseAt(timeS))[motion::index(AngleChannel::ElbowRFlexion)];
        trueMax = std::max(trueMax, truth);
        trueMin = std::min(trueMin, truth);
    }
    const auto range = pipeline.endRecording();
    EXPECT_FALSE(pipeline.isRecording());
    const auto& elbow = range.summary(AngleChannel::ElbowRFlexion);
    EXPECT_EQ(elbow.sampleCount, 1000);
    // 4 deg: extremes are single samples, so they carry the filter's instantaneous error, which is
    // larger than its RMSE.
    EXPECT_NEAR(motion::radToDeg(elbow.maxRad), motion::radToDeg(trueMax), 4.0);
    EXPECT_NEAR(motion::radToDeg(elbow.minRad), motion::radToDeg(trueMin), 4.0);
}

TEST(Pipeline, DropsSamplesOfUnknownNodesAndSamplesGoingBackInTime) {
    Fixture f = armAndLegSetup(motion::Exercise::ElbowFlexion);
    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    ASSERT_TRUE(pipeline.configure(f.nodes, 100.0, 1.75));
    pipeline.processBatch(batchAt(f, 0.1));
    acquisition::SampleBatch bad;
    bad.push_back({99, f.simulator.exactReading(Segment::HandR, 0.2)});
    bad.push_back({1, f.simulator.exactReading(Segment::Pelvis, 0.05)});
    pipeline.processBatch(bad);
    EXPECT_EQ(pipeline.droppedSampleCount(), 2u);
}

TEST(Pipeline, RefusesAnImpossibleBody) {
    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    EXPECT_FALSE(pipeline.configure({}, 100.0, 0.1));
    EXPECT_FALSE(pipeline.configure({}, 0.0, 1.75));
}
