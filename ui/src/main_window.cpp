// The workstation's main window.
#include "rehab/ui/main_window.h"

#include "rehab/motion/units.h"
#include "rehab/reporting/range_summary_csv.h"
#include "rehab/ui/angle_chart.h"
#include "rehab/ui/mag_calibration_dialog.h"
#include "rehab/ui/node_panel.h"
#include "rehab/ui/patient_dialog.h"
#include "rehab/ui/skeleton_view.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFileDialog>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QSplitter>
#include <QStatusBar>
#include <QTableWidget>
#include <QToolBar>
#include <QVBoxLayout>
#include <Qt3DRender/QRenderCaptureReply>
#include <algorithm>

namespace rehab::ui {
namespace {

constexpr int kDisplayIntervalMs = 33; // about 30 frames per second

QString kindLabel(storage::SessionKind kind) {
    switch (kind) {
    case storage::SessionKind::Baseline:
        return MainWindow::tr("Baseline");
    case storage::SessionKind::PreTreatment:
        return MainWindow::tr("Pre-treatment");
    case storage::SessionKind::PostTreatment:
        return MainWindow::tr("Post-treatment");
    case storage::SessionKind::FollowUp:
        return MainWindow::tr("Follow-up");
    }
    return {};
}

/// The three largest ranges of a session, e.g. "elbow_r_flexion 2-118°".
QString headlineRanges(const storage::SessionRecord& session) {
    std::vector<motion::RangeSummary> measured;
    std::copy_if(session.ranges.begin(), session.ranges.end(), std::back_inserter(measured),
                 [](const motion::RangeSummary& r) { return r.sampleCount > 0; });
    std::sort(measured.begin(), measured.end(),
              [](const auto& a, const auto& b) { return a.rangeRad() > b.rangeRad(); });
    QStringList parts;
    for (std::size_t i = 0; i < std::min<std::size_t>(3, measured.size()); ++i) {
        parts << QStringLiteral("%1 %2–%3°")
                     .arg(angleChannelLabel(measured[i].channel))
                     .arg(motion::radToDeg(measured[i].minRad), 0, 'f', 0)
                     .arg(motion::radToDeg(measured[i].maxRad), 0, 'f', 0);
    }
    return parts.join(QStringLiteral(", "));
}

} // namespace

MainWindow::MainWindow(session::SessionController& controller, storage::Database& database,
                       QWidget* parent)
    : QMainWindow(parent)
    , m_controller(controller)
    , m_database(database) {
    setWindowTitle(tr("RehabMotion"));
    setWindowIcon(QIcon(QStringLiteral(":/rehab/icons/rehabmotion.svg")));
    buildActions();
    buildLayout();
    reloadPatients();
    updateActions();

    connect(&m_controller, &session::SessionController::errorOccurred, this,
            &MainWindow::showError);
    connect(&m_controller, &session::SessionController::recordingChanged, this,
            &MainWindow::updateActions);
    // A failed write (full disk, read-only file, lost server) ends the recording; stopRecording()
    // says what was kept.
    connect(&m_controller, &session::SessionController::recordingFailed, this,
            &MainWindow::stopRecording);
    m_displayTimer.setInterval(kDisplayIntervalMs);
    connect(&m_displayTimer, &QTimer::timeout, this, &MainWindow::refreshDisplay);
    m_displayTimer.start();
    resize(1280, 800);
}

MainWindow::~MainWindow() = default;

void MainWindow::buildActions() {
    m_newPatientAction = new QAction(tr("&New patient..."), this);
    m_newPatientAction->setShortcut(QKeySequence::New);
    m_newPatientAction->setToolTip(tr("Create a patient record"));
    connect(m_newPatientAction, &QAction::triggered, this, &MainWindow::createPatient);

    m_recordAction = new QAction(tr("&Record"), this);
    m_recordAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    m_recordAction->setToolTip(tr("Start recording a session for the selected patient (Ctrl+R)"));
    connect(m_recordAction, &QAction::triggered, this, &MainWindow::startRecording);

    m_stopAction = new QAction(tr("&Stop"), this);
    m_stopAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
    m_stopAction->setToolTip(tr("Stop recording and save the session (Ctrl+T)"));
    connect(m_stopAction, &QAction::triggered, this, &MainWindow::stopRecording);

    m_exportAction = new QAction(tr("&Export session summary (CSV)..."), this);
    m_exportAction->setToolTip(tr("Write the ranges of the selected session to a CSV file"));
    connect(m_exportAction, &QAction::triggered, this, &MainWindow::exportSelectedSession);

    auto* quitAction = new QAction(tr("&Quit"), this);
    quitAction->setShortcut(QKeySequence::Quit);
    connect(quitAction, &QAction::triggered, this, &QWidget::close);

    auto* aboutAction = new QAction(tr("&About RehabMotion"), this);
    connect(aboutAction, &QAction::triggered, this, &MainWindow::showAbout);

    QMenu* fileMenu = menuBar()->addMenu(tr("&File"));
    fileMenu->addAction(m_newPatientAction);
    fileMenu->addAction(m_exportAction);
    fileMenu->addSeparator();
    fileMenu->addAction(quitAction);
    QMenu* sessionMenu = menuBar()->addMenu(tr("&Session"));
    sessionMenu->addAction(m_recordAction);
    sessionMenu->addAction(m_stopAction);
    // Filled by buildLayout() with the docks' toggle actions.
    m_viewMenu = menuBar()->addMenu(tr("&View"));
    QMenu* helpMenu = menuBar()->addMenu(tr("&Help"));
    helpMenu->addAction(aboutAction);
}

void MainWindow::buildLayout() {
    QToolBar* toolBar = addToolBar(tr("Session"));
    toolBar->setObjectName(QStringLiteral("sessionToolBar"));
    toolBar->setMovable(false);
    toolBar->addWidget(new QLabel(tr("Patient: "), toolBar));
    m_patientCombo = new QComboBox(toolBar);
    m_patientCombo->setMinimumContentsLength(18);
    m_patientCombo->setToolTip(tr("The patient whose session is recorded"));
    connect(m_patientCombo, &QComboBox::currentIndexChanged, this, &MainWindow::onPatientChanged);
    toolBar->addWidget(m_patientCombo);
    toolBar->addAction(m_newPatientAction);
    toolBar->addSeparator();
    toolBar->addWidget(new QLabel(tr("Session kind: "), toolBar));
    m_kindCombo = new QComboBox(toolBar);
    for (auto kind : {storage::SessionKind::Baseline, storage::SessionKind::PreTreatment,
                      storage::SessionKind::PostTreatment, storage::SessionKind::FollowUp}) {
        m_kindCombo->addItem(kindLabel(kind), static_cast<int>(kind));
    }
    toolBar->addWidget(m_kindCombo);
    toolBar->addSeparator();
    toolBar->addAction(m_recordAction);
    toolBar->addAction(m_stopAction);
    m_recordingLabel = new QLabel(toolBar);
    m_recordingLabel->setMinimumWidth(110);
    toolBar->addWidget(m_recordingLabel);

    m_skeletonView = new SkeletonView(this);
    m_skeletonView->setMinimumSize(480, 360);

    m_angleCombo = new QComboBox(this);
    for (const auto& info : motion::angleChannelTable()) {
        m_angleCombo->addItem(angleChannelLabel(info.channel), static_cast<int>(info.channel));
    }
    m_angleCombo->setCurrentIndex(
        m_angleCombo->findData(static_cast<int>(motion::AngleChannel::ElbowRFlexion)));
    m_angleCombo->setToolTip(tr("The joint angle drawn in the chart"));
    m_angleChart = new AngleChart(this);
    m_angleChart->setChannel(motion::AngleChannel::ElbowRFlexion);
    connect(m_angleCombo, &QComboBox::currentIndexChanged, this, [this] {
        m_angleChart->setChannel(
            static_cast<motion::AngleChannel>(m_angleCombo->currentData().toInt()));
        // Redraw the new channel from the samples the ring buffer still holds.
        m_angleCursor = 0;
    });
    m_angleValueLabel = new QLabel(this);
    m_angleValueLabel->setStyleSheet(QStringLiteral("font-size: 16pt; font-weight: bold;"));

    auto* angleRow = new QHBoxLayout;
    angleRow->addWidget(new QLabel(tr("Joint angle:"), this));
    angleRow->addWidget(m_angleCombo, 1);
    angleRow->addWidget(m_angleValueLabel);

    m_sessionTable = new QTableWidget(0, 6, this);
    m_sessionTable->setHorizontalHeaderLabels(
        {tr("Date"), tr("Kind"), tr("Exercise"), tr("Duration"), tr("Data"), tr("Largest ranges")});
    m_sessionTable->horizontalHeader()->setStretchLastSection(true);
    m_sessionTable->verticalHeader()->hide();
    m_sessionTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_sessionTable->setSelectionMode(QAbstractItemView::SingleSelection);
    m_sessionTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    connect(m_sessionTable, &QTableWidget::itemSelectionChanged, this, &MainWindow::updateActions);

    auto* rightPanel = new QWidget(this);
    auto* rightLayout = new QVBoxLayout(rightPanel);
    rightLayout->addLayout(angleRow);
    rightLayout->addWidget(m_angleChart, 3);
    rightLayout->addWidget(new QLabel(tr("Sessions of this patient"), rightPanel));
    rightLayout->addWidget(m_sessionTable, 2);

    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(m_skeletonView);
    splitter->addWidget(rightPanel);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);

    // The sensor source, always in view above the work area. Simulated data must never pass for a
    // patient's measurement, so a simulated source gets a banner that cannot be missed.
    m_sourceLabel = new QLabel(this);
    m_sourceLabel->setObjectName(QStringLiteral("sourceBanner"));
    if (m_controller.source().isSimulated()) {
        m_sourceLabel->setText(tr("SIMULATED DATA: %1. Nothing shown here is a measurement of a "
                                  "patient.")
                                   .arg(m_controller.source().description()));
        m_sourceLabel->setStyleSheet(QStringLiteral(
            "QLabel { background: #fff3cd; color: #6b4200; border-bottom: 1px solid #e0b000;"
            " padding: 4px 8px; font-weight: bold; }"));
    } else {
        m_sourceLabel->setText(tr("Sensor source: %1").arg(m_controller.source().description()));
        m_sourceLabel->setStyleSheet(QStringLiteral("QLabel { padding: 4px 8px; }"));
    }
    auto* central = new QWidget(this);
    auto* centralLayout = new QVBoxLayout(central);
    centralLayout->setContentsMargins(0, 0, 0, 0);
    centralLayout->setSpacing(0);
    centralLayout->addWidget(m_sourceLabel);
    centralLayout->addWidget(splitter, 1);
    setCentralWidget(central);

    const acquisition::SensorSource& source = m_controller.source();
    m_nodePanel = new NodePanel(
        source, m_database,
        [&source](const acquisition::NodeDescriptor& node) {
            return session::SessionController::nodeKeyOf(source, node.nodeId);
        },
        this);
    addDockWidget(Qt::RightDockWidgetArea, m_nodePanel);
    QAction* sensorsToggle = m_nodePanel->toggleViewAction();
    sensorsToggle->setText(tr("&Sensors"));
    sensorsToggle->setToolTip(tr("Show or hide the sensor nodes and their calibration"));
    m_viewMenu->addAction(sensorsToggle);
    connect(m_nodePanel, &NodePanel::magCalibrationRequested, this,
            &MainWindow::openMagCalibration);

    m_statusDatabase = new QLabel(tr("Database: %1").arg(m_database.filePath()), this);
    statusBar()->addPermanentWidget(m_statusDatabase);
}

void MainWindow::reloadPatients(std::optional<std::int64_t> select) {
    const std::optional<std::int64_t> previous = select ? select : currentPatientId();
    const auto patients = m_database.patients();
    if (!patients) {
        showError(QString::fromStdString(patients.error().message));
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
    onPatientChanged();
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

void MainWindow::onPatientChanged() {
    if (const auto id = currentPatientId()) {
        const auto patient = m_database.patient(*id);
        if (patient && !m_controller.setSubjectHeight(patient->heightM)) {
            showError(tr("The skeleton could not be sized for a height of %1 m.")
                          .arg(patient->heightM, 0, 'f', 2));
        }
        m_angleCursor = 0;
        m_angleChart->clear();
    }
    reloadSessions();
    updateActions();
}

void MainWindow::reloadSessions() {
    m_sessions.clear();
    m_sessionTable->setRowCount(0);
    const auto id = currentPatientId();
    if (!id) {
        return;
    }
    auto sessions = m_database.sessionsOfPatient(*id);
    if (!sessions) {
        showError(QString::fromStdString(sessions.error().message));
        return;
    }
    m_sessions = std::move(*sessions);
    m_sessionTable->setRowCount(static_cast<int>(m_sessions.size()));
    for (int row = 0; row < static_cast<int>(m_sessions.size()); ++row) {
        const auto& s = m_sessions[static_cast<std::size_t>(row)];
        const QStringList cells = {
            s.startedAtUtc.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
            kindLabel(s.kind),
            s.exercise,
            tr("%1 s").arg(s.durationS, 0, 'f', 0),
            (s.simulated ? tr("Simulated") : tr("Measured")) +
                (s.status == storage::SessionStatus::Interrupted ? tr(" (interrupted)")
                 : s.status == storage::SessionStatus::Recording ? tr(" (recording)")
                                                                 : QString()),
            headlineRanges(s)};
        // The id is what `rehabmotion --replay-session` takes, until replay has its own screen.
        const QString tip =
            tr("Session %1. Replay it with: rehabmotion --replay-session %1").arg(s.id);
        for (int column = 0; column < static_cast<int>(cells.size()); ++column) {
            auto* item = new QTableWidgetItem(cells[column]);
            item->setToolTip(tip);
            m_sessionTable->setItem(row, column, item);
        }
    }
    m_sessionTable->resizeColumnsToContents();
}

void MainWindow::createPatient() {
    PatientDialog dialog(
        [this](const storage::PatientRecord& p) { return m_database.addPatient(p); }, this);
    if (dialog.exec() == QDialog::Accepted) {
        reloadPatients(dialog.savedPatientId());
    }
}

void MainWindow::startRecording() {
    if (!currentPatientId()) {
        showError(tr("Create or choose a patient before recording."));
        return;
    }
    if (!m_controller.isStreaming()) {
        showError(tr("No sensor data is arriving; check the sensor source."));
        return;
    }
    // The session is stored while it is recorded: raw samples and angles go through a writer on its
    // own thread, so a crash loses at most the last second.
    storage::SessionRecord header;
    header.patientId = *currentPatientId();
    header.startedAtUtc = QDateTime::currentDateTimeUtc();
    header.kind = static_cast<storage::SessionKind>(m_kindCombo->currentData().toInt());
    header.exercise = m_controller.source().isSimulated() ? tr("Simulated exercise circuit")
                                                          : tr("Free exercise");
    header.sourceDescription = m_controller.source().description();
    header.simulated = m_controller.source().isSimulated();
    header.clinician = m_database.clinician();
    header.sampleRateHz = m_controller.source().sampleRateHz();
    for (const auto& node : m_controller.source().nodes()) {
        storage::SessionNode setup;
        setup.nodeId = node.nodeId;
        setup.nodeKey = session::SessionController::nodeKeyOf(m_controller.source(), node.nodeId);
        const std::string_view segment = motion::segmentName(node.segment);
        setup.segment = QString::fromUtf8(segment.data(), static_cast<qsizetype>(segment.size()));
        if (const auto calibration = m_database.latestNodeCalibration(setup.nodeKey);
            calibration && calibration->has_value()) {
            setup.calibrationId = (*calibration)->id;
        }
        header.nodes.push_back(std::move(setup));
    }
    auto writer = std::make_unique<storage::RecordingWriter>(m_database.settings());
    const auto started = writer->start(header);
    if (!started) {
        showError(tr("The recording could not be started: %1")
                      .arg(QString::fromStdString(started.error().message)));
        return;
    }
    m_controller.startRecording(std::move(writer));
    statusBar()->showMessage(tr("Recording..."));
}

void MainWindow::stopRecording() {
    if (!m_controller.isRecording()) {
        return;
    }
    const session::RecordingSummary summary = m_controller.stopRecording();
    storeTrackedCalibrations();
    reloadSessions();
    if (!summary.storageError.isEmpty()) {
        showError(tr("The session could not be saved completely: %1").arg(summary.storageError));
        return;
    }
    statusBar()->showMessage(tr("Session saved (%1 s).").arg(summary.durationS, 0, 'f', 0), 5000);
}

void MainWindow::exportSelectedSession() {
    const auto selected = m_sessionTable->selectionModel()->selectedRows();
    const auto patientId = currentPatientId();
    if (selected.isEmpty() || !patientId) {
        showError(tr("Select a session in the list first."));
        return;
    }
    const auto& session = m_sessions[static_cast<std::size_t>(selected.front().row())];
    const QString path = QFileDialog::getSaveFileName(this, tr("Export session summary"),
                                                      QStringLiteral("session-summary.csv"),
                                                      tr("CSV files (*.csv)"));
    if (path.isEmpty()) {
        return;
    }
    const auto patient = m_database.patient(*patientId);
    reporting::SummaryHeader header;
    header.patientLabel = patient ? patient->clinicId : QString();
    header.sessionStartUtc = session.startedAtUtc;
    header.exercise = session.exercise;
    header.simulated = session.simulated;
    const auto written = reporting::writeRangeSummaryCsv(path, header, session.ranges);
    if (!written) {
        showError(QString::fromStdString(written.error().message));
        return;
    }
    statusBar()->showMessage(tr("Exported to %1").arg(path), 5000);
}

void MainWindow::storeTrackedCalibrations() {
    // The gyroscope bias drifts with temperature and age; the bias tracked during this recording
    // is the best starting point for the node's next session, which then converges at once instead
    // of waiting for its first rests. It is stored as a new calibration record (history is kept),
    // dated now so that it becomes the node's latest.
    const std::int64_t nowUnixMs = QDateTime::currentMSecsSinceEpoch();
    QStringList failures;
    for (const motion::SensorCalibration& current : m_controller.currentCalibrations()) {
        if (!current.gyro.estimated || current.nodeKey.empty()) {
            continue;
        }
        // The pipeline republishes its snapshot at most once a second, so a magnetometer fit
        // stored moments ago may not be in it yet: keep the stored record's other parts and
        // replace only the bias.
        motion::SensorCalibration calibration = current;
        if (const auto stored =
                m_database.latestNodeCalibration(QString::fromStdString(current.nodeKey));
            stored && stored->has_value()) {
            calibration = (*stored)->calibration;
            calibration.nodeKey = current.nodeKey;
            calibration.gyro = current.gyro;
        }
        calibration.calibratedAtUnixMs = nowUnixMs;
        if (const auto stored = m_database.addNodeCalibration(calibration); !stored) {
            failures << QString::fromStdString(stored.error().message);
        }
    }
    m_nodePanel->reloadCalibrations();
    if (!failures.isEmpty()) {
        showError(tr("The gyroscope bias of some nodes could not be stored: %1")
                      .arg(failures.join(QStringLiteral("; "))));
    }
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
    for (const auto& current : m_controller.currentCalibrations()) {
        if (current.nodeKey == previous.nodeKey) {
            previous = current;
            found = true;
            break;
        }
    }
    if (!found) {
        if (const auto stored = m_database.latestNodeCalibration(nodeKey);
            stored && stored->has_value()) {
            previous = (*stored)->calibration;
        }
    }
    auto* dialog = new MagCalibrationDialog(
        m_controller.source(), nodeId, nodeLabel, std::move(previous), m_database,
        [this, nodeId](const motion::MagCalibration& mag) {
            m_controller.setMagCalibration(nodeId, mag);
        },
        this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &MagCalibrationDialog::calibrationStored, m_nodePanel,
            &NodePanel::reloadCalibrations);
    m_magDialog = dialog;
    // show(), not exec(): the capture and the display keep running while the user turns the node.
    dialog->show();
}

void MainWindow::refreshDisplay() {
    if (const auto frame = m_controller.output()->latestFrame();
        frame && frame->sequence != m_lastFrameSequence) {
        m_lastFrameSequence = frame->sequence;
        m_skeletonView->setSkeleton(frame->points);
        ++m_displayedFrames;
        const auto channel = m_angleChart->channel();
        m_angleValueLabel->setText(QStringLiteral("%1°").arg(
            motion::radToDeg(frame->anglesRad[motion::index(channel)]), 0, 'f', 1));
    }
    m_angleScratch.clear();
    m_controller.output()->anglesSince(m_angleCursor, m_angleScratch);
    m_angleChart->appendSamples(m_angleScratch);
    if (m_controller.isRecording()) {
        const int seconds = static_cast<int>(m_controller.recordingElapsedS());
        m_recordingLabel->setText(tr("● REC %1:%2")
                                      .arg(seconds / 60, 2, 10, QLatin1Char('0'))
                                      .arg(seconds % 60, 2, 10, QLatin1Char('0')));
    }
}

void MainWindow::updateActions() {
    const bool recording = m_controller.isRecording();
    m_recordAction->setEnabled(!recording && currentPatientId().has_value());
    m_stopAction->setEnabled(recording);
    m_patientCombo->setEnabled(!recording);
    m_newPatientAction->setEnabled(!recording);
    m_exportAction->setEnabled(!m_sessionTable->selectionModel()->selectedRows().isEmpty());
    m_recordingLabel->setStyleSheet(recording ? QStringLiteral("color: #b00020; font-weight: bold;")
                                              : QString());
    if (!recording) {
        m_recordingLabel->setText(currentPatientId() ? QString()
                                                     : tr("Create a patient to record"));
    }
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

void MainWindow::showAbout() {
    QMessageBox::about(
        this, tr("About RehabMotion"),
        tr("<h3>RehabMotion %1</h3><p>Joint range-of-motion measurement with wearable inertial "
           "sensors, after Chen et al., \"Real-Time Human Motion Capture Driven by a Wireless "
           "Sensor Network\" (2015).</p><p>Built with Qt %2 and Eigen. Not a certified medical "
           "device.</p>")
            .arg(QApplication::applicationVersion(), QString::fromLatin1(qVersion())));
}

void MainWindow::saveScreenshot(const QString& filePath, std::function<void(Result<void>)> done) {
    Qt3DRender::QRenderCaptureReply* reply = m_skeletonView->requestCapture();
    if (reply == nullptr) {
        done(fail("The 3D view cannot be captured."));
        return;
    }
    connect(reply, &Qt3DRender::QRenderCaptureReply::completed, this,
            [this, reply, filePath, done = std::move(done)] {
                QPixmap window = grab();
                {
                    QPainter painter(&window);
                    const QRect target(m_skeletonView->mapTo(this, QPoint(0, 0)),
                                       m_skeletonView->size());
                    painter.drawImage(target, reply->image());
                }
                reply->deleteLater();
                if (!window.save(filePath)) {
                    done(fail("Could not write the screenshot to " + filePath.toStdString()));
                    return;
                }
                done({});
            });
}

} // namespace rehab::ui
