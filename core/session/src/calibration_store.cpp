// The nodes' stored sensor calibrations (calibration_store.h).
#include "rehab/session/calibration_store.h"

#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"

namespace rehab::session {

Result<std::optional<StoredCalibration>> CalibrationStore::latest(const QString& nodeKey) const {
    return m_database->calibrations().latest(nodeKey);
}

Result<std::int64_t> CalibrationStore::add(const motion::SensorCalibration& calibration) const {
    return m_database->calibrations().add(calibration);
}

std::vector<motion::SensorCalibration>
CalibrationStore::latestOfNodes(const SensorSource& source, QStringList* problems) const {
    std::vector<motion::SensorCalibration> calibrations;
    for (const auto& node : source.nodes()) {
        const QString key = SessionController::nodeKeyOf(source, node.nodeId);
        auto stored = latest(key);
        if (!stored) {
            if (problems != nullptr) {
                *problems << QStringLiteral("%1: %2").arg(
                    key, QString::fromStdString(stored.error().message));
            }
            continue;
        }
        if (stored->has_value()) {
            calibrations.push_back((*stored)->calibration);
        }
    }
    return calibrations;
}

} // namespace rehab::session
