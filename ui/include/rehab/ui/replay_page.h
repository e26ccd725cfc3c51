// The replay page: a recorded session played back. The stored raw samples run in batch through the
// same pipeline as live data (session::playStoredSession, on a worker thread so that acquisition
// and the live view never wait), and the timeline that comes out drives the page's own 3D skeleton
// and the angle curves with a cursor, together: play/pause, speed 0.25x-4x, scrubbing with the
// slider, and the session's markers listed, a click jumping to a marker's time. A session recorded
// with a protocol shows its steps: listed with their times, shaded and named on the curves, and
// the step at the playback position named beside the time.
//
// Times shown are seconds from the first frame of the session; the timeline and the markers keep
// the session clock (BodyFrame::timeS), positionS() converts.
#pragma once

#include "rehab/session/session_playback.h"
#include "rehab/ui/workstation_context.h"

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

QT_BEGIN_NAMESPACE
class QComboBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSlider;
class QThread;
QT_END_NAMESPACE

namespace rehab::ui {

class AngleChannelPicker;
class AngleChart;
class SkeletonView;

class ReplayPage : public QWidget {
    Q_OBJECT
public:
    explicit ReplayPage(WorkstationContext& context, QWidget* parent = nullptr);
    ~ReplayPage() override;

    /// Starts loading a stored session (the context's replayRequested() does the same); the page
    /// shows progress and then sessionLoaded() or loadFailed() follows. A load in progress is
    /// abandoned for the new one.
    void openSession(std::int64_t sessionId);
    bool isLoading() const { return m_loadThread != nullptr; }
    /// The timeline shown, nullptr before a session is loaded.
    const session::SessionTimeline* timeline() const { return m_timeline.get(); }

    /// Moves the playback to `positionS` seconds from the start (clamped): skeleton, cursor, slider
    /// and time label follow.
    void setPositionS(double positionS);
    double positionS() const { return m_positionS; }
    double durationS() const;
    /// The session time (BodyFrame::timeS) of the frame the skeleton shows; nullopt before.
    std::optional<double> displayedFrameTimeS() const { return m_displayedFrameTimeS; }
    /// Jumps to the marker at `row` of the marker list.
    void jumpToMarker(int row);

    void play();
    void pause();
    bool isPlaying() const { return m_playTimer.isActive(); }
    /// 0.25 to 4 (clamped); the speed combo follows.
    void setSpeed(double factor);
    double speed() const { return m_speed; }

    // Object names the tests find these parts by (findChild); keep them stable:
    // - "replaySkeletonView" (SkeletonView)
    // - "replayAngleChart" (AngleChart)
    // - "replayChannelPicker" (AngleChannelPicker)
    // - "replaySessionCombo" (QComboBox)
    // - "replayOpenButton" (QPushButton)
    // - "replayPlayButton" (QPushButton)
    // - "replaySpeedCombo" (QComboBox)
    // - "replaySlider" (QSlider)
    // - "replayMarkerList" (QListWidget)
    // - "replayStepList" (QListWidget): The session's protocol steps with their times (hidden
    //   without a protocol); a click jumps to a step's start.
    // - "replayStepLabel" (QLabel): The protocol step at the shown position ("Step 2 of 3: ...");
    //   hidden without a protocol.
    // - "replaySimulatedBadge" (QLabel)
    /// Jumps to the start of the protocol step at `row` of the step list (a step not performed
    /// has none: nothing happens).
    void jumpToStep(int row);

Q_SIGNALS:
    /// The session list shows the answer to its newest reload (read off the GUI thread).
    void sessionListShown();
    void sessionLoaded(qint64 sessionId);
    void loadFailed(const QString& message);
    /// The shown position changed (playing, scrubbing or a marker click).
    void positionChanged(double positionS);

protected:
    void changeEvent(QEvent* event) override;
    /// Coming to the page with nothing loaded opens the session chosen in the list (the newest,
    /// unless another was picked), so that the page never shows an empty timeline.
    void showEvent(QShowEvent* event) override;

private:
    void retranslate();
    void reloadSessionList();
    void showSessionList(const session::PatientService::SessionsResult& sessions);
    /// Opens the session the list has chosen when the page is shown and has not loaded it yet.
    void openCurrentSessionIfShown();
    void onLoaded(std::int64_t sessionId, std::shared_ptr<session::SessionTimeline> timeline,
                  QString error);
    void advance();
    void showFrame();
    void updateChartWindow();
    void updateTimeLabel();
    void fillMarkers();
    void fillSteps();
    void updateStepLabel();
    QString movementName(std::size_t index) const;
    QString stepName(std::size_t index) const;
    void abandonLoad();
    QString markerText(const storage::Marker& marker) const;

    WorkstationContext& m_context;
    std::shared_ptr<session::SessionTimeline> m_timeline;
    /// The session m_timeline holds.
    std::int64_t m_loadedSessionId = 0;
    /// The session the user chose (Open, a replay request); unset: the newest is shown.
    std::optional<std::int64_t> m_chosenSessionId;
    std::uint64_t m_sessionListRequest = 0;
    bool m_sessionListPending = false;  // a session list was asked for and has not arrived
    bool m_openWhenListArrives = false; // the page was shown while it was pending
    double m_positionS = 0.0;
    double m_speed = 1.0;
    std::optional<double> m_displayedFrameTimeS;
    QTimer m_playTimer;
    QElapsedTimer m_playClock;

    // The load running on its own thread; it reports through a queued call.
    QThread* m_loadThread = nullptr;
    std::shared_ptr<std::atomic<bool>> m_cancelLoad;
    std::shared_ptr<std::atomic<int>> m_loadProgressPercent;
    QTimer m_progressTimer;
    std::uint64_t m_loadGeneration = 0;

    QComboBox* m_sessionCombo = nullptr;
    QPushButton* m_openButton = nullptr;
    QLabel* m_titleLabel = nullptr;
    QLabel* m_simulatedBadge = nullptr;
    QProgressBar* m_progress = nullptr;
    SkeletonView* m_skeletonView = nullptr;
    AngleChart* m_angleChart = nullptr;
    AngleChannelPicker* m_channelPicker = nullptr;
    QListWidget* m_markerList = nullptr;
    QLabel* m_markersTitle = nullptr;
    QListWidget* m_stepList = nullptr;
    QLabel* m_stepsTitle = nullptr;
    QLabel* m_stepLabel = nullptr;
    QLabel* m_channelsTitle = nullptr;
    QPushButton* m_playButton = nullptr;
    QComboBox* m_speedCombo = nullptr;
    QLabel* m_speedLabel = nullptr;
    QSlider* m_slider = nullptr;
    QLabel* m_timeLabel = nullptr;
};

} // namespace rehab::ui
