// The calibration wizard driven to the end on the simulated suit (strapped on at random angles):
// magnetometers, neutral pose and every functional movement pass as the simulated patient performs
// them, and the mountings reach the live pipeline and the next session's nodes. A step the patient
// does not perform fails with "Repeat this step", and passes when repeated.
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

/// Starts the current step and waits for its result.
bool runStep(ui::CalibrationWizard& wizard, QPushButton* button) {
    QSignalSpy finished(&wizard, &ui::CalibrationWizard::stepFinished);
    QTest::mouseClick(button, Qt::LeftButton);
    // Generous: 90 simulated seconds at most for the magnetometers, at 5x on a loaded machine.
    if (!finished.wait(60000)) {
        ADD_FAILURE() << "step " << wizard.currentStep() << " did not finish";
        return false;
    }
    return finished.takeFirst().at(1).toBool();
}

} // namespace

TEST(CalibrationWizard, RunsToTheEndOnTheSimulatedSuitAndAppliesTheMountings) {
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

    // Magnetometers: the progress bar and the coverage grow while the patient turns the nodes.
    EXPECT_TRUE(wizard.progressBar()->isVisible());
    QSignalSpy finished(&wizard, &ui::CalibrationWizard::stepFinished);
    QTest::mouseClick(wizard.startButton(), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor([&] { return wizard.progressBar()->value() > 20; }, 30000));
    EXPECT_TRUE(wizard.coverageLabel()->text().contains(QStringLiteral("%")));
    ASSERT_TRUE(finished.count() > 0 || finished.wait(60000));
    ASSERT_TRUE(finished.takeFirst().at(1).toBool()) << wizard.qualityLabel()->text().toStdString();
    EXPECT_TRUE(wizard.qualityLabel()->text().startsWith(QStringLiteral("Passed")));

    QSignalSpy applied(&wizard, &ui::CalibrationWizard::calibrationApplied);
    for (std::size_t step = 1; step < wizard.steps().size(); ++step) {
        EXPECT_FALSE(wizard.instructionLabel()->text().isEmpty());
        ASSERT_TRUE(wizard.startButton()->isVisible());
        ASSERT_TRUE(runStep(wizard, wizard.startButton()))
            << "step " << step << ": " << wizard.qualityLabel()->text().toStdString();
        EXPECT_TRUE(wizard.qualityLabel()->text().startsWith(QStringLiteral("Passed")));
    }
    EXPECT_EQ(applied.count(), 1);
    EXPECT_EQ(wizard.state(), ui::CalibrationWizard::StepState::Finished);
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

TEST(CalibrationWizard, AStepThePatientDoesNotPerformFailsAndPassesWhenRepeated) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    Bench bench(dir.filePath(QStringLiteral("repeat.sqlite")));
    ui::CalibrationWizard wizard(bench.context);
    wizard.show();
    QTest::mouseClick(wizard.skipButton(), Qt::LeftButton); // magnetometers: keep the stored ones
    ASSERT_EQ(wizard.currentStep(), 1);
    ASSERT_TRUE(runStep(wizard, wizard.startButton())); // neutral pose
    ASSERT_EQ(wizard.currentStep(), 2);                 // the thorax's functional movement

    // The patient stays still instead of bending the trunk (asked right after the wizard asks).
    QSignalSpy finished(&wizard, &ui::CalibrationWizard::stepFinished);
    QTest::mouseClick(wizard.startButton(), Qt::LeftButton);
    bench.simulatedSuit().setActivity(
        acquisition::SimulatedActivity::doing(acquisition::SimulatedActivityKind::StaticPose));
    ASSERT_TRUE(finished.wait(60000));
    EXPECT_FALSE(finished.takeFirst().at(1).toBool());
    EXPECT_EQ(wizard.state(), ui::CalibrationWizard::StepState::Failed);
    EXPECT_TRUE(wizard.repeatButton()->isVisible());
    EXPECT_EQ(wizard.repeatButton()->text(), QStringLiteral("Repeat this step"));
    EXPECT_TRUE(wizard.qualityLabel()->text().contains(QStringLiteral("too small")))
        << wizard.qualityLabel()->text().toStdString();
    EXPECT_EQ(wizard.currentStep(), 2);

    // Repeated, the patient does it.
    ASSERT_TRUE(runStep(wizard, wizard.repeatButton()))
        << wizard.qualityLabel()->text().toStdString();
    EXPECT_EQ(wizard.currentStep(), 3);
    EXPECT_FALSE(wizard.repeatButton()->isVisible());
}
