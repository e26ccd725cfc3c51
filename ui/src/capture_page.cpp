// The live capture page.
#include "rehab/ui/capture_page.h"

#include "rehab/motion/units.h"
#include "rehab/session/user_message.h"
#include "rehab/ui/angle_chart.h"
#include "rehab/ui/protocol_panel.h"
#include "rehab/ui/range_bars.h"
#include "rehab/ui/session_details_dialog.h"
#include "rehab/ui/skeleton_view.h"
#include "rehab/ui/target_range_dialog.h"

#include <QAction>
#include <QComboBox>
#include <QDateTime>
#include <QEvent>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace rehab::ui {
namespace {

// The 3D view is offered a new pose every 16 ms and draws as many as it can: with a 33 ms timer it
// could never exceed 30 frames/s, and timer jitter kept it just under. Qt 3D merges the poses
// that arrive between two of its frames, so a slow renderer costs no more than a fast one.
constexpr int kDisplayIntervalMs = 16;
// The curves, range bars and readout need no more than about 30 updates a second.
constexpr std::uint64_t kPanelsEveryTicks = 2;
// The node status line changes slowly; every 30th display tick (twice a second) is plenty.
constexpr std::uint64_t kNodeStatusEveryTicks = 30;

QString clockText(double seconds) {
    const int s = static_cast<int>(std::max(0.0, seconds));
    return QStringLiteral("%1:%2")
        .arg(s / 60, 2, 10, QLatin1Char('0'))
        .arg(s % 60, 2, 10, QLatin1Char('0'));
}

} // namespace

QString sessionKindLabel(storage::SessionKind kind) {
    switch (kind) {
    case storage::SessionKind::Unknown:
        // A kind a newer version stored: shown as such, never offered for a new session.
        return CapturePage::tr("Unknown kind");
    case storage::SessionKind::Baseline:
        return CapturePage::tr("Baseline");
    case storage::SessionKind::PreTreatment:
        return CapturePage::tr("Pre-treatment");
    case storage::SessionKind::PostTreatment:
        return CapturePage::tr("Post-treatment");
    case storage::SessionKind::FollowUp:
        return CapturePage::tr("Follow-up");
    }
    return {};
}

CapturePage::CapturePage(WorkstationContext& context, QWidget* parent)
    : QWidget(parent)
    , m_context(context) {
    setObjectName(QStringLiteral("capturePage"));

    m_recordAction = new QAction(this);
    m_recordAction->setObjectName(QStringLiteral("recordAction"));
    m_recordAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    connect(m_recordAction, &QAction::triggered, this, &CapturePage::startRecording);

    m_stopAction = new QAction(this);
    m_stopAction->setObjectName(QStringLiteral("stopAction"));
    m_stopAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
    connect(m_stopAction, &QAction::triggered, this, &CapturePage::stopRecording);

    m_pauseAction = new QAction(this);
    m_pauseAction->setObjectName(QStringLiteral("pauseAction"));
    m_pauseAction->setCheckable(true);
    m_pauseAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_P));
    connect(m_pauseAction, &QAction::toggled, this, &CapturePage::setPaused);

    m_markerAction = new QAction(this);
    m_markerAction->setObjectName(QStringLiteral("markerAction"));
    m_markerAction->setShortcut(QKeySequence(Qt::Key_M));
    connect(m_markerAction, &QAction::triggered, this, &CapturePage::addMarker);
    // The page's own buttons carry the actions too, so the shortcuts work with the page alone.
    addActions({m_recordAction, m_pauseAction, m_markerAction, m_stopAction});

    // Shown in the main window's toolbar, which takes it over.
    m_recordingLabel = new QLabel(this);
    m_recordingLabel->setObjectName(QStringLiteral("recordingLabel"));
    m_recordingLabel->setMinimumWidth(130);

    m_skeletonView = new SkeletonView(this);
    // Small enough that the page, the Sensors dock and the window's frame fit a 1280 px screen
    // (and the page alone a 1024 px one); the splitter gives the view the room there is.
    m_skeletonView->setObjectName(QStringLiteral("captureSkeletonView"));
    m_skeletonView->setMinimumSize(320, 240);

    m_kindCombo = new QComboBox(this);
    m_kindCombo->setObjectName(QStringLiteral("sessionKindCombo"));
    addSessionKinds(m_kindCombo); // fixed order, the list opening below the box

    m_angleCombo = new QComboBox(this);
    m_angleCombo->setObjectName(QStringLiteral("angleCombo"));
    // As narrow as a short angle name: the longest (German) names would widen the whole page.
    m_angleCombo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_angleCombo->setMinimumContentsLength(18);
    for (const auto& info : motion::angleChannelTable()) {
        m_angleCombo->addItem(angleChannelLabel(info.channel), static_cast<int>(info.channel));
    }
    m_angleCombo->setCurrentIndex(
        m_angleCombo->findData(static_cast<int>(motion::AngleChannel::ElbowRFlexion)));
    m_angleChart = new AngleChart(this);
    m_angleChart->setObjectName(QStringLiteral("captureAngleChart"));
    m_channelPicker = new AngleChannelPicker(this);
    m_channelPicker->setObjectName(QStringLiteral("captureChannelPicker"));
    m_channelPicker->setMaximumHeight(150);
    m_rangeBars = new RangeBars(this);
    m_rangeBars->setObjectName(QStringLiteral("rangeBars"));
    m_channelPicker->setCheckedChannels({motion::AngleChannel::ElbowRFlexion,
                                         motion::AngleChannel::ShoulderRAbduction,
                                         motion::AngleChannel::KneeRFlexion});
    onChannelsChanged();
    connect(m_channelPicker, &AngleChannelPicker::selectionChanged, this,
            &CapturePage::onChannelsChanged);
    connect(m_angleCombo, &QComboBox::currentIndexChanged, this, [this] {
        // The headline angle is always drawn: tick it if it was not.
        const auto channel = static_cast<motion::AngleChannel>(m_angleCombo->currentData().toInt());
        auto checked = m_channelPicker->checkedChannels();
        if (std::find(checked.begin(), checked.end(), channel) == checked.end()) {
            checked.insert(checked.begin(), channel);
            m_channelPicker->setCheckedChannels(checked); // calls onChannelsChanged()
        }
    });
    m_angleValueLabel = new QLabel(this);
    m_angleValueLabel->setObjectName(QStringLiteral("angleValueLabel"));
    m_angleValueLabel->setStyleSheet(QStringLiteral("font-size: 16pt; font-weight: bold;"));
    {
        // Wide enough for the widest reading ("-180.0°"), so that a sign never clips the unit.
        QFont big = m_angleValueLabel->font();
        big.setPointSizeF(16.0);
        big.setBold(true);
        m_angleValueLabel->setMinimumWidth(
            QFontMetrics(big).horizontalAdvance(QStringLiteral("-180.0\u00b0")) + 8);
        m_angleValueLabel->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    }

    const auto makeButton = [this](QAction* action) {
        auto* button = new QToolButton(this);
        button->setDefaultAction(action);
        button->setToolButtonStyle(Qt::ToolButtonTextOnly);
        button->setMinimumWidth(80);
        return button;
    };
    m_recordButton = makeButton(m_recordAction);
    m_recordButton->setObjectName(QStringLiteral("recordButton"));
    m_pauseButton = makeButton(m_pauseAction);
    m_pauseButton->setObjectName(QStringLiteral("pauseButton"));
    m_markerButton = makeButton(m_markerAction);
    m_markerButton->setObjectName(QStringLiteral("markerButton"));
    m_stopButton = makeButton(m_stopAction);
    m_stopButton->setObjectName(QStringLiteral("stopButton"));

    m_nodeStatusLabel = new QLabel(this);
    m_nodeStatusLabel->setObjectName(QStringLiteral("nodeStatusLabel"));
    m_nodeStatusLabel->setWordWrap(true);
    m_markersTitle = new QLabel(this);
    m_markerList = new QListWidget(this);
    m_markerList->setObjectName(QStringLiteral("captureMarkerList"));
    m_markerList->setMaximumHeight(90);

    m_kindLabel = new QLabel(this);
    auto* kindRow = new QHBoxLayout;
    kindRow->addWidget(m_kindLabel);
    kindRow->addWidget(m_kindCombo, 1);

    // With the simulated suit, how far the simulated patient moves: record a pre-treatment
    // session at a limited reach and a post-treatment one at a larger, and the comparison shows
    // the gain. Hidden for real sensors.
    m_reachLabel = new QLabel(this);
    m_reachSpin = new QSpinBox(this);
    m_reachSpin->setObjectName(QStringLiteral("simulatedReachSpin"));
    m_reachSpin->setRange(20, 100);
    m_reachSpin->setSingleStep(5);
    m_reachSpin->setSuffix(QStringLiteral(" %"));
    if (const auto reach = m_context.simulatedPatient().reach()) {
        m_reachSpin->setValue(static_cast<int>(std::lround(100.0 * *reach)));
        connect(m_reachSpin, &QSpinBox::valueChanged, this, [this](int percent) {
            m_context.simulatedPatient().setReach(static_cast<double>(percent) / 100.0);
        });
        kindRow->addWidget(m_reachLabel);
        kindRow->addWidget(m_reachSpin);
    } else {
        m_reachLabel->hide();
        m_reachSpin->hide();
    }

    m_protocolPanel = new ProtocolPanel(this);
    connect(m_protocolPanel, &ProtocolPanel::protocolEdited, this, &CapturePage::rememberProtocol);
    connect(m_protocolPanel, &ProtocolPanel::nextStepRequested, this,
            &CapturePage::nextProtocolStep);
    connect(m_protocolPanel, &ProtocolPanel::previousStepRequested, this,
            &CapturePage::previousProtocolStep);
    connect(&m_context.simulatedPatient(), &session::SimulatedPatient::activityStarted, this,
            &CapturePage::onSimulatedActivityStarted);

    auto* recordRow = new QHBoxLayout;
    recordRow->addWidget(m_recordButton);
    recordRow->addWidget(m_pauseButton);
    recordRow->addWidget(m_markerButton);
    recordRow->addWidget(m_stopButton);
    recordRow->addStretch(1);
    // The protocol's choice beside Record, in the row's free room: the curves keep theirs.
    recordRow->addWidget(m_protocolPanel->headerWidget());
    // No taller than the buttons, or the row takes height from the curves.
    m_protocolPanel->headerWidget()->setMaximumHeight(m_recordButton->sizeHint().height());

    m_angleLabel = new QLabel(this);
    auto* angleRow = new QHBoxLayout;
    angleRow->addWidget(m_angleLabel);
    angleRow->addWidget(m_angleCombo, 1);
    angleRow->addWidget(m_angleValueLabel);
    m_targetRangeButton = new QPushButton(this);
    m_targetRangeButton->setObjectName(QStringLiteral("targetRangeButton"));
    angleRow->addWidget(m_targetRangeButton);
    connect(m_targetRangeButton, &QPushButton::clicked, this, [this] {
        TargetRangeDialog dialog(
            m_context, static_cast<motion::AngleChannel>(m_angleCombo->currentData().toInt()),
            this);
        dialog.exec();
    });

    auto* rightPanel = new QWidget(this);
    auto* rightLayout = new QVBoxLayout(rightPanel);
    rightLayout->addLayout(kindRow);
    rightLayout->addWidget(m_protocolPanel);
    rightLayout->addLayout(recordRow);
    rightLayout->addWidget(m_nodeStatusLabel);
    rightLayout->addLayout(angleRow);
    rightLayout->addWidget(m_angleChart, 3);
    rightLayout->addWidget(m_rangeBars);
    rightLayout->addWidget(m_channelPicker, 1);
    rightLayout->addWidget(m_markersTitle);
    rightLayout->addWidget(m_markerList);

    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->setObjectName(QStringLiteral("captureSplitter"));
    splitter->addWidget(m_skeletonView);
    splitter->addWidget(rightPanel);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(splitter);

    connect(&m_context, &WorkstationContext::targetRangesChanged, this, [this] {
        m_angleChart->setTargetRanges(m_context.targetRanges());
        m_rangeBars->setTargetRanges(m_context.targetRanges());
    });
    connect(&m_context, &WorkstationContext::currentPatientChanged, this,
            &CapturePage::onPatientChanged);
    connect(&m_context.controller(), &session::SessionController::recordingChanged, this,
            &CapturePage::updateActions);
    connect(&m_context.controller(), &session::SessionController::pausedChanged, this,
            &CapturePage::updateActions);
    // A failed write (full disk, read-only file, lost server) ends the recording; stopRecording()
    // says what was kept.
    connect(&m_context.controller(), &session::SessionController::recordingFailed, this,
            &CapturePage::stopRecording);
    m_displayTimer.setInterval(kDisplayIntervalMs);
    connect(&m_displayTimer, &QTimer::timeout, this, &CapturePage::refreshDisplay);
    m_displayTimer.start();
    retranslate();
    onPatientChanged();
    refreshNodeStatus();
}

CapturePage::~CapturePage() = default;

void CapturePage::retranslate() {
    m_recordAction->setText(tr("&Record"));
    m_recordAction->setToolTip(tr("Start recording a session for the selected patient (Ctrl+R)"));
    m_stopAction->setText(tr("&Stop"));
    m_stopAction->setToolTip(tr("Stop recording and save the session (Ctrl+T)"));
    m_pauseAction->setText(m_pauseAction->isChecked() ? tr("Res&ume") : tr("&Pause"));
    m_pauseAction->setToolTip(tr("Pause the recording: nothing is stored until you resume, and "
                                 "the pause is marked in the session (Ctrl+P)"));
    m_markerAction->setText(tr("&Marker"));
    m_markerAction->setToolTip(tr("Mark this moment in the recording, e.g. the start of a "
                                  "repetition (M)"));
    m_kindCombo->setToolTip(
        tr("What the next recording is: baseline, before treatment, after treatment or follow-up"));
    for (int i = 0; i < m_kindCombo->count(); ++i) {
        m_kindCombo->setItemText(i, sessionKindLabel(static_cast<storage::SessionKind>(
                                        m_kindCombo->itemData(i).toInt())));
    }
    for (int i = 0; i < m_angleCombo->count(); ++i) {
        m_angleCombo->setItemText(i, angleChannelLabel(static_cast<motion::AngleChannel>(
                                         m_angleCombo->itemData(i).toInt())));
    }
    m_angleCombo->setToolTip(tr("The joint angle whose value is shown large; it is always drawn"));
    m_kindLabel->setText(tr("Session kind:"));
    m_reachLabel->setText(tr("Simulated patient reaches:"));
    m_reachSpin->setToolTip(tr("How much of each exercise's full range the simulated patient "
                               "moves through (simulated suit only). Record before treatment at "
                               "a lower value and after it at a higher one to see a gain in the "
                               "comparison."));
    m_angleLabel->setText(tr("Joint angle:"));
    m_markersTitle->setText(tr("Markers of this recording:"));
    m_targetRangeButton->setText(tr("Target ranges..."));
    m_targetRangeButton->setToolTip(tr("Set this patient's own target range of an angle instead "
                                       "of the normal range"));
    m_rangeBars->setToolTip(tr("Each angle against its normal range, AAOS, both directions (green "
                               "band; the patient's target range where one is set); the bar "
                               "turns orange outside it"));
    updateRecordingLabel();
    refreshNodeStatus();
}

void CapturePage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void CapturePage::onChannelsChanged() {
    auto channels = m_channelPicker->checkedChannels();
    if (channels.empty()) {
        channels = {static_cast<motion::AngleChannel>(m_angleCombo->currentData().toInt())};
    }
    m_angleChart->setChannels(channels);
    m_rangeBars->setChannels(channels);
    // Redraw the curves from the samples the ring buffer still holds.
    m_angleCursor = 0;
}

void CapturePage::onPatientChanged() {
    if (const auto id = m_context.currentPatientId()) {
        const auto patient = m_context.patients().patient(*id);
        if (patient && !m_context.controller().setSubjectHeight(patient->heightM)) {
            m_context.showError(tr("The skeleton could not be sized for a height of %1 m.")
                                    .arg(QLocale().toString(patient->heightM, 'f', 2)));
        }
        m_angleCursor = 0;
        m_angleChart->clear();
        // The protocol this patient was recorded with last time is offered again.
        const auto protocol = m_context.patients().protocol(*id);
        m_protocolPanel->setProtocolKeys(protocol ? *protocol : QStringList());
        prepareSimulatedPatient();
    }
    updateActions();
}

void CapturePage::rememberProtocol() {
    prepareSimulatedPatient();
    if (const auto id = m_context.currentPatientId()) {
        if (const auto stored =
                m_context.patients().setProtocol(*id, m_protocolPanel->protocolKeys());
            !stored) {
            m_context.showError(tr("The protocol could not be remembered for this patient: %1")
                                    .arg(session::userMessage(stored.error())));
        }
    }
}

void CapturePage::askSimulatedPatient() {
    session::SimulatedPatient& patient = m_context.simulatedPatient();
    if (!patient.isAvailable() || m_protocolRun.stepCount() == 0) {
        return;
    }
    const auto step = m_protocolRun.currentStep();
    m_awaitingActivityStep = step;
    // Each movement after the repetition in progress, as a patient does: a simulated pose that
    // jumped would take the orientation filters seconds to follow, inside the step.
    session::SimulatedActivity activity =
        step ? session::SimulatedActivity::exercising(
                   m_protocolRun.movements()[static_cast<std::size_t>(*step)].simulatedExercise)
             // Every step done: the simulated patient waits, moving nothing, until Stop.
             : session::SimulatedActivity::doing(session::SimulatedActivityKind::StaticPose);
    activity.afterRepetition = true;
    patient.setActivity(activity);
}

void CapturePage::prepareSimulatedPatient() {
    session::SimulatedPatient& patient = m_context.simulatedPatient();
    const auto current = patient.activity();
    if (!current || m_context.controller().isRecording()) {
        return;
    }
    // With a protocol chosen the simulated patient stands ready in the neutral pose (after the
    // repetition in progress) for the first movement; without one it does the configured
    // exercise, as before.
    const bool protocol = !m_protocolPanel->protocol().empty();
    const session::SimulatedActivityKind kind = current->kind;
    if (protocol && kind != session::SimulatedActivityKind::StaticPose) {
        session::SimulatedActivity ready =
            session::SimulatedActivity::doing(session::SimulatedActivityKind::StaticPose);
        ready.afterRepetition = true;
        patient.setActivity(ready);
    } else if (!protocol && kind == session::SimulatedActivityKind::StaticPose) {
        patient.setActivity(session::SimulatedActivity::exercising());
    }
}

void CapturePage::onSimulatedActivityStarted(double streamTimeS) {
    // The movement starts with the next sample generated after it was asked for; the frames
    // before it still show the previous one and belong to no step.
    if (!m_awaitingActivityStep || m_awaitingActivityStep != m_protocolRun.currentStep()) {
        return;
    }
    m_awaitingActivityStep.reset();
    if (const auto t = m_context.controller().toRecordingTimeS(streamTimeS)) {
        m_protocolRun.setCurrentStartS(*t);
    }
}

void CapturePage::nextProtocolStep() {
    session::SessionController& controller = m_context.controller();
    if (!controller.isRecording() || !m_protocolRun.currentStep()) {
        return;
    }
    m_protocolRun.next(controller.recordingTimeS().value_or(0.0));
    askSimulatedPatient();
    m_protocolPanel->showStep(m_protocolRun.currentStep().value_or(m_protocolRun.stepCount()));
}

void CapturePage::previousProtocolStep() {
    session::SessionController& controller = m_context.controller();
    if (!controller.isRecording() ||
        !m_protocolRun.previous(controller.recordingTimeS().value_or(0.0))) {
        return;
    }
    askSimulatedPatient();
    m_protocolPanel->showStep(m_protocolRun.currentStep().value_or(m_protocolRun.stepCount()));
}

void CapturePage::startRecording() {
    const session::SessionController& controller = m_context.controller();
    if (!m_context.currentPatientId()) {
        m_context.showError(tr("Create or choose a patient before recording."));
        return;
    }
    if (!controller.isStreaming()) {
        m_context.showError(tr("No sensor data is arriving; check the sensor source."));
        return;
    }
    // The protocol is stored at once, so that an interrupted session keeps it; the steps' times
    // replace it at Stop.
    m_protocolRun = session::ProtocolRun(m_protocolPanel->protocol());
    session::RecordingRequest request;
    request.patientId = *m_context.currentPatientId();
    request.kind = static_cast<storage::SessionKind>(m_kindCombo->currentData().toInt());
    request.protocol = m_protocolRun.steps();
    const auto started = m_context.recording().start(request);
    if (!started) {
        m_context.showError(tr("The recording could not be started: %1")
                                .arg(session::userMessage(started.error())));
        return;
    }
    m_protocolRun.start(0.0);
    askSimulatedPatient();
    m_protocolPanel->showStep(0);
    m_markerCount = 0;
    m_markerList->clear();
    m_context.showStatus(tr("Recording..."), 0);
    m_context.notifySessionsChanged();
}

void CapturePage::stopRecording() {
    session::SessionController& controller = m_context.controller();
    if (!controller.isRecording()) {
        return;
    }
    std::optional<std::vector<storage::ProtocolStep>> steps;
    if (m_protocolRun.stepCount() > 0) {
        m_protocolRun.finish(controller.recordingTimeS().value_or(0.0));
        steps = m_protocolRun.steps();
    }
    const session::RecordingStopped stopped = m_context.recording().stop(std::move(steps));
    m_awaitingActivityStep.reset();
    m_protocolPanel->showEditing();
    prepareSimulatedPatient();
    Q_EMIT trackedCalibrationsStored();
    if (!stopped.calibrationFailures.isEmpty()) {
        m_context.showError(tr("The gyroscope bias of some nodes could not be stored: %1")
                                .arg(stopped.calibrationFailures.join(QStringLiteral("; "))));
    }
    m_context.notifySessionsChanged();
    const session::RecordingSummary& summary = stopped.summary;
    if (summary.storageError) {
        m_context.showError(tr("The session could not be saved completely: %1")
                                .arg(session::userMessage(*summary.storageError)));
        return;
    }
    m_context.showStatus(
        tr("Session saved (%1 s).").arg(QLocale().toString(summary.durationS, 'f', 0)), 5000);
}

void CapturePage::setPaused(bool paused) {
    session::SessionController& controller = m_context.controller();
    if (!controller.isRecording()) {
        updateActions();
        return;
    }
    if (paused && controller.pauseRecording()) {
        m_markerList->addItem(
            tr("%1  Recording paused").arg(clockText(controller.recordingActiveS())));
        m_context.showStatus(tr("Recording paused: nothing is stored until you resume."), 0);
    } else if (!paused && controller.resumeRecording()) {
        m_markerList->addItem(
            tr("%1  Recording resumed").arg(clockText(controller.recordingActiveS())));
        m_context.showStatus(tr("Recording..."), 0);
    }
    updateActions();
}

void CapturePage::addMarker() {
    session::SessionController& controller = m_context.controller();
    if (!controller.isRecording()) {
        return;
    }
    const QString label = tr("Marker %1").arg(m_markerCount + 1);
    if (const auto timeS = controller.addMarker(label)) {
        ++m_markerCount;
        m_markerList->addItem(tr("%1  %2").arg(clockText(controller.recordingActiveS()), label));
        m_markerList->scrollToBottom();
        m_context.showStatus(tr("%1 set.").arg(label), 2000);
    } else {
        m_context.showStatus(tr("No marker set: no sensor data has arrived yet."), 3000);
    }
}

void CapturePage::refreshDisplay() {
    session::SessionController& controller = m_context.controller();
    ++m_displayTicks;
    const auto frame = controller.output()->latestFrame();
    if (frame && frame->sequence != m_lastFrameSequence) {
        m_lastFrameSequence = frame->sequence;
        m_skeletonView->setSkeleton(frame->points);
        ++m_displayedFrames;
    }
    if (m_displayTicks % kNodeStatusEveryTicks == 0) {
        refreshNodeStatus();
    }
    if (m_displayTicks % kPanelsEveryTicks != 0) {
        return;
    }
    if (frame) {
        const auto channel = static_cast<motion::AngleChannel>(m_angleCombo->currentData().toInt());
        const double valueRad = frame->anglesRad[motion::index(channel)];
        // The readout follows the unit chosen in the settings; curves, tables and reports stay
        // in degrees, the clinical convention.
        m_angleValueLabel->setText(
            !std::isfinite(valueRad) ? tr("not measured")
            : m_context.angleUnit() == session::AngleUnit::Radians
                ? tr("%1 rad").arg(QLocale().toString(valueRad, 'f', 3))
                : QStringLiteral("%1\u00b0")
                      .arg(QLocale().toString(shownDegrees(motion::radToDeg(valueRad)), 'f', 1)));
        m_rangeBars->setValues(frame->anglesRad);
    }
    m_angleScratch.clear();
    controller.output()->anglesSince(m_angleCursor, m_angleScratch);
    m_angleChart->appendSamples(m_angleScratch);
    if (controller.isRecording()) {
        updateRecordingLabel();
    }
}

void CapturePage::refreshNodeStatus() {
    const acquisition::NodeStatusList status = m_context.controller().source().nodeStatus();
    if (status.empty()) {
        // Sources without links (replay, and the simulated suit when it reports none).
        const auto nodes = m_context.controller().source().nodes();
        m_nodeStatusLabel->setText(tr("Nodes: %1 from %2")
                                       .arg(nodes.size())
                                       .arg(m_context.controller().source().description()));
        m_nodeStatusLabel->setStyleSheet(QString());
        return;
    }
    int streaming = 0;
    int lost = 0;
    double worstLoss = 0.0;
    int lowestBattery = -1;
    for (const auto& node : status) {
        streaming += node.state == acquisition::NodeLinkState::Streaming ? 1 : 0;
        lost += node.state == acquisition::NodeLinkState::Lost ||
                        node.state == acquisition::NodeLinkState::Reconnecting ||
                        node.state == acquisition::NodeLinkState::Disconnected
                    ? 1
                    : 0;
        worstLoss = std::max(worstLoss, node.lossFraction);
        if (node.batteryPercent >= 0) {
            lowestBattery = lowestBattery < 0 ? node.batteryPercent
                                              : std::min(lowestBattery, node.batteryPercent);
        }
    }
    QString text = tr("Nodes: %1 of %2 streaming, %3 lost; worst packet loss %4 %")
                       .arg(streaming)
                       .arg(status.size())
                       .arg(lost)
                       .arg(QLocale().toString(100.0 * worstLoss, 'f', 1));
    if (lowestBattery >= 0) {
        text += tr("; lowest battery %1 %").arg(lowestBattery);
    }
    m_nodeStatusLabel->setText(text);
    m_nodeStatusLabel->setToolTip(tr("Details per node in the Sensors panel"));
    m_nodeStatusLabel->setStyleSheet(lost > 0 ? QStringLiteral("color: #b00020; font-weight: bold;")
                                              : QString());
}

void CapturePage::updateRecordingLabel() {
    const session::SessionController& controller = m_context.controller();
    if (!controller.isRecording()) {
        m_recordingLabel->setText(m_context.currentPatientId() ? QString()
                                                               : tr("Create a patient to record"));
        return;
    }
    const QString time = clockText(controller.recordingActiveS());
    m_recordingLabel->setText(controller.isPaused() ? tr("PAUSED %1").arg(time)
                                                    : tr("\u25cf REC %1").arg(time));
}

void CapturePage::updateActions() {
    const session::SessionController& controller = m_context.controller();
    const bool recording = controller.isRecording();
    const bool paused = controller.isPaused();
    m_recordAction->setEnabled(!recording && m_context.currentPatientId().has_value());
    m_stopAction->setEnabled(recording);
    m_pauseAction->setEnabled(recording);
    m_markerAction->setEnabled(recording);
    {
        const QSignalBlocker block(m_pauseAction);
        m_pauseAction->setChecked(recording && paused);
    }
    m_pauseAction->setText(recording && paused ? tr("Res&ume") : tr("&Pause"));
    m_kindCombo->setEnabled(!recording);
    m_recordingLabel->setStyleSheet(
        recording ? (paused ? QStringLiteral("color: #8a6d00; font-weight: bold;")
                            : QStringLiteral("color: #b00020; font-weight: bold;"))
                  : QString());
    updateRecordingLabel();
}

} // namespace rehab::ui
