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

    // Object names the tests find these parts by (findChild); keep them stable:
    // - "targetAngleCombo" (QComboBox)
    // - "targetMinSpin" (QDoubleSpinBox)
    // - "targetMaxSpin" (QDoubleSpinBox)
    // - "setTargetButton" (QPushButton)
    // - "clearTargetButton" (QPushButton)
    // - "targetRangeMessage" (QLabel): What the last action did, or why it was refused.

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
