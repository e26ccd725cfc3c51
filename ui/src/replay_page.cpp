// The replay page.
#include "rehab/ui/replay_page.h"

#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/units.h"
#include "rehab/session/user_message.h"
#include "rehab/ui/angle_chart.h"
#include "rehab/ui/skeleton_view.h"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QShowEvent>
#include <QSlider>
#include <QSplitter>
#include <QThread>
#include <QVBoxLayout>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace rehab::ui {

namespace {

constexpr int kPlayIntervalMs = 33;   // about 30 frames per second, like the live view
constexpr int kSliderStepsPerS = 100; // the slider counts hundredths of a second
constexpr double kChartWindowS = 10.0;
constexpr double kMinSpeed = 0.25;
constexpr double kMaxSpeed = 4.0;
constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0};
// Channels ticked when a session opens: the ones that moved most.
constexpr std::size_t kDefaultChannelCount = 3;

QString clockText(double seconds) {
    const double s = std::max(0.0, seconds);
    const int minutes = static_cast<int>(s / 60.0);
    return QStringLiteral("%1:%2")
        .arg(minutes, 2, 10, QLatin1Char('0'))
        .arg(QLocale().toString(s - 60.0 * minutes, 'f', 1), 4, QLatin1Char('0'));
}

/// The channels with the widest range over the timeline, most first.
std::vector<motion::AngleChannel> widestChannels(const session::SessionTimeline& timeline,
                                                 std::size_t count) {
    std::array<double, motion::kAngleChannelCount> minRad{};
    std::array<double, motion::kAngleChannelCount> maxRad{};
    minRad.fill(INFINITY);
    maxRad.fill(-INFINITY);
    for (const auto& frame : timeline.frames) {
        for (std::size_t c = 0; c < motion::kAngleChannelCount; ++c) {
            const double v = frame.anglesRad[c];
            if (std::isfinite(v)) {
                minRad[c] = std::min(minRad[c], v);
                maxRad[c] = std::max(maxRad[c], v);
            }
        }
    }
    std::vector<std::pair<double, motion::AngleChannel>> ranges;
    for (std::size_t c = 0; c < motion::kAngleChannelCount; ++c) {
        // The plane of elevation is a direction, not a motion: it swings through its whole circle
        // whenever the arm passes near the vertical, so it would always look the widest. The
        // clinician can still pick it.
        if (motion::angleChannelInfo(static_cast<motion::AngleChannel>(c)).kind ==
            motion::AngleKind::PlaneOfElevation) {
            continue;
        }
        if (maxRad[c] >= minRad[c]) {
            ranges.emplace_back(maxRad[c] - minRad[c], static_cast<motion::AngleChannel>(c));
        }
    }
    std::stable_sort(ranges.begin(), ranges.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<motion::AngleChannel> out;
    for (std::size_t i = 0; i < ranges.size() && i < count; ++i) {
        out.push_back(ranges[i].second);
    }
    return out;
}

} // namespace

ReplayPage::ReplayPage(WorkstationContext& context, QWidget* parent)
    : QWidget(parent)
    , m_context(context)
    , m_cancelLoad(std::make_shared<std::atomic<bool>>(false))
    , m_loadProgressPercent(std::make_shared<std::atomic<int>>(0)) {
    setObjectName(QStringLiteral("replayPage"));

    m_sessionCombo = new QComboBox(this);
    m_sessionCombo->setObjectName(QStringLiteral("replaySessionCombo"));
    m_sessionCombo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_sessionCombo->setMinimumContentsLength(28);
    m_openButton = new QPushButton(this);
    m_openButton->setObjectName(QStringLiteral("replayOpenButton"));
    connect(m_openButton, &QPushButton::clicked, this, [this] {
        if (m_sessionCombo->currentIndex() >= 0) {
            m_chosenSessionId = m_sessionCombo->currentData().toLongLong();
            openSession(*m_chosenSessionId);
        }
    });
    m_titleLabel = new QLabel(this);
    m_titleLabel->setObjectName(QStringLiteral("replayTitle"));
    m_simulatedBadge = new QLabel(this);
    m_simulatedBadge->setObjectName(QStringLiteral("replaySimulatedBadge"));
    m_simulatedBadge->setStyleSheet(QStringLiteral(
        "QLabel { background: #ffd84d; color: #222; font-weight: bold; padding: 2px 8px; }"));
    m_simulatedBadge->hide();
    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("replayProgress"));
    m_progress->setRange(0, 100);
    m_progress->setMaximumWidth(200);
    m_progress->hide();

    auto* top = new QHBoxLayout;
    top->addWidget(m_sessionCombo);
    top->addWidget(m_openButton);
    top->addWidget(m_progress);
    top->addSpacing(12);
    top->addWidget(m_titleLabel, 1);
    top->addWidget(m_simulatedBadge);

    m_skeletonView = new SkeletonView(this);
    m_skeletonView->setObjectName(QStringLiteral("replaySkeletonView"));
    m_skeletonView->setMinimumSize(320, 240);
    m_angleChart = new AngleChart(this);
    m_angleChart->setObjectName(QStringLiteral("replayAngleChart"));
    m_channelPicker = new AngleChannelPicker(this);
    m_channelPicker->setObjectName(QStringLiteral("replayChannelPicker"));
    m_channelPicker->setCheckedChannels({motion::AngleChannel::ElbowRFlexion});
    connect(m_channelPicker, &AngleChannelPicker::selectionChanged, this, [this] {
        const auto channels = m_channelPicker->checkedChannels();
        if (!channels.empty()) {
            m_angleChart->setChannels(channels);
            updateChartWindow();
        }
    });
    m_markerList = new QListWidget(this);
    m_markerList->setObjectName(QStringLiteral("replayMarkerList"));
    connect(m_markerList, &QListWidget::itemClicked, this,
            [this](QListWidgetItem* item) { jumpToMarker(m_markerList->row(item)); });
    connect(m_markerList, &QListWidget::itemActivated, this,
            [this](QListWidgetItem* item) { jumpToMarker(m_markerList->row(item)); });
    m_markersTitle = new QLabel(this);
    m_channelsTitle = new QLabel(this);
    m_stepList = new QListWidget(this);
    m_stepList->setObjectName(QStringLiteral("replayStepList"));
    connect(m_stepList, &QListWidget::itemClicked, this,
            [this](QListWidgetItem* item) { jumpToStep(m_stepList->row(item)); });
    connect(m_stepList, &QListWidget::itemActivated, this,
            [this](QListWidgetItem* item) { jumpToStep(m_stepList->row(item)); });
    m_stepsTitle = new QLabel(this);
    m_stepList->hide();
    m_stepsTitle->hide();

    auto* side = new QWidget(this);
    auto* sideLayout = new QVBoxLayout(side);
    sideLayout->setContentsMargins(0, 0, 0, 0);
    sideLayout->addWidget(m_channelsTitle);
    sideLayout->addWidget(m_channelPicker, 2);
    sideLayout->addWidget(m_markersTitle);
    sideLayout->addWidget(m_markerList, 1);
    sideLayout->addWidget(m_stepsTitle);
    sideLayout->addWidget(m_stepList, 1);

    m_angleChart->setMinimumHeight(280);
    auto* right = new QSplitter(Qt::Vertical, this);
    right->addWidget(m_angleChart);
    right->addWidget(side);
    right->setStretchFactor(0, 3);
    right->setStretchFactor(1, 2);
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(m_skeletonView);
    splitter->addWidget(right);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);

    m_playButton = new QPushButton(this);
    m_playButton->setObjectName(QStringLiteral("replayPlayButton"));
    m_playButton->setCheckable(true);
    m_playButton->setShortcut(QKeySequence(Qt::Key_Space));
    connect(m_playButton, &QPushButton::clicked, this,
            [this](bool checked) { checked ? play() : pause(); });
    m_speedLabel = new QLabel(this);
    m_speedCombo = new QComboBox(this);
    m_speedCombo->setObjectName(QStringLiteral("replaySpeedCombo"));
    for (const double factor : kSpeeds) {
        m_speedCombo->addItem(QString(), factor);
    }
    m_speedCombo->setCurrentIndex(2);
    connect(m_speedCombo, &QComboBox::currentIndexChanged, this,
            [this] { setSpeed(m_speedCombo->currentData().toDouble()); });
    m_slider = new QSlider(Qt::Horizontal, this);
    m_slider->setObjectName(QStringLiteral("replaySlider"));
    m_slider->setRange(0, 0);
    m_slider->setSingleStep(kSliderStepsPerS / 10);
    m_slider->setPageStep(kSliderStepsPerS);
    connect(m_slider, &QSlider::valueChanged, this,
            [this](int value) { setPositionS(static_cast<double>(value) / kSliderStepsPerS); });
    m_timeLabel = new QLabel(this);
    m_timeLabel->setObjectName(QStringLiteral("replayTimeLabel"));
    m_timeLabel->setMinimumWidth(130);
    m_stepLabel = new QLabel(this);
    m_stepLabel->setObjectName(QStringLiteral("replayStepLabel"));
    m_stepLabel->setStyleSheet(QStringLiteral("QLabel { font-weight: bold; }"));
    m_stepLabel->hide();

    auto* transport = new QHBoxLayout;
    transport->addWidget(m_playButton);
    transport->addWidget(m_speedLabel);
    transport->addWidget(m_speedCombo);
    transport->addWidget(m_slider, 1);
    transport->addWidget(m_timeLabel);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(splitter, 1);
    layout->addWidget(m_stepLabel);
    layout->addLayout(transport);

    m_playTimer.setInterval(kPlayIntervalMs);
    connect(&m_playTimer, &QTimer::timeout, this, &ReplayPage::advance);
    m_progressTimer.setInterval(100);
    connect(&m_progressTimer, &QTimer::timeout, this,
            [this] { m_progress->setValue(m_loadProgressPercent->load()); });

    connect(&m_context, &WorkstationContext::replayRequested, this, [this](qint64 id) {
        m_chosenSessionId = id;
        m_context.requestPage(WorkstationPage::Replay);
        openSession(id);
    });
    connect(&m_context, &WorkstationContext::currentPatientChanged, this, [this] {
        m_chosenSessionId.reset();
        reloadSessionList();
    });
    connect(&m_context, &WorkstationContext::sessionsChanged, this, &ReplayPage::reloadSessionList);
    // The replayed curves shade the patient's own targets as the live ones do.
    connect(&m_context, &WorkstationContext::targetRangesChanged, this,
            [this] { m_angleChart->setTargetRanges(m_context.targetRanges()); });

    retranslate();
    reloadSessionList();
    updateTimeLabel();
}

ReplayPage::~ReplayPage() {
    abandonLoad();
}

void ReplayPage::retranslate() {
    m_openButton->setText(tr("Open"));
    m_openButton->setToolTip(tr("Play the chosen session back through the pipeline"));
    m_sessionCombo->setToolTip(tr("The sessions of the current patient, newest first"));
    m_simulatedBadge->setText(tr("SIMULATED DATA"));
    m_simulatedBadge->setToolTip(
        tr("This session was recorded from the simulated sensor suit, not from a patient"));
    m_channelsTitle->setText(tr("Angles shown"));
    m_markersTitle->setText(tr("Markers (click to jump)"));
    m_markerList->setToolTip(tr("Markers set while recording; click one to go to its time"));
    m_stepsTitle->setText(tr("Protocol steps (click to jump)"));
    m_stepList->setToolTip(
        tr("The recording protocol's steps and when each was performed; click one to go to its "
           "start"));
    m_playButton->setText(isPlaying() ? tr("Pause") : tr("Play"));
    m_playButton->setToolTip(tr("Play or pause the replay (Space)"));
    m_speedLabel->setText(tr("Speed"));
    m_speedCombo->setToolTip(tr("Replay speed relative to the recorded pace"));
    for (int i = 0; i < m_speedCombo->count(); ++i) {
        m_speedCombo->setItemText(i, tr("%1x").arg(m_speedCombo->itemData(i).toDouble()));
    }
    m_slider->setToolTip(tr("Drag to move through the session"));
    if (!m_timeline) {
        m_titleLabel->setText(tr("Choose a session of the current patient and press Open."));
    }
    fillMarkers();
    fillSteps();
    updateTimeLabel();
}

void ReplayPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void ReplayPage::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    // The session list is read off the GUI thread: shown before it arrives, the page opens the
    // session when it does.
    m_openWhenListArrives = m_sessionListPending;
    openCurrentSessionIfShown();
}

void ReplayPage::openCurrentSessionIfShown() {
    // Coming to the page shows the newest session, unless one was chosen (Open, or Replay on the
    // Patients page): also after a new recording, while an older one is still loaded.
    if (!isVisible() || isLoading() || m_sessionCombo->currentIndex() < 0) {
        return;
    }
    const std::int64_t wanted = m_sessionCombo->currentData().toLongLong();
    if (!m_timeline || m_loadedSessionId != wanted) {
        openSession(wanted);
    }
}

void ReplayPage::reloadSessionList() {
    m_sessionCombo->clear();
    m_openButton->setEnabled(false);
    // Read off the GUI thread; only the newest request's answer is shown.
    const std::uint64_t request = ++m_sessionListRequest;
    const auto patientId = m_context.currentPatientId();
    if (!patientId) {
        m_sessionListPending = false;
        Q_EMIT sessionListShown();
        return;
    }
    m_sessionListPending = true;
    m_context.patients().sessionsOf(
        *patientId, this, [this, request](const session::PatientService::SessionsResult& sessions) {
            if (request == m_sessionListRequest) {
                showSessionList(sessions);
            }
        });
}

void ReplayPage::showSessionList(const session::PatientService::SessionsResult& sessions) {
    m_sessionListPending = false;
    m_sessionCombo->clear();
    if (!sessions) {
        m_context.showError(session::userMessage(sessions.error()));
        m_openButton->setEnabled(false);
        Q_EMIT sessionListShown();
        return;
    }
    for (const auto& s : *sessions) {
        m_sessionCombo->addItem(
            tr("%1, %2 s%3")
                .arg(s.startedAtUtc.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")))
                .arg(QLocale().toString(s.durationS, 'f', 0))
                .arg(s.simulated ? tr(" (simulated)") : QString()),
            QVariant::fromValue<qlonglong>(s.id));
    }
    // The list is newest first: keep a session the user chose, else stay on the newest.
    const int again =
        m_chosenSessionId
            ? m_sessionCombo->findData(QVariant::fromValue<qlonglong>(*m_chosenSessionId))
            : -1;
    m_sessionCombo->setCurrentIndex(again >= 0 ? again : (m_sessionCombo->count() > 0 ? 0 : -1));
    m_openButton->setEnabled(m_sessionCombo->count() > 0);
    if (std::exchange(m_openWhenListArrives, false)) {
        openCurrentSessionIfShown();
    }
    Q_EMIT sessionListShown();
}

void ReplayPage::abandonLoad() {
    if (m_loadThread == nullptr) {
        return;
    }
    m_cancelLoad->store(true);
    m_loadThread->wait();
    delete m_loadThread;
    m_loadThread = nullptr;
    m_progressTimer.stop();
    m_progress->hide();
}

void ReplayPage::openSession(std::int64_t sessionId) {
    pause();
    abandonLoad();
    if (const int row = m_sessionCombo->findData(QVariant::fromValue<qlonglong>(sessionId));
        row >= 0) {
        const QSignalBlocker block(m_sessionCombo);
        m_sessionCombo->setCurrentIndex(row);
    }
    m_cancelLoad = std::make_shared<std::atomic<bool>>(false);
    m_loadProgressPercent->store(0);
    auto cancel = m_cancelLoad;
    auto progress = m_loadProgressPercent;
    session::PlaybackOptions options;
    options.progress = [cancel, progress](double share) {
        progress->store(static_cast<int>(std::lround(100.0 * share)));
        return !cancel->load();
    };
    // Read and computed on the worker, the reading on a connection of its own (a connection
    // belongs to the thread that opened it): a long session takes seconds.
    const session::JobConnection connection = m_context.patients().jobConnection();
    const std::uint64_t generation = ++m_loadGeneration;
    QPointer<ReplayPage> self(this);
    m_loadThread =
        QThread::create([self, generation, sessionId, cancel, connection, options]() mutable {
            const auto input = session::readStoredSession(connection, sessionId, options);
            auto result = input ? session::playStoredSession(*input)
                                : Result<session::SessionTimeline>(tl::unexpected(input.error()));
            if (cancel->load()) {
                return;
            }
            std::shared_ptr<session::SessionTimeline> timeline;
            QString error;
            if (result) {
                timeline = std::make_shared<session::SessionTimeline>(std::move(*result));
            } else {
                error = session::userMessage(result.error());
            }
            // Back on the page's thread; the page waits for this thread before it goes away, so
            // `self` is alive while the call is queued, and QPointer covers the rest.
            QMetaObject::invokeMethod(
                self.data(),
                [self, generation, sessionId, timeline, error] {
                    if (self && self->m_loadGeneration == generation) {
                        self->onLoaded(sessionId, timeline, error);
                    }
                },
                Qt::QueuedConnection);
        });
    m_progress->setValue(0);
    m_progress->show();
    m_progressTimer.start();
    m_titleLabel->setText(tr("Computing session %1 ...").arg(sessionId));
    m_loadThread->start();
}

void ReplayPage::onLoaded(std::int64_t sessionId,
                          std::shared_ptr<session::SessionTimeline> timeline, QString error) {
    if (m_loadThread != nullptr) {
        m_loadThread->wait();
        delete m_loadThread;
        m_loadThread = nullptr;
    }
    m_progressTimer.stop();
    m_progress->hide();
    if (!timeline) {
        m_titleLabel->setText(tr("Session %1 could not be replayed.").arg(sessionId));
        m_context.showError(error);
        Q_EMIT loadFailed(error);
        return;
    }
    m_timeline = std::move(timeline);
    m_titleLabel->setText(tr("Session %1: %2 s, %3 nodes, subject %4 m")
                              .arg(sessionId)
                              .arg(QLocale().toString(m_timeline->durationS(), 'f', 1))
                              .arg(m_timeline->nodes.size())
                              .arg(QLocale().toString(m_timeline->subjectHeightM, 'f', 2)));
    m_simulatedBadge->setVisible(m_timeline->simulated);
    const auto widest = widestChannels(*m_timeline, kDefaultChannelCount);
    if (!widest.empty()) {
        m_channelPicker->setCheckedChannels(widest);
    }
    fillMarkers();
    fillSteps();
    {
        const QSignalBlocker block(m_slider);
        m_slider->setRange(0, static_cast<int>(std::lround(durationS() * kSliderStepsPerS)));
        m_slider->setValue(0);
    }
    m_positionS = -1.0; // force the first update
    setPositionS(0.0);
    m_loadedSessionId = sessionId;
    Q_EMIT sessionLoaded(sessionId);
}

double ReplayPage::durationS() const {
    return m_timeline ? m_timeline->durationS() : 0.0;
}

QString ReplayPage::markerText(const storage::Marker& marker) const {
    QString label = marker.label;
    if (label == QLatin1String(session::SessionController::kPauseMarkerLabel)) {
        label = tr("Recording paused");
    } else if (label == QLatin1String(session::SessionController::kResumeMarkerLabel)) {
        label = tr("Recording resumed");
    }
    const double at = m_timeline ? marker.timeS - m_timeline->startS() : marker.timeS;
    return tr("%1  %2").arg(clockText(at), label);
}

void ReplayPage::fillMarkers() {
    m_markerList->clear();
    if (!m_timeline) {
        return;
    }
    for (const auto& marker : m_timeline->markers) {
        m_markerList->addItem(markerText(marker));
    }
}

QString ReplayPage::movementName(std::size_t index) const {
    const QString& movement = m_timeline->protocol[index].movement;
    const QByteArray key = movement.toUtf8();
    const auto channel =
        motion::angleChannelFromName(std::string_view(key.constData(), key.size()));
    return channel ? angleChannelLabel(*channel) : movement;
}

QString ReplayPage::stepName(std::size_t index) const {
    return tr("Step %1: %2").arg(index + 1).arg(movementName(index));
}

void ReplayPage::fillSteps() {
    m_stepList->clear();
    std::vector<ChartSpan> spans;
    const bool any = m_timeline && !m_timeline->protocol.empty();
    m_stepList->setVisible(any);
    m_stepsTitle->setVisible(any);
    if (any) {
        const double t0 = m_timeline->startS();
        for (std::size_t i = 0; i < m_timeline->protocol.size(); ++i) {
            const storage::ProtocolStep& step = m_timeline->protocol[i];
            if (!step.startS) {
                m_stepList->addItem(tr("%1: not performed").arg(stepName(i)));
                continue;
            }
            // A step still in progress when the recording ended runs to its end.
            const double fromS = *step.startS - t0;
            const double toS = step.endS ? *step.endS - t0 : durationS();
            m_stepList->addItem(
                tr("%1  %2 to %3").arg(stepName(i), clockText(fromS), clockText(toS)));
            spans.push_back({fromS, toS, stepName(i)});
        }
    }
    m_angleChart->setSpans(std::move(spans));
    updateStepLabel();
}

void ReplayPage::jumpToStep(int row) {
    if (!m_timeline || row < 0 || row >= static_cast<int>(m_timeline->protocol.size())) {
        return;
    }
    const storage::ProtocolStep& step = m_timeline->protocol[static_cast<std::size_t>(row)];
    if (step.startS) {
        setPositionS(*step.startS - m_timeline->startS());
    }
}

void ReplayPage::updateStepLabel() {
    if (!m_timeline || m_timeline->protocol.empty()) {
        m_stepLabel->hide();
        return;
    }
    const double atS = m_timeline->startS() + m_positionS;
    const auto& steps = m_timeline->protocol;
    const auto count = static_cast<int>(steps.size());
    QString text = tr("Between protocol steps");
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const double endS = steps[i].endS.value_or(m_timeline->endS());
        // A step's end is the next one's start: the later step takes that instant.
        if (steps[i].startS && atS >= *steps[i].startS && atS < endS) {
            text = tr("Step %1 of %2: %3").arg(i + 1).arg(count).arg(movementName(i));
        }
    }
    m_stepLabel->setText(text);
    m_stepLabel->show();
}

void ReplayPage::jumpToMarker(int row) {
    if (!m_timeline || row < 0 || row >= static_cast<int>(m_timeline->markers.size())) {
        return;
    }
    setPositionS(m_timeline->markers[static_cast<std::size_t>(row)].timeS - m_timeline->startS());
}

void ReplayPage::setPositionS(double positionS) {
    if (!m_timeline || m_timeline->empty()) {
        return;
    }
    const double clamped = std::clamp(positionS, 0.0, durationS());
    if (clamped == m_positionS) {
        return;
    }
    m_positionS = clamped;
    {
        const QSignalBlocker block(m_slider);
        m_slider->setValue(static_cast<int>(std::lround(m_positionS * kSliderStepsPerS)));
    }
    showFrame();
    updateChartWindow();
    updateTimeLabel();
    Q_EMIT positionChanged(m_positionS);
}

void ReplayPage::showFrame() {
    const session::BodyFrame* frame = m_timeline->frameAt(m_timeline->startS() + m_positionS);
    if (frame == nullptr) {
        return;
    }
    m_skeletonView->setSkeleton(frame->points);
    m_displayedFrameTimeS = frame->timeS;
}

void ReplayPage::updateChartWindow() {
    if (!m_timeline || m_timeline->empty()) {
        return;
    }
    // A window of kChartWindowS around the cursor, the cursor in its middle where possible.
    const double duration = durationS();
    double fromS = std::max(0.0, m_positionS - 0.5 * kChartWindowS);
    double toS = fromS + kChartWindowS;
    if (toS > duration) {
        toS = std::max(duration, kChartWindowS);
        fromS = std::max(0.0, toS - kChartWindowS);
    }
    const double t0 = m_timeline->startS();
    const std::size_t first = m_timeline->frameIndexAt(t0 + fromS).value_or(0);
    const std::size_t last = m_timeline->frameIndexAt(t0 + toS).value_or(0);
    std::vector<session::AngleFrame> samples;
    samples.reserve(last - first + 1);
    for (std::size_t i = first; i <= last && i < m_timeline->frames.size(); ++i) {
        const auto& frame = m_timeline->frames[i];
        samples.push_back({frame.timeS - t0, frame.anglesRad});
    }
    m_angleChart->showSamples(samples, fromS, toS);
    // The cursor sits at the time of the frame the skeleton shows, so the two always agree.
    m_angleChart->setCursorTimeS(m_displayedFrameTimeS ? *m_displayedFrameTimeS - t0 : m_positionS);
}

void ReplayPage::updateTimeLabel() {
    m_timeLabel->setText(tr("%1 / %2").arg(clockText(m_positionS), clockText(durationS())));
    updateStepLabel();
}

void ReplayPage::play() {
    if (!m_timeline || m_timeline->empty()) {
        m_playButton->setChecked(false);
        return;
    }
    if (m_positionS >= durationS()) {
        setPositionS(0.0);
    }
    m_playClock.start();
    m_playTimer.start();
    m_playButton->setChecked(true);
    m_playButton->setText(tr("Pause"));
}

void ReplayPage::pause() {
    m_playTimer.stop();
    m_playButton->setChecked(false);
    m_playButton->setText(tr("Play"));
}

void ReplayPage::setSpeed(double factor) {
    m_speed = std::clamp(factor, kMinSpeed, kMaxSpeed);
    // The combo shows the nearest offered speed.
    int best = 0;
    for (int i = 0; i < m_speedCombo->count(); ++i) {
        if (std::abs(m_speedCombo->itemData(i).toDouble() - m_speed) <
            std::abs(m_speedCombo->itemData(best).toDouble() - m_speed)) {
            best = i;
        }
    }
    const QSignalBlocker block(m_speedCombo);
    m_speedCombo->setCurrentIndex(best);
}

void ReplayPage::advance() {
    // Wall time since the last step, times the speed: the replay keeps the recorded pace however
    // long a frame takes to draw.
    const double elapsedS = static_cast<double>(m_playClock.restart()) / 1000.0;
    const double next = m_positionS + elapsedS * m_speed;
    setPositionS(next);
    if (next >= durationS()) {
        pause();
    }
}

} // namespace rehab::ui
