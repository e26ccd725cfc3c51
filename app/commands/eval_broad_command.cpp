// `rehabmotion-cli eval-broad`: scores an orientation filter on every BROAD trial in a folder with
// the benchmark's metric (../shared/datasets/broad/README.md), nine-axis and six-axis.
#include "commands/command_line.h"
#include "commands/commands.h"
#include "rehab/motion/broad_evaluation.h"
#include "rehab/motion/broad_trial.h"
#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/paper_orientation_filter.h"

#include <QString>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace rehab::cli {
namespace {

QString evalBroadUsage() {
    return QStringLiteral(
        "Usage: rehabmotion-cli eval-broad DIR [--filter NAME] [--markdown] [--cross-validate]\n"
        "\n"
        "Runs an orientation filter nine-axis and six-axis over every trial (*.csv, *.csv.gz) in\n"
        "DIR and prints, per trial and as means (all, undisturbed, disturbed), the RMSE in "
        "degrees\n"
        "of the total, heading and inclination error as BROAD defines them (Laidig et al. 2021),\n"
        "and the six-axis inclination error.\n"
        "\n"
        "Options:\n"
        "  --filter NAME      default, vqf, legacy, paper, complementary or gyro\n"
        "                     (default: default)\n"
        "  --markdown         print the tables as Markdown\n"
        "  --cross-validate   also leave-one-motion-group-out cross-validation: for each\n"
        "                     motion group (slow/fast rotation, slow/fast translation, combined,\n"
        "                     tapping, vibration, stationary/attached magnet) the candidate\n"
        "                     parameter set with the lowest mean on the other groups is scored\n"
        "                     on it. The candidates: each filter's defaults and its correction\n"
        "                     time constants halved and doubled; NAME may then be a comma-\n"
        "                     separated list of filters whose candidates compete\n"
        "  --paper-high-pass-s S  with --filter paper: the time constant of its gyroscope\n"
        "                     high-pass in seconds (default 30; 0 turns it off)\n"
        "  -h, --help         show this help\n");
}

QString num(double v) {
    return QString::number(v, 'f', 2);
}

/// The cross-validation's table: per held-out group the candidates chosen on the other groups and
/// their held-out means, beside the first candidate's (the defaults') means on the same trials.
void printCrossValidation(const motion::BroadCrossValidation& cv,
                          const std::vector<motion::BroadCandidate>& candidates,
                          const std::vector<motion::BroadTrialScore>& defaults, bool markdown,
                          QTextStream& out) {
    out << QStringLiteral("\nLeave-one-motion-group-out cross-validation over %1 candidates "
                          "(first: %2)\n")
               .arg(candidates.size())
               .arg(QString::fromStdString(candidates.front().label));
    if (markdown) {
        out << "| held-out group | trials | chosen 9-axis | chosen 6-axis | defaults 9-axis total "
               "| "
               "defaults 6-axis inclination | CV 9-axis total | CV 6-axis inclination |\n"
               "|---|---|---|---|---|---|---|---|\n";
    }
    auto pick = [](const std::vector<motion::BroadTrialScore>& scores,
                   const std::vector<std::size_t>& idx) {
        std::vector<motion::BroadTrialScore> v;
        for (std::size_t t : idx) {
            v.push_back(scores[t]);
        }
        return motion::broadMeans(v);
    };
    for (const motion::BroadFold& fold : cv.folds) {
        const motion::BroadMeans d = pick(defaults, fold.trials);
        const motion::BroadMeans h = pick(cv.heldOut, fold.trials);
        const QString chosen9 = QString::fromStdString(candidates[fold.nineAxisCandidate].label);
        const QString chosen6 = QString::fromStdString(candidates[fold.sixAxisCandidate].label);
        if (markdown) {
            out << QStringLiteral("| %1 | %2 | %3 | %4 | %5 | %6 | %7 | %8 |\n")
                       .arg(QString::fromStdString(fold.group))
                       .arg(fold.trials.size())
                       .arg(chosen9, chosen6, num(d.nineAxisTotalDeg), num(d.sixAxisInclinationDeg),
                            num(h.nineAxisTotalDeg), num(h.sixAxisInclinationDeg));
        } else {
            out << QStringLiteral("%1 (%2): 9-axis chose '%3', 6-axis chose '%4'; defaults %5 / "
                                  "%6, held out %7 / %8\n")
                       .arg(QString::fromStdString(fold.group))
                       .arg(fold.trials.size())
                       .arg(chosen9, chosen6, num(d.nineAxisTotalDeg), num(d.sixAxisInclinationDeg),
                            num(h.nineAxisTotalDeg), num(h.sixAxisInclinationDeg));
        }
    }
    const motion::BroadMeans a = motion::broadMeans(defaults);
    const motion::BroadMeans c = motion::broadMeans(cv.heldOut);
    out << QStringLiteral("all %1 trials, defaults: 9-axis total %2, 6-axis inclination %3, "
                          "worst 9-axis %4\n")
               .arg(a.trialCount)
               .arg(num(a.nineAxisTotalDeg), num(a.sixAxisInclinationDeg),
                    num(a.worstNineAxisTotalDeg));
    out << QStringLiteral("cross-validated:   9-axis total %1, 6-axis inclination %2, worst "
                          "9-axis %3\n")
               .arg(num(c.nineAxisTotalDeg), num(c.sixAxisInclinationDeg),
                    num(c.worstNineAxisTotalDeg));
}

} // namespace

int evalBroadCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    CommandLine line(QStringLiteral("eval-broad"), evalBroadUsage());
    line.addValueOptions({{"filter", "NAME"}, {"paper-high-pass-s", "S"}});
    line.addSwitch({QStringLiteral("markdown")});
    line.addSwitch({QStringLiteral("cross-validate")});
    if (const std::optional<int> done = line.parse(arguments, out, err, 1))
        return *done;
    const QString dir = line.positional().value(0);
    const QString filterName = line.isSet(QStringLiteral("filter"))
                                   ? line.value(QStringLiteral("filter"))
                                   : QStringLiteral("default");
    const bool markdown = line.isSet(QStringLiteral("markdown"));
    const bool crossValidate = line.isSet(QStringLiteral("cross-validate"));
    const bool hasPaperHighPass = line.isSet(QStringLiteral("paper-high-pass-s"));
    double paperHighPassS = 0.0;
    if (hasPaperHighPass) {
        const QString text = line.value(QStringLiteral("paper-high-pass-s"));
        bool ok = false;
        paperHighPassS = text.toDouble(&ok);
        if (!ok || !(paperHighPassS >= 0.0)) {
            return line.usageError(
                err, QStringLiteral("--paper-high-pass-s needs a number of seconds >= 0, not '%1'")
                         .arg(text));
        }
    }
    if (dir.isEmpty())
        return line.usageError(err, QStringLiteral("the folder DIR is required"), true);
    std::vector<motion::FilterKind> kinds;
    for (const QString& name : filterName.split(QLatin1Char(','))) {
        const auto k = motion::filterKindFromName(name.trimmed().toStdString());
        if (!k) {
            err << QStringLiteral("rehabmotion-cli eval-broad: unknown filter '%1' (default, vqf, "
                                  "legacy, paper, "
                                  "complementary, gyro)\n")
                       .arg(name);
            return 2;
        }
        kinds.push_back(*k);
    }
    if (kinds.size() > 1 && !crossValidate) {
        err << QStringLiteral(
            "rehabmotion-cli eval-broad: several filters need --cross-validate\n");
        return 2;
    }
    const std::optional<motion::FilterKind> kind = kinds.front();
    if (hasPaperHighPass && (*kind != motion::FilterKind::Paper || crossValidate)) {
        err << QStringLiteral(
            "rehabmotion-cli eval-broad: --paper-high-pass-s needs --filter paper, without "
            "--cross-validate\n");
        return 2;
    }
    std::vector<motion::BroadCandidate> candidates;
    for (motion::FilterKind k : kinds) {
        for (motion::BroadCandidate& c : motion::broadCandidates(k)) {
            candidates.push_back(std::move(c));
        }
    }
    std::vector<std::vector<motion::BroadTrialScore>> candidateScores(candidates.size());
    const auto paths = motion::listBroadTrials(dir.toStdString());
    if (!paths) {
        err << "rehabmotion-cli eval-broad: " << QString::fromStdString(paths.error().message)
            << '\n';
        return 1;
    }
    std::vector<motion::BroadTrialScore> all;
    std::vector<motion::BroadTrialScore> undisturbed;
    std::vector<motion::BroadTrialScore> disturbed;
    auto row = [&](const QString& name, double tot, double head, double incl, double incl6) {
        const QString cells = (markdown ? QStringLiteral("| %1 | %2 | %3 | %4 | %5 |")
                                        : QStringLiteral("%1 %2 %3 %4 %5"))
                                  .arg(name, markdown ? 0 : -46)
                                  .arg(num(tot), markdown ? 0 : 8)
                                  .arg(num(head), markdown ? 0 : 8)
                                  .arg(num(incl), markdown ? 0 : 8)
                                  .arg(num(incl6), markdown ? 0 : 8);
        out << cells << '\n';
    };
    out << QStringLiteral("Filter '%1'%2, RMSE in degrees (BROAD metric)\n")
               .arg(filterName, hasPaperHighPass
                                    ? QStringLiteral(", gyro high-pass %1 s").arg(paperHighPassS)
                                    : QString());
    if (markdown) {
        out << "| trial | 9-axis total | 9-axis heading | 9-axis inclination | 6-axis inclination "
               "|\n|---|---|---|---|---|\n";
    } else {
        out << QStringLiteral("%1 %2 %3 %4 %5\n")
                   .arg(QStringLiteral("trial"), -46)
                   .arg(QStringLiteral("9ax tot"), 8)
                   .arg(QStringLiteral("9ax head"), 8)
                   .arg(QStringLiteral("9ax incl"), 8)
                   .arg(QStringLiteral("6ax incl"), 8);
    }
    for (const auto& path : *paths) {
        const auto trial = motion::readBroadTrial(path);
        if (!trial) {
            err << "rehabmotion-cli eval-broad: " << QString::fromStdString(trial.error().message)
                << '\n';
            return 1;
        }
        const auto score = hasPaperHighPass
                               ? motion::scoreBroadTrial(
                                     *trial,
                                     [paperHighPassS](bool useMagnetometer) {
                                         motion::PaperFilterParams p;
                                         p.useMagnetometer = useMagnetometer;
                                         p.gyrHighPassTimeConstantS = paperHighPassS;
                                         return std::unique_ptr<motion::OrientationFilter>(
                                             std::make_unique<motion::PaperOrientationFilter>(p));
                                     })
                               : motion::scoreBroadTrial(*trial, *kind);
        if (!score) {
            err << "rehabmotion-cli eval-broad: " << QString::fromStdString(score.error().message)
                << '\n';
            return 1;
        }
        if (crossValidate) {
            // The first candidate is the first filter's defaults: the score above.
            candidateScores[0].push_back(*score);
            for (std::size_t c = 1; c < candidates.size(); ++c) {
                auto s = motion::scoreBroadTrial(*trial, candidates[c].makeFilter);
                if (!s) {
                    err << "rehabmotion-cli eval-broad: "
                        << QString::fromStdString(s.error().message) << '\n';
                    return 1;
                }
                candidateScores[c].push_back(*s);
            }
        }
        row(QString::fromStdString(score->name), score->nineAxis.totalDeg,
            score->nineAxis.headingDeg, score->nineAxis.inclinationDeg,
            score->sixAxis.inclinationDeg);
        out.flush();
        all.push_back(*score);
        (score->disturbed ? disturbed : undisturbed).push_back(*score);
    }
    auto meanRow = [&](const QString& label, const std::vector<motion::BroadTrialScore>& group) {
        if (group.empty()) {
            return;
        }
        const motion::BroadMeans m = motion::broadMeans(group);
        row(QStringLiteral("%1 (%2 trials)").arg(label).arg(m.trialCount), m.nineAxisTotalDeg,
            m.nineAxisHeadingDeg, m.nineAxisInclinationDeg, m.sixAxisInclinationDeg);
    };
    meanRow(markdown ? QStringLiteral("**mean, undisturbed**") : QStringLiteral("mean undisturbed"),
            undisturbed);
    meanRow(markdown ? QStringLiteral("**mean, disturbed**") : QStringLiteral("mean disturbed"),
            disturbed);
    meanRow(markdown ? QStringLiteral("**mean, all**") : QStringLiteral("mean all"), all);
    out << QStringLiteral("worst nine-axis total: %1 deg\n")
               .arg(num(motion::broadMeans(all).worstNineAxisTotalDeg));
    if (crossValidate) {
        printCrossValidation(motion::crossValidateBroad(candidateScores), candidates, all, markdown,
                             out);
    }
    return 0;
}

} // namespace rehab::cli
