// What the UI asks of the simulated patient, whatever the source is: whether the source is the
// simulated suit at all, how far the simulated patient moves (reach), and which movement it does
// next (an exercise, the neutral pose, the calibration movements, a few steps of walking). With
// any other source it answers "not available" and does nothing, so pages need not know the
// source's type. The activity types come from acquisition and reach the UI through this header.
#pragma once

#include "rehab/acquisition/simulated_suit.h"
#include "rehab/session/session_controller.h"

#include <QObject>
#include <optional>

namespace rehab::session {

using SimulatedActivity = acquisition::SimulatedActivity;
using SimulatedActivityKind = acquisition::SimulatedActivityKind;

class SimulatedPatient : public QObject {
    Q_OBJECT
public:
    /// The controller must outlive this object; its source does not change while it lives.
    explicit SimulatedPatient(SessionController& controller, QObject* parent = nullptr);

    /// The samples come from the simulated suit (not from sensors, nor from a replay).
    bool isAvailable() const { return m_suit != nullptr; }
    /// How much of each exercise's full range the simulated patient moves through, 0.05-1;
    /// nullopt without the simulated suit.
    std::optional<double> reach() const;
    /// Sets the reach (clamped by the suit); false (nothing done) without the simulated suit.
    bool setReach(double reach);
    /// The activity asked for last; nullopt without the simulated suit.
    std::optional<SimulatedActivity> activity() const;
    /// The simulated patient does `activity` (after the repetition in progress when it says
    /// so); activityStarted() follows when it begins. False without the simulated suit.
    bool setActivity(const SimulatedActivity& activity);

Q_SIGNALS:
    /// The activity set last started at this instant of the stream's clock (sample time, s).
    void activityStarted(double streamTimeS);

private:
    acquisition::SimulatedSuit* m_suit = nullptr;
};

} // namespace rehab::session
