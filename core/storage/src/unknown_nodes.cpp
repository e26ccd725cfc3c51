// Refused node ids, counted within a fixed table; see the header.
#include "rehab/storage/unknown_nodes.h"

#include <algorithm>

namespace rehab::storage {

void UnknownNodeTally::setAllowed(std::span<const motion::NodeId> allowedIds) {
    m_allowed.assign(allowedIds.begin(), allowedIds.end());
    std::sort(m_allowed.begin(), m_allowed.end());
    m_allowed.erase(std::unique(m_allowed.begin(), m_allowed.end()), m_allowed.end());
    m_entryCount = 0;
    m_untrackedSamples = 0;
}

bool UnknownNodeTally::isAllowed(motion::NodeId id) const {
    return m_allowed.empty() || std::binary_search(m_allowed.begin(), m_allowed.end(), id);
}

bool UnknownNodeTally::note(motion::NodeId id) {
    for (std::size_t i = 0; i < m_entryCount; ++i) {
        if (m_entries[i].nodeId == id) {
            ++m_entries[i].sampleCount;
            return false;
        }
    }
    if (m_entryCount < kMaxTrackedIds) {
        m_entries[m_entryCount++] = Entry{id, 1};
        return true;
    }
    return m_untrackedSamples++ == 0;
}

std::vector<UnknownNodeTally::Entry> UnknownNodeTally::entries() const {
    return {m_entries.begin(), m_entries.begin() + static_cast<std::ptrdiff_t>(m_entryCount)};
}

std::uint64_t UnknownNodeTally::refusedSampleCount() const {
    std::uint64_t total = m_untrackedSamples;
    for (std::size_t i = 0; i < m_entryCount; ++i)
        total += m_entries[i].sampleCount;
    return total;
}

} // namespace rehab::storage
