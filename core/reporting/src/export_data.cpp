// The export formats' names and the shared metadata and file rules (see the header).
#include "rehab/reporting/export_data.h"

#include "rehab/reporting/export_privacy.h"

#include <QFileInfo>
#include <QRandomGenerator>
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

QString randomExportPseudonym() {
    // Crockford's base32 alphabet: no I, L, O, U to misread.
    static constexpr char kAlphabet[] = "0123456789ABCDEFGHJKMNPQRSTVWXYZ";
    QString pseudonym = QStringLiteral("PSN-");
    QRandomGenerator* random = QRandomGenerator::system();
    for (int i = 0; i < 16; ++i) {
        pseudonym += QLatin1Char(kAlphabet[random->bounded(32)]);
    }
    return pseudonym;
}

QString sessionStartText(const ExportMetadata& m) {
    const QDateTime utc = m.sessionStartUtc.toUTC();
    return m.pseudonymised ? QString::number(utc.date().year()) : utc.toString(Qt::ISODate);
}

bool restrictToOwner(QFileDevice& file) {
    return file.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
}

QStringList metadataLines(const ExportMetadata& m) {
    QStringList lines;
    if (m.pseudonymised) {
        // The year only, of the export as of the session; no session id (it would link the
        // export back to the clinic's database), no exercise text.
        lines << QStringLiteral("exported by RehabMotion %1 in %2")
                     .arg(m.softwareVersion)
                     .arg(QDateTime::currentDateTimeUtc().date().year());
        lines << QStringLiteral("session of %1 (pseudonymised: year only), kind %2")
                     .arg(sessionStartText(m), m.sessionKind);
        lines << QStringLiteral("patient %1 (pseudonymised: a random pseudonym of this export; no "
                                "name, no date of birth, no clinic identifier)")
                     .arg(m.patientClinicId);
    } else {
        lines << QStringLiteral("exported by RehabMotion %1 on %2")
                     .arg(m.softwareVersion, QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
        lines << QStringLiteral("session %1, started %2 UTC, kind %3, exercise: %4")
                     .arg(m.sessionId)
                     .arg(sessionStartText(m), m.sessionKind,
                          m.exercise.isEmpty() ? QStringLiteral("-") : m.exercise);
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

motion::Pose poseOf(const BodyFrame& frame) {
    motion::Pose pose;
    pose.timeS = frame.timeS;
    pose.qWorldFromSegment = frame.pose.qWorldFromSegment;
    pose.pelvisPositionM = frame.points.originM[motion::index(motion::Segment::Pelvis)];
    return pose;
}

Result<void> saveExportFile(const QString& filePath, const QByteArray& bytes) {
    if (filePath.isEmpty()) {
        return fail(ErrorCode::InvalidInput,
                    REHAB_TR_NOOP("rehab::reporting", "No output file was given."));
    }
    QSaveFile file(filePath);
    if (!file.open(QIODevice::WriteOnly) || !restrictToOwner(file)) {
        const QString why = file.errorString();
        file.cancelWriting();
        return fail(ErrorCode::Io, REHAB_TR_NOOP("rehab::reporting", "Cannot write '%1': %2"),
                    filePath, why);
    }
    if (file.write(bytes) != bytes.size()) {
        const QString why = file.errorString();
        file.cancelWriting();
        return fail(ErrorCode::Io, REHAB_TR_NOOP("rehab::reporting", "Writing '%1' failed: %2"),
                    filePath, why);
    }
    if (!file.commit()) {
        return fail(ErrorCode::Io,
                    REHAB_TR_NOOP("rehab::reporting",
                                  "Writing '%1' failed: %2 (disk full or no permission?)"),
                    filePath, file.errorString());
    }
    return {};
}

} // namespace rehab::reporting
