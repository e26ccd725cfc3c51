// Filter runs over BROAD trials, their scores, and the orientation CSV writer.
#include "rehab/motion/broad_evaluation.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <memory>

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
