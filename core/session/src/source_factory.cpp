// Makes the chosen sensor source (source_factory.h).
#include "rehab/session/source_factory.h"

#include "rehab/acquisition/ble_source.h"
#include "rehab/acquisition/replay_source.h"
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/raw_recording.h"
#include "rehab/session/stored_replay.h"

#include <QFileInfo>
#include <algorithm>

// The messages keep the translation context ("main") they had in the workstation's main(), so
// that their translations stay; lupdate reads the literal calls.
namespace rehab::session {
namespace {

constexpr double kMaxSpeedFactor = 1000.0;

bool speedFactorInRange(double factor) {
    return factor > 0.0 && factor <= kMaxSpeedFactor;
}

/// A raw recording written by the simulator says so in a `# simulated ...` header line; its replay
/// must keep the SIMULATED label.
bool rawRecordingIsSimulated(const motion::RawRecording& raw) {
    return std::any_of(raw.otherHeaderLines.begin(), raw.otherHeaderLines.end(),
                       [](const std::string& line) {
                           return line.starts_with("# simulated") || line.starts_with("#simulated");
                       });
}

} // namespace

Result<double> parseSpeedFactor(const QString& text) {
    bool ok = false;
    const double factor = text.toDouble(&ok);
    if (!ok || !speedFactorInRange(factor)) {
        return fail(ErrorCode::InvalidInput,
                    REHAB_TR_NOOP("main", "--speed needs a factor above 0 and at most 1000, not "
                                          "'%1'."),
                    text);
    }
    return factor;
}

Result<std::unique_ptr<acquisition::SensorSource>> makeSensorSource(const SourceChoice& choice) {
    using acquisition::SensorSource;
    if (!choice.replayPath.isEmpty()) {
        if (!speedFactorInRange(choice.speedFactor)) {
            return fail(ErrorCode::InvalidInput,
                        REHAB_TR_NOOP("main", "--speed needs a factor above 0 and at most 1000, "
                                              "not '%1'."),
                        QString::number(choice.speedFactor));
        }
        auto raw = motion::readRawCsvFile(choice.replayPath.toStdString());
        if (!raw) {
            return fail(raw.error().code, REHAB_TR_NOOP("main", "Cannot replay %1: %2"),
                        choice.replayPath, raw.error());
        }
        auto recording =
            acquisition::ReplayRecording::fromRaw(*raw, QFileInfo(choice.replayPath).fileName());
        recording.simulated = rawRecordingIsSimulated(*raw);
        return std::unique_ptr<SensorSource>(
            std::make_unique<acquisition::ReplaySource>(std::move(recording), choice.speedFactor));
    }
    if (choice.sourceName == QLatin1String("sim")) {
        auto config = acquisition::SimulatedSuitConfig::fullBody();
        config.sampleRateHz = choice.sampleRateHz;
        return std::unique_ptr<SensorSource>(
            std::make_unique<acquisition::SimulatedSuit>(std::move(config)));
    }
    if (choice.sourceName == QLatin1String("ble")) {
        // Scans for RehabMotion nodes and WitMotion sensors; without an adapter the source fails
        // at start() with a message the window shows. Until the sensor setup screen assigns nodes
        // per session, nodes 1-15 sit on the full-body preset (docs/protocol.md).
        // The rate goes to every node in its configuration command when it connects.
        acquisition::BleSourceConfig config;
        config.sampleRateHz = static_cast<std::uint16_t>(choice.sampleRateHz);
        config.nodes = acquisition::fullBodyNodeSetup();
        return std::unique_ptr<SensorSource>(
            std::make_unique<acquisition::BleSource>(std::move(config)));
    }
    return fail(ErrorCode::InvalidInput,
                REHAB_TR_NOOP("main", "Unknown --source '%1': use sim or ble (or --replay FILE)."),
                choice.sourceName);
}

Result<std::unique_ptr<acquisition::SensorSource>>
makeStoredSessionSource(storage::Database& database, std::int64_t sessionId, double speedFactor) {
    if (!speedFactorInRange(speedFactor)) {
        return fail(ErrorCode::InvalidInput,
                    REHAB_TR_NOOP("main", "--speed needs a factor above 0 and at most 1000, not "
                                          "'%1'."),
                    QString::number(speedFactor));
    }
    auto recording = replayRecordingOfSession(database, sessionId);
    if (!recording) {
        return tl::unexpected(recording.error());
    }
    return std::unique_ptr<acquisition::SensorSource>(
        std::make_unique<acquisition::ReplaySource>(std::move(*recording), speedFactor));
}

} // namespace rehab::session
