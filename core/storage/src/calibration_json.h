// The JSON text in which a node's SensorCalibration is stored (node_calibrations.data; the keys are
// documented in docs/data-model.md). JSON so that other tools can read it and a later version can
// add fields without a migration. Private to rehab_storage.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/motion/sensor_calibration.h"

#include <QString>

namespace rehab::storage::detail {

/// Everything but nodeKey and calibratedAtUnixMs, which are columns of their own.
QString calibrationToJson(const motion::SensorCalibration& calibration);
/// Fills everything but nodeKey and calibratedAtUnixMs; refuses malformed text.
Result<void> calibrationFromJson(const QString& json, motion::SensorCalibration& calibration);

} // namespace rehab::storage::detail
