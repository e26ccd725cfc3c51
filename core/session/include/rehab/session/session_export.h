// Exports of a stored session to files (docs/formats.md, "Exports"): assembles the plain data the
// format writers of rehab_reporting take (ExportMetadata, RecordingAngles, RawRecording,
// MotionExport) from the database, and writes the file. Every export is written to the audit log
// (SessionQueries::exportPatient); a pseudonymised one carries neither the patient's name nor their
// date of birth anywhere in the file.
//
// Where the motion comes from. An imported session keeps its recording's calibration lines as
// markers (session_import.h): its raw samples are read back and run through the same batch path as
// the import (motion::computeRecordingAngles), so the export reproduces the angles it stored. A
// session recorded live has no such lines: its samples go through the live pipeline again with
// the calibrations and posture mountings it was recorded with (session_playback.h), the motion the
// workstation showed. Its raw export says `# mounting identity` only when the mountings were the
// identity; other live mountings the raw format cannot carry (they are written as `# note` lines,
// and the file needs an N-pose phase to be imported).
#pragma once

#include "rehab/motion/raw_recording.h"
#include "rehab/motion/recording_angles.h"
#include "rehab/motion/result.h"
#include "rehab/reporting/export_data.h"
#include "rehab/session/database_connection.h"
#include "rehab/storage/database.h"

#include <QString>
#include <cstdint>

namespace rehab::session {

struct SessionExportOptions {
    reporting::ExportFormat format = reporting::ExportFormat::AnglesCsv;
    /// No name, no date of birth, no free-text header lines of the recording.
    bool pseudonymise = false;
    /// Written into the file's metadata; QCoreApplication::applicationVersion() when empty.
    QString softwareVersion;
};

struct SessionExportResult {
    QString filePath;
    reporting::ExportFormat format = reporting::ExportFormat::AnglesCsv;
    std::size_t frameCount = 0; ///< frames (rows) written; raw: samples
};

/// Marker labels that carry a raw header line of an imported recording start with this ("# ",
/// the header line itself follows: "# phase 0.5 3.5 npose", "# mounting identity").
inline constexpr const char* kHeaderLineMarkerPrefix = "# ";

/// True for a marker that carries an imported file's header line rather than a moment someone
/// marked: kept for the raw export and for reprocessing, never listed to a user as a marker.
inline bool isHeaderLineMarker(const QString& label) {
    return label.startsWith(QLatin1String(kHeaderLineMarkerPrefix));
}

/// The session as a raw recording: its nodes, every raw sample, and the header lines stored with
/// it (calibration phases, mounting, other lines; other lines are left out when pseudonymising).
/// A session recorded live gets `# mounting identity` or notes (see above).
Result<motion::RawRecording> rawRecordingOfSession(storage::Database& database,
                                                   std::int64_t sessionId, bool pseudonymise);

/// Who and what: patient identification (audited as an export; blank name and birth date when
/// pseudonymising), session, simulated or not.
Result<reporting::ExportMetadata> exportMetadataOfSession(storage::Database& database,
                                                          std::int64_t sessionId,
                                                          const SessionExportOptions& options);

/// The angles of the session as a RecordingAngles: the stored angle series of the angles the
/// session's nodes can measure (those whose joint has nodes on both segments), in channel order.
Result<motion::RecordingAngles> storedAnglesOfSession(storage::Database& database,
                                                      std::int64_t sessionId);

/// The skeleton's motion for BVH, C3D and OpenSim: every frame's segment orientations, joint
/// points (the patient's height scaling the skeleton definition) and clinical angles.
Result<reporting::MotionExport> motionOfSession(storage::Database& database, std::int64_t sessionId,
                                                const SessionExportOptions& options);

/// Writes the export to `filePath` (all or nothing: an existing file is replaced only on success).
Result<SessionExportResult> exportSession(storage::Database& database, std::int64_t sessionId,
                                          const QString& filePath,
                                          const SessionExportOptions& options);
/// The same on a connection of its own, opened (and closed) by the calling thread: for a job
/// that runs off the window's thread.
Result<SessionExportResult> exportSession(const JobConnection& connection, std::int64_t sessionId,
                                          const QString& filePath,
                                          const SessionExportOptions& options);

} // namespace rehab::session
