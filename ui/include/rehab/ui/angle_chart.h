// A scrolling Qt Charts curve of one clinical joint angle, in degrees, with its Table 1 limits
// drawn as dashed lines. The main window feeds it the pipeline's angle samples at display rate.
#pragma once

#include "rehab/motion/joint_angles.h"
#include "rehab/session/pipeline_output.h"

#include <QList>
#include <QPointF>
#include <QWidget>
#include <vector>

QT_BEGIN_NAMESPACE
class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
QT_END_NAMESPACE

namespace rehab::ui {

/// The name a clinician reads for an angle channel, e.g. "Right elbow flexion" (translated).
QString angleChannelLabel(motion::AngleChannel channel);

class AngleChart : public QWidget {
    Q_OBJECT
public:
    explicit AngleChart(QWidget* parent = nullptr);

    void setChannel(motion::AngleChannel channel);
    motion::AngleChannel channel() const { return m_channel; }
    /// Appends samples (time order) and scrolls so the newest is at the right edge.
    void appendSamples(const std::vector<session::AngleSample>& samples);
    void clear();

    /// Points currently kept (those inside the visible window), for tests and diagnostics.
    qsizetype pointCount() const { return m_points.size(); }
    double windowS() const { return m_windowS; }

private:
    void updateLimitLines();

    motion::AngleChannel m_channel = motion::AngleChannel::ElbowRFlexion;
    double m_windowS = 10.0;
    QList<QPointF> m_points;
    QChart* m_chart = nullptr;
    QChartView* m_view = nullptr;
    QLineSeries* m_series = nullptr;
    QLineSeries* m_lowerLimit = nullptr;
    QLineSeries* m_upperLimit = nullptr;
    QValueAxis* m_timeAxis = nullptr;
    QValueAxis* m_angleAxis = nullptr;
};

} // namespace rehab::ui
