// The hand-over of decoded samples from the acquisition thread to the pipeline thread: a
// single-producer single-consumer ring of motion::NodeSample, allocated once when the session
// starts, without locks. The producer copies each batch in and wakes the consumer only when the
// ring goes from idle to holding samples (one eventfd write, no allocation); a batch that does not
// fit is dropped sample by sample and counted, never silently.
#pragma once

#include "rehab/motion/imu_sample.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace rehab::session {

class SampleQueue {
public:
    /// Room for at least `minCapacity` samples (rounded up to a power of two).
    explicit SampleQueue(std::size_t minCapacity);
    ~SampleQueue();
    SampleQueue(const SampleQueue&) = delete;
    SampleQueue& operator=(const SampleQueue&) = delete;

    /// The capacity a session needs: `seconds` of `nodeCount` nodes (at least 16) at `rateHz`,
    /// and never less than 4096 samples.
    static std::size_t capacityFor(std::size_t nodeCount, double rateHz, double seconds = 4.0);

    std::size_t capacity() const { return m_slots.size(); }

    // Producer (one thread at a time: the acquisition thread) -------------------------------------
    /// Appends the samples in order; those that do not fit are dropped and counted
    /// (overflowCount()). Wakes the consumer if it was idle. Allocates nothing.
    void push(std::span<const motion::NodeSample> samples);

    // Consumer (the pipeline thread)
    // ---------------------------------------------------------------
    /// Readable (an eventfd) while the consumer has been woken and not acknowledged it; a
    /// QSocketNotifier on the consumer's thread watches it. -1 if the descriptor could not be made
    /// (the consumer then has to poll drain()).
    int wakeDescriptor() const { return m_wakeFd; }
    /// Called first when woken: clears the descriptor and re-arms the wake-up, so that samples
    /// pushed from now on wake the consumer again.
    void acknowledgeWake();
    /// Calls visit(const motion::NodeSample&) for every queued sample, oldest first, and frees
    /// their slots; returns how many.
    template <typename Visit>
    std::size_t drain(Visit&& visit) {
        const std::size_t head = m_head.load(std::memory_order_relaxed);
        const std::size_t tail = m_tail.load(std::memory_order_seq_cst);
        for (std::size_t i = head; i != tail; ++i) {
            visit(static_cast<const motion::NodeSample&>(m_slots[i & m_mask]));
        }
        m_head.store(tail, std::memory_order_release);
        return tail - head;
    }
    bool empty() const {
        return m_head.load(std::memory_order_acquire) == m_tail.load(std::memory_order_acquire);
    }

    /// Samples dropped because the ring was full, since the queue was made (any thread).
    std::uint64_t overflowCount() const { return m_overflow.load(std::memory_order_relaxed); }

private:
    void wake();

    std::vector<motion::NodeSample> m_slots;
    std::size_t m_mask = 0;
    // Positions count samples for ever (they wrap at 2^64); the slot is position & mask.
    alignas(64) std::atomic<std::size_t> m_head{0}; ///< next to read, written by the consumer
    alignas(64) std::atomic<std::size_t> m_tail{0}; ///< next to write, written by the producer
    alignas(64) std::atomic<bool> m_wakePending{false};
    std::atomic<std::uint64_t> m_overflow{0};
    int m_wakeFd = -1;
};

} // namespace rehab::session
