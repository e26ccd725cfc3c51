// Range-of-motion bookkeeping per angle channel against the normal ranges (or a clinician's), and
// the clinical summary with its repetition count.
#include "rehab/motion/range_of_motion.h"

#include "rehab/motion/normative_ranges.h"
#include "rehab/motion/units.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rehab::motion {

AngleSummary AngleSummary::of(AngleChannel c) {
    AngleSummary s;
    s.channel = c;
    return s;
}

AngleSummary AngleSummary::named(std::string_view name) {
    AngleSummary s;
    s.channel = angleChannelFromName(name);
    if (!s.channel) {
        s.otherChannelName = std::string(name);
    }
    return s;
}

std::string_view AngleSummary::channelName() const {
    return channel ? angleChannelInfo(*channel).name : std::string_view(otherChannelName);
}

std::optional<double> AngleSummary::minDeg() const {
    return measured() ? std::optional<double>(radToDeg(minRad)) : std::nullopt;
}

std::optional<double> AngleSummary::maxDeg() const {
    return measured() ? std::optional<double>(radToDeg(maxRad)) : std::nullopt;
}

double AngleSummary::rangeDeg() const {
    return measured() ? radToDeg(maxRad) - radToDeg(minRad) : 0.0;
}

std::optional<double> shareOfRange(const AngleSummary& summary, const AngleLimit& limit) {
    const double widthRad = limit.maxRad - limit.minRad;
    if (!summary.measured() || !(widthRad > 0.0)) {
        return std::nullopt;
    }
    return summary.rangeRad() / widthRad;
}

std::optional<double> AngleSummary::shareOfNormalRange() const {
    if (!channel) {
        return std::nullopt; // no published range of a channel this program does not know
    }
    return shareOfRange(*this, normativeRange(*channel).normal);
}

RangeAccumulator::RangeAccumulator(const AngleLimits& limits)
    : m_limits(limits) {
    reset();
}

void RangeAccumulator::reset() {
    for (std::size_t i = 0; i < kAngleChannelCount; ++i) {
        m_summary[i] = AngleSummary::of(static_cast<AngleChannel>(i));
    }
}

void RangeAccumulator::add(const AngleValues& anglesRad) {
    for (std::size_t i = 0; i < kAngleChannelCount; ++i) {
        const double angleRad = anglesRad[i];
        // A dropped or diverged sample must not poison the extremes of a whole recording.
        if (!std::isfinite(angleRad)) {
            continue;
        }
        AngleSummary& s = m_summary[i];
        if (s.sampleCount == 0) {
            s.minRad = angleRad;
            s.maxRad = angleRad;
        } else {
            s.minRad = std::min(s.minRad, angleRad);
            s.maxRad = std::max(s.maxRad, angleRad);
        }
        ++s.sampleCount;
        if (isOutOfRange(angleRad, m_limits[i])) {
            ++s.outOfRangeCount;
        }
    }
}

std::vector<Repetition> countRepetitions(std::span<const double> timesS,
                                         std::span<const double> anglesRad,
                                         const RepetitionParams& params) {
    std::vector<Repetition> reps;
    const std::size_t n = std::min(timesS.size(), anglesRad.size());
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    std::size_t first = n;
    for (std::size_t i = 0; i < n; ++i) {
        if (std::isfinite(anglesRad[i])) {
            lo = std::min(lo, anglesRad[i]);
            hi = std::max(hi, anglesRad[i]);
            first = std::min(first, i);
        }
    }
    if (first == n || hi - lo < params.minRangeRad) {
        return reps;
    }
    // Distance from the rest end, 0 at rest, 1 at the far end of the movement.
    const bool restAtLow = anglesRad[first] - lo <= hi - anglesRad[first];
    auto excursion = [&](double a) {
        return (restAtLow ? a - lo : hi - a) / (hi - lo);
    };

    bool inMovement = false;
    bool reachedFar = false;
    Repetition current;
    // The angle nearest to rest since the last repetition: a repetition's range runs from there.
    double restAngle = anglesRad[first];
    for (std::size_t i = first; i < n; ++i) {
        const double a = anglesRad[i];
        if (!std::isfinite(a)) {
            continue;
        }
        const double e = excursion(a);
        if (!inMovement) {
            if (excursion(a) < excursion(restAngle)) {
                restAngle = a;
            }
            if (e > params.enterShare) {
                inMovement = true;
                reachedFar = false;
                // The movement began at the last sample inside the rest band.
                current = Repetition{timesS[i > first ? i - 1 : i], 0.0, std::min(a, restAngle),
                                     std::max(a, restAngle)};
            }
            continue;
        }
        current.minRad = std::min(current.minRad, a);
        current.maxRad = std::max(current.maxRad, a);
        reachedFar = reachedFar || e >= params.farShare;
        if (e <= params.enterShare) {
            inMovement = false;
            restAngle = a;
            if (reachedFar) {
                current.endS = timesS[i];
                reps.push_back(current);
            }
        }
    }
    return reps;
}

std::array<AngleSummary, kAngleChannelCount>
summarizeAngles(std::span<const double> timesS,
                const std::array<std::vector<double>, kAngleChannelCount>& anglesRad,
                const AngleLimits& limits, const RepetitionParams& params) {
    std::array<AngleSummary, kAngleChannelCount> out;
    for (std::size_t c = 0; c < kAngleChannelCount; ++c) {
        AngleSummary& s = out[c];
        s = AngleSummary::of(static_cast<AngleChannel>(c));
        s.outOfRangeS = 0.0;
        const std::vector<double>& values = anglesRad[c];
        const std::size_t n = std::min(values.size(), timesS.size());
        for (std::size_t i = 0; i < n; ++i) {
            const double a = values[i];
            if (!std::isfinite(a)) {
                continue;
            }
            if (s.sampleCount == 0) {
                s.minRad = a;
                s.maxRad = a;
            }
            s.minRad = std::min(s.minRad, a);
            s.maxRad = std::max(s.maxRad, a);
            ++s.sampleCount;
            if (isOutOfRange(a, limits[c])) {
                if (s.outOfRangeCount == 0) {
                    s.firstOutOfRangeS = timesS[i];
                }
                ++s.outOfRangeCount;
                // Each flagged sample stands for the interval up to the next one.
                if (i + 1 < n) {
                    *s.outOfRangeS += timesS[i + 1] - timesS[i];
                }
            }
        }
        s.repetitions =
            countRepetitions(timesS.first(n), std::span<const double>(values).first(n), params);
    }
    return out;
}

} // namespace rehab::motion
