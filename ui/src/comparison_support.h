// What the Compare page's parts share (comparison_page.cpp: the choosers and the page;
// comparison_table.cpp: the headline and the tables; comparison_charts.cpp: the charts): the
// colours, the number formats and the rule of which angles moved. Private to rehab_ui.
#pragma once

#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/normative_ranges.h"
#include "rehab/motion/units.h"
#include "rehab/reporting/body_sides.h"
#include "rehab/reporting/report_content.h"
#include "rehab/reporting/report_headline.h"
#include "rehab/reporting/report_text.h"
#include "rehab/ui/angle_chart.h"
#include "rehab/ui/capture_page.h"
#include "rehab/ui/comparison_page.h"
#include "rehab/ui/eliding_combo_box.h"
#include "rehab/ui/workstation_context.h"

#include <QAbstractItemView>
#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QDateTimeAxis>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QHorizontalBarSeries>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLocale>
#include <QPen>
#include <QPushButton>
#include <QScatterSeries>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace rehab::ui::comparison {

// More points than a chart a few hundred pixels wide can show only cost drawing time.
inline constexpr std::size_t kMaxCurvePoints = 4000;

inline const QColor kBeforeColor(0x5b, 0x7d, 0xb1);
inline const QColor kAfterColor(0xe0, 0x8a, 0x1e);
inline const QColor kNormalColor(0x9e, 0x9e, 0x9e);

inline std::optional<motion::AngleChannel> channelOf(const QString& name) {
    const QByteArray utf8 = name.toUtf8();
    return motion::angleChannelFromName(std::string_view(utf8.constData(), utf8.size()));
}

/// The clinician's name of a stored channel; a channel this program does not know keeps its key.
inline QString channelLabel(const QString& name) {
    const auto channel = channelOf(name);
    return channel ? angleChannelLabel(*channel) : name;
}

/// The published normal range of a channel (AAOS, normative_ranges.h), degrees: the same range
/// AngleSummary::shareOfNormalRange() takes the share of. None where a direction has no published
/// value.
inline std::optional<std::pair<double, double>> normalLimitsDeg(const QString& name) {
    return reporting::normalRangeDeg(motion::AngleSummary::named(name.toStdString()));
}

inline QString number(double value, int decimals = 1) {
    return QLocale().toString(value, 'f', decimals);
}

/// The published normal range as the table prints it: "-30 to 120"; a direction without a
/// published value is "–" ("– to 180" for shoulder abduction), no value at all is "–".
inline QString normalRangeText(const QString& name) {
    const auto channel = channelOf(name);
    if (!channel) {
        return QStringLiteral("–");
    }
    const motion::AngleLimit& normal = motion::normativeRange(*channel).normal;
    if (!std::isfinite(normal.minRad) && !std::isfinite(normal.maxRad)) {
        return QStringLiteral("–");
    }
    const auto bound = [](double rad) {
        return std::isfinite(rad) ? number(motion::radToDeg(rad), 0) : QStringLiteral("–");
    };
    return ComparisonPage::tr("%1 to %2").arg(bound(normal.minRad), bound(normal.maxRad));
}

inline QString signedNumber(double value, int decimals = 1) {
    const double scale = std::pow(10.0, decimals);
    const double rounded = std::round(value * scale) / scale;
    if (rounded == 0.0) {
        return number(0.0, decimals); // no "-0.0"
    }
    return (rounded > 0.0 ? QStringLiteral("+") : QString()) + number(rounded, decimals);
}

inline QString extremes(const storage::AngleSummary& summary) {
    if (!summary.measured()) {
        return QStringLiteral("–");
    }
    return ComparisonPage::tr("%1 to %2").arg(number(*summary.minDeg()), number(*summary.maxDeg()));
}

inline QTableWidgetItem* cell(const QString& text, Qt::Alignment alignment = Qt::AlignRight) {
    auto* item = new QTableWidgetItem(text);
    item->setTextAlignment(alignment | Qt::AlignVCenter);
    return item;
}

inline void setSeriesPoints(QLineSeries* series, const storage::AngleSeries& angles) {
    QList<QPointF> points;
    const std::size_t n = std::min(angles.timeS.size(), angles.valuesRad.size());
    const std::size_t stride =
        std::max<std::size_t>(1, (n + kMaxCurvePoints - 1) / kMaxCurvePoints);
    points.reserve(static_cast<qsizetype>(n / stride + 1));
    for (std::size_t i = 0; i < n; i += stride) {
        points.append(QPointF(angles.timeS[i], motion::radToDeg(angles.valuesRad[i])));
    }
    series->replace(points);
}

inline void removeAxes(QChart* chart) {
    for (QAbstractAxis* axis : chart->axes()) {
        chart->removeAxis(axis);
        delete axis;
    }
}

/// The side of a channel as the patient record names it; nullopt for the trunk and neck.
inline std::optional<storage::AffectedSide> sideOf(const QString& channel) {
    const auto side = reporting::sideOfChannel(channel);
    if (!side) {
        return std::nullopt;
    }
    return *side == reporting::BodySide::Left ? storage::AffectedSide::Left
                                              : storage::AffectedSide::Right;
}

/// The angle's range in one session, nullopt where the session did not measure it.
inline std::optional<double> measuredRangeDeg(const storage::AngleSummary& summary) {
    return summary.sampleCount > 0 ? std::optional<double>(summary.rangeDeg()) : std::nullopt;
}

/// The report's rule (motion::pairedMovement()) for one row.
inline motion::PairedMovement pairing(const storage::AngleComparison& angle) {
    return motion::pairedMovement(measuredRangeDeg(angle.before), measuredRangeDeg(angle.after));
}

inline bool moved(const storage::AngleComparison& angle) {
    return pairing(angle) != motion::PairedMovement::HeldStill;
}

/// Moved in one session and stayed still in the other, or (comparing by protocol step) asked for
/// and performed in one session only: a change between the two would compare different
/// exercises.
inline bool performedOnce(const storage::AngleComparison& angle) {
    return pairing(angle) == motion::PairedMovement::OneSessionOnly;
}

} // namespace rehab::ui::comparison
