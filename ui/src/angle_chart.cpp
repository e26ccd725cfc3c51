// The joint-angle curves with their normal-range bands and the Table 1 activity limits.
#include "rehab/ui/angle_chart.h"

#include "rehab/motion/normative_ranges.h"
#include "rehab/motion/pose_estimator.h"
#include "rehab/motion/units.h"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QEvent>
#include <QFontMetricsF>
#include <QGraphicsSimpleTextItem>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QPointer>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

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
    case AngleChannel::ShoulderLElevation:
        return AngleChart::tr("Left shoulder elevation");
    case AngleChannel::ShoulderLPlaneOfElevation:
        return AngleChart::tr("Left shoulder plane of elevation (forward +)");
    case AngleChannel::ShoulderLHorizontalAbduction:
        return AngleChart::tr("Left shoulder horizontal abduction");
    case AngleChannel::ForearmLPronation:
        return AngleChart::tr("Left forearm pronation");
    case AngleChannel::WristLRadialDeviation:
        return AngleChart::tr("Left wrist radial deviation");
    case AngleChannel::KneeLVarus:
        return AngleChart::tr("Left knee varus (secondary)");
    case AngleChannel::KneeLInternalRotation:
        return AngleChart::tr("Left knee internal rotation (secondary)");
    case AngleChannel::AnkleLInversion:
        return AngleChart::tr("Left ankle inversion");
    case AngleChannel::ShoulderRElevation:
        return AngleChart::tr("Right shoulder elevation");
    case AngleChannel::ShoulderRPlaneOfElevation:
        return AngleChart::tr("Right shoulder plane of elevation (forward +)");
    case AngleChannel::ShoulderRHorizontalAbduction:
        return AngleChart::tr("Right shoulder horizontal abduction");
    case AngleChannel::ForearmRPronation:
        return AngleChart::tr("Right forearm pronation");
    case AngleChannel::WristRRadialDeviation:
        return AngleChart::tr("Right wrist radial deviation");
    case AngleChannel::KneeRVarus:
        return AngleChart::tr("Right knee varus (secondary)");
    case AngleChannel::KneeRInternalRotation:
        return AngleChart::tr("Right knee internal rotation (secondary)");
    case AngleChannel::AnkleRInversion:
        return AngleChart::tr("Right ankle inversion");
    }
    return {};
}

namespace {

constexpr double kMinWindowS = 1.0;
constexpr double kMaxWindowS = 120.0;
// How much of a curve's colour its band keeps: light enough that the curve reads over it.
constexpr int kBandAlpha = 45;
const QColor kTableOneColor(90, 90, 90);

double finiteOr(double value, double fallback) {
    return std::isfinite(value) ? value : fallback;
}

void hideFromLegend(QChart* chart, QAbstractSeries* series) {
    for (QLegendMarker* marker : chart->legend()->markers(series)) {
        marker->setVisible(false);
    }
}

} // namespace

AngleChannelPicker::AngleChannelPicker(QWidget* parent)
    : QListWidget(parent) {
    setObjectName(QStringLiteral("angleChannelPicker"));
    for (const auto& info : motion::angleChannelTable()) {
        auto* item = new QListWidgetItem(this);
        item->setData(Qt::UserRole, static_cast<int>(info.channel));
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
        item->setCheckState(Qt::Unchecked);
    }
    retranslate();
    connect(this, &QListWidget::itemChanged, this, [this] {
        if (!m_updating) {
            Q_EMIT selectionChanged();
        }
    });
}

void AngleChannelPicker::retranslate() {
    m_updating = true;
    setToolTip(tr("Tick the joint angles to draw; several at once"));
    for (int row = 0; row < count(); ++row) {
        QListWidgetItem* it = item(row);
        it->setText(
            angleChannelLabel(static_cast<motion::AngleChannel>(it->data(Qt::UserRole).toInt())));
    }
    m_updating = false;
}

void AngleChannelPicker::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QListWidget::changeEvent(event);
}

std::vector<motion::AngleChannel> AngleChannelPicker::checkedChannels() const {
    std::vector<motion::AngleChannel> out;
    for (int row = 0; row < count(); ++row) {
        if (item(row)->checkState() == Qt::Checked) {
            out.push_back(static_cast<motion::AngleChannel>(item(row)->data(Qt::UserRole).toInt()));
        }
    }
    return out;
}

void AngleChannelPicker::setCheckedChannels(const std::vector<motion::AngleChannel>& channels) {
    m_updating = true;
    for (int row = 0; row < count(); ++row) {
        const auto channel =
            static_cast<motion::AngleChannel>(item(row)->data(Qt::UserRole).toInt());
        const bool on = std::find(channels.begin(), channels.end(), channel) != channels.end();
        item(row)->setCheckState(on ? Qt::Checked : Qt::Unchecked);
    }
    m_updating = false;
    Q_EMIT selectionChanged();
}

void AngleChannelPicker::setMeasurable(
    const std::array<bool, motion::kAngleChannelCount>& measurable) {
    m_updating = true;
    for (int row = 0; row < count(); ++row) {
        QListWidgetItem* it = item(row);
        const auto channel = static_cast<motion::AngleChannel>(it->data(Qt::UserRole).toInt());
        const bool ok = measurable[motion::index(channel)];
        it->setFlags(ok ? (Qt::ItemIsEnabled | Qt::ItemIsUserCheckable) : Qt::NoItemFlags);
        if (!ok) {
            it->setCheckState(Qt::Unchecked);
        }
    }
    m_updating = false;
    Q_EMIT selectionChanged();
}

QColor AngleChart::curveColor(std::size_t i) {
    // Distinct on white and for the common colour-vision deficiencies (Okabe-Ito palette).
    static const std::array<QColor, 7> kColors = {
        QColor(0, 114, 178),  QColor(213, 94, 0),  QColor(0, 158, 115), QColor(204, 121, 167),
        QColor(86, 180, 233), QColor(230, 159, 0), QColor(0, 0, 0)};
    return kColors[i % kColors.size()];
}

AngleChart::AngleChart(QWidget* parent)
    : QWidget(parent)
    , m_chart(new QChart)
    , m_cursor(new QLineSeries)
    , m_timeAxis(new QValueAxis)
    , m_angleAxis(new QValueAxis) {
    m_chart->setMargins(QMargins(4, 4, 4, 4));
    m_chart->legend()->setAlignment(Qt::AlignBottom);

    // Ticks on round numbers whatever the visible range: every second, every 30 degrees.
    m_timeAxis->setLabelFormat(QStringLiteral("%.0f"));
    m_timeAxis->setTickType(QValueAxis::TicksDynamic);
    m_timeAxis->setTickAnchor(0.0);
    m_timeAxis->setTickInterval(1.0);
    m_angleAxis->setLabelFormat(QStringLiteral("%.0f"));
    m_angleAxis->setTickType(QValueAxis::TicksDynamic);
    m_angleAxis->setTickAnchor(0.0);
    m_angleAxis->setTickInterval(30.0);
    m_chart->addAxis(m_timeAxis, Qt::AlignBottom);
    m_chart->addAxis(m_angleAxis, Qt::AlignLeft);
    m_timeAxis->setRange(0.0, m_windowS);

    // Always visible (a legend marker follows its series' visibility): no cursor is no points.
    m_cursor->setPen(QPen(QColor(60, 60, 60), 1.5));
    m_chart->addSeries(m_cursor);
    m_cursor->attachAxis(m_timeAxis);
    m_cursor->attachAxis(m_angleAxis);
    hideFromLegend(m_chart, m_cursor);

    // The span names sit at fixed places of the plot: they move when it does.
    connect(m_chart, &QChart::plotAreaChanged, this, [this] { updateSpans(); });
    // Queued: a new tick interval recreates the axis's labels, which must not happen inside the
    // chart's own layout pass (that reports the plot area).
    connect(m_chart, &QChart::plotAreaChanged, this, &AngleChart::updateAngleTicks,
            Qt::QueuedConnection);
    m_view = new QChartView(m_chart, this);
    m_view->setObjectName(QStringLiteral("angleChartView"));
    m_view->setRenderHint(QPainter::Antialiasing);
    m_view->setMinimumHeight(180);
    m_tableOneCheck = new QCheckBox(this);
    m_tableOneCheck->setObjectName(QStringLiteral("tableOneCheck"));
    connect(m_tableOneCheck, &QCheckBox::toggled, this, [this] { updateBands(); });
    m_notMeasuredLabel = new QLabel(this);
    m_notMeasuredLabel->setObjectName(QStringLiteral("notMeasuredLabel"));
    m_notMeasuredLabel->setWordWrap(true);
    m_notMeasuredLabel->hide();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_view);
    layout->addWidget(m_notMeasuredLabel);
    layout->addWidget(m_tableOneCheck);
    setChannels({motion::AngleChannel::ElbowRFlexion});
}

AngleChart::~AngleChart() = default;

void AngleChart::setChannel(motion::AngleChannel channel) {
    setChannels({channel});
}

std::vector<motion::AngleChannel> AngleChart::channels() const {
    std::vector<motion::AngleChannel> out;
    for (const Curve& curve : m_channels) {
        out.push_back(curve.channel);
    }
    return out;
}

void AngleChart::setChannels(const std::vector<motion::AngleChannel>& channels) {
    if (channels.empty()) {
        return;
    }
    removeSeries();
    m_channels.clear();
    for (const motion::AngleChannel channel : channels) {
        Curve curve;
        curve.channel = channel;
        m_channels.push_back(std::move(curve));
    }
    rebuildSeries();
    updateAngleRange();
    retranslate();
    clear();
}

void AngleChart::rebuildSeries() {
    // Spans and bands first so that every curve is drawn over them, then the cursor on top.
    m_chart->removeSeries(m_cursor);
    for (QAreaSeries* area : m_spanAreas) {
        if (area->chart() == m_chart) {
            m_chart->removeSeries(area);
        }
        m_chart->addSeries(area);
        area->attachAxis(m_timeAxis);
        area->attachAxis(m_angleAxis);
        hideFromLegend(m_chart, area);
    }
    for (std::size_t i = 0; i < m_channels.size(); ++i) {
        Curve& curve = m_channels[i];
        const QColor color = curveColor(i);
        curve.bandLower = new QLineSeries(this);
        curve.bandUpper = new QLineSeries(this);
        curve.band = new QAreaSeries(curve.bandUpper, curve.bandLower);
        QColor tint = color;
        tint.setAlpha(kBandAlpha);
        curve.band->setBrush(tint);
        QColor edge = color;
        edge.setAlpha(2 * kBandAlpha);
        curve.band->setPen(QPen(edge, 1.0, Qt::DashLine));
        m_chart->addSeries(curve.band);
        curve.band->attachAxis(m_timeAxis);
        curve.band->attachAxis(m_angleAxis);
        hideFromLegend(m_chart, curve.band);
        // The paper's activity limits: thin dashed grey lines, never a band (not a norm).
        for (QLineSeries** line : {&curve.tableOneMin, &curve.tableOneMax}) {
            *line = new QLineSeries;
            (*line)->setPen(QPen(kTableOneColor, 1.0, Qt::DashDotLine));
            m_chart->addSeries(*line);
            (*line)->attachAxis(m_timeAxis);
            (*line)->attachAxis(m_angleAxis);
            hideFromLegend(m_chart, *line);
        }
    }
    for (std::size_t i = 0; i < m_channels.size(); ++i) {
        Curve& curve = m_channels[i];
        curve.series = new QLineSeries;
        curve.series->setPen(QPen(curveColor(i), 2.0));
        m_chart->addSeries(curve.series);
        curve.series->attachAxis(m_timeAxis);
        curve.series->attachAxis(m_angleAxis);
    }
    m_chart->addSeries(m_cursor);
    m_cursor->attachAxis(m_timeAxis);
    m_cursor->attachAxis(m_angleAxis);
    hideFromLegend(m_chart, m_cursor);
    m_chart->legend()->setVisible(m_channels.size() > 1);
}

void AngleChart::removeSeries() {
    for (Curve& curve : m_channels) {
        // Whether an area series deletes its boundary lines is Qt's business: guard them.
        const QPointer<QLineSeries> lower(curve.bandLower);
        const QPointer<QLineSeries> upper(curve.bandUpper);
        std::vector<QAbstractSeries*> owned = {curve.band, curve.series, curve.tableOneMin,
                                               curve.tableOneMax};
        owned.insert(owned.end(), curve.moreSeries.begin(), curve.moreSeries.end());
        for (QAbstractSeries* series : owned) {
            m_chart->removeSeries(series);
            delete series;
        }
        delete lower.data();
        delete upper.data();
    }
}

void AngleChart::retranslate() {
    m_timeAxis->setTitleText(tr("Time (s)"));
    m_angleAxis->setTitleText(tr("Angle (deg)"));
    m_tableOneCheck->setText(tr("Show the paper's Table 1 activity limits (dashed lines)"));
    m_tableOneCheck->setToolTip(
        tr("The activity limits of Table 1 of the paper the system implements: the range its "
           "exercises use, not a normal range of motion"));
    bool anyTarget = false;
    bool anyNormal = false;
    for (const Curve& curve : m_channels) {
        anyTarget = anyTarget || bandIsTarget(curve.channel);
        const motion::AngleLimit normal = motion::normativeRange(curve.channel).normal;
        anyNormal = anyNormal || (!bandIsTarget(curve.channel) &&
                                  (std::isfinite(normal.minRad) || std::isfinite(normal.maxRad)));
    }
    QString shaded = anyTarget && anyNormal ? tr("target range or normal range, AAOS, shaded")
                     : anyTarget            ? tr("patient's target range shaded")
                     : anyNormal            ? tr("normal range, AAOS, shaded")
                                            : tr("no published normal range");
    if (m_channels.size() == 1) {
        const Curve& only = m_channels.front();
        m_chart->setTitle(
            only.measured
                ? tr("%1 (%2)").arg(angleChannelLabel(only.channel), shaded)
                : tr("%1: not measured (%2)").arg(angleChannelLabel(only.channel), shaded));
    } else {
        m_chart->setTitle(tr("Joint angles (%1)").arg(shaded));
    }
    // The legend names what is drawn. The angles that are not measured are named in a line of
    // their own below the chart, which wraps: as legend entries with "(not measured)" they cut
    // each other's German names once the Sensors dock narrows the page.
    QStringList notMeasured;
    for (Curve& curve : m_channels) {
        curve.series->setName(angleChannelLabel(curve.channel));
        for (QLegendMarker* marker : m_chart->legend()->markers(curve.series)) {
            marker->setVisible(curve.measured);
        }
        if (!curve.measured) {
            notMeasured << angleChannelLabel(curve.channel);
        }
    }
    m_notMeasuredLabel->setText(m_channels.size() > 1 && !notMeasured.isEmpty()
                                    ? tr("Not measured: %1").arg(notMeasured.join(tr(", ")))
                                    : QString());
    m_notMeasuredLabel->setVisible(!m_notMeasuredLabel->text().isEmpty());
    for (Curve& curve : m_channels) {
        curve.tableOneMin->setName(tr("Table 1 activity limits (paper)"));
    }
}

QString AngleChart::title() const {
    return m_chart->title();
}

void AngleChart::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void AngleChart::updateAngleRange() {
    double lowDeg = 0.0;
    double highDeg = 0.0;
    bool first = true;
    for (const Curve& curve : m_channels) {
        // Room for the shaded range, the Table 1 lines and neutral (0), so that switching the
        // lines on does not rescale the curves.
        const auto& info = motion::angleChannelInfo(curve.channel);
        const motion::AngleLimit shadedRange = m_targets.effective(curve.channel);
        const double minDeg =
            std::min({0.0, motion::radToDeg(info.limitMinRad),
                      motion::radToDeg(finiteOr(shadedRange.minRad, info.limitMinRad))});
        const double maxDeg =
            std::max({0.0, motion::radToDeg(info.limitMaxRad),
                      motion::radToDeg(finiteOr(shadedRange.maxRad, info.limitMaxRad))});
        // Leave room below and above the range so excursions past the limits stay visible.
        const double marginDeg = std::max(10.0, 0.15 * (maxDeg - minDeg));
        lowDeg = first ? minDeg - 2.0 * marginDeg : std::min(lowDeg, minDeg - 2.0 * marginDeg);
        highDeg = first ? maxDeg + marginDeg : std::max(highDeg, maxDeg + marginDeg);
        first = false;
    }
    m_angleAxis->setRange(lowDeg, highDeg);
    updateAngleTicks();
}

void AngleChart::updateAngleTicks() {
    const double spanDeg = m_angleAxis->max() - m_angleAxis->min();
    const double plotPx = m_chart->plotArea().height();
    if (!(spanDeg > 0.0) || !(plotPx > 0.0)) {
        return;
    }
    const double minSpacingPx = 2.0 * QFontMetricsF(m_angleAxis->labelsFont()).height();
    double intervalDeg = 30.0;
    for (const double candidateDeg : {30.0, 60.0, 90.0, 180.0}) {
        intervalDeg = candidateDeg;
        if (plotPx * candidateDeg / spanDeg >= minSpacingPx) {
            break;
        }
    }
    // Only on a change: a new interval lays the chart out again, which reports its plot area.
    if (intervalDeg != m_angleAxis->tickInterval()) {
        m_angleAxis->setTickInterval(intervalDeg);
    }
}

void AngleChart::setWindowS(double windowS) {
    m_windowS = std::clamp(windowS, kMinWindowS, kMaxWindowS);
}

void AngleChart::clear() {
    for (Curve& curve : m_channels) {
        curve.points.clear();
        drawCurve(curve);
    }
    updateMeasured();
    m_timeAxis->setRange(0.0, m_windowS);
    updateBands();
    updateCursor();
}

void AngleChart::appendSamples(const std::vector<session::AngleFrame>& samples) {
    if (samples.empty()) {
        return;
    }
    const double newestS = samples.back().timeS;
    const double oldestVisibleS = newestS - m_windowS;
    for (Curve& curve : m_channels) {
        const std::size_t channelIndex = motion::index(curve.channel);
        for (const auto& sample : samples) {
            const double v = sample.anglesRad[channelIndex];
            // No value (not measured, or not defined in this position) is kept as a gap marker:
            // the curve breaks there rather than bridging it with a straight line.
            curve.points.append(
                QPointF(sample.timeS, std::isfinite(v) ? motion::radToDeg(v)
                                                       : std::numeric_limits<double>::quiet_NaN()));
        }
        const auto firstKept =
            std::find_if(curve.points.begin(), curve.points.end(),
                         [&](const QPointF& p) { return p.x() >= oldestVisibleS; });
        curve.points.erase(curve.points.begin(), firstKept);
    }
    for (Curve& curve : m_channels) {
        drawCurve(curve);
    }
    updateMeasured();
    m_timeAxis->setRange(std::max(0.0, oldestVisibleS), std::max(m_windowS, newestS));
    updateBands();
    updateCursor();
}

void AngleChart::showSamples(const std::vector<session::AngleFrame>& samples, double fromS,
                             double toS) {
    for (Curve& curve : m_channels) {
        const std::size_t channelIndex = motion::index(curve.channel);
        curve.points.clear();
        curve.points.reserve(static_cast<qsizetype>(samples.size()));
        for (const auto& sample : samples) {
            const double v = sample.anglesRad[channelIndex];
            curve.points.append(
                QPointF(sample.timeS, std::isfinite(v) ? motion::radToDeg(v)
                                                       : std::numeric_limits<double>::quiet_NaN()));
        }
    }
    for (Curve& curve : m_channels) {
        drawCurve(curve);
    }
    updateMeasured();
    m_timeAxis->setRange(fromS, toS > fromS ? toS : fromS + 1.0);
    updateBands();
    updateCursor();
}

void AngleChart::setSpans(std::vector<ChartSpan> spans) {
    for (QAreaSeries* area : m_spanAreas) {
        if (area->chart() == m_chart) {
            m_chart->removeSeries(area);
        }
        delete area; // its boundary lines are its children
    }
    m_spanAreas.clear();
    for (QGraphicsSimpleTextItem* label : m_spanLabels) {
        delete label;
    }
    m_spanLabels.clear();
    m_spans = std::move(spans);
    for (std::size_t i = 0; i < m_spans.size(); ++i) {
        auto* area = new QAreaSeries;
        area->setUpperSeries(new QLineSeries(area));
        area->setLowerSeries(new QLineSeries(area));
        // Two greys in turn, so that steps one after the other stay apart.
        area->setBrush(i % 2 == 0 ? QColor(120, 120, 120, 28) : QColor(120, 120, 120, 52));
        area->setPen(QPen(QColor(120, 120, 120, 120), 1.0, Qt::DashLine));
        m_spanAreas.push_back(area);
        auto* label = new QGraphicsSimpleTextItem(m_spans[i].label, m_chart);
        label->setBrush(QColor(70, 70, 70));
        label->setZValue(10.0);
        m_spanLabels.push_back(label);
    }
    // Behind the curves: the chart draws its series in the order they were added.
    removeSeries();
    for (Curve& curve : m_channels) {
        curve.moreSeries.clear(); // deleted with the rest
    }
    rebuildSeries();
    retranslate();
    for (Curve& curve : m_channels) {
        drawCurve(curve);
    }
    updateMeasured();
    updateBands();
    updateCursor();
}

QStringList AngleChart::visibleSpanLabels() const {
    QStringList labels;
    for (const QGraphicsSimpleTextItem* label : m_spanLabels) {
        if (label->isVisible()) {
            labels << label->text();
        }
    }
    return labels;
}

void AngleChart::updateSpans() {
    const double lo = m_angleAxis->min();
    const double hi = m_angleAxis->max();
    for (std::size_t i = 0; i < m_spans.size(); ++i) {
        const ChartSpan& span = m_spans[i];
        m_spanAreas[i]->upperSeries()->replace(QList<QPointF>{{span.fromS, hi}, {span.toS, hi}});
        m_spanAreas[i]->lowerSeries()->replace(QList<QPointF>{{span.fromS, lo}, {span.toS, lo}});
        QGraphicsSimpleTextItem* label = m_spanLabels[i];
        const bool inView = span.toS > m_timeAxis->min() && span.fromS < m_timeAxis->max();
        label->setVisible(inView);
        if (inView) {
            const QPointF at = m_chart->mapToPosition(
                QPointF(std::max(span.fromS, m_timeAxis->min()), hi), m_spanAreas[i]);
            label->setPos(at + QPointF(4.0, 2.0));
        }
    }
}

void AngleChart::setCursorTimeS(std::optional<double> timeS) {
    m_cursorS = timeS;
    updateCursor();
}

void AngleChart::updateCursor() {
    updateSpans();
    if (!m_cursorS) {
        m_cursor->clear();
        return;
    }
    m_cursor->replace(
        QList<QPointF>{{*m_cursorS, m_angleAxis->min()}, {*m_cursorS, m_angleAxis->max()}});
}

void AngleChart::drawCurve(Curve& curve) {
    // Qt Charts joins every point of a series: each stretch of values between gaps gets its own
    // series (reused from frame to frame; one replace() per series and display frame).
    std::vector<QList<QPointF>> stretches(1);
    for (const QPointF& p : curve.points) {
        if (std::isfinite(p.y())) {
            stretches.back().append(p);
        } else if (!stretches.back().isEmpty()) {
            stretches.emplace_back();
        }
    }
    curve.series->replace(stretches.front());
    while (curve.moreSeries.size() + 1 < stretches.size()) {
        auto* series = new QLineSeries;
        series->setPen(curve.series->pen());
        m_chart->addSeries(series);
        series->attachAxis(m_timeAxis);
        series->attachAxis(m_angleAxis);
        hideFromLegend(m_chart, series);
        curve.moreSeries.push_back(series);
    }
    for (std::size_t i = 0; i < curve.moreSeries.size(); ++i) {
        if (i + 1 < stretches.size()) {
            curve.moreSeries[i]->replace(stretches[i + 1]);
        } else {
            curve.moreSeries[i]->clear();
        }
    }
}

void AngleChart::updateMeasured() {
    bool changed = false;
    for (Curve& curve : m_channels) {
        // Before the first sample nothing is known, and until the filters have settled
        // (kFilterSettleS after a node's first sample, plus a second for the frames to arrive)
        // an angle without a value is still coming: no "not measured" then (three of them at
        // start filled the legend and cut its German names, on a loaded machine too).
        const bool settling =
            curve.points.empty() ||
            curve.points.back().x() - curve.points.front().x() < motion::kFilterSettleS + 1.0;
        const bool measured =
            settling || std::any_of(curve.points.begin(), curve.points.end(),
                                    [](const QPointF& p) { return std::isfinite(p.y()); });
        changed = changed || measured != curve.measured;
        curve.measured = measured;
    }
    if (changed) {
        retranslate();
    }
}

std::optional<std::pair<double, double>> AngleChart::bandDeg(motion::AngleChannel channel) const {
    for (const Curve& curve : m_channels) {
        if (curve.channel != channel || curve.bandLower->count() == 0) {
            continue;
        }
        return std::pair{curve.bandLower->at(0).y(), curve.bandUpper->at(0).y()};
    }
    return std::nullopt;
}

bool AngleChart::bandIsTarget(motion::AngleChannel channel) const {
    return m_targets.target(channel).has_value();
}

std::optional<std::pair<double, double>>
AngleChart::tableOneLinesDeg(motion::AngleChannel channel) const {
    for (const Curve& curve : m_channels) {
        if (curve.channel != channel || curve.tableOneMin->count() == 0) {
            continue;
        }
        return std::pair{curve.tableOneMin->at(0).y(), curve.tableOneMax->at(0).y()};
    }
    return std::nullopt;
}

void AngleChart::setTableOneShown(bool shown) {
    m_tableOneCheck->setChecked(shown);
}

bool AngleChart::tableOneShown() const {
    return m_tableOneCheck->isChecked();
}

void AngleChart::setTargetRanges(const TargetRanges& targets) {
    m_targets = targets;
    updateAngleRange();
    updateBands();
    retranslate();
}

bool AngleChart::isMeasured(motion::AngleChannel channel) const {
    return std::any_of(m_channels.begin(), m_channels.end(), [&](const Curve& curve) {
        return curve.channel == channel && curve.measured;
    });
}

void AngleChart::updateBands() {
    const double t0 = m_timeAxis->min();
    const double t1 = m_timeAxis->max();
    const bool tableOne = m_tableOneCheck->isChecked();
    for (Curve& curve : m_channels) {
        const motion::AngleLimit range = m_targets.effective(curve.channel);
        if (!std::isfinite(range.minRad) && !std::isfinite(range.maxRad)) {
            // Nothing published in either direction (the plane of elevation): no band at all.
            curve.bandLower->clear();
            curve.bandUpper->clear();
        } else {
            // A direction without a published value is never flagged: unbounded to the edge.
            const double minDeg =
                std::isfinite(range.minRad) ? motion::radToDeg(range.minRad) : m_angleAxis->min();
            const double maxDeg =
                std::isfinite(range.maxRad) ? motion::radToDeg(range.maxRad) : m_angleAxis->max();
            curve.bandLower->replace(QList<QPointF>{{t0, minDeg}, {t1, minDeg}});
            curve.bandUpper->replace(QList<QPointF>{{t0, maxDeg}, {t1, maxDeg}});
        }
        if (tableOne) {
            const auto& info = motion::angleChannelInfo(curve.channel);
            const double minDeg = motion::radToDeg(info.limitMinRad);
            const double maxDeg = motion::radToDeg(info.limitMaxRad);
            curve.tableOneMin->replace(QList<QPointF>{{t0, minDeg}, {t1, minDeg}});
            curve.tableOneMax->replace(QList<QPointF>{{t0, maxDeg}, {t1, maxDeg}});
        } else {
            curve.tableOneMin->clear();
            curve.tableOneMax->clear();
        }
    }
    // One legend entry names the dashed lines while they are drawn.
    for (std::size_t i = 0; i < m_channels.size(); ++i) {
        for (QLegendMarker* marker : m_chart->legend()->markers(m_channels[i].tableOneMin)) {
            marker->setVisible(tableOne && i == 0);
        }
    }
    m_chart->legend()->setVisible(m_channels.size() > 1 || tableOne);
}

qsizetype AngleChart::pointCount() const {
    return m_channels.empty() ? 0 : points(m_channels.front().channel).size();
}

QList<QPointF> AngleChart::points(motion::AngleChannel channel) const {
    QList<QPointF> out;
    for (const Curve& curve : m_channels) {
        if (curve.channel == channel) {
            std::copy_if(curve.points.begin(), curve.points.end(), std::back_inserter(out),
                         [](const QPointF& p) { return std::isfinite(p.y()); });
        }
    }
    return out;
}

double AngleChart::visibleFromS() const {
    return m_timeAxis->min();
}

double AngleChart::visibleToS() const {
    return m_timeAxis->max();
}

} // namespace rehab::ui
