// The accelerometer's jitter filter (the paper's §3.2 Step 1): a low-pass filter followed by a
// weighted-average filter. The low-pass is a second-order Butterworth section whose coefficients
// are derived from the cut-off in Hz and the sample rate (bilinear transform with pre-warping), so
// the same parameters mean the same thing at 50, 100 or 200 Hz; the weighted average is a short
// triangular window whose length is given in seconds. The paper also low-passes the magnetometer;
// the same filter serves it.
//
// Choice of the defaults: human segment movement has nearly all of its power below 6 Hz (gait and
// clinical range-of-motion exercises below 3 Hz), the node noise is white up to the Nyquist rate. A
// 15 Hz cut-off passes 5 Hz with 0.6 % attenuation and delays slow movement by sqrt(2) / (2 pi fc)
// = 15 ms; the 20 ms triangular average adds at most 10 ms more (half its span). Together they stay
// below 25 ms at every rate from 50 to 200 Hz (10, 19 and 22 ms at 50, 100 and 200 Hz), while the
// white-noise standard deviation drops to 0.77, 0.53 and 0.38 of its input.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>

namespace rehab::motion {

struct AccFilterParams {
    double sampleRateHz = 100.0;
    /// Cut-off (-3 dB) of the Butterworth low-pass; clamped below 0.45 * sampleRateHz.
    double cutoffHz = 15.0;
    /// Span of the triangular weighted average that follows it; its length in samples is
    /// round(averagingSpanS * sampleRateHz), at least 1 (no averaging) and at most kMaxTaps.
    double averagingSpanS = 0.02;
};

class AccFilter {
public:
    static constexpr std::size_t kMaxTaps = 16;

    explicit AccFilter(AccFilterParams params = {});

    /// Forgets the state; the next sample initialises the filter at rest on its value (no start-up
    /// transient).
    void reset();
    /// Filters one sample. A non-finite input is returned unchanged and leaves the state untouched.
    /// Does not allocate.
    Eigen::Vector3d update(const Eigen::Vector3d& value);

    /// The cut-off actually used (after clamping), Hz.
    double cutoffHz() const { return m_cutoffHz; }
    std::size_t averagingTaps() const { return m_taps; }
    /// Delay of slow signals through the whole chain, seconds: the group delay of the low-pass at
    /// 0 Hz (about sqrt(2) / (2 pi fc) well below Nyquist, less near it) plus half the averaging
    /// span.
    double nominalDelayS() const;
    const AccFilterParams& params() const { return m_params; }

private:
    AccFilterParams m_params;
    double m_cutoffHz = 0.0;
    // Butterworth biquad, transposed direct form II, one state pair per axis.
    double m_b0 = 1.0, m_b1 = 0.0, m_b2 = 0.0, m_a1 = 0.0, m_a2 = 0.0;
    Eigen::Vector3d m_z1 = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_z2 = Eigen::Vector3d::Zero();
    // Triangular weighted average over the last m_taps low-pass outputs.
    std::size_t m_taps = 1;
    std::array<double, kMaxTaps> m_weights{};
    std::array<Eigen::Vector3d, kMaxTaps> m_history{};
    std::size_t m_next = 0;
    bool m_initialised = false;
};

} // namespace rehab::motion
