// The state and requests shared by the workstation's pages.
#include "rehab/ui/workstation_context.h"

#include <array>
#include <utility>

namespace rehab::ui {
namespace {

constexpr std::array<std::pair<WorkstationPage, const char*>, 5> kPageNames = {{
    {WorkstationPage::Patients, "patients"},
    {WorkstationPage::Sensors, "sensors"},
    {WorkstationPage::Capture, "capture"},
    {WorkstationPage::Replay, "replay"},
    {WorkstationPage::Compare, "compare"},
}};

} // namespace

QString workstationPageName(WorkstationPage page) {
    for (const auto& [value, name] : kPageNames) {
        if (value == page) {
            return QString::fromLatin1(name);
        }
    }
    return {};
}

std::optional<WorkstationPage> workstationPageFromName(const QString& name) {
    for (const auto& [value, pageName] : kPageNames) {
        if (name.compare(QLatin1String(pageName), Qt::CaseInsensitive) == 0) {
            return value;
        }
    }
    return std::nullopt;
}

WorkstationContext::WorkstationContext(session::SessionController& controller,
                                       storage::Database& database, QObject* parent)
    : QObject(parent)
    , m_controller(controller)
    , m_database(database)
    , m_patients(database)
    , m_recording(controller, database)
    , m_simulatedPatient(controller) {}

void WorkstationContext::setCurrentPatient(std::optional<std::int64_t> patientId) {
    if (patientId == m_currentPatientId) {
        return;
    }
    m_currentPatientId = patientId;
    // A session belongs to one patient: a new patient clears the selection.
    m_selectedSessionId.reset();
    m_targetRanges = {};
    if (m_settings != nullptr && patientId) {
        QString problems;
        m_targetRanges = TargetRanges::load(m_settings->filePath(), *patientId, &problems);
        if (!problems.isEmpty()) {
            showError(tr("Target ranges in the settings file that could not be used (the "
                         "normal range applies): %1")
                          .arg(problems));
        }
    }
    Q_EMIT currentPatientChanged();
    Q_EMIT selectedSessionChanged();
    Q_EMIT targetRangesChanged();
}

Result<void> WorkstationContext::storeTargetRanges(const TargetRanges& targets) {
    if (!m_currentPatientId) {
        return fail(
            tr("Choose a patient first: a target range belongs to a patient.").toStdString());
    }
    if (m_settings != nullptr) {
        if (auto saved = targets.save(m_settings->filePath(), *m_currentPatientId); !saved) {
            return saved;
        }
    }
    m_targetRanges = targets;
    Q_EMIT targetRangesChanged();
    return {};
}

Result<void> WorkstationContext::setTargetRange(motion::AngleChannel channel, double minDeg,
                                                double maxDeg) {
    TargetRanges targets = m_targetRanges;
    if (auto set = targets.set(channel, minDeg, maxDeg); !set) {
        return set;
    }
    return storeTargetRanges(targets);
}

Result<void> WorkstationContext::clearTargetRange(motion::AngleChannel channel) {
    TargetRanges targets = m_targetRanges;
    targets.clear(channel);
    return storeTargetRanges(targets);
}

void WorkstationContext::setSelectedSession(std::optional<std::int64_t> sessionId) {
    if (sessionId == m_selectedSessionId) {
        return;
    }
    m_selectedSessionId = sessionId;
    Q_EMIT selectedSessionChanged();
}

session::AngleUnit WorkstationContext::angleUnit() const {
    return m_settings ? m_settings->angleUnit() : session::AngleUnit::Degrees;
}

session::HeightUnit WorkstationContext::heightUnit() const {
    return m_settings ? m_settings->heightUnit() : session::HeightUnit::Centimetres;
}

void WorkstationContext::notifySettingsChanged() {
    Q_EMIT settingsChanged();
}

void WorkstationContext::notifyPatientsChanged() {
    Q_EMIT patientsChanged();
}

void WorkstationContext::notifySessionsChanged() {
    Q_EMIT sessionsChanged();
}

void WorkstationContext::showError(const QString& message) {
    Q_EMIT errorRaised(message);
}

void WorkstationContext::showStatus(const QString& message, int timeoutMs) {
    Q_EMIT statusMessage(message, timeoutMs);
}

void WorkstationContext::requestReplay(std::int64_t sessionId) {
    Q_EMIT replayRequested(sessionId);
}

void WorkstationContext::requestComparison(std::int64_t beforeSessionId,
                                           std::int64_t afterSessionId) {
    Q_EMIT comparisonRequested(beforeSessionId, afterSessionId);
}

void WorkstationContext::requestPage(WorkstationPage page) {
    Q_EMIT pageRequested(page);
}

} // namespace rehab::ui
