// The fusion commands of rehabmotion-cli: `orientation` and `eval-broad` on a small trial in the
// BROAD format written here, and on missing files, missing columns, text in numbers and bad
// arguments (a clear message and a non-zero exit code each).
#include "cli_runner.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

namespace {

using rehab::cli::testing::Outcome;
using rehab::cli::testing::runCli;

const char* const kOrientationHeader =
    "t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z,gt_qw,gt_qx,gt_qy,gt_qz,movement\n";

/// A node lying level and facing north for 2 s at 100 Hz, the reference the identity, all of it
/// "movement" so that it is evaluated.
std::string levelTrial() {
    std::string text = kOrientationHeader;
    for (int k = 0; k < 200; ++k) {
        text += std::to_string(0.01 * k) + ",0,0,0,0,0,9.81,0,21,-42,1,0,0,0,1\n";
    }
    return text;
}

QString writeFile(const QTemporaryDir& dir, const QString& name, const std::string& text) {
    const QString path = dir.filePath(name);
    std::ofstream(path.toStdString(), std::ios::binary) << text;
    return path;
}

TEST(FusionCommands, OrientationWritesOneRowPerSample) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString input = writeFile(dir, QStringLiteral("level.csv"), levelTrial());
    for (const QString& filter : {QStringLiteral("default"), QStringLiteral("paper"),
                                  QStringLiteral("complementary"), QStringLiteral("gyro")}) {
        for (bool mag : {true, false}) {
            const QString output = dir.filePath(QStringLiteral("out.csv"));
            QStringList args = {QStringLiteral("orientation"),
                                QStringLiteral("--input"),
                                input,
                                QStringLiteral("--output"),
                                output,
                                QStringLiteral("--filter"),
                                filter};
            if (!mag) {
                args << QStringLiteral("--no-mag");
            }
            const Outcome o = runCli(args);
            ASSERT_EQ(o.exitCode, 0) << o.err.toStdString();
            EXPECT_TRUE(o.out.contains(QStringLiteral("200 rows"))) << o.out.toStdString();
            QFile file(output);
            ASSERT_TRUE(file.open(QIODevice::ReadOnly | QIODevice::Text));
            const QStringList lines =
                QString::fromUtf8(file.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
            ASSERT_EQ(lines.size(), 201);
            EXPECT_EQ(lines.front(), QStringLiteral("t,qw,qx,qy,qz"));
            // Level and facing north is the identity: every filter must say so from the first
            // row (exact readings; 8 decimals written).
            EXPECT_EQ(lines[1],
                      QStringLiteral("0.0000,1.00000000,0.00000000,0.00000000,0.00000000"))
                << filter.toStdString();
            EXPECT_TRUE(lines.back().startsWith(QStringLiteral("1.9900,1.00000000,")))
                << lines.back().toStdString();
        }
    }
}

TEST(FusionCommands, OrientationExplainsBadInput) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString output = dir.filePath(QStringLiteral("out.csv"));
    auto run = [&](const QString& input) {
        return runCli({QStringLiteral("orientation"), QStringLiteral("--input"), input,
                       QStringLiteral("--output"), output});
    };
    Outcome o = run(dir.filePath(QStringLiteral("nonexistent.csv.gz")));
    EXPECT_EQ(o.exitCode, 1);
    EXPECT_TRUE(o.err.contains(QStringLiteral("no such file"))) << o.err.toStdString();

    o = run(writeFile(dir, QStringLiteral("cols.csv"), "t,gyr_x,gyr_y,gyr_z,acc_x\n0,0,0,0,9.8\n"));
    EXPECT_EQ(o.exitCode, 1);
    EXPECT_TRUE(o.err.contains(QStringLiteral("line 1: missing column(s) acc_y, acc_z, mag_x")))
        << o.err.toStdString();

    std::string text = levelTrial();
    text += "2.0,0,0,zero,0,0,9.81,0,21,-42,1,0,0,0,1\n"; // line 202
    o = run(writeFile(dir, QStringLiteral("text.csv"), text));
    EXPECT_EQ(o.exitCode, 1);
    EXPECT_TRUE(o.err.contains(QStringLiteral("line 202: column 'gyr_z' is 'zero', not a number")))
        << o.err.toStdString();
    EXPECT_FALSE(QFile::exists(output)); // nothing half-written

    const QString good = writeFile(dir, QStringLiteral("good.csv"), levelTrial());
    o = runCli({QStringLiteral("orientation"), QStringLiteral("--input"), good,
                QStringLiteral("--output"), dir.filePath(QStringLiteral("no/such/dir/out.csv"))});
    EXPECT_EQ(o.exitCode, 1);
    EXPECT_TRUE(o.err.contains(QStringLiteral("Cannot write"))) << o.err.toStdString();

    // Usage errors: exit 2 with the usage.
    o = runCli({QStringLiteral("orientation"), QStringLiteral("--input"), good});
    EXPECT_EQ(o.exitCode, 2);
    EXPECT_TRUE(o.err.contains(QStringLiteral("--input and --output are required")));
    o = runCli({QStringLiteral("orientation"), QStringLiteral("--input"), good,
                QStringLiteral("--output"), output, QStringLiteral("--filter"),
                QStringLiteral("kalman")});
    EXPECT_EQ(o.exitCode, 2);
    EXPECT_TRUE(o.err.contains(QStringLiteral("unknown filter 'kalman'")));
    o = runCli({QStringLiteral("orientation"), QStringLiteral("--bogus")});
    EXPECT_EQ(o.exitCode, 2);
    EXPECT_TRUE(o.err.contains(QStringLiteral("Usage: rehabmotion-cli orientation")));
    o = runCli({QStringLiteral("orientation"), QStringLiteral("--help")});
    EXPECT_EQ(o.exitCode, 0);
    EXPECT_TRUE(o.out.contains(QStringLiteral("t,qw,qx,qy,qz")));
}

TEST(FusionCommands, EvalBroadScoresTheTrialsOfAFolder) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    writeFile(dir, QStringLiteral("01_undisturbed_level.csv"), levelTrial());
    writeFile(dir, QStringLiteral("24_disturbed_level.csv"), levelTrial());
    writeFile(dir, QStringLiteral("notes.txt"), "not a trial");
    const Outcome o = runCli({QStringLiteral("eval-broad"), dir.path()});
    ASSERT_EQ(o.exitCode, 0) << o.err.toStdString();
    EXPECT_TRUE(o.out.contains(QStringLiteral("01_undisturbed_level"))) << o.out.toStdString();
    EXPECT_TRUE(o.out.contains(QStringLiteral("mean undisturbed (1 trials)")));
    EXPECT_TRUE(o.out.contains(QStringLiteral("mean disturbed (1 trials)")));
    EXPECT_TRUE(o.out.contains(QStringLiteral("mean all (2 trials)")));
    // Exact readings of the reference orientation: every error prints as 0.00.
    EXPECT_TRUE(o.out.contains(QStringLiteral("worst nine-axis total: 0.00 deg")))
        << o.out.toStdString();
    const Outcome md = runCli({QStringLiteral("eval-broad"), dir.path(), QStringLiteral("--filter"),
                               QStringLiteral("paper"), QStringLiteral("--markdown")});
    ASSERT_EQ(md.exitCode, 0) << md.err.toStdString();
    EXPECT_TRUE(
        md.out.contains(QStringLiteral("| 01_undisturbed_level | 0.00 | 0.00 | 0.00 | 0.00 |")))
        << md.out.toStdString();
}

TEST(FusionCommands, EvalBroadCrossValidatesByMotionGroup) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    writeFile(dir, QStringLiteral("01_undisturbed_slow_rotation_A.csv"), levelTrial());
    writeFile(dir, QStringLiteral("15_undisturbed_fast_translation_A.csv"), levelTrial());
    const Outcome o = runCli({QStringLiteral("eval-broad"), dir.path(), QStringLiteral("--filter"),
                              QStringLiteral("vqf,default"), QStringLiteral("--cross-validate")});
    ASSERT_EQ(o.exitCode, 0) << o.err.toStdString();
    // Nine candidates per filter; exact readings score 0.00 everywhere, so every fold keeps the
    // first candidate (ties go to the defaults of the first filter).
    EXPECT_TRUE(o.out.contains(QStringLiteral("over 18 candidates (first: vqf)")))
        << o.out.toStdString();
    EXPECT_TRUE(o.out.contains(QStringLiteral("slow rotation (1): 9-axis chose 'vqf'")))
        << o.out.toStdString();
    EXPECT_TRUE(o.out.contains(QStringLiteral("fast translation (1): 9-axis chose 'vqf'")));
    EXPECT_TRUE(o.out.contains(QStringLiteral("cross-validated:   9-axis total 0.00")));
    // Several filters only compete in a cross-validation.
    const Outcome bad = runCli({QStringLiteral("eval-broad"), dir.path(),
                                QStringLiteral("--filter"), QStringLiteral("vqf,default")});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_TRUE(bad.err.contains(QStringLiteral("several filters need --cross-validate")));
}

TEST(FusionCommands, EvalBroadExplainsBadInput) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    Outcome o = runCli({QStringLiteral("eval-broad"), dir.filePath(QStringLiteral("missing"))});
    EXPECT_EQ(o.exitCode, 1);
    EXPECT_TRUE(o.err.contains(QStringLiteral("is not a directory"))) << o.err.toStdString();
    o = runCli({QStringLiteral("eval-broad"), dir.path()});
    EXPECT_EQ(o.exitCode, 1);
    EXPECT_TRUE(o.err.contains(QStringLiteral("holds no trial"))) << o.err.toStdString();
    // A recording without the reference columns cannot be scored.
    writeFile(dir, QStringLiteral("plain.csv"),
              "t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z\n0,0,0,0,0,0,9.81,0,21,-42\n"
              "0.01,0,0,0,0,0,9.81,0,21,-42\n");
    o = runCli({QStringLiteral("eval-broad"), dir.path()});
    EXPECT_EQ(o.exitCode, 1);
    EXPECT_TRUE(o.err.contains(QStringLiteral("has no reference orientation")))
        << o.err.toStdString();
    o = runCli({QStringLiteral("eval-broad")});
    EXPECT_EQ(o.exitCode, 2);
    EXPECT_TRUE(o.err.contains(QStringLiteral("the folder DIR is required")));
    o = runCli({QStringLiteral("eval-broad"), dir.path(), QStringLiteral("--filter"),
                QStringLiteral("nope")});
    EXPECT_EQ(o.exitCode, 2);
}

} // namespace
