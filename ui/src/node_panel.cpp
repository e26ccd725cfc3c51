// The "Sensors" dock.
#include "rehab/ui/node_panel.h"

#include <QHeaderView>
#include <QItemSelectionModel>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

namespace rehab::ui {
namespace {

// The status columns change a few times per second at most that a user can read; refreshing at
// this rate keeps the table calm however often the source signals.
constexpr int kRefreshIntervalMs = 250;

} // namespace

NodePanel::NodePanel(const session::SensorSource& source, session::CalibrationStore calibrations,
                     NodeKeyFunction nodeKey, QWidget* parent)
    : QDockWidget(tr("Sensors"), parent) {
    setObjectName(QStringLiteral("sensorsDock"));
    m_model = new NodeStatusModel(source, calibrations, std::move(nodeKey), this);

    auto* content = new QWidget(this);
    auto* layout = new QVBoxLayout(content);
    m_table = new QTableView(content);
    m_table->setObjectName(QStringLiteral("nodePanelTable"));
    m_table->setModel(m_model);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    // Fifteen short rows: sizing the columns to their contents is cheap; a narrow dock scrolls.
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    layout->addWidget(m_table, 1);

    m_calibrateButton = new QPushButton(tr("Calibrate magnetometer..."), content);
    m_calibrateButton->setObjectName(QStringLiteral("nodePanelCalibrateButton"));
    m_calibrateButton->setToolTip(
        tr("Collect magnetometer readings while the selected node is turned in all directions, "
           "and fit its hard- and soft-iron correction"));
    layout->addWidget(m_calibrateButton, 0, Qt::AlignLeft);
    setWidget(content);

    connect(m_calibrateButton, &QPushButton::clicked, this, &NodePanel::requestCalibration);
    connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &NodePanel::updateButton);
    connect(&source, &session::SensorSource::nodeStatusChanged, this,
            [this] { m_statusDirty = true; });
    m_refreshTimer.setInterval(kRefreshIntervalMs);
    connect(&m_refreshTimer, &QTimer::timeout, this, [this] {
        if (m_statusDirty) {
            m_statusDirty = false;
            m_model->refresh();
        }
    });
    m_refreshTimer.start();
    updateButton();
}

bool NodePanel::selectNode(motion::NodeId nodeId) {
    const int row = m_model->rowOfNode(nodeId);
    if (row < 0) {
        return false;
    }
    m_table->selectRow(row);
    return true;
}

void NodePanel::reloadCalibrations() {
    m_model->reloadCalibrations();
}

void NodePanel::requestCalibration() {
    const auto rows = m_table->selectionModel()->selectedRows();
    if (rows.isEmpty()) {
        return;
    }
    const int row = rows.front().row();
    Q_EMIT magCalibrationRequested(m_model->nodeIdAt(row), m_model->nodeKeyAt(row),
                                   m_model->nodeLabelAt(row));
}

void NodePanel::updateButton() {
    m_calibrateButton->setEnabled(!m_table->selectionModel()->selectedRows().isEmpty());
}

} // namespace rehab::ui
