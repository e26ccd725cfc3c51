// `rehabmotion-cli soak`: a long, accelerated session of the simulated suit under bad radio
// conditions through the whole live path (protocol codec, timeline, the session Pipeline, the
// RecordingWriter on its own thread into a file database), then checks what was stored: nothing
// crashed or failed, every node's stored samples are in time order, every hole is marked as a gap,
// the memory stayed flat, and the session's angles and summary match the simulator's ground truth
// within the body model's accuracy targets (docs/validation.md: hinge < 2 deg, universal joints
// < 3 deg RMSE). It prints a report and exits 1 when a check fails (docs/reliability.md).
//
// The suit engine is driven directly (as fast as it goes, or --speed times real time), so that a
// two-hour session runs in minutes and the same seed gives the same session; the Pipeline and the
// RecordingWriter are the classes SessionController wires together for the workstation.
#include "commands/commands.h"
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/joint_angles.h"
#include "rehab/motion/units.h"
#include "rehab/session/pipeline.h"
#include "rehab/session/pipeline_output.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <thread>

namespace rehab::cli {
namespace {

using motion::AngleChannel;

QString soakUsage() {
    return QStringLiteral(
        "Usage: rehabmotion-cli soak [options]\n"
        "\n"
        "Runs the simulated suit (15 nodes at 100 Hz) with 10 % packet loss, 20 ms jitter\n"
        "(packets arrive out of order), clock offsets and drift, two nodes dropping out and\n"
        "reconnecting every minute and magnetic disturbance episodes, through the live pipeline\n"
        "and the recording writer into a database file, then checks the stored session: in\n"
        "order, gaps marked, memory flat, angles and summary against the simulator's truth.\n"
        "Everything it stores is marked as simulated. Exit code 1 when a check fails.\n"
        "\n"
        "Options:\n"
        "  --minutes M       session time to simulate (default 120)\n"
        "  --speed X         X times real time (default 0: as fast as the machine goes)\n"
        "  --database FILE   the SQLite file to record into (default: a temporary file, removed\n"
        "                    at the end); an existing RehabMotion database keeps its data\n"
        "  --seed N          random seed of the radio (default 7)\n"
        "  --no-dropouts     no node loses its link (to tell the faults' effects apart)\n"
        "  --no-disturbances no magnetic disturbance episodes\n"
        "  --ideal-clocks    node clocks without offset or drift\n"
        "  --stray-node ID   also deliver a sample of node ID (not in the setup) every 10 ms,\n"
        "                    as a neighbouring suit or a crafted packet would: it must be\n"
        "                    ignored and counted, never stored\n"
        "  --verbose         print every angle's error against the truth\n"
        "  -h, --help        show this help\n");
}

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

bool isHinge(AngleChannel channel) {
    return motion::jointInfo(motion::angleChannelInfo(channel).joint).type ==
           motion::JointType::Hinge;
}

/// Channels scored against the truth. The neck carries no node (it moves with the head), so its
/// angles are not measured. A readout is scored where its truth is defined (the shoulder's plane
/// of elevation, say, is not defined while the arm hangs; docs/angles.md).
bool isScored(AngleChannel channel) {
    return motion::angleChannelInfo(channel).joint != motion::Joint::Cervical;
}

QString channelName(AngleChannel channel) {
    const std::string_view name = motion::angleChannelInfo(channel).name;
    return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

struct Check {
    QString name;
    bool passed = false;
    QString detail;
};

} // namespace

int soakCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    double minutes = 120.0;
    double speed = 0.0;
    QString databasePath;
    std::uint64_t seed = 7;
    bool dropouts = true;
    bool disturbances = true;
    bool verbose = false;
    bool idealClocks = false;
    std::optional<motion::NodeId> strayNode;
    for (qsizetype i = 0; i < arguments.size(); ++i) {
        const QString& a = arguments[i];
        if (a == QLatin1String("-h") || a == QLatin1String("--help")) {
            out << soakUsage();
            return 0;
        }
        if (a == QLatin1String("--no-dropouts")) {
            dropouts = false;
            continue;
        }
        if (a == QLatin1String("--no-disturbances")) {
            disturbances = false;
            continue;
        }
        if (a == QLatin1String("--ideal-clocks")) {
            idealClocks = true;
            continue;
        }
        if (a == QLatin1String("--verbose")) {
            verbose = true;
            continue;
        }
        if (i + 1 >= arguments.size()) {
            err << "soak: "
                << (a.startsWith(QLatin1String("--")) ? a + QStringLiteral(" needs a value")
                                                      : QStringLiteral("unknown argument ") + a)
                << "\n"
                << soakUsage();
            return 2;
        }
        const QString value = arguments[++i];
        bool ok = false;
        if (a == QLatin1String("--minutes")) {
            minutes = value.toDouble(&ok);
            if (!ok || !std::isfinite(minutes) || minutes < 0.5 || minutes > 24 * 60) {
                err << "soak: --minutes must be a number from 0.5 to 1440, not '" << value << "'\n";
                return 2;
            }
        } else if (a == QLatin1String("--speed")) {
            speed = value.toDouble(&ok);
            if (!ok || !std::isfinite(speed) || speed < 0.0) {
                err << "soak: --speed must be 0 (as fast as possible) or a positive factor, not '"
                    << value << "'\n";
                return 2;
            }
        } else if (a == QLatin1String("--stray-node")) {
            const uint id = value.toUInt(&ok);
            if (!ok || id > 65535) {
                err << "soak: --stray-node must be a node id from 0 to 65535, not '" << value
                    << "'\n";
                return 2;
            }
            strayNode = static_cast<motion::NodeId>(id);
        } else if (a == QLatin1String("--database")) {
            databasePath = value;
        } else if (a == QLatin1String("--seed")) {
            seed = value.toULongLong(&ok);
            if (!ok) {
                err << "soak: --seed must be a whole number, not '" << value << "'\n";
                return 2;
            }
        } else {
            err << "soak: unknown option " << a << "\n" << soakUsage();
            return 2;
        }
    }

    // The suit and its radio.
    const double durationS = minutes * 60.0;
    acquisition::SimulatedSuitConfig config = acquisition::SimulatedSuitConfig::fullBody();
    config.radio.latencyS = 0.004;
    config.radio.jitterS = 0.020;
    config.radio.lossFraction = 0.10;
    config.radio.clockOffsetMaxS = idealClocks ? 0.0 : 10.0;
    config.radio.clockDriftMaxPpm = idealClocks ? 0.0 : 50.0;
    config.radio.seed = seed;
    // Two nodes (the right forearm's and the left shank's) lose their link for 5 s every minute,
    // at different moments.
    const std::size_t nodeCount = config.segments.size();
    std::vector<std::size_t> droppingNodes;
    for (std::size_t n = 0; n < nodeCount; ++n) {
        if (config.segments[n] == motion::Segment::ForearmR ||
            config.segments[n] == motion::Segment::ShankL) {
            droppingNodes.push_back(n);
        }
    }
    if (!dropouts) {
        droppingNodes.clear();
    }
    for (std::size_t k = 0; k < droppingNodes.size(); ++k) {
        config.radio.dropouts.push_back(
            {droppingNodes[k], 30.0 + 20.0 * static_cast<double>(k), 60.0, 5.0});
    }
    // A magnetic disturbance (a steel object near a sensor) every 10 minutes, 20 s long, moving
    // from node to node; the first one a minute in, so that short runs see one.
    const motion::Segment disturbed[] = {motion::Segment::ForearmR, motion::Segment::ShankL,
                                         motion::Segment::Thorax, motion::Segment::HandL};
    int disturbanceCount = 0;
    for (double startS = 60.0; disturbances && startS + 20.0 < durationS; startS += 600.0) {
        motion::MagneticDisturbance d;
        d.segment = disturbed[disturbanceCount % 4];
        d.startS = startS;
        d.endS = startS + 20.0;
        config.simulator.magneticDisturbances.push_back(d);
        ++disturbanceCount;
    }
    const motion::MotionSimulator truth(config.simulator);

    // The database: a temporary one unless given.
    std::optional<QTemporaryDir> scratch;
    if (databasePath.isEmpty()) {
        scratch.emplace();
        if (!scratch->isValid()) {
            err << "soak: could not create a temporary folder for the database\n";
            return 1;
        }
        databasePath = scratch->filePath(QStringLiteral("soak.sqlite"));
    }
    auto opened = storage::Database::open(databasePath);
    if (!opened) {
        err << "soak: " << QString::fromStdString(opened.error().message) << "\n";
        return 1;
    }
    storage::Database& database = **opened;
    storage::PatientRecord patient;
    patient.clinicId = QStringLiteral("SOAK-%1").arg(QDateTime::currentMSecsSinceEpoch());
    patient.displayName = QStringLiteral("Simulated soak subject");
    patient.heightM = config.simulator.heightM;
    patient.notes = QStringLiteral("Created by rehabmotion-cli soak: simulated data.");
    const auto patientId = database.patients().add(patient);
    if (!patientId) {
        err << "soak: " << QString::fromStdString(patientId.error().message) << "\n";
        return 1;
    }

    std::vector<acquisition::NodeDescriptor> nodes;
    storage::SessionRecord header;
    header.patientId = *patientId;
    header.startedAtUtc = QDateTime::currentDateTimeUtc();
    header.exercise = QStringLiteral("Simulated exercise circuit (soak test)");
    header.sourceDescription =
        QStringLiteral("Simulated sensor suit (%1 nodes), soak test").arg(nodeCount);
    header.simulated = true;
    header.clinician = database.clinician();
    header.sampleRateHz = config.sampleRateHz;
    for (std::size_t n = 0; n < nodeCount; ++n) {
        const auto id = static_cast<motion::NodeId>(n + 1);
        nodes.push_back({id, config.segments[n], QString()});
        storage::SessionNode setup;
        setup.nodeId = id;
        setup.nodeKey = QStringLiteral("sim-%1").arg(id);
        const std::string_view segment = motion::segmentName(config.segments[n]);
        setup.segment = QString::fromUtf8(segment.data(), static_cast<qsizetype>(segment.size()));
        header.nodes.push_back(setup);
    }

    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    if (!pipeline.configure(nodes, config.sampleRateHz, config.simulator.heightM)) {
        err << "soak: the pipeline refused the suit's setup\n";
        return 1;
    }
    storage::RecordingWriterOptions writerOptions;
    storage::RecordingWriter writer(database.settings(), writerOptions);
    const auto sessionId = writer.start(header);
    if (!sessionId) {
        err << "soak: " << QString::fromStdString(sessionId.error().message) << "\n";
        return 1;
    }
    pipeline.beginRecording();

    out << "Soak: " << minutes << " min of simulated session time, 15 nodes at 100 Hz, 10 % loss, "
        << "20 ms jitter, " << droppingNodes.size() << " nodes dropping 5 s a minute, "
        << disturbanceCount << " magnetic disturbance episode(s); "
        << (speed > 0.0 ? QStringLiteral("%1x real time").arg(speed)
                        : QStringLiteral("as fast as possible"))
        << "\nDatabase: " << databasePath << " (session " << *sessionId << ", simulated)\n";
    out.flush();

    // The run: 10 ms ticks of the suit, as its timer would wake it.
    acquisition::SimulatedSuitEngine engine(config);
    acquisition::SampleBatch batch;
    batch.reserve(4096);
    std::vector<session::AngleFrame> angleScratch;
    std::vector<storage::AngleFrame> frames;
    std::uint64_t angleCursor = output->angleEndIndex();
    std::uint64_t delivered = 0; // by the suit (not the stray node's)
    std::uint64_t straysSent = 0;
    std::vector<double> rssMiB;
    std::vector<int> lostEpisodes(nodeCount, 0);
    std::vector<bool> wasLost(nodeCount, false);
    bool writerFailed = false;
    const auto wall0 = std::chrono::steady_clock::now();
    const auto ticks = static_cast<std::int64_t>(std::llround(durationS * 100.0));
    for (std::int64_t tick = 1; tick <= ticks; ++tick) {
        const double nowS = static_cast<double>(tick) * 0.01;
        batch.clear();
        engine.advanceTo(nowS, batch);
        delivered += batch.size();
        if (strayNode && !batch.empty()) {
            motion::NodeSample stray = batch.front();
            stray.nodeId = *strayNode;
            batch.push_back(stray);
            ++straysSent;
        }
        pipeline.processBatch(batch);
        writer.addSamples(batch);
        angleScratch.clear();
        output->anglesSince(angleCursor, angleScratch);
        frames.clear();
        for (const auto& a : angleScratch) {
            frames.push_back({a.timeS, a.anglesRad});
        }
        writer.addAngleFrames(frames);
        if (tick % 50 == 0) { // the link states twice a simulated second, as the UI polls them
            const auto status = engine.status();
            for (std::size_t n = 0; n < nodeCount && n < status.size(); ++n) {
                const bool lost = status[n].state == acquisition::NodeLinkState::Lost;
                lostEpisodes[n] += lost && !wasLost[n] ? 1 : 0;
                wasLost[n] = lost;
            }
        }
        if (tick % 1000 == 0) { // every 10 s of session time
            rssMiB.push_back(residentMiB());
            if (writer.state() == storage::RecordingWriter::State::Failed) {
                writerFailed = true;
                break;
            }
        }
        if (speed > 0.0) {
            std::this_thread::sleep_until(
                wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(nowS / speed)));
        }
    }
    const motion::RangeAccumulator range = pipeline.endRecording();
    const std::vector<motion::RangeSummary> ranges(range.summaries().begin(),
                                                   range.summaries().end());
    const auto finished = writer.finish(durationS, ranges);
    const double wallS =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const auto writerStats = writer.stats();
    const storage::UnknownNodeTally unknownNodes = writer.unknownNodes();
    const auto finalStatus = engine.status();

    std::vector<Check> checks;
    checks.push_back({QStringLiteral("recording stored"), finished.has_value() && !writerFailed,
                      finished ? QStringLiteral("%1 samples, %2 angle frames in %3 commits")
                                     .arg(writerStats.committedSamples)
                                     .arg(writerStats.committedAngleFrames)
                                     .arg(writerStats.committedBatches)
                               : QString::fromStdString(finished.error().message)});
    checks.push_back(
        {QStringLiteral("no sample out of time order in the live path"),
         pipeline.droppedSampleCount() == straysSent && writerStats.droppedSamples == 0,
         QStringLiteral("pipeline dropped %1, writer dropped %2")
             .arg(pipeline.droppedSampleCount() - straysSent)
             .arg(writerStats.droppedSamples)});

    // Stored samples: in order per node, every hole marked as a gap, every dropout a gap.
    const double periodS = 1.0 / config.sampleRateHz;
    const double holeS = writerOptions.gapFactor * periodS;
    const auto gaps = database.recordings().gaps(*sessionId);
    std::map<motion::NodeId, std::vector<storage::RecordingGap>> gapsOf;
    if (gaps) {
        for (const auto& g : *gaps) {
            gapsOf[g.nodeId].push_back(g);
        }
    }
    std::int64_t storedSamples = 0;
    std::int64_t outOfOrder = 0;
    std::int64_t unmarkedHoles = 0;
    std::int64_t holes = 0;
    std::int64_t interpolated = 0;
    QString storageProblem = gaps ? QString() : QString::fromStdString(gaps.error().message);
    for (const auto& node : nodes) {
        const auto samples = database.recordings().rawSamples(*sessionId, node.nodeId);
        if (!samples) {
            storageProblem = QString::fromStdString(samples.error().message);
            continue;
        }
        storedSamples += static_cast<std::int64_t>(samples->size());
        const auto& nodeGaps = gapsOf[node.nodeId];
        for (std::size_t i = 0; i < samples->size(); ++i) {
            interpolated += (*samples)[i].interpolated ? 1 : 0;
            if (i == 0) {
                continue;
            }
            const double t0 = (*samples)[i - 1].sample.timeS;
            const double t1 = (*samples)[i].sample.timeS;
            outOfOrder += t1 > t0 ? 0 : 1;
            if (t1 - t0 > holeS) {
                ++holes;
                // Stored times are rounded to the microsecond.
                const bool marked =
                    std::any_of(nodeGaps.begin(), nodeGaps.end(), [&](const auto& g) {
                        return g.fromS <= t0 + 2e-6 && g.toS >= t1 - 2e-6;
                    });
                unmarkedHoles += marked ? 0 : 1;
            }
        }
    }
    checks.push_back({QStringLiteral("stored samples in time order per node"),
                      storageProblem.isEmpty() && outOfOrder == 0 && storedSamples > 0,
                      storageProblem.isEmpty()
                          ? QStringLiteral("%1 samples stored (%2 delivered, %3 interpolated), %4 "
                                           "out of order")
                                .arg(storedSamples)
                                .arg(delivered)
                                .arg(interpolated)
                                .arg(outOfOrder)
                          : storageProblem});
    checks.push_back({QStringLiteral("every hole in the stored samples is marked as a gap"),
                      storageProblem.isEmpty() && unmarkedHoles == 0,
                      QStringLiteral("%1 holes longer than %2 ms, %3 unmarked; %4 gaps stored")
                          .arg(holes)
                          .arg(holeS * 1000.0, 0, 'f', 0)
                          .arg(unmarkedHoles)
                          .arg(gaps ? static_cast<qsizetype>(gaps->size()) : 0)});
    // Every dropout of a dropping node is a stored gap of about its length, and the node came back.
    for (std::size_t k = 0; k < droppingNodes.size(); ++k) {
        const auto& d = config.radio.dropouts[k];
        int expected = 0;
        for (double t = d.firstAtS; t + d.durationS < durationS - 1.0; t += d.everyS) {
            ++expected;
        }
        const auto id = static_cast<motion::NodeId>(droppingNodes[k] + 1);
        const auto& nodeGaps = gapsOf[id];
        const auto longGaps = std::count_if(nodeGaps.begin(), nodeGaps.end(), [&](const auto& g) {
            return g.toS - g.fromS > d.durationS - 1.0;
        });
        const auto& status = finalStatus[droppingNodes[k]];
        checks.push_back(
            {QStringLiteral("node %1 (%2): every dropout marked, reconnected")
                 .arg(id)
                 .arg(QString::fromUtf8(
                     motion::segmentName(config.segments[droppingNodes[k]]).data())),
             longGaps == expected && status.reconnects >= expected &&
                 status.state == acquisition::NodeLinkState::Streaming,
             QStringLiteral("%1 dropouts, %2 long gaps stored, %3 seen lost, %4 reconnects, %5 at "
                            "the end")
                 .arg(expected)
                 .arg(longGaps)
                 .arg(lostEpisodes[droppingNodes[k]])
                 .arg(status.reconnects)
                 .arg(status.state == acquisition::NodeLinkState::Streaming
                          ? QStringLiteral("streaming")
                          : QStringLiteral("not streaming"))});
    }

    // Memory: after a warm-up (the first fifth of the session: SQLite's page cache, the buffers
    // sized by the first commits), the resident set must not grow by more than 16 MiB or 10 %.
    if (!rssMiB.empty()) {
        const std::size_t warm = rssMiB.size() / 5;
        const double baseline = rssMiB[warm];
        const double maxAfter =
            *std::max_element(rssMiB.begin() + static_cast<std::ptrdiff_t>(warm), rssMiB.end());
#if defined(__SANITIZE_ADDRESS__)
        // AddressSanitizer keeps freed memory in quarantine (256 MiB by default) to catch uses
        // after free, so the resident set grows by design; leaks are LeakSanitizer's check here
        // (scripts/sanitize), and the flat-memory check counts only in a normal build.
        const double allowed = std::max(16.0, 0.1 * baseline) + 300.0;
#else
        const double allowed = std::max(16.0, 0.1 * baseline);
#endif
        checks.push_back(
            {QStringLiteral("memory stayed flat"), maxAfter - baseline <= allowed,
             QStringLiteral("RSS first %1 MiB, after warm-up %2, last %3, max %4 MiB (%5 samples; "
                            "growth allowed %6 MiB)")
                 .arg(rssMiB.front(), 0, 'f', 1)
                 .arg(baseline, 0, 'f', 1)
                 .arg(rssMiB.back(), 0, 'f', 1)
                 .arg(*std::max_element(rssMiB.begin(), rssMiB.end()), 0, 'f', 1)
                 .arg(rssMiB.size())
                 .arg(allowed, 0, 'f', 0)});
    }

    // Ground truth: the stored angle series against the simulator's true angles at the same
    // instants. The session clock runs the radio's latency behind the sampling instant (the
    // timeline's clock fit keeps the least delayed arrivals). The first 10 s are left out: every
    // filter starts from one sample and converges.
    const double settleS = 10.0;
    const double lagS = config.radio.latencyS;
    const auto stored = database.sessions().get(*sessionId);
    std::vector<double> truthTimes;
    std::vector<motion::AngleValues> truthAngles;
    QString truthProblem;
    double worstHingeRmseDeg = 0.0;
    double worstUniversalRmseDeg = 0.0;
    double worstHingeExtremeDeg = 0.0;
    double worstUniversalExtremeDeg = 0.0;
    QString worstHinge;
    QString worstUniversal;
    QString worstHingeExtreme;
    QString worstUniversalExtreme;
    // The smallest share of frames in which an angle was measured (a node out leaves its joints
    // unmeasured), and which angle it was.
    double worstCoverage = 1.0;
    QString worstCoverageChannel;
    for (const auto& info : motion::angleChannelTable()) {
        if (!isScored(info.channel)) {
            continue;
        }
        const auto series =
            database.recordings().angleSeries(*sessionId, channelName(info.channel));
        if (!series) {
            truthProblem = QString::fromStdString(series.error().message);
            break;
        }
        if (truthTimes.empty()) {
            truthTimes = series->timeS;
            truthAngles.reserve(truthTimes.size());
            for (double t : truthTimes) {
                truthAngles.push_back(motion::hingeAngles(truth.poseAt(t - lagS)));
            }
        }
        if (series->timeS.size() != truthTimes.size()) {
            truthProblem = QStringLiteral("the angle series of %1 has %2 values, not %3")
                               .arg(channelName(info.channel))
                               .arg(series->timeS.size())
                               .arg(truthTimes.size());
            break;
        }
        const std::size_t c = motion::index(info.channel);
        double sumSq = 0.0;
        std::size_t n = 0;
        std::size_t notMeasured = 0;
        double trueMin = INFINITY;
        double trueMax = -INFINITY;
        for (std::size_t i = 0; i < truthTimes.size(); ++i) {
            const double trueRad = truthAngles[i][c];
            if (!std::isfinite(trueRad)) {
                continue;
            }
            trueMin = std::min(trueMin, trueRad);
            trueMax = std::max(trueMax, trueRad);
            if (truthTimes[i] < settleS) {
                continue;
            }
            if (!std::isfinite(series->valuesRad[i])) {
                // Not measured: a node of the joint was out (a dropout). The pipeline says so
                // instead of showing a stale value; the coverage check counts these frames.
                ++notMeasured;
                continue;
            }
            const double e = std::remainder(series->valuesRad[i] - trueRad, 2.0 * M_PI);
            sumSq += e * e;
            ++n;
        }
        const double rmseDeg =
            n > 0 ? motion::radToDeg(std::sqrt(sumSq / static_cast<double>(n))) : 0.0;
        const double coverage = n + notMeasured > 0
                                    ? static_cast<double>(n) / static_cast<double>(n + notMeasured)
                                    : 0.0;
        if (coverage < worstCoverage) {
            worstCoverage = coverage;
            worstCoverageChannel = channelName(info.channel);
        }
        if (verbose) {
            out << "  " << channelName(info.channel) << ": RMSE "
                << QString::number(rmseDeg, 'f', 2) << " deg over " << n << " frames, true range "
                << QString::number(motion::radToDeg(trueMin), 'f', 1) << " to "
                << QString::number(motion::radToDeg(trueMax), 'f', 1) << " deg\n";
        }
        (isHinge(info.channel) ? worstHingeRmseDeg : worstUniversalRmseDeg) =
            std::max(isHinge(info.channel) ? worstHingeRmseDeg : worstUniversalRmseDeg, rmseDeg);
        if (rmseDeg >= (isHinge(info.channel) ? worstHingeRmseDeg : worstUniversalRmseDeg)) {
            (isHinge(info.channel) ? worstHinge : worstUniversal) = channelName(info.channel);
        }
        // The stored summary's extremes against the true extremes (where the readout is defined
        // at all; one that is defined only in part of the movement has extremes at its borders).
        const bool alwaysDefined = std::all_of(truthAngles.begin(), truthAngles.end(),
                                               [c](const auto& a) { return std::isfinite(a[c]); });
        if (stored && alwaysDefined) {
            for (const auto& s : stored->summaries) {
                if (s.channel != channelName(info.channel) || !s.minDeg || !s.maxDeg) {
                    continue;
                }
                const double errorDeg = std::max(std::abs(*s.minDeg - motion::radToDeg(trueMin)),
                                                 std::abs(*s.maxDeg - motion::radToDeg(trueMax)));
                double& worst =
                    isHinge(info.channel) ? worstHingeExtremeDeg : worstUniversalExtremeDeg;
                if (errorDeg >= worst) {
                    worst = errorDeg;
                    (isHinge(info.channel) ? worstHingeExtreme : worstUniversalExtreme) =
                        channelName(info.channel);
                }
            }
        }
    }
    if (!stored) {
        truthProblem = QString::fromStdString(stored.error().message);
    }
    // Targets of the body-model issue (docs/validation.md, "Joint angles"): RMSE below 2 deg for
    // hinge joints and 3 deg for universal joints.
    checks.push_back({QStringLiteral("angles match the ground truth (RMSE)"),
                      truthProblem.isEmpty() && !truthTimes.empty() && worstHingeRmseDeg < 2.0 &&
                          worstUniversalRmseDeg < 3.0,
                      truthProblem.isEmpty()
                          ? QStringLiteral("worst hinge %1 deg (%2; target < 2), worst universal "
                                           "%3 deg (%4; target < 3), %5 frames")
                                .arg(worstHingeRmseDeg, 0, 'f', 2)
                                .arg(worstHinge)
                                .arg(worstUniversalRmseDeg, 0, 'f', 2)
                                .arg(worstUniversal)
                                .arg(truthTimes.size())
                          : truthProblem});
    // A node out for 5 s a minute leaves its joints unmeasured for about 9 % of the frames (plus
    // the 0.25 s before the pipeline gives up on it); more than 20 % means angles go missing
    // while every node streams.
    checks.push_back({QStringLiteral("angles measured whenever their nodes stream"),
                      truthProblem.isEmpty() && worstCoverage >= 0.8,
                      QStringLiteral("every angle measured in at least %1 % of the frames after "
                                     "settling (%2; dropouts leave the joints of a node that is "
                                     "out unmeasured; required 80 %)")
                          .arg(100.0 * worstCoverage, 0, 'f', 1)
                          .arg(worstCoverageChannel)});
    // The summary's minimum and maximum are single frames, so they carry the filter's
    // instantaneous error rather than its RMSE: allowed twice the RMSE targets.
    checks.push_back(
        {QStringLiteral("session summary matches the ground truth (min, max)"),
         truthProblem.isEmpty() && worstHingeExtremeDeg < 4.0 && worstUniversalExtremeDeg < 6.0,
         QStringLiteral("worst hinge extreme off by %1 deg (%2; allowed 4), worst "
                        "universal %3 deg (%4; allowed 6)")
             .arg(worstHingeExtremeDeg, 0, 'f', 2)
             .arg(worstHingeExtreme)
             .arg(worstUniversalExtremeDeg, 0, 'f', 2)
             .arg(worstUniversalExtreme)});
    if (strayNode) {
        // Nothing of the stray node may be stored, and every one of its samples is counted.
        const auto strays = database.recordings().rawSamples(*sessionId, *strayNode);
        const auto entries = unknownNodes.entries();
        const std::uint64_t counted = entries.size() == 1 && entries.front().nodeId == *strayNode
                                          ? entries.front().sampleCount
                                          : 0;
        checks.push_back(
            {QStringLiteral("samples of a node outside the setup are ignored"),
             strays && strays->empty() && counted == straysSent && counted > 0 &&
                 counted == unknownNodes.refusedSampleCount(),
             QStringLiteral("node %1: %2 samples ignored, %3 stored")
                 .arg(*strayNode)
                 .arg(counted)
                 .arg(strays ? QString::number(strays->size()) : QStringLiteral("?"))});
    }
    const auto integrity = database.integrityCheck();
    checks.push_back({QStringLiteral("database integrity"),
                      integrity && *integrity == QLatin1String("ok"),
                      integrity ? *integrity : QString::fromStdString(integrity.error().message)});

    out << "Ran " << minutes << " min of session time in " << QString::number(wallS, 'f', 1)
        << " s (" << QString::number(durationS / wallS, 'f', 1) << "x real time); "
        << "loss on node 1 " << QString::number(finalStatus[0].lossFraction * 100.0, 'f', 2)
        << " %, writer CPU " << QString::number(writerStats.writerCpuS, 'f', 1) << " s, database "
        << QString::number(static_cast<double>(QFileInfo(databasePath).size()) / 1048576.0, 'f', 1)
        << " MiB\n";
    for (const storage::UnknownNodeTally::Entry& entry : unknownNodes.entries())
        out << "unknown node " << entry.nodeId << " ignored (" << entry.sampleCount
            << " samples)\n";
    if (unknownNodes.untrackedSampleCount() > 0)
        out << "further unknown nodes ignored (" << unknownNodes.untrackedSampleCount()
            << " samples)\n";
    bool allPassed = true;
    for (const auto& check : checks) {
        out << (check.passed ? "PASS  " : "FAIL  ") << check.name << ": " << check.detail << "\n";
        allPassed = allPassed && check.passed;
    }
    out << (allPassed ? "Soak passed.\n" : "Soak FAILED.\n");
    return allPassed ? 0 : 1;
}

} // namespace rehab::cli
