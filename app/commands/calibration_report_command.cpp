// `rehabmotion-cli calibration-report DIR`: the sensor calibration measured on the BROAD trials of
// a folder (magnetometer fit on each trial's first minute, gyroscope bias from the rest before the
// movement), printed as the Markdown tables of docs/validation.md ("Sensor calibration").
#include "commands/command_line.h"
#include "commands/commands.h"
#include "rehab/motion/broad_trial.h"
#include "rehab/motion/calibration_evaluation.h"
#include "rehab/motion/units.h"

#include <QString>
#include <vector>

namespace rehab::cli {
namespace {

QString calibrationReportUsage() {
    return QStringLiteral(
        "Usage: rehabmotion-cli calibration-report DIR [--all]\n"
        "\n"
        "Reads the BROAD trials (*.csv.gz) in DIR and measures the sensor calibration on each:\n"
        "the magnetometer calibration fitted on the trial's first minute (accepted or refused, "
        "its\n"
        "quality figures, and the spread of the field norm over the whole trial before and after\n"
        "it), and the gyroscope bias from the rest before the movement with the drift of pure\n"
        "gyroscope integration over the first 20 s of movement, with and without it. Prints\n"
        "Markdown tables.\n"
        "\n"
        "Options:\n"
        "  --all        include the disturbed trials (default: only 'undisturbed' ones)\n"
        "  -h, --help   show this help\n");
}

QString optionalFixed(const std::optional<double>& v, int decimals) {
    return v ? fixed(*v, decimals) : QStringLiteral("-");
}

// The refusal in a few words for the table (the full message follows the table).
QString shortReason(const motion::TrialCalibrationFigures& f) {
    if (f.magAccepted) {
        return QStringLiteral("accepted");
    }
    const QString m = fromStd(f.magRefusal);
    if (m.contains(QStringLiteral("do not lie on an ellipsoid"))) {
        return QStringLiteral("refused: no ellipsoid");
    }
    if (m.contains(QStringLiteral("of all directions"))) {
        return QStringLiteral("refused: coverage");
    }
    if (m.contains(QStringLiteral("condition number"))) {
        return QStringLiteral("refused: ill-conditioned");
    }
    if (m.contains(QStringLiteral("field strength is"))) {
        return QStringLiteral("refused: field strength");
    }
    if (m.contains(QStringLiteral("distorted"))) {
        return QStringLiteral("refused: axis ratio");
    }
    if (m.contains(QStringLiteral("vary more"))) {
        return QStringLiteral("refused: spread worse");
    }
    return QStringLiteral("refused");
}

} // namespace

int calibrationReportCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    CommandLine line(QStringLiteral("calibration-report"), calibrationReportUsage());
    line.addSwitch({QStringLiteral("all")});
    if (const std::optional<int> done = line.parse(arguments, out, err, 1))
        return *done;
    const QString dir = line.positional().value(0);
    const bool all = line.isSet(QStringLiteral("all"));
    if (dir.isEmpty())
        return line.usageError(err, QStringLiteral("the folder DIR is required"), true);
    const auto files = motion::listBroadTrials(dir.toStdString());
    if (!files) {
        err << QStringLiteral("rehabmotion-cli calibration-report: %1\n")
                   .arg(fromStd(files.error().message));
        return 1;
    }
    std::vector<motion::TrialCalibrationFigures> figures;
    for (const auto& path : *files) {
        const std::string stem = path.filename().string();
        if (!all && stem.find("undisturbed") == std::string::npos) {
            continue;
        }
        const auto trial = motion::readBroadTrial(path);
        if (!trial) {
            err << QStringLiteral("rehabmotion-cli calibration-report: %1\n")
                       .arg(fromStd(trial.error().message));
            return 1;
        }
        const auto f = motion::evaluateCalibrationOnTrial(*trial);
        if (!f) {
            err << QStringLiteral("rehabmotion-cli calibration-report: %1\n")
                       .arg(fromStd(f.error().message));
            return 1;
        }
        figures.push_back(*f);
    }
    if (figures.empty()) {
        err << QStringLiteral("rehabmotion-cli calibration-report: no trials to report in '%1'\n")
                   .arg(dir);
        return 1;
    }

    out << "Magnetometer: least-squares ellipsoid fit on the first 60 s of each trial; norm spread "
           "= std/mean of |mag|, percent.\n\n";
    out << "| trial | readings kept | ellipsoid | coverage % | condition | field uT | capture "
           "spread raw -> fit % | trial spread raw % | trial spread with fit % | with accepted % "
           "| decision |\n";
    out << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& f : figures) {
        const bool valid = f.magFit.has_value();
        out << QStringLiteral("| %1 | %2 | %3 | %4 | %5 | %6 | %7 | %8 | %9 | %10 | %11 |\n")
                   .arg(fromStd(f.trialName))
                   .arg(valid ? QString::number(f.magFit->sampleCount) : QStringLiteral("-"))
                   .arg(valid ? QStringLiteral("yes") : QStringLiteral("no"))
                   .arg(valid ? fixed(100.0 * f.magFit->coverageFraction, 0) : QStringLiteral("-"))
                   .arg(valid ? fixed(f.magFit->conditionNumber, 0) : QStringLiteral("-"))
                   .arg(valid ? fixed(f.magFit->fieldStrengthMicroT, 1) : QStringLiteral("-"))
                   .arg(valid ? fixed(f.magFit->rawResidualPercent, 2) + QStringLiteral(" -> ") +
                                    fixed(f.magFit->residualPercent, 2)
                              : QStringLiteral("-"))
                   .arg(fixed(f.magTrialRawSpreadPercent, 2))
                   .arg(optionalFixed(f.magTrialFitSpreadPercent, 2))
                   .arg(optionalFixed(f.magTrialAcceptedSpreadPercent, 2))
                   .arg(shortReason(f));
    }
    out << "\nGyroscope: bias from the rest before the movement; orientation error of pure "
           "gyroscope integration from the reference at the first movement sample over 20 s, "
           "degrees.\n\n";
    out << "| trial | rest s | bias deg/s (x, y, z) | \\|bias\\| deg/s | residual std deg/s | "
           "turned deg | RMS raw | RMS corrected | at 20 s raw | at 20 s corrected |\n";
    out << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& f : figures) {
        const Eigen::Vector3d b = f.gyroBias.biasRadPerS * motion::kDegPerRad;
        out << QStringLiteral("| %1 | %2 | %3, %4, %5 | %6 | %7 | %8 | %9 | %10 | %11 | %12 |\n")
                   .arg(fromStd(f.trialName))
                   .arg(fixed(f.restBeforeMovementS, 1))
                   .arg(fixed(b.x(), 3))
                   .arg(fixed(b.y(), 3))
                   .arg(fixed(b.z(), 3))
                   .arg(fixed(b.norm(), 3))
                   .arg(fixed(motion::radToDeg(f.gyroBias.residualStdRadPerS.norm()), 3))
                   .arg(fixed(f.driftWindowTurnedDeg, 0))
                   .arg(fixed(f.driftRawRmsDeg, 2))
                   .arg(fixed(f.driftCorrectedRmsDeg, 2))
                   .arg(fixed(f.driftRawEndDeg, 2))
                   .arg(fixed(f.driftCorrectedEndDeg, 2));
    }
    out << "\nRefusals:\n";
    for (const auto& f : figures) {
        if (!f.magAccepted) {
            out << "- " << fromStd(f.trialName) << ": " << fromStd(f.magRefusal) << '\n';
        }
    }
    return 0;
}

} // namespace rehab::cli
