// The summary of one angle over a recording (AngleSummary): extremes, share of the normal range,
// out-of-range samples and time, and the repetitions of the exercise counted from each angle's
// cycles; the live accumulator of it and the offline summary of a whole recording.
#pragma once

#include "rehab/motion/clinical_angles.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rehab::motion {

/// One repetition of an exercise: the angle left its rest level, went to the far end of its
/// movement and came back. It lasts from leaving the rest band to coming back into it; its range
/// runs from the angle nearest to rest before it to its far extreme.
struct Repetition {
    double startS = 0.0;
    double endS = 0.0;
    double minRad = 0.0;
    double maxRad = 0.0;
    double durationS() const { return endS - startS; }
    double rangeRad() const { return maxRad - minRad; }
};

struct RepetitionParams {
    /// An angle whose whole range stays below this has no repetitions (noise, posture sway).
    double minRangeRad = 10.0 * 3.14159265358979323846 / 180.0;
    /// Hysteresis band, as shares of the angle's range in the recording: a repetition starts when
    /// the angle leaves the rest end by more than `enterShare` of the range and counts once it gets
    /// beyond `farShare`; it ends when the angle is back within `enterShare` of the rest end.
    double enterShare = 0.25;
    double farShare = 0.65;
};

/// Counts the repetitions of one angle (sampled at timesS, radians). The rest end of the movement
/// is the end of the range nearer to where the angle starts. Non-finite samples are skipped.
std::vector<Repetition> countRepetitions(std::span<const double> timesS,
                                         std::span<const double> anglesRad,
                                         const RepetitionParams& params = {});

/// The summary of one angle over a recording (or a stretch of one): its extremes, the samples
/// outside its limits and, counted offline, the repetitions. The one type for this idea from the
/// estimator through storage, Compare, the report and the exports (issue 21 item 4).
///
/// A channel is named by `channel` where this program knows it; a channel it does not know (a
/// newer body model's, read back from storage) keeps its text name in `otherChannelName`, so that
/// it is stored, compared and reported like any other, only without a normal range.
struct AngleSummary {
    std::optional<AngleChannel> channel;
    /// The name of a channel this program has no AngleChannel for; empty when `channel` is set.
    std::string otherChannelName;
    std::int64_t sampleCount = 0;
    double minRad = 0.0; ///< valid when measured()
    double maxRad = 0.0; ///< valid when measured()
    /// Samples further than kLimitToleranceRad outside the limits.
    std::int64_t outOfRangeCount = 0;
    /// The time spent outside the limits, seconds; empty where the samples' times (or rate) are
    /// not known (the live accumulator counts samples only).
    std::optional<double> outOfRangeS;
    /// The first out-of-range sample's time; empty when none is, or their times are not known.
    std::optional<double> firstOutOfRangeS;
    /// The repetitions counted over the whole recording (summarizeAngles); empty otherwise.
    std::vector<Repetition> repetitions;

    /// A summary of a known channel with nothing measured yet.
    static AngleSummary of(AngleChannel c);
    /// A summary of the channel of this text name: `channel` set where the name is known.
    static AngleSummary named(std::string_view name);
    /// The channel's text name, e.g. "elbow_r_flexion": the key storage keeps it under.
    std::string_view channelName() const;

    bool measured() const { return sampleCount > 0; }
    double rangeRad() const { return measured() ? maxRad - minRad : 0.0; }
    /// The peak reached in the channel's positive direction (e.g. flexion), >= 0.
    double peakPositiveRad() const { return measured() ? std::max(maxRad, 0.0) : 0.0; }
    /// The peak reached in the negative direction (e.g. extension), as a positive number.
    double peakNegativeRad() const { return measured() ? std::max(-minRad, 0.0) : 0.0; }
    /// The extremes and the range in degrees, for the layers that store and show degrees; empty
    /// (range 0) when nothing was measured.
    std::optional<double> minDeg() const;
    std::optional<double> maxDeg() const;
    double rangeDeg() const;
    /// The share of the channel's published normal arc (normativeRange(), AAOS) that the recorded
    /// range covers, 0-1 (above 1 past the normal range): shareOfRange() of the normal range.
    /// Every layer takes the share from here.
    std::optional<double> shareOfNormalRange() const;
};

/// The recorded range of `summary` as a share of the arc of `limit`, 0-1 (above 1 past it); empty
/// when nothing was measured or the arc is not a positive width (a bound not published: NaN).
std::optional<double> shareOfRange(const AngleSummary& summary, const AngleLimit& limit);

/// Accumulates minimum, maximum and out-of-range counts of every angle channel; allocation-free
/// (add() touches numbers only; the summaries' names are the channel table's).
class RangeAccumulator {
public:
    explicit RangeAccumulator(const AngleLimits& limits = defaultAngleLimits());
    void reset();
    void add(const AngleValues& anglesRad);
    const AngleSummary& summary(AngleChannel c) const { return m_summary[index(c)]; }
    const std::array<AngleSummary, kAngleChannelCount>& summaries() const { return m_summary; }

private:
    AngleLimits m_limits;
    std::array<AngleSummary, kAngleChannelCount> m_summary;
};

/// Summarises every channel of a recording: `anglesRad[c]` holds channel c's samples at `timesS`.
std::array<AngleSummary, kAngleChannelCount>
summarizeAngles(std::span<const double> timesS,
                const std::array<std::vector<double>, kAngleChannelCount>& anglesRad,
                const AngleLimits& limits = defaultAngleLimits(),
                const RepetitionParams& params = {});

} // namespace rehab::motion
