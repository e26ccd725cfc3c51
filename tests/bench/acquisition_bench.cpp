// Acquisition benchmarks (figures in docs/performance.md, "Acquisition"):
//  - NotificationToPose: the latency from a notification's bytes to the fused pose of that
//    instant being available to the UI (reassembly, decoding, the timeline, Pipeline::
//    processBatch, PipelineOutput::latestFrame), 15 nodes at 100 Hz; p50 and p99 as counters.
//  - SimulatedSuitSoak: the simulated suit with 10 % loss, 20 ms jitter and one node dropping
//    5 s every minute, run as fast as it goes for REHAB_SOAK_MINUTES simulated minutes (default
//    2; 30 for the documented figures) into the pipeline: speed against real time, whether the node
//    came back, peak RSS.
#include "rehab/acquisition/node_protocol.h"
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/acquisition/timeline.h"
#include "rehab/session/pipeline.h"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>

using namespace rehab;
using namespace rehab::acquisition;

namespace {

/// VmHWM (peak resident set) and VmRSS of this process, in MiB, from /proc/self/status.
double procStatusMiB(const std::string& key) {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind(key + ":", 0) == 0) {
            return std::stod(line.substr(key.size() + 1)) / 1024.0; // kB
        }
    }
    return 0.0;
}

std::vector<NodeDescriptor> descriptorsOf(const SimulatedSuitConfig& config) {
    std::vector<NodeDescriptor> nodes;
    for (std::size_t i = 0; i < config.segments.size(); ++i) {
        nodes.push_back({static_cast<motion::NodeId>(i + 1), config.segments[i], QString()});
    }
    return nodes;
}

void NotificationToPose(benchmark::State& state) {
    const SimulatedSuitConfig config = SimulatedSuitConfig::fullBody();
    const std::size_t nodeCount = config.segments.size();
    motion::MotionSimulator simulator(config.simulator);
    const motion::SensorNoise noise = motion::SensorNoise::mpu9150(100.0);

    // 60 s of notifications of every node, encoded before timing starts.
    const int instants = 6000;
    std::vector<std::vector<std::uint8_t>> notes;
    notes.reserve(static_cast<std::size_t>(instants) * nodeCount);
    std::vector<std::uint8_t> counters(nodeCount, 0);
    for (int k = 0; k < instants; ++k) {
        for (std::size_t n = 0; n < nodeCount; ++n) {
            const auto info = protocol::DeviceInfo::mpu9150(static_cast<std::uint16_t>(n + 1), 100);
            protocol::RawSample raw = protocol::fromImuSample(
                simulator.noisyReading(config.segments[n], k * 0.01, noise), info);
            raw.sequence = static_cast<std::uint16_t>(k);
            raw.timestampUs = static_cast<std::uint32_t>(k) * 10000U;
            const auto frame = protocol::encodeFrame(protocol::FrameType::Sensor, {&raw, 1});
            notes.push_back(protocol::fragmentFrame(frame, 247, counters[n]).front());
        }
    }
    const auto info = protocol::DeviceInfo::mpu9150(1, 100);

    auto output = std::make_shared<session::PipelineOutput>();
    session::Pipeline pipeline(output);
    pipeline.configure(descriptorsOf(config), 100.0, 1.75);
    Timeline timeline(TimelineConfig{});
    std::vector<protocol::FrameAssembler> assemblers(nodeCount);
    SampleBatch batch;
    batch.reserve(64);

    std::vector<double> latenciesUs;
    latenciesUs.reserve(notes.size());
    std::size_t i = 0;
    std::uint64_t lastSequence = 0;
    for (auto _ : state) {
        const std::size_t n = i % nodeCount;
        const auto& note = notes[i % notes.size()];
        const auto t0 = std::chrono::steady_clock::now();
        batch.clear();
        const auto assembled = assemblers[n].push(note);
        const auto frame = protocol::decodeFrame(assembled.frame);
        if (frame) {
            for (const auto& raw : frame->view()) {
                // The encoded minute is replayed over and over; its counters keep counting so
                // that the timeline sees time go forward.
                const auto k = static_cast<std::int64_t>(i / nodeCount);
                timeline.push(raw.nodeId, static_cast<std::uint16_t>(k),
                              static_cast<std::uint32_t>(k * 10000),
                              protocol::toImuSample(raw, info), k * 10000 + 3000, batch);
            }
        }
        pipeline.processBatch(batch);
        const auto pose = output->latestFrame();
        const auto t1 = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(pose);
        if (pose && pose->sequence != lastSequence) {
            lastSequence = pose->sequence;
        }
        latenciesUs.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
        ++i;
    }
    std::sort(latenciesUs.begin(), latenciesUs.end());
    const auto pct = [&](double p) {
        return latenciesUs.empty()
                   ? 0.0
                   : latenciesUs[std::min(
                         latenciesUs.size() - 1,
                         static_cast<std::size_t>(p * static_cast<double>(latenciesUs.size())))];
    };
    state.counters["p50_us"] = pct(0.50);
    state.counters["p99_us"] = pct(0.99);
    state.counters["max_us"] = latenciesUs.empty() ? 0.0 : latenciesUs.back();
    state.counters["frames"] = static_cast<double>(lastSequence);
    state.counters["dropped"] = static_cast<double>(pipeline.droppedSampleCount());
}
BENCHMARK(NotificationToPose);

void SimulatedSuitSoak(benchmark::State& state) {
    const char* minutesEnv = std::getenv("REHAB_SOAK_MINUTES");
    // A short soak by default (ctest runs every benchmark once as a smoke test); the figures in
    // docs/performance.md come from REHAB_SOAK_MINUTES=30.
    const double minutes = minutesEnv != nullptr ? std::atof(minutesEnv) : 2.0;
    for (auto _ : state) {
        SimulatedSuitConfig config = SimulatedSuitConfig::fullBody();
        config.radio.latencyS = 0.004;
        config.radio.jitterS = 0.020;
        config.radio.lossFraction = 0.10;
        config.radio.clockOffsetMaxS = 10.0;
        config.radio.clockDriftMaxPpm = 50.0;
        const std::size_t dropping = 4; // the fifth node
        config.radio.dropouts = {{dropping, 30.0, 60.0, 5.0}};
        SimulatedSuitEngine engine(config);
        auto output = std::make_shared<session::PipelineOutput>();
        session::Pipeline pipeline(output);
        pipeline.configure(descriptorsOf(config), 100.0, 1.75);

        const double startPeakMiB = procStatusMiB("VmHWM");
        double peakAfterFirstMinuteMiB = 0.0;
        int lostSeen = 0;
        bool wasLost = false;
        SampleBatch batch;
        batch.reserve(4096);
        const auto wall0 = std::chrono::steady_clock::now();
        const int ticks = static_cast<int>(minutes * 60.0 * 100.0); // 10 ms ticks
        std::uint64_t samples = 0;
        for (int tick = 1; tick <= ticks; ++tick) {
            batch.clear();
            engine.advanceTo(tick * 0.01, batch);
            samples += batch.size();
            pipeline.processBatch(batch);
            if (tick % 50 == 0) { // twice a simulated second, as the UI would poll
                const auto status = engine.status();
                const bool lost = status[dropping].state == NodeLinkState::Lost;
                lostSeen += (lost && !wasLost) ? 1 : 0;
                wasLost = lost;
            }
            if (tick == 6000) {
                peakAfterFirstMinuteMiB = procStatusMiB("VmHWM");
            }
        }
        const double wallS =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        const auto status = engine.status();
        state.counters["simulated_min"] = minutes;
        state.counters["wall_s"] = wallS;
        state.counters["x_realtime"] = minutes * 60.0 / wallS;
        state.counters["samples"] = static_cast<double>(samples);
        state.counters["pipeline_dropped"] = static_cast<double>(pipeline.droppedSampleCount());
        state.counters["dropouts_seen"] = lostSeen;
        state.counters["node_reconnects"] = status[dropping].reconnects;
        state.counters["node_streaming_at_end"] =
            status[dropping].state == NodeLinkState::Streaming ? 1 : 0;
        state.counters["loss_fraction_node1"] = status[0].lossFraction;
        state.counters["interpolated_node1"] = static_cast<double>(status[0].interpolated);
        state.counters["peak_rss_start_MiB"] = startPeakMiB;
        state.counters["peak_rss_1min_MiB"] = peakAfterFirstMinuteMiB;
        state.counters["peak_rss_end_MiB"] = procStatusMiB("VmHWM");
    }
}
BENCHMARK(SimulatedSuitSoak)->Iterations(1)->Unit(benchmark::kSecond);

} // namespace

BENCHMARK_MAIN();
