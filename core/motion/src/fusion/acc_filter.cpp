// The accelerometer jitter filter: Butterworth low-pass, then a triangular weighted average.
#include "rehab/motion/acc_filter.h"

#include "rehab/motion/units.h"

#include <algorithm>
#include <cmath>

namespace rehab::motion {

AccFilter::AccFilter(AccFilterParams params)
    : m_params(params) {
    const double rateHz = std::max(m_params.sampleRateHz, 1e-9);
    m_cutoffHz = std::clamp(m_params.cutoffHz, 1e-6 * rateHz, 0.45 * rateHz);
    // Second-order Butterworth by the bilinear transform, the cut-off pre-warped so that the -3 dB
    // point lands on cutoffHz at any rate.
    const double k = std::tan(kPi * m_cutoffHz / rateHz);
    const double k2 = k * k;
    const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * k + k2);
    m_b0 = k2 * norm;
    m_b1 = 2.0 * m_b0;
    m_b2 = m_b0;
    m_a1 = 2.0 * (k2 - 1.0) * norm;
    m_a2 = (1.0 - std::numbers::sqrt2 * k + k2) * norm;

    const double taps = std::round(std::max(m_params.averagingSpanS, 0.0) * rateHz);
    m_taps = std::clamp<std::size_t>(static_cast<std::size_t>(taps), 1, kMaxTaps);
    // Triangular weights 1, 2, ..., 2, 1 (symmetric, so the delay is exactly (taps - 1) / 2).
    double sum = 0.0;
    for (std::size_t i = 0; i < m_taps; ++i) {
        m_weights[i] = static_cast<double>(std::min(i + 1, m_taps - i));
        sum += m_weights[i];
    }
    for (std::size_t i = 0; i < m_taps; ++i) {
        m_weights[i] /= sum;
    }
    reset();
}

void AccFilter::reset() {
    m_z1.setZero();
    m_z2.setZero();
    m_history.fill(Eigen::Vector3d::Zero());
    m_next = 0;
    m_initialised = false;
}

double AccFilter::nominalDelayS() const {
    // Group delay of B(z) / A(z) at z = 1, in samples: sum(k b_k) / sum(b_k) - sum(k a_k) /
    // sum(a_k).
    const double biquadSamples =
        (m_b1 + 2.0 * m_b2) / (m_b0 + m_b1 + m_b2) - (m_a1 + 2.0 * m_a2) / (1.0 + m_a1 + m_a2);
    const double averageSamples = 0.5 * static_cast<double>(m_taps - 1);
    return (biquadSamples + averageSamples) / m_params.sampleRateHz;
}

Eigen::Vector3d AccFilter::update(const Eigen::Vector3d& value) {
    if (!value.allFinite()) {
        return value;
    }
    if (!m_initialised) {
        // The steady state of the biquad for a constant input (unit gain at DC).
        m_z2 = (m_b2 - m_a2) * value;
        m_z1 = (m_b1 - m_a1) * value + m_z2;
        m_history.fill(value);
        m_initialised = true;
    }
    const Eigen::Vector3d lowPassed = m_b0 * value + m_z1;
    m_z1 = m_b1 * value - m_a1 * lowPassed + m_z2;
    m_z2 = m_b2 * value - m_a2 * lowPassed;

    m_history[m_next] = lowPassed;
    m_next = (m_next + 1) % m_taps;
    Eigen::Vector3d averaged = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < m_taps; ++i) {
        averaged += m_weights[i] * m_history[(m_next + i) % m_taps];
    }
    return averaged;
}

} // namespace rehab::motion
