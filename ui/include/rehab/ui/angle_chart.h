// Qt Charts curves of clinical joint angles, in degrees: one curve per chosen angle (several at
// once), each with its normal range drawn as a shaded band of the curve's colour: the published
// normal range of both directions (AAOS, normative_ranges.h), or the patient's own target range
// when the clinician set one. A direction without a published value is not bounded: its band runs
// to the edge of the chart. The paper's Table 1 activity limits can be drawn as dashed lines (off
// by default); they are labelled as what they are, never as "normal". Where an angle has no value
// (not measured, or a shoulder readout that is not defined in that arm position) the curve has a
// gap, and an angle with no value in view is named "not measured". Live, the owner appends the
// pipeline's angle samples at display rate and the chart scrolls a fixed time window; in replay,
// the owner hands it the samples around the playback position and a cursor line marks the current
// time.
#pragma once

#include "rehab/motion/joint_angles.h"
#include "rehab/session/pipeline_output.h"
#include "rehab/ui/target_ranges.h"

#include <QList>
#include <QListWidget>
#include <QPointF>
#include <QStringList>
#include <QWidget>
#include <optional>
#include <vector>

QT_BEGIN_NAMESPACE
class QAreaSeries;
class QGraphicsSimpleTextItem;
class QCheckBox;
class QLabel;
class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
QT_END_NAMESPACE

namespace rehab::ui {

/// The name a clinician reads for an angle channel, e.g. "Right elbow flexion" (translated).
QString angleChannelLabel(motion::AngleChannel channel);

/// A checkable list of every clinical angle, for choosing which ones the curves (and range bars)
/// show; emits selectionChanged() when the user ticks or unticks one.
class AngleChannelPicker : public QListWidget {
    Q_OBJECT
public:
    explicit AngleChannelPicker(QWidget* parent = nullptr);
    /// The ticked channels in table order.
    std::vector<motion::AngleChannel> checkedChannels() const;
    void setCheckedChannels(const std::vector<motion::AngleChannel>& channels);
    /// Greys out (and unticks) the angles the node setup cannot measure.
    void setMeasurable(const std::array<bool, motion::kAngleChannelCount>& measurable);

Q_SIGNALS:
    void selectionChanged();

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    bool m_updating = false;
};

/// A named stretch of the chart's time axis, e.g. a recording protocol's step in replay.
struct ChartSpan {
    double fromS = 0.0;
    double toS = 0.0;
    QString label;
};

class AngleChart : public QWidget {
    Q_OBJECT
public:
    explicit AngleChart(QWidget* parent = nullptr);
    ~AngleChart() override;

    /// Shows one angle (the same as setChannels({channel})).
    void setChannel(motion::AngleChannel channel);
    /// Shows these angles, one curve and one band each, in this order; clears the curves. An empty
    /// list keeps the current channels.
    void setChannels(const std::vector<motion::AngleChannel>& channels);
    /// The first channel shown.
    motion::AngleChannel channel() const { return m_channels.front().channel; }
    std::vector<motion::AngleChannel> channels() const;

    /// Live: appends samples (time order) and scrolls so the newest is at the right edge of a
    /// window of windowS() seconds; older points are dropped.
    void appendSamples(const std::vector<session::AngleFrame>& samples);
    /// Replay: shows exactly these samples over [fromS, toS] (nothing is kept from before).
    void showSamples(const std::vector<session::AngleFrame>& samples, double fromS, double toS);
    void clear();

    /// The length of the live scrolling window, seconds (clamped to 1-120 s).
    void setWindowS(double windowS);
    double windowS() const { return m_windowS; }

    /// Shades these stretches of time behind the curves, each named at its top left where it is
    /// in view (replay: the protocol's steps); an empty list removes them.
    void setSpans(std::vector<ChartSpan> spans);
    const std::vector<ChartSpan>& spans() const { return m_spans; }
    /// The span names drawn in the visible time range, in span order.
    QStringList visibleSpanLabels() const;

    /// Draws the vertical cursor at this time (replay); nullopt hides it.
    void setCursorTimeS(std::optional<double> timeS);
    std::optional<double> cursorTimeS() const { return m_cursorS; }

    /// Points currently kept in the first channel's curve, for tests and diagnostics.
    qsizetype pointCount() const;
    /// Points of a channel's curve (empty for a channel not shown).
    QList<QPointF> points(motion::AngleChannel channel) const;
    /// The visible time range, seconds.
    double visibleFromS() const;
    double visibleToS() const;

    /// The curve colour of the i-th channel shown (its band is a light tint of it).
    static QColor curveColor(std::size_t i);

    /// The band drawn for a channel, degrees (lower, upper), as the chart draws it: the target
    /// range if one is set, else the published normal range; a direction without a published
    /// value reaches the edge of the angle axis. Nullopt for a channel not shown or with no
    /// published value in either direction (no band).
    std::optional<std::pair<double, double>> bandDeg(motion::AngleChannel channel) const;
    /// Whether a channel's band is the patient's target range rather than the normal range.
    bool bandIsTarget(motion::AngleChannel channel) const;
    /// The Table 1 activity-limit lines drawn for a channel, degrees; nullopt while they are
    /// hidden or the channel is not shown.
    std::optional<std::pair<double, double>> tableOneLinesDeg(motion::AngleChannel channel) const;
    /// Draws the paper's Table 1 activity limits as dashed lines (the check box under the chart).
    void setTableOneShown(bool shown);
    bool tableOneShown() const;
    // Object names the tests find these parts by (findChild); keep them stable:
    // - "tableOneCheck" (QCheckBox)
    /// The patient's target ranges: their channels are shaded with the target, not the norm.
    void setTargetRanges(const TargetRanges& targets);
    /// Whether the channel had a value in the samples last shown (false: "not measured").
    bool isMeasured(motion::AngleChannel channel) const;
    /// The chart's title as shown (for tests).
    QString title() const;

protected:
    void changeEvent(QEvent* event) override;

private:
    struct Curve {
        motion::AngleChannel channel = motion::AngleChannel::SpineFlexion;
        /// The samples in view; a NaN y marks a gap (no value), never drawn.
        QList<QPointF> points;
        bool measured = true;          // until samples say otherwise
        QLineSeries* series = nullptr; ///< the first stretch of values, named in the legend
        /// Further stretches after gaps, same pen, not in the legend; kept for reuse.
        std::vector<QLineSeries*> moreSeries;
        QLineSeries* bandLower = nullptr;
        QLineSeries* bandUpper = nullptr;
        QAreaSeries* band = nullptr;
        QLineSeries* tableOneMin = nullptr;
        QLineSeries* tableOneMax = nullptr;
    };

    void rebuildSeries();
    void removeSeries();
    void drawCurve(Curve& curve);
    void updateMeasured();
    void updateBands();
    void updateCursor();
    void updateSpans();
    void updateAngleRange();
    /// Ticks every 30 degrees while they are two text lines apart on the plot, else every 60, 90
    /// or 180: Qt Charts shortens a vertical axis's labels to "..." when they are closer.
    void updateAngleTicks();
    void retranslate();

    std::vector<Curve> m_channels;
    TargetRanges m_targets;
    double m_windowS = 10.0;
    std::optional<double> m_cursorS;
    QChart* m_chart = nullptr;
    QChartView* m_view = nullptr;
    QLabel* m_notMeasuredLabel = nullptr; ///< "Not measured: ..." below the chart, when any is not
    QLineSeries* m_cursor = nullptr;
    QValueAxis* m_timeAxis = nullptr;
    QValueAxis* m_angleAxis = nullptr;
    QCheckBox* m_tableOneCheck = nullptr;
    std::vector<ChartSpan> m_spans;
    /// One shaded area and one name per span; the areas' boundary lines are their children.
    std::vector<QAreaSeries*> m_spanAreas;
    std::vector<QGraphicsSimpleTextItem*> m_spanLabels;
};

} // namespace rehab::ui
