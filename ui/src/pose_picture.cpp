// The calibration wizard's picture of a step (see the header).
#include "pose_picture.h"

#include "rehab/motion/units.h"
#include "rehab/ui/body_figure.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace rehab::ui {

using motion::Segment;

PosePicture::PosePicture(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("posePicture"));
    setMinimumSize(180, 240);
    m_clock.start();
}

void PosePicture::setStep(const CalibrationWizard::Step& step) {
    m_step = step;
    update();
}

void PosePicture::paintEvent(QPaintEvent* /*event*/) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const double scale = std::min(width() / 200.0, height() / 400.0);
    p.translate((width() - 200.0 * scale) / 2.0, (height() - 400.0 * scale) / 2.0);
    p.scale(scale, scale);
    const double t = static_cast<double>(m_clock.elapsed()) / 1000.0;
    switch (m_step.kind) {
    case CalibrationWizard::StepKind::Magnetometer:
        drawMagnetometer(p, t);
        break;
    case CalibrationWizard::StepKind::StaticPose:
        drawFront(p);
        break;
    case CalibrationWizard::StepKind::Walk:
        drawWalk(p, t);
        break;
    case CalibrationWizard::StepKind::Functional:
        drawSide(p, t);
        break;
    }
}

QPen PosePicture::limbPen(const QColor& colour, double width) {
    return QPen(colour, width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
}

void PosePicture::drawFront(QPainter& p) const {
    const QColor body(0x4a, 0x6f, 0xa5);
    p.setPen(limbPen(body));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(QPointF(100, 40), 20, 24);
    p.drawLine(QPointF(100, 66), QPointF(100, 190)); // trunk
    p.drawLine(QPointF(72, 85), QPointF(128, 85));   // shoulders
    p.drawLine(QPointF(72, 85), QPointF(66, 240));   // arms at sides
    p.drawLine(QPointF(128, 85), QPointF(134, 240));
    p.drawLine(QPointF(86, 190), QPointF(114, 190)); // hips
    p.drawLine(QPointF(86, 190), QPointF(86, 365));  // legs
    p.drawLine(QPointF(114, 190), QPointF(114, 365));
    p.drawLine(QPointF(86, 365), QPointF(76, 372));
    p.drawLine(QPointF(114, 365), QPointF(124, 372));
}

void PosePicture::drawWalk(QPainter& p, double t) const {
    // Side view, facing right: the legs swing in turn, an arrow shows the way.
    const double swing = 25.0 * std::sin(motion::kPi * t);
    const QPointF hip(100, 200);
    const auto leg = [&](double deg, const QColor& colour) {
        const double a = motion::degToRad(deg);
        const QPointF foot = hip + QPointF(160 * std::sin(a), 160 * std::cos(a));
        p.setPen(limbPen(colour));
        p.drawLine(hip, foot);
    };
    const QColor body(0x9a, 0xa8, 0xbc);
    leg(-swing, body);
    leg(swing, QColor(0xe0, 0x6c, 0x00));
    p.setPen(limbPen(body));
    p.drawLine(hip, QPointF(100, 70));
    p.drawLine(QPointF(100, 90), QPointF(100 - 0.6 * swing, 208));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(QPointF(100, 45), 18, 20);
    p.setPen(QPen(QColor(0x2e, 0x8b, 0x57), 4.0));
    p.drawLine(QPointF(40, 390), QPointF(170, 390));
    p.drawLine(QPointF(170, 390), QPointF(155, 380));
    p.drawLine(QPointF(170, 390), QPointF(155, 400));
}

void PosePicture::drawMagnetometer(QPainter& p, double t) const {
    // A node drawn along a figure of eight, turning as it goes.
    p.setPen(QPen(QColor(0xb0, 0xb8, 0xc4), 3.0, Qt::DashLine));
    QPainterPath path;
    for (int i = 0; i <= 100; ++i) {
        const double u = 2.0 * motion::kPi * i / 100.0;
        const QPointF q(100 + 70 * std::sin(u), 200 + 60 * std::sin(2 * u));
        i == 0 ? path.moveTo(q) : path.lineTo(q);
    }
    p.drawPath(path);
    const double u = 0.8 * t;
    const QPointF at(100 + 70 * std::sin(u), 200 + 60 * std::sin(2 * u));
    p.save();
    p.translate(at);
    p.rotate(std::fmod(60.0 * t, 360.0));
    p.setPen(QPen(QColor(0x30, 0x30, 0x30), 2.0));
    p.setBrush(QColor(0x2e, 0x8b, 0x57));
    p.drawRoundedRect(QRectF(-18, -12, 36, 24), 5, 5);
    p.restore();
}

void PosePicture::drawSide(QPainter& p, double t) const {
    // The figure faces right. Joint positions of the neutral pose, then the moved segment's
    // proximal joint turned by the animation angle (everything distal turns with it).
    const double swing = std::pow(std::sin(motion::kPi * t / 2.0), 2); // 0-1, 2 s a cycle
    const Segment s = m_step.segment;
    const auto rotateAbout = [](QPointF point, QPointF centre, double deg) {
        const double a = motion::degToRad(deg);
        const QPointF d = point - centre;
        return centre + QPointF(d.x() * std::cos(a) - d.y() * std::sin(a),
                                d.x() * std::sin(a) + d.y() * std::cos(a));
    };
    QPointF hip(100, 200), knee(100, 282), ankle(100, 360), toe(126, 364);
    QPointF shoulder(100, 90), elbow(100, 150), wrist(100, 208), neck(100, 70), headCentre(100, 45);
    // Screen angles: positive turns clockwise, i.e. forwards for a segment hanging down.
    const double amplitude = 40.0 * swing;
    switch (s) {
    case Segment::Pelvis:
    case Segment::Thorax: {
        const double a = amplitude * (s == Segment::Pelvis ? 0.5 : 0.75);
        for (QPointF* q : {&shoulder, &elbow, &wrist, &neck, &headCentre}) {
            *q = rotateAbout(*q, hip, a);
        }
        break;
    }
    case Segment::Head:
    case Segment::Neck:
        headCentre = rotateAbout(headCentre, neck, 0.75 * amplitude);
        break;
    case Segment::UpperArmL:
    case Segment::UpperArmR:
        elbow = rotateAbout(elbow, shoulder, -amplitude);
        wrist = rotateAbout(wrist, shoulder, -amplitude);
        break;
    case Segment::ForearmL:
    case Segment::ForearmR:
        wrist = rotateAbout(wrist, elbow, -amplitude);
        break;
    case Segment::ThighL:
    case Segment::ThighR:
        knee = rotateAbout(knee, hip, -amplitude);
        ankle = rotateAbout(ankle, hip, -amplitude);
        toe = rotateAbout(toe, hip, -amplitude);
        break;
    case Segment::ShankL:
    case Segment::ShankR:
        ankle = rotateAbout(ankle, knee, amplitude);
        toe = rotateAbout(toe, knee, amplitude);
        break;
    case Segment::FootL:
    case Segment::FootR:
        toe = rotateAbout(toe, ankle, -0.5 * amplitude);
        break;
    default:
        break;
    }
    const QColor body(0x9a, 0xa8, 0xbc);
    const QColor moving(0xe0, 0x6c, 0x00);
    const auto limb = [&](QPointF a, QPointF b, bool highlighted) {
        p.setPen(limbPen(highlighted ? moving : body));
        p.drawLine(a, b);
    };
    const bool trunk = s == Segment::Pelvis || s == Segment::Thorax;
    limb(hip, knee, s == Segment::ThighL || s == Segment::ThighR);
    limb(knee, ankle, s == Segment::ShankL || s == Segment::ShankR);
    limb(ankle, toe, s == Segment::FootL || s == Segment::FootR);
    limb(hip, neck, trunk);
    limb(shoulder, elbow, s == Segment::UpperArmL || s == Segment::UpperArmR);
    limb(elbow, wrist, s == Segment::ForearmL || s == Segment::ForearmR);
    p.setPen(limbPen(s == Segment::Head ? moving : body));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(headCentre, 18, 20);
}

} // namespace rehab::ui
