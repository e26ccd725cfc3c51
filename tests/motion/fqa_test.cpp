// FQA against exact readings on a fine grid of orientations, the singular ones included, and the
// two gyroscope integration steps against the closed form.
#include "motion_test_support.h"
#include "rehab/motion/fqa.h"
#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/units.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

namespace rehab::motion {
namespace {

using test::inclinationDifferenceRad;
using test::staticReading;

/// q_WorldFromSensor = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Quaterniond fromYawPitchRoll(double yawRad, double pitchRad, double rollRad) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(yawRad, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(pitchRad, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(rollRad, Eigen::Vector3d::UnitX()));
}

std::vector<double> gridDeg(double from, double to, double step, std::vector<double> extra) {
    std::vector<double> values = std::move(extra);
    for (double v = from; v <= to + 1e-9; v += step) {
        values.push_back(v);
    }
    return values;
}

TEST(Fqa, RecoversEveryOrientationOfAFineGridFromExactReadings) {
    // Every 5 deg in pitch and 10 deg in yaw and roll, plus the singular and near-singular values:
    // pitch +-90 (sensor x vertical), +-89.9, +-45 (where the frame swap happens), roll and
    // yaw +-180 and +-179.9.
    const std::vector<double> pitches =
        gridDeg(-90.0, 90.0, 5.0, {-89.9, 89.9, -45.0001, 44.9999, -0.01, 0.01});
    const std::vector<double> rolls = gridDeg(-180.0, 180.0, 10.0, {-179.9, 179.9, 0.01});
    const std::vector<double> yaws = gridDeg(-180.0, 180.0, 10.0, {-179.9, 179.9});
    double worstRad = 0.0;
    std::size_t count = 0;
    for (double pitch : pitches) {
        for (double roll : rolls) {
            for (double yaw : yaws) {
                const Eigen::Quaterniond qTrue =
                    fromYawPitchRoll(degToRad(yaw), degToRad(pitch), degToRad(roll));
                const ImuSample s = staticReading(qTrue);
                const auto q = fqaOrientation(s.accMPerS2, s.magMicroT);
                ASSERT_TRUE(q.has_value()) << yaw << " " << pitch << " " << roll;
                ASSERT_NEAR(q->norm(), 1.0, 1e-12);
                worstRad = std::max(worstRad, angleBetweenRad(*q, qTrue));
                ++count;
            }
        }
    }
    EXPECT_GT(count, 50000U);
    // The bound. With exact readings only rounding remains; near the half-angle
    // formulas' branch points sqrt() of a rounded 1 + cos costs up to ~1e-8 rad.
    EXPECT_LT(worstRad, degToRad(0.1));
    EXPECT_LT(worstRad, 1e-6) << "worst " << radToDeg(worstRad) << " deg";
}

TEST(Fqa, MagnetometerChangesOnlyTheHeading) {
    std::mt19937_64 rng(401);
    for (int i = 0; i < 2000; ++i) {
        const Eigen::Quaterniond qTrue = test::randomQuaternion(rng);
        const ImuSample s = staticReading(qTrue);
        // Any field with a horizontal part gives the same inclination as the true one.
        const Eigen::Vector3d wrongField =
            test::uniform(rng, 5.0, 200.0) * test::randomUnitVector(rng);
        const auto good = fqaOrientation(s.accMPerS2, s.magMicroT);
        const auto bad = fqaOrientation(s.accMPerS2, wrongField);
        ASSERT_TRUE(good.has_value());
        if (!bad) {
            continue; // the random field happened to be (nearly) vertical
        }
        // Rounding only: both inclinations come from the same accelerometer computation.
        EXPECT_LT(inclinationDifferenceRad(*good, *bad), 1e-9);
        // And the six-axis form has the same inclination.
        const auto incl = fqaInclination(s.accMPerS2);
        ASSERT_TRUE(incl.has_value());
        EXPECT_LT(inclinationDifferenceRad(*incl, qTrue), 1e-9);
    }
}

TEST(Fqa, RefusesUnusableReadings) {
    const Eigen::Vector3d up(0.0, 0.0, 9.81);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(fqaOrientation(Eigen::Vector3d::Zero(), test::kEarthFieldMicroT));
    EXPECT_FALSE(fqaOrientation(Eigen::Vector3d(0.0, 0.0, 0.5), test::kEarthFieldMicroT));
    EXPECT_FALSE(fqaOrientation(up, Eigen::Vector3d(0.0, 0.0, -45.0))); // no horizontal field
    EXPECT_FALSE(fqaOrientation(up, Eigen::Vector3d(nan, 20.0, -40.0)));
    EXPECT_FALSE(fqaOrientation(Eigen::Vector3d(inf, 0.0, 9.81), test::kEarthFieldMicroT));
    EXPECT_FALSE(fqaInclination(Eigen::Vector3d(nan, 0.0, 9.81)));
    EXPECT_TRUE(fqaInclination(up));
}

TEST(GyroIntegration, ExactAndFirstOrderStepsAgainstTheClosedForm) {
    std::mt19937_64 rng(402);
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::Quaterniond q0 = test::randomQuaternion(rng);
        const Eigen::Vector3d gyrRadPerS =
            test::uniform(rng, 0.5, 10.0) * test::randomUnitVector(rng);
        constexpr double kDtS = 0.0035; // BROAD's sampling interval
        constexpr int kSteps = 1000;
        Eigen::Quaterniond exact = q0;
        Eigen::Quaterniond firstOrder = q0;
        for (int k = 0; k < kSteps; ++k) {
            exact = integrateGyro(exact, gyrRadPerS, kDtS);
            firstOrder = integrateGyroFirstOrder(firstOrder, gyrRadPerS, kDtS);
        }
        const Eigen::Quaterniond truth =
            q0 * quaternionFromRotationVector(gyrRadPerS * (kSteps * kDtS));
        // Exact map: rounding only over 1000 steps.
        EXPECT_LT(angleBetweenRad(exact, truth), 1e-10);
        EXPECT_NEAR(firstOrder.norm(), 1.0, 1e-12); // renormalised
        // First order: the renormalised Euler step turns by atan(|w| dt / 2) * 2 instead of
        // |w| dt, a relative angle error of (|w| dt)^2 / 12 per step. Predict it and check the
        // step really is first order (and not accidentally exact).
        const double stepRad = gyrRadPerS.norm() * kDtS;
        const double predictedRad = kSteps * (stepRad - 2.0 * std::atan(0.5 * stepRad));
        EXPECT_NEAR(angleBetweenRad(firstOrder, truth), predictedRad, 1e-3 * predictedRad + 1e-10);
    }
}

} // namespace
} // namespace rehab::motion
