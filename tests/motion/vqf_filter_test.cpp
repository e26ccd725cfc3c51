// VQF (Laidig & Seel 2023) against the plain formulas its paper's design implies: the
// Butterworth low-pass (unity gain, mean delay tauAcc, -3 dB at its cut-off), the inclination lag
// and step response it gives, the first-order heading correction, the rest bias estimate, and the
// magnetic disturbance logic (rejection, the timeout, the new-field acceptance). Readings are
// exact or white noise around a simulated node that shares no code with the filter.
#include "motion_test_support.h"
#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/units.h"
#include "rehab/motion/vqf_orientation_filter.h"
#include "test_rotations.h"

#include <cmath>
#include <complex>
#include <gtest/gtest.h>
#include <random>
#include <vector>

namespace rehab::motion {
namespace {

using test::inclinationDifferenceRad;
using test::randomQuaternion;

constexpr double kVqfTestDtS = 0.01;
const Eigen::Vector3d kGravityWorld(0.0, 0.0, kStandardGravityMPerS2);

using testsupport::headingDifferenceRad;

Eigen::Quaterniond aboutUp(double angleRad) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(angleRad, Eigen::Vector3d::UnitZ()));
}

ImuSample reading(const Eigen::Quaterniond& qTrue, const Eigen::Vector3d& gyrRadPerS,
                  const Eigen::Vector3d& fieldWorld) {
    ImuSample s;
    s.gyrRadPerS = gyrRadPerS;
    s.accMPerS2 = qTrue.conjugate() * kGravityWorld;
    s.magMicroT = qTrue.conjugate() * fieldWorld;
    return s;
}

VqfParams withoutBiasEstimation(bool useMagnetometer) {
    VqfParams p;
    p.useMagnetometer = useMagnetometer;
    p.motionBiasEstimation = false;
    p.restBiasEstimation = false;
    return p;
}

TEST(Vqf, ButterworthHasUnityGainMeanDelayTauAndItsCutOff) {
    for (double tauS : {0.05, 0.5, 3.0, 9.0}) {
        const ButterworthCoeffs c = butterworthLowPass(tauS, kVqfTestDtS);
        // The difference equation y[n] = b0 x[n] + b1 x[n-1] + b2 x[n-2] - a1 y[n-1] - a2 y[n-2]
        // driven by a unit impulse: its sum is the DC gain, its first moment the mean delay.
        double y1 = 0.0;
        double y2 = 0.0;
        double sum = 0.0;
        double moment = 0.0;
        for (int n = 0; n < static_cast<int>(200.0 * tauS / kVqfTestDtS); ++n) {
            const double x0 = n == 0 ? 1.0 : 0.0;
            const double x1 = n == 1 ? 1.0 : 0.0;
            const double x2 = n == 2 ? 1.0 : 0.0;
            const double y = c.b0 * x0 + c.b1 * x1 + c.b2 * x2 - c.a1 * y1 - c.a2 * y2;
            sum += y;
            moment += n * kVqfTestDtS * y;
            y2 = y1;
            y1 = y;
        }
        EXPECT_NEAR(sum, 1.0, 1e-9) << tauS;
        // The bilinear transform keeps the analogue filter's delay up to O((dt / tau)^2): 1 %
        // for tau = 5 dt, far less for the others.
        EXPECT_NEAR(moment / sum, tauS, 0.01 * tauS) << tauS;
        // |H| at the cut-off sqrt(2) / (2 pi tau) is 1 / sqrt(2) exactly (pre-warped).
        const double fcHz = std::sqrt(2.0) / (2.0 * kPi * tauS);
        const std::complex<double> z1 = std::polar(1.0, -2.0 * kPi * fcHz * kVqfTestDtS);
        const std::complex<double> h =
            (c.b0 + c.b1 * z1 + c.b2 * z1 * z1) / (1.0 + c.a1 * z1 + c.a2 * z1 * z1);
        EXPECT_NEAR(std::abs(h), 1.0 / std::sqrt(2.0), 1e-9) << tauS;
    }
}

// A ramp through a unity-gain low-pass lags by its mean delay: a gyroscope bias b perpendicular to
// gravity turns gravity in frame I at |b|, so the inclination lags by |b| tauAcc.
TEST(Vqf, InclinationLagsAnUncorrectedBiasByBiasTimesTauAcc) {
    std::mt19937_64 rng(1701);
    for (int trial = 0; trial < 4; ++trial) {
        const Eigen::Quaterniond qTrue = randomQuaternion(rng);
        const Eigen::Vector3d upSensor = qTrue.conjugate() * Eigen::Vector3d::UnitZ();
        const double biasRadPerS = degToRad(test::uniform(rng, 0.05, 0.5));
        const Eigen::Vector3d biasSensor =
            biasRadPerS * upSensor.cross(test::randomUnitVector(rng)).normalized();
        VqfOrientationFilter filter(withoutBiasEstimation(false));
        for (int k = 0; k < 4000; ++k) {
            filter.update(reading(qTrue, biasSensor, test::kEarthFieldMicroT), kVqfTestDtS);
        }
        const double expectedRad = biasRadPerS * filter.params().tauAccS;
        // Beyond the first order: the lag of a vector turning on a great circle is exact to
        // O((b tau)^3), and the discretisation adds O((dt / tau)^2): 1 % covers both.
        EXPECT_NEAR(inclinationDifferenceRad(filter.qWorldFromSensor(), qTrue), expectedRad,
                    0.01 * expectedRad)
            << trial;
    }
}

// A tilt the gyroscope did not see (e.g. a saturated gyroscope): the low-passed gravity in frame I
// moves from the old to the new direction along the Butterworth step response
// s(t) = 1 - exp(-t/tau) (cos(t/tau) + sin(t/tau)) (zeta = 1/sqrt(2), omega_n = sqrt(2) / tau).
TEST(Vqf, AnUnseenTiltConvergesAlongTheButterworthStepResponse) {
    std::mt19937_64 rng(1702);
    for (int trial = 0; trial < 3; ++trial) {
        const Eigen::Quaterniond q1 = randomQuaternion(rng);
        const double tiltRad = degToRad(test::uniform(rng, 5.0, 40.0));
        const Eigen::Quaterniond q2 =
            q1 * Eigen::Quaterniond(Eigen::AngleAxisd(tiltRad, test::randomUnitVector(rng)));
        VqfOrientationFilter filter(withoutBiasEstimation(false));
        const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
        for (int k = 0; k < 500; ++k) {
            filter.update(reading(q1, zero, test::kEarthFieldMicroT), kVqfTestDtS);
        }
        const double tauS = filter.params().tauAccS;
        const Eigen::Vector3d g1 = q1.conjugate() * Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d g2 = q2.conjugate() * Eigen::Vector3d::UnitZ();
        double worstDeviationRad = 0.0;
        for (int k = 1; k <= 3000; ++k) {
            filter.update(reading(q2, zero, test::kEarthFieldMicroT), kVqfTestDtS);
            const double t = k * kVqfTestDtS;
            const double step =
                1.0 - std::exp(-t / tauS) * (std::cos(t / tauS) + std::sin(t / tauS));
            const Eigen::Vector3d lp = step * g2 + (1.0 - step) * g1;
            const double expectedRad = std::atan2(lp.cross(g2).norm(), lp.dot(g2));
            const double actualRad = inclinationDifferenceRad(filter.qWorldFromSensor(), q2);
            worstDeviationRad = std::max(worstDeviationRad, std::abs(actualRad - expectedRad));
        }
        // The discrete filter's step response differs from the analogue one by O(dt / tau) of the
        // step in its first samples: 1 % of the tilt.
        EXPECT_LT(worstDeviationRad, 0.01 * tiltRad) << trial;
        EXPECT_LT(inclinationDifferenceRad(filter.qWorldFromSensor(), q2), degToRad(0.01));
    }
}

// The heading correction is a first-order filter on the heading angle: a heading error e0 (the
// field turned, unseen by the gyroscope) decays as e0 exp(-t / tauMag).
TEST(Vqf, AHeadingErrorDecaysWithTauMag) {
    std::mt19937_64 rng(1703);
    for (double turnDeg : {-120.0, -30.0, 10.0, 60.0, 170.0}) {
        const Eigen::Quaterniond qTrue = randomQuaternion(rng);
        VqfParams p = withoutBiasEstimation(true);
        p.magDisturbanceRejection = false;
        VqfOrientationFilter filter(p);
        const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
        for (int k = 0; k < 1500; ++k) { // past the start's running mean (tauMag)
            filter.update(reading(qTrue, zero, test::kEarthFieldMicroT), kVqfTestDtS);
        }
        EXPECT_LT(headingDifferenceRad(filter.qWorldFromSensor(), qTrue), 1e-9);
        // The field turns by phi about up; the filter's north turns with it, so its estimate
        // converges to aboutUp(-phi) * qTrue.
        const double phiRad = degToRad(turnDeg);
        const Eigen::Vector3d field = aboutUp(phiRad) * test::kEarthFieldMicroT;
        const Eigen::Quaterniond target = aboutUp(-phiRad) * qTrue;
        for (int k = 1; k <= 2700; ++k) {
            filter.update(reading(qTrue, zero, field), kVqfTestDtS);
            if (k % 900 == 0) {
                const double expectedRad =
                    std::abs(phiRad) * std::exp(-k * kVqfTestDtS / p.tauMagS);
                // Per sample the error shrinks by exp(-dt / tau) exactly: rounding only.
                EXPECT_NEAR(headingDifferenceRad(filter.qWorldFromSensor(), target), expectedRad,
                            1e-9)
                    << turnDeg << " deg at " << k * kVqfTestDtS << " s";
                EXPECT_LT(inclinationDifferenceRad(filter.qWorldFromSensor(), qTrue), 1e-9);
            }
        }
    }
}

// At rest the bias Kalman filter's measurement is the low-passed rate: the estimate converges to
// the true bias of a rotation-free signal, whatever the orientation.
TEST(Vqf, AtRestTheBiasConvergesToTheTrueBias) {
    std::mt19937_64 rng(1704);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int trial = 0; trial < 4; ++trial) {
        const Eigen::Quaterniond qTrue = randomQuaternion(rng);
        Eigen::Vector3d bias;
        for (int i = 0; i < 3; ++i) {
            bias[i] = degToRad(test::uniform(rng, -1.5, 1.5)); // within biasClip
        }
        const double gyrNoise = degToRad(0.2); // white, per axis, a MEMS gyroscope at 100 Hz
        const double accNoise = 0.02;
        VqfOrientationFilter filter;
        bool restSeen = false;
        for (int k = 0; k < 6000; ++k) {
            ImuSample s = reading(qTrue, bias, test::kEarthFieldMicroT);
            for (int i = 0; i < 3; ++i) {
                s.gyrRadPerS[i] += gyrNoise * normal(rng);
                s.accMPerS2[i] += accNoise * normal(rng);
            }
            filter.update(s, kVqfTestDtS);
            restSeen = restSeen || filter.diagnostics().atRest;
        }
        EXPECT_TRUE(restSeen);
        EXPECT_TRUE(filter.diagnostics().atRest);
        // The paper sets the rest measurement so that the steady-state standard deviation is
        // biasSigmaRest = 0.03 deg/s; 0.05 deg/s per axis is above that and the noise's own
        // contribution (0.2 deg/s averaged over tens of seconds), and 3 % of the largest bias.
        const Eigen::Vector3d errorRadPerS = filter.diagnostics().gyrBiasRadPerS - bias;
        EXPECT_LT(errorRadPerS.cwiseAbs().maxCoeff(), degToRad(0.05))
            << trial << ": " << radToDeg(errorRadPerS.x()) << " " << radToDeg(errorRadPerS.y())
            << " " << radToDeg(errorRadPerS.z()) << " deg/s";
        // With the bias removed, the inclination holds: 0.1 deg covers 60 s of a residual bias
        // below 0.05 deg/s through tauAcc and the accelerometer noise.
        EXPECT_LT(inclinationDifferenceRad(filter.qWorldFromSensor(), qTrue), degToRad(0.1));
    }
}

// In motion, without rests, the measurement is the rate the inclination correction undid: as the
// node turns through many orientations every sensor axis is seen horizontal, and the estimate
// converges to the true bias, slowly: the paper sets the in-motion measurement variance so that
// the steady-state standard deviation is biasSigmaMotion = 0.1 deg/s.
TEST(Vqf, InMotionTheBiasConvergesToTheTrueBias) {
    std::mt19937_64 rng(1707);
    for (int trial = 0; trial < 2; ++trial) {
        Eigen::Vector3d bias;
        for (int i = 0; i < 3; ++i) {
            bias[i] = degToRad(test::uniform(rng, -1.0, 1.0));
        }
        Eigen::Quaterniond q = randomQuaternion(rng);
        const double phase = test::uniform(rng, 0.0, 6.0);
        VqfParams p;
        p.useMagnetometer = false;
        VqfOrientationFilter filter(p);
        double errorAt100S = 0.0;
        bool restSeen = false;
        for (int k = 0; k < 30000; ++k) {
            const double t = k * kVqfTestDtS + phase;
            const Eigen::Vector3d w(1.2 * std::sin(0.8 * t), 0.9 * std::cos(1.1 * t + 0.3),
                                    0.7 * std::sin(0.5 * t + 1.0));
            q = q * quaternionFromRotationVector(w * kVqfTestDtS);
            filter.update(reading(q, w + bias, test::kEarthFieldMicroT), kVqfTestDtS);
            restSeen = restSeen || filter.diagnostics().atRest;
            if (k == 10000) {
                errorAt100S = (filter.diagnostics().gyrBiasRadPerS - bias).norm();
            }
        }
        EXPECT_FALSE(restSeen); // the motion path alone
        const Eigen::Vector3d error = filter.diagnostics().gyrBiasRadPerS - bias;
        // After 300 s every axis within biasSigmaMotion (the start's error is up to 1.7 deg/s),
        // and still falling: below half of what it was at 100 s.
        EXPECT_LT(error.cwiseAbs().maxCoeff(), p.biasSigmaMotionRadPerS)
            << trial << ": " << radToDeg(error.x()) << " " << radToDeg(error.y()) << " "
            << radToDeg(error.z()) << " deg/s (100 s: " << radToDeg(errorAt100S) << ")";
        EXPECT_LT(error.norm(), 0.5 * errorAt100S);
        EXPECT_LT(inclinationDifferenceRad(filter.qWorldFromSensor(), q), degToRad(0.2));
    }
}

/// A node turning at a constant body rate: q(t) = q0 exp(w t).
struct TurningNode {
    Eigen::Quaterniond q0;
    Eigen::Vector3d wRadPerS;
    Eigen::Quaterniond at(int k) const {
        return q0 * quaternionFromRotationVector(wRadPerS * (k * kVqfTestDtS));
    }
};

// A field that changes while the node turns fast is first rejected (the gyroscope carries the
// heading), then, staying steady for magNewTime, accepted as the new reference; the heading then
// converges to the new field's north.
TEST(Vqf, ADisturbedFieldIsRejectedAndANewSteadyFieldAcceptedAfterMagNewTime) {
    std::mt19937_64 rng(1705);
    for (int trial = 0; trial < 3; ++trial) {
        const TurningNode node{randomQuaternion(rng), degToRad(40.0) * test::randomUnitVector(rng)};
        VqfOrientationFilter filter;
        const VqfParams& p = filter.params();
        const double changeS = 20.0;
        const double phiRad = degToRad(40.0);
        // The node moved: the field is 50 % stronger and points 40 deg further east; same dip.
        const Eigen::Vector3d newField = 1.5 * (aboutUp(phiRad) * test::kEarthFieldMicroT);
        for (int k = 0; k <= 9000; ++k) {
            const double t = k * kVqfTestDtS;
            const Eigen::Quaterniond qTrue = node.at(k);
            filter.update(
                reading(qTrue, node.wRadPerS, t < changeS ? test::kEarthFieldMicroT : newField),
                kVqfTestDtS);
            const FusionDiagnostics d = filter.diagnostics();
            const Eigen::Quaterniond q = filter.qWorldFromSensor();
            if (k == 1500) {
                // The first reference: after magNewFirstTime of a steady field while turning.
                EXPECT_FALSE(d.magDisturbed) << trial;
            }
            if (t > changeS + 0.5 && t < changeS + p.magNewTimeS - 0.1) {
                ASSERT_TRUE(d.magDisturbed) << trial << " at " << t << " s";
                ASSERT_EQ(d.magWeight, 0.0);
                // Exact readings: the gyroscope alone keeps the heading (an accepted field would
                // have turned it by 40 (1 - exp(-19.9 / 9)) = 36 deg by now). What enters is the
                // few samples before the 0.05 s low-pass of the norm leaves the 10 % band: each
                // turns the heading by kMag = 0.11 % of 40 deg, a handful 0.3 deg at most.
                ASSERT_LT(headingDifferenceRad(q, qTrue), degToRad(0.3)) << t;
            }
            if (t > changeS + p.magNewTimeS + 0.5) {
                // The candidate settles within the 0.05 s low-pass's few time constants, then
                // needs magNewTime of turning faster than magNewMinGyr (40 > 20 deg/s).
                ASSERT_FALSE(d.magDisturbed) << trial << " at " << t << " s";
            }
        }
        // 90 - 40.2 s later: 40 exp(-49.8 / 9) = 0.16 deg to the new field's north.
        const Eigen::Quaterniond target = aboutUp(-phiRad) * node.at(9000);
        EXPECT_LT(headingDifferenceRad(filter.qWorldFromSensor(), target), degToRad(0.3));
    }
}

// Rejection has a timeout: after magMaxRejectionTime of a disturbed field the heading is corrected
// again, at the gain divided by magRejectionFactor.
TEST(Vqf, ALongDisturbanceIsRejectedForMagMaxRejectionTimeThenUsedAtAReducedGain) {
    std::mt19937_64 rng(1706);
    const Eigen::Vector3d axis = test::randomUnitVector(rng);
    VqfOrientationFilter filter;
    const VqfParams& p = filter.params();
    const double kMag = 1.0 - std::exp(-kVqfTestDtS / p.tauMagS);
    Eigen::Quaterniond q = randomQuaternion(rng);
    const double disturbanceS = 15.0;
    // A magnet near the node (norm 1.25 times, dip changed); the node turns at 10 deg/s, below
    // magNewMinGyr, so the disturbed field is never taken as a new one.
    const Eigen::Vector3d disturbed = test::kEarthFieldMicroT + Eigen::Vector3d(8.0, 0.0, -8.0);
    for (int k = 0; k <= 9000; ++k) {
        const double t = k * kVqfTestDtS;
        const Eigen::Vector3d w = (t < disturbanceS ? degToRad(40.0) : degToRad(10.0)) * axis;
        q = q * quaternionFromRotationVector(w * kVqfTestDtS);
        filter.update(reading(q, w, t < disturbanceS ? test::kEarthFieldMicroT : disturbed),
                      kVqfTestDtS);
        const FusionDiagnostics d = filter.diagnostics();
        if (k == 1400) {
            ASSERT_FALSE(d.magDisturbed);
            EXPECT_NEAR(d.magWeight, kMag, 1e-15);
        }
        if (t > disturbanceS + 0.5 && t < disturbanceS + p.magMaxRejectionTimeS - 0.1) {
            ASSERT_TRUE(d.magDisturbed) << t;
            ASSERT_EQ(d.magWeight, 0.0) << t;
        }
        if (t > disturbanceS + p.magMaxRejectionTimeS + 0.1) {
            ASSERT_TRUE(d.magDisturbed) << t;
            ASSERT_NEAR(d.magWeight, kMag / p.magRejectionFactor, 1e-15) << t;
        }
    }
}

} // namespace
} // namespace rehab::motion
