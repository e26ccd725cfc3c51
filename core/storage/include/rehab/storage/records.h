// The clinical records the workstation keeps: patients, their measured sessions (with the node
// setup, calibrations, summaries, markers), the sensor calibrations of the nodes, and the audit
// log. Plain value types: no QtSql type appears here.
#pragma once

#include "rehab/motion/imu_sample.h"
#include "rehab/motion/range_of_motion.h"
#include "rehab/motion/sensor_calibration.h"

#include <QDate>
#include <QDateTime>
#include <QString>
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace rehab::storage {

enum class Sex : std::uint8_t { Unknown, Female, Male, Diverse };
enum class AffectedSide : std::uint8_t { Unknown, Left, Right, Both, None };

/// "unknown", "female", "male", "diverse": the spelling stored in the database.
QString sexKey(Sex sex);
bool sexFromKey(const QString& key, Sex& sex);
/// "unknown", "left", "right", "both", "none".
QString affectedSideKey(AffectedSide side);
bool affectedSideFromKey(const QString& key, AffectedSide& side);

struct PatientRecord {
    std::int64_t id = 0; ///< database key; 0 until stored
    QString clinicId;    ///< the clinic's own identifier; required, unique (trimmed)
    QString displayName; ///< required
    QDate dateOfBirth;   ///< optional (null QDate when unknown); 1900-01-01 up to today
    Sex sex = Sex::Unknown;
    double heightM = 0.0;           ///< 0.5-2.5 m
    std::optional<double> weightKg; ///< 2-400 kg when known
    AffectedSide affectedSide = AffectedSide::Unknown;
    QString diagnosis;
    QString notes;
};

/// The fields of a PatientRecord that validation can refuse.
enum class PatientField : std::uint8_t {
    ClinicId,
    DisplayName,
    DateOfBirth,
    Height,
    Weight,
    Sex,
    AffectedSide
};

/// Why one field of a patient record is refused (English text; the UI translates it).
struct PatientProblem {
    PatientField field = PatientField::ClinicId;
    QString message;
};

/// Every problem of the record's fields, in field order; empty when the record is valid. These are
/// the rules PatientRepository::add() and update() apply (which also refuse a clinic id that
/// another patient has), so a form can show each message next to its field before saving.
std::vector<PatientProblem> patientProblems(const PatientRecord& patient);

/// Unknown: a stored kind this program does not know. The schema's CHECK allows the four kinds
/// only, and a newer schema is refused, so it comes from a damaged or hand-edited row; such a
/// session is listed with what it holds (instead of failing the patient's whole list). Unknown is
/// never stored: a new session must have a kind, and so must a correction of its details.
enum class SessionKind : std::uint8_t { Unknown, Baseline, PreTreatment, PostTreatment, FollowUp };

/// "baseline", "pre-treatment", "post-treatment", "follow-up": the spelling stored in the database;
/// "unknown" for Unknown, which is shown and exported but never stored.
QString sessionKindKey(SessionKind kind);
/// The inverse of sessionKindKey for the four stored kinds; false for any other key ("unknown"
/// included), with `kind` set to Unknown.
bool sessionKindFromKey(const QString& key, SessionKind& kind);

/// recording: a RecordingWriter is (or was, until it crashed) writing it; complete: stopped
/// normally; interrupted: the writer died or failed, what was committed is kept. Unknown: a stored
/// status this program does not know (a damaged row, as SessionKind's Unknown); such a session is
/// listed, is not compared and is not recovered.
enum class SessionStatus : std::uint8_t { Unknown, Recording, Complete, Interrupted };
QString sessionStatusKey(SessionStatus status);
/// As sessionKindFromKey: false, with `status` Unknown, for any key but the three stored ones.
bool sessionStatusFromKey(const QString& key, SessionStatus& status);

/// One node of a session's setup: which node sat on which segment, with the calibrations used.
struct SessionNode {
    motion::NodeId nodeId = 0;
    QString nodeKey; ///< the acquisition layer's identity of the node (e.g. a Bluetooth address)
    QString segment; ///< the body segment's name, e.g. "upper_arm_r"
    /// The stored sensor calibration (CalibrationRepository::add) used, if any.
    std::optional<std::int64_t> calibrationId;
    /// The posture calibration used: q_SegmentFromSensor, scalar first (w, x, y, z), if any.
    std::optional<std::array<double, 4>> qSegmentFromSensor;
};

/// One node of the setup remembered for a patient (PatientRepository::nodeSetup).
struct NodeSetupEntry {
    motion::NodeId nodeId = 0;
    QString nodeKey; ///< the node's stable key (SessionController::nodeKeyOf), e.g. "sim-3"
    QString segment; ///< the body segment's name, e.g. "forearm_r"

    friend bool operator==(const NodeSetupEntry&, const NodeSetupEntry&) = default;
};

/// The clinical summary of one joint angle in a session: the one summary type of the core
/// (motion::AngleSummary). Stored under the channel's text name, so that channels a newer body
/// model adds are kept and shown even where this program has no AngleChannel for them.
using AngleSummary = motion::AngleSummary;

/// The summary's channel name (AngleSummary::channelName()) as Qt text, e.g. "elbow_r_flexion".
inline QString channelNameOf(const AngleSummary& summary) {
    const std::string_view name = summary.channelName();
    return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

/// Stored: the session's angle series and summaries are the offline estimator's result
/// (motion::estimateRecording) over its stored raw samples. Failed: processing failed; the raw
/// samples are kept, the session has no summary (message says why). Unknown: a status a newer
/// version wrote; the result is shown as it is, neither claimed nor refused.
enum class StoredResultStatus : std::uint8_t { Unknown, Stored, Failed };

/// What produced a session's stored result (schema 4).
struct StoredResultInfo {
    StoredResultStatus status = StoredResultStatus::Unknown;
    int estimatorVersion = 0; ///< motion::kEstimatorVersion of the program that processed it
    QString estimator; ///< e.g. "estimator 1, default filter, nine-axis, start smoothed backwards"
    std::int64_t frameCount = 0;
    QString message; ///< why processing failed (Failed); empty otherwise
    QDateTime processedAtUtc;
};

/// The offline estimator's result for one session, stored in place of the angles the live
/// pipeline wrote while recording (SessionRepository::storeResult).
struct ProcessedSessionResult {
    int estimatorVersion = 0;
    QString estimator;
    std::vector<double> timesS; ///< the frames' times, ascending
    /// By motion::AngleChannel: one value per frame (radians, NaN where not measured) for every
    /// channel of motion::angleChannelTable().
    std::array<std::vector<double>, motion::kAngleChannelCount> anglesRad;
    /// Every channel, in AngleChannel order, over the exercise.
    std::vector<AngleSummary> ranges;
};

/// One step of a session's recording protocol (schema 7): the movement asked for and the stretch
/// of the session clock in which it was performed.
struct ProtocolStep {
    QString movement; ///< the angle channel that measures it, e.g. "elbow_r_flexion"
    /// Session clock, seconds; empty when the recording ended before the step was reached.
    std::optional<double> startS;
    std::optional<double> endS; ///< empty while the step is in progress or when not reached

    friend bool operator==(const ProtocolStep&, const ProtocolStep&) = default;
};

/// The range of motion of one protocol step: its movement's angle over the step's time window.
struct ProtocolStepRange {
    int stepIndex = 0;
    ProtocolStep step;
    /// sampleCount 0 when the step was not reached or its angle has no sample in its window.
    AngleSummary summary;
};

struct SessionRecord {
    std::int64_t id = 0;
    std::int64_t patientId = 0;
    QDateTime startedAtUtc;
    double durationS = 0.0;
    SessionKind kind = SessionKind::Baseline; ///< never Unknown when the session is stored
    QString exercise;          ///< the exercise protocol performed, e.g. "Elbow flexion"
    QString sourceDescription; ///< e.g. "Simulated sensor suit (6 nodes)"
    bool simulated = false; ///< true when the data came from the simulator, shown wherever listed
    QString clinician;      ///< who ran the session
    QString notes;
    SessionStatus status =
        SessionStatus::Complete; ///< set by the store, not by SessionRepository::add()
    double sampleRateHz = 0.0;   ///< nominal rate of the nodes (and of the angle frames); 0 unknown
    std::vector<SessionNode> nodes; ///< the node-to-segment setup
    /// Input of SessionRepository::add() and output of the queries: the channels this program
    /// knows, in AngleChannel order.
    std::vector<AngleSummary> ranges;
    /// Input of SessionRepository::add() only (read with SessionRepository::protocol): the
    /// recording protocol, in the order its steps were asked for; empty when the session was
    /// recorded without one.
    std::vector<ProtocolStep> protocol;
    /// Output of the queries only: every stored channel by name, sorted by name.
    std::vector<AngleSummary> summaries;
    /// Output of the queries only: the stored result's provenance; empty while the angles are
    /// the ones the live pipeline wrote (a session recorded before schema 4, being processed, or
    /// interrupted).
    std::optional<StoredResultInfo> result;
};

/// A sensor calibration as stored: the value and when it was stored.
struct StoredCalibration {
    std::int64_t id = 0;
    QDateTime storedAtUtc;
    motion::SensorCalibration calibration;
};

/// A mark the clinician set while recording, on the session clock.
struct Marker {
    double timeS = 0.0;
    QString label;
};

/// A stretch of the session clock in which a node delivered no sample although it should have.
struct RecordingGap {
    motion::NodeId nodeId = 0;
    double fromS = 0.0; ///< time of the last sample before the gap
    double toS = 0.0;   ///< time of the first sample after it
};

/// Six-axis: one node's orientation as the live estimator had it at one instant of a session
/// recorded in the workstation (motion::HeadingAnchor), stored so that processing the session
/// again gives each node the heading it had live.
struct HeadingAnchorRecord {
    motion::NodeId nodeId = 0;
    double timeS = 0.0;                                         ///< session clock
    std::array<double, 4> qWorldFromSensor{1.0, 0.0, 0.0, 0.0}; ///< scalar first (w, x, y, z)
};

/// One joint angle of one session as a time series.
struct AngleSeries {
    QString channel;
    std::vector<double> timeS;
    std::vector<double> valuesRad;
};

/// What is stored of one node in one session.
struct NodeRecordingInfo {
    motion::NodeId nodeId = 0;
    std::int64_t chunkCount = 0;
    std::int64_t sampleCount = 0;
    double firstTimeS = 0.0;
    double lastTimeS = 0.0;
};

/// A protocol step's stretch of the session clock, as a comparison row took its range.
struct StepWindow {
    int stepIndex = 0; ///< in the session's protocol, from 0
    double startS = 0.0;
    double endS = 0.0;
};

/// One row of the comparison of two sessions: an angle before and after.
struct AngleComparison {
    QString channel;
    AngleSummary before;
    AngleSummary after;
    double rangeChangeDeg = 0.0;
    /// Change of the range relative to the range before, percent; empty when the range before is
    /// under motion::kMinRangeForRelativeChangeDeg (a percentage of it would measure noise).
    std::optional<double> rangeChangePercent;
    double minChangeDeg = 0.0;
    double maxChangeDeg = 0.0;
    /// Comparing by protocol step: the step of each session the range was taken over; empty
    /// when that session did not perform the movement, and without protocols.
    std::optional<StepWindow> beforeStep;
    std::optional<StepWindow> afterStep;
};

struct SessionComparison {
    std::int64_t beforeSessionId = 0;
    std::int64_t afterSessionId = 0;
    /// True when both sessions were recorded with a protocol: then `angles` has one row per
    /// movement of either protocol (in the before session's order, then the after session's
    /// others), each side's range taken over its step's window; a side whose session did not
    /// perform the movement has sampleCount 0 and the row no change (0, no percentage).
    bool byProtocolStep = false;
    /// Without protocols: channels measured (sampleCount > 0) in both sessions, sorted by name.
    std::vector<AngleComparison> angles;
};

/// One session's value of one angle, for a trend chart over a patient's sessions.
struct TrendPoint {
    std::int64_t sessionId = 0;
    QDateTime startedAtUtc;
    SessionKind kind = SessionKind::Unknown;
    AngleSummary summary;
};

/// What deleting a patient deletes: shown to the user before they confirm.
struct DeletionPreview {
    std::int64_t patientId = 0;
    QString clinicId;
    QString displayName;
    std::int64_t sessionCount = 0;
    std::int64_t sampleChunkCount = 0;
    std::int64_t sampleCount = 0;
    std::int64_t angleChunkCount = 0;
    std::int64_t markerCount = 0;
};

enum class ExportPrivacy : std::uint8_t {
    Identified,   ///< name and date of birth included
    Pseudonymised ///< only the clinic identifier; no name, date of birth, notes or diagnosis text
};

/// A patient's data for export. With ExportPrivacy::Pseudonymised the patient's displayName,
/// dateOfBirth, diagnosis and notes and the sessions' notes are empty.
struct PatientExport {
    ExportPrivacy privacy = ExportPrivacy::Pseudonymised;
    PatientRecord patient;
    std::vector<SessionRecord> sessions;
};

/// One entry of the append-only audit log (docs/data-model.md, "Audit log").
struct AuditEntry {
    std::int64_t id = 0;
    QDateTime atUtc;
    QString clinician;
    /// "view", "search", "export", "import", "delete", "create", "update", "recover"
    QString action;
    std::optional<std::int64_t> patientId;
    /// The patient's clinic id while the patient exists (not stored in the entry itself, so that
    /// a deleted patient's entries name no one outside this database).
    QString patientClinicId;
    QString detail;
    QString prevHash; ///< row_hash of the entry before (64 zeros for the first), hex
    QString rowHash;  ///< SHA-256 of prevHash and this entry's canonical content, hex
};

/// What a walk along the audit log's hash chain found.
struct AuditVerification {
    std::int64_t rowCount = 0;
    /// The first entry whose stored hashes do not match what its content and its predecessor
    /// give; empty when the whole chain is intact.
    std::optional<std::int64_t> firstBrokenId;
    /// What differs there, e.g. "row_hash is 3f2a..., its content gives 9b1c...".
    QString problem;
    bool intact() const { return !firstBrokenId.has_value(); }
};

} // namespace rehab::storage
