// Clinical angles over the whole range (issue 16): full-range goniometric movements of both sides,
// built here from their anatomical definitions, not from the angle code: an arm abducted by theta
// in the frontal plane is a rotation of theta about the thorax's anterior axis, flexion one about
// its lateral axis, scaption one about the horizontal axis perpendicular to the scapular plane,
// rotation a turn about the humerus's own long axis once it is there; pronation a turn of the
// forearm about its long axis; the wrist and the ankle move about their two axes at once. The left
// side is the mirror image (rotations about x and y change sign). Each movement is checked exactly
// on the poses, and through the simulator's sensors (noise, gyroscope bias), the posture
// calibration and the fusion with identity and with random mountings.
#include "motion_test_support.h"
#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/recording_angles.h"
#include "test_rotations.h"

#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace rehab::motion {
namespace {

using test::about;
using Joints = std::array<Eigen::Quaterniond, kJointCount>;

using testsupport::kX;
using testsupport::kY;
using testsupport::kZ;
constexpr double kNotScored = std::numeric_limits<double>::quiet_NaN();
constexpr double kPeriodS = 8.0;
constexpr double kDurationS = 16.0; // two repetitions

/// 0 -> 1 -> 0 over one period, smooth (the shape of a repetition).
double rep(double tS) {
    return 0.5 * (1.0 - std::cos(2.0 * kPi * tS / kPeriodS));
}
/// 0 -> 1 over the first 3 s, with zero speed at both ends; 1 after.
double ramp(double tS) {
    return tS >= 3.0 ? 1.0 : 0.5 * (1.0 - std::cos(kPi * tS / 3.0));
}
/// After the ramp: a sine of amplitude 1 over one period.
double swing(double tS) {
    return tS >= 3.0 ? std::sin(2.0 * kPi * (tS - 3.0) / kPeriodS) : 0.0;
}

/// One true readout: the channel pattern with '%' for the side ("shoulder_%_elevation") and its
/// value in degrees (kNotScored where the goniometric readout does not apply to this movement).
struct TrueAngle {
    std::string pattern;
    double deg;
};

struct Movement {
    const char* name;
    /// Sets the side's joints at time t (side +1 right, -1 left) and returns its true readouts.
    std::function<std::vector<TrueAngle>(double tS, double side, Joints& joints)> apply;
    std::vector<Segment> nodes;
};

Joint sided(double side, Joint right, Joint left) {
    return side > 0 ? right : left;
}

/// The readouts the shoulder's geometry defines for a humerus whose distal direction (thorax
/// frame, right side) is d: the goniometer's projections onto the sagittal and frontal planes.
double sagittalDeg(const Eigen::Vector3d& d) {
    return radToDeg(std::atan2(d.x(), -d.y()));
}
double frontalDeg(const Eigen::Vector3d& d) {
    return radToDeg(std::atan2(d.z(), -d.y()));
}

/// A shoulder raised by `elevationDeg` in the plane `planeDeg` from the frontal plane (0
/// abduction, 90 flexion, -90 extension): a single rotation about the horizontal axis
/// perpendicular to that plane, no turn about the humerus (goniometry's zero rotation).
std::vector<TrueAngle> raiseArm(double side, double planeDeg, double elevationDeg, Joints& joints) {
    const double plane = degToRad(planeDeg);
    // The arm's direction of travel (right side: +z lateral, +x anterior); its rotation axis is
    // (-y) x u. The left side mirrors z.
    const Eigen::Vector3d u(std::sin(plane), 0.0, side * std::cos(plane));
    const Eigen::Vector3d axis = Eigen::Vector3d(0.0, -1.0, 0.0).cross(u).normalized();
    joints[index(sided(side, Joint::ShoulderR, Joint::ShoulderL))] = about(elevationDeg, axis);
    const Eigen::Vector3d d =
        std::sin(degToRad(elevationDeg)) * Eigen::Vector3d(std::sin(plane), 0.0, std::cos(plane)) +
        Eigen::Vector3d(0.0, -std::cos(degToRad(elevationDeg)), 0.0);
    const double e = elevationDeg;
    const bool planeDefined = e >= 20.0 && e <= 160.0;
    const bool horizontal = e >= 50.0 && e <= 130.0;
    // Flexion is read while the arm is in the sagittal half (plane 45-135 deg from the frontal
    // plane, or behind), abduction in the frontal half; 5 deg of margin to those borders.
    const double fromFrontal = std::abs(std::remainder(planeDeg, 180.0));
    const bool sagittalHalf = fromFrontal >= 50.0;
    const bool frontalHalf = fromFrontal <= 40.0;
    return {{"shoulder_%_elevation", e},
            {"shoulder_%_plane_of_elevation", planeDefined ? planeDeg : kNotScored},
            {"shoulder_%_flexion", sagittalHalf || e <= 10.0 ? sagittalDeg(d) : kNotScored},
            {"shoulder_%_abduction", frontalHalf || e <= 10.0 ? frontalDeg(d) : kNotScored},
            {"shoulder_%_horizontal_abduction", horizontal ? -planeDeg : kNotScored},
            {"shoulder_%_internal_rotation", e <= 130.0 ? 0.0 : kNotScored}};
}

const std::vector<Segment> kArmNodes{Segment::Pelvis,    Segment::Thorax,   Segment::UpperArmL,
                                     Segment::UpperArmR, Segment::ForearmL, Segment::ForearmR,
                                     Segment::HandL,     Segment::HandR};
const std::vector<Segment> kLegNodes{Segment::Pelvis, Segment::ThighL, Segment::ThighR,
                                     Segment::ShankL, Segment::ShankR, Segment::FootL,
                                     Segment::FootR};

std::vector<Movement> movements() {
    return {
        {"shoulder_flexion_0_175",
         [](double t, double side, Joints& j) { return raiseArm(side, 90.0, 175.0 * rep(t), j); },
         kArmNodes},
        {"shoulder_abduction_0_175",
         [](double t, double side, Joints& j) { return raiseArm(side, 0.0, 175.0 * rep(t), j); },
         kArmNodes},
        {"shoulder_scaption_0_175",
         [](double t, double side, Joints& j) { return raiseArm(side, 35.0, 175.0 * rep(t), j); },
         kArmNodes},
        // Extension beyond 60 deg is not anatomical; 120 deg shows the readout passes 90.
        {"shoulder_extension_0_120",
         [](double t, double side, Joints& j) { return raiseArm(side, -90.0, 120.0 * rep(t), j); },
         kArmNodes},
        {"shoulder_rotation_at_90_abduction",
         [](double t, double side, Joints& j) {
             // Abduct to 90 deg, then turn about the humerus: internal rotation is +y on the
             // right (the forearm, flexed forward, turns down), the mirror on the left.
             std::vector<TrueAngle> truth = raiseArm(side, 0.0, 90.0 * ramp(t), j);
             const double rotationDeg = 85.0 * swing(t);
             Eigen::Quaterniond& q = j[index(sided(side, Joint::ShoulderR, Joint::ShoulderL))];
             q = q * about(side * rotationDeg, kY);
             truth.back().deg = rotationDeg;
             return truth;
         },
         kArmNodes},
        {"forearm_pronation_85_at_90_elbow_flexion",
         [](double t, double side, Joints& j) {
             // Pronation turns the right palm from medial to posterior: +y of the forearm.
             const double flexionDeg = 90.0 * ramp(t);
             const double pronationDeg = 85.0 * swing(t);
             j[index(sided(side, Joint::ElbowR, Joint::ElbowL))] =
                 about(flexionDeg, kZ) * about(side * pronationDeg, kY);
             return std::vector<TrueAngle>{{"elbow_%_flexion", flexionDeg},
                                           {"forearm_%_pronation", pronationDeg}};
         },
         kArmNodes},
        {"wrist_flexion_and_deviation",
         [](double t, double side, Joints& j) {
             // Palms facing the thighs: flexion turns the hand medially about the forearm's x
             // axis (+x on the right), radial deviation towards the thumb (anterior), about +z.
             const double flexionDeg = 60.0 * std::sin(2.0 * kPi * t / kPeriodS);
             const double radialDeg = 25.0 * std::sin(2.0 * kPi * t / 5.0);
             j[index(sided(side, Joint::WristR, Joint::WristL))] =
                 about(side * flexionDeg, kX) * about(radialDeg, kZ);
             return std::vector<TrueAngle>{{"wrist_%_flexion", flexionDeg},
                                           {"wrist_%_radial_deviation", radialDeg}};
         },
         kArmNodes},
        {"ankle_dorsiflexion_and_inversion",
         [](double t, double side, Joints& j) {
             // Dorsiflexion lifts the toes (+z); inversion turns the sole medially (+x on the
             // right).
             const double dorsiDeg = 30.0 * std::sin(2.0 * kPi * t / kPeriodS);
             const double inversionDeg = 25.0 * std::sin(2.0 * kPi * t / 5.0);
             j[index(sided(side, Joint::AnkleR, Joint::AnkleL))] =
                 about(dorsiDeg, kZ) * about(side * inversionDeg, kX);
             return std::vector<TrueAngle>{{"ankle_%_dorsiflexion", dorsiDeg},
                                           {"ankle_%_inversion", inversionDeg}};
         },
         kLegNodes},
    };
}

struct Sample {
    Joints joints;
    std::vector<std::pair<AngleChannel, double>> truthRad; ///< both sides
};

Sample sampleAt(const Movement& m, double tS) {
    Sample s;
    s.joints = test::neutralJoints();
    for (const double side : {1.0, -1.0}) {
        for (const TrueAngle& a : m.apply(tS, side, s.joints)) {
            std::string name = a.pattern;
            name.replace(name.find('%'), 1, side > 0 ? "r" : "l");
            const std::optional<AngleChannel> c = angleChannelFromName(name);
            EXPECT_TRUE(c) << name;
            if (c && std::isfinite(a.deg)) {
                s.truthRad.emplace_back(*c, degToRad(a.deg));
            }
        }
    }
    return s;
}

/// Scores estimates against the truth: RMSE and largest error per channel, and the samples where
/// a readout that should be defined was not.
struct Score {
    std::array<double, kAngleChannelCount> sumSq{};
    std::array<double, kAngleChannelCount> maxDeg{};
    std::array<std::size_t, kAngleChannelCount> n{};
    std::size_t missing = 0;

    void add(const Sample& s, const AngleValues& estimate) {
        for (const auto& [c, truthRad] : s.truthRad) {
            const double e = estimate[index(c)];
            if (!std::isfinite(e)) {
                ++missing;
                continue;
            }
            const double errDeg = radToDeg(e - truthRad);
            sumSq[index(c)] += errDeg * errDeg;
            maxDeg[index(c)] = std::max(maxDeg[index(c)], std::abs(errDeg));
            ++n[index(c)];
        }
    }
    double rmseDeg(std::size_t c) const { return std::sqrt(sumSq[c] / static_cast<double>(n[c])); }
    void expectWithin(const std::string& what, double maxRmseDeg, double maxErrorDeg) const {
        EXPECT_EQ(missing, 0U) << what;
        for (std::size_t c = 0; c < kAngleChannelCount; ++c) {
            if (n[c] == 0) {
                continue;
            }
            std::cout << what << ' ' << angleChannelTable()[c].name << " RMSE " << rmseDeg(c)
                      << " deg, max " << maxDeg[c] << " deg\n";
            EXPECT_LT(rmseDeg(c), maxRmseDeg) << what << ' ' << angleChannelTable()[c].name;
            EXPECT_LT(maxDeg[c], maxErrorDeg) << what << ' ' << angleChannelTable()[c].name;
        }
    }
};

class FullRange : public ::testing::TestWithParam<std::size_t> {
protected:
    const Movement movement = movements()[GetParam()];
};

TEST_P(FullRange, ExactPosesGiveTheGoniometricReadingsContinuously) {
    Score score;
    AngleValues previous{};
    bool first = true;
    // 100 Hz, the body facing 30 deg west of north.
    for (int k = 0; k <= static_cast<int>(kDurationS * 100.0); ++k) {
        const double t = 0.01 * k;
        const Sample s = sampleAt(movement, t);
        const AngleValues angles = clinicalAngles(test::poseFromJoints(s.joints, 30.0));
        score.add(s, angles);
        // Continuity: the fastest movement turns 175 deg * pi / 8 s = 0.7 deg per sample; no
        // defined readout may jump more than 2 deg between samples (a wrap or fold would).
        for (std::size_t c = 0; !first && c < kAngleChannelCount; ++c) {
            if (std::isfinite(angles[c]) && std::isfinite(previous[c])) {
                EXPECT_LT(std::abs(radToDeg(angles[c] - previous[c])), 2.0)
                    << movement.name << ' ' << angleChannelTable()[c].name << " at " << t << " s";
            }
        }
        previous = angles;
        first = false;
    }
    // Exact data: rounding only.
    EXPECT_EQ(score.missing, 0U);
    for (std::size_t c = 0; c < kAngleChannelCount; ++c) {
        EXPECT_LT(score.maxDeg[c], 1e-7) << movement.name << ' ' << angleChannelTable()[c].name;
    }
}

void throughSensors(const Movement& movement, bool randomMounting) {
    SimulatedRecordingParams p;
    p.simulator.seed = 16;
    p.simulator.headingRad = degToRad(30.0);
    p.simulator.jointMotion = [&movement](double tS) {
        return sampleAt(movement, tS).joints;
    };
    // The static N-pose before the exercise (the gyroscope bias is taken there) in both cases;
    // random mountings also need the functional movements.
    p.simulator.calibration.enabled = true;
    if (randomMounting) {
        p.simulator.qSegmentFromSensor = randomMountings(1601, degToRad(60.0));
        for (Segment s : movement.nodes) {
            if (s != Segment::HandL && s != Segment::HandR) {
                p.simulator.calibration.functionalSegments.push_back(s);
            }
        }
    } else {
        p.declareIdentityMounting = true;
    }
    p.segments = movement.nodes;
    p.exerciseDurationS = kDurationS;
    const SimulatedRecording sim = simulateRecording(p);
    const Result<RecordingAngles> angles = computeRecordingAngles(sim.raw);
    ASSERT_TRUE(angles) << angles.error().message;
    Score score;
    for (std::size_t f = 0; f < angles->timesS.size(); ++f) {
        const double t = angles->timesS[f] - sim.exerciseStartS;
        if (t < 0.0) {
            continue;
        }
        // A channel whose nodes are not in the recording is not measured (NaN).
        AngleValues estimate;
        for (std::size_t c = 0; c < kAngleChannelCount; ++c) {
            estimate[c] = f < angles->anglesRad[c].size()
                              ? angles->anglesRad[c][f]
                              : std::numeric_limits<double>::quiet_NaN();
        }
        score.add(sampleAt(movement, t), estimate);
    }
    // The figures: every readout within 1 deg RMSE, no sample off by more than 3 deg.
    score.expectWithin(std::string(movement.name) +
                           (randomMounting ? " random_mounting" : " identity_mounting"),
                       1.0, 3.0);
}

TEST_P(FullRange, ThroughSensorsWithIdentityMountingWithinOneDegree) {
    throughSensors(movement, false);
}

TEST_P(FullRange, ThroughSensorsWithRandomMountingWithinOneDegree) {
    throughSensors(movement, true);
}

INSTANTIATE_TEST_SUITE_P(Movements, FullRange, ::testing::Range<std::size_t>(0, 8),
                         [](const auto& p) { return std::string(movements()[p.param].name); });

} // namespace
} // namespace rehab::motion
