// The Compare page on sessions with known ranges, stored through the recording writer in a
// temporary SQLite database: the numbers read from the table are the known ranges, changes and
// published normal ranges (AAOS); the bar chart has before / after / normal for every angle that
// moved; the curves are the stored series; the trend has one point per session; the latest pre/post
// pair is found (and its absence said); simulated data is labelled; a comparison requested through
// the context is shown; the left/right table puts each motion's affected side next to the
// unaffected one (the reference), with the numbers the stored ranges give.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/normative_ranges.h"
#include "rehab/motion/range_of_motion.h"
#include "rehab/motion/units.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"
#include "rehab/ui/comparison_page.h"
#include "rehab/ui/eliding_combo_box.h"
#include "rehab/ui/workstation_context.h"
#include "test_charts.h"

#include <QBarSet>
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDateTimeAxis>
#include <QDir>
#include <QHeaderView>
#include <QHorizontalBarSeries>
#include <QLabel>
#include <QLineSeries>
#include <QLocale>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <tuple>

using namespace rehab;
using motion::AngleChannel;
using test::child;
using test::series;

namespace {

// The table shows one decimal, so a number read back is within half a step of the true value
// (plus float noise far below that).
constexpr double kTableToleranceDeg = 0.05 + 1e-9;
constexpr double kFrameRateHz = 50.0;
constexpr double kDurationS = 8.0;

struct KnownSession {
    storage::SessionKind kind = storage::SessionKind::Baseline;
    bool simulated = false;
    QDateTime startUtc;
    double elbowMinDeg = 0.0;
    double elbowMaxDeg = 0.0;
    double shoulderMinDeg = 0.0;
    double shoulderMaxDeg = 0.0;
};

/// The displayed number back as a double ("+12.3" and the locale's decimal point).
double readNumber(const QTableWidgetItem* item) {
    QString text = item->text();
    text.remove(u'+');
    bool ok = false;
    const double value = QLocale().toDouble(text, &ok);
    EXPECT_TRUE(ok) << "not a number: " << text.toStdString();
    return value;
}

class ComparisonPageTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        m_path = m_dir.filePath(QStringLiteral("compare.sqlite"));
        auto db = storage::Database::open(m_path);
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_database = std::move(*db);
        m_controller = std::make_unique<session::SessionController>(
            std::make_unique<acquisition::SimulatedSuit>(
                acquisition::SimulatedSuitConfig::fullBody()),
            1.75);
        m_context = std::make_unique<ui::WorkstationContext>(*m_controller, *m_database);
        storage::PatientRecord patient;
        patient.clinicId = QStringLiteral("P-0900");
        patient.displayName = QStringLiteral("Gina Example");
        patient.heightM = 1.66;
        auto id = m_database->patients().add(patient);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        m_patientId = *id;
    }

    void TearDown() override {
        m_page.reset();
        m_context.reset();
        m_controller.reset();
        m_database.reset();
    }

    /// Records a session through the writer: the elbow and shoulder follow sines between the known
    /// extremes (reached exactly at t = 1 s and 3 s of each 4 s cycle); only those two channels get
    /// a summary, as a recording of those joints would.
    /// `protocol`: the recording protocol's steps (session clock); empty: recorded without one.
    std::int64_t record(const KnownSession& known,
                        const std::vector<storage::ProtocolStep>& protocol = {}) {
        storage::SessionRecord header;
        header.patientId = m_patientId;
        header.startedAtUtc = known.startUtc;
        header.kind = known.kind;
        header.exercise = QStringLiteral("Elbow and shoulder flexion");
        header.sourceDescription =
            known.simulated ? QStringLiteral("Simulated sensor suit") : QStringLiteral("Nodes");
        header.simulated = known.simulated;
        header.sampleRateHz = kFrameRateHz;
        for (const storage::ProtocolStep& step : protocol) {
            header.protocol.push_back({step.movement, std::nullopt, std::nullopt});
        }
        storage::RecordingWriter writer(storage::ConnectionSettings::sqlite(m_path));
        auto id = writer.start(header);
        EXPECT_TRUE(id.has_value()) << (id ? "" : id.error().message);
        if (!id) {
            return 0;
        }
        motion::RangeAccumulator ranges;
        std::vector<storage::AngleFrame> frames;
        const auto frameCount = static_cast<int>(kDurationS * kFrameRateHz);
        for (int i = 0; i < frameCount; ++i) {
            storage::AngleFrame frame;
            frame.timeS = i / kFrameRateHz;
            const double phase = std::sin(2.0 * std::numbers::pi * frame.timeS / 4.0);
            const auto between = [phase](double lo, double hi) {
                return motion::degToRad(lo + (hi - lo) * (0.5 + 0.5 * phase));
            };
            frame.anglesRad[motion::index(AngleChannel::ElbowRFlexion)] =
                between(known.elbowMinDeg, known.elbowMaxDeg);
            frame.anglesRad[motion::index(AngleChannel::ShoulderRFlexion)] =
                between(known.shoulderMinDeg, known.shoulderMaxDeg);
            ranges.add(frame.anglesRad);
            frames.push_back(frame);
        }
        writer.addAngleFrames(frames);
        if (!protocol.empty()) {
            writer.setProtocolSteps(protocol);
        }
        const std::vector<motion::AngleSummary> summaries = {
            ranges.summary(AngleChannel::ElbowRFlexion),
            ranges.summary(AngleChannel::ShoulderRFlexion)};
        const auto finished = writer.finish(kDurationS, summaries);
        EXPECT_TRUE(finished.has_value()) << (finished ? "" : finished.error().message);
        return *id;
    }

    /// The curves and the trend are read off the window's thread: waits for the last asked for.
    void waitForCharts() {
        ASSERT_TRUE(QTest::qWaitFor([&] { return !m_page->readingCharts(); }, 30000));
    }

    void openPage() {
        m_page = std::make_unique<ui::ComparisonPage>(*m_context);
        m_page->resize(1200, 800);
        m_page->show();
    }

    int rowOf(const QString& channel) const {
        for (int row = 0; row < child<QTableWidget>(m_page, "comparisonTable")->rowCount(); ++row) {
            if (child<QTableWidget>(m_page, "comparisonTable")
                    ->item(row, 0)
                    ->data(Qt::UserRole)
                    .toString() == channel) {
                return row;
            }
        }
        return -1;
    }

    QTemporaryDir m_dir;
    QString m_path;
    std::int64_t m_patientId = 0;
    std::unique_ptr<storage::Database> m_database;
    std::unique_ptr<session::SessionController> m_controller;
    std::unique_ptr<ui::WorkstationContext> m_context;
    std::unique_ptr<ui::ComparisonPage> m_page;
};

} // namespace

TEST_F(ComparisonPageTest, ShowsTheKnownRangesTheirChangeAndTheNormalRange) {
    const QDateTime start = QDateTime::currentDateTimeUtc().addDays(-20);
    const std::int64_t baseline =
        record({storage::SessionKind::Baseline, false, start, 20.0, 80.0, 0.0, 60.0});
    const std::int64_t pre = record(
        {storage::SessionKind::PreTreatment, false, start.addDays(7), 10.0, 100.0, 0.0, 80.0});
    const std::int64_t post = record(
        {storage::SessionKind::PostTreatment, true, start.addDays(14), 5.0, 125.0, 0.0, 80.0});
    ASSERT_TRUE(baseline && pre && post);
    const auto stored = m_database->sessions().ofPatient(m_patientId);
    ASSERT_TRUE(stored.has_value()) << stored.error().message;
    ASSERT_EQ(stored->size(), 3u);
    m_context->setCurrentPatient(m_patientId);
    openPage();

    ASSERT_TRUE(m_page->compareLatestPrePostPair())
        << child<QLabel>(m_page, "comparisonStatus")->text().toStdString()
        << " sessions in chooser " << child<QComboBox>(m_page, "beforeSessionCombo")->count();
    EXPECT_EQ(child<QComboBox>(m_page, "beforeSessionCombo")->currentData().toLongLong(), pre);
    EXPECT_EQ(child<QComboBox>(m_page, "afterSessionCombo")->currentData().toLongLong(), post);

    QTableWidget* table = child<QTableWidget>(m_page, "comparisonTable");
    ASSERT_EQ(table->rowCount(), 2); // only the two angles both sessions measured
    const int elbow = rowOf(QStringLiteral("elbow_r_flexion"));
    const int shoulder = rowOf(QStringLiteral("shoulder_r_flexion"));
    ASSERT_GE(elbow, 0);
    ASSERT_GE(shoulder, 0);
    EXPECT_EQ(table->item(elbow, ui::ComparisonPage::AngleColumn)->text(),
              QStringLiteral("Right elbow flexion"));
    EXPECT_NEAR(readNumber(table->item(elbow, ui::ComparisonPage::BeforeRangeColumn)), 90.0,
                kTableToleranceDeg);
    EXPECT_NEAR(readNumber(table->item(elbow, ui::ComparisonPage::AfterRangeColumn)), 120.0,
                kTableToleranceDeg);
    EXPECT_NEAR(readNumber(table->item(elbow, ui::ComparisonPage::ChangeDegColumn)), 30.0,
                kTableToleranceDeg);
    EXPECT_EQ(table->item(elbow, ui::ComparisonPage::ChangeDegColumn)->text().front(), u'+');
    // 30 / 90 = 33.33 %: one decimal, so within 0.05 percentage points.
    EXPECT_NEAR(readNumber(table->item(elbow, ui::ComparisonPage::ChangePercentColumn)),
                100.0 * 30.0 / 90.0, 0.05 + 1e-9);
    EXPECT_EQ(table->item(elbow, ui::ComparisonPage::BeforeExtremesColumn)->text(),
              QStringLiteral("10.0 to 100.0"));
    EXPECT_EQ(table->item(elbow, ui::ComparisonPage::AfterExtremesColumn)->text(),
              QStringLiteral("5.0 to 125.0"));
    // The shoulder did not change.
    EXPECT_NEAR(readNumber(table->item(shoulder, ui::ComparisonPage::ChangeDegColumn)), 0.0,
                kTableToleranceDeg);

    // The published normal range of the angle (AAOS: elbow 0-150 deg), and the share of it reached.
    const motion::AngleLimit& normal = motion::normativeRange(AngleChannel::ElbowRFlexion).normal;
    const double normalMinDeg = motion::radToDeg(normal.minRad);
    const double normalMaxDeg = motion::radToDeg(normal.maxRad);
    EXPECT_EQ(table->item(elbow, ui::ComparisonPage::NormalRangeColumn)->text(),
              QStringLiteral("%1 to %2")
                  .arg(QLocale().toString(normalMinDeg, 'f', 0),
                       QLocale().toString(normalMaxDeg, 'f', 0)));
    const QString afterShare = table->item(elbow, ui::ComparisonPage::AfterShareColumn)->text();
    EXPECT_EQ(afterShare, QStringLiteral("%1 %").arg(QLocale().toString(
                              100.0 * 120.0 / (normalMaxDeg - normalMinDeg), 'f', 0)));

    // The bar chart: before / after / normal, one bar per angle that moved in each (both did).
    QHorizontalBarSeries* bars =
        series<QHorizontalBarSeries>(m_page, "comparisonBarChart", "comparisonBarSeries");
    const int elbowBar =
        static_cast<int>(m_page->barCategories().indexOf(QStringLiteral("Right elbow flexion")));
    ASSERT_GE(elbowBar, 0);
    ASSERT_EQ(bars->count(), 3);
    const QList<QBarSet*> sets = bars->barSets();
    EXPECT_EQ(sets[0]->label(), QStringLiteral("Before"));
    EXPECT_EQ(sets[1]->label(), QStringLiteral("After"));
    EXPECT_EQ(sets[2]->label(), QStringLiteral("Normal (AAOS)"));
    for (const QBarSet* set : sets) {
        EXPECT_EQ(set->count(), 2);
    }
    EXPECT_NEAR(sets[0]->at(elbowBar), 90.0, 1e-6); // float32 storage, far below display precision
    EXPECT_NEAR(sets[1]->at(elbowBar), 120.0, 1e-6);
    EXPECT_NEAR(sets[2]->at(elbowBar), normalMaxDeg - normalMinDeg, 1e-9);

    // The curves: the stored series of the chosen angle of both sessions, time from their start.
    const int elbowCurve =
        child<QComboBox>(m_page, "curveChannelCombo")->findData(QStringLiteral("elbow_r_flexion"));
    ASSERT_GE(elbowCurve, 0);
    child<QComboBox>(m_page, "curveChannelCombo")->setCurrentIndex(elbowCurve);
    waitForCharts();
    const auto frames = static_cast<qsizetype>(kDurationS * kFrameRateHz);
    ASSERT_EQ(series<QLineSeries>(m_page, "comparisonCurveChart", "beforeCurve")->count(), frames);
    ASSERT_EQ(series<QLineSeries>(m_page, "comparisonCurveChart", "afterCurve")->count(), frames);
    EXPECT_NEAR(series<QLineSeries>(m_page, "comparisonCurveChart", "beforeCurve")->at(0).x(), 0.0,
                1e-6);
    // Recorded without a protocol: the whole sessions, and the page says so.
    EXPECT_TRUE(m_page->curveTitle().contains(QStringLiteral("whole sessions")))
        << m_page->curveTitle().toStdString();
    EXPECT_TRUE(m_page->barTitle().contains(QStringLiteral("whole sessions")))
        << m_page->barTitle().toStdString();
    double afterMaxDeg = -1e9;
    for (const QPointF& p :
         series<QLineSeries>(m_page, "comparisonCurveChart", "afterCurve")->points()) {
        afterMaxDeg = std::max(afterMaxDeg, p.y());
    }
    EXPECT_NEAR(afterMaxDeg, 125.0, 1e-3); // float32 angles: ~1e-5 deg at 125 deg
    // With the elbow's normal range, AAOS 0-150 deg (Norkin & White), as dashed lines over both
    // sessions' time.
    ASSERT_EQ(series<QLineSeries>(m_page, "comparisonCurveChart", "curveNormalMin")->count(), 2);
    ASSERT_EQ(series<QLineSeries>(m_page, "comparisonCurveChart", "curveNormalMax")->count(), 2);
    EXPECT_NEAR(series<QLineSeries>(m_page, "comparisonCurveChart", "curveNormalMin")->at(0).y(),
                0.0, 1e-9);
    EXPECT_NEAR(series<QLineSeries>(m_page, "comparisonCurveChart", "curveNormalMax")->at(1).y(),
                150.0, 1e-9);
    EXPECT_NEAR(
        series<QLineSeries>(m_page, "comparisonCurveChart", "curveNormalMax")->at(1).x(),
        series<QLineSeries>(m_page, "comparisonCurveChart", "afterCurve")->points().back().x(),
        1e-6);

    // The trend of the elbow: one point per session, oldest first, at each session's date.
    const int elbowTrend =
        child<QComboBox>(m_page, "trendChannelCombo")->findData(QStringLiteral("elbow_r_flexion"));
    ASSERT_GE(elbowTrend, 0);
    child<QComboBox>(m_page, "trendChannelCombo")->setCurrentIndex(elbowTrend);
    waitForCharts();
    QLineSeries* trend = series<QLineSeries>(m_page, "comparisonTrendChart", "trendSeries");
    ASSERT_EQ(trend->count(), 3);
    EXPECT_NEAR(trend->at(0).y(), 60.0, 1e-3);
    EXPECT_NEAR(trend->at(1).y(), 90.0, 1e-3);
    EXPECT_NEAR(trend->at(2).y(), 120.0, 1e-3);
    // Stored to the millisecond or better: the x values are the sessions' start times.
    EXPECT_NEAR(trend->at(0).x(), static_cast<double>(start.toMSecsSinceEpoch()), 1000.0);
    EXPECT_LT(trend->at(0).x(), trend->at(1).x());

    // The session after is simulated, and the page says so.
    EXPECT_FALSE(child<QLabel>(m_page, "comparisonSimulated")->isHidden());
    EXPECT_TRUE(
        child<QLabel>(m_page, "comparisonSimulated")->text().contains(QStringLiteral("SIMULATED")));

    // For a person to look at (not checked): the page as the clinician sees it.
    QCoreApplication::processEvents(); // lets the chart lay out its legend
    m_page->grab().save(QDir::temp().filePath(QStringLiteral("rehab_comparison_page.png")));
    child<QTabWidget>(m_page, "comparisonCharts")->setCurrentIndex(1);
    QCoreApplication::processEvents();
    child<QTabWidget>(m_page, "comparisonCharts")
        ->grab()
        .save(QDir::temp().filePath(QStringLiteral("rehab_comparison_curves.png")));
    child<QTabWidget>(m_page, "comparisonCharts")->setCurrentIndex(2);
    QCoreApplication::processEvents();
    child<QTabWidget>(m_page, "comparisonCharts")
        ->grab()
        .save(QDir::temp().filePath(QStringLiteral("rehab_comparison_trend.png")));

    // Choosing the baseline as "before" by hand compares that pair instead.
    child<QComboBox>(m_page, "beforeSessionCombo")
        ->setCurrentIndex(child<QComboBox>(m_page, "beforeSessionCombo")
                              ->findData(QVariant::fromValue<qlonglong>(baseline)));
    EXPECT_EQ(m_page->comparison().beforeSessionId, baseline);
    EXPECT_NEAR(readNumber(table->item(rowOf(QStringLiteral("elbow_r_flexion")),
                                       ui::ComparisonPage::ChangeDegColumn)),
                60.0, kTableToleranceDeg);
}

TEST_F(ComparisonPageTest, OneSessionWithoutAProtocolComparesTheWholeSessionsAndSaysWhy) {
    const QDateTime start = QDateTime::currentDateTimeUtc().addDays(-1);
    KnownSession plain{storage::SessionKind::PreTreatment, false, start, 10, 100, 0, 60};
    KnownSession stepped{
        storage::SessionKind::PostTreatment, false, start.addSecs(3600), 5, 125, 0, 90};
    const std::int64_t before = record(plain);
    // The elbow's step: the first 2 s, half a cycle of its 4 s sine.
    const std::int64_t after = record(stepped, {{QStringLiteral("elbow_r_flexion"), 0.0, 2.0}});
    ASSERT_GT(before, 0);
    ASSERT_GT(after, 0);
    m_context->setCurrentPatient(m_patientId);
    openPage();
    ASSERT_TRUE(m_page->compare(before, after));
    EXPECT_FALSE(m_page->comparison().byProtocolStep);
    EXPECT_TRUE(child<QLabel>(m_page, "comparisonStatus")
                    ->text()
                    .contains(QStringLiteral(
                        "whole sessions: the session before was recorded without a protocol")))
        << child<QLabel>(m_page, "comparisonStatus")->text().toStdString();
    // The whole sessions: the after curve is all 8 s, not the elbow's 2 s step, and its range is
    // the session's (5-125 deg) where the step's would be only half of the sine.
    const int elbow =
        child<QComboBox>(m_page, "curveChannelCombo")->findData(QStringLiteral("elbow_r_flexion"));
    ASSERT_GE(elbow, 0);
    child<QComboBox>(m_page, "curveChannelCombo")->setCurrentIndex(elbow);
    waitForCharts();
    EXPECT_TRUE(m_page->curveTitle().contains(QStringLiteral("whole sessions")));
    ASSERT_EQ(series<QLineSeries>(m_page, "comparisonCurveChart", "afterCurve")->count(),
              static_cast<qsizetype>(kDurationS * kFrameRateHz));
    EXPECT_NEAR(readNumber(child<QTableWidget>(m_page, "comparisonTable")
                               ->item(rowOf(QStringLiteral("elbow_r_flexion")),
                                      ui::ComparisonPage::AfterRangeColumn)),
                120.0, kTableToleranceDeg);
    EXPECT_TRUE(
        child<QLabel>(m_page, "sidesLabel")->text().contains(QStringLiteral("Whole sessions")))
        << child<QLabel>(m_page, "sidesLabel")->text().toStdString();
}

TEST_F(ComparisonPageTest, SaysWhenThereIsNoPrePostPair) {
    const QDateTime start = QDateTime::currentDateTimeUtc().addDays(-5);
    ASSERT_TRUE(record({storage::SessionKind::Baseline, false, start, 0.0, 50.0, 0.0, 30.0}));
    ASSERT_TRUE(record(
        {storage::SessionKind::PreTreatment, false, start.addDays(1), 0.0, 60.0, 0.0, 40.0}));
    m_context->setCurrentPatient(m_patientId);
    openPage();
    EXPECT_FALSE(m_page->compareLatestPrePostPair());
    EXPECT_TRUE(child<QLabel>(m_page, "comparisonStatus")
                    ->text()
                    .contains(QStringLiteral("no post-treatment session")))
        << child<QLabel>(m_page, "comparisonStatus")->text().toStdString();
    // Measured data only: no simulated label.
    EXPECT_TRUE(child<QLabel>(m_page, "comparisonSimulated")->isHidden());
}

TEST_F(ComparisonPageTest, ShowsAComparisonRequestedByAnotherPage) {
    const QDateTime start = QDateTime::currentDateTimeUtc().addDays(-3);
    const std::int64_t first =
        record({storage::SessionKind::FollowUp, false, start, 0.0, 40.0, 0.0, 30.0});
    const std::int64_t second =
        record({storage::SessionKind::FollowUp, false, start.addDays(1), 0.0, 50.0, 0.0, 30.0});
    openPage(); // no current patient yet: the request brings the patient up
    EXPECT_EQ(child<QTableWidget>(m_page, "comparisonTable")->rowCount(), 0);
    QSignalSpy pages(m_context.get(), &ui::WorkstationContext::pageRequested);
    m_context->requestComparison(first, second);
    EXPECT_EQ(m_context->currentPatientId(), m_patientId);
    EXPECT_EQ(m_page->comparison().beforeSessionId, first);
    EXPECT_EQ(m_page->comparison().afterSessionId, second);
    const int elbow = rowOf(QStringLiteral("elbow_r_flexion"));
    ASSERT_GE(elbow, 0);
    EXPECT_NEAR(readNumber(child<QTableWidget>(m_page, "comparisonTable")
                               ->item(elbow, ui::ComparisonPage::ChangeDegColumn)),
                10.0, kTableToleranceDeg);
    ASSERT_EQ(pages.count(), 1);
    EXPECT_EQ(pages.at(0).at(0).value<ui::WorkstationPage>(), ui::WorkstationPage::Compare);
}

namespace {

/// A complete session of `ranges` (channel, min, max in degrees), 20 s at 50 Hz.
std::int64_t storeRanges(storage::Database& database, std::int64_t patientId,
                         storage::SessionKind kind, const QDateTime& startUtc,
                         const std::vector<std::tuple<AngleChannel, double, double>>& ranges) {
    storage::SessionRecord s;
    s.patientId = patientId;
    s.startedAtUtc = startUtc;
    s.durationS = 20.0;
    s.kind = kind;
    s.sampleRateHz = kFrameRateHz;
    for (const auto& [channel, minDeg, maxDeg] : ranges) {
        motion::AngleSummary r;
        r.channel = channel;
        r.sampleCount = 1000;
        r.minRad = motion::degToRad(minDeg);
        r.maxRad = motion::degToRad(maxDeg);
        s.ranges.push_back(r);
    }
    const auto id = database.sessions().add(s);
    EXPECT_TRUE(id.has_value()) << (id ? "" : id.error().message);
    return id.value_or(0);
}

} // namespace

TEST_F(ComparisonPageTest, TheAffectedSidesLargestChangeComesFirstInWordsAndUnmovedAnglesFold) {
    auto patient = m_database->patients().get(m_patientId);
    ASSERT_TRUE(patient.has_value());
    patient->affectedSide = storage::AffectedSide::Right;
    ASSERT_TRUE(m_database->patients().update(*patient).has_value());
    // Two sessions two hours apart on one day. The right elbow gains 25 deg, the right shoulder
    // 5 deg, the left knee (the unaffected side) 60 deg; the left elbow is the other side of the
    // right one; the right wrist hardly moves (under kMinRangeForRelativeChangeDeg in both); the
    // right hip moves 60 deg before and 1 deg after: performed in the first session only.
    const QDateTime morning(QDate(2026, 6, 1), QTime(8, 0), Qt::UTC);
    const std::int64_t pre =
        storeRanges(*m_database, m_patientId, storage::SessionKind::PreTreatment, morning,
                    {{AngleChannel::ElbowRFlexion, 10.0, 70.0},
                     {AngleChannel::ShoulderRFlexion, 0.0, 100.0},
                     {AngleChannel::KneeLFlexion, 0.0, 30.0},
                     {AngleChannel::ElbowLFlexion, 0.0, 140.0},
                     {AngleChannel::WristRFlexion, 1.0, 1.5},
                     {AngleChannel::HipRFlexion, 0.0, 60.0}});
    const std::int64_t post = storeRanges(
        *m_database, m_patientId, storage::SessionKind::PostTreatment, morning.addSecs(7200),
        {{AngleChannel::ElbowRFlexion, 5.0, 90.0},
         {AngleChannel::ShoulderRFlexion, 0.0, 105.0},
         {AngleChannel::KneeLFlexion, 0.0, 90.0},
         {AngleChannel::ElbowLFlexion, 0.0, 141.0},
         {AngleChannel::WristRFlexion, 1.0, 1.8},
         {AngleChannel::HipRFlexion, 0.0, 1.0}});
    m_context->setCurrentPatient(m_patientId);
    openPage();
    ASSERT_TRUE(m_page->compare(pre, post))
        << child<QLabel>(m_page, "comparisonStatus")->text().toStdString();

    // The headline: the right side's changes in words, the elbow (+25) before the shoulder (+5);
    // the elbow's normal range (AAOS: 0-150 deg) and the unaffected side's range after (141 deg).
    QLabel* headline = child<QLabel>(m_page, "comparisonHeadline");
    ASSERT_TRUE(headline->isVisible());
    const QStringList lines = headline->text().split(u'\n');
    ASSERT_GE(lines.size(), 3);
    EXPECT_TRUE(lines[0].contains(QStringLiteral("right"))) << lines[0].toStdString();
    EXPECT_TRUE(lines[1].startsWith(QStringLiteral("Right elbow flexion")))
        << lines[1].toStdString();
    // The report's words (report_headline.h), written out here from the ranges stored above.
    EXPECT_EQ(lines[1],
              QStringLiteral("Right elbow flexion: 60° → 85° (+25°); normal 0–150° (AAOS); "
                             "unaffected side 141° after"));
    EXPECT_TRUE(lines[2].startsWith(QStringLiteral("Right shoulder flexion")));
    EXPECT_FALSE(headline->text().contains(QStringLiteral("knee"), Qt::CaseInsensitive));

    // The table: the affected side first, largest change first; the unaffected side's knee next;
    // the unmoved wrist folded away until "show all".
    QTableWidget* table = child<QTableWidget>(m_page, "comparisonTable");
    const auto channelAt = [&](int row) {
        return table->item(row, ui::ComparisonPage::AngleColumn)->data(Qt::UserRole).toString();
    };
    ASSERT_EQ(table->rowCount(), 6);
    EXPECT_EQ(channelAt(0), QStringLiteral("elbow_r_flexion"));
    EXPECT_EQ(channelAt(1), QStringLiteral("shoulder_r_flexion"));
    EXPECT_EQ(channelAt(2), QStringLiteral("knee_l_flexion"));
    EXPECT_EQ(channelAt(4), QStringLiteral("hip_r_flexion"));
    EXPECT_EQ(channelAt(5), QStringLiteral("wrist_r_flexion"));
    EXPECT_TRUE(table->isRowHidden(5));
    EXPECT_FALSE(table->isRowHidden(4));
    // The hip: "not performed" after, and no change in degrees or percent.
    EXPECT_TRUE(table->item(4, ui::ComparisonPage::AfterRangeColumn)
                    ->text()
                    .startsWith(QStringLiteral("not performed")));
    EXPECT_EQ(table->item(4, ui::ComparisonPage::ChangeDegColumn)->text(), QStringLiteral("–"));
    EXPECT_EQ(table->item(4, ui::ComparisonPage::ChangePercentColumn)->text(), QStringLiteral("–"));
    EXPECT_FALSE(headline->text().contains(QStringLiteral("hip"), Qt::CaseInsensitive));
    QCheckBox* showAll = child<QCheckBox>(m_page, "showAllAnglesCheck");
    ASSERT_TRUE(showAll->isVisible());
    QTest::mouseClick(showAll, Qt::LeftButton, {}, QPoint(8, showAll->height() / 2)); // its box
    EXPECT_FALSE(table->isRowHidden(5));
    // The curves and the trend open on the headline's angle.
    EXPECT_EQ(child<QComboBox>(m_page, "curveChannelCombo")->currentData().toString(),
              QStringLiteral("elbow_r_flexion"));
    EXPECT_EQ(child<QComboBox>(m_page, "trendChannelCombo")->currentData().toString(),
              QStringLiteral("elbow_r_flexion"));

    // A click on the change header sorts by the change's value (60 > 25 > 5 > 1 > 0.3, the hip's
    // missing change last), a second click reverses.
    QHeaderView* header = table->horizontalHeader();
    const int x = header->sectionViewportPosition(ui::ComparisonPage::ChangeDegColumn) + 5;
    QTest::mouseClick(header->viewport(), Qt::LeftButton, {}, QPoint(x, header->height() / 2));
    EXPECT_EQ(channelAt(0), QStringLiteral("knee_l_flexion"));
    EXPECT_EQ(channelAt(1), QStringLiteral("elbow_r_flexion"));
    EXPECT_EQ(channelAt(4), QStringLiteral("wrist_r_flexion"));
    EXPECT_EQ(channelAt(5), QStringLiteral("hip_r_flexion"));
    QTest::mouseClick(header->viewport(), Qt::LeftButton, {}, QPoint(x, header->height() / 2));
    EXPECT_EQ(channelAt(0), QStringLiteral("hip_r_flexion"));
    EXPECT_EQ(channelAt(1), QStringLiteral("wrist_r_flexion"));
    EXPECT_EQ(channelAt(5), QStringLiteral("knee_l_flexion"));

    // The trend's date labels: two sessions of one day carry their time, so no two ticks read the
    // same.
    waitForCharts();
    const auto axes =
        series<QLineSeries>(m_page, "comparisonTrendChart", "trendSeries")->attachedAxes();
    QDateTimeAxis* dates = nullptr;
    for (QAbstractAxis* axis : axes)
        dates = dates != nullptr ? dates : qobject_cast<QDateTimeAxis*>(axis);
    ASSERT_NE(dates, nullptr);
    QStringList labels;
    const qint64 from = dates->min().toMSecsSinceEpoch();
    const qint64 to = dates->max().toMSecsSinceEpoch();
    for (int tick = 0; tick < dates->tickCount(); ++tick) {
        labels << QDateTime::fromMSecsSinceEpoch(from +
                                                 (to - from) * tick / (dates->tickCount() - 1))
                      .toString(dates->format());
    }
    labels.removeDuplicates();
    EXPECT_EQ(labels.size(), dates->tickCount()) << labels.join(u" | ").toStdString();
}

TEST_F(ComparisonPageTest, LeftAndRightSideBySideWithTheUnaffectedSideAsTheReference) {
    auto patient = m_database->patients().get(m_patientId);
    ASSERT_TRUE(patient.has_value());
    patient->affectedSide = storage::AffectedSide::Right;
    ASSERT_TRUE(m_database->patients().update(*patient).has_value());
    // The right (affected) elbow reaches 60 then 85 deg, the left one 140 then 141; the right
    // shoulder 100 then 105, the left one 160 then 170. The left knee has no right partner; both
    // hips barely move (under kMinRangeForRelativeChangeDeg): neither is a row.
    const QDateTime day(QDate(2026, 6, 2), QTime(9, 0), Qt::UTC);
    const std::int64_t pre =
        storeRanges(*m_database, m_patientId, storage::SessionKind::PreTreatment, day,
                    {{AngleChannel::ElbowRFlexion, 10.0, 70.0},
                     {AngleChannel::ElbowLFlexion, 0.0, 140.0},
                     {AngleChannel::ShoulderRFlexion, 0.0, 100.0},
                     {AngleChannel::ShoulderLFlexion, -10.0, 150.0},
                     {AngleChannel::KneeLFlexion, 0.0, 30.0},
                     {AngleChannel::HipRFlexion, 1.0, 2.0},
                     {AngleChannel::HipLFlexion, 1.0, 2.5},
                     {AngleChannel::ShoulderRAbduction, 0.0, 80.0}});
    const std::int64_t post =
        storeRanges(*m_database, m_patientId, storage::SessionKind::PostTreatment, day.addDays(7),
                    {{AngleChannel::ElbowRFlexion, 5.0, 90.0},
                     {AngleChannel::ElbowLFlexion, 0.0, 141.0},
                     {AngleChannel::ShoulderRFlexion, 0.0, 105.0},
                     {AngleChannel::ShoulderLFlexion, -10.0, 160.0},
                     {AngleChannel::KneeLFlexion, 0.0, 90.0},
                     {AngleChannel::HipRFlexion, 1.0, 2.0},
                     {AngleChannel::HipLFlexion, 1.0, 2.5},
                     {AngleChannel::ShoulderRAbduction, 0.0, 90.0}});
    m_context->setCurrentPatient(m_patientId);
    openPage();
    ASSERT_TRUE(m_page->compare(pre, post))
        << child<QLabel>(m_page, "comparisonStatus")->text().toStdString();

    using P = ui::ComparisonPage;
    // Shoulder abduction (measured on the right only: not a left/right row) has a published
    // normal value upwards only (AAOS 180 deg; rom_normative.txt has none for adduction).
    const int abduction = rowOf(QStringLiteral("shoulder_r_abduction"));
    ASSERT_GE(abduction, 0);
    EXPECT_EQ(child<QTableWidget>(m_page, "comparisonTable")
                  ->item(abduction, P::NormalRangeColumn)
                  ->text(),
              QStringLiteral("– to 180"));
    QTableWidget* sides = child<QTableWidget>(m_page, "sidesTable");
    const auto header = [&](int column) {
        return sides->horizontalHeaderItem(column)->text();
    };
    EXPECT_TRUE(header(P::SecondAfterColumn).contains(QStringLiteral("reference")));
    EXPECT_TRUE(header(P::FirstAfterColumn).startsWith(QStringLiteral("Affected")));
    EXPECT_TRUE(
        child<QLabel>(m_page, "sidesLabel")->text().contains(QStringLiteral("unaffected left")))
        << child<QLabel>(m_page, "sidesLabel")->text().toStdString();
    // Largest difference after first: the shoulder (105 vs 170: -65) before the elbow (85 vs
    // 141: -56).
    ASSERT_EQ(sides->rowCount(), 2);
    struct Row {
        const char* channel;
        double beforeFirst, beforeSecond, afterFirst, afterSecond;
    };
    const auto check = [&](int row, const Row& e) {
        SCOPED_TRACE(e.channel);
        EXPECT_EQ(sides->item(row, P::SideAngleColumn)->data(Qt::UserRole).toString(),
                  QString::fromLatin1(e.channel));
        EXPECT_NEAR(readNumber(sides->item(row, P::FirstBeforeColumn)), e.beforeFirst,
                    kTableToleranceDeg);
        EXPECT_NEAR(readNumber(sides->item(row, P::SecondBeforeColumn)), e.beforeSecond,
                    kTableToleranceDeg);
        EXPECT_NEAR(readNumber(sides->item(row, P::FirstAfterColumn)), e.afterFirst,
                    kTableToleranceDeg);
        EXPECT_NEAR(readNumber(sides->item(row, P::SecondAfterColumn)), e.afterSecond,
                    kTableToleranceDeg);
        EXPECT_NEAR(readNumber(sides->item(row, P::SideDifferenceColumn)),
                    e.afterFirst - e.afterSecond, kTableToleranceDeg);
        // Whole percent: within half a percent.
        EXPECT_NEAR(readNumber(sides->item(row, P::SidePercentColumn)),
                    100.0 * e.afterFirst / e.afterSecond, 0.5 + 1e-9);
    };
    check(0, {"shoulder_r_flexion", 100.0, 160.0, 105.0, 170.0});
    check(1, {"elbow_r_flexion", 60.0, 140.0, 85.0, 141.0});

    // Chosen for this comparison: the left side as the affected one swaps the columns.
    QComboBox* choice = child<QComboBox>(m_page, "affectedSideChoice");
    choice->setCurrentIndex(choice->findData(static_cast<int>(P::SideLeft)));
    ASSERT_EQ(sides->rowCount(), 2);
    check(0, {"shoulder_l_flexion", 160.0, 100.0, 170.0, 105.0});
    EXPECT_TRUE(
        child<QLabel>(m_page, "sidesLabel")->text().contains(QStringLiteral("unaffected right")));
    // Neither side affected: left and right, no reference.
    choice->setCurrentIndex(choice->findData(static_cast<int>(P::SideNeither)));
    EXPECT_TRUE(header(P::FirstAfterColumn).startsWith(QStringLiteral("Left")));
    EXPECT_FALSE(header(P::SecondAfterColumn).contains(QStringLiteral("reference")));
    check(1, {"elbow_l_flexion", 140.0, 60.0, 141.0, 85.0});
}

TEST_F(ComparisonPageTest, ASessionTitleTooLongForItsPickerEndsInAnEllipsisAndShowsWholeAsItsTip) {
    // Issue 20: the closed session pickers cut a long title off mid-letter.
    const QDateTime start = QDateTime::currentDateTimeUtc().addDays(-9);
    ASSERT_TRUE(record({storage::SessionKind::PreTreatment, false, start, 10.0, 90.0, 0.0, 60.0}));
    ASSERT_TRUE(record(
        {storage::SessionKind::PostTreatment, false, start.addDays(7), 5.0, 120.0, 0.0, 80.0}));
    m_context->setCurrentPatient(m_patientId);
    openPage();
    auto* picker =
        qobject_cast<ui::ElidingComboBox*>(child<QComboBox>(m_page, "beforeSessionCombo"));
    ASSERT_NE(picker, nullptr);
    const QString whole = picker->currentText();
    ASSERT_FALSE(whole.isEmpty());
    EXPECT_EQ(picker->toolTip(), whole);

    // Half the width its title needs: the start of the title, then "…".
    picker->setFixedWidth(picker->fontMetrics().horizontalAdvance(whole) / 2);
    QCoreApplication::processEvents();
    const QString shown = picker->shownText();
    ASSERT_TRUE(shown.endsWith(QChar(0x2026))) << shown.toStdString();
    EXPECT_TRUE(whole.startsWith(shown.chopped(1).trimmed())) << shown.toStdString();
    EXPECT_LT(shown.size(), whole.size());

    // Room to spare: the whole title.
    picker->setFixedWidth(picker->fontMetrics().horizontalAdvance(whole) + 80);
    QCoreApplication::processEvents();
    EXPECT_EQ(picker->shownText(), whole);
}
