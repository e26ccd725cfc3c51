// The live range bars.
#include "rehab/ui/range_bars.h"

#include "rehab/motion/normative_ranges.h"
#include "rehab/motion/units.h"
#include "rehab/ui/angle_chart.h"

#include <QEvent>
#include <QHelpEvent>
#include <QLocale>
#include <QPainter>
#include <QToolTip>
#include <algorithm>
#include <cmath>
#include <limits>

namespace rehab::ui {

double shownDegrees(double degrees) {
    const double tenths = std::round(degrees * 10.0) / 10.0;
    return tenths == 0.0 ? 0.0 : tenths; // -0.0 == 0.0: the sign of a zero goes
}

namespace {

constexpr int kRowPaddingPx = 3;
constexpr int kMarkerWidthPx = 5;
// The bar's scale reaches this far beyond the normal range on each side (a share of the range, at
// least kMinScaleMarginDeg), so that values a little outside it are placed truthfully.
constexpr double kScaleMarginShare = 0.25;
constexpr double kMinScaleMarginDeg = 15.0;

const QColor kTrackColor(222, 226, 230);
const QColor kNormalBandColor(190, 222, 196);
const QColor kWarningRowColor(253, 231, 214);

/// The text of one bound, "–" where the direction has no published value.
QString boundText(double deg) {
    return std::isfinite(deg) ? RangeBars::tr("%1\u00b0").arg(QLocale().toString(deg, 'f', 0))
                              : QStringLiteral("\u2013");
}

} // namespace

RangeBars::RangeBars(QWidget* parent)
    : QWidget(parent) {
    m_valuesRad.fill(std::numeric_limits<double>::quiet_NaN());
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Minimum);
}

QColor RangeBars::normalColor() {
    return {46, 125, 50};
}

QColor RangeBars::warningColor() {
    return {214, 84, 0};
}

void RangeBars::setChannels(const std::vector<motion::AngleChannel>& channels) {
    m_channels = channels;
    updateGeometry();
    update();
}

void RangeBars::setValues(const motion::AngleValues& anglesRad) {
    m_valuesRad = anglesRad;
    update();
}

void RangeBars::clearValues() {
    m_valuesRad.fill(std::numeric_limits<double>::quiet_NaN());
    update();
}

double RangeBars::valueDeg(motion::AngleChannel channel) const {
    const bool shown = std::find(m_channels.begin(), m_channels.end(), channel) != m_channels.end();
    const double v = m_valuesRad[motion::index(channel)];
    return shown && std::isfinite(v) ? motion::radToDeg(v)
                                     : std::numeric_limits<double>::quiet_NaN();
}

bool RangeBars::isOutOfRange(motion::AngleChannel channel) const {
    const double v = m_valuesRad[motion::index(channel)];
    // Flagged against the published normal range (both directions) or the patient's target,
    // never Table 1's activity limits.
    return std::isfinite(v) && motion::isOutOfRange(v, m_targets.effective(channel));
}

void RangeBars::setTargetRanges(const TargetRanges& targets) {
    m_targets = targets;
    update();
}

std::pair<double, double> RangeBars::shownRangeDeg(motion::AngleChannel channel) const {
    const motion::AngleLimit range = m_targets.effective(channel);
    return {motion::radToDeg(range.minRad), motion::radToDeg(range.maxRad)};
}

QString RangeBars::toolTipText(motion::AngleChannel channel) const {
    const auto [minDeg, maxDeg] = shownRangeDeg(channel);
    if (!std::isfinite(minDeg) && !std::isfinite(maxDeg)) {
        return tr("%1: no published normal range").arg(angleChannelLabel(channel));
    }
    return (m_targets.target(channel) ? tr("%1: patient's target range %2 to %3")
                                      : tr("%1: normal range %2 to %3 (AAOS)"))
        .arg(angleChannelLabel(channel), boundText(minDeg), boundText(maxDeg));
}

int RangeBars::rowHeight() const {
    return fontMetrics().height() + 2 * kRowPaddingPx + 2;
}

QRect RangeBars::rowRect(motion::AngleChannel channel) const {
    const auto it = std::find(m_channels.begin(), m_channels.end(), channel);
    if (it == m_channels.end()) {
        return {};
    }
    const int row = static_cast<int>(it - m_channels.begin());
    return {0, row * rowHeight(), width(), rowHeight()};
}

QSize RangeBars::sizeHint() const {
    return {360, std::max(1, static_cast<int>(m_channels.size())) * rowHeight()};
}

QSize RangeBars::minimumSizeHint() const {
    return {200, std::max(1, static_cast<int>(m_channels.size())) * rowHeight()};
}

void RangeBars::paintEvent(QPaintEvent* /*event*/) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const QFontMetrics metrics = fontMetrics();
    const int labelWidth = std::min(width() / 2, 230);
    const int valueWidth = std::max(metrics.horizontalAdvance(QStringLiteral("-000.0\u00b0")),
                                    metrics.horizontalAdvance(tr("not measured"))) +
                           8;
    for (const motion::AngleChannel channel : m_channels) {
        const QRect row = rowRect(channel);
        // The scale spans the shown range, or the joint's possible range for an unbounded
        // direction, with a margin so that values a little outside are placed truthfully.
        const auto [minDeg, maxDeg] = shownRangeDeg(channel);
        const motion::AngleLimit& possible = motion::normativeRange(channel).possible;
        const double lowDeg = std::isfinite(minDeg) ? minDeg : motion::radToDeg(possible.minRad);
        const double highDeg = std::isfinite(maxDeg) ? maxDeg : motion::radToDeg(possible.maxRad);
        const double marginDeg =
            std::max(kMinScaleMarginDeg, kScaleMarginShare * (highDeg - lowDeg));
        const double scaleMinDeg = std::isfinite(minDeg) ? minDeg - marginDeg : lowDeg;
        const double scaleMaxDeg = std::isfinite(maxDeg) ? maxDeg + marginDeg : highDeg;
        const double valueRad = m_valuesRad[motion::index(channel)];
        const bool measured = std::isfinite(valueRad);
        const bool warning = isOutOfRange(channel);

        if (warning) {
            painter.fillRect(row, kWarningRowColor);
        }
        painter.setPen(palette().color(QPalette::WindowText));
        painter.drawText(
            row.adjusted(4, 0, -(width() - labelWidth), 0), Qt::AlignVCenter | Qt::AlignLeft,
            metrics.elidedText(angleChannelLabel(channel), Qt::ElideRight, labelWidth - 8));
        const QRect track(labelWidth, row.top() + kRowPaddingPx + 2,
                          std::max(20, width() - labelWidth - valueWidth),
                          row.height() - 2 * kRowPaddingPx - 4);
        const auto xOf = [&](double deg) {
            const double share =
                std::clamp((deg - scaleMinDeg) / (scaleMaxDeg - scaleMinDeg), 0.0, 1.0);
            return track.left() + static_cast<int>(std::lround(share * track.width()));
        };
        painter.setPen(Qt::NoPen);
        painter.setBrush(kTrackColor);
        painter.drawRoundedRect(track, 3, 3);
        if (std::isfinite(minDeg) || std::isfinite(maxDeg)) {
            painter.setBrush(kNormalBandColor);
            painter.drawRect(
                QRect(QPoint(xOf(std::isfinite(minDeg) ? minDeg : scaleMinDeg), track.top()),
                      QPoint(xOf(std::isfinite(maxDeg) ? maxDeg : scaleMaxDeg), track.bottom())));
        }

        const QRect valueBox(track.right() + 4, row.top(), valueWidth - 4, row.height());
        if (!measured) {
            painter.setPen(palette().color(QPalette::PlaceholderText));
            painter.drawText(valueBox, Qt::AlignVCenter | Qt::AlignRight, tr("not measured"));
            continue;
        }
        const double valueDegrees = motion::radToDeg(valueRad);
        const QColor color = warning ? warningColor() : normalColor();
        painter.setBrush(color);
        const int x = xOf(valueDegrees);
        painter.drawRect(QRect(x - kMarkerWidthPx / 2, row.top() + kRowPaddingPx, kMarkerWidthPx,
                               row.height() - 2 * kRowPaddingPx));
        painter.setPen(color);
        painter.drawText(
            valueBox, Qt::AlignVCenter | Qt::AlignRight,
            tr("%1\u00b0").arg(QLocale().toString(shownDegrees(valueDegrees), 'f', 1)));
    }
}

bool RangeBars::event(QEvent* event) {
    if (event->type() == QEvent::ToolTip) {
        const auto* help = static_cast<QHelpEvent*>(event);
        for (const motion::AngleChannel channel : m_channels) {
            if (!rowRect(channel).contains(help->pos())) {
                continue;
            }
            QToolTip::showText(help->globalPos(), toolTipText(channel), this);
            return true;
        }
        QToolTip::hideText();
        event->ignore();
        return true;
    }
    return QWidget::event(event);
}

} // namespace rehab::ui
