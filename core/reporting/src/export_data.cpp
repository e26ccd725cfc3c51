// The export formats' names and the shared metadata and file rules (see the header).
#include "rehab/reporting/export_data.h"

#include <QFileInfo>
#include <QSaveFile>

namespace rehab::reporting {

const std::array<ExportFormat, 6>& allExportFormats() {
    static const std::array<ExportFormat, 6> formats = {
        ExportFormat::AnglesCsv, ExportFormat::RawCsv, ExportFormat::Bvh,
        ExportFormat::C3d,       ExportFormat::Sto,    ExportFormat::Mot,
    };
    return formats;
}

QString exportFormatName(ExportFormat format) {
    switch (format) {
    case ExportFormat::AnglesCsv:
        return QStringLiteral("csv");
    case ExportFormat::RawCsv:
        return QStringLiteral("raw");
    case ExportFormat::Bvh:
        return QStringLiteral("bvh");
    case ExportFormat::C3d:
        return QStringLiteral("c3d");
    case ExportFormat::Sto:
        return QStringLiteral("sto");
    case ExportFormat::Mot:
        return QStringLiteral("mot");
    }
    return {};
}

std::optional<ExportFormat> exportFormatFromName(const QString& name) {
    for (ExportFormat format : allExportFormats()) {
        if (name.compare(exportFormatName(format), Qt::CaseInsensitive) == 0) {
            return format;
        }
    }
    return std::nullopt;
}

QString exportFileSuffix(ExportFormat format) {
    return format == ExportFormat::RawCsv ? QStringLiteral("csv") : exportFormatName(format);
}

QStringList metadataLines(const ExportMetadata& m) {
    QStringList lines;
    lines << QStringLiteral("exported by RehabMotion %1 on %2")
                 .arg(m.softwareVersion, QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
    lines << QStringLiteral("session %1, started %2 UTC, kind %3, exercise: %4")
                 .arg(m.sessionId)
                 .arg(m.sessionStartUtc.toUTC().toString(Qt::ISODate), m.sessionKind,
                      m.exercise.isEmpty() ? QStringLiteral("-") : m.exercise);
    if (m.pseudonymised) {
        lines << QStringLiteral("patient %1 (pseudonymised: no name, no date of birth)")
                     .arg(m.patientClinicId);
    } else {
        QString patient = QStringLiteral("patient %1, %2").arg(m.patientClinicId, m.patientName);
        if (m.birthDate.isValid()) {
            patient += QStringLiteral(", born %1").arg(m.birthDate.toString(Qt::ISODate));
        }
        lines << patient;
    }
    if (!m.sourceDescription.isEmpty()) {
        lines << QStringLiteral("source: %1").arg(m.sourceDescription);
    }
    lines << (m.simulated ? QStringLiteral("data: SIMULATED (from the motion simulator, not a "
                                           "measurement of a person)")
                          : QStringLiteral("data: measured"));
    return lines;
}

motion::Pose poseOf(const MotionFrame& frame) {
    motion::Pose pose;
    pose.timeS = frame.timeS;
    pose.qWorldFromSegment = frame.qWorldFromSegment;
    pose.pelvisPositionM = frame.points.originM[motion::index(motion::Segment::Pelvis)];
    return pose;
}

Result<void> saveExportFile(const QString& filePath, const QByteArray& bytes) {
    if (filePath.isEmpty()) {
        return fail("No output file was given.");
    }
    QSaveFile file(filePath);
    if (!file.open(QIODevice::WriteOnly)) {
        return fail(QStringLiteral("Cannot write '%1': %2")
                        .arg(filePath, file.errorString())
                        .toStdString());
    }
    if (file.write(bytes) != bytes.size()) {
        const QString why = file.errorString();
        file.cancelWriting();
        return fail(QStringLiteral("Writing '%1' failed: %2").arg(filePath, why).toStdString());
    }
    if (!file.commit()) {
        return fail(QStringLiteral("Writing '%1' failed: %2 (disk full or no permission?)")
                        .arg(filePath, file.errorString())
                        .toStdString());
    }
    return {};
}

} // namespace rehab::reporting
