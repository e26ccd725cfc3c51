// Benchmarks of the clinical data store (docs/performance.md, "Storage"): the storage thread's CPU
// while recording 15 nodes at 200 Hz in real time, the database's growth per hour of 15 nodes at
// 100 Hz, opening a patient with 100 sessions and reading a trend, and comparing two 30-minute
// sessions. The data are synthetic signals with sensor-like noise, so that compression is not
// flattered by perfectly smooth numbers.
#include "rehab/motion/units.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <benchmark/benchmark.h>
#include <chrono>
#include <cmath>
#include <random>
#include <thread>

using namespace Qt::StringLiterals;
using namespace rehab;

namespace {

constexpr int kNodes = 15;

/// Noise of a typical MEMS node (gyro ~0.3 deg/s, acc ~0.02 m/s^2, mag ~0.3 uT rms).
class SyntheticSuit {
public:
    explicit SyntheticSuit(double rateHz)
        : m_rateHz(rateHz) {}

    /// `ticks` sample times of every node, from tick `m_tick` on.
    std::vector<motion::NodeSample> next(int ticks) {
        std::vector<motion::NodeSample> batch;
        batch.reserve(static_cast<std::size_t>(ticks * kNodes));
        for (int k = 0; k < ticks; ++k, ++m_tick) {
            const double t = static_cast<double>(m_tick) / m_rateHz;
            for (int node = 0; node < kNodes; ++node) {
                motion::NodeSample s;
                s.nodeId = static_cast<motion::NodeId>(node);
                s.sample.timeS = t;
                const double phase = t * 1.5 + node;
                s.sample.gyrRadPerS = {std::sin(phase) + noise(0.005),
                                       0.3 * std::cos(phase) + noise(0.005), noise(0.005)};
                s.sample.accMPerS2 = {2.0 * std::sin(phase) + noise(0.02), 9.81 + noise(0.02),
                                      std::cos(phase) + noise(0.02)};
                s.sample.magMicroT = {20.0 * std::cos(phase) + noise(0.3), -5.0 + noise(0.3),
                                      42.0 + noise(0.3)};
                batch.push_back(s);
            }
        }
        return batch;
    }

    std::vector<storage::AngleFrame> angles(std::int64_t fromTick, int ticks) {
        std::vector<storage::AngleFrame> frames;
        for (int k = 0; k < ticks; ++k) {
            storage::AngleFrame frame;
            frame.timeS = static_cast<double>(fromTick + k) / m_rateHz;
            for (std::size_t c = 0; c < frame.anglesRad.size(); ++c)
                frame.anglesRad[c] =
                    0.8 + 0.7 * std::sin(frame.timeS + static_cast<double>(c)) + noise(0.002);
            frames.push_back(frame);
        }
        return frames;
    }

    std::int64_t tick() const { return m_tick; }

private:
    double noise(double sigma) { return sigma * m_normal(m_random); }

    double m_rateHz;
    std::int64_t m_tick = 0;
    std::mt19937 m_random{42};
    std::normal_distribution<double> m_normal{0.0, 1.0};
};

storage::SessionRecord header(std::int64_t patientId, double rateHz) {
    storage::SessionRecord session;
    session.patientId = patientId;
    session.startedAtUtc = QDateTime::currentDateTimeUtc().addDays(-1);
    session.exercise = u"Benchmark"_s;
    session.sourceDescription = u"Synthetic suit"_s;
    session.simulated = true;
    session.sampleRateHz = rateHz;
    for (int node = 0; node < kNodes; ++node) {
        storage::SessionNode n;
        n.nodeId = static_cast<motion::NodeId>(node);
        n.nodeKey = u"sim-%1"_s.arg(node);
        n.segment = u"segment_%1"_s.arg(node);
        session.nodes.push_back(n);
    }
    return session;
}

/// A fresh file database with one patient; the Database is closed again when `keepOpen` is false.
struct BenchDatabase {
    QTemporaryDir dir;
    QString file;
    std::int64_t patientId = 0;
    std::unique_ptr<storage::Database> db;

    explicit BenchDatabase(bool keepOpen) {
        file = dir.filePath(u"bench.sqlite"_s);
        auto opened = storage::Database::open(file);
        if (!opened)
            return;
        db = std::move(*opened);
        storage::PatientRecord patient;
        patient.clinicId = u"P-BENCH"_s;
        patient.displayName = u"Bench Patient"_s;
        patient.heightM = 1.75;
        patientId = db->patients().add(patient).value_or(0);
        if (!keepOpen)
            db.reset();
    }
};

void SustainedRecording15Nodes200Hz(benchmark::State& state) {
    const double recordS = static_cast<double>(state.range(0));
    constexpr double kRateHz = 200.0;
    constexpr int kTicksPerBatch = 4; // 20 ms batches, as a BLE source delivers them
    for (auto _ : state) {
        BenchDatabase bench(false);
        SyntheticSuit suit(kRateHz);
        storage::RecordingWriter writer(storage::ConnectionSettings::sqlite(bench.file));
        if (!writer.start(header(bench.patientId, kRateHz))) {
            state.SkipWithError("the writer did not start");
            return;
        }
        const auto begin = std::chrono::steady_clock::now();
        const auto batches = static_cast<int>(recordS * kRateHz / kTicksPerBatch);
        for (int b = 0; b < batches; ++b) {
            const std::int64_t fromTick = suit.tick();
            writer.addSamples(suit.next(kTicksPerBatch));
            writer.addAngleFrames(suit.angles(fromTick, kTicksPerBatch));
            // Real time: the writer must keep up with a live source, not with a burst.
            std::this_thread::sleep_until(begin + std::chrono::microseconds(static_cast<long>(
                                                      (b + 1) * kTicksPerBatch * 1e6 / kRateHz)));
        }
        const double wallS =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        if (!writer.finish(recordS, {})) {
            state.SkipWithError("the writer failed");
            return;
        }
        const storage::RecordingWriterStats stats = writer.stats();
        state.counters["writer_cpu_percent"] = 100.0 * stats.writerCpuS / wallS;
        state.counters["commits"] = static_cast<double>(stats.committedBatches);
        state.counters["samples"] = static_cast<double>(stats.committedSamples);
    }
}
BENCHMARK(SustainedRecording15Nodes200Hz)
    ->Arg(10)
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

void DatabaseGrowth15Nodes100Hz(benchmark::State& state) {
    const auto recordS = static_cast<int>(state.range(0));
    constexpr double kRateHz = 100.0;
    constexpr int kTicksPerCommit = 50; // what 500 ms of real time brings per commit
    for (auto _ : state) {
        BenchDatabase bench(false);
        const qint64 emptyBytes = QFileInfo(bench.file).size();
        SyntheticSuit suit(kRateHz);
        {
            storage::RecordingWriter writer(storage::ConnectionSettings::sqlite(bench.file));
            if (!writer.start(header(bench.patientId, kRateHz))) {
                state.SkipWithError("the writer did not start");
                return;
            }
            for (int c = 0; c < static_cast<int>(recordS * kRateHz) / kTicksPerCommit; ++c) {
                const std::int64_t fromTick = suit.tick();
                writer.addSamples(suit.next(kTicksPerCommit));
                writer.addAngleFrames(suit.angles(fromTick, kTicksPerCommit));
                (void)writer.flush();
            }
            (void)writer.finish(recordS, {});
        } // the last connection closes: SQLite checkpoints the WAL into the file
        const qint64 grownBytes = QFileInfo(bench.file).size() - emptyBytes;
        state.counters["MB_per_hour"] =
            static_cast<double>(grownBytes) / 1e6 * 3600.0 / static_cast<double>(recordS);
        state.counters["bytes_per_sample"] =
            static_cast<double>(grownBytes) / (recordS * kRateHz * kNodes);
    }
}
BENCHMARK(DatabaseGrowth15Nodes100Hz)->Arg(120)->Iterations(1)->Unit(benchmark::kSecond);

std::vector<motion::AngleSummary> rangesOf(int session) {
    std::vector<motion::AngleSummary> ranges;
    for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
        motion::AngleSummary r;
        r.channel = info.channel;
        r.sampleCount = 6000;
        r.minRad = motion::degToRad(2.0 + 0.01 * session);
        r.maxRad = motion::degToRad(90.0 + 0.3 * session);
        r.outOfRangeCount = session;
        ranges.push_back(r);
    }
    return ranges;
}

void OpenPatientWith100SessionsAndTrend(benchmark::State& state) {
    BenchDatabase bench(true);
    for (int s = 0; s < 100; ++s) {
        storage::SessionRecord session = header(bench.patientId, 100.0);
        session.startedAtUtc = QDateTime::currentDateTimeUtc().addDays(-200 + s);
        session.durationS = 600.0;
        session.ranges = rangesOf(s);
        if (!bench.db->sessions().add(session)) {
            state.SkipWithError("could not store the sessions");
            return;
        }
    }
    for (auto _ : state) {
        auto sessions = bench.db->sessions().ofPatient(bench.patientId);
        auto trend = bench.db->queries().trend(bench.patientId, u"elbow_r_flexion"_s);
        if (!sessions || !trend || sessions->size() != 100 || trend->size() != 100) {
            state.SkipWithError("wrong result");
            return;
        }
        benchmark::DoNotOptimize(trend->back().summary.maxRad);
    }
}
BENCHMARK(OpenPatientWith100SessionsAndTrend)->Unit(benchmark::kMillisecond);

/// Two recorded sessions of 30 minutes of every angle channel with the summaries the pipeline would
/// produce, made once and shared by the benchmarks that read them (making them takes most of the
/// run time).
struct LongSessions {
    BenchDatabase bench{true};
    std::int64_t ids[2] = {0, 0};
    bool ok = false;

    LongSessions() {
        constexpr double kRateHz = 100.0;
        constexpr int kTicksPerCommit = 50;
        for (int s = 0; s < 2; ++s) {
            SyntheticSuit suit(kRateHz);
            storage::RecordingWriter writer(bench.db->settings());
            auto id = writer.start(header(bench.patientId, kRateHz));
            if (!id)
                return;
            ids[s] = *id;
            for (int c = 0; c < static_cast<int>(1800 * kRateHz) / kTicksPerCommit; ++c)
                writer.addAngleFrames(
                    suit.angles(static_cast<std::int64_t>(c) * kTicksPerCommit, kTicksPerCommit));
            if (!writer.finish(1800.0, rangesOf(s * 50)))
                return;
        }
        ok = true;
    }

    static LongSessions& get() {
        static LongSessions sessions;
        return sessions;
    }
};

void CompareTwo30MinuteSessions(benchmark::State& state) {
    LongSessions& sessions = LongSessions::get();
    if (!sessions.ok) {
        state.SkipWithError("could not record the sessions");
        return;
    }
    for (auto _ : state) {
        auto comparison = sessions.bench.db->queries().compare(sessions.ids[0], sessions.ids[1]);
        if (!comparison || comparison->angles.empty()) {
            state.SkipWithError("wrong result");
            return;
        }
        benchmark::DoNotOptimize(comparison->angles.front().rangeChangeDeg);
    }
}
BENCHMARK(CompareTwo30MinuteSessions)->Unit(benchmark::kMillisecond);

/// Drawing one angle of a 30-minute session (180,000 values) for the comparison chart.
void ReadOneAngleOf30MinuteSession(benchmark::State& state) {
    LongSessions& sessions = LongSessions::get();
    if (!sessions.ok) {
        state.SkipWithError("could not record the sessions");
        return;
    }
    for (auto _ : state) {
        auto series =
            sessions.bench.db->recordings().angleSeries(sessions.ids[1], u"elbow_r_flexion"_s);
        if (!series || series->valuesRad.size() != 180000) {
            state.SkipWithError("wrong result");
            return;
        }
        benchmark::DoNotOptimize(series->valuesRad.back());
    }
}
BENCHMARK(ReadOneAngleOf30MinuteSession)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
