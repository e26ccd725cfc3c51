// File > Export report...: the dialog previews every page of the report (painted by the PDF's
// renderer), re-lays it out when the paper changes, saves the PDF, and says why when it cannot;
// the main window's action opens it non-modally for the selected session.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/session/session_controller.h"
#include "rehab/ui/report_dialog.h"
#include "rehab/ui/workstation_context.h"
#include "report_fixture.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace rehab::ui {
namespace {

class ReportDialogTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        auto db = storage::Database::open(m_dir.filePath(QStringLiteral("report.sqlite")));
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_database = std::move(*db);
        m_controller = std::make_unique<session::SessionController>(
            std::make_unique<acquisition::SimulatedSuit>(
                acquisition::SimulatedSuitConfig::fullBody()),
            1.75);
        m_context = std::make_unique<WorkstationContext>(*m_controller, *m_database);
        auto patient = m_database->addPatient(testing::fixturePatient());
        ASSERT_TRUE(patient.has_value());
        testing::FixtureSession s;
        s.startedAtUtc = QDateTime(QDate(2026, 10, 1), QTime(9, 0), Qt::UTC);
        s.durationS = 20.0;
        s.angles = testing::fixtureAngles(1.0);
        auto before = testing::storeFixtureSession(*m_database, *patient, s);
        s.startedAtUtc = s.startedAtUtc.addDays(30);
        s.angles = testing::fixtureAngles(1.2);
        auto after = testing::storeFixtureSession(*m_database, *patient, s);
        ASSERT_TRUE(before.has_value() && after.has_value());
        m_before = *before;
        m_after = *after;
    }

    QTemporaryDir m_dir;
    std::unique_ptr<storage::Database> m_database;
    std::unique_ptr<session::SessionController> m_controller;
    std::unique_ptr<WorkstationContext> m_context;
    std::int64_t m_before = 0;
    std::int64_t m_after = 0;
};

TEST_F(ReportDialogTest, PreviewShowsEveryPageAndFollowsThePaper) {
    ReportDialog dialog(*m_context, m_before, std::nullopt);
    dialog.show();
    ASSERT_NE(dialog.document(), nullptr);
    EXPECT_FALSE(dialog.isModal());
    EXPECT_GE(dialog.previewPageCount(), 1);
    EXPECT_EQ(dialog.previewPageCount(), dialog.document()->pageCount());
    auto* first = dialog.findChild<QLabel*>(QStringLiteral("reportPage1"));
    ASSERT_NE(first, nullptr);
    // A4 at the preview's 80 dpi: 595 pt wide -> 661 px (times the device pixel ratio).
    EXPECT_NEAR(first->pixmap().deviceIndependentSize().width(), 595.0 * 80.0 / 72.0, 1.0);
    EXPECT_DOUBLE_EQ(dialog.document()->pageSizePt().width(), 595.0);
    dialog.paperCombo()->setCurrentIndex(1); // Letter
    EXPECT_DOUBLE_EQ(dialog.document()->pageSizePt().width(), 612.0);
}

TEST_F(ReportDialogTest, SavesThePdfOfAComparison) {
    ReportDialog dialog(*m_context, m_after, m_before);
    QSignalSpy saved(&dialog, &ReportDialog::saved);
    const QString pdf = m_dir.filePath(QStringLiteral("comparison.pdf"));
    dialog.pseudonymiseBox()->setChecked(true);
    ASSERT_TRUE(dialog.saveTo(pdf));
    EXPECT_EQ(saved.count(), 1);
    EXPECT_TRUE(QFileInfo(pdf).size() > 1000);
}

TEST_F(ReportDialogTest, SayWhyWhenTheFileCannotBeWritten) {
    ReportDialog dialog(*m_context, m_before, std::nullopt);
    dialog.show();
    EXPECT_FALSE(dialog.saveTo(m_dir.path())); // a folder
    EXPECT_TRUE(dialog.messageLabel()->isVisible());
    EXPECT_TRUE(dialog.messageLabel()->text().contains(QStringLiteral("folder")));
}

TEST_F(ReportDialogTest, AnUnknownSessionDisablesSaving) {
    ReportDialog dialog(*m_context, 424242, std::nullopt);
    EXPECT_EQ(dialog.document(), nullptr);
    EXPECT_FALSE(dialog.saveButton()->isEnabled());
    EXPECT_FALSE(dialog.messageLabel()->text().isEmpty());
}

} // namespace
} // namespace rehab::ui
