// The pipeline end to end on simulated sensor data with a known truth: fusion per node, pose
// assembly, forward kinematics, hinge angles and the recording's range summary.
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/units.h"
#include "rehab/session/pipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <optional>
#include <string>
#include <vector>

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
    // 1.5 deg: the default filter after the node calibrator measures 0.72 deg here (MPU-9150
    // noise, 0.2 deg/s gyro bias); the paper reports about 1 deg, and 1.5 leaves twice the
    // measured error for other seeds and compilers. (The walking skeleton's filter needed 3 deg.)
    EXPECT_LT(rmseDeg, 1.5) << "elbow flexion RMSE " << rmseDeg << " deg";
    RecordProperty("elbow_rmse_deg", std::to_string(rmseDeg));
    std::printf("elbow flexion RMSE %.3f deg\n", rmseDeg);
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
    // 2 deg: extremes are single samples, so they carry the filter's instantaneous error, which is
    // larger than its RMSE (measured 0.22 deg here; it was 4 deg with the walking skeleton's
    // filter).
    EXPECT_NEAR(motion::radToDeg(elbow.maxRad), motion::radToDeg(trueMax), 2.0);
    EXPECT_NEAR(motion::radToDeg(elbow.minRad), motion::radToDeg(trueMin), 2.0);
    std::printf("elbow range error: max %.3f deg, min %.3f deg\n",
                motion::radToDeg(elbow.maxRad - trueMax), motion::radToDeg(elbow.minRad - trueMin));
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

namespace {

/// A node turning about the vertical at `rateRadPerS` from the identity: the true orientation at
/// `timeS` and the ideal (noise-free) reading of a node whose gyroscope adds `gyrBiasRadPerS`.
struct TurningNode {
    double rateRadPerS = 0.0;
    Eigen::Vector3d gyrBiasRadPerS = Eigen::Vector3d::Zero();
    /// No rotation before this time (the node rests), turning after it.
    double startS = 0.0;

    Eigen::Quaterniond truth(double timeS) const {
        const double angle = rateRadPerS * std::max(0.0, timeS - startS);
        return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
    }
    motion::ImuSample reading(double timeS) const {
        motion::ImuSample s;
        s.timeS = timeS;
        const Eigen::Quaterniond qSensorFromWorld = truth(timeS).conjugate();
        s.accMPerS2 = qSensorFromWorld * Eigen::Vector3d(0.0, 0.0, 9.81);
        // About 49 uT with a 60 deg dip, pointing north.
        s.magMicroT = qSensorFromWorld * Eigen::Vector3d(0.0, 24.5, -42.4);
        s.gyrRadPerS =
            Eigen::Vector3d(0.0, 0.0, timeS >= startS ? rateRadPerS : 0.0) + gyrBiasRadPerS;
        return s;
    }
};

/// Angle of the rotation between two orientations, degrees.
double angleBetweenDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    return motion::radToDeg(a.angularDistance(b));
}

/// Runs one turning node on the pelvis through a six-axis pipeline (the heading is then never
/// corrected, so any error in the integrated rate stays) and returns the final error, degrees,
/// of the rotation since the first frame against the truth's.
double sixAxisHeadingErrorDeg(const TurningNode& node, const session::PipelineSettings& settings,
                              double durationS, double gapFromS = -1.0, double gapToS = -1.0,
                              bool flagGap = true) {
    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    const std::vector<acquisition::NodeDescriptor> nodes{{1, Segment::Pelvis, QString()}};
    EXPECT_TRUE(pipeline.configure(nodes, 100.0, 1.75, settings));
    std::optional<Eigen::Quaterniond> first;
    bool gapPending = false;
    for (int i = 0; i <= static_cast<int>(durationS * 100.0); ++i) {
        const double timeS = i * 0.01;
        if (timeS > gapFromS && timeS < gapToS) {
            gapPending = true;
            continue;
        }
        motion::NodeSample sample{1, node.reading(timeS)};
        sample.afterGap = gapPending && flagGap;
        gapPending = false;
        pipeline.processBatch({sample});
        const auto frame = output->latestFrame();
        if (frame && !first) {
            first = frame->pose.qWorldFromSegment[motion::index(Segment::Pelvis)];
        }
    }
    const auto frame = output->latestFrame();
    EXPECT_TRUE(frame.has_value() && first.has_value());
    if (!frame || !first) {
        return 1e9;
    }
    const Eigen::Quaterniond estimated =
        frame->pose.qWorldFromSegment[motion::index(Segment::Pelvis)] * first->conjugate();
    const Eigen::Quaterniond truth = node.truth(frame->timeS) * node.truth(0.0).conjugate();
    return angleBetweenDeg(estimated, truth);
}

} // namespace

TEST(Pipeline, AppliesTheStoredGyroscopeBias) {
    // 1 deg/s of bias on the vertical axis of a node that never rests (so nothing can estimate it
    // live): over 20 s six-axis fusion drifts 20 deg without the stored calibration.
    TurningNode node;
    node.rateRadPerS = motion::degToRad(30.0);
    node.gyrBiasRadPerS = Eigen::Vector3d(0.0, 0.0, motion::degToRad(1.0));
    session::PipelineSettings settings;
    settings.useMagnetometer = false;
    const double uncalibratedDeg = sixAxisHeadingErrorDeg(node, settings, 20.0);

    motion::SensorCalibration calibration;
    calibration.nodeKey = "sim-1";
    calibration.gyro.estimated = true;
    calibration.gyro.biasRadPerS = node.gyrBiasRadPerS;
    settings.calibrations.push_back({1, calibration});
    const double calibratedDeg = sixAxisHeadingErrorDeg(node, settings, 20.0);

    // Without it the error is the bias times the time (20 deg, less whatever the filter's own
    // bias handling removes): more than 10 deg shows the bias was really there. With it, what is
    // left is the integration error of noise-free data: well under 1 deg.
    EXPECT_GT(uncalibratedDeg, 10.0);
    EXPECT_LT(calibratedDeg, 1.0);
    std::printf("heading error after 20 s: %.3f deg uncalibrated, %.3f deg calibrated\n",
                uncalibratedDeg, calibratedDeg);
}

TEST(Pipeline, SetNodeCalibrationAppliesFromTheNextSample) {
    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    const std::vector<acquisition::NodeDescriptor> nodes{{4, Segment::Pelvis, QString()}};
    ASSERT_TRUE(pipeline.configure(nodes, 100.0, 1.75));
    ASSERT_EQ(pipeline.calibrationSnapshot().size(), 1u);
    EXPECT_EQ(pipeline.calibrationSnapshot()[0].nodeKey, "node-4");
    motion::SensorCalibration calibration;
    calibration.nodeKey = "AA:BB:CC:DD:EE:FF";
    calibration.gyro.estimated = true;
    calibration.gyro.biasRadPerS = Eigen::Vector3d(0.01, 0.02, 0.03);
    EXPECT_TRUE(pipeline.setNodeCalibration(4, calibration));
    EXPECT_FALSE(pipeline.setNodeCalibration(5, calibration));
    const auto snapshot = pipeline.calibrationSnapshot();
    ASSERT_EQ(snapshot.size(), 1u);
    EXPECT_EQ(snapshot[0].nodeKey, "AA:BB:CC:DD:EE:FF");
    EXPECT_TRUE(snapshot[0].gyro.biasRadPerS.isApprox(calibration.gyro.biasRadPerS));
    motion::MagCalibration mag;
    mag.fitted = true;
    mag.hardIronMicroT = Eigen::Vector3d(5.0, -3.0, 1.0);
    EXPECT_TRUE(pipeline.setMagCalibration(4, mag));
    EXPECT_TRUE(pipeline.calibrationSnapshot()[0].mag.fitted);
}

TEST(Pipeline, UsesTheConfiguredFilter) {
    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    const std::vector<acquisition::NodeDescriptor> nodes{{1, Segment::Pelvis, QString()}};
    session::PipelineSettings settings;
    ASSERT_TRUE(pipeline.configure(nodes, 100.0, 1.75, settings));
    ASSERT_NE(pipeline.filterOf(1), nullptr);
    EXPECT_EQ(pipeline.filterOf(1)->kind(), motion::FilterKind::Default);
    EXPECT_TRUE(pipeline.filterOf(1)->usesMagnetometer());
    settings.filterKind = motion::FilterKind::Paper;
    settings.useMagnetometer = false;
    ASSERT_TRUE(pipeline.configure(nodes, 100.0, 1.75, settings));
    EXPECT_EQ(pipeline.filterOf(1)->kind(), motion::FilterKind::Paper);
    EXPECT_FALSE(pipeline.filterOf(1)->usesMagnetometer());
    EXPECT_EQ(pipeline.filterOf(2), nullptr);
}

TEST(Pipeline, GroupsJitteredSamplesOfOneInstantIntoOneFrame) {
    // Nodes with their own clocks: each node's sample of an instant is off by up to +-2 ms (less
    // than half the 10 ms period), and each sample arrives in its own batch, as from Bluetooth.
    Fixture f = armAndLegSetup(motion::Exercise::ElbowFlexion);
    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    ASSERT_TRUE(pipeline.configure(f.nodes, 100.0, 1.75));
    constexpr int kInstants = 200;
    for (int i = 0; i < kInstants; ++i) {
        acquisition::SampleBatch instant;
        for (std::size_t n = 0; n < f.nodes.size(); ++n) {
            // A fixed pattern in [-2, +2] ms per node, different at every instant.
            const double offsetS =
                0.002 * std::sin(1.7 * static_cast<double>(i) + 2.3 * static_cast<double>(n));
            const double timeS = i * 0.01 + offsetS;
            instant.push_back(
                {f.nodes[n].nodeId, f.simulator.noisyReading(f.nodes[n].segment, timeS, f.noise)});
        }
        std::sort(instant.begin(), instant.end(),
                  [](const auto& a, const auto& b) { return a.sample.timeS < b.sample.timeS; });
        for (const auto& sample : instant) {
            pipeline.processBatch({sample});
        }
    }
    // One frame per instant, not one per sample (that would be 6 x 200).
    EXPECT_EQ(output->angleEndIndex(), static_cast<std::uint64_t>(kInstants));
    ASSERT_TRUE(output->latestFrame().has_value());
    EXPECT_EQ(output->latestFrame()->sequence, static_cast<std::uint64_t>(kInstants));
    // The frame's time is its latest sample's: within 2 ms of the last instant.
    EXPECT_NEAR(output->latestFrame()->timeS, (kInstants - 1) * 0.01, 0.002);
    EXPECT_EQ(pipeline.droppedSampleCount(), 0u);
}

TEST(Pipeline, ASilentNodeDoesNotHoldFramesBack) {
    // Node 6 never sends: the frames go on at the pace of the nodes that do, one per instant,
    // each published as soon as every streaming node has reached it.
    Fixture f = armAndLegSetup(motion::Exercise::ElbowFlexion);
    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    ASSERT_TRUE(pipeline.configure(f.nodes, 100.0, 1.75));
    for (int i = 0; i < 50; ++i) {
        acquisition::SampleBatch batch = batchAt(f, i * 0.01);
        batch.pop_back();
        pipeline.processBatch(batch);
    }
    EXPECT_EQ(output->angleEndIndex(), 50u);
}

TEST(Pipeline, AFrameWaitsForANodeWhoseSamplesArriveLate) {
    // One node's samples arrive 30 ms after the others' (radio delay): no frame may be published
    // before that node has reached its instant, so every frame takes all nodes at one time.
    Fixture f = armAndLegSetup(motion::Exercise::ElbowFlexion);
    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    ASSERT_TRUE(pipeline.configure(f.nodes, 100.0, 1.75));
    acquisition::SampleBatch late;
    for (int i = 0; i < 50; ++i) {
        acquisition::SampleBatch batch = batchAt(f, i * 0.01);
        late.push_back(batch.back());
        batch.pop_back();
        if (late.size() > 3) { // the late node's sample of three instants ago
            batch.push_back(late.front());
            late.erase(late.begin());
        }
        pipeline.processBatch(batch);
    }
    // Instants 0..46 are complete (the late node has reached 0.46 s); none beyond was published.
    EXPECT_EQ(output->angleEndIndex(), 47u);
    const auto frame = output->latestFrame();
    ASSERT_TRUE(frame.has_value());
    // Frame times are sample instants; 1e-9 s is far below a period and above rounding.
    EXPECT_NEAR(frame->timeS, 0.46, 1e-9);
}

TEST(Pipeline, DoesNotIntegrateAcrossAGap) {
    // A node rests, loses 2 s of samples, and starts turning at 90 deg/s right as it comes back.
    // Integrated over the whole gap, the first rate after it would invent a 180 deg turn.
    TurningNode node;
    node.rateRadPerS = motion::degToRad(90.0);
    node.startS = 3.0;
    session::PipelineSettings settings;
    settings.useMagnetometer = false;
    const double flaggedDeg = sixAxisHeadingErrorDeg(node, settings, 4.0, 1.0, 3.0, true);
    const double unflaggedDeg = sixAxisHeadingErrorDeg(node, settings, 4.0, 1.0, 3.0, false);
    // One nominal period of 90 deg/s is 0.9 deg of possible error (the rate of the first sample
    // after the gap is integrated over it); 2 deg leaves room for the filter's transient. The
    // unflagged run shows the test can fail: it is off by far more (180 deg, less wrap-around).
    EXPECT_LT(flaggedDeg, 2.0);
    EXPECT_GT(unflaggedDeg, 20.0);
    std::printf("heading error after the gap: %.3f deg flagged, %.3f deg unflagged\n", flaggedDeg,
                unflaggedDeg);
}

TEST(Pipeline, ANodeThatFallsSilentLeavesItsJointsUnmeasuredRatherThanStale) {
    // The right shank's node sends its last sample at 0.99 s, the others go on. The frames after
    // it must not show the knee with the shank's last orientation (the frames wait 0.25 s for a
    // silent node, then catch up without it): the knee is not measured from the first frame on
    // that is later than the shank's last sample by more than half a period.
    Fixture f = armAndLegSetup(motion::Exercise::KneeFlexion);
    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    ASSERT_TRUE(pipeline.configure(f.nodes, 100.0, 1.75));
    std::uint64_t cursor = output->angleEndIndex();
    std::vector<session::AngleFrame> angles;
    int measuredAfter = 0;
    int unmeasuredAfter = 0;
    int measuredBefore = 0;
    for (int i = 0; i < 200; ++i) {
        const double timeS = i * 0.01;
        acquisition::SampleBatch batch = batchAt(f, timeS);
        if (timeS > 0.995) {
            batch.pop_back(); // the shank's node, the last of the setup
        }
        pipeline.processBatch(batch);
        angles.clear();
        output->anglesSince(cursor, angles);
        for (const auto& a : angles) {
            if (a.timeS < 0.095) {
                continue; // the first frame comes with the first node's first sample alone
            }
            const bool measured =
                std::isfinite(a.anglesRad[motion::index(AngleChannel::KneeRFlexion)]);
            if (a.timeS <= 0.995) {
                measuredBefore += measured ? 1 : 0;
            } else {
                (measured ? measuredAfter : unmeasuredAfter) += 1;
            }
        }
    }
    EXPECT_EQ(measuredBefore, 90); // 0.10 to 0.99 s
    EXPECT_EQ(measuredAfter, 0);
    EXPECT_GT(unmeasuredAfter, 90); // the frames go on at the other nodes' pace
}

namespace {

/// The right arm and the trunk (pelvis, thorax, upper arm, forearm, hand) of a walking subject,
/// whose arms swing: the forearm's sensor then accelerates by up to about 1 g besides gravity.
Fixture walkingArmSetup() {
    motion::SimulatorParams params;
    params.exercise = motion::Exercise::Walking;
    params.headingRad = motion::degToRad(30.0);
    params.seed = 11;
    Fixture f{{}, motion::MotionSimulator(params), motion::SensorNoise::mpu9150(100.0)};
    motion::NodeId id = 1;
    for (Segment s : {Segment::Pelvis, Segment::Thorax, Segment::UpperArmR, Segment::ForearmR,
                      Segment::HandR}) {
        f.nodes.push_back({id++, s, QString()});
    }
    return f;
}

} // namespace

TEST(Pipeline, AfterADropoutInMotionTheJointsAreRightFromTheFirstFrameTheyCountAgain) {
    // The forearm's node loses its link for 1 s, five times, at different phases of the gait,
    // and each time comes back while the arm swings: its nine-axis filter starts again in motion,
    // and the elbow and the wrist count as measured again 2 s later. From that first frame on they
    // must be as good as a session's extremes need: within 4 deg of the truth, the allowance of
    // the soak's summary check for a single frame of a hinge joint (twice the 2 deg RMSE target,
    // docs/validation.md; every frame can become the session's minimum or maximum). The frames
    // of each dropout's first 0.25 s count too: they must not show the forearm's last
    // orientation. With the start the filter had before (a mean of each sample's heading) the
    // wrist was off by up to 16.6 deg here, and with the last orientation held the elbow by 41.
    Fixture f = walkingArmSetup();
    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    ASSERT_TRUE(pipeline.configure(f.nodes, 100.0, 1.75));
    const motion::NodeId forearm = 4;
    const std::vector<double> dropoutStartsS{20.0, 27.3, 34.6, 41.9, 49.2};
    const auto inDropout = [&](double timeS) {
        return std::any_of(dropoutStartsS.begin(), dropoutStartsS.end(),
                           [&](double s) { return timeS >= s && timeS < s + 1.0; });
    };
    std::uint64_t cursor = output->angleEndIndex();
    std::vector<session::AngleFrame> angles;
    bool gapPending = false;
    double worstElbowDeg = 0.0;
    double worstWristDeg = 0.0;
    int measuredAfterRestart = 0;
    int measuredTooEarly = 0;
    for (int i = 0; i < 5600; ++i) { // 56 s at 100 Hz
        const double timeS = i * 0.01;
        acquisition::SampleBatch batch;
        for (const auto& node : f.nodes) {
            motion::NodeSample s{node.nodeId,
                                 f.simulator.noisyReading(node.segment, timeS, f.noise)};
            if (node.nodeId == forearm) {
                if (inDropout(timeS)) {
                    gapPending = true;
                    continue;
                }
                s.afterGap = gapPending;
                gapPending = false;
            }
            batch.push_back(s);
        }
        pipeline.processBatch(batch);
        angles.clear();
        output->anglesSince(cursor, angles);
        for (const auto& a : angles) {
            // Time since the forearm came back from the latest dropout before this frame.
            double sinceRestartS = 1e9;
            for (double s : dropoutStartsS) {
                if (a.timeS >= s + 1.0) {
                    sinceRestartS = a.timeS - (s + 1.0);
                }
            }
            if (sinceRestartS > 7.0) {
                continue; // before the first dropout: the session's own start
            }
            const double elbow = a.anglesRad[motion::index(AngleChannel::ElbowRFlexion)];
            const double wrist = a.anglesRad[motion::index(AngleChannel::WristRFlexion)];
            if (!std::isfinite(elbow) || !std::isfinite(wrist)) {
                continue; // out, or settling
            }
            if (sinceRestartS < 1.99) {
                ++measuredTooEarly;
            }
            ++measuredAfterRestart;
            const auto truth = motion::hingeAngles(f.simulator.poseAt(a.timeS));
            worstElbowDeg = std::max(
                worstElbowDeg, std::abs(motion::radToDeg(
                                   elbow - truth[motion::index(AngleChannel::ElbowRFlexion)])));
            worstWristDeg = std::max(
                worstWristDeg, std::abs(motion::radToDeg(
                                   wrist - truth[motion::index(AngleChannel::WristRFlexion)])));
        }
    }
    // Five restarts, each followed by 4.3 s of measured frames (the last by 4.8 s).
    EXPECT_EQ(measuredTooEarly, 0);
    EXPECT_GT(measuredAfterRestart, 2000);
    EXPECT_LT(worstElbowDeg, 4.0);
    EXPECT_LT(worstWristDeg, 4.0);
    RecordProperty("worst_elbow_deg", std::to_string(worstElbowDeg));
    RecordProperty("worst_wrist_deg", std::to_string(worstWristDeg));
    std::printf("after restarts in motion: worst elbow %.2f deg, worst wrist %.2f deg\n",
                worstElbowDeg, worstWristDeg);
}

namespace {

/// Six-axis pipeline over simulated squats (hips to 90 deg, where a heading offset between pelvis
/// and thigh turns flexion into abduction) with random mountings (given to the pipeline as they
/// are, so that only the headings are tested): RMSE of knee, elbow and hip flexion after the
/// N-pose, with or without captureNeutralPose() at its end.
std::array<double, 3> sixAxisSquatRmseDeg(bool captureNeutral) {
    motion::SimulatorParams params;
    params.exercise = motion::Exercise::Squat;
    params.headingRad = motion::degToRad(30.0);
    params.seed = 12;
    params.qSegmentFromSensor = motion::randomMountings(99, motion::degToRad(60.0));
    params.calibration.enabled = true;
    Fixture f{{}, motion::MotionSimulator(params), motion::SensorNoise::mpu9150(100.0)};
    motion::NodeId id = 1;
    session::PipelineSettings settings;
    settings.useMagnetometer = false;
    for (Segment s : {Segment::Pelvis, Segment::Thorax, Segment::UpperArmR, Segment::ForearmR,
                      Segment::ThighR, Segment::ShankR}) {
        f.nodes.push_back({id, s, QString()});
        settings.mountings.push_back({id, params.qSegmentFromSensor[motion::index(s)]});
        ++id;
    }
    auto output = std::make_shared<session::PipelineOutput>(20000);
    session::Pipeline pipeline(output);
    EXPECT_TRUE(pipeline.configure(f.nodes, 100.0, 1.75, settings));
    const AngleChannel channels[] = {AngleChannel::KneeRFlexion, AngleChannel::ElbowRFlexion,
                                     AngleChannel::HipRFlexion};
    std::array<double, 3> sum{};
    int count = 0;
    const double startS = params.calibration.exerciseStartS();
    for (int i = 0; i < 6000; ++i) { // 60 s
        const double timeS = i * 0.01;
        pipeline.processBatch(batchAt(f, timeS));
        if (captureNeutral && std::abs(timeS - params.calibration.nposeEndS) < 0.005) {
            pipeline.captureNeutralPose();
        }
        if (timeS < startS + 5.0) {
            continue;
        }
        const auto frame = output->latestFrame();
        if (!frame) {
            continue;
        }
        const auto truth = motion::hingeAngles(f.simulator.poseAt(frame->timeS));
        for (std::size_t c = 0; c < 3; ++c) {
            const double e = motion::radToDeg(std::remainder(
                frame->anglesRad[motion::index(channels[c])] - truth[motion::index(channels[c])],
                2.0 * motion::kPi));
            sum[c] += e * e;
        }
        ++count;
    }
    for (double& s : sum) {
        s = std::sqrt(s / std::max(count, 1));
    }
    return sum;
}

} // namespace

TEST(Pipeline, SixAxisAlignsTheNodesAtTheNeutralPoseAndCorrectsHingeHeadings) {
    const std::array<double, 3> aligned = sixAxisSquatRmseDeg(true);
    const std::array<double, 3> unaligned = sixAxisSquatRmseDeg(false);
    std::printf("six-axis live squat RMSE: knee %.2f, elbow %.2f, hip %.2f deg (without the N-pose "
                "alignment: %.2f, %.2f, %.2f)\n",
                aligned[0], aligned[1], aligned[2], unaligned[0], unaligned[1], unaligned[2]);
    // The target for six-axis mode: hinges and hip flexion below 2 deg, with the causal
    // hinge heading correction running. (The simulator's six-axis filters here start from
    // headings that already agree, so the run without the alignment is close too, 0.88 deg at the
    // hip; the batch path's raw example, where they do not agree, shows the alignment's effect:
    // 41 deg -> 0.35 deg, RawExamples.*six_axis.)
    EXPECT_LT(aligned[0], 2.0);
    EXPECT_LT(aligned[1], 2.0);
    EXPECT_LT(aligned[2], 2.0);
}
