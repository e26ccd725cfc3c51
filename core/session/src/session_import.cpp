// Import of a raw recording into a patient's session (see the header).
#include "rehab/session/session_import.h"

#include "rehab/session/session_export.h"
#include "rehab/session/stored_result.h"
#include "rehab/storage/recording_writer.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <algorithm>
#include <cstdio>
#include <limits>

namespace rehab::session {
namespace {

/// Hex SHA-256 of the file's bytes ("unreadable" if it cannot be read again).
QString fileSha256(const QString& filePath) {
    QFile file(filePath);
    QCryptographicHash hash(QCryptographicHash::Sha256);
    if (!file.open(QIODevice::ReadOnly) || !hash.addData(&file))
        return QStringLiteral("unreadable");
    return QString::fromLatin1(hash.result().toHex());
}

QString trSessionImport(const char* text) {
    return QCoreApplication::translate("rehab::session::SessionImport", text);
}

QString phaseLine(const motion::RawPhase& phase) {
    return QString::fromStdString(motion::rawPhaseLine(phase));
}

} // namespace

Result<storage::PatientRecord> findPatientByClinicId(storage::Database& database,
                                                     const QString& clinicId) {
    // One record, not the list: the list would read (and audit) every patient's name.
    const QString wanted = clinicId.trimmed();
    if (const std::optional<std::int64_t> id = database.patients().findId(wanted)) {
        return database.patients().get(*id);
    }
    return fail(ErrorCode::NotFound,
                REHAB_TR_NOOP("rehab::session::SessionImport",
                              "No patient has the clinic identifier '%1'."),
                wanted);
}

Result<ImportResult> importRawRecording(storage::Database& database, std::int64_t patientId,
                                        const QString& filePath, const ImportOptions& options) {
    const QString fileName = QFileInfo(filePath).fileName();
    const auto failed = [&](const Error& why) {
        return fail(why.code,
                    REHAB_TR_NOOP("rehab::session::SessionImport", "Cannot import '%1': %2"),
                    fileName, why);
    };
    auto patient = database.patients().get(patientId);
    if (!patient) {
        return failed(patient.error());
    }
    // Everything that can fail with the file is checked here, before the writer stores anything.
    auto recording = motion::readRawCsvFile(filePath.toStdString());
    if (!recording) {
        return failed(recording.error());
    }
    auto angles = motion::computeRecordingAngles(*recording, options.processing);
    if (!angles) {
        return failed(angles.error());
    }

    ImportResult result;
    result.simulated =
        std::any_of(recording->otherHeaderLines.begin(), recording->otherHeaderLines.end(),
                    [](const std::string& l) { return l.rfind("# simulated", 0) == 0; });
    result.sampleCount = recording->samples.size();
    result.frameCount = angles->timesS.size();
    result.angleCount = angles->channels.size();
    result.notes = angles->calibration.notes;

    storage::SessionRecord header;
    header.patientId = patientId;
    header.startedAtUtc = QDateTime::currentDateTimeUtc();
    header.kind = options.kind;
    // A key (shown translated by ReportText::exerciseName), or what the clinician typed.
    header.exercise =
        options.exercise.isEmpty() ? QStringLiteral("imported_recording") : options.exercise;
    header.sourceDescription =
        result.simulated
            ? trSessionImport(QT_TRANSLATE_NOOP("rehab::session::SessionImport",
                                                "Imported raw recording %1 (SIMULATED data)"))
                  .arg(fileName)
            : trSessionImport(
                  QT_TRANSLATE_NOOP("rehab::session::SessionImport", "Imported raw recording %1"))
                  .arg(fileName);
    header.simulated = result.simulated;
    header.clinician = options.clinician.isEmpty() ? database.clinician() : options.clinician;
    header.notes = options.notes;
    header.sampleRateHz = recording->sampleRateHz;
    for (std::size_t n = 0; n < recording->nodes.size(); ++n) {
        const motion::RawNode& node = recording->nodes[n];
        storage::SessionNode setup;
        setup.nodeId = node.id;
        setup.nodeKey = QStringLiteral("imported-%1").arg(node.id);
        const std::string_view segment = motion::segmentName(node.segment);
        setup.segment = QString::fromLatin1(segment.data(), static_cast<qsizetype>(segment.size()));
        if (const motion::NodeMounting* mounting = angles->calibration.find(node.id)) {
            const Eigen::Quaterniond& q = mounting->qSegmentFromSensor;
            setup.qSegmentFromSensor = std::array<double, 4>{q.w(), q.x(), q.y(), q.z()};
        }
        header.nodes.push_back(std::move(setup));
    }
    // The sensor calibration each node starts from (its N-pose gyroscope bias), stored so that
    // processing the session again starts every node where the file's processing did.
    const motion::EstimatorInput input =
        motion::estimatorInputOf(*recording, angles->calibration, options.processing);
    for (std::size_t n = 0; n < input.nodes.size() && n < header.nodes.size(); ++n) {
        if (!input.nodes[n].calibration.gyro.estimated) {
            continue;
        }
        auto calibrationId = database.calibrations().add(input.nodes[n].calibration);
        if (!calibrationId) {
            return failed(calibrationId.error());
        }
        header.nodes[n].calibrationId = *calibrationId;
    }

    storage::RecordingWriter writer(database.settings());
    auto sessionId = writer.start(header);
    if (!sessionId) {
        return failed(sessionId.error());
    }
    // The samples as the estimator took them (at the store's precision), so that the stored result
    // below is computed from exactly what `rehabmotion-cli angles` computes from.
    constexpr std::size_t kBatch = 20000;
    for (std::size_t begin = 0; begin < input.samples.size(); begin += kBatch) {
        const std::size_t end = std::min(input.samples.size(), begin + kBatch);
        writer.addSamples(std::vector<motion::NodeSample>(
            input.samples.begin() + static_cast<std::ptrdiff_t>(begin),
            input.samples.begin() + static_cast<std::ptrdiff_t>(end)));
    }
    // The header's calibration lines (and other lines) go with the session, so that the raw export
    // can write them back and the recording is processed again the same way.
    const double startS = recording->startTimeS();
    if (recording->mountingIdentity) {
        writer.addMarker(startS, QStringLiteral("# mounting identity"));
    }
    for (const motion::RawPhase& phase : recording->phases) {
        writer.addMarker(phase.t0S, phaseLine(phase));
    }
    for (const std::string& line : recording->otherHeaderLines) {
        if (line.rfind("# export ", 0) == 0) {
            continue; // a previous export's description of itself
        }
        const QString text = QString::fromStdString(line);
        writer.addMarker(startS, text.startsWith(QLatin1String(kHeaderLineMarkerPrefix))
                                     ? text
                                     : QLatin1String(kHeaderLineMarkerPrefix) + text.mid(1));
    }

    const std::vector<motion::AngleSummary> ranges = rangeSummariesOf(angles->summary);
    if (auto finished = writer.finish(recording->endTimeS() - startS, ranges); !finished) {
        return failed(finished.error());
    }
    result.sessionId = *sessionId;

    StoredResultOptions processing;
    processing.playback.pipeline.filterKind = options.processing.filter;
    processing.playback.pipeline.useMagnetometer = options.processing.useMagnetometer;
    processing.playback.pipeline.hingeHeadingCorrection = options.processing.hingeHeadingCorrection;
    processing.playback.pipeline.hingeHeading = options.processing.hingeHeading;
    processing.playback.offline.smoothStart = options.processing.smoothStart;
    processing.limits = options.processing.limits;
    processing.repetitions = options.processing.repetitions;
    if (auto stored = reprocessStoredSession(database, *sessionId, processing); stored) {
        result.resultStored = true;
    } else {
        result.storedResultError = QString::fromStdString(stored.error().message);
    }
    // The file's path may name the patient and the entry outlives them: its size and SHA-256
    // identify the file without naming anyone.
    if (auto logged = database.audit().logForSession(
            QStringLiteral("import"), *sessionId,
            QStringLiteral("raw recording of %1 bytes (SHA-256 %2) imported as session %3, "
                           "%4 samples%5")
                .arg(QFileInfo(filePath).size())
                .arg(fileSha256(filePath))
                .arg(*sessionId)
                .arg(static_cast<qulonglong>(result.sampleCount))
                .arg(result.simulated ? QStringLiteral(", simulated") : QString()));
        !logged) {
        return failed(logged.error());
    }
    return result;
}

Result<ImportResult> importRawRecording(const JobConnection& connection, std::int64_t patientId,
                                        const QString& filePath, const ImportOptions& options) {
    auto database = openJobConnection(connection);
    if (!database) {
        return tl::unexpected(database.error());
    }
    return importRawRecording(**database, patientId, filePath, options);
}

} // namespace rehab::session
