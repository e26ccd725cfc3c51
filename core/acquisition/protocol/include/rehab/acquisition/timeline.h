// The timeline: puts the samples of every node on one session clock. Each node counts its samples
// (a 16-bit sequence number) and stamps them with its own clock (32-bit microseconds); both wrap,
// the clocks drift apart, and the radio loses, delays, repeats and reorders packets. The timeline
// unwraps the counters, estimates each node's clock offset and drift against the arrival clock,
// releases samples in order, drops duplicates and late arrivals, fills short gaps (marked as
// interpolated) and marks long ones. Plain computation, no Qt: every source (Bluetooth, the
// simulated suit) runs its samples through it. docs/protocol.md, "Timeline", says why.
#pragma once

#include "rehab/acquisition/node_protocol.h"
#include "rehab/motion/imu_sample.h"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace rehab::acquisition {

struct TimelineConfig {
    double sampleRateHz = 100.0;
    /// Gaps up to this long are filled by interpolation and marked; longer ones stay gaps.
    double maxFillGapS = 0.050;
    /// How long a hole in the sequence waits for a late packet before it is declared a gap. It
    /// bounds the extra latency of a lost packet, not of the normal in-order case (which is
    /// released at once).
    double reorderWindowS = 0.060;
    /// The clock fit keeps the lowest (least delayed) arrival of each block of this length...
    double clockBlockS = 0.5;
    /// ...over this much history.
    double clockWindowS = 30.0;
};

/// The estimated relation of a node's clock to the session clock:
/// sessionUs = nodeUs + offsetUs + driftPpm * 1e-6 * (nodeUs - referenceNodeUs).
struct ClockEstimate {
    double offsetUs = 0.0;
    double driftPpm = 0.0;
    double referenceNodeUs = 0.0;
    int blocks = 0; ///< how many blocks the fit used (0: the first packets only)
};

struct NodeTimelineStats {
    std::uint64_t received = 0;     ///< samples accepted (not duplicate, not late)
    std::uint64_t released = 0;     ///< measured samples delivered
    std::uint64_t interpolated = 0; ///< samples filled into short gaps
    std::uint64_t missing = 0;      ///< samples never received (filled or not)
    std::uint64_t longGaps = 0;     ///< gaps too long to fill
    protocol::DropCounters drops;   ///< duplicates and late samples

    /// Lost / expected over the node's life so far, 0..1.
    double lossFraction() const;
};

/// One node's timeline. Allocation-free after construction.
class NodeTimeline {
public:
    NodeTimeline(motion::NodeId nodeId, TimelineConfig config);

    motion::NodeId nodeId() const { return m_nodeId; }
    double periodUs() const { return m_periodUs; }

    /// One received sample; `arrivalUs` is the session clock when its bytes arrived. Samples
    /// that are due (this one, and any waiting behind it) are appended to `out` in order.
    void push(std::uint16_t sequence, std::uint32_t timestampUs, const motion::ImuSample& reading,
              std::int64_t arrivalUs, std::vector<motion::NodeSample>& out);
    /// Declares the holes that waited longer than the reorder window at `nowUs` and releases
    /// what follows them. Call it regularly (a source does on every batch and on a timer).
    void advance(std::int64_t nowUs, std::vector<motion::NodeSample>& out);

    const NodeTimelineStats& stats() const { return m_stats; }
    ClockEstimate clock() const { return m_clock; }
    /// The session time (us) of a node timestamp (already unwrapped), with the current estimate.
    double sessionUsOf(double nodeUs) const;

private:
    struct Pending {
        std::int64_t sequence = 0;
        double nodeUs = 0.0;
        std::int64_t arrivalUs = 0;
        motion::ImuSample reading;
    };
    struct Block {
        double nodeUs = 0.0;  ///< node time of the least delayed sample of the block
        double delayUs = 0.0; ///< arrival - node time of that sample
    };

    void observeClock(double nodeUs, std::int64_t arrivalUs);
    void refit();
    void release(const Pending& p, bool interpolated, bool afterGap,
                 std::vector<motion::NodeSample>& out);
    void releaseConsecutive(std::vector<motion::NodeSample>& out);
    void closeFirstHole(std::vector<motion::NodeSample>& out);
    bool wasDelivered(std::int64_t sequence) const;

    motion::NodeId m_nodeId;
    TimelineConfig m_config;
    double m_periodUs;
    std::size_t m_maxPending;

    bool m_started = false;
    std::int64_t m_lastSeq = 0; ///< unwrapped sequence of the most recent arrival
    double m_lastNodeUs = 0.0;  ///< unwrapped timestamp of the most recent arrival
    std::uint32_t m_lastRawTs = 0;
    std::int64_t m_nextSeq = 0; ///< the next sequence to release
    std::optional<Pending> m_lastReleased;
    double m_lastSessionUs = -1e300;
    bool m_afterGapNext = false;    ///< the node restarted: its next sample follows a gap
    std::vector<Pending> m_pending; ///< sorted by sequence, capacity fixed at construction
    std::array<std::int64_t, 512> m_delivered{}; ///< ring: sequence delivered in slot seq % 512

    std::vector<Block> m_blocks; ///< ring of closed blocks (capacity fixed)
    std::size_t m_blockHead = 0;
    std::size_t m_blockCount = 0;
    std::optional<Block> m_currentBlock;
    double m_currentBlockStartUs = 0.0;
    ClockEstimate m_clock;

    NodeTimelineStats m_stats;
};

/// The timelines of every node of a source, created as nodes first appear, at most kMaxNodes of
/// them: a stream of made-up node ids (up to 65,535) must not grow memory and work without bound.
/// Samples of ids beyond that are dropped and counted.
class Timeline {
public:
    explicit Timeline(TimelineConfig config);

    const TimelineConfig& config() const { return m_config; }
    /// Gives a node its own sampling rate (a device family with a fixed rate, such as the Movella
    /// DOT's 60 Hz), before its first sample; the others keep the configured one. False if the
    /// node already has a timeline at another rate, or kMaxNodes exist.
    bool addNode(motion::NodeId nodeId, double sampleRateHz);
    void push(motion::NodeId nodeId, std::uint16_t sequence, std::uint32_t timestampUs,
              const motion::ImuSample& reading, std::int64_t arrivalUs,
              std::vector<motion::NodeSample>& out);
    void advance(std::int64_t nowUs, std::vector<motion::NodeSample>& out);

    const NodeTimeline* node(motion::NodeId id) const;
    const std::vector<NodeTimeline>& nodes() const { return m_nodes; }
    /// Samples dropped because kMaxNodes timelines existed already when their node first sent.
    std::uint64_t refusedSamples() const { return m_refusedSamples; }

    static constexpr std::size_t kMaxNodes = 64;

private:
    NodeTimeline* nodeFor(motion::NodeId id);
    TimelineConfig m_config;
    std::vector<NodeTimeline> m_nodes;
    std::uint64_t m_refusedSamples = 0;
};

} // namespace rehab::acquisition
