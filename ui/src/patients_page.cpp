// The Patients page: search, the patient list, the patient's record and sessions.
#include "rehab/ui/patients_page.h"

#include "rehab/motion/units.h"
#include "rehab/reporting/report_text.h"
#include "rehab/session/user_message.h"
#include "rehab/ui/angle_chart.h"
#include "rehab/ui/capture_page.h"
#include "rehab/ui/patient_dialog.h"
#include "rehab/ui/session_details_dialog.h"
#include "rehab/ui/workstation_context.h"

#include <QAbstractButton>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <iterator>

namespace rehab::ui {
namespace {

QString sexLabel(storage::Sex sex) {
    switch (sex) {
    case storage::Sex::Female:
        return PatientsPage::tr("female");
    case storage::Sex::Male:
        return PatientsPage::tr("male");
    case storage::Sex::Diverse:
        return PatientsPage::tr("diverse");
    case storage::Sex::Unknown:
        break;
    }
    return PatientsPage::tr("sex not recorded");
}

QString sideLabel(storage::AffectedSide side) {
    switch (side) {
    case storage::AffectedSide::Left:
        return PatientsPage::tr("affected side: left");
    case storage::AffectedSide::Right:
        return PatientsPage::tr("affected side: right");
    case storage::AffectedSide::Both:
        return PatientsPage::tr("affected side: both");
    case storage::AffectedSide::None:
        return PatientsPage::tr("no affected side");
    case storage::AffectedSide::Unknown:
        break;
    }
    return PatientsPage::tr("affected side not recorded");
}

QString statusLabel(storage::SessionStatus status) {
    switch (status) {
    case storage::SessionStatus::Unknown:
        return PatientsPage::tr("Unknown status");
    case storage::SessionStatus::Recording:
        return PatientsPage::tr("Recording");
    case storage::SessionStatus::Interrupted:
        return PatientsPage::tr("Interrupted");
    case storage::SessionStatus::Complete:
        break;
    }
    return PatientsPage::tr("Complete");
}

/// Whole degrees in the window's language; -0.2 is "0", never "-0".
QString wholeDegrees(double rad) {
    return QLocale().toString(std::round(motion::radToDeg(rad)) + 0.0, 'f', 0);
}

/// The three largest ranges of a session, e.g. "Right elbow flexion 2–118°".
QString headlineRanges(const storage::SessionRecord& session) {
    std::vector<motion::AngleSummary> measured;
    std::copy_if(session.ranges.begin(), session.ranges.end(), std::back_inserter(measured),
                 [](const motion::AngleSummary& r) { return r.measured(); });
    std::sort(measured.begin(), measured.end(),
              [](const auto& a, const auto& b) { return a.rangeRad() > b.rangeRad(); });
    QStringList parts;
    for (std::size_t i = 0; i < std::min<std::size_t>(3, measured.size()); ++i) {
        parts << PatientsPage::tr("%1 %2–%3°")
                     .arg(angleChannelLabel(*measured[i].channel))
                     .arg(wholeDegrees(measured[i].minRad), wholeDegrees(measured[i].maxRad));
    }
    return parts.join(QStringLiteral(", "));
}

QString patientListText(const storage::PatientRecord& patient) {
    return QStringLiteral("%1 (%2)").arg(patient.displayName, patient.clinicId);
}

} // namespace

PatientsPage::PatientsPage(WorkstationContext& context, QWidget* parent)
    : QWidget(parent)
    , m_context(context) {
    setObjectName(QStringLiteral("patientsPage"));

    // Left: search, list, the record buttons.
    m_search = new QLineEdit(this);
    m_search->setObjectName(QStringLiteral("patientSearch"));
    m_search->setClearButtonEnabled(true);
    m_listLabel = new QLabel(this);
    m_patientList = new QListWidget(this);
    m_patientList->setObjectName(QStringLiteral("patientList"));
    m_patientList->setSelectionMode(QAbstractItemView::SingleSelection);
    m_newButton = new QPushButton(this);
    m_newButton->setObjectName(QStringLiteral("newPatientButton"));
    m_editButton = new QPushButton(this);
    m_editButton->setObjectName(QStringLiteral("editPatientButton"));
    m_deleteButton = new QPushButton(this);
    m_deleteButton->setObjectName(QStringLiteral("deletePatientButton"));

    auto* left = new QWidget(this);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(m_search);
    leftLayout->addWidget(m_listLabel);
    leftLayout->addWidget(m_patientList, 1);
    auto* recordButtons = new QHBoxLayout;
    recordButtons->addWidget(m_newButton);
    recordButtons->addWidget(m_editButton);
    recordButtons->addWidget(m_deleteButton);
    leftLayout->addLayout(recordButtons);

    // Right: the patient's record and sessions.
    m_header = new QLabel(this);
    m_header->setObjectName(QStringLiteral("patientHeader"));
    QFont headerFont = m_header->font();
    headerFont.setPointSizeF(headerFont.pointSizeF() * 1.3);
    headerFont.setBold(true);
    m_header->setFont(headerFont);
    m_details = new QLabel(this);
    m_details->setObjectName(QStringLiteral("patientDetails"));
    m_details->setWordWrap(true);
    m_details->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_sessionsLabel = new QLabel(this);
    m_sessionTable = new QTableWidget(0, SessionColumnCount, this);
    m_sessionTable->setObjectName(QStringLiteral("sessionTable"));
    m_sessionTable->horizontalHeader()->setStretchLastSection(true);
    m_sessionTable->verticalHeader()->hide();
    m_sessionTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    // Two rows can be chosen for a comparison (Ctrl+click).
    m_sessionTable->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_sessionTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_replayButton = new QPushButton(this);
    m_replayButton->setObjectName(QStringLiteral("replaySessionButton"));
    m_compareButton = new QPushButton(this);
    m_compareButton->setObjectName(QStringLiteral("compareSessionsButton"));
    m_editSessionButton = new QPushButton(this);
    m_editSessionButton->setObjectName(QStringLiteral("editSessionButton"));
    m_deleteSessionButton = new QPushButton(this);
    m_deleteSessionButton->setObjectName(QStringLiteral("deleteSessionButton"));

    auto* right = new QWidget(this);
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    rightLayout->addWidget(m_header);
    rightLayout->addWidget(m_details);
    rightLayout->addWidget(m_sessionsLabel);
    rightLayout->addWidget(m_sessionTable, 1);
    auto* sessionButtons = new QHBoxLayout;
    sessionButtons->addWidget(m_editSessionButton);
    sessionButtons->addWidget(m_deleteSessionButton);
    sessionButtons->addStretch(1);
    sessionButtons->addWidget(m_replayButton);
    sessionButtons->addWidget(m_compareButton);
    rightLayout->addLayout(sessionButtons);

    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->setObjectName(QStringLiteral("patientsSplitter"));
    splitter->addWidget(left);
    splitter->addWidget(right);
    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 3);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(splitter);

    connect(m_search, &QLineEdit::textChanged, this, &PatientsPage::reloadPatients);
    connect(m_patientList, &QListWidget::currentRowChanged, this,
            &PatientsPage::onPatientRowChanged);
    connect(m_patientList, &QListWidget::itemDoubleClicked, this, &PatientsPage::editPatient);
    connect(m_newButton, &QPushButton::clicked, this, &PatientsPage::newPatient);
    connect(m_editButton, &QPushButton::clicked, this, &PatientsPage::editPatient);
    connect(m_deleteButton, &QPushButton::clicked, this, &PatientsPage::deletePatient);
    connect(m_sessionTable, &QTableWidget::itemSelectionChanged, this,
            &PatientsPage::onSessionSelectionChanged);
    connect(m_sessionTable, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
        if (row >= 0 && row < static_cast<int>(m_sessions.size())) {
            m_context.requestReplay(m_sessions[static_cast<std::size_t>(row)].id);
        }
    });
    connect(m_replayButton, &QPushButton::clicked, this, &PatientsPage::replaySelected);
    connect(m_compareButton, &QPushButton::clicked, this, &PatientsPage::compareSelected);
    connect(m_editSessionButton, &QPushButton::clicked, this, &PatientsPage::editSelectedSession);
    connect(m_deleteSessionButton, &QPushButton::clicked, this,
            &PatientsPage::deleteSelectedSession);

    connect(&m_context, &WorkstationContext::patientsChanged, this, &PatientsPage::reloadPatients);
    connect(&m_context, &WorkstationContext::sessionsChanged, this, &PatientsPage::reloadSessions);
    connect(&m_context, &WorkstationContext::currentPatientChanged, this,
            &PatientsPage::showCurrentPatient);
    connect(&m_context.controller(), &session::SessionController::recordingChanged, this,
            &PatientsPage::updateButtons);

    retranslate();
    reloadPatients();
}

PatientsPage::~PatientsPage() {
    // An open dialog or confirmation goes first, while the widgets its signals touch still exist.
    delete m_dialog.data();
    delete m_confirmation.data();
}

PatientDialog* PatientsPage::patientDialog() const {
    return m_dialog;
}

QMessageBox* PatientsPage::deleteConfirmation() const {
    return m_confirmation;
}

void PatientsPage::retranslate() {
    // Short enough for the list's width in German and Chinese; the tooltip says what is searched.
    m_search->setPlaceholderText(tr("Search patients"));
    m_search->setToolTip(tr("Type any words (clinic ID, name, diagnosis, notes); the list shows "
                            "the patients matching all of them."));
    m_listLabel->setText(tr("Patients"));
    m_newButton->setText(tr("&New..."));
    m_newButton->setToolTip(tr("Create a patient record"));
    m_editButton->setText(tr("&Edit..."));
    m_editButton->setToolTip(tr("Change the selected patient's record"));
    m_deleteButton->setText(tr("&Delete..."));
    m_deleteButton->setToolTip(
        tr("Delete the selected patient with all of their sessions and recordings"));
    m_sessionsLabel->setText(tr("Sessions (double-click to replay; select two to compare)"));
    m_sessionTable->setHorizontalHeaderLabels({tr("Date"), tr("Kind"), tr("Exercise"),
                                               tr("Duration"), tr("Data"), tr("Largest ranges"),
                                               tr("Status")});
    m_replayButton->setText(tr("&Replay"));
    m_replayButton->setToolTip(tr("Play the selected session back on the Replay page"));
    m_editSessionButton->setText(tr("Correct session..."));
    m_editSessionButton->setToolTip(
        tr("Correct the selected session's kind, exercise and notes (the measurement stays)"));
    m_deleteSessionButton->setText(tr("Delete session..."));
    m_deleteSessionButton->setToolTip(
        tr("Delete the selected session with its recording (recorded in the audit log)"));
    m_compareButton->setText(tr("&Compare"));
    m_compareButton->setToolTip(
        tr("Compare the two selected sessions: the older one is \"before\""));
}

void PatientsPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        showCurrentPatient();
    }
    QWidget::changeEvent(event);
}

std::vector<std::int64_t> PatientsPage::listedPatientIds() const {
    std::vector<std::int64_t> ids;
    for (int row = 0; row < m_patientList->count(); ++row) {
        ids.push_back(m_patientList->item(row)->data(Qt::UserRole).toLongLong());
    }
    return ids;
}

std::optional<storage::PatientRecord> PatientsPage::listedPatient(std::int64_t id) const {
    const auto it = std::find_if(m_patients.begin(), m_patients.end(),
                                 [id](const storage::PatientRecord& p) { return p.id == id; });
    if (it == m_patients.end()) {
        return std::nullopt;
    }
    return *it;
}

void PatientsPage::reloadPatients() {
    const QString text = m_search->text().trimmed();
    auto patients = m_context.patients().patients(text);
    if (!patients) {
        m_context.showError(tr("The patient list could not be read: %1")
                                .arg(session::userMessage(patients.error())));
        return;
    }
    m_patients = std::move(*patients);
    {
        const QSignalBlocker blocker(m_patientList);
        m_patientList->clear();
        for (const auto& patient : m_patients) {
            auto* item = new QListWidgetItem(patientListText(patient), m_patientList);
            item->setData(Qt::UserRole, QVariant::fromValue<qlonglong>(patient.id));
            item->setToolTip(patient.diagnosis);
        }
    }
    if (!text.isEmpty() && m_patients.empty()) {
        m_listLabel->setText(tr("No patient matches \"%1\".").arg(text));
    } else {
        m_listLabel->setText(tr("Patients"));
    }
    const auto current = m_context.currentPatientId();
    if (current && !listedPatient(*current)) {
        // The current patient may only be filtered out; deleted ones are cleared in
        // deletePatient().
        if (text.isEmpty()) {
            m_context.setCurrentPatient(std::nullopt);
        }
    }
    showCurrentPatient();
}

void PatientsPage::onPatientRowChanged() {
    QListWidgetItem* item = m_patientList->currentItem();
    if (item == nullptr) {
        return; // a search that hides the patient does not unselect them
    }
    // The context's currentPatientChanged() brings the record and sessions up (showCurrentPatient).
    m_context.setCurrentPatient(item->data(Qt::UserRole).toLongLong());
}

void PatientsPage::showCurrentPatient() {
    const auto id = m_context.currentPatientId();
    {
        const QSignalBlocker blocker(m_patientList);
        m_patientList->setCurrentRow(-1);
        if (id) {
            for (int row = 0; row < m_patientList->count(); ++row) {
                if (m_patientList->item(row)->data(Qt::UserRole).toLongLong() == *id) {
                    m_patientList->setCurrentRow(row);
                }
            }
        }
    }
    std::optional<storage::PatientRecord> patient;
    if (id) {
        patient = listedPatient(*id);
        if (!patient) {
            auto stored = m_context.patients().patient(*id);
            if (stored) {
                patient = std::move(*stored);
            }
        }
    }
    if (!patient) {
        m_header->setText(m_patients.empty() && m_search->text().trimmed().isEmpty()
                              ? tr("No patients yet: create one with \"New...\".")
                              : tr("Choose a patient in the list."));
        m_details->clear();
    } else {
        m_header->setText(tr("%1 (clinic ID %2)").arg(patient->displayName, patient->clinicId));
        QStringList facts;
        facts << (patient->dateOfBirth.isValid()
                      ? tr("born %1").arg(patient->dateOfBirth.toString(Qt::ISODate))
                      : tr("date of birth not recorded"));
        facts << sexLabel(patient->sex);
        if (m_context.heightUnit() == session::HeightUnit::FeetInches) {
            // 1 in = 2.54 cm exactly.
            const int totalInches = static_cast<int>(std::lround(patient->heightM / 0.0254));
            facts << tr("height %1 ft %2 in").arg(totalInches / 12).arg(totalInches % 12);
        } else {
            facts << tr("height %1 cm").arg(QLocale().toString(patient->heightM * 100.0, 'f', 0));
        }
        facts << (patient->weightKg
                      ? tr("weight %1 kg").arg(QLocale().toString(*patient->weightKg, 'f', 1))
                      : tr("weight not recorded"));
        facts << sideLabel(patient->affectedSide);
        QString text = facts.join(QStringLiteral(" · "));
        if (!patient->diagnosis.isEmpty()) {
            text += u'\n' + tr("Diagnosis: %1").arg(patient->diagnosis);
        }
        if (!patient->notes.isEmpty()) {
            text += u'\n' + tr("Notes: %1").arg(patient->notes);
        }
        m_details->setText(text);
    }
    reloadSessions();
}

void PatientsPage::reloadSessions() {
    const auto id = m_context.currentPatientId();
    const std::uint64_t request = ++m_sessionsRequest;
    if (id != m_sessionsPatientId) {
        // Another patient: nothing of the previous one stays on screen while theirs are read.
        m_sessionsPatientId = id;
        showSessions({});
    }
    if (!id) {
        Q_EMIT sessionsShown();
        return;
    }
    // Read off the GUI thread (a patient with many sessions takes longer than a frame); only the
    // newest request's answer is shown.
    m_context.patients().sessionsOf(
        *id, this, [this, request](const session::PatientService::SessionsResult& sessions) {
            if (request != m_sessionsRequest) {
                return;
            }
            if (!sessions) {
                m_context.showError(tr("The sessions could not be read: %1")
                                        .arg(session::userMessage(sessions.error())));
                showSessions({});
            } else {
                showSessions(*sessions);
            }
            Q_EMIT sessionsShown();
        });
}

void PatientsPage::showSessions(std::vector<session::SessionRecord> sessions) {
    const std::optional<std::int64_t> selected = m_context.selectedSessionId();
    m_sessions = std::move(sessions);
    {
        const QSignalBlocker blocker(m_sessionTable);
        m_sessionTable->clearSelection();
        m_sessionTable->setRowCount(0);
    }
    {
        const QSignalBlocker blocker(m_sessionTable);
        m_sessionTable->setRowCount(static_cast<int>(m_sessions.size()));
        for (int row = 0; row < static_cast<int>(m_sessions.size()); ++row) {
            const auto& s = m_sessions[static_cast<std::size_t>(row)];
            const QStringList cells = {
                s.startedAtUtc.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                sessionKindLabel(s.kind),
                reporting::ReportText::exerciseName(s.exercise),
                tr("%1 s").arg(QLocale().toString(s.durationS, 'f', 0)),
                s.simulated ? tr("Simulated") : tr("Measured"),
                headlineRanges(s),
                statusLabel(s.status)};
            const QString tip = tr("Session %1 (%2). Double-click to replay it.")
                                    .arg(s.id)
                                    .arg(s.sourceDescription);
            for (int column = 0; column < static_cast<int>(cells.size()); ++column) {
                auto* item = new QTableWidgetItem(cells[column]);
                item->setToolTip(tip);
                item->setData(Qt::UserRole, QVariant::fromValue<qlonglong>(s.id));
                if (column == StatusColumn && s.status != storage::SessionStatus::Complete) {
                    item->setForeground(QColor(0xb0, 0x00, 0x20));
                }
                m_sessionTable->setItem(row, column, item);
            }
            if (selected && s.id == *selected) {
                m_sessionTable->selectRow(row);
            }
        }
    }
    m_sessionTable->resizeColumnsToContents();
    m_sessionTable->horizontalHeader()->setStretchLastSection(true);
    // A selection that no longer exists (another patient, a deleted session) is dropped.
    const auto ids = selectedSessionIds();
    if (selected && std::find(ids.begin(), ids.end(), *selected) == ids.end()) {
        m_context.setSelectedSession(std::nullopt);
    }
    updateButtons();
}

std::vector<std::int64_t> PatientsPage::selectedSessionIds() const {
    std::vector<std::int64_t> ids;
    for (int row = 0; row < m_sessionTable->rowCount(); ++row) {
        const QTableWidgetItem* item = m_sessionTable->item(row, 0);
        if (item != nullptr && item->isSelected()) {
            ids.push_back(item->data(Qt::UserRole).toLongLong());
        }
    }
    return ids;
}

bool PatientsPage::selectSession(std::int64_t sessionId) {
    for (int row = 0; row < static_cast<int>(m_sessions.size()); ++row) {
        if (m_sessions[static_cast<std::size_t>(row)].id == sessionId) {
            m_sessionTable->selectRow(row);
            return true;
        }
    }
    return false;
}

void PatientsPage::onSessionSelectionChanged() {
    const auto ids = selectedSessionIds();
    if (ids.empty()) {
        m_context.setSelectedSession(std::nullopt);
    } else {
        // With two rows selected, the one clicked last is "the" selected session.
        const QTableWidgetItem* current = m_sessionTable->currentItem();
        const qlonglong currentId = current != nullptr && current->isSelected()
                                        ? current->data(Qt::UserRole).toLongLong()
                                        : 0;
        const bool currentSelected = std::find(ids.begin(), ids.end(), currentId) != ids.end();
        m_context.setSelectedSession(currentSelected ? currentId : ids.front());
    }
    updateButtons();
}

void PatientsPage::updateButtons() {
    const bool recording = m_context.controller().isRecording();
    const bool havePatient = m_context.currentPatientId().has_value();
    const std::size_t selected = selectedSessionIds().size();
    m_newButton->setEnabled(m_dialog == nullptr);
    m_editButton->setEnabled(havePatient && m_dialog == nullptr);
    // The patient being recorded must not disappear under the recorder.
    m_deleteButton->setEnabled(havePatient && !recording && m_confirmation == nullptr);
    m_deleteButton->setToolTip(recording ? tr("A patient cannot be deleted while recording.")
                                         : tr("Delete the selected patient with all of their "
                                              "sessions and recordings"));
    // The recording belongs to the patient chosen when it started; keep that patient in view.
    m_patientList->setEnabled(!recording);
    m_search->setEnabled(!recording);
    m_replayButton->setEnabled(selected == 1);
    m_compareButton->setEnabled(selected == 2);
    m_editSessionButton->setEnabled(selected == 1 && m_sessionDialog == nullptr);
    m_deleteSessionButton->setEnabled(selected == 1 && !recording && m_confirmation == nullptr);
}

const storage::SessionRecord* PatientsPage::listedSession(std::int64_t id) const {
    const auto it = std::find_if(m_sessions.begin(), m_sessions.end(),
                                 [id](const auto& s) { return s.id == id; });
    return it == m_sessions.end() ? nullptr : &*it;
}

void PatientsPage::editSelectedSession() {
    const auto ids = selectedSessionIds();
    const storage::SessionRecord* session = ids.size() == 1 ? listedSession(ids.front()) : nullptr;
    if (session == nullptr || m_sessionDialog != nullptr) {
        return;
    }
    auto* dialog = new SessionDetailsDialog(*session, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    m_sessionDialog = dialog;
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        auto saved = m_context.patients().updateSessionDetails(dialog->sessionId(), dialog->kind(),
                                                               dialog->exercise(), dialog->notes());
        if (!saved) {
            m_context.showError(
                tr("The session was not changed: %1").arg(session::userMessage(saved.error())));
            return;
        }
        m_context.notifySessionsChanged();
        m_context.showStatus(tr("Session corrected (recorded in the audit log)."));
    });
    connect(dialog, &QDialog::finished, this, [this] { updateButtons(); });
    dialog->open();
    updateButtons();
}

void PatientsPage::deleteSelectedSession() {
    const auto ids = selectedSessionIds();
    const storage::SessionRecord* session = ids.size() == 1 ? listedSession(ids.front()) : nullptr;
    if (session == nullptr || m_confirmation != nullptr) {
        return;
    }
    if (m_context.controller().isRecording()) {
        m_context.showError(tr("Stop the recording before deleting a session."));
        return;
    }
    const QString when =
        session->startedAtUtc.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"));
    auto* box = new QMessageBox(
        QMessageBox::Warning, tr("Delete session"),
        tr("Delete the %1 session of %2 permanently?").arg(sessionKindLabel(session->kind), when),
        QMessageBox::Yes | QMessageBox::Cancel, this);
    box->setObjectName(QStringLiteral("deleteSessionConfirmation"));
    box->setInformativeText(
        tr("Its recording, markers and ranges go with it; this cannot be undone. The audit log "
           "records the deletion with the time and your name (%1).")
            .arg(m_context.patients().clinician()));
    box->setDefaultButton(QMessageBox::Cancel);
    box->button(QMessageBox::Yes)->setText(tr("Delete"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    m_confirmation = box;
    const std::int64_t sessionId = session->id;
    connect(box, &QMessageBox::finished, this, [this, box, sessionId, when] {
        const bool confirmed = box->clickedButton() == box->button(QMessageBox::Yes);
        m_confirmation = nullptr;
        if (confirmed) {
            if (auto deleted = m_context.patients().removeSession(sessionId); !deleted) {
                m_context.showError(tr("The session was not deleted: %1")
                                        .arg(session::userMessage(deleted.error())));
            } else {
                m_context.setSelectedSession(std::nullopt);
                m_context.notifySessionsChanged();
                m_context.showStatus(
                    tr("Session of %1 deleted (recorded in the audit log).").arg(when), 10000);
            }
        }
        updateButtons();
    });
    box->open();
    updateButtons();
}

SessionDetailsDialog* PatientsPage::sessionDialog() const {
    return m_sessionDialog.data();
}

void PatientsPage::openDialog(PatientDialog* dialog) {
    m_dialog = dialog;
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setClinicIdTaken([this](const QString& clinicId, std::int64_t exceptId) {
        // The id alone: listing every patient to check one id would read (and audit) all names.
        const std::optional<std::int64_t> id = m_context.patients().findId(clinicId);
        return id && *id != exceptId;
    });
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        const std::int64_t id = dialog->savedPatientId();
        // Show the saved patient even when the search would hide them.
        const QSignalBlocker blocker(m_search);
        m_search->clear();
        m_context.setCurrentPatient(id);
        m_context.notifyPatientsChanged();
        m_context.showStatus(tr("Patient %1 saved.").arg(dialog->patient().clinicId));
    });
    // Closed means gone (WA_DeleteOnClose): forget it now, not when the deferred delete runs.
    connect(dialog, &QDialog::finished, this, [this] {
        m_dialog = nullptr;
        updateButtons();
    });
    // open(): window-modal without a nested event loop, so nothing waits for the dialog.
    dialog->open();
    updateButtons();
}

void PatientsPage::newPatient() {
    if (m_dialog != nullptr) {
        m_dialog->raise();
        return;
    }
    auto* dialog = new PatientDialog(
        [this](const storage::PatientRecord& p) { return m_context.patients().add(p); }, this);
    dialog->setHeightUnit(m_context.heightUnit());
    openDialog(dialog);
}

void PatientsPage::editPatient() {
    const auto id = m_context.currentPatientId();
    if (!id || m_dialog != nullptr) {
        return;
    }
    auto stored = m_context.patients().patient(*id);
    if (!stored) {
        m_context.showError(
            tr("The patient could not be read: %1").arg(session::userMessage(stored.error())));
        return;
    }
    auto* dialog = new PatientDialog(
        [this](const storage::PatientRecord& p) -> Result<std::int64_t> {
            if (Result<void> r = m_context.patients().update(p); !r) {
                return tl::unexpected(r.error());
            }
            return p.id;
        },
        this);
    dialog->setHeightUnit(m_context.heightUnit());
    dialog->setPatient(*stored);
    openDialog(dialog);
}

void PatientsPage::deletePatient() {
    const auto id = m_context.currentPatientId();
    if (!id || m_confirmation != nullptr) {
        return;
    }
    if (m_context.controller().isRecording()) {
        m_context.showError(tr("Stop the recording before deleting a patient."));
        return;
    }
    auto preview = m_context.patients().deletionPreview(*id);
    if (!preview) {
        m_context.showError(
            tr("The patient could not be read: %1").arg(session::userMessage(preview.error())));
        return;
    }
    confirmDeletion(*preview);
}

void PatientsPage::confirmDeletion(const storage::DeletionPreview& preview) {
    const QString text =
        tr("Delete %1 (clinic ID %2) permanently?").arg(preview.displayName, preview.clinicId);
    const QString details =
        tr("This deletes %1 sessions with %2 raw samples in %3 recorded chunks, %4 angle chunks "
           "and %5 markers. It cannot be undone.")
            .arg(preview.sessionCount)
            .arg(preview.sampleCount)
            .arg(preview.sampleChunkCount)
            .arg(preview.angleChunkCount)
            .arg(preview.markerCount) +
        QStringLiteral("\n\n") +
        tr("The audit log records the deletion with the time, your name (%1) and the patient's "
           "internal number %2 only, not the clinic ID. Nothing else of the patient is kept: the "
           "database file, its log and its backups are wiped of them.")
            .arg(m_context.patients().clinician())
            .arg(preview.patientId);
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Delete patient"), text,
                                QMessageBox::Yes | QMessageBox::Cancel, this);
    box->setObjectName(QStringLiteral("deletePatientConfirmation"));
    box->setInformativeText(details);
    box->setDefaultButton(QMessageBox::Cancel);
    box->button(QMessageBox::Yes)->setText(tr("Delete"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    m_confirmation = box;
    const std::int64_t patientId = preview.patientId;
    const QString clinicId = preview.clinicId;
    connect(box, &QMessageBox::finished, this, [this, box, patientId, clinicId] {
        const bool confirmed = box->clickedButton() == box->button(QMessageBox::Yes);
        m_confirmation = nullptr;
        if (!confirmed) {
            updateButtons();
            return;
        }
        auto deleted = m_context.patients().remove(patientId);
        if (!deleted) {
            m_context.showError(
                tr("The patient was not deleted: %1").arg(session::userMessage(deleted.error())));
            updateButtons();
            return;
        }
        if (m_context.currentPatientId() == patientId) {
            m_context.setCurrentPatient(std::nullopt);
        }
        m_context.notifyPatientsChanged();
        m_context.notifySessionsChanged();
        // Say what the audit log now holds, read back from it (the patient's own entries: the
        // reloaded list has written a newer entry of its own).
        QString audit;
        if (auto log = m_context.patients().auditEntries(patientId);
            log && !log->empty() && log->front().action == QStringLiteral("delete")) {
            audit = tr(" Audit entry: %1 by %2.")
                        .arg(log->front().atUtc.toLocalTime().toString(Qt::ISODate),
                             log->front().clinician);
        }
        m_context.showStatus(tr("Patient %1 deleted.").arg(clinicId) + audit, 10000);
    });
    box->open();
    updateButtons();
}

void PatientsPage::replaySelected() {
    const auto ids = selectedSessionIds();
    if (ids.size() != 1) {
        m_context.showStatus(tr("Select one session to replay."));
        return;
    }
    m_context.requestReplay(ids.front());
}

void PatientsPage::compareSelected() {
    const auto ids = selectedSessionIds();
    if (ids.size() != 2) {
        m_context.showStatus(tr("Select two sessions to compare (Ctrl+click)."));
        return;
    }
    const auto startOf = [this](std::int64_t id) {
        const auto it = std::find_if(m_sessions.begin(), m_sessions.end(),
                                     [id](const auto& s) { return s.id == id; });
        return it == m_sessions.end() ? QDateTime() : it->startedAtUtc;
    };
    std::int64_t before = ids[0];
    std::int64_t after = ids[1];
    if (startOf(after) < startOf(before) || (startOf(after) == startOf(before) && after < before)) {
        std::swap(before, after);
    }
    m_context.requestComparison(before, after);
}

} // namespace rehab::ui
