// Samples of node ids that a session's setup does not declare (issue 18, item 6): refused, and
// counted per id for the first kMaxTrackedIds ids seen and together beyond that, so that a stream
// of made-up ids (up to 65,534) grows neither memory nor work. Used by RecordingWriter (what is
// stored) and SessionController (what the window says). Not thread-safe: its owner locks.
#pragma once

#include "rehab/motion/imu_sample.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace rehab::storage {

class UnknownNodeTally {
public:
    /// Ids counted one by one; a real suit has at most 17 nodes, so more than this many strangers
    /// say "interference or an attack", not "which one".
    static constexpr std::size_t kMaxTrackedIds = 16;

    struct Entry {
        motion::NodeId nodeId = 0;
        std::uint64_t sampleCount = 0;
    };

    /// The ids a session accepts; an empty setup accepts every id (a session without a declared
    /// setup, as tools and tests write). Forgets what was counted.
    void setAllowed(std::span<const motion::NodeId> allowedIds);
    bool isAllowed(motion::NodeId id) const;

    /// Counts one refused sample of `id`. True the first time an id is counted (one by one, or
    /// the first id past kMaxTrackedIds): the moment to tell the user.
    bool note(motion::NodeId id);

    /// The ids counted one by one, in the order first seen.
    std::vector<Entry> entries() const;
    /// Refused samples of ids past the first kMaxTrackedIds.
    std::uint64_t untrackedSampleCount() const { return m_untrackedSamples; }
    std::uint64_t refusedSampleCount() const;

private:
    std::vector<motion::NodeId> m_allowed; // sorted
    std::array<Entry, kMaxTrackedIds> m_entries{};
    std::size_t m_entryCount = 0;
    std::uint64_t m_untrackedSamples = 0;
};

} // namespace rehab::storage
