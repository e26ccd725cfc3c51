// The live capture page on the simulated suit: it draws several angle curves and the range bars,
// shows the node status, and records a session into a temporary database with markers (the M key
// and the button) and a pause, which the stored session shows as "pause"/"resume" markers with no
// samples and no angles stored in between. The range bars on their own: a value outside its
// Table 1 range turns its row to the warning colour.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/units.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/ui/angle_chart.h"
#include "rehab/ui/capture_page.h"
#include "rehab/ui/range_bars.h"
#include "rehab/ui/target_range_dialog.h"
#include "rehab/ui/workstation_context.h"
#include "test_widgets.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <gtest/gtest.h>

using namespace rehab;
using motion::AngleChannel;
using test::child;

namespace {

constexpr int kWaitMs = 20000; // generous: a busy machine; every wait ends on a condition

class CapturePageTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        auto db = storage::Database::open(m_dir.filePath(QStringLiteral("capture.sqlite")));
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_database = std::move(*db);
        storage::PatientRecord patient;
        patient.clinicId = QStringLiteral("C-1");
        patient.displayName = QStringLiteral("Capture Test");
        patient.heightM = 1.72;
        auto id = m_database->patients().add(patient);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        m_patientId = *id;

        auto config = acquisition::SimulatedSuitConfig::fullBody();
        config.simulator.exercise = motion::Exercise::ElbowFlexion;
        m_controller = std::make_unique<session::SessionController>(
            std::make_unique<acquisition::SimulatedSuit>(config), 1.75);
        m_context = std::make_unique<ui::WorkstationContext>(*m_controller, *m_database);
        m_page = std::make_unique<ui::CapturePage>(*m_context);
        m_page->resize(1200, 800);
        m_page->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(m_page.get()));
        m_controller->start();
        m_context->setCurrentPatient(m_patientId);
    }

    void TearDown() override {
        m_page.reset();
        m_context.reset();
        m_controller.reset();
        m_database.reset();
    }

    bool waitForFrames(std::uint64_t frames) {
        const std::uint64_t target = m_page->displayedFrameCount() + frames;
        return QTest::qWaitFor([&] { return m_page->displayedFrameCount() >= target; }, kWaitMs);
    }

    /// Waits until the session clock has moved on by `seconds` from now.
    bool waitSessionSeconds(double seconds) {
        const double from = m_controller->currentSessionTimeS().value_or(0.0);
        return QTest::qWaitFor(
            [&] { return m_controller->currentSessionTimeS().value_or(0.0) >= from + seconds; },
            kWaitMs);
    }

    QTemporaryDir m_dir;
    std::unique_ptr<storage::Database> m_database;
    std::int64_t m_patientId = 0;
    std::unique_ptr<session::SessionController> m_controller;
    std::unique_ptr<ui::WorkstationContext> m_context;
    std::unique_ptr<ui::CapturePage> m_page;
};

} // namespace

TEST_F(CapturePageTest, DrawsSeveralCurvesTheRangeBarsAndTheNodeStatus) {
    EXPECT_DOUBLE_EQ(m_controller->subjectHeightM(), 1.72); // sized from the patient
    child<ui::AngleChannelPicker>(m_page, "captureChannelPicker")
        ->setCheckedChannels(
            {AngleChannel::ElbowRFlexion, AngleChannel::ElbowLFlexion, AngleChannel::KneeRFlexion});
    ASSERT_TRUE(waitForFrames(20));
    const auto channels = child<ui::AngleChart>(m_page, "captureAngleChart")->channels();
    ASSERT_EQ(channels.size(), 3u);
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            return child<ui::AngleChart>(m_page, "captureAngleChart")
                           ->points(AngleChannel::ElbowRFlexion)
                           .size() > 10 &&
                   child<ui::AngleChart>(m_page, "captureAngleChart")
                           ->points(AngleChannel::KneeRFlexion)
                           .size() > 10;
        },
        kWaitMs));
    EXPECT_EQ(child<ui::RangeBars>(m_page, "rangeBars")->channels(), channels);
    EXPECT_TRUE(std::isfinite(
        child<ui::RangeBars>(m_page, "rangeBars")->valueDeg(AngleChannel::ElbowRFlexion)));
    EXPECT_FALSE(child<QLabel>(m_page, "nodeStatusLabel")->text().isEmpty());
    EXPECT_TRUE(child<QLabel>(m_page, "nodeStatusLabel")->text().contains(QStringLiteral("15")))
        << child<QLabel>(m_page, "nodeStatusLabel")->text().toStdString();
    // Before recording, pause and marker do nothing and say so by being disabled.
    EXPECT_FALSE(m_page->pauseAction()->isEnabled());
    EXPECT_FALSE(m_page->markerAction()->isEnabled());
}

TEST_F(CapturePageTest, TheSimulatedPatientsReachIsSetOnThePage) {
    // Shown for the simulated suit (how far its motion goes is the engine's test); the suit
    // follows the spin box.
    auto* suit = qobject_cast<acquisition::SimulatedSuit*>(&m_controller->source());
    ASSERT_NE(suit, nullptr);
    ASSERT_TRUE(child<QSpinBox>(m_page, "simulatedReachSpin")->isVisible());
    EXPECT_EQ(child<QSpinBox>(m_page, "simulatedReachSpin")->value(), 100);
    child<QSpinBox>(m_page, "simulatedReachSpin")->setValue(60);
    EXPECT_DOUBLE_EQ(suit->reach(), 0.6);
    EXPECT_FALSE(child<QSpinBox>(m_page, "simulatedReachSpin")->toolTip().isEmpty());
}

TEST_F(CapturePageTest, RecordsWithMarkersAndAPauseIntoTheDatabase) {
    ASSERT_TRUE(waitForFrames(5));
    ASSERT_TRUE(m_page->recordAction()->isEnabled());
    m_page->recordAction()->trigger();
    ASSERT_TRUE(m_controller->isRecording());
    EXPECT_TRUE(m_page->recordingLabel()->text().contains(QStringLiteral("REC")));
    ASSERT_TRUE(waitSessionSeconds(1.0));

    // Marker 1 with the M key, as a clinician would press it.
    m_page->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(m_page.get()));
    QSignalSpy markers(m_controller.get(), &session::SessionController::markerAdded);
    QTest::keyClick(m_page.get(), Qt::Key_M);
    ASSERT_EQ(markers.count(), 1);
    const double marker1S = markers.at(0).at(0).toDouble();
    ASSERT_TRUE(waitSessionSeconds(0.5));

    // Pause with the button, let a second of session time pass, resume.
    auto* pauseButton = m_page->findChild<QToolButton*>(QStringLiteral("pauseButton"));
    ASSERT_NE(pauseButton, nullptr);
    pauseButton->click();
    ASSERT_TRUE(m_controller->isPaused());
    EXPECT_TRUE(m_page->recordingLabel()->text().contains(QStringLiteral("PAUSED")));
    const double pausedAtS = m_controller->recordingTimeS().value_or(0.0);
    ASSERT_TRUE(waitSessionSeconds(1.0));
    pauseButton->click();
    ASSERT_FALSE(m_controller->isPaused());
    const double resumedAtS = m_controller->recordingTimeS().value_or(0.0);

    // Marker 2 with its button, then half a second more, and stop.
    ASSERT_TRUE(waitSessionSeconds(0.3));
    auto* markerButton = m_page->findChild<QToolButton*>(QStringLiteral("markerButton"));
    ASSERT_NE(markerButton, nullptr);
    markerButton->click();
    ASSERT_EQ(markers.count(), 2);
    const double marker2S = markers.at(1).at(0).toDouble();
    ASSERT_TRUE(waitSessionSeconds(0.5));
    // The page lists both markers and the pause.
    EXPECT_EQ(child<QListWidget>(m_page, "captureMarkerList")->count(), 4);
    m_page->stopAction()->trigger();
    ASSERT_FALSE(m_controller->isRecording());

    const auto sessions = m_database->sessions().ofPatient(m_patientId);
    ASSERT_TRUE(sessions.has_value());
    ASSERT_EQ(sessions->size(), 1u);
    const std::int64_t id = sessions->front().id;
    EXPECT_TRUE(sessions->front().simulated);
    EXPECT_EQ(sessions->front().nodes.size(), 15u);

    const auto stored = m_database->recordings().markers(id);
    ASSERT_TRUE(stored.has_value()) << stored.error().message;
    ASSERT_EQ(stored->size(), 4u);
    std::vector<storage::Marker> byTime = *stored;
    std::sort(byTime.begin(), byTime.end(),
              [](const auto& a, const auto& b) { return a.timeS < b.timeS; });
    EXPECT_EQ(byTime[0].label, QStringLiteral("Marker 1"));
    EXPECT_EQ(byTime[1].label, QLatin1String(session::SessionController::kPauseMarkerLabel));
    EXPECT_EQ(byTime[2].label, QLatin1String(session::SessionController::kResumeMarkerLabel));
    EXPECT_EQ(byTime[3].label, QStringLiteral("Marker 2"));
    // Markers carry the session time of the frame shown when they were set (1 us: stored as
    // microseconds).
    EXPECT_NEAR(byTime[0].timeS, marker1S, 1e-6);
    EXPECT_NEAR(byTime[3].timeS, marker2S, 1e-6);
    // 0.1 s: the page read the session time a display frame or so before or after the controller
    // stored the pause markers.
    EXPECT_NEAR(byTime[1].timeS, pausedAtS, 0.1);
    EXPECT_NEAR(byTime[2].timeS, resumedAtS, 0.1);

    // Nothing stored while paused: no raw sample and no angle frame inside the pause (0.1 s in
    // from each end: samples already queued when the pause began may still land right at it).
    const double quietFrom = byTime[1].timeS + 0.1;
    const double quietTo = byTime[2].timeS - 0.1;
    ASSERT_GT(quietTo, quietFrom);
    const auto samples = m_database->recordings().rawSamples(id, 1);
    ASSERT_TRUE(samples.has_value()) << samples.error().message;
    ASSERT_FALSE(samples->empty());
    bool sampleInPause = false;
    bool sampleAfterPause = false;
    for (const auto& s : *samples) {
        sampleInPause = sampleInPause || (s.sample.timeS > quietFrom && s.sample.timeS < quietTo);
        sampleAfterPause = sampleAfterPause || s.sample.timeS > byTime[2].timeS + 0.1;
    }
    EXPECT_FALSE(sampleInPause);
    EXPECT_TRUE(sampleAfterPause) << "recording went on after the pause";
    const auto angles = m_database->recordings().angleSeries(id, QStringLiteral("elbow_r_flexion"));
    ASSERT_TRUE(angles.has_value()) << angles.error().message;
    ASSERT_FALSE(angles->timeS.empty());
    for (const double t : angles->timeS) {
        EXPECT_FALSE(t > quietFrom && t < quietTo) << "angle frame stored at " << t;
    }
    // And the store sees the pause as a gap of the raw samples.
    const auto gaps = m_database->recordings().gaps(id);
    ASSERT_TRUE(gaps.has_value()) << gaps.error().message;
    EXPECT_TRUE(std::any_of(gaps->begin(), gaps->end(), [&](const storage::RecordingGap& g) {
        return g.fromS <= quietFrom && g.toS >= quietTo;
    }));
}

TEST_F(CapturePageTest, ATargetRangeSetFromThePageShadesTheCurveAndFlagsTheBar) {
    // The headline angle is the right elbow (AAOS normal 0-150 deg); the simulated elbow exercise
    // bends it well past 60 deg. A target of 0-60 deg, set through the page's button and dialog
    // as a clinician would, becomes the curve's band and the range bar's limit.
    ASSERT_EQ(
        static_cast<AngleChannel>(child<QComboBox>(m_page, "angleCombo")->currentData().toInt()),
        AngleChannel::ElbowRFlexion);
    bool dialogSeen = false;
    QTimer::singleShot(0, m_page.get(), [&] {
        auto* dialog = qobject_cast<ui::TargetRangeDialog*>(QApplication::activeModalWidget());
        if (dialog == nullptr) {
            return;
        }
        dialogSeen = true;
        try { // no exception may leave a Qt event handler; child() has recorded the failure
            child<QDoubleSpinBox>(dialog, "targetMinSpin")->setValue(0.0);
            child<QDoubleSpinBox>(dialog, "targetMaxSpin")->setValue(60.0);
            child<QPushButton>(dialog, "setTargetButton")->click();
        } catch (const test::MissingChild&) {
        }
        dialog->reject();
    });
    child<QPushButton>(m_page, "targetRangeButton")->click(); // returns when the dialog closes
    ASSERT_TRUE(dialogSeen);
    const auto band =
        child<ui::AngleChart>(m_page, "captureAngleChart")->bandDeg(AngleChannel::ElbowRFlexion);
    ASSERT_TRUE(band.has_value());
    EXPECT_NEAR(band->second, 60.0, 1e-9);
    EXPECT_TRUE(child<ui::AngleChart>(m_page, "captureAngleChart")
                    ->bandIsTarget(AngleChannel::ElbowRFlexion));
    // Wait for the simulated elbow to pass the target by more than the 3 deg tolerance.
    EXPECT_TRUE(QTest::qWaitFor(
        [&] {
            return child<ui::RangeBars>(m_page, "rangeBars")
                ->isOutOfRange(AngleChannel::ElbowRFlexion);
        },
        kWaitMs));
    EXPECT_GT(child<ui::RangeBars>(m_page, "rangeBars")->valueDeg(AngleChannel::ElbowRFlexion),
              63.0);
}

TEST(RangeBars, TurnsARowToTheWarningColourOutsideTheNormalRange) {
    ui::RangeBars bars;
    bars.resize(400, 60);
    bars.setChannels({AngleChannel::ElbowRFlexion, AngleChannel::KneeRFlexion});
    motion::AngleValues values{};
    values.fill(std::nan(""));
    // Elbow inside its Table 1 range; knee 30 deg past its upper limit (far beyond the 3 deg
    // tolerance).
    const auto& knee = motion::angleChannelInfo(AngleChannel::KneeRFlexion);
    values[motion::index(AngleChannel::ElbowRFlexion)] = motion::degToRad(45.0);
    values[motion::index(AngleChannel::KneeRFlexion)] = knee.limitMaxRad + motion::degToRad(30.0);
    bars.setValues(values);
    EXPECT_FALSE(bars.isOutOfRange(AngleChannel::ElbowRFlexion));
    EXPECT_TRUE(bars.isOutOfRange(AngleChannel::KneeRFlexion));
    EXPECT_NEAR(bars.valueDeg(AngleChannel::ElbowRFlexion), 45.0, 1e-9);

    const QImage image = bars.grab().toImage();
    const auto countColour = [&](const QRect& row, const QColor& colour) {
        int count = 0;
        for (int y = row.top(); y <= row.bottom() && y < image.height(); ++y) {
            for (int x = row.left(); x <= row.right() && x < image.width(); ++x) {
                count += image.pixelColor(x, y) == colour ? 1 : 0;
            }
        }
        return count;
    };
    const QRect elbowRow = bars.rowRect(AngleChannel::ElbowRFlexion);
    const QRect kneeRow = bars.rowRect(AngleChannel::KneeRFlexion);
    // The value marker (5 px wide, the row's height) and the value text are drawn in the row's
    // colour: dozens of pixels; none of the other colour.
    EXPECT_GT(countColour(elbowRow, ui::RangeBars::normalColor()), 20);
    EXPECT_EQ(countColour(elbowRow, ui::RangeBars::warningColor()), 0);
    EXPECT_GT(countColour(kneeRow, ui::RangeBars::warningColor()), 20);
    EXPECT_EQ(countColour(kneeRow, ui::RangeBars::normalColor()), 0);

    bars.clearValues();
    EXPECT_FALSE(bars.isOutOfRange(AngleChannel::KneeRFlexion));
    EXPECT_TRUE(std::isnan(bars.valueDeg(AngleChannel::KneeRFlexion)));
}
