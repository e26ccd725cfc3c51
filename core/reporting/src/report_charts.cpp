// The report's charts: the range bars, the angle curves and the trend (see
// report_document_impl.h).
#include "rehab/motion/clinical_angles.h"
#include "rehab/reporting/body_sides.h"
#include "rehab/reporting/report_text.h"
#include "report_document_impl.h"

#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <map>

namespace rehab::reporting {

using namespace layout;

namespace {

/// A chart's horizontal grid lines from `lo` to `hi` every `step` degrees, each labelled at the
/// left, right-aligned in the 31 pt from `labelLeft`.
void drawValueGrid(QPainter& p, double labelLeft, const QRectF& plot, double lo, double hi,
                   double step, const QLocale& loc) {
    for (double v = lo; v <= hi + 1e-9; v += step) {
        const double y = plot.bottom() - (v - lo) / (hi - lo) * plot.height();
        p.setPen(QPen(kRule, 0.3));
        p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
        p.setPen(kMuted);
        p.drawText(QRectF(labelLeft, y - 6.0, 31.0, 12.0), Qt::AlignRight | Qt::AlignVCenter,
                   twoDigits(v, loc, 0));
    }
}

} // namespace

void ReportDocument::Impl::drawLegend(QPainter& p, QPointF at, const QFont& f,
                                      const std::vector<std::pair<QColor, QString>>& entries) {
    p.setFont(f);
    const QFontMetricsF fm(f, p.device());
    double x = at.x();
    for (const auto& [colour, label] : entries) {
        p.fillRect(QRectF(x, at.y() - 6.0, 10.0, 6.0), colour);
        x += 13.0;
        p.setPen(kInk);
        p.drawText(QPointF(x, at.y()), label);
        x += fm.horizontalAdvance(label) + 12.0;
    }
}

void ReportDocument::Impl::addRangeChart(Layouter& layouter) const {
    const std::vector<QString> channels = chartedChannels();
    if (channels.empty())
        return;
    double lo = 0.0;
    double hi = 0.0;
    for (const QString& channel : channels) {
        for (const ReportSession* s :
             {&content.session, content.after ? &*content.after : nullptr}) {
            if (!s)
                continue;
            if (const AngleSummary* a = findAngle(*s, channel)) {
                const auto normal = normalRangeDeg(*a);
                for (std::optional<double> v :
                     {a->minDeg(), a->maxDeg(),
                      normal ? std::optional(normal->first) : std::nullopt,
                      normal ? std::optional(normal->second) : std::nullopt}) {
                    if (v) {
                        lo = std::min(lo, *v);
                        hi = std::max(hi, *v);
                    }
                }
            }
        }
    }
    const double step = niceStep(hi - lo, 8);
    lo = std::floor(lo / step) * step;
    hi = std::ceil(hi / step) * step;
    if (hi <= lo)
        hi = lo + step;
    const double labelWidth = 150.0;
    const bool comparison = content.isComparison();
    const QFont small = font(kSmallSize);
    const QFont label = font(kTableSize);
    const QLocale loc = locale;
    auto xOf = [lo, hi, labelWidth](const QRectF& r, double value) {
        const double plotLeft = r.left() + labelWidth;
        return plotLeft + (value - lo) / (hi - lo) * (r.right() - 8.0 - plotLeft);
    };
    std::vector<std::pair<QColor, QString>> legend = {
        {kNormalFill, ReportText::tr("Normal range (AAOS)")}};
    if (comparison) {
        legend.emplace_back(kBefore, ReportText::tr("Before"));
        legend.emplace_back(kAfter, ReportText::tr("After"));
    } else {
        legend.emplace_back(kBefore, ReportText::tr("Range reached"));
    }
    const Block header{
        28.0, [=](QPainter& p, const QRectF& r) {
            drawLegend(p, QPointF(r.left() + labelWidth, r.top() + 9.0), small, legend);
            p.setFont(small);
            p.setPen(kMuted);
            for (double v = lo; v <= hi + 1e-9; v += step) {
                const double x = xOf(r, v);
                p.drawText(QRectF(x - 20.0, r.top() + 13.0, 40.0, 12.0), Qt::AlignCenter,
                           twoDigits(v, loc, 0) + QStringLiteral("°"));
            }
            p.setPen(QPen(kRule, 0.5));
            p.drawLine(QPointF(r.left(), r.bottom()), QPointF(r.right(), r.bottom()));
        }};
    const double rowHeight = comparison ? 17.0 : 13.0;
    std::vector<Block> rows;
    for (const QString& channel : channels) {
        const AngleSummary* b = findAngle(content.session, channel);
        const AngleSummary* a = comparison ? findAngle(*content.after, channel) : nullptr;
        const auto normal = normalRangeDeg(b ? *b : *a);
        const std::optional<AngleSummary> before =
            b ? std::optional<AngleSummary>(*b) : std::nullopt;
        const std::optional<AngleSummary> after =
            a ? std::optional<AngleSummary>(*a) : std::nullopt;
        const QString name = ReportText::angleName(channel);
        rows.push_back(
            {rowHeight, [=](QPainter& p, const QRectF& r) {
                 p.setFont(label);
                 p.setPen(kInk);
                 p.drawText(QRectF(r.left(), r.top(), labelWidth - 6.0, r.height()),
                            Qt::AlignLeft | Qt::AlignVCenter, name);
                 p.setPen(QPen(kRule, 0.3));
                 for (double v = lo; v <= hi + 1e-9; v += step) {
                     const double x = xOf(r, v);
                     p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
                 }
                 if (normal) {
                     const double x0 = xOf(r, normal->first);
                     const double x1 = xOf(r, normal->second);
                     p.fillRect(QRectF(x0, r.top() + 1.5, x1 - x0, r.height() - 3.0), kNormalFill);
                 }
                 const double barHeight = comparison ? 5.0 : 6.0;
                 auto bar = [&](const std::optional<AngleSummary>& s, double y, QColor colour) {
                     if (!s || !s->measured())
                         return;
                     const double x0 = xOf(r, *s->minDeg());
                     const double x1 = xOf(r, *s->maxDeg());
                     p.fillRect(QRectF(x0, y, std::max(0.8, x1 - x0), barHeight), colour);
                 };
                 const double mid = r.center().y();
                 if (comparison) {
                     bar(before, mid - barHeight - 0.5, kBefore);
                     bar(after, mid + 0.5, kAfter);
                 } else {
                     bar(before, mid - barHeight / 2.0, kBefore);
                 }
             }});
    }
    layouter.addGroup(
        {heading(comparison ? ReportText::tr("Range reached, before and after")
                            : ReportText::tr("Range reached against the normal range")),
         header, rows.front()});
    layouter.setRepeatedHeader(header);
    for (std::size_t i = 1; i < rows.size(); ++i)
        layouter.add(rows[i]);
    layouter.setRepeatedHeader(std::nullopt);
    layouter.addSpace(8.0);
}

ReportDocument::Impl::Axis ReportDocument::Impl::axisFor(double lo, double hi, int ticks) {
    if (!(hi > lo)) {
        lo -= 1.0;
        hi += 1.0;
    }
    Axis axis;
    axis.step = niceStep(hi - lo, ticks);
    axis.lo = std::floor(lo / axis.step) * axis.step;
    axis.hi = std::ceil(hi / axis.step) * axis.step;
    return axis;
}

Block ReportDocument::Impl::curveChart(const QString& channel, const ReportCurve* before,
                                       const ReportCurve* after, const AngleSummary* limits,
                                       const std::vector<ReportMarker>& markers) const {
    double tMax = 1.0;
    double vLo = 0.0;
    double vHi = 0.0;
    for (const ReportCurve* c : {before, after}) {
        if (!c)
            continue;
        if (!c->timeS.empty())
            tMax = std::max(tMax, c->timeS.back());
        for (double v : c->valuesDeg) {
            vLo = std::min(vLo, v);
            vHi = std::max(vHi, v);
        }
    }
    const auto normal = limits ? normalRangeDeg(*limits) : std::nullopt;
    if (normal) {
        vLo = std::min(vLo, normal->first);
        vHi = std::max(vHi, normal->second);
    }
    const Axis y = axisFor(vLo, vHi, 5);
    const Axis x = axisFor(0.0, tMax, 8);
    const QFont small = font(kSmallSize);
    const QFont titleFont = font(kTableSize, true);
    const QString title = ReportText::angleName(channel);
    const QString xLabel = ReportText::tr("Time (s)");
    const QString yLabel = ReportText::tr("Angle (°)");
    const std::optional<ReportCurve> b =
        before ? std::optional<ReportCurve>(*before) : std::nullopt;
    const std::optional<ReportCurve> a = after ? std::optional<ReportCurve>(*after) : std::nullopt;
    const std::optional<double> limitLo = normal ? std::optional(normal->first) : std::nullopt;
    const std::optional<double> limitHi = normal ? std::optional(normal->second) : std::nullopt;
    const QLocale loc = locale;
    std::vector<std::pair<QColor, QString>> legend;
    if (a) {
        legend = {{kBefore, ReportText::tr("Before")}, {kAfter, ReportText::tr("After")}};
    }
    legend.emplace_back(kLimit, ReportText::tr("Normal limits"));
    return {
        150.0, [=](QPainter& p, const QRectF& r) {
            p.setFont(titleFont);
            p.setPen(kInk);
            p.drawText(QRectF(r.left(), r.top(), r.width(), 14.0), Qt::AlignLeft | Qt::AlignVCenter,
                       title);
            drawLegend(p, QPointF(r.left() + 200.0, r.top() + 10.0), small, legend);
            const QRectF plot(r.left() + 34.0, r.top() + 18.0, r.width() - 42.0, r.height() - 44.0);
            auto px = [&](double t) {
                return plot.left() + (t - x.lo) / (x.hi - x.lo) * plot.width();
            };
            auto py = [&](double v) {
                return plot.bottom() - (v - y.lo) / (y.hi - y.lo) * plot.height();
            };
            p.setFont(small);
            drawValueGrid(p, r.left(), plot, y.lo, y.hi, y.step, loc);
            for (double t = x.lo; t <= x.hi + 1e-9; t += x.step) {
                p.setPen(QPen(kRule, 0.3));
                p.drawLine(QPointF(px(t), plot.top()), QPointF(px(t), plot.bottom()));
                p.setPen(kMuted);
                p.drawText(QRectF(px(t) - 20.0, plot.bottom() + 2.0, 40.0, 10.0), Qt::AlignCenter,
                           twoDigits(t, loc, 0));
            }
            p.drawText(QRectF(plot.left(), plot.bottom() + 12.0, plot.width(), 10.0),
                       Qt::AlignCenter, xLabel);
            p.save();
            p.translate(r.left() + 6.0, plot.center().y());
            p.rotate(-90.0);
            p.drawText(QRectF(-40.0, -6.0, 80.0, 10.0), Qt::AlignCenter, yLabel);
            p.restore();
            p.setPen(QPen(kLimit, 0.8, Qt::DashLine));
            for (std::optional<double> limit : {limitLo, limitHi}) {
                if (limit)
                    p.drawLine(QPointF(plot.left(), py(*limit)), QPointF(plot.right(), py(*limit)));
            }
            p.setPen(QPen(kMuted, 0.5, Qt::DotLine));
            for (const ReportMarker& m : markers) {
                if (m.timeS >= x.lo && m.timeS <= x.hi) {
                    p.drawLine(QPointF(px(m.timeS), plot.top()),
                               QPointF(px(m.timeS), plot.bottom()));
                }
            }
            p.save();
            p.setClipRect(plot);
            p.setRenderHint(QPainter::Antialiasing, true);
            for (const auto& [curve, colour] : {std::pair{b, kBefore}, std::pair{a, kAfter}}) {
                if (!curve || curve->timeS.empty())
                    continue;
                QPainterPath path;
                path.moveTo(px(curve->timeS.front()), py(curve->valuesDeg.front()));
                for (std::size_t i = 1; i < curve->timeS.size(); ++i)
                    path.lineTo(px(curve->timeS[i]), py(curve->valuesDeg[i]));
                p.setPen(QPen(colour, 0.8));
                p.drawPath(path);
            }
            p.restore();
        }};
}

const ReportCurve* ReportDocument::Impl::findCurve(const ReportSession& s, const QString& channel) {
    for (const ReportCurve& c : s.curves) {
        if (c.channel == channel)
            return &c;
    }
    return nullptr;
}

void ReportDocument::Impl::addCurves(Layouter& layouter) const {
    std::vector<QString> channels;
    for (const ReportCurve& c : content.session.curves)
        channels.push_back(c.channel);
    if (content.after) {
        for (const ReportCurve& c : content.after->curves) {
            if (std::find(channels.begin(), channels.end(), c.channel) == channels.end())
                channels.push_back(c.channel);
        }
    }
    if (channels.empty())
        return;
    bool first = true;
    for (const QString& channel : channels) {
        const ReportCurve* b = findCurve(content.session, channel);
        const ReportCurve* a = content.after ? findCurve(*content.after, channel) : nullptr;
        const AngleSummary* limits = findAngle(content.session, channel);
        if (!limits && content.after)
            limits = findAngle(*content.after, channel);
        const std::vector<ReportMarker> markers =
            content.isComparison() ? std::vector<ReportMarker>{} : content.session.markers;
        const Block chart = curveChart(channel, b, a, limits, markers);
        if (first) {
            const QString title =
                content.byProtocolStep
                    ? ReportText::tr("Angle curves by protocol step (time from the step's start)")
                : content.isComparison()
                    ? ReportText::tr(
                          "Angle curves, whole sessions (time from each session's start)")
                    : ReportText::tr("Angle curves (dotted lines: markers)");
            layouter.addGroup({heading(title), chart});
            first = false;
        } else {
            layouter.add(chart);
        }
        layouter.addSpace(4.0);
    }
    layouter.addSpace(6.0);
}

void ReportDocument::Impl::addTrend(Layouter& layouter) const {
    std::vector<ReportTrend> trends;
    for (const ReportTrend& t : content.trends) {
        if (!t.points.empty())
            trends.push_back(t);
    }
    if (trends.empty())
        return;
    std::size_t sessionCount = 0;
    QDateTime first;
    QDateTime last;
    double vHi = 0.0;
    for (const ReportTrend& t : trends) {
        sessionCount = std::max(sessionCount, t.points.size());
        for (const ReportTrendPoint& point : t.points) {
            if (!first.isValid() || point.startedAtUtc < first)
                first = point.startedAtUtc;
            if (!last.isValid() || point.startedAtUtc > last)
                last = point.startedAtUtc;
            vHi = std::max(vHi, point.rangeDeg);
        }
    }
    const QString title = ReportText::tr("Trend of the range over the patient's sessions");
    if (sessionCount < 2) {
        layouter.addGroup(
            {heading(title), textLine(ReportText::tr("Only one session so far: no trend yet."),
                                      kBodySize, kMuted)});
        layouter.addSpace(6.0);
        return;
    }
    const Axis y = axisFor(0.0, vHi, 5);
    const double spanS = std::max(1.0, static_cast<double>(first.secsTo(last)));
    const QFont small = font(kSmallSize);
    const QLocale loc = locale;
    std::vector<std::pair<QColor, QString>> legend;
    for (std::size_t i = 0; i < trends.size() && i < kSeries.size(); ++i)
        legend.emplace_back(kSeries[i], ReportText::angleName(trends[i].channel));
    const QString yLabel = ReportText::tr("Range (°)");
    const bool yearOnly = content.pseudonymised;
    const Block chart{
        170.0, [=](QPainter& p, const QRectF& r) {
            drawLegend(p, QPointF(r.left() + 34.0, r.top() + 8.0), small, legend);
            const QRectF plot(r.left() + 34.0, r.top() + 18.0, r.width() - 50.0, r.height() - 40.0);
            auto px = [&](const QDateTime& t) {
                return plot.left() + static_cast<double>(first.secsTo(t)) / spanS * plot.width();
            };
            auto py = [&](double v) {
                return plot.bottom() - (v - y.lo) / (y.hi - y.lo) * plot.height();
            };
            p.setFont(small);
            drawValueGrid(p, r.left(), plot, y.lo, y.hi, y.step, loc);
            p.save();
            p.translate(r.left() + 6.0, plot.center().y());
            p.rotate(-90.0);
            p.drawText(QRectF(-40.0, -6.0, 80.0, 10.0), Qt::AlignCenter, yLabel);
            p.restore();
            // Date labels under the sessions of the first series, thinned to fit.
            p.setPen(kMuted);
            double lastLabelRight = -1e9;
            // Two sessions of one day are told apart by their time.
            bool sameDay = false;
            const auto& points = trends.front().points;
            for (std::size_t i = 1; i < points.size(); ++i) {
                sameDay = sameDay || points[i].startedAtUtc.toLocalTime().date() ==
                                         points[i - 1].startedAtUtc.toLocalTime().date();
            }
            for (const ReportTrendPoint& point : points) {
                const double x = px(point.startedAtUtc);
                const QDateTime local = point.startedAtUtc.toLocalTime();
                const QString text = yearOnly  ? QString::number(local.date().year())
                                     : sameDay ? local.toString(QStringLiteral("yyyy-MM-dd HH:mm"))
                                               : local.date().toString(Qt::ISODate);
                const double w = QFontMetricsF(small, p.device()).horizontalAdvance(text);
                if (x - w / 2.0 > lastLabelRight + 4.0) {
                    p.drawText(QRectF(x - w / 2.0 - 2.0, plot.bottom() + 3.0, w + 4.0, 10.0),
                               Qt::AlignCenter, text);
                    lastLabelRight = x + w / 2.0;
                }
            }
            p.setRenderHint(QPainter::Antialiasing, true);
            for (std::size_t i = 0; i < trends.size() && i < kSeries.size(); ++i) {
                QPainterPath path;
                bool started = false;
                for (const ReportTrendPoint& point : trends[i].points) {
                    const QPointF at(px(point.startedAtUtc), py(point.rangeDeg));
                    if (started)
                        path.lineTo(at);
                    else
                        path.moveTo(at);
                    started = true;
                }
                p.setPen(QPen(kSeries[i], 1.0));
                p.setBrush(Qt::NoBrush);
                p.drawPath(path);
                p.setBrush(kSeries[i]);
                for (const ReportTrendPoint& point : trends[i].points)
                    p.drawEllipse(QPointF(px(point.startedAtUtc), py(point.rangeDeg)), 1.8, 1.8);
            }
            p.setBrush(Qt::NoBrush);
        }};
    layouter.addGroup({heading(title), chart});
    layouter.addSpace(8.0);
}

} // namespace rehab::reporting
