// The workstation's main window: the live 3D skeleton, the curve of a chosen joint angle, the
// patient and their sessions, and recording. It pulls the pipeline's latest frame on a display-rate
// timer and never blocks the acquisition.
#pragma once

#include "rehab/session/pipeline_output.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"

#include <QMainWindow>
#include <QPointer>
#include <QTimer>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

QT_BEGIN_NAMESPACE
class QAction;
class QComboBox;
class QLabel;
class QMenu;
class QTableWidget;
QT_END_NAMESPACE

namespace rehab::ui {

class AngleChart;
class MagCalibrationDialog;
class NodePanel;
class SkeletonView;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    MainWindow(session::SessionController& controller, storage::Database& database,
               QWidget* parent = nullptr);
    ~MainWindow() override;

    // Parts of the window, for tests and the screenshot script.
    SkeletonView* skeletonView() const { return m_skeletonView; }
    AngleChart* angleChart() const { return m_angleChart; }
    QTableWidget* sessionTable() const { return m_sessionTable; }
    QComboBox* patientCombo() const { return m_patientCombo; }
    QComboBox* angleCombo() const { return m_angleCombo; }
    QAction* newPatientAction() const { return m_newPatientAction; }
    QAction* recordAction() const { return m_recordAction; }
    QAction* stopAction() const { return m_stopAction; }
    NodePanel* nodePanel() const { return m_nodePanel; }
    /// The open magnetometer calibration dialog, if any.
    MagCalibrationDialog* magCalibrationDialog() const;
    /// Frames drawn so far (display side).
    std::uint64_t displayedFrameCount() const { return m_displayedFrames; }

    /// Selects the patient in the combo box (and sets the subject height); false if unknown.
    bool selectPatient(std::int64_t patientId);
    std::optional<std::int64_t> currentPatientId() const;

    /// Saves a screenshot of the whole window, including the 3D view (which QWidget::grab() cannot
    /// see), and calls `done` with the result; asynchronous because the 3D frame is captured on the
    /// render thread.
    void saveScreenshot(const QString& filePath, std::function<void(Result<void>)> done);

public Q_SLOTS:
    void createPatient();
    void startRecording();
    void stopRecording();
    void exportSelectedSession();
    /// Opens the (non-modal) magnetometer calibration of the node; raises the open one instead if
    /// a calibration is already running.
    void openMagCalibration(rehab::motion::NodeId nodeId, const QString& nodeKey,
                            const QString& nodeLabel);

private:
    void buildActions();
    void buildLayout();
    void reloadPatients(std::optional<std::int64_t> select = std::nullopt);
    void reloadSessions();
    void onPatientChanged();
    void refreshDisplay();
    void updateActions();
    void showError(const QString& message);
    void showAbout();
    void storeTrackedCalibrations();

    session::SessionController& m_controller;
    storage::Database& m_database;
    QTimer m_displayTimer;
    std::uint64_t m_angleCursor = 0;
    std::uint64_t m_lastFrameSequence = 0;
    std::uint64_t m_displayedFrames = 0;
    std::vector<session::AngleSample> m_angleScratch;
    std::vector<storage::SessionRecord> m_sessions;

    SkeletonView* m_skeletonView = nullptr;
    AngleChart* m_angleChart = nullptr;
    QComboBox* m_patientCombo = nullptr;
    QComboBox* m_kindCombo = nullptr;
    QComboBox* m_angleCombo = nullptr;
    QTableWidget* m_sessionTable = nullptr;
    QLabel* m_sourceLabel = nullptr;
    QLabel* m_recordingLabel = nullptr;
    QLabel* m_angleValueLabel = nullptr;
    QLabel* m_statusDatabase = nullptr;
    QAction* m_newPatientAction = nullptr;
    QAction* m_recordAction = nullptr;
    QAction* m_stopAction = nullptr;
    QAction* m_exportAction = nullptr;
    QMenu* m_viewMenu = nullptr;
    NodePanel* m_nodePanel = nullptr;
    QPointer<MagCalibrationDialog> m_magDialog;
};

} // namespace rehab::ui
