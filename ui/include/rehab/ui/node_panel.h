// The "Sensors" dock: the nodes of the sensor source in a table (NodeStatusModel) and a button that
// starts the magnetometer calibration of the selected node. It refreshes from the source's status
// snapshot when the source says something changed, at most a few times per second.
#pragma once

#include "rehab/ui/node_status_model.h"

#include <QDockWidget>
#include <QTimer>

QT_BEGIN_NAMESPACE
class QPushButton;
class QTableView;
QT_END_NAMESPACE

namespace rehab::ui {

class NodePanel : public QDockWidget {
    Q_OBJECT
public:
    /// The source and database must outlive the panel.
    NodePanel(const session::SensorSource& source, session::CalibrationStore calibrations,
              NodeKeyFunction nodeKey, QWidget* parent = nullptr);

    NodeStatusModel* model() const { return m_model; }
    // Object names the tests find these parts by (findChild); keep them stable:
    // - "nodePanelTable" (QTableView)
    // - "nodePanelCalibrateButton" (QPushButton)

    /// Selects the node's row; false if the source has no such node.
    bool selectNode(motion::NodeId nodeId);

public Q_SLOTS:
    /// Re-reads the "Last calibrated" column (after a calibration was stored).
    void reloadCalibrations();

Q_SIGNALS:
    /// The user asked to calibrate the magnetometer of this node.
    void magCalibrationRequested(rehab::motion::NodeId nodeId, const QString& nodeKey,
                                 const QString& nodeLabel);

private:
    void requestCalibration();
    void updateButton();

    NodeStatusModel* m_model = nullptr;
    QTableView* m_table = nullptr;
    QPushButton* m_calibrateButton = nullptr;
    QTimer m_refreshTimer;
    bool m_statusDirty = true;
};

} // namespace rehab::ui
