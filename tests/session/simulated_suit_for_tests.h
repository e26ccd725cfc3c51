// The simulated suit the session tests stream from: the full body doing elbow flexion, ten
// simulated seconds per second so that a test records several cycles in little time.
#pragma once

#include "rehab/acquisition/simulated_suit.h"

#include <memory>

namespace rehab::test {

inline std::unique_ptr<acquisition::SimulatedSuit> fastSimulatedSuit() {
    auto config = acquisition::SimulatedSuitConfig::fullBody();
    config.simulator.exercise = motion::Exercise::ElbowFlexion;
    config.timeScale = 10.0;
    return std::make_unique<acquisition::SimulatedSuit>(config);
}

} // namespace rehab::test
