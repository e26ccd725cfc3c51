// Calibration from walking and from free movement of a hinge joint (see the header).
#include "rehab/motion/movement_calibration.h"

#include "rehab/motion/units.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace rehab::motion {
namespace {

std::string fixed(double value, int decimals) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

/// The rotation by a rotation vector (rad).
Eigen::Quaterniond fromRotationVector(const Eigen::Vector3d& v) {
    const double angle = v.norm();
    if (angle < 1e-12) {
        return Eigen::Quaterniond(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z()).normalized();
    }
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

/// Two unit vectors orthogonal to j and to each other.
std::pair<Eigen::Vector3d, Eigen::Vector3d> tangentBasis(const Eigen::Vector3d& j) {
    const Eigen::Vector3d helper =
        std::abs(j.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d a = j.cross(helper).normalized();
    return {a, j.cross(a)};
}

/// d|g x j|/dj (zero where g x j vanishes).
Eigen::Vector3d normGradient(const Eigen::Vector3d& g, const Eigen::Vector3d& j, double& norm) {
    const Eigen::Vector3d c = g.cross(j);
    norm = c.norm();
    return norm > 1e-12 ? Eigen::Vector3d(c.cross(g) / norm) : Eigen::Vector3d::Zero();
}

double costOf(std::span<const Eigen::Vector3d> g1, std::span<const Eigen::Vector3d> g2,
              const Eigen::Vector3d& j1, const Eigen::Vector3d& j2) {
    double sum = 0.0;
    for (std::size_t k = 0; k < g1.size(); ++k) {
        const double e = g1[k].cross(j1).norm() - g2[k].cross(j2).norm();
        sum += e * e;
    }
    return sum;
}

struct Solution {
    Eigen::Vector3d j1;
    Eigen::Vector3d j2;
    double cost = 0.0;
    Eigen::Matrix4d normal = Eigen::Matrix4d::Zero(); ///< J^T J at the solution
};

/// J^T J and J^T e of the cost at (j1, j2), in the tangent coordinates of both axes.
void normalEquations(std::span<const Eigen::Vector3d> g1, std::span<const Eigen::Vector3d> g2,
                     const Eigen::Vector3d& j1, const Eigen::Vector3d& j2, Eigen::Matrix4d& normal,
                     Eigen::Vector4d& gradient) {
    const auto [a1, b1] = tangentBasis(j1);
    const auto [a2, b2] = tangentBasis(j2);
    normal.setZero();
    gradient.setZero();
    for (std::size_t k = 0; k < g1.size(); ++k) {
        double n1 = 0.0;
        double n2 = 0.0;
        const Eigen::Vector3d d1 = normGradient(g1[k], j1, n1);
        const Eigen::Vector3d d2 = normGradient(g2[k], j2, n2);
        const Eigen::Vector4d row(d1.dot(a1), d1.dot(b1), -d2.dot(a2), -d2.dot(b2));
        normal += row * row.transpose();
        gradient += row * (n1 - n2);
    }
}

Solution gaussNewton(std::span<const Eigen::Vector3d> g1, std::span<const Eigen::Vector3d> g2,
                     Eigen::Vector3d j1, Eigen::Vector3d j2, int maxIterations) {
    double cost = costOf(g1, g2, j1, j2);
    double damping = 1e-3;
    Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
    for (int iteration = 0; iteration < maxIterations; ++iteration) {
        const auto [a1, b1] = tangentBasis(j1);
        const auto [a2, b2] = tangentBasis(j2);
        Eigen::Vector4d gradient;
        normalEquations(g1, g2, j1, j2, normal, gradient);
        bool improved = false;
        for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
            Eigen::Matrix4d damped = normal;
            damped.diagonal() += damping * normal.diagonal() +
                                 Eigen::Vector4d::Constant(1e-12 * (1.0 + normal.trace()));
            const Eigen::Vector4d step = -damped.ldlt().solve(gradient);
            const Eigen::Vector3d n1 = (j1 + step[0] * a1 + step[1] * b1).normalized();
            const Eigen::Vector3d n2 = (j2 + step[2] * a2 + step[3] * b2).normalized();
            const double c = costOf(g1, g2, n1, n2);
            if (c < cost) {
                const bool converged = step.norm() < 1e-9 || cost - c < 1e-12 * cost;
                j1 = n1;
                j2 = n2;
                cost = c;
                damping = std::max(damping / 3.0, 1e-9);
                improved = true;
                if (converged) {
                    iteration = maxIterations;
                }
            } else {
                damping *= 4.0;
            }
        }
        if (!improved) {
            break;
        }
    }
    // The normal matrix at the final estimate (for the excitation figure).
    Eigen::Vector4d gradient;
    normalEquations(g1, g2, j1, j2, normal, gradient);
    return {j1, j2, cost, normal};
}

Eigen::Matrix3d principalAxes(std::span<const Eigen::Vector3d> g) {
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& w : g) {
        scatter += w * w.transpose();
    }
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors();
}

/// A zero-phase low-pass: a second-order Butterworth section (bilinear transform with
/// pre-warping) run forward and backward, each channel of the rates.
std::vector<Eigen::Vector3d> lowPassZeroPhase(std::span<const Eigen::Vector3d> x, double cutoffHz,
                                              double dtS) {
    std::vector<Eigen::Vector3d> y(x.begin(), x.end());
    const double nyquistHz = 0.5 / dtS;
    if (!(cutoffHz > 0.0) || cutoffHz >= 0.9 * nyquistHz || y.size() < 3) {
        return y;
    }
    const double k = std::tan(kPi * cutoffHz * dtS);
    const double q = 1.0 / std::sqrt(2.0);
    const double norm = 1.0 / (1.0 + k / q + k * k);
    const double b0 = k * k * norm;
    const double b1 = 2.0 * b0;
    const double a1 = 2.0 * (k * k - 1.0) * norm;
    const double a2 = (1.0 - k / q + k * k) * norm;
    const auto pass = [&](auto begin, auto end) {
        // Start from rest at the first value (no step at the edge).
        Eigen::Vector3d x1 = *begin;
        Eigen::Vector3d x2 = *begin;
        Eigen::Vector3d y1 = *begin;
        Eigen::Vector3d y2 = *begin;
        for (auto it = begin; it != end; ++it) {
            const Eigen::Vector3d in = *it;
            const Eigen::Vector3d out = b0 * in + b1 * x1 + b0 * x2 - a1 * y1 - a2 * y2;
            x2 = x1;
            x1 = in;
            y2 = y1;
            y1 = out;
            *it = out;
        }
    };
    pass(y.begin(), y.end());
    pass(y.rbegin(), y.rend());
    return y;
}

double rmsNorm(std::span<const Eigen::Vector3d> g) {
    double sum = 0.0;
    for (const Eigen::Vector3d& w : g) {
        sum += w.squaredNorm();
    }
    return g.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(g.size()));
}

} // namespace

tl::expected<WalkHeading, WalkRefused> measureWalkHeading(std::span<const ImuSample> fromNPoseEnd,
                                                          std::size_t walkStartIndex,
                                                          const Eigen::Vector3d& accAtRestInSensor,
                                                          const Eigen::Vector3d& gyrBias,
                                                          const WalkHeadingParams& params) {
    const std::string repeat = " Ask the subject to stand still, walk at least three steps "
                               "straight ahead and stop, and mark that as the walk phase.";
    const auto refuse = [](WalkRefusal reason, std::string message, double distanceM = 0.0,
                           double straightness = 0.0) {
        return tl::unexpected<WalkRefused>(
            WalkRefused{reason, distanceM, straightness, std::move(message)});
    };
    if (fromNPoseEnd.size() < walkStartIndex + 10 || accAtRestInSensor.norm() < 1.0) {
        return refuse(WalkRefusal::TooFewSamples,
                      "The walk phase holds too few pelvis samples." + repeat);
    }
    const double gravity = accAtRestInSensor.norm();
    // Strapdown integration from the N-pose's gravity direction (heading arbitrary: the result
    // is read back in the sensor frame of the N-pose).
    Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(accAtRestInSensor.normalized(),
                                                              Eigen::Vector3d::UnitZ());
    const Eigen::Quaterniond qNPose = q;
    const std::size_t n = fromNPoseEnd.size() - walkStartIndex;
    std::vector<Eigen::Vector3d> freeAcc(n);
    std::vector<double> timesS(n);
    for (std::size_t k = 0; k < fromNPoseEnd.size(); ++k) {
        if (k > 0) {
            const double dtS = fromNPoseEnd[k].timeS - fromNPoseEnd[k - 1].timeS;
            const Eigen::Vector3d w =
                0.5 * (fromNPoseEnd[k].gyrRadPerS + fromNPoseEnd[k - 1].gyrRadPerS) - gyrBias;
            if (dtS > 0.0 && dtS < 1.0) {
                q = (q * fromRotationVector(w * dtS)).normalized();
            }
        }
        if (k >= walkStartIndex) {
            freeAcc[k - walkStartIndex] =
                q * fromNPoseEnd[k].accMPerS2 - gravity * Eigen::Vector3d::UnitZ();
            timesS[k - walkStartIndex] = fromNPoseEnd[k].timeS;
        }
    }
    // Velocity, brought to zero at both ends of the walk.
    std::vector<Eigen::Vector3d> velocity(n, Eigen::Vector3d::Zero());
    for (std::size_t k = 1; k < n; ++k) {
        velocity[k] =
            velocity[k - 1] + 0.5 * (freeAcc[k] + freeAcc[k - 1]) * (timesS[k] - timesS[k - 1]);
    }
    const double durationS = timesS.back() - timesS.front();
    if (!(durationS > 0.5)) {
        return refuse(WalkRefusal::TooShort,
                      "The walk phase lasts less than half a second." + repeat);
    }
    for (std::size_t k = 0; k < n; ++k) {
        velocity[k] -= velocity.back() * (timesS[k] - timesS.front()) / durationS;
    }
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    double pathM = 0.0;
    for (std::size_t k = 1; k < n; ++k) {
        const Eigen::Vector3d step =
            0.5 * (velocity[k] + velocity[k - 1]) * (timesS[k] - timesS[k - 1]);
        position += step.head<2>();
        pathM += step.head<2>().norm();
    }
    WalkHeading out;
    out.distanceM = position.norm();
    out.straightness = pathM > 0.0 ? out.distanceM / pathM : 0.0;
    if (out.distanceM < params.minDistanceM) {
        return refuse(WalkRefusal::TooLittleDistance,
                      "During the walk phase the pelvis moved only " + fixed(out.distanceM, 2) +
                          " m (at least " + fixed(params.minDistanceM, 1) + " m are needed)." +
                          repeat,
                      out.distanceM, out.straightness);
    }
    if (out.straightness < params.minStraightness) {
        return refuse(WalkRefusal::NotStraight,
                      "The walk was not straight: the pelvis covered " + fixed(pathM, 2) +
                          " m to get " + fixed(out.distanceM, 2) + " m away." + repeat,
                      out.distanceM, out.straightness);
    }
    const Eigen::Vector3d forwardWorld(position.x() / out.distanceM, position.y() / out.distanceM,
                                       0.0);
    out.forwardInSensor = qNPose.conjugate() * forwardWorld;
    return out;
}

Result<WalkHeading> estimateWalkHeading(std::span<const ImuSample> fromNPoseEnd,
                                        std::size_t walkStartIndex,
                                        const Eigen::Vector3d& accAtRestInSensor,
                                        const Eigen::Vector3d& gyrBias,
                                        const WalkHeadingParams& params) {
    auto walk =
        measureWalkHeading(fromNPoseEnd, walkStartIndex, accAtRestInSensor, gyrBias, params);
    if (!walk)
        return fail(std::move(walk.error().message));
    return *walk;
}

Result<HingeAxisEstimate> estimateHingeAxes(std::span<const Eigen::Vector3d> gyrParent,
                                            std::span<const Eigen::Vector3d> gyrChild, double dtS,
                                            Joint joint, const HingeAxisParams& params) {
    const std::string name(jointInfo(joint).name);
    const std::string repeat =
        " Move the " + name +
        " through its range (the joint flexing and extending) while the limb turns in other "
        "directions too, starting with the joint straight, and repeat that phase.";
    const std::size_t n = std::min(gyrParent.size(), gyrChild.size());
    if (n < 20 || !(dtS > 0.0)) {
        return fail("The hinge-axis movement of the " + name + " holds too few samples." + repeat);
    }
    // Soft tissue shakes the sensors at 2-10 Hz, faster than a limb moves: that part of the rates
    // is no rotation about the joint and is filtered out first.
    const std::vector<Eigen::Vector3d> f1 =
        lowPassZeroPhase(gyrParent.first(n), params.lowPassHz, dtS);
    const std::vector<Eigen::Vector3d> f2 =
        lowPassZeroPhase(gyrChild.first(n), params.lowPassHz, dtS);
    const std::span<const Eigen::Vector3d> g1(f1);
    const std::span<const Eigen::Vector3d> g2(f2);
    const double rms1 = rmsNorm(g1);
    const double rms2 = rmsNorm(g2);
    if (rms1 < params.minRmsRateRadPerS || rms2 < params.minRmsRateRadPerS) {
        return fail("The hinge-axis movement of the " + name +
                    " did not move both segments: " + "they turned at " + fixed(radToDeg(rms1), 0) +
                    " and " + fixed(radToDeg(rms2), 0) + " deg/s rms (at least " +
                    fixed(radToDeg(params.minRmsRateRadPerS), 0) + " each)." + repeat);
    }
    // Starts from the principal axes of both rates, every pairing.
    const Eigen::Matrix3d p1 = principalAxes(g1);
    const Eigen::Matrix3d p2 = principalAxes(g2);
    Solution best;
    best.cost = INFINITY;
    for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
            const Solution s = gaussNewton(g1, g2, p1.col(a), p2.col(b), params.maxIterations);
            if (s.cost < best.cost) {
                best = s;
            }
        }
    }
    HingeAxisEstimate out;
    const double rmsRate = std::sqrt(0.5 * (rms1 * rms1 + rms2 * rms2));
    out.residualRmsRadPerS = std::sqrt(best.cost / static_cast<double>(n));
    out.relativeResidual = out.residualRmsRadPerS / rmsRate;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> normal(best.normal);
    out.excitation =
        std::sqrt(std::max(0.0, normal.eigenvalues()[0]) / static_cast<double>(n)) / rmsRate;
    if (out.excitation < params.minExcitation) {
        return fail("The hinge-axis movement of the " + name +
                    " does not determine its axis: excitation " + fixed(out.excitation, 3) +
                    " (at least " + fixed(params.minExcitation, 2) +
                    " needed; both segments must turn about more than the flexion axis)." + repeat);
    }
    if (out.relativeResidual > params.maxRelativeResidual) {
        return fail("The movement of the " + name + " does not fit a hinge: the residual is " +
                    fixed(100.0 * out.relativeResidual, 0) + "% of the rate (at most " +
                    fixed(100.0 * params.maxRelativeResidual, 0) +
                    "%); check that both nodes sit firmly on their segments." + repeat);
    }
    // The signs: the joint angle integrated over the phase stays on the side the joint flexes to.
    const double flexionSign = joint == Joint::KneeL || joint == Joint::KneeR ? -1.0 : 1.0;
    double bestScore = -INFINITY;
    for (const double s1 : {1.0, -1.0}) {
        for (const double s2 : {1.0, -1.0}) {
            double angle = 0.0;
            double sumSigned = 0.0;
            double sumAbs = 0.0;
            double lo = 0.0;
            double hi = 0.0;
            for (std::size_t k = 0; k < n; ++k) {
                angle += (s2 * g2[k].dot(best.j2) - s1 * g1[k].dot(best.j1)) * dtS;
                sumSigned += flexionSign * angle;
                sumAbs += std::abs(angle);
                lo = std::min(lo, angle);
                hi = std::max(hi, angle);
            }
            const double score = sumAbs > 0.0 ? sumSigned / sumAbs : -1.0;
            if (score > bestScore) {
                bestScore = score;
                out.axisInParentSensor = s1 * best.j1;
                out.axisInChildSensor = s2 * best.j2;
                out.flexionRangeRad = hi - lo;
            }
        }
    }
    if (out.flexionRangeRad < params.minFlexionRangeRad) {
        return fail("The " + name + " flexed by only " + fixed(radToDeg(out.flexionRangeRad), 0) +
                    " deg during its hinge-axis movement (at least " +
                    fixed(radToDeg(params.minFlexionRangeRad), 0) + " deg needed)." + repeat);
    }
    if (bestScore < 0.5) {
        return fail("The movement of the " + name +
                    " does not show which way the joint flexes (it should start straight and "
                    "flex from there)." +
                    repeat);
    }
    return out;
}

} // namespace rehab::motion
