// The plausible range of everything a recording brings in from outside (a raw CSV file, a stored
// session replayed, a node packet, a stored calibration): sampling rate, sample values, times,
// sizes. One table, used by every reader, so that a file refused at import is refused on replay
// too, and nothing out of range reaches the buffers that the rate or the duration sizes
// (docs/reliability.md, "Input limits").
#pragma once

#include "rehab/motion/imu_sample.h"
#include "rehab/motion/result.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace rehab::motion::limits {

/// Sampling rates a node of the paper's class delivers (the MPU-9150 runs its output up to 1 kHz;
/// the protocol offers 50-200 Hz) with room on both sides. Below 10 Hz no joint motion is
/// resolved; above 2000 Hz the rate only sizes buffers.
inline constexpr double kMinSampleRateHz = 10.0;
inline constexpr double kMaxSampleRateHz = 2000.0;

/// Full scales of the MPU-9150-class sensors of the paper (InvenSense PS-MPU-9150A-00):
/// gyroscope +-2000 deg/s, accelerometer +-16 g (g = 9.80665 m/s^2). Magnetometer +-4912 uT, the
/// full scale of the AK8963 of the MPU-9250 (0.15 uT per count, 16 bit); it also covers the
/// +-1229 uT of the MPU-9150's own AK8975.
inline constexpr double kGyrFullScaleRadPerS = 2000.0 * 3.14159265358979323846 / 180.0;
inline constexpr double kAccFullScaleMPerS2 = 16.0 * 9.80665;
inline constexpr double kMagFullScaleMicroT = 4912.0;
/// A stored or exported sample is calibrated (bias and scale removed), so a saturated reading may
/// lie a little past the full scale; 10 % covers every bias and scale error a calibration accepts.
inline constexpr double kFullScaleMargin = 1.1;

/// Times: finite, at most this far from zero (about 115 days: a session clock, not a calendar),
/// and a recording spans at most a day.
inline constexpr double kMaxAbsTimeS = 1.0e7;
inline constexpr double kMaxDurationS = 24.0 * 3600.0;

/// Text inputs: the longest line (a raw CSV row is about 100 bytes) and the largest file (1 GiB,
/// about 10 million rows: 1.6 hours of a 17-node suit at 100 Hz, and about 0.9 GB once read).
inline constexpr std::size_t kMaxLineBytes = 4096;
inline constexpr std::uint64_t kMaxFileBytes = std::uint64_t{1} << 30;
/// Nodes of one recording (a full-body suit has 17; sinks with sub-nodes stay below 64).
inline constexpr std::size_t kMaxNodes = 64;

/// Errors (InvalidInput) without a location (the caller adds its line number or field, nesting
/// this one): empty when plausible.
std::optional<Error> checkSampleRate(double rateHz);
std::optional<Error> checkTime(double timeS);
std::optional<Error> checkSampleValues(const ImuSample& sample);

} // namespace rehab::motion::limits
