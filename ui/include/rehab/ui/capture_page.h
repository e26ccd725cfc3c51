// The live capture page: the 3D skeleton (floor, grid, orbit and preset views), the curves of the
// chosen joint angles with their normal-range (AAOS) bands, live range bars per joint, the node
// status line, and the recording of a session for the current patient with pause, markers and a
// session timer.
//
// The display is pull-based: a display-rate timer takes the pipeline's latest frame and the new
// angle samples from its ring buffer (SessionController::output()), so drawing never blocks the
// acquisition, and nothing here opens a modal dialog while capturing.
//
// Pause: SessionController::pauseRecording() stores nothing while paused and marks the pause in
// the session with a "pause" and a "resume" marker (docs/user-guide.md, "Live capture").
#pragma once

#include "rehab/session/pipeline_output.h"
#include "rehab/session/protocol_run.h"
#include "rehab/ui/workstation_context.h"

#include <QTimer>
#include <QWidget>
#include <cstdint>
#include <optional>
#include <vector>

QT_BEGIN_NAMESPACE
class QAction;
class QComboBox;
class QSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QToolButton;
QT_END_NAMESPACE

namespace rehab::ui {

class AngleChannelPicker;
class AngleChart;
class ProtocolPanel;
class RangeBars;
class SkeletonView;

class CapturePage : public QWidget {
    Q_OBJECT
public:
    explicit CapturePage(WorkstationContext& context, QWidget* parent = nullptr);
    ~CapturePage() override;

    // Object names the tests find these parts by (findChild); keep them stable:
    // - "captureSkeletonView" (SkeletonView)
    // - "captureAngleChart" (AngleChart)
    // - "angleCombo" (QComboBox): The headline angle: its value is shown large, and it is always
    //   among the curves.
    // - "captureChannelPicker" (AngleChannelPicker): Which angles the curves and range bars show
    //   (several at once).
    // - "rangeBars" (RangeBars)
    // - "targetRangeButton" (QPushButton): Opens the patient's target ranges (TargetRangeDialog)
    //   for the headline angle.
    // - "sessionKindCombo" (QComboBox)
    // - "simulatedReachSpin" (QSpinBox): The simulated patient's reach in percent; hidden unless
    //   the source is the simulated suit.
    // - "nodeStatusLabel" (QLabel): The node status line (always on the page, beside the Sensors
    //   dock's details).
    // - "captureMarkerList" (QListWidget): The markers set in the current (or last) recording,
    //   newest last.
    // - "protocolPanel" (ProtocolPanel): The recording protocol: chosen before Record, its steps
    //   prompted while recording.
    /// The recording actions; the main window puts them in its menus and toolbar.
    QAction* recordAction() const { return m_recordAction; }
    QAction* stopAction() const { return m_stopAction; }
    /// Checkable: checked while the recording is paused (Ctrl+P).
    QAction* pauseAction() const { return m_pauseAction; }
    /// Sets a marker at the current time (key M).
    QAction* markerAction() const { return m_markerAction; }
    /// A label for the toolbar: the session timer while recording.
    QLabel* recordingLabel() const { return m_recordingLabel; }
    /// The protocol of the current (or last) recording with its steps' times so far.
    const session::ProtocolRun& protocolRun() const { return m_protocolRun; }
    /// Frames drawn so far (display side).
    std::uint64_t displayedFrameCount() const { return m_displayedFrames; }

public Q_SLOTS:
    void startRecording();
    void stopRecording();
    /// Pauses or resumes the recording (the pause action's toggle).
    void setPaused(bool paused);
    /// Stores a marker "Marker <n>" at the current session time.
    void addMarker();
    /// While recording with a protocol: the current step is done, the next one begins.
    void nextProtocolStep();
    /// While recording with a protocol: the previous step is performed again.
    void previousProtocolStep();

Q_SIGNALS:
    /// The gyroscope bias tracked during a recording was stored as the nodes' new calibration.
    void trackedCalibrationsStored();

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void refreshDisplay();
    void refreshNodeStatus();
    void updateRecordingLabel();
    void updateActions();
    void onPatientChanged();
    void onChannelsChanged();
    void rememberProtocol();
    /// The simulated patient performs the protocol's current step (stands still once all are
    /// done); nothing for real sensors or without a protocol.
    void askSimulatedPatient();
    /// Not recording: the simulated patient stands ready when a protocol is chosen, and does the
    /// configured exercise otherwise.
    void prepareSimulatedPatient();
    void onSimulatedActivityStarted(double streamTimeS);

    WorkstationContext& m_context;
    QTimer m_displayTimer;
    std::uint64_t m_angleCursor = 0;
    std::uint64_t m_lastFrameSequence = 0;
    std::uint64_t m_displayedFrames = 0;
    std::uint64_t m_displayTicks = 0;
    std::vector<session::AngleFrame> m_angleScratch;
    int m_markerCount = 0;

    SkeletonView* m_skeletonView = nullptr;
    AngleChart* m_angleChart = nullptr;
    AngleChannelPicker* m_channelPicker = nullptr;
    RangeBars* m_rangeBars = nullptr;
    QComboBox* m_angleCombo = nullptr;
    QComboBox* m_kindCombo = nullptr;
    QLabel* m_kindLabel = nullptr;
    QLabel* m_reachLabel = nullptr;
    QSpinBox* m_reachSpin = nullptr;
    QLabel* m_angleLabel = nullptr;
    QLabel* m_angleValueLabel = nullptr;
    QLabel* m_recordingLabel = nullptr;
    QLabel* m_nodeStatusLabel = nullptr;
    QLabel* m_markersTitle = nullptr;
    QListWidget* m_markerList = nullptr;
    QToolButton* m_recordButton = nullptr;
    QToolButton* m_pauseButton = nullptr;
    QToolButton* m_markerButton = nullptr;
    QToolButton* m_stopButton = nullptr;
    QPushButton* m_targetRangeButton = nullptr;
    QAction* m_recordAction = nullptr;
    QAction* m_stopAction = nullptr;
    QAction* m_pauseAction = nullptr;
    QAction* m_markerAction = nullptr;
    ProtocolPanel* m_protocolPanel = nullptr;
    session::ProtocolRun m_protocolRun;
    /// The protocol step whose simulated movement was asked for and has not started yet.
    std::optional<int> m_awaitingActivityStep;
};

/// The name a clinician reads for a kind of session (translated).
QString sessionKindLabel(storage::SessionKind kind);

} // namespace rehab::ui
