// The complementary filter against exact readings: initialisation, tracking, convergence, the
// separation of heading and inclination, robustness and the no-allocation promise.
#include "allocation_counter.h"
#include "motion_test_support.h"
#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/units.h"
#include "test_rotations.h"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

namespace rehab::motion {
namespace {

using test::inclinationDifferenceRad;
using test::randomQuaternion;
using test::randomUnitVector;
using test::staticReading;
using test::uniform;

constexpr double kDtS = 0.01; // 100 Hz, the suit's rate

using testsupport::aboutAxis;

/// The heading difference of two orientations: the angle about the vertical between the
/// horizontal projections of their sensor x axes (well defined while x is not near vertical).
double headingDifferenceRad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    const Eigen::Vector3d xa = a * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d xb = b * Eigen::Vector3d::UnitX();
    return std::remainder(std::atan2(xb.y(), xb.x()) - std::atan2(xa.y(), xa.x()), 2.0 * kPi);
}

TEST(OrientationFilter, TriadRecoversRandomOrientationsFromExactReadings) {
    std::mt19937_64 rng(101);
    for (int i = 0; i < 1000; ++i) {
        const Eigen::Quaterniond qTrue = randomQuaternion(rng);
        const ImuSample s = staticReading(qTrue);
        Eigen::Quaterniond q;
        ASSERT_TRUE(ComplementaryFilter::orientationFromAccMag(s.accMPerS2, s.magMicroT, q));
        // Exact inputs, a few normalisations and cross products: rounding only.
        EXPECT_LT(angleBetweenRad(q, qTrue), 1e-9);

        ComplementaryFilter filter;
        EXPECT_FALSE(filter.isInitialised());
        filter.update(s, kDtS);
        ASSERT_TRUE(filter.isInitialised());
        EXPECT_LT(angleBetweenRad(filter.qWorldFromSensor(), qTrue), 1e-9); // same computation
    }
}

TEST(OrientationFilter, OrientationFromAccMagRefusesDegenerateVectors) {
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    const Eigen::Vector3d up(0.0, 0.0, 9.81);
    EXPECT_FALSE(ComplementaryFilter::orientationFromAccMag(Eigen::Vector3d::Zero(),
                                                            test::kEarthFieldMicroT, q));
    EXPECT_FALSE(
        ComplementaryFilter::orientationFromAccMag(up, Eigen::Vector3d(0.0, 0.0, -40.0), q));
    EXPECT_FALSE(ComplementaryFilter::orientationFromAccMag(
        up, Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 20.0, -40.0), q));
    EXPECT_EQ(q.coeffs(), Eigen::Quaterniond::Identity().coeffs()); // untouched on failure
    ComplementaryFilter filter;
    ImuSample s;
    s.accMPerS2 = up;
    s.magMicroT = Eigen::Vector3d(0.0, 0.0, -40.0);
    filter.update(s, kDtS);
    EXPECT_FALSE(filter.isInitialised()); // waits for a usable sample
}

TEST(OrientationFilter, TracksAConstantRotationWithExactReadings) {
    std::mt19937_64 rng(102);
    for (int trial = 0; trial < 10; ++trial) {
        const Eigen::Quaterniond q0 = randomQuaternion(rng);
        const Eigen::Vector3d gyrRadPerS = uniform(rng, 0.5, 3.0) * randomUnitVector(rng);
        ComplementaryFilter filter;
        double worstRad = 0.0;
        for (int k = 0; k <= 2000; ++k) {
            const double t = k * kDtS;
            const Eigen::Quaterniond qTrue = q0 * quaternionFromRotationVector(gyrRadPerS * t);
            filter.update(staticReading(qTrue, gyrRadPerS), kDtS);
            worstRad = std::max(worstRad, angleBetweenRad(filter.qWorldFromSensor(), qTrue));
            ASSERT_FALSE(filter.diagnostics().accRejected);
        }
        // The brief's bound; exact integration leaves only rounding (~1e-12 rad), while a wrongly
        // ordered gyro update would be off by tens of degrees within a second.
        EXPECT_LT(worstRad, degToRad(0.01));
    }
}

TEST(OrientationFilter, ConvergesFromAWrongInitialState) {
    std::mt19937_64 rng(103);
    const ComplementaryFilterParams params;
    for (int trial = 0; trial < 10; ++trial) {
        const Eigen::Quaterniond qTrue = randomQuaternion(rng);
        const Eigen::Vector3d horizontal =
            Eigen::Vector3d::UnitZ().cross(randomUnitVector(rng)).normalized();
        constexpr double kTiltErrorRad = degToRad(30.0);
        const Eigen::Quaterniond qWrong = aboutAxis(degToRad(60.0), Eigen::Vector3d::UnitZ()) *
                                          aboutAxis(kTiltErrorRad, horizontal) * qTrue;
        ComplementaryFilter filter(params);
        filter.update(staticReading(qWrong), kDtS);
        ASSERT_NEAR(inclinationDifferenceRad(filter.qWorldFromSensor(), qTrue), kTiltErrorRad,
                    1e-9);

        const ImuSample still = staticReading(qTrue);
        const int stepsPerTau = static_cast<int>(std::lround(params.accTimeConstantS / kDtS));
        for (int k = 0; k < stepsPerTau; ++k) {
            filter.update(still, kDtS);
        }
        // The tilt correction turns about a fixed horizontal axis and the heading correction about
        // the vertical, so the tilt error decays exactly as exp(-t / tau): rounding only.
        EXPECT_NEAR(inclinationDifferenceRad(filter.qWorldFromSensor(), qTrue),
                    kTiltErrorRad * std::exp(-1.0), 1e-9);

        for (int k = stepsPerTau; k < 10 * stepsPerTau; ++k) {
            filter.update(still, kDtS);
        }
        EXPECT_LT(inclinationDifferenceRad(filter.qWorldFromSensor(), qTrue), degToRad(0.5));
        // Ten heading time constants in all: 60 deg * e^-10 = 0.003 deg, bounded by the brief's
        // 0.5.
        const int magSteps = static_cast<int>(std::lround(10.0 * params.magTimeConstantS / kDtS));
        for (int k = 10 * stepsPerTau; k < magSteps; ++k) {
            filter.update(still, kDtS);
        }
        EXPECT_LT(angleBetweenRad(filter.qWorldFromSensor(), qTrue), degToRad(0.5));
    }
}

TEST(OrientationFilter, HeadingCorrectionNeverChangesInclination) {
    std::mt19937_64 rng(104);
    ComplementaryFilter clean;
    ComplementaryFilter disturbed;
    Eigen::Quaterniond qTrue = randomQuaternion(rng);
    double worstRad = 0.0;
    int magRejections = 0;
    for (int k = 0; k < 3000; ++k) {
        const double t = k * kDtS;
        const Eigen::Vector3d gyrRadPerS(std::sin(t), 0.8 * std::cos(0.7 * t), 0.5);
        qTrue = integrateGyro(qTrue, gyrRadPerS, kDtS);
        ImuSample s = staticReading(qTrue, gyrRadPerS);
        if (k % 97 == 0) {
            s.accMPerS2 *= 1.5; // a bump: both filters must reject it alike
        }
        clean.update(s, kDtS);
        // A wildly wrong field: random direction, 0-500 uT, often too weak horizontally.
        s.magMicroT = uniform(rng, 0.0, 500.0) * randomUnitVector(rng);
        if (k % 5 == 4) {
            s.magMicroT = qTrue.conjugate() * Eigen::Vector3d(0.5, -0.5, uniform(rng, -60.0, 60.0));
        }
        disturbed.update(s, kDtS);
        ASSERT_TRUE(disturbed.isInitialised());
        magRejections += disturbed.diagnostics().magRejected ? 1 : 0;
        worstRad = std::max(worstRad, inclinationDifferenceRad(clean.qWorldFromSensor(),
                                                               disturbed.qWorldFromSensor()));
    }
    // Equal in exact arithmetic (the corrections commute with turns about the vertical); 3000 steps
    // of rounding stay far below 1e-9 rad.
    EXPECT_LT(worstRad, 1e-9);
    EXPECT_GT(magRejections, 500); // the weak-field branch was exercised
    // The disturbance did reach the estimate, only not its inclination.
    EXPECT_GT(
        std::abs(headingDifferenceRad(clean.qWorldFromSensor(), disturbed.qWorldFromSensor())),
        degToRad(1.0));
    // And the clean filter still agrees with the truth (exact readings: rounding only).
    EXPECT_LT(angleBetweenRad(clean.qWorldFromSensor(), qTrue), 1e-6);
}

TEST(OrientationFilter, RejectsImplausibleAccelerometerAndMagnetometer) {
    const Eigen::Quaterniond qTrue = aboutAxis(0.4, Eigen::Vector3d(1.0, 2.0, 3.0));
    ComplementaryFilter filter;
    filter.update(staticReading(qTrue), kDtS);
    ASSERT_TRUE(filter.isInitialised());

    // A hard impact (acc at 2 g) with a rotation: the gyro alone moves the estimate.
    const Eigen::Vector3d gyrRadPerS(0.3, -0.2, 0.5);
    ImuSample s = staticReading(qTrue, gyrRadPerS);
    s.accMPerS2 *= 2.0;
    s.magMicroT = qTrue.conjugate() * Eigen::Vector3d(0.0, 0.0, -45.0); // no horizontal part
    const Eigen::Quaterniond before = filter.qWorldFromSensor();
    filter.update(s, kDtS);
    EXPECT_TRUE(filter.diagnostics().accRejected);
    EXPECT_TRUE(filter.diagnostics().magRejected);
    // Nothing but the exact gyro step: rounding only.
    EXPECT_LT(angleBetweenRad(filter.qWorldFromSensor(), integrateGyro(before, gyrRadPerS, kDtS)),
              1e-12);

    filter.update(staticReading(qTrue), kDtS);
    EXPECT_FALSE(filter.diagnostics().accRejected);
    EXPECT_FALSE(filter.diagnostics().magRejected);

    filter.reset();
    EXPECT_FALSE(filter.isInitialised());
}

TEST(OrientationFilter, NonFiniteSampleOrBadTimeStepLeavesStateUnchanged) {
    std::mt19937_64 rng(105);
    const Eigen::Quaterniond qTrue = randomQuaternion(rng);
    ComplementaryFilter filter;
    for (int k = 0; k < 10; ++k) {
        filter.update(staticReading(qTrue, Eigen::Vector3d(0.1, 0.0, 0.0)), kDtS);
    }
    const Eigen::Quaterniond qBefore = filter.qWorldFromSensor();
    const ComplementaryFilterDiagnostics diagBefore = filter.diagnostics();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();

    std::vector<std::pair<ImuSample, double>> bad;
    ImuSample s = staticReading(qTrue, Eigen::Vector3d(0.1, 0.0, 0.0));
    s.accMPerS2 *= 3.0; // would set accRejected if it were processed
    for (int field = 0; field < 3; ++field) {
        ImuSample b = s;
        Eigen::Vector3d& v = field == 0 ? b.gyrRadPerS : field == 1 ? b.accMPerS2 : b.magMicroT;
        v.y() = nan;
        bad.emplace_back(b, kDtS);
        v.y() = inf;
        bad.emplace_back(b, kDtS);
    }
    for (double dtS : {0.0, -kDtS, nan, inf}) {
        bad.emplace_back(s, dtS);
    }
    for (const auto& [sample, dtS] : bad) {
        filter.update(sample, dtS);
        // Bit for bit: a skipped sample must not even renormalise.
        EXPECT_EQ(std::memcmp(filter.qWorldFromSensor().coeffs().data(), qBefore.coeffs().data(),
                              4 * sizeof(double)),
                  0);
        EXPECT_EQ(filter.diagnostics().accRejected, diagBefore.accRejected);
        EXPECT_EQ(filter.diagnostics().magRejected, diagBefore.magRejected);
        EXPECT_TRUE(filter.isInitialised());
    }

    ComplementaryFilter fresh;
    ImuSample nanSample = staticReading(qTrue);
    nanSample.accMPerS2.x() = nan;
    fresh.update(nanSample, kDtS);
    EXPECT_FALSE(fresh.isInitialised());
}

TEST(OrientationFilter, UpdateDoesNotAllocate) {
    std::mt19937_64 rng(106);
    std::vector<ImuSample> samples;
    for (int k = 0; k < 1000; ++k) {
        samples.push_back(staticReading(randomQuaternion(rng), randomUnitVector(rng)));
    }
    samples[10].accMPerS2 *= 2.0; // the rejection branch too
    ComplementaryFilter filter;
    std::int64_t allocations = 0;
    {
        test::AllocationCounter counter;
        for (const ImuSample& s : samples) {
            filter.update(s, kDtS);
        }
        allocations = counter.count();
    }
    EXPECT_TRUE(filter.isInitialised());
    EXPECT_EQ(allocations, 0);
}

} // namespace
} // namespace rehab::motion
