// The raw recording (raw_recording_data.h) read from and written to the raw CSV format of
// docs/formats.md (issue 3, with the calibration phases and the mounting line of issue 5). Reading
// checks everything a user's file can get wrong and says where: the line number and what is wrong
// with it.
#pragma once

#include "rehab/motion/raw_recording_data.h"
#include "rehab/motion/result.h"

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace rehab::motion {

/// The version this code reads and writes (`# rehabmotion-raw 1`).
inline constexpr int kRawFormatVersion = 1;

/// Reads a raw recording. Unknown header lines are kept in otherHeaderLines; anything malformed
/// (a missing or unknown version line, no rate, a node line that does not parse, an unknown
/// segment, missing columns, text or NaN in a number, an undeclared node, rows out of time order, a
/// node without samples, a phase outside the recording or with t1 <= t0) is refused with the line
/// number and what is wrong; so is anything outside the plausible ranges of input_limits.h (rate,
/// sample values beyond the sensor's full scale, times, line and file size, node count).
Result<RawRecording> readRawCsv(std::istream& in);
Result<RawRecording> readRawCsvFile(const std::string& path);

/// Writes the recording in the raw format (header, column line, one row per sample). Numbers are
/// written with fixed precision well below sensor noise: time 1 us, gyroscope 1e-7 rad/s,
/// accelerometer 1e-6 m/s^2, magnetometer 1e-5 uT.
/// The `# phase ...` header line of a phase, without the line end.
std::string rawPhaseLine(const RawPhase& phase);
void writeRawCsv(std::ostream& out, const RawRecording& recording);
Result<void> writeRawCsvFile(const std::string& path, const RawRecording& recording);

} // namespace rehab::motion
