// VQF (Laidig & Seel 2023), written from the paper: see vqf_orientation_filter.h.
#include "rehab/motion/vqf_orientation_filter.h"

#include "sample_checks.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rehab::motion {
namespace {

// The process noise of the bias Kalman filter takes its standard deviation from 0 to this in
// biasForgettingTime (the paper's fixed 0.1 deg/s).
constexpr double kBiasForgettingSigmaRadPerS = degToRad(0.1);
// The correction quaternion's scalar part below which the tilt is taken as exactly 180 deg.
constexpr double kUpsideDownW = 1e-6;

/// The share of an error a first-order filter with time constant tauS removes in dtS.
double firstOrderGain(double tauS, double dtS) {
    if (tauS < 0.0) {
        return 0.0;
    }
    return tauS > 0.0 ? -std::expm1(-dtS / tauS) : 1.0;
}

double wrapPi(double a) {
    if (a > std::numbers::pi) {
        return a - 2.0 * std::numbers::pi;
    }
    if (a < -std::numbers::pi) {
        return a + 2.0 * std::numbers::pi;
    }
    return a;
}

/// One step of the low-pass; tauS <= 0 passes the input through.
template <int N>
void lowPass(VqfLowPass<N>& lp, const typename VqfLowPass<N>::Vec& x, const ButterworthCoeffs& c,
             double tauS, double dtS) {
    if (!(tauS > 0.0)) {
        lp.out = x;
        return;
    }
    if (lp.meanCount >= 0.0) {
        lp.meanCount += 1.0;
        lp.meanSum += x;
        lp.out = lp.meanSum / lp.meanCount;
        if (lp.meanCount * dtS >= tauS) {
            // The steady state of a constant input y: y = b0 y + s1 and s2 = (b2 - a2) y.
            lp.s1 = (1.0 - c.b0) * lp.out;
            lp.s2 = (c.b2 - c.a2) * lp.out;
            lp.meanCount = -1.0;
        }
        return;
    }
    const typename VqfLowPass<N>::Vec y = c.b0 * x + lp.s1;
    lp.s1 = c.b1 * x - c.a1 * y + lp.s2;
    lp.s2 = c.b2 * x - c.a2 * y;
    lp.out = y;
}

/// The smallest rotation taking the unit vector v onto +z: half the angle between them, about
/// v x z.
Eigen::Quaterniond halfAngleRotationOntoUp(const Eigen::Vector3d& v) {
    const double w = std::sqrt(std::max(0.0, 0.5 * (v.z() + 1.0)));
    if (!(w > kUpsideDownW)) {
        return {0.0, 1.0, 0.0, 0.0};
    }
    return {w, 0.5 * v.y() / w, -0.5 * v.x() / w, 0.0};
}

/// q scaled to unit norm. The products this filter normalises are of unit quaternions, so their
/// squared norm n is 1 to within a few rounding errors; there one Newton step for 1 / sqrt(n),
/// (3 - n) / 2, is exact to (n - 1)^2, far below a double's resolution, and needs no square root
/// or division. Anything farther from unit norm is divided by its norm.
Eigen::Quaterniond unitNorm(const Eigen::Quaterniond& q) {
    const double n = q.squaredNorm();
    if (std::abs(n - 1.0) < 1e-6) {
        return Eigen::Quaterniond(q.coeffs() * (1.5 - 0.5 * n));
    }
    return q.normalized();
}

void clipEach(Eigen::Vector3d& v, double limit) {
    v = v.cwiseMax(-limit).cwiseMin(limit);
}

} // namespace

ButterworthCoeffs butterworthLowPass(double tauS, double dtS) {
    ButterworthCoeffs c;
    if (!(tauS > 0.0)) {
        return c;
    }
    const double fcHz = std::numbers::sqrt2 / (2.0 * std::numbers::pi * tauS);
    const double k = std::tan(std::numbers::pi * fcHz * dtS);
    const double d = k * k + std::numbers::sqrt2 * k + 1.0;
    c.b0 = k * k / d;
    c.b1 = 2.0 * c.b0;
    c.b2 = c.b0;
    c.a1 = 2.0 * (k * k - 1.0) / d;
    c.a2 = (1.0 - std::numbers::sqrt2 * k + k * k) / d;
    return c;
}

VqfOrientationFilter::VqfOrientationFilter(VqfParams params, FilterKind kind)
    : m_params(params)
    , m_kind(kind) {
    reset();
}

void VqfOrientationFilter::reset() {
    m_state = VqfState{};
}

void VqfOrientationFilter::restartOrientation() {
    VqfState kept = m_state;
    m_state = VqfState{};
    m_state.coeffs = kept.coeffs;
    m_state.biasRadPerS = kept.biasRadPerS;
    m_state.biasP = kept.biasP;
    m_state.magRefNormMicroT = kept.magRefNormMicroT;
    m_state.magRefDipRad = kept.magRefDipRad;
    m_state.magRejectS = kept.magRejectS;
}

void VqfOrientationFilter::deriveCoefficients(double dtS) {
    VqfCoefficients& c = m_state.coeffs;
    const VqfParams& p = m_params;
    const bool first = c.dtS == 0.0;
    c.dtS = dtS;
    c.accLp = butterworthLowPass(p.tauAccS, dtS);
    c.restLp = butterworthLowPass(p.restFilterTauS, dtS);
    c.magCurrentLp = butterworthLowPass(p.magCurrentTauS, dtS);
    c.kMag = firstOrderGain(p.tauMagS, dtS);
    c.kMagRef = firstOrderGain(p.magRefTauS, dtS);
    c.biasP0 = p.biasSigmaInitRadPerS * p.biasSigmaInitRadPerS;
    c.biasV =
        kBiasForgettingSigmaRadPerS * kBiasForgettingSigmaRadPerS * dtS / p.biasForgettingTimeS;
    // The measurement variance W for which the steady state of P = (P + V) W / (P + V + W) is p:
    // W = p^2 / V + p.
    const double pMotion = p.biasSigmaMotionRadPerS * p.biasSigmaMotionRadPerS;
    c.biasMotionW = pMotion * pMotion / c.biasV + pMotion;
    c.biasVerticalW = c.biasMotionW / std::max(p.biasVerticalForgettingFactor, 1e-10);
    const double pRest = p.biasSigmaRestRadPerS * p.biasSigmaRestRadPerS;
    c.biasRestW = pRest * pRest / c.biasV + pRest;
    if (first) {
        m_state.biasP = c.biasP0 * Eigen::Matrix3d::Identity();
    }
}

void VqfOrientationFilter::update(const ImuSample& sample, double dtS) {
    if (!isFiniteFor(sample, m_params.useMagnetometer) || !std::isfinite(dtS) || !(dtS > 0.0) ||
        !(sample.accMPerS2.squaredNorm() > 0.0)) {
        return;
    }
    if (dtS != m_state.coeffs.dtS) {
        deriveCoefficients(dtS);
    }
    detectRest(sample, dtS);
    integrateGyroscope(sample.gyrRadPerS - m_state.biasRadPerS, dtS);
    const Eigen::Vector3d accLevelUnit = correctInclination(sample.accMPerS2, dtS);
    VqfState& s = m_state;
    // The six-axis estimate, used by the bias estimate and the heading correction alike.
    const Eigen::Quaterniond qLevel = s.qIncl * s.qGyro;
    const Eigen::Matrix3d rLevelFromSensor = qLevel.toRotationMatrix();
    estimateBias(accLevelUnit, rLevelFromSensor, dtS);
    if (m_params.useMagnetometer) {
        correctHeading(rLevelFromSensor * sample.magMicroT, dtS);
    }
    if (s.deltaRad == 0.0) {
        s.qWorld = unitNorm(qLevel); // six-axis: no heading offset
    } else {
        const double half = 0.5 * s.deltaRad;
        const Eigen::Quaterniond qHeading(std::cos(half), 0.0, 0.0, std::sin(half));
        s.qWorld = unitNorm(qHeading * qLevel);
    }
    s.initialised = true;
    s.diagnostics.atRest = s.atRest;
    s.diagnostics.gyrBiasRadPerS = s.biasRadPerS;
}

void VqfOrientationFilter::integrateGyroscope(const Eigen::Vector3d& gyrRadPerS, double dtS) {
    const double rate = gyrRadPerS.norm();
    if (!(rate > 0.0)) {
        return;
    }
    const double half = 0.5 * rate * dtS;
    // The step's quaternion (cos h, sin(h) / rate * w). Below h = 0.05 rad (5.7 deg per sample)
    // the Taylor series to h^6 are exact to about 1e-15, and save the sine and cosine.
    double cosHalf = 0.0;
    double sinHalfOverRate = 0.0;
    if (half < 0.05) {
        const double h2 = half * half;
        cosHalf = 1.0 - 0.5 * h2 * (1.0 - h2 / 12.0 * (1.0 - h2 / 30.0));
        sinHalfOverRate = 0.5 * dtS * (1.0 - h2 / 6.0 * (1.0 - h2 / 20.0 * (1.0 - h2 / 42.0)));
    } else {
        cosHalf = std::cos(half);
        sinHalfOverRate = std::sin(half) / rate;
    }
    const Eigen::Vector3d v = sinHalfOverRate * gyrRadPerS;
    // The rate is measured in the sensor frame: the step multiplies on the right.
    m_state.qGyro = unitNorm(m_state.qGyro * Eigen::Quaterniond(cosHalf, v.x(), v.y(), v.z()));
}

void VqfOrientationFilter::detectRest(const ImuSample& sample, double dtS) {
    VqfState& s = m_state;
    const VqfParams& p = m_params;
    lowPass(s.restGyrLp, sample.gyrRadPerS, s.coeffs.restLp, p.restFilterTauS, dtS);
    lowPass(s.restAccLp, sample.accMPerS2, s.coeffs.restLp, p.restFilterTauS, dtS);
    const bool gyrSteady = (sample.gyrRadPerS - s.restGyrLp.out).squaredNorm() <
                               p.restThGyrRadPerS * p.restThGyrRadPerS &&
                           s.restGyrLp.out.cwiseAbs().maxCoeff() <= p.biasClipRadPerS;
    const bool accSteady =
        (sample.accMPerS2 - s.restAccLp.out).squaredNorm() < p.restThAccMPerS2 * p.restThAccMPerS2;
    s.restS = gyrSteady && accSteady ? s.restS + dtS : 0.0;
    s.atRest = s.restS >= p.restMinTimeS;
}

Eigen::Vector3d VqfOrientationFilter::correctInclination(const Eigen::Vector3d& accMPerS2,
                                                         double dtS) {
    VqfState& s = m_state;
    const Eigen::Vector3d accI = s.qGyro * accMPerS2;
    Eigen::Vector3d gravityI;
    if (m_params.startInMotion && !s.accStartDone) {
        gravityI = startInclination(accI, dtS);
    } else {
        lowPass(s.accLp, accI, s.coeffs.accLp, m_params.tauAccS, dtS);
        gravityI = s.accLp.out;
    }
    Eigen::Vector3d accLevel = s.qIncl * gravityI;
    const double n = accLevel.norm();
    if (!(n > 0.0)) {
        return Eigen::Vector3d::UnitZ();
    }
    accLevel /= n;
    s.qIncl = unitNorm(halfAngleRotationOntoUp(accLevel) * s.qIncl);
    s.diagnostics.accRejected = false;
    s.diagnostics.accWeight = 1.0; // the low-passed vector is aligned in full every sample
    return accLevel;
}

Eigen::Vector3d VqfOrientationFilter::startInclination(const Eigen::Vector3d& accI, double dtS) {
    VqfState& s = m_state;
    const ButterworthCoeffs& c = s.coeffs.accLp;
    if (s.accStart.windowS == 0.0) {
        // The low-pass from a zero state, and its free response from the steady state of a unit
        // input (y = b0 y + s1 and s2 = (b2 - a2) y, as in lowPass()).
        s.accLp = VqfLowPass<3>{};
        s.accLp.meanCount = -1.0;
        s.accStartResponse = Eigen::Vector2d(1.0 - c.b0, c.b2 - c.a2);
    }
    // Gravity: the weighted mean of start_gravity_mean.h.
    s.accStart.add(accI, dtS);

    lowPass(s.accLp, accI, c, m_params.tauAccS, dtS);
    const double yFree = s.accStartResponse.x();
    s.accStartResponse = Eigen::Vector2d(-c.a1 * yFree + s.accStartResponse.y(), -c.a2 * yFree);
    // The start ends with the sample nearest to tauAcc: half a sampling interval early, so that
    // times rounded to the microsecond (as stored) end it at the same sample as the live ones.
    if (s.accStart.windowS < m_params.tauAccS - 0.5 * dtS) {
        return s.accStart.mean;
    }
    s.accStartDone = true;
    // The end of the start: the low-pass as if started from the start's gravity at the first
    // sample, with the memory of the movement since.
    s.accLp.out += yFree * s.accStart.mean;
    s.accLp.s1 += s.accStartResponse.x() * s.accStart.mean;
    s.accLp.s2 += s.accStartResponse.y() * s.accStart.mean;
    return s.accLp.out;
}

void VqfOrientationFilter::startHeading(const Eigen::Vector3d& magLevel, double dtS,
                                        bool matchesReference) {
    VqfState& s = m_state;
    // A running mean of the field in frame I, where the earth's field is constant as gravity is,
    // and the heading that turns it, levelled by the inclination as it is now, to north. The
    // fields that match the reference are used while there are any.
    const Eigen::Vector3d magI = s.qIncl.conjugate() * magLevel;
    s.magStartS += dtS;
    s.magMeanAllI += (dtS / s.magStartS) * (magI - s.magMeanAllI);
    if (matchesReference) {
        s.magStartUndisturbedS += dtS;
        s.magMeanI += (dtS / s.magStartUndisturbedS) * (magI - s.magMeanI);
    }
    const Eigen::Vector3d meanLevel =
        s.qIncl * (s.magStartUndisturbedS > 0.0 ? s.magMeanI : s.magMeanAllI);
    if (meanLevel.head<2>().squaredNorm() > 0.0) {
        s.deltaRad = std::atan2(meanLevel.x(), meanLevel.y());
    }
    s.kMagInit = 0.0;
    s.diagnostics.magDisturbed = !matchesReference;
    s.diagnostics.magWeight = matchesReference ? dtS / s.magStartUndisturbedS : 0.0;
}

void VqfOrientationFilter::estimateBias(const Eigen::Vector3d& accLevelUnit,
                                        const Eigen::Matrix3d& r, double dtS) {
    VqfState& s = m_state;
    const VqfParams& p = m_params;
    const VqfCoefficients& c = s.coeffs;
    if (!p.motionBiasEstimation && !p.restBiasEstimation) {
        return;
    }
    // R_LevelFromSensor and R b, low-passed like the accelerometer: the inclination correction
    // sees the drift that bias causes through that low-pass.
    const Eigen::Vector2d rotatedBias = (r * s.biasRadPerS).head<2>();
    lowPass(s.rotationLp, Eigen::Map<const Eigen::Matrix<double, 9, 1>>(r.data()), c.accLp,
            p.tauAccS, dtS);
    lowPass(s.rotatedBiasLp, rotatedBias, c.accLp, p.tauAccS, dtS);
    const Eigen::Map<const Eigen::Matrix3d> rLp(s.rotationLp.out.data());

    Eigen::Matrix3d h;
    Eigen::Vector3d e;
    Eigen::Vector3d w;
    bool measured = true;
    const bool rest = s.atRest && p.restBiasEstimation;
    if (rest) {
        h.setIdentity();
        e = s.restGyrLp.out - s.biasRadPerS;
        w.setConstant(c.biasRestW);
    } else if (p.motionBiasEstimation && !(p.startInMotion && !s.accStartDone)) {
        // The correction rotated the level frame by about (a_y, -a_x, 0) this step: a rate error
        // of (-a_y, a_x) / dt in the level frame, whose low-passed bias part is rLp * b.
        const Eigen::Vector3d rLpBias = rLp * s.biasRadPerS;
        e = Eigen::Vector3d(-accLevelUnit.y() / dtS + s.rotatedBiasLp.out.x() - rLpBias.x(),
                            accLevelUnit.x() / dtS + s.rotatedBiasLp.out.y() - rLpBias.y(),
                            -rLpBias.z());
        h = rLp;
        w = Eigen::Vector3d(c.biasMotionW, c.biasMotionW, c.biasVerticalW);
    } else {
        measured = false;
    }
    // Prediction: the variance grows (up to its initial value) with or without a measurement.
    for (int i = 0; i < 3; ++i) {
        if (s.biasP(i, i) < c.biasP0) {
            s.biasP(i, i) += c.biasV;
        }
    }
    if (!measured) {
        return;
    }
    // A disagreement beyond the clip is not bias (the first correction, a long disturbance).
    clipEach(e, p.biasClipRadPerS);
    // K = P H^T (H P H^T + W)^-1, b += K e, P -= K H P, with H P = (P H^T)^T (P is symmetric);
    // at rest H is the identity.
    Eigen::Matrix3d pht;
    Eigen::Matrix3d innovation;
    if (rest) {
        pht = s.biasP;
        innovation = s.biasP;
    } else {
        pht.noalias() = s.biasP * h.transpose();
        innovation.noalias() = h * pht;
    }
    innovation.diagonal() += w;
    Eigen::Matrix3d gain;
    gain.noalias() = pht * innovation.inverse();
    s.biasRadPerS.noalias() += gain * e;
    s.biasP.noalias() -= gain * pht.transpose();
    clipEach(s.biasRadPerS, p.biasClipRadPerS);
}

void VqfOrientationFilter::detectMagneticDisturbance(const Eigen::Vector3d& magLevelMicroT,
                                                     double dtS) {
    VqfState& s = m_state;
    const VqfParams& p = m_params;
    const double norm = magLevelMicroT.norm();
    const Eigen::Vector2d current(norm,
                                  -std::asin(std::clamp(magLevelMicroT.z() / norm, -1.0, 1.0)));
    lowPass(s.magNormDipLp, current, s.coeffs.magCurrentLp, p.magCurrentTauS, dtS);
    const double curNorm = s.magNormDipLp.out.x();
    const double curDip = s.magNormDipLp.out.y();
    const double k = s.coeffs.kMagRef;

    if (std::abs(curNorm - s.magRefNormMicroT) < p.magNormTh * s.magRefNormMicroT &&
        std::abs(curDip - s.magRefDipRad) < p.magDipThRad) {
        s.magUndisturbedS += dtS;
        if (s.magUndisturbedS >= p.magMinUndisturbedTimeS) {
            s.magDisturbed = false;
            s.magRefNormMicroT += k * (curNorm - s.magRefNormMicroT);
            s.magRefDipRad += k * (curDip - s.magRefDipRad);
        }
    } else {
        s.magUndisturbedS = 0.0;
        s.magDisturbed = true;
    }

    // A new homogeneous field: steady while the sensor turns (a magnet on the sensor turns with
    // it and changes the field seen in the level frame).
    if (std::abs(curNorm - s.magCandNormMicroT) < p.magNormTh * s.magCandNormMicroT &&
        std::abs(curDip - s.magCandDipRad) < p.magDipThRad) {
        if (s.restGyrLp.out.norm() >= p.magNewMinGyrRadPerS) {
            s.magCandS += dtS;
        }
        s.magCandNormMicroT += k * (curNorm - s.magCandNormMicroT);
        s.magCandDipRad += k * (curDip - s.magCandDipRad);
        const bool firstReference = s.magRefNormMicroT == 0.0;
        if (s.magDisturbed &&
            (s.magCandS >= p.magNewTimeS || (firstReference && s.magCandS >= p.magNewFirstTimeS))) {
            s.magRefNormMicroT = s.magCandNormMicroT;
            s.magRefDipRad = s.magCandDipRad;
            s.magDisturbed = false;
            s.magUndisturbedS = p.magMinUndisturbedTimeS;
        }
    } else {
        s.magCandS = 0.0;
        s.magCandNormMicroT = curNorm;
        s.magCandDipRad = curDip;
    }
}

void VqfOrientationFilter::correctHeading(const Eigen::Vector3d& magLevel, double dtS) {
    VqfState& s = m_state;
    const VqfParams& p = m_params;
    if (!(magLevel.squaredNorm() > 0.0)) {
        return; // no field reading
    }
    if (p.magDisturbanceRejection) {
        detectMagneticDisturbance(magLevel, dtS);
    }
    if (p.startInMotion && s.magStartS < p.tauMagS) {
        const bool referenceKnown = s.magRefNormMicroT > 0.0;
        startHeading(magLevel, dtS,
                     !(referenceKnown && p.magDisturbanceRejection && s.magDisturbed));
        return;
    }
    // The field's angle east of north after the current heading offset.
    const double disagreementRad = wrapPi(std::atan2(magLevel.x(), magLevel.y()) - s.deltaRad);
    double k = s.coeffs.kMag;
    if (p.magDisturbanceRejection) {
        if (s.magDisturbed) {
            if (s.magRejectS <= p.magMaxRejectionTimeS) {
                s.magRejectS += dtS;
                k = 0.0;
            } else {
                k /= p.magRejectionFactor;
            }
        } else {
            s.magRejectS = std::max(s.magRejectS - p.magRejectionFactor * dtS, 0.0);
        }
    }
    if (s.kMagInit != 0.0) {
        // The start: at least 1/N for the N-th sample, a running mean over the first tauMag.
        k = std::max(k, s.kMagInit);
        s.kMagInit /= s.kMagInit + 1.0;
        if (s.kMagInit * p.tauMagS < dtS) {
            s.kMagInit = 0.0;
        }
    }
    s.deltaRad = wrapPi(s.deltaRad + k * disagreementRad);
    s.diagnostics.magDisturbed = p.magDisturbanceRejection && s.magDisturbed;
    s.diagnostics.magWeight = k;
}

} // namespace rehab::motion
