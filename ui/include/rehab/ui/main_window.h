// The workstation's main window: a thin shell. It holds the pages (patients, sensors, capture,
// replay, compare) in tabs under the sensor-source banner, the patient chooser and the recording
// actions in the toolbar, the Sensors dock and the status bar. The pages share state only through
// the WorkstationContext.
#pragma once

#include "rehab/session/app_settings.h"
#include "rehab/session/session_controller.h"
#include "rehab/ui/workstation_context.h"

#include <QMainWindow>
#include <QPointer>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

QT_BEGIN_NAMESPACE
class QAction;
class QCloseEvent;
class QComboBox;
class QLabel;
class QMenu;
class QMessageBox;
class QTabWidget;
class QTableWidget;
class QToolButton;
QT_END_NAMESPACE

namespace rehab::ui {

class AboutDialog;
class KeyboardShortcutsDialog;
class SettingsDialog;
class CapturePage;
class ReplayPage;
class ComparisonPage;
class SensorSetupPage;
class PatientsPage;
class ReportDialog;
class MagCalibrationDialog;
class MessageLog;
class MessageLogDialog;
class NodePanel;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// The settings in AppSettings::defaultFilePath(); the window layout is not remembered (tests).
    MainWindow(session::SessionController& controller, storage::Database& database,
               QWidget* parent = nullptr);
    /// The program's settings (the workstation's --settings file): the window restores its
    /// geometry and dock layout from them and saves both when it closes.
    MainWindow(session::SessionController& controller, storage::Database& database,
               session::AppSettings& settings, QWidget* parent = nullptr);
    ~MainWindow() override;

    session::AppSettings& settings() const { return *m_settings; }

    WorkstationContext& context() { return m_context; }
    // Object names the tests find these parts by (findChild); keep them stable:
    // - "pages" (QTabWidget)
    // - "replayPage" (ReplayPage)
    // - "capturePage" (CapturePage)
    // - "patientsPage" (PatientsPage)
    // - "comparisonPage" (ComparisonPage)
    // - "sensorSetupPage" (SensorSetupPage)
    // - "captureSkeletonView" (SkeletonView)
    // - "captureAngleChart" (AngleChart)
    // - "patientCombo" (QComboBox)
    // - "angleCombo" (QComboBox)
    // - "newPatientAction" (QAction)
    // - "recordAction" (QAction)
    // - "stopAction" (QAction)
    // - "sensorsDock" (NodePanel)
    // - "settingsAction" (QAction)
    // - "aboutAction" (QAction)
    // - "shortcutsAction" (QAction)
    // - "messagesAction" (QAction): View > Messages: the status bar's messages of this run, listed
    //   again.
    // - "messagesButton" (QToolButton): The status bar's button that opens the same list (shown
    //   when no message is).
    // - "statusSource" (QLabel): The status bar's permanent fields: the sensor source, the
    //   database, the recording state.
    // - "statusDatabase" (QLabel)
    // - "statusRecording" (QLabel)
    // - "statusClinician" (QLabel): "Clinician: NAME", the acting clinician named in the audit log.
    /// Shows a page; false if the window has no such page.
    bool showPage(WorkstationPage page);

    /// The open message list (non-modal), if any.
    MessageLogDialog* messageLogDialog() const;
    /// The open dialogs (non-modal), if any.
    SettingsDialog* settingsDialog() const;
    AboutDialog* aboutDialog() const;
    KeyboardShortcutsDialog* shortcutsDialog() const;
    /// The question asked when the window is closed (File > Quit, Ctrl+Q, the window's close
    /// button) while recording: "Stop and save" or "Keep recording". Null when not asked.
    QMessageBox* quitQuestion() const;
    /// The announcement of the sessions that the database's open recovered (interrupted
    /// recordings), shown once at start; null when none was recovered or it was closed.
    QMessageBox* recoveryMessage() const;
    /// Every action of the menus and the toolbar that has a keyboard shortcut, in menu order.
    QList<QAction*> shortcutActions() const;
    /// Writes the geometry and the dock/toolbar layout to the settings (also done on close).
    void saveLayout();
    /// The open magnetometer calibration dialog, if any.
    MagCalibrationDialog* magCalibrationDialog() const;
    /// Frames drawn so far by the capture page (display side).
    std::uint64_t displayedFrameCount() const;

    /// Selects the patient in the combo box (and sets the subject height); false if unknown.
    bool selectPatient(std::int64_t patientId);
    std::optional<std::int64_t> currentPatientId() const;

    /// Saves a screenshot of the whole window, including the visible 3D views (which
    /// QWidget::grab() cannot see), and calls `done` with the result; asynchronous because 3D
    /// frames are captured on the render thread.
    void saveScreenshot(const QString& filePath, std::function<void(Result<void>)> done);

public Q_SLOTS:
    void createPatient();
    void startRecording();
    void stopRecording();
    void exportSelectedSession();
    /// File > Export report...: the preview of the selected session's PDF report, or of the
    /// comparison shown on the Compare page (non-modal).
    void exportReport();
    /// The open report dialog, if any (for tests).
    ReportDialog* reportDialog() const; // out of line: QPointer needs the full type
    /// File > Settings (non-modal); raises the open one.
    void openSettings();
    /// Help > About (non-modal).
    void showAbout();
    /// Help > Keyboard shortcuts (non-modal).
    void showKeyboardShortcuts();
    /// View > Messages (non-modal); raises the open one.
    void showMessages();
    /// Opens the (non-modal) magnetometer calibration of the node; raises the open one instead if
    /// a calibration is already running.
    void openMagCalibration(rehab::motion::NodeId nodeId, const QString& nodeKey,
                            const QString& nodeLabel);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    /// Resolves session::ClinicianIdentity, hands it to the database and shows it.
    void applyClinicianIdentity();
    MainWindow(session::SessionController& controller, storage::Database& database,
               session::AppSettings* settings, QWidget* parent);
    void buildActions();
    void buildStatusBar();
    void restoreLayout();
    /// Shrinks the window, and the Sensors dock first, to the screen it is on.
    void fitToScreen();
    void updateRecordingStatus();
    void buildLayout();
    void addPage(QWidget* page, WorkstationPage id, const QString& title);
    void reloadPatients(std::optional<std::int64_t> select = std::nullopt);
    void onPatientComboChanged();
    void updateActions();
    /// Export session data and Import recording follow the session chosen, the comparison shown
    /// on Compare and the current patient.
    void updateDataActions();
    /// Compare is the page in view and shows a comparison (exports then act on its sessions).
    bool comparisonShown() const;
    void showError(const QString& message);
    void announceRecoveredSessions();
    void askBeforeClosingWhileRecording();

    /// Owned only when the window was made without settings.
    std::unique_ptr<session::AppSettings> m_ownedSettings;
    session::AppSettings* m_settings = nullptr;
    bool m_rememberLayout = false;
    WorkstationContext m_context;
    std::vector<std::pair<WorkstationPage, QWidget*>> m_pageIds;

    QTabWidget* m_pages = nullptr;
    CapturePage* m_capturePage = nullptr;
    ReplayPage* m_replayPage = nullptr;
    PatientsPage* m_patientsPage = nullptr;
    ComparisonPage* m_comparisonPage = nullptr;
    SensorSetupPage* m_sensorSetupPage = nullptr;
    QComboBox* m_patientCombo = nullptr;
    QLabel* m_sourceLabel = nullptr;
    QLabel* m_statusSource = nullptr;
    QLabel* m_statusDatabase = nullptr;
    QLabel* m_statusRecording = nullptr;
    QLabel* m_statusClinician = nullptr;
    QAction* m_settingsAction = nullptr;
    QAction* m_aboutAction = nullptr;
    QAction* m_shortcutsAction = nullptr;
    QPointer<SettingsDialog> m_settingsDialog;
    QPointer<AboutDialog> m_aboutDialog;
    QPointer<KeyboardShortcutsDialog> m_shortcutsDialog;
    QAction* m_newPatientAction = nullptr;
    QAction* m_exportAction = nullptr;
    QAction* m_exportDataAction = nullptr; ///< File > Export session data
    QAction* m_importAction = nullptr;
    QMenu* m_fileMenu = nullptr;
    QMenu* m_sessionMenu = nullptr;
    QMenu* m_viewMenu = nullptr;
    QMenu* m_helpMenu = nullptr;
    QAction* m_messagesAction = nullptr;
    QToolButton* m_messagesButton = nullptr;
    MessageLog* m_messageLog = nullptr;
    QPointer<MessageLogDialog> m_messageLogDialog;
    NodePanel* m_nodePanel = nullptr;
    QPointer<MagCalibrationDialog> m_magDialog;
    QAction* m_reportAction = nullptr;
    QPointer<ReportDialog> m_reportDialog;
    QPointer<QMessageBox> m_quitQuestion;
    QPointer<QMessageBox> m_recoveryMessage;
};

} // namespace rehab::ui
