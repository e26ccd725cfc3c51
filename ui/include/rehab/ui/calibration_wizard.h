// The guided calibration: a non-modal wizard that walks the clinician through the magnetometer
// calibration of every assigned node (the bar shows the directions covered), the static neutral
// pose, optionally a few steps of walking (the pelvis's heading and the knees' axes from the gait,
// issue 17), and one functional movement per segment (the paper's posture calibration, §3.3.1). One
// Start runs the steps in sequence: each shows its picture (drawn, animated) and instruction, a
// short get-ready countdown, then records and says in plain words how it went. A step that fails
// stops the sequence with its reason and "Repeat this step"; after a successful repeat the
// sequence goes on. At the end a summary table lists each node's method, its quality and what was
// refused, and each node's mounting (q_SegmentFromSensor) goes to the live pipeline and with the
// next sessions' nodes. Steps and countdowns are timed on the samples' own clock, so the wizard
// never blocks or waits on acquisition; with the simulated suit, the simulated patient performs
// each step when its countdown ends.
#pragma once

#include "rehab/motion/mag_calibration.h"
#include "rehab/session/live_posture_calibration.h"
#include "rehab/ui/workstation_context.h"

#include <QDialog>
#include <QStringList>
#include <QTimer>
#include <optional>
#include <vector>

QT_BEGIN_NAMESPACE
class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
QT_END_NAMESPACE

namespace rehab::ui {

class PosePicture;

class CalibrationWizard : public QDialog {
    Q_OBJECT
public:
    enum class StepKind { Magnetometer, StaticPose, Walk, Functional };
    struct Step {
        StepKind kind = StepKind::StaticPose;
        motion::Segment segment = motion::Segment::Pelvis; ///< for Functional
    };
    enum class StepState { Ready, Running, Failed, Finished };

    /// Steps for the controller's node setup in use when the wizard opens.
    explicit CalibrationWizard(WorkstationContext& context, QWidget* parent = nullptr);
    ~CalibrationWizard() override;

    const std::vector<Step>& steps() const { return m_steps; }
    int currentStep() const { return m_current; }
    StepState state() const { return m_state; }
    /// Running, and still in the get-ready countdown (not recording yet).
    bool isGettingReady() const { return m_state == StepState::Running && m_gettingReady; }
    /// The mountings applied at the end (empty before).
    const std::vector<session::NodeMountingEntry>& appliedMountings() const { return m_applied; }

    /// Seconds of samples a step records (the lead-in before it not counted).
    static constexpr double kStaticPoseS = 3.0;
    static constexpr double kLeadInS = 0.5;
    /// The get-ready countdown before each step records (samples' clock).
    static constexpr double kGetReadyS = 3.0;
    /// The magnetometer step gives up after this long without enough coverage.
    static constexpr double kMagTimeoutS = 90.0;
    /// The walk step records this long (after the lead-in): a few steps and standing still.
    static constexpr double kWalkRecordS = 7.0;

    // Object names the tests find these parts by (findChild); keep them stable:
    // - "wizardWalk" (QCheckBox): "Also calibrate from a few steps of walking": adds the walk step
    //   after the neutral pose (before the sequence starts; needs a pelvis node).
    // - "wizardCountdown" (QLabel)
    // - "wizardQuality" (QLabel)
    // - "wizardSimulated" (QLabel)
    // - "wizardProgress" (QProgressBar)
    // - "wizardCoverage" (QLabel)
    // - "wizardStart" (QPushButton)
    // - "wizardRepeat" (QPushButton)
    // - "wizardSkip" (QPushButton)
    // - "wizardSummary" (QTableWidget): The table of the end: one row per node (method, quality,
    //   what was refused).

public Q_SLOTS:
    /// Starts the sequence at the current step (Ready), or repeats the failed step and goes on
    /// from there (Failed).
    void startStep();
    /// Skips the magnetometer step (the stored calibrations stay in use).
    void skipStep();

Q_SIGNALS:
    /// A step's countdown ended and it records now (with the simulated suit, its patient has
    /// just been asked to perform it).
    void stepRecordingStarted(int step);
    /// A step finished; passed or not (then "Repeat this step" shows).
    void stepFinished(int step, bool passed);
    /// Every step passed and the mountings are in the live pipeline.
    void calibrationApplied();

protected:
    void changeEvent(QEvent* event) override;

private:
    void addSamples(const rehab::acquisition::SampleBatch& batch);
    void onSimulatedActivityStarted(double startS);
    void tick();
    void buildSteps(bool withWalk);
    void beginStep();
    void beginRecording();
    void finishStep();
    void passStep(const QString& result);
    void failStep(const QString& message);
    /// A refused walk's reason in plain words with what the patient is to do.
    QString walkRefusalText(const session::PostureStepQuality& quality) const;
    void finishCalibration();
    void fillSummary(const motion::PostureCalibration& calibration);
    void showStep();
    void retranslate();
    QString stepTitle(const Step& step) const;
    QString stepInstruction(const Step& step) const;
    double stepEndS() const;
    void askSimulatedPatient(const Step& step);
    bool finishMagnetometer(QString& message);
    bool allMagFitsPass() const;
    QString segmentName(motion::Segment segment) const;
    QString functionalResult(motion::Segment segment, const session::PostureStepQuality& q) const;

    WorkstationContext& m_context;
    std::vector<session::NodeAssignment> m_setup;
    std::vector<Step> m_steps;
    int m_current = 0;
    StepState m_state = StepState::Ready;
    bool m_gettingReady = false;
    /// The samples' time the current countdown started at (first samples after it began).
    std::optional<double> m_countdownStartS;
    session::LivePostureCalibration m_calibration;
    struct MagNode {
        motion::NodeId nodeId = 0;
        motion::MagCalibrationCollector collector;
    };
    std::vector<MagNode> m_mag;
    std::vector<motion::NodeSample> m_samples;
    /// From the neutral pose's recording through the walk, without a gap (the walk integrates the
    /// pelvis's orientation from the end of the pose).
    std::vector<motion::NodeSample> m_sinceStatic;
    bool m_collectingSinceStatic = false;
    std::optional<double> m_stepStartS;
    /// With the simulated suit: the step's samples start when the simulated patient starts the
    /// step, not with samples still on their way from the activity before.
    bool m_awaitingActivity = false;
    std::optional<double> m_activityStartS;
    double m_latestS = 0.0;
    double m_lastProgress = 0.0;
    std::vector<session::NodeMountingEntry> m_applied;
    std::optional<motion::PostureCalibration> m_result;
    /// Per step, the reasons its failed attempts gave (for the summary).
    std::vector<QStringList> m_refusals;
    /// Per step, the plain result of its accepted attempt.
    std::vector<QString> m_results;
    bool m_magSkipped = false;
    QTimer m_tickTimer;

    QLabel* m_titleLabel = nullptr;
    PosePicture* m_picture = nullptr;
    QLabel* m_instructionLabel = nullptr;
    QLabel* m_countdownLabel = nullptr;
    QProgressBar* m_progressBar = nullptr;
    QLabel* m_coverageLabel = nullptr;
    QLabel* m_qualityLabel = nullptr;
    QLabel* m_simulatedLabel = nullptr;
    QPushButton* m_startButton = nullptr;
    QPushButton* m_repeatButton = nullptr;
    QPushButton* m_skipButton = nullptr;
    QPushButton* m_closeButton = nullptr;
    QTableWidget* m_summaryTable = nullptr;
    QCheckBox* m_walkCheck = nullptr;
};

} // namespace rehab::ui
