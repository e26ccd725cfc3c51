// Parser of the normal ranges of motion (resources/normative/rom_normative.txt, compiled in) and
// the check of a clinician's target range against what a joint can do.
#include "rehab/motion/normative_ranges.h"

#include "rehab/motion/normative_ranges_text.h"
#include "rehab/motion/units.h"
#include "text_fields.h"

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

namespace rehab::motion {
namespace {


/// "hip_r_flexion" -> "hip_flexion": the motion a channel measures, without its side.
std::string motionName(std::string_view channelName) {
    std::string name(channelName);
    for (const std::string_view side : {"_l_", "_r_"}) {
        if (const std::size_t at = name.find(side); at != std::string::npos) {
            name.replace(at, side.size(), "_");
            break;
        }
    }
    return name;
}

std::string degreesText(double rad) {
    std::ostringstream out;
    out << std::lround(radToDeg(rad));
    return out.str();
}

class NormativeParser {
public:
    Result<std::array<NormativeRange, kAngleChannelCount>> parse(std::string_view text) {
        std::size_t start = 0;
        while (start < text.size()) {
            const std::size_t end = std::min(text.find('\n', start), text.size());
            ++m_line;
            const std::string_view line = text.substr(start, end - start);
            start = end + 1;
            const std::vector<std::string_view> words = text::wordsOf(line);
            if (words.empty() || words[0].front() == '#') {
                continue;
            }
            if (Result<void> ok = statement(line, words); !ok) {
                return tl::unexpected(ok.error());
            }
        }
        return finish();
    }

private:
    Result<void> error(const std::string& what) const {
        return fail("Normal ranges, line " + std::to_string(m_line) + ": " + what);
    }

    Result<void> statement(std::string_view line, const std::vector<std::string_view>& w) {
        if (w[0] == "normative") {
            if (w.size() != 2 || w[1] != "1") {
                return error("only 'normative 1' is supported.");
            }
            m_versionSeen = true;
            return {};
        }
        if (!m_versionSeen) {
            return error("the file must start with 'normative 1'.");
        }
        if (w[0] == "source" && w.size() >= 3) {
            const std::size_t at = line.find(w[2], line.find(w[1]) + w[1].size());
            m_sources[std::string(w[1])] = std::string(line.substr(at));
            return {};
        }
        if (w[0] == "range") {
            return range(w);
        }
        return error("a line reads 'source <key> <citation>' or 'range <motion> <normal_min> "
                     "<normal_max> <possible_min> <possible_max> <source>'.");
    }

    Result<void> range(const std::vector<std::string_view>& w) {
        if (w.size() != 7) {
            return error("a range line reads 'range <motion> <normal_min> <normal_max> "
                         "<possible_min> <possible_max> <source>'.");
        }
        const std::string motion(w[1]);
        if (m_ranges.count(motion) != 0) {
            return error("motion '" + motion + "' appears twice.");
        }
        auto bound = [](std::string_view s) -> std::optional<double> {
            if (s == "-") {
                return kNaN;
            }
            return text::number(s);
        };
        const std::optional<double> lo = bound(w[2]);
        const std::optional<double> hi = bound(w[3]);
        const std::optional<double> possibleLo = text::number(w[4]);
        const std::optional<double> possibleHi = text::number(w[5]);
        if (!lo || !hi || !possibleLo || !possibleHi) {
            return error("the bounds of '" + motion +
                         "' must be numbers of degrees ('-' for an unpublished normal bound).");
        }
        if (*possibleLo >= *possibleHi || (*lo >= *hi) || *lo < *possibleLo || *hi > *possibleHi) {
            return error("the ranges of '" + motion +
                         "' must have min < max and the normal range inside the possible one.");
        }
        const auto source = m_sources.find(std::string(w[6]));
        if (source == m_sources.end()) {
            return error("unknown source '" + std::string(w[6]) +
                         "' (give it on a 'source' line first).");
        }
        m_ranges[motion] = NormativeRange{{degToRad(*lo), degToRad(*hi)},
                                          {degToRad(*possibleLo), degToRad(*possibleHi)},
                                          source->second};
        return {};
    }

    Result<std::array<NormativeRange, kAngleChannelCount>> finish() const {
        if (!m_versionSeen) {
            return fail("Normal ranges: the text does not start with 'normative 1'.");
        }
        std::array<NormativeRange, kAngleChannelCount> out;
        for (const AngleChannelInfo& info : angleChannelTable()) {
            const auto found = m_ranges.find(motionName(info.name));
            if (found == m_ranges.end()) {
                return fail("Normal ranges: motion '" + motionName(info.name) + "' is missing.");
            }
            out[index(info.channel)] = found->second;
        }
        return out;
    }

    std::size_t m_line = 0;
    bool m_versionSeen = false;
    std::map<std::string, std::string> m_sources;
    std::map<std::string, NormativeRange> m_ranges;
};

const std::array<NormativeRange, kAngleChannelCount>& compiledRanges() {
    // The compiled-in text is checked by a test, so parsing it cannot fail.
    static const std::array<NormativeRange, kAngleChannelCount> kRanges =
        *parseNormativeRanges(generated::kNormativeRangesText);
    return kRanges;
}

} // namespace

const NormativeRange& normativeRange(AngleChannel c) {
    return compiledRanges()[index(c)];
}

std::string_view normativeRangesText() {
    return generated::kNormativeRangesText;
}

Result<std::array<NormativeRange, kAngleChannelCount>> parseNormativeRanges(std::string_view text) {
    return NormativeParser().parse(text);
}

AngleLimits defaultAngleLimits() {
    AngleLimits limits{};
    for (const AngleChannelInfo& info : angleChannelTable()) {
        limits[index(info.channel)] = normativeRange(info.channel).normal;
    }
    return limits;
}

Result<AngleLimit> checkTargetRange(AngleChannel c, double minRad, double maxRad) {
    const std::string name(angleChannelInfo(c).name);
    if (!std::isfinite(minRad) || !std::isfinite(maxRad) || minRad >= maxRad) {
        return fail("The target range of " + name +
                    " needs two numbers of degrees with the minimum below the maximum.");
    }
    const AngleLimit& possible = normativeRange(c).possible;
    if (minRad < possible.minRad || maxRad > possible.maxRad) {
        return fail("The target range of " + name + ", " + degreesText(minRad) + " to " +
                    degreesText(maxRad) + " deg, lies outside what the joint can do (" +
                    degreesText(possible.minRad) + " to " + degreesText(possible.maxRad) +
                    " deg); check the numbers.");
    }
    return AngleLimit{minRad, maxRad};
}

} // namespace rehab::motion
