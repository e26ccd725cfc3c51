// The acquisition -> pipeline ring: sizing, the producer's copy and the eventfd wake-up.
#include "rehab/session/sample_queue.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <sys/eventfd.h>
#include <unistd.h>

namespace rehab::session {

SampleQueue::SampleQueue(std::size_t minCapacity)
    : m_slots(std::bit_ceil(std::max<std::size_t>(minCapacity, 2)))
    , m_mask(m_slots.size() - 1)
    , m_wakeFd(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {}

SampleQueue::~SampleQueue() {
    if (m_wakeFd >= 0) {
        ::close(m_wakeFd);
    }
}

std::size_t SampleQueue::capacityFor(std::size_t nodeCount, double rateHz, double seconds) {
    const double rate = std::isfinite(rateHz) && rateHz > 0.0 ? rateHz : 100.0;
    const double wanted = static_cast<double>(std::max<std::size_t>(nodeCount, 16)) * rate *
                          std::clamp(seconds, 0.1, 60.0);
    return std::max<std::size_t>(4096, static_cast<std::size_t>(std::ceil(wanted)));
}

void SampleQueue::push(std::span<const motion::NodeSample> samples) {
    if (samples.empty()) {
        return;
    }
    const std::size_t tail = m_tail.load(std::memory_order_relaxed);
    const std::size_t head = m_head.load(std::memory_order_acquire);
    const std::size_t room = m_slots.size() - (tail - head);
    const std::size_t n = std::min(room, samples.size());
    for (std::size_t i = 0; i < n; ++i) {
        m_slots[(tail + i) & m_mask] = samples[i];
    }
    if (n < samples.size()) {
        m_overflow.fetch_add(samples.size() - n, std::memory_order_relaxed);
    }
    if (n == 0) {
        return;
    }
    // seq_cst with the consumer's acknowledgeWake(): either it sees these samples when it drains,
    // or this sees the wake-up re-armed and wakes it again.
    m_tail.store(tail + n, std::memory_order_seq_cst);
    if (!m_wakePending.exchange(true, std::memory_order_seq_cst)) {
        wake();
    }
}

void SampleQueue::wake() {
    if (m_wakeFd >= 0) {
        const std::uint64_t one = 1;
        // Cannot block (EFD_NONBLOCK) and cannot overflow: one write per wake-up, each read.
        [[maybe_unused]] const auto written = ::write(m_wakeFd, &one, sizeof one);
    }
}

void SampleQueue::acknowledgeWake() {
    if (m_wakeFd >= 0) {
        std::uint64_t count = 0;
        [[maybe_unused]] const auto read = ::read(m_wakeFd, &count, sizeof count);
    }
    m_wakePending.store(false, std::memory_order_seq_cst);
}

} // namespace rehab::session
