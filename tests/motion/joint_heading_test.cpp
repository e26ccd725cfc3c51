// The hinge heading correction (joint_heading.h, after Laidig, Schauer & Seel 2017) on an
// independent generator (independent_limb_generator.h): a thigh and a shank moving through two
// minutes of mixed exercise with an imperfect knee, the shank's orientation corrupted by a
// heading offset that drifts (as a six-axis filter's heading does, or a nine-axis one's in a
// disturbed field). The correction must bring the shank's heading back to the thigh's frame.
#include "independent_limb_generator.h"
#include "rehab/motion/joint_heading.h"
#include "rehab/motion/recording_angles.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <iostream>

namespace rehab::motion {
namespace {

using namespace testgen;

struct Knee {
    std::vector<double> timesS;
    std::vector<Eigen::Quaterniond> thigh, shankTrue, shankMeasured;
    std::vector<double> trueOffsetRad; ///< the heading error put on the shank
};

/// Two minutes: walking-like cycles, squats (hip and knee flexing together) and seated knee
/// extensions (thigh horizontal, the knee axis still horizontal), with noise on every angle and
/// a knee that rolls and twists a little with flexion.
Knee makeKnee(unsigned seed) {
    std::mt19937 rng(seed);
    const double dt = 0.01;
    const std::size_t n = 12000;
    const SmoothNoise hipNoise(rng, 0.1, 1.0, deg(4.0));
    const SmoothNoise abdNoise(rng, 0.1, 1.0, deg(3.0));
    const SmoothNoise rotNoise(rng, 0.1, 1.0, deg(5.0));
    const SmoothNoise kneeNoise(rng, 0.1, 1.0, deg(3.0));
    const SmoothNoise turn(rng, 0.005, 0.05, deg(60.0));
    const Wobble wobble(rng, deg(1.0));
    Knee knee;
    for (std::size_t k = 0; k < n; ++k) {
        const double t = static_cast<double>(k) * dt;
        double hip = 0.0;
        double kneeFlex = 0.0;
        double trunkPitch = 0.0;
        if (t < 40.0) { // walking-like
            const double ph = 2.0 * kPiValue * 0.9 * t;
            hip = deg(20.0) * std::sin(ph);
            kneeFlex = deg(30.0) * (1.0 - std::cos(ph - 0.6));
        } else if (t < 80.0) { // squats
            const double s = 0.5 - 0.5 * std::cos(2.0 * kPiValue * 0.25 * (t - 40.0));
            hip = deg(80.0) * s;
            kneeFlex = deg(95.0) * s;
            trunkPitch = deg(-20.0) * s;
        } else { // seated knee extension: hip at 90, the knee from 90 to 10 and back
            hip = deg(90.0);
            kneeFlex = deg(50.0) + deg(40.0) * std::cos(2.0 * kPiValue * 0.3 * (t - 80.0));
        }
        hip += hipNoise(t);
        kneeFlex = std::max(0.0, kneeFlex + kneeNoise(t));
        const Eigen::Quaterniond pelvis = neutralFacing(turn(t)) * rotZ(trunkPitch);
        const Eigen::Quaterniond thigh = pelvis * rotZ(hip) * rotX(abdNoise(t)) * rotY(rotNoise(t));
        const Eigen::Quaterniond shank =
            thigh * rotZ(-kneeFlex) * rotX(0.05 * kneeFlex) * rotY(-0.08 * kneeFlex);
        // A drifting heading error of the shank's frame: 25 deg at the start, 0.2 deg/s, plus a
        // slow wander.
        const double offset = deg(25.0) + deg(0.2) * t + deg(6.0) * std::sin(0.07 * t);
        knee.timesS.push_back(t);
        knee.thigh.push_back(thigh);
        knee.shankTrue.push_back(shank);
        knee.shankMeasured.push_back((rotZ(offset) * shank * wobble.at(t, 1.0)).normalized());
        knee.trueOffsetRad.push_back(offset);
    }
    return knee;
}

/// Knee flexion by this test's own definition: the relative rotation written as Z-X'-Y'' Cardan
/// angles, flexion the (negated) first one, atan2(-R01, R11) of R = R_thigh^T R_shank.
double kneeFlexionRad(const Eigen::Quaterniond& thigh, const Eigen::Quaterniond& shank) {
    const Eigen::Matrix3d r = (thigh.conjugate() * shank).toRotationMatrix();
    return -std::atan2(-r(0, 1), r(1, 1));
}

double wrapDeg(double rad) {
    return std::remainder(rad, 2.0 * kPiValue) * 180.0 / kPiValue;
}

TEST(HingeHeading, OfflineCorrectionRemovesADriftingShankHeading) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
        const Knee knee = makeKnee(seed);
        const std::vector<double> offsets =
            hingeHeadingOffsets(knee.timesS, knee.thigh, knee.shankMeasured);
        ASSERT_EQ(offsets.size(), knee.timesS.size());
        double sum = 0.0;
        double sumRelative = 0.0;
        double uncorrected = 0.0;
        double sumFlexion = 0.0;
        double sumFlexionUncorrected = 0.0;
        for (std::size_t k = 0; k < offsets.size(); ++k) {
            // The estimate undoes the error: offset + trueOffset = 0.
            const double e = wrapDeg(offsets[k] + knee.trueOffsetRad[k]);
            sum += e * e;
            const Eigen::Quaterniond corrected =
                headingRotation(offsets[k]) * knee.shankMeasured[k];
            const Eigen::Quaterniond relError =
                (knee.thigh[k].conjugate() * corrected) *
                (knee.thigh[k].conjugate() * knee.shankTrue[k]).conjugate();
            const double r = Eigen::AngleAxisd(relError).angle() * 180.0 / kPiValue;
            sumRelative += r * r;
            const double trueFlexion = kneeFlexionRad(knee.thigh[k], knee.shankTrue[k]);
            const double f = wrapDeg(kneeFlexionRad(knee.thigh[k], corrected) - trueFlexion);
            const double fu =
                wrapDeg(kneeFlexionRad(knee.thigh[k], knee.shankMeasured[k]) - trueFlexion);
            sumFlexion += f * f;
            sumFlexionUncorrected += fu * fu;
            uncorrected += wrapDeg(knee.trueOffsetRad[k]) * wrapDeg(knee.trueOffsetRad[k]);
        }
        const double count = static_cast<double>(offsets.size());
        const double rms = std::sqrt(sum / count);
        const double rmsRelative = std::sqrt(sumRelative / count);
        const double rmsFlexion = std::sqrt(sumFlexion / count);
        std::cout << "hinge heading offline seed " << seed << ": heading error " << rms
                  << " deg rms (uncorrected " << std::sqrt(uncorrected / count)
                  << "), knee rotation error " << rmsRelative << " deg rms, knee flexion error "
                  << rmsFlexion << " deg rms (uncorrected "
                  << std::sqrt(sumFlexionUncorrected / count) << ")\n";
        // The knee flexion: the hinge target, 2 deg.
        EXPECT_LT(rmsFlexion, 2.0);
        // The heading itself: the knee's roll and twist with flexion (5% and 8% of it, up to 8
        // deg in deep squats) are no hinge motion, and the heading that aligns the two z axes
        // absorbs the twist (the shank is near vertical then, so its twist is a heading change);
        // the wobble adds 1 deg rms. About 3.5 deg rms from an error of 25-55 deg.
        EXPECT_LT(rms, 4.5);
        EXPECT_LT(rmsRelative, 4.5);
    }
}

TEST(HingeHeading, CausalCorrectionFollowsTheDriftAfterItsWindow) {
    const Knee knee = makeKnee(7);
    HingeHeadingCorrector corrector;
    double sum = 0.0;
    double sumFlexion = 0.0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < knee.timesS.size(); ++k) {
        const double dt = k > 0 ? knee.timesS[k] - knee.timesS[k - 1] : 0.0;
        const double offset = corrector.update(knee.thigh[k], knee.shankMeasured[k], dt);
        if (knee.timesS[k] > 10.0) { // after settling over a few windows
            const double e = wrapDeg(offset + knee.trueOffsetRad[k]);
            sum += e * e;
            const Eigen::Quaterniond corrected = headingRotation(offset) * knee.shankMeasured[k];
            const double f = wrapDeg(kneeFlexionRad(knee.thigh[k], corrected) -
                                     kneeFlexionRad(knee.thigh[k], knee.shankTrue[k]));
            sumFlexion += f * f;
            ++count;
        }
    }
    const double rms = std::sqrt(sum / static_cast<double>(count));
    const double rmsFlexion = std::sqrt(sumFlexion / static_cast<double>(count));
    std::cout << "hinge heading causal: heading " << rms << " deg rms, knee flexion " << rmsFlexion
              << " deg rms\n";
    // The causal window lags a 0.2 deg/s drift by about windowS * rate = 0.8 deg and sees only
    // the past, on top of the offline figures.
    EXPECT_LT(rmsFlexion, 2.0);
    EXPECT_LT(rms, 6.0);
}

TEST(HingeHeading, AVerticalAxisCarriesNoInformationAndTheOffsetHolds) {
    // Lying on the side: both knee axes vertical. The terms vanish, the prior keeps zero.
    HingeHeadingCorrector corrector;
    const Eigen::Quaterniond lying = rotY(kPiValue / 2.0) * neutralFacing(0.0);
    double offset = 0.0;
    for (int k = 0; k < 1000; ++k) {
        offset = corrector.update(lying, rotZ(0.5) * lying, 0.01);
    }
    EXPECT_NEAR(offset, 0.0, 1e-6);
    const HingeHeadingTerms t = hingeHeadingTerms(lying, rotZ(0.5) * lying);
    EXPECT_NEAR(t.sinTerm, 0.0, 1e-12);
    EXPECT_NEAR(t.cosTerm, 0.0, 1e-12);
}

// Nine-axis mode (issue 17, item 2): a steel bed bends the field near the shank. The bent field
// keeps its strength and its dip, so the filter's magnetic disturbance detection (which looks at
// both) cannot see it, and the shank's nine-axis heading follows the wrong north. The thigh's field
// stays the earth's. The hinge correction must keep the knee right; without it the knee takes the
// whole heading error. Sensors and readings come from the independent generator (gyroscope and
// accelerometer by finite differences, the magnetometer as the rotated field), run with the
// default filter through the live estimator sample by sample and through the batch path
// (recording_angles.h). After its start the offline mode's correction is the live one (past only,
// OfflineParams::hingeBothSides), so the two give the same figures here.
struct DisturbedKneeErrors {
    double relativeRmsDeg = 0.0; ///< thigh-to-shank rotation error, rms over the disturbed part
    double flexionRmsDeg = 0.0;  ///< knee flexion by this test's own definition, rms
};

struct BentFieldKnee {
    Knee knee;
    RawRecording recording;
};

BentFieldKnee bentFieldKnee() {
    BentFieldKnee out;
    out.knee = makeKnee(11);
    const Knee& knee = out.knee;
    std::mt19937 rng(12);
    const Wobble thighWobble(rng, deg(1.0));
    const Wobble shankWobble(rng, deg(1.0));
    const double dt = 0.01;
    // The first 80 s: walking-like cycles, then squats to 95 deg of knee flexion. (The generator
    // then jumps to a seated pose from one sample to the next, which its orientations allow but a
    // gyroscope could not measure.)
    const std::size_t n = 8000;
    // The bend: 30 deg about the vertical from 20 s on, ramped in over 2 s.
    const auto bendRad = [](double t) {
        return deg(30.0) * std::clamp((t - 20.0) / 2.0, 0.0, 1.0);
    };
    const Eigen::Vector3d earth(0.0, 21.0, -42.0); // ENU, uT: 47 uT, dip 63 deg
    std::vector<Eigen::Quaterniond> qThigh(n), qShank(n);
    std::vector<Eigen::Vector3d> pThigh(n), pShank(n);
    const Eigen::Vector3d hip(0.0, 0.0, 0.9);
    for (std::size_t k = 0; k < n; ++k) {
        const double t = knee.timesS[k];
        qThigh[k] = (knee.thigh[k] * thighWobble.at(t, 1.0)).normalized();
        qShank[k] = (knee.shankTrue[k] * shankWobble.at(t, 1.0)).normalized();
        // Segment y points up along the limb: the sensors sit 0.2 m below the hip and the knee.
        const Eigen::Vector3d kneeCentre = hip + knee.thigh[k] * Eigen::Vector3d(0.0, -0.45, 0.0);
        pThigh[k] = hip + knee.thigh[k] * Eigen::Vector3d(0.05, -0.2, 0.0);
        pShank[k] = kneeCentre + knee.shankTrue[k] * Eigen::Vector3d(0.05, -0.2, 0.0);
    }
    const SensorTrack thigh = synthesise(qThigh, pThigh, dt, rng);
    const SensorTrack shank = synthesise(qShank, pShank, dt, rng);
    std::normal_distribution<double> noise(0.0, 0.3); // uT
    RawRecording& rec = out.recording;
    rec.sampleRateHz = 100.0;
    rec.mountingIdentity = true;
    rec.nodes = {{1, Segment::ThighR}, {2, Segment::ShankR}};
    for (std::size_t k = 0; k < n; ++k) {
        const double t = knee.timesS[k];
        const Eigen::Vector3d bent = rotZ(bendRad(t)) * earth;
        const auto add = [&](NodeId id, const SensorTrack& track, const Eigen::Vector3d& field) {
            NodeSample s;
            s.nodeId = id;
            s.sample.timeS = t;
            s.sample.gyrRadPerS = track.gyr[k];
            s.sample.accMPerS2 = track.acc[k];
            s.sample.magMicroT = track.qWorldFromSensor[k].conjugate() * field +
                                 Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
            rec.samples.push_back(s);
        };
        add(1, thigh, earth);
        add(2, shank, bent);
    }
    return out;
}

/// Accumulates the knee's errors against the generator's truth over the squats (from 40 s, 20 s
/// into the bend: the filter has followed most of it by then).
class KneeErrorAccumulator {
public:
    explicit KneeErrorAccumulator(const Knee& knee)
        : m_knee(knee) {}
    void add(double t, const Eigen::Quaterniond& estThigh, const Eigen::Quaterniond& estShank) {
        if (t < 40.0) {
            return;
        }
        const auto k = static_cast<std::size_t>(std::lround(t / 0.01));
        if (k >= m_knee.thigh.size()) {
            return;
        }
        const Eigen::Quaterniond relTrue = m_knee.thigh[k].conjugate() * m_knee.shankTrue[k];
        const Eigen::Quaterniond relEst = estThigh.conjugate() * estShank;
        const double rel = relTrue.angularDistance(relEst) * 180.0 / kPiValue;
        const double flex = wrapDeg(kneeFlexionRad(estThigh, estShank) -
                                    kneeFlexionRad(m_knee.thigh[k], m_knee.shankTrue[k]));
        m_sumRel += rel * rel;
        m_sumFlex += flex * flex;
        ++m_count;
    }
    DisturbedKneeErrors errors() const {
        EXPECT_GT(m_count, 3900u);
        const double n = static_cast<double>(std::max<std::size_t>(m_count, 1));
        return {std::sqrt(m_sumRel / n), std::sqrt(m_sumFlex / n)};
    }

private:
    const Knee& m_knee;
    double m_sumRel = 0.0;
    double m_sumFlex = 0.0;
    std::size_t m_count = 0;
};

constexpr auto kThighR = static_cast<std::size_t>(Segment::ThighR);
constexpr auto kShankR = static_cast<std::size_t>(Segment::ShankR);

/// The batch path (recording_angles.h: the offline mode, windowed on both sides).
DisturbedKneeErrors offlineKneeErrorsDeg(const BentFieldKnee& input, bool hingeCorrection) {
    RecordingAnglesParams params;
    params.hingeHeadingCorrection = hingeCorrection;
    params.keepSegmentOrientations = true;
    const Result<RecordingAngles> angles = computeRecordingAngles(input.recording, params);
    EXPECT_TRUE(angles.has_value()) << (angles ? "" : angles.error().message);
    KneeErrorAccumulator acc(input.knee);
    if (angles) {
        for (std::size_t f = 0; f < angles->timesS.size(); ++f) {
            acc.add(angles->timesS[f], angles->qWorldFromSegment[f][kThighR],
                    angles->qWorldFromSegment[f][kShankR]);
        }
    }
    return acc.errors();
}

/// The live pipeline's estimator, sample by sample (the causal correction, past only).
DisturbedKneeErrors liveKneeErrorsDeg(const BentFieldKnee& input, bool hingeCorrection) {
    struct Sink : FrameSink {
        KneeErrorAccumulator* acc = nullptr;
        void onFrame(const BodyFrame& frame) override {
            acc->add(frame.timeS, frame.pose.qWorldFromSegment[kThighR],
                     frame.pose.qWorldFromSegment[kShankR]);
        }
    };
    std::array<EstimatorNode, 2> nodes;
    nodes[0].nodeId = 1;
    nodes[0].segment = Segment::ThighR;
    nodes[1].nodeId = 2;
    nodes[1].segment = Segment::ShankR;
    EstimatorSettings settings;
    settings.hingeHeadingCorrection = hingeCorrection;
    PoseEstimator estimator;
    EXPECT_TRUE(estimator.configure(nodes, 100.0, 1.75, settings).has_value());
    KneeErrorAccumulator acc(input.knee);
    Sink sink;
    sink.acc = &acc;
    for (const NodeSample& s : input.recording.samples) {
        estimator.process(s, sink);
    }
    return acc.errors();
}

TEST(HingeHeading, NineAxisCorrectionKeepsTheKneeRightInAFieldBentNearTheShank) {
    const BentFieldKnee input = bentFieldKnee();
    for (const bool live : {false, true}) {
        const DisturbedKneeErrors with =
            live ? liveKneeErrorsDeg(input, true) : offlineKneeErrorsDeg(input, true);
        const DisturbedKneeErrors without =
            live ? liveKneeErrorsDeg(input, false) : offlineKneeErrorsDeg(input, false);
        std::printf("nine-axis knee in a field bent 30 deg at the shank (%s): relative rotation "
                    "%.2f deg, flexion %.2f deg rms (without the hinge correction: %.2f, %.2f)\n",
                    live ? "live" : "offline", with.relativeRmsDeg, with.flexionRmsDeg,
                    without.relativeRmsDeg, without.flexionRmsDeg);
        // Without the correction the knee carries the shank's heading error.
        EXPECT_GT(without.relativeRmsDeg, 15.0);
        // With it, what is left is the generator's imperfect knee (its ab/adduction and rotation
        // that follow flexion, which the hinge model does not have) and 1 deg of wobble on each
        // segment: about 3 deg of relative rotation, under 1 deg of flexion.
        EXPECT_LT(with.relativeRmsDeg, 5.0);
        EXPECT_LT(with.flexionRmsDeg, 2.0);
    }
}

} // namespace
} // namespace rehab::motion
