// rehab-soak's checks of what the live path stored: the recording itself, the raw samples and
// their gaps, the dropouts, the memory, the stray node and the database file.
#include "soak.h"

#include <QLatin1String>
#include <algorithm>

namespace rehab::soak {
namespace {

using GapsByNode = std::map<motion::NodeId, std::vector<storage::RecordingGap>>;

/// What the scan of the stored samples found.
struct StoredSampleScan {
    std::int64_t stored = 0;
    std::int64_t outOfOrder = 0;
    std::int64_t holes = 0;
    std::int64_t unmarkedHoles = 0;
    std::int64_t interpolated = 0;
    QString problem; ///< a read that failed
};

/// One node's stored samples: in time order, every hole longer than `holeS` inside a stored gap.
void scanNodeSamples(const std::vector<motion::NodeSample>& samples,
                     const std::vector<storage::RecordingGap>& nodeGaps, double holeS,
                     StoredSampleScan& scan) {
    scan.stored += static_cast<std::int64_t>(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        scan.interpolated += samples[i].interpolated ? 1 : 0;
        if (i == 0) {
            continue;
        }
        const double t0 = samples[i - 1].sample.timeS;
        const double t1 = samples[i].sample.timeS;
        scan.outOfOrder += t1 > t0 ? 0 : 1;
        if (t1 - t0 > holeS) {
            ++scan.holes;
            // Stored times are rounded to the microsecond.
            const bool marked = std::any_of(nodeGaps.begin(), nodeGaps.end(), [&](const auto& g) {
                return g.fromS <= t0 + 2e-6 && g.toS >= t1 - 2e-6;
            });
            scan.unmarkedHoles += marked ? 0 : 1;
        }
    }
}

/// Every dropout of a dropping node is a stored gap of about its length, and the node came back.
void checkDropouts(const SoakSuit& suit, const SoakRun& run, GapsByNode& gapsOf,
                   SoakChecks& checks) {
    for (std::size_t k = 0; k < suit.droppingNodes.size(); ++k) {
        const auto& d = suit.config.radio.dropouts[k];
        int expected = 0;
        for (double t = d.firstAtS; t + d.durationS < suit.durationS - 1.0; t += d.everyS) {
            ++expected;
        }
        const std::size_t node = suit.droppingNodes[k];
        const auto id = static_cast<motion::NodeId>(node + 1);
        const auto& nodeGaps = gapsOf[id];
        const auto longGaps = std::count_if(nodeGaps.begin(), nodeGaps.end(), [&](const auto& g) {
            return g.toS - g.fromS > d.durationS - 1.0;
        });
        const auto& status = run.finalStatus[node];
        const bool streaming = status.state == acquisition::NodeLinkState::Streaming;
        checks.push_back(
            {QStringLiteral("node %1 (%2): every dropout marked, reconnected")
                 .arg(id)
                 .arg(QString::fromUtf8(motion::segmentName(suit.config.segments[node]).data())),
             longGaps == expected && status.reconnects >= expected && streaming,
             QStringLiteral("%1 dropouts, %2 long gaps stored, %3 seen lost, %4 reconnects, %5 at "
                            "the end")
                 .arg(expected)
                 .arg(longGaps)
                 .arg(run.lostEpisodes[node])
                 .arg(status.reconnects)
                 .arg(streaming ? QStringLiteral("streaming") : QStringLiteral("not streaming"))});
    }
}

} // namespace

void checkRecording(const SoakRun& run, SoakChecks& checks) {
    const storage::RecordingWriterStats& stats = run.writerStats;
    checks.push_back({QStringLiteral("recording stored"),
                      run.finished.has_value() && !run.writerFailed,
                      run.finished ? QStringLiteral("%1 samples, %2 angle frames in %3 commits")
                                         .arg(stats.committedSamples)
                                         .arg(stats.committedAngleFrames)
                                         .arg(stats.committedBatches)
                                   : QString::fromStdString(run.finished.error().message)});
    checks.push_back({QStringLiteral("no sample out of time order in the live path"),
                      run.pipelineDropped == run.straysSent && stats.droppedSamples == 0,
                      QStringLiteral("pipeline dropped %1, writer dropped %2")
                          .arg(run.pipelineDropped - run.straysSent)
                          .arg(stats.droppedSamples)});
}

void checkStoredSamples(const SoakSuit& suit, const SoakDatabase& db, const SoakRun& run,
                        SoakChecks& checks) {
    const double periodS = 1.0 / suit.config.sampleRateHz;
    const double holeS = run.writerOptions.gapFactor * periodS;
    const auto gaps = db.database->recordings().gaps(run.sessionId);
    GapsByNode gapsOf;
    if (gaps) {
        for (const auto& g : *gaps) {
            gapsOf[g.nodeId].push_back(g);
        }
    }
    StoredSampleScan scan;
    scan.problem = gaps ? QString() : QString::fromStdString(gaps.error().message);
    for (const auto& node : db.nodes) {
        const auto samples = db.database->recordings().rawSamples(run.sessionId, node.nodeId);
        if (!samples) {
            scan.problem = QString::fromStdString(samples.error().message);
            continue;
        }
        scanNodeSamples(*samples, gapsOf[node.nodeId], holeS, scan);
    }
    checks.push_back({QStringLiteral("stored samples in time order per node"),
                      scan.problem.isEmpty() && scan.outOfOrder == 0 && scan.stored > 0,
                      scan.problem.isEmpty()
                          ? QStringLiteral("%1 samples stored (%2 delivered, %3 interpolated), %4 "
                                           "out of order")
                                .arg(scan.stored)
                                .arg(run.delivered)
                                .arg(scan.interpolated)
                                .arg(scan.outOfOrder)
                          : scan.problem});
    checks.push_back({QStringLiteral("every hole in the stored samples is marked as a gap"),
                      scan.problem.isEmpty() && scan.unmarkedHoles == 0,
                      QStringLiteral("%1 holes longer than %2 ms, %3 unmarked; %4 gaps stored")
                          .arg(scan.holes)
                          .arg(holeS * 1000.0, 0, 'f', 0)
                          .arg(scan.unmarkedHoles)
                          .arg(gaps ? static_cast<qsizetype>(gaps->size()) : 0)});
    checkDropouts(suit, run, gapsOf, checks);
}

void checkMemory(const SoakRun& run, SoakChecks& checks) {
    // After a warm-up (the first fifth of the session: SQLite's page cache, the buffers sized by
    // the first commits), the resident set must not grow by more than 16 MiB or 10 %.
    const std::vector<double>& rssMiB = run.rssMiB;
    if (rssMiB.empty())
        return;
    const std::size_t warm = rssMiB.size() / 5;
    const double baseline = rssMiB[warm];
    const double maxAfter =
        *std::max_element(rssMiB.begin() + static_cast<std::ptrdiff_t>(warm), rssMiB.end());
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer keeps freed memory in quarantine (256 MiB by default) to catch uses
    // after free, so the resident set grows by design; leaks are LeakSanitizer's check there,
    // and the flat-memory check counts only in a normal build.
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

void checkStrayNode(motion::NodeId strayNode, const SoakDatabase& db, const SoakRun& run,
                    SoakChecks& checks) {
    const auto strays = db.database->recordings().rawSamples(run.sessionId, strayNode);
    const auto entries = run.unknownNodes.entries();
    const std::uint64_t counted = entries.size() == 1 && entries.front().nodeId == strayNode
                                      ? entries.front().sampleCount
                                      : 0;
    checks.push_back({QStringLiteral("samples of a node outside the setup are ignored"),
                      strays && strays->empty() && counted == run.straysSent && counted > 0 &&
                          counted == run.unknownNodes.refusedSampleCount(),
                      QStringLiteral("node %1: %2 samples ignored, %3 stored")
                          .arg(strayNode)
                          .arg(counted)
                          .arg(strays ? QString::number(strays->size()) : QStringLiteral("?"))});
}

void checkIntegrity(const SoakDatabase& db, SoakChecks& checks) {
    const auto integrity = db.database->integrityCheck();
    checks.push_back({QStringLiteral("database integrity"),
                      integrity && *integrity == QLatin1String("ok"),
                      integrity ? *integrity : QString::fromStdString(integrity.error().message)});
}

} // namespace rehab::soak
