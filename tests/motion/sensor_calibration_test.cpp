// Sensor calibration on simulated captures with known errors and MPU-9150 noise: gyroscope bias
// from rest, the accelerometer jitter filter, accelerometer offset and scale from still poses,
// magnetometer hard and soft iron, the live and batch application, bad input and allocation.
#include "allocation_counter.h"
#include "calibration_test_support.h"
#include "rehab/motion/acc_calibration.h"
#include "rehab/motion/acc_filter.h"
#include "rehab/motion/ellipsoid_fit.h"
#include "rehab/motion/gyro_bias_estimator.h"
#include "rehab/motion/mag_calibration.h"
#include "rehab/motion/node_calibrator.h"
#include "rehab/motion/sensor_calibration.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

namespace rehab::motion {
namespace {

using test::CaptureGenerator;
using test::NoiseLevels;
using test::SensorErrors;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

GyroBiasEstimatorParams biasParamsAt(double rateHz) {
    GyroBiasEstimatorParams p;
    p.rest.sampleRateHz = rateHz;
    return p;
}

// --- Gyroscope bias -----------------------------------------------------------------------------

TEST(GyroBias, RecoveredFromRestWithinTolerance) {
    for (const double rateHz : {50.0, 100.0, 200.0}) {
        SensorErrors errors;
        errors.gyrBiasRadPerS = Eigen::Vector3d(degToRad(0.4), degToRad(-0.25), degToRad(0.15));
        CaptureGenerator gen(rateHz, errors, NoiseLevels::mpu9150(rateHz), 11);
        gen.setOrientation(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())));
        gen.rest(10.0);
        gen.tumble(20.0);
        GyroBiasEstimator estimator(biasParamsAt(rateHz));
        for (const ImuSample& s : gen.samples()) {
            estimator.update(s.gyrRadPerS, s.accMPerS2);
        }
        const GyroBiasCalibration c = estimator.calibration();
        ASSERT_TRUE(c.estimated) << rateHz;
        // The tolerance, 0.05 deg/s. 10 s of white noise of 0.005 deg/s/sqrt(Hz) leaves an
        // error of about 0.0016 deg/s, so the margin also covers rest samples near the motion.
        EXPECT_LT(radToDeg((c.biasRadPerS - errors.gyrBiasRadPerS).cwiseAbs().maxCoeff()), 0.05)
            << rateHz;
        // The rest lasted 10 s; the tumble must not count as rest (one window of 1 s slack for
        // the edges).
        EXPECT_NEAR(c.restDurationS, 10.0, 1.0) << rateHz;
        // The residual is the noise itself: 0.005 * sqrt(rate) deg/s per axis, within 20 %
        // (a few thousand samples give a few percent; decay weights change it a little).
        const double noiseDegPerS = 0.005 * std::sqrt(rateHz);
        for (int axis = 0; axis < 3; ++axis) {
            EXPECT_NEAR(radToDeg(c.residualStdRadPerS(axis)), noiseDegPerS, 0.2 * noiseDegPerS)
                << rateHz;
        }
    }
}

TEST(GyroBias, NoEstimateWithoutRest) {
    CaptureGenerator gen(100.0, {}, NoiseLevels::mpu9150(100.0), 3);
    gen.tumble(30.0);
    GyroBiasEstimator estimator(biasParamsAt(100.0));
    for (const ImuSample& s : gen.samples()) {
        estimator.update(s.gyrRadPerS, s.accMPerS2);
        EXPECT_FALSE(estimator.isResting());
    }
    EXPECT_FALSE(estimator.hasEstimate());
    EXPECT_FALSE(estimator.calibration().estimated);
}

TEST(GyroBias, TracksTheBiasWhenTheNodeRestsAgain) {
    // The bias drifts (warm-up) from b1 during the first rest to b2 in the second one.
    const Eigen::Vector3d b1(degToRad(0.3), degToRad(0.1), degToRad(-0.2));
    const Eigen::Vector3d b2(degToRad(0.6), degToRad(-0.2), degToRad(0.1));
    SensorErrors e1;
    e1.gyrBiasRadPerS = b1;
    SensorErrors e2;
    e2.gyrBiasRadPerS = b2;
    CaptureGenerator first(100.0, e1, NoiseLevels::mpu9150(100.0), 5);
    first.rest(10.0);
    first.tumble(60.0);
    CaptureGenerator second(100.0, e2, NoiseLevels::mpu9150(100.0), 6);
    second.setOrientation(first.qWorldFromSensor());
    second.rest(60.0);

    GyroBiasEstimator estimator(biasParamsAt(100.0));
    for (const ImuSample& s : first.samples()) {
        estimator.update(s.gyrRadPerS, s.accMPerS2);
    }
    const Eigen::Vector3d afterFirst = estimator.biasRadPerS();
    for (const ImuSample& s : second.samples()) {
        estimator.update(s.gyrRadPerS, s.accMPerS2);
    }
    const Eigen::Vector3d afterSecond = estimator.biasRadPerS();
    EXPECT_LT(radToDeg((afterFirst - b1).norm()), 0.05);
    // With a 120 s tracking time constant the 10 s rest of 130 s ago weighs 10 * exp(-130/120)
    // = 3.4 s against 60 s of new rest, so the estimate is within 6 % of the step from b2
    // (0.47 deg/s here, i.e. about 0.03 deg/s), plus noise: 0.05 deg/s.
    EXPECT_LT(radToDeg((afterSecond - b2).norm()), 0.05);
    EXPECT_NEAR(estimator.calibration().restDurationS, 70.0, 2.0);
}

TEST(GyroBias, PriorIsUsedUntilTheNodeRests) {
    GyroBiasCalibration prior;
    prior.estimated = true;
    prior.biasRadPerS = Eigen::Vector3d(0.01, -0.02, 0.005);
    prior.residualStdRadPerS = Eigen::Vector3d::Constant(1e-3);
    prior.restDurationS = 12.0;
    GyroBiasEstimator estimator(biasParamsAt(100.0));
    estimator.setPrior(prior);
    EXPECT_TRUE(estimator.hasEstimate());
    EXPECT_NEAR((estimator.biasRadPerS() - prior.biasRadPerS).norm(), 0.0, 1e-15);
    EXPECT_NEAR(estimator.calibration().restDurationS, 12.0, 1e-12);
}

TEST(GyroBias, NonFiniteSamplesAreSkippedAndBreakTheRestWindow) {
    SensorErrors errors;
    errors.gyrBiasRadPerS = Eigen::Vector3d(0.005, 0.003, -0.004);
    CaptureGenerator gen(100.0, errors, NoiseLevels::mpu9150(100.0), 8);
    gen.rest(5.0);
    std::vector<ImuSample> samples = gen.samples();
    samples[250].gyrRadPerS.x() = kNaN;
    samples[251].accMPerS2.z() = std::numeric_limits<double>::infinity();
    GyroBiasEstimator estimator(biasParamsAt(100.0));
    for (const ImuSample& s : samples) {
        estimator.update(s.gyrRadPerS, s.accMPerS2);
    }
    const GyroBiasCalibration c = estimator.calibration();
    ASSERT_TRUE(c.estimated);
    EXPECT_TRUE(c.biasRadPerS.allFinite());
    EXPECT_LT(radToDeg((c.biasRadPerS - errors.gyrBiasRadPerS).norm()), 0.05);
    // Two windows had to refill after the gap (1 s each at most): 5 s of rest minus the gap.
    EXPECT_LT(c.restDurationS, 5.0);
    EXPECT_GT(c.restDurationS, 3.0);
}

TEST(GyroBias, UpdateDoesNotAllocate) {
    CaptureGenerator gen(100.0, {}, NoiseLevels::mpu9150(100.0), 9);
    gen.rest(3.0);
    gen.tumble(3.0);
    gen.rest(3.0);
    GyroBiasEstimator estimator(biasParamsAt(100.0));
    std::int64_t allocations = 0;
    {
        test::AllocationCounter counter;
        for (const ImuSample& s : gen.samples()) {
            estimator.update(s.gyrRadPerS, s.accMPerS2);
        }
        allocations = counter.count();
    }
    EXPECT_TRUE(estimator.hasEstimate());
    EXPECT_EQ(allocations, 0);
}

// --- Accelerometer filter -----------------------------------------------------------------------

// Amplitude and delay of the filter's response to a sinusoid, from the steady-state projection on
// sine and cosine.
struct SineResponse {
    double gain = 0.0;
    double delayS = 0.0;
};

SineResponse sineResponse(double rateHz, double freqHz, const AccFilterParams& base) {
    AccFilterParams p = base;
    p.sampleRateHz = rateHz;
    AccFilter filter(p);
    const double w = 2.0 * kPi * freqHz;
    const int n =
        static_cast<int>(std::lround(10.0 * rateHz)); // 10 s, an integer number of periods
    double s = 0.0, c = 0.0;
    int used = 0;
    for (int i = 0; i < n; ++i) {
        const double t = i / rateHz;
        const double y = filter.update(Eigen::Vector3d(std::sin(w * t), 0.0, 0.0)).x();
        if (t >= 2.0) { // past the start-up transient
            s += y * std::sin(w * t);
            c += y * std::cos(w * t);
            ++used;
        }
    }
    s *= 2.0 / used;
    c *= 2.0 / used;
    // y = A sin(w t - phi) = A cos(phi) sin(w t) - A sin(phi) cos(w t)
    return {std::hypot(s, c), std::atan2(-c, s) / w};
}

TEST(AccFilter, DoesNotLagMovementAtTheNodeRates) {
    for (const double rateHz : {50.0, 100.0, 200.0}) {
        const AccFilterParams params;
        const SineResponse r = sineResponse(rateHz, 2.0, params);
        // A 2 Hz movement (brisk clinical exercise) passes with less than 1 % loss: the 15 Hz
        // Butterworth loses 0.01 % there, the short average under 1 %.
        EXPECT_NEAR(r.gain, 1.0, 0.01) << rateHz;
        // Below 25 ms of delay (documented in acc_filter.h), and close to the nominal figure, the
        // group delay at 0 Hz (1 ms: it is not exactly constant up to 2 Hz).
        EXPECT_LT(r.delayS, 0.025) << rateHz;
        AccFilterParams p = params;
        p.sampleRateHz = rateHz;
        EXPECT_NEAR(r.delayS, AccFilter(p).nominalDelayS(), 0.001) << rateHz;
    }
}

TEST(AccFilter, CutOffIsInHzWhateverTheRate) {
    for (const double rateHz : {50.0, 100.0, 200.0}) {
        AccFilterParams p;
        p.averagingSpanS = 0.0; // the Butterworth alone
        const SineResponse r = sineResponse(rateHz, p.cutoffHz, p);
        // -3 dB at the cut-off: 1/sqrt(2), to 1 % (the sampled projection is exact to far better).
        EXPECT_NEAR(r.gain, 1.0 / std::sqrt(2.0), 0.01) << rateHz;
    }
}

TEST(AccFilter, RemovesJitter) {
    const double rateHz = 100.0;
    AccFilterParams p;
    p.sampleRateHz = rateHz;
    AccFilter filter(p);
    std::mt19937_64 rng(4);
    std::normal_distribution<double> normal(0.0, 0.04);
    double sumSqIn = 0.0, sumSqOut = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d in(normal(rng), normal(rng), 9.81 + normal(rng));
        const Eigen::Vector3d out = filter.update(in);
        if (i > 100) {
            sumSqIn += (in - Eigen::Vector3d(0, 0, 9.81)).squaredNorm();
            sumSqOut += (out - Eigen::Vector3d(0, 0, 9.81)).squaredNorm();
        }
    }
    // White noise keeps the share of its power below the cut-off, about 1.1 fc / (rate / 2) = 1/3
    // at 100 Hz, less after the average: the standard deviation at least halves (ratio < 0.6).
    EXPECT_LT(std::sqrt(sumSqOut / sumSqIn), 0.6);
}

TEST(AccFilter, StartsWithoutTransientAndPassesNaNWithoutHarm) {
    AccFilter filter;
    const Eigen::Vector3d g(0.1, -0.2, 9.8);
    for (int i = 0; i < 10; ++i) {
        EXPECT_NEAR((filter.update(g) - g).norm(), 0.0, 1e-12);
    }
    const Eigen::Vector3d bad(kNaN, 0.0, 9.8);
    EXPECT_TRUE(std::isnan(filter.update(bad).x()));
    // The state is untouched: the next good sample comes out as if nothing happened.
    EXPECT_NEAR((filter.update(g) - g).norm(), 0.0, 1e-12);
}

TEST(AccFilter, UpdateDoesNotAllocate) {
    AccFilter filter;
    std::int64_t allocations = 0;
    Eigen::Vector3d sink = Eigen::Vector3d::Zero();
    {
        test::AllocationCounter counter;
        for (int i = 0; i < 1000; ++i) {
            sink += filter.update(Eigen::Vector3d(std::sin(0.1 * i), 0.0, 9.81));
        }
        allocations = counter.count();
    }
    EXPECT_TRUE(sink.allFinite());
    EXPECT_EQ(allocations, 0);
}

// --- Accelerometer offset and scale -------------------------------------------------------------

StaticPoseParams poseParamsAt(double rateHz) {
    StaticPoseParams p;
    p.rest.sampleRateHz = rateHz;
    return p;
}

TEST(AccCalibration, SixPositionRecoversOffsetAndScale) {
    SensorErrors errors;
    errors.accOffsetMPerS2 = Eigen::Vector3d(0.12, -0.08, 0.2);
    errors.accGain = Eigen::Vector3d(1.02, 0.985, 1.01).asDiagonal();
    CaptureGenerator gen(100.0, errors, NoiseLevels::mpu9150(100.0), 21);
    gen.rest(2.0);
    // Each sensor axis up and then down.
    const std::vector<Eigen::Quaterniond> poses = {
        Eigen::Quaterniond(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX())),
        Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX())),
        Eigen::Quaterniond(Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitX())),
        Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY())),
        Eigen::Quaterniond(Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitY())),
    };
    for (const Eigen::Quaterniond& q : poses) {
        gen.poseAt(q, 1.5, 2.5);
    }
    const std::vector<StaticPose> found = detectStaticPoses(gen.samples(), poseParamsAt(100.0));
    ASSERT_EQ(found.size(), 6u);
    const auto acc = calibrateAccFromCapture(gen.samples(), poseParamsAt(100.0));
    ASSERT_TRUE(acc) << acc.error().message;
    EXPECT_TRUE(acc->fitted);
    EXPECT_EQ(acc->staticPoseCount, 6);
    // Each pose mean averages 150-250 samples of 0.04 m/s^2 noise: about 0.003 m/s^2 of error;
    // 0.02 m/s^2 is a sixth of the datasheet offset of such sensors.
    EXPECT_LT((acc->offsetMPerS2 - errors.accOffsetMPerS2).norm(), 0.02);
    // The scale undoes the gain to 0.2 % (noise gives about 0.03 %).
    const Eigen::Matrix3d undo = acc->scale * errors.accGain;
    EXPECT_LT((undo - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 0.002);
    EXPECT_LT(acc->residualMPerS2, 0.01);
}

TEST(AccCalibration, ManyOrientationsRecoverCrossAxisScale) {
    SensorErrors errors;
    errors.accOffsetMPerS2 = Eigen::Vector3d(-0.1, 0.15, 0.05);
    Eigen::Matrix3d gain;
    gain << 1.015, 0.01, -0.006, 0.01, 0.99, 0.008, -0.006, 0.008, 1.02;
    errors.accGain = gain;
    CaptureGenerator gen(100.0, errors, NoiseLevels::mpu9150(100.0), 22);
    std::mt19937_64 rng(23);
    gen.rest(2.0);
    for (int i = 0; i < 18; ++i) {
        gen.poseAt(test::randomQuaternion(rng), 1.5, 2.5);
    }
    const auto acc = calibrateAccFromCapture(gen.samples(), poseParamsAt(100.0));
    ASSERT_TRUE(acc) << acc.error().message;
    EXPECT_GE(acc->staticPoseCount, 12);
    // Random poses closer than 20 deg count as one; twelve or more distinct ones remain, enough
    // for the full model. Tolerances as for the six-position fit, doubled for the less regular
    // spread of random poses.
    EXPECT_LT((acc->offsetMPerS2 - errors.accOffsetMPerS2).norm(), 0.04);
    const Eigen::Matrix3d undo = acc->scale * errors.accGain;
    EXPECT_LT((undo - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 0.004);
}

TEST(AccCalibration, TooFewPosesAreRefused) {
    CaptureGenerator gen(100.0, {}, NoiseLevels::mpu9150(100.0), 24);
    gen.rest(3.0);
    gen.poseAt(Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX())), 1.5, 3);
    const auto acc = calibrateAccFromCapture(gen.samples(), poseParamsAt(100.0));
    ASSERT_FALSE(acc);
    EXPECT_NE(acc.error().message.find("only 2 distinct still poses"), std::string::npos)
        << acc.error().message;
}

// --- Magnetometer hard and soft iron ------------------------------------------------------------

SensorErrors magErrors() {
    SensorErrors e;
    e.magHardIronMicroT = Eigen::Vector3d(12.0, -25.0, 40.0);
    e.magSoftIron = test::typicalSoftIron();
    return e;
}

TEST(MagCalibration, RecoversHardAndSoftIronFromATumble) {
    for (const double rateHz : {50.0, 100.0, 200.0}) {
        const SensorErrors errors = magErrors();
        CaptureGenerator gen(rateHz, errors, NoiseLevels::mpu9150(rateHz), 31);
        gen.tumble(60.0);
        const std::vector<Eigen::Vector3d> raw = test::magOf(gen.samples());
        const auto mag = fitMagCalibration(raw);
        ASSERT_TRUE(mag) << mag.error().message;
        EXPECT_TRUE(mag->fitted);
        // The tolerance, 1 uT. Thousands of readings with 0.3 uT noise fix the centre to
        // well under 0.1 uT.
        EXPECT_LT((mag->hardIronMicroT - errors.magHardIronMicroT).norm(), 1.0) << rateHz;
        // The correction undoes the distortion up to a scale: softIron * distortion = c * I.
        const Eigen::Matrix3d undo = mag->softIron * errors.magSoftIron;
        const double c = undo.trace() / 3.0;
        EXPECT_LT((undo / c - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 0.01) << rateHz;
        // The fitted strength is the geometric mean of the semi-axes, |B| * cbrt(det distortion),
        // to 1 % (noise moves it by far less).
        const double expectedField =
            errors.earthFieldMicroT.norm() * std::cbrt(errors.magSoftIron.determinant());
        EXPECT_NEAR(mag->fieldStrengthMicroT, expectedField, 0.01 * expectedField) << rateHz;
        // Corrected norms: the bound is 2 %; noise alone gives 0.3 / 47 = 0.6 %.
        EXPECT_LT(mag->residualPercent, 2.0) << rateHz;
        EXPECT_LT(correctedNormSpreadPercent(raw, *mag), 2.0) << rateHz;
        EXPECT_GT(mag->rawResidualPercent, 5.0) << rateHz; // the distortion was real
        EXPECT_GT(mag->coverageFraction, 0.8) << rateHz;
        EXPECT_LT(mag->conditionNumber, 1e3) << rateHz;
        EXPECT_GE(mag->sampleCount, 100) << rateHz;
    }
}

TEST(MagCalibration, OnePlaneCaptureIsRefusedWithAdvice) {
    CaptureGenerator gen(100.0, magErrors(), NoiseLevels::mpu9150(100.0), 32);
    gen.spinAbout(Eigen::Vector3d::UnitZ(), 1.0, 60.0); // flat on a table, turned about up
    const auto mag = fitMagCalibration(test::magOf(gen.samples()));
    ASSERT_FALSE(mag);
    EXPECT_NE(mag.error().message.find("Rotate the sensor around all axes"), std::string::npos)
        << mag.error().message;
    EXPECT_NE(mag.error().message.find("previous calibration is kept"), std::string::npos);
}

TEST(MagCalibration, HalfTurnedCaptureIsRefusedForCoverage) {
    // Turning about two axes, but only through part of the sphere: +-40 deg about the sensor's
    // y axis and +-110 deg about its z axis.
    CaptureGenerator gen(100.0, magErrors(), NoiseLevels::mpu9150(100.0), 33);
    gen.turn(60.0, [](double t) {
        return Eigen::Vector3d(0.0, 0.7 * std::cos(1.0 * t), 0.7 * std::cos(0.37 * t));
    });
    const auto mag = fitMagCalibration(test::magOf(gen.samples()));
    ASSERT_FALSE(mag);
    EXPECT_NE(mag.error().message.find("Rotate the sensor around all axes"), std::string::npos)
        << mag.error().message;
}

TEST(MagCalibration, ImplausibleFieldIsRefused) {
    SensorErrors errors = magErrors();
    errors.earthFieldMicroT *= 2.5; // about 117 uT: a magnet beside the sensor
    CaptureGenerator gen(100.0, errors, NoiseLevels::mpu9150(100.0), 34);
    gen.tumble(60.0);
    const auto mag = fitMagCalibration(test::magOf(gen.samples()));
    ASSERT_FALSE(mag);
    EXPECT_NE(mag.error().message.find("not the earth's field"), std::string::npos)
        << mag.error().message;
}

TEST(MagCalibration, RefusalKeepsThePreviousCalibration) {
    SensorCalibration calibration;
    CaptureGenerator good(100.0, magErrors(), NoiseLevels::mpu9150(100.0), 35);
    good.tumble(60.0);
    ASSERT_TRUE(acceptMagCalibration(calibration, fitMagCalibration(test::magOf(good.samples()))));
    const MagCalibration before = calibration.mag;
    CaptureGenerator flat(100.0, magErrors(), NoiseLevels::mpu9150(100.0), 36);
    flat.spinAbout(Eigen::Vector3d::UnitZ(), 1.0, 30.0);
    EXPECT_FALSE(acceptMagCalibration(calibration, fitMagCalibration(test::magOf(flat.samples()))));
    EXPECT_TRUE(calibration.mag.fitted);
    EXPECT_EQ(calibration.mag.hardIronMicroT, before.hardIronMicroT);
    EXPECT_EQ(calibration.mag.softIron, before.softIron);
}

TEST(MagCalibration, CollectorReportsGrowingCoverageAndProgress) {
    CaptureGenerator gen(100.0, magErrors(), NoiseLevels::mpu9150(100.0), 37);
    gen.tumble(60.0);
    MagCalibrationCollector collector;
    EXPECT_EQ(collector.progress(), 0.0);
    std::vector<double> coverage;
    const auto& samples = gen.samples();
    for (std::size_t i = 0; i < samples.size(); ++i) {
        collector.add(samples[i].magMicroT);
        if ((i + 1) % 1000 == 0) {
            coverage.push_back(collector.coverageFraction());
        }
    }
    ASSERT_EQ(coverage.size(), 6u);
    // Cells once seen stay seen: coverage never falls by more than the re-centring of a growing
    // sphere fit can shift a few border cells (2 cells of 100).
    for (std::size_t i = 1; i < coverage.size(); ++i) {
        EXPECT_GE(coverage[i], coverage[i - 1] - 0.02);
    }
    EXPECT_LT(coverage.front(), coverage.back());
    EXPECT_GT(coverage.back(), 0.8);
    EXPECT_EQ(collector.progress(), 1.0);
    // A node lying still adds (almost) nothing: the decimation keeps the fit balanced.
    const std::size_t before = collector.sampleCount();
    CaptureGenerator still(100.0, magErrors(), NoiseLevels::mpu9150(100.0), 38);
    still.rest(30.0);
    for (const ImuSample& s : still.samples()) {
        collector.add(s.magMicroT);
    }
    EXPECT_LT(collector.sampleCount() - before, 60u); // < 2 per second of 100 readings
    const auto mag = collector.fit();
    ASSERT_TRUE(mag) << mag.error().message;
    EXPECT_LT((mag->hardIronMicroT - magErrors().magHardIronMicroT).norm(), 1.0);
}

TEST(MagCalibration, NonFiniteReadingsAreSkipped) {
    CaptureGenerator gen(100.0, magErrors(), NoiseLevels::mpu9150(100.0), 39);
    gen.tumble(60.0);
    std::vector<Eigen::Vector3d> raw = test::magOf(gen.samples());
    for (std::size_t i = 0; i < raw.size(); i += 97) {
        raw[i].y() = kNaN;
    }
    MagCalibrationCollector collector;
    for (const Eigen::Vector3d& m : raw) {
        collector.add(m);
    }
    EXPECT_EQ(collector.rejectedNonFiniteCount(), (raw.size() + 96) / 97);
    const auto mag = fitMagCalibration(raw);
    ASSERT_TRUE(mag) << mag.error().message;
    EXPECT_LT((mag->hardIronMicroT - magErrors().magHardIronMicroT).norm(), 1.0);
    // All-NaN input is refused with a message, not a crash.
    const std::vector<Eigen::Vector3d> allBad(500, Eigen::Vector3d::Constant(kNaN));
    const auto none = fitMagCalibration(allBad);
    ASSERT_FALSE(none);
    EXPECT_NE(none.error().message.find("only 0 distinct readings"), std::string::npos);
}

TEST(MagCalibration, CollectorAddDoesNotAllocate) {
    CaptureGenerator gen(100.0, magErrors(), NoiseLevels::mpu9150(100.0), 40);
    gen.tumble(20.0);
    MagCalibrationCollector collector({}, 5000);
    std::int64_t allocations = 0;
    {
        test::AllocationCounter counter;
        for (const ImuSample& s : gen.samples()) {
            collector.add(s.magMicroT);
        }
        allocations = counter.count();
    }
    EXPECT_GT(collector.sampleCount(), 100u);
    EXPECT_EQ(allocations, 0);
}

TEST(EllipsoidFit, ExactForNoiseFreePointsAndFlagsAPlane) {
    std::mt19937_64 rng(41);
    const Eigen::Vector3d centre(3.0, -1.0, 2.0);
    Eigen::Matrix3d a = test::typicalSoftIron(); // x = centre + a * unit
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 200; ++i) {
        points.push_back(centre + 5.0 * a * test::randomUnitVector(rng));
    }
    const auto fit = fitEllipsoid(points, EllipsoidModel::General);
    ASSERT_TRUE(fit);
    ASSERT_TRUE(fit->positiveDefinite);
    EXPECT_LT((fit->centre - centre).norm(), 1e-9); // exact up to rounding
    for (const Eigen::Vector3d& p : points) {
        EXPECT_NEAR((p - fit->centre).dot(fit->shape * (p - fit->centre)), 1.0, 1e-9);
    }
    std::vector<Eigen::Vector3d> plane;
    for (int i = 0; i < 200; ++i) {
        const double phi = 0.1 * i;
        plane.push_back(centre + Eigen::Vector3d(5 * std::cos(phi), 4 * std::sin(phi), 0.0));
    }
    const auto flat = fitEllipsoid(plane, EllipsoidModel::General);
    ASSERT_TRUE(flat);
    EXPECT_TRUE(!flat->positiveDefinite || flat->conditionNumber > 1e6);
    EXPECT_FALSE(fitSphere(plane));
}

// --- Applying the calibration -------------------------------------------------------------------

TEST(ApplyCalibration, AppliesWhatIsKnownAndPassesTheRest) {
    SensorCalibration c;
    ImuSample raw;
    raw.timeS = 1.5;
    raw.gyrRadPerS = Eigen::Vector3d(0.1, 0.2, 0.3);
    raw.accMPerS2 = Eigen::Vector3d(1.0, 2.0, 9.0);
    raw.magMicroT = Eigen::Vector3d(10.0, 20.0, -30.0);
    ImuSample out = applyCalibration(c, raw);
    EXPECT_EQ(out.gyrRadPerS, raw.gyrRadPerS);
    EXPECT_EQ(out.accMPerS2, raw.accMPerS2);
    EXPECT_EQ(out.magMicroT, raw.magMicroT);
    c.gyro.estimated = true;
    c.gyro.biasRadPerS = Eigen::Vector3d(0.01, 0.02, 0.03);
    c.acc.fitted = true;
    c.acc.offsetMPerS2 = Eigen::Vector3d(0.5, 0.0, 0.0);
    c.acc.scale = Eigen::Vector3d(2.0, 1.0, 1.0).asDiagonal();
    c.mag.fitted = true;
    c.mag.hardIronMicroT = Eigen::Vector3d(10.0, 0.0, 0.0);
    c.mag.softIron = 0.5 * Eigen::Matrix3d::Identity();
    out = applyCalibration(c, raw);
    EXPECT_EQ(out.timeS, 1.5);
    EXPECT_NEAR((out.gyrRadPerS - Eigen::Vector3d(0.09, 0.18, 0.27)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((out.accMPerS2 - Eigen::Vector3d(1.0, 2.0, 9.0)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((out.magMicroT - Eigen::Vector3d(0.0, 10.0, -15.0)).norm(), 0.0, 1e-15);
}

TEST(NodeCalibrator, LivePathCorrectsEverySensor) {
    SensorErrors errors = magErrors();
    errors.gyrBiasRadPerS = Eigen::Vector3d(degToRad(0.3), degToRad(-0.4), degToRad(0.2));
    errors.accOffsetMPerS2 = Eigen::Vector3d(0.1, -0.1, 0.15);
    CaptureGenerator calib(100.0, errors, NoiseLevels::mpu9150(100.0), 51);
    calib.tumble(60.0);
    SensorCalibration stored;
    stored.nodeKey = "sim-3";
    ASSERT_TRUE(acceptMagCalibration(stored, fitMagCalibration(test::magOf(calib.samples()))));
    stored.acc.fitted = true; // as if from a six-position capture
    stored.acc.offsetMPerS2 = errors.accOffsetMPerS2;

    CaptureGenerator session(100.0, errors, NoiseLevels::mpu9150(100.0), 52);
    session.rest(5.0);
    session.tumble(30.0);
    NodeCalibratorParams params;
    params.sampleRateHz = 100.0;
    NodeCalibrator calibrator(stored, params);
    std::vector<ImuSample> out;
    out.reserve(session.samples().size());
    std::int64_t allocations = 0;
    {
        test::AllocationCounter counter;
        for (const ImuSample& s : session.samples()) {
            out.push_back(calibrator.process(s));
        }
        allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0);
    const SensorCalibration learned = calibrator.calibration();
    EXPECT_EQ(learned.nodeKey, "sim-3");
    ASSERT_TRUE(learned.gyro.estimated);
    EXPECT_LT(radToDeg((learned.gyro.biasRadPerS - errors.gyrBiasRadPerS).norm()), 0.05);
    // After the rest, the gyroscope output is the true rate (the bias is gone to 0.05 deg/s, the
    // noise averages out over the 4 s at rest that follow the first window).
    Eigen::Vector3d meanRest = Eigen::Vector3d::Zero();
    for (int i = 100; i < 500; ++i) {
        meanRest += out[i].gyrRadPerS;
    }
    EXPECT_LT(radToDeg((meanRest / 400.0).norm()), 0.05);
    // The corrected field lies on the sphere (2 %), the filter only reducing the noise on it.
    std::vector<Eigen::Vector3d> mag;
    for (std::size_t i = 10; i < out.size(); ++i) {
        mag.push_back(out[i].magMicroT);
    }
    EXPECT_LT(normSpreadPercent(mag), 2.0);
    // The corrected accelerometer at rest reads g straight up the true axis, to 0.05 m/s^2.
    const Eigen::Vector3d accRest = out[300].accMPerS2;
    EXPECT_NEAR(accRest.norm(), kStandardGravityMPerS2, 0.05);
}

TEST(NodeCalibrator, NonFiniteSampleStaysNonFiniteAndHarmsNothing) {
    CaptureGenerator gen(100.0, {}, NoiseLevels::mpu9150(100.0), 53);
    gen.rest(4.0);
    std::vector<ImuSample> samples = gen.samples();
    samples[200].accMPerS2.x() = kNaN;
    samples[201].magMicroT.z() = kNaN;
    samples[202].gyrRadPerS.y() = kNaN;
    NodeCalibratorParams params;
    NodeCalibrator calibrator(SensorCalibration{}, params);
    std::vector<ImuSample> out;
    for (const ImuSample& s : samples) {
        out.push_back(calibrator.process(s));
    }
    EXPECT_TRUE(std::isnan(out[200].accMPerS2.x()));
    EXPECT_TRUE(std::isnan(out[201].magMicroT.z()));
    EXPECT_TRUE(std::isnan(out[202].gyrRadPerS.y()));
    for (std::size_t i = 203; i < out.size(); ++i) {
        EXPECT_TRUE(out[i].gyrRadPerS.allFinite() && out[i].accMPerS2.allFinite() &&
                    out[i].magMicroT.allFinite());
    }
    EXPECT_TRUE(calibrator.calibration().gyro.biasRadPerS.allFinite());
}

TEST(CalibrateSequence, BatchUsesTheRestOfTheWholeSequence) {
    SensorErrors errors;
    errors.gyrBiasRadPerS = Eigen::Vector3d(degToRad(0.5), degToRad(0.2), degToRad(-0.3));
    CaptureGenerator gen(100.0, errors, NoiseLevels::mpu9150(100.0), 54);
    gen.tumble(20.0); // moving from the start: the live path has no bias yet
    gen.rest(10.0);
    const std::vector<ImuSample> out = calibrateSequence(SensorCalibration{}, gen.samples());
    ASSERT_EQ(out.size(), gen.samples().size());
    // Already during the first movement the bias (estimated ahead from the later rest) is gone:
    // the output minus the true rate is noise, mean below 0.05 deg/s.
    Eigen::Vector3d meanError = Eigen::Vector3d::Zero();
    CaptureGenerator truth(100.0, SensorErrors{}, NoiseLevels{}, 54);
    truth.tumble(20.0);
    for (std::size_t i = 0; i < truth.samples().size(); ++i) {
        meanError += out[i].gyrRadPerS - truth.samples()[i].gyrRadPerS;
    }
    meanError /= static_cast<double>(truth.samples().size());
    EXPECT_LT(radToDeg(meanError.norm()), 0.05);
}

} // namespace
} // namespace rehab::motion
