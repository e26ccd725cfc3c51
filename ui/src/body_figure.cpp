// The body figure: segment shapes, hit testing and painting.
#include "rehab/ui/body_figure.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace rehab::ui {

using motion::Segment;

namespace {

constexpr double kBoxWidth = 200.0;
constexpr double kBoxHeight = 400.0;

double distanceToSegment(const QPointF& p, const QPointF& a, const QPointF& b) {
    const QPointF ab = b - a;
    const double length2 = QPointF::dotProduct(ab, ab);
    const double t =
        length2 > 0.0 ? std::clamp(QPointF::dotProduct(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    const QPointF d = p - (a + t * ab);
    return std::hypot(d.x(), d.y());
}

} // namespace

BodyFigure::BodyFigure(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("bodyFigure"));
    setToolTip(tr("Select a node in the list, then click the body segment it is strapped to."));
    setCursor(Qt::PointingHandCursor);
    m_blinkTimer.setInterval(250);
    connect(&m_blinkTimer, &QTimer::timeout, this, [this] {
        m_blinkPhase = !m_blinkPhase;
        update();
    });
}

const BodyFigure::Shape& BodyFigure::shapeOf(Segment segment) {
    // Front view: the patient's right side is on the viewer's left.
    static const std::array<Shape, motion::kSegmentCount> kShapes{{
        {{100, 160}, {100, 188}, 52}, // pelvis
        {{100, 78}, {100, 148}, 58},  // thorax
        {{100, 58}, {100, 70}, 12},   // neck
        {{100, 18}, {100, 48}, 40},   // head
        {{134, 84}, {144, 150}, 17},  // upper arm L
        {{66, 84}, {56, 150}, 17},    // upper arm R
        {{145, 156}, {151, 214}, 15}, // forearm L
        {{55, 156}, {49, 214}, 15},   // forearm R
        {{152, 220}, {154, 244}, 15}, // hand L
        {{48, 220}, {46, 244}, 15},   // hand R
        {{113, 196}, {116, 280}, 24}, // thigh L
        {{87, 196}, {84, 280}, 24},   // thigh R
        {{116, 288}, {117, 358}, 19}, // shank L
        {{84, 288}, {83, 358}, 19},   // shank R
        {{118, 368}, {132, 380}, 15}, // foot L
        {{82, 368}, {68, 380}, 15},   // foot R
    }};
    return kShapes[motion::index(segment)];
}

QString BodyFigure::segmentTitle(Segment segment) {
    switch (segment) {
    case Segment::Pelvis:
        return tr("Pelvis");
    case Segment::Thorax:
        return tr("Thorax");
    case Segment::Neck:
        return tr("Neck");
    case Segment::Head:
        return tr("Head");
    case Segment::UpperArmL:
        return tr("Left upper arm");
    case Segment::UpperArmR:
        return tr("Right upper arm");
    case Segment::ForearmL:
        return tr("Left forearm");
    case Segment::ForearmR:
        return tr("Right forearm");
    case Segment::HandL:
        return tr("Left hand");
    case Segment::HandR:
        return tr("Right hand");
    case Segment::ThighL:
        return tr("Left thigh");
    case Segment::ThighR:
        return tr("Right thigh");
    case Segment::ShankL:
        return tr("Left shank");
    case Segment::ShankR:
        return tr("Right shank");
    case Segment::FootL:
        return tr("Left foot");
    case Segment::FootR:
        return tr("Right foot");
    }
    return {};
}

QTransform BodyFigure::toWidget() const {
    const double scale = std::min(width() / kBoxWidth, height() / kBoxHeight);
    QTransform t;
    t.translate((width() - kBoxWidth * scale) / 2.0, (height() - kBoxHeight * scale) / 2.0);
    t.scale(scale, scale);
    return t;
}

void BodyFigure::setSegmentLabel(Segment segment, const QString& label) {
    m_labels[motion::index(segment)] = label;
    update();
}

QString BodyFigure::segmentLabel(Segment segment) const {
    return m_labels[motion::index(segment)];
}

void BodyFigure::clearLabels() {
    m_labels.fill(QString());
    update();
}

void BodyFigure::setSelectedSegment(std::optional<Segment> segment) {
    m_selected = segment;
    update();
}

void BodyFigure::setBlinking(Segment segment, bool blinking) {
    m_blinking[motion::index(segment)] = blinking;
    const bool any = std::any_of(m_blinking.begin(), m_blinking.end(), [](bool b) { return b; });
    if (any && !m_blinkTimer.isActive()) {
        m_blinkTimer.start();
    } else if (!any) {
        m_blinkTimer.stop();
    }
    update();
}

bool BodyFigure::isBlinking(Segment segment) const {
    return m_blinking[motion::index(segment)];
}

std::optional<Segment> BodyFigure::segmentAt(const QPointF& point) const {
    bool invertible = false;
    const QPointF p = toWidget().inverted(&invertible).map(point);
    if (!invertible) {
        return std::nullopt;
    }
    std::optional<Segment> best;
    double bestExcess = 0.0;
    for (const auto& info : motion::segmentTable()) {
        if (info.segment == Segment::Neck) {
            continue;
        }
        const Shape& shape = shapeOf(info.segment);
        // How far inside the shape (negative) the point is, relative to its half width, so that
        // thin segments win where they overlap a wide one.
        const double excess =
            (distanceToSegment(p, shape.from, shape.to) - shape.width / 2.0 - 2.0) / shape.width;
        if (excess <= 0.0 && (!best || excess < bestExcess)) {
            best = info.segment;
            bestExcess = excess;
        }
    }
    return best;
}

QPoint BodyFigure::segmentCentre(Segment segment) const {
    const Shape& shape = shapeOf(segment);
    return toWidget().map((shape.from + shape.to) / 2.0).toPoint();
}

void BodyFigure::paintEvent(QPaintEvent* /*event*/) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), palette().base());
    painter.setTransform(toWidget());
    const QColor unassigned(0xc8, 0xcc, 0xd2);
    const QColor assigned(0x2e, 0x8b, 0x57);
    const QColor blink(0xff, 0xc1, 0x07);
    const QColor selected(0x1e, 0x5a, 0xc8);
    for (const auto& info : motion::segmentTable()) {
        const std::size_t i = motion::index(info.segment);
        const Shape& shape = shapeOf(info.segment);
        QColor fill = m_labels[i].isEmpty() ? unassigned : assigned;
        if (info.segment == Segment::Neck) {
            // The neck moves with the head: coloured with it.
            fill = m_labels[motion::index(Segment::Head)].isEmpty() ? unassigned : assigned;
        }
        if (m_blinking[i] && m_blinkPhase) {
            fill = blink;
        }
        if (m_selected == info.segment) {
            painter.setPen(QPen(selected, shape.width + 6.0, Qt::SolidLine, Qt::RoundCap));
            painter.drawLine(shape.from, shape.to);
        }
        painter.setPen(QPen(fill, shape.width, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(shape.from, shape.to);
    }
    // Labels last, over every shape.
    QFont font = painter.font();
    font.setPointSizeF(7.0);
    painter.setFont(font);
    painter.setPen(palette().text().color());
    for (const auto& info : motion::segmentTable()) {
        const QString& label = m_labels[motion::index(info.segment)];
        if (label.isEmpty()) {
            continue;
        }
        const Shape& shape = shapeOf(info.segment);
        const QPointF centre = (shape.from + shape.to) / 2.0;
        const QRectF box(centre.x() - 30.0, centre.y() - 7.0, 60.0, 14.0);
        painter.fillRect(box, QColor(255, 255, 255, 200));
        painter.drawText(box, Qt::AlignCenter, label);
    }
}

void BodyFigure::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) {
        QWidget::mousePressEvent(event);
        return;
    }
    if (const auto segment = segmentAt(event->position())) {
        Q_EMIT segmentClicked(*segment);
    }
}

} // namespace rehab::ui
