// Notification-to-pose latency through the real D-Bus path: rehab-fake-bluez (15 nodes x 100 Hz,
// timestamps = the CLOCK_MONOTONIC instant each sample is sent) on a private bus, BleSource with
// Qt Bluetooth's BlueZ backend, the live Pipeline on its own thread behind a queued connection, as
// in the workstation. For every sample: the instant the pipeline has published the pose that
// includes it, minus the instant the look-alike sent it (both CLOCK_MONOTONIC; the send instant is
// taken from the frame by a second bus connection, NotificationTap). Runs the source on the GUI
// (main) thread and on an acquisition thread of its own, each with the main thread idle and with
// it busy for 200 ms every second, and through the workstation's own path (session::
// AcquisitionThread, the SampleQueue and Pipeline::drainQueue, as SessionController wires them).
// Figures: docs/performance.md. Not a test: it asserts nothing.
//   build/ci/tests/bluez/rehab_bluez_latency_bench [seconds per case, default 20] [soak|session]
//   (soak: the workstation's path alone, GUI idle, e.g. 600 s)
#include "notification_tap.h"
#include "private_bus.h"
#include "rehab/acquisition/ble_source.h"
#include "rehab/session/acquisition_thread.h"
#include "rehab/session/pipeline.h"
#include "rehab/session/sample_queue.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QThread>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <mutex>
#include <sys/resource.h>

using namespace rehab;
using rehab::bluez_test::FakeBluez;
using rehab::bluez_test::NotificationTap;
using rehab::bluez_test::PrivateBus;

namespace {

std::uint32_t monotonicUs32() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    const auto us = static_cast<std::uint64_t>(ts.tv_sec) * 1000000ULL +
                    static_cast<std::uint64_t>(ts.tv_nsec / 1000);
    return static_cast<std::uint32_t>(us & 0xFFFFFFFFULL);
}

double cpuSeconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

/// The pipeline on its thread: records when each sample's pose was published.
class PipelineRunner : public QObject {
public:
    explicit PipelineRunner(std::shared_ptr<session::PipelineOutput> output)
        : m_pipeline(std::move(output)) {}
    session::Pipeline& pipeline() { return m_pipeline; }
    void process(const acquisition::SampleBatch& batch) {
        m_pipeline.processBatch(batch);
        const std::uint32_t now = monotonicUs32();
        const std::lock_guard lock(m_mutex);
        for (const auto& s : batch) {
            if (!s.interpolated) {
                m_poseUs[s.nodeId].push_back(now);
            }
        }
    }
    /// The workstation's path: each sample as it goes into the queue (acquisition thread), then
    /// how many the pipeline has posed (pipeline thread); the queue keeps their order.
    void noteQueued(const acquisition::SampleBatch& batch) {
        const std::lock_guard lock(m_mutex);
        for (const auto& s : batch) {
            m_queued.push_back(s.interpolated ? 0 : s.nodeId);
        }
    }
    void notePosed(std::size_t count) {
        const std::uint32_t now = monotonicUs32();
        const std::lock_guard lock(m_mutex);
        for (std::size_t i = 0; i < count && m_posed < m_queued.size(); ++i, ++m_posed) {
            if (m_queued[m_posed] != 0) {
                m_poseUs[m_queued[m_posed]].push_back(now);
            }
        }
    }
    std::map<std::uint16_t, std::vector<std::uint32_t>> poseUs() const {
        const std::lock_guard lock(m_mutex);
        return m_poseUs;
    }

private:
    session::Pipeline m_pipeline;
    mutable std::mutex m_mutex;
    std::map<std::uint16_t, std::vector<std::uint32_t>> m_poseUs;
    std::vector<std::uint16_t> m_queued; ///< node id, 0 for a sample filled in by the timeline
    std::size_t m_posed = 0;
};

void runEventLoopFor(int ms) {
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

enum class Path { GuiThread, OwnThread, Session };

void runCase(const PrivateBus& bus, Path path, bool busyGui, int seconds) {
    const bool ownThread = path != Path::GuiThread;
    FakeBluez fake;
    if (!fake.start({QStringLiteral("--sensors"), QStringLiteral("15"),
                     QStringLiteral("--monotonic-timestamps")})) {
        std::fprintf(stderr, "look-alike: %s\n", qPrintable(fake.error()));
        return;
    }
    NotificationTap tap(bus.address());
    auto output = std::make_shared<session::PipelineOutput>();
    QThread pipelineThread;
    auto* runner = new PipelineRunner(output);
    runner->pipeline().configure(acquisition::fullBodyNodeSetup(), 100.0, 1.75);
    runner->moveToThread(&pipelineThread);
    pipelineThread.start();

    acquisition::BleSourceConfig config;
    config.nodes = acquisition::fullBodyNodeSetup();
    config.discoveryTimeoutMs = 3000;
    auto* source = new acquisition::BleSource(config);
    QThread acquisitionThread;
    std::unique_ptr<session::AcquisitionThread> sessionThread;
    if (path == Path::Session) {
        // As SessionController wires them: the source on the acquisition thread copies each batch
        // into the queue; the pipeline, woken by it, drains and poses.
        sessionThread = std::make_unique<session::AcquisitionThread>();
        sessionThread->adopt(*source);
        auto queue = std::make_shared<session::SampleQueue>(
            session::SampleQueue::capacityFor(config.nodes.size(), 100.0));
        auto* pipeline = new session::Pipeline(output);
        pipeline->configure(acquisition::fullBodyNodeSetup(), 100.0, 1.75);
        pipeline->moveToThread(&pipelineThread);
        QObject::connect(&pipelineThread, &QThread::finished, pipeline, &QObject::deleteLater);
        QObject::connect(
            source, &acquisition::BleSource::samplesReady, source,
            [runner, queue](const acquisition::SampleBatch& b) {
                runner->noteQueued(b);
                queue->push(b);
            },
            Qt::DirectConnection);
        QObject::connect(
            pipeline, &session::Pipeline::queueDrained, pipeline,
            [runner](quint64 n) { runner->notePosed(static_cast<std::size_t>(n)); },
            Qt::DirectConnection);
        QMetaObject::invokeMethod(
            pipeline, [pipeline, queue] { pipeline->attachQueue(queue); },
            Qt::BlockingQueuedConnection);
        sessionThread->run([source] { source->start(); });
    } else {
        if (ownThread) {
            source->moveToThread(&acquisitionThread);
            acquisitionThread.start();
        }
        QObject::connect(
            source, &acquisition::BleSource::samplesReady, runner,
            [runner](const acquisition::SampleBatch& b) { runner->process(b); },
            Qt::QueuedConnection);
        QMetaObject::invokeMethod(source, &acquisition::BleSource::start, Qt::QueuedConnection);
    }

    // settle (connections, the timeline's clock fit), then measure
    runEventLoopFor(6000);
    const auto skipPose = runner->poseUs();
    const auto skipSend = tap.sendUs();
    const double cpu0 = cpuSeconds();
    QTimer busy;
    busy.setInterval(1000);
    QObject::connect(&busy, &QTimer::timeout, [] {
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < 200) {
        } // the GUI thread busy (a long paint or layout), deliberately
    });
    if (busyGui) {
        busy.start();
    }
    runEventLoopFor(seconds * 1000);
    busy.stop();
    const double cpu = cpuSeconds() - cpu0;
    const auto sentAtStop = tap.sendUs(); // what was sent before the session stopped
    if (path == Path::Session) {
        sessionThread->run([source] { source->stop(); });
    } else if (ownThread) {
        QMetaObject::invokeMethod(source, &acquisition::BleSource::stop,
                                  Qt::BlockingQueuedConnection);
    } else {
        source->stop();
    }
    runEventLoopFor(300);
    const auto pose = runner->poseUs();
    const auto& send = sentAtStop;

    std::vector<double> latencyMs;
    std::uint64_t sent = 0;
    std::uint64_t received = 0;
    for (const auto& [node, sends] : send) {
        const auto p = pose.find(node);
        if (p == pose.end()) {
            continue;
        }
        const std::size_t from = std::max(skipPose.count(node) ? skipPose.at(node).size() : 0,
                                          skipSend.count(node) ? skipSend.at(node).size() : 0);
        const std::size_t to = std::min(sends.size(), p->second.size());
        sent += sends.size() - std::min(sends.size(), from);
        for (std::size_t i = from; i < to; ++i) {
            const auto d = static_cast<std::int32_t>(p->second[i] - sends[i]);
            latencyMs.push_back(static_cast<double>(d) / 1000.0);
            ++received;
        }
    }
    std::uint64_t missing = 0; // what the timeline saw missing: holes in the nodes' counters
    for (const auto& s : source->nodeStatus()) {
        missing += s.missing;
    }
    std::sort(latencyMs.begin(), latencyMs.end());
    const auto pct = [&](double q) {
        return latencyMs.empty()
                   ? 0.0
                   : latencyMs[std::min(
                         latencyMs.size() - 1,
                         static_cast<std::size_t>(q * static_cast<double>(latencyMs.size())))];
    };
    std::printf(
        "source on %-18s GUI %-22s posed %7llu of %7llu sent, missing %llu  p50 %7.3f ms  p99 "
        "%7.3f ms  max %8.3f ms  CPU %.2f %% of a core per node (workstation process)\n",
        path == Path::Session ? "the session's path,"
        : ownThread           ? "its own thread,"
                              : "the GUI thread,",
        busyGui ? "busy 200 ms per second:" : "idle:", static_cast<unsigned long long>(received),
        static_cast<unsigned long long>(sent), static_cast<unsigned long long>(missing), pct(0.50),
        pct(0.99), latencyMs.empty() ? 0.0 : latencyMs.back(), 100.0 * cpu / seconds / 15.0);
    std::fflush(stdout);
    if (path == Path::Session) {
        sessionThread->run([source] { delete source; });
        sessionThread.reset();
    } else if (ownThread) {
        QObject::connect(&acquisitionThread, &QThread::finished, source, &QObject::deleteLater);
        acquisitionThread.quit();
        acquisitionThread.wait();
    } else {
        delete source;
    }
    QObject::connect(&pipelineThread, &QThread::finished, runner, &QObject::deleteLater);
    pipelineThread.quit();
    pipelineThread.wait();
}

} // namespace

int main(int argc, char* argv[]) {
    QCoreApplication app(argc, argv);
    const int seconds = argc > 1 ? std::max(1, QString::fromLocal8Bit(argv[1]).toInt()) : 20;
    PrivateBus bus;
    if (!bus.isRunning()) {
        std::fprintf(stderr, "%s\n", qPrintable(bus.error()));
        return 1;
    }
    // a third argument "soak": only the workstation's path with the GUI idle; "session": only the
    // workstation's path, GUI idle and busy
    const QString mode = argc > 2 ? QString::fromLocal8Bit(argv[2]) : QString();
    const bool soak = mode == QStringLiteral("soak");
    const bool sessionOnly = mode == QStringLiteral("session");
    for (const Path path : {Path::GuiThread, Path::OwnThread, Path::Session}) {
        for (const bool busy : {false, true}) {
            if (soak ? (path == Path::Session && !busy)
                     : (!sessionOnly || path == Path::Session)) {
                runCase(bus, path, busy, seconds);
            }
        }
    }
    return 0;
}
