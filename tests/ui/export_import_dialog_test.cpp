// File > Import recording... and File > Export session data... worked like a user: a simulated raw
// recording imported into the current patient (the new session selected), a bad file refused with
// its line and nothing stored, the session exported as C3D and pseudonymised CSV (no name in the
// file). (The File menu entries that open them are in ui/src/main_window.cpp.)
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/motion_simulator.h"
#include "rehab/reporting/export_data.h"
#include "rehab/session/session_controller.h"
#include "rehab/session/session_import.h"
#include "rehab/storage/database.h"
#include "rehab/ui/export_dialog.h"
#include "rehab/ui/import_dialog.h"
#include "rehab/ui/workstation_context.h"
#include "test_widgets.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <gtest/gtest.h>

using namespace rehab;
using test::child;

namespace {

class ExportImportDialogTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        auto db = storage::Database::open(m_dir.filePath(QStringLiteral("dialogs.sqlite")));
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_database = std::move(*db);
        storage::PatientRecord patient;
        patient.clinicId = QStringLiteral("UI-9");
        patient.displayName = QStringLiteral("Dora Dialog");
        patient.dateOfBirth = QDate(1980, 2, 3);
        patient.heightM = 1.80;
        auto id = m_database->patients().add(patient);
        ASSERT_TRUE(id.has_value());
        m_patientId = *id;
        m_controller = std::make_unique<session::SessionController>(
            std::make_unique<acquisition::SimulatedSuit>(
                acquisition::SimulatedSuitConfig::fullBody()),
            1.75);
        m_context = std::make_unique<ui::WorkstationContext>(*m_controller, *m_database);
        m_context->setCurrentPatient(m_patientId);

        motion::SimulatedRecordingParams params;
        params.simulator.exercise = motion::Exercise::ElbowFlexion;
        params.segments = {motion::Segment::Pelvis, motion::Segment::Thorax,
                           motion::Segment::UpperArmR, motion::Segment::ForearmR};
        params.exerciseDurationS = 4.0;
        params.simulator.calibration.enabled = true;
        params.declareIdentityMounting = true;
        m_raw = m_dir.filePath(QStringLiteral("arm.csv"));
        ASSERT_TRUE(
            motion::writeRawCsvFile(m_raw.toStdString(), motion::simulateRecording(params).raw)
                .has_value());
    }

    void TearDown() override {
        m_context.reset();
        m_controller.reset();
        m_database.reset();
    }

    QTemporaryDir m_dir;
    std::unique_ptr<storage::Database> m_database;
    std::unique_ptr<session::SessionController> m_controller;
    std::unique_ptr<ui::WorkstationContext> m_context;
    std::int64_t m_patientId = 0;
    QString m_raw;
};

TEST_F(ExportImportDialogTest, ImportThenExportThroughTheDialogs) {
    // The dialogs' jobs open connections of their own; their audit entries must still name the
    // window's clinician (issue 18, item 5), not the login name.
    m_database->setClinician(QStringLiteral("Dr. Dialog-Clinician"));
    // A bad file first: the dialog says which line, nothing is stored.
    const QString bad = m_dir.filePath(QStringLiteral("bad.csv"));
    {
        QFile file(bad);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        file.write("# rehabmotion-raw 1\n# rate_hz 0\n");
    }
    auto* importDialog = new ui::ImportDialog(*m_context, m_patientId);
    importDialog->show();
    child<QLineEdit>(importDialog, "importFileEdit")->setText(bad);
    QSignalSpy finished(importDialog, &ui::ImportDialog::importFinished);
    QTest::mouseClick(child<QPushButton>(importDialog, "importButton"), Qt::LeftButton);
    // The import runs on its own thread: the window stays usable meanwhile.
    EXPECT_TRUE(importDialog->isImporting());
    EXPECT_FALSE(child<QPushButton>(importDialog, "importButton")->isEnabled());
    ASSERT_TRUE(finished.wait(60000));
    EXPECT_FALSE(finished.takeFirst().at(0).toBool());
    EXPECT_TRUE(child<QPushButton>(importDialog, "importButton")->isEnabled());
    EXPECT_TRUE(
        child<QLabel>(importDialog, "importStatusLabel")->text().contains(QStringLiteral("Line 2")))
        << child<QLabel>(importDialog, "importStatusLabel")->text().toStdString();
    EXPECT_EQ(importDialog->importedSessionId(), 0);
    ASSERT_TRUE(m_database->sessions().ofPatient(m_patientId)->empty());

    // The good one, as a post-treatment session.
    QSignalSpy sessionsChanged(m_context.get(), &ui::WorkstationContext::sessionsChanged);
    child<QLineEdit>(importDialog, "importFileEdit")->setText(m_raw);
    child<QComboBox>(importDialog, "importKindCombo")
        ->setCurrentIndex(child<QComboBox>(importDialog, "importKindCombo")
                              ->findData(static_cast<int>(storage::SessionKind::PostTreatment)));
    QTest::mouseClick(child<QPushButton>(importDialog, "importButton"), Qt::LeftButton);
    ASSERT_TRUE(finished.wait(60000));
    EXPECT_TRUE(finished.takeFirst().at(0).toBool());
    const std::int64_t sessionId = importDialog->importedSessionId();
    ASSERT_GT(sessionId, 0)
        << child<QLabel>(importDialog, "importStatusLabel")->text().toStdString();
    EXPECT_TRUE(child<QLabel>(importDialog, "importStatusLabel")
                    ->text()
                    .contains(QStringLiteral("SIMULATED")));
    EXPECT_EQ(sessionsChanged.count(), 1);
    EXPECT_EQ(m_context->selectedSessionId(), sessionId);
    auto stored = m_database->sessions().get(sessionId);
    ASSERT_TRUE(stored.has_value());
    EXPECT_EQ(stored->kind, storage::SessionKind::PostTreatment);
    importDialog->close();

    // Export as C3D, then as pseudonymised angles CSV.
    auto* exportDialog = new ui::ExportDialog(*m_context, sessionId);
    exportDialog->show();
    ui::ExportDialog* guard = exportDialog;
    QSignalSpy exported(exportDialog, &ui::ExportDialog::exported);
    QSignalSpy exportFinished(exportDialog, &ui::ExportDialog::exportFinished);
    child<QComboBox>(exportDialog, "exportFormatCombo")
        ->setCurrentIndex(child<QComboBox>(exportDialog, "exportFormatCombo")
                              ->findData(static_cast<int>(reporting::ExportFormat::C3d)));
    const QString c3d = m_dir.filePath(QStringLiteral("session.c3d"));
    child<QLineEdit>(exportDialog, "exportFileEdit")->setText(c3d);
    QTest::mouseClick(child<QPushButton>(exportDialog, "exportButton"), Qt::LeftButton);
    EXPECT_TRUE(exportDialog->isExporting()); // on its own thread
    ASSERT_TRUE(exportFinished.wait(60000));
    ASSERT_EQ(exported.count(), 1)
        << child<QLabel>(exportDialog, "exportStatusLabel")->text().toStdString();
    EXPECT_TRUE(QFile::exists(c3d));

    child<QComboBox>(exportDialog, "exportFormatCombo")
        ->setCurrentIndex(child<QComboBox>(exportDialog, "exportFormatCombo")
                              ->findData(static_cast<int>(reporting::ExportFormat::AnglesCsv)));
    EXPECT_TRUE(child<QLineEdit>(exportDialog, "exportFileEdit")
                    ->text()
                    .endsWith(QStringLiteral("session.csv")))
        << "the suffix follows the format";
    child<QCheckBox>(exportDialog, "exportPseudonymiseCheck")->setChecked(true);
    QTest::mouseClick(child<QPushButton>(exportDialog, "exportButton"), Qt::LeftButton);
    ASSERT_TRUE(exportFinished.wait(60000));
    ASSERT_EQ(exported.count(), 2)
        << child<QLabel>(exportDialog, "exportStatusLabel")->text().toStdString();
    QFile csv(child<QLineEdit>(exportDialog, "exportFileEdit")->text());
    ASSERT_TRUE(csv.open(QIODevice::ReadOnly));
    const QByteArray bytes = csv.readAll();
    EXPECT_TRUE(bytes.contains("elbow_r_flexion"));
    EXPECT_TRUE(bytes.contains("SIMULATED"));
    EXPECT_FALSE(bytes.contains("Dora"));
    EXPECT_FALSE(bytes.contains("Dialog"));
    EXPECT_FALSE(bytes.contains("1980-02-03"));
    ASSERT_EQ(guard, exportDialog);
    exportDialog->close();

    const auto log = m_database->audit().entries(m_patientId);
    ASSERT_TRUE(log.has_value());
    int imports = 0;
    int exports = 0;
    for (const storage::AuditEntry& entry : *log) {
        if (entry.action == QStringLiteral("import") || entry.action == QStringLiteral("export")) {
            EXPECT_EQ(entry.clinician, QStringLiteral("Dr. Dialog-Clinician"))
                << entry.detail.toStdString();
            (entry.action == QStringLiteral("import") ? imports : exports) += 1;
        }
    }
    EXPECT_EQ(imports, 1);
    // The two files; the angles CSV also reads the patient for its header (an export too).
    EXPECT_GE(exports, 2);
    EXPECT_TRUE(std::any_of(log->begin(), log->end(), [&](const storage::AuditEntry& e) {
        return e.detail.endsWith(QFileInfo(c3d).absoluteFilePath());
    }));
}

TEST_F(ExportImportDialogTest, TheTwoSessionsOfAComparisonAreOfferedAndTheChosenOneIsWritten) {
    // Issue 20: from Compare, the export dialog named a session other than the two compared.
    session::ImportOptions options;
    options.kind = storage::SessionKind::PreTreatment;
    const auto before = session::importRawRecording(*m_database, m_patientId, m_raw, options);
    options.kind = storage::SessionKind::PostTreatment;
    const auto after = session::importRawRecording(*m_database, m_patientId, m_raw, options);
    ASSERT_TRUE(before.has_value() && after.has_value());

    auto* dialog = new ui::ExportDialog(*m_context, after->sessionId);
    dialog->offerSessions({{before->sessionId, QStringLiteral("Before")},
                           {after->sessionId, QStringLiteral("After")}});
    dialog->show();
    auto* choice = dialog->findChild<QComboBox*>(QStringLiteral("exportSessionCombo"));
    ASSERT_NE(choice, nullptr);
    EXPECT_TRUE(choice->isVisible());
    EXPECT_EQ(choice->currentText(), QStringLiteral("After"));
    EXPECT_EQ(dialog->sessionId(), after->sessionId);
    const QString afterStem = QStringLiteral("session-%1").arg(after->sessionId);
    EXPECT_EQ(QFileInfo(child<QLineEdit>(dialog, "exportFileEdit")->text()).completeBaseName(),
              afterStem);

    // Before chosen: the dialog's title and its made-up file name follow.
    choice->setCurrentIndex(choice->findText(QStringLiteral("Before")));
    EXPECT_EQ(dialog->sessionId(), before->sessionId);
    EXPECT_TRUE(dialog->windowTitle().contains(QString::number(before->sessionId)));
    EXPECT_EQ(QFileInfo(child<QLineEdit>(dialog, "exportFileEdit")->text()).completeBaseName(),
              QStringLiteral("session-%1").arg(before->sessionId));
    const QString path = m_dir.filePath(QStringLiteral("chosen.csv"));
    child<QLineEdit>(dialog, "exportFileEdit")->setText(path);
    QSignalSpy finished(dialog, &ui::ExportDialog::exportFinished);
    ASSERT_TRUE(dialog->exportNow());
    EXPECT_FALSE(choice->isEnabled()); // the session of the file being written stays chosen
    ASSERT_TRUE(finished.wait(60000));
    EXPECT_TRUE(choice->isEnabled());
    ASSERT_TRUE(finished.takeFirst().at(0).toBool())
        << child<QLabel>(dialog, "exportStatusLabel")->text().toStdString();
    // The audit log says which session left the database: the one chosen.
    const auto log = m_database->audit().entries(m_patientId);
    ASSERT_TRUE(log.has_value());
    const auto exportOf = [&](std::int64_t id) {
        return std::count_if(log->begin(), log->end(), [&](const storage::AuditEntry& e) {
            return e.action == QStringLiteral("export") &&
                   e.detail.startsWith(QStringLiteral("session %1 exported").arg(id));
        });
    };
    EXPECT_EQ(exportOf(before->sessionId), 1);
    EXPECT_EQ(exportOf(after->sessionId), 0);
    // A file name the user chose stays when the session changes.
    choice->setCurrentIndex(choice->findText(QStringLiteral("After")));
    EXPECT_EQ(child<QLineEdit>(dialog, "exportFileEdit")->text(), path);
    dialog->close();

    // One session only: no choice shown.
    auto* single = new ui::ExportDialog(*m_context, after->sessionId);
    single->show();
    EXPECT_FALSE(single->findChild<QComboBox*>(QStringLiteral("exportSessionCombo"))->isVisible());
    single->close();
}

TEST_F(ExportImportDialogTest, ClosingDuringAnImportFinishesItFirst) {
    // Closing the dialog neither abandons a half-stored session nor blocks the window: the
    // dialog hides at once and goes away when the session is stored.
    QPointer<ui::ImportDialog> dialog = new ui::ImportDialog(*m_context, m_patientId);
    dialog->show();
    child<QLineEdit>(dialog, "importFileEdit")->setText(m_raw);
    ASSERT_TRUE(dialog->importNow());
    dialog->close();
    ASSERT_FALSE(dialog.isNull());
    EXPECT_FALSE(dialog->isVisible());
    ASSERT_TRUE(QTest::qWaitFor([&] { return dialog.isNull(); }, 60000));
    const auto sessions = m_database->sessions().ofPatient(m_patientId);
    ASSERT_TRUE(sessions.has_value());
    EXPECT_EQ(sessions->size(), 1U);
}

} // namespace
