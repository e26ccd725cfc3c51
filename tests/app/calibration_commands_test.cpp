// The calibration commands of rehabmotion-cli: `calibrate-mag` on good, refused and malformed raw
// recordings, and `calibration-report` on bad arguments. Good recordings are simulated with known
// hard and soft iron (tests/motion/calibration_test_support.h) and written with writeRawCsvFile.
#include "../motion/calibration_test_support.h"
#include "cli_runner.h"
#include "rehab/motion/raw_recording.h"

#include <QTemporaryDir>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

namespace {

using namespace rehab::motion;

using rehab::cli::testing::Outcome;
using rehab::cli::testing::runCli;

test::SensorErrors magErrors() {
    test::SensorErrors e;
    e.magHardIronMicroT = Eigen::Vector3d(12.0, -25.0, 40.0);
    e.magSoftIron = test::typicalSoftIron();
    return e;
}

// Two nodes at 50 Hz: node 1 tumbled through all directions, node 2 either tumbled too or only
// turned flat on a table.
std::string writeRecording(const QTemporaryDir& dir, bool secondNodeFlat) {
    const double rateHz = 50.0;
    test::CaptureGenerator first(rateHz, magErrors(), test::NoiseLevels::mpu9150(rateHz), 1);
    first.tumble(40.0);
    test::CaptureGenerator second(rateHz, magErrors(), test::NoiseLevels::mpu9150(rateHz), 2);
    if (secondNodeFlat) {
        second.spinAbout(Eigen::Vector3d::UnitZ(), 1.0, 40.0);
    } else {
        second.tumble(40.0);
    }
    RawRecording recording;
    recording.sampleRateHz = rateHz;
    recording.nodes = {{1, Segment::ForearmL}, {2, Segment::ForearmR}};
    for (std::size_t i = 0; i < first.samples().size(); ++i) {
        recording.samples.push_back({1, first.samples()[i]});
        recording.samples.push_back({2, second.samples()[i]});
    }
    const std::string path = dir.filePath(QStringLiteral("capture.csv")).toStdString();
    const auto written = writeRawCsvFile(path, recording);
    EXPECT_TRUE(written) << written.error().message;
    return path;
}

std::string writeText(const QTemporaryDir& dir, const std::string& text) {
    const std::string path = dir.filePath(QStringLiteral("bad.csv")).toStdString();
    std::ofstream(path) << text;
    return path;
}

const char* const kHeader = "# rehabmotion-raw 1\n"
                            "# rate_hz 100\n"
                            "# node 1 segment forearm_l\n";
const char* const kColumns = "time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z\n";

Outcome calibrateMag(const std::string& path) {
    return runCli(
        {QStringLiteral("calibrate-mag"), QStringLiteral("--input"), QString::fromStdString(path)});
}

TEST(CalibrateMagCommand, PrintsTheParametersOfEveryNode) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const Outcome o = calibrateMag(writeRecording(dir, false));
    EXPECT_EQ(o.exitCode, 0) << o.err.toStdString();
    EXPECT_TRUE(o.err.isEmpty()) << o.err.toStdString();
    EXPECT_EQ(o.out.count(QStringLiteral("hard iron (uT):")), 2) << o.out.toStdString();
    EXPECT_TRUE(o.out.contains(QStringLiteral("Node 1 (forearm_l)")));
    EXPECT_TRUE(o.out.contains(QStringLiteral("Node 2 (forearm_r)")));
    // The printed hard iron is the simulated one to the 1 uT tolerance of the core tests: the
    // first figure of each node's line is within 1 of 12.
    const qsizetype at = o.out.indexOf(QStringLiteral("hard iron (uT):"));
    const QStringList figures = o.out.mid(at + 15, 40)
                                    .section(QLatin1Char('\n'), 0, 0)
                                    .split(QLatin1Char(' '), Qt::SkipEmptyParts);
    ASSERT_EQ(figures.size(), 3);
    EXPECT_NEAR(figures[0].toDouble(), 12.0, 1.0);
    EXPECT_NEAR(figures[1].toDouble(), -25.0, 1.0);
    EXPECT_NEAR(figures[2].toDouble(), 40.0, 1.0);
    EXPECT_TRUE(o.out.contains(QStringLiteral("directions covered:")));
    EXPECT_TRUE(o.out.contains(QStringLiteral("condition number:")));
}

TEST(CalibrateMagCommand, OnePlaneNodeIsRefusedWithAdviceAndFails) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const Outcome o = calibrateMag(writeRecording(dir, true));
    EXPECT_EQ(o.exitCode, 1);
    EXPECT_EQ(o.out.count(QStringLiteral("hard iron (uT):")), 1); // node 1 still calibrated
    EXPECT_TRUE(o.out.contains(QStringLiteral("refused:")));
    EXPECT_TRUE(o.out.contains(QStringLiteral("Rotate the sensor around all axes")));
    EXPECT_TRUE(o.err.contains(QStringLiteral("1 of 2 nodes refused")));
}

TEST(CalibrateMagCommand, BadInputGivesAClearErrorAndNonZeroExit) {
    struct Case {
        const char* what;
        std::string text;
        const char* expected; // part of the error message
    };
    const std::string row = "0.00,1,0,0,0,0,0,9.81,20,0,-40\n";
    const std::vector<Case> cases = {
        {"missing column",
         std::string(kHeader) + "time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y\n" +
             "0.00,1,0,0,0,0,0,9.81,20,0\n",
         "mag_z"},
        {"text in a number",
         std::string(kHeader) + kColumns + "0.00,1,0,0,0,0,0,9.81,twenty,0,-40\n",
         "Line 5: column mag_x holds 'twenty'"},
        {"NaN", std::string(kHeader) + kColumns + "0.00,1,0,0,0,0,0,9.81,nan,0,-40\n",
         "not a finite number"},
        {"node without samples",
         std::string(kHeader) + "# node 2 segment forearm_r\n" + kColumns + row, "has no samples"},
        {"empty file", std::string(), "first line"},
    };
    for (const Case& c : cases) {
        QTemporaryDir dir;
        ASSERT_TRUE(dir.isValid());
        const Outcome o = calibrateMag(writeText(dir, c.text));
        EXPECT_EQ(o.exitCode, 1) << c.what;
        EXPECT_TRUE(o.err.startsWith(QStringLiteral("rehabmotion-cli calibrate-mag: "))) << c.what;
        EXPECT_TRUE(o.err.contains(QString::fromLatin1(c.expected)))
            << c.what << ": " << o.err.toStdString();
    }
}

TEST(CalibrateMagCommand, TooFewReadingsAreRefused) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    std::string text = std::string(kHeader) + kColumns;
    for (int i = 0; i < 20; ++i) {
        // 2 uT apart, so that the decimation (1.5 uT) keeps every one.
        text += std::to_string(0.01 * i) + ",1,0,0,0,0,0,9.81," + std::to_string(20 + 2 * i) +
                ",0,-40\n";
    }
    const Outcome o = calibrateMag(writeText(dir, text));
    EXPECT_EQ(o.exitCode, 1);
    EXPECT_TRUE(o.out.contains(QStringLiteral("only 20 distinct readings"))) << o.out.toStdString();
}

TEST(CalibrateMagCommand, UsageErrors) {
    EXPECT_EQ(runCli({QStringLiteral("calibrate-mag")}).exitCode, 2);
    const Outcome unknown = runCli({QStringLiteral("calibrate-mag"), QStringLiteral("--frob")});
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_TRUE(unknown.err.contains(QStringLiteral("unexpected argument '--frob'")));
    const Outcome missing = calibrateMag("/nonexistent/recording.csv");
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(missing.err.contains(QStringLiteral("Cannot open")));
    const Outcome help = runCli({QStringLiteral("calibrate-mag"), QStringLiteral("--help")});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(help.out.contains(QStringLiteral("Usage: rehabmotion-cli calibrate-mag")));
}

TEST(CalibrationReportCommand, UsageAndMissingFolder) {
    EXPECT_EQ(runCli({QStringLiteral("calibration-report")}).exitCode, 2);
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const Outcome empty = runCli({QStringLiteral("calibration-report"), dir.path()});
    EXPECT_EQ(empty.exitCode, 1);
    EXPECT_FALSE(empty.err.isEmpty());
    const Outcome help = runCli({QStringLiteral("calibration-report"), QStringLiteral("-h")});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(help.out.contains(QStringLiteral("Usage: rehabmotion-cli calibration-report")));
}

} // namespace
