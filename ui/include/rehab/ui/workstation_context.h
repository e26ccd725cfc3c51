// What every page of the workstation shares: the session controller and the database, the patient
// and session the user is working on, and the requests one page makes of another (open a session
// in the replay, compare two sessions, show a page). Pages talk to each other only through this
// object, so each page can be built and tested on its own.
#pragma once

#include "rehab/session/app_settings.h"
#include "rehab/session/calibration_store.h"
#include "rehab/session/comparison_queries.h"
#include "rehab/session/patient_service.h"
#include "rehab/session/recording_service.h"
#include "rehab/session/session_controller.h"
#include "rehab/session/simulated_patient.h"
#include "rehab/ui/target_ranges.h"

#include <QObject>
#include <QString>
#include <cstdint>
#include <optional>

namespace rehab::storage {
class Database;
}

namespace rehab::ui {

/// The pages of the main window, in the order a treatment session goes through them.
enum class WorkstationPage { Patients, Sensors, Capture, Replay, Compare };

/// The page's name on the command line (`--page capture`) and in settings.
QString workstationPageName(WorkstationPage page);
/// The page named `name` (as workstationPageName() writes it), if any.
std::optional<WorkstationPage> workstationPageFromName(const QString& name);

class WorkstationContext : public QObject {
    Q_OBJECT
public:
    WorkstationContext(session::SessionController& controller, storage::Database& database,
                       QObject* parent = nullptr);

    session::SessionController& controller() const { return m_controller; }
    /// The patients and their sessions (the list of a patient's sessions arrives asynchronously).
    session::PatientService& patients() { return m_patients; }
    /// What the Compare page reads.
    session::ComparisonQueries comparisons() {
        return session::ComparisonQueries(m_database, m_patients);
    }
    /// The nodes' stored sensor calibrations.
    session::CalibrationStore calibrations() const { return session::CalibrationStore(m_database); }
    /// Starts and stops recordings (session record, node setup, writer, tracked calibrations).
    session::RecordingService& recording() { return m_recording; }
    /// The simulated patient's reach and movements (not available with other sources).
    session::SimulatedPatient& simulatedPatient() { return m_simulatedPatient; }

    /// The program's settings (the main window sets them; null in a page's own tests). Read the
    /// units through angleUnit()/heightUnit(), which give the defaults without settings.
    session::AppSettings* settings() const { return m_settings; }
    void setSettings(session::AppSettings* settings) { m_settings = settings; }
    /// The language the window is shown in (en, de, zh_CN), when it is not the settings' one
    /// (`rehabmotion --language de`); empty otherwise. Reports follow it, so that their numbers
    /// and their words are of one language.
    QString displayLanguage() const { return m_displayLanguage; }
    void setDisplayLanguage(const QString& language) { m_displayLanguage = language; }
    session::AngleUnit angleUnit() const;
    session::HeightUnit heightUnit() const;
    /// The settings dialog wrote new values: pages showing units refresh.
    void notifySettingsChanged();

    /// The patient whose sessions are shown and recorded.
    std::optional<std::int64_t> currentPatientId() const { return m_currentPatientId; }
    void setCurrentPatient(std::optional<std::int64_t> patientId);

    /// The current patient's own target ranges (empty without a patient). Kept in the settings
    /// file per patient; without settings (a page's own tests) only while the patient is current.
    const TargetRanges& targetRanges() const { return m_targetRanges; }
    /// Sets one target of the current patient, degrees; refused with the core's message (and
    /// nothing changed) when the joint cannot do it or no patient is chosen.
    Result<void> setTargetRange(motion::AngleChannel channel, double minDeg, double maxDeg);
    /// Goes back to the published normal range for this angle.
    Result<void> clearTargetRange(motion::AngleChannel channel);

    /// The session chosen in the patient's list (reports and exports act on it).
    std::optional<std::int64_t> selectedSessionId() const { return m_selectedSessionId; }
    void setSelectedSession(std::optional<std::int64_t> sessionId);

    /// Something added, changed or deleted patients or sessions: every list reloads.
    void notifyPatientsChanged();
    void notifySessionsChanged();

    /// A problem the user must see; shown without a modal dialog so capture goes on.
    void showError(const QString& message);
    /// A passing message in the status bar.
    void showStatus(const QString& message, int timeoutMs = 5000);

    void requestReplay(std::int64_t sessionId);
    void requestComparison(std::int64_t beforeSessionId, std::int64_t afterSessionId);
    void requestPage(rehab::ui::WorkstationPage page);

Q_SIGNALS:
    void currentPatientChanged();
    void selectedSessionChanged();
    void patientsChanged();
    void sessionsChanged();
    void errorRaised(const QString& message);
    void statusMessage(const QString& message, int timeoutMs);
    void replayRequested(qint64 sessionId);
    void comparisonRequested(qint64 beforeSessionId, qint64 afterSessionId);
    void pageRequested(rehab::ui::WorkstationPage page);
    void settingsChanged();
    void targetRangesChanged();

private:
    session::SessionController& m_controller;
    storage::Database& m_database;
    session::PatientService m_patients;
    session::RecordingService m_recording;
    session::SimulatedPatient m_simulatedPatient;
    session::AppSettings* m_settings = nullptr;
    QString m_displayLanguage;
    std::optional<std::int64_t> m_currentPatientId;
    std::optional<std::int64_t> m_selectedSessionId;
    TargetRanges m_targetRanges;

    Result<void> storeTargetRanges(const TargetRanges& targets);
};

} // namespace rehab::ui
