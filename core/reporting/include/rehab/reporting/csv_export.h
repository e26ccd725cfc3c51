// The two CSV exports of a session (docs/formats.md): the clinical angles CSV (the angles
// command's format, preceded by `#` lines naming the session and saying whether the data is
// simulated) and the raw recording CSV (re-importable; the same information as header lines,
// which the raw reader keeps and otherwise ignores).
#pragma once

#include "rehab/motion/raw_recording.h"
#include "rehab/motion/recording_angles.h"
#include "rehab/reporting/export_data.h"

#include <QByteArray>

namespace rehab::reporting {

/// `# <line>` for every metadataLines() line, then writeAnglesCsv()'s column line and rows.
QByteArray writeAnglesCsvExport(const ExportMetadata& metadata,
                                const motion::RecordingAngles& angles);

/// The raw recording with `# export <line>` header lines added for the metadata (and a
/// `# simulated` line for simulated data when the recording has none).
QByteArray writeRawCsvExport(const ExportMetadata& metadata, motion::RawRecording recording);

} // namespace rehab::reporting
