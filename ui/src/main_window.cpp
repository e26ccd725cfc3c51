// The workstation's main window: the shell around the pages.
#include "rehab/ui/main_window.h"

#include "rehab/motion/units.h"
#include "rehab/reporting/range_summary_csv.h"
#include "rehab/session/clinician_identity.h"
#include "rehab/session/user_message.h"
#include "rehab/ui/about_dialog.h"
#include "rehab/ui/angle_chart.h"
#include "rehab/ui/capture_page.h"
#include "rehab/ui/comparison_page.h"
#include "rehab/ui/export_dialog.h"
#include "rehab/ui/import_dialog.h"
#include "rehab/ui/mag_calibration_dialog.h"
#include "rehab/ui/message_log.h"
#include "rehab/ui/node_panel.h"
#include "rehab/ui/patient_dialog.h"
#include "rehab/ui/patients_page.h"
#include "rehab/ui/replay_page.h"
#include "rehab/ui/report_dialog.h"
#include "rehab/ui/sensor_setup_page.h"
#include "rehab/ui/settings_dialog.h"
#include "rehab/ui/skeleton_view.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cstdio>
#include <memory>

namespace rehab::ui {
namespace {

/// Bumped when the docks or toolbars change so much that an old saved layout no longer fits;
/// restoreState() then ignores the old one.
constexpr int kLayoutVersion = 1;

} // namespace

MainWindow::MainWindow(session::SessionController& controller, storage::Database& database,
                       QWidget* parent)
    : MainWindow(controller, database, static_cast<session::AppSettings*>(nullptr), parent) {}

MainWindow::MainWindow(session::SessionController& controller, storage::Database& database,
                       session::AppSettings& settings, QWidget* parent)
    : MainWindow(controller, database, &settings, parent) {}

MainWindow::MainWindow(session::SessionController& controller, storage::Database& database,
                       session::AppSettings* settings, QWidget* parent)
    : QMainWindow(parent)
    , m_ownedSettings(settings ? nullptr : std::make_unique<session::AppSettings>())
    , m_settings(settings ? settings : m_ownedSettings.get())
    , m_rememberLayout(settings != nullptr)
    , m_context(controller, database) {
    m_context.setSettings(m_settings);
    setWindowTitle(tr("RehabMotion"));
    setWindowIcon(QIcon(QStringLiteral(":/rehab/icons/rehabmotion.svg")));
    buildActions();
    buildLayout();
    applyClinicianIdentity();
    reloadPatients();
    updateActions();

    connect(&controller, &session::SessionController::errorOccurred, this,
            [this](const Error& error) { showError(session::userMessage(error)); });
    // Samples of a node the setup does not assign are ignored; the user is told once per node.
    connect(&controller, &session::SessionController::unknownNodeIgnored, this,
            [this](quint16 nodeId, bool moreIds) {
                statusBar()->showMessage(
                    moreIds ? tr("Samples of further unknown nodes are ignored. Assign the suit's "
                                 "nodes on the Sensors page.")
                            : tr("Unknown node %1 ignored. Assign it to a segment on the Sensors "
                                 "page to use it.")
                                  .arg(nodeId),
                    10000);
            });
    connect(&controller, &session::SessionController::recordingChanged, this,
            &MainWindow::updateActions);
    connect(&controller, &session::SessionController::recordingChanged, this,
            &MainWindow::updateRecordingStatus);
    connect(&controller, &session::SessionController::pausedChanged, this,
            &MainWindow::updateRecordingStatus);
    connect(&m_context, &WorkstationContext::errorRaised, this, &MainWindow::showError);
    connect(&m_context, &WorkstationContext::statusMessage, this,
            [this](const QString& message, int timeoutMs) {
                statusBar()->showMessage(message, timeoutMs);
            });
    connect(&m_context, &WorkstationContext::pageRequested, this,
            [this](WorkstationPage page) { showPage(page); });
    connect(&m_context, &WorkstationContext::patientsChanged, this, [this] { reloadPatients(); });
    connect(&m_context, &WorkstationContext::currentPatientChanged, this, [this] {
        // Another page chose the patient: follow it in the toolbar.
        const auto id = m_context.currentPatientId();
        const int index = id ? m_patientCombo->findData(QVariant::fromValue<qlonglong>(*id)) : -1;
        if (index != m_patientCombo->currentIndex()) {
            const QSignalBlocker blocker(m_patientCombo);
            m_patientCombo->setCurrentIndex(index);
        }
        updateActions();
    });
    resize(1280, 800);
    fitToScreen();
    restoreLayout();
    announceRecoveredSessions();
}

MainWindow::~MainWindow() = default;

void MainWindow::announceRecoveredSessions() {
    session::PatientService& patients = m_context.patients();
    const std::vector<std::int64_t> recovered = patients.recoveredSessionIds();
    if (recovered.empty()) {
        return;
    }
    QStringList lines;
    for (const std::int64_t id : recovered) {
        const auto session = patients.session(id);
        if (!session) {
            continue;
        }
        const auto patient = patients.patient(session->patientId);
        lines << tr("%1: session of %2")
                     .arg(patient ? patient->clinicId : QString::number(session->patientId),
                          session->startedAtUtc.toLocalTime().toString(
                              QStringLiteral("yyyy-MM-dd HH:mm")));
    }
    // Non-modal: the sources run and the clinician may look the sessions up at once.
    m_recoveryMessage = new QMessageBox(
        QMessageBox::Information, tr("Recovered recordings"),
        tr("%n recording(s) ended unexpectedly last time. What was stored is kept: the "
           "session is marked as interrupted, with its ranges computed from the stored samples.",
           nullptr, static_cast<int>(recovered.size())),
        QMessageBox::Ok, this);
    m_recoveryMessage->setObjectName(QStringLiteral("recoveryMessage"));
    m_recoveryMessage->setInformativeText(lines.join(u'\n'));
    m_recoveryMessage->setAttribute(Qt::WA_DeleteOnClose);
    m_recoveryMessage->setModal(false);
    m_context.showStatus(
        tr("%n interrupted recording(s) recovered.", nullptr, static_cast<int>(recovered.size())),
        0);
    QTimer::singleShot(0, m_recoveryMessage.data(), &QWidget::show);
}

QMessageBox* MainWindow::recoveryMessage() const {
    return m_recoveryMessage.data();
}

QMessageBox* MainWindow::quitQuestion() const {
    return m_quitQuestion.data();
}

void MainWindow::askBeforeClosingWhileRecording() {
    if (m_quitQuestion) {
        m_quitQuestion->raise();
        m_quitQuestion->activateWindow();
        return;
    }
    m_quitQuestion = new QMessageBox(
        QMessageBox::Question, tr("Recording in progress"),
        tr("A recording is running. Stop it and save the session before closing RehabMotion?"),
        QMessageBox::NoButton, this);
    m_quitQuestion->setObjectName(QStringLiteral("quitQuestion"));
    QPushButton* stopButton =
        m_quitQuestion->addButton(tr("Stop and save"), QMessageBox::AcceptRole);
    stopButton->setObjectName(QStringLiteral("stopAndSaveButton"));
    QPushButton* keepButton =
        m_quitQuestion->addButton(tr("Keep recording"), QMessageBox::RejectRole);
    keepButton->setObjectName(QStringLiteral("keepRecordingButton"));
    m_quitQuestion->setDefaultButton(keepButton);
    m_quitQuestion->setEscapeButton(keepButton);
    m_quitQuestion->setAttribute(Qt::WA_DeleteOnClose);
    m_quitQuestion->setModal(false);
    connect(stopButton, &QPushButton::clicked, this, [this] {
        stopRecording(); // computes and stores the summary
        if (!m_context.controller().isRecording()) {
            QTimer::singleShot(0, this, &QWidget::close);
        }
    });
    m_quitQuestion->show();
}

void MainWindow::buildActions() {
    m_newPatientAction = new QAction(tr("&New patient..."), this);
    m_newPatientAction->setObjectName(QStringLiteral("newPatientAction"));
    m_newPatientAction->setShortcut(QKeySequence::New);
    m_newPatientAction->setToolTip(tr("Create a patient record"));
    connect(m_newPatientAction, &QAction::triggered, this, &MainWindow::createPatient);

    m_exportAction = new QAction(tr("&Export session summary (CSV)..."), this);
    m_exportAction->setObjectName(QStringLiteral("exportSummaryAction"));
    m_exportAction->setToolTip(tr("Write the ranges of the selected session to a CSV file"));
    connect(m_exportAction, &QAction::triggered, this, &MainWindow::exportSelectedSession);

    m_settingsAction = new QAction(tr("&Settings..."), this);
    m_settingsAction->setObjectName(QStringLiteral("settingsAction"));
    m_settingsAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Comma));
    m_settingsAction->setMenuRole(QAction::PreferencesRole);
    m_settingsAction->setToolTip(
        tr("Language, units, database, sampling rate, clinic and report details"));
    connect(m_settingsAction, &QAction::triggered, this, &MainWindow::openSettings);

    auto* quitAction = new QAction(tr("&Quit"), this);
    quitAction->setObjectName(QStringLiteral("quitAction"));
    quitAction->setShortcut(QKeySequence::Quit);
    quitAction->setToolTip(tr("Close RehabMotion"));
    connect(quitAction, &QAction::triggered, this, &QWidget::close);

    m_shortcutsAction = new QAction(tr("&Keyboard shortcuts"), this);
    m_shortcutsAction->setObjectName(QStringLiteral("shortcutsAction"));
    m_shortcutsAction->setShortcut(QKeySequence(Qt::Key_F1));
    m_shortcutsAction->setToolTip(tr("List the keyboard shortcuts"));
    connect(m_shortcutsAction, &QAction::triggered, this, &MainWindow::showKeyboardShortcuts);

    m_aboutAction = new QAction(tr("&About RehabMotion"), this);
    m_aboutAction->setObjectName(QStringLiteral("aboutAction"));
    m_aboutAction->setMenuRole(QAction::AboutRole);
    m_aboutAction->setToolTip(tr("Version, licences and the method"));
    connect(m_aboutAction, &QAction::triggered, this, &MainWindow::showAbout);

    m_fileMenu = menuBar()->addMenu(tr("&File"));
    m_fileMenu->addAction(m_newPatientAction);
    m_fileMenu->addAction(m_exportAction);
    // FILE MENU: export, report and import actions are added here.
    auto* exportDataAction = m_fileMenu->addAction(tr("Export session &data..."));
    exportDataAction->setObjectName(QStringLiteral("exportSessionDataAction"));
    exportDataAction->setToolTip(
        tr("Write the selected session as CSV, raw CSV, BVH, C3D or OpenSim files"));
    connect(exportDataAction, &QAction::triggered, this, [this] {
        // On Compare, one of the two sessions compared (the one after, to begin with); elsewhere
        // the session chosen on the Patients page.
        if (comparisonShown()) {
            const auto& shown = m_comparisonPage->comparison();
            auto* dialog = new ExportDialog(m_context, shown.afterSessionId, this);
            dialog->offerSessions(
                {{shown.beforeSessionId, tr("Before: session %1").arg(shown.beforeSessionId)},
                 {shown.afterSessionId, tr("After: session %1").arg(shown.afterSessionId)}});
            dialog->show(); // non-modal: capture goes on
        } else if (const auto session = m_context.selectedSessionId()) {
            (new ExportDialog(m_context, *session, this))->show();
        } else {
            m_context.showError(tr("Choose a session on the Patients page first."));
        }
    });
    auto* importAction = m_fileMenu->addAction(tr("&Import recording..."));
    importAction->setObjectName(QStringLiteral("importRecordingAction"));
    importAction->setToolTip(tr("Import a raw recording CSV as a new session of the patient"));
    connect(importAction, &QAction::triggered, this, [this] {
        if (const auto patient = m_context.currentPatientId()) {
            (new ImportDialog(m_context, *patient, this))->show(); // non-modal: capture goes on
        } else {
            m_context.showError(tr("Choose or create a patient first."));
        }
    });
    m_exportDataAction = exportDataAction;
    m_importAction = importAction;
    connect(&m_context, &WorkstationContext::selectedSessionChanged, this,
            &MainWindow::updateDataActions);
    connect(&m_context, &WorkstationContext::currentPatientChanged, this,
            &MainWindow::updateDataActions);
    updateDataActions();
    m_reportAction = m_fileMenu->addAction(tr("Export &report..."));
    m_reportAction->setObjectName(QStringLiteral("exportReportAction"));
    m_reportAction->setToolTip(
        tr("Preview and save the PDF report of the selected session, or of the comparison shown"));
    connect(m_reportAction, &QAction::triggered, this, &MainWindow::exportReport);
    m_fileMenu->addSeparator();
    m_fileMenu->addAction(m_settingsAction);
    m_fileMenu->addSeparator();
    m_fileMenu->addAction(quitAction);
    // Filled by buildLayout() with the capture page's actions.
    m_sessionMenu = menuBar()->addMenu(tr("&Session"));
    // Filled by buildLayout() with the docks' toggle actions.
    m_viewMenu = menuBar()->addMenu(tr("&View"));
    m_messagesAction = new QAction(tr("&Messages..."), this);
    m_messagesAction->setObjectName(QStringLiteral("messagesAction"));
    m_messagesAction->setToolTip(
        tr("The status bar's messages of this run, to read again one that was cut or went by"));
    m_messagesAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));
    connect(m_messagesAction, &QAction::triggered, this, &MainWindow::showMessages);
    m_viewMenu->addAction(m_messagesAction);
    m_helpMenu = menuBar()->addMenu(tr("&Help"));
    m_helpMenu->addAction(m_shortcutsAction);
    m_helpMenu->addAction(m_aboutAction);
}

void MainWindow::addPage(QWidget* page, WorkstationPage id, const QString& title) {
    const int index = m_pages->addTab(page, title);
    // What each page is for, on its tab.
    switch (id) {
    case WorkstationPage::Patients:
        m_pages->setTabToolTip(index, tr("Find, create and edit patients and see their sessions"));
        break;
    case WorkstationPage::Sensors:
        m_pages->setTabToolTip(index, tr("Assign the sensor nodes to body segments"));
        break;
    case WorkstationPage::Capture:
        m_pages->setTabToolTip(index, tr("Calibrate, watch and record the patient moving"));
        break;
    case WorkstationPage::Replay:
        m_pages->setTabToolTip(index, tr("Play a recorded session back"));
        break;
    case WorkstationPage::Compare:
        m_pages->setTabToolTip(index, tr("Compare two sessions of the patient"));
        break;
    }
    m_pageIds.emplace_back(id, page);
}

bool MainWindow::showPage(WorkstationPage page) {
    for (const auto& [id, widget] : m_pageIds) {
        if (id == page) {
            m_pages->setCurrentWidget(widget);
            return true;
        }
    }
    return false;
}

void MainWindow::buildLayout() {
    m_capturePage = new CapturePage(m_context, this);

    QToolBar* toolBar = addToolBar(tr("Session"));
    toolBar->setObjectName(QStringLiteral("sessionToolBar"));
    toolBar->setMovable(false);
    toolBar->addWidget(new QLabel(tr("Patient: "), toolBar));
    m_patientCombo = new QComboBox(toolBar);
    m_patientCombo->setObjectName(QStringLiteral("patientCombo"));
    m_patientCombo->setMinimumContentsLength(18);
    m_patientCombo->setToolTip(tr("The patient whose session is recorded"));
    connect(m_patientCombo, &QComboBox::currentIndexChanged, this,
            &MainWindow::onPatientComboChanged);
    toolBar->addWidget(m_patientCombo);
    toolBar->addAction(m_newPatientAction);
    toolBar->addSeparator();
    toolBar->addAction(m_capturePage->recordAction());
    toolBar->addAction(m_capturePage->stopAction());
    toolBar->addAction(m_capturePage->pauseAction());
    toolBar->addAction(m_capturePage->markerAction());
    // TOOLBAR: further recording actions (pause, marker) are added here.
    toolBar->addWidget(m_capturePage->recordingLabel());
    m_sessionMenu->addAction(m_capturePage->recordAction());
    m_sessionMenu->addAction(m_capturePage->stopAction());
    m_sessionMenu->addAction(m_capturePage->pauseAction());
    m_sessionMenu->addAction(m_capturePage->markerAction());
    // SESSION MENU: further recording actions are added here.

    // The patients page lists the current patient's sessions (and exports act on its choice).
    m_patientsPage = new PatientsPage(m_context, this);

    m_pages = new QTabWidget(this);
    m_pages->setObjectName(QStringLiteral("pages"));
    m_pages->setDocumentMode(true);
    // PAGES: in the order a session goes: patients, sensors, capture, replay, compare.
    addPage(m_patientsPage, WorkstationPage::Patients, tr("Patients"));
    m_sensorSetupPage = new SensorSetupPage(m_context, this);
    addPage(m_sensorSetupPage, WorkstationPage::Sensors, tr("Sensors"));
    addPage(m_capturePage, WorkstationPage::Capture, tr("Capture"));
    m_replayPage = new ReplayPage(m_context, this);
    addPage(m_replayPage, WorkstationPage::Replay, tr("Replay"));
    m_comparisonPage = new ComparisonPage(m_context, this);
    addPage(m_comparisonPage, WorkstationPage::Compare, tr("Compare"));
    // Exports from Compare act on the sessions compared.
    connect(m_comparisonPage, &ComparisonPage::comparisonChanged, this,
            &MainWindow::updateDataActions);
    connect(m_pages, &QTabWidget::currentChanged, this, &MainWindow::updateDataActions);

    // The sensor source, always in view above the work area. Simulated data must never pass for a
    // patient's measurement, so a simulated source gets a banner that cannot be missed.
    const acquisition::SensorSource& source = m_context.controller().source();
    m_sourceLabel = new QLabel(this);
    m_sourceLabel->setObjectName(QStringLiteral("sourceBanner"));
    if (source.isSimulated()) {
        m_sourceLabel->setText(tr("SIMULATED DATA: %1. Nothing shown here is a measurement of a "
                                  "patient.")
                                   .arg(source.description()));
        m_sourceLabel->setStyleSheet(QStringLiteral(
            "QLabel { background: #fff3cd; color: #6b4200; border-bottom: 1px solid #e0b000;"
            " padding: 4px 8px; font-weight: bold; }"));
    } else {
        m_sourceLabel->setText(tr("Sensor source: %1").arg(source.description()));
        m_sourceLabel->setStyleSheet(QStringLiteral("QLabel { padding: 4px 8px; }"));
    }
    auto* central = new QWidget(this);
    auto* centralLayout = new QVBoxLayout(central);
    centralLayout->setContentsMargins(0, 0, 0, 0);
    centralLayout->setSpacing(0);
    centralLayout->addWidget(m_sourceLabel);
    centralLayout->addWidget(m_pages, 1);
    setCentralWidget(central);
    showPage(WorkstationPage::Capture);

    m_nodePanel = new NodePanel(
        source, m_context.calibrations(),
        [&source](const acquisition::NodeDescriptor& node) {
            return session::SessionController::nodeKeyOf(source, node.nodeId);
        },
        this);
    m_nodePanel->setObjectName(QStringLiteral("sensorsDock"));
    m_nodePanel->model()->followCalibrationsOf(m_context.controller());
    addDockWidget(Qt::RightDockWidgetArea, m_nodePanel);
    // Hidden until asked for (View > Sensors): the Sensors page shows the same nodes, and the dock
    // would take a fifth of a 1280 px screen. A layout the user saved restores it.
    m_nodePanel->hide();
    QAction* sensorsToggle = m_nodePanel->toggleViewAction();
    sensorsToggle->setText(tr("&Sensors"));
    sensorsToggle->setToolTip(tr("Show or hide the sensor nodes and their calibration"));
    m_viewMenu->addAction(sensorsToggle);
    connect(m_nodePanel, &NodePanel::magCalibrationRequested, this,
            &MainWindow::openMagCalibration);
    connect(m_capturePage, &CapturePage::trackedCalibrationsStored, m_nodePanel,
            &NodePanel::reloadCalibrations);

    buildStatusBar();
}

void MainWindow::buildStatusBar() {
    // Always in view: where the samples come from, where sessions go, and whether a recording runs.
    const acquisition::SensorSource& source = m_context.controller().source();
    m_statusSource = new QLabel(this);
    m_statusSource->setObjectName(QStringLiteral("statusSource"));
    m_statusSource->setText(source.isSimulated()
                                ? tr("Source: %1 (simulated)").arg(source.description())
                                : tr("Source: %1").arg(source.description()));
    m_statusSource->setToolTip(tr("Where the sensor samples come from"));
    // The status bar shows a database file by its name (the full path is in the tooltip), so that
    // a long path does not take the room the status messages need (issue 20: they were cut).
    const QString where = m_context.patients().databaseLocation();
    const QFileInfo file(where);
    const QString shown = file.isAbsolute() && file.exists() ? file.fileName() : where;
    m_statusDatabase = new QLabel(tr("Database: %1").arg(shown), this);
    m_statusDatabase->setObjectName(QStringLiteral("statusDatabase"));
    m_statusDatabase->setToolTip(
        where + QLatin1Char('\n') +
        tr("Where patients and sessions are stored; change it in File > Settings"));
    m_statusClinician = new QLabel(this);
    m_statusClinician->setObjectName(QStringLiteral("statusClinician"));
    m_statusRecording = new QLabel(this);
    m_statusRecording->setObjectName(QStringLiteral("statusRecording"));
    m_statusRecording->setToolTip(tr("Whether a session is being recorded"));
    // Every message the bar shows, from any part of the window, is kept for View > Messages.
    m_messageLog = new MessageLog(this);
    connect(statusBar(), &QStatusBar::messageChanged, m_messageLog,
            [this](const QString& text) { m_messageLog->add(text); });
    m_messagesButton = new QToolButton(this);
    m_messagesButton->setObjectName(QStringLiteral("messagesButton"));
    m_messagesButton->setAutoRaise(true);
    // No taller than a line of the bar's text, so that the bar keeps its height.
    m_messagesButton->setMaximumHeight(statusBar()->fontMetrics().height() + 4);
    m_messagesButton->setText(tr("Messages"));
    m_messagesButton->setToolTip(m_messagesAction->toolTip());
    connect(m_messagesButton, &QToolButton::clicked, this, &MainWindow::showMessages);
    // Where the messages go, shown when none is: it takes none of their room (issue 20: they
    // were cut), and it is there once one has gone by.
    statusBar()->addWidget(m_messagesButton);
    statusBar()->addPermanentWidget(m_statusSource);
    statusBar()->addPermanentWidget(m_statusDatabase);
    statusBar()->addPermanentWidget(m_statusClinician);
    statusBar()->addPermanentWidget(m_statusRecording);
    updateRecordingStatus();
}

void MainWindow::applyClinicianIdentity() {
    // The one place the window, its dialogs (which copy the database's clinician) and the CLI
    // take the acting clinician from.
    const session::ClinicianIdentity identity =
        session::ClinicianIdentity::resolve(QString(), m_settings);
    m_context.patients().setClinician(identity.name);
    m_statusClinician->setText(tr("Clinician: %1").arg(identity.name));
    switch (identity.source) {
    case session::ClinicianIdentity::Source::Environment:
        m_statusClinician->setToolTip(
            tr("Named in the audit log; taken from the environment variable REHAB_CLINICIAN"));
        break;
    case session::ClinicianIdentity::Source::Settings:
        m_statusClinician->setToolTip(tr("Named in the audit log; change it in File > Settings"));
        break;
    case session::ClinicianIdentity::Source::Option:
    case session::ClinicianIdentity::Source::OsLogin:
        m_statusClinician->setToolTip(
            tr("Named in the audit log; the login name, as no clinician is set in File > "
               "Settings"));
        break;
    }
}

void MainWindow::updateRecordingStatus() {
    if (!m_statusRecording) {
        return;
    }
    const session::SessionController& controller = m_context.controller();
    if (!controller.isRecording()) {
        m_statusRecording->setText(tr("Not recording"));
        m_statusRecording->setStyleSheet(QString());
    } else if (controller.isPaused()) {
        m_statusRecording->setText(tr("Recording paused"));
        m_statusRecording->setStyleSheet(QStringLiteral("QLabel { color: #6b4200; }"));
    } else {
        m_statusRecording->setText(tr("Recording"));
        m_statusRecording->setStyleSheet(
            QStringLiteral("QLabel { color: #b00020; font-weight: bold; }"));
    }
}

QList<QAction*> MainWindow::shortcutActions() const {
    QList<QAction*> actions;
    const auto add = [&actions](QAction* action) {
        if (action && !action->isSeparator() && !action->shortcut().isEmpty() &&
            !actions.contains(action)) {
            actions << action;
        }
    };
    std::function<void(const QList<QAction*>&)> walk = [&](const QList<QAction*>& list) {
        for (QAction* action : list) {
            if (QMenu* menu = action->menu()) {
                walk(menu->actions());
            } else {
                add(action);
            }
        }
    };
    walk(menuBar()->actions());
    for (const QToolBar* toolBar : findChildren<QToolBar*>()) {
        walk(toolBar->actions());
    }
    return actions;
}

void MainWindow::restoreLayout() {
    if (!m_rememberLayout) {
        return;
    }
    // A corrupt or foreign value is ignored by Qt (the default layout stays).
    if (const QByteArray geometry = m_settings->windowGeometry(); !geometry.isEmpty()) {
        restoreGeometry(geometry);
    }
    if (const QByteArray state = m_settings->windowState(); !state.isEmpty()) {
        restoreState(state, kLayoutVersion);
    }
    // A layout saved on a larger screen (a monitor, then the laptop alone) comes back as large as
    // it was: restoreGeometry() moves the window onto this screen but does not shrink it, and
    // restoreState() gives the Sensors dock its old width.
    fitToScreen();
}

void MainWindow::fitToScreen() {
    const QScreen* here = screen();
    if (here == nullptr) {
        return;
    }
    const QSize available = here->availableGeometry().size();
    if (m_nodePanel != nullptr && !m_nodePanel->isHidden() &&
        minimumSizeHint().width() > available.width()) {
        // The dock gives back what it has beyond its own minimum, as far as the screen needs.
        const int excess = minimumSizeHint().width() - available.width();
        const int narrower =
            std::max(m_nodePanel->minimumSizeHint().width(), m_nodePanel->width() - excess);
        resizeDocks({m_nodePanel}, {narrower}, Qt::Horizontal);
    }
    if (width() > available.width() || height() > available.height()) {
        resize(std::min(width(), available.width()), std::min(height(), available.height()));
    }
}

void MainWindow::saveLayout() {
    m_settings->setWindowGeometry(saveGeometry());
    m_settings->setWindowState(saveState(kLayoutVersion));
    if (auto synced = m_settings->sync(); !synced) {
        std::fprintf(stderr, "rehabmotion: %s\n", synced.error().message.c_str());
    }
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (m_context.controller().isRecording()) {
        // Quitting must not cut a recording short unasked: the session would lose its summary.
        event->ignore();
        askBeforeClosingWhileRecording();
        return;
    }
    if (m_rememberLayout) {
        saveLayout();
    }
    QMainWindow::closeEvent(event);
}

SettingsDialog* MainWindow::settingsDialog() const {
    return m_settingsDialog.data();
}

ReportDialog* MainWindow::reportDialog() const {
    return m_reportDialog.data();
}

AboutDialog* MainWindow::aboutDialog() const {
    return m_aboutDialog.data();
}

KeyboardShortcutsDialog* MainWindow::shortcutsDialog() const {
    return m_shortcutsDialog.data();
}

void MainWindow::openSettings() {
    if (m_settingsDialog) {
        m_settingsDialog->raise();
        m_settingsDialog->activateWindow();
        return;
    }
    auto* dialog = new SettingsDialog(*m_settings, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &SettingsDialog::applied, this, [this](bool restartNeeded) {
        applyClinicianIdentity();
        m_context.notifySettingsChanged();
        statusBar()->showMessage(
            restartNeeded ? tr("Settings saved. Restart RehabMotion for the new language, "
                               "database or sampling rate to take effect.")
                          : tr("Settings saved."),
            10000);
    });
    m_settingsDialog = dialog;
    // show(), not exec(): capture goes on while the settings are open.
    dialog->show();
}

void MainWindow::showKeyboardShortcuts() {
    if (m_shortcutsDialog) {
        m_shortcutsDialog->raise();
        m_shortcutsDialog->activateWindow();
        return;
    }
    auto* dialog = new KeyboardShortcutsDialog(shortcutActions(), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    m_shortcutsDialog = dialog;
    dialog->show();
}

std::uint64_t MainWindow::displayedFrameCount() const {
    return m_capturePage->displayedFrameCount();
}

void MainWindow::reloadPatients(std::optional<std::int64_t> select) {
    const std::optional<std::int64_t> previous = select ? select : currentPatientId();
    const auto patients = m_context.patients().patients();
    if (!patients) {
        showError(session::userMessage(patients.error()));
        return;
    }
    {
        const QSignalBlocker blocker(m_patientCombo);
        m_patientCombo->clear();
        for (const auto& patient : *patients) {
            m_patientCombo->addItem(
                QStringLiteral("%1 (%2)").arg(patient.displayName, patient.clinicId),
                QVariant::fromValue<qlonglong>(patient.id));
        }
        if (previous) {
            const int index = m_patientCombo->findData(QVariant::fromValue<qlonglong>(*previous));
            m_patientCombo->setCurrentIndex(std::max(index, 0));
        }
    }
    onPatientComboChanged();
}

std::optional<std::int64_t> MainWindow::currentPatientId() const {
    if (m_patientCombo->currentIndex() < 0) {
        return std::nullopt;
    }
    return m_patientCombo->currentData().toLongLong();
}

bool MainWindow::selectPatient(std::int64_t patientId) {
    const int index = m_patientCombo->findData(QVariant::fromValue<qlonglong>(patientId));
    if (index < 0) {
        return false;
    }
    m_patientCombo->setCurrentIndex(index);
    return true;
}

void MainWindow::onPatientComboChanged() {
    m_context.setCurrentPatient(currentPatientId());
    updateActions();
}

void MainWindow::createPatient() {
    // The patients page's dialog does not block, so the live view and a recording carry on.
    showPage(WorkstationPage::Patients);
    m_patientsPage->newPatient();
}

void MainWindow::startRecording() {
    m_capturePage->startRecording();
}

void MainWindow::stopRecording() {
    m_capturePage->stopRecording();
}

void MainWindow::exportSelectedSession() {
    const auto selected = m_context.selectedSessionId();
    const auto patientId = currentPatientId();
    if (!selected || !patientId) {
        showError(tr("Select a session in the list first."));
        return;
    }
    const auto stored = m_context.patients().session(*selected);
    if (!stored) {
        showError(session::userMessage(stored.error()));
        return;
    }
    const storage::SessionRecord& session = *stored;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export session summary"),
                                                      QStringLiteral("session-summary.csv"),
                                                      tr("CSV files (*.csv)"));
    if (path.isEmpty()) {
        return;
    }
    const auto patient = m_context.patients().patient(*patientId);
    reporting::SummaryHeader header;
    header.patientLabel = patient ? patient->clinicId : QString();
    header.sessionStartUtc = session.startedAtUtc;
    header.exercise = session.exercise;
    header.simulated = session.simulated;
    const auto written = reporting::writeRangeSummaryCsv(path, header, session.ranges);
    if (!written) {
        showError(session::userMessage(written.error()));
        return;
    }
    statusBar()->showMessage(tr("Exported to %1").arg(path), 5000);
}

MagCalibrationDialog* MainWindow::magCalibrationDialog() const {
    return m_magDialog.data();
}

void MainWindow::openMagCalibration(motion::NodeId nodeId, const QString& nodeKey,
                                    const QString& nodeLabel) {
    if (m_magDialog) {
        m_magDialog->raise();
        m_magDialog->activateWindow();
        return;
    }
    // The calibration in use now (with the bias tracked so far); failing that the stored one. An
    // accepted fit replaces only its magnetometer part.
    motion::SensorCalibration previous;
    previous.nodeKey = nodeKey.toStdString();
    bool found = false;
    for (const auto& current : m_context.controller().currentCalibrations()) {
        if (current.nodeKey == previous.nodeKey) {
            previous = current;
            found = true;
            break;
        }
    }
    if (!found) {
        if (const auto stored = m_context.calibrations().latest(nodeKey);
            stored && stored->has_value()) {
            previous = (*stored)->calibration;
        }
    }
    auto* dialog = new MagCalibrationDialog(
        m_context.controller().source(), nodeId, nodeLabel, std::move(previous),
        m_context.calibrations(),
        [this, nodeId](const motion::MagCalibration& mag) {
            m_context.controller().setMagCalibration(nodeId, mag);
        },
        this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &MagCalibrationDialog::calibrationStored, m_nodePanel,
            &NodePanel::reloadCalibrations);
    m_magDialog = dialog;
    // show(), not exec(): the capture and the display keep running while the user turns the node.
    dialog->show();
}

void MainWindow::updateActions() {
    const bool recording = m_context.controller().isRecording();
    m_patientCombo->setEnabled(!recording);
    m_newPatientAction->setEnabled(!recording);
    m_exportAction->setEnabled(m_context.selectedSessionId().has_value());
}

void MainWindow::showError(const QString& message) {
    // Non-modal: a dialog must never hold up a running capture.
    statusBar()->showMessage(message, 10000);
    auto* box =
        new QMessageBox(QMessageBox::Warning, tr("RehabMotion"), message, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
}

void MainWindow::showMessages() {
    if (m_messageLogDialog) {
        m_messageLogDialog->raise();
        m_messageLogDialog->activateWindow();
        return;
    }
    auto* dialog = new MessageLogDialog(*m_messageLog, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    m_messageLogDialog = dialog;
    dialog->show();
}

MessageLogDialog* MainWindow::messageLogDialog() const {
    return m_messageLogDialog.data();
}

void MainWindow::showAbout() {
    if (m_aboutDialog) {
        m_aboutDialog->raise();
        m_aboutDialog->activateWindow();
        return;
    }
    auto* dialog = new AboutDialog(this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    m_aboutDialog = dialog;
    dialog->show();
}

bool MainWindow::comparisonShown() const {
    return m_comparisonPage != nullptr && m_pages != nullptr &&
           m_pages->currentWidget() == m_comparisonPage &&
           m_comparisonPage->comparison().beforeSessionId != 0;
}

void MainWindow::updateDataActions() {
    m_exportDataAction->setEnabled(m_context.selectedSessionId().has_value() || comparisonShown());
    m_importAction->setEnabled(m_context.currentPatientId().has_value());
}

void MainWindow::exportReport() {
    std::optional<std::int64_t> sessionId = m_context.selectedSessionId();
    std::optional<std::int64_t> compareId;
    if (comparisonShown()) {
        sessionId = m_comparisonPage->comparison().beforeSessionId;
        compareId = m_comparisonPage->comparison().afterSessionId;
    }
    if (!sessionId) {
        m_context.showStatus(tr("Select a session, or show a comparison, to report on."));
        return;
    }
    if (m_reportDialog)
        m_reportDialog->close();
    m_reportDialog = new ReportDialog(m_context, *sessionId, compareId, this);
    if (compareId) {
        // The left/right table uses the affected side chosen for this comparison, if any.
        m_reportDialog->setAffectedSideOverride(m_comparisonPage->affectedSideKeyOverride());
    }
    m_reportDialog->setAttribute(Qt::WA_DeleteOnClose);
    m_reportDialog->show();
}

} // namespace rehab::ui
