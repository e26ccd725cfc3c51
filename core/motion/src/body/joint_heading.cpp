// Neutral-pose heading alignment and the hinge heading correction of Laidig, Schauer & Seel 2017
// (see the header).
#include "rehab/motion/joint_heading.h"

#include <algorithm>
#include <cmath>

namespace rehab::motion {
namespace {

/// The exponential window's weight of the older sum after dtS.
double decayOver(double dtS, double windowS) {
    if (!(dtS > 0.0) || !std::isfinite(dtS)) {
        return 1.0;
    }
    return std::exp(-dtS / windowS);
}

} // namespace

Eigen::Quaterniond headingRotation(double headingRad) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(headingRad, Eigen::Vector3d::UnitZ()));
}

bool hasAlignableHingeAxis(Joint joint) {
    switch (joint) {
    case Joint::ElbowL:
    case Joint::ElbowR:
    case Joint::KneeL:
    case Joint::KneeR:
    case Joint::AnkleL:
    case Joint::AnkleR:
        return true;
    default:
        return false;
    }
}

HingeHeadingTerms hingeHeadingTerms(const Eigen::Quaterniond& qWorldFromParent,
                                    const Eigen::Quaterniond& qWorldFromChild,
                                    const Eigen::Vector3d& axisInParent,
                                    const Eigen::Vector3d& axisInChild) {
    const Eigen::Vector3d a = qWorldFromParent * axisInParent;
    const Eigen::Vector3d b = qWorldFromChild * axisInChild;
    HingeHeadingTerms t;
    t.sinTerm = a.y() * b.x() - a.x() * b.y();
    t.cosTerm = a.x() * b.x() + a.y() * b.y();
    if (!std::isfinite(t.sinTerm) || !std::isfinite(t.cosTerm)) {
        t = {};
    }
    return t;
}

HingeHeadingCorrector::HingeHeadingCorrector(HingeHeadingParams params)
    : m_params(params) {
    m_params.windowS = std::max(m_params.windowS, 1e-3);
    reset();
}

void HingeHeadingCorrector::reset() {
    m_sin = 0.0;
    m_cos = 0.0;
    m_offsetRad = 0.0;
}

double HingeHeadingCorrector::update(const Eigen::Quaterniond& qWorldFromParent,
                                     const Eigen::Quaterniond& qWorldFromChild, double dtS) {
    const double decay = decayOver(dtS, m_params.windowS);
    const double weightS = std::isfinite(dtS) && dtS > 0.0 ? dtS : 0.0;
    const HingeHeadingTerms t = hingeHeadingTerms(qWorldFromParent, qWorldFromChild);
    m_sin = decay * m_sin + weightS * t.sinTerm;
    m_cos = decay * m_cos + weightS * t.cosTerm;
    // The prior: a constant share of a full window's weight towards zero offset.
    const double prior = m_params.priorShare * m_params.windowS;
    m_offsetRad = std::atan2(m_sin, m_cos + prior);
    return m_offsetRad;
}

std::vector<double> hingeHeadingOffsets(std::span<const double> timesS,
                                        std::span<const Eigen::Quaterniond> qWorldFromParent,
                                        std::span<const Eigen::Quaterniond> qWorldFromChild,
                                        const HingeHeadingParams& params) {
    const std::size_t n =
        std::min({timesS.size(), qWorldFromParent.size(), qWorldFromChild.size()});
    const double windowS = std::max(params.windowS, 1e-3);
    std::vector<HingeHeadingTerms> terms(n);
    std::vector<double> weightS(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
        terms[k] = hingeHeadingTerms(qWorldFromParent[k], qWorldFromChild[k]);
        // Each sample weighs its share of time, so that the window is in seconds, not samples.
        const double before = k > 0 ? timesS[k] - timesS[k - 1] : 0.0;
        const double after = k + 1 < n ? timesS[k + 1] - timesS[k] : 0.0;
        const double w = 0.5 * (before + after);
        weightS[k] = std::isfinite(w) && w > 0.0 ? w : 0.0;
    }
    // Forward sums including frame k, backward sums excluding it.
    std::vector<double> forwardSin(n, 0.0);
    std::vector<double> forwardCos(n, 0.0);
    double s = 0.0;
    double c = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const double decay = k > 0 ? decayOver(timesS[k] - timesS[k - 1], windowS) : 1.0;
        s = decay * s + weightS[k] * terms[k].sinTerm;
        c = decay * c + weightS[k] * terms[k].cosTerm;
        forwardSin[k] = s;
        forwardCos[k] = c;
    }
    std::vector<double> offsets(n, 0.0);
    const double prior = params.priorShare * windowS;
    s = 0.0;
    c = 0.0;
    for (std::size_t k = n; k-- > 0;) {
        if (k + 1 < n) {
            const double decay = decayOver(timesS[k + 1] - timesS[k], windowS);
            s = decay * (s + weightS[k + 1] * terms[k + 1].sinTerm);
            c = decay * (c + weightS[k + 1] * terms[k + 1].cosTerm);
        }
        offsets[k] = std::atan2(forwardSin[k] + s, forwardCos[k] + c + prior);
    }
    return offsets;
}

} // namespace rehab::motion
