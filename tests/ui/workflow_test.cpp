// The whole workflow of a treatment session through the widgets of the main window, under Xvfb, on
// the simulated suit: create a patient, set up the suit (right-arm preset), run the calibration
// wizard to the end, record a 10 s pre-treatment session and a post-treatment one, find the
// session in the patient's list, replay it, compare the two and read the numbers from the table.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/session/app_settings.h"
#include "rehab/session/node_setup.h"
#include "rehab/session/report_data.h"
#include "rehab/session/session_controller.h"
#include "rehab/session/session_export.h"
#include "rehab/storage/database.h"
#include "rehab/ui/about_dialog.h"
#include "rehab/ui/calibration_wizard.h"
#include "rehab/ui/capture_page.h"
#include "rehab/ui/comparison_page.h"
#include "rehab/ui/main_window.h"
#include "rehab/ui/patient_dialog.h"
#include "rehab/ui/patients_page.h"
#include "rehab/ui/replay_page.h"
#include "rehab/ui/sensor_setup_page.h"
#include "rehab/ui/settings_dialog.h"
#include "simulated_workstation.h"
#include "test_charts.h"

#include <QAction>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QLocale>
#include <QPointer>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QValueAxis>
#include <gtest/gtest.h>
#include <memory>

using namespace rehab;
using test::child;
using test::series;

namespace {

constexpr int kWaitMs = 60000; // generous: a loaded 2-core machine, never a timed assertion

double readNumber(const QTableWidgetItem* item) {
    if (item == nullptr) {
        ADD_FAILURE() << "no table cell";
        return 0.0;
    }
    QString text = item->text();
    text.remove(u'+');
    text.remove(u'%');
    bool ok = false;
    const double value = QLocale().toDouble(text.trimmed(), &ok);
    EXPECT_TRUE(ok) << "not a number: " << text.toStdString();
    return value;
}

class WorkflowTest : public ::testing::Test {
protected:
    void SetUp() override {
        // The wizard and the recordings are timed on the samples' clock: 4x real time keeps the
        // test short without changing what is recorded.
        ASSERT_TRUE(m_workstation.open(4.0));
        m_database = m_workstation.database.get();
        m_settings = m_workstation.settings.get();
        m_controller = m_workstation.controller.get();
        m_window = m_workstation.window.get();
    }

    void TearDown() override { m_workstation.close(); }

    /// Waits for `seconds` more of session time (the newest frame's time on the stream's clock).
    bool waitSessionSeconds(double seconds) {
        const double from = m_controller->currentSessionTimeS().value_or(0.0);
        return QTest::qWaitFor(
            [&] { return m_controller->currentSessionTimeS().value_or(0.0) >= from + seconds; },
            kWaitMs);
    }

    /// Records a session of `kind` for `seconds` of session time with the toolbar's actions.
    std::int64_t record(storage::SessionKind kind, double seconds) {
        m_window->showPage(ui::WorkstationPage::Capture);
        ui::CapturePage* capture = child<ui::CapturePage>(m_window, "capturePage");
        QComboBox* kinds = child<QComboBox>(capture, "sessionKindCombo");
        const int index = kinds->findData(static_cast<int>(kind));
        EXPECT_GE(index, 0);
        kinds->setCurrentIndex(index);
        QSignalSpy sessions(&m_window->context(), &ui::WorkstationContext::sessionsChanged);
        EXPECT_TRUE(child<QAction>(m_window, "recordAction")->isEnabled());
        child<QAction>(m_window, "recordAction")->trigger();
        EXPECT_TRUE(m_controller->isRecording());
        EXPECT_EQ(child<QLabel>(m_window, "statusRecording")->text(), QStringLiteral("Recording"));
        // A marker half way, from the capture page's marker action (the M key).
        EXPECT_TRUE(waitSessionSeconds(seconds / 2));
        capture->markerAction()->trigger();
        EXPECT_TRUE(waitSessionSeconds(seconds / 2));
        child<QAction>(m_window, "stopAction")->trigger();
        EXPECT_FALSE(m_controller->isRecording());
        EXPECT_TRUE(sessions.count() > 0 || sessions.wait(kWaitMs));
        EXPECT_EQ(child<QLabel>(m_window, "statusRecording")->text(),
                  QStringLiteral("Not recording"));
        const auto stored = m_database->sessions().ofPatient(*m_window->currentPatientId());
        if (!stored || stored->empty()) {
            ADD_FAILURE() << "no session stored";
            return 0;
        }
        return stored->front().id; // newest first
    }

    rehab::testing::SimulatedWorkstation m_workstation;
    storage::Database* m_database = nullptr;
    session::AppSettings* m_settings = nullptr;
    session::SessionController* m_controller = nullptr;
    ui::MainWindow* m_window = nullptr;
};

} // namespace

TEST_F(WorkflowTest, PatientSetupCalibrationRecordingReplayAndComparison) {
    // 1. A new patient, through File > New patient and the (non-modal) dialog.
    child<QAction>(m_window, "newPatientAction")->trigger();
    ui::PatientsPage* patients = child<ui::PatientsPage>(m_window, "patientsPage");
    ASSERT_NE(patients, nullptr);
    QPointer<ui::PatientDialog> dialog = patients->patientDialog();
    ASSERT_FALSE(dialog.isNull());
    ASSERT_TRUE(dialog->isVisible());
    QTest::keyClicks(child<QLineEdit>(dialog, "clinicIdEdit"), QStringLiteral("WF-001"));
    QTest::keyClicks(child<QLineEdit>(dialog, "nameEdit"), QStringLiteral("Workflow Patient"));
    child<QDoubleSpinBox>(dialog, "heightEdit")->setValue(172.0); // centimetres, the default unit
    auto* buttons = dialog->findChild<QDialogButtonBox*>();
    ASSERT_NE(buttons, nullptr);
    QTest::mouseClick(buttons->button(QDialogButtonBox::Ok), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor([&] { return dialog.isNull() || !dialog->isVisible(); }, kWaitMs));
    ASSERT_TRUE(m_window->currentPatientId().has_value());
    const std::int64_t patientId = *m_window->currentPatientId();
    EXPECT_EQ(m_database->patients().get(patientId)->clinicId, QStringLiteral("WF-001"));

    // 2. The simulated suit on the right arm, through the Sensors page.
    ui::SensorSetupPage* setup = child<ui::SensorSetupPage>(m_window, "sensorSetupPage");
    ASSERT_NE(setup, nullptr);
    m_window->showPage(ui::WorkstationPage::Sensors);
    child<QComboBox>(setup, "presetCombo")
        ->setCurrentIndex(child<QComboBox>(setup, "presetCombo")
                              ->findData(static_cast<int>(session::NodeSetupPreset::RightArm)));
    QTest::mouseClick(child<QPushButton>(setup, "presetButton"), Qt::LeftButton);
    QTest::mouseClick(child<QPushButton>(setup, "applySetupButton"), Qt::LeftButton);
    ASSERT_EQ(m_controller->nodeSetup().size(), 4U); // thorax, upper arm, forearm, hand

    // 3. The calibration wizard: one Start runs every step to the end (a failed step is
    // repeated, as a clinician would; the sequence goes on from there).
    QTest::mouseClick(child<QPushButton>(setup, "calibrateButton"), Qt::LeftButton);
    ui::CalibrationWizard* wizard = setup->wizard();
    ASSERT_NE(wizard, nullptr);
    EXPECT_FALSE(wizard->isModal());
    QSignalSpy applied(wizard, &ui::CalibrationWizard::calibrationApplied);
    ASSERT_GE(wizard->steps().size(), 2U);
    ASSERT_TRUE(child<QPushButton>(wizard, "wizardStart")->isVisible());
    EXPECT_TRUE(rehab::testing::runCalibrationWizard(*wizard, kWaitMs, [&] {
        EXPECT_TRUE(child<QPushButton>(wizard, "wizardRepeat")->isVisible());
    }));
    ASSERT_EQ(wizard->state(), ui::CalibrationWizard::StepState::Finished)
        << child<QLabel>(wizard, "wizardQuality")->text().toStdString();
    ASSERT_TRUE(applied.count() == 1 || applied.wait(kWaitMs));
    EXPECT_EQ(wizard->state(), ui::CalibrationWizard::StepState::Finished);
    wizard->close();

    // 4. Record 10 s (pre-treatment), stop; then a post-treatment session to compare with.
    const std::int64_t preId = record(storage::SessionKind::PreTreatment, 10.0);
    ASSERT_GT(preId, 0);
    const std::int64_t postId = record(storage::SessionKind::PostTreatment, 6.0);
    ASSERT_GT(postId, 0);
    ASSERT_NE(preId, postId);
    const auto pre = m_database->sessions().get(preId);
    ASSERT_TRUE(pre.has_value());
    EXPECT_TRUE(pre->simulated);
    EXPECT_EQ(pre->kind, storage::SessionKind::PreTreatment);

    // 5. Find the session in the patient's list and replay it.
    m_window->showPage(ui::WorkstationPage::Patients);
    ASSERT_TRUE(QTest::qWaitFor([&] { return patients->sessions().size() == 2U; }, kWaitMs));
    EXPECT_EQ(child<QTableWidget>(patients, "sessionTable")->rowCount(), 2);
    ASSERT_TRUE(patients->selectSession(preId));
    ui::ReplayPage* replay = child<ui::ReplayPage>(m_window, "replayPage");
    ASSERT_NE(replay, nullptr);
    QSignalSpy loaded(replay, &ui::ReplayPage::sessionLoaded);
    ASSERT_TRUE(child<QPushButton>(patients, "replaySessionButton")->isEnabled());
    QTest::mouseClick(child<QPushButton>(patients, "replaySessionButton"), Qt::LeftButton);
    ASSERT_TRUE(loaded.count() > 0 || loaded.wait(kWaitMs));
    EXPECT_EQ(loaded.takeFirst().at(0).toLongLong(), preId);
    EXPECT_EQ(child<QTabWidget>(m_window, "pages")->currentWidget(), replay);
    // The stored frames span at least the 10 s of session time recorded (on the samples' clock;
    // the session's durationS counts wall time, a quarter of it at 4x), less two 10 ms frames:
    // the last frame is at the instant every node has reached, up to one period before the
    // newest sample, and the nodes' first samples differ by up to one period.
    // Stop follows the wait by a few event-loop turns: up to 0.5 s of wall time on a loaded
    // machine is 2 s of samples at 4x, hence the upper bound.
    EXPECT_GE(replay->durationS(), 9.98);
    EXPECT_LT(replay->durationS(), 12.0);
    replay->setPositionS(5.0);
    EXPECT_NEAR(replay->positionS(), 5.0, 1e-6);
    replay->setSpeed(4.0);
    QTest::mouseClick(child<QPushButton>(replay, "replayPlayButton"), Qt::LeftButton);
    ASSERT_TRUE(replay->isPlaying());
    ASSERT_TRUE(QTest::qWaitFor([&] { return replay->positionS() > 6.0; }, kWaitMs));
    replay->pause();

    // 6. Compare the two sessions (the latest pre/post pair) and read the table.
    m_window->showPage(ui::WorkstationPage::Compare);
    ui::ComparisonPage* compare = child<ui::ComparisonPage>(m_window, "comparisonPage");
    ASSERT_NE(compare, nullptr);
    QTest::mouseClick(child<QPushButton>(compare, "latestPairButton"), Qt::LeftButton);
    QTableWidget* table = child<QTableWidget>(compare, "comparisonTable");
    ASSERT_GT(table->rowCount(), 0)
        << child<QLabel>(compare, "comparisonStatus")->text().toStdString();
    const auto post = m_database->sessions().get(postId);
    ASSERT_TRUE(post.has_value());
    // Every stored range of the right elbow appears in the table as before, after and change,
    // to the table's 0.1 deg (0.05 either way, plus float noise).
    int elbowRow = -1;
    for (int row = 0; row < table->rowCount(); ++row) {
        if (table->item(row, ui::ComparisonPage::AngleColumn)->data(Qt::UserRole).toString() ==
            QStringLiteral("elbow_r_flexion")) {
            elbowRow = row;
        }
    }
    ASSERT_GE(elbowRow, 0) << "no right elbow row";
    const auto rangeOf = [](const storage::SessionRecord& session) {
        for (const auto& range : session.summaries) {
            if (range.channelName() == "elbow_r_flexion")
                return range.rangeDeg();
        }
        return -1.0;
    };
    const double beforeDeg = rangeOf(*pre);
    const double afterDeg = rangeOf(*post);
    ASSERT_GE(beforeDeg, 0.0);
    ASSERT_GE(afterDeg, 0.0);
    constexpr double kTableToleranceDeg = 0.051;
    EXPECT_NEAR(readNumber(table->item(elbowRow, ui::ComparisonPage::BeforeRangeColumn)), beforeDeg,
                kTableToleranceDeg);
    EXPECT_NEAR(readNumber(table->item(elbowRow, ui::ComparisonPage::AfterRangeColumn)), afterDeg,
                kTableToleranceDeg);
    EXPECT_NEAR(readNumber(table->item(elbowRow, ui::ComparisonPage::ChangeDegColumn)),
                afterDeg - beforeDeg, 2 * kTableToleranceDeg);
    // The elbow flexes in the simulated circuit: its range is a real movement, not noise.
    EXPECT_GT(beforeDeg, 20.0);
    EXPECT_TRUE(
        child<QLabel>(compare, "comparisonSimulated")->isVisible()); // simulated data says so

    // 7. Every time of a recorded session runs from its own start (Record is 0), as the window's
    // recording clock does, although the suit had been streaming for a while before each Record.
    // The bounds: the pre-treatment session holds 10-12 s of session time (see step 5), its marker
    // was set after 5 s of it (up to 2 s later on a loaded machine at 4x).
    const auto markers = m_database->recordings().markers(preId);
    ASSERT_TRUE(markers.has_value());
    ASSERT_EQ(markers->size(), 1U);
    EXPECT_GE(markers->front().timeS, 5.0);
    EXPECT_LT(markers->front().timeS, 7.5);
    const auto raw = m_database->recordings().info(preId);
    ASSERT_TRUE(raw.has_value() && !raw->empty());
    for (const auto& node : *raw) {
        EXPECT_GE(node.firstTimeS, 0.0);
        EXPECT_LT(node.firstTimeS, 0.1) << "node " << node.nodeId;
        EXPECT_LT(node.lastTimeS, 12.0) << "node " << node.nodeId;
    }
    // Compare's curves and their axis.
    child<QComboBox>(compare, "curveChannelCombo")
        ->setCurrentIndex(child<QComboBox>(compare, "curveChannelCombo")
                              ->findData(QStringLiteral("elbow_r_flexion")));
    // The curves are read off the window's thread.
    ASSERT_TRUE(QTest::qWaitFor([&] { return !compare->readingCharts(); }, 30000));
    for (const QLineSeries* curve :
         {series<QLineSeries>(compare, "comparisonCurveChart", "beforeCurve"),
          series<QLineSeries>(compare, "comparisonCurveChart", "afterCurve")}) {
        ASSERT_GT(curve->count(), 100);
        EXPECT_GE(curve->at(0).x(), 0.0);
        EXPECT_LT(curve->at(0).x(), 0.1);
        EXPECT_LT(curve->at(curve->count() - 1).x(), 12.0);
    }
    const auto timeAxes =
        series<QLineSeries>(compare, "comparisonCurveChart", "beforeCurve")->attachedAxes();
    ASSERT_FALSE(timeAxes.isEmpty());
    auto* timeAxis = qobject_cast<QValueAxis*>(timeAxes.front());
    ASSERT_NE(timeAxis, nullptr);
    EXPECT_EQ(timeAxis->min(), 0.0);
    EXPECT_LT(timeAxis->max(), 12.0);
    // The report's curves and marker times.
    session::ReportRequest request;
    request.sessionId = preId;
    request.compareSessionId = postId;
    const auto content = session::assembleReportContent(*m_database, request);
    ASSERT_TRUE(content.has_value()) << content.error().message;
    ASSERT_EQ(content->session.markers.size(), 1U);
    EXPECT_NEAR(content->session.markers.front().timeS, markers->front().timeS, 1e-9);
    ASSERT_FALSE(content->session.curves.empty());
    for (const auto* reported : {&content->session, &*content->after}) {
        for (const auto& curve : reported->curves) {
            ASSERT_FALSE(curve.timeS.empty());
            EXPECT_LT(curve.timeS.front(), 0.1) << curve.channel.toStdString();
            EXPECT_LT(curve.timeS.back(), 12.0) << curve.channel.toStdString();
        }
    }
    // The files: the angles CSV's time_s and the raw recording's times.
    const QString csvPath = m_workstation.dir.filePath(QStringLiteral("pre-angles.csv"));
    session::SessionExportOptions options;
    options.format = reporting::ExportFormat::AnglesCsv;
    const auto written = session::exportSession(*m_database, preId, csvPath, options);
    ASSERT_TRUE(written.has_value()) << written.error().message;
    QFile csv(csvPath);
    ASSERT_TRUE(csv.open(QIODevice::ReadOnly | QIODevice::Text));
    const QStringList lines = QString::fromUtf8(csv.readAll()).split(u'\n', Qt::SkipEmptyParts);
    int timeColumn = -1;
    std::vector<double> times;
    for (const QString& line : lines) {
        if (line.startsWith(u'#'))
            continue;
        const QStringList cells = line.split(u',');
        if (timeColumn < 0) {
            timeColumn = static_cast<int>(cells.indexOf(QStringLiteral("time_s")));
            ASSERT_GE(timeColumn, 0) << line.toStdString();
            continue;
        }
        bool ok = false;
        times.push_back(cells.value(timeColumn).toDouble(&ok));
        ASSERT_TRUE(ok) << line.toStdString();
    }
    ASSERT_GT(times.size(), 500U);
    EXPECT_GE(times.front(), 0.0);
    EXPECT_LT(times.front(), 0.1);
    EXPECT_GE(times.back(), 9.9);
    EXPECT_LT(times.back(), 12.0);
    const auto recording = session::rawRecordingOfSession(*m_database, preId, false);
    ASSERT_TRUE(recording.has_value()) << recording.error().message;
    ASSERT_FALSE(recording->samples.empty());
    EXPECT_LT(recording->samples.front().sample.timeS, 0.1);
}

TEST_F(WorkflowTest, TheShellListsShortcutsShowsStatusAndRemembersItsLayout) {
    // Record, stop and marker have keys, sit in the menus or toolbar and in Help > Keyboard
    // shortcuts; so do the settings.
    const QList<QAction*> shortcuts = m_window->shortcutActions();
    ui::CapturePage* capture = child<ui::CapturePage>(m_window, "capturePage");
    for (QAction* action : {capture->recordAction(), capture->stopAction(), capture->markerAction(),
                            child<QAction>(m_window, "settingsAction")}) {
        EXPECT_FALSE(action->shortcut().isEmpty()) << action->text().toStdString();
        EXPECT_TRUE(shortcuts.contains(action)) << action->text().toStdString();
        EXPECT_FALSE(action->toolTip().isEmpty()) << action->text().toStdString();
    }
    EXPECT_EQ(child<QAction>(m_window, "settingsAction")->shortcut(),
              QKeySequence(Qt::CTRL | Qt::Key_Comma));
    child<QAction>(m_window, "shortcutsAction")->trigger();
    ASSERT_NE(m_window->shortcutsDialog(), nullptr);
    EXPECT_FALSE(m_window->shortcutsDialog()->isModal());
    EXPECT_EQ(child<QTableWidget>(m_window->shortcutsDialog(), "shortcutTable")->rowCount(),
              shortcuts.size());

    // Settings and About open without blocking the window (capture goes on).
    child<QAction>(m_window, "settingsAction")->trigger();
    ASSERT_NE(m_window->settingsDialog(), nullptr);
    EXPECT_FALSE(m_window->settingsDialog()->isModal());
    child<QAction>(m_window, "aboutAction")->trigger();
    ASSERT_NE(m_window->aboutDialog(), nullptr);
    EXPECT_FALSE(m_window->aboutDialog()->isModal());
    EXPECT_TRUE(m_window->aboutDialog()->text().contains(ui::AboutDialog::version()));

    // The status bar: the source (simulated, and it says so), the database, the recording state.
    EXPECT_TRUE(
        child<QLabel>(m_window, "statusSource")->text().contains(QStringLiteral("simulated")));
    // The database by its file name; the full path in the tooltip.
    EXPECT_TRUE(child<QLabel>(m_window, "statusDatabase")
                    ->text()
                    .contains(QFileInfo(m_database->filePath()).fileName()));
    EXPECT_FALSE(child<QLabel>(m_window, "statusDatabase")
                     ->text()
                     .contains(QFileInfo(m_database->filePath()).absolutePath()));
    EXPECT_TRUE(
        child<QLabel>(m_window, "statusDatabase")->toolTip().contains(m_database->filePath()));
    EXPECT_EQ(child<QLabel>(m_window, "statusRecording")->text(), QStringLiteral("Not recording"));

    // Every dock and toolbar has an objectName, without which QMainWindow cannot save its place.
    const auto docks = m_window->findChildren<QDockWidget*>();
    ASSERT_FALSE(docks.isEmpty());
    for (const QDockWidget* dock : docks)
        EXPECT_FALSE(dock->objectName().isEmpty()) << dock->windowTitle().toStdString();
    for (const QToolBar* toolBar : m_window->findChildren<QToolBar*>())
        EXPECT_FALSE(toolBar->objectName().isEmpty()) << toolBar->windowTitle().toStdString();

    // A hidden dock and a new size survive closing and reopening the window.
    QDockWidget* dock = docks.front();
    const QString dockName = dock->objectName();
    dock->hide();
    m_window->resize(1100, 700);
    QCoreApplication::processEvents();
    const QSize closedSize = m_window->size();
    m_window->close(); // saves the layout into the settings file
    m_workstation.window.reset();
    m_workstation.window =
        std::make_unique<ui::MainWindow>(*m_controller, *m_database, *m_settings);
    m_window = m_workstation.window.get();
    m_window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window));
    auto* reopened = m_window->findChild<QDockWidget*>(dockName);
    ASSERT_NE(reopened, nullptr);
    EXPECT_FALSE(reopened->isVisible());
    EXPECT_EQ(m_window->size(), closedSize);
    // And from the file itself, as the next start of the program reads it.
    EXPECT_FALSE(session::AppSettings(m_settings->filePath()).windowState().isEmpty());
}
