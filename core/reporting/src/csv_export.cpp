// CSV exports (see the header).
#include "rehab/reporting/csv_export.h"

#include <algorithm>
#include <sstream>

namespace rehab::reporting {

QByteArray writeAnglesCsvExport(const ExportMetadata& metadata,
                                const motion::RecordingAngles& angles) {
    std::ostringstream out;
    for (const QString& line : metadataLines(metadata)) {
        out << "# " << line.toStdString() << '\n';
    }
    motion::writeAnglesCsv(out, angles);
    return QByteArray::fromStdString(out.str());
}

QByteArray writeRawCsvExport(const ExportMetadata& metadata, motion::RawRecording recording) {
    std::vector<std::string> lines;
    for (const QString& line : metadataLines(metadata)) {
        lines.push_back("# export " + line.toStdString());
    }
    const bool labelled =
        std::any_of(recording.otherHeaderLines.begin(), recording.otherHeaderLines.end(),
                    [](const std::string& l) { return l.rfind("# simulated", 0) == 0; });
    if (metadata.simulated && !labelled) {
        lines.emplace_back("# simulated");
    }
    recording.otherHeaderLines.insert(recording.otherHeaderLines.begin(), lines.begin(),
                                      lines.end());
    std::ostringstream out;
    motion::writeRawCsv(out, recording);
    return QByteArray::fromStdString(out.str());
}

} // namespace rehab::reporting
