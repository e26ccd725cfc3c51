// The replay page on a session stored through the recording writer (a simulated elbow exercise
// with two markers): it opens from the context's replay request, lists the markers, a click on a
// marker moves the 3D skeleton and the chart's cursor together to the marker's time, scrubbing and
// playing move them on, and the page labels the session as simulated.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/motion_simulator.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"
#include "rehab/ui/angle_chart.h"
#include "rehab/ui/replay_page.h"
#include "rehab/ui/skeleton_view.h"
#include "rehab/ui/workstation_context.h"
#include "test_widgets.h"

#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <Qt3DRender/QRenderCaptureReply>
#include <gtest/gtest.h>

using namespace rehab;
using motion::Segment;
using test::child;

namespace {

constexpr int kLoadTimeoutMs = 60000; // a busy machine: the batch run itself takes well under 1 s
constexpr int kCaptureTimeoutMs = 20000;

int bonePixels(const QImage& image) {
    const QColor bone = ui::SkeletonView::boneColor();
    int count = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            const int d = std::abs(c.hsvHue() - bone.hsvHue());
            count += c.hsvHue() >= 0 && std::min(d, 360 - d) <= 15 && c.hsvSaturation() > 120 &&
                             c.value() > 60
                         ? 1
                         : 0;
        }
    }
    return count;
}

QImage captureOnce(ui::SkeletonView& view) {
    std::unique_ptr<Qt3DRender::QRenderCaptureReply> reply(view.requestCapture());
    if (!reply->isComplete()) {
        QSignalSpy completed(reply.get(), &Qt3DRender::QRenderCaptureReply::completed);
        if (!completed.wait(kCaptureTimeoutMs)) {
            return {};
        }
    }
    return reply->image();
}

/// Two captures: the first after a change may still show the previous frame (SkeletonView docs).
QImage capture(ui::SkeletonView& view, const char* name) {
    QImage image = captureOnce(view);
    if (!image.isNull()) {
        image = captureOnce(view);
    }
    image.save(
        QDir::temp().filePath(QStringLiteral("rehab_replay_%1.png").arg(QLatin1String(name))));
    return image;
}

int differentPixels(const QImage& a, const QImage& b) {
    int count = 0;
    for (int y = 0; y < std::min(a.height(), b.height()); ++y) {
        for (int x = 0; x < std::min(a.width(), b.width()); ++x) {
            count += a.pixel(x, y) != b.pixel(x, y) ? 1 : 0;
        }
    }
    return count;
}

class ReplayPageTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        m_path = m_dir.filePath(QStringLiteral("replay.sqlite"));
        auto db = storage::Database::open(m_path);
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_database = std::move(*db);
        storage::PatientRecord patient;
        patient.clinicId = QStringLiteral("R-7");
        patient.displayName = QStringLiteral("Replay Test");
        patient.heightM = 1.80;
        auto id = m_database->patients().add(patient);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        m_patientId = *id;
        storeSession();

        // The page needs a controller for the context only; it never streams here.
        m_controller = std::make_unique<session::SessionController>(
            std::make_unique<acquisition::SimulatedSuit>(
                acquisition::SimulatedSuitConfig::fullBody()),
            1.80);
        m_context = std::make_unique<ui::WorkstationContext>(*m_controller, *m_database);
        m_page = std::make_unique<ui::ReplayPage>(*m_context);
        m_page->resize(1100, 700);
        m_page->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(m_page.get()));
    }

    void TearDown() override {
        m_page.reset();
        m_context.reset();
        m_controller.reset();
        m_database.reset();
    }

    /// 8 s of right-elbow flexion (0-120 deg every 4 s) of a full suit, stored like a live
    /// recording, with markers at 2.0 s and 5.0 s after the start.
    void storeSession() {
        motion::SimulatedRecordingParams params;
        params.simulator.exercise = motion::Exercise::ElbowFlexion;
        params.simulator.heightM = 1.80;
        params.exerciseDurationS = 8.0;
        const auto simulated = motion::simulateRecording(params);
        storage::SessionRecord header;
        header.patientId = m_patientId;
        header.startedAtUtc = QDateTime::currentDateTimeUtc();
        header.exercise = QStringLiteral("Elbow flexion");
        header.sourceDescription = QStringLiteral("Simulated sensor suit");
        header.simulated = true;
        header.sampleRateHz = simulated.raw.sampleRateHz;
        for (const auto& node : simulated.raw.nodes) {
            const auto name = motion::segmentName(node.segment);
            header.nodes.push_back({node.id,
                                    QStringLiteral("sim-%1").arg(node.id),
                                    QString::fromUtf8(name.data(), qsizetype(name.size())),
                                    {},
                                    {}});
        }
        storage::RecordingWriter writer(storage::ConnectionSettings::sqlite(m_path));
        auto id = writer.start(header);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        writer.addSamples(simulated.raw.samples);
        m_startS = simulated.raw.startTimeS();
        writer.addMarker(m_startS + 5.0, QStringLiteral("second lift"));
        writer.addMarker(m_startS + 2.0, QStringLiteral("first lift"));
        ASSERT_TRUE(writer.finish(simulated.raw.endTimeS() - m_startS, {}).has_value());
        m_sessionId = *id;
    }

    bool openAndWait() {
        QSignalSpy loaded(m_page.get(), &ui::ReplayPage::sessionLoaded);
        m_context->requestReplay(m_sessionId);
        return loaded.count() > 0 || loaded.wait(kLoadTimeoutMs);
    }

    QTemporaryDir m_dir;
    QString m_path;
    std::unique_ptr<storage::Database> m_database;
    std::int64_t m_patientId = 0;
    std::int64_t m_sessionId = 0;
    double m_startS = 0.0;
    std::unique_ptr<session::SessionController> m_controller;
    std::unique_ptr<ui::WorkstationContext> m_context;
    std::unique_ptr<ui::ReplayPage> m_page;
};

} // namespace

TEST_F(ReplayPageTest, OpensTheRequestedSessionAndListsItsMarkers) {
    ASSERT_TRUE(openAndWait());
    const session::SessionTimeline* timeline = m_page->timeline();
    ASSERT_NE(timeline, nullptr);
    EXPECT_EQ(timeline->sessionId, m_sessionId);
    EXPECT_DOUBLE_EQ(timeline->subjectHeightM, 1.80); // the patient's height sizes the skeleton
    // 8 s of exercise; 0.05 s: the first and last frames lie within a sample period or two
    // (10 ms each) of the recording's ends.
    EXPECT_NEAR(m_page->durationS(), 8.0, 0.05);
    EXPECT_TRUE(child<ui::SkeletonView>(m_page, "replaySkeletonView")->hasSkeleton());
    EXPECT_TRUE(child<QLabel>(m_page, "replaySimulatedBadge")->isVisible());
    EXPECT_FALSE(child<QLabel>(m_page, "replaySimulatedBadge")->text().isEmpty());

    ASSERT_EQ(child<QListWidget>(m_page, "replayMarkerList")->count(), 2);
    // In time order, with their time from the start.
    EXPECT_TRUE(child<QListWidget>(m_page, "replayMarkerList")
                    ->item(0)
                    ->text()
                    .contains(QStringLiteral("first lift")));
    EXPECT_TRUE(child<QListWidget>(m_page, "replayMarkerList")
                    ->item(0)
                    ->text()
                    .contains(QStringLiteral("00:02.0")));
    EXPECT_TRUE(child<QListWidget>(m_page, "replayMarkerList")
                    ->item(1)
                    ->text()
                    .contains(QStringLiteral("second lift")));
    // The widest-moving angles are ticked: the exercise's elbow is one of them.
    const auto channels = child<ui::AngleChart>(m_page, "replayAngleChart")->channels();
    EXPECT_NE(std::find(channels.begin(), channels.end(), motion::AngleChannel::ElbowRFlexion),
              channels.end());
    // Not the plane of elevation: a direction, which swings through its circle near the vertical.
    for (const motion::AngleChannel c : channels) {
        EXPECT_NE(motion::angleChannelInfo(c).kind, motion::AngleKind::PlaneOfElevation)
            << motion::angleChannelInfo(c).name;
    }
}

TEST_F(ReplayPageTest, AMarkerClickMovesTheSkeletonAndTheCursorTogether) {
    ASSERT_TRUE(openAndWait());
    const QImage atStart = capture(*child<ui::SkeletonView>(m_page, "replaySkeletonView"), "start");
    ASSERT_FALSE(atStart.isNull());
    ASSERT_GT(bonePixels(atStart), 500);

    // Click the second marker in the list like a user.
    QListWidget* list = child<QListWidget>(m_page, "replayMarkerList");
    const QRect itemRect = list->visualItemRect(list->item(1));
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, itemRect.center());
    // 0.01 s: the position is the marker's time exactly, shown to the slider's 1/100 s.
    EXPECT_NEAR(m_page->positionS(), 5.0, 0.01);
    ASSERT_TRUE(m_page->displayedFrameTimeS().has_value());
    // The skeleton shows the frame at the marker (within one 100 Hz frame period) ...
    EXPECT_NEAR(*m_page->displayedFrameTimeS() - m_page->timeline()->startS(), 5.0, 0.011);
    // ... and the chart's cursor stands at exactly that frame's time, inside the visible window.
    ASSERT_TRUE(child<ui::AngleChart>(m_page, "replayAngleChart")->cursorTimeS().has_value());
    EXPECT_DOUBLE_EQ(*child<ui::AngleChart>(m_page, "replayAngleChart")->cursorTimeS(),
                     *m_page->displayedFrameTimeS() - m_page->timeline()->startS());
    EXPECT_LE(child<ui::AngleChart>(m_page, "replayAngleChart")->visibleFromS(), 5.0);
    EXPECT_GE(child<ui::AngleChart>(m_page, "replayAngleChart")->visibleToS(), 5.0);
    EXPECT_EQ(child<QSlider>(m_page, "replaySlider")->value(), 500);
    // The page as a whole, for a human to look at (the 3D area is a native window: blank here).
    m_page->grab().save(QDir::temp().filePath(QStringLiteral("rehab_replay_page.png")));

    // The elbow flexes 0-120 deg every 4 s: at 5 s it is in another pose than at 0 s, and the
    // picture shows it.
    const QImage atMarker =
        capture(*child<ui::SkeletonView>(m_page, "replaySkeletonView"), "marker");
    ASSERT_FALSE(atMarker.isNull());
    EXPECT_GT(bonePixels(atMarker), 500);
    // 200 pixels: a forearm and hand moved by tens of degrees change far more; the same frame
    // drawn twice changes none.
    EXPECT_GT(differentPixels(atStart, atMarker), 200);

    // Scrubbing with the slider moves both again.
    child<QSlider>(m_page, "replaySlider")->setValue(150);
    EXPECT_NEAR(m_page->positionS(), 1.5, 1e-9);
    EXPECT_DOUBLE_EQ(*child<ui::AngleChart>(m_page, "replayAngleChart")->cursorTimeS(),
                     *m_page->displayedFrameTimeS() - m_page->timeline()->startS());
    EXPECT_NEAR(*child<ui::AngleChart>(m_page, "replayAngleChart")->cursorTimeS(), 1.5, 0.011);
}

TEST_F(ReplayPageTest, PlaysAtTheChosenSpeedAndStopsAtTheEnd) {
    ASSERT_TRUE(openAndWait());
    child<QComboBox>(m_page, "replaySpeedCombo")
        ->setCurrentIndex(child<QComboBox>(m_page, "replaySpeedCombo")->findData(4.0));
    EXPECT_DOUBLE_EQ(m_page->speed(), 4.0);
    m_page->setSpeed(10.0); // clamped to the fastest offered
    EXPECT_DOUBLE_EQ(m_page->speed(), 4.0);
    m_page->setPositionS(6.0);
    QSignalSpy moved(m_page.get(), &ui::ReplayPage::positionChanged);
    child<QPushButton>(m_page, "replayPlayButton")->click();
    EXPECT_TRUE(m_page->isPlaying());
    // No timing assertion: wait until the replay has reached the end and stopped by itself.
    ASSERT_TRUE(QTest::qWaitFor([&] { return !m_page->isPlaying(); }, 20000));
    EXPECT_GT(moved.count(), 0);
    EXPECT_DOUBLE_EQ(m_page->positionS(), m_page->durationS());
    EXPECT_DOUBLE_EQ(*child<ui::AngleChart>(m_page, "replayAngleChart")->cursorTimeS(),
                     *m_page->displayedFrameTimeS() - m_page->timeline()->startS());
}

TEST_F(ReplayPageTest, ListsThePatientsSessionsAndReportsAMissingOne) {
    m_context->setCurrentPatient(m_patientId);
    // The session list is read off the GUI thread.
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return child<QComboBox>(m_page, "replaySessionCombo")->count() == 1; }, 10000));
    EXPECT_TRUE(child<QPushButton>(m_page, "replayOpenButton")->isEnabled());
    QSignalSpy loaded(m_page.get(), &ui::ReplayPage::sessionLoaded);
    child<QPushButton>(m_page, "replayOpenButton")->click();
    ASSERT_TRUE(loaded.count() > 0 || loaded.wait(kLoadTimeoutMs));

    QSignalSpy failed(m_page.get(), &ui::ReplayPage::loadFailed);
    QSignalSpy errors(m_context.get(), &ui::WorkstationContext::errorRaised);
    m_page->openSession(987654);
    // Read on the page's worker thread: the failure arrives queued.
    ASSERT_TRUE(failed.count() == 1 || failed.wait(kLoadTimeoutMs));
    ASSERT_EQ(failed.count(), 1);
    EXPECT_TRUE(failed.front().front().toString().contains(QStringLiteral("987654")));
    EXPECT_EQ(errors.count(), 1);
    // What was shown stays.
    EXPECT_NE(m_page->timeline(), nullptr);
}

// The session list is read off the GUI thread, so the page can be shown before it arrives (a
// loaded machine, right after a recording). It must then open the newest session when the list
// comes, as it does when the list is there first (ui.walkthrough found the page left empty).
TEST_F(ReplayPageTest, ShownBeforeTheSessionListArrivesItOpensTheNewestWhenItDoes) {
    m_page->hide();
    QSignalSpy loaded(m_page.get(), &ui::ReplayPage::sessionLoaded);
    m_context->setCurrentPatient(m_patientId); // asks for the list; the answer comes queued
    ASSERT_EQ(child<QComboBox>(m_page, "replaySessionCombo")->count(), 0);
    m_page->show(); // before the answer: nothing to open yet
    ASSERT_TRUE(loaded.count() > 0 || loaded.wait(kLoadTimeoutMs));
    EXPECT_EQ(loaded.front().front().toLongLong(), m_sessionId);
    EXPECT_NEAR(m_page->durationS(), 8.0, 0.05);
}
