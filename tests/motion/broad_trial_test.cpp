// The BROAD reader (good files, and bad ones with the line of the problem), the benchmark's error
// metric on known rotations, and the regression test of the default filter on the real trials.
#include "rehab/motion/broad_evaluation.h"
#include "rehab/motion/broad_metric.h"
#include "rehab/motion/broad_trial.h"
#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/units.h"
#include "shared_data.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <string>

namespace rehab::motion {
namespace {

namespace fs = std::filesystem;

const char* const kHeader =
    "t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z,gt_qw,gt_qx,gt_qy,gt_qz,movement\n";

class BroadFile : public ::testing::Test {
protected:
    fs::path write(const std::string& name, const std::string& text) {
        const fs::path dir =
            fs::temp_directory_path() /
            ("rehab_broad_test_" +
             std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir);
        m_dirs.push_back(dir);
        const fs::path path = dir / name;
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
    void TearDown() override {
        for (const fs::path& d : m_dirs) {
            std::error_code ec;
            fs::remove_all(d, ec);
        }
    }
    std::vector<fs::path> m_dirs;
};

TEST_F(BroadFile, ReadsAPlainTrial) {
    const fs::path path =
        write("07_example.csv", std::string(kHeader) +
                                    "0.0000,0.1,0.2,0.3,0,0,9.81,0,20,-40,1,0,0,0,0\n"
                                    "0.0035,0.1,0.2,0.3,0,0,9.81,0,20,-40,nan,nan,nan,nan,0\r\n"
                                    "0.0070,0.1,0.2,0.3,0,0,9.81,0,20,-40,0,0,0,1.0000001,1\n");
    const auto trial = readBroadTrial(path);
    ASSERT_TRUE(trial) << trial.error().message;
    EXPECT_EQ(trial->name, "07_example");
    ASSERT_EQ(trial->samples.size(), 3U);
    EXPECT_TRUE(trial->hasReference);
    EXPECT_NEAR(trial->sampleRateHz, 1.0 / 0.0035, 1e-6);
    EXPECT_DOUBLE_EQ(trial->samples[1].timeS, 0.0035);
    EXPECT_DOUBLE_EQ(trial->samples[2].gyrRadPerS.y(), 0.2);
    EXPECT_DOUBLE_EQ(trial->samples[0].magMicroT.z(), -40.0);
    EXPECT_TRUE(std::isnan(trial->qRefEnuFromImu[1].w()));
    EXPECT_FALSE(trial->movement[0]);
    EXPECT_TRUE(trial->movement[2]);
    EXPECT_DOUBLE_EQ(trial->qRefEnuFromImu[0].w(), 1.0);
    EXPECT_DOUBLE_EQ(trial->qRefEnuFromImu[2].z(), 1.0); // normalised on reading
}

TEST_F(BroadFile, ReportsBadInputWithTheLine) {
    struct Case {
        std::string text;
        std::string expected;
    };
    const std::string row = "0.0000,0.1,0.2,0.3,0,0,9.81,0,20,-40,1,0,0,0,0\n";
    const std::vector<Case> cases = {
        {"", "is empty"},
        {"t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y\n" + row, "missing column(s) mag_z"},
        {"t,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z,gt_qw\n", "must all be present"},
        {kHeader + row + "0.0035,0.1,abc,0.3,0,0,9.81,0,20,-40,1,0,0,0,0\n",
         "line 3: column 'gyr_y' is 'abc', not a number"},
        {kHeader + row + "0.0035,0.1,0.2\n", "line 3: 3 fields"},
        {kHeader + row + "0.0035,0.1,0.2,0.3,0,0,9.81,0,20,-40,1,0,0,0,0,7\n", "line 3: more than"},
        {kHeader + row + row, "line 3: the time t does not increase"},
        {kHeader + row + "0.0035,0.1,0.2,0.3,0,0,9.81,0,20,-40,2,0,0,0,0\n",
         "line 3: the reference"},
        {kHeader + row + "0.0035,0.1,0.2,0.3,0,0,9.81,0,20,-40,1,0,0,0,2\n", "line 3: movement"},
        {kHeader + row + "0.0035,0.1,0.2,0.3,0,0,9.81,0,20,-40,1,0,0,0,\n",
         "line 3: column 'movement' is ''"},
        {kHeader + row, "fewer than two samples"},
    };
    for (const Case& c : cases) {
        const auto trial = readBroadTrial(write("bad.csv", c.text));
        ASSERT_FALSE(trial) << c.expected;
        EXPECT_NE(trial.error().message.find(c.expected), std::string::npos)
            << trial.error().message << " -- expected: " << c.expected;
        EXPECT_NE(trial.error().message.find("bad.csv"), std::string::npos);
    }
    const auto missing = readBroadTrial("/nonexistent/folder/trial.csv.gz");
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().message.find("no such file"), std::string::npos);
    EXPECT_FALSE(listBroadTrials("/nonexistent/folder"));
}

TEST_F(BroadFile, ReadsWithoutReferenceColumnsAndRefusesToEvaluate) {
    const fs::path path =
        write("plain.csv", "t,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z,mag_x,mag_y,mag_z\n"
                           "0,0,0,9.81,0,0,0,0,20,-40\n"
                           "0.01,0,0,9.81,0,0,0,0,20,-40\n");
    const auto trial = readBroadTrial(path);
    ASSERT_TRUE(trial) << trial.error().message;
    EXPECT_FALSE(trial->hasReference);
    EXPECT_DOUBLE_EQ(trial->samples[1].accMPerS2.z(), 9.81); // columns found by name, any order
    const std::vector<Eigen::Quaterniond> q(2, Eigen::Quaterniond::Identity());
    EXPECT_FALSE(evaluateBroadTrial(*trial, q));
}

TEST(BroadMetric, SeparatesHeadingFromInclination) {
    const Eigen::Quaterniond ref(
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()));
    // A pure heading error (about world up) of 10 deg.
    const Eigen::Quaterniond headingOnly =
        Eigen::Quaterniond(Eigen::AngleAxisd(degToRad(10.0), Eigen::Vector3d::UnitZ())) * ref;
    OrientationErrorRad e = broadOrientationError(headingOnly, ref);
    // Closed forms of single rotations: rounding only.
    EXPECT_NEAR(e.totalRad, degToRad(10.0), 1e-12);
    EXPECT_NEAR(e.headingRad, degToRad(10.0), 1e-12);
    EXPECT_NEAR(e.inclinationRad, 0.0, 1e-7); // acos near 1 loses half the digits
    // A pure inclination error (about a world horizontal axis) of 3 deg.
    const Eigen::Quaterniond tiltOnly =
        Eigen::Quaterniond(
            Eigen::AngleAxisd(degToRad(3.0), Eigen::Vector3d(1.0, 1.0, 0.0).normalized())) *
        ref;
    e = broadOrientationError(tiltOnly, ref);
    EXPECT_NEAR(e.totalRad, degToRad(3.0), 1e-9);
    EXPECT_NEAR(e.headingRad, 0.0, 1e-12);
    EXPECT_NEAR(e.inclinationRad, degToRad(3.0), 1e-9);
    // q and -q are the same orientation.
    Eigen::Quaterniond negated = tiltOnly;
    negated.coeffs() *= -1.0;
    EXPECT_NEAR(broadOrientationError(negated, ref).totalRad, degToRad(3.0), 1e-9);
}

TEST(BroadMetric, RmseOverMovementSamplesWithAReference) {
    BroadTrial trial;
    trial.name = "synthetic";
    trial.hasReference = true;
    trial.sampleRateHz = 100.0;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<Eigen::Quaterniond> estimates;
    // Four samples: 3 deg and 4 deg heading errors count; a rest sample and a lost reference don't.
    const double errorsDeg[] = {3.0, 50.0, 4.0, 70.0};
    const bool moving[] = {true, false, true, true};
    for (int i = 0; i < 4; ++i) {
        trial.samples.push_back(ImuSample{});
        Eigen::Quaterniond ref = Eigen::Quaterniond::Identity();
        if (i == 3) {
            ref.coeffs().setConstant(nan);
        }
        trial.qRefEnuFromImu.push_back(ref);
        trial.movement.push_back(moving[i]);
        estimates.emplace_back(Eigen::AngleAxisd(degToRad(errorsDeg[i]), Eigen::Vector3d::UnitZ()));
    }
    auto r = evaluateBroadTrial(trial, estimates);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->sampleCount, 2U);
    EXPECT_NEAR(r->totalDeg, std::sqrt((9.0 + 16.0) / 2.0), 1e-9);
    EXPECT_NEAR(r->headingDeg, std::sqrt((9.0 + 16.0) / 2.0), 1e-9);
    EXPECT_NEAR(r->inclinationDeg, 0.0, 1e-5);
    // A filter that gives up (NaN) scores the worst error instead of being skipped.
    estimates[0].coeffs().setConstant(nan);
    r = evaluateBroadTrial(trial, estimates);
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->totalDeg, std::sqrt((180.0 * 180.0 + 16.0) / 2.0), 1e-9);
    estimates.pop_back();
    EXPECT_FALSE(evaluateBroadTrial(trial, estimates)); // sizes differ
}

TEST(BroadCrossValidation, GroupsFollowTheTrialNames) {
    // The trial kinds the dataset's README lists, in its file names.
    const std::pair<const char*, const char*> cases[] = {
        {"01_undisturbed_slow_rotation_A", "slow rotation"},
        {"05_undisturbed_slow_rotation_with_breaks_B", "slow rotation"},
        {"08_undisturbed_fast_rotation_with_breaks_A", "fast rotation"},
        {"10_undisturbed_slow_translation_A", "slow translation"},
        {"18_undisturbed_fast_translation_with_breaks_B", "fast translation"},
        {"21_undisturbed_fast_combined", "combined"},
        {"24_disturbed_tapping_A", "tapping"},
        {"26_disturbed_phone_vibration_A", "vibration"},
        {"31_disturbed_stationary_magnet_D", "stationary magnet"},
        {"34_disturbed_attached_magnet_3cm", "attached magnet"},
        {"my_recording", "my_recording"},
    };
    for (const auto& [name, group] : cases) {
        EXPECT_EQ(broadMotionGroup(name), group) << name;
    }
}

TEST(BroadCrossValidation, EachGroupIsScoredWithTheCandidateBestOnTheOthers) {
    // Three groups of one or two trials, two candidates. Candidate 1 is better on "slow rotation"
    // and "tapping" by a little and much worse on "vibration"; the choice without each group is
    // the argmin of the remaining sums, worked out by hand below.
    auto score = [](const char* name, double nine, double six) {
        BroadTrialScore s;
        s.name = name;
        s.nineAxis.totalDeg = nine;
        s.sixAxis.inclinationDeg = six;
        return s;
    };
    const std::vector<std::vector<BroadTrialScore>> scores = {
        {score("01_slow_rotation_A", 2.0, 1.0), score("02_slow_rotation_B", 2.0, 1.0),
         score("24_tapping_A", 2.0, 1.0), score("26_phone_vibration_A", 2.0, 1.0)},
        {score("01_slow_rotation_A", 1.5, 1.2), score("02_slow_rotation_B", 1.5, 1.2),
         score("24_tapping_A", 1.5, 1.2), score("26_phone_vibration_A", 4.0, 0.5)},
    };
    const BroadCrossValidation cv = crossValidateBroad(scores);
    ASSERT_EQ(cv.folds.size(), 3U);
    EXPECT_EQ(cv.folds[0].group, "slow rotation");
    EXPECT_EQ(cv.folds[0].trials, (std::vector<std::size_t>{0, 1}));
    // Without slow rotation, nine-axis: 4.0 vs 5.5 -> 0; six-axis: 2.0 vs 1.7 -> 1.
    EXPECT_EQ(cv.folds[0].nineAxisCandidate, 0U);
    EXPECT_EQ(cv.folds[0].sixAxisCandidate, 1U);
    // Without tapping: 6.0 vs 7.0 -> 0; 3.0 vs 2.9 -> 1.
    EXPECT_EQ(cv.folds[1].nineAxisCandidate, 0U);
    EXPECT_EQ(cv.folds[1].sixAxisCandidate, 1U);
    // Without vibration: 6.0 vs 4.5 -> 1; 3.0 vs 3.6 -> 0.
    EXPECT_EQ(cv.folds[2].nineAxisCandidate, 1U);
    EXPECT_EQ(cv.folds[2].sixAxisCandidate, 0U);
    ASSERT_EQ(cv.heldOut.size(), 4U);
    EXPECT_EQ(cv.heldOut[0].nineAxis.totalDeg, 2.0);
    EXPECT_EQ(cv.heldOut[0].sixAxis.inclinationDeg, 1.2);
    EXPECT_EQ(cv.heldOut[3].nineAxis.totalDeg, 4.0);
    EXPECT_EQ(cv.heldOut[3].sixAxis.inclinationDeg, 1.0);
}

// The regression test of the default filter on the real BROAD trials: the targets (mean
// nine-axis total RMSE <= 2.5 deg, six-axis inclination <= 0.8 deg, no trial above 10 deg). All 20
// trials, nine- and six-axis, take about 10 s in RelWithDebInfo. The bounds are the targets
// themselves, not the current figures (docs/validation.md has those): the test fails when a change
// makes the filter miss what the issue asks for.
TEST(BroadRegression, DefaultFilterMeetsTheTargetsOnAllTrialsAndVqfMatchesItsReference) {
    const fs::path dir = fs::path(REHAB_SHARED_DATA_DIR) / "broad";
    REHAB_REQUIRE_SHARED_DATA(dir);
    const auto paths = listBroadTrials(dir);
    ASSERT_TRUE(paths) << paths.error().message;
    std::vector<BroadTrialScore> scores;
    std::vector<BroadTrialScore> vqfScores;
    for (const fs::path& path : *paths) {
        const auto trial = readBroadTrial(path);
        ASSERT_TRUE(trial) << trial.error().message;
        const auto score = scoreBroadTrial(*trial, FilterKind::Default);
        ASSERT_TRUE(score) << score.error().message;
        EXPECT_LT(score->nineAxis.totalDeg, 10.0) << score->name;
        scores.push_back(*score);
        const auto vqf = scoreBroadTrial(*trial, FilterKind::Vqf);
        ASSERT_TRUE(vqf) << vqf.error().message;
        vqfScores.push_back(*vqf);
    }
    EXPECT_EQ(scores.size(), 20U);
    const BroadMeans m = broadMeans(scores);
    EXPECT_LE(m.nineAxisTotalDeg, 2.5);
    EXPECT_LE(m.sixAxisInclinationDeg, 0.8);
    EXPECT_LE(m.worstNineAxisTotalDeg, 10.0);
    // VQF written from the paper against the dataset README's run of the public reference
    // implementation (2.49 / 0.77 deg): six-axis inclination within 0.02 deg (it measures 0.77),
    // nine-axis total no worse than the reference's (it measures 2.26; docs/validation.md says why
    // the two differ).
    const BroadMeans v = broadMeans(vqfScores);
    EXPECT_NEAR(v.sixAxisInclinationDeg, 0.77, 0.02);
    EXPECT_LE(v.nineAxisTotalDeg, 2.49);
}

} // namespace
} // namespace rehab::motion
