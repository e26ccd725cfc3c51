// The export dialog (see the header).
#include "rehab/ui/export_dialog.h"

#include "rehab/session/session_export.h"
#include "rehab/session/user_message.h"
#include "rehab/ui/workstation_context.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace rehab::ui {
namespace {

using reporting::ExportFormat;

QString formatTitle(ExportFormat format) {
    switch (format) {
    case ExportFormat::AnglesCsv:
        return ExportDialog::tr("Joint angles (CSV)");
    case ExportFormat::RawCsv:
        return ExportDialog::tr("Raw sensor recording (CSV, re-importable)");
    case ExportFormat::Bvh:
        return ExportDialog::tr("Skeleton motion (BVH, for Blender)");
    case ExportFormat::C3d:
        return ExportDialog::tr("Joint centres and angles (C3D)");
    case ExportFormat::Sto:
        return ExportDialog::tr("OpenSense orientations (.sto)");
    case ExportFormat::Mot:
        return ExportDialog::tr("OpenSim joint angles (.mot)");
    }
    return {};
}

QString formatHelp(ExportFormat format) {
    switch (format) {
    case ExportFormat::AnglesCsv:
        return ExportDialog::tr("One column per clinical angle, in degrees, as the angles command "
                                "writes it.");
    case ExportFormat::RawCsv:
        return ExportDialog::tr("Every sample of every node, with the calibration phases: import "
                                "it again or process it elsewhere.");
    case ExportFormat::Bvh:
        return ExportDialog::tr("The skeleton scaled to the patient's height, with the rotation "
                                "of every joint per frame.");
    case ExportFormat::C3d:
        return ExportDialog::tr("Joint centres in millimetres and the clinical angles as angle "
                                "points (POINT:ANGLES, degrees), for gait analysis software.");
    case ExportFormat::Sto:
        return ExportDialog::tr("One quaternion column per sensor (pelvis_imu, radius_r_imu, ...) "
                                "for OpenSense's IMU inverse kinematics.");
    case ExportFormat::Mot:
        return ExportDialog::tr("The clinical angles under OpenSim coordinate names, in degrees.");
    }
    return {};
}

} // namespace

ExportDialog::ExportDialog(WorkstationContext& context, std::int64_t sessionId, QWidget* parent)
    : BackgroundJobDialog(parent)
    , m_context(context)
    , m_sessionId(sessionId) {
    setObjectName(QStringLiteral("exportDialog"));
    setWindowTitle(tr("Export session %1").arg(sessionId));
    setAttribute(Qt::WA_DeleteOnClose);

    m_format = new QComboBox(this);
    m_format->setObjectName(QStringLiteral("exportFormatCombo"));
    for (ExportFormat format : reporting::allExportFormats()) {
        m_format->addItem(formatTitle(format), static_cast<int>(format));
    }
    m_formatHelp = new QLabel(this);
    m_formatHelp->setWordWrap(true);
    m_pseudonymise =
        new QCheckBox(tr("Pseudonymise (no name, no date of birth in the file)"), this);
    m_pseudonymise->setObjectName(QStringLiteral("exportPseudonymiseCheck"));
    m_pseudonymise->setChecked(context.settings() != nullptr &&
                               context.settings()->pseudonymiseExports());
    m_file = new QLineEdit(this);
    m_file->setObjectName(QStringLiteral("exportFileEdit"));
    auto* browse = new QPushButton(tr("Browse..."), this);
    browse->setObjectName(QStringLiteral("exportBrowseButton"));
    auto* fileRow = new QHBoxLayout;
    fileRow->addWidget(m_file, 1);
    fileRow->addWidget(browse);

    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("exportStatusLabel"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("exportProgress"));
    m_progress->setRange(0, 0); // busy: the export does not report how far it is
    m_progress->hide();

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    m_export = buttons->addButton(tr("Export"), QDialogButtonBox::AcceptRole);
    m_export->setObjectName(QStringLiteral("exportButton"));
    m_export->setDefault(true);

    m_session = new QComboBox(this);
    m_session->setObjectName(QStringLiteral("exportSessionCombo"));

    auto* form = new QFormLayout;
    m_form = form;
    form->addRow(tr("Session:"), m_session);
    form->setRowVisible(m_session, false);
    form->addRow(tr("Format:"), m_format);
    form->addRow(QString(), m_formatHelp);
    form->addRow(QString(), m_pseudonymise);
    form->addRow(tr("File:"), fileRow);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_progress);
    layout->addWidget(m_status);
    layout->addWidget(buttons);

    connect(m_format, &QComboBox::currentIndexChanged, this, &ExportDialog::formatChanged);
    connect(m_session, &QComboBox::currentIndexChanged, this, &ExportDialog::sessionChanged);
    connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
    // The dialog stays open after an export so that several formats can be written in a row.
    connect(m_export, &QPushButton::clicked, this, &ExportDialog::exportNow);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    formatChanged();
    resize(560, sizeHint().height());
}

void ExportDialog::offerSessions(const std::vector<std::pair<std::int64_t, QString>>& choices) {
    const QSignalBlocker quiet(m_session);
    m_session->clear();
    for (const auto& [id, title] : choices) {
        m_session->addItem(title, QVariant::fromValue<qlonglong>(id));
    }
    const int current = m_session->findData(QVariant::fromValue<qlonglong>(m_sessionId));
    m_session->setCurrentIndex(std::max(0, current));
    m_form->setRowVisible(m_session, m_session->count() > 1);
    sessionChanged();
}

QString ExportDialog::defaultFileStem() const {
    return QStringLiteral("session-%1").arg(m_sessionId);
}

void ExportDialog::sessionChanged() {
    if (m_session->count() == 0) {
        return;
    }
    const QString before = defaultFileStem();
    m_sessionId = m_session->currentData().toLongLong();
    setWindowTitle(tr("Export session %1").arg(m_sessionId));
    // A file name the dialog made up follows the session; one the user chose stays.
    const QFileInfo file(m_file->text());
    if (file.completeBaseName() == before ||
        file.completeBaseName() == before + QStringLiteral(".raw")) {
        m_file->setText(file.dir().filePath(defaultFileStem() + QLatin1Char('.') + file.suffix()));
    }
    formatChanged();
}

void ExportDialog::formatChanged() {
    const auto format = static_cast<ExportFormat>(m_format->currentData().toInt());
    m_formatHelp->setText(formatHelp(format));
    const QString base =
        m_file->text().isEmpty() ? QDir::home().filePath(defaultFileStem()) : m_file->text();
    const QFileInfo info(base);
    QString stem = info.completeBaseName();
    if (stem.endsWith(QStringLiteral(".raw"))) {
        stem.chop(4);
    }
    const QString suffix = format == ExportFormat::RawCsv ? QStringLiteral("raw.csv")
                                                          : reporting::exportFileSuffix(format);
    m_file->setText(info.dir().filePath(stem + QLatin1Char('.') + suffix));
}

void ExportDialog::browse() {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export session to"), m_file->text());
    if (!path.isEmpty()) {
        m_file->setText(path);
    }
}

bool ExportDialog::exportNow() {
    if (isJobRunning()) {
        return false; // one export at a time
    }
    const QString path = m_file->text().trimmed();
    if (path.isEmpty()) {
        m_status->setText(tr("Choose the file to write."));
        return false;
    }
    session::SessionExportOptions options;
    options.format = static_cast<ExportFormat>(m_format->currentData().toInt());
    options.pseudonymise = m_pseudonymise->isChecked();
    options.softwareVersion = QCoreApplication::applicationVersion();
    m_status->setStyleSheet(QString());
    m_status->setText(tr("Exporting... (a long session takes a while; the window stays usable)"));
    m_progress->show();
    m_export->setEnabled(false);
    m_session->setEnabled(false); // the file being written is of this session

    // A ten-minute session takes 15-20 s to export in most formats on a small machine (the raw
    // samples are read back and processed again): on the job's thread, with a database
    // connection of its own.
    // The job's connection acts for the same clinician as the window's (its audit entries).
    const session::JobConnection connection = m_context.patients().jobConnection();
    const std::int64_t sessionId = m_sessionId;
    return startJob<Result<session::SessionExportResult>>(
        [connection, sessionId, path, options]() -> Result<session::SessionExportResult> {
            return session::exportSession(connection, sessionId, path, options);
        },
        [this, path](const Result<session::SessionExportResult>& result) {
            onExportFinished(path, result);
        });
}

void ExportDialog::onExportFinished(const QString& path,
                                    const Result<session::SessionExportResult>& result) {
    m_progress->hide();
    m_export->setEnabled(true);
    m_session->setEnabled(true);
    if (!result) {
        m_status->setText(tr("The export failed: %1").arg(session::userMessage(result.error())));
        m_status->setStyleSheet(QStringLiteral("color: #b00020;"));
        if (closedDuringJob()) {
            m_context.showError(m_status->text());
        }
    } else {
        m_status->setStyleSheet(QString());
        m_status->setText(tr("Wrote %1 (%2 rows).")
                              .arg(QDir::toNativeSeparators(path))
                              .arg(static_cast<qulonglong>(result->frameCount)));
        m_context.showStatus(tr("Session %1 exported to %2").arg(m_sessionId).arg(path));
        Q_EMIT exported(path);
    }
    Q_EMIT exportFinished(result.has_value());
}

} // namespace rehab::ui
