// Assembles what a PDF report shows from the database: the patient (or only their clinic id when
// pseudonymised), the session or the two sessions of a comparison with their setup, stored node
// calibrations, ranges, markers and thinned angle curves, and the trend over all of the patient's
// sessions. The renderer (rehab/reporting/report_document.h) then needs no storage.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/reporting/report_content.h"
#include "rehab/storage/database.h"

#include <QString>
#include <cstdint>
#include <optional>

namespace rehab::session {

struct ReportRequest {
    std::int64_t sessionId = 0;
    /// The other session of a comparison (of the same patient); the earlier of the two is "before".
    std::optional<std::int64_t> compareSessionId;
    /// No name, date of birth, diagnosis or notes; the patient's name is also blanked out of
    /// marker labels.
    bool pseudonymise = false;
    QString clinicName;
    /// An image file; a file that cannot be read leaves the report without a logo.
    QString clinicLogoPath;
    /// How many angles get a curve and a trend line: those with the largest ranges.
    int curveCount = 4;
    /// Points per drawn curve (each keeps its bins' minimum and maximum, so peaks survive).
    int curvePoints = 1000;
};

/// Reads the data of the report (audited in the database as an export). Fails with a message for
/// an unknown session or two sessions of different patients.
Result<reporting::ReportContent> assembleReportContent(storage::Database& database,
                                                       const ReportRequest& request);

/// A curve thinned to about `points` values: the minimum and maximum of each of points/2 equal
/// time bins, in time order. Shorter curves are returned as they are.
reporting::ReportCurve thinCurve(const QString& channel, const std::vector<double>& timeS,
                                 const std::vector<double>& valuesDeg, int points);

} // namespace rehab::session
