// The recording protocol through the main window's widgets, under Xvfb, on the simulated suit:
// the clinician picks "Upper limb, right" on the Capture page, records a pre-treatment session at
// 60 % reach and a post-treatment one at 90 %, stepping through the prompts with Next step; the
// simulated patient performs each step from Record on. Compare pairs the two sessions' steps and
// shows each movement's range over its own step. A third session stopped before its last step
// shows that movement as "not performed", never as a change.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/units.h"
#include "rehab/session/app_settings.h"
#include "rehab/session/report_data.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/ui/angle_chart.h"
#include "rehab/ui/capture_page.h"
#include "rehab/ui/comparison_page.h"
#include "rehab/ui/main_window.h"
#include "rehab/ui/protocol_panel.h"
#include "rehab/ui/replay_page.h"
#include "simulated_workstation.h"
#include "test_charts.h"

#include <QAction>
#include <QBarSet>
#include <QCheckBox>
#include <QComboBox>
#include <QHorizontalBarSeries>
#include <QLabel>
#include <QLineSeries>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <algorithm>
#include <gtest/gtest.h>
#include <iostream>
#include <map>
#include <memory>

using namespace rehab;
using test::child;
using test::series;

namespace {

constexpr int kWaitMs = 60000; // generous: a loaded 2-core machine, never a timed assertion
// Session time per protocol step: more than one period of each movement (4-5 s,
// motion_simulator.h).
constexpr double kStepS = 6.0;

// The simulated patient's full movements, as motion_simulator.h states them (Exercise): both
// arms flex forward to 150 deg, abduct to 90 deg, the elbows flex 0-120 deg; `reach` scales them.
const std::map<QString, double> kFullRangeDeg = {{QStringLiteral("shoulder_r_flexion"), 150.0},
                                                 {QStringLiteral("shoulder_r_abduction"), 90.0},
                                                 {QStringLiteral("elbow_r_flexion"), 120.0}};
// Each range end carries the estimator's error on the noisy simulated suit and the clinical
// angle's decomposition of the raised arm: the six ranges here come out 0-1.7 deg off (see
// docs/validation.md, "Protocol steps"); 5 deg leaves room for other seeds and timings and still
// tells 60 % from 90 % of the smallest movement (54 and 81 deg of abduction) by far.
constexpr double kRangeToleranceDeg = 5.0;

double readNumber(const QTableWidgetItem* item) {
    if (item == nullptr) {
        ADD_FAILURE() << "no table cell";
        return 0.0;
    }
    bool ok = false;
    const double value = QLocale().toDouble(item->text().trimmed(), &ok);
    EXPECT_TRUE(ok) << "not a number: " << item->text().toStdString();
    return value;
}

class ProtocolTest : public ::testing::Test {
protected:
    void SetUp() override {
        // 4x real time: the test waits on the samples' clock.
        ASSERT_TRUE(m_workstation.open(4.0));
        m_database = m_workstation.database.get();
        m_controller = m_workstation.controller.get();
        m_window = m_workstation.window.get();
        storage::PatientRecord patient;
        patient.clinicId = QStringLiteral("P-PROTO");
        patient.displayName = QStringLiteral("Paula Protocol");
        patient.heightM = 1.75;
        patient.affectedSide = storage::AffectedSide::Right;
        const auto id = m_database->patients().add(patient);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        m_patientId = *id;
        m_window->context().setCurrentPatient(m_patientId);
        m_window->showPage(ui::WorkstationPage::Capture);
    }

    void TearDown() override { m_workstation.close(); }

    ui::CapturePage* capture() const { return child<ui::CapturePage>(m_window, "capturePage"); }
    ui::ProtocolPanel* panel() const {
        return child<ui::ProtocolPanel>(capture(), "protocolPanel");
    }
    /// The panel's header (preset and edit button) sits in the Capture page's record row.
    template <class T>
    T* headerPart(const char* name) const {
        return child<T>(capture(), name);
    }

    /// Waits until the recording has run `seconds` past the start of protocol step `step` (the
    /// simulated patient begins its movement a few samples after it is asked for, which moves
    /// the step's start later).
    bool waitStepSeconds(int step, double seconds) {
        const ui::CapturePage* capture = child<ui::CapturePage>(m_window, "capturePage");
        return QTest::qWaitFor(
            [&] {
                const auto steps = capture->protocolRun().steps();
                const auto start = steps[static_cast<std::size_t>(step)].startS;
                const auto now = m_controller->recordingTimeS();
                return start && now && *now >= *start + seconds;
            },
            kWaitMs);
    }

    /// Records a session of `kind` at `reachPercent`, performing the first `steps` steps of the
    /// protocol (each kStepS of session time, then Next step), and waits for its stored result.
    std::int64_t record(storage::SessionKind kind, int reachPercent, int steps) {
        ui::CapturePage* capture = child<ui::CapturePage>(m_window, "capturePage");
        child<QComboBox>(capture, "sessionKindCombo")
            ->setCurrentIndex(
                child<QComboBox>(capture, "sessionKindCombo")->findData(static_cast<int>(kind)));
        child<QSpinBox>(capture, "simulatedReachSpin")->setValue(reachPercent);
        QSignalSpy processed(m_controller, &session::SessionController::storedResultFinished);
        EXPECT_TRUE(child<QAction>(m_window, "recordAction")->isEnabled());
        child<QAction>(m_window, "recordAction")->trigger();
        EXPECT_TRUE(m_controller->isRecording());
        const int count = static_cast<int>(panel()->protocol().size());
        for (int step = 0; step < steps; ++step) {
            const QString prompt = child<QLabel>(panel(), "protocolPromptLabel")->text();
            EXPECT_TRUE(
                prompt.startsWith(QStringLiteral("Step %1 of %2: ").arg(step + 1).arg(count)))
                << prompt.toStdString();
            EXPECT_TRUE(waitStepSeconds(step, kStepS));
            if (step + 1 < steps || steps == count) {
                EXPECT_TRUE(child<QPushButton>(panel(), "protocolNextButton")->isEnabled());
                QTest::mouseClick(child<QPushButton>(panel(), "protocolNextButton"),
                                  Qt::LeftButton);
            }
        }
        if (steps == count) {
            EXPECT_TRUE(child<QLabel>(panel(), "protocolPromptLabel")
                            ->text()
                            .startsWith(QStringLiteral("All %1 step").arg(count)))
                << child<QLabel>(panel(), "protocolPromptLabel")->text().toStdString();
        }
        child<QAction>(m_window, "stopAction")->trigger();
        EXPECT_FALSE(m_controller->isRecording());
        EXPECT_TRUE(processed.count() > 0 || processed.wait(kWaitMs));
        if (processed.isEmpty()) {
            return 0;
        }
        EXPECT_TRUE(processed.front().at(1).toBool())
            << processed.front().at(2).toString().toStdString();
        return processed.front().at(0).toLongLong();
    }

    /// A step's curve: from the step's start (time 0) over one step of about kStepS, not the
    /// whole session of three such steps, sweeping the simulated patient's range at this reach.
    static void expectStepCurve(const std::vector<double>& timeS,
                                const std::vector<double>& valuesDeg, double rangeDeg) {
        ASSERT_FALSE(timeS.empty());
        // 0.1 s: the first frame of the step lies within a frame or two of its start.
        EXPECT_GE(timeS.front(), 0.0);
        EXPECT_LT(timeS.front(), 0.1);
        // The test clicks Next step kStepS after the step began (a little later on a loaded
        // machine); the session lasts three steps, so 2 kStepS tells a step from the session.
        EXPECT_GE(timeS.back(), kStepS - 0.1);
        EXPECT_LT(timeS.back(), 2.0 * kStepS);
        const auto [lo, hi] = std::minmax_element(valuesDeg.begin(), valuesDeg.end());
        EXPECT_NEAR(*hi - *lo, rangeDeg, kRangeToleranceDeg);
    }

    static std::vector<double> xs(const QLineSeries* series) {
        std::vector<double> v;
        for (const QPointF& p : series->points()) {
            v.push_back(p.x());
        }
        return v;
    }
    static std::vector<double> ys(const QLineSeries* series) {
        std::vector<double> v;
        for (const QPointF& p : series->points()) {
            v.push_back(p.y());
        }
        return v;
    }

    /// Compare's bar chart, curves and left/right view of a pre (60 %) / post (90 %) pair recorded
    /// with the protocol `keys`: each shows the steps, not the whole sessions.
    void checkChartsByStep(ui::ComparisonPage* compare, const QStringList& keys) {
        QTabWidget* tabs = child<QTabWidget>(compare, "comparisonCharts");
        QTableWidget* table = child<QTableWidget>(compare, "comparisonTable");

        // The bars: one group per step, named by its number, each session over its own step.
        tabs->setCurrentIndex(0);
        EXPECT_TRUE(compare->barTitle().contains(QStringLiteral("protocol step")))
            << compare->barTitle().toStdString();
        const QStringList categories = compare->barCategories();
        ASSERT_EQ(categories.size(), keys.size());
        const QList<QBarSet*> sets =
            series<QHorizontalBarSeries>(compare, "comparisonBarChart", "comparisonBarSeries")
                ->barSets();
        ASSERT_EQ(sets.size(), 3);
        for (qsizetype i = 0; i < keys.size(); ++i) {
            SCOPED_TRACE(keys[i].toStdString());
            const QString label =
                table->item(rowOf(table, keys[i]), ui::ComparisonPage::AngleColumn)->text();
            const auto bar = static_cast<int>(
                categories.indexOf(QStringLiteral("Step %1: %2").arg(i + 1).arg(label)));
            ASSERT_GE(bar, 0) << categories.join(u'|').toStdString();
            EXPECT_NEAR(sets[0]->at(bar), 0.6 * kFullRangeDeg.at(keys[i]), kRangeToleranceDeg);
            EXPECT_NEAR(sets[1]->at(bar), 0.9 * kFullRangeDeg.at(keys[i]), kRangeToleranceDeg);
        }

        // The curves: each movement over its step in each session, from the step's start.
        tabs->setCurrentIndex(1);
        QComboBox* channels = child<QComboBox>(compare, "curveChannelCombo");
        for (const QString& key : keys) {
            SCOPED_TRACE(key.toStdString());
            const int index = channels->findData(key);
            ASSERT_GE(index, 0);
            channels->setCurrentIndex(index);
            ASSERT_TRUE(QTest::qWaitFor([&] { return !compare->readingCharts(); }, 30000));
            EXPECT_TRUE(compare->curveTitle().contains(QStringLiteral("protocol step")))
                << compare->curveTitle().toStdString();
            expectStepCurve(xs(series<QLineSeries>(compare, "comparisonCurveChart", "beforeCurve")),
                            ys(series<QLineSeries>(compare, "comparisonCurveChart", "beforeCurve")),
                            0.6 * kFullRangeDeg.at(key));
            expectStepCurve(xs(series<QLineSeries>(compare, "comparisonCurveChart", "afterCurve")),
                            ys(series<QLineSeries>(compare, "comparisonCurveChart", "afterCurve")),
                            0.9 * kFullRangeDeg.at(key));
        }

        // Left / right: the protocol asks for the right side only; the simulated patient moves
        // both arms alike (motion_simulator.h), so the left side during the same step is the
        // reference at the same reach.
        tabs->setCurrentIndex(3);
        QTableWidget* sides = child<QTableWidget>(compare, "sidesTable");
        EXPECT_TRUE(
            child<QLabel>(compare, "sidesLabel")->text().contains(QStringLiteral("protocol step")))
            << child<QLabel>(compare, "sidesLabel")->text().toStdString();
        for (const QString& key : keys) {
            SCOPED_TRACE(key.toStdString());
            int row = -1;
            for (int r = 0; r < sides->rowCount(); ++r) {
                if (sides->item(r, ui::ComparisonPage::SideAngleColumn)
                        ->data(Qt::UserRole)
                        .toString() == key) {
                    row = r;
                }
            }
            ASSERT_GE(row, 0);
            const double full = kFullRangeDeg.at(key);
            for (const auto& [column, reach] :
                 {std::pair{ui::ComparisonPage::FirstBeforeColumn, 0.6},
                  std::pair{ui::ComparisonPage::SecondBeforeColumn, 0.6},
                  std::pair{ui::ComparisonPage::FirstAfterColumn, 0.9},
                  std::pair{ui::ComparisonPage::SecondAfterColumn, 0.9}}) {
                EXPECT_NEAR(readNumber(sides->item(row, column)), reach * full, kRangeToleranceDeg)
                    << "column " << column;
            }
        }
    }

    /// The table's row of `channel`, or -1.
    static int rowOf(const QTableWidget* table, const QString& channel) {
        for (int row = 0; row < table->rowCount(); ++row) {
            if (table->item(row, ui::ComparisonPage::AngleColumn)->data(Qt::UserRole).toString() ==
                channel) {
                return row;
            }
        }
        return -1;
    }

    rehab::testing::SimulatedWorkstation m_workstation;
    storage::Database* m_database = nullptr;
    session::SessionController* m_controller = nullptr;
    ui::MainWindow* m_window = nullptr;
    std::int64_t m_patientId = 0;
};

} // namespace

TEST_F(ProtocolTest, TwoSessionsWithTheSameProtocolCompareStepByStep) {
    // Pick the preset, as the clinician does in its list.
    QComboBox* presets = headerPart<QComboBox>("protocolPresetCombo");
    const int upperRight = presets->findText(QStringLiteral("Upper limb, right"));
    ASSERT_GT(upperRight, 0);
    presets->setCurrentIndex(upperRight);
    Q_EMIT presets->activated(upperRight);
    const QStringList keys{QStringLiteral("shoulder_r_flexion"),
                           QStringLiteral("shoulder_r_abduction"),
                           QStringLiteral("elbow_r_flexion")};
    ASSERT_EQ(panel()->protocolKeys(), keys);
    // Remembered for the patient at once; the simulated patient gets ready (standing still,
    // after the repetition in progress).
    EXPECT_EQ(m_database->patients().protocol(m_patientId).value_or(QStringList()), keys);
    auto* suit = qobject_cast<acquisition::SimulatedSuit*>(&m_controller->source());
    ASSERT_NE(suit, nullptr);
    EXPECT_EQ(suit->activity().kind, acquisition::SimulatedActivityKind::StaticPose);

    const std::int64_t pre = record(storage::SessionKind::PreTreatment, 60, 3);
    ASSERT_GT(pre, 0);
    // The next session starts from the same protocol (the panel keeps it; the store has it).
    EXPECT_EQ(panel()->protocolKeys(), keys);
    const std::int64_t post = record(storage::SessionKind::PostTreatment, 90, 3);
    ASSERT_GT(post, 0);

    // Both sessions hold the three steps, one after the other, each at least the time recorded
    // for it from when the simulated patient began the movement.
    for (const std::int64_t id : {pre, post}) {
        const auto steps = m_database->sessions().protocol(id);
        ASSERT_TRUE(steps.has_value()) << steps.error().message;
        ASSERT_EQ(steps->size(), 3U);
        for (std::size_t i = 0; i < steps->size(); ++i) {
            const storage::ProtocolStep& step = (*steps)[i];
            EXPECT_EQ(step.movement, keys[static_cast<qsizetype>(i)]);
            ASSERT_TRUE(step.startS && step.endS);
            // 1e-9 s: the difference of two session times that are kStepS apart.
            EXPECT_GE(*step.endS - *step.startS, kStepS - 1e-9);
            if (i > 0) {
                EXPECT_GE(*step.startS, *(*steps)[i - 1].endS);
            }
        }
    }

    m_window->showPage(ui::WorkstationPage::Compare);
    ui::ComparisonPage* compare = child<ui::ComparisonPage>(m_window, "comparisonPage");
    QTest::mouseClick(child<QPushButton>(compare, "latestPairButton"), Qt::LeftButton);
    ASSERT_TRUE(compare->comparison().byProtocolStep)
        << child<QLabel>(compare, "comparisonStatus")->text().toStdString();
    EXPECT_TRUE(child<QLabel>(compare, "comparisonStatus")
                    ->text()
                    .contains(QStringLiteral("protocol step")))
        << child<QLabel>(compare, "comparisonStatus")->text().toStdString();
    QTableWidget* table = child<QTableWidget>(compare, "comparisonTable");
    EXPECT_EQ(table->rowCount(), 3);
    for (const QString& key : keys) {
        SCOPED_TRACE(key.toStdString());
        const int row = rowOf(table, key);
        ASSERT_GE(row, 0);
        EXPECT_FALSE(table->isRowHidden(row));
        const double before = readNumber(table->item(row, ui::ComparisonPage::BeforeRangeColumn));
        const double after = readNumber(table->item(row, ui::ComparisonPage::AfterRangeColumn));
        std::cout << key.toStdString() << ": before " << before << " deg, after " << after
                  << " deg\n";
        EXPECT_NEAR(before, 0.6 * kFullRangeDeg.at(key), kRangeToleranceDeg);
        EXPECT_NEAR(after, 0.9 * kFullRangeDeg.at(key), kRangeToleranceDeg);
        EXPECT_NE(table->item(row, ui::ComparisonPage::ChangePercentColumn)->text(),
                  QStringLiteral("–"));
    }
    checkChartsByStep(compare, keys);

    // The report's curves are the steps too (the data its renderer draws).
    session::ReportRequest request;
    request.sessionId = pre;
    request.compareSessionId = post;
    request.curveCount = 3;
    const auto content = session::assembleReportContent(*m_database, request);
    ASSERT_TRUE(content.has_value()) << content.error().message;
    ASSERT_TRUE(content->byProtocolStep);
    ASSERT_TRUE(content->after.has_value());
    for (const auto& [session, reach] :
         {std::pair{&content->session, 0.6}, std::pair{&*content->after, 0.9}}) {
        ASSERT_EQ(session->curves.size(), 3U);
        for (const reporting::ReportCurve& curve : session->curves) {
            SCOPED_TRACE(curve.channel.toStdString());
            ASSERT_FALSE(curve.timeS.empty());
            expectStepCurve(curve.timeS, curve.valuesDeg, reach * kFullRangeDeg.at(curve.channel));
        }
    }
}

TEST_F(ProtocolTest, AStepNotPerformedInOneSessionIsShownAsNotPerformed) {
    // The clinician opens the list and ticks two movements by hand.
    EXPECT_FALSE(
        child<QListWidget>(panel(), "protocolMovementList")->isVisible()); // folded away until Edit
    QTest::mouseClick(headerPart<QToolButton>("protocolEditButton"), Qt::LeftButton);
    QListWidget* list = child<QListWidget>(panel(), "protocolMovementList");
    ASSERT_TRUE(list->isVisible());
    const auto tick = [&](const QString& label) {
        const auto found = list->findItems(label, Qt::MatchExactly);
        ASSERT_EQ(found.size(), 1);
        found.front()->setCheckState(Qt::Checked);
    };
    tick(QStringLiteral("Right shoulder abduction"));
    tick(QStringLiteral("Right elbow flexion"));
    ASSERT_EQ(panel()->protocol().size(), 2U);
    const std::int64_t pre = record(storage::SessionKind::PreTreatment, 70, 2);
    ASSERT_GT(pre, 0);
    // Stopped during the first step: the second is never reached.
    const std::int64_t post = record(storage::SessionKind::PostTreatment, 90, 1);
    ASSERT_GT(post, 0);
    const auto steps = m_database->sessions().protocol(post);
    ASSERT_TRUE(steps.has_value());
    ASSERT_EQ(steps->size(), 2U);
    EXPECT_FALSE((*steps)[1].startS.has_value());

    m_window->showPage(ui::WorkstationPage::Compare);
    ui::ComparisonPage* compare = child<ui::ComparisonPage>(m_window, "comparisonPage");
    QTest::mouseClick(child<QPushButton>(compare, "latestPairButton"), Qt::LeftButton);
    QTableWidget* table = child<QTableWidget>(compare, "comparisonTable");
    const QString missing = panel()->protocolKeys().at(1);
    const int row = rowOf(table, missing);
    ASSERT_GE(row, 0) << child<QLabel>(compare, "comparisonStatus")->text().toStdString();
    EXPECT_FALSE(table->isRowHidden(row));
    EXPECT_GT(readNumber(table->item(row, ui::ComparisonPage::BeforeRangeColumn)), 20.0);
    EXPECT_EQ(table->item(row, ui::ComparisonPage::AfterRangeColumn)->text(),
              QStringLiteral("not performed"));
    EXPECT_EQ(table->item(row, ui::ComparisonPage::ChangeDegColumn)->text(), QStringLiteral("–"));
    EXPECT_EQ(table->item(row, ui::ComparisonPage::ChangePercentColumn)->text(),
              QStringLiteral("–"));
    // The step performed in both is compared as usual.
    const int both = rowOf(table, panel()->protocolKeys().at(0));
    ASSERT_GE(both, 0);
    EXPECT_NE(table->item(both, ui::ComparisonPage::ChangePercentColumn)->text(),
              QStringLiteral("–"));

    // The curves of the step not performed after: the session before's step only, and the title
    // says so.
    child<QTabWidget>(compare, "comparisonCharts")->setCurrentIndex(1);
    QComboBox* channels = child<QComboBox>(compare, "curveChannelCombo");
    ASSERT_GE(channels->findData(missing), 0);
    channels->setCurrentIndex(channels->findData(missing));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !compare->readingCharts(); }, 30000));
    EXPECT_TRUE(compare->curveTitle().contains(QStringLiteral("not performed after")))
        << compare->curveTitle().toStdString();
    EXPECT_EQ(series<QLineSeries>(compare, "comparisonCurveChart", "afterCurve")->count(), 0);
    ASSERT_GT(series<QLineSeries>(compare, "comparisonCurveChart", "beforeCurve")->count(), 0);
    EXPECT_LT(series<QLineSeries>(compare, "comparisonCurveChart", "beforeCurve")->at(0).x(),
              0.1); // from the step's start
    // Left / right: the left side during that step reads "not performed" after as well.
    child<QTabWidget>(compare, "comparisonCharts")->setCurrentIndex(3);
    QTableWidget* sides = child<QTableWidget>(compare, "sidesTable");
    int sideRow = -1;
    for (int r = 0; r < sides->rowCount(); ++r) {
        if (sides->item(r, ui::ComparisonPage::SideAngleColumn)->data(Qt::UserRole).toString() ==
            missing) {
            sideRow = r;
        }
    }
    ASSERT_GE(sideRow, 0);
    EXPECT_EQ(sides->item(sideRow, ui::ComparisonPage::FirstAfterColumn)->text(),
              QStringLiteral("not performed"));
    EXPECT_EQ(sides->item(sideRow, ui::ComparisonPage::SecondAfterColumn)->text(),
              QStringLiteral("not performed"));
    EXPECT_EQ(sides->item(sideRow, ui::ComparisonPage::SideDifferenceColumn)->text(),
              QStringLiteral("–"));
}

TEST_F(ProtocolTest, ReplayShowsTheStepsOnTheCurveAndNamesTheCurrentOne) {
    QComboBox* presets = headerPart<QComboBox>("protocolPresetCombo");
    const int upperRight = presets->findText(QStringLiteral("Upper limb, right"));
    ASSERT_GT(upperRight, 0);
    presets->setCurrentIndex(upperRight);
    Q_EMIT presets->activated(upperRight);
    const QStringList keys = panel()->protocolKeys();
    ASSERT_EQ(keys.size(), 3);
    const std::int64_t id = record(storage::SessionKind::PreTreatment, 60, 3);
    ASSERT_GT(id, 0);

    m_window->showPage(ui::WorkstationPage::Replay);
    ui::ReplayPage* replay = child<ui::ReplayPage>(m_window, "replayPage");
    QSignalSpy loaded(replay, &ui::ReplayPage::sessionLoaded);
    replay->openSession(id);
    ASSERT_TRUE(loaded.wait(kWaitMs));
    const session::SessionTimeline* timeline = replay->timeline();
    ASSERT_NE(timeline, nullptr);

    // One line per step, named as the Capture page asked for it.
    QListWidget* steps = child<QListWidget>(replay, "replayStepList");
    ASSERT_TRUE(steps->isVisible());
    ASSERT_EQ(steps->count(), 3);
    const std::vector<ui::ChartSpan>& spans =
        child<ui::AngleChart>(replay, "replayAngleChart")->spans();
    ASSERT_EQ(spans.size(), 3U);
    for (int i = 0; i < 3; ++i) {
        SCOPED_TRACE(keys[i].toStdString());
        const auto channel = motion::angleChannelFromName(keys[i].toStdString());
        ASSERT_TRUE(channel.has_value());
        const QString name =
            QStringLiteral("Step %1: %2").arg(i + 1).arg(ui::angleChannelLabel(*channel));
        EXPECT_TRUE(steps->item(i)->text().startsWith(name))
            << steps->item(i)->text().toStdString();
        const ui::ChartSpan& span = spans[static_cast<std::size_t>(i)];
        EXPECT_EQ(span.label, name);
        // The shaded stretch is where the simulated patient performed that movement: its angle
        // sweeps the movement's range at 60 % reach there (tolerance as for the ranges above).
        double lo = 1e9;
        double hi = -1e9;
        for (const session::BodyFrame& frame : timeline->frames) {
            const double t = frame.timeS - timeline->startS();
            const double v = frame.anglesRad[motion::index(*channel)];
            if (t >= span.fromS && t <= span.toS && std::isfinite(v)) {
                lo = std::min(lo, motion::radToDeg(v));
                hi = std::max(hi, motion::radToDeg(v));
            }
        }
        EXPECT_NEAR(hi - lo, 0.6 * kFullRangeDeg.at(keys[i]), kRangeToleranceDeg);
        EXPECT_GE(span.toS - span.fromS, kStepS - 1e-6);
        if (i > 0) {
            EXPECT_GE(span.fromS, spans[static_cast<std::size_t>(i - 1)].toS - 1e-6);
        }
    }

    // A click on the second step goes to its start; the curve names it, the label too.
    QListWidgetItem* second = steps->item(1);
    steps->scrollToItem(second);
    QTest::mouseClick(steps->viewport(), Qt::LeftButton, {},
                      steps->visualItemRect(second).center());
    EXPECT_NEAR(replay->positionS(), spans[1].fromS, 0.011); // the slider's 0.01 s steps
    EXPECT_TRUE(child<QLabel>(replay, "replayStepLabel")->isVisible());
    const auto abduction = motion::angleChannelFromName(keys[1].toStdString());
    EXPECT_EQ(child<QLabel>(replay, "replayStepLabel")->text(),
              QStringLiteral("Step 2 of 3: %1").arg(ui::angleChannelLabel(*abduction)));
    EXPECT_TRUE(child<ui::AngleChart>(replay, "replayAngleChart")
                    ->visibleSpanLabels()
                    .contains(spans[1].label));

    // Playing: the label follows the position into whichever step it is in.
    replay->setPositionS(spans[2].fromS - 0.5);
    QSignalSpy moved(replay, &ui::ReplayPage::positionChanged);
    QTest::mouseClick(child<QPushButton>(replay, "replayPlayButton"), Qt::LeftButton);
    ASSERT_TRUE(replay->isPlaying());
    const bool reached =
        QTest::qWaitFor([&] { return replay->positionS() > spans[2].fromS + 0.05; }, kWaitMs);
    replay->pause();
    ASSERT_TRUE(reached);
    EXPECT_GT(moved.count(), 0);
    const auto elbow = motion::angleChannelFromName(keys[2].toStdString());
    // The third step lasts kStepS of replay at 1x: the playback stopped within it.
    ASSERT_LT(replay->positionS(), spans[2].toS);
    EXPECT_EQ(child<QLabel>(replay, "replayStepLabel")->text(),
              QStringLiteral("Step 3 of 3: %1").arg(ui::angleChannelLabel(*elbow)));
}
