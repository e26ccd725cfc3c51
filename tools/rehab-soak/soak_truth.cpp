// rehab-soak's ground truth: the stored angle series and the session summary against the
// simulator's true angles at the same instants.
#include "rehab/motion/joint_angles.h"
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/units.h"
#include "soak.h"

#include <algorithm>
#include <cmath>

namespace rehab::soak {
namespace {

using motion::AngleChannel;

bool isHingeChannel(AngleChannel channel) {
    return motion::jointInfo(motion::angleChannelInfo(channel).joint).type ==
           motion::JointType::Hinge;
}

/// Channels scored against the truth. The neck carries no node (it moves with the head), so its
/// angles are not measured. A readout is scored where its truth is defined (the shoulder's plane
/// of elevation, say, is not defined while the arm hangs; docs/angles.md).
bool isScoredChannel(AngleChannel channel) {
    return motion::angleChannelInfo(channel).joint != motion::Joint::Cervical;
}

QString soakChannelName(AngleChannel channel) {
    const std::string_view name = motion::angleChannelInfo(channel).name;
    return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

/// The first 10 s are left out: every filter starts from one sample and converges.
constexpr double kSettleS = 10.0;

/// One angle's stored series against the truth.
struct ChannelScore {
    double rmseDeg = 0.0;
    std::size_t frames = 0;      ///< scored frames
    std::size_t notMeasured = 0; ///< frames after settling where the angle was not measured
    double trueMinRad = INFINITY;
    double trueMaxRad = -INFINITY;
};

/// The worst of every angle, for the checks.
struct TruthScores {
    std::vector<double> timesS;
    std::vector<motion::AngleValues> truth;
    QString problem;
    double worstHingeRmseDeg = 0.0;
    double worstUniversalRmseDeg = 0.0;
    double worstHingeExtremeDeg = 0.0;
    double worstUniversalExtremeDeg = 0.0;
    QString worstHinge;
    QString worstUniversal;
    QString worstHingeExtreme;
    QString worstUniversalExtreme;
    /// The smallest share of frames in which an angle was measured (a node out leaves its joints
    /// unmeasured), and which angle it was.
    double worstCoverage = 1.0;
    QString worstCoverageChannel;
};

ChannelScore scoreChannel(std::size_t c, const std::vector<double>& valuesRad,
                          const TruthScores& scores) {
    ChannelScore score;
    double sumSq = 0.0;
    for (std::size_t i = 0; i < scores.timesS.size(); ++i) {
        const double trueRad = scores.truth[i][c];
        if (!std::isfinite(trueRad)) {
            continue;
        }
        score.trueMinRad = std::min(score.trueMinRad, trueRad);
        score.trueMaxRad = std::max(score.trueMaxRad, trueRad);
        if (scores.timesS[i] < kSettleS) {
            continue;
        }
        if (!std::isfinite(valuesRad[i])) {
            // Not measured: a node of the joint was out (a dropout). The pipeline says so
            // instead of showing a stale value; the coverage check counts these frames.
            ++score.notMeasured;
            continue;
        }
        const double e = std::remainder(valuesRad[i] - trueRad, 2.0 * M_PI);
        sumSq += e * e;
        ++score.frames;
    }
    score.rmseDeg = score.frames > 0
                        ? motion::radToDeg(std::sqrt(sumSq / static_cast<double>(score.frames)))
                        : 0.0;
    return score;
}

/// The stored summary's extremes against the true extremes (where the readout is defined at all;
/// one that is defined only in part of the movement has extremes at its borders).
void scoreExtremes(const motion::AngleChannelInfo& info, const ChannelScore& score,
                   const storage::SessionRecord& stored, TruthScores& scores) {
    const std::size_t c = motion::index(info.channel);
    const bool alwaysDefined = std::all_of(scores.truth.begin(), scores.truth.end(),
                                           [c](const auto& a) { return std::isfinite(a[c]); });
    if (!alwaysDefined)
        return;
    const QString name = soakChannelName(info.channel);
    const bool hinge = isHingeChannel(info.channel);
    for (const auto& s : stored.summaries) {
        if (!s.measured() || storage::channelNameOf(s) != name) {
            continue;
        }
        const double errorDeg =
            std::max(std::abs(*s.minDeg() - motion::radToDeg(score.trueMinRad)),
                     std::abs(*s.maxDeg() - motion::radToDeg(score.trueMaxRad)));
        double& worst = hinge ? scores.worstHingeExtremeDeg : scores.worstUniversalExtremeDeg;
        if (errorDeg >= worst) {
            worst = errorDeg;
            (hinge ? scores.worstHingeExtreme : scores.worstUniversalExtreme) = name;
        }
    }
}

/// Records one angle's score among the worst; prints it with --verbose.
void addChannelScore(const motion::AngleChannelInfo& info, const ChannelScore& score, bool verbose,
                     TruthScores& scores, QTextStream& out) {
    const QString name = soakChannelName(info.channel);
    const std::size_t total = score.frames + score.notMeasured;
    const double coverage =
        total > 0 ? static_cast<double>(score.frames) / static_cast<double>(total) : 0.0;
    if (coverage < scores.worstCoverage) {
        scores.worstCoverage = coverage;
        scores.worstCoverageChannel = name;
    }
    if (verbose) {
        out << "  " << name << ": RMSE " << QString::number(score.rmseDeg, 'f', 2) << " deg over "
            << score.frames << " frames, true range "
            << QString::number(motion::radToDeg(score.trueMinRad), 'f', 1) << " to "
            << QString::number(motion::radToDeg(score.trueMaxRad), 'f', 1) << " deg\n";
    }
    const bool hinge = isHingeChannel(info.channel);
    double& worst = hinge ? scores.worstHingeRmseDeg : scores.worstUniversalRmseDeg;
    worst = std::max(worst, score.rmseDeg);
    if (score.rmseDeg >= worst)
        (hinge ? scores.worstHinge : scores.worstUniversal) = name;
}

/// Every scored angle's stored series against the simulator's truth at the same instants. The
/// session clock runs the radio's latency behind the sampling instant (the timeline's clock fit
/// keeps the least delayed arrivals).
TruthScores scoreAgainstTruth(bool verbose, const SoakSuit& suit, const SoakDatabase& db,
                              const SoakRun& run, QTextStream& out) {
    const motion::MotionSimulator truth(suit.config.simulator);
    const double lagS = suit.config.radio.latencyS;
    const auto stored = db.database->sessions().get(run.sessionId);
    TruthScores scores;
    for (const auto& info : motion::angleChannelTable()) {
        if (!isScoredChannel(info.channel)) {
            continue;
        }
        const auto series =
            db.database->recordings().angleSeries(run.sessionId, soakChannelName(info.channel));
        if (!series) {
            scores.problem = QString::fromStdString(series.error().message);
            break;
        }
        if (scores.timesS.empty()) {
            scores.timesS = series->timeS;
            scores.truth.reserve(scores.timesS.size());
            for (double t : scores.timesS) {
                scores.truth.push_back(motion::hingeAngles(truth.poseAt(t - lagS)));
            }
        }
        if (series->timeS.size() != scores.timesS.size()) {
            scores.problem = QStringLiteral("the angle series of %1 has %2 values, not %3")
                                 .arg(soakChannelName(info.channel))
                                 .arg(series->timeS.size())
                                 .arg(scores.timesS.size());
            break;
        }
        const ChannelScore score =
            scoreChannel(motion::index(info.channel), series->valuesRad, scores);
        addChannelScore(info, score, verbose, scores, out);
        if (stored)
            scoreExtremes(info, score, *stored, scores);
    }
    if (!stored) {
        scores.problem = QString::fromStdString(stored.error().message);
    }
    return scores;
}

} // namespace

void checkTruth(const SoakOptions& options, const SoakSuit& suit, const SoakDatabase& db,
                const SoakRun& run, SoakChecks& checks, QTextStream& out) {
    const TruthScores s = scoreAgainstTruth(options.verbose, suit, db, run, out);
    // Targets of the body-model issue (docs/validation.md, "Joint angles"): RMSE below 2 deg for
    // hinge joints and 3 deg for universal joints.
    checks.push_back({QStringLiteral("angles match the ground truth (RMSE)"),
                      s.problem.isEmpty() && !s.timesS.empty() && s.worstHingeRmseDeg < 2.0 &&
                          s.worstUniversalRmseDeg < 3.0,
                      s.problem.isEmpty()
                          ? QStringLiteral("worst hinge %1 deg (%2; target < 2), worst universal "
                                           "%3 deg (%4; target < 3), %5 frames")
                                .arg(s.worstHingeRmseDeg, 0, 'f', 2)
                                .arg(s.worstHinge)
                                .arg(s.worstUniversalRmseDeg, 0, 'f', 2)
                                .arg(s.worstUniversal)
                                .arg(s.timesS.size())
                          : s.problem});
    // A node out for 5 s a minute leaves its joints unmeasured for about 9 % of the frames (plus
    // the 0.25 s before the pipeline gives up on it); more than 20 % means angles go missing
    // while every node streams.
    checks.push_back({QStringLiteral("angles measured whenever their nodes stream"),
                      s.problem.isEmpty() && s.worstCoverage >= 0.8,
                      QStringLiteral("every angle measured in at least %1 % of the frames after "
                                     "settling (%2; dropouts leave the joints of a node that is "
                                     "out unmeasured; required 80 %)")
                          .arg(100.0 * s.worstCoverage, 0, 'f', 1)
                          .arg(s.worstCoverageChannel)});
    // The summary's minimum and maximum are single frames, so they carry the filter's
    // instantaneous error rather than its RMSE: allowed twice the RMSE targets.
    checks.push_back(
        {QStringLiteral("session summary matches the ground truth (min, max)"),
         s.problem.isEmpty() && s.worstHingeExtremeDeg < 4.0 && s.worstUniversalExtremeDeg < 6.0,
         QStringLiteral("worst hinge extreme off by %1 deg (%2; allowed 4), worst "
                        "universal %3 deg (%4; allowed 6)")
             .arg(s.worstHingeExtremeDeg, 0, 'f', 2)
             .arg(s.worstHingeExtreme)
             .arg(s.worstUniversalExtremeDeg, 0, 'f', 2)
             .arg(s.worstUniversalExtreme)});
}

} // namespace rehab::soak
