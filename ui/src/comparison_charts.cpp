// The Compare page's charts: the range bars, the curves of one angle and the trend over sessions.
#include "comparison_support.h"
#include "rehab/session/user_message.h"

#include <algorithm>
#include <iterator>

namespace rehab::ui {

using namespace comparison;

QString ComparisonPage::barTitle() const {
    return m_barChart->title();
}

QString ComparisonPage::curveTitle() const {
    return m_curveChart->title();
}

void ComparisonPage::fillBarChart() {
    m_barSeries->clear();
    removeAxes(m_barChart);
    auto* before = new QBarSet(tr("Before"));
    before->setColor(kBeforeColor);
    auto* after = new QBarSet(tr("After"));
    after->setColor(kAfterColor);
    auto* normal = new QBarSet(tr("Normal (AAOS)"));
    normal->setColor(kNormalColor);
    // Only the angles that moved: a joint that stayed still in both sessions has nothing to show
    // but its normal range, and 26 groups of bars would leave no room for the names. The table
    // lists every angle. Bottom to top, so that the chart reads in the table's order.
    // By protocol step, every step has its group (each was asked for), named by its number in
    // the session before (after, when only that one performed it).
    m_barCategories.clear();
    double top = 10.0;
    for (auto it = m_comparison.angles.rbegin(); it != m_comparison.angles.rend(); ++it) {
        const storage::AngleComparison& angle = *it;
        if (!m_comparison.byProtocolStep &&
            std::max(angle.before.rangeDeg(), angle.after.rangeDeg()) <
                motion::kMinRangeForRelativeChangeDeg) {
            continue;
        }
        const auto& step = angle.beforeStep ? angle.beforeStep : angle.afterStep;
        m_barCategories
            << (m_comparison.byProtocolStep && step
                    ? tr("Step %1: %2").arg(step->stepIndex + 1).arg(channelLabel(angle.channel))
                    : channelLabel(angle.channel));
        const auto limits = normalLimitsDeg(angle.channel);
        const double normalDeg = limits ? limits->second - limits->first : 0.0;
        before->append(angle.before.rangeDeg());
        after->append(angle.after.rangeDeg());
        normal->append(normalDeg);
        top = std::max({top, angle.before.rangeDeg(), angle.after.rangeDeg(), normalDeg});
    }
    m_barChart->setTitle(
        m_comparison.byProtocolStep
            ? tr("Range of motion per protocol step, each session over its own step (°)")
        : m_barCategories.size() == static_cast<qsizetype>(m_comparison.angles.size())
            ? tr("Range of motion per angle, whole sessions (°)")
            : tr("Range of motion of the angles that moved at least %1°, whole sessions (°)")
                  .arg(number(motion::kMinRangeForRelativeChangeDeg, 0)));
    m_barSeries->append(before);
    m_barSeries->append(after);
    m_barSeries->append(normal);
    auto* categoryAxis = new QBarCategoryAxis;
    categoryAxis->append(m_barCategories);
    auto* valueAxis = new QValueAxis;
    valueAxis->setRange(0.0, std::ceil(top * 1.1 / 10.0) * 10.0);
    // No axis title: the chart's title names the range and its unit, and the height is the
    // groups' (see the legend).
    valueAxis->setLabelFormat(QStringLiteral("%.0f"));
    m_barChart->addAxis(categoryAxis, Qt::AlignLeft);
    m_barChart->addAxis(valueAxis, Qt::AlignBottom);
    m_barSeries->attachAxis(categoryAxis);
    m_barSeries->attachAxis(valueAxis);
}

void ComparisonPage::fillChannelCombos() {
    m_updating = true;
    const QString previousCurve = m_curveChannel->currentData().toString();
    m_curveChannel->clear();
    for (const storage::AngleComparison& angle : m_comparison.angles) {
        m_curveChannel->addItem(channelLabel(angle.channel), angle.channel);
    }
    // Default: the headline's angle (the affected side's largest change), the table's first row.
    int curveIndex = m_curveChannel->findData(previousCurve);
    if (curveIndex < 0 && !m_comparison.angles.empty()) {
        curveIndex = 0;
    }
    m_curveChannel->setCurrentIndex(curveIndex);

    // The trend can show any angle some session of the patient measured.
    const QString previousTrend = m_trendChannel->currentData().toString();
    std::set<QString> channels;
    for (const auto& s : m_sessions) {
        for (const auto& summary : s.summaries) {
            if (summary.sampleCount > 0) {
                channels.insert(storage::channelNameOf(summary));
            }
        }
    }
    m_trendChannel->clear();
    for (const QString& channel : channels) {
        m_trendChannel->addItem(channelLabel(channel), channel);
    }
    // The headline's angle first, as the curves; else what was shown before.
    int trendIndex = m_trendChannel->findData(m_curveChannel->currentData());
    if (trendIndex < 0) {
        trendIndex = m_trendChannel->findData(previousTrend);
    }
    if (trendIndex < 0 && m_trendChannel->count() > 0) {
        trendIndex = 0;
    }
    m_trendChannel->setCurrentIndex(trendIndex);
    m_updating = false;
}

void ComparisonPage::updateCurves() {
    // Every request counts, also one with nothing to read: an answer still coming is stale then.
    const std::uint64_t generation = ++m_curveGeneration;
    m_beforeCurve->clear();
    m_afterCurve->clear();
    m_curveNormalMin->clear();
    m_curveNormalMax->clear();
    removeAxes(m_curveChart);
    const QString channel = m_curveChannel->currentData().toString();
    if (channel.isEmpty() || m_comparison.angles.empty()) {
        m_curveChart->setTitle(tr("No angle to draw"));
        m_curveShownGeneration = generation;
        return;
    }
    const auto row = std::find_if(m_comparison.angles.begin(), m_comparison.angles.end(),
                                  [&](const auto& a) { return a.channel == channel; });
    // By protocol step: each session's curve is its step of the movement (none where that session
    // did not perform it), on the step's own clock, so that the two repetitions lie one over the
    // other; without protocols, the whole sessions. A session that did not perform the step has
    // nothing to read (sessionId 0).
    const bool hasRow = row != m_comparison.angles.end();
    std::vector<session::CurveRequest> requests;
    for (const auto& [sessionId, step] :
         {std::pair{m_comparison.beforeSessionId,
                    hasRow ? row->beforeStep : std::optional<storage::StepWindow>()},
          std::pair{m_comparison.afterSessionId,
                    hasRow ? row->afterStep : std::optional<storage::StepWindow>()}}) {
        session::CurveRequest request;
        request.sessionId = sessionId;
        request.channel = channel;
        if (m_comparison.byProtocolStep) {
            if (!step) {
                request.sessionId = 0;
            } else {
                request.windowed = true;
                request.fromS = step->startS;
                request.toS = step->endS;
            }
        }
        requests.push_back(request);
    }
    std::vector<session::CurveRequest> toRead;
    std::copy_if(requests.begin(), requests.end(), std::back_inserter(toRead),
                 [](const session::CurveRequest& request) { return request.sessionId != 0; });
    // Read off the window's thread (two long sessions' curves take tens of milliseconds); a newer
    // request (another angle, another pair) makes this one's answer stale.
    m_curveChart->setTitle(tr("Reading the curves of %1...").arg(channelLabel(channel)));
    m_context.comparisons().curves(
        std::move(toRead), this,
        [this, generation, channel, requests](const session::ComparisonQueries::CurvesResult& r) {
            if (generation != m_curveGeneration) {
                return;
            }
            if (!r) {
                m_curveChart->setTitle(
                    tr("The curves could not be read: %1").arg(session::userMessage(r.error())));
            } else {
                std::vector<storage::AngleSeries> both;
                std::size_t next = 0;
                for (const session::CurveRequest& request : requests) {
                    both.push_back(request.sessionId != 0 ? (*r)[next++]
                                                          : storage::AngleSeries{channel, {}, {}});
                }
                showCurves(channel, both[0], both[1]);
            }
            m_curveShownGeneration = generation;
            Q_EMIT curvesShown();
        });
}

void ComparisonPage::showCurves(const QString& channel, const storage::AngleSeries& beforeSeries,
                                const storage::AngleSeries& afterSeries) {
    const auto row = std::find_if(m_comparison.angles.begin(), m_comparison.angles.end(),
                                  [&](const auto& a) { return a.channel == channel; });
    if (m_comparison.byProtocolStep && row == m_comparison.angles.end()) {
        return; // not this comparison's angle any more (the answer of a stale request)
    }
    setSeriesPoints(m_beforeCurve, beforeSeries);
    setSeriesPoints(m_afterCurve, afterSeries);
    if (beforeSeries.timeS.empty() && afterSeries.timeS.empty()) {
        m_curveChart->setTitle(
            tr("%1: these sessions stored no curve, only their ranges").arg(channelLabel(channel)));
        return;
    }
    if (!m_comparison.byProtocolStep) {
        m_curveChart->setTitle(
            tr("%1, whole sessions (time from each session's start; not both recorded with a "
               "protocol)")
                .arg(channelLabel(channel)));
    } else if (beforeSeries.timeS.empty() || afterSeries.timeS.empty()) {
        m_curveChart->setTitle(
            (beforeSeries.timeS.empty()
                 ? tr("%1, its protocol step (time from the step's start); not performed before")
                 : tr("%1, its protocol step (time from the step's start); not performed after"))
                .arg(channelLabel(channel)));
    } else {
        m_curveChart->setTitle(
            tr("%1, protocol step %2 before and step %3 after (time from the step's start)")
                .arg(channelLabel(channel))
                .arg(row->beforeStep->stepIndex + 1)
                .arg(row->afterStep->stepIndex + 1));
    }
    double lastS = 1.0;
    double lowDeg = 0.0;
    double highDeg = 10.0;
    for (const QLineSeries* series : {m_beforeCurve, m_afterCurve}) {
        for (const QPointF& p : series->points()) {
            lastS = std::max(lastS, p.x());
            lowDeg = std::min(lowDeg, p.y());
            highDeg = std::max(highDeg, p.y());
        }
    }
    // The published bounds of both directions, each drawn where it exists.
    if (const auto channelId = channelOf(channel)) {
        const motion::AngleLimit& normal = motion::normativeRange(*channelId).normal;
        for (const auto& [rad, line] : {std::pair{normal.minRad, m_curveNormalMin},
                                        std::pair{normal.maxRad, m_curveNormalMax}}) {
            if (std::isfinite(rad)) {
                const double deg = motion::radToDeg(rad);
                line->replace(QList<QPointF>{{0.0, deg}, {lastS, deg}});
                lowDeg = std::min(lowDeg, deg);
                highDeg = std::max(highDeg, deg);
            }
        }
    }
    auto* timeAxis = new QValueAxis;
    timeAxis->setRange(0.0, lastS);
    timeAxis->setTitleText(tr("Time (s)"));
    auto* angleAxis = new QValueAxis;
    const double marginDeg = 0.05 * (highDeg - lowDeg) + 1.0;
    angleAxis->setRange(lowDeg - marginDeg, highDeg + marginDeg);
    angleAxis->setTitleText(tr("Angle (°)"));
    angleAxis->setLabelFormat(QStringLiteral("%.0f"));
    timeAxis->setLabelFormat(QStringLiteral("%.0f"));
    m_curveChart->addAxis(timeAxis, Qt::AlignBottom);
    m_curveChart->addAxis(angleAxis, Qt::AlignLeft);
    for (QLineSeries* series : {m_beforeCurve, m_afterCurve, m_curveNormalMin, m_curveNormalMax}) {
        series->attachAxis(timeAxis);
        series->attachAxis(angleAxis);
    }
}

void ComparisonPage::updateTrend() {
    const std::uint64_t generation = ++m_trendGeneration;
    m_trendSeries->clear();
    m_trendPoints->clear();
    m_trendNormal->clear();
    removeAxes(m_trendChart);
    const auto patient = m_context.currentPatientId();
    const QString channel = m_trendChannel->currentData().toString();
    if (!patient || channel.isEmpty()) {
        m_trendChart->setTitle(tr("No angle to draw"));
        m_trendShownGeneration = generation;
        return;
    }
    m_trendChart->setTitle(tr("Reading the trend of %1...").arg(channelLabel(channel)));
    m_context.comparisons().trend(
        *patient, channel, this,
        [this, generation, channel](const session::ComparisonQueries::TrendResult& trend) {
            if (generation != m_trendGeneration) {
                return;
            }
            showTrend(channel, trend);
            m_trendShownGeneration = generation;
            Q_EMIT trendShown();
        });
}

void ComparisonPage::showTrend(const QString& channel,
                               const session::ComparisonQueries::TrendResult& trend) {
    if (!trend) {
        m_trendChart->setTitle(
            tr("The trend could not be read: %1").arg(session::userMessage(trend.error())));
        return;
    }
    m_trendChart->setTitle(tr("%1: range of motion per session").arg(channelLabel(channel)));
    QList<QPointF> points;
    double highDeg = 10.0;
    for (const storage::TrendPoint& point : *trend) {
        points.append(QPointF(static_cast<double>(point.startedAtUtc.toMSecsSinceEpoch()),
                              point.summary.rangeDeg()));
        highDeg = std::max(highDeg, point.summary.rangeDeg());
    }
    m_trendSeries->replace(points);
    m_trendPoints->replace(points);
    if (points.isEmpty()) {
        return;
    }
    // A single session still gets an axis some hours wide around it.
    constexpr double kHalfDayMs = 12.0 * 3600.0 * 1000.0;
    double firstMs = points.front().x();
    double lastMs = points.back().x();
    const double padMs = std::max(kHalfDayMs / 12.0, 0.05 * (lastMs - firstMs));
    firstMs -= padMs;
    lastMs += padMs;
    if (const auto limits = normalLimitsDeg(channel)) {
        const double normalDeg = limits->second - limits->first;
        m_trendNormal->append(firstMs, normalDeg);
        m_trendNormal->append(lastMs, normalDeg);
        highDeg = std::max(highDeg, normalDeg);
    }
    auto* dateAxis = new QDateTimeAxis;
    dateAxis->setRange(QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(firstMs)),
                       QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(lastMs)));
    // Sessions of one day or two would all be labelled with the same date: show the time too.
    constexpr double kThreeDaysMs = 3.0 * 24.0 * 3600.0 * 1000.0;
    dateAxis->setFormat(lastMs - firstMs < kThreeDaysMs ? QStringLiteral("yyyy-MM-dd HH:mm")
                                                        : QStringLiteral("yyyy-MM-dd"));
    dateAxis->setTitleText(tr("Session date"));
    auto* valueAxis = new QValueAxis;
    valueAxis->setRange(0.0, std::ceil(highDeg * 1.1 / 10.0) * 10.0);
    // Short: the title runs along the trend's plot, which is low at 1280x800.
    valueAxis->setTitleText(tr("Range (°)"));
    valueAxis->setLabelFormat(QStringLiteral("%.0f"));
    m_trendChart->addAxis(dateAxis, Qt::AlignBottom);
    m_trendChart->addAxis(valueAxis, Qt::AlignLeft);
    for (QXYSeries* series :
         {static_cast<QXYSeries*>(m_trendSeries), static_cast<QXYSeries*>(m_trendPoints),
          static_cast<QXYSeries*>(m_trendNormal)}) {
        series->attachAxis(dateAxis);
        series->attachAxis(valueAxis);
    }
}

} // namespace rehab::ui
