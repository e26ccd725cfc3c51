// Starting and stopping a recording for the UI: the session record (patient, kind, source,
// clinician, protocol), the node setup with each node's key and the sensor calibration it starts
// from, and the recording writer that stores the session while it is recorded. At Stop it hands
// the protocol's step times to the session and stores the gyroscope bias tracked during the
// recording as each node's new calibration. The capture page calls it and shows what it reports.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/session/session_controller.h"

#include <QObject>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <optional>
#include <vector>

namespace rehab::storage {
class Database;
}

namespace rehab::session {

/// What the user chose for the next recording.
struct RecordingRequest {
    std::int64_t patientId = 0;
    storage::SessionKind kind = storage::SessionKind::Baseline;
    /// The recording protocol's steps as chosen (stored at once, so that an interrupted session
    /// keeps it); empty without a protocol.
    std::vector<storage::ProtocolStep> protocol;
};

/// What stop() did.
struct RecordingStopped {
    RecordingSummary summary;
    /// False when no recording was running (nothing else is set then).
    bool wasRecording = false;
    /// The nodes whose tracked gyroscope bias could not be stored, with why (empty when all were).
    QStringList calibrationFailures;
};

class RecordingService : public QObject {
    Q_OBJECT
public:
    /// Both must outlive the service.
    RecordingService(SessionController& controller, storage::Database& database,
                     QObject* parent = nullptr);

    /// The session record a recording of `request` stores with the source and setup in use: the
    /// exercise key ("simulated_circuit" for the simulated suit, "free_exercise" otherwise), the
    /// source's description, rate and simulated flag, the clinician, the protocol, and each
    /// assigned node with the id of its latest stored sensor calibration. Reads the database.
    storage::SessionRecord sessionRecordFor(const RecordingRequest& request) const;

    /// Stores the session record and starts recording into it; returns the new session's id.
    /// Refused (nothing stored) without a patient, while no data arrives, or while recording.
    Result<std::int64_t> start(const RecordingRequest& request);

    /// Ends the recording: stores the protocol's steps with their times (when `protocolSteps` is
    /// given), finishes the session, and stores each node's tracked gyroscope bias as its new
    /// calibration (trackedCalibrationsStored() follows). Nothing happens when not recording.
    RecordingStopped stop(std::optional<std::vector<storage::ProtocolStep>> protocolSteps = {});

    /// Stores the gyroscope bias each node tracked as its new calibration record (history is
    /// kept), keeping the rest of the node's stored calibration; returns the failures.
    QStringList storeTrackedCalibrations();

Q_SIGNALS:
    /// start() stored this session and recording began.
    void recordingStarted(qint64 sessionId);
    /// storeTrackedCalibrations() stored the nodes' tracked bias (some may have failed).
    void trackedCalibrationsStored();

private:
    SessionController& m_controller;
    storage::Database& m_database;
};

} // namespace rehab::session
