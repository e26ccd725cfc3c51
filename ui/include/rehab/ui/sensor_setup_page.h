// The "Sensors" page: the nodes the source has found (link, battery, signal, packet loss), which
// body segment each one is strapped to, set by clicking the body figure or by the combo in each
// row or from a preset; "Identify" makes the selected node blink. "Apply setup" reconfigures the
// live pipeline (streaming goes on) and remembers the setup for the current patient; choosing a
// patient restores theirs. "Calibrate..." opens the calibration wizard (non-modal).
#pragma once

#include "rehab/session/node_setup.h"
#include "rehab/ui/workstation_context.h"

#include <QPointer>
#include <QTimer>
#include <QWidget>
#include <vector>

QT_BEGIN_NAMESPACE
class QComboBox;
class QLabel;
class QPushButton;
class QTableView;
QT_END_NAMESPACE

namespace rehab::ui {

class BodyFigure;
class CalibrationWizard;
class NodeStatusModel;

class SensorSetupPage : public QWidget {
    Q_OBJECT
public:
    SensorSetupPage(WorkstationContext& context, QWidget* parent = nullptr);

    /// The setup being edited (applied with applySetup()).
    const std::vector<session::NodeAssignment>& draftSetup() const { return m_draft; }

    // Object names the tests find these parts by (findChild); keep them stable:
    // - "sensorSetupModel" (NodeStatusModel)
    // - "sensorTable" (QTableView)
    // - "bodyFigure" (BodyFigure)
    // - "presetCombo" (QComboBox)
    // - "presetButton" (QPushButton)
    // - "identifyButton" (QPushButton)
    // - "applySetupButton" (QPushButton)
    // - "calibrateButton" (QPushButton)
    // - "setupStatusLabel" (QLabel)
    // - "identifyLabel" (QLabel)
    /// The segment combo of a node's row (nullptr for an unknown node).
    QComboBox* segmentCombo(motion::NodeId nodeId) const;
    /// The wizard, once opened.
    CalibrationWizard* wizard() const;

public Q_SLOTS:
    /// Selects the node's row; false if there is no such node.
    bool selectNode(motion::NodeId nodeId);
    /// Puts the selected node on the segment (the node there before becomes unassigned).
    void assignSelectedNode(rehab::motion::Segment segment);
    /// Puts the node on the segment, or takes it off (nullopt).
    void assignNode(motion::NodeId nodeId, std::optional<motion::Segment> segment);
    /// Replaces the draft by the preset applied to the source's nodes.
    void applyPreset(rehab::session::NodeSetupPreset preset);
    /// Hands the draft to the live pipeline and stores it for the current patient.
    bool applySetup();
    /// Makes the selected node blink for a few seconds.
    void identifySelectedNode();
    /// Opens (or raises) the calibration wizard.
    void openCalibrationWizard();

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void rebuildRows();
    void showDraft();
    void restorePatientSetup();
    std::optional<motion::NodeId> selectedNode() const;
    std::optional<motion::Segment> segmentOfDraft(motion::NodeId nodeId) const;
    QString shortLabel(motion::NodeId nodeId) const;
    void onIdentifying(motion::NodeId nodeId, int seconds);

    WorkstationContext& m_context;
    std::vector<session::NodeAssignment> m_draft;
    NodeStatusModel* m_model = nullptr;
    QTableView* m_table = nullptr;
    BodyFigure* m_figure = nullptr;
    QLabel* m_hintLabel = nullptr;
    QLabel* m_presetLabel = nullptr;
    QComboBox* m_presetCombo = nullptr;
    QPushButton* m_presetButton = nullptr;
    QPushButton* m_identifyButton = nullptr;
    QPushButton* m_applyButton = nullptr;
    QPushButton* m_calibrateButton = nullptr;
    QLabel* m_statusLabel = nullptr;
    QLabel* m_identifyLabel = nullptr;
    QTimer m_refreshTimer;
    QPointer<CalibrationWizard> m_wizard;
    std::size_t m_knownNodeCount = 0;
};

} // namespace rehab::ui
