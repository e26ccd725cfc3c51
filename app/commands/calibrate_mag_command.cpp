// `rehabmotion-cli calibrate-mag`: fits the magnetometer hard- and soft-iron calibration of every
// node of a raw recording (docs/formats.md) and prints the parameters and quality figures, or why
// the capture was refused.
#include "commands/command_line.h"
#include "commands/commands.h"
#include "rehab/motion/mag_calibration.h"
#include "rehab/motion/raw_recording.h"

#include <QString>
#include <vector>

namespace rehab::cli {
namespace {

QString calibrateMagUsage() {
    return QStringLiteral(
        "Usage: rehabmotion-cli calibrate-mag --input RAW.csv\n"
        "\n"
        "Reads a raw recording (docs/formats.md) taken while each node was turned through all\n"
        "directions, fits each node's magnetometer hard iron (offset, uT) and soft iron (3x3\n"
        "correction) by least squares, and prints them with the quality of the fit: the spread of\n"
        "the corrected field strength, the share of directions covered, the fitted field strength\n"
        "and the condition number. A capture that does not cover enough directions, gives no\n"
        "ellipsoid, an implausible field or a worse spread is refused with what to do.\n"
        "\n"
        "Options:\n"
        "  --input FILE    the raw recording (required)\n"
        "  -h, --help      show this help\n"
        "\n"
        "Exit status: 0 when every node was calibrated, 1 when the file could not be read or a\n"
        "node's capture was refused, 2 on a usage error.\n");
}

void printCalibration(const motion::MagCalibration& mag, QTextStream& out) {
    const Eigen::Vector3d& h = mag.hardIronMicroT;
    out << QStringLiteral("  hard iron (uT):        %1 %2 %3\n")
               .arg(fixed(h.x(), 3), 9)
               .arg(fixed(h.y(), 3), 9)
               .arg(fixed(h.z(), 3), 9);
    for (int r = 0; r < 3; ++r) {
        out << (r == 0 ? QStringLiteral("  soft iron:             ")
                       : QStringLiteral("                         "))
            << QStringLiteral("%1 %2 %3\n")
                   .arg(fixed(mag.softIron(r, 0), 5), 9)
                   .arg(fixed(mag.softIron(r, 1), 5), 9)
                   .arg(fixed(mag.softIron(r, 2), 5), 9);
    }
    out << QStringLiteral("  field strength:        %1 uT\n")
               .arg(fixed(mag.fieldStrengthMicroT, 2));
    out << QStringLiteral("  norm spread:           %1 % corrected (%2 % uncorrected)\n")
               .arg(fixed(mag.residualPercent, 2))
               .arg(fixed(mag.rawResidualPercent, 2));
    out << QStringLiteral("  directions covered:    %1 %\n")
               .arg(fixed(100.0 * mag.coverageFraction, 0));
    out << QStringLiteral("  condition number:      %1\n").arg(fixed(mag.conditionNumber, 1));
    out << QStringLiteral("  readings used:         %1\n").arg(mag.sampleCount);
}

} // namespace

int calibrateMagCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    CommandLine line(QStringLiteral("calibrate-mag"), calibrateMagUsage());
    line.addValueOption({QStringLiteral("input")}, QStringLiteral("FILE"));
    if (const std::optional<int> done = line.parse(arguments, out, err))
        return *done;
    const QString input = line.value(QStringLiteral("input"));
    if (input.isEmpty())
        return line.usageError(err, QStringLiteral("--input FILE is required"), true);
    const auto recording = motion::readRawCsvFile(input.toStdString());
    if (!recording) {
        err << QStringLiteral("rehabmotion-cli calibrate-mag: %1\n")
                   .arg(fromStd(recording.error().message));
        return 1;
    }
    int refused = 0;
    for (const motion::RawNode& node : recording->nodes) {
        const std::vector<motion::ImuSample> samples = recording->samplesOfNode(node.id);
        std::vector<Eigen::Vector3d> mag;
        mag.reserve(samples.size());
        for (const motion::ImuSample& s : samples) {
            mag.push_back(s.magMicroT);
        }
        out << QStringLiteral("Node %1 (%2), %3 samples:\n")
                   .arg(node.id)
                   .arg(fromStd(std::string(motion::segmentName(node.segment))))
                   .arg(samples.size());
        const auto fit = motion::fitMagCalibration(mag);
        if (fit) {
            printCalibration(*fit, out);
        } else {
            ++refused;
            out << QStringLiteral("  refused: %1\n").arg(fromStd(fit.error().message));
        }
    }
    if (refused > 0) {
        err << QStringLiteral("rehabmotion-cli calibrate-mag: %1 of %2 nodes refused; see above\n")
                   .arg(refused)
                   .arg(recording->nodes.size());
        return 1;
    }
    return 0;
}

} // namespace rehab::cli
