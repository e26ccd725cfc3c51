// rehab-soak's run: the suit with its faults, the database, the session through the live path, and
// the report of the checks.
#include "rehab/motion/units.h"
#include "rehab/session/pipeline.h"
#include "rehab/session/pipeline_output.h"
#include "soak.h"

#include <QDateTime>
#include <QFileInfo>
#include <chrono>
#include <cmath>
#include <fstream>
#include <string>
#include <thread>

namespace rehab::soak {
namespace {

/// VmRSS (resident set) of this process in MiB, from /proc/self/status; 0 when unavailable.
double residentMiB() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("VmRSS:", 0) == 0) {
            return std::stod(line.substr(6)) / 1024.0; // kB
        }
    }
    return 0.0;
}

/// The session's header: the simulated suit's nodes on their segments, marked as simulated.
void describeSession(const SoakSuit& suit, std::int64_t patientId, SoakDatabase& db) {
    const acquisition::SimulatedSuitConfig& config = suit.config;
    const std::size_t nodeCount = config.segments.size();
    storage::SessionRecord& header = db.header;
    header.patientId = patientId;
    header.startedAtUtc = QDateTime::currentDateTimeUtc();
    header.exercise = QStringLiteral("Simulated exercise circuit (soak test)");
    header.sourceDescription =
        QStringLiteral("Simulated sensor suit (%1 nodes), soak test").arg(nodeCount);
    header.simulated = true;
    header.clinician = db.database->clinician();
    header.sampleRateHz = config.sampleRateHz;
    for (std::size_t n = 0; n < nodeCount; ++n) {
        const auto id = static_cast<motion::NodeId>(n + 1);
        db.nodes.push_back({id, config.segments[n], QString()});
        storage::SessionNode setup;
        setup.nodeId = id;
        setup.nodeKey = QStringLiteral("sim-%1").arg(id);
        const std::string_view segment = motion::segmentName(config.segments[n]);
        setup.segment = QString::fromUtf8(segment.data(), static_cast<qsizetype>(segment.size()));
        header.nodes.push_back(setup);
    }
}

/// What one 10 ms tick of the run needs besides the suit: the live path and its buffers, sized
/// before the run.
struct SoakLivePath {
    session::Pipeline& pipeline;
    session::PipelineOutput& output;
    storage::RecordingWriter& writer;
    acquisition::SampleBatch batch;
    std::vector<session::AngleFrame> angleScratch;
    std::vector<storage::AngleFrame> frames;
    std::uint64_t angleCursor = 0;
};

/// One tick: the suit's samples (and the stray node's) through the pipeline into the writer,
/// with the angle frames the pipeline published.
void runSoakTick(double nowS, const SoakOptions& options, acquisition::SimulatedSuitEngine& engine,
                 SoakLivePath& path, SoakRun& run) {
    path.batch.clear();
    engine.advanceTo(nowS, path.batch);
    run.delivered += path.batch.size();
    if (options.strayNode && !path.batch.empty()) {
        motion::NodeSample stray = path.batch.front();
        stray.nodeId = *options.strayNode;
        path.batch.push_back(stray);
        ++run.straysSent;
    }
    path.pipeline.processBatch(path.batch);
    path.writer.addSamples(path.batch);
    path.angleScratch.clear();
    path.output.anglesSince(path.angleCursor, path.angleScratch);
    path.frames.clear();
    for (const auto& a : path.angleScratch) {
        path.frames.push_back({a.timeS, a.anglesRad});
    }
    path.writer.addAngleFrames(path.frames);
}

/// Which nodes are lost now; counts each node's lost episodes (as the UI polls the link states).
void countLostEpisodes(const acquisition::NodeStatusList& status, std::vector<bool>& wasLost,
                       SoakRun& run) {
    for (std::size_t n = 0; n < wasLost.size() && n < status.size(); ++n) {
        const bool lost = status[n].state == acquisition::NodeLinkState::Lost;
        run.lostEpisodes[n] += lost && !wasLost[n] ? 1 : 0;
        wasLost[n] = lost;
    }
}

/// The run itself: 10 ms ticks of the suit, as its timer would wake it, paced by --speed.
void runSoakTicks(const SoakOptions& options, const SoakSuit& suit, SoakLivePath& path,
                  SoakRun& run) {
    acquisition::SimulatedSuitEngine engine(suit.config);
    const std::size_t nodeCount = suit.config.segments.size();
    run.lostEpisodes.assign(nodeCount, 0);
    std::vector<bool> wasLost(nodeCount, false);
    const auto wall0 = std::chrono::steady_clock::now();
    const auto ticks = static_cast<std::int64_t>(std::llround(suit.durationS * 100.0));
    for (std::int64_t tick = 1; tick <= ticks; ++tick) {
        const double nowS = static_cast<double>(tick) * 0.01;
        runSoakTick(nowS, options, engine, path, run);
        if (tick % 50 == 0) // the link states twice a simulated second, as the UI polls them
            countLostEpisodes(engine.status(), wasLost, run);
        if (tick % 1000 == 0) { // every 10 s of session time
            run.rssMiB.push_back(residentMiB());
            if (path.writer.state() == storage::RecordingWriter::State::Failed) {
                run.writerFailed = true;
                break;
            }
        }
        if (options.speed > 0.0) {
            std::this_thread::sleep_until(
                wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(nowS / options.speed)));
        }
    }
    run.wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    run.finalStatus = engine.status();
}

void printSoakSetup(const SoakOptions& options, const SoakSuit& suit, const SoakDatabase& db,
                    std::int64_t sessionId, QTextStream& out) {
    out << "Soak: " << options.minutes
        << " min of simulated session time, 15 nodes at 100 Hz, 10 % loss, "
        << "20 ms jitter, " << suit.droppingNodes.size() << " nodes dropping 5 s a minute, "
        << suit.disturbanceCount << " magnetic disturbance episode(s); "
        << (options.speed > 0.0 ? QStringLiteral("%1x real time").arg(options.speed)
                                : QStringLiteral("as fast as possible"))
        << "\nDatabase: " << db.path << " (session " << sessionId << ", simulated)\n";
    out.flush();
}

void printSoakReport(const SoakOptions& options, const SoakSuit& suit, const SoakDatabase& db,
                     const SoakRun& run, QTextStream& out) {
    out << "Ran " << options.minutes << " min of session time in "
        << QString::number(run.wallS, 'f', 1) << " s ("
        << QString::number(suit.durationS / run.wallS, 'f', 1) << "x real time); "
        << "loss on node 1 " << QString::number(run.finalStatus[0].lossFraction * 100.0, 'f', 2)
        << " %, writer CPU " << QString::number(run.writerStats.writerCpuS, 'f', 1)
        << " s, database "
        << QString::number(static_cast<double>(QFileInfo(db.path).size()) / 1048576.0, 'f', 1)
        << " MiB\n";
    for (const storage::UnknownNodeTally::Entry& entry : run.unknownNodes.entries())
        out << "unknown node " << entry.nodeId << " ignored (" << entry.sampleCount
            << " samples)\n";
    if (run.unknownNodes.untrackedSampleCount() > 0)
        out << "further unknown nodes ignored (" << run.unknownNodes.untrackedSampleCount()
            << " samples)\n";
}

} // namespace

SoakSuit makeSoakSuit(const SoakOptions& options) {
    SoakSuit suit;
    suit.durationS = options.minutes * 60.0;
    acquisition::SimulatedSuitConfig& config = suit.config;
    config = acquisition::SimulatedSuitConfig::fullBody();
    config.radio.latencyS = 0.004;
    config.radio.jitterS = 0.020;
    config.radio.lossFraction = 0.10;
    config.radio.clockOffsetMaxS = options.idealClocks ? 0.0 : 10.0;
    config.radio.clockDriftMaxPpm = options.idealClocks ? 0.0 : 50.0;
    config.radio.seed = options.seed;
    // Two nodes (the right forearm's and the left shank's) lose their link for 5 s every minute,
    // at different moments.
    for (std::size_t n = 0; options.dropouts && n < config.segments.size(); ++n) {
        if (config.segments[n] == motion::Segment::ForearmR ||
            config.segments[n] == motion::Segment::ShankL) {
            suit.droppingNodes.push_back(n);
        }
    }
    for (std::size_t k = 0; k < suit.droppingNodes.size(); ++k) {
        config.radio.dropouts.push_back(
            {suit.droppingNodes[k], 30.0 + 20.0 * static_cast<double>(k), 60.0, 5.0});
    }
    // A magnetic disturbance (a steel object near a sensor) every 10 minutes, 20 s long, moving
    // from node to node; the first one a minute in, so that short runs see one.
    const motion::Segment disturbed[] = {motion::Segment::ForearmR, motion::Segment::ShankL,
                                         motion::Segment::Thorax, motion::Segment::HandL};
    for (double startS = 60.0; options.disturbances && startS + 20.0 < suit.durationS;
         startS += 600.0) {
        motion::MagneticDisturbance d;
        d.segment = disturbed[suit.disturbanceCount % 4];
        d.startS = startS;
        d.endS = startS + 20.0;
        config.simulator.magneticDisturbances.push_back(d);
        ++suit.disturbanceCount;
    }
    return suit;
}

Result<SoakDatabase> openSoakDatabase(const SoakOptions& options, const SoakSuit& suit) {
    SoakDatabase db;
    db.path = options.databasePath;
    if (db.path.isEmpty()) {
        db.scratch = std::make_unique<QTemporaryDir>();
        if (!db.scratch->isValid())
            return fail("could not create a temporary folder for the database");
        db.path = db.scratch->filePath(QStringLiteral("soak.sqlite"));
    }
    auto opened = storage::Database::open(db.path);
    if (!opened)
        return tl::unexpected(opened.error());
    db.database = std::move(*opened);
    storage::PatientRecord patient;
    patient.clinicId = QStringLiteral("SOAK-%1").arg(QDateTime::currentMSecsSinceEpoch());
    patient.displayName = QStringLiteral("Simulated soak subject");
    patient.heightM = suit.config.simulator.heightM;
    patient.notes = QStringLiteral("Created by rehab-soak: simulated data.");
    const auto patientId = db.database->patients().add(patient);
    if (!patientId)
        return tl::unexpected(patientId.error());
    describeSession(suit, *patientId, db);
    return db;
}

Result<SoakRun> runSoakSession(const SoakOptions& options, const SoakSuit& suit, SoakDatabase& db,
                               QTextStream& out) {
    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    if (!pipeline.configure(db.nodes, suit.config.sampleRateHz, suit.config.simulator.heightM))
        return fail("the pipeline refused the suit's setup");
    SoakRun run;
    storage::RecordingWriter writer(db.database->settings(), run.writerOptions);
    const auto sessionId = writer.start(db.header);
    if (!sessionId)
        return tl::unexpected(sessionId.error());
    run.sessionId = *sessionId;
    pipeline.beginRecording();
    printSoakSetup(options, suit, db, run.sessionId, out);

    SoakLivePath path{pipeline, *output, writer, {}, {}, {}, output->angleEndIndex()};
    path.batch.reserve(4096);
    runSoakTicks(options, suit, path, run);

    const motion::RangeAccumulator range = pipeline.endRecording();
    const std::vector<motion::AngleSummary> ranges(range.summaries().begin(),
                                                   range.summaries().end());
    run.finished = writer.finish(suit.durationS, ranges);
    run.writerStats = writer.stats();
    run.unknownNodes = writer.unknownNodes();
    run.pipelineDropped = pipeline.droppedSampleCount();
    return run;
}

int runSoak(const SoakOptions& options, QTextStream& out, QTextStream& err) {
    const SoakSuit suit = makeSoakSuit(options);
    Result<SoakDatabase> db = openSoakDatabase(options, suit);
    if (!db) {
        err << "rehab-soak: " << QString::fromStdString(db.error().message) << '\n';
        return 1;
    }
    const Result<SoakRun> run = runSoakSession(options, suit, *db, out);
    if (!run) {
        err << "rehab-soak: " << QString::fromStdString(run.error().message) << '\n';
        return 1;
    }
    SoakChecks checks;
    checkRecording(*run, checks);
    checkStoredSamples(suit, *db, *run, checks);
    checkMemory(*run, checks);
    checkTruth(options, suit, *db, *run, checks, out);
    if (options.strayNode)
        checkStrayNode(*options.strayNode, *db, *run, checks);
    checkIntegrity(*db, checks);

    printSoakReport(options, suit, *db, *run, out);
    bool allPassed = true;
    for (const SoakCheck& check : checks) {
        out << (check.passed ? "PASS  " : "FAIL  ") << check.name << ": " << check.detail << "\n";
        allPassed = allPassed && check.passed;
    }
    out << (allPassed ? "Soak passed.\n" : "Soak FAILED.\n");
    return allPassed ? 0 : 1;
}

} // namespace rehab::soak
