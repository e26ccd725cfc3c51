// A patient's own target ranges of motion: a clinician may replace the published normal range of
// any angle with the range this patient should reach (after a fracture, a prosthesis, for a
// hypermobile patient). Shading (curves, range bars) and the warning colour then use the target.
// A target the joint cannot reach at all is refused with the core's message
// (motion::checkTargetRange). The database has no field for targets, so they are kept per patient
// in the program's settings file (group "targetRanges/<patient id>", one "<channel>=min max" line
// in degrees each).
#pragma once

#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/result.h"

#include <QString>
#include <array>
#include <cstdint>
#include <optional>

namespace rehab::ui {

class TargetRanges {
public:
    /// The target of a channel, radians; nullopt when none is set.
    std::optional<motion::AngleLimit> target(motion::AngleChannel channel) const {
        return m_targets[motion::index(channel)];
    }
    /// Sets a target in degrees, refused (and nothing changed) when the core refuses it.
    Result<void> set(motion::AngleChannel channel, double minDeg, double maxDeg);
    void clear(motion::AngleChannel channel) { m_targets[motion::index(channel)].reset(); }
    bool empty() const;
    /// What flags and shading use: the target when set, else the published normal range (a NaN
    /// bound where no value is published).
    motion::AngleLimit effective(motion::AngleChannel channel) const;

    /// The targets of a patient from a settings file; a line that does not parse or that the core
    /// refuses is skipped and named in `problems` (nothing else is lost).
    static TargetRanges load(const QString& settingsPath, std::int64_t patientId,
                             QString* problems = nullptr);
    /// Writes the patient's targets (replacing those stored before); an error when the file
    /// cannot be written.
    Result<void> save(const QString& settingsPath, std::int64_t patientId) const;

private:
    std::array<std::optional<motion::AngleLimit>, motion::kAngleChannelCount> m_targets{};
};

} // namespace rehab::ui
