// The import dialog (see the header).
#include "rehab/ui/import_dialog.h"

#include "rehab/session/session_import.h"
#include "rehab/session/user_message.h"
#include "rehab/ui/workstation_context.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace rehab::ui {

ImportDialog::ImportDialog(WorkstationContext& context, std::int64_t patientId, QWidget* parent)
    : BackgroundJobDialog(parent)
    , m_context(context)
    , m_patientId(patientId) {
    setObjectName(QStringLiteral("importDialog"));
    setWindowTitle(tr("Import recording"));
    setAttribute(Qt::WA_DeleteOnClose);

    QString patientText = tr("Patient %1").arg(patientId);
    if (auto patient = context.patients().patient(patientId)) {
        patientText = tr("%1 (%2)").arg(patient->displayName, patient->clinicId);
    }
    auto* patientLabel = new QLabel(patientText, this);
    patientLabel->setObjectName(QStringLiteral("importPatientLabel"));

    m_file = new QLineEdit(this);
    m_file->setObjectName(QStringLiteral("importFileEdit"));
    m_file->setPlaceholderText(tr("A raw recording CSV (rehabmotion-raw 1)"));
    auto* browse = new QPushButton(tr("Browse..."), this);
    browse->setObjectName(QStringLiteral("importBrowseButton"));
    auto* fileRow = new QHBoxLayout;
    fileRow->addWidget(m_file, 1);
    fileRow->addWidget(browse);

    m_kind = new QComboBox(this);
    m_kind->setObjectName(QStringLiteral("importKindCombo"));
    m_kind->addItem(tr("Baseline"), static_cast<int>(storage::SessionKind::Baseline));
    m_kind->addItem(tr("Pre-treatment"), static_cast<int>(storage::SessionKind::PreTreatment));
    m_kind->addItem(tr("Post-treatment"), static_cast<int>(storage::SessionKind::PostTreatment));
    m_kind->addItem(tr("Follow-up"), static_cast<int>(storage::SessionKind::FollowUp));
    m_exercise = new QLineEdit(this);
    m_exercise->setObjectName(QStringLiteral("importExerciseEdit"));
    m_exercise->setPlaceholderText(tr("Imported recording"));

    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("importStatusLabel"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("importProgress"));
    m_progress->setRange(0, 0); // busy: the import does not report how far it is
    m_progress->hide();

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    m_import = buttons->addButton(tr("Import"), QDialogButtonBox::AcceptRole);
    m_import->setObjectName(QStringLiteral("importButton"));
    m_import->setDefault(true);

    auto* form = new QFormLayout;
    form->addRow(tr("Patient:"), patientLabel);
    form->addRow(tr("File:"), fileRow);
    form->addRow(tr("Kind:"), m_kind);
    form->addRow(tr("Exercise:"), m_exercise);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_progress);
    layout->addWidget(m_status);
    layout->addWidget(buttons);

    connect(browse, &QPushButton::clicked, this, &ImportDialog::browse);
    connect(m_import, &QPushButton::clicked, this, &ImportDialog::importNow);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    resize(560, sizeHint().height());
}

void ImportDialog::browse() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Import a raw recording"), m_file->text(),
                                     tr("Raw recordings (*.csv);;All files (*)"));
    if (!path.isEmpty()) {
        m_file->setText(path);
    }
}

bool ImportDialog::importNow() {
    if (isJobRunning()) {
        return false; // one import at a time
    }
    const QString path = m_file->text().trimmed();
    if (path.isEmpty()) {
        m_status->setText(tr("Choose the raw recording to import."));
        return false;
    }
    session::ImportOptions options;
    options.kind = static_cast<storage::SessionKind>(m_kind->currentData().toInt());
    options.exercise = m_exercise->text().trimmed();
    options.clinician = m_context.patients().clinician();
    m_status->setStyleSheet(QString());
    m_status->setText(tr("Importing... (a long recording takes a while; the window stays usable)"));
    m_progress->show();
    m_import->setEnabled(false);

    // Reading, fusing and storing a ten-minute recording takes half a minute on a small machine:
    // on the job's thread, with a database connection of its own (a connection belongs to the
    // thread that opened it).
    // The job's connection acts for the same clinician as the window's (its audit entries).
    const session::JobConnection connection = m_context.patients().jobConnection();
    const std::int64_t patientId = m_patientId;
    return startJob<Result<session::ImportResult>>(
        [connection, patientId, path, options]() -> Result<session::ImportResult> {
            return session::importRawRecording(connection, patientId, path, options);
        },
        [this](const Result<session::ImportResult>& result) { onImportFinished(result); });
}

void ImportDialog::onImportFinished(const Result<session::ImportResult>& result) {
    m_progress->hide();
    m_import->setEnabled(true);
    if (!result) {
        m_importedSessionId = 0;
        m_status->setStyleSheet(QStringLiteral("color: #b00020;"));
        m_status->setText(tr("Nothing was stored. %1").arg(session::userMessage(result.error())));
        if (closedDuringJob()) {
            m_context.showError(m_status->text());
        }
        Q_EMIT importFinished(false);
        return;
    }
    m_importedSessionId = result->sessionId;
    QString text = tr("Stored as session %1: %2 samples, %3 angles.")
                       .arg(result->sessionId)
                       .arg(static_cast<qulonglong>(result->sampleCount))
                       .arg(static_cast<qulonglong>(result->angleCount));
    if (result->simulated) {
        text += QLatin1Char(' ') + tr("The file holds SIMULATED data; the session says so.");
    }
    for (const std::string& note : result->notes) {
        text += QLatin1Char('\n') + QString::fromStdString(note);
    }
    m_status->setText(text);
    m_context.notifySessionsChanged();
    m_context.setSelectedSession(result->sessionId);
    m_context.showStatus(tr("Recording imported as session %1").arg(result->sessionId));
    Q_EMIT imported(result->sessionId);
    Q_EMIT importFinished(true);
}

} // namespace rehab::ui
