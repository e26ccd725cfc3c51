// Reprocessing a finished recording (docs/performance.md, "Reprocessing"; target: a 10-minute,
// 15-node, 100 Hz recording in under 10 s on the 2-core reference machine). Two figures: the
// estimator's offline mode alone (motion::estimateRecording, in memory), and what Stop and import
// run, reprocessStoredSession(): the raw samples read back from an SQLite file, processed, and the
// angle series and summaries stored in place of the live ones. The recording comes from the
// motion simulator (its circuit of exercises, the full suit, the paper's sensor noise).
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/pose_estimator.h"
#include "rehab/session/stored_result.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"

#include <QCoreApplication>
#include <QTemporaryDir>
#include <benchmark/benchmark.h>
#include <memory>

namespace {

using namespace rehab;

motion::SimulatedRecording simulated(double minutes) {
    motion::SimulatedRecordingParams params;
    params.simulator.exercise = motion::Exercise::Circuit;
    params.simulator.seed = 5;
    params.exerciseDurationS = minutes * 60.0;
    return motion::simulateRecording(params);
}

const motion::SimulatedRecording& tenMinutes() {
    static const motion::SimulatedRecording recording = simulated(10.0);
    return recording;
}

void EstimateRecordingOffline(benchmark::State& state) {
    // The simulator's nodes sit as declared on their segments (identity mounting), so the input is
    // the recording's nodes and samples as they are.
    const motion::RawRecording& raw = tenMinutes().raw;
    motion::EstimatorInput input;
    input.sampleRateHz = raw.sampleRateHz;
    for (const motion::RawNode& node : raw.nodes) {
        motion::EstimatorNode entry;
        entry.nodeId = node.id;
        entry.segment = node.segment;
        input.nodes.push_back(entry);
    }
    input.samples = raw.samples;
    for (auto _ : state) {
        auto estimate = motion::estimateRecording(input);
        if (!estimate) {
            state.SkipWithError(estimate.error().message.c_str());
            return;
        }
        benchmark::DoNotOptimize(estimate->frames.back().anglesRad);
    }
    state.counters["samples"] = static_cast<double>(input.samples.size());
    state.counters["nodes"] = static_cast<double>(input.nodes.size());
    state.counters["recording_s"] = raw.endTimeS() - raw.startTimeS();
}
BENCHMARK(EstimateRecordingOffline)->Iterations(1)->Unit(benchmark::kSecond);

/// A database holding the ten-minute recording as one stored session.
struct StoredSession {
    QTemporaryDir dir;
    QString file;
    std::unique_ptr<storage::Database> db;
    std::int64_t sessionId = 0;
};

StoredSession* storedSession() {
    static std::unique_ptr<StoredSession> stored = [] {
        auto s = std::make_unique<StoredSession>();
        s->file = s->dir.filePath(QStringLiteral("bench.sqlite"));
        auto db = storage::Database::open(s->file);
        if (!db) {
            return std::unique_ptr<StoredSession>();
        }
        s->db = std::move(*db);
        storage::PatientRecord patient;
        patient.clinicId = QStringLiteral("BENCH-1");
        patient.displayName = QStringLiteral("Benchmark Patient");
        patient.heightM = 1.75;
        auto patientId = s->db->patients().add(patient);
        if (!patientId) {
            return std::unique_ptr<StoredSession>();
        }
        const motion::RawRecording& raw = tenMinutes().raw;
        storage::SessionRecord header;
        header.patientId = *patientId;
        header.startedAtUtc = QDateTime::currentDateTimeUtc();
        header.exercise = QStringLiteral("Circuit");
        header.sourceDescription = QStringLiteral("Simulated sensor suit (15 nodes)");
        header.simulated = true;
        header.sampleRateHz = raw.sampleRateHz;
        for (const motion::RawNode& node : raw.nodes) {
            const auto name = motion::segmentName(node.segment);
            header.nodes.push_back({node.id,
                                    QStringLiteral("sim-%1").arg(node.id),
                                    QString::fromLatin1(name.data(), qsizetype(name.size())),
                                    {},
                                    {}});
        }
        storage::RecordingWriter writer(storage::ConnectionSettings::sqlite(s->file));
        auto id = writer.start(header);
        if (!id) {
            return std::unique_ptr<StoredSession>();
        }
        writer.addSamples(raw.samples);
        if (!writer.finish(raw.endTimeS() - raw.startTimeS(), {})) {
            return std::unique_ptr<StoredSession>();
        }
        s->sessionId = *id;
        return s;
    }();
    return stored.get();
}

void ReprocessStoredSession(benchmark::State& state) {
    StoredSession* stored = storedSession();
    if (stored == nullptr) {
        state.SkipWithError("the benchmark session could not be stored");
        return;
    }
    for (auto _ : state) {
        auto result = session::reprocessStoredSession(*stored->db, stored->sessionId);
        if (!result) {
            state.SkipWithError(result.error().message.c_str());
            return;
        }
        benchmark::DoNotOptimize(result->timesS.back());
    }
    state.counters["recording_s"] = tenMinutes().raw.endTimeS() - tenMinutes().raw.startTimeS();
}
BENCHMARK(ReprocessStoredSession)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv); // QtSql's drivers
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
