// Export of a session's range-of-motion summary as CSV, one row per angle channel, degrees.
#pragma once

#include "rehab/motion/range_of_motion.h"
#include "rehab/motion/result.h"

#include <QDateTime>
#include <QString>
#include <span>

namespace rehab::reporting {

struct SummaryHeader {
    QString patientLabel;  ///< the clinic identifier (and name unless pseudonymised)
    QDateTime sessionStartUtc;
    QString exercise;
    bool simulated = false;  ///< written as a header line so nobody mistakes simulated data for a patient's
};

/// Writes `# rehabmotion-summary 1` header lines, then
/// `angle,min_deg,max_deg,range_deg,normal_min_deg,normal_max_deg,share_of_normal_pct,samples,out_of_range_samples`.
/// Fails with a message when the file cannot be written; never leaves a half-written file behind.
Result<void> writeRangeSummaryCsv(const QString& filePath, const SummaryHeader& header,
                                  std::span<const motion::AngleSummary> ranges);

} // namespace rehab::reporting
