// A clickable body figure drawn with QPainter: the 15 segments that carry a node (front view, the
// patient facing the viewer, so the patient's right is on the left), each coloured and labelled
// with its node once one is assigned. Clicking a segment emits segmentClicked(); a segment whose
// node is identifying blinks.
#pragma once

#include "rehab/motion/body_model.h"

#include <QString>
#include <QTimer>
#include <QWidget>
#include <array>
#include <optional>

namespace rehab::ui {

class BodyFigure : public QWidget {
    Q_OBJECT
public:
    explicit BodyFigure(QWidget* parent = nullptr);

    /// The node label shown on a segment; empty: no node (drawn grey).
    void setSegmentLabel(motion::Segment segment, const QString& label);
    QString segmentLabel(motion::Segment segment) const;
    void clearLabels();
    /// The highlighted segment (the selected node's), if any.
    void setSelectedSegment(std::optional<motion::Segment> segment);
    std::optional<motion::Segment> selectedSegment() const { return m_selected; }
    /// Makes a segment blink (its node is identifying) or stop blinking.
    void setBlinking(motion::Segment segment, bool blinking);
    bool isBlinking(motion::Segment segment) const;

    /// The segment under a point of the widget, if any (the neck is not a target: it has no node).
    std::optional<motion::Segment> segmentAt(const QPointF& point) const;
    /// The middle of a segment in widget coordinates (for tests that click it).
    QPoint segmentCentre(motion::Segment segment) const;

    /// The segment's name for the user ("Right forearm"), translated.
    static QString segmentTitle(motion::Segment segment);

    QSize sizeHint() const override { return {220, 420}; }
    QSize minimumSizeHint() const override { return {120, 220}; }

Q_SIGNALS:
    void segmentClicked(rehab::motion::Segment segment);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;

private:
    struct Shape {
        QPointF from; ///< in the 200 x 400 drawing box
        QPointF to;
        double width = 10.0;
    };
    static const Shape& shapeOf(motion::Segment segment);
    QTransform toWidget() const;

    std::array<QString, motion::kSegmentCount> m_labels;
    std::array<bool, motion::kSegmentCount> m_blinking{};
    std::optional<motion::Segment> m_selected;
    QTimer m_blinkTimer;
    bool m_blinkPhase = false;
};

} // namespace rehab::ui
