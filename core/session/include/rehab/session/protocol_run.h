// A recording protocol being performed: which step the patient is on and the stretch of the
// session clock each step took, from Record (the first step begins) through Next step / Previous
// step to Stop. What a session stores as its protocol (storage::ProtocolStep).
#pragma once

#include "rehab/motion/movement_protocol.h"
#include "rehab/storage/records.h"

#include <optional>
#include <vector>

namespace rehab::session {

class ProtocolRun {
public:
    explicit ProtocolRun(std::vector<motion::ProtocolMovement> movements = {});

    const std::vector<motion::ProtocolMovement>& movements() const { return m_movements; }
    int stepCount() const { return static_cast<int>(m_movements.size()); }
    /// The step in progress; empty before start() and once every step is done.
    std::optional<int> currentStep() const;
    bool finished() const { return m_finished; }

    /// Record: the first step begins at `timeS` (session clock).
    void start(double timeS);
    /// The current step ends at `timeS` and the next begins then; after the last one, the
    /// protocol is done. False when no step is in progress.
    bool next(double timeS);
    /// The current step is abandoned (it counts as not performed until it is reached again) and
    /// the one before it is performed again from `timeS`, its earlier window replaced. Once done,
    /// the last step is performed again. False on the first step or before start().
    bool previous(double timeS);
    /// The current step really began at `timeS` (the simulated patient starts a movement a few
    /// samples after it is asked for): moves its start later, never past its end.
    void setCurrentStartS(double timeS);
    /// Stop: the step in progress ends at `timeS`; later steps stay not performed.
    void finish(double timeS);

    /// Every step with its times (empty times for steps not reached), as the session stores them.
    std::vector<storage::ProtocolStep> steps() const;

private:
    std::vector<motion::ProtocolMovement> m_movements;
    std::vector<storage::ProtocolStep> m_steps;
    int m_current = -1;
    bool m_finished = false;
};

} // namespace rehab::session
