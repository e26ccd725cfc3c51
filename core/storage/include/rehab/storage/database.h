// The workstation's clinical data store: opens (creating or migrating) an SQLite file or a
// PostgreSQL database with a versioned schema and keeps patients, sessions with their summaries,
// recordings, node calibrations and the audit log. No QtSql type appears in this header.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/storage/connection_settings.h"
#include "rehab/storage/records.h"

#include <QString>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace rehab::storage {

/// A Database must be used from the thread that opened it (a QtSql rule). Every method that shows
/// a patient's data, exports or deletes it writes an audit entry with the time and clinician().
class Database {
public:
    /// The schema version this program writes.
    static int currentSchemaVersion();
    /// <AppDataLocation>/rehabmotion.sqlite (QStandardPaths), e.g. ~/.local/share/RehabMotion/.
    static QString defaultFilePath();

    /// Opens the SQLite file, creating it (and its folder, mode 0600) with the current schema if it
    /// does not exist; see open(const ConnectionSettings&).
    static Result<std::unique_ptr<Database>> open(const QString& filePath);
    /// Opens the database. An older schema is migrated forward, after writing a backup copy of an
    /// SQLite file (backupFilePath()). A database that is not RehabMotion's, or one written by a
    /// newer program, is refused with a message and left untouched. Sessions left "recording" by a
    /// writer that no longer runs are marked interrupted, and interrupted sessions without
    /// summaries get them computed from their stored angles (recoveredSessionIds()).
    static Result<std::unique_ptr<Database>> open(const ConnectionSettings& settings);

    ~Database();
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;

    const ConnectionSettings& settings() const;
    /// The SQLite file, or the description of the PostgreSQL connection.
    QString filePath() const;
    int schemaVersion() const;
    /// The backup written before this open migrated an SQLite file; empty if none was needed.
    QString backupFilePath() const;
    /// Sessions this open found left "recording" by a dead writer and marked interrupted, or
    /// found interrupted without summaries, and completed with the summaries of what was stored.
    const std::vector<std::int64_t>& recoveredSessionIds() const;

    /// The name written into audit entries; defaults to the operating system's user name.
    void setClinician(const QString& clinician);
    QString clinician() const;

    // Patients -------------------------------------------------------------------------------
    /// Validates and stores a new patient; returns its id. Refuses an empty clinic id or name, a
    /// duplicate clinic id, a height outside 0.5-2.5 m, a weight outside 2-400 kg, or a date of
    /// birth in the future or before 1900, with a message naming the field.
    Result<std::int64_t> addPatient(const PatientRecord& patient);
    /// Validates as addPatient() and replaces the stored fields of patient.id.
    Result<void> updatePatient(const PatientRecord& patient);
    /// The list of patients (audited as a view: the list shows names).
    Result<std::vector<PatientRecord>> patients();
    /// The internal id of the patient with this clinic id, if any (not audited: it reads no
    /// record; what the caller then reads is).
    std::optional<std::int64_t> findPatientId(const QString& clinicId);
    /// One patient's record (audited as a view).
    Result<PatientRecord> patient(std::int64_t id);
    /// Patients whose clinic id, name, diagnosis or notes contain words starting with every word
    /// of `text` (case-insensitive), best match first; an empty text finds nobody. Audited as a
    /// search with the ids found (not the words, which may be a name).
    Result<std::vector<PatientRecord>> searchPatients(const QString& text);
    /// What deletePatient() would delete.
    Result<DeletionPreview> deletionPreview(std::int64_t patientId);
    /// Deletes the patient and all of their sessions, recordings and markers; returns what was
    /// deleted. The audit entries keep the patient's internal number only.
    Result<DeletionPreview> deletePatient(std::int64_t patientId);

    // Sessions -------------------------------------------------------------------------------
    /// Stores a complete session with its setup and range summaries in one transaction; returns
    /// its id. (A recorded session is stored by RecordingWriter instead.)
    Result<std::int64_t> addSession(const SessionRecord& session);
    /// A patient's sessions, newest first, with setup and summaries (audited as a view).
    Result<std::vector<SessionRecord>> sessionsOfPatient(std::int64_t patientId);
    Result<SessionRecord> session(std::int64_t sessionId);
    /// Corrects what the clinician said about a session: its kind, exercise (a key such as
    /// "elbow_flexion", or free text) and notes (audited as an update). The measurement stays.
    Result<void> updateSessionDetails(std::int64_t sessionId, SessionKind kind,
                                      const QString& exercise, const QString& notes);
    /// Deletes one session with its recording, markers and summaries (audited as a delete, with
    /// how many raw samples went). Refuses a session that is still being recorded.
    Result<void> deleteSession(std::int64_t sessionId);

    // Node calibrations ----------------------------------------------------------------------
    /// Stores a node's calibration (history is kept); returns its id. Refuses an empty node key.
    Result<std::int64_t> addNodeCalibration(const motion::SensorCalibration& calibration);
    /// The newest calibration of the node (by calibratedAtUnixMs), if any.
    Result<std::optional<StoredCalibration>> latestNodeCalibration(const QString& nodeKey);
    /// All of the node's calibrations, newest first.
    Result<std::vector<StoredCalibration>> nodeCalibrationHistory(const QString& nodeKey);
    Result<StoredCalibration> nodeCalibration(std::int64_t calibrationId);

    // Node setups (schema 3) ----------------------------------------------------------------
    /// Replaces the node setup remembered for the patient. Refuses an unknown patient, an empty
    /// node key, a node listed twice and an unknown segment name, storing nothing.
    Result<void> setPatientNodeSetup(std::int64_t patientId,
                                     const std::vector<NodeSetupEntry>& setup);
    /// The setup remembered for the patient, in node id order (empty if none was stored).
    Result<std::vector<NodeSetupEntry>> patientNodeSetup(std::int64_t patientId);

    // Recording protocols (schema 7) -----------------------------------------------------------
    /// Replaces the protocol remembered for the patient (movement keys in step order; empty
    /// forgets it). Refuses an unknown patient, an empty key and a movement listed twice.
    Result<void> setPatientProtocol(std::int64_t patientId, const QStringList& movements);
    /// The protocol remembered for the patient, in step order (empty if none was stored).
    Result<QStringList> patientProtocol(std::int64_t patientId);
    /// The session's protocol steps in step order (empty when recorded without one).
    Result<std::vector<ProtocolStep>> sessionProtocol(std::int64_t sessionId);
    /// Each protocol step's range of motion: its movement's angle from the session's stored angle
    /// series (the stored result when there is one) over the step's window, in step order.
    Result<std::vector<ProtocolStepRange>> protocolStepRanges(std::int64_t sessionId);

    // Recordings (audited as views) ----------------------------------------------------------
    /// The raw samples of one node in time order (times to the microsecond, values as float32).
    Result<std::vector<motion::NodeSample>> rawSamples(std::int64_t sessionId,
                                                       motion::NodeId nodeId);
    Result<std::vector<NodeRecordingInfo>> recordingInfo(std::int64_t sessionId);
    Result<std::vector<RecordingGap>> recordingGaps(std::int64_t sessionId);
    Result<AngleSeries> angleSeries(std::int64_t sessionId, const QString& channel);
    /// The part of `channel` from fromS to toS of the session clock (a protocol step's window),
    /// times from fromS: what a step's curve shows.
    Result<AngleSeries> angleSeriesInWindow(std::int64_t sessionId, const QString& channel,
                                            double fromS, double toS);
    /// The range of `channel` from fromS to toS of the session clock, taken as a protocol step's
    /// range is (protocolStepRanges): e.g. the other side's motion during a step.
    Result<AngleSummary> rangeInWindow(std::int64_t sessionId, const QString& channel, double fromS,
                                       double toS);

    // The stored result (schema 4) -------------------------------------------------------------
    /// Replaces the session's angle series and summaries by `result` and records its provenance,
    /// in one transaction: on failure nothing changes. Refuses series whose lengths differ from
    /// the frame times'.
    Result<void> storeSessionResult(std::int64_t sessionId, const ProcessedSessionResult& result);
    /// Records that processing the session failed with `message`: its summaries and angle series
    /// are removed (no figure from another algorithm stands in for the result), its raw samples,
    /// markers and setup stay, so that it can be processed again.
    Result<void> markSessionResultFailed(std::int64_t sessionId, int estimatorVersion,
                                         const QString& estimator, const QString& message);
    Result<std::vector<Marker>> markers(std::int64_t sessionId);
    /// The six-axis heading anchors stored with a session recorded live, in time order (schema 5;
    /// empty for a nine-axis or imported session).
    Result<std::vector<HeadingAnchorRecord>> headingAnchors(std::int64_t sessionId);

    // Queries for the UI and reports ---------------------------------------------------------
    /// Per angle measured in both: before, after, change in degrees and percent. When both
    /// sessions have a protocol, per movement of either protocol over its steps' windows
    /// (SessionComparison::byProtocolStep).
    Result<SessionComparison> compareSessions(std::int64_t beforeSessionId,
                                              std::int64_t afterSessionId);
    /// One angle over all of a patient's sessions, oldest first (sessions without it left out).
    Result<std::vector<TrendPoint>> angleTrend(std::int64_t patientId, const QString& channel);
    /// The patient and their sessions for an export (audited as an export).
    Result<PatientExport> exportPatient(std::int64_t patientId, ExportPrivacy privacy);
    // Audit log (schema 6: append-only, a hash chain; docs/data-model.md) ---------------------
    /// Audit entries, newest first; of one patient when patientId is given.
    Result<std::vector<AuditEntry>> auditLog(std::optional<std::int64_t> patientId = std::nullopt);
    /// The one way to write an entry from outside the library (exports to files, imports): action
    /// is one of view, search, export, import, delete, create, update, recover; the clinician is
    /// clinician(). The detail must not hold a patient's name or free text.
    Result<void> logAudit(const QString& action, std::optional<std::int64_t> patientId,
                          const QString& detail);
    /// logAudit() for an entry about a session: the patient is the session's.
    Result<void> logSessionAudit(const QString& action, std::int64_t sessionId,
                                 const QString& detail);
    /// Recomputes the whole hash chain and reports the first entry that does not match.
    Result<AuditVerification> verifyAuditChain();

    /// SQLite: PRAGMA integrity_check ("ok" when sound). PostgreSQL: "ok" (the server keeps its
    /// own integrity).
    Result<QString> integrityCheck();

private:
    struct Impl;
    explicit Database(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> m_impl;
};

} // namespace rehab::storage
