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

/// Which quantity a vector is, for the message (each text a whole sentence for the translators).
enum class LimitQuantity { AngularRate, Acceleration, MagneticField };

std::optional<Error> checkVector(const Eigen::Vector3d& v, double limit, LimitQuantity quantity) {
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(v[i]) || std::abs(v[i]) > limit * kFullScaleMargin) {
            const char axis = "xyz"[i];
            switch (quantity) {
            case LimitQuantity::AngularRate:
                return makeError(
                    ErrorCode::InvalidInput,
                    REHAB_TR_NOOP("rehab::motion",
                                  "the angular rate gyr_%1 = %2 lies outside the "
                                  "sensor's full scale (+-2000 deg/s = +-34.9 rad/s)."),
                    axis, number(v[i]));
            case LimitQuantity::Acceleration:
                return makeError(ErrorCode::InvalidInput,
                                 REHAB_TR_NOOP("rehab::motion",
                                               "the acceleration acc_%1 = %2 lies outside the "
                                               "sensor's full scale (+-16 g = +-156.9 m/s^2)."),
                                 axis, number(v[i]));
            case LimitQuantity::MagneticField:
                return makeError(ErrorCode::InvalidInput,
                                 REHAB_TR_NOOP("rehab::motion",
                                               "the magnetic field mag_%1 = %2 lies outside the "
                                               "sensor's full scale (+-4912 uT)."),
                                 axis, number(v[i]));
            }
        }
    }
    return std::nullopt;
}

} // namespace

std::optional<Error> checkSampleRate(double rateHz) {
    if (!std::isfinite(rateHz) || rateHz < kMinSampleRateHz || rateHz > kMaxSampleRateHz) {
        return makeError(ErrorCode::InvalidInput,
                         REHAB_TR_NOOP("rehab::motion",
                                       "the sampling rate %1 Hz is outside %2-%3 Hz, the rates an "
                                       "inertial node delivers."),
                         number(rateHz), number(kMinSampleRateHz), number(kMaxSampleRateHz));
    }
    return std::nullopt;
}

std::optional<Error> checkTime(double timeS) {
    if (!std::isfinite(timeS) || std::abs(timeS) > kMaxAbsTimeS) {
        return makeError(ErrorCode::InvalidInput,
                         REHAB_TR_NOOP("rehab::motion",
                                       "the time %1 s is not a finite session time (at most %2 s "
                                       "from zero)."),
                         number(timeS), number(kMaxAbsTimeS));
    }
    return std::nullopt;
}

std::optional<Error> checkSampleValues(const ImuSample& sample) {
    if (auto bad = checkTime(sample.timeS)) {
        return bad;
    }
    if (auto bad =
            checkVector(sample.gyrRadPerS, kGyrFullScaleRadPerS, LimitQuantity::AngularRate)) {
        return bad;
    }
    if (auto bad =
            checkVector(sample.accMPerS2, kAccFullScaleMPerS2, LimitQuantity::Acceleration)) {
        return bad;
    }
    return checkVector(sample.magMicroT, kMagFullScaleMicroT, LimitQuantity::MagneticField);
}

} // namespace rehab::motion::limits
