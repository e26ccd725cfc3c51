// Filter runs over BROAD trials, their scores, and the orientation CSV writer.
#include "rehab/motion/broad_evaluation.h"

#include "rehab/motion/default_orientation_filter.h"
#include "rehab/motion/legacy_orientation_filter.h"
#include "rehab/motion/paper_orientation_filter.h"
#include "rehab/motion/vqf_orientation_filter.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <limits>
#include <memory>
#include <utility>

namespace rehab::motion {

std::vector<Eigen::Quaterniond> estimateBroadTrial(const BroadTrial& trial, FilterKind kind,
                                                   bool useMagnetometer) {
    const std::unique_ptr<OrientationFilter> filter = makeOrientationFilter(kind, useMagnetometer);
    return runOrientationFilter(*filter, trial.samples, 1.0 / trial.sampleRateHz);
}

Result<BroadTrialScore> scoreBroadTrial(const BroadTrial& trial, FilterKind kind) {
    return scoreBroadTrial(trial, [kind](bool useMagnetometer) {
        return makeOrientationFilter(kind, useMagnetometer);
    });
}

Result<BroadTrialScore> scoreBroadTrial(const BroadTrial& trial, const FilterMaker& makeFilter) {
    BroadTrialScore score;
    score.name = trial.name;
    score.disturbed = isDisturbedBroadTrial(trial.name);
    const double firstDtS = 1.0 / trial.sampleRateHz;
    const std::unique_ptr<OrientationFilter> nineAxisFilter = makeFilter(true);
    auto nine =
        evaluateBroadTrial(trial, runOrientationFilter(*nineAxisFilter, trial.samples, firstDtS));
    if (!nine) {
        return tl::unexpected(nine.error());
    }
    const std::unique_ptr<OrientationFilter> sixAxisFilter = makeFilter(false);
    auto six =
        evaluateBroadTrial(trial, runOrientationFilter(*sixAxisFilter, trial.samples, firstDtS));
    if (!six) {
        return tl::unexpected(six.error());
    }
    score.nineAxis = *nine;
    score.sixAxis = *six;
    return score;
}

bool isDisturbedBroadTrial(const std::string& name) {
    return name.find("_disturbed_") != std::string::npos;
}

BroadMeans broadMeans(std::span<const BroadTrialScore> scores) {
    BroadMeans m;
    for (const BroadTrialScore& s : scores) {
        m.nineAxisTotalDeg += s.nineAxis.totalDeg;
        m.nineAxisHeadingDeg += s.nineAxis.headingDeg;
        m.nineAxisInclinationDeg += s.nineAxis.inclinationDeg;
        m.sixAxisInclinationDeg += s.sixAxis.inclinationDeg;
        m.worstNineAxisTotalDeg = std::max(m.worstNineAxisTotalDeg, s.nineAxis.totalDeg);
    }
    m.trialCount = scores.size();
    if (m.trialCount > 0) {
        const double n = static_cast<double>(m.trialCount);
        m.nineAxisTotalDeg /= n;
        m.nineAxisHeadingDeg /= n;
        m.nineAxisInclinationDeg /= n;
        m.sixAxisInclinationDeg /= n;
    }
    return m;
}

std::string broadMotionGroup(const std::string& trialName) {
    // The more specific names first: "combined" trials are fast or slow too.
    static const std::pair<const char*, const char*> kGroups[] = {
        {"combined", "combined"},
        {"slow_rotation", "slow rotation"},
        {"fast_rotation", "fast rotation"},
        {"slow_translation", "slow translation"},
        {"fast_translation", "fast translation"},
        {"tapping", "tapping"},
        {"vibration", "vibration"},
        {"stationary_magnet", "stationary magnet"},
        {"attached_magnet", "attached magnet"},
    };
    for (const auto& [key, group] : kGroups) {
        if (trialName.find(key) != std::string::npos) {
            return group;
        }
    }
    return trialName;
}

namespace {

std::string scaledLabel(const char* name, double factor) {
    return factor == 1.0 ? std::string() : std::string(name) + (factor < 1.0 ? " x0.5" : " x2");
}

std::string joinLabel(const std::string& kindName, const std::string& a, const std::string& b) {
    std::string label = kindName;
    for (const std::string& part : {a, b}) {
        if (!part.empty()) {
            label += ' ' + part;
        }
    }
    return label;
}

constexpr double kFactors[] = {1.0, 0.5, 2.0};

/// The defaults and every combination of the two time constants halved, kept and doubled.
template <typename Filter, typename Params, typename... Extra>
void addTimeConstantGrid(std::vector<BroadCandidate>& out, const std::string& name, Params base,
                         double Params::*accTauS, double Params::*magTauS, Extra... extra) {
    for (double fa : kFactors) {
        for (double fm : kFactors) {
            out.push_back({joinLabel(name, scaledLabel("tauAcc", fa), scaledLabel("tauMag", fm)),
                           [=](bool useMagnetometer) {
                               Params p = base;
                               p.useMagnetometer = useMagnetometer;
                               p.*accTauS *= fa;
                               p.*magTauS *= fm;
                               return std::unique_ptr<OrientationFilter>(
                                   std::make_unique<Filter>(p, extra...));
                           }});
        }
    }
}

} // namespace

std::vector<BroadCandidate> broadCandidates(FilterKind kind) {
    std::vector<BroadCandidate> out;
    const std::string name(filterKindName(kind));
    switch (kind) {
    case FilterKind::Default:
        addTimeConstantGrid<VqfOrientationFilter>(out, name, defaultFilterParams(true),
                                                  &VqfParams::tauAccS, &VqfParams::tauMagS,
                                                  FilterKind::Default);
        break;
    case FilterKind::Legacy:
        addTimeConstantGrid<LegacyOrientationFilter>(out, name, LegacyFilterParams{},
                                                     &LegacyFilterParams::accTimeConstantS,
                                                     &LegacyFilterParams::magTimeConstantS);
        break;
    case FilterKind::Vqf:
        addTimeConstantGrid<VqfOrientationFilter>(out, name, VqfParams{}, &VqfParams::tauAccS,
                                                  &VqfParams::tauMagS);
        break;
    case FilterKind::Paper:
        for (double f : kFactors) {
            out.push_back({joinLabel(name, scaledLabel("blend", f), {}), [f](bool useMagnetometer) {
                               PaperFilterParams p;
                               p.useMagnetometer = useMagnetometer;
                               p.blendTimeConstantS *= f;
                               return std::unique_ptr<OrientationFilter>(
                                   std::make_unique<PaperOrientationFilter>(p));
                           }});
        }
        break;
    case FilterKind::Complementary:
    case FilterKind::Gyro:
        out.push_back({name, [kind](bool useMagnetometer) {
                           return makeOrientationFilter(kind, useMagnetometer);
                       }});
        break;
    }
    return out;
}

BroadCrossValidation crossValidateBroad(const std::vector<std::vector<BroadTrialScore>>& scores) {
    BroadCrossValidation cv;
    if (scores.empty()) {
        return cv;
    }
    const std::vector<BroadTrialScore>& trials = scores.front();
    for (std::size_t t = 0; t < trials.size(); ++t) {
        const std::string group = broadMotionGroup(trials[t].name);
        auto it = std::find_if(cv.folds.begin(), cv.folds.end(),
                               [&group](const BroadFold& f) { return f.group == group; });
        if (it == cv.folds.end()) {
            cv.folds.push_back({group, 0, 0, {}});
            it = cv.folds.end() - 1;
        }
        it->trials.push_back(t);
    }
    cv.heldOut = trials;
    for (BroadFold& fold : cv.folds) {
        // The training mean of each candidate: every trial outside the fold weighs the same.
        double bestNine = std::numeric_limits<double>::infinity();
        double bestSix = std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < scores.size(); ++c) {
            double nine = 0.0;
            double six = 0.0;
            for (std::size_t t = 0; t < scores[c].size(); ++t) {
                if (std::find(fold.trials.begin(), fold.trials.end(), t) == fold.trials.end()) {
                    nine += scores[c][t].nineAxis.totalDeg;
                    six += scores[c][t].sixAxis.inclinationDeg;
                }
            }
            // Strictly lower: on a tie the earlier candidate (the defaults first) stays.
            if (nine < bestNine) {
                bestNine = nine;
                fold.nineAxisCandidate = c;
            }
            if (six < bestSix) {
                bestSix = six;
                fold.sixAxisCandidate = c;
            }
        }
        for (std::size_t t : fold.trials) {
            cv.heldOut[t].nineAxis = scores[fold.nineAxisCandidate][t].nineAxis;
            cv.heldOut[t].sixAxis = scores[fold.sixAxisCandidate][t].sixAxis;
        }
    }
    return cv;
}

Result<void> writeOrientationCsv(const std::filesystem::path& path,
                                 std::span<const ImuSample> samples,
                                 std::span<const Eigen::Quaterniond> qWorldFromSensor) {
    if (samples.size() != qWorldFromSensor.size()) {
        return fail("Internal error: " + std::to_string(qWorldFromSensor.size()) +
                    " orientations for " + std::to_string(samples.size()) + " samples.");
    }
    std::FILE* file = std::fopen(path.c_str(), "w");
    if (file == nullptr) {
        return fail("Cannot write '" + path.string() +
                    "': check that the folder exists and is writable.");
    }
    // to_chars, not printf: the decimal point must not depend on the user's locale.
    std::string line;
    std::array<char, 64> buffer{};
    auto append = [&line, &buffer](double v, int decimals) {
        const auto r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v,
                                     std::chars_format::fixed, decimals);
        line.append(buffer.data(), r.ptr);
    };
    bool ok = std::fputs("t,qw,qx,qy,qz\n", file) >= 0;
    for (std::size_t i = 0; ok && i < samples.size(); ++i) {
        const Eigen::Quaterniond& q = qWorldFromSensor[i];
        line.clear();
        // 4 decimals of time match the input; 8 of a unit quaternion are far below 1e-5 deg.
        append(samples[i].timeS, 4);
        for (double c : {q.w(), q.x(), q.y(), q.z()}) {
            line += ',';
            append(c, 8);
        }
        line += '\n';
        ok = std::fwrite(line.data(), 1, line.size(), file) == line.size();
    }
    ok = std::fclose(file) == 0 && ok;
    if (!ok) {
        return fail("Writing '" + path.string() + "' failed (disk full?).");
    }
    return {};
}

} // namespace rehab::motion
