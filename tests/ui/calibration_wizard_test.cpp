// The calibration wizard driven to the end on the simulated suit (strapped on at random angles)
// with one Start: magnetometers, neutral pose and every functional movement pass in sequence as the
// simulated patient performs them, each result in plain words, a summary per node, and the
// mountings reach the live pipeline and the next session's nodes. A step the patient does not
// perform stops the sequence with "Repeat this step"; repeated, it passes and the sequence goes on.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/units.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/ui/calibration_wizard.h"
#include "rehab/ui/workstation_context.h"
#include "test_widgets.h"

#include <QCheckBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <gtest/gtest.h>
#include <iostream>
#include <tuple>

using namespace rehab;
using motion::Segment;
using test::child;

namespace {

const std::vector<Segment> kRightArm{Segment::Thorax, Segment::UpperArmR, Segment::ForearmR,
                                     Segment::HandR};
const std::vector<Segment> kLegs{Segment::Pelvis, Segment::ThighL, Segment::ShankL, Segment::ThighR,
                                 Segment::ShankR};

struct Bench {
    explicit Bench(const QString& file, const std::vector<Segment>& segments = kRightArm)
        : database(std::move(*storage::Database::open(file)))
        , controller(suit(segments), 1.75)
        , context(controller, *database) {
        controller.start();
    }
    static std::unique_ptr<acquisition::SimulatedSuit> suit(const std::vector<Segment>& segments) {
        auto config = acquisition::SimulatedSuitConfig::fullBody();
        config.segments = segments;
        // Every node strapped on rotated by up to 60 deg about a random axis, the pelvis too.
        config.randomiseMounting(motion::degToRad(60.0), 9);
        if (std::find(segments.begin(), segments.end(), Segment::Pelvis) != segments.end()) {
            // The pelvis node strapped on the side of the belt: turned 100 deg about the body's
            // vertical and tilted 20 deg, which an N-pose alone
            // takes for the body facing another way.
            config.simulator.qSegmentFromSensor[motion::index(Segment::Pelvis)] =
                Eigen::AngleAxisd(motion::degToRad(100.0), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(motion::degToRad(20.0), Eigen::Vector3d::UnitX());
        }
        config.timeScale = 5.0; // the steps are timed on the samples' clock
        return std::make_unique<acquisition::SimulatedSuit>(config);
    }
    acquisition::SimulatedSuit& simulatedSuit() {
        return *qobject_cast<acquisition::SimulatedSuit*>(&controller.source());
    }
    std::unique_ptr<storage::Database> database;
    session::SessionController controller;
    ui::WorkstationContext context;
};

/// What the wizard said about each step as it finished: (step, passed, the quality text).
struct StepLog {
    explicit StepLog(ui::CalibrationWizard& wizard) {
        QObject::connect(
            &wizard, &ui::CalibrationWizard::stepFinished, &wizard,
            [this, &wizard](int step, bool passed) {
                std::string quality;
                try { // a slot: no exception may cross Qt; child() has recorded the failure
                    quality = child<QLabel>(wizard, "wizardQuality")->text().toStdString();
                } catch (const test::MissingChild&) {
                }
                entries.push_back({step, passed, quality});
            });
    }
    struct Entry {
        int step;
        bool passed;
        std::string text;
    };
    std::vector<Entry> entries;
};

/// The text of a summary cell.
QString cell(const ui::CalibrationWizard& wizard, int row, int column) {
    const QTableWidgetItem* item = child<QTableWidget>(wizard, "wizardSummary")->item(row, column);
    return item != nullptr ? item->text() : QString();
}

/// The summary's row whose first cell starts with `title`, -1 without one.
int rowOf(const ui::CalibrationWizard& wizard, const QString& title) {
    for (int row = 0; row < child<QTableWidget>(wizard, "wizardSummary")->rowCount(); ++row) {
        if (cell(wizard, row, 0).startsWith(title)) {
            return row;
        }
    }
    return -1;
}

/// The summary's "refused or skipped" text of the segment's row (empty without such a row).
QString refusedOn(const ui::CalibrationWizard& wizard, const QString& segmentTitle) {
    const int row = rowOf(wizard, segmentTitle);
    return row >= 0 ? cell(wizard, row, 3) : QString();
}

} // namespace

TEST(CalibrationWizard, OneStartRunsEveryStepToTheSummaryAndAppliesTheMountings) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    Bench bench(dir.filePath(QStringLiteral("wizard.sqlite")));
    ui::CalibrationWizard wizard(bench.context);
    wizard.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&wizard));
    EXPECT_FALSE(wizard.isModal());
    // Magnetometers, neutral pose, then thorax, upper arm and forearm (the hand: by the pose).
    ASSERT_EQ(wizard.steps().size(), 5U);
    EXPECT_TRUE(
        child<QLabel>(wizard, "wizardSimulated")->text().contains(QStringLiteral("Simulated")));
    EXPECT_FALSE(child<QTableWidget>(wizard, "wizardSummary")->isVisible());
    StepLog log(wizard);
    QSignalSpy recording(&wizard, &ui::CalibrationWizard::stepRecordingStarted);
    QSignalSpy applied(&wizard, &ui::CalibrationWizard::calibrationApplied);

    // One click. First the countdown: nothing is recorded and the patient is not asked yet.
    EXPECT_TRUE(child<QProgressBar>(wizard, "wizardProgress")->isVisible());
    QTest::mouseClick(child<QPushButton>(wizard, "wizardStart"), Qt::LeftButton);
    EXPECT_TRUE(wizard.isGettingReady());
    EXPECT_TRUE(
        child<QLabel>(wizard, "wizardCountdown")->text().startsWith(QStringLiteral("Get ready")));
    EXPECT_FALSE(child<QPushButton>(wizard, "wizardStart")->isVisible());
    EXPECT_EQ(recording.count(), 0);

    // Magnetometers: the bar shows the coverage the label states (not a separate progress).
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return child<QProgressBar>(wizard, "wizardProgress")->value() > 20; }, 60000));
    const QString coverage = child<QLabel>(wizard, "wizardCoverage")->text();
    ASSERT_TRUE(coverage.startsWith(QStringLiteral("Directions covered: ")))
        << coverage.toStdString();
    const int stated = coverage.section(QLatin1Char(' '), 2, 2).toInt();
    EXPECT_NEAR(stated, child<QProgressBar>(wizard, "wizardProgress")->value(), 1)
        << coverage.toStdString();

    // Then every step follows without another click.
    ASSERT_TRUE(applied.count() == 1 || applied.wait(120000))
        << child<QLabel>(wizard, "wizardQuality")->text().toStdString();
    EXPECT_EQ(recording.count(), 5);
    ASSERT_EQ(log.entries.size(), 5U);
    for (std::size_t i = 0; i < log.entries.size(); ++i) {
        EXPECT_EQ(log.entries[i].step, static_cast<int>(i));
        EXPECT_TRUE(log.entries[i].passed) << log.entries[i].text;
    }
    // Plain words: "Good: the thorax turned 30 degrees about one axis.", never "deg" or "%" alone.
    EXPECT_TRUE(QString::fromStdString(log.entries[1].text)
                    .startsWith(QStringLiteral("Good: the patient stood still")))
        << log.entries[1].text;
    for (std::size_t i = 2; i < 5; ++i) {
        const QString text = QString::fromStdString(log.entries[i].text);
        EXPECT_TRUE(text.startsWith(QStringLiteral("Good: the ")) &&
                    text.contains(QStringLiteral(" degrees")))
            << log.entries[i].text;
    }
    EXPECT_TRUE(QString::fromStdString(log.entries[2].text).contains(QStringLiteral("thorax")));
    EXPECT_EQ(wizard.state(), ui::CalibrationWizard::StepState::Finished);

    // The summary: a row per node with its method and quality; nothing refused.
    ASSERT_TRUE(child<QTableWidget>(wizard, "wizardSummary")->isVisible());
    ASSERT_GE(child<QTableWidget>(wizard, "wizardSummary")->rowCount(), 4);
    int functional = 0;
    int npose = 0;
    for (int row = 0; row < 4; ++row) {
        functional += cell(wizard, row, 1) == QStringLiteral("Neutral pose and movement") ? 1 : 0;
        npose += cell(wizard, row, 1) == QStringLiteral("Neutral pose") ? 1 : 0;
        EXPECT_FALSE(cell(wizard, row, 2).isEmpty()) << row;
        EXPECT_EQ(cell(wizard, row, 3), QStringLiteral("none")) << row;
    }
    EXPECT_EQ(functional, 3); // thorax, upper arm, forearm
    EXPECT_EQ(npose, 1);      // the hand
    const int magnetometers = rowOf(wizard, QStringLiteral("Magnetometers"));
    ASSERT_GE(magnetometers, 0);
    EXPECT_EQ(cell(wizard, magnetometers, 2), QStringLiteral("4 sensor(s) calibrated."));

    ASSERT_EQ(wizard.appliedMountings().size(), 4U);
    for (const auto& a : bench.controller.nodeSetup()) {
        EXPECT_TRUE(bench.controller.nodeMounting(a.nodeId).has_value());
    }
    // The calibration found the random mountings: every one within 3 deg of the truth (the
    // functional axis and gravity direction are each measured to well under a degree; 3 deg also
    // covers the hand, which the N-pose calibrates with the body's heading).
    const auto truth = bench.simulatedSuit().config().simulator.qSegmentFromSensor;
    for (const auto& m : wizard.appliedMountings()) {
        const auto segment = bench.simulatedSuit().config().segments[m.nodeId - 1U];
        const double errorDeg =
            motion::radToDeg(m.qSegmentFromSensor.angularDistance(truth[motion::index(segment)]));
        EXPECT_LT(errorDeg, 3.0) << motion::segmentName(segment);
    }
    // The next session stores them with its nodes.
    for (const auto& node : bench.controller.sessionNodes()) {
        EXPECT_TRUE(node.qSegmentFromSensor.has_value()) << node.segment.toStdString();
    }
    // The stored magnetometer calibrations.
    const auto stored = bench.database->calibrations().latest(QStringLiteral("sim-2"));
    ASSERT_TRUE(stored && stored->has_value());
    EXPECT_TRUE((*stored)->calibration.mag.fitted);
}

TEST(CalibrationWizard, AFailedStepStopsTheSequenceWhichGoesOnAfterARepeat) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    Bench bench(dir.filePath(QStringLiteral("repeat.sqlite")));
    ui::CalibrationWizard wizard(bench.context);
    wizard.show();
    QTest::mouseClick(child<QPushButton>(wizard, "wizardSkip"),
                      Qt::LeftButton); // magnetometers: keep the stored ones
    ASSERT_EQ(wizard.currentStep(), 1);
    EXPECT_EQ(wizard.state(), ui::CalibrationWizard::StepState::Ready);

    // The patient stays still instead of bending the trunk (step 2, asked right after the wizard
    // asks the simulated patient to do it).
    bool disobeyed = false;
    QObject::connect(&wizard, &ui::CalibrationWizard::stepRecordingStarted, &wizard, [&](int step) {
        if (step == 2 && !disobeyed) {
            disobeyed = true;
            bench.simulatedSuit().setActivity(acquisition::SimulatedActivity::doing(
                acquisition::SimulatedActivityKind::StaticPose));
        }
    });
    StepLog log(wizard);
    QTest::mouseClick(child<QPushButton>(wizard, "wizardStart"), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return wizard.state() == ui::CalibrationWizard::StepState::Failed; }, 60000));
    ASSERT_EQ(log.entries.size(), 2U);
    EXPECT_TRUE(log.entries[0].passed); // the neutral pose
    EXPECT_FALSE(log.entries[1].passed);
    EXPECT_EQ(wizard.currentStep(), 2);
    EXPECT_TRUE(child<QPushButton>(wizard, "wizardRepeat")->isVisible());
    EXPECT_EQ(child<QPushButton>(wizard, "wizardRepeat")->text(),
              QStringLiteral("Repeat this step"));
    EXPECT_TRUE(
        child<QLabel>(wizard, "wizardQuality")->text().contains(QStringLiteral("too small")))
        << child<QLabel>(wizard, "wizardQuality")->text().toStdString();
    // Repeated, the patient does it, and the remaining steps follow.
    QSignalSpy applied(&wizard, &ui::CalibrationWizard::calibrationApplied);
    QTest::mouseClick(child<QPushButton>(wizard, "wizardRepeat"), Qt::LeftButton);
    EXPECT_FALSE(child<QPushButton>(wizard, "wizardRepeat")->isVisible());
    ASSERT_TRUE(applied.wait(120000))
        << child<QLabel>(wizard, "wizardQuality")->text().toStdString();
    ASSERT_EQ(log.entries.size(), 5U); // neutral pose, thorax twice, upper arm, forearm
    // The sequence had stopped: the next step to finish is the repeated one.
    EXPECT_EQ(log.entries[2].step, 2);
    EXPECT_TRUE(log.entries[2].passed) << log.entries[2].text;
    EXPECT_EQ(log.entries[3].step, 3);
    EXPECT_TRUE(log.entries[3].passed) << log.entries[3].text;

    // The summary names the refused attempt on the thorax's row, and the skipped magnetometers.
    const QString thorax = refusedOn(wizard, QStringLiteral("Thorax"));
    EXPECT_TRUE(thorax.contains(QStringLiteral("too small"))) << thorax.toStdString();
    const int magnetometers = rowOf(wizard, QStringLiteral("Magnetometers"));
    ASSERT_GE(magnetometers, 0);
    EXPECT_TRUE(cell(wizard, magnetometers, 1).startsWith(QStringLiteral("Skipped")));
}

namespace {

/// The twist of qB relative to qA about their common z axis (the segments' flexion axis), from
/// the quaternions alone: the definition of flexion of a hinge, independent of the angle code.
double flexionRad(const Eigen::Quaterniond& qA, const Eigen::Quaterniond& qB) {
    const Eigen::Quaterniond r = qA.conjugate() * qB;
    return 2.0 * std::atan2(r.z(), r.w());
}

/// RMS differences (deg) between the simulator's true walking poses and the same poses seen
/// through the wizard's mountings: each segment's estimate is its true sensor orientation times
/// the estimated sensor-from-segment rotation, so the difference is the calibration's alone (no
/// fusion error). Flexion is the twist about the segments' common z axis; "whole" is the angle of
/// the whole joint rotation's error (flexion, abduction and rotation together), which a heading
/// error of the pelvis node shows at once (flexion alone only to second order).
struct JointErrors {
    double hipFlexionDeg = 0.0;
    double kneeFlexionDeg = 0.0;
    double hipWholeDeg = 0.0;
    double kneeWholeDeg = 0.0;
};
JointErrors walkingJointErrors(const acquisition::SimulatedSuit& suit,
                               const std::vector<session::NodeMountingEntry>& mountings) {
    motion::SimulatorParams params = suit.config().simulator;
    params.exercise = motion::Exercise::Walking;
    params.calibration.enabled = false;
    const motion::MotionSimulator simulator(params);
    const auto& truth = params.qSegmentFromSensor;
    std::array<Eigen::Quaterniond, motion::kSegmentCount> estimated = truth;
    for (const auto& m : mountings) {
        estimated[motion::index(suit.config().segments[m.nodeId - 1U])] = m.qSegmentFromSensor;
    }
    const auto seen = [&](const motion::Pose& pose, Segment s) {
        const Eigen::Quaterniond qWorldFromSensor =
            pose.qWorldFromSegment[motion::index(s)] * truth[motion::index(s)];
        return (qWorldFromSensor * estimated[motion::index(s)].conjugate()).normalized();
    };
    std::array<double, 4> sums{};
    int n = 0;
    for (double t = 0.0; t < 10.0; t += 0.01) {
        const motion::Pose pose = simulator.poseAt(t);
        const auto& q = pose.qWorldFromSegment;
        for (const auto& [parent, child, joint] :
             {std::tuple{Segment::Pelvis, Segment::ThighL, 0},
              std::tuple{Segment::Pelvis, Segment::ThighR, 0},
              std::tuple{Segment::ThighL, Segment::ShankL, 1},
              std::tuple{Segment::ThighR, Segment::ShankR, 1}}) {
            const Eigen::Quaterniond trueRel =
                q[motion::index(parent)].conjugate() * q[motion::index(child)];
            const Eigen::Quaterniond seenRel = seen(pose, parent).conjugate() * seen(pose, child);
            const Eigen::Quaterniond one = Eigen::Quaterniond::Identity();
            const double flexion = flexionRad(one, seenRel) - flexionRad(one, trueRel);
            sums[static_cast<std::size_t>(joint)] += flexion * flexion;
            sums[static_cast<std::size_t>(joint) + 2] +=
                std::pow(seenRel.angularDistance(trueRel), 2);
        }
        n += 2;
    }
    const auto rmsDeg = [&](double sum) {
        return motion::radToDeg(std::sqrt(sum / n));
    };
    return {rmsDeg(sums[0]), rmsDeg(sums[1]), rmsDeg(sums[2]), rmsDeg(sums[3])};
}

} // namespace

TEST(CalibrationWizard, TheWalkStepCalibratesARotatedPelvisAndTheKneesFromAFewSteps) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    Bench bench(dir.filePath(QStringLiteral("walk.sqlite")), kLegs);
    ui::CalibrationWizard wizard(bench.context);
    wizard.show();
    ASSERT_TRUE(child<QCheckBox>(wizard, "wizardWalk")->isVisible());
    ASSERT_TRUE(child<QCheckBox>(wizard, "wizardWalk")->isEnabled());
    ASSERT_EQ(wizard.steps().size(), 7U); // magnetometers, neutral pose, five movements
    QTest::mouseClick(child<QCheckBox>(wizard, "wizardWalk"), Qt::LeftButton);
    // The walk replaces the pelvis's, the thighs' and the shanks' movements.
    ASSERT_EQ(wizard.steps().size(), 3U);
    EXPECT_EQ(wizard.steps()[2].kind, ui::CalibrationWizard::StepKind::Walk);

    StepLog log(wizard);
    QSignalSpy applied(&wizard, &ui::CalibrationWizard::calibrationApplied);
    QTest::mouseClick(child<QPushButton>(wizard, "wizardSkip"), Qt::LeftButton);
    QTest::mouseClick(child<QPushButton>(wizard, "wizardStart"), Qt::LeftButton);
    EXPECT_FALSE(child<QCheckBox>(wizard, "wizardWalk")->isVisible());
    ASSERT_TRUE(applied.wait(120000))
        << child<QLabel>(wizard, "wizardQuality")->text().toStdString();
    ASSERT_EQ(log.entries.size(), 3U);
    const QString walked = QString::fromStdString(log.entries[2].text);
    EXPECT_TRUE(walked.startsWith(QStringLiteral("Good: the patient walked")))
        << log.entries[2].text;

    // The summary: the pelvis by the walk, the four leg segments by the knees' axes.
    int byWalk = 0;
    int byKnee = 0;
    for (int row = 0; row < 5; ++row) {
        byWalk += cell(wizard, row, 1) == QStringLiteral("Neutral pose and walk") ? 1 : 0;
        byKnee += cell(wizard, row, 1) == QStringLiteral("Neutral pose and knee axis from walking")
                      ? 1
                      : 0;
    }
    EXPECT_EQ(byWalk, 1);
    EXPECT_EQ(byKnee, 4);

    // Hip and knee through the wizard's mountings against the simulator's truth, over 10 s of
    // walking. Tolerance 2 deg rms: the knee axes from a 2.5 m walk and the walking direction
    // from the double-integrated pelvis acceleration are each good to about a degree with the
    // simulated sensor noise and gyroscope bias; an N-pose calibration of the same pelvis,
    // strapped on turned 100 deg, is off by tens of degrees (checked below).
    ASSERT_EQ(wizard.appliedMountings().size(), 5U);
    const JointErrors errors = walkingJointErrors(bench.simulatedSuit(), wizard.appliedMountings());
    std::cout << "walk calibration, rms over 10 s of walking: hip flexion " << errors.hipFlexionDeg
              << " deg, knee flexion " << errors.kneeFlexionDeg << " deg; whole hip rotation "
              << errors.hipWholeDeg << " deg, whole knee rotation " << errors.kneeWholeDeg
              << " deg\n";
    EXPECT_LT(errors.hipFlexionDeg, 2.0);
    EXPECT_LT(errors.kneeFlexionDeg, 2.0);
    EXPECT_LT(errors.hipWholeDeg, 2.0);
    EXPECT_LT(errors.kneeWholeDeg, 2.0);

    // The same neutral pose without the walk (the N-pose alone: heading from the pelvis node's x
    // axis) misses the rotated pelvis: the comparison can fail.
    session::LivePostureCalibration nposeOnly(bench.controller.nodeSetup(),
                                              bench.controller.source().sampleRateHz());
    std::vector<session::NodeMountingEntry> nposeMountings;
    {
        motion::SimulatorParams still = bench.simulatedSuit().config().simulator;
        still.calibration.enabled = false;
        still.exercise = motion::Exercise::Walking;
        still.reach = 1e-9; // standing
        const motion::MotionSimulator simulator(still);
        std::vector<motion::NodeSample> samples;
        for (double t = 0.0; t < 2.0; t += 0.01) {
            for (std::size_t i = 0; i < kLegs.size(); ++i) {
                samples.push_back(
                    {static_cast<motion::NodeId>(i + 1), simulator.exactReading(kLegs[i], t)});
            }
        }
        ASSERT_TRUE(nposeOnly.addStaticPose(samples).passed);
        const auto calibration = nposeOnly.compute();
        ASSERT_TRUE(calibration.has_value());
        nposeMountings = session::LivePostureCalibration::mountingsOf(*calibration);
    }
    const JointErrors npose = walkingJointErrors(bench.simulatedSuit(), nposeMountings);
    std::cout << "N-pose only: whole hip rotation " << npose.hipWholeDeg << " deg\n";
    EXPECT_GT(npose.hipWholeDeg, 10.0);
}

TEST(CalibrationWizard, AWalkTooShortIsRefusedAndRepeatedFromTheNeutralPose) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    Bench bench(dir.filePath(QStringLiteral("short-walk.sqlite")), kLegs);
    ui::CalibrationWizard wizard(bench.context);
    wizard.show();
    QTest::mouseClick(child<QCheckBox>(wizard, "wizardWalk"), Qt::LeftButton);
    // The first time, the patient takes only half a step.
    bool shortWalk = false;
    QObject::connect(&wizard, &ui::CalibrationWizard::stepRecordingStarted, &wizard, [&](int step) {
        if (step == 2 && !shortWalk) {
            shortWalk = true;
            bench.simulatedSuit().setActivity(acquisition::SimulatedActivity::walking(0.4));
        }
    });
    StepLog log(wizard);
    QTest::mouseClick(child<QPushButton>(wizard, "wizardSkip"), Qt::LeftButton);
    QTest::mouseClick(child<QPushButton>(wizard, "wizardStart"), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return wizard.state() == ui::CalibrationWizard::StepState::Failed; }, 60000));
    EXPECT_EQ(wizard.currentStep(), 2);
    const QString reason = child<QLabel>(wizard, "wizardQuality")->text();
    EXPECT_TRUE(reason.contains(QStringLiteral("moved only")) &&
                reason.contains(QStringLiteral("1.0 m are needed")))
        << reason.toStdString();
    // In the window's words, not the recorded file's (the core's "mark that as the walk phase"
    // is for the command line): what to do, and the distance the simulated patient walked.
    EXPECT_FALSE(reason.contains(QStringLiteral("phase"))) << reason.toStdString();
    EXPECT_TRUE(reason.contains(QStringLiteral("walk four steps or more straight ahead")))
        << reason.toStdString();
    const QRegularExpressionMatch moved =
        QRegularExpression(QStringLiteral("moved only ([0-9.]+) m")).match(reason);
    ASSERT_TRUE(moved.hasMatch()) << reason.toStdString();
    // The simulated patient walked 0.4 m; 0.15 m for the double integration over a walk this
    // short and the rounding to 0.1 m (session.live_calibration measures 0.40-0.49 m for it).
    EXPECT_NEAR(moved.captured(1).toDouble(), 0.4, 0.15);
    EXPECT_EQ(child<QPushButton>(wizard, "wizardRepeat")->text(),
              QStringLiteral("Repeat the neutral pose and the walk"));

    // Repeated: the neutral pose again, then the walk, now long enough.
    QSignalSpy applied(&wizard, &ui::CalibrationWizard::calibrationApplied);
    QTest::mouseClick(child<QPushButton>(wizard, "wizardRepeat"), Qt::LeftButton);
    EXPECT_EQ(wizard.currentStep(), 1);
    ASSERT_TRUE(applied.wait(120000))
        << child<QLabel>(wizard, "wizardQuality")->text().toStdString();
    ASSERT_EQ(log.entries.size(), 5U); // skipped, pose, short walk, pose, walk
    EXPECT_FALSE(log.entries[2].passed);
    EXPECT_EQ(log.entries[3].step, 1);
    EXPECT_EQ(log.entries[4].step, 2);
    EXPECT_TRUE(log.entries[4].passed) << log.entries[4].text;
    // The walk's row names the refused attempt (the sensors' rows their own movements' only).
    const QString walk = refusedOn(wizard, QStringLiteral("Walk"));
    EXPECT_TRUE(walk.contains(QStringLiteral("moved only"))) << walk.toStdString();
    EXPECT_EQ(refusedOn(wizard, QStringLiteral("Pelvis")), QStringLiteral("none"));
}
