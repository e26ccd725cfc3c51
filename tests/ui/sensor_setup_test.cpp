// The Sensors page as the user meets it, on the simulated suit: a preset, then a node moved by
// clicking the body figure and another by its combo, applied to the live pipeline while it streams;
// "Identify" makes the node blink (labelled simulated); the setup is remembered for the patient and
// restored when the patient is chosen again after the database was reopened; "Last calibrated"
// shows the calibration wizard's calibration as soon as it is applied.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/ui/body_figure.h"
#include "rehab/ui/calibration_wizard.h"
#include "rehab/ui/node_status_model.h"
#include "rehab/ui/sensor_setup_page.h"
#include "rehab/ui/workstation_context.h"
#include "test_widgets.h"

#include <QComboBox>
#include <QDateTime>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

using namespace rehab;
using motion::Segment;
using test::child;

namespace {

std::unique_ptr<acquisition::SimulatedSuit> fullSuit() {
    auto config = acquisition::SimulatedSuitConfig::fullBody();
    config.timeScale = 5.0;
    return std::make_unique<acquisition::SimulatedSuit>(config);
}

/// The full suit's node on a segment (ids 1-15 in segment-table order, the neck skipped).
motion::NodeId nodeOf(Segment s) {
    for (const auto& n : acquisition::fullBodyNodeSetup()) {
        if (n.segment == s) {
            return n.nodeId;
        }
    }
    return 0;
}

struct Workstation {
    explicit Workstation(const QString& file)
        : database(std::move(*storage::Database::open(file)))
        , controller(fullSuit(), 1.75)
        , context(controller, *database)
        , page(context) {
        controller.start();
        page.resize(900, 600);
        page.show();
    }
    std::unique_ptr<storage::Database> database;
    session::SessionController controller;
    ui::WorkstationContext context;
    ui::SensorSetupPage page;
};

} // namespace

TEST(SensorSetupPage, SetsUpTheSuitByPresetByClickingTheFigureAndByTheList) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    Workstation w(dir.filePath(QStringLiteral("setup.sqlite")));
    ui::SensorSetupPage& page = w.page;
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&page));
    EXPECT_EQ(child<ui::NodeStatusModel>(page, "sensorSetupModel")->rowCount(), 15);
    // Battery and signal strength of the simulated nodes appear once they stream.
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            return child<ui::NodeStatusModel>(page, "sensorSetupModel")
                ->data(child<ui::NodeStatusModel>(page, "sensorSetupModel")
                           ->index(0, ui::NodeStatusModel::RssiColumn))
                .toString()
                .endsWith(QStringLiteral("dBm"));
        },
        10000));

    // The right-arm preset.
    child<QComboBox>(page, "presetCombo")
        ->setCurrentIndex(child<QComboBox>(page, "presetCombo")
                              ->findData(static_cast<int>(session::NodeSetupPreset::RightArm)));
    QTest::mouseClick(child<QPushButton>(page, "presetButton"), Qt::LeftButton);
    ASSERT_EQ(page.draftSetup().size(), 4U);
    EXPECT_FALSE(
        child<ui::BodyFigure>(page, "bodyFigure")->segmentLabel(Segment::ForearmR).isEmpty());
    EXPECT_TRUE(child<ui::BodyFigure>(page, "bodyFigure")->segmentLabel(Segment::ThighL).isEmpty());

    // Select the left thigh's node and click its segment on the figure.
    const motion::NodeId thigh = nodeOf(Segment::ThighL);
    ASSERT_TRUE(page.selectNode(thigh));
    ui::BodyFigure* figure = child<ui::BodyFigure>(page, "bodyFigure");
    EXPECT_EQ(figure->segmentAt(figure->segmentCentre(Segment::ThighL)), Segment::ThighL);
    QTest::mouseClick(figure, Qt::LeftButton, {}, figure->segmentCentre(Segment::ThighL));
    EXPECT_NE(std::find(page.draftSetup().begin(), page.draftSetup().end(),
                        session::NodeAssignment{thigh, Segment::ThighL}),
              page.draftSetup().end());
    EXPECT_FALSE(figure->segmentLabel(Segment::ThighL).isEmpty());
    QComboBox* thighCombo = page.segmentCombo(thigh);
    ASSERT_NE(thighCombo, nullptr);
    EXPECT_EQ(thighCombo->currentText(), ui::BodyFigure::segmentTitle(Segment::ThighL));

    // The left shank's node by the combo in its row.
    const motion::NodeId shank = nodeOf(Segment::ShankL);
    QComboBox* combo = page.segmentCombo(shank);
    ASSERT_NE(combo, nullptr);
    const int item = combo->findData(static_cast<int>(motion::index(Segment::ShankL)));
    combo->setCurrentIndex(item);
    Q_EMIT combo->activated(item);
    ASSERT_EQ(page.draftSetup().size(), 6U);
    EXPECT_FALSE(figure->segmentLabel(Segment::ShankL).isEmpty());

    // Clicking a segment that has a node moves the selected node there: the shank's node takes
    // the thigh, the thigh's node is left unassigned.
    ASSERT_TRUE(page.selectNode(shank));
    QTest::mouseClick(figure, Qt::LeftButton, {}, figure->segmentCentre(Segment::ThighL));
    EXPECT_EQ(page.draftSetup().size(), 5U);
    EXPECT_EQ(page.segmentCombo(thigh)->currentData().toInt(), -1);

    // Applied while streaming: the pipeline fuses exactly these nodes.
    QTest::mouseClick(child<QPushButton>(page, "applySetupButton"), Qt::LeftButton);
    EXPECT_EQ(w.controller.nodeSetup(), page.draftSetup());
    EXPECT_TRUE(w.controller.isStreaming());
    const auto measured = w.controller.measuredAngles();
    EXPECT_TRUE(measured[motion::index(motion::AngleChannel::ElbowRFlexion)]);
    EXPECT_FALSE(measured[motion::index(motion::AngleChannel::KneeLFlexion)]);
    EXPECT_TRUE(
        child<QLabel>(page, "setupStatusLabel")->text().contains(QStringLiteral("simulated")));
}

TEST(SensorSetupPage, IdentifyMakesTheSimulatedNodeBlink) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    Workstation w(dir.filePath(QStringLiteral("identify.sqlite")));
    const motion::NodeId forearm = nodeOf(Segment::ForearmR);
    ASSERT_TRUE(w.page.selectNode(forearm));
    QTest::mouseClick(child<QPushButton>(w.page, "identifyButton"), Qt::LeftButton);
    EXPECT_TRUE(child<ui::BodyFigure>(w.page, "bodyFigure")->isBlinking(Segment::ForearmR));
    EXPECT_FALSE(child<ui::BodyFigure>(w.page, "bodyFigure")->isBlinking(Segment::ForearmL));
    EXPECT_TRUE(
        child<QLabel>(w.page, "identifyLabel")->text().contains(QStringLiteral("simulated")))
        << child<QLabel>(w.page, "identifyLabel")->text().toStdString();
    const auto* suit = qobject_cast<const acquisition::SimulatedSuit*>(&w.controller.source());
    ASSERT_NE(suit, nullptr);
    EXPECT_TRUE(suit->nodeBlinking(forearm));
    // The blinking stops by itself after its five seconds.
    EXPECT_TRUE(QTest::qWaitFor(
        [&] { return !child<ui::BodyFigure>(w.page, "bodyFigure")->isBlinking(Segment::ForearmR); },
        10000));
}

TEST(SensorSetupPage, TheSetupIsRestoredForThePatientAfterReopeningTheDatabase) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(QStringLiteral("patients.sqlite"));
    std::int64_t patientId = 0;
    std::vector<session::NodeAssignment> leftLeg;
    {
        Workstation w(file);
        storage::PatientRecord p;
        p.clinicId = QStringLiteral("P-SETUP");
        p.displayName = QStringLiteral("Lena Leg");
        p.heightM = 1.70;
        patientId = *w.database->patients().add(p);
        w.context.setCurrentPatient(patientId);
        w.page.applyPreset(session::NodeSetupPreset::LeftLeg);
        ASSERT_TRUE(w.page.applySetup());
        leftLeg = w.controller.nodeSetup();
        ASSERT_EQ(leftLeg.size(), 4U);
    }
    Workstation w(file);
    EXPECT_EQ(w.controller.nodeSetup().size(), 15U); // nobody chosen yet: the suit's own setup
    w.context.setCurrentPatient(patientId);
    EXPECT_EQ(w.controller.nodeSetup(), leftLeg);
    EXPECT_EQ(w.page.draftSetup(), leftLeg);
    EXPECT_FALSE(
        child<ui::BodyFigure>(w.page, "bodyFigure")->segmentLabel(Segment::ShankL).isEmpty());
    EXPECT_TRUE(
        child<ui::BodyFigure>(w.page, "bodyFigure")->segmentLabel(Segment::ShankR).isEmpty());
}

TEST(SensorSetupPage, LastCalibratedShowsTheWizardsCalibrationAsSoonAsItIsApplied) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    Workstation w(dir.filePath(QStringLiteral("calibrated.sqlite")));
    w.page.applyPreset(session::NodeSetupPreset::RightArm);
    ASSERT_TRUE(w.page.applySetup());
    const auto calibratedText = [&](Segment s) {
        const int row =
            child<ui::NodeStatusModel>(w.page, "sensorSetupModel")->rowOfNode(nodeOf(s));
        return child<ui::NodeStatusModel>(w.page, "sensorSetupModel")
            ->data(child<ui::NodeStatusModel>(w.page, "sensorSetupModel")
                       ->index(row, ui::NodeStatusModel::CalibratedColumn))
            .toString();
    };
    EXPECT_EQ(calibratedText(Segment::ForearmR), QStringLiteral("never"));

    // The wizard from the page's button; the magnetometers skipped, so that only the posture
    // calibration can make the column change.
    QTest::mouseClick(child<QPushButton>(w.page, "calibrateButton"), Qt::LeftButton);
    ui::CalibrationWizard* wizard = w.page.wizard();
    ASSERT_NE(wizard, nullptr);
    QSignalSpy applied(wizard, &ui::CalibrationWizard::calibrationApplied);
    const QDateTime before = QDateTime::currentDateTime();
    QTest::mouseClick(child<QPushButton>(wizard, "wizardSkip"), Qt::LeftButton);
    QTest::mouseClick(child<QPushButton>(wizard, "wizardStart"), Qt::LeftButton);
    ASSERT_TRUE(applied.wait(120000))
        << child<QLabel>(wizard, "wizardQuality")->text().toStdString();

    // The column shows when (to the minute), for the calibrated nodes only.
    const QString format = QStringLiteral("yyyy-MM-dd HH:mm");
    for (const Segment s :
         {Segment::Thorax, Segment::UpperArmR, Segment::ForearmR, Segment::HandR}) {
        const QDateTime shown = QDateTime::fromString(calibratedText(s), format);
        ASSERT_TRUE(shown.isValid()) << calibratedText(s).toStdString();
        EXPECT_GE(shown, QDateTime::fromString(before.toString(format), format));
        EXPECT_LE(shown, QDateTime::currentDateTime());
    }
    EXPECT_EQ(calibratedText(Segment::ThighL), QStringLiteral("never"));
}
