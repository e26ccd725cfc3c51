// Property tests of the quaternion helpers against the plain formulas (Eigen's AngleAxis).
#include "motion_test_support.h"
#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/units.h"

#include <array>
#include <cmath>
#include <gtest/gtest.h>

namespace rehab::motion {
namespace {

using test::randomQuaternion;
using test::randomUnitVector;
using test::uniform;

constexpr std::uint64_t kSeed = 20240611;
constexpr int kTrials = 1000;

TEST(QuaternionMath, ExpMatchesAngleAxisOnRandomRotationVectors) {
    std::mt19937_64 rng(kSeed);
    for (int i = 0; i < kTrials; ++i) {
        const Eigen::Vector3d axis = randomUnitVector(rng);
        const double angleRad = uniform(rng, 0.0, kPi);
        const Eigen::Quaterniond q = quaternionFromRotationVector(angleRad * axis);
        const Eigen::Quaterniond expected(Eigen::AngleAxisd(angleRad, axis));
        // Both are built from the same sin/cos to a few ulps; angles below pi keep w >= 0 in both.
        EXPECT_LT((q.coeffs() - expected.coeffs()).norm(), 1e-14) << "angle " << angleRad;
    }
}

TEST(QuaternionMath, LogInvertsExpOnRandomRotationVectors) {
    std::mt19937_64 rng(kSeed + 1);
    for (int i = 0; i < kTrials; ++i) {
        const Eigen::Vector3d rotVec = uniform(rng, 0.0, kPi) * randomUnitVector(rng);
        const Eigen::Vector3d back =
            rotationVectorFromQuaternion(quaternionFromRotationVector(rotVec));
        // atan2 keeps the angle well conditioned up to pi; 1e-13 rad is ~500 ulps of pi.
        EXPECT_LT((back - rotVec).norm(), 1e-13) << "angle " << rotVec.norm();

        // The log of an arbitrary quaternion agrees with AngleAxis and is the same for q and -q.
        const Eigen::Quaterniond q = randomQuaternion(rng);
        const Eigen::AngleAxisd aa(q);
        const Eigen::Vector3d expected = aa.angle() * aa.axis();
        // Same formula family on unit inputs: rounding only.
        EXPECT_LT((rotationVectorFromQuaternion(q) - expected).norm(), 1e-12);
        const Eigen::Quaterniond minusQ(-q.w(), -q.x(), -q.y(), -q.z());
        EXPECT_LT((rotationVectorFromQuaternion(minusQ) - expected).norm(), 1e-12);
        EXPECT_LE(rotationVectorFromQuaternion(q).norm(), kPi + 1e-15); // angle in [0, pi]
    }
}

TEST(QuaternionMath, SmallAnglesAreExactAcrossTheSeriesThreshold) {
    std::mt19937_64 rng(kSeed + 2);
    for (double angleRad : {1e-300, 1e-12, 1e-8, 1e-5, 9.999e-4, 1e-3, 1.0001e-3, 1e-2, 0.1, 1.0}) {
        const Eigen::Vector3d axis = randomUnitVector(rng);
        const Eigen::Quaterniond q = quaternionFromRotationVector(angleRad * axis);
        // The plain formula is accurate for any non-zero angle in double; compare relatively, since
        // the vector part is as small as the angle.
        const double expectedScale = std::sin(0.5 * angleRad) / angleRad;
        EXPECT_NEAR(q.w(), std::cos(0.5 * angleRad), 2.3e-16); // two ulps of 1 (normalisation)
        EXPECT_LT((q.vec() / angleRad - expectedScale * axis).norm(), 1e-15); // a few ulps of 0.5

        const Eigen::Vector3d back = rotationVectorFromQuaternion(q);
        EXPECT_LT((back - angleRad * axis).norm() / angleRad, 1e-14); // relative, a few ulps
    }
    EXPECT_EQ(quaternionFromRotationVector(Eigen::Vector3d::Zero()).coeffs(),
              Eigen::Quaterniond::Identity().coeffs());
    EXPECT_EQ(rotationVectorFromQuaternion(Eigen::Quaterniond::Identity()),
              Eigen::Vector3d::Zero());
}

TEST(QuaternionMath, IntegrateGyroAtConstantRateEqualsClosedForm) {
    std::mt19937_64 rng(kSeed + 3);
    constexpr int kSteps = 1000;
    constexpr double kDtS = 0.01;
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::Quaterniond q0 = randomQuaternion(rng);
        const Eigen::Vector3d gyrRadPerS = uniform(rng, 0.1, 5.0) * randomUnitVector(rng);
        Eigen::Quaterniond q = q0;
        for (int k = 0; k < kSteps; ++k) {
            q = integrateGyro(q, gyrRadPerS, kDtS);
        }
        // The body rate is in the sensor frame, so the closed form multiplies on the right.
        const Eigen::Quaterniond expected =
            q0 * Eigen::Quaterniond(
                     Eigen::AngleAxisd(gyrRadPerS.norm() * kSteps * kDtS, gyrRadPerS.normalized()));
        // 1000 exact steps accumulate ~1000 roundings of 1e-16: 1e-11 rad leaves a wide margin and
        // is still 1e9 times below the error of multiplying on the wrong side.
        EXPECT_LT(angleBetweenRad(q, expected), 1e-11);
    }
}

TEST(QuaternionMath, TwistRecoversRotationAboutTheAxis) {
    std::mt19937_64 rng(kSeed + 4);
    const std::array kAnglesRad{-kPi + 1e-9, -3.0, -1.0, -1e-6,      0.0,
                                1e-6,        1.0,  3.0,  kPi - 1e-9, kPi};
    for (int trial = 0; trial < 50; ++trial) {
        const Eigen::Vector3d axis = randomUnitVector(rng);
        for (double angleRad : kAnglesRad) {
            const Eigen::Quaterniond q(Eigen::AngleAxisd(angleRad, axis));
            const Eigen::Quaterniond minusQ(-q.w(), -q.x(), -q.y(), -q.z());
            // atan2 of the projection is well conditioned everywhere: rounding only.
            EXPECT_NEAR(twistAngleRad(q, axis), angleRad, 1e-12);
            EXPECT_NEAR(twistAngleRad(minusQ, axis), angleRad, 1e-12);
            // About the opposite axis the sign flips; half a turn may land on either end of the
            // range, so compare modulo a full turn.
            EXPECT_NEAR(std::remainder(twistAngleRad(q, -axis) + angleRad, 2.0 * kPi), 0.0, 1e-12);
        }
    }
    // Exactly half a turn is reported as +pi from either sign of q or of the axis: (-pi, pi].
    const Eigen::Quaterniond halfTurn(0.0, 0.0, 0.0, 1.0);
    const Eigen::Quaterniond minusHalfTurn(0.0, 0.0, 0.0, -1.0);
    EXPECT_EQ(twistAngleRad(halfTurn, Eigen::Vector3d::UnitZ()), kPi);
    EXPECT_EQ(twistAngleRad(minusHalfTurn, Eigen::Vector3d::UnitZ()), kPi);
}

TEST(QuaternionMath, SwingOrthogonalToTheAxisDoesNotLeakIntoTwist) {
    std::mt19937_64 rng(kSeed + 5);
    for (int i = 0; i < kTrials; ++i) {
        const Eigen::Vector3d axis = randomUnitVector(rng);
        const Eigen::Vector3d swingAxis = axis.cross(randomUnitVector(rng)).normalized();
        const double twistRad = uniform(rng, -kPi + 1e-3, kPi - 1e-3);
        const double swingRad = uniform(rng, -degToRad(170.0), degToRad(170.0));
        const Eigen::Quaterniond twist(Eigen::AngleAxisd(twistRad, axis));
        const Eigen::Quaterniond swing(Eigen::AngleAxisd(swingRad, swingAxis));
        // Swing-twist is exact in either order; cos(swing / 2) >= cos(85 deg) keeps it conditioned.
        EXPECT_NEAR(twistAngleRad(swing * twist, axis), twistRad, 1e-12);
        EXPECT_NEAR(twistAngleRad(twist * swing, axis), twistRad, 1e-12);
    }
}

TEST(QuaternionMath, FrameRoundTripsAndComposition) {
    std::mt19937_64 rng(kSeed + 6);
    for (int i = 0; i < kTrials; ++i) {
        const Eigen::Quaterniond qAFromB = randomQuaternion(rng);
        const Eigen::Quaterniond qBFromC = randomQuaternion(rng);
        const Eigen::Vector3d v = uniform(rng, 0.1, 10.0) * randomUnitVector(rng);
        // Rotations preserve length; a few roundings of a vector of norm <= 10: 1e-13.
        EXPECT_LT((qAFromB * (qAFromB.conjugate() * v) - v).norm(), 1e-13);
        EXPECT_LT(((qAFromB * qBFromC) * v - qAFromB * (qBFromC * v)).norm(), 1e-13);
        EXPECT_LT(((qAFromB * qBFromC).toRotationMatrix() -
                   qAFromB.toRotationMatrix() * qBFromC.toRotationMatrix())
                      .norm(),
                  1e-14);
    }
}

TEST(QuaternionMath, AngleBetweenMatchesThePlainFormula) {
    std::mt19937_64 rng(kSeed + 7);
    for (int i = 0; i < kTrials; ++i) {
        const Eigen::Quaterniond a = randomQuaternion(rng);
        const Eigen::Quaterniond b = randomQuaternion(rng);
        const double plainRad = 2.0 * std::acos(std::min(1.0, std::abs(a.dot(b))));
        // acos loses half the digits near 0 and pi (sqrt(1e-16) ~ 1e-8): 1e-7 rad.
        EXPECT_NEAR(angleBetweenRad(a, b), plainRad, 1e-7);
        EXPECT_NEAR(angleBetweenRad(a, b), angleBetweenRad(b, a), 1e-15); // symmetric to rounding
        const Eigen::Quaterniond minusB(-b.w(), -b.x(), -b.y(), -b.z());
        EXPECT_NEAR(angleBetweenRad(a, minusB), angleBetweenRad(a, b), 1e-15);
    }
    const Eigen::Quaterniond q = randomQuaternion(rng);
    EXPECT_NEAR(angleBetweenRad(
                    q, q * Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))),
                0.3, 1e-15); // rounding of one product
}

} // namespace
} // namespace rehab::motion
