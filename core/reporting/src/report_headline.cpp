// The headline's choice of angles and its wording.
#include "rehab/reporting/report_headline.h"

#include "rehab/motion/clinical_angles.h"
#include "rehab/reporting/report_text.h"

#include <algorithm>
#include <cmath>

namespace rehab::reporting {
namespace {

/// Whole degrees, rounded half away from zero.
long wholeDegrees(double deg) {
    return std::lround(deg);
}

QString degrees(long value, const QLocale& locale) {
    return locale.toString(static_cast<qlonglong>(value));
}

} // namespace

std::vector<HeadlineAngle> headlineAngles(const std::vector<HeadlineAngle>& angles,
                                          std::optional<BodySide> affected) {
    std::vector<HeadlineAngle> out;
    for (const HeadlineAngle& a : angles) {
        if (affected && sideOfChannel(a.channel) != affected)
            continue;
        // In a comparison, moved in one session only: not performed in the other, no change to
        // speak of (the rule Compare and the report's table use too).
        const bool chosen = a.comparison ? motion::pairedMovement(a.beforeRangeDeg, a.rangeDeg()) ==
                                               motion::PairedMovement::Both
                                         : motion::isMovementRange(a.rangeDeg());
        if (chosen)
            out.push_back(a);
    }
    std::stable_sort(out.begin(), out.end(), [](const HeadlineAngle& x, const HeadlineAngle& y) {
        const double cx = x.beforeRangeDeg ? std::abs(x.rangeDeg() - *x.beforeRangeDeg) : 0.0;
        const double cy = y.beforeRangeDeg ? std::abs(y.rangeDeg() - *y.beforeRangeDeg) : 0.0;
        return cx > cy;
    });
    return out;
}

QString headlineLine(const HeadlineAngle& angle, const std::optional<HeadlineAngle>& otherSide,
                     std::optional<BodySide> affected, const QLocale& locale) {
    const bool comparison = angle.comparison && angle.beforeRangeDeg.has_value();
    QString line;
    if (comparison) {
        const long before = wholeDegrees(*angle.beforeRangeDeg);
        const long after = wholeDegrees(angle.rangeDeg());
        const long change = after - before;
        line = ReportText::tr("%1: %2° → %3° (%4°)")
                   .arg(ReportText::angleName(angle.channel), degrees(before, locale),
                        degrees(after, locale),
                        (change > 0 ? QStringLiteral("+") : QString()) + degrees(change, locale));
    } else {
        const long lo = wholeDegrees(angle.minDeg.value_or(0.0));
        const long hi = wholeDegrees(angle.maxDeg.value_or(0.0));
        line = ReportText::tr("%1: range %2° (%3° to %4°)")
                   .arg(ReportText::angleName(angle.channel), degrees(hi - lo, locale),
                        degrees(lo, locale), degrees(hi, locale));
    }
    if (angle.normalMinDeg && angle.normalMaxDeg) {
        line += ReportText::tr("; normal %1–%2° (AAOS)")
                    .arg(degrees(wholeDegrees(*angle.normalMinDeg), locale),
                         degrees(wholeDegrees(*angle.normalMaxDeg), locale));
    }
    if (otherSide && motion::isMovementRange(otherSide->rangeDeg())) {
        const QString other = degrees(wholeDegrees(otherSide->rangeDeg()), locale);
        if (affected) {
            line += comparison ? ReportText::tr("; unaffected side %1° after").arg(other)
                               : ReportText::tr("; unaffected side %1°").arg(other);
        } else {
            line += comparison ? ReportText::tr("; other side %1° after").arg(other)
                               : ReportText::tr("; other side %1°").arg(other);
        }
    }
    return line;
}

QString headlineTitle(bool comparison, std::optional<BodySide> affected) {
    if (comparison) {
        if (!affected)
            return ReportText::tr("Result: largest changes first");
        return *affected == BodySide::Right
                   ? ReportText::tr("Result: affected right side, largest changes first")
                   : ReportText::tr("Result: affected left side, largest changes first");
    }
    if (!affected)
        return ReportText::tr("Result: ranges reached against the normal range");
    return *affected == BodySide::Right
               ? ReportText::tr("Result: affected right side against the normal range")
               : ReportText::tr("Result: affected left side against the normal range");
}

QString headlineEmptyText(bool comparison, std::optional<BodySide> affected) {
    const QString minimum = QString::number(motion::kMinRangeForRelativeChangeDeg, 'f', 0);
    if (comparison) {
        return affected ? ReportText::tr("No angle of the affected side moved (%1° or more) in "
                                         "both sessions; the tables below list every angle.")
                              .arg(minimum)
                        : ReportText::tr("No angle moved (%1° or more) in both sessions; the "
                                         "tables below list every angle.")
                              .arg(minimum);
    }
    return affected ? ReportText::tr("No angle of the affected side moved (%1° or more); the "
                                     "tables below list every angle.")
                          .arg(minimum)
                    : ReportText::tr("No angle moved (%1° or more); the tables below list every "
                                     "angle.")
                          .arg(minimum);
}

} // namespace rehab::reporting
