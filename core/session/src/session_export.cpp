// Exports of a stored session (see the header).
#include "rehab/session/session_export.h"

#include "rehab/motion/skeleton_definition.h"
#include "rehab/reporting/bvh_writer.h"
#include "rehab/reporting/c3d_writer.h"
#include "rehab/reporting/csv_export.h"
#include "rehab/reporting/export_privacy.h"
#include "rehab/reporting/opensim_writer.h"
#include "rehab/session/session_playback.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QStringList>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rehab::session {
namespace {

using motion::Segment;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

QString fromStd(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

/// A stored header line back into the recording; false if it is not one the raw format knows.
bool applyHeaderLine(const QString& line, motion::RawRecording& recording) {
    const QStringList words = line.mid(1).split(QLatin1Char(' '), Qt::SkipEmptyParts);
    if (words.size() == 2 && words[0] == QStringLiteral("mounting") &&
        words[1] == QStringLiteral("identity")) {
        recording.mountingIdentity = true;
        return true;
    }
    if (words.size() >= 4 && words[0] == QStringLiteral("phase")) {
        bool ok0 = false;
        bool ok1 = false;
        motion::RawPhase phase;
        phase.t0S = words[1].toDouble(&ok0);
        phase.t1S = words[2].toDouble(&ok1);
        if (!ok0 || !ok1) {
            return false;
        }
        if (words[3] == QStringLiteral("npose") && words.size() == 4) {
            phase.kind = motion::RawPhaseKind::NPose;
        } else if (words[3] == QStringLiteral("walk") && words.size() == 4) {
            phase.kind = motion::RawPhaseKind::Walk;
        } else if (words[3] == QStringLiteral("hinge_axis") && words.size() == 5) {
            phase.kind = motion::RawPhaseKind::HingeAxis;
            for (const motion::JointInfo& info : motion::jointTable()) {
                if (info.name == words[4].toStdString()) {
                    phase.segment = info.child;
                }
            }
            if (!phase.segment) {
                return false;
            }
        } else if (words[3] == QStringLiteral("functional") && words.size() == 5) {
            phase.kind = motion::RawPhaseKind::Functional;
            phase.segment = motion::segmentFromName(words[4].toStdString());
            if (!phase.segment) {
                return false;
            }
        } else {
            return false;
        }
        recording.phases.push_back(phase);
        return true;
    }
    return false;
}

std::array<bool, motion::kSegmentCount> segmentsWithNodes(const storage::SessionRecord& session) {
    std::array<bool, motion::kSegmentCount> measured{};
    for (const storage::SessionNode& node : session.nodes) {
        if (const auto segment = motion::segmentFromName(node.segment.toStdString())) {
            measured[motion::index(*segment)] = true;
        }
    }
    if (measured[motion::index(Segment::Head)]) {
        measured[motion::index(Segment::Neck)] = true; // the head is rigid on the neck
    }
    return measured;
}

Result<storage::SessionRecord> loadSession(storage::Database& database, std::int64_t sessionId) {
    auto session = database.sessions().get(sessionId);
    if (!session) {
        return fail(session.error().code,
                    REHAB_TR_NOOP("rehab::session::SessionExport", "Cannot export session %1: %2"),
                    sessionId, session.error());
    }
    return session;
}

} // namespace

namespace {

/// rawRecordingOfSession(); `fromHeader` tells whether the session kept its recording's
/// calibration lines (an imported session) or was recorded live.
Result<motion::RawRecording> rawRecordingOf(storage::Database& database, std::int64_t sessionId,
                                            bool pseudonymise, bool& fromHeader) {
    auto session = loadSession(database, sessionId);
    if (!session) {
        return tl::unexpected(session.error());
    }
    motion::RawRecording recording;
    recording.sampleRateHz = session->sampleRateHz > 0.0 ? session->sampleRateHz : 100.0;
    for (const storage::SessionNode& node : session->nodes) {
        const auto segment = motion::segmentFromName(node.segment.toStdString());
        if (!segment) {
            return fail(ErrorCode::Unsupported,
                        REHAB_TR_NOOP("rehab::session::SessionExport",
                                      "Cannot export session %1: node %2 sits on '%3', a segment "
                                      "this program does not know."),
                        sessionId, node.nodeId, node.segment);
        }
        auto samples = database.recordings().rawSamples(sessionId, node.nodeId);
        if (!samples) {
            return fail(
                samples.error().code,
                REHAB_TR_NOOP("rehab::session::SessionExport", "Cannot export session %1: %2"),
                sessionId, samples.error());
        }
        if (samples->empty()) {
            continue; // a node that delivered nothing is not part of the recording
        }
        recording.nodes.push_back({node.nodeId, *segment});
        recording.samples.insert(recording.samples.end(), samples->begin(), samples->end());
    }
    if (recording.samples.empty()) {
        return fail(ErrorCode::NotFound,
                    REHAB_TR_NOOP("rehab::session::SessionExport",
                                  "Session %1 holds no raw samples to export."),
                    sessionId);
    }
    std::stable_sort(recording.samples.begin(), recording.samples.end(),
                     [](const motion::NodeSample& a, const motion::NodeSample& b) {
                         return a.sample.timeS < b.sample.timeS;
                     });
    auto markers = database.recordings().markers(sessionId);
    if (!markers) {
        return tl::unexpected(markers.error());
    }
    for (const storage::Marker& marker : *markers) {
        const QString& label = marker.label;
        if (!label.startsWith(QLatin1String(kHeaderLineMarkerPrefix))) {
            continue;
        }
        if (applyHeaderLine(label, recording)) {
            continue;
        }
        // A previous export's own lines describe that export, not the recording.
        if (label.startsWith(QStringLiteral("# export "))) {
            continue;
        }
        if (!pseudonymise || label.startsWith(QStringLiteral("# simulated"))) {
            recording.otherHeaderLines.push_back(label.toStdString());
        }
    }
    fromHeader = !recording.phases.empty() || recording.mountingIdentity;
    if (!fromHeader) {
        // Recorded live: the posture calibration was the live one, stored per node. Identity
        // mountings (or none) are what `# mounting identity` says; any other mounting the format
        // cannot carry, so it is written down as a note and the file needs an N-pose to import.
        bool identity = true;
        for (const storage::SessionNode& node : session->nodes) {
            if (node.qSegmentFromSensor) {
                const auto& q = *node.qSegmentFromSensor;
                if (std::abs(std::abs(q[0]) - 1.0) > 1e-9) {
                    identity = false;
                }
                std::array<char, 160> line{};
                std::snprintf(line.data(), line.size(),
                              "# note: live calibration of node %u: q_SegmentFromSensor (w x y z) "
                              "%.9f %.9f %.9f %.9f",
                              static_cast<unsigned>(node.nodeId), q[0], q[1], q[2], q[3]);
                recording.otherHeaderLines.emplace_back(line.data());
            }
        }
        if (identity) {
            recording.mountingIdentity = true;
            recording.otherHeaderLines.emplace_back(
                "# note: recorded live with every sensor frame taken as its segment's frame");
        } else {
            recording.otherHeaderLines.emplace_back(
                "# note: recorded live; the raw format cannot carry these mountings: add an "
                "N-pose phase before importing this file");
        }
    }
    return recording;
}

} // namespace

Result<motion::RawRecording> rawRecordingOfSession(storage::Database& database,
                                                   std::int64_t sessionId, bool pseudonymise) {
    bool fromHeader = false;
    return rawRecordingOf(database, sessionId, pseudonymise, fromHeader);
}

Result<reporting::ExportMetadata> exportMetadataOfSession(storage::Database& database,
                                                          std::int64_t sessionId,
                                                          const SessionExportOptions& options) {
    auto session = loadSession(database, sessionId);
    if (!session) {
        return tl::unexpected(session.error());
    }
    auto patient = database.queries().exportPatient(
        session->patientId, options.pseudonymise ? storage::ExportPrivacy::Pseudonymised
                                                 : storage::ExportPrivacy::Identified);
    if (!patient) {
        return tl::unexpected(patient.error());
    }
    reporting::ExportMetadata m;
    m.pseudonymised = options.pseudonymise;
    if (options.pseudonymise) {
        // A fresh pseudonym per export, never the clinic id; no free text (the source
        // description names an imported file, which a clinic may name after the patient; the
        // exercise is typed in). The writers print the year only (export_data.h).
        m.patientClinicId = reporting::randomExportPseudonym();
    } else {
        m.patientClinicId = patient->patient.clinicId;
        m.patientName = patient->patient.displayName;
        m.birthDate = patient->patient.dateOfBirth;
        m.exercise = session->exercise;
        m.sourceDescription = session->sourceDescription;
    }
    m.sessionId = sessionId;
    m.sessionStartUtc = session->startedAtUtc;
    m.sessionKind = storage::sessionKindKey(session->kind);
    m.simulated = session->simulated;
    m.softwareVersion = !options.softwareVersion.isEmpty()
                            ? options.softwareVersion
                            : (QCoreApplication::applicationVersion().isEmpty()
                                   ? QStringLiteral("(version unknown)")
                                   : QCoreApplication::applicationVersion());
    return m;
}

Result<motion::RecordingAngles> storedAnglesOfSession(storage::Database& database,
                                                      std::int64_t sessionId) {
    auto session = loadSession(database, sessionId);
    if (!session) {
        return tl::unexpected(session.error());
    }
    const auto measured = segmentsWithNodes(*session);
    motion::RecordingAngles angles;
    bool first = true;
    for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
        const motion::JointInfo& joint = motion::jointInfo(info.joint);
        if (!measured[motion::index(joint.parent)] || !measured[motion::index(joint.child)]) {
            continue;
        }
        auto series = database.recordings().angleSeries(sessionId, fromStd(info.name));
        if (!series) {
            return tl::unexpected(series.error());
        }
        if (first) {
            angles.timesS = series->timeS;
            first = false;
        }
        std::vector<double>& values = angles.anglesRad[motion::index(info.channel)];
        values.assign(angles.timesS.size(), kNaN);
        const std::size_t n = std::min(values.size(), series->valuesRad.size());
        std::copy_n(series->valuesRad.begin(), n, values.begin());
        angles.channels.push_back(info.channel);
    }
    if (angles.channels.empty() || angles.timesS.empty()) {
        return fail(ErrorCode::NotFound,
                    REHAB_TR_NOOP("rehab::session::SessionExport",
                                  "Session %1 holds no joint angles to export."),
                    sessionId);
    }
    return angles;
}

namespace {

/// The session's raw samples through the estimator's offline mode, with the calibrations and
/// mountings stored with it (session_playback.h): the motion of its stored result.
Result<reporting::MotionExport> livePlaybackMotion(storage::Database& database,
                                                   std::int64_t sessionId,
                                                   const storage::SessionRecord& session,
                                                   reporting::ExportMetadata metadata) {
    auto timeline = playStoredSession(database, sessionId);
    if (!timeline) {
        return fail(timeline.error().code,
                    REHAB_TR_NOOP("rehab::session::SessionExport",
                                  "Cannot compute the motion of session %1: %2"),
                    sessionId, timeline.error());
    }
    auto body = motion::defaultSkeletonDefinition().bodyModel(timeline->subjectHeightM);
    if (!body) {
        return tl::unexpected(body.error());
    }
    reporting::MotionExport out;
    out.metadata = std::move(metadata);
    out.body = *body;
    out.frameRateHz = timeline->sampleRateHz;
    out.segmentMeasured = segmentsWithNodes(session);
    for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
        const motion::JointInfo& joint = motion::jointInfo(info.joint);
        if (out.segmentMeasured[motion::index(joint.parent)] &&
            out.segmentMeasured[motion::index(joint.child)]) {
            out.channels.push_back(info.channel);
        }
    }
    out.frames.reserve(timeline->frames.size());
    for (const BodyFrame& f : timeline->frames) {
        reporting::BodyFrame frame;
        frame.timeS = f.timeS;
        frame.pose = f.pose;
        frame.points = f.points;
        frame.anglesRad.fill(kNaN);
        for (motion::AngleChannel c : out.channels) {
            frame.anglesRad[motion::index(c)] = f.anglesRad[motion::index(c)];
        }
        out.frames.push_back(frame);
    }
    return out;
}

} // namespace

Result<reporting::MotionExport> motionOfSession(storage::Database& database, std::int64_t sessionId,
                                                const SessionExportOptions& options) {
    auto metadata = exportMetadataOfSession(database, sessionId, options);
    if (!metadata) {
        return tl::unexpected(metadata.error());
    }
    auto session = loadSession(database, sessionId);
    if (!session) {
        return tl::unexpected(session.error());
    }
    // Every session, recorded live or imported, is played from its stored raw samples with the
    // calibrations and mountings stored with it: the frames of its stored result.
    return livePlaybackMotion(database, sessionId, *session, std::move(*metadata));
}

Result<SessionExportResult> exportSession(storage::Database& database, std::int64_t sessionId,
                                          const QString& filePath,
                                          const SessionExportOptions& options) {
    using reporting::ExportFormat;
    SessionExportResult result;
    result.filePath = filePath;
    result.format = options.format;
    QByteArray bytes;
    switch (options.format) {
    case ExportFormat::AnglesCsv: {
        auto metadata = exportMetadataOfSession(database, sessionId, options);
        if (!metadata) {
            return tl::unexpected(metadata.error());
        }
        auto angles = storedAnglesOfSession(database, sessionId);
        if (!angles) {
            return tl::unexpected(angles.error());
        }
        bytes = reporting::writeAnglesCsvExport(*metadata, *angles);
        result.frameCount = angles->timesS.size();
        break;
    }
    case ExportFormat::RawCsv: {
        auto metadata = exportMetadataOfSession(database, sessionId, options);
        if (!metadata) {
            return tl::unexpected(metadata.error());
        }
        auto recording = rawRecordingOfSession(database, sessionId, options.pseudonymise);
        if (!recording) {
            return tl::unexpected(recording.error());
        }
        result.frameCount = recording->samples.size();
        bytes = reporting::writeRawCsvExport(*metadata, std::move(*recording));
        break;
    }
    case ExportFormat::Bvh:
    case ExportFormat::C3d:
    case ExportFormat::Sto:
    case ExportFormat::Mot: {
        auto motion = motionOfSession(database, sessionId, options);
        if (!motion) {
            return tl::unexpected(motion.error());
        }
        result.frameCount = motion->frames.size();
        if (options.format == ExportFormat::Bvh) {
            bytes = reporting::writeBvh(*motion);
        } else if (options.format == ExportFormat::Sto) {
            bytes = reporting::writeOpenSenseOrientations(*motion);
        } else if (options.format == ExportFormat::Mot) {
            bytes = reporting::writeOpenSimMotion(*motion);
        } else {
            auto c3d = reporting::writeC3d(*motion);
            if (!c3d) {
                return tl::unexpected(c3d.error());
            }
            bytes = std::move(*c3d);
        }
        break;
    }
    }
    if (auto saved = reporting::saveExportFile(filePath, bytes); !saved) {
        return tl::unexpected(saved.error());
    }
    // What left the database, in which form and where to (issue 18): the file is written, so the
    // entry records a disclosure that happened.
    if (auto logged = database.audit().logForSession(
            QStringLiteral("export"), sessionId,
            QStringLiteral("session %1 exported as %2%3 to %4")
                .arg(sessionId)
                .arg(reporting::exportFormatName(options.format),
                     options.pseudonymise ? QStringLiteral(" (pseudonymised)") : QString(),
                     QFileInfo(filePath).absoluteFilePath()));
        !logged) {
        return tl::unexpected(logged.error());
    }
    return result;
}

Result<SessionExportResult> exportSession(const JobConnection& connection, std::int64_t sessionId,
                                          const QString& filePath,
                                          const SessionExportOptions& options) {
    auto database = openJobConnection(connection);
    if (!database) {
        return tl::unexpected(database.error());
    }
    return exportSession(**database, sessionId, filePath, options);
}

} // namespace rehab::session
