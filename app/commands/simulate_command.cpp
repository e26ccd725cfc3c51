// `rehabmotion-cli simulate`: writes a simulated raw recording (docs/formats.md) of a scripted
// exercise, with the calibration movements in front and the true joint angles beside it, so that
// every accuracy figure of docs/validation.md can be reproduced.
#include "commands/command_line.h"
#include "commands/commands.h"
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/raw_recording.h"
#include "rehab/motion/units.h"

#include <QString>
#include <fstream>

namespace rehab::cli {
namespace {

QString simulateUsage() {
    QString exercises;
    for (motion::Exercise e : motion::allExercises()) {
        const std::string_view name = motion::exerciseName(e);
        exercises += (exercises.isEmpty() ? QString() : QStringLiteral(", ")) +
                     QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
    }
    return QStringLiteral(
               "Usage: rehabmotion-cli simulate --exercise NAME --output RAW.csv [options]\n"
               "\n"
               "Simulates a person doing a scripted exercise with inertial nodes strapped on\n"
               "(MPU-9150 noise, gyroscope bias, linear accelerations of the real segment motion)\n"
               "and writes the raw recording; the calibration movements (N-pose, functional\n"
               "movements) come first and are marked in its header.\n"
               "\n"
               "Options:\n"
               "  --exercise NAME          %1\n"
               "  --duration-s N           length of the exercise after the calibration (default "
               "60)\n"
               "  --output FILE            the raw recording to write (required)\n"
               "  --truth FILE             also write the true joint angles (degrees)\n"
               "  --mounting MODE          random (default; up to 60 deg) or identity\n"
               "  --calibration MODE       functional (default with random mounting), npose\n"
               "                           (default with identity) or none\n"
               "  --nodes SET              full (15 nodes, default) or arm (pelvis, thorax, both "
               "arms)\n"
               "  --mag-disturbance SEG,T0,T1  disturb the field at the node on segment SEG from\n"
               "                           T0 to T1 seconds of exercise time (may be repeated)\n"
               "  --rate-hz R              sampling rate (default 100)\n"
               "  --heading-deg H          direction the subject faces, from north (default 30)\n"
               "  --seed N                 random seed (default 1)\n"
               "  --reach F                the share of the exercise's full amplitude the "
               "simulated\n"
               "                           patient reaches, above 0 and at most 1 (default 1)\n"
               "  --no-noise               exact readings (no noise, no bias)\n"
               "  -h, --help               show this help\n")
        .arg(exercises);
}

bool parseNumber(const QString& text, double& value) {
    bool ok = false;
    value = text.toDouble(&ok);
    return ok && std::isfinite(value);
}

/// The numeric options (--duration-s, --rate-hz, --heading-deg, --reach, --seed) into `params`;
/// the exit code of a usage error when one is out of its range.
std::optional<int> readSimulationNumbers(const CommandLine& line,
                                         motion::SimulatedRecordingParams& params,
                                         QTextStream& err) {
    double number = 0.0;
    auto given = [&line, &number](const char* name) {
        const QString key = QString::fromLatin1(name);
        return line.isSet(key) ? std::optional<bool>(parseNumber(line.value(key), number))
                               : std::nullopt;
    };
    if (const std::optional<bool> ok = given("duration-s")) {
        if (!*ok || number <= 0.0 || number > 24.0 * 3600.0)
            return line.usageError(err, QStringLiteral("--duration-s needs a positive number of "
                                                       "seconds"));
        params.exerciseDurationS = number;
    }
    if (const std::optional<bool> ok = given("rate-hz")) {
        if (!*ok || number < 10.0 || number > 1000.0)
            return line.usageError(err,
                                   QStringLiteral("--rate-hz needs a rate between 10 and 1000 Hz"));
        params.sampleRateHz = number;
    }
    if (const std::optional<bool> ok = given("heading-deg")) {
        if (!*ok)
            return line.usageError(err, QStringLiteral("--heading-deg needs a number"));
        params.simulator.headingRad = motion::degToRad(number);
    }
    if (const std::optional<bool> ok = given("reach")) {
        if (!*ok || !(number > 0.0 && number <= 1.0))
            return line.usageError(
                err, QStringLiteral("--reach needs a share above 0 and at most 1 (e.g. 0.7)"));
        params.simulator.reach = number;
    }
    if (line.isSet(QStringLiteral("seed"))) {
        bool ok = false;
        params.simulator.seed = line.value(QStringLiteral("seed")).toULongLong(&ok);
        if (!ok)
            return line.usageError(err, QStringLiteral("--seed needs a whole number"));
    }
    return std::nullopt;
}

} // namespace

int simulateCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    CommandLine line(QStringLiteral("simulate"), simulateUsage());
    line.addValueOptions({{"exercise", "NAME"},
                          {"duration-s", "N"},
                          {"output", "FILE"},
                          {"truth", "FILE"},
                          {"mounting", "MODE"},
                          {"calibration", "MODE"},
                          {"nodes", "SET"},
                          {"mag-disturbance", "SEG,T0,T1"},
                          {"rate-hz", "R"},
                          {"heading-deg", "H"},
                          {"seed", "N"},
                          {"reach", "F"}});
    line.addSwitch({QStringLiteral("no-noise")});
    if (const std::optional<int> done = line.parse(arguments, out, err))
        return *done;
    motion::SimulatedRecordingParams params;
    params.simulator.exercise = motion::Exercise::ElbowFlexion;
    params.simulator.headingRad = motion::degToRad(30.0);
    if (line.isSet(QStringLiteral("no-noise")))
        params.noise = false;
    const QString output = line.value(QStringLiteral("output"));
    const QString truthPath = line.value(QStringLiteral("truth"));
    auto valueOr = [&line](const char* name, const QString& fallback) {
        const QString key = QString::fromLatin1(name);
        return line.isSet(key) ? line.value(key) : fallback;
    };
    const QString mounting = valueOr("mounting", QStringLiteral("random"));
    QString calibration = line.value(QStringLiteral("calibration"));
    const QString nodes = valueOr("nodes", QStringLiteral("full"));
    const bool exerciseGiven = line.isSet(QStringLiteral("exercise"));
    if (exerciseGiven) {
        const QString v = line.value(QStringLiteral("exercise"));
        const std::optional<motion::Exercise> e = motion::exerciseFromName(v.toStdString());
        if (!e)
            return line.usageError(err, QStringLiteral("unknown exercise '%1'").arg(v), true);
        params.simulator.exercise = *e;
    }
    if (const std::optional<int> bad = readSimulationNumbers(line, params, err))
        return *bad;
    struct Disturbance {
        motion::Segment segment;
        double t0S;
        double t1S;
    };
    std::vector<Disturbance> disturbances;
    for (const QString& v : line.values(QStringLiteral("mag-disturbance"))) {
        const QStringList parts = v.split(QLatin1Char(','));
        double t0 = 0.0;
        double t1 = 0.0;
        const std::optional<motion::Segment> segment =
            parts.size() == 3 ? motion::segmentFromName(parts[0].toStdString()) : std::nullopt;
        if (!segment || !parseNumber(parts[1], t0) || !parseNumber(parts[2], t1) || t1 <= t0) {
            return line.usageError(
                err,
                QStringLiteral("--mag-disturbance needs SEGMENT,T0,T1 (e.g. forearm_r,20,30)"));
        }
        disturbances.push_back({*segment, t0, t1});
    }
    if (!exerciseGiven || output.isEmpty())
        return line.usageError(err, QStringLiteral("--exercise and --output are required"), true);
    if (mounting != QStringLiteral("random") && mounting != QStringLiteral("identity")) {
        err << "rehabmotion-cli simulate: --mounting must be random or identity\n";
        return 2;
    }
    const bool identity = mounting == QStringLiteral("identity");
    if (calibration.isEmpty()) {
        calibration = identity ? QStringLiteral("npose") : QStringLiteral("functional");
    }
    if (calibration != QStringLiteral("functional") && calibration != QStringLiteral("npose") &&
        calibration != QStringLiteral("none")) {
        err << "rehabmotion-cli simulate: --calibration must be functional, npose or none\n";
        return 2;
    }
    if (calibration == QStringLiteral("none") && !identity) {
        err << "rehabmotion-cli simulate: without calibration movements the mounting must be "
               "identity\n";
        return 2;
    }
    using motion::Segment;
    if (nodes == QStringLiteral("arm")) {
        params.segments = {Segment::Pelvis,    Segment::Thorax,   Segment::UpperArmL,
                           Segment::UpperArmR, Segment::ForearmL, Segment::ForearmR,
                           Segment::HandL,     Segment::HandR};
    } else if (nodes != QStringLiteral("full")) {
        err << "rehabmotion-cli simulate: --nodes must be full or arm\n";
        return 2;
    }
    std::vector<Segment> carried = params.segments;
    if (carried.empty()) {
        for (const motion::SegmentInfo& info : motion::segmentTable()) {
            if (info.segment != Segment::Neck) {
                carried.push_back(info.segment);
            }
        }
    }

    motion::CalibrationScript& script = params.simulator.calibration;
    script.enabled = calibration != QStringLiteral("none");
    if (calibration == QStringLiteral("functional")) {
        for (Segment s : carried) {
            // Hands have no joint about their z axis in the body model: N-pose only.
            if (s != Segment::HandL && s != Segment::HandR) {
                script.functionalSegments.push_back(s);
            }
        }
    }
    if (!identity) {
        params.simulator.qSegmentFromSensor =
            motion::randomMountings(params.simulator.seed * 7919 + 13, motion::degToRad(60.0));
    }
    params.declareIdentityMounting = identity;
    for (const Disturbance& d : disturbances) {
        motion::MagneticDisturbance m;
        m.segment = d.segment;
        m.startS = script.exerciseStartS() + d.t0S;
        m.endS = script.exerciseStartS() + d.t1S;
        params.simulator.magneticDisturbances.push_back(m);
    }

    const motion::SimulatedRecording recording = motion::simulateRecording(params);
    const Result<void> written = motion::writeRawCsvFile(output.toStdString(), recording.raw);
    if (!written) {
        err << "rehabmotion-cli simulate: " << QString::fromStdString(written.error().message)
            << '\n';
        return 1;
    }
    if (!truthPath.isEmpty()) {
        std::ofstream truth(truthPath.toStdString());
        if (!truth) {
            err << "rehabmotion-cli simulate: cannot open '" << truthPath << "' for writing\n";
            return 1;
        }
        motion::writeTruthCsv(truth, recording);
        truth.flush();
        if (!truth) {
            err << "rehabmotion-cli simulate: writing '" << truthPath << "' failed\n";
            return 1;
        }
    }
    out << "Wrote " << recording.raw.samples.size() << " samples of " << recording.raw.nodes.size()
        << " nodes (" << QString::number(recording.raw.endTimeS(), 'f', 1) << " s, exercise from "
        << QString::number(recording.exerciseStartS, 'f', 1) << " s) to " << output << ".\n";
    return 0;
}

} // namespace rehab::cli
