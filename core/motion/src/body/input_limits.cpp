// The plausible ranges of input_limits.h, with the message a user reads.
#include "rehab/motion/input_limits.h"

#include <array>
#include <cmath>
#include <cstdio>

namespace rehab::motion::limits {
namespace {

std::string number(double value) {
    std::array<char, 40> buffer{};
    std::snprintf(buffer.data(), buffer.size(), "%.6g", value);
    return buffer.data();
}

std::optional<std::string> checkVector(const Eigen::Vector3d& v, double limit, const char* what,
                                       const char* fullScale) {
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(v[i]) || std::abs(v[i]) > limit * kFullScaleMargin) {
            return std::string(what) + "xyz"[i] + " = " + number(v[i]) +
                   " lies outside the sensor's full scale (" + fullScale + ").";
        }
    }
    return std::nullopt;
}

} // namespace

std::optional<std::string> checkSampleRate(double rateHz) {
    if (!std::isfinite(rateHz) || rateHz < kMinSampleRateHz || rateHz > kMaxSampleRateHz) {
        return "the sampling rate " + number(rateHz) + " Hz is outside " +
               number(kMinSampleRateHz) + "-" + number(kMaxSampleRateHz) +
               " Hz, the rates an inertial node delivers.";
    }
    return std::nullopt;
}

std::optional<std::string> checkTime(double timeS) {
    if (!std::isfinite(timeS) || std::abs(timeS) > kMaxAbsTimeS) {
        return "the time " + number(timeS) + " s is not a finite session time (at most " +
               number(kMaxAbsTimeS) + " s from zero).";
    }
    return std::nullopt;
}

std::optional<std::string> checkSampleValues(const ImuSample& sample) {
    if (auto bad = checkTime(sample.timeS)) {
        return bad;
    }
    if (auto bad = checkVector(sample.gyrRadPerS, kGyrFullScaleRadPerS, "the angular rate gyr_",
                               "+-2000 deg/s = +-34.9 rad/s")) {
        return bad;
    }
    if (auto bad = checkVector(sample.accMPerS2, kAccFullScaleMPerS2, "the acceleration acc_",
                               "+-16 g = +-156.9 m/s^2")) {
        return bad;
    }
    return checkVector(sample.magMicroT, kMagFullScaleMicroT, "the magnetic field mag_",
                       "+-4912 uT");
}

} // namespace rehab::motion::limits
