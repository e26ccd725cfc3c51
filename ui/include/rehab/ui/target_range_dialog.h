// Setting a patient's own target range of one angle: the clinician picks the angle, types the
// range in degrees and sets it, or goes back to the published normal range. A target the joint
// cannot do at all is refused with the core's message, shown in the dialog; nothing is changed
// then. The targets belong to the current patient (WorkstationContext::setTargetRange()).
#pragma once

#include "rehab/motion/clinical_angles.h"

#include <QDialog>

QT_BEGIN_NAMESPACE
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
QT_END_NAMESPACE

namespace rehab::ui {

class WorkstationContext;

class TargetRangeDialog : public QDialog {
    Q_OBJECT
public:
    TargetRangeDialog(WorkstationContext& context, motion::AngleChannel channel,
                      QWidget* parent = nullptr);

    // Widgets, for tests that work the dialog like a user.
    QComboBox* angleCombo() const { return m_angle; }
    QDoubleSpinBox* minSpin() const { return m_min; }
    QDoubleSpinBox* maxSpin() const { return m_max; }
    QPushButton* setButton() const { return m_set; }
    QPushButton* clearButton() const { return m_clear; }
    /// What the last action did, or why it was refused.
    QLabel* messageLabel() const { return m_message; }
    /// The chosen angle's normal range and current target.
    QLabel* rangeLabel() const { return m_range; }

private:
    motion::AngleChannel channel() const;
    void showChannel();
    void applyTarget();
    void clearTarget();

    WorkstationContext& m_context;
    QComboBox* m_angle = nullptr;
    QDoubleSpinBox* m_min = nullptr;
    QDoubleSpinBox* m_max = nullptr;
    QPushButton* m_set = nullptr;
    QPushButton* m_clear = nullptr;
    QLabel* m_range = nullptr;
    QLabel* m_message = nullptr;
};

} // namespace rehab::ui
