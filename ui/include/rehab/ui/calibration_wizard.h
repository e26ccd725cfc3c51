// The guided calibration: a non-modal wizard that walks the clinician through the magnetometer
// calibration of every assigned node (progress and coverage growing), the static neutral pose and
// one functional movement per segment (the paper's posture calibration, §3.3.1). Each step has a
// picture (drawn, animated), a one-line instruction, a countdown, its quality result from the
// calibration's checks, and "Repeat this step" when it failed. At the end each node's mounting
// (q_SegmentFromSensor) goes to the live pipeline and with the next sessions' nodes. Steps are
// timed on the samples' own clock, so the wizard never blocks or waits on acquisition; with the
// simulated suit, the simulated patient performs each step when asked.
#pragma once

#include "rehab/motion/mag_calibration.h"
#include "rehab/session/live_posture_calibration.h"
#include "rehab/ui/workstation_context.h"

#include <QDialog>
#include <QTimer>
#include <optional>
#include <vector>

QT_BEGIN_NAMESPACE
class QLabel;
class QProgressBar;
class QPushButton;
QT_END_NAMESPACE

namespace rehab::ui {

class PosePicture;

class CalibrationWizard : public QDialog {
    Q_OBJECT
public:
    enum class StepKind { Magnetometer, StaticPose, Functional };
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
    /// The mountings applied at the end (empty before).
    const std::vector<session::NodeMountingEntry>& appliedMountings() const { return m_applied; }

    /// Seconds of samples a step records (the lead-in before it not counted).
    static constexpr double kStaticPoseS = 3.0;
    static constexpr double kLeadInS = 0.5;
    /// The magnetometer step gives up after this long without enough coverage.
    static constexpr double kMagTimeoutS = 90.0;

    // Parts of the wizard, for tests.
    QLabel* titleLabel() const { return m_titleLabel; }
    QLabel* instructionLabel() const { return m_instructionLabel; }
    QLabel* countdownLabel() const { return m_countdownLabel; }
    QLabel* qualityLabel() const { return m_qualityLabel; }
    QLabel* simulatedLabel() const { return m_simulatedLabel; }
    QProgressBar* progressBar() const { return m_progressBar; }
    QLabel* coverageLabel() const { return m_coverageLabel; }
    QPushButton* startButton() const { return m_startButton; }
    QPushButton* repeatButton() const { return m_repeatButton; }
    QPushButton* skipButton() const { return m_skipButton; }
    QWidget* picture() const;

public Q_SLOTS:
    /// Starts the current step (Ready) or repeats it (Failed).
    void startStep();
    /// Skips the magnetometer step (the stored calibrations stay in use).
    void skipStep();

Q_SIGNALS:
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
    void finishStep();
    void passStep(const QString& result);
    void failStep(const QString& message);
    void finishCalibration();
    void showStep();
    void retranslate();
    QString stepTitle(const Step& step) const;
    QString stepInstruction(const Step& step) const;
    double stepEndS() const;
    void askSimulatedPatient(const Step& step);
    bool finishMagnetometer(QString& message);
    bool allMagFitsPass() const;

    WorkstationContext& m_context;
    std::vector<session::NodeAssignment> m_setup;
    std::vector<Step> m_steps;
    int m_current = 0;
    StepState m_state = StepState::Ready;
    session::LivePostureCalibration m_calibration;
    struct MagNode {
        motion::NodeId nodeId = 0;
        motion::MagCalibrationCollector collector;
    };
    std::vector<MagNode> m_mag;
    std::vector<motion::NodeSample> m_samples;
    std::optional<double> m_stepStartS;
    /// With the simulated suit: the step's samples start when the simulated patient starts the
    /// step, not with samples still on their way from the activity before.
    bool m_awaitingActivity = false;
    std::optional<double> m_activityStartS;
    double m_latestS = 0.0;
    double m_lastProgress = 0.0;
    std::vector<session::NodeMountingEntry> m_applied;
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
};

} // namespace rehab::ui
