// The workstation as a user meets it: the main window under Xvfb, driven by the simulated suit. It
// checks that the skeleton is drawn and moves, that a patient can be created through the dialog,
// and that a recording becomes a session in the list, labelled as simulated.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/units.h"
#include "rehab/session/app_settings.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"
#include "rehab/ui/angle_chart.h"
#include "rehab/ui/comparison_page.h"
#include "rehab/ui/main_window.h"
#include "rehab/ui/message_log.h"
#include "rehab/ui/patient_dialog.h"
#include "rehab/ui/patients_page.h"
#include "rehab/ui/skeleton_view.h"
#include "test_widgets.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <Qt3DRender/QRenderCaptureReply>
#include <cstdio>
#include <functional>
#include <gtest/gtest.h>

using namespace rehab;
using test::child;

namespace {

/// Pixels whose hue and saturation match the bone colour; lighting changes brightness, not hue.
QImage boneMask(const QImage& image) {
    const QColor bone = ui::SkeletonView::boneColor();
    QImage mask(image.size(), QImage::Format_Grayscale8);
    mask.fill(0);
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            const int hueDistance = std::abs(c.hsvHue() - bone.hsvHue());
            if (c.hsvHue() >= 0 && std::min(hueDistance, 360 - hueDistance) <= 15 &&
                c.hsvSaturation() > 120 && c.value() > 60) {
                mask.setPixel(x, y, 255);
            }
        }
    }
    return mask;
}

int countSet(const QImage& mask) {
    int count = 0;
    for (int y = 0; y < mask.height(); ++y) {
        const uchar* line = mask.constScanLine(y);
        for (int x = 0; x < mask.width(); ++x) {
            count += line[x] != 0 ? 1 : 0;
        }
    }
    return count;
}

int countDifferent(const QImage& a, const QImage& b) {
    int count = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            count += a.pixelColor(x, y) != b.pixelColor(x, y) ? 1 : 0;
        }
    }
    return count;
}

QImage capture(ui::SkeletonView& view) {
    Qt3DRender::QRenderCaptureReply* reply = view.requestCapture();
    if (reply == nullptr) {
        return {};
    }
    QSignalSpy completed(reply, &Qt3DRender::QRenderCaptureReply::completed);
    const bool ok = completed.wait(10000);
    QImage image = ok ? reply->image() : QImage();
    delete reply;
    return image;
}

class MainWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        auto db = storage::Database::open(m_dir.filePath(QStringLiteral("test.sqlite")));
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_database = std::move(*db);
        auto config = acquisition::SimulatedSuitConfig::fullBody();
        config.simulator.exercise = motion::Exercise::ElbowFlexion;
        m_controller = std::make_unique<session::SessionController>(
            std::make_unique<acquisition::SimulatedSuit>(config), 1.75);
        m_window = std::make_unique<ui::MainWindow>(*m_controller, *m_database);
        m_window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
        m_controller->start();
    }

    void TearDown() override {
        m_window.reset();
        m_controller.reset();
        m_database.reset();
    }

    /// Waits until the window has drawn `frames` more frames of the live pose.
    bool waitForFrames(std::uint64_t frames) {
        const std::uint64_t target = m_window->displayedFrameCount() + frames;
        return QTest::qWaitFor([&] { return m_window->displayedFrameCount() >= target; }, 15000);
    }

    QTemporaryDir m_dir;
    std::unique_ptr<storage::Database> m_database;
    std::unique_ptr<session::SessionController> m_controller;
    std::unique_ptr<ui::MainWindow> m_window;
};

} // namespace

TEST_F(MainWindowTest, AStatusMessageHasRoomBesideThePermanentLabelsAt1280Pixels) {
    // Issue 20: status messages were cut, the permanent labels (a database's full path among
    // them) taking the room. At 1280 px a typical message (an export's destination) must fit in
    // what they leave: the bar's width less every permanent label and 16 px of spacing per label.
    m_window->resize(1280, 800);
    QCoreApplication::processEvents();
    QStatusBar* bar = m_window->statusBar();
    int taken = 0;
    for (QLabel* label :
         {child<QLabel>(m_window, "statusSource"), child<QLabel>(m_window, "statusDatabase"),
          child<QLabel>(m_window, "statusClinician"), child<QLabel>(m_window, "statusRecording")}) {
        taken += label->sizeHint().width() + 16;
    }
    const QString message =
        QStringLiteral("Exported to /home/physio/RehabMotion/exports/DEMO-1_2026-12-21_post.csv");
    EXPECT_LE(bar->fontMetrics().horizontalAdvance(message), bar->width() - taken)
        << "permanent labels take " << taken << " of " << bar->width() << " px";
    std::printf("[ status   ] permanent labels %d px of %d; the message needs %d px\n", taken,
                bar->width(), bar->fontMetrics().horizontalAdvance(message));
    EXPECT_TRUE(
        child<QLabel>(m_window, "statusDatabase")->toolTip().contains(m_database->filePath()));
}

TEST_F(MainWindowTest, StatusMessagesThatWentByCanBeReadAgainInTheMessageList) {
    QStatusBar* bar = m_window->statusBar();
    const QDateTime before = QDateTime::currentDateTime().addSecs(-1);
    // A message a user causes: File > Export report with no session chosen.
    child<QTabWidget>(m_window, "pages")->setCurrentIndex(0);
    QAction* report = m_window->findChild<QAction*>(QStringLiteral("exportReportAction"));
    ASSERT_NE(report, nullptr);
    report->trigger();
    const QString chooseFirst = bar->currentMessage();
    ASSERT_FALSE(chooseFirst.isEmpty());
    // One longer than the bar, gone after a millisecond: wait until the bar has cleared it.
    QString longMessage;
    for (int i = 0; i < 12; ++i) {
        longMessage +=
            QStringLiteral("Part %1 of a long status message that the bar cuts. ").arg(i);
    }
    longMessage = longMessage.trimmed();
    QSignalSpy changed(bar, &QStatusBar::messageChanged);
    bar->showMessage(longMessage, 1);
    ASSERT_TRUE(QTest::qWaitFor([&] { return bar->currentMessage().isEmpty(); }, 10000));
    // The same message shown twice in a row is listed once.
    bar->showMessage(longMessage, 1);
    ASSERT_TRUE(QTest::qWaitFor([&] { return bar->currentMessage().isEmpty(); }, 10000));
    const QDateTime after = QDateTime::currentDateTime().addSecs(1);

    // Once the message has gone, the status bar's button is there (a message covers it, and it
    // takes none of the room the messages need) and opens the list: newest first, each whole
    // with its time.
    ASSERT_TRUE(child<QToolButton>(m_window, "messagesButton")->isVisible());
    QTest::mouseClick(child<QToolButton>(m_window, "messagesButton"), Qt::LeftButton);
    ui::MessageLogDialog* dialog = m_window->messageLogDialog();
    ASSERT_NE(dialog, nullptr);
    ASSERT_TRUE(QTest::qWaitForWindowExposed(dialog));
    QTableWidget* table = child<QTableWidget>(dialog, "messageLogTable");
    ASSERT_GE(table->rowCount(), 2);
    EXPECT_EQ(table->item(0, 1)->text(), longMessage);
    EXPECT_EQ(table->item(1, 1)->text(), chooseFirst);
    for (int row = 0; row < 2; ++row) {
        const QTime shown =
            QTime::fromString(table->item(row, 0)->text(), QStringLiteral("HH:mm:ss"));
        ASSERT_TRUE(shown.isValid()) << table->item(row, 0)->text().toStdString();
        EXPECT_GE(shown, before.time());
        EXPECT_LE(shown, after.time());
    }
    // View > Messages raises the same list; a new message appears in it at once.
    child<QAction>(m_window, "messagesAction")->trigger();
    EXPECT_EQ(m_window->messageLogDialog(), dialog);
    const int rows = table->rowCount();
    bar->showMessage(QStringLiteral("Another message"), 5000);
    EXPECT_EQ(table->rowCount(), rows + 1);
    EXPECT_EQ(table->item(0, 1)->text(), QStringLiteral("Another message"));
    // Clear empties it.
    QTest::mouseClick(child<QPushButton>(dialog, "messageLogClearButton"), Qt::LeftButton);
    EXPECT_EQ(table->rowCount(), 0);
    // The list keeps the last kCapacity messages of the run, dropping the oldest.
    for (std::size_t i = 0; i < ui::MessageLog::kCapacity + 5; ++i) {
        bar->showMessage(QStringLiteral("Message %1").arg(i), 5000);
    }
    EXPECT_EQ(table->rowCount(), static_cast<int>(ui::MessageLog::kCapacity));
    EXPECT_EQ(table->item(0, 1)->text(),
              QStringLiteral("Message %1").arg(ui::MessageLog::kCapacity + 4));
    EXPECT_EQ(table->item(table->rowCount() - 1, 1)->text(), QStringLiteral("Message 5"));
}

TEST_F(MainWindowTest, DrawsTheLiveSkeletonAndItMoves) {
    ASSERT_TRUE(waitForFrames(5));
    const auto elbowNowRad = [&] {
        const auto frame = m_controller->output()->latestFrame();
        return frame ? frame->anglesRad[motion::index(motion::AngleChannel::ElbowRFlexion)] : 0.0;
    };
    const double firstElbowRad = elbowNowRad();
    const QImage first = capture(*child<ui::SkeletonView>(m_window, "captureSkeletonView"));
    ASSERT_FALSE(first.isNull());
    // The elbows flex 0-120 deg every 4 s. Wait for the pose to change by 30 deg rather than for a
    // fixed time: the motion is symmetric, so two instants a fixed time apart can show one pose.
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return std::abs(elbowNowRad() - firstElbowRad) > motion::degToRad(30.0); }, 15000));
    ASSERT_TRUE(waitForFrames(2));
    const QImage second = capture(*child<ui::SkeletonView>(m_window, "captureSkeletonView"));
    ASSERT_FALSE(second.isNull());
    first.save(QDir::temp().filePath(QStringLiteral("rehab_main_window_first.png")));
    second.save(QDir::temp().filePath(QStringLiteral("rehab_main_window_second.png")));

    const QImage maskA = boneMask(first);
    const QImage maskB = boneMask(second);
    // 500 pixels: a 1.75 m figure at 3.5 m fills a few hundred pixels of height in a view of at
    // least 480x360, and its 16 bones cover thousands of pixels; an empty scene has none.
    EXPECT_GT(countSet(maskA), 500);
    EXPECT_GT(countSet(maskB), 500);
    // 100 pixels: two forearms moving by 30 deg or more change far more than that, while
    // rendering the same pose twice changes none.
    EXPECT_GT(countDifferent(maskA, maskB), 100);
}

TEST_F(MainWindowTest, ShowsTheAngleCurveAndLabelsSimulatedData) {
    ASSERT_TRUE(waitForFrames(10));
    EXPECT_GT(child<ui::AngleChart>(m_window, "captureAngleChart")->pointCount(), 10);
    bool labelled = false;
    for (const QLabel* label : m_window->findChildren<QLabel*>()) {
        labelled = labelled || label->text().contains(QStringLiteral("SIMULATED DATA"));
    }
    EXPECT_TRUE(labelled);
}

TEST_F(MainWindowTest, CreatesAPatientRecordsASessionAndListsIt) {
    EXPECT_FALSE(child<QAction>(m_window, "recordAction")->isEnabled()); // no patient yet

    // The dialog opens without blocking (the live view goes on); fill it in like a user, first
    // with a mistake.
    child<QAction>(m_window, "newPatientAction")->trigger();
    ui::PatientDialog* dialog = child<ui::PatientsPage>(m_window, "patientsPage")->patientDialog();
    ASSERT_NE(dialog, nullptr);
    ASSERT_TRUE(dialog->isVisible());
    child<QLineEdit>(dialog, "nameEdit")->setText(QStringLiteral("Ada Example"));
    child<QDoubleSpinBox>(dialog, "heightEdit")->setValue(168.0); // centimetres, the default unit
    dialog->accept(); // no clinic id: refused, the dialog stays open with the reason
    EXPECT_TRUE(dialog->isVisible());
    EXPECT_FALSE(child<QLabel>(dialog, "patientDialogError")->text().isEmpty());
    EXPECT_FALSE(dialog->fieldErrorLabel(storage::PatientField::ClinicId)->isHidden());
    child<QLineEdit>(dialog, "clinicIdEdit")->setText(QStringLiteral("P-0001"));
    dialog->accept();
    EXPECT_FALSE(dialog->isVisible());
    ASSERT_EQ(child<QComboBox>(m_window, "patientCombo")->count(), 1);
    EXPECT_TRUE(child<QComboBox>(m_window, "patientCombo")
                    ->currentText()
                    .contains(QStringLiteral("P-0001")));
    EXPECT_DOUBLE_EQ(m_controller->subjectHeightM(), 1.68);
    ASSERT_TRUE(child<QAction>(m_window, "recordAction")->isEnabled());

    child<QAction>(m_window, "recordAction")->trigger();
    ASSERT_TRUE(m_controller->isRecording());
    EXPECT_FALSE(child<QComboBox>(m_window, "patientCombo")->isEnabled());
    ASSERT_TRUE(QTest::qWaitFor([&] { return m_controller->recordingElapsedS() > 2.0; }, 10000));
    child<QAction>(m_window, "stopAction")->trigger();
    EXPECT_FALSE(m_controller->isRecording());

    // The patient's sessions are read again off the GUI thread: the row's ranges follow Stop.
    QTableWidget* table =
        child<QTableWidget>(child<ui::PatientsPage>(m_window, "patientsPage"), "sessionTable");
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            return table->rowCount() == 1 && table->item(0, ui::PatientsPage::RangesColumn)
                                                 ->text()
                                                 .contains(QStringLiteral("elbow"));
        },
        10000));
    EXPECT_EQ(table->item(0, ui::PatientsPage::DataColumn)->text(), QStringLiteral("Simulated"));

    const auto sessions = m_database->sessions().ofPatient(*m_window->currentPatientId());
    ASSERT_TRUE(sessions.has_value());
    ASSERT_EQ(sessions->size(), 1u);
    EXPECT_TRUE(sessions->front().simulated);
    EXPECT_GE(sessions->front().durationS, 2.0);
}

namespace {

/// A patient stored directly and chosen in the window.
std::int64_t addAndSelectPatient(storage::Database& database, ui::MainWindow& window,
                                 const QString& clinicId) {
    storage::PatientRecord patient;
    patient.clinicId = clinicId;
    patient.displayName = QStringLiteral("Quinn Quit");
    patient.heightM = 1.70;
    const auto id = database.patients().add(patient);
    EXPECT_TRUE(id.has_value()) << id.error().message;
    window.context().notifyPatientsChanged();
    EXPECT_TRUE(window.selectPatient(id.value_or(0)));
    return id.value_or(0);
}

/// A complete session of `kind` with the right elbow's range, `measuredS` seconds at 100 Hz.
std::int64_t addSession(storage::Database& database, std::int64_t patientId,
                        storage::SessionKind kind, const QDateTime& startedAtUtc, double measuredS,
                        double elbowMaxDeg) {
    storage::SessionRecord record;
    record.patientId = patientId;
    record.startedAtUtc = startedAtUtc;
    record.durationS = measuredS;
    record.kind = kind;
    record.sampleRateHz = 100.0;
    motion::AngleSummary elbow;
    elbow.channel = motion::AngleChannel::ElbowRFlexion;
    elbow.sampleCount = static_cast<std::int64_t>(measuredS * 100.0);
    elbow.minRad = motion::degToRad(5.0);
    elbow.maxRad = motion::degToRad(elbowMaxDeg);
    record.ranges.push_back(elbow);
    const auto id = database.sessions().add(record);
    EXPECT_TRUE(id.has_value()) << id.error().message;
    return id.value_or(0);
}

} // namespace

TEST_F(MainWindowTest, QuittingWhileRecordingAsksAndStopAndSaveKeepsTheSummary) {
    const std::int64_t patientId =
        addAndSelectPatient(*m_database, *m_window, QStringLiteral("P-QUIT"));
    child<QAction>(m_window, "recordAction")->trigger();
    ASSERT_TRUE(m_controller->isRecording());
    // 2 s of the simulated suit's own clock (the frames' times), not of the wall clock.
    const double from = m_controller->currentSessionTimeS().value_or(0.0);
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return m_controller->currentSessionTimeS().value_or(0.0) > from + 2.0; }, 30000));

    // File > Quit (Ctrl+Q) asks instead of quitting; "Keep recording" goes on recording.
    auto* quit = m_window->findChild<QAction*>(QStringLiteral("quitAction"));
    ASSERT_NE(quit, nullptr);
    // The platform's Quit key (Ctrl+Q on Linux desktops; the offscreen platform may bind none).
    EXPECT_EQ(quit->shortcut(), QKeySequence(QKeySequence::Quit));
    quit->trigger();
    QPointer<QMessageBox> question = m_window->quitQuestion();
    ASSERT_FALSE(question.isNull());
    ASSERT_TRUE(question->isVisible());
    EXPECT_TRUE(m_window->isVisible());
    auto* keep = question->findChild<QPushButton*>(QStringLiteral("keepRecordingButton"));
    ASSERT_NE(keep, nullptr);
    QTest::mouseClick(keep, Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor([&] { return question.isNull() || !question->isVisible(); }));
    EXPECT_TRUE(m_controller->isRecording());
    EXPECT_TRUE(m_window->isVisible());

    // Closing the window asks again; "Stop and save" stores the session with its ranges and
    // closes.
    EXPECT_FALSE(m_window->close());
    question = m_window->quitQuestion();
    ASSERT_FALSE(question.isNull());
    auto* stop = question->findChild<QPushButton*>(QStringLiteral("stopAndSaveButton"));
    ASSERT_NE(stop, nullptr);
    QTest::mouseClick(stop, Qt::LeftButton);
    EXPECT_FALSE(m_controller->isRecording());
    ASSERT_TRUE(QTest::qWaitFor([&] { return !m_window->isVisible(); }));
    const auto sessions = m_database->sessions().ofPatient(patientId);
    ASSERT_TRUE(sessions.has_value());
    ASSERT_EQ(sessions->size(), 1U);
    EXPECT_EQ(sessions->front().status, storage::SessionStatus::Complete);
    std::int64_t elbowFrames = 0;
    for (const auto& summary : sessions->front().summaries) {
        if (summary.channelName() == "elbow_r_flexion")
            elbowFrames = summary.sampleCount;
    }
    EXPECT_GE(elbowFrames, 150); // 2 s at 100 Hz, less the first frames' start-up
}

TEST_F(MainWindowTest, ARecoveredSessionIsAnnouncedSummarisedAndNotPickedAsTheLatestPair) {
    const std::int64_t patientId =
        addAndSelectPatient(*m_database, *m_window, QStringLiteral("P-REC"));
    const QDateTime day = QDateTime(QDate(2026, 3, 2), QTime(9, 0), Qt::UTC);
    const std::int64_t pre =
        addSession(*m_database, patientId, storage::SessionKind::PreTreatment, day, 20.0, 80.0);
    const std::int64_t post = addSession(
        *m_database, patientId, storage::SessionKind::PostTreatment, day.addDays(7), 20.0, 110.0);
    // Newer, but 1 s long: not a basis for a comparison.
    addSession(*m_database, patientId, storage::SessionKind::PreTreatment, day.addDays(8), 1.0,
               60.0);
    // Newest: a post-treatment recording whose writer went away unfinished (interrupted, no
    // summary yet), with 5 s of the elbow going 10-100 deg.
    std::int64_t interrupted = 0;
    {
        storage::SessionRecord header;
        header.patientId = patientId;
        header.startedAtUtc = day.addDays(9);
        header.kind = storage::SessionKind::PostTreatment;
        header.sampleRateHz = 100.0;
        storage::RecordingWriter writer(m_database->settings());
        const auto id = writer.start(header);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        interrupted = *id;
        std::vector<storage::AngleFrame> frames;
        for (int i = 0; i <= 500; ++i) {
            storage::AngleFrame frame;
            frame.timeS = i / 100.0;
            frame.anglesRad[motion::index(motion::AngleChannel::ElbowRFlexion)] =
                motion::degToRad(10.0 + 90.0 * i / 500.0);
            frames.push_back(frame);
        }
        writer.addAngleFrames(frames);
        ASSERT_TRUE(writer.flush().has_value());
    } // destroyed without finish(): interrupted
    ASSERT_EQ(m_database->sessions().get(interrupted)->status, storage::SessionStatus::Interrupted);

    // The next start of the program: the database recovers it, the window says so.
    m_window.reset();
    const QString file = m_database->filePath();
    m_database.reset();
    auto reopened = storage::Database::open(file);
    ASSERT_TRUE(reopened.has_value()) << reopened.error().message;
    m_database = std::move(*reopened);
    ASSERT_EQ(m_database->recoveredSessionIds(), std::vector<std::int64_t>{interrupted});
    m_window = std::make_unique<ui::MainWindow>(*m_controller, *m_database);
    m_window->show();
    ASSERT_TRUE(QTest::qWaitFor([&] {
        return m_window->recoveryMessage() != nullptr && m_window->recoveryMessage()->isVisible();
    }));
    EXPECT_TRUE(m_window->recoveryMessage()->informativeText().contains(QStringLiteral("P-REC")));
    EXPECT_TRUE(
        m_window->recoveryMessage()->informativeText().contains(QStringLiteral("2026-03-11")));
    const auto recovered = m_database->sessions().get(interrupted);
    ASSERT_TRUE(recovered.has_value());
    EXPECT_EQ(recovered->status, storage::SessionStatus::Interrupted);
    bool elbow = false;
    for (const auto& summary : recovered->summaries) {
        if (summary.channelName() != "elbow_r_flexion")
            continue;
        elbow = true;
        EXPECT_EQ(summary.sampleCount, 501);
        // Stored as float32 degrees: 1e-3 deg covers the rounding.
        EXPECT_NEAR(summary.minDeg().value_or(0.0), 10.0, 1e-3);
        EXPECT_NEAR(summary.maxDeg().value_or(0.0), 100.0, 1e-3);
    }
    EXPECT_TRUE(elbow);

    // Compare's latest pair passes over the interrupted and the 1 s session.
    ASSERT_TRUE(m_window->selectPatient(patientId));
    m_window->showPage(ui::WorkstationPage::Compare);
    ui::ComparisonPage* compare = child<ui::ComparisonPage>(m_window, "comparisonPage");
    QTest::mouseClick(child<QPushButton>(compare, "latestPairButton"), Qt::LeftButton);
    EXPECT_EQ(child<QComboBox>(compare, "beforeSessionCombo")->currentData().toLongLong(), pre);
    EXPECT_EQ(child<QComboBox>(compare, "afterSessionCombo")->currentData().toLongLong(), post);
    EXPECT_TRUE(
        child<QLabel>(compare, "comparisonStatus")->text().contains(QStringLiteral("left out")))
        << child<QLabel>(compare, "comparisonStatus")->text().toStdString();
}

namespace {

/// Saves the layout of a window made larger than its screen by more than any minimum size of the
/// window could be (a monitor's layout), after `arrange` (e.g. a dock opened wide); returns the
/// screen's available size.
QSize saveLayoutLargerThanTheScreen(session::SessionController& controller,
                                    storage::Database& database, session::AppSettings& settings,
                                    const std::function<void(ui::MainWindow&)>& arrange) {
    ui::MainWindow saved(controller, database, settings);
    const QSize available = saved.screen()->availableGeometry().size();
    saved.resize(available + QSize(800, 600));
    saved.show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&saved));
    EXPECT_GT(saved.width(), available.width() + 400); // the platform let it be that large
    arrange(saved);
    EXPECT_TRUE(saved.close());
    EXPECT_FALSE(settings.windowGeometry().isEmpty());
    return available;
}

} // namespace

// A layout saved on a larger screen (a monitor, then the laptop alone) comes back no larger than
// the screen the window opens on: restoreGeometry() alone brought a window saved 1308 px wide
// back 1308 px wide on a 1280 px screen.
TEST_F(MainWindowTest, ALayoutSavedOnALargerScreenComesBackWithinThisOne) {
    m_window.reset();
    session::AppSettings settings(m_dir.filePath(QStringLiteral("layout.conf")));
    const QSize available =
        saveLayoutLargerThanTheScreen(*m_controller, *m_database, settings, [](ui::MainWindow&) {});
    ui::MainWindow again(*m_controller, *m_database, settings);
    again.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&again));
    EXPECT_LE(again.width(), available.width());
    EXPECT_LE(again.height(), available.height());
}

// The same with the Sensors dock open and dragged wide: its restored width made the window need
// 1308 px on a 1280 px screen. The window fits, the dock still shown.
TEST_F(MainWindowTest, TheSensorsDockSavedWideComesBackWithinThisScreen) {
    m_window.reset();
    session::AppSettings settings(m_dir.filePath(QStringLiteral("dock.conf")));
    const QSize available = saveLayoutLargerThanTheScreen(
        *m_controller, *m_database, settings, [](ui::MainWindow& saved) {
            auto* dock = saved.findChild<QDockWidget*>(QStringLiteral("sensorsDock"));
            ASSERT_NE(dock, nullptr);
            dock->show();
            saved.resizeDocks({dock}, {700}, Qt::Horizontal);
            ASSERT_TRUE(QTest::qWaitFor([&] { return dock->width() >= 600; }, 10000));
        });
    ui::MainWindow again(*m_controller, *m_database, settings);
    again.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&again));
    auto* dock = again.findChild<QDockWidget*>(QStringLiteral("sensorsDock"));
    ASSERT_NE(dock, nullptr);
    EXPECT_TRUE(dock->isVisible());
    EXPECT_LE(again.width(), available.width());
    EXPECT_LE(again.minimumSizeHint().width(), available.width());
    EXPECT_LE(again.height(), available.height());
}

TEST_F(MainWindowTest, WithTheSensorsDockShownTheWindowStillFitsTheScreen) {
    // Opening View > Sensors must not push the window past a 1280 px screen.
    m_window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
    const QSize available = m_window->screen()->availableGeometry().size();
    auto* dock = m_window->findChild<QDockWidget*>(QStringLiteral("sensorsDock"));
    ASSERT_NE(dock, nullptr);
    dock->toggleViewAction()->trigger();
    ASSERT_TRUE(QTest::qWaitFor([&] { return dock->isVisible(); }, 10000));
    QCoreApplication::processEvents();
    EXPECT_LE(m_window->minimumSizeHint().width(), available.width());
    EXPECT_LE(m_window->width(), available.width());
}
