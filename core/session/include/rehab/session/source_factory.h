// Makes the sensor source the user chose (the settings' rate with `--source sim|ble`, `--replay
// FILE`, `--replay-session ID`): the simulated suit, Bluetooth LE nodes, the replay of a raw
// recording, or the replay of a stored session. The workstation's main() calls it; the messages
// say what was wrong with the choice, in the words of the command line.
//
// The command-line tool makes no live source outside its soak command (app/commands), whose
// engine wires the simulated suit to a writer of its own.
#pragma once

#include "rehab/acquisition/sensor_source.h"
#include "rehab/motion/result.h"

#include <QString>
#include <cstdint>
#include <memory>

namespace rehab::storage {
class Database;
}

namespace rehab::session {

/// Where the samples come from.
struct SourceChoice {
    /// "sim" (the simulated suit) or "ble" (Bluetooth LE nodes); ignored with a replay.
    QString sourceName = QStringLiteral("sim");
    /// A raw recording (docs/protocol.md, raw CSV) to replay instead; empty for a live source.
    QString replayPath;
    /// The replay's pace: 1 as recorded, 10 ten times faster; (0, 1000].
    double speedFactor = 1.0;
    /// The rate of a live source (the settings' sample rate).
    int sampleRateHz = 100;
};

/// The replay speed written on the command line: a factor above 0 and at most 1000.
Result<double> parseSpeedFactor(const QString& text);

/// The source of `choice` (not started), or why there is none: an unknown source name, a speed
/// out of range, a raw recording that cannot be read. A raw recording whose header says it was
/// simulated (`# simulated ...`) replays labelled as simulated.
Result<std::unique_ptr<acquisition::SensorSource>> makeSensorSource(const SourceChoice& choice);

/// The replay of a stored session's raw samples at `speedFactor` (simulated when the session
/// was), or why it cannot be replayed (no such session, no samples).
Result<std::unique_ptr<acquisition::SensorSource>>
makeStoredSessionSource(storage::Database& database, std::int64_t sessionId, double speedFactor);

} // namespace rehab::session
