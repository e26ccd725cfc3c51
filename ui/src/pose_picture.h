// The calibration wizard's picture of a step (private to rehab_ui): a stick figure standing still
// (front view), the same figure turning one segment forwards and back (side view, animated), a
// few steps of walking, or a node waved in a figure of eight.
#pragma once

#include "rehab/ui/calibration_wizard.h"

#include <QElapsedTimer>
#include <QPen>
#include <QWidget>

namespace rehab::ui {

class PosePicture : public QWidget {
public:
    explicit PosePicture(QWidget* parent);
    void setStep(const CalibrationWizard::Step& step);

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    static QPen limbPen(const QColor& colour, double width = 9.0);

    void drawFront(QPainter& p) const;
    void drawWalk(QPainter& p, double t) const;
    void drawMagnetometer(QPainter& p, double t) const;
    void drawSide(QPainter& p, double t) const;

    CalibrationWizard::Step m_step;
    QElapsedTimer m_clock;
};

} // namespace rehab::ui
