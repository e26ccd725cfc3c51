// The scrolling joint-angle chart.
#include "rehab/ui/angle_chart.h"

#include "rehab/motion/units.h"

#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QPen>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>

namespace rehab::ui {

QString angleChannelLabel(motion::AngleChannel channel) {
    using motion::AngleChannel;
    switch (channel) {
    case AngleChannel::SpineFlexion:
        return AngleChart::tr("Spine flexion");
    case AngleChannel::SpineLateralBending:
        return AngleChart::tr("Spine lateral bending (right +)");
    case AngleChannel::SpineAxialRotation:
        return AngleChart::tr("Spine axial rotation (right +)");
    case AngleChannel::NeckFlexion:
        return AngleChart::tr("Neck flexion");
    case AngleChannel::NeckLateralBending:
        return AngleChart::tr("Neck lateral bending (right +)");
    case AngleChannel::NeckAxialRotation:
        return AngleChart::tr("Neck axial rotation (right +)");
    case AngleChannel::ShoulderLFlexion:
        return AngleChart::tr("Left shoulder flexion");
    case AngleChannel::ShoulderLAbduction:
        return AngleChart::tr("Left shoulder abduction");
    case AngleChannel::ShoulderLInternalRotation:
        return AngleChart::tr("Left shoulder internal rotation");
    case AngleChannel::ShoulderRFlexion:
        return AngleChart::tr("Right shoulder flexion");
    case AngleChannel::ShoulderRAbduction:
        return AngleChart::tr("Right shoulder abduction");
    case AngleChannel::ShoulderRInternalRotation:
        return AngleChart::tr("Right shoulder internal rotation");
    case AngleChannel::ElbowLFlexion:
        return AngleChart::tr("Left elbow flexion");
    case AngleChannel::ElbowRFlexion:
        return AngleChart::tr("Right elbow flexion");
    case AngleChannel::WristLFlexion:
        return AngleChart::tr("Left wrist flexion");
    case AngleChannel::WristRFlexion:
        return AngleChart::tr("Right wrist flexion");
    case AngleChannel::HipLFlexion:
        return AngleChart::tr("Left hip flexion");
    case AngleChannel::HipLAbduction:
        return AngleChart::tr("Left hip abduction");
    case AngleChannel::HipLInternalRotation:
        return AngleChart::tr("Left hip internal rotation");
    case AngleChannel::HipRFlexion:
        return AngleChart::tr("Right hip flexion");
    case AngleChannel::HipRAbduction:
        return AngleChart::tr("Right hip abduction");
    case AngleChannel::HipRInternalRotation:
        return AngleChart::tr("Right hip internal rotation");
    case AngleChannel::KneeLFlexion:
        return AngleChart::tr("Left knee flexion");
    case AngleChannel::KneeRFlexion:
        return AngleChart::tr("Right knee flexion");
    case AngleChannel::AnkleLDorsiflexion:
        return AngleChart::tr("Left ankle dorsiflexion");
    case AngleChannel::AnkleRDorsiflexion:
        return AngleChart::tr("Right ankle dorsiflexion");
    }
    return {};
}

AngleChart::AngleChart(QWidget* parent)
    : QWidget(parent)
    , m_chart(new QChart)
    , m_series(new QLineSeries)
    , m_lowerLimit(new QLineSeries)
    , m_upperLimit(new QLineSeries)
    , m_timeAxis(new QValueAxis)
    , m_angleAxis(new QValueAxis) {
    m_chart->legend()->hide();
    m_chart->setMargins(QMargins(4, 4, 4, 4));
    m_series->setPen(QPen(QColor(31, 95, 139), 2.0));
    for (QLineSeries* limit : {m_lowerLimit, m_upperLimit}) {
        QPen pen(QColor(200, 60, 60), 1.0, Qt::DashLine);
        limit->setPen(pen);
    }
    m_chart->addSeries(m_lowerLimit);
    m_chart->addSeries(m_upperLimit);
    m_chart->addSeries(m_series);

    // Ticks on round numbers whatever the visible range: every second, every 30 degrees.
    m_timeAxis->setTitleText(tr("Time (s)"));
    m_timeAxis->setLabelFormat(QStringLiteral("%.0f"));
    m_timeAxis->setTickType(QValueAxis::TicksDynamic);
    m_timeAxis->setTickAnchor(0.0);
    m_timeAxis->setTickInterval(1.0);
    m_angleAxis->setTitleText(tr("Angle (deg)"));
    m_angleAxis->setLabelFormat(QStringLiteral("%.0f"));
    m_angleAxis->setTickType(QValueAxis::TicksDynamic);
    m_angleAxis->setTickAnchor(0.0);
    m_angleAxis->setTickInterval(30.0);
    m_chart->addAxis(m_timeAxis, Qt::AlignBottom);
    m_chart->addAxis(m_angleAxis, Qt::AlignLeft);
    for (QLineSeries* series : {m_series, m_lowerLimit, m_upperLimit}) {
        series->attachAxis(m_timeAxis);
        series->attachAxis(m_angleAxis);
    }
    m_timeAxis->setRange(0.0, m_windowS);

    m_view = new QChartView(m_chart, this);
    m_view->setRenderHint(QPainter::Antialiasing);
    m_view->setMinimumHeight(180);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_view);
    setChannel(m_channel);
}

void AngleChart::setChannel(motion::AngleChannel channel) {
    m_channel = channel;
    const auto& info = motion::angleChannelInfo(channel);
    m_chart->setTitle(tr("%1 (Table 1 limits dashed)").arg(angleChannelLabel(channel)));
    const double minDeg = motion::radToDeg(info.limitMinRad);
    const double maxDeg = motion::radToDeg(info.limitMaxRad);
    // Leave room below and above the normal range so excursions past the limits stay visible.
    const double marginDeg = std::max(10.0, 0.15 * (maxDeg - minDeg));
    m_angleAxis->setRange(minDeg - 2.0 * marginDeg, maxDeg + marginDeg);
    clear();
}

void AngleChart::clear() {
    m_points.clear();
    m_series->clear();
    updateLimitLines();
}

void AngleChart::appendSamples(const std::vector<session::AngleSample>& samples) {
    if (samples.empty()) {
        return;
    }
    const std::size_t channelIndex = motion::index(m_channel);
    for (const auto& sample : samples) {
        m_points.append(QPointF(sample.timeS, motion::radToDeg(sample.anglesRad[channelIndex])));
    }
    const double newestS = m_points.back().x();
    const double oldestVisibleS = newestS - m_windowS;
    const auto firstKept = std::find_if(m_points.begin(), m_points.end(),
                                        [&](const QPointF& p) { return p.x() >= oldestVisibleS; });
    m_points.erase(m_points.begin(), firstKept);
    // One replace() per display frame is far cheaper than appending point by point.
    m_series->replace(m_points);
    m_timeAxis->setRange(std::max(0.0, oldestVisibleS), std::max(m_windowS, newestS));
    updateLimitLines();
}

void AngleChart::updateLimitLines() {
    const auto& info = motion::angleChannelInfo(m_channel);
    const double minDeg = motion::radToDeg(info.limitMinRad);
    const double maxDeg = motion::radToDeg(info.limitMaxRad);
    const double t0 = m_timeAxis->min();
    const double t1 = m_timeAxis->max();
    m_lowerLimit->replace(QList<QPointF>{{t0, minDeg}, {t1, minDeg}});
    m_upperLimit->replace(QList<QPointF>{{t0, maxDeg}, {t1, maxDeg}});
}

} // namespace rehab::ui
