// rehab-soak's parts: its options, the faulty suit, the run through the live path, and the checks
// of what was stored (docs/reliability.md, "Soak and faults").
//
// The suit engine is driven directly (as fast as it goes, or --speed times real time), so that a
// two-hour session runs in minutes and the same seed gives the same session; the Pipeline and the
// RecordingWriter are the classes SessionController wires together for the workstation.
#pragma once

#include "rehab/acquisition/node_status.h"
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/imu_sample.h"
#include "rehab/motion/result.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"

#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QTextStream>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace rehab::soak {

struct SoakOptions {
    double minutes = 120.0; ///< session time to simulate
    double speed = 0.0;     ///< times real time; 0: as fast as the machine goes
    QString databasePath;   ///< empty: a temporary file, removed at the end
    std::uint64_t seed = 7; ///< of the radio
    bool dropouts = true;
    bool disturbances = true;
    bool idealClocks = false;
    bool verbose = false; ///< print every angle's error against the truth
    std::optional<motion::NodeId> strayNode;
};

/// The options of `arguments` (the program's, without its name), or the exit code when the run is
/// over before it starts: 0 after --help, 2 after a usage error (said on `err`).
struct ParsedOptions {
    std::optional<SoakOptions> options;
    int exitCode = 0;
};
ParsedOptions parseSoakOptions(const QStringList& arguments, QTextStream& out, QTextStream& err);

/// The simulated suit with its faults.
struct SoakSuit {
    acquisition::SimulatedSuitConfig config;
    double durationS = 0.0;
    /// Indices (into config.segments) of the nodes that drop out; config.radio.dropouts[k] is
    /// droppingNodes[k]'s.
    std::vector<std::size_t> droppingNodes;
    int disturbanceCount = 0;
};
SoakSuit makeSoakSuit(const SoakOptions& options);

/// The database recorded into, with the simulated patient and the session's header.
struct SoakDatabase {
    std::unique_ptr<QTemporaryDir> scratch; ///< holds a temporary database while the run lasts
    QString path;
    std::unique_ptr<storage::Database> database;
    std::vector<acquisition::NodeDescriptor> nodes;
    storage::SessionRecord header;
};
/// Opens the database and adds the simulated patient; a message when that fails.
Result<SoakDatabase> openSoakDatabase(const SoakOptions& options, const SoakSuit& suit);

/// What the run through the live path left behind.
struct SoakRun {
    std::int64_t sessionId = 0;
    storage::RecordingWriterOptions writerOptions;
    Result<void> finished;        ///< the writer's finish()
    bool writerFailed = false;    ///< the writer failed while recording
    std::uint64_t delivered = 0;  ///< samples delivered by the suit (not the stray node's)
    std::uint64_t straysSent = 0; ///< samples of the stray node sent
    std::uint64_t pipelineDropped = 0;
    std::vector<double> rssMiB;    ///< the resident set every 10 s of session time
    std::vector<int> lostEpisodes; ///< per node, how often it was seen lost
    double wallS = 0.0;
    storage::RecordingWriterStats writerStats;
    storage::UnknownNodeTally unknownNodes;
    acquisition::NodeStatusList finalStatus;
};
/// Runs the session (printing its setup to `out`); a message when it could not start.
Result<SoakRun> runSoakSession(const SoakOptions& options, const SoakSuit& suit, SoakDatabase& db,
                               QTextStream& out);

/// One line of the report: PASS or FAIL, what was checked, what was found.
struct SoakCheck {
    QString name;
    bool passed = false;
    QString detail;
};
using SoakChecks = std::vector<SoakCheck>;

/// The recording was stored, and the live path dropped nothing but the stray node's samples.
void checkRecording(const SoakRun& run, SoakChecks& checks);
/// The stored samples: in order per node, every hole a gap, every dropout a gap and a reconnect.
void checkStoredSamples(const SoakSuit& suit, const SoakDatabase& db, const SoakRun& run,
                        SoakChecks& checks);
/// The resident set stayed flat after the warm-up.
void checkMemory(const SoakRun& run, SoakChecks& checks);
/// The stored angles and the session summary against the simulator's truth (soak_truth.cpp).
void checkTruth(const SoakOptions& options, const SoakSuit& suit, const SoakDatabase& db,
                const SoakRun& run, SoakChecks& checks, QTextStream& out);
/// Nothing of the stray node stored, and every one of its samples counted.
void checkStrayNode(motion::NodeId strayNode, const SoakDatabase& db, const SoakRun& run,
                    SoakChecks& checks);
/// SQLite's integrity check of the database file.
void checkIntegrity(const SoakDatabase& db, SoakChecks& checks);

/// The whole soak: suit, database, run, checks, report. 0 when every check passed, else 1.
int runSoak(const SoakOptions& options, QTextStream& out, QTextStream& err);

} // namespace rehab::soak
