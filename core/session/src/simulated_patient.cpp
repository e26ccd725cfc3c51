// The simulated patient as the UI sees it (simulated_patient.h).
#include "rehab/session/simulated_patient.h"

namespace rehab::session {

SimulatedPatient::SimulatedPatient(SessionController& controller, QObject* parent)
    : QObject(parent)
    , m_suit(qobject_cast<acquisition::SimulatedSuit*>(&controller.source())) {
    if (m_suit != nullptr) {
        // The suit lives on the acquisition thread: the signal arrives queued on this object's.
        connect(m_suit, &acquisition::SimulatedSuit::activityStarted, this,
                &SimulatedPatient::activityStarted);
    }
}

std::optional<double> SimulatedPatient::reach() const {
    if (m_suit == nullptr) {
        return std::nullopt;
    }
    return m_suit->reach();
}

bool SimulatedPatient::setReach(double reach) {
    if (m_suit == nullptr) {
        return false;
    }
    m_suit->setReach(reach);
    return true;
}

std::optional<SimulatedActivity> SimulatedPatient::activity() const {
    if (m_suit == nullptr) {
        return std::nullopt;
    }
    return m_suit->activity();
}

bool SimulatedPatient::setActivity(const SimulatedActivity& activity) {
    if (m_suit == nullptr) {
        return false;
    }
    m_suit->setActivity(activity);
    return true;
}

} // namespace rehab::session
