// The recording protocol through the main window's widgets, under Xvfb, on the simulated suit:
// the clinician picks "Upper limb, right" on the Capture page, records a pre-treatment session at
// 60 % reach and a post-treatment one at 90 %, stepping through the prompts with Next step; the
// simulated patient performs each step from Record on. Compare pairs the two sessions' steps and
// shows each movement's range over its own step. A third session stopped before its last step
// shows that movement as "not performed", never as a change.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/session/app_settings.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/ui/capture_page.h"
#include "rehab/ui/comparison_page.h"
#include "rehab/ui/main_window.h"
#include "rehab/ui/protocol_panel.h"
#include "simulated_workstation.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <gtest/gtest.h>
#include <iostream>
#include <map>
#include <memory>

using namespace rehab;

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
        const auto id = m_database->addPatient(patient);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        m_patientId = *id;
        m_window->context().setCurrentPatient(m_patientId);
        m_window->showPage(ui::WorkstationPage::Capture);
    }

    void TearDown() override { m_workstation.close(); }

    ui::ProtocolPanel* panel() const { return m_window->capturePage()->protocolPanel(); }

    /// Waits until the recording has run `seconds` past the start of protocol step `step` (the
    /// simulated patient begins its movement a few samples after it is asked for, which moves
    /// the step's start later).
    bool waitStepSeconds(int step, double seconds) {
        const ui::CapturePage* capture = m_window->capturePage();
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
        ui::CapturePage* capture = m_window->capturePage();
        capture->kindCombo()->setCurrentIndex(
            capture->kindCombo()->findData(static_cast<int>(kind)));
        capture->reachSpin()->setValue(reachPercent);
        QSignalSpy processed(m_controller, &session::SessionController::storedResultFinished);
        EXPECT_TRUE(m_window->recordAction()->isEnabled());
        m_window->recordAction()->trigger();
        EXPECT_TRUE(m_controller->isRecording());
        const int count = static_cast<int>(panel()->protocol().size());
        for (int step = 0; step < steps; ++step) {
            const QString prompt = panel()->promptLabel()->text();
            EXPECT_TRUE(
                prompt.startsWith(QStringLiteral("Step %1 of %2: ").arg(step + 1).arg(count)))
                << prompt.toStdString();
            EXPECT_TRUE(waitStepSeconds(step, kStepS));
            if (step + 1 < steps || steps == count) {
                EXPECT_TRUE(panel()->nextButton()->isEnabled());
                QTest::mouseClick(panel()->nextButton(), Qt::LeftButton);
            }
        }
        if (steps == count) {
            EXPECT_TRUE(
                panel()->promptLabel()->text().startsWith(QStringLiteral("All %1 step").arg(count)))
                << panel()->promptLabel()->text().toStdString();
        }
        m_window->stopAction()->trigger();
        EXPECT_FALSE(m_controller->isRecording());
        EXPECT_TRUE(processed.count() > 0 || processed.wait(kWaitMs));
        if (processed.isEmpty()) {
            return 0;
        }
        EXPECT_TRUE(processed.front().at(1).toBool())
            << processed.front().at(2).toString().toStdString();
        return processed.front().at(0).toLongLong();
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
    QComboBox* presets = panel()->presetCombo();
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
    EXPECT_EQ(m_database->patientProtocol(m_patientId).value_or(QStringList()), keys);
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
        const auto steps = m_database->sessionProtocol(id);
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
    ui::ComparisonPage* compare = m_window->comparisonPage();
    QTest::mouseClick(compare->latestPairButton(), Qt::LeftButton);
    ASSERT_TRUE(compare->comparison().byProtocolStep)
        << compare->statusLabel()->text().toStdString();
    EXPECT_TRUE(compare->statusLabel()->text().contains(QStringLiteral("protocol step")))
        << compare->statusLabel()->text().toStdString();
    QTableWidget* table = compare->table();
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
}

TEST_F(ProtocolTest, AStepNotPerformedInOneSessionIsShownAsNotPerformed) {
    // The clinician opens the list and ticks two movements by hand.
    EXPECT_FALSE(panel()->movementList()->isVisible()); // folded away until Edit
    QTest::mouseClick(panel()->editButton(), Qt::LeftButton);
    QListWidget* list = panel()->movementList();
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
    const auto steps = m_database->sessionProtocol(post);
    ASSERT_TRUE(steps.has_value());
    ASSERT_EQ(steps->size(), 2U);
    EXPECT_FALSE((*steps)[1].startS.has_value());

    m_window->showPage(ui::WorkstationPage::Compare);
    ui::ComparisonPage* compare = m_window->comparisonPage();
    QTest::mouseClick(compare->latestPairButton(), Qt::LeftButton);
    QTableWidget* table = compare->table();
    const QString missing = panel()->protocolKeys().at(1);
    const int row = rowOf(table, missing);
    ASSERT_GE(row, 0) << compare->statusLabel()->text().toStdString();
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
}
