// `rehabmotion-cli eval-broad`: scores an orientation filter on every BROAD trial in a folder with
// the benchmark's metric (../shared/datasets/broad/README.md), nine-axis and six-axis.
#include "commands/commands.h"
#include "rehab/motion/broad_evaluation.h"
#include "rehab/motion/broad_trial.h"
#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/paper_orientation_filter.h"

#include <QString>
#include <memory>
#include <vector>

namespace rehab::cli {
namespace {

QString evalBroadUsage() {
    return QStringLiteral(
        "Usage: rehabmotion-cli eval-broad DIR [--filter NAME] [--markdown]\n"
        "\n"
        "Runs an orientation filter nine-axis and six-axis over every trial (*.csv, *.csv.gz) in\n"
        "DIR and prints, per trial and as means (all, undisturbed, disturbed), the RMSE in "
        "degrees\n"
        "of the total, heading and inclination error as BROAD defines them (Laidig et al. 2021),\n"
        "and the six-axis inclination error.\n"
        "\n"
        "Options:\n"
        "  --filter NAME      default, paper, complementary or gyro (default: default)\n"
        "  --markdown         print the tables as Markdown\n"
        "  --paper-high-pass-s S  with --filter paper: the time constant of its gyroscope\n"
        "                     high-pass in seconds (default 30; 0 turns it off)\n"
        "  -h, --help         show this help\n");
}

QString num(double v) {
    return QString::number(v, 'f', 2);
}

} // namespace

int evalBroadCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    QString dir;
    QString filterName = QStringLiteral("default");
    bool markdown = false;
    double paperHighPassS = 0.0;
    bool hasPaperHighPass = false;
    for (qsizetype i = 0; i < arguments.size(); ++i) {
        const QString& a = arguments[i];
        if (a == QStringLiteral("-h") || a == QStringLiteral("--help")) {
            out << evalBroadUsage();
            return 0;
        }
        if (a == QStringLiteral("--filter") && i + 1 < arguments.size()) {
            filterName = arguments[++i];
        } else if (a == QStringLiteral("--paper-high-pass-s") && i + 1 < arguments.size()) {
            bool ok = false;
            paperHighPassS = arguments[++i].toDouble(&ok);
            if (!ok || !(paperHighPassS >= 0.0)) {
                err << QStringLiteral("eval-broad: --paper-high-pass-s needs a number of seconds "
                                      ">= 0, not '%1'\n")
                           .arg(arguments[i]);
                return 2;
            }
            hasPaperHighPass = true;
        } else if (a == QStringLiteral("--markdown")) {
            markdown = true;
        } else if (!a.startsWith(QLatin1Char('-')) && dir.isEmpty()) {
            dir = a;
        } else {
            err << QStringLiteral("eval-broad: unknown option or missing value: '%1'\n\n").arg(a)
                << evalBroadUsage();
            return 2;
        }
    }
    if (dir.isEmpty()) {
        err << QStringLiteral("eval-broad: the folder DIR is required\n\n") << evalBroadUsage();
        return 2;
    }
    const auto kind = motion::filterKindFromName(filterName.toStdString());
    if (!kind) {
        err << QStringLiteral("eval-broad: unknown filter '%1' (default, paper, complementary, "
                              "gyro)\n")
                   .arg(filterName);
        return 2;
    }
    if (hasPaperHighPass && *kind != motion::FilterKind::Paper) {
        err << QStringLiteral("eval-broad: --paper-high-pass-s needs --filter paper\n");
        return 2;
    }
    const auto paths = motion::listBroadTrials(dir.toStdString());
    if (!paths) {
        err << "eval-broad: " << QString::fromStdString(paths.error().message) << '\n';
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
            err << "eval-broad: " << QString::fromStdString(trial.error().message) << '\n';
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
            err << "eval-broad: " << QString::fromStdString(score.error().message) << '\n';
            return 1;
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
    return 0;
}

} // namespace rehab::cli
