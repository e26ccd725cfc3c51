// `rehabmotion-cli simulate` and `rehabmotion-cli angles` as a user runs them: a simulated
// recording written, its angles computed and checked against the truth written beside it, and bad
// input refused with a clear message and the right exit code.
#include "cli_runner.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTextStream>
#include <cmath>
#include <gtest/gtest.h>
#include <map>

namespace {

using rehab::cli::testing::Outcome;
using rehab::cli::testing::runCli;

/// A CSV file as column name -> values (lines starting with '#' skipped).
std::map<QString, std::vector<double>> readCsv(const QString& path) {
    std::map<QString, std::vector<double>> columns;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        return columns;
    }
    QStringList names;
    while (!file.atEnd()) {
        const QString line = QString::fromUtf8(file.readLine()).trimmed();
        if (line.isEmpty() || line.startsWith(QLatin1Char('#'))) {
            continue;
        }
        const QStringList fields = line.split(QLatin1Char(','));
        if (names.isEmpty()) {
            names = fields;
            continue;
        }
        for (qsizetype i = 0; i < fields.size() && i < names.size(); ++i) {
            columns[names[i]].push_back(fields[i].isEmpty() ? NAN : fields[i].toDouble());
        }
    }
    return columns;
}

void writeFile(const QString& path, const QByteArray& content) {
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(content);
}

TEST(AnglesCommand, SimulatedElbowExerciseComesBackWithinOneDegree) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString raw = dir.filePath(QStringLiteral("elbow.csv"));
    const QString truth = dir.filePath(QStringLiteral("elbow.truth.csv"));
    const QString angles = dir.filePath(QStringLiteral("elbow.angles.csv"));
    const Outcome sim = runCli(
        {QStringLiteral("simulate"), QStringLiteral("--exercise"), QStringLiteral("elbow_flexion"),
         QStringLiteral("--duration-s"), QStringLiteral("12"), QStringLiteral("--nodes"),
         QStringLiteral("arm"), QStringLiteral("--output"), raw, QStringLiteral("--truth"), truth,
         QStringLiteral("--seed"), QStringLiteral("3")});
    ASSERT_EQ(sim.exitCode, 0) << sim.err.toStdString();
    EXPECT_TRUE(sim.out.contains(QStringLiteral("Wrote")));

    const Outcome run = runCli({QStringLiteral("angles"), QStringLiteral("--input"), raw,
                                QStringLiteral("--output"), angles});
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    EXPECT_TRUE(run.out.contains(QStringLiteral("functional")));
    EXPECT_TRUE(run.out.contains(QStringLiteral("elbow_r_flexion")));
    EXPECT_TRUE(run.out.contains(QStringLiteral("repetitions")));

    const auto estimate = readCsv(angles);
    const auto reference = readCsv(truth);
    ASSERT_TRUE(estimate.count(QStringLiteral("time_s")));
    // Pelvis, thorax and both arms: spine, shoulders, elbows and wrists are measurable, the legs
    // are not and get no column.
    EXPECT_TRUE(estimate.count(QStringLiteral("spine_lateral_bending")));
    EXPECT_TRUE(estimate.count(QStringLiteral("shoulder_l_abduction")));
    EXPECT_TRUE(estimate.count(QStringLiteral("wrist_r_flexion")));
    EXPECT_FALSE(estimate.count(QStringLiteral("knee_r_flexion")));
    const std::vector<double>& t = estimate.at(QStringLiteral("time_s"));
    const std::vector<double>& elbow = estimate.at(QStringLiteral("elbow_r_flexion"));
    const std::vector<double>& elbowTruth = reference.at(QStringLiteral("elbow_r_flexion"));
    ASSERT_EQ(elbow.size(), elbowTruth.size());
    // The exercise starts after the N-pose and the functional movements of the six arm and trunk
    // segments (the hands have none), 4 s each from 4 s on, and 1 s of rest; the truth says so.
    const double exerciseStartS = 4.0 + 6 * 4.0 + 1.0;
    QFile truthFile(truth);
    ASSERT_TRUE(truthFile.open(QIODevice::ReadOnly | QIODevice::Text));
    EXPECT_EQ(QString::fromUtf8(truthFile.readLine()).trimmed(),
              QStringLiteral("# exercise_start %1").arg(exerciseStartS));
    double sum = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (t[k] >= exerciseStartS) {
            sum += (elbow[k] - elbowTruth[k]) * (elbow[k] - elbowTruth[k]);
            ++n;
        }
    }
    ASSERT_GT(n, 1000);
    // The target for the elbow (the CSV's 4 decimals are far below it).
    EXPECT_LT(std::sqrt(sum / n), 1.0);
}

TEST(AnglesCommand, RefusesBadInputWithAMessage) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString out = dir.filePath(QStringLiteral("out.csv"));

    const Outcome missingArgs = runCli({QStringLiteral("angles")});
    EXPECT_EQ(missingArgs.exitCode, 2);
    EXPECT_TRUE(missingArgs.err.contains(QStringLiteral("--input and --output are required")));

    const Outcome missingFile =
        runCli({QStringLiteral("angles"), QStringLiteral("--input"),
                dir.filePath(QStringLiteral("none.csv")), QStringLiteral("--output"), out});
    EXPECT_EQ(missingFile.exitCode, 1);
    EXPECT_TRUE(missingFile.err.contains(QStringLiteral("Cannot open")));

    const QByteArray header = "# rehabmotion-raw 1\n# rate_hz 100\n# node 1 segment upper_arm_r\n"
                              "# node 2 segment forearm_r\n";
    const QByteArray columns =
        "time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z\n";
    const QString textInNumber = dir.filePath(QStringLiteral("text.csv"));
    writeFile(textInNumber,
              header + columns + "0,1,0,0,0,0,9.81,0,0,21,-42\n0,2,0,zero,0,0,9.81,0,0,21,-42\n");
    const Outcome bad = runCli({QStringLiteral("angles"), QStringLiteral("--input"), textInNumber,
                                QStringLiteral("--output"), out});
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_TRUE(bad.err.contains(QStringLiteral("Line 7: column gyr_y holds 'zero'")))
        << bad.err.toStdString();

    const QString phaseOutside = dir.filePath(QStringLiteral("phase.csv"));
    writeFile(phaseOutside, header + "# phase 0 30 npose\n" + columns +
                                "0,1,0,0,0,0,9.81,0,0,21,-42\n0,2,0,0,0,0,9.81,0,0,21,-42\n");
    const Outcome outside = runCli({QStringLiteral("angles"), QStringLiteral("--input"),
                                    phaseOutside, QStringLiteral("--output"), out});
    EXPECT_EQ(outside.exitCode, 1);
    EXPECT_TRUE(outside.err.contains(QStringLiteral("lies outside the recording")))
        << outside.err.toStdString();

    // A recording without N-pose or identity mounting cannot be calibrated.
    const QString noPose = dir.filePath(QStringLiteral("nopose.csv"));
    writeFile(noPose,
              header + columns + "0,1,0,0,0,0,9.81,0,0,21,-42\n0,2,0,0,0,0,9.81,0,0,21,-42\n");
    const Outcome uncalibrated = runCli({QStringLiteral("angles"), QStringLiteral("--input"),
                                         noPose, QStringLiteral("--output"), out});
    EXPECT_EQ(uncalibrated.exitCode, 1);
    EXPECT_TRUE(uncalibrated.err.contains(QStringLiteral("no static N-pose")));

    const Outcome badFilter = runCli({QStringLiteral("angles"), QStringLiteral("--input"), noPose,
                                      QStringLiteral("--output"), out, QStringLiteral("--filter"),
                                      QStringLiteral("magic")});
    EXPECT_EQ(badFilter.exitCode, 2);
}

TEST(SimulateCommand, RefusesBadOptions) {
    EXPECT_EQ(runCli({QStringLiteral("simulate")}).exitCode, 2);
    const Outcome unknown =
        runCli({QStringLiteral("simulate"), QStringLiteral("--exercise"),
                QStringLiteral("juggling"), QStringLiteral("--output"), QStringLiteral("x.csv")});
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_TRUE(unknown.err.contains(QStringLiteral("unknown exercise 'juggling'")));
    const Outcome disturbance =
        runCli({QStringLiteral("simulate"), QStringLiteral("--exercise"), QStringLiteral("squat"),
                QStringLiteral("--output"), QStringLiteral("x.csv"),
                QStringLiteral("--mag-disturbance"), QStringLiteral("forearm_r,30,20")});
    EXPECT_EQ(disturbance.exitCode, 2);
    for (const char* reach : {"0", "1.2", "most"}) {
        const Outcome bad =
            runCli({QStringLiteral("simulate"), QStringLiteral("--exercise"),
                    QStringLiteral("squat"), QStringLiteral("--output"), QStringLiteral("x.csv"),
                    QStringLiteral("--reach"), QString::fromLatin1(reach)});
        EXPECT_EQ(bad.exitCode, 2) << reach;
        EXPECT_TRUE(bad.err.contains(QStringLiteral("--reach needs a share"))) << reach;
    }
    const Outcome help = runCli({QStringLiteral("simulate"), QStringLiteral("--help")});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(help.out.contains(QStringLiteral("turning_kicking")));
}

} // namespace
