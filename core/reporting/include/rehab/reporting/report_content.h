// What a PDF report shows: plain values assembled by the session layer from the database
// (rehab::session::assembleReportContent), so that the renderer needs no storage. Angles are in
// degrees here because a report prints degrees.
#pragma once

#include <QDate>
#include <QDateTime>
#include <QImage>
#include <QString>
#include <cstdint>
#include <optional>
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

/// One measured angle of a session.
struct ReportAngle {
    QString channel; ///< e.g. "elbow_r_flexion"
    std::int64_t sampleCount = 0;
    std::optional<double> minDeg;
    std::optional<double> maxDeg;
    double rangeDeg() const { return minDeg && maxDeg ? *maxDeg - *minDeg : 0.0; }
    /// The published normal range of the angle (AAOS, resources/normative), when known.
    std::optional<double> normalMinDeg;
    std::optional<double> normalMaxDeg;
    /// The share of the normal range reached, 0-1 (above 1 past the limits).
    std::optional<double> shareOfNormal;
    std::optional<double> outOfRangeS;
};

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
    std::vector<ReportAngle> angles; ///< measured channels, in the order to print them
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
