// The nodes' stored sensor calibrations as the UI reaches them: the latest record of a node (the
// "last calibrated" column, the calibration a dialog starts from) and a new record (a fitted
// magnetometer, a gyroscope bias). Single-row reads and writes, quick enough for the GUI thread.
// A small handle on the database: copy it freely; the database must outlive every copy.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/motion/sensor_calibration.h"
#include "rehab/session/records.h"
#include "rehab/session/source_types.h"

#include <QString>
#include <QStringList>
#include <cstdint>
#include <optional>
#include <vector>

namespace rehab::storage {
class Database;
}

namespace rehab::session {

class CalibrationStore {
public:
    explicit CalibrationStore(storage::Database& database)
        : m_database(&database) {}

    /// The node's newest stored calibration; nullopt when it has none.
    Result<std::optional<StoredCalibration>> latest(const QString& nodeKey) const;
    /// Stores a new calibration record (history is kept); returns its id.
    Result<std::int64_t> add(const motion::SensorCalibration& calibration) const;
    /// The newest stored calibration of every node of `source` that has one, keyed by
    /// SessionController::nodeKeyOf; a node whose record cannot be read is left out and named in
    /// `problems` (when given).
    std::vector<motion::SensorCalibration> latestOfNodes(const SensorSource& source,
                                                         QStringList* problems = nullptr) const;

private:
    storage::Database* m_database;
};

} // namespace rehab::session
