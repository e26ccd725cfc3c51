// The calibration wizard: steps, sample windows, quality results and the summary (the picture of
// a step is pose_picture.cpp).
#include "rehab/ui/calibration_wizard.h"

#include "pose_picture.h"
#include "rehab/motion/units.h"
#include "rehab/session/simulated_patient.h"
#include "rehab/session/user_message.h"
#include "rehab/ui/body_figure.h"

#include <QCheckBox>
#include <QDateTime>
#include <QElapsedTimer>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace rehab::ui {

using motion::Segment;

CalibrationWizard::CalibrationWizard(WorkstationContext& context, QWidget* parent)
    : QDialog(parent)
    , m_context(context)
    , m_setup(context.controller().nodeSetup())
    , m_calibration(m_setup, context.controller().source().sampleRateHz()) {
    setObjectName(QStringLiteral("calibrationWizard"));
    setModal(false); // acquisition and the live view go on behind it
    buildSteps(false);
    for (const auto& a : m_setup) {
        m_mag.push_back({a.nodeId, motion::MagCalibrationCollector()});
    }

    m_titleLabel = new QLabel(this);
    m_titleLabel->setObjectName(QStringLiteral("wizardTitle"));
    QFont titleFont = m_titleLabel->font();
    titleFont.setBold(true);
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.2);
    m_titleLabel->setFont(titleFont);
    m_picture = new PosePicture(this);
    m_instructionLabel = new QLabel(this);
    m_instructionLabel->setObjectName(QStringLiteral("wizardInstruction"));
    m_instructionLabel->setWordWrap(true);
    m_countdownLabel = new QLabel(this);
    m_countdownLabel->setObjectName(QStringLiteral("wizardCountdown"));
    QFont countFont = m_countdownLabel->font();
    countFont.setPointSizeF(countFont.pointSizeF() * 1.6);
    m_countdownLabel->setFont(countFont);
    m_progressBar = new QProgressBar(this);
    m_progressBar->setObjectName(QStringLiteral("wizardProgress"));
    m_progressBar->setRange(0, 100);
    m_coverageLabel = new QLabel(this);
    m_coverageLabel->setObjectName(QStringLiteral("wizardCoverage"));
    m_qualityLabel = new QLabel(this);
    m_qualityLabel->setObjectName(QStringLiteral("wizardQuality"));
    m_qualityLabel->setWordWrap(true);
    m_qualityLabel->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    m_simulatedLabel = new QLabel(this);
    m_simulatedLabel->setObjectName(QStringLiteral("wizardSimulated"));
    m_startButton = new QPushButton(this);
    m_startButton->setObjectName(QStringLiteral("wizardStart"));
    m_repeatButton = new QPushButton(this);
    m_repeatButton->setObjectName(QStringLiteral("wizardRepeat"));
    m_skipButton = new QPushButton(this);
    m_skipButton->setObjectName(QStringLiteral("wizardSkip"));
    m_closeButton = new QPushButton(this);
    m_closeButton->setObjectName(QStringLiteral("wizardClose"));
    m_walkCheck = new QCheckBox(this);
    m_walkCheck->setObjectName(QStringLiteral("wizardWalk"));
    m_walkCheck->setEnabled(!m_calibration.walkSegments().empty());
    connect(m_walkCheck, &QCheckBox::toggled, this, [this](bool on) {
        buildSteps(on);
        showStep();
    });
    m_summaryTable = new QTableWidget(this);
    m_summaryTable->setObjectName(QStringLiteral("wizardSummary"));
    m_summaryTable->setColumnCount(4);
    m_summaryTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_summaryTable->verticalHeader()->hide();
    // Sensor and method as wide as their words; quality and reasons share the rest, wrapped.
    m_summaryTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_summaryTable->horizontalHeader()->setSectionResizeMode(2, QHeaderView::Stretch);
    m_summaryTable->horizontalHeader()->setSectionResizeMode(3, QHeaderView::Stretch);
    connect(m_summaryTable->horizontalHeader(), &QHeaderView::sectionResized, m_summaryTable,
            &QTableWidget::resizeRowsToContents);
    m_summaryTable->setWordWrap(true);
    m_summaryTable->hide();

    auto* text = new QVBoxLayout;
    text->addWidget(m_titleLabel);
    text->addWidget(m_instructionLabel);
    text->addWidget(m_countdownLabel);
    text->addWidget(m_progressBar);
    text->addWidget(m_coverageLabel);
    text->addWidget(m_qualityLabel, 1);
    text->addWidget(m_walkCheck);
    text->addWidget(m_simulatedLabel);
    text->addWidget(m_summaryTable, 3);
    auto* top = new QHBoxLayout;
    top->addWidget(m_picture, 1);
    top->addLayout(text, 2);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_skipButton);
    buttons->addStretch(1);
    buttons->addWidget(m_repeatButton);
    buttons->addWidget(m_startButton);
    buttons->addWidget(m_closeButton);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top, 1);
    layout->addLayout(buttons);

    connect(m_startButton, &QPushButton::clicked, this, &CalibrationWizard::startStep);
    connect(m_repeatButton, &QPushButton::clicked, this, &CalibrationWizard::startStep);
    connect(m_skipButton, &QPushButton::clicked, this, &CalibrationWizard::skipStep);
    connect(m_closeButton, &QPushButton::clicked, this, &QDialog::close);
    connect(&m_context.controller().source(), &acquisition::SensorSource::samplesReady, this,
            &CalibrationWizard::addSamples);
    m_tickTimer.setInterval(100);
    connect(&m_tickTimer, &QTimer::timeout, this, &CalibrationWizard::tick);
    m_tickTimer.start();
    retranslate();
    resize(760, 480);
}

CalibrationWizard::~CalibrationWizard() = default;

void CalibrationWizard::buildSteps(bool withWalk) {
    // The walk calibrates the pelvis (its heading from the walking direction) and the knees
    // (their flexion axes from the gait), so their functional movements are left out.
    const std::vector<Segment> walked =
        withWalk ? m_calibration.walkSegments() : std::vector<Segment>{};
    m_steps.clear();
    m_steps.push_back({StepKind::Magnetometer, Segment::Pelvis});
    m_steps.push_back({StepKind::StaticPose, Segment::Pelvis});
    if (!walked.empty()) {
        m_steps.push_back({StepKind::Walk, Segment::Pelvis});
    }
    for (const Segment s : m_calibration.functionalSegments()) {
        if (std::find(walked.begin(), walked.end(), s) == walked.end()) {
            m_steps.push_back({StepKind::Functional, s});
        }
    }
    m_refusals.assign(m_steps.size(), {});
    m_results.assign(m_steps.size(), {});
}

void CalibrationWizard::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QDialog::changeEvent(event);
}

void CalibrationWizard::retranslate() {
    setWindowTitle(tr("Calibration"));
    m_startButton->setText(tr("Start"));
    m_startButton->setToolTip(tr("Runs every step in turn, each after a short countdown."));
    m_repeatButton->setText(tr("Repeat this step"));
    m_skipButton->setText(tr("Skip"));
    m_skipButton->setToolTip(tr("Keep the stored magnetometer calibrations."));
    m_closeButton->setText(tr("Close"));
    m_walkCheck->setText(tr("Also calibrate from a few steps of walking (the pelvis node may be "
                            "strapped any way; calibrates the knees)"));
    m_walkCheck->setToolTip(m_walkCheck->isEnabled()
                                ? tr("Adds a walk after the neutral pose: the patient walks a few "
                                     "steps straight ahead and stops.")
                                : tr("Needs a sensor on the pelvis."));
    m_simulatedLabel->setText(
        m_context.simulatedPatient().isAvailable()
            ? tr("Simulated patient: performs each step when its countdown ends.")
            : QString());
    m_summaryTable->setHorizontalHeaderLabels(
        {tr("Sensor"), tr("Method"), tr("Quality"), tr("Refused or skipped")});
    showStep();
    if (m_state == StepState::Finished && m_result) {
        fillSummary(*m_result);
    }
}

QString CalibrationWizard::stepTitle(const Step& step) const {
    const int n = static_cast<int>(m_steps.size());
    const int k = std::min(m_current, n - 1) + 1;
    switch (step.kind) {
    case StepKind::Magnetometer:
        return tr("Step %1 of %2: magnetometers").arg(k).arg(n);
    case StepKind::StaticPose:
        return tr("Step %1 of %2: neutral pose").arg(k).arg(n);
    case StepKind::Walk:
        return tr("Step %1 of %2: a few steps of walking").arg(k).arg(n);
    case StepKind::Functional:
        return tr("Step %1 of %2: %3").arg(k).arg(n).arg(BodyFigure::segmentTitle(step.segment));
    }
    return {};
}

QString CalibrationWizard::stepInstruction(const Step& step) const {
    switch (step.kind) {
    case StepKind::Magnetometer:
        return tr("Wave each sensor slowly in figures of eight, turning it to face every "
                  "direction, away from metal.");
    case StepKind::StaticPose:
        return tr("Stand still: arms at the sides, palms to the thighs, looking forward.");
    case StepKind::Walk:
        return tr("Stay standing until Go, then walk about four steps straight ahead at an "
                  "ordinary pace, stop, and stand still until the time is up.");
    case StepKind::Functional:
        switch (step.segment) {
        case Segment::Pelvis:
            return tr("Tilt the pelvis forward and back twice, keeping the legs still.");
        case Segment::Thorax:
            return tr("Bend the trunk forward and back twice.");
        case Segment::Head:
            return tr("Nod the head forward and back twice.");
        case Segment::UpperArmL:
        case Segment::UpperArmR:
            return tr("Raise the straight arm forward and lower it, twice.");
        case Segment::ForearmL:
        case Segment::ForearmR:
            return tr("Bend the elbow and straighten it, twice.");
        case Segment::ThighL:
        case Segment::ThighR:
            return tr("Lift the straight leg forward and lower it, twice.");
        case Segment::ShankL:
        case Segment::ShankR:
            return tr("Bend the knee backwards and straighten it, twice.");
        case Segment::FootL:
        case Segment::FootR:
            return tr("Pull the toes up and lower them, twice.");
        default:
            return {};
        }
    }
    return {};
}

void CalibrationWizard::showStep() {
    const bool finished = m_state == StepState::Finished;
    const Step& step = m_steps[static_cast<std::size_t>(
        std::min<int>(m_current, static_cast<int>(m_steps.size()) - 1))];
    m_picture->setStep(step);
    m_picture->setVisible(!finished);
    m_titleLabel->setText(finished ? tr("Calibration done") : stepTitle(step));
    m_instructionLabel->setText(
        finished ? tr("The live view now uses the calibration. What each sensor got:")
                 : stepInstruction(step));
    const bool mag = step.kind == StepKind::Magnetometer && !finished;
    m_progressBar->setVisible(mag);
    m_coverageLabel->setVisible(mag);
    // The stored magnetometer calibrations can be kept before, during or after the step.
    m_skipButton->setVisible(mag);
    m_startButton->setVisible(m_state == StepState::Ready);
    m_repeatButton->setVisible(m_state == StepState::Failed);
    // A failed walk is repeated from the neutral pose: it is measured from the end of the pose.
    m_repeatButton->setText(step.kind == StepKind::Walk ? tr("Repeat the neutral pose and the walk")
                                                        : tr("Repeat this step"));
    // The walk is chosen before the posture steps begin.
    m_walkCheck->setVisible(m_state == StepState::Ready && m_current <= 1);
    m_summaryTable->setVisible(finished);
    m_qualityLabel->setVisible(!finished);
    m_countdownLabel->setVisible(!finished);
    if (m_state == StepState::Ready) {
        m_countdownLabel->setText(
            tr("Press Start when the patient is ready: the steps then follow one another."));
    }
}

double CalibrationWizard::stepEndS() const {
    const Step& step = m_steps[static_cast<std::size_t>(m_current)];
    const double start = m_stepStartS.value_or(0.0);
    switch (step.kind) {
    case StepKind::Magnetometer:
        return start + kMagTimeoutS;
    case StepKind::StaticPose:
        return start + kLeadInS + kStaticPoseS;
    case StepKind::Walk:
        return start + kLeadInS + kWalkRecordS;
    case StepKind::Functional:
        // The movement: a second to get ready, two flexions in four seconds, a moment still.
        return start + session::SimulatedActivity::kFunctionalLeadS +
               session::SimulatedActivity::kFunctionalPhaseS + 0.3;
    }
    return start;
}

void CalibrationWizard::askSimulatedPatient(const Step& step) {
    session::SimulatedPatient& patient = m_context.simulatedPatient();
    if (!patient.isAvailable()) {
        return;
    }
    m_awaitingActivity = true;
    m_activityStartS.reset();
    connect(&patient, &session::SimulatedPatient::activityStarted, this,
            &CalibrationWizard::onSimulatedActivityStarted, Qt::UniqueConnection);
    switch (step.kind) {
    case StepKind::Magnetometer:
        patient.setActivity(
            session::SimulatedActivity::doing(session::SimulatedActivityKind::MagCalibration));
        break;
    case StepKind::StaticPose:
        patient.setActivity(
            session::SimulatedActivity::doing(session::SimulatedActivityKind::StaticPose));
        break;
    case StepKind::Walk:
        patient.setActivity(session::SimulatedActivity::walking());
        break;
    case StepKind::Functional:
        patient.setActivity(session::SimulatedActivity::functional(step.segment));
        break;
    }
}

void CalibrationWizard::onSimulatedActivityStarted(double startS) {
    if (m_awaitingActivity) {
        m_activityStartS = startS;
    }
}

void CalibrationWizard::startStep() {
    if (m_state == StepState::Running || m_state == StepState::Finished) {
        return;
    }
    if (m_state == StepState::Failed &&
        m_steps[static_cast<std::size_t>(m_current)].kind == StepKind::Walk) {
        m_current = 1; // the neutral pose, then the walk again
    }
    beginStep();
}

void CalibrationWizard::beginStep() {
    // The countdown: the step's picture and instruction are on screen, the patient gets ready.
    // It runs on the samples' clock from the first samples that arrive after now.
    m_state = StepState::Running;
    m_gettingReady = true;
    m_countdownStartS.reset();
    m_awaitingActivity = false;
    m_activityStartS.reset();
    m_stepStartS.reset();
    showStep();
    m_countdownLabel->setText(tr("Get ready..."));
}

void CalibrationWizard::beginRecording() {
    const Step& step = m_steps[static_cast<std::size_t>(m_current)];
    m_gettingReady = false;
    m_samples.clear();
    m_stepStartS.reset();
    m_awaitingActivity = false;
    m_activityStartS.reset();
    m_lastProgress = 0.0;
    if (step.kind == StepKind::Magnetometer) {
        for (auto& node : m_mag) {
            node.collector.reset();
        }
    }
    if (step.kind == StepKind::StaticPose) {
        // With a walk next, every sample from here on is kept until the walk ends.
        const auto next = static_cast<std::size_t>(m_current) + 1;
        m_collectingSinceStatic = next < m_steps.size() && m_steps[next].kind == StepKind::Walk;
        m_sinceStatic.clear();
    } else if (step.kind != StepKind::Walk) {
        m_collectingSinceStatic = false;
    }
    askSimulatedPatient(step);
    m_countdownLabel->setText(tr("Go!"));
    Q_EMIT stepRecordingStarted(m_current);
}

void CalibrationWizard::skipStep() {
    if (m_state == StepState::Finished ||
        m_steps[static_cast<std::size_t>(m_current)].kind != StepKind::Magnetometer) {
        return;
    }
    // Skipped while the sequence runs (or after the step failed), the sequence goes on; skipped
    // before Start, Start begins at the next step.
    const bool running = m_state != StepState::Ready;
    m_magSkipped = true;
    m_state = StepState::Ready;
    passStep(tr("Skipped: the stored magnetometer calibrations stay in use."));
    if (running && m_state == StepState::Ready) {
        beginStep();
    }
}

void CalibrationWizard::addSamples(const acquisition::SampleBatch& batch) {
    if (batch.empty()) {
        return;
    }
    for (const auto& s : batch) {
        m_latestS = std::max(m_latestS, s.sample.timeS);
    }
    if (m_state != StepState::Running) {
        return;
    }
    if (m_collectingSinceStatic) {
        m_sinceStatic.insert(m_sinceStatic.end(), batch.begin(), batch.end());
    }
    if (m_gettingReady) {
        if (!m_countdownStartS) {
            m_countdownStartS = batch.front().sample.timeS;
        }
        if (m_latestS >= *m_countdownStartS + kGetReadyS) {
            beginRecording();
        }
        return;
    }
    if (m_awaitingActivity && !m_activityStartS) {
        return; // the simulated patient has not started the step yet
    }
    if (!m_stepStartS) {
        // The step's clock starts with the first samples after the countdown (with the simulated
        // suit, when its patient starts the step).
        m_stepStartS = m_activityStartS ? *m_activityStartS : batch.front().sample.timeS;
    }
    const Step& step = m_steps[static_cast<std::size_t>(m_current)];
    const double fromS = *m_stepStartS + kLeadInS;
    for (const auto& s : batch) {
        if (s.sample.timeS < fromS) {
            continue;
        }
        if (step.kind == StepKind::Magnetometer) {
            for (auto& node : m_mag) {
                if (node.nodeId == s.nodeId) {
                    node.collector.add(s.sample.magMicroT);
                }
            }
        } else if (s.sample.timeS <= stepEndS()) {
            m_samples.push_back(s);
        }
    }
    if (step.kind != StepKind::Magnetometer && m_latestS >= stepEndS()) {
        finishStep();
    }
}

void CalibrationWizard::tick() {
    m_picture->update();
    if (m_state != StepState::Running) {
        return;
    }
    if (m_gettingReady) {
        const double leftS =
            m_countdownStartS ? *m_countdownStartS + kGetReadyS - m_latestS : kGetReadyS;
        m_countdownLabel->setText(
            tr("Get ready... %1").arg(static_cast<int>(std::ceil(std::max(0.0, leftS)))));
        return;
    }
    if (!m_stepStartS) {
        return;
    }
    const Step& step = m_steps[static_cast<std::size_t>(m_current)];
    if (step.kind == StepKind::Magnetometer) {
        double progress = 1.0;
        double coverage = 1.0;
        for (const auto& node : m_mag) {
            progress = std::min(progress, node.collector.progress());
            coverage = std::min(coverage, node.collector.coverageFraction());
        }
        if (m_mag.empty()) {
            progress = coverage = 0.0;
        }
        m_lastProgress = progress;
        // The bar shows what the label says: the directions covered by the least covered sensor.
        const int coveragePercent = static_cast<int>(std::lround(100.0 * coverage));
        m_progressBar->setValue(coveragePercent);
        m_coverageLabel->setText(
            tr("Directions covered: %1 % (the least covered sensor; %2 % needed)")
                .arg(coveragePercent)
                .arg(static_cast<int>(
                    std::lround(100.0 * (m_mag.empty() ? motion::MagFitParams{}
                                                       : m_mag.front().collector.params())
                                            .minCoverageFraction))));
        m_countdownLabel->setText(tr("Keep turning the sensors..."));
        // The bar's coverage is measured about a sphere fitted on the fly; the fit's own check
        // measures it about the fitted ellipsoid, and the two can differ by a percent or so. So
        // enough coverage only ends the step early when every fit would pass; otherwise the
        // patient keeps turning until they do or the time is up.
        if (m_latestS >= stepEndS() || (progress >= 1.0 && allMagFitsPass())) {
            finishStep();
        }
        return;
    }
    const double remainingS = stepEndS() - m_latestS;
    if (m_latestS < *m_stepStartS + kLeadInS) {
        m_countdownLabel->setText(tr("Go!"));
    } else {
        m_countdownLabel->setText(
            tr("Recording: %1 s left").arg(static_cast<int>(std::ceil(std::max(0.0, remainingS)))));
    }
}

bool CalibrationWizard::allMagFitsPass() const {
    return std::all_of(m_mag.begin(), m_mag.end(),
                       [](const MagNode& node) { return node.collector.fit().has_value(); });
}

bool CalibrationWizard::finishMagnetometer(QString& message) {
    session::SessionController& controller = m_context.controller();
    std::vector<std::pair<motion::NodeId, motion::MagCalibration>> fits;
    for (const auto& node : m_mag) {
        auto fit = node.collector.fit();
        if (!fit) {
            message = tr("Node %1: %2").arg(node.nodeId).arg(session::userMessage(fit.error()));
            return false;
        }
        fits.emplace_back(node.nodeId, *fit);
    }
    const auto current = controller.currentCalibrations();
    for (const auto& [nodeId, mag] : fits) {
        const QString key = session::SessionController::nodeKeyOf(controller.source(), nodeId);
        motion::SensorCalibration calibration;
        for (const auto& c : current) {
            if (QString::fromStdString(c.nodeKey) == key) {
                calibration = c;
            }
        }
        calibration.nodeKey = key.toStdString();
        calibration.mag = mag;
        calibration.calibratedAtUnixMs = QDateTime::currentMSecsSinceEpoch();
        if (const auto stored = m_context.calibrations().add(calibration); !stored) {
            m_context.showError(tr("The magnetometer calibration of node %1 is in use but could "
                                   "not be stored: %2")
                                    .arg(nodeId)
                                    .arg(session::userMessage(stored.error())));
        }
        // Stored first, so that "Last calibrated" (reloaded on the controller's signal) sees it.
        controller.setMagCalibration(nodeId, mag);
    }
    message = tr("%n sensor(s) calibrated.", nullptr, static_cast<int>(fits.size()));
    return true;
}

QString CalibrationWizard::segmentName(motion::Segment segment) const {
    // Inside a sentence English writes "the right thigh"; German keeps its nouns capitalised and
    // Chinese has no case, so the translation says which (the trick Qt uses for its layout
    // direction).
    QString name = BodyFigure::segmentTitle(segment);
    if (tr("lower", "How a body segment's name is written inside a sentence: 'lower' (first "
                    "letter lowercased, as in English) or 'keep' (as the body figure writes it)") ==
            QStringLiteral("lower") &&
        !name.isEmpty()) {
        name[0] = name[0].toLower();
    }
    return name;
}

QString CalibrationWizard::functionalResult(motion::Segment segment,
                                            const session::PostureStepQuality& q) const {
    const int degrees = static_cast<int>(std::lround(motion::radToDeg(q.figureRad)));
    const int share = static_cast<int>(std::lround(100.0 * q.axisShare));
    // 95 % of the rate energy about one axis is as clean as a person's movement gets.
    return q.axisShare >= 0.95
               ? tr("Good: the %1 turned %2 degrees about one axis.")
                     .arg(segmentName(segment))
                     .arg(degrees)
               : tr("Good: the %1 turned %2 degrees, mostly about one axis (%3 % of the "
                    "movement).")
                     .arg(segmentName(segment))
                     .arg(degrees)
                     .arg(share);
}

void CalibrationWizard::finishStep() {
    const Step& step = m_steps[static_cast<std::size_t>(m_current)];
    switch (step.kind) {
    case StepKind::Magnetometer: {
        QString message;
        if (finishMagnetometer(message)) {
            m_magSkipped = false;
            passStep(message);
        } else {
            failStep(message);
        }
        return;
    }
    case StepKind::StaticPose: {
        const auto quality = m_calibration.addStaticPose(m_samples);
        if (quality.passed) {
            // The subject still stands in the neutral pose: six-axis filters align to it.
            m_context.controller().captureNeutralPose();
            passStep(tr("Good: the patient stood still (the most any sensor turned was %1 "
                        "degrees a second).")
                         .arg(QLocale().toString(motion::radToDeg(quality.figureRad), 'f', 1)));
        } else {
            failStep(QString::fromStdString(quality.message));
        }
        return;
    }
    case StepKind::Walk: {
        m_collectingSinceStatic = false;
        const double endS = stepEndS();
        std::erase_if(m_sinceStatic,
                      [endS](const motion::NodeSample& s) { return s.sample.timeS > endS; });
        const auto quality = m_calibration.addWalk(m_sinceStatic, *m_stepStartS + kLeadInS);
        m_sinceStatic.clear();
        if (quality.passed) {
            passStep(tr("Good: the patient walked %1 m, %2 % of it straight ahead.")
                         .arg(QLocale().toString(quality.distanceM, 'f', 1))
                         .arg(static_cast<int>(std::lround(100.0 * quality.straightness))));
        } else {
            failStep(walkRefusalText(quality));
        }
        return;
    }
    case StepKind::Functional: {
        const auto quality = m_calibration.addFunctionalMovement(step.segment, m_samples);
        if (quality.passed) {
            passStep(functionalResult(step.segment, quality));
        } else {
            failStep(QString::fromStdString(quality.message));
        }
        return;
    }
    }
}

void CalibrationWizard::passStep(const QString& result) {
    const int finished = m_current;
    m_results[static_cast<std::size_t>(finished)] = result;
    m_qualityLabel->setText(result);
    m_qualityLabel->setStyleSheet(QStringLiteral("color: #1b6e3a;"));
    if (m_current + 1 >= static_cast<int>(m_steps.size())) {
        Q_EMIT stepFinished(finished, true);
        finishCalibration();
        showStep();
        return;
    }
    ++m_current;
    if (m_state == StepState::Running) {
        beginStep(); // the next step's countdown: the sequence goes on
    } else {
        m_state = StepState::Ready;
        showStep();
    }
    Q_EMIT stepFinished(finished, true);
}

QString CalibrationWizard::walkRefusalText(const session::PostureStepQuality& quality) const {
    // The core's words speak of a recorded file's "walk phase"; here the patient is told what to
    // do, in the window's language.
    if (!quality.walkRefusal) {
        return QString::fromStdString(quality.message);
    }
    const motion::WalkHeadingParams& walk = m_calibration.params().walk;
    const QString again =
        tr("Repeat the neutral pose, then, when told to go, walk four steps or more straight "
           "ahead at an easy pace and stand still again.");
    switch (*quality.walkRefusal) {
    case motion::WalkRefusal::TooFewSamples:
    case motion::WalkRefusal::TooShort:
        return tr("The walk was too short to measure.") + u' ' + again;
    case motion::WalkRefusal::TooLittleDistance:
        return tr("The patient moved only %1 m forward; at least %2 m are needed.")
                   .arg(QLocale().toString(quality.distanceM, 'f', 1),
                        QLocale().toString(walk.minDistanceM, 'f', 1)) +
               u' ' + again;
    case motion::WalkRefusal::NotStraight:
        return tr("The walk was not straight: %1 % of it went straight ahead, at least %2 % are "
                  "needed.")
                   .arg(static_cast<int>(std::lround(100.0 * quality.straightness)))
                   .arg(static_cast<int>(std::lround(100.0 * walk.minStraightness))) +
               u' ' + again;
    }
    return QString::fromStdString(quality.message);
}

void CalibrationWizard::failStep(const QString& message) {
    m_state = StepState::Failed;
    m_gettingReady = false;
    m_refusals[static_cast<std::size_t>(m_current)].push_back(message);
    m_qualityLabel->setText(tr("Not accepted: %1").arg(message));
    m_qualityLabel->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_countdownLabel->setText(
        m_steps[static_cast<std::size_t>(m_current)].kind == StepKind::Walk
            ? tr("The steps have stopped. Repeat the neutral pose and the walk to go on.")
            : tr("The steps have stopped. Repeat this step to go on."));
    showStep();
    Q_EMIT stepFinished(m_current, false);
}

void CalibrationWizard::finishCalibration() {
    auto result = m_calibration.compute();
    if (!result) {
        m_state = StepState::Failed;
        m_qualityLabel->setText(
            tr("The calibration failed: %1").arg(session::userMessage(result.error())));
        return;
    }
    m_result = *result;
    m_applied = session::LivePostureCalibration::mountingsOf(*result);
    m_context.controller().setNodeMountings(m_applied);
    m_state = StepState::Finished;
    m_context.simulatedPatient().setActivity(session::SimulatedActivity::exercising());
    fillSummary(*result);
    m_context.showStatus(
        tr("Calibration applied to %n node(s).", nullptr, static_cast<int>(m_applied.size())));
    m_countdownLabel->clear();
    m_qualityLabel->clear();
    Q_EMIT calibrationApplied();
}

void CalibrationWizard::fillSummary(const motion::PostureCalibration& calibration) {
    m_summaryTable->setRowCount(0);
    const auto addRow = [this](const QStringList& cells) {
        const int row = m_summaryTable->rowCount();
        m_summaryTable->insertRow(row);
        for (int column = 0; column < cells.size(); ++column) {
            m_summaryTable->setItem(row, column, new QTableWidgetItem(cells[column]));
        }
    };
    const auto refusedText = [this](const QStringList& refused) {
        return refused.isEmpty() ? tr("none") : refused.join(QLatin1Char('\n'));
    };
    for (const motion::NodeMounting& m : calibration.nodes) {
        QString method;
        QString quality;
        QStringList refused;
        switch (m.method) {
        case motion::MountingMethod::Identity:
            method = tr("As strapped (no calibration)");
            break;
        case motion::MountingMethod::NPose:
            method = tr("Neutral pose");
            quality =
                tr("Direction from the body's heading; %1 degrees from the neutral pose.")
                    .arg(QLocale().toString(motion::radToDeg(m.neutralPoseDeviationRad), 'f', 1));
            break;
        case motion::MountingMethod::Functional:
            method = tr("Neutral pose and movement");
            // In the words of the step's own result (functionalResult).
            quality = m.functionalAxisShare >= 0.95
                          ? tr("Turned %1 degrees about one axis.")
                                .arg(std::lround(motion::radToDeg(m.functionalRangeRad)))
                          : tr("Turned %1 degrees, mostly about one axis (%2 % of the movement).")
                                .arg(std::lround(motion::radToDeg(m.functionalRangeRad)))
                                .arg(std::lround(100.0 * m.functionalAxisShare));
            break;
        case motion::MountingMethod::Walk:
            method = tr("Neutral pose and walk");
            quality = tr("Walked %1 m, %2 % of it straight ahead.")
                          .arg(QLocale().toString(m.functionalRangeRad, 'f', 1))
                          .arg(static_cast<int>(std::lround(100.0 * m.functionalAxisShare)));
            break;
        case motion::MountingMethod::HingeAxis:
            method = tr("Neutral pose and knee axis from walking");
            quality =
                tr("The knee bent %1 degrees; the axis fits within %2 %.")
                    .arg(static_cast<int>(std::lround(motion::radToDeg(m.functionalRangeRad))))
                    .arg(static_cast<int>(std::lround(100.0 * m.hingeRelativeResidual)));
            break;
        }
        // The failed attempts of this segment's own movement (the steps for every sensor, and
        // the walk, have rows of their own below).
        for (std::size_t i = 0; i < m_steps.size(); ++i) {
            if (m_steps[i].kind == StepKind::Functional && m_steps[i].segment == m.segment) {
                refused.append(m_refusals[i]);
            }
        }
        const QString name =
            QStringLiteral("%1 (%2)").arg(BodyFigure::segmentTitle(m.segment)).arg(m.node);
        addRow({name, method, quality, refusedText(refused)});
    }
    // The magnetometers, for every sensor at once.
    addRow({tr("Magnetometers"),
            m_magSkipped ? tr("Skipped: the stored calibrations stay in use")
                         : tr("Fitted to the sensors' turns"),
            m_magSkipped ? QString() : m_results.front(), refusedText(m_refusals.front())});
    // The neutral pose and the walk, when an attempt was refused.
    for (std::size_t i = 0; i < m_steps.size(); ++i) {
        const StepKind kind = m_steps[i].kind;
        if ((kind != StepKind::StaticPose && kind != StepKind::Walk) || m_refusals[i].isEmpty()) {
            continue;
        }
        addRow({kind == StepKind::Walk ? tr("Walk (pelvis and knees)")
                                       : tr("Neutral pose (every sensor)"),
                QString(), m_results[i], refusedText(m_refusals[i])});
    }
    // Remarks of the calibration as a whole (e.g. a node whose pose deviates from the neutral one).
    for (const std::string& note : calibration.notes) {
        addRow({tr("Note"), QString(), QString(), QString::fromStdString(note)});
    }
    m_summaryTable->resizeRowsToContents();
}

} // namespace rehab::ui
