// Import of a raw recording CSV (docs/formats.md, "Raw recording CSV"), recorded elsewhere or
// exported from another workstation, into a new session of a patient: the file is validated (the
// reader's line-numbered messages), processed by the batch path (motion::computeRecordingAngles:
// posture calibration from the header's phases with the N-pose's gyroscope bias, the estimator's
// offline mode, clinical angles and their summary) and stored through storage::RecordingWriter:
// raw samples, the node setup with each node's mounting and its N-pose gyroscope bias (as a node
// calibration), and the header's calibration and other lines as markers (labels starting "# ",
// which the raw export writes back as header lines). Then the session is processed again from
// what was stored and that result is stored (stored_result.h): the numbers `rehabmotion-cli
// angles` prints for the file.
//
// Everything that can be wrong with the file or the patient is found before anything is stored,
// so a failed import stores nothing.
#pragma once

#include "rehab/motion/recording_angles.h"
#include "rehab/motion/result.h"
#include "rehab/session/database_connection.h"
#include "rehab/storage/database.h"
#include "rehab/storage/records.h"

#include <QString>
#include <cstdint>
#include <functional>
#include <optional>

namespace rehab::session {

struct ImportOptions {
    storage::SessionKind kind = storage::SessionKind::Baseline;
    /// The exercise performed; the key "imported_recording" when empty.
    QString exercise;
    /// Who imports; the database's clinician() when empty.
    QString clinician;
    QString notes;
    /// The batch processing (filter, strictness of the functional calibration, limits).
    motion::RecordingAnglesParams processing;
};

struct ImportResult {
    std::int64_t sessionId = 0;
    bool simulated = false;
    std::size_t sampleCount = 0;
    std::size_t frameCount = 0;
    std::size_t angleCount = 0; ///< angles measured
    /// Remarks of the posture calibration (e.g. a functional movement replaced by the N-pose).
    std::vector<std::string> notes;
    /// False when the stored session could not be processed again: it keeps its raw samples,
    /// has no summary, and storedResultError says why.
    bool resultStored = false;
    QString storedResultError;
};

/// The patient with this clinic identifier (exact, after trimming); a message naming it if none.
Result<storage::PatientRecord> findPatientByClinicId(storage::Database& database,
                                                     const QString& clinicId);

/// Imports the recording in `filePath` into a new session of patient `patientId`. Errors name the
/// file and, for a malformed file, the line. A recording with `# simulated` header lines is stored
/// as simulated.
Result<ImportResult> importRawRecording(storage::Database& database, std::int64_t patientId,
                                        const QString& filePath, const ImportOptions& options = {});
/// The same on a connection of its own, opened (and closed) by the calling thread: for a job
/// that runs off the window's thread.
Result<ImportResult> importRawRecording(const JobConnection& connection, std::int64_t patientId,
                                        const QString& filePath, const ImportOptions& options = {});

} // namespace rehab::session
