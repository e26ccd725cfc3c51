// The Patients page worked like a user: create a patient through the dialog (a field's message
// shown under that field, corrected, saved), search as you type, edit, delete after a confirmation
// that says what goes and that the audit log records it, and the patient's sessions with replay
// and compare requests going out through the workstation context.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/units.h"
#include "rehab/session/app_settings.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/ui/patient_dialog.h"
#include "rehab/ui/patients_page.h"
#include "rehab/ui/session_details_dialog.h"
#include "rehab/ui/workstation_context.h"
#include "test_widgets.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPointer>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <gtest/gtest.h>

using namespace rehab;
using storage::PatientField;
using test::child;

namespace {

constexpr int kCloseTimeoutMs = 5000;
/// The patient's sessions are read on the patient service's worker thread (a few ms here).
constexpr int kSessionsTimeoutMs = 10000;

class PatientsPageTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        auto db = storage::Database::open(m_dir.filePath(QStringLiteral("patients.sqlite")));
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_database = std::move(*db);
        m_database->setClinician(QStringLiteral("Dr Test"));
        // Never started: the page needs the controller only to know whether it records.
        m_controller = std::make_unique<session::SessionController>(
            std::make_unique<acquisition::SimulatedSuit>(
                acquisition::SimulatedSuitConfig::fullBody()),
            1.75);
        m_context = std::make_unique<ui::WorkstationContext>(*m_controller, *m_database);
    }

    void TearDown() override {
        m_page.reset();
        m_context.reset();
        m_controller.reset();
        m_database.reset();
    }

    void openPage() {
        m_page = std::make_unique<ui::PatientsPage>(*m_context);
        m_page->resize(1100, 700);
        m_page->show();
    }

    /// The session list is read off the GUI thread: true once the table shows `rows` sessions.
    bool sessionRowsShown(int rows) const {
        return QTest::qWaitFor(
            [&] { return child<QTableWidget>(m_page, "sessionTable")->rowCount() == rows; },
            kSessionsTimeoutMs);
    }

    std::int64_t addPatient(const QString& clinicId, const QString& name,
                            const QString& diagnosis = {}) {
        storage::PatientRecord p;
        p.clinicId = clinicId;
        p.displayName = name;
        p.heightM = 1.70;
        p.diagnosis = diagnosis;
        auto id = m_database->patients().add(p);
        EXPECT_TRUE(id.has_value()) << (id ? "" : id.error().message);
        return id.value_or(0);
    }

    std::int64_t addSession(std::int64_t patientId, storage::SessionKind kind, bool simulated,
                            const QDateTime& startUtc, double elbowMaxDeg) {
        storage::SessionRecord s;
        s.patientId = patientId;
        s.startedAtUtc = startUtc;
        s.durationS = 30.0;
        s.kind = kind;
        s.exercise = QStringLiteral("Elbow flexion");
        s.sourceDescription =
            simulated ? QStringLiteral("Simulated sensor suit") : QStringLiteral("Bluetooth nodes");
        s.simulated = simulated;
        s.sampleRateHz = 100.0;
        motion::AngleSummary elbow;
        elbow.channel = motion::AngleChannel::ElbowRFlexion;
        elbow.sampleCount = 3000;
        elbow.minRad = motion::degToRad(5.0);
        elbow.maxRad = motion::degToRad(elbowMaxDeg);
        s.ranges.push_back(elbow);
        auto id = m_database->sessions().add(s);
        EXPECT_TRUE(id.has_value()) << (id ? "" : id.error().message);
        return id.value_or(0);
    }

    static QAbstractButton* okButton(ui::PatientDialog* dialog) {
        auto* box = dialog->findChild<QDialogButtonBox*>();
        return box != nullptr ? box->button(QDialogButtonBox::Ok) : nullptr;
    }

    QStringList listedTexts() const {
        QStringList texts;
        for (int row = 0; row < child<QListWidget>(m_page, "patientList")->count(); ++row) {
            texts << child<QListWidget>(m_page, "patientList")->item(row)->text();
        }
        return texts;
    }

    QTemporaryDir m_dir;
    std::unique_ptr<storage::Database> m_database;
    std::unique_ptr<session::SessionController> m_controller;
    std::unique_ptr<ui::WorkstationContext> m_context;
    std::unique_ptr<ui::PatientsPage> m_page;
};

} // namespace

TEST_F(PatientsPageTest, CreatesAPatientShowingFieldErrorsNextToTheFields) {
    openPage();
    EXPECT_EQ(child<QListWidget>(m_page, "patientList")->count(), 0);
    QTest::mouseClick(child<QPushButton>(m_page, "newPatientButton"), Qt::LeftButton);
    QPointer<ui::PatientDialog> dialog = m_page->patientDialog();
    ASSERT_FALSE(dialog.isNull());
    ASSERT_TRUE(dialog->isVisible());

    // A name and an impossible height, no clinic ID.
    QTest::keyClicks(child<QLineEdit>(dialog, "nameEdit"), QStringLiteral("Ada Example"));
    child<QDoubleSpinBox>(dialog, "heightEdit")->setValue(30.0); // centimetres, the default unit
    QTest::mouseClick(okButton(dialog), Qt::LeftButton);
    ASSERT_FALSE(dialog.isNull());
    EXPECT_TRUE(dialog->isVisible()); // refused: the form stays with what was typed
    QLabel* clinicError = dialog->fieldErrorLabel(PatientField::ClinicId);
    QLabel* heightError = dialog->fieldErrorLabel(PatientField::Height);
    QLabel* nameError = dialog->fieldErrorLabel(PatientField::DisplayName);
    ASSERT_NE(clinicError, nullptr);
    EXPECT_FALSE(clinicError->isHidden());
    EXPECT_EQ(clinicError->text(), QStringLiteral("Clinic ID is required."));
    EXPECT_FALSE(heightError->isHidden());
    EXPECT_EQ(heightError->text(), QStringLiteral("Height must be between 50 and 250 cm."));
    EXPECT_TRUE(nameError->isHidden());
    // The message sits right under its field, not in a box of its own.
    const QPoint fieldBottom =
        child<QLineEdit>(dialog, "clinicIdEdit")
            ->mapTo(dialog.data(), QPoint(0, child<QLineEdit>(dialog, "clinicIdEdit")->height()));
    const QPoint errorTop = clinicError->mapTo(dialog.data(), QPoint(0, 0));
    EXPECT_GE(errorTop.y(), fieldBottom.y());
    EXPECT_LT(errorTop.y() - fieldBottom.y(), 20);
    EXPECT_EQ(child<QLineEdit>(dialog, "nameEdit")->text(), QStringLiteral("Ada Example"));
    EXPECT_TRUE(m_database->patients().all()->empty());

    // Correcting a field takes its message away at once.
    QTest::keyClicks(child<QLineEdit>(dialog, "clinicIdEdit"), QStringLiteral("P-0001"));
    EXPECT_TRUE(clinicError->isHidden());
    child<QDoubleSpinBox>(dialog, "heightEdit")->setValue(168.0);
    EXPECT_TRUE(heightError->isHidden());
    QTest::mouseClick(okButton(dialog), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor([&] { return dialog.isNull(); }, kCloseTimeoutMs));

    const auto patients = m_database->patients().all();
    ASSERT_TRUE(patients.has_value());
    ASSERT_EQ(patients->size(), 1u);
    EXPECT_EQ(patients->front().clinicId, QStringLiteral("P-0001"));
    EXPECT_DOUBLE_EQ(patients->front().heightM, 1.68);
    EXPECT_EQ(m_context->currentPatientId(), patients->front().id);
    ASSERT_EQ(child<QListWidget>(m_page, "patientList")->count(), 1);
    EXPECT_EQ(child<QListWidget>(m_page, "patientList")->currentRow(), 0);
    EXPECT_TRUE(
        child<QLabel>(m_page, "patientHeader")->text().contains(QStringLiteral("Ada Example")));
    EXPECT_TRUE(child<QLabel>(m_page, "patientDetails")->text().contains(QStringLiteral("168 cm")));

    // A second patient with the same clinic ID: the message is again next to the clinic ID.
    QTest::mouseClick(child<QPushButton>(m_page, "newPatientButton"), Qt::LeftButton);
    dialog = m_page->patientDialog();
    ASSERT_FALSE(dialog.isNull());
    QTest::keyClicks(child<QLineEdit>(dialog, "clinicIdEdit"), QStringLiteral("P-0001"));
    QTest::keyClicks(child<QLineEdit>(dialog, "nameEdit"), QStringLiteral("Bob Example"));
    QTest::mouseClick(okButton(dialog), Qt::LeftButton);
    ASSERT_FALSE(dialog.isNull());
    EXPECT_FALSE(dialog->fieldErrorLabel(PatientField::ClinicId)->isHidden());
    EXPECT_TRUE(dialog->fieldErrorLabel(PatientField::ClinicId)
                    ->text()
                    .contains(QStringLiteral("already has the clinic ID P-0001")));
    dialog->reject();
    ASSERT_TRUE(QTest::qWaitFor([&] { return dialog.isNull(); }, kCloseTimeoutMs));
    EXPECT_EQ(m_database->patients().all()->size(), 1u);
}

TEST_F(PatientsPageTest, ChecksTheStoredRulesForDateAndWeight) {
    openPage();
    m_page->newPatient();
    ui::PatientDialog* dialog = m_page->patientDialog();
    ASSERT_NE(dialog, nullptr);
    child<QLineEdit>(dialog, "clinicIdEdit")->setText(QStringLiteral("P-0002"));
    child<QLineEdit>(dialog, "nameEdit")->setText(QStringLiteral("Cleo Example"));
    child<QCheckBox>(dialog, "dateKnownCheck")->setChecked(true);
    child<QDateEdit>(dialog, "dateOfBirthEdit")->setDate(QDate::currentDate().addDays(3));
    child<QDoubleSpinBox>(dialog, "weightEdit")->setValue(1.0);
    EXPECT_FALSE(dialog->validate());
    EXPECT_EQ(dialog->fieldErrorLabel(PatientField::DateOfBirth)->text(),
              QStringLiteral("The date of birth %1 is in the future (today is %2).")
                  .arg(QDate::currentDate().addDays(3).toString(Qt::ISODate),
                       QDate::currentDate().toString(Qt::ISODate)));
    EXPECT_EQ(dialog->fieldErrorLabel(PatientField::Weight)->text(),
              QStringLiteral("Weight must be between 2 and 400 kg."));
    child<QDateEdit>(dialog, "dateOfBirthEdit")->setDate(QDate(1950, 6, 1));
    child<QDoubleSpinBox>(dialog, "weightEdit")->setValue(0.0); // "not recorded"
    EXPECT_TRUE(dialog->validate());
    EXPECT_FALSE(dialog->patient().weightKg.has_value());
    dialog->reject();
}

TEST_F(PatientsPageTest, SearchesAsYouType) {
    addPatient(QStringLiteral("P-0100"), QStringLiteral("Ada Lovelace"),
               QStringLiteral("frozen shoulder"));
    addPatient(QStringLiteral("P-0101"), QStringLiteral("Grace Hopper"),
               QStringLiteral("knee replacement"));
    addPatient(QStringLiteral("P-0102"), QStringLiteral("Adam Smith"), QStringLiteral("stroke"));
    openPage();
    EXPECT_EQ(child<QListWidget>(m_page, "patientList")->count(), 3);

    QTest::keyClicks(child<QLineEdit>(m_page, "patientSearch"), QStringLiteral("ad"));
    EXPECT_EQ(child<QListWidget>(m_page, "patientList")->count(),
              2); // Ada and Adam, by word prefix
    QTest::keyClicks(child<QLineEdit>(m_page, "patientSearch"), QStringLiteral("a "));
    QTest::keyClicks(child<QLineEdit>(m_page, "patientSearch"), QStringLiteral("shoul"));
    ASSERT_EQ(child<QListWidget>(m_page, "patientList")->count(),
              1); // "ada shoul": every word must match
    EXPECT_TRUE(listedTexts().front().contains(QStringLiteral("Ada Lovelace")));

    child<QLineEdit>(m_page, "patientSearch")->clear();
    EXPECT_EQ(child<QListWidget>(m_page, "patientList")->count(), 3);
    QTest::keyClicks(child<QLineEdit>(m_page, "patientSearch"), QStringLiteral("P-0101"));
    ASSERT_EQ(child<QListWidget>(m_page, "patientList")->count(), 1);
    EXPECT_TRUE(listedTexts().front().contains(QStringLiteral("Grace Hopper")));

    child<QLineEdit>(m_page, "patientSearch")->setText(QStringLiteral("nobody"));
    EXPECT_EQ(child<QListWidget>(m_page, "patientList")->count(), 0);
}

TEST_F(PatientsPageTest, EditsThePatient) {
    const std::int64_t id = addPatient(QStringLiteral("P-0200"), QStringLiteral("Dora Example"));
    openPage();
    child<QListWidget>(m_page, "patientList")->setCurrentRow(0);
    ASSERT_EQ(m_context->currentPatientId(), id);
    QTest::mouseClick(child<QPushButton>(m_page, "editPatientButton"), Qt::LeftButton);
    QPointer<ui::PatientDialog> dialog = m_page->patientDialog();
    ASSERT_FALSE(dialog.isNull());
    EXPECT_TRUE(dialog->isEditing());
    EXPECT_EQ(child<QLineEdit>(dialog, "clinicIdEdit")->text(), QStringLiteral("P-0200"));
    EXPECT_EQ(child<QLineEdit>(dialog, "nameEdit")->text(), QStringLiteral("Dora Example"));

    child<QLineEdit>(dialog, "nameEdit")->clear();
    QTest::mouseClick(okButton(dialog), Qt::LeftButton);
    ASSERT_FALSE(dialog.isNull());
    EXPECT_EQ(dialog->fieldErrorLabel(PatientField::DisplayName)->text(),
              QStringLiteral("Name is required."));
    QTest::keyClicks(child<QLineEdit>(dialog, "nameEdit"), QStringLiteral("Dora Changed"));
    child<QDoubleSpinBox>(dialog, "heightEdit")->setValue(155.0);
    QTest::mouseClick(okButton(dialog), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor([&] { return dialog.isNull(); }, kCloseTimeoutMs));

    const auto stored = m_database->patients().get(id);
    ASSERT_TRUE(stored.has_value());
    EXPECT_EQ(stored->displayName, QStringLiteral("Dora Changed"));
    EXPECT_DOUBLE_EQ(stored->heightM, 1.55);
    ASSERT_EQ(child<QListWidget>(m_page, "patientList")->count(), 1);
    EXPECT_TRUE(listedTexts().front().contains(QStringLiteral("Dora Changed")));
    EXPECT_EQ(m_context->currentPatientId(), id);
}

TEST_F(PatientsPageTest, DeletesAfterConfirmationAndTheAuditLogRecordsIt) {
    const std::int64_t keep = addPatient(QStringLiteral("P-0300"), QStringLiteral("Kept Patient"));
    const std::int64_t id = addPatient(QStringLiteral("P-0301"), QStringLiteral("Erin Example"));
    const QDateTime start = QDateTime::currentDateTimeUtc().addDays(-2);
    addSession(id, storage::SessionKind::PreTreatment, true, start, 100.0);
    addSession(id, storage::SessionKind::PostTreatment, true, start.addDays(1), 120.0);
    openPage();
    m_context->setCurrentPatient(id);
    ASSERT_TRUE(sessionRowsShown(2));

    // First cancelled: nothing happens.
    QTest::mouseClick(child<QPushButton>(m_page, "deletePatientButton"), Qt::LeftButton);
    QPointer<QMessageBox> box = m_page->deleteConfirmation();
    ASSERT_FALSE(box.isNull());
    ASSERT_TRUE(box->isVisible());
    const QString shown = box->text() + u'\n' + box->informativeText();
    EXPECT_TRUE(shown.contains(QStringLiteral("Erin Example"))) << shown.toStdString();
    EXPECT_TRUE(shown.contains(QStringLiteral("P-0301")));
    EXPECT_TRUE(shown.contains(QStringLiteral("2 sessions")));
    EXPECT_TRUE(shown.contains(QStringLiteral("audit log")));
    EXPECT_TRUE(shown.contains(QStringLiteral("Dr Test")));
    QTest::mouseClick(box->button(QMessageBox::Cancel), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor([&] { return box.isNull(); }, kCloseTimeoutMs));
    EXPECT_EQ(m_database->patients().all()->size(), 2u);

    // Then confirmed.
    QSignalSpy status(m_context.get(), &ui::WorkstationContext::statusMessage);
    QTest::mouseClick(child<QPushButton>(m_page, "deletePatientButton"), Qt::LeftButton);
    box = m_page->deleteConfirmation();
    ASSERT_FALSE(box.isNull());
    QTest::mouseClick(box->button(QMessageBox::Yes), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor([&] { return box.isNull(); }, kCloseTimeoutMs));

    const auto patients = m_database->patients().all();
    ASSERT_TRUE(patients.has_value());
    ASSERT_EQ(patients->size(), 1u);
    EXPECT_EQ(patients->front().id, keep);
    EXPECT_FALSE(m_context->currentPatientId() == id);
    EXPECT_EQ(child<QListWidget>(m_page, "patientList")->count(), 1);

    const auto log = m_database->audit().entries();
    ASSERT_TRUE(log.has_value());
    const auto entry = std::find_if(log->begin(), log->end(), [](const storage::AuditEntry& e) {
        return e.action == QStringLiteral("delete");
    });
    ASSERT_NE(entry, log->end());
    // The entry keeps the internal number only, not the clinic id (issue 18).
    EXPECT_EQ(entry->patientId, id);
    EXPECT_TRUE(entry->patientClinicId.isEmpty());
    EXPECT_EQ(entry->clinician, QStringLiteral("Dr Test"));
    EXPECT_TRUE(entry->detail.contains(QStringLiteral("2 sessions")));
    ASSERT_GE(status.count(), 1);
    EXPECT_TRUE(status.last().at(0).toString().contains(QStringLiteral("Audit entry")));
}

TEST_F(PatientsPageTest, ListsTheSessionsAndAsksForReplayAndComparison) {
    const std::int64_t id = addPatient(QStringLiteral("P-0400"), QStringLiteral("Finn Example"));
    const QDateTime start = QDateTime::currentDateTimeUtc().addDays(-7);
    const std::int64_t pre = addSession(id, storage::SessionKind::PreTreatment, false, start, 90.0);
    const std::int64_t post =
        addSession(id, storage::SessionKind::PostTreatment, true, start.addDays(5), 125.0);
    openPage();
    QSignalSpy replays(m_context.get(), &ui::WorkstationContext::replayRequested);
    QSignalSpy comparisons(m_context.get(), &ui::WorkstationContext::comparisonRequested);

    child<QListWidget>(m_page, "patientList")->setCurrentRow(0);
    EXPECT_EQ(m_context->currentPatientId(), id);
    QTableWidget* table = child<QTableWidget>(m_page, "sessionTable");
    ASSERT_TRUE(sessionRowsShown(2));
    // Newest first.
    EXPECT_EQ(table->item(0, ui::PatientsPage::KindColumn)->text(),
              QStringLiteral("Post-treatment"));
    EXPECT_EQ(table->item(0, ui::PatientsPage::DataColumn)->text(), QStringLiteral("Simulated"));
    EXPECT_EQ(table->item(1, ui::PatientsPage::KindColumn)->text(),
              QStringLiteral("Pre-treatment"));
    EXPECT_EQ(table->item(1, ui::PatientsPage::DataColumn)->text(), QStringLiteral("Measured"));
    EXPECT_EQ(table->item(0, ui::PatientsPage::ExerciseColumn)->text(),
              QStringLiteral("Elbow flexion"));
    EXPECT_EQ(table->item(0, ui::PatientsPage::DurationColumn)->text(), QStringLiteral("30 s"));
    EXPECT_EQ(table->item(0, ui::PatientsPage::StatusColumn)->text(), QStringLiteral("Complete"));
    EXPECT_TRUE(table->item(0, ui::PatientsPage::RangesColumn)
                    ->text()
                    .contains(QStringLiteral("Right elbow flexion 5–125°")));
    EXPECT_FALSE(child<QPushButton>(m_page, "replaySessionButton")->isEnabled());
    EXPECT_FALSE(child<QPushButton>(m_page, "compareSessionsButton")->isEnabled());

    // One session chosen: it is the selected session; replay by button and by double-click.
    table->selectRow(1);
    EXPECT_EQ(m_context->selectedSessionId(), pre);
    ASSERT_TRUE(child<QPushButton>(m_page, "replaySessionButton")->isEnabled());
    QTest::mouseClick(child<QPushButton>(m_page, "replaySessionButton"), Qt::LeftButton);
    ASSERT_EQ(replays.count(), 1);
    EXPECT_EQ(replays.at(0).at(0).toLongLong(), pre);
    const QRect cell = table->visualItemRect(table->item(0, 0));
    // A double-click is a press and release followed by the double-click event, as a mouse sends.
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    ASSERT_EQ(replays.count(), 2);
    EXPECT_EQ(replays.at(1).at(0).toLongLong(), post);

    // Two chosen: compare, the older one as "before".
    table->clearSelection();
    ASSERT_TRUE(m_page->selectSession(post));
    table->selectionModel()->select(table->model()->index(1, 0),
                                    QItemSelectionModel::Select | QItemSelectionModel::Rows);
    ASSERT_EQ(m_page->selectedSessionIds().size(), 2u);
    ASSERT_TRUE(child<QPushButton>(m_page, "compareSessionsButton")->isEnabled());
    QTest::mouseClick(child<QPushButton>(m_page, "compareSessionsButton"), Qt::LeftButton);
    ASSERT_EQ(comparisons.count(), 1);
    EXPECT_EQ(comparisons.at(0).at(0).toLongLong(), pre);
    EXPECT_EQ(comparisons.at(0).at(1).toLongLong(), post);

    // For a person to look at (not checked): the page as the clinician sees it.
    m_page->grab().save(QDir::temp().filePath(QStringLiteral("rehab_patients_page.png")));

    // A session stored elsewhere (the capture page) appears when the context says so.
    addSession(id, storage::SessionKind::FollowUp, false, start.addDays(6), 130.0);
    m_context->notifySessionsChanged();
    EXPECT_TRUE(sessionRowsShown(3));
    EXPECT_EQ(table->item(0, ui::PatientsPage::KindColumn)->text(), QStringLiteral("Follow-up"));
}

TEST_F(PatientsPageTest, TheHeightIsTypedInTheSettingsUnitAndAFieldShowsWhatIsWrongUntilFixed) {
    openPage();
    QTest::mouseClick(child<QPushButton>(m_page, "newPatientButton"), Qt::LeftButton);
    QPointer<ui::PatientDialog> dialog = m_page->patientDialog();
    ASSERT_FALSE(dialog.isNull());
    EXPECT_EQ(dialog->heightUnit(), session::HeightUnit::Centimetres); // the Settings' default
    EXPECT_TRUE(
        child<QDoubleSpinBox>(dialog, "heightEdit")->suffix().contains(QStringLiteral("cm")));
    EXPECT_TRUE(child<QDoubleSpinBox>(dialog, "heightInchesEdit")->isHidden());
    QTest::keyClicks(child<QLineEdit>(dialog, "clinicIdEdit"), QStringLiteral("P-UNIT"));
    QTest::keyClicks(child<QLineEdit>(dialog, "nameEdit"), QStringLiteral("Una Unit"));

    // Metres typed into the centimetre field (0.1 cm steps): refused, saying which unit and what
    // to type.
    QDoubleSpinBox* height = child<QDoubleSpinBox>(dialog, "heightEdit");
    height->selectAll();
    QTest::keyClicks(height, QStringLiteral("1.7"));
    // A birth date in the future: refused, saying so.
    child<QCheckBox>(dialog, "dateKnownCheck")->setChecked(true);
    const QDate future = QDate::currentDate().addYears(5);
    child<QDateEdit>(dialog, "dateOfBirthEdit")->setDate(future);
    QTest::mouseClick(okButton(dialog), Qt::LeftButton);
    ASSERT_FALSE(dialog.isNull());
    QLabel* heightError = dialog->fieldErrorLabel(PatientField::Height);
    QLabel* dateError = dialog->fieldErrorLabel(PatientField::DateOfBirth);
    EXPECT_FALSE(heightError->isHidden());
    EXPECT_TRUE(heightError->text().contains(QStringLiteral("centimetres")));
    EXPECT_TRUE(heightError->text().contains(QStringLiteral("for 1.70 m, type 170")))
        << heightError->text().toStdString();
    EXPECT_FALSE(dateError->isHidden());
    EXPECT_TRUE(dateError->text().contains(QStringLiteral("in the future")));
    EXPECT_TRUE(dateError->text().contains(future.toString(Qt::ISODate)));
    // The fields themselves are marked, and the summary says to fix them.
    EXPECT_TRUE(height->property("invalid").toBool());
    EXPECT_TRUE(child<QDateEdit>(dialog, "dateOfBirthEdit")->property("invalid").toBool());
    EXPECT_TRUE(height->styleSheet().contains(QStringLiteral("#b00020")));
    EXPECT_FALSE(child<QLabel>(dialog, "patientDialogError")->isHidden());

    // Fixing one field leaves the summary; fixing the last takes it away.
    height->selectAll();
    QTest::keyClicks(height, QStringLiteral("172"));
    EXPECT_TRUE(heightError->isHidden());
    EXPECT_FALSE(height->property("invalid").toBool());
    EXPECT_FALSE(child<QLabel>(dialog, "patientDialogError")->isHidden());
    child<QDateEdit>(dialog, "dateOfBirthEdit")->setDate(QDate(1961, 4, 12));
    EXPECT_TRUE(dateError->isHidden());
    EXPECT_TRUE(child<QLabel>(dialog, "patientDialogError")->isHidden());
    QTest::mouseClick(okButton(dialog), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor([&] { return dialog.isNull(); }, kCloseTimeoutMs));
    auto patients = m_database->patients().all();
    ASSERT_TRUE(patients.has_value());
    ASSERT_EQ(patients->size(), 1U);
    EXPECT_DOUBLE_EQ(patients->front().heightM, 1.72); // 172 cm, not 1.00 m

    // Settings in feet and inches: the same patient edits as 5 ft 7.7 in (1.72 m / 0.0254 m per
    // inch = 67.72 in, shown to 0.1 in), and 5 ft 8 in is saved as 68 x 0.0254 m.
    session::AppSettings settings(m_dir.filePath(QStringLiteral("units.conf")));
    settings.setHeightUnit(session::HeightUnit::FeetInches);
    m_context->setSettings(&settings);
    QTest::mouseClick(child<QPushButton>(m_page, "editPatientButton"), Qt::LeftButton);
    dialog = m_page->patientDialog();
    ASSERT_FALSE(dialog.isNull());
    EXPECT_EQ(dialog->heightUnit(), session::HeightUnit::FeetInches);
    EXPECT_FALSE(child<QDoubleSpinBox>(dialog, "heightInchesEdit")->isHidden());
    EXPECT_EQ(child<QDoubleSpinBox>(dialog, "heightEdit")->value(), 5.0);
    EXPECT_NEAR(child<QDoubleSpinBox>(dialog, "heightInchesEdit")->value(), 7.7, 1e-9);
    child<QDoubleSpinBox>(dialog, "heightInchesEdit")->setValue(8.0);
    QTest::mouseClick(okButton(dialog), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor([&] { return dialog.isNull(); }, kCloseTimeoutMs));
    // The database keeps a double: the product rounds at 1e-15 m at most.
    EXPECT_NEAR(m_database->patients().get(patients->front().id)->heightM, 68 * 0.0254, 1e-12);
    m_context->setSettings(nullptr);
}

TEST_F(PatientsPageTest, ASessionsKindIsCorrectedAndASessionDeletedBothAudited) {
    const std::int64_t patientId = addPatient(QStringLiteral("P-SES"), QStringLiteral("Sam Ses"));
    const QDateTime day(QDate(2026, 5, 4), QTime(10, 0), Qt::UTC);
    const std::int64_t first =
        addSession(patientId, storage::SessionKind::PreTreatment, true, day, 80.0);
    const std::int64_t second =
        addSession(patientId, storage::SessionKind::FollowUp, true, day.addDays(1), 95.0);
    openPage();
    m_context->setCurrentPatient(patientId);
    ASSERT_TRUE(sessionRowsShown(2));
    ASSERT_TRUE(m_page->selectSession(second));
    ASSERT_TRUE(child<QPushButton>(m_page, "editSessionButton")->isEnabled());
    QTest::mouseClick(child<QPushButton>(m_page, "editSessionButton"), Qt::LeftButton);
    QPointer<ui::SessionDetailsDialog> dialog = m_page->sessionDialog();
    ASSERT_FALSE(dialog.isNull());
    QComboBox* kinds = child<QComboBox>(dialog, "sessionDetailsKind");
    EXPECT_EQ(kinds->currentData().toInt(), static_cast<int>(storage::SessionKind::FollowUp));

    // The list keeps its order and opens below the box, whatever the current item: the item
    // under a given point is always the same one.
    kinds->showPopup();
    QAbstractItemView* list = kinds->view();
    ASSERT_TRUE(QTest::qWaitFor([&] { return list->isVisible(); }, kCloseTimeoutMs));
    const int boxBottom = kinds->mapToGlobal(QPoint(0, kinds->height())).y();
    EXPECT_GE(list->mapToGlobal(QPoint(0, 0)).y(), boxBottom - 2);
    kinds->hidePopup();
    QStringList order;
    for (int i = 0; i < kinds->count(); ++i)
        order << kinds->itemText(i);
    EXPECT_EQ(order, (QStringList{QStringLiteral("Baseline"), QStringLiteral("Pre-treatment"),
                                  QStringLiteral("Post-treatment"), QStringLiteral("Follow-up")}));

    kinds->setCurrentIndex(kinds->findData(static_cast<int>(storage::SessionKind::PostTreatment)));
    child<QLineEdit>(dialog, "sessionDetailsExercise")
        ->setText(QStringLiteral("Elbow flexion, seated"));
    child<QPlainTextEdit>(dialog, "sessionDetailsNotes")
        ->setPlainText(QStringLiteral("Recorded as follow-up by mistake."));
    auto* buttons = dialog->findChild<QDialogButtonBox*>();
    ASSERT_NE(buttons, nullptr);
    QTest::mouseClick(buttons->button(QDialogButtonBox::Save), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor([&] { return dialog.isNull(); }, kCloseTimeoutMs));
    auto corrected = m_database->sessions().get(second);
    ASSERT_TRUE(corrected.has_value());
    EXPECT_EQ(corrected->kind, storage::SessionKind::PostTreatment);
    EXPECT_EQ(corrected->exercise, QStringLiteral("Elbow flexion, seated"));
    EXPECT_EQ(corrected->notes, QStringLiteral("Recorded as follow-up by mistake."));
    EXPECT_TRUE(QTest::qWaitFor(
        [&] {
            return child<QTableWidget>(m_page, "sessionTable")
                       ->item(0, ui::PatientsPage::KindColumn)
                       ->text() == QStringLiteral("Post-treatment");
        },
        kSessionsTimeoutMs));

    // Delete the other one, after the confirmation.
    ASSERT_TRUE(m_page->selectSession(first));
    QTest::mouseClick(child<QPushButton>(m_page, "deleteSessionButton"), Qt::LeftButton);
    QPointer<QMessageBox> confirmation = m_page->deleteConfirmation();
    ASSERT_FALSE(confirmation.isNull());
    EXPECT_TRUE(confirmation->informativeText().contains(QStringLiteral("audit log")));
    QTest::mouseClick(confirmation->button(QMessageBox::Yes), Qt::LeftButton);
    ASSERT_TRUE(QTest::qWaitFor([&] { return confirmation.isNull(); }, kCloseTimeoutMs));
    EXPECT_FALSE(m_database->sessions().get(first).has_value());
    EXPECT_TRUE(sessionRowsShown(1));
    const auto audit = m_database->audit().entries(patientId);
    ASSERT_TRUE(audit.has_value());
    // Newest first: the views of the list read since come before the deletion.
    const auto deletion = std::find_if(audit->begin(), audit->end(), [](const auto& e) {
        return e.action == QStringLiteral("delete");
    });
    ASSERT_NE(deletion, audit->end());
    EXPECT_EQ(deletion->clinician, QStringLiteral("Dr Test"));
    EXPECT_TRUE(deletion->detail.contains(QStringLiteral("session %1").arg(first)));
    const bool updated = std::any_of(audit->begin(), audit->end(), [&](const auto& e) {
        return e.action == QStringLiteral("update") &&
               e.detail.contains(QStringLiteral("session %1").arg(second));
    });
    EXPECT_TRUE(updated);
}
