// The compact encoding of recorded series in blobs (docs/data-model.md, "Chunk blobs"): raw samples
// of one node, or one joint angle, over at most a second or so. Private to rehab_storage.
#pragma once

#include "rehab/motion/imu_sample.h"
#include "rehab/motion/result.h"

#include <QByteArray>
#include <span>
#include <vector>

namespace rehab::storage::detail {

/// The first byte of every chunk blob. Format 1 (float32 angles, columns as raw float bits) is
/// still decoded; format 2 is written. A reader refuses other values.
inline constexpr char kChunkFormatV1 = 1;
inline constexpr char kChunkFormatVersion = 2;

/// Joint angles are stored as whole multiples of this step (0.01 deg): far below their accuracy of
/// about 0.5-1 deg, so the rounding (at most half a step) is lost in the measurement's own error.
inline constexpr double kAngleStepDeg = 0.01;

/// Encodes samples (times ascending, at least startTimeS, within ~71 minutes of it). Lossless for
/// the float32 values of every axis; times to the microsecond.
QByteArray encodeSampleChunk(std::span<const motion::ImuSample> samples, double startTimeS);
/// Appends the decoded samples (tagged with nodeId) to `out`; refuses a malformed blob and then
/// leaves `out` as it was.
Result<void> decodeSampleChunk(const QByteArray& blob, double startTimeS, motion::NodeId nodeId,
                               std::vector<motion::NodeSample>& out);

/// Encodes one angle's values (degrees) at the given times (ascending, at least startTimeS), the
/// values rounded to kAngleStepDeg; a value that is not finite is decoded as NaN.
QByteArray encodeAngleChunk(std::span<const double> timeS, std::span<const double> valuesDeg,
                            double startTimeS);
/// Appends the decoded times and values; refuses a malformed blob and then leaves both as they
/// were.
Result<void> decodeAngleChunk(const QByteArray& blob, double startTimeS, std::vector<double>& timeS,
                              std::vector<double>& valuesDeg);

} // namespace rehab::storage::detail
