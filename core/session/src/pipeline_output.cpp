// The pipeline's one-slot mailbox and angle ring buffer.
#include "rehab/session/pipeline_output.h"

#include <algorithm>

namespace rehab::session {

PipelineOutput::PipelineOutput(std::size_t angleCapacity)
    : m_ring(std::max<std::size_t>(angleCapacity, 1)) {}

void PipelineOutput::publishFrame(const BodyFrame& frame) {
    const std::lock_guard lock(m_frameMutex);
    m_frame = frame;
    m_hasFrame = true;
}

void PipelineOutput::pushAngles(const AngleFrame& sample) {
    const std::lock_guard lock(m_angleMutex);
    m_ring[m_angleEnd % m_ring.size()] = sample;
    ++m_angleEnd;
}

void PipelineOutput::clear() {
    {
        const std::lock_guard lock(m_frameMutex);
        m_hasFrame = false;
    }
    const std::lock_guard lock(m_angleMutex);
    m_angleEnd = 0;
}

std::optional<BodyFrame> PipelineOutput::latestFrame() const {
    const std::lock_guard lock(m_frameMutex);
    if (!m_hasFrame) {
        return std::nullopt;
    }
    return m_frame;
}

std::size_t PipelineOutput::anglesSince(std::uint64_t& cursor, std::vector<AngleFrame>& out) const {
    const std::lock_guard lock(m_angleMutex);
    const std::uint64_t capacity = m_ring.size();
    const std::uint64_t oldest = m_angleEnd > capacity ? m_angleEnd - capacity : 0;
    if (cursor > m_angleEnd) {
        cursor = oldest; // the output was cleared since the reader last looked
    }
    cursor = std::max(cursor, oldest);
    const std::size_t count = static_cast<std::size_t>(m_angleEnd - cursor);
    for (; cursor < m_angleEnd; ++cursor) {
        out.push_back(m_ring[cursor % capacity]);
    }
    return count;
}

std::uint64_t PipelineOutput::angleEndIndex() const {
    const std::lock_guard lock(m_angleMutex);
    return m_angleEnd;
}

} // namespace rehab::session
