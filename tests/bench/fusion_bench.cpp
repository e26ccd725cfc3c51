// Speed of one orientation-filter update (docs/performance.md, "Orientation fusion"). The input is
// a real BROAD trial when the shared data are present (its disturbances and rests exercise every
// branch), otherwise a generated wobbling recording at the same rate. One core, double precision.
#include "rehab/motion/broad_trial.h"
#include "rehab/motion/default_orientation_filter.h"
#include "rehab/motion/legacy_orientation_filter.h"
#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/vqf_orientation_filter.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <filesystem>
#include <vector>

namespace {

using namespace rehab::motion;

constexpr double kDtS = 0.0035; // BROAD's 285.7 Hz

std::vector<ImuSample> generated() {
    std::vector<ImuSample> samples;
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    for (int k = 0; k < 60000; ++k) {
        const double t = k * kDtS;
        const Eigen::Vector3d w(std::sin(0.9 * t), 0.7 * std::cos(1.3 * t),
                                0.5 * std::sin(0.4 * t));
        q = integrateGyro(q, w, kDtS);
        ImuSample s;
        s.timeS = t;
        s.gyrRadPerS = w + Eigen::Vector3d(0.003, -0.002, 0.001);
        s.accMPerS2 = q.conjugate() * Eigen::Vector3d(0.0, 0.0, 9.81);
        s.magMicroT = q.conjugate() * Eigen::Vector3d(0.0, 21.0, -42.0);
        samples.push_back(s);
    }
    return samples;
}

const std::vector<ImuSample>& input() {
    static const std::vector<ImuSample> samples = [] {
        const std::filesystem::path trial = std::filesystem::path(REHAB_SHARED_DATA_DIR) / "broad" /
                                            "21_undisturbed_fast_combined.csv.gz";
        if (auto t = readBroadTrial(trial)) {
            return std::move(t->samples);
        }
        return generated();
    }();
    return samples;
}

void runFilter(benchmark::State& state, FilterKind kind, bool useMagnetometer) {
    const std::vector<ImuSample>& samples = input();
    const auto filter = makeOrientationFilter(kind, useMagnetometer);
    std::size_t i = 0;
    for (auto _ : state) {
        filter->update(samples[i], kDtS);
        benchmark::DoNotOptimize(filter->qWorldFromSensor());
        if (++i == samples.size()) {
            i = 0;
        }
    }
    state.SetItemsProcessed(state.iterations());
}

/// A filter called directly (no virtual call), as a pipeline holding it by value would.
template <typename Filter, typename... Args>
void runDirect(benchmark::State& state, Args... args) {
    const std::vector<ImuSample>& samples = input();
    Filter filter(args...);
    std::size_t i = 0;
    for (auto _ : state) {
        filter.update(samples[i], kDtS);
        benchmark::DoNotOptimize(filter.state().qGyro);
        if (++i == samples.size()) {
            i = 0;
        }
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_DefaultFilter9AxisDirect(benchmark::State& s) {
    runDirect<VqfOrientationFilter>(s, defaultFilterParams(true));
}
/// VQF called the same way: the reference the default's speed is compared with.
void BM_VqfFilter9AxisDirect(benchmark::State& s) {
    runDirect<VqfOrientationFilter>(s);
}
/// The default of estimator versions 1-3.
void BM_LegacyFilter9AxisDirect(benchmark::State& s) {
    runDirect<LegacyOrientationFilter>(s);
}

void BM_DefaultFilter9Axis(benchmark::State& s) {
    runFilter(s, FilterKind::Default, true);
}
void BM_DefaultFilter6Axis(benchmark::State& s) {
    runFilter(s, FilterKind::Default, false);
}
void BM_VqfFilter9Axis(benchmark::State& s) {
    runFilter(s, FilterKind::Vqf, true);
}
void BM_VqfFilter6Axis(benchmark::State& s) {
    runFilter(s, FilterKind::Vqf, false);
}
void BM_PaperFilter9Axis(benchmark::State& s) {
    runFilter(s, FilterKind::Paper, true);
}
void BM_ComplementaryFilter9Axis(benchmark::State& s) {
    runFilter(s, FilterKind::Complementary, true);
}
void BM_GyroIntegration(benchmark::State& s) {
    runFilter(s, FilterKind::Gyro, true);
}

BENCHMARK(BM_DefaultFilter9AxisDirect);
BENCHMARK(BM_DefaultFilter9Axis);
BENCHMARK(BM_DefaultFilter6Axis);
BENCHMARK(BM_VqfFilter9AxisDirect);
BENCHMARK(BM_LegacyFilter9AxisDirect);
BENCHMARK(BM_VqfFilter9Axis);
BENCHMARK(BM_VqfFilter6Axis);
BENCHMARK(BM_PaperFilter9Axis);
BENCHMARK(BM_ComplementaryFilter9Axis);
BENCHMARK(BM_GyroIntegration);

} // namespace

BENCHMARK_MAIN();
