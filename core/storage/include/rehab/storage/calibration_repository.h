// The node calibrations of the clinical data store: each node's calibration history, keyed by the
// node's key, of which the newest applies. Reached through Database::calibrations().
#pragma once

#include "rehab/motion/result.h"
#include "rehab/motion/sensor_calibration.h"
#include "rehab/storage/records.h"

#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

namespace rehab::storage {

namespace detail {
struct StoreContext;
}

/// Calibrations describe sensors, not patients: nothing here is audited.
class CalibrationRepository {
public:
    explicit CalibrationRepository(detail::StoreContext& context)
        : m_context(context) {}
    CalibrationRepository(const CalibrationRepository&) = delete;
    CalibrationRepository& operator=(const CalibrationRepository&) = delete;

    /// Stores a node's calibration (history is kept); returns its id. Refuses an empty node key.
    Result<std::int64_t> add(const motion::SensorCalibration& calibration);
    /// The newest calibration of the node (by calibratedAtUnixMs), if any.
    Result<std::optional<StoredCalibration>> latest(const QString& nodeKey);
    /// All of the node's calibrations, newest first.
    Result<std::vector<StoredCalibration>> history(const QString& nodeKey);
    Result<StoredCalibration> get(std::int64_t calibrationId);

private:
    detail::StoreContext& m_context;
};

} // namespace rehab::storage
