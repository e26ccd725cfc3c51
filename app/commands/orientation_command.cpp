// `rehabmotion-cli orientation`: a trial in the BROAD CSV format in, the orientation a filter
// estimates for every row out (t,qw,qx,qy,qz; sensor to ENU, scalar first).
#include "commands/command_line.h"
#include "commands/commands.h"
#include "rehab/motion/broad_evaluation.h"
#include "rehab/motion/broad_trial.h"
#include "rehab/motion/orientation_filter.h"

#include <QString>

namespace rehab::cli {
namespace {

QString orientationUsage() {
    return QStringLiteral(
        "Usage: rehabmotion-cli orientation --input TRIAL.csv[.gz] --output OUT.csv [options]\n"
        "\n"
        "Reads a recording in the CSV format of the BROAD benchmark (header t,gyr_x..z,acc_x..z,\n"
        "mag_x..z in s, rad/s, m/s^2 and uT; reference columns optional; gzip or plain) and "
        "writes\n"
        "the estimated orientation of every row as t,qw,qx,qy,qz (sensor to East-North-Up,\n"
        "scalar first).\n"
        "\n"
        "Options:\n"
        "  --input FILE       the trial (required)\n"
        "  --output FILE      where to write the orientations (required)\n"
        "  --filter NAME      default, vqf, legacy, paper, complementary or gyro\n"
        "                     (default: default)\n"
        "  --no-mag           six-axis fusion: no magnetometer, heading relative to the start\n"
        "  -h, --help         show this help\n");
}

} // namespace

int orientationCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    CommandLine line(QStringLiteral("orientation"), orientationUsage());
    line.addValueOptions({{"input", "FILE"}, {"output", "FILE"}, {"filter", "NAME"}});
    line.addSwitch({QStringLiteral("no-mag")});
    if (const std::optional<int> done = line.parse(arguments, out, err))
        return *done;
    const QString input = line.value(QStringLiteral("input"));
    const QString output = line.value(QStringLiteral("output"));
    const QString filterName = line.isSet(QStringLiteral("filter"))
                                   ? line.value(QStringLiteral("filter"))
                                   : QStringLiteral("default");
    const bool useMagnetometer = !line.isSet(QStringLiteral("no-mag"));
    if (input.isEmpty() || output.isEmpty())
        return line.usageError(err, QStringLiteral("--input and --output are required"), true);
    const auto kind = motion::filterKindFromName(filterName.toStdString());
    if (!kind) {
        err << QStringLiteral(
                   "rehabmotion-cli orientation: unknown filter '%1' (default, vqf, legacy, paper, "
                   "complementary, gyro)\n")
                   .arg(filterName);
        return 2;
    }
    const auto trial = motion::readBroadTrial(input.toStdString());
    if (!trial) {
        err << "rehabmotion-cli orientation: " << fromStd(trial.error().message) << '\n';
        return 1;
    }
    const auto estimates = motion::estimateBroadTrial(*trial, *kind, useMagnetometer);
    if (const auto written =
            motion::writeOrientationCsv(output.toStdString(), trial->samples, estimates);
        !written) {
        err << "rehabmotion-cli orientation: " << fromStd(written.error().message) << '\n';
        return 1;
    }
    out << QStringLiteral("%1 rows, %2 Hz, filter %3 (%4): %5\n")
               .arg(trial->samples.size())
               .arg(trial->sampleRateHz, 0, 'f', 3)
               .arg(filterName)
               .arg(useMagnetometer ? QStringLiteral("nine-axis")
                                    : QStringLiteral("six-axis, heading not observable"))
               .arg(output);
    return 0;
}

} // namespace rehab::cli
