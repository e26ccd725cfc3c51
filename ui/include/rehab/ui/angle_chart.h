// Qt Charts curves of clinical joint angles, in degrees: one curve per chosen angle (several at
// once), each with its normal range from the paper's Table 1 drawn as a shaded band of the curve's
// colour. Live, the owner appends the pipeline's angle samples at display rate and the chart
// scrolls a fixed time window; in replay, the owner hands it the samples around the playback
// position and a cursor line marks the current time.
#pragma once

#include "rehab/motion/joint_angles.h"
#include "rehab/session/pipeline_output.h"

#include <QList>
#include <QListWidget>
#include <QPointF>
#include <QWidget>
#include <optional>
#include <vector>

QT_BEGIN_NAMESPACE
class QAreaSeries;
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
    void appendSamples(const std::vector<session::AngleSample>& samples);
    /// Replay: shows exactly these samples over [fromS, toS] (nothing is kept from before).
    void showSamples(const std::vector<session::AngleSample>& samples, double fromS, double toS);
    void clear();

    /// The length of the live scrolling window, seconds (clamped to 1-120 s).
    void setWindowS(double windowS);
    double windowS() const { return m_windowS; }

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

protected:
    void changeEvent(QEvent* event) override;

private:
    struct Curve {
        motion::AngleChannel channel;
        QList<QPointF> points;
        QLineSeries* series = nullptr;
        QLineSeries* bandLower = nullptr;
        QLineSeries* bandUpper = nullptr;
        QAreaSeries* band = nullptr;
    };

    void rebuildSeries();
    void updateBands();
    void updateCursor();
    void updateAngleRange();
    void retranslate();

    std::vector<Curve> m_channels;
    double m_windowS = 10.0;
    std::optional<double> m_cursorS;
    QChart* m_chart = nullptr;
    QChartView* m_view = nullptr;
    QLineSeries* m_cursor = nullptr;
    QValueAxis* m_timeAxis = nullptr;
    QValueAxis* m_angleAxis = nullptr;
};

} // namespace rehab::ui
