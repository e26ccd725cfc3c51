// The default orientation filter: see legacy_orientation_filter.h for the design.
#include "rehab/motion/legacy_orientation_filter.h"

#include "rehab/motion/fqa.h"
#include "rehab/motion/quaternion_math.h"
#include "sample_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rehab::motion {
namespace {

// Below this the accelerometer gives no usable direction (free fall): a tenth of gravity.
constexpr double kMinAccNormMPerS2 = kFqaMinAccMPerS2;
// Below this horizontal field the heading is undefined (a few times the magnetometer noise).
constexpr double kMinHorizontalMagMicroT = kFqaMinHorizontalMagMicroT;
// A correction implying a bias error this many times the largest plausible bias is a real
// orientation error (start-up, a long rejection), not bias: it does not enter the bias estimate.
constexpr double kBiasOutlierFactor = 5.0;

/// The share of an error a first-order filter with time constant tauS removes in dtS.
double gain(double dtS, double tauS) {
    return tauS > 0.0 ? -std::expm1(-dtS / tauS) : 1.0;
}

// The helpers below are written out (rather than Eigen's q * v and normalized()) so that they
// inline: together they are most of an update's cost.

/// q * v for a unit quaternion: v + 2w (u x v) + 2 u x (u x v).
inline Eigen::Vector3d rotate(const Eigen::Quaterniond& q, const Eigen::Vector3d& v) {
    const Eigen::Vector3d u = q.vec();
    const Eigen::Vector3d t = 2.0 * u.cross(v);
    return v + q.w() * t + u.cross(t);
}

/// 1 / sqrt(n2), with a series in d = n2 - 1 where n2 is near 1 (a product of unit quaternions, a
/// small step of a unit vector): 1 - d/2 + 3d^2/8 - 5d^3/16 leaves out 35 d^4 / 128, below 3e-17
/// (rounding) for |d| < 1e-4, and saves a square root and a division on the longest dependency
/// chain of an update. Elsewhere the library square root.
inline double inverseSqrtNearOne(double n2) {
    const double d = n2 - 1.0;
    if (std::abs(d) < 1e-4) {
        return 1.0 - d * (0.5 - d * (0.375 - d * 0.3125));
    }
    return 1.0 / std::sqrt(n2);
}

inline void normalise(Eigen::Quaterniond& q) {
    q.coeffs() *= inverseSqrtNearOne(q.coeffs().squaredNorm());
}

/// hq * q for a heading quaternion hq, a rotation about z: its x and y are exactly zero (it starts
/// as an angle-axis about z and is only ever multiplied by turns about z, whose products keep them
/// zero), so the terms with them are left out; the result is the full product's.
inline Eigen::Quaterniond headingTimes(const Eigen::Quaterniond& hq, const Eigen::Quaterniond& q) {
    const double w = hq.w();
    const double z = hq.z();
    return {w * q.w() - z * q.z(), w * q.x() - z * q.y(), w * q.y() + z * q.x(),
            w * q.z() + z * q.w()};
}

/// The exact rotation by a rotation vector (exp map). Below 0.1 rad (at BROAD's 285.7 Hz, rates
/// up to 1600 deg/s: almost every sample of fast motion too) the Taylor series of cos(a/2) and
/// sin(a/2) / a to the (a/2)^8 term replace the library functions: the first dropped terms,
/// (a/2)^10 / 10! and (a/2)^10 / 11! / 2, are below 3e-20, far below rounding.
inline Eigen::Quaterniond expRotation(const Eigen::Vector3d& rotVecRad) {
    const double angleSq = rotVecRad.squaredNorm();
    constexpr double kSeriesBelowRad = 0.1;
    if (angleSq < kSeriesBelowRad * kSeriesBelowRad) {
        const double x2 = 0.25 * angleSq; // (a/2)^2
        const double w =
            1.0 - x2 * (1.0 / 2.0 - x2 * (1.0 / 24.0 - x2 * (1.0 / 720.0 - x2 / 40320.0)));
        const double scale =
            0.5 *
            (1.0 - x2 * (1.0 / 6.0 - x2 * (1.0 / 120.0 - x2 * (1.0 / 5040.0 - x2 / 362880.0))));
        return {w, scale * rotVecRad.x(), scale * rotVecRad.y(), scale * rotVecRad.z()};
    }
    const double angle = std::sqrt(angleSq);
    const double scale = std::sin(0.5 * angle) / angle;
    return {std::cos(0.5 * angle), scale * rotVecRad.x(), scale * rotVecRad.y(),
            scale * rotVecRad.z()};
}

/// The smallest rotation taking the unit vector v onto +z (world up).
Eigen::Quaterniond rotationOntoUp(const Eigen::Vector3d& v) {
    // (1 + cos a, sin a * axis) normalised is (cos a/2, sin a/2 * axis); axis * sin a = v x z.
    Eigen::Quaterniond q(1.0 + v.z(), v.y(), -v.x(), 0.0);
    const double norm = q.norm();
    if (norm < 1e-12) {
        return {0.0, 1.0, 0.0, 0.0}; // exactly upside down: any horizontal axis will do
    }
    q.coeffs() /= norm;
    return q;
}

/// rotationOntoUp(v / n) for a vector v of norm n > 0, without dividing by n first: the unit
/// vector's (1 + z, y, -x, 0) is this one's (n + z, y, -x, 0) divided by n, and normalising
/// removes the factor.
inline Eigen::Quaterniond rotationOntoUpOfNorm(const Eigen::Vector3d& v, double n) {
    const double w = n + v.z();
    const double normSq = w * w + v.y() * v.y() + v.x() * v.x();
    if (normSq < 1e-24 * n * n) {
        return {0.0, 1.0, 0.0, 0.0}; // exactly upside down: any horizontal axis will do
    }
    const double inv = 1.0 / std::sqrt(normSq);
    return {inv * w, inv * v.y(), -inv * v.x(), 0.0};
}

/// Scales v down to the norm maxNorm if it is longer: the square root only when it is.
inline void clampNorm(Eigen::Vector3d& v, double maxNorm) {
    const double normSq = v.squaredNorm();
    if (normSq > maxNorm * maxNorm) {
        v *= maxNorm / std::sqrt(normSq);
    }
}

/// The field's norm and the direction of its dip angle as (cos dip, sin dip): comparing and
/// averaging dips as unit vectors needs no trigonometry.
struct FieldShape {
    double normMicroT;
    Eigen::Vector2d dip;
};

FieldShape fieldShape(const Eigen::Vector3d& magWorld) {
    // sqrt, not hypot: no overflow is possible at field strengths, and hypot is several times
    // slower.
    // Both square roots from the components, so that they run side by side.
    const double horizontalSq = magWorld.x() * magWorld.x() + magWorld.y() * magWorld.y();
    const double horizontal = std::sqrt(horizontalSq);
    const double norm = std::sqrt(horizontalSq + magWorld.z() * magWorld.z());
    if (!(norm > 0.0)) {
        return {0.0, Eigen::Vector2d(1.0, 0.0)};
    }
    const double inv = 1.0 / norm;
    return {norm, Eigen::Vector2d(horizontal * inv, -magWorld.z() * inv)};
}

/// Whether a field matches a reference norm and dip direction within the tolerances; the dip
/// angles differ by at most the tolerance exactly when the cosine of their difference (the dot
/// product of the directions) is at least its cosine.
bool fieldsAgree(const FieldShape& a, double refNorm, const Eigen::Vector2d& refDip,
                 double normTolerance, double cosDipTolerance) {
    return std::abs(a.normMicroT - refNorm) <= normTolerance * refNorm &&
           a.dip.dot(refDip) >= cosDipTolerance;
}

/// Moves a reference dip direction the share w towards `dip`, staying a unit vector.
void blendDip(Eigen::Vector2d& ref, const Eigen::Vector2d& dip, double w) {
    ref += w * (dip - ref);
    ref *= inverseSqrtNearOne(ref.squaredNorm());
}

/// The heading error atan2(x, y) of a field seen at (x, y) east and north. In steady state the
/// error is a degree or two, where the series of atan(x / y) to the 7th power is exact to 1e-10
/// relative (below |x / y| = 0.1); elsewhere the library function.
double headingErrorRad(double eastMicroT, double northMicroT) {
    if (northMicroT > 0.0 && std::abs(eastMicroT) < 0.1 * northMicroT) {
        const double r = eastMicroT / northMicroT;
        const double r2 = r * r;
        return r * (1.0 - r2 * (1.0 / 3.0 - r2 * (1.0 / 5.0 - r2 / 7.0)));
    }
    return std::atan2(eastMicroT, northMicroT);
}

} // namespace

LegacyOrientationFilter::LegacyOrientationFilter(LegacyFilterParams params)
    : m_params(params) {}

void LegacyOrientationFilter::reset() {
    m_state = LegacyFilterState{};
}

Eigen::Quaterniond LegacyOrientationFilter::qWorldFromSensor() const {
    return m_state.qWorld;
}

void LegacyOrientationFilter::update(const ImuSample& sample, double dtS) {
    if (!isFiniteFor(sample, m_params.useMagnetometer) || !std::isfinite(dtS) || !(dtS > 0.0)) {
        return;
    }
    if (!m_state.initialised) {
        initialise(sample);
        return;
    }
    if (dtS != m_state.gains.dtS) {
        // Derived once per sampling interval, not per sample: the exponentials are a large part
        // of an update's cost.
        FilterGains& g = m_state.gains;
        g.dtS = dtS;
        g.rest = gain(dtS, m_params.restFilterTimeConstantS);
        g.biasRest = gain(dtS, m_params.biasRestTimeConstantS);
        g.accStage = gain(dtS, 0.5 * m_params.accTimeConstantS);
        g.magReference = gain(dtS, m_params.magReferenceTimeConstantS);
        g.heading = gain(dtS, m_params.magTimeConstantS);
        g.cosDipTolerance = std::cos(m_params.magDipToleranceRad);
        g.twoOverDtS = 2.0 / dtS;
        g.biasMotionStep = dtS / m_params.biasMotionTimeConstantS;
    }
    updateRestDetection(sample, dtS);
    const Eigen::Vector3d gyrRadPerS = sample.gyrRadPerS - m_state.biasRadPerS;
    m_state.rateRadPerS = gyrRadPerS.norm();
    // Exact integration (the same step as integrateGyro), the increment on the right because the
    // rate is measured in the sensor frame.
    m_state.qGyro = m_state.qGyro * expRotation(gyrRadPerS * dtS);
    normalise(m_state.qGyro);
    correctInclination(sample.accMPerS2, dtS);
    const Eigen::Quaterniond qLevelFromSensor = m_state.qIncl * m_state.qGyro;
    if (m_params.useMagnetometer) {
        correctHeading(sample.magMicroT, qLevelFromSensor, dtS);
    }
    m_state.diagnostics.gyrBiasRadPerS = m_state.biasRadPerS;
    // A product of unit quaternions: unit to rounding, which does not accumulate here.
    m_state.qWorld = headingTimes(m_state.qHeading, qLevelFromSensor);
}

void LegacyOrientationFilter::initialise(const ImuSample& sample) {
    const double accNorm = sample.accMPerS2.norm();
    if (!(accNorm >= kMinAccNormMPerS2)) {
        return;
    }
    LegacyFilterState s;
    s.qIncl = rotationOntoUp(sample.accMPerS2 / accNorm);
    if (m_params.useMagnetometer) {
        const Eigen::Vector3d magLevel = s.qIncl * sample.magMicroT;
        if (!(std::hypot(magLevel.x(), magLevel.y()) >= kMinHorizontalMagMicroT)) {
            return; // wait for a sample whose field gives a heading
        }
        const double headingErrorRad = std::atan2(magLevel.x(), magLevel.y());
        s.qHeading =
            Eigen::Quaterniond(Eigen::AngleAxisd(headingErrorRad, Eigen::Vector3d::UnitZ()));
        const FieldShape f = fieldShape(s.qHeading * magLevel);
        s.magRefNormMicroT = f.normMicroT;
        s.magRefDip = f.dip;
        s.magRefValid = true;
    }
    // The start's estimates begin with this sample (qGyro is the identity: frame I = sensor frame
    // now); the low-pass runs from a zero state during the start (startInclination), or, without
    // a start, from this sample.
    s.gravityStartI = sample.accMPerS2;
    if (!(m_params.accTimeConstantS > 0.0)) {
        s.accLp1I = sample.accMPerS2;
        s.accLp2I = sample.accMPerS2;
    }
    s.magMeanI = sample.magMicroT;
    s.restGyrLp = sample.gyrRadPerS;
    s.restAccLp = sample.accMPerS2;
    s.qWorld = (s.qHeading * s.qIncl).normalized();
    s.initialised = true;
    s.diagnostics.accWeight = 1.0;
    s.diagnostics.magWeight = m_params.useMagnetometer ? 1.0 : 0.0;
    m_state = s;
}

void LegacyOrientationFilter::updateRestDetection(const ImuSample& sample, double dtS) {
    LegacyFilterState& s = m_state;
    const double k = m_state.gains.rest;
    s.restGyrLp += k * (sample.gyrRadPerS - s.restGyrLp);
    s.restAccLp += k * (sample.accMPerS2 - s.restAccLp);
    // Squared norms against squared thresholds: the same test without three square roots.
    const auto sq = [](double v) {
        return v * v;
    };
    const bool steady =
        (sample.gyrRadPerS - s.restGyrLp).squaredNorm() <=
            sq(m_params.restMaxGyrDeviationRadPerS) &&
        (sample.accMPerS2 - s.restAccLp).squaredNorm() <= sq(m_params.restMaxAccDeviationMPerS2) &&
        s.restGyrLp.squaredNorm() <= sq(m_params.restMaxRateRadPerS);
    s.restS = steady ? s.restS + dtS : 0.0;
    const bool wasAtRest = s.diagnostics.atRest;
    s.diagnostics.atRest = s.restS >= m_params.restMinDurationS;
    if (s.diagnostics.atRest && m_params.estimateBias) {
        if (!wasAtRest) {
            // A rest begins: the low-passed rate is already an average over the steady stretch.
            s.biasRadPerS = s.restGyrLp;
        }
        // The mean rate over the rest so far (every sample weighs the same: a short rest gives
        // the best estimate it can), turning into a moving average once the rest outlasts the
        // time constant, so that a slowly drifting bias is followed.
        const double restSoFarS = s.restS - m_params.restMinDurationS + dtS;
        const double w = std::max(dtS / restSoFarS, m_state.gains.biasRest);
        s.biasRadPerS += w * (sample.gyrRadPerS - s.biasRadPerS);
        clampNorm(s.biasRadPerS, m_params.maxBiasRadPerS);
    }
}

void LegacyOrientationFilter::correctInclination(const Eigen::Vector3d& accMPerS2, double dtS) {
    LegacyFilterState& s = m_state;
    // The norm itself only for a finite rejection threshold: against the default, infinity, every
    // norm of finite components passes (an overflowed one, infinity, too).
    const double accNormSq = accMPerS2.squaredNorm();
    bool rejected = !(accNormSq >= kMinAccNormMPerS2 * kMinAccNormMPerS2);
    if (!rejected && m_params.accRejectionMPerS2 != std::numeric_limits<double>::infinity()) {
        rejected = !(std::abs(std::sqrt(accNormSq) - kStandardGravityMPerS2) <=
                     m_params.accRejectionMPerS2);
    }
    s.diagnostics.accRejected = rejected;
    s.diagnostics.accWeight = 0.0;
    if (rejected) {
        return; // the gyroscope alone carries the inclination through an impact
    }
    const Eigen::Vector3d accI = rotate(s.qGyro, accMPerS2);
    const bool starting = s.accStartS < m_params.accTimeConstantS;
    if (starting) {
        startInclination(accI, dtS);
    } else {
        const double k = m_state.gains.accStage;
        s.accLp1I += k * (accI - s.accLp1I);
        s.accLp2I += k * (s.accLp1I - s.accLp2I);
        s.diagnostics.accWeight = k * k;
    }
    // During the start the start's estimate; from the last sample of the start on, the low-pass.
    const Eigen::Vector3d& gravityI =
        s.accStartS < m_params.accTimeConstantS ? s.gravityStartI : s.accLp2I;
    const double lpNorm = gravityI.norm();
    if (!(lpNorm >= kMinAccNormMPerS2)) {
        return;
    }
    const Eigen::Quaterniond qLevelFromSensor = s.qIncl * s.qGyro;
    const Eigen::Quaterniond correction = rotationOntoUpOfNorm(rotate(s.qIncl, gravityI), lpNorm);
    s.qIncl = correction * s.qIncl;
    normalise(s.qIncl);
    if (!starting && !s.diagnostics.atRest) {
        // The correction undoes the drift of this step: about -R b_err dt in the level frame.
        const Eigen::Vector3d rateLevel =
            ((correction.w() < 0.0 ? -1.0 : 1.0) * s.gains.twoOverDtS) * correction.vec();
        adjustBias(-rotate(qLevelFromSensor.conjugate(), rateLevel));
    }
}

void LegacyOrientationFilter::startInclination(const Eigen::Vector3d& accI, double dtS) {
    LegacyFilterState& s = m_state;
    // Gravity: the weighted mean of start_gravity_mean.h.
    s.accStartS += dtS;
    s.diagnostics.accWeight = s.accStart.add(accI, dtS);
    s.gravityStartI = s.accStart.mean;

    // Meanwhile the two-stage low-pass runs as from a zero state, and its response to a unit
    // start state alongside (the low-pass is linear). At the end of the start it takes on the
    // start's estimate through that response: it then holds what it would hold had it started
    // from that gravity at the first sample, including its memory of the movement since. Nodes
    // that never stopped have that same memory, and the error it carries (the linear
    // acceleration of the whole body, e.g. a subject stopping) is common to neighbouring segments
    // and cancels in their joint angles; a low-pass started from the estimate alone lacks it (the
    // soak's worst joint angle 3 to 6 s after a restart: 4.5 deg that way, 3.2 deg this way).
    const double k = m_state.gains.accStage;
    s.accLp1I += k * (accI - s.accLp1I);
    s.accLp2I += k * (s.accLp1I - s.accLp2I);
    s.accStartResponse1 -= k * s.accStartResponse1;
    s.accStartResponse2 += k * (s.accStartResponse1 - s.accStartResponse2);
    if (s.accStartS >= m_params.accTimeConstantS) {
        s.accLp1I += s.accStartResponse1 * s.gravityStartI;
        s.accLp2I += s.accStartResponse2 * s.gravityStartI;
    }
}

bool LegacyOrientationFilter::magneticFieldUsable(const Eigen::Vector3d& magWorld,
                                                  double rateRadPerS, double dtS) {
    LegacyFilterState& s = m_state;
    const FieldShape f = fieldShape(magWorld);
    if (s.headingStartS < m_params.magTimeConstantS) {
        // Learning the reference: a running mean over the start, like the heading itself.
        const double w = dtS / (s.headingStartS + dtS);
        s.magRefNormMicroT += w * (f.normMicroT - s.magRefNormMicroT);
        blendDip(s.magRefDip, f.dip, w);
        return true;
    }
    const double cosTol = s.gains.cosDipTolerance;
    if (fieldsAgree(f, s.magRefNormMicroT, s.magRefDip, m_params.magNormTolerance, cosTol)) {
        const double k = m_state.gains.magReference;
        s.magRefNormMicroT += k * (f.normMicroT - s.magRefNormMicroT);
        blendDip(s.magRefDip, f.dip, k);
        s.magCandS = 0.0;
        return true;
    }
    // Disturbed. A field that stays steady while the node turns is a new homogeneous field (the
    // node was moved), not a magnet on or near it: after long enough it becomes the reference.
    if (s.magCandS <= 0.0 ||
        !fieldsAgree(f, s.magCandNormMicroT, s.magCandDip, m_params.magNormTolerance, cosTol)) {
        s.magCandNormMicroT = f.normMicroT;
        s.magCandDip = f.dip;
        s.magCandS = dtS;
        s.magCandRotationRad = 0.0;
        return false;
    }
    s.magCandS += dtS;
    s.magCandRotationRad += rateRadPerS * dtS;
    const double w = dtS / s.magCandS;
    s.magCandNormMicroT += w * (f.normMicroT - s.magCandNormMicroT);
    blendDip(s.magCandDip, f.dip, w);
    if (s.magCandS >= m_params.magNewFieldAcceptS &&
        s.magCandRotationRad >= m_params.magNewFieldMinRotationRad) {
        s.magRefNormMicroT = s.magCandNormMicroT;
        s.magRefDip = s.magCandDip;
        s.magCandS = 0.0;
        return true;
    }
    return false;
}

void LegacyOrientationFilter::correctHeading(const Eigen::Vector3d& magMicroT,
                                             const Eigen::Quaterniond& qLevelFromSensor,
                                             double dtS) {
    LegacyFilterState& s = m_state;
    const Eigen::Vector3d magWorld = rotate(headingTimes(s.qHeading, qLevelFromSensor), magMicroT);
    s.diagnostics.magWeight = 0.0;
    const bool usable = magneticFieldUsable(magWorld, s.rateRadPerS, dtS);
    s.diagnostics.magDisturbed = !usable;
    const double horizontalSq = magWorld.x() * magWorld.x() + magWorld.y() * magWorld.y();
    if (!usable || !(horizontalSq >= kMinHorizontalMagMicroT * kMinHorizontalMagMicroT)) {
        return;
    }
    if (s.headingStartS < m_params.magTimeConstantS) {
        startHeading(magMicroT, dtS);
        return;
    }
    const double k = m_state.gains.heading;
    s.diagnostics.magWeight = k;
    // A field seen east of north (positive error) needs a counter-clockwise turn about up.
    const double turnRad = k * headingErrorRad(magWorld.x(), magWorld.y());
    const double halfRad = 0.5 * turnRad;
    // Steady-state turns are micro-radians; the first-order form turns by 2 atan(turn/2), short by
    // (turn/2)^3 * 2/3: below 1e-9 rad here. Large turns (a large error) are exact.
    const Eigen::Quaterniond turn =
        std::abs(halfRad) < 1e-3
            ? Eigen::Quaterniond(1.0, 0.0, 0.0, halfRad)
            : Eigen::Quaterniond(std::cos(halfRad), 0.0, 0.0, std::sin(halfRad));
    s.qHeading = headingTimes(turn, s.qHeading);
    normalise(s.qHeading);
    if (m_params.biasFromHeading && !s.diagnostics.atRest) {
        adjustBias(-rotate(qLevelFromSensor.conjugate(), Eigen::Vector3d(0.0, 0.0, turnRad / dtS)));
    }
}

void LegacyOrientationFilter::startHeading(const Eigen::Vector3d& magMicroT, double dtS) {
    LegacyFilterState& s = m_state;
    // Running mean of the field in frame I: every sample so far weighs the same. In frame I the
    // earth's field is constant (as gravity is), so the mean only averages the noise out.
    s.headingStartS += dtS;
    const double w = dtS / s.headingStartS;
    s.magMeanI += w * (rotate(s.qGyro, magMicroT) - s.magMeanI);
    s.diagnostics.magWeight = w;
    // The heading that turns the mean field, levelled by the inclination as it is now, to north:
    // an inclination that was wrong when a sample came (the first second after a start in
    // motion) does not stay in the heading. (The soak, walking, the right forearm 2 s after a
    // restart: 27 deg of heading error with a mean of each sample's heading, 0.8 deg this way.)
    const Eigen::Vector3d meanLevel = rotate(s.qIncl, s.magMeanI);
    if (!(std::hypot(meanLevel.x(), meanLevel.y()) >= kMinHorizontalMagMicroT)) {
        return;
    }
    const double halfRad = 0.5 * std::atan2(meanLevel.x(), meanLevel.y());
    s.qHeading = Eigen::Quaterniond(std::cos(halfRad), 0.0, 0.0, std::sin(halfRad));
}

void LegacyOrientationFilter::adjustBias(const Eigen::Vector3d& rateErrorSensorRadPerS) {
    if (!m_params.estimateBias || !(m_state.rateRadPerS <= m_params.biasMotionMaxRateRadPerS) ||
        !(rateErrorSensorRadPerS.squaredNorm() <= kBiasOutlierFactor * kBiasOutlierFactor *
                                                      m_params.maxBiasRadPerS *
                                                      m_params.maxBiasRadPerS)) {
        return;
    }
    Eigen::Vector3d& bias = m_state.biasRadPerS;
    bias += m_state.gains.biasMotionStep * rateErrorSensorRadPerS;
    clampNorm(bias, m_params.maxBiasRadPerS);
}

} // namespace rehab::motion
