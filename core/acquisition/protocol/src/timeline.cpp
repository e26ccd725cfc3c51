// The timeline: counter unwrapping, clock fit, reordering, gap filling and marking.
#include "rehab/acquisition/timeline.h"

#include <algorithm>
#include <cmath>

namespace rehab::acquisition {

namespace {
constexpr std::size_t kDeliveredRing = 512;
/// A sequence this far behind what was released can only mean the node restarted its counters.
constexpr std::int64_t kRestartSequenceJump = 4096;
constexpr std::int32_t kRestartTimeJumpUs = 2'000'000;

/// The ring slot of an unwrapped sequence; unwrapping can go below zero (a packet older than the
/// first one), so the remainder is taken towards the positive side.
std::size_t deliveredSlot(std::int64_t sequence) {
    constexpr auto n = static_cast<std::int64_t>(kDeliveredRing);
    return static_cast<std::size_t>(((sequence % n) + n) % n);
}
} // namespace

double NodeTimelineStats::lossFraction() const {
    const std::uint64_t expected = released + missing;
    return expected == 0 ? 0.0 : static_cast<double>(missing) / static_cast<double>(expected);
}

NodeTimeline::NodeTimeline(motion::NodeId nodeId, TimelineConfig config)
    : m_nodeId(nodeId)
    , m_config(config)
    , m_periodUs(1e6 / config.sampleRateHz) {
    // Room for every sample of one reorder window at the highest rate, and then some.
    m_maxPending = static_cast<std::size_t>(
                       std::ceil(config.reorderWindowS * std::max(config.sampleRateHz, 1.0))) +
                   16;
    m_pending.reserve(m_maxPending + 1);
    m_delivered.fill(-1);
    const auto blocks =
        static_cast<std::size_t>(std::ceil(config.clockWindowS / config.clockBlockS)) + 1;
    m_blocks.resize(std::max<std::size_t>(blocks, 2));
}

double NodeTimeline::sessionUsOf(double nodeUs) const {
    return nodeUs + m_clock.offsetUs + m_clock.driftPpm * 1e-6 * (nodeUs - m_clock.referenceNodeUs);
}

bool NodeTimeline::wasDelivered(std::int64_t sequence) const {
    return m_delivered[deliveredSlot(sequence)] == sequence;
}

void NodeTimeline::observeClock(double nodeUs, std::int64_t arrivalUs) {
    const double delayUs = static_cast<double>(arrivalUs) - nodeUs;
    const double blockUs = m_config.clockBlockS * 1e6;
    if (!m_currentBlock) {
        m_currentBlock = Block{nodeUs, delayUs};
        m_currentBlockStartUs = nodeUs;
    } else if (nodeUs - m_currentBlockStartUs >= blockUs) {
        m_blocks[m_blockHead] = *m_currentBlock;
        m_blockHead = (m_blockHead + 1) % m_blocks.size();
        m_blockCount = std::min(m_blockCount + 1, m_blocks.size());
        m_currentBlock = Block{nodeUs, delayUs};
        m_currentBlockStartUs = nodeUs;
        refit();
        return;
    } else if (delayUs < m_currentBlock->delayUs) {
        m_currentBlock = Block{nodeUs, delayUs};
    }
    if (m_blockCount < 2) {
        refit();
    }
}

void NodeTimeline::refit() {
    if (m_blockCount < 2) {
        // Too little history for a drift: the least delayed arrival so far gives the offset.
        double best = m_currentBlock ? m_currentBlock->delayUs : 0.0;
        for (std::size_t i = 0; i < m_blockCount; ++i) {
            best = std::min(best, m_blocks[i].delayUs);
        }
        m_clock = ClockEstimate{best, 0.0, 0.0, 0};
        return;
    }
    // Least squares line through the block minima (the arrival delays only ever add to the
    // node time, so the lower envelope follows the clocks, not the radio), then once more
    // without the blocks far above the line (a burst of congestion lifts a whole block).
    const auto fit = [this](double maxResidualUs, ClockEstimate& est) {
        double sumX = 0.0;
        double sumY = 0.0;
        int n = 0;
        const auto use = [&](const Block& b) {
            if (est.blocks == 0) {
                return true;
            }
            const double predicted =
                est.offsetUs + est.driftPpm * 1e-6 * (b.nodeUs - est.referenceNodeUs);
            return b.delayUs - predicted <= maxResidualUs;
        };
        for (std::size_t i = 0; i < m_blockCount; ++i) {
            if (use(m_blocks[i])) {
                sumX += m_blocks[i].nodeUs;
                sumY += m_blocks[i].delayUs;
                ++n;
            }
        }
        if (n < 2) {
            return;
        }
        const double meanX = sumX / n;
        const double meanY = sumY / n;
        double sxx = 0.0;
        double sxy = 0.0;
        for (std::size_t i = 0; i < m_blockCount; ++i) {
            if (use(m_blocks[i])) {
                const double dx = m_blocks[i].nodeUs - meanX;
                sxx += dx * dx;
                sxy += dx * (m_blocks[i].delayUs - meanY);
            }
        }
        const double slope = sxx > 0.0 ? sxy / sxx : 0.0;
        est = ClockEstimate{meanY, slope * 1e6, meanX, n};
    };
    ClockEstimate est;
    fit(0.0, est);
    // Residuals above 1 ms: far beyond the scatter of block minima (a few hundred us with 20 ms
    // of jitter), so only congested blocks are left out.
    ClockEstimate robust = est;
    fit(1000.0, robust);
    m_clock = robust;
}

void NodeTimeline::push(std::uint16_t sequence, std::uint32_t timestampUs,
                        const motion::ImuSample& reading, std::int64_t arrivalUs,
                        std::vector<motion::NodeSample>& out) {
    std::int64_t seq = sequence;
    double nodeUs = timestampUs;
    if (m_started) {
        // Unwrap the timestamp (modulo 2^32) against the newest sample, then the sequence
        // (modulo 2^16) against the count of periods that passed: a gap longer than 32768
        // samples is still unwrapped right.
        const auto dts = static_cast<std::int32_t>(timestampUs - m_lastRawTs);
        nodeUs = m_lastNodeUs + dts;
        const auto expectedDelta = static_cast<std::int64_t>(std::llround(dts / m_periodUs));
        const std::int64_t predicted = m_lastSeq + expectedDelta;
        const auto diff = static_cast<std::int16_t>(
            static_cast<std::uint16_t>(sequence - static_cast<std::uint16_t>(predicted & 0xFFFF)));
        seq = predicted + diff;
        // Time going back by more than the reorder window could explain, or the counter far behind
        // what was released, can only mean the node restarted.
        if (seq + kRestartSequenceJump < m_nextSeq || dts < -kRestartTimeJumpUs) {
            // The node restarted (power cycle): a new clock and new counters. What waited is
            // released, and the next sample starts after a gap.
            while (!m_pending.empty()) {
                closeFirstHole(out);
            }
            m_started = false;
            m_blockCount = 0;
            m_blockHead = 0;
            m_currentBlock.reset();
            m_lastReleased.reset();
            m_afterGapNext = true;
            push(sequence, timestampUs, reading, arrivalUs, out);
            return;
        }
    } else {
        m_started = true;
        m_lastSeq = seq;
        m_lastNodeUs = nodeUs;
        m_lastRawTs = timestampUs;
        m_nextSeq = seq;
    }
    if (seq > m_lastSeq) {
        m_lastSeq = seq;
        m_lastNodeUs = nodeUs;
        m_lastRawTs = timestampUs;
    }

    if (seq < m_nextSeq) {
        m_stats.drops.add(wasDelivered(seq) ? protocol::DropReason::DuplicateSample
                                            : protocol::DropReason::LateSample);
        advance(arrivalUs, out);
        return;
    }
    const auto at =
        std::lower_bound(m_pending.begin(), m_pending.end(), seq,
                         [](const Pending& p, std::int64_t s) { return p.sequence < s; });
    if (at != m_pending.end() && at->sequence == seq) {
        m_stats.drops.add(protocol::DropReason::DuplicateSample);
        advance(arrivalUs, out);
        return;
    }
    ++m_stats.received;
    observeClock(nodeUs, arrivalUs);
    m_pending.insert(at, Pending{seq, nodeUs, arrivalUs, reading});
    releaseConsecutive(out);
    while (m_pending.size() > m_maxPending) {
        closeFirstHole(out);
    }
    advance(arrivalUs, out);
}

void NodeTimeline::advance(std::int64_t nowUs, std::vector<motion::NodeSample>& out) {
    const double windowUs = m_config.reorderWindowS * 1e6;
    while (!m_pending.empty() &&
           static_cast<double>(nowUs - m_pending.front().arrivalUs) > windowUs) {
        closeFirstHole(out);
    }
}

void NodeTimeline::releaseConsecutive(std::vector<motion::NodeSample>& out) {
    std::size_t n = 0;
    while (n < m_pending.size() && m_pending[n].sequence == m_nextSeq) {
        release(m_pending[n], false, false, out);
        ++n;
    }
    m_pending.erase(m_pending.begin(), m_pending.begin() + static_cast<std::ptrdiff_t>(n));
}

void NodeTimeline::closeFirstHole(std::vector<motion::NodeSample>& out) {
    const Pending next = m_pending.front();
    m_pending.erase(m_pending.begin());
    const std::int64_t missing = next.sequence - m_nextSeq;
    if (missing > 0) {
        m_stats.missing += static_cast<std::uint64_t>(missing);
    }
    const bool fill = missing > 0 && m_lastReleased &&
                      static_cast<double>(missing) * m_periodUs <= m_config.maxFillGapS * 1e6 + 1.0;
    if (fill) {
        // Linear interpolation of the readings between the samples either side of the gap.
        // Integrating a linearly interpolated angular rate turns the orientation along the
        // short arc between the two ends, as a slerp would, and keeps the filter's input
        // regular; docs/protocol.md says why the raw readings and not the orientation.
        const Pending& before = *m_lastReleased;
        for (std::int64_t k = 1; k <= missing; ++k) {
            const double f = static_cast<double>(k) / static_cast<double>(missing + 1);
            Pending p;
            p.sequence = m_nextSeq;
            p.nodeUs = before.nodeUs + f * (next.nodeUs - before.nodeUs);
            p.reading.gyrRadPerS =
                (1.0 - f) * before.reading.gyrRadPerS + f * next.reading.gyrRadPerS;
            p.reading.accMPerS2 = (1.0 - f) * before.reading.accMPerS2 + f * next.reading.accMPerS2;
            p.reading.magMicroT = (1.0 - f) * before.reading.magMicroT + f * next.reading.magMicroT;
            release(p, true, false, out);
            ++m_stats.interpolated;
        }
        release(next, false, false, out);
    } else {
        if (missing > 0) {
            ++m_stats.longGaps;
        }
        release(next, false, missing > 0, out);
    }
    releaseConsecutive(out);
}

void NodeTimeline::release(const Pending& p, bool interpolated, bool afterGap,
                           std::vector<motion::NodeSample>& out) {
    double us = std::round(sessionUsOf(p.nodeUs));
    // Never backwards for a node: a refined clock estimate may pull a sample slightly earlier.
    if (us <= m_lastSessionUs) {
        us = m_lastSessionUs + 1.0;
    }
    m_lastSessionUs = us;
    motion::NodeSample s;
    s.nodeId = m_nodeId;
    s.sample = p.reading;
    s.sample.timeS = us * 1e-6;
    s.interpolated = interpolated;
    s.afterGap = afterGap || (m_afterGapNext && !interpolated);
    if (!interpolated) {
        m_afterGapNext = false;
        m_delivered[deliveredSlot(p.sequence)] = p.sequence;
        m_lastReleased = p;
        ++m_stats.released;
    }
    out.push_back(s);
    m_nextSeq = p.sequence + 1;
}

Timeline::Timeline(TimelineConfig config)
    : m_config(config) {}

NodeTimeline* Timeline::nodeFor(motion::NodeId id) {
    for (auto& node : m_nodes) {
        if (node.nodeId() == id) {
            return &node;
        }
    }
    if (m_nodes.size() >= kMaxNodes) {
        return nullptr;
    }
    m_nodes.emplace_back(id, m_config);
    return &m_nodes.back();
}

bool Timeline::addNode(motion::NodeId nodeId, double sampleRateHz) {
    if (const NodeTimeline* existing = node(nodeId)) {
        return existing->periodUs() == 1e6 / sampleRateHz;
    }
    if (m_nodes.size() >= kMaxNodes || !(sampleRateHz > 0.0)) {
        return false;
    }
    TimelineConfig config = m_config;
    config.sampleRateHz = sampleRateHz;
    m_nodes.emplace_back(nodeId, config);
    return true;
}

const NodeTimeline* Timeline::node(motion::NodeId id) const {
    for (const auto& node : m_nodes) {
        if (node.nodeId() == id) {
            return &node;
        }
    }
    return nullptr;
}

void Timeline::push(motion::NodeId nodeId, std::uint16_t sequence, std::uint32_t timestampUs,
                    const motion::ImuSample& reading, std::int64_t arrivalUs,
                    std::vector<motion::NodeSample>& out) {
    if (NodeTimeline* node = nodeFor(nodeId)) {
        node->push(sequence, timestampUs, reading, arrivalUs, out);
    } else {
        ++m_refusedSamples;
    }
}

void Timeline::advance(std::int64_t nowUs, std::vector<motion::NodeSample>& out) {
    for (auto& node : m_nodes) {
        node.advance(nowUs, out);
    }
}

} // namespace rehab::acquisition
