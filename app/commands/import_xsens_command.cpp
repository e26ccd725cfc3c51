// `rehabmotion-cli import-xsens`: Xsens / Movella MT Manager text exports, one file per sensor,
// into one raw recording CSV (docs/formats.md), which `angles` and `import` then take.
#include "commands/command_line.h"
#include "commands/commands.h"
#include "rehab/motion/xsens_import.h"

#include <QString>

namespace rehab::cli {
namespace {

QString importXsensUsage() {
    return QStringLiteral(
        "Usage: rehabmotion-cli import-xsens --map SEGMENT=FILE [--map SEGMENT=FILE ...]\n"
        "                                    --output RAW.csv [options]\n"
        "\n"
        "Converts MT Manager text exports (one file per sensor: '//' header lines, a column line\n"
        "with PacketCounter, Acc_X..Z (m/s^2), Gyr_X..Z (rad/s) and optionally Mag_X..Z (units\n"
        "of the local field)) into one raw recording. Times come from PacketCounter (16-bit,\n"
        "unwrapped); a jump in it is a dropout. Prints what was read; a bad file gives its line.\n"
        "\n"
        "Options:\n"
        "  --map SEGMENT=FILE      the export of the sensor on that segment (pelvis, thigh_r,\n"
        "                          shank_r, ...); once per sensor (required)\n"
        "  --output FILE           the raw recording to write (required)\n"
        "  --rate HZ               the sample rate, when the files state no '// Update Rate'\n"
        "  --local-field UT        the local magnetic field magnitude, microtesla, that the\n"
        "                          magnetometer's units are scaled by (default 50)\n"
        "  --npose T0:T1           mark seconds T0-T1 (from the start) as the N-pose phase\n"
        "  --functional SEGMENT:T0:T1\n"
        "                          mark a functional movement of a segment\n"
        "  -h, --help              show this help\n");
}

/// "T0:T1" -> the two numbers.
bool parseSpan(const QString& text, double& t0, double& t1) {
    const QStringList parts = text.split(QLatin1Char(':'));
    bool ok0 = false;
    bool ok1 = false;
    if (parts.size() != 2) {
        return false;
    }
    t0 = parts[0].toDouble(&ok0);
    t1 = parts[1].toDouble(&ok1);
    return ok0 && ok1 && t1 > t0 && t0 >= 0.0;
}

} // namespace

int importXsensCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    CommandLine line(QStringLiteral("import-xsens"), importXsensUsage());
    line.addValueOptions({{"map", "SEGMENT=FILE"},
                          {"output", "FILE"},
                          {"rate", "HZ"},
                          {"local-field", "UT"},
                          {"npose", "T0:T1"},
                          {"functional", "SEGMENT:T0:T1"}});
    if (const std::optional<int> done = line.parse(arguments, out, err))
        return *done;
    std::vector<std::pair<motion::Segment, QString>> maps;
    const QString output = line.value(QStringLiteral("output"));
    motion::XsensImportParams params;
    for (const QString& v : line.values(QStringLiteral("map"))) {
        const qsizetype eq = v.indexOf(QLatin1Char('='));
        const std::optional<motion::Segment> segment =
            eq > 0 ? motion::segmentFromName(v.left(eq).toStdString()) : std::nullopt;
        if (!segment || eq + 1 >= v.size()) {
            return line.usageError(err, QStringLiteral("--map needs SEGMENT=FILE with a segment "
                                                       "name of the body model (e.g. "
                                                       "thigh_r=thigh.txt), not '%1'")
                                            .arg(v));
        }
        maps.emplace_back(*segment, v.mid(eq + 1));
    }
    for (const QString& name : {QStringLiteral("rate"), QStringLiteral("local-field")}) {
        if (!line.isSet(name))
            continue;
        const QString v = line.value(name);
        bool ok = false;
        const double number = v.toDouble(&ok);
        if (!ok || !(number > 0.0) || number > 10000.0) {
            return line.usageError(
                err, QStringLiteral("--%1 needs a positive number, not '%2'").arg(name, v));
        }
        (name == QStringLiteral("rate") ? params.sampleRateHz : params.localFieldMicroT) = number;
    }
    // The phases in the order given.
    for (const auto& [a, v] :
         line.valuesInOrder({QStringLiteral("npose"), QStringLiteral("functional")})) {
        motion::RawPhase phase;
        if (a == QStringLiteral("npose")) {
            if (!parseSpan(v, phase.t0S, phase.t1S)) {
                return line.usageError(
                    err,
                    QStringLiteral("--npose needs T0:T1 in seconds with T1 > T0, not '%1'").arg(v));
            }
            phase.kind = motion::RawPhaseKind::NPose;
        } else {
            const qsizetype colon = v.indexOf(QLatin1Char(':'));
            phase.kind = motion::RawPhaseKind::Functional;
            phase.segment =
                colon > 0 ? motion::segmentFromName(v.left(colon).toStdString()) : std::nullopt;
            if (!phase.segment || !parseSpan(v.mid(colon + 1), phase.t0S, phase.t1S)) {
                return line.usageError(
                    err, QStringLiteral("--functional needs SEGMENT:T0:T1, not '%1'").arg(v));
            }
        }
        params.phases.push_back(phase);
    }
    if (maps.empty() || output.isEmpty()) {
        return line.usageError(err, QStringLiteral("at least one --map and --output are required"),
                               true);
    }
    std::vector<motion::XsensSensor> sensors;
    for (const auto& [segment, path] : maps) {
        Result<motion::XsensExport> data = motion::readXsensExportFile(path.toStdString());
        if (!data) {
            err << "rehabmotion-cli import-xsens: " << fromStd(data.error().message) << '\n';
            return 1;
        }
        out << QStringLiteral(
                   "%1: %2 samples, %3 packets missing, %4 rows without inertial data%5\n")
                   .arg(path)
                   .arg(data->samples.size())
                   .arg(data->droppedPackets)
                   .arg(data->skippedRows)
                   .arg(data->hasMagnetometer ? QString()
                                              : QStringLiteral(" (no magnetometer: use --no-mag)"));
        sensors.push_back({segment, std::move(*data)});
    }
    const Result<motion::RawRecording> recording = motion::combineXsensExports(sensors, params);
    if (!recording) {
        err << "rehabmotion-cli import-xsens: " << fromStd(recording.error().message) << '\n';
        return 1;
    }
    const Result<void> written = motion::writeRawCsvFile(output.toStdString(), *recording);
    if (!written) {
        err << "rehabmotion-cli import-xsens: " << fromStd(written.error().message) << '\n';
        return 1;
    }
    out << "Wrote " << recording->samples.size() << " samples of " << recording->nodes.size()
        << " sensors (" << QString::number(recording->endTimeS() - recording->startTimeS(), 'f', 2)
        << " s at " << recording->sampleRateHz << " Hz) to " << output << ".\n";
    return 0;
}

} // namespace rehab::cli
