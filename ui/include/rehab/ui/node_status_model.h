// The table behind the "Sensors" dock: one row per node of the sensor source with its body segment,
// link state, packet loss, battery and when it was last calibrated (the newer of its stored sensor
// calibration and, where given, this run's posture calibration). The model only holds values:
// refresh() copies the source's status snapshot, reloadCalibrations() asks the database; views
// never reach into the source or the database themselves.
#pragma once

#include "rehab/session/calibration_store.h"
#include "rehab/session/session_controller.h"
#include "rehab/session/source_types.h"

#include <QAbstractTableModel>
#include <QDateTime>
#include <functional>
#include <optional>
#include <vector>

namespace rehab::ui {

/// The stable key under which a node's calibrations are stored (e.g. "sim-3").
using NodeKeyFunction = std::function<QString(const session::NodeDescriptor&)>;
/// When a node (by key) was last given a posture calibration (ms since the epoch), if it was.
using CalibratedAtFunction = std::function<std::optional<qint64>(const QString& nodeKey)>;

class NodeStatusModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column {
        NodeColumn,
        SegmentColumn,
        LinkColumn,
        LossColumn,
        BatteryColumn,
        CalibratedColumn,
        RssiColumn, ///< signal strength, dBm
        ColumnCount
    };

    /// The source and the calibrations' database must outlive the model.
    NodeStatusModel(const session::SensorSource& source, session::CalibrationStore calibrations,
                    NodeKeyFunction nodeKey, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

    motion::NodeId nodeIdAt(int row) const;
    QString nodeKeyAt(int row) const;
    QString nodeLabelAt(int row) const;
    /// The row of a node, -1 if the source has no such node.
    int rowOfNode(motion::NodeId nodeId) const;
    const session::NodeDescriptor& nodeAt(int row) const;

    /// Replaces the rows by these nodes (the source's nodes with a setup applied; unassigned ones
    /// show "not assigned"), keeping their status and calibration columns current.
    void setNodes(const std::vector<session::NodeDescriptor>& nodes);
    /// Where the posture calibrations' times come from; "Last calibrated" shows the newer of the
    /// two. Reloads.
    void setPostureCalibrationTimes(CalibratedAtFunction postureCalibratedAt);
    /// "Last calibrated" from this controller's posture calibrations too, reloaded whenever it
    /// calibrates a node (its calibrationChanged signal). The controller must outlive the model.
    void followCalibrationsOf(session::SessionController& controller);

public Q_SLOTS:
    /// Copies the source's node status snapshot into the rows (link, loss, battery columns).
    void refresh();
    /// Reads each node's latest calibration from the database ("Last calibrated" column).
    void reloadCalibrations();

private:
    struct Row {
        session::NodeDescriptor node;
        QString key;
        std::optional<session::NodeStatus> status;
        std::optional<QDateTime> calibratedAtUtc;
        bool calibrationUnreadable = false;
    };

    const session::SensorSource& m_source;
    session::CalibrationStore m_calibrations;
    NodeKeyFunction m_nodeKey;
    CalibratedAtFunction m_postureCalibratedAt;
    std::vector<Row> m_rows;
};

} // namespace rehab::ui
