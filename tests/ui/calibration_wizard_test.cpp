// The calibration wizard driven to the end on the simulated suit (strapped on at random angles)
// with one Start: magnetometers, neutral pose and every functional movement pass in sequence as the
// simulated patient performs them, each result in plain words, a summary per node, and the
// mountings reach the live pipeline and the next session's nodes. A step the patient does not
// perform stops the sequence with "Repeat this step"; repeated, it passes and the sequence goes on.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/units.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/ui/calibration_wizard.h"
#include "rehab/ui/workstation_context.h"

#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

using namespace rehab;
using motion::Segment;

namespace {

struct Bench {
    explicit Bench(const QString& file)
        : database(std::move(*storage::Database::open(file)))
        , controller(suit(), 1.75)
        , context(controller, *database) {
        controller.start();
    }
    static std::unique_ptr<acquisition::SimulatedSuit> suit() {
        auto config = acquisition::SimulatedSuitConfig::fullBody();
        config.segments = {Segment::Thorax, Segment::UpperArmR, Segment::ForearmR, Segment::HandR};
        config.randomiseMounting(motion::degToRad(60.0), 9);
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
                entries.push_back({step, passed, wizard.qualityLabel()->text().toStdString()});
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
    const QTableWidgetItem* item = wizard.summaryTable()->item(row, column);
    return item != nullptr ? item->text() : QString();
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
    EXPECT_TRUE(wizard.simulatedLabel()->text().contains(QStringLiteral("Simulated")));
    EXPECT_FALSE(wizard.summaryTable()->isVisible());
    StepLog log(wizard);
    QSignalSpy recording(&wizard, &ui::CalibrationWizard::stepRecordingStarted);
    QSignalSpy applied(&wizard, &ui::CalibrationWizard::calibrationApplied);

    // One click. First the countdown: nothing is recorded and the patient is not asked yet.
    EXPECT_TRUE(wizard.progressBar()->isVisible());
    QTest::mouseClick(wizard.startButton(), Qt::LeftButton);
    EXPECT_TRUE(wizard.isGettingReady());
    EXPECT_TRUE(wizard.countdownLabel()->text().startsWith(QStringLiteral("Get ready")));
    EXPECT_FALSE(wizard.startButton()->isVisible());
    EXPECT_EQ(recording.count(), 0);

    // Magnetometers: the bar shows the coverage the label states (not a separate progress).
    ASSERT_TRUE(QTest::qWaitFor([&] { return wizard.progressBar()->value() > 20; }, 60000));
    const QString coverage = wizard.coverageLabel()->text();
    ASSERT_TRUE(coverage.startsWith(QStringLiteral("Directions covered: ")))
        << coverage.toStdString();
    const int stated = coverage.section(QLatin1Char(' '), 2, 2).toInt();
    EXPECT_NEAR(stated, wizard.progressBar()->value(), 1) << coverage.toStdString();

    // Then every step follows without another click.
    ASSERT_TRUE(applied.count() == 1 || applied.wait(120000))
        << wizard.qualityLabel()->text().toStdString();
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
    ASSERT_TRUE(wizard.summaryTable()->isVisible());
    ASSERT_GE(wizard.summaryTable()->rowCount(), 4);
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
    const auto stored = bench.database->latestNodeCalibration(QStringLiteral("sim-2"));
    ASSERT_TRUE(stored && stored->has_value());
    EXPECT_TRUE((*stored)->calibration.mag.fitted);
}

TEST(CalibrationWizard, AFailedStepStopsTheSequenceWhichGoesOnAfterARepeat) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    Bench bench(dir.filePath(QStringLiteral("repeat.sqlite")));
    ui::CalibrationWizard wizard(bench.context);
    wizard.show();
    QTest::mouseClick(wizard.skipButton(), Qt::LeftButton); // magnetometers: keep the stored ones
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
    QTest::mouseClick(wizard.startButton(), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return wizard.state() == ui::CalibrationWizard::StepState::Failed; }, 60000));
    ASSERT_EQ(log.entries.size(), 2U);
    EXPECT_TRUE(log.entries[0].passed); // the neutral pose
    EXPECT_FALSE(log.entries[1].passed);
    EXPECT_EQ(wizard.currentStep(), 2);
    EXPECT_TRUE(wizard.repeatButton()->isVisible());
    EXPECT_EQ(wizard.repeatButton()->text(), QStringLiteral("Repeat this step"));
    EXPECT_TRUE(wizard.qualityLabel()->text().contains(QStringLiteral("too small")))
        << wizard.qualityLabel()->text().toStdString();
    // Repeated, the patient does it, and the remaining steps follow.
    QSignalSpy applied(&wizard, &ui::CalibrationWizard::calibrationApplied);
    QTest::mouseClick(wizard.repeatButton(), Qt::LeftButton);
    EXPECT_FALSE(wizard.repeatButton()->isVisible());
    ASSERT_TRUE(applied.wait(120000)) << wizard.qualityLabel()->text().toStdString();
    ASSERT_EQ(log.entries.size(), 5U); // neutral pose, thorax twice, upper arm, forearm
    // The sequence had stopped: the next step to finish is the repeated one.
    EXPECT_EQ(log.entries[2].step, 2);
    EXPECT_TRUE(log.entries[2].passed) << log.entries[2].text;
    EXPECT_EQ(log.entries[3].step, 3);
    EXPECT_TRUE(log.entries[3].passed) << log.entries[3].text;

    // The summary names the refused attempt on the thorax's row and the skipped magnetometers.
    bool thoraxRow = false;
    for (int row = 0; row < wizard.summaryTable()->rowCount(); ++row) {
        if (cell(wizard, row, 0).startsWith(QStringLiteral("Thorax"))) {
            thoraxRow = true;
            EXPECT_TRUE(cell(wizard, row, 3).contains(QStringLiteral("too small")))
                << cell(wizard, row, 3).toStdString();
            EXPECT_TRUE(cell(wizard, row, 3).contains(QStringLiteral("skipped")));
        }
    }
    EXPECT_TRUE(thoraxRow);
}
