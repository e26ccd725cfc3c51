// A recording protocol: the list of movements a clinician asks for, one step after the other, so
// that two sessions recorded with the same protocol hold the same movements and compare like for
// like (issue 20). Each movement is measured by one angle channel over its step's time window, and
// names the exercise the motion simulator performs for it (the simulated patient follows the
// protocol).
#pragma once

#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/exercise.h"

#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace rehab::motion {

/// One movement a protocol step can ask for. Its key is its channel's name
/// (angleChannelInfo(channel).name, e.g. "elbow_r_flexion"), which is what a session stores.
struct ProtocolMovement {
    AngleChannel channel = AngleChannel::ElbowRFlexion;
    /// What the simulated patient does during the step (it moves both sides; the step measures
    /// the channel's).
    Exercise simulatedExercise = Exercise::ElbowFlexion;
};

/// Every movement a protocol can hold: those the simulated suit can perform, right side first.
std::span<const ProtocolMovement> protocolMovements();
/// The movement measured by `channel`; empty for a channel no protocol step measures.
std::optional<ProtocolMovement> protocolMovement(AngleChannel channel);
/// The movement stored as `key` (a channel name); empty for an unknown key.
std::optional<ProtocolMovement> protocolMovementFromKey(std::string_view key);

/// Ready-made protocols the clinician starts from.
enum class ProtocolPreset : std::uint8_t {
    UpperLimbRight,
    UpperLimbLeft,
    LowerLimbRight,
    LowerLimbLeft
};
std::span<const ProtocolPreset> allProtocolPresets();
/// The preset's movements, in the order they are performed.
std::vector<ProtocolMovement> protocolPresetMovements(ProtocolPreset preset);

} // namespace rehab::motion
