// The recording protocol's movements: every movement a protocol can ask for is one the simulated
// patient really performs (its exercise moves that angle through a clinical range, read from the
// simulator's true poses), keys round-trip, and the presets hold one side's limb only.
#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/movement_protocol.h"
#include "rehab/motion/units.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <string>

using namespace rehab::motion;

TEST(MovementProtocol, TheSimulatedPatientPerformsEveryMovement) {
    for (const ProtocolMovement& movement : protocolMovements()) {
        const std::string name(angleChannelInfo(movement.channel).name);
        SCOPED_TRACE(name);
        SimulatorParams params;
        params.exercise = movement.simulatedExercise;
        const MotionSimulator simulator(params);
        double lo = INFINITY;
        double hi = -INFINITY;
        // 12 s: more than two periods of every exercise, and both halves of the knee's
        // alternating cycle.
        for (double t = 0.0; t <= 12.0; t += 0.02) {
            const double deg =
                radToDeg(clinicalAngles(simulator.poseAt(t))[index(movement.channel)]);
            lo = std::min(lo, deg);
            hi = std::max(hi, deg);
        }
        // Every exercise moves its joints by 35 deg (ankles in squats) to 150 deg; 40 deg says the
        // step's own angle is among the large movements, not a by-product of another joint.
        EXPECT_GT(hi - lo, 40.0) << lo << " to " << hi;
    }
}

TEST(MovementProtocol, KeysRoundTripAndPresetsStayOnOneSide) {
    for (const ProtocolMovement& movement : protocolMovements()) {
        const auto key = angleChannelInfo(movement.channel).name;
        const auto back = protocolMovementFromKey(key);
        ASSERT_TRUE(back.has_value()) << key;
        EXPECT_EQ(back->channel, movement.channel);
    }
    EXPECT_FALSE(protocolMovementFromKey("spine_flexion").has_value());
    EXPECT_FALSE(protocolMovementFromKey("no_such_angle").has_value());
    for (const ProtocolPreset preset : allProtocolPresets()) {
        const auto movements = protocolPresetMovements(preset);
        ASSERT_FALSE(movements.empty());
        const bool right =
            preset == ProtocolPreset::UpperLimbRight || preset == ProtocolPreset::LowerLimbRight;
        for (const ProtocolMovement& m : movements) {
            const std::string name(angleChannelInfo(m.channel).name);
            EXPECT_NE(name.find(right ? "_r_" : "_l_"), std::string::npos) << name;
        }
    }
}
