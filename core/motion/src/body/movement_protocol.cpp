#include "rehab/motion/movement_protocol.h"

#include <algorithm>
#include <array>

namespace rehab::motion {
namespace {

using C = AngleChannel;
using E = Exercise;

// The simulator's exercises move both sides at once (knee flexion alternates sides), so each
// side's movement names the same exercise. Hip flexion is measured in squats, the simulator's only
// exercise with a deep hip flexion.
constexpr std::array<ProtocolMovement, 10> kMovements = {{
    {C::ShoulderRFlexion, E::ShoulderFlexion},
    {C::ShoulderRAbduction, E::ShoulderAbduction},
    {C::ElbowRFlexion, E::ElbowFlexion},
    {C::HipRFlexion, E::Squat},
    {C::KneeRFlexion, E::KneeFlexion},
    {C::ShoulderLFlexion, E::ShoulderFlexion},
    {C::ShoulderLAbduction, E::ShoulderAbduction},
    {C::ElbowLFlexion, E::ElbowFlexion},
    {C::HipLFlexion, E::Squat},
    {C::KneeLFlexion, E::KneeFlexion},
}};

constexpr std::array<ProtocolPreset, 4> kPresets = {
    ProtocolPreset::UpperLimbRight, ProtocolPreset::UpperLimbLeft, ProtocolPreset::LowerLimbRight,
    ProtocolPreset::LowerLimbLeft};

} // namespace

std::span<const ProtocolMovement> protocolMovements() {
    return kMovements;
}

std::optional<ProtocolMovement> protocolMovement(AngleChannel channel) {
    const auto it = std::find_if(kMovements.begin(), kMovements.end(),
                                 [&](const ProtocolMovement& m) { return m.channel == channel; });
    if (it == kMovements.end()) {
        return std::nullopt;
    }
    return *it;
}

std::optional<ProtocolMovement> protocolMovementFromKey(std::string_view key) {
    const auto channel = angleChannelFromName(key);
    return channel ? protocolMovement(*channel) : std::nullopt;
}

std::span<const ProtocolPreset> allProtocolPresets() {
    return kPresets;
}

std::vector<ProtocolMovement> protocolPresetMovements(ProtocolPreset preset) {
    const auto of = [](std::initializer_list<AngleChannel> channels) {
        std::vector<ProtocolMovement> movements;
        for (const AngleChannel c : channels) {
            movements.push_back(*protocolMovement(c));
        }
        return movements;
    };
    switch (preset) {
    case ProtocolPreset::UpperLimbRight:
        return of({C::ShoulderRFlexion, C::ShoulderRAbduction, C::ElbowRFlexion});
    case ProtocolPreset::UpperLimbLeft:
        return of({C::ShoulderLFlexion, C::ShoulderLAbduction, C::ElbowLFlexion});
    case ProtocolPreset::LowerLimbRight:
        return of({C::HipRFlexion, C::KneeRFlexion});
    case ProtocolPreset::LowerLimbLeft:
        return of({C::HipLFlexion, C::KneeLFlexion});
    }
    return {};
}

} // namespace rehab::motion
