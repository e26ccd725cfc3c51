// Node setup presets, applying a setup to the live pipeline while it streams, and the live posture
// calibration on the simulated suit: with the sensors strapped on at random angles, the calibration
// brings the measured elbow angle to the truth; a few steps of walking calibrate the pelvis and the
// knees exactly as a recorded file's walk phase does.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/joint_angles.h"
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/posture_calibration.h"
#include "rehab/motion/units.h"
#include "rehab/session/live_posture_calibration.h"
#include "rehab/session/node_setup.h"
#include "rehab/session/session_controller.h"

#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <gtest/gtest.h>
#include <iostream>
#include <optional>

using namespace rehab;
using motion::Segment;

namespace {

std::vector<Segment> segmentsOf(const std::vector<session::NodeAssignment>& setup) {
    std::vector<Segment> out;
    for (const auto& a : setup) {
        out.push_back(a.segment);
    }
    return out;
}

/// Collects the source's samples on the test thread.
class SampleCollector : public QObject {
public:
    explicit SampleCollector(const acquisition::SensorSource& source) {
        connect(&source, &acquisition::SensorSource::samplesReady, this,
                [this](const acquisition::SampleBatch& batch) {
                    samples.insert(samples.end(), batch.begin(), batch.end());
                });
    }
    double latestTimeS() const { return samples.empty() ? -1.0 : samples.back().sample.timeS; }
    std::vector<motion::NodeSample> between(double t0S, double t1S) const {
        std::vector<motion::NodeSample> out;
        for (const auto& s : samples) {
            if (s.sample.timeS >= t0S && s.sample.timeS <= t1S) {
                out.push_back(s);
            }
        }
        return out;
    }
    std::vector<motion::NodeSample> samples;
};

/// Sets the simulated patient's activity and returns the suit time it starts at. The suit runs on
/// the session's acquisition thread: its signal is received here, queued, on the test's thread.
double startActivity(acquisition::SimulatedSuit& suit, const acquisition::SimulatedActivity& a) {
    QObject receiver;
    std::optional<double> startS;
    QObject::connect(&suit, &acquisition::SimulatedSuit::activityStarted, &receiver,
                     [&](double s) { startS = s; });
    suit.setActivity(a);
    EXPECT_TRUE(QTest::qWaitFor([&] { return startS.has_value(); }, 5000));
    return startS.value_or(0.0);
}

bool waitForTime(const SampleCollector& collector, double timeS) {
    return QTest::qWaitFor([&] { return collector.latestTimeS() >= timeS; }, 30000);
}

} // namespace

TEST(NodeSetup, PresetsCoverTheirSegments) {
    ASSERT_EQ(session::nodeSetupPresets().size(), 4U);
    EXPECT_EQ(session::nodeSetupPresetInfo(session::NodeSetupPreset::FullBody).segments.size(),
              15U);
    const auto arm = session::nodeSetupPresetInfo(session::NodeSetupPreset::RightArm).segments;
    EXPECT_EQ(std::vector<Segment>(arm.begin(), arm.end()),
              (std::vector<Segment>{Segment::Thorax, Segment::UpperArmR, Segment::ForearmR,
                                    Segment::HandR}));
    const auto leg = session::nodeSetupPresetInfo(session::NodeSetupPreset::LeftLeg).segments;
    EXPECT_EQ(
        std::vector<Segment>(leg.begin(), leg.end()),
        (std::vector<Segment>{Segment::Pelvis, Segment::ThighL, Segment::ShankL, Segment::FootL}));
    EXPECT_EQ(session::nodeSetupPresetInfo(session::NodeSetupPreset::BothLegs).segments.size(), 7U);
    for (const auto& info : session::nodeSetupPresets()) {
        EXPECT_EQ(session::nodeSetupPresetFromKey(info.key), info.preset);
    }
    EXPECT_FALSE(session::nodeSetupPresetFromKey("left_ear"));
}

TEST(NodeSetup, PresetKeepsNodesOnTheirSegmentsAndFillsTheRestInIdOrder) {
    // A full suit: the right-arm preset picks the nodes already on the arm.
    const auto suitNodes = acquisition::fullBodyNodeSetup();
    const auto arm = session::applyPreset(session::NodeSetupPreset::RightArm, suitNodes);
    ASSERT_EQ(arm.size(), 4U);
    for (const auto& a : arm) {
        const auto it = std::find_if(suitNodes.begin(), suitNodes.end(),
                                     [&](const auto& n) { return n.nodeId == a.nodeId; });
        ASSERT_NE(it, suitNodes.end());
        EXPECT_EQ(it->segment, a.segment);
    }
    // Three unassigned WitMotion sensors (ids 101-103): the left leg's first three segments.
    std::vector<acquisition::NodeDescriptor> wit(3);
    for (std::size_t i = 0; i < wit.size(); ++i) {
        wit[i].nodeId = static_cast<motion::NodeId>(103 - i);
        wit[i].assigned = false;
    }
    const auto leg = session::applyPreset(session::NodeSetupPreset::LeftLeg, wit);
    ASSERT_EQ(leg.size(), 3U);
    EXPECT_EQ(leg[0], (session::NodeAssignment{101, Segment::Pelvis}));
    EXPECT_EQ(leg[1], (session::NodeAssignment{102, Segment::ThighL}));
    EXPECT_EQ(leg[2], (session::NodeAssignment{103, Segment::ShankL}));
    // Which angles that measures: the hip (pelvis-thigh) and knee (thigh-shank), not the ankle.
    const auto tracked = session::trackedSegments(leg);
    EXPECT_TRUE(session::isAngleMeasured(motion::AngleChannel::HipLFlexion, tracked));
    EXPECT_TRUE(session::isAngleMeasured(motion::AngleChannel::KneeLFlexion, tracked));
    EXPECT_FALSE(session::isAngleMeasured(motion::AngleChannel::AnkleLDorsiflexion, tracked));
    EXPECT_FALSE(session::isAngleMeasured(motion::AngleChannel::ElbowRFlexion, tracked));
    // Hands have no functional movement; the order is trunk, then left, then right.
    EXPECT_EQ(segmentsOf(arm).size(), 4U);
    EXPECT_EQ(session::functionalCalibrationSegments(arm),
              (std::vector<Segment>{Segment::Thorax, Segment::UpperArmR, Segment::ForearmR}));
}

TEST(NodeSetup, ApplyingASetupReconfiguresThePipelineWhileItStreams) {
    auto config = acquisition::SimulatedSuitConfig::fullBody();
    config.simulator.exercise = motion::Exercise::ElbowFlexion;
    config.timeScale = 10.0;
    session::SessionController controller(std::make_unique<acquisition::SimulatedSuit>(config),
                                          1.75);
    controller.start();
    const auto output = controller.output();
    ASSERT_TRUE(QTest::qWaitFor([&] { return output->angleEndIndex() > 50; }, 10000));
    QSignalSpy changed(&controller, &session::SessionController::nodeSetupChanged);
    const auto arm =
        session::applyPreset(session::NodeSetupPreset::RightArm, controller.configuredNodes());
    ASSERT_TRUE(controller.applyNodeSetup(arm));
    EXPECT_EQ(changed.count(), 1);
    EXPECT_TRUE(controller.isStreaming()); // acquisition never stopped
    EXPECT_EQ(controller.nodeSetup(), arm);
    const auto nodes = controller.configuredNodes();
    EXPECT_EQ(std::count_if(nodes.begin(), nodes.end(), [](const auto& n) { return n.assigned; }),
              4);
    EXPECT_EQ(controller.sessionNodes().size(), 4U);
    // The pipeline restarted (its output was cleared) and fuses the arm only: the elbow is
    // measured, the knee is not.
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            const auto frame = output->latestFrame();
            return frame && output->angleEndIndex() > 50;
        },
        10000));
    const auto frame = output->latestFrame();
    ASSERT_TRUE(frame);
    EXPECT_TRUE(
        std::isfinite(frame->anglesRad[motion::index(motion::AngleChannel::ElbowRFlexion)]));
    EXPECT_TRUE(std::isnan(frame->anglesRad[motion::index(motion::AngleChannel::KneeLFlexion)]));
    const auto measured = controller.measuredAngles();
    EXPECT_TRUE(measured[motion::index(motion::AngleChannel::ShoulderRFlexion)]);
    EXPECT_FALSE(measured[motion::index(motion::AngleChannel::ShoulderLFlexion)]);
    // Refused while recording, the setup in use kept.
    controller.startRecording();
    EXPECT_FALSE(controller.applyNodeSetup({}));
    EXPECT_EQ(controller.nodeSetup(), arm);
    controller.stopRecording();
}

TEST(LivePostureCalibration, StaticPoseRefusesASubjectWhoMoves) {
    auto config = acquisition::SimulatedSuitConfig::fullBody();
    config.segments = {Segment::Pelvis, Segment::Thorax, Segment::UpperArmR, Segment::ForearmR};
    config.simulator.exercise = motion::Exercise::ElbowFlexion;
    config.timeScale = 10.0;
    auto suitOwned = std::make_unique<acquisition::SimulatedSuit>(config);
    auto& suit = *suitOwned;
    session::SessionController controller(std::move(suitOwned), 1.75);
    SampleCollector collector(controller.source());
    controller.start();
    // The exercise runs instead of the static pose: the elbows flex.
    const double startS = startActivity(suit, acquisition::SimulatedActivity::exercising());
    ASSERT_TRUE(waitForTime(collector, startS + 4.0));
    session::LivePostureCalibration calibration(controller.nodeSetup(), config.sampleRateHz);
    const auto quality = calibration.addStaticPose(collector.between(startS + 1.0, startS + 4.0));
    EXPECT_FALSE(quality.passed);
    EXPECT_NE(quality.message.find("moved"), std::string::npos) << quality.message;
    EXPECT_FALSE(calibration.hasStaticPose());
    EXPECT_FALSE(calibration.compute());
}

// The live calibration of a suit strapped on at random angles up to 60 deg: static pose, then one
// functional movement per segment as the simulated patient performs them, the mountings applied to
// the running pipeline, then elbow flexion 0-120 deg. Tolerance: the body-model issue's accuracy
// target for hinge joints, < 2 deg RMSE (docs/validation.md, "Targets"); the batch path reaches
// 0.44 deg on the same kind of recording, the live path differs only in the filter having run
// through the calibration movements. Without the calibration the same run is off by tens of
// degrees, which the test checks too, so it proves the calibration is applied.
TEST(LivePostureCalibration, BringsTheElbowAngleOfARandomlyMountedSuitUnderTheTarget) {
    auto config = acquisition::SimulatedSuitConfig::fullBody();
    config.segments = {Segment::Pelvis, Segment::Thorax, Segment::UpperArmR, Segment::ForearmR,
                       Segment::HandR};
    config.randomiseMounting(motion::degToRad(60.0), 5);
    config.timeScale = 5.0;
    auto suitOwned = std::make_unique<acquisition::SimulatedSuit>(config);
    auto& suit = *suitOwned;
    suit.setActivity(
        acquisition::SimulatedActivity::doing(acquisition::SimulatedActivityKind::StaticPose));
    session::SessionController controller(std::move(suitOwned), config.simulator.heightM);
    SampleCollector collector(controller.source());
    controller.start();
    session::LivePostureCalibration calibration(controller.nodeSetup(), config.sampleRateHz);

    // The subject has stood still since the start: the static pose from 1 s to 4 s.
    ASSERT_TRUE(waitForTime(collector, 4.0));
    const auto still = calibration.addStaticPose(collector.between(1.0, 4.0));
    ASSERT_TRUE(still.passed) << still.message;
    for (const Segment segment : calibration.functionalSegments()) {
        const double startS =
            startActivity(suit, acquisition::SimulatedActivity::functional(segment));
        const double endS = startS + acquisition::SimulatedActivity::kFunctionalLeadS +
                            acquisition::SimulatedActivity::kFunctionalPhaseS;
        ASSERT_TRUE(waitForTime(collector, endS));
        const auto moved = calibration.addFunctionalMovement(
            segment, collector.between(
                         startS + 0.5 * acquisition::SimulatedActivity::kFunctionalLeadS, endS));
        ASSERT_TRUE(moved.passed) << motion::segmentName(segment) << ": " << moved.message;
    }
    ASSERT_TRUE(calibration.isComplete());
    const auto result = calibration.compute();
    ASSERT_TRUE(result) << result.error().message;

    // Elbow flexion from the neutral pose the last movement ended in: first with the calibration,
    // then, without any break in the motion, with identity mountings again.
    controller.setNodeMountings(session::LivePostureCalibration::mountingsOf(*result));
    ASSERT_TRUE(controller.nodeMounting(4)); // the forearm's node
    const auto exercise =
        acquisition::SimulatedActivity::exercising(motion::Exercise::ElbowFlexion);
    const auto cursor = controller.output()->angleEndIndex();
    const double startS = startActivity(suit, exercise);
    const motion::MotionSimulator truth(
        acquisition::SimulatedSuitEngine::activityParams(config, exercise, startS));
    ASSERT_TRUE(waitForTime(collector, startS + 13.0));
    std::vector<session::NodeMountingEntry> identity;
    for (const auto& a : controller.nodeSetup()) {
        identity.push_back({a.nodeId, Eigen::Quaterniond::Identity()});
    }
    controller.setNodeMountings(identity);
    // Frames up to half a second (simulated) from now may still be in flight with the old
    // mountings.
    const double uncalibratedFromS = collector.latestTimeS() + 0.5;
    ASSERT_TRUE(waitForTime(collector, uncalibratedFromS + 8.5));
    std::vector<session::AngleFrame> angles;
    auto c = cursor;
    controller.output()->anglesSince(c, angles);
    const auto rmsDeg = [&](double fromS, double toS) {
        double sum = 0.0;
        int n = 0;
        for (const auto& a : angles) {
            if (a.timeS < fromS || a.timeS > toS) {
                continue;
            }
            const auto channel = motion::index(motion::AngleChannel::ElbowRFlexion);
            const double expected = motion::hingeAngles(truth.poseAt(a.timeS))[channel];
            sum += std::pow(motion::radToDeg(a.anglesRad[channel] - expected), 2);
            ++n;
        }
        EXPECT_GT(n, 500);
        return n > 0 ? std::sqrt(sum / n) : 1e9;
    };
    // The first second holds frames of the movement before; then three 4 s cycles (0-120 deg).
    const double calibratedDeg = rmsDeg(startS + 1.0, startS + 13.0);
    const double uncalibratedDeg = rmsDeg(uncalibratedFromS, uncalibratedFromS + 8.0);
    EXPECT_GT(uncalibratedDeg, 10.0);
    EXPECT_LT(calibratedDeg, 2.0);
    // The mountings go with the session's nodes.
    const auto nodes = controller.sessionNodes();
    ASSERT_EQ(nodes.size(), 5U);
    EXPECT_TRUE(nodes[3].qSegmentFromSensor.has_value());
    std::printf("elbow_r_flexion RMSE: %.2f deg uncalibrated, %.2f deg after the live posture "
                "calibration\n",
                uncalibratedDeg, calibratedDeg);
}

TEST(LivePostureCalibration, AWalkGivesTheCalibrationOfARecordedFilesWalkPhase) {
    // A simulated recording (legs strapped on at random angles, the pelvis node turned 100 deg
    // about the vertical): the N-pose, then a 2.5 m walk (CalibrationScript's walk), then the
    // exercise. The batch path calibrates it from its phases (calibratePosture, as
    // `rehabmotion-cli angles` does); the live calibration gets the same samples step by step, as
    // the wizard hands them over.
    motion::SimulatedRecordingParams params;
    params.segments = {Segment::Pelvis, Segment::ThighL, Segment::ShankL, Segment::ThighR,
                       Segment::ShankR};
    params.simulator.qSegmentFromSensor = motion::randomMountings(5, motion::degToRad(60.0));
    params.simulator.qSegmentFromSensor[motion::index(Segment::Pelvis)] =
        Eigen::Quaterniond(Eigen::AngleAxisd(motion::degToRad(100.0), Eigen::Vector3d::UnitY()));
    params.simulator.exercise = motion::Exercise::KneeFlexion;
    params.simulator.calibration.enabled = true;
    params.simulator.calibration.nposeStartS = 0.5;
    params.simulator.calibration.nposeEndS = 3.5;
    params.simulator.calibration.functionalStartS = 3.5;
    params.simulator.calibration.walkStartS = 4.5;
    params.simulator.calibration.walkDistanceM = 2.5;
    params.exerciseDurationS = 2.0;
    const motion::SimulatedRecording recording = motion::simulateRecording(params);
    const auto& phases = recording.raw.phases;
    ASSERT_EQ(phases.size(), 2U);
    ASSERT_EQ(phases[1].kind, motion::RawPhaseKind::Walk);

    const auto batch = motion::calibratePosture(recording.raw);
    ASSERT_TRUE(batch.has_value()) << batch.error().message;

    std::vector<session::NodeAssignment> setup;
    for (const auto& node : recording.raw.nodes) {
        setup.push_back({node.id, node.segment});
    }
    session::LivePostureCalibration live(setup, recording.raw.sampleRateHz);
    std::vector<motion::NodeSample> pose;
    std::vector<motion::NodeSample> sincePose;
    for (const auto& s : recording.raw.samples) {
        if (s.sample.timeS >= phases[0].t0S && s.sample.timeS <= phases[0].t1S) {
            pose.push_back(s);
        } else if (s.sample.timeS > phases[0].t1S && s.sample.timeS <= phases[1].t1S) {
            sincePose.push_back(s);
        }
    }
    ASSERT_TRUE(live.addStaticPose(pose).passed);
    const auto walk = live.addWalk(sincePose, phases[1].t0S);
    ASSERT_TRUE(walk.passed) << walk.message;
    // The walk's figures: 2.5 m straight ahead (within 5 cm and 2 %: the pelvis sways 3 cm to the
    // sides and the double integration starts from a noisy gravity direction).
    EXPECT_NEAR(walk.distanceM, 2.5, 0.05);
    EXPECT_GT(walk.straightness, 0.98);
    const auto result = live.compute();
    ASSERT_TRUE(result.has_value()) << result.error().message;

    // The same calibration as the batch path's (the same samples through the same core code; 1e-9
    // rad is rounding), found by the walk, and close to the truth: within 2 deg (the walking
    // direction from noisy accelerations, the knee axes from noisy rates).
    ASSERT_EQ(result->nodes.size(), batch->nodes.size());
    double worstDeg = 0.0;
    for (std::size_t i = 0; i < result->nodes.size(); ++i) {
        const auto& m = result->nodes[i];
        EXPECT_EQ(m.method, batch->nodes[i].method) << motion::segmentName(m.segment);
        EXPECT_LT(m.qSegmentFromSensor.angularDistance(batch->nodes[i].qSegmentFromSensor), 1e-9)
            << motion::segmentName(m.segment);
        EXPECT_EQ(m.method, m.segment == Segment::Pelvis ? motion::MountingMethod::Walk
                                                         : motion::MountingMethod::HingeAxis)
            << motion::segmentName(m.segment);
        const double errorDeg = motion::radToDeg(m.qSegmentFromSensor.angularDistance(
            params.simulator.qSegmentFromSensor[motion::index(m.segment)]));
        EXPECT_LT(errorDeg, 2.0) << motion::segmentName(m.segment);
        worstDeg = std::max(worstDeg, errorDeg);
    }
    std::cout << "live walk calibration: walked " << walk.distanceM << " m, straightness "
              << walk.straightness << ", worst mounting error " << worstDeg << " deg\n";

    // A walk of 40 cm is refused, saying how far the pelvis went and how far it must.
    params.simulator.calibration.walkDistanceM = 0.4;
    const motion::SimulatedRecording shortWalk = motion::simulateRecording(params);
    session::LivePostureCalibration again(setup, shortWalk.raw.sampleRateHz);
    pose.clear();
    sincePose.clear();
    for (const auto& s : shortWalk.raw.samples) {
        if (s.sample.timeS >= phases[0].t0S && s.sample.timeS <= phases[0].t1S) {
            pose.push_back(s);
        } else if (s.sample.timeS > phases[0].t1S &&
                   s.sample.timeS <= shortWalk.raw.phases[1].t1S) {
            sincePose.push_back(s);
        }
    }
    ASSERT_TRUE(again.addStaticPose(pose).passed);
    const auto refused = again.addWalk(sincePose, phases[1].t0S);
    EXPECT_FALSE(refused.passed);
    EXPECT_NE(refused.message.find("moved only 0.4"), std::string::npos) << refused.message;
    EXPECT_NE(refused.message.find("at least 1.0 m"), std::string::npos) << refused.message;
    // The reason and the distance, for the wizard's own words.
    ASSERT_TRUE(refused.walkRefusal.has_value());
    EXPECT_EQ(*refused.walkRefusal, motion::WalkRefusal::TooLittleDistance);
    EXPECT_GE(refused.distanceM, 0.4);
    EXPECT_LT(refused.distanceM, 0.5);
    EXPECT_FALSE(again.hasWalk());
}
