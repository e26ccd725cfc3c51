// The node table of the "Sensors" dock.
#include "rehab/ui/node_status_model.h"

#include <QColor>
#include <QLocale>

namespace rehab::ui {

NodeStatusModel::NodeStatusModel(const session::SensorSource& source,
                                 session::CalibrationStore calibrations, NodeKeyFunction nodeKey,
                                 QObject* parent)
    : QAbstractTableModel(parent)
    , m_source(source)
    , m_calibrations(calibrations)
    , m_nodeKey(std::move(nodeKey)) {
    for (const auto& node : m_source.nodes()) {
        Row row;
        row.node = node;
        row.key = m_nodeKey(node);
        m_rows.push_back(std::move(row));
    }
    refresh();
    reloadCalibrations();
}

void NodeStatusModel::setNodes(const std::vector<session::NodeDescriptor>& nodes) {
    beginResetModel();
    m_rows.clear();
    for (const auto& node : nodes) {
        Row row;
        row.node = node;
        row.key = m_nodeKey(node);
        m_rows.push_back(std::move(row));
    }
    endResetModel();
    refresh();
    reloadCalibrations();
}

void NodeStatusModel::setPostureCalibrationTimes(CalibratedAtFunction postureCalibratedAt) {
    m_postureCalibratedAt = std::move(postureCalibratedAt);
    reloadCalibrations();
}

void NodeStatusModel::followCalibrationsOf(session::SessionController& controller) {
    setPostureCalibrationTimes(
        [&controller](const QString& key) { return controller.mountingCalibratedAtUnixMs(key); });
    connect(&controller, &session::SessionController::calibrationChanged, this,
            &NodeStatusModel::reloadCalibrations);
}

const session::NodeDescriptor& NodeStatusModel::nodeAt(int row) const {
    return m_rows.at(static_cast<std::size_t>(row)).node;
}

int NodeStatusModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int NodeStatusModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant NodeStatusModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return {};
    }
    switch (section) {
    case NodeColumn:
        return tr("Node");
    case SegmentColumn:
        return tr("Segment");
    case LinkColumn:
        return tr("Link");
    case LossColumn:
        return tr("Packet loss");
    case BatteryColumn:
        return tr("Battery");
    case CalibratedColumn:
        return tr("Last calibrated");
    case RssiColumn:
        return tr("Signal");
    default:
        return {};
    }
}

QVariant NodeStatusModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount() || index.column() >= ColumnCount) {
        return {};
    }
    const Row& row = m_rows[static_cast<std::size_t>(index.row())];
    if (role == Qt::TextAlignmentRole) {
        return index.column() == LossColumn || index.column() == BatteryColumn ||
                       index.column() == RssiColumn
                   ? QVariant(Qt::AlignRight | Qt::AlignVCenter)
                   : QVariant();
    }
    if (role == Qt::ForegroundRole && index.column() == LinkColumn && row.status &&
        (row.status->state == session::NodeLinkState::Lost ||
         row.status->state == session::NodeLinkState::Disconnected)) {
        return QColor(0xb0, 0x00, 0x20);
    }
    if (role != Qt::DisplayRole) {
        return {};
    }
    const QString unknown = tr("–");
    switch (index.column()) {
    case NodeColumn:
        return row.node.label.isEmpty() ? QString::number(row.node.nodeId) : row.node.label;
    case SegmentColumn: {
        if (!row.node.assigned) {
            return tr("not assigned");
        }
        const std::string_view name = motion::segmentName(row.node.segment);
        return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
    }
    case LinkColumn:
        return row.status ? session::linkStateName(row.status->state) : unknown;
    case LossColumn:
        return row.status
                   ? tr("%1 %").arg(QLocale().toString(100.0 * row.status->lossFraction, 'f', 1))
                   : unknown;
    case BatteryColumn:
        return row.status && row.status->batteryPercent >= 0
                   ? tr("%1 %").arg(row.status->batteryPercent)
                   : unknown;
    case RssiColumn:
        return row.status && row.status->rssiDbm != 0 ? tr("%1 dBm").arg(row.status->rssiDbm)
                                                      : unknown;
    case CalibratedColumn:
        if (row.calibrationUnreadable) {
            return tr("unreadable");
        }
        return row.calibratedAtUtc
                   ? row.calibratedAtUtc->toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"))
                   : tr("never");
    default:
        return {};
    }
}

motion::NodeId NodeStatusModel::nodeIdAt(int row) const {
    return m_rows.at(static_cast<std::size_t>(row)).node.nodeId;
}

QString NodeStatusModel::nodeKeyAt(int row) const {
    return m_rows.at(static_cast<std::size_t>(row)).key;
}

QString NodeStatusModel::nodeLabelAt(int row) const {
    return m_rows.at(static_cast<std::size_t>(row)).node.label;
}

int NodeStatusModel::rowOfNode(motion::NodeId nodeId) const {
    for (std::size_t i = 0; i < m_rows.size(); ++i) {
        if (m_rows[i].node.nodeId == nodeId) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

void NodeStatusModel::refresh() {
    const session::NodeStatusList snapshot = m_source.nodeStatus();
    for (Row& row : m_rows) {
        row.status.reset();
        for (const auto& status : snapshot) {
            if (status.nodeId == row.node.nodeId) {
                row.status = status;
                break;
            }
        }
    }
    if (!m_rows.empty()) {
        Q_EMIT dataChanged(index(0, LinkColumn), index(rowCount() - 1, RssiColumn));
    }
}

void NodeStatusModel::reloadCalibrations() {
    for (Row& row : m_rows) {
        row.calibratedAtUtc.reset();
        row.calibrationUnreadable = false;
        if (m_postureCalibratedAt) {
            if (const auto atMs = m_postureCalibratedAt(row.key)) {
                row.calibratedAtUtc = QDateTime::fromMSecsSinceEpoch(*atMs, Qt::UTC);
            }
        }
        const auto latest = m_calibrations.latest(row.key);
        if (!latest) {
            row.calibrationUnreadable = !row.calibratedAtUtc;
            continue;
        }
        if (latest->has_value()) {
            const auto& stored = **latest;
            // The time the calibration was made; records without one fall back to when stored.
            const QDateTime storedAt =
                stored.calibration.calibratedAtUnixMs > 0
                    ? QDateTime::fromMSecsSinceEpoch(stored.calibration.calibratedAtUnixMs, Qt::UTC)
                    : stored.storedAtUtc;
            if (!row.calibratedAtUtc || storedAt > *row.calibratedAtUtc) {
                row.calibratedAtUtc = storedAt;
            }
        }
    }
    if (!m_rows.empty()) {
        Q_EMIT dataChanged(index(0, CalibratedColumn), index(rowCount() - 1, CalibratedColumn));
    }
}

} // namespace rehab::ui
