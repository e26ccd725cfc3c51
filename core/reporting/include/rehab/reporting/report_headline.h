// The result in plain words, one line per angle, that opens page 1 of the PDF report and the
// Compare page: which angles of the affected side go into it (those that moved, at least
// motion::kMinRangeForRelativeChangeDeg), in which order (largest change first), and the wording
// ("Right elbow flexion: 95° → 128° (+33°); normal 0–150° (AAOS); unaffected side 141° after").
// Shared by both so that the window and the paper say the same thing.
#pragma once

#include "rehab/reporting/body_sides.h"

#include <QLocale>
#include <QString>
#include <optional>
#include <vector>

namespace rehab::reporting {

/// One angle as the headline needs it, degrees. In a single-session report the values are the
/// session's; in a comparison (`comparison` set) they are the session after's, and
/// `beforeRangeDeg` is the range before (nullopt: not measured before).
struct HeadlineAngle {
    QString channel;
    bool comparison = false;
    std::optional<double> beforeRangeDeg;
    std::optional<double> minDeg;
    std::optional<double> maxDeg;
    std::optional<double> normalMinDeg; ///< the published normal range (AAOS), when known
    std::optional<double> normalMaxDeg;
    double rangeDeg() const { return minDeg && maxDeg ? *maxDeg - *minDeg : 0.0; }
};

/// The angles of the headline, in the order to print them: the affected side's (every side's when
/// `affected` is nullopt) that moved, at least motion::kMinRangeForRelativeChangeDeg of range; in
/// a comparison only those that moved in both sessions (motion::pairedMovement(): an angle moved
/// in one session only was not performed in the other) and largest change first, in a single
/// session report the order given.
std::vector<HeadlineAngle> headlineAngles(const std::vector<HeadlineAngle>& angles,
                                          std::optional<BodySide> affected);

/// The line of one angle, whole degrees: "Right elbow flexion: 95° → 128° (+33°)" in a comparison,
/// "Right elbow flexion: range 95° (10° to 105°)" for one session, then "; normal 0–150° (AAOS)"
/// when the normal range is known and "; unaffected side 141° after" (comparison) or
/// "; unaffected side 141°" when `otherSide` (the same motion on the other side) moved. The change
/// is the difference of the printed values, so that the line adds up. `affected` says whether the
/// other side is the unaffected one or only "the other side".
QString headlineLine(const HeadlineAngle& angle, const std::optional<HeadlineAngle>& otherSide,
                     std::optional<BodySide> affected, const QLocale& locale);

/// The headline's title: "Result: affected right side, largest changes first" and the like.
QString headlineTitle(bool comparison, std::optional<BodySide> affected);

/// What the headline says when no angle qualifies.
QString headlineEmptyText(bool comparison, std::optional<BodySide> affected);

} // namespace rehab::reporting
