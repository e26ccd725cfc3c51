// Range-of-motion bookkeeping per angle channel against the activity limits of Table 1.
#include "rehab/motion/range_of_motion.h"

#include <algorithm>
#include <cmath>

namespace rehab::motion {

double RangeSummary::shareOfNormalRange() const {
    const JointInfo& joint = jointInfo(angleChannelInfo(channel).joint);
    return rangeRad() / (joint.limitMaxRad - joint.limitMinRad);
}

RangeAccumulator::RangeAccumulator() {
    reset();
}

void RangeAccumulator::reset() {
    for (std::size_t i = 0; i < kAngleChannelCount; ++i) {
        m_summary[i] = RangeSummary{};
        m_summary[i].channel = static_cast<AngleChannel>(i);
    }
}

void RangeAccumulator::add(const AngleValues& anglesRad) {
    for (std::size_t i = 0; i < kAngleChannelCount; ++i) {
        const double angleRad = anglesRad[i];
        // A dropped or diverged sample must not poison the extremes of a whole recording.
        if (!std::isfinite(angleRad)) {
            continue;
        }
        RangeSummary& s = m_summary[i];
        if (s.sampleCount == 0) {
            s.minRad = angleRad;
            s.maxRad = angleRad;
        } else {
            s.minRad = std::min(s.minRad, angleRad);
            s.maxRad = std::max(s.maxRad, angleRad);
        }
        ++s.sampleCount;
        const JointInfo& joint = jointInfo(angleChannelInfo(s.channel).joint);
        if (angleRad < joint.limitMinRad || angleRad > joint.limitMaxRad) {
            ++s.outOfRangeCount;
        }
    }
}

} // namespace rehab::motion
