// The Patients page: find a patient by typing (clinic ID, name, diagnosis, notes), create, edit and
// delete patients, and see the chosen patient's record and sessions, from where a session is
// replayed or two are compared. Choosing a patient or a session here sets the workstation's
// current patient and selected session, which the other pages act on.
#pragma once

#include "rehab/session/records.h"

#include <QPointer>
#include <QWidget>
#include <cstdint>
#include <optional>
#include <vector>

QT_BEGIN_NAMESPACE
class QLabel;
class QLineEdit;
class QListWidget;
class QMessageBox;
class QPushButton;
class QTableWidget;
QT_END_NAMESPACE

namespace rehab::ui {

class PatientDialog;
class SessionDetailsDialog;
class WorkstationContext;

class PatientsPage : public QWidget {
    Q_OBJECT
public:
    /// Columns of sessionTable().
    enum SessionColumn {
        DateColumn,
        KindColumn,
        ExerciseColumn,
        DurationColumn,
        DataColumn,   ///< "Simulated" or "Measured"
        RangesColumn, ///< the largest ranges
        StatusColumn, ///< complete, interrupted, recording
        SessionColumnCount
    };

    explicit PatientsPage(WorkstationContext& context, QWidget* parent = nullptr);
    ~PatientsPage() override;

    // Object names the tests find these parts by (findChild); keep them stable:
    // - "patientSearch" (QLineEdit)
    // - "patientList" (QListWidget)
    // - "newPatientButton" (QPushButton)
    // - "editPatientButton" (QPushButton)
    // - "deletePatientButton" (QPushButton)
    // - "patientHeader" (QLabel)
    // - "patientDetails" (QLabel)
    // - "sessionTable" (QTableWidget)
    // - "replaySessionButton" (QPushButton)
    // - "compareSessionsButton" (QPushButton)
    // - "editSessionButton" (QPushButton)
    // - "deleteSessionButton" (QPushButton)
    /// The open dialog correcting a session, if any.
    SessionDetailsDialog* sessionDialog() const;
    /// The patient dialog while it is open (window-modal, not blocking: see newPatient()).
    PatientDialog* patientDialog() const;
    /// The delete confirmation while it is open.
    QMessageBox* deleteConfirmation() const;

    /// The ids listed, in list order.
    std::vector<std::int64_t> listedPatientIds() const;
    /// Sessions shown for the current patient, in table order (newest first).
    const std::vector<storage::SessionRecord>& sessions() const { return m_sessions; }
    /// The sessions whose rows are selected, in table order.
    std::vector<std::int64_t> selectedSessionIds() const;
    /// Selects the session's row (as a click would); false when it is not listed.
    bool selectSession(std::int64_t sessionId);

public Q_SLOTS:
    /// Opens the dialog for a new patient. It does not block: the page reacts when it closes, so
    /// the live pipeline and any recording carry on while it is open.
    void newPatient();
    /// Opens the dialog with the current patient's record.
    void editPatient();
    /// Asks to confirm, showing what will be deleted and that the audit log records it.
    void deletePatient();
    /// Replays the selected session (context.requestReplay).
    void replaySelected();
    /// Compares the two selected sessions, older as "before" (context.requestComparison).
    void compareSelected();
    /// Opens the (window-modal, non-blocking) correction of the selected session's kind, exercise
    /// and notes; saving is audited.
    void editSelectedSession();
    /// Asks to confirm, then deletes the selected session (audited).
    void deleteSelectedSession();
    /// Reads the list again (search text applied) and the current patient's sessions.
    void reloadPatients();
    /// Asks for the current patient's sessions; the table shows them when they arrive
    /// (sessionsShown()).
    void reloadSessions();

Q_SIGNALS:
    /// The session table shows the answer to the newest reloadSessions() (or is empty without a
    /// patient).
    void sessionsShown();

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void showCurrentPatient();
    void onPatientRowChanged();
    void onSessionSelectionChanged();
    void updateButtons();
    void confirmDeletion(const storage::DeletionPreview& preview);
    std::optional<storage::PatientRecord> listedPatient(std::int64_t id) const;
    const storage::SessionRecord* listedSession(std::int64_t id) const;
    void openDialog(PatientDialog* dialog);
    void showSessions(std::vector<session::SessionRecord> sessions);

    WorkstationContext& m_context;
    std::vector<storage::PatientRecord> m_patients;
    std::vector<storage::SessionRecord> m_sessions;
    /// The newest reloadSessions() request, and the patient whose sessions the table holds.
    std::uint64_t m_sessionsRequest = 0;
    std::optional<std::int64_t> m_sessionsPatientId;
    QLineEdit* m_search = nullptr;
    QLabel* m_listLabel = nullptr;
    QListWidget* m_patientList = nullptr;
    QPushButton* m_newButton = nullptr;
    QPushButton* m_editButton = nullptr;
    QPushButton* m_deleteButton = nullptr;
    QLabel* m_header = nullptr;
    QLabel* m_details = nullptr;
    QLabel* m_sessionsLabel = nullptr;
    QTableWidget* m_sessionTable = nullptr;
    QPushButton* m_replayButton = nullptr;
    QPushButton* m_compareButton = nullptr;
    QPushButton* m_editSessionButton = nullptr;
    QPushButton* m_deleteSessionButton = nullptr;
    QPointer<PatientDialog> m_dialog;
    QPointer<SessionDetailsDialog> m_sessionDialog;
    QPointer<QMessageBox> m_confirmation;
};

} // namespace rehab::ui
