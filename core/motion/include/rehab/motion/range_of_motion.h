// The range of motion reached in a recording, per angle channel, against the Table 1 limits.
#pragma once

#include "rehab/motion/joint_angles.h"

#include <array>
#include <cstdint>

namespace rehab::motion {

struct RangeSummary {
    AngleChannel channel = AngleChannel::ElbowLFlexion;
    std::int64_t sampleCount = 0;
    double minRad = 0.0;
    double maxRad = 0.0;
    double rangeRad() const { return sampleCount > 0 ? maxRad - minRad : 0.0; }
    /// The share of the joint's Table 1 range that the recorded range covers, 0-1 (may exceed 1 when
    /// the subject goes past the limits).
    double shareOfNormalRange() const;
    /// Samples outside the Table 1 limits.
    std::int64_t outOfRangeCount = 0;
};

/// Accumulates minimum, maximum and out-of-range counts of every angle channel; allocation-free.
class RangeAccumulator {
public:
    RangeAccumulator();
    void reset();
    void add(const AngleValues& anglesRad);
    const RangeSummary& summary(AngleChannel c) const { return m_summary[index(c)]; }
    const std::array<RangeSummary, kAngleChannelCount>& summaries() const { return m_summary; }

private:
    std::array<RangeSummary, kAngleChannelCount> m_summary;
};

} // namespace rehab::motion
