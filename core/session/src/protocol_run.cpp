// A recording protocol being performed (see the header).
#include "rehab/session/protocol_run.h"

#include <algorithm>

namespace rehab::session {

ProtocolRun::ProtocolRun(std::vector<motion::ProtocolMovement> movements)
    : m_movements(std::move(movements)) {
    for (const motion::ProtocolMovement& movement : m_movements) {
        const auto name = motion::angleChannelInfo(movement.channel).name;
        m_steps.push_back(
            {QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size())), {}, {}});
    }
}

std::optional<int> ProtocolRun::currentStep() const {
    if (m_current < 0 || m_finished) {
        return std::nullopt;
    }
    return m_current;
}

void ProtocolRun::start(double timeS) {
    for (storage::ProtocolStep& step : m_steps) {
        step.startS.reset();
        step.endS.reset();
    }
    m_finished = m_steps.empty();
    m_current = m_steps.empty() ? -1 : 0;
    if (!m_steps.empty()) {
        m_steps.front().startS = timeS;
    }
}

bool ProtocolRun::next(double timeS) {
    const auto current = currentStep();
    if (!current) {
        return false;
    }
    storage::ProtocolStep& step = m_steps[static_cast<std::size_t>(*current)];
    step.endS = std::max(timeS, step.startS.value_or(timeS));
    if (*current + 1 >= stepCount()) {
        m_finished = true;
        return true;
    }
    m_current = *current + 1;
    m_steps[static_cast<std::size_t>(m_current)].startS = *step.endS;
    m_steps[static_cast<std::size_t>(m_current)].endS.reset();
    return true;
}

bool ProtocolRun::previous(double timeS) {
    if (m_current < 0) {
        return false;
    }
    int again = m_current - 1;
    if (m_finished) {
        again = m_current; // the last step, done, is performed again
        m_finished = false;
    } else {
        if (again < 0) {
            return false;
        }
        m_steps[static_cast<std::size_t>(m_current)].startS.reset();
        m_steps[static_cast<std::size_t>(m_current)].endS.reset();
    }
    m_current = again;
    m_steps[static_cast<std::size_t>(again)].startS = timeS;
    m_steps[static_cast<std::size_t>(again)].endS.reset();
    return true;
}

void ProtocolRun::setCurrentStartS(double timeS) {
    const auto current = currentStep();
    if (!current) {
        return;
    }
    storage::ProtocolStep& step = m_steps[static_cast<std::size_t>(*current)];
    step.startS = std::max(step.startS.value_or(timeS), timeS);
}

void ProtocolRun::finish(double timeS) {
    if (const auto current = currentStep()) {
        storage::ProtocolStep& step = m_steps[static_cast<std::size_t>(*current)];
        step.endS = std::max(timeS, step.startS.value_or(timeS));
        m_finished = true;
    }
}

std::vector<storage::ProtocolStep> ProtocolRun::steps() const {
    return m_steps;
}

} // namespace rehab::session
