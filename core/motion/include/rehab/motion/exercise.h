// The exercises a recording protocol names (movement_protocol.h) and the motion simulator performs
// (motion_simulator.h, library rehab_motion_sim). The enum lives in the real-time core so that a
// protocol can name a movement without the core depending on the simulator; the names, the rest
// periods and the motion itself are the simulator's.
#pragma once

#include <cstdint>

namespace rehab::motion {

enum class Exercise : std::uint8_t {
    ElbowFlexion,      ///< both elbows flex and extend, 0-120 deg, period 4 s
    ShoulderAbduction, ///< both arms abduct to 90 deg and back, period 5 s
    KneeFlexion,       ///< standing knee flexion (shank swings back), 0-90 deg, alternating sides
    Walking,           ///< walking-like gait at about 1 m/s: hip, knee, ankle and arm swing
    Circuit,           ///< the four above in turn, 20 s each, repeated: the demo of the workstation
    ShoulderFlexion,   ///< both arms flex forward to 150 deg and back, period 5 s
    Squat,          ///< squats: hips 0-90, knees 0-110, ankles 0-35 deg, trunk leaning, period 5 s
    TurningKicking, ///< the paper's sequence: turn 90 deg, kick forward (hip 70, knee 60 deg),
                    ///< turn back, kick with the other leg; arms swing; period 8 s
};

} // namespace rehab::motion
