// Starting and stopping a recording (recording_service.h).
#include "rehab/session/recording_service.h"

#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"

#include <QDateTime>
#include <memory>
#include <utility>

namespace rehab::session {

RecordingService::RecordingService(SessionController& controller, storage::Database& database,
                                   QObject* parent)
    : QObject(parent)
    , m_controller(controller)
    , m_database(database) {}

storage::SessionRecord RecordingService::sessionRecordFor(const RecordingRequest& request) const {
    const acquisition::SensorSource& source = m_controller.source();
    storage::SessionRecord header;
    header.patientId = request.patientId;
    header.startedAtUtc = QDateTime::currentDateTimeUtc();
    header.kind = request.kind;
    // A key, shown in each reader's language (ReportText::exerciseName), so that a patient's list
    // does not mix the languages the sessions were recorded in.
    header.exercise = source.isSimulated() ? QStringLiteral("simulated_circuit")
                                           : QStringLiteral("free_exercise");
    header.sourceDescription = source.description();
    header.simulated = source.isSimulated();
    header.clinician = m_database.clinician();
    header.sampleRateHz = source.sampleRateHz();
    header.protocol = request.protocol;
    // The setup in use (assigned nodes, their segments and posture calibrations), with the sensor
    // calibration each node starts from: what a replay needs to compute the same angles.
    for (storage::SessionNode setup : m_controller.sessionNodes()) {
        if (const auto calibration = m_database.calibrations().latest(setup.nodeKey);
            calibration && calibration->has_value()) {
            setup.calibrationId = (*calibration)->id;
        }
        header.nodes.push_back(std::move(setup));
    }
    return header;
}

Result<std::int64_t> RecordingService::start(const RecordingRequest& request) {
    if (request.patientId <= 0) {
        return fail("no patient is chosen for the recording");
    }
    if (m_controller.isRecording()) {
        return fail("a recording is already running");
    }
    if (!m_controller.isStreaming()) {
        return fail("no sensor data is arriving");
    }
    // The session is stored while it is recorded: raw samples and angles go through a writer on its
    // own thread, so a crash loses at most the last second.
    auto writer = std::make_unique<storage::RecordingWriter>(m_database.settings());
    const auto sessionId = writer->start(sessionRecordFor(request));
    if (!sessionId) {
        return tl::unexpected(sessionId.error());
    }
    m_controller.startRecording(std::move(writer));
    Q_EMIT recordingStarted(*sessionId);
    return *sessionId;
}

RecordingStopped
RecordingService::stop(std::optional<std::vector<storage::ProtocolStep>> protocolSteps) {
    RecordingStopped stopped;
    if (!m_controller.isRecording()) {
        return stopped;
    }
    if (protocolSteps) {
        m_controller.setRecordingProtocol(std::move(*protocolSteps));
    }
    stopped.wasRecording = true;
    stopped.summary = m_controller.stopRecording();
    stopped.calibrationFailures = storeTrackedCalibrations();
    return stopped;
}

QStringList RecordingService::storeTrackedCalibrations() {
    // The gyroscope bias drifts with temperature and age; the bias tracked during this recording
    // is the best starting point for the node's next session, which then converges at once instead
    // of waiting for its first rests. It is stored as a new calibration record (history is kept),
    // dated now so that it becomes the node's latest.
    const std::int64_t nowUnixMs = QDateTime::currentMSecsSinceEpoch();
    QStringList failures;
    for (const motion::SensorCalibration& current : m_controller.currentCalibrations()) {
        if (!current.gyro.estimated || current.nodeKey.empty()) {
            continue;
        }
        // The pipeline republishes its snapshot at most once a second, so a magnetometer fit
        // stored moments ago may not be in it yet: keep the stored record's other parts and
        // replace only the bias.
        motion::SensorCalibration calibration = current;
        if (const auto stored =
                m_database.calibrations().latest(QString::fromStdString(current.nodeKey));
            stored && stored->has_value()) {
            calibration = (*stored)->calibration;
            calibration.nodeKey = current.nodeKey;
            calibration.gyro = current.gyro;
        }
        calibration.calibratedAtUnixMs = nowUnixMs;
        if (const auto stored = m_database.calibrations().add(calibration); !stored) {
            failures << QString::fromStdString(stored.error().message);
        }
    }
    Q_EMIT trackedCalibrationsStored();
    return failures;
}

} // namespace rehab::session
