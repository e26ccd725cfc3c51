// `rehabmotion-cli angles`: a raw recording in, the clinical joint angles out (docs/formats.md),
// with the posture calibration it performed and the clinical summary printed.
#include "commands/command_line.h"
#include "commands/commands.h"
#include "rehab/motion/raw_recording.h"
#include "rehab/motion/recording_angles.h"
#include "rehab/motion/skeleton_definition.h"
#include "rehab/motion/units.h"

#include <QString>
#include <cmath>

namespace rehab::cli {
namespace {

QString anglesUsage() {
    return QStringLiteral(
        "Usage: rehabmotion-cli angles --input RAW.csv --output ANGLES.csv [options]\n"
        "\n"
        "Reads a raw recording (docs/formats.md), calibrates the posture from the phases in its\n"
        "header (or takes identity mountings for '# mounting identity'), fuses every node and\n"
        "writes time_s plus one column per measurable clinical angle, in degrees. Prints the\n"
        "posture calibration and the clinical summary of the exercise (the part after the last\n"
        "calibration phase).\n"
        "\n"
        "Options:\n"
        "  --input FILE       the raw recording (required)\n"
        "  --output FILE      where to write the angles CSV (required)\n"
        "  --filter NAME      orientation filter: default, vqf, legacy, paper, complementary, "
        "gyro\n"
        "                     (default: default)\n"
        "  --no-mag           six-axis fusion (no magnetometer): every node's heading is\n"
        "                     aligned to the body's at the end of the N-pose\n"
        "  --no-hinge-heading leave out the hinge heading correction of the elbows, knees\n"
        "                     and ankles (Laidig et al. 2017; on by default)\n"
        "  --hinge-window S   its window, seconds (default 4)\n"
        "  --skeleton FILE    a patient's skeleton definition (resources/skeleton/skeleton.txt\n"
        "                     format): its target ranges replace the normal ranges (AAOS)\n"
        "  --strict           refuse the recording when a functional movement fails its\n"
        "                     checks (default: calibrate that node by the N-pose, with a note)\n"
        "  --quiet            print no summary\n"
        "  -h, --help         show this help\n");
}

QString fromStd(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

QString deg(double rad, int decimals = 1) {
    QString text = QString::number(motion::radToDeg(rad), 'f', decimals);
    return text == QStringLiteral("-0.0") ? QStringLiteral("0.0") : text;
}

/// A limit in whole degrees, '-' where none is set (no published normal value).
QString limitText(double rad) {
    return std::isfinite(rad) ? deg(rad, 0) : QStringLiteral("-");
}

QString methodName(motion::MountingMethod method) {
    switch (method) {
    case motion::MountingMethod::Identity:
        return QStringLiteral("identity");
    case motion::MountingMethod::NPose:
        return QStringLiteral("n-pose");
    case motion::MountingMethod::Functional:
        return QStringLiteral("functional");
    case motion::MountingMethod::Walk:
        return QStringLiteral("walk");
    case motion::MountingMethod::HingeAxis:
        return QStringLiteral("hinge-axis");
    }
    return {};
}

void printCalibration(const motion::RecordingAngles& angles, QTextStream& out) {
    out << "Posture calibration (body heading " << deg(angles.calibration.bodyHeadingRad)
        << " deg from north):\n";
    for (const motion::NodeMounting& m : angles.calibration.nodes) {
        const Eigen::AngleAxisd mounting(m.qSegmentFromSensor);
        out << QStringLiteral("  node %1 %2: %3, mounting %4 deg")
                   .arg(m.node)
                   .arg(fromStd(motion::segmentName(m.segment)), -12)
                   .arg(methodName(m.method), -10)
                   .arg(deg(mounting.angle()));
        if (m.method == motion::MountingMethod::Functional) {
            out << QStringLiteral(", movement %1 deg, %2% about one axis")
                       .arg(deg(m.functionalRangeRad, 0))
                       .arg(qRound(100.0 * m.functionalAxisShare));
        } else if (m.method == motion::MountingMethod::Walk) {
            out << QStringLiteral(", walked %1 m, straightness %2")
                       .arg(m.functionalRangeRad, 0, 'f', 2)
                       .arg(m.functionalAxisShare, 0, 'f', 2);
        } else if (m.method == motion::MountingMethod::HingeAxis) {
            out << QStringLiteral(", joint range %1 deg, excitation %2, residual %3%")
                       .arg(deg(m.functionalRangeRad, 0))
                       .arg(m.functionalAxisShare, 0, 'f', 2)
                       .arg(qRound(100.0 * m.hingeRelativeResidual));
        }
        if (m.hasStaticPose) {
            out << QStringLiteral(", N-pose %1 deg from neutral, gyro bias %2 deg/s")
                       .arg(deg(m.neutralPoseDeviationRad))
                       .arg(deg(m.gyrBiasRadPerS.norm(), 2));
        }
        const std::size_t s = motion::index(m.segment);
        if (angles.neutralHeadingOffsetRad[s] != 0.0) {
            out << QStringLiteral(", heading aligned by %1 deg")
                       .arg(deg(angles.neutralHeadingOffsetRad[s]));
        }
        if (angles.hingeOffsetMaxRad[s] > 0.0) {
            out << QStringLiteral(", hinge heading correction %1 deg rms (max %2)")
                       .arg(deg(angles.hingeOffsetRmsRad[s]))
                       .arg(deg(angles.hingeOffsetMaxRad[s]));
        }
        out << '\n';
    }
    for (const std::string& note : angles.calibration.notes) {
        out << "  Note: " << fromStd(note) << '\n';
    }
}

void printSummary(const motion::RecordingAngles& angles, const motion::AngleLimits& limits,
                  QTextStream& out) {
    out << QStringLiteral("Clinical summary from %1 s (degrees; limits: the normal ranges (AAOS), "
                          "or the skeleton definition's target ranges):\n")
               .arg(angles.exerciseStartS, 0, 'f', 2);
    out << QStringLiteral("  %1 %2 %3 %4 %5 %6 %7 %8\n")
               .arg(QStringLiteral("angle"), -30)
               .arg(QStringLiteral("min"), 7)
               .arg(QStringLiteral("max"), 7)
               .arg(QStringLiteral("range"), 7)
               .arg(QStringLiteral("normal"), 11)
               .arg(QStringLiteral("reached"), 8)
               .arg(QStringLiteral("out(s)"), 7)
               .arg(QStringLiteral("reps"), 5);
    for (motion::AngleChannel c : angles.channels) {
        const motion::AngleSummary& s = angles.summary[motion::index(c)];
        const motion::AngleLimit& limit = limits[motion::index(c)];
        if (s.sampleCount == 0) {
            out << QStringLiteral("  %1 no samples\n")
                       .arg(fromStd(motion::angleChannelInfo(c).name), -30);
            continue;
        }
        out << QStringLiteral("  %1 %2 %3 %4 %5 %6 %7 %8\n")
                   .arg(fromStd(motion::angleChannelInfo(c).name), -30)
                   .arg(deg(s.minRad), 7)
                   .arg(deg(s.maxRad), 7)
                   .arg(deg(s.rangeRad()), 7)
                   .arg(limitText(limit.minRad) + QStringLiteral("..") + limitText(limit.maxRad),
                        11)
                   .arg(QString::number(100.0 * motion::shareOfRange(s, limit).value_or(0.0), 'f',
                                        0) +
                            QLatin1Char('%'),
                        8)
                   .arg(QString::number(s.outOfRangeS.value_or(0.0), 'f', 1), 7)
                   .arg(s.repetitions.size(), 5);
    }
    // The peak of each direction and the arc, as a clinician writes them down.
    for (motion::AngleChannel c : angles.channels) {
        const motion::AngleSummary& s = angles.summary[motion::index(c)];
        const motion::AngleChannelInfo& info = motion::angleChannelInfo(c);
        if (s.sampleCount == 0) {
            continue;
        }
        QString line =
            QStringLiteral("  %1: %2 %3 deg")
                .arg(fromStd(info.name), fromStd(info.positiveName), deg(s.peakPositiveRad(), 0));
        if (!info.negativeName.empty()) {
            line += QStringLiteral(", %1 %2 deg")
                        .arg(fromStd(info.negativeName), deg(s.peakNegativeRad(), 0));
        }
        out << line
            << QStringLiteral(", arc %1 deg%2\n")
                   .arg(deg(s.rangeRad(), 0),
                        info.secondary ? QStringLiteral(" (secondary, less reliable)") : QString());
    }
    for (motion::AngleChannel c : angles.channels) {
        const motion::AngleSummary& s = angles.summary[motion::index(c)];
        if (s.outOfRangeCount > 0) {
            out << QStringLiteral("  %1 beyond its limits for %2 s (%3 frames), first at %4 s\n")
                       .arg(fromStd(motion::angleChannelInfo(c).name))
                       .arg(s.outOfRangeS.value_or(0.0), 0, 'f', 2)
                       .arg(s.outOfRangeCount)
                       .arg(s.firstOutOfRangeS.value_or(0.0), 0, 'f', 2);
        }
    }
    for (motion::AngleChannel c : angles.channels) {
        const motion::AngleSummary& s = angles.summary[motion::index(c)];
        if (s.repetitions.empty()) {
            continue;
        }
        out << QStringLiteral("  %1 repetitions (range deg / duration s):")
                   .arg(fromStd(motion::angleChannelInfo(c).name));
        for (const motion::Repetition& r : s.repetitions) {
            out << QStringLiteral(" %1/%2").arg(deg(r.rangeRad(), 0)).arg(r.durationS(), 0, 'f', 1);
        }
        out << '\n';
    }
}

} // namespace

int anglesCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    CommandLine line(QStringLiteral("angles"), anglesUsage());
    line.addValueOptions({{"input", "FILE"},
                          {"output", "FILE"},
                          {"filter", "NAME"},
                          {"skeleton", "FILE"},
                          {"hinge-window", "S"}});
    line.addSwitch({QStringLiteral("no-mag")});
    line.addSwitch({QStringLiteral("no-hinge-heading")});
    line.addSwitch({QStringLiteral("strict")});
    line.addSwitch({QStringLiteral("quiet")});
    if (const std::optional<int> done = line.parse(arguments, out, err))
        return *done;
    const QString input = line.value(QStringLiteral("input"));
    const QString output = line.value(QStringLiteral("output"));
    const bool quiet = line.isSet(QStringLiteral("quiet"));
    motion::RecordingAnglesParams params;
    if (input.isEmpty() || output.isEmpty())
        return line.usageError(err, QStringLiteral("--input and --output are required"), true);
    if (line.isSet(QStringLiteral("filter"))) {
        const QString filterName = line.value(QStringLiteral("filter"));
        const std::optional<motion::FilterKind> kind =
            motion::filterKindFromName(filterName.toStdString());
        if (!kind) {
            return line.usageError(err, QStringLiteral("unknown filter '%1' (known: default, vqf, "
                                                       "legacy, paper, complementary, gyro)")
                                            .arg(filterName));
        }
        params.filter = *kind;
    }
    if (line.isSet(QStringLiteral("hinge-window"))) {
        bool ok = false;
        const double windowS = line.value(QStringLiteral("hinge-window")).toDouble(&ok);
        if (!ok || !(windowS > 0.0) || windowS > 600.0) {
            return line.usageError(
                err, QStringLiteral("--hinge-window needs a number of seconds from 0 to 600"));
        }
        params.hingeHeading.windowS = windowS;
    }
    if (line.isSet(QStringLiteral("no-mag")))
        params.useMagnetometer = false;
    if (line.isSet(QStringLiteral("no-hinge-heading")))
        params.hingeHeadingCorrection = false;
    if (line.isSet(QStringLiteral("strict")))
        params.calibration.refuseFailedFunctional = true;
    if (line.isSet(QStringLiteral("skeleton"))) {
        const Result<motion::SkeletonDefinition> skeleton = motion::loadSkeletonDefinitionFile(
            line.value(QStringLiteral("skeleton")).toStdString());
        if (!skeleton) {
            err << "rehabmotion-cli angles: " << fromStd(skeleton.error().message) << '\n';
            return 1;
        }
        params.limits = skeleton->angleLimits;
    }

    const Result<motion::RawRecording> recording = motion::readRawCsvFile(input.toStdString());
    if (!recording) {
        err << "rehabmotion-cli angles: " << fromStd(recording.error().message) << '\n';
        return 1;
    }
    const Result<motion::RecordingAngles> angles =
        motion::computeRecordingAngles(*recording, params);
    if (!angles) {
        err << "rehabmotion-cli angles: " << fromStd(angles.error().message) << '\n';
        return 1;
    }
    const Result<void> written = motion::writeAnglesCsvFile(output.toStdString(), *angles);
    if (!written) {
        err << "rehabmotion-cli angles: " << fromStd(written.error().message) << '\n';
        return 1;
    }
    if (!quiet) {
        out << "Read " << recording->samples.size() << " samples of " << recording->nodes.size()
            << " nodes ("
            << QString::number(recording->endTimeS() - recording->startTimeS(), 'f', 1)
            << " s); wrote " << angles->timesS.size() << " frames of " << angles->channels.size()
            << " angles to " << output << ".\n";
        printCalibration(*angles, out);
        printSummary(*angles, params.limits, out);
    }
    return 0;
}

} // namespace rehab::cli
