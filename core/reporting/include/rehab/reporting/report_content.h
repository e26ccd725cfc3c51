// What a PDF report shows: plain values assembled by the session layer from the database
// (rehab::session::assembleReportContent), so that the renderer needs no storage. Angles are in
// degrees here because a report prints degrees.
#pragma once

#include "rehab/motion/normative_ranges.h"
#include "rehab/motion/range_of_motion.h"
#include "rehab/motion/units.h"

#include <QDate>
#include <QDateTime>
#include <QImage>
#include <QString>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace rehab::reporting {

struct ReportPatient {
    QString clinicId;
    /// Empty in a pseudonymised report, and then printed nowhere (not in the PDF metadata either).
    QString displayName;
    QDate dateOfBirth; ///< null when unknown or pseudonymised
    QString sexKey;    ///< storage's key: "unknown", "female", "male", "diverse"
    double heightM = 0.0;
    QString affectedSideKey; ///< "unknown", "left", "right", "both", "none"
    QString diagnosis;       ///< empty when pseudonymised
};

/// One measured angle of a session: the core's summary of one angle over a recording, the same
/// type storage reads and Compare shows (its share of the normal range is
/// AngleSummary::shareOfNormalRange()).
using motion::AngleSummary;

/// The angle's channel name as Qt text, e.g. "elbow_r_flexion".
inline QString channelNameOf(const AngleSummary& angle) {
    const std::string_view name = angle.channelName();
    return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

/// The published normal range of the angle (AAOS, resources/normative), degrees, when both of its
/// bounds are published: the range AngleSummary::shareOfNormalRange() takes the share of.
inline std::optional<std::pair<double, double>> normalRangeDeg(const AngleSummary& angle) {
    if (!angle.channel)
        return std::nullopt;
    const motion::AngleLimit& normal = motion::normativeRange(*angle.channel).normal;
    if (!std::isfinite(normal.minRad) || !std::isfinite(normal.maxRad))
        return std::nullopt;
    return std::pair{motion::radToDeg(normal.minRad), motion::radToDeg(normal.maxRad)};
}

/// The stored calibration of one node, as far as the report judges its quality.
struct ReportCalibration {
    QDateTime calibratedAtUtc;
    bool gyroEstimated = false;
    double gyroBiasDegPerS = 0.0; ///< |bias|
    bool accFitted = false;
    double accResidualMPerS2 = 0.0;
    int accPoseCount = 0;
    bool magFitted = false;
    double magResidualPercent = 0.0;
    double magCoveragePercent = 0.0;
};

/// One node of the session's sensor setup.
struct ReportNode {
    int nodeId = 0;
    QString nodeKey;
    QString segment;                ///< e.g. "upper_arm_r"
    bool postureCalibrated = false; ///< a q_SegmentFromSensor was stored with the session
    std::optional<ReportCalibration> calibration;
};

struct ReportMarker {
    double timeS = 0.0;
    QString label;
};

/// An angle's curve over the session, thinned for drawing; time from the session's start.
struct ReportCurve {
    QString channel;
    std::vector<double> timeS;
    std::vector<double> valuesDeg;
};

struct ReportSession {
    std::int64_t id = 0;
    QDateTime startedAtUtc;
    double durationS = 0.0;
    QString kindKey; ///< storage's key: "baseline", "pre-treatment", "post-treatment", "follow-up"
    QString statusKey; ///< "complete", "interrupted", "recording"
    QString exercise;
    QString clinician;
    QString sourceDescription;
    bool simulated = false;
    double sampleRateHz = 0.0;
    /// The clinician's notes; empty (and said to be withheld) in a pseudonymised report.
    QString notes;
    std::vector<ReportNode> nodes;
    std::vector<AngleSummary> angles; ///< measured channels, in the order to print them
    std::vector<ReportMarker> markers;
    std::vector<ReportCurve> curves; ///< the angles whose curves the report draws
};

/// One session's value of one angle for the trend chart.
struct ReportTrendPoint {
    std::int64_t sessionId = 0;
    QDateTime startedAtUtc;
    double rangeDeg = 0.0;
};

struct ReportTrend {
    QString channel;
    std::vector<ReportTrendPoint> points; ///< oldest first
};

struct ReportContent {
    QString clinicName;
    QImage clinicLogo; ///< null when the clinic has none
    bool pseudonymised = false;
    ReportPatient patient;
    /// The session of a single-session report, or the session before in a comparison.
    ReportSession session;
    /// The session after, in a comparison report.
    std::optional<ReportSession> after;
    std::vector<ReportTrend> trends; ///< over all of the patient's sessions
    /// A comparison of two sessions recorded with a protocol: each session's `angles` are its
    /// protocol steps' movements, each over its own step, and a movement measured in one session
    /// only was not performed in the other.
    bool byProtocolStep = false;
    bool isComparison() const { return after.has_value(); }
    bool anySimulated() const { return session.simulated || (after && after->simulated); }
};

} // namespace rehab::reporting
