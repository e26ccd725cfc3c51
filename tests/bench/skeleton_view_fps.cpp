// The 3D view's frame rate with the full simulated suit moving (figures in docs/performance.md,
// "3D view"). A program, not a Google Benchmark: Qt 3D needs a QApplication, a window and an X
// server, so it runs under xvfb-run like the screenshot tests.
//
// The simulated suit (15 nodes at 100 Hz, the exercise circuit) streams through the live pipeline
// on its worker thread, exactly as in the workstation. The main thread then draws as fast as it
// can: take the pipeline's newest frame, hand it to SkeletonView::setSkeleton(), and wait until
// that frame has been rendered (a QRenderCapture of it completes). Frames per second = completed
// frames / wall time. Qt 3D returns a capture one 16 ms tick after it drew the frame, so this way
// of counting cannot exceed 31.25 frames/s; the view's CPU time per frame tells how much room is
// left below that. The workstation offers the view a new pose every 16 ms.
//
//   xvfb-run -a -s "-screen 0 1280x800x24" env QT_QPA_PLATFORM=offscreen QT3D_RENDERER=opengl
//       build/ci/tests/bench/rehab_skeleton_view_fps [--seconds N] [--width W --height H]
// (one command line).
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/session/session_controller.h"
#include "rehab/ui/skeleton_view.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <Qt3DRender/QRenderCaptureReply>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <memory>
#include <vector>

using namespace rehab;

namespace {

/// Waits for the reply (or `timeoutMs`); true when it completed.
/// CPU time of the whole process (every thread: rendering, pipeline, simulated suit), seconds.
double processCpuS() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

bool waitFor(Qt3DRender::QRenderCaptureReply* reply, int timeoutMs) {
    if (reply->isComplete()) {
        return true;
    }
    QEventLoop loop;
    QObject::connect(reply, &Qt3DRender::QRenderCaptureReply::completed, &loop, &QEventLoop::quit);
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    loop.exec();
    return reply->isComplete();
}

} // namespace

int main(int argc, char** argv) {
    ui::keepLargeBuffersInHeap(); // as the workstation does
    QApplication app(argc, argv);
    QCommandLineParser parser;
    parser.addHelpOption();
    const QCommandLineOption secondsOption(QStringLiteral("seconds"),
                                           QStringLiteral("How long to measure (default 10)."),
                                           QStringLiteral("s"), QStringLiteral("10"));
    const QCommandLineOption widthOption(QStringLiteral("width"),
                                         QStringLiteral("View width in pixels (default 800)."),
                                         QStringLiteral("px"), QStringLiteral("800"));
    const QCommandLineOption heightOption(QStringLiteral("height"),
                                          QStringLiteral("View height in pixels (default 600)."),
                                          QStringLiteral("px"), QStringLiteral("600"));
    parser.addOptions({secondsOption, widthOption, heightOption});
    parser.process(app);
    const double seconds = std::max(0.5, parser.value(secondsOption).toDouble());

    auto config = acquisition::SimulatedSuitConfig::fullBody();
    config.simulator.exercise = motion::Exercise::Circuit;
    const std::size_t nodeCount = config.segments.size();
    session::SessionController controller(std::make_unique<acquisition::SimulatedSuit>(config),
                                          1.75);
    ui::SkeletonView view;
    view.resize(parser.value(widthOption).toInt(), parser.value(heightOption).toInt());
    view.show();
    controller.start();

    // Warm up: the first frames compile shaders and the filters initialise.
    QElapsedTimer warmUp;
    warmUp.start();
    while (warmUp.elapsed() < 2000) {
        if (const auto frame = controller.output()->latestFrame()) {
            view.setSkeleton(frame->points);
        }
        std::unique_ptr<Qt3DRender::QRenderCaptureReply> reply(view.requestCapture());
        if (!waitFor(reply.get(), 20000)) {
            std::fprintf(stderr, "no frame was rendered: is there an X server (xvfb-run)?\n");
            return 1;
        }
    }

    std::uint64_t frames = 0;
    std::uint64_t distinctPoses = 0;
    std::uint64_t lastSequence = 0;
    std::vector<double> frameMs;
    QElapsedTimer clock;
    clock.start();
    const double cpuStartS = processCpuS();
    QElapsedTimer frameClock;
    while (clock.elapsed() < static_cast<qint64>(seconds * 1000.0)) {
        frameClock.start();
        if (const auto frame = controller.output()->latestFrame()) {
            view.setSkeleton(frame->points);
            if (frame->sequence != lastSequence) {
                ++distinctPoses;
                lastSequence = frame->sequence;
            }
        }
        std::unique_ptr<Qt3DRender::QRenderCaptureReply> reply(view.requestCapture());
        if (!waitFor(reply.get(), 20000)) {
            std::fprintf(stderr, "a frame did not render within 20 s\n");
            return 1;
        }
        ++frames;
        frameMs.push_back(static_cast<double>(frameClock.nsecsElapsed()) * 1e-6);
    }
    const double elapsedS = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
    const double cpuS = processCpuS() - cpuStartS;

    // The same streaming without drawing, to tell the view's CPU time from the suit's and the
    // pipeline's.
    QElapsedTimer idleClock;
    idleClock.start();
    const double idleCpuStartS = processCpuS();
    QEventLoop idleLoop;
    QTimer::singleShot(static_cast<int>(std::min(seconds, 5.0) * 1000.0), &idleLoop,
                       &QEventLoop::quit);
    idleLoop.exec();
    const double idleCpuPerS =
        (processCpuS() - idleCpuStartS) / (static_cast<double>(idleClock.nsecsElapsed()) * 1e-9);
    controller.stop();
    const double viewCpuMsPerFrame =
        frames > 0
            ? 1000.0 * std::max(0.0, cpuS - idleCpuPerS * elapsedS) / static_cast<double>(frames)
            : 0.0;
    std::sort(frameMs.begin(), frameMs.end());
    const auto percentile = [&](double p) {
        return frameMs.empty() ? 0.0
                               : frameMs[std::min(frameMs.size() - 1,
                                                  static_cast<std::size_t>(
                                                      p * static_cast<double>(frameMs.size())))];
    };
    std::printf("3D view %dx%d, %zu nodes moving (simulated suit, 100 Hz, live pipeline)\n",
                view.width(), view.height(), nodeCount);
    std::printf("frames rendered: %llu in %.2f s = %.1f frames/s (each with a new pose: %llu)\n",
                static_cast<unsigned long long>(frames), elapsedS,
                static_cast<double>(frames) / elapsedS,
                static_cast<unsigned long long>(distinctPoses));
    std::printf("frame time: median %.1f ms, p95 %.1f ms, max %.1f ms\n", percentile(0.5),
                percentile(0.95), frameMs.empty() ? 0.0 : frameMs.back());
    std::printf("process CPU while drawing: %.0f %% of one core; suit and pipeline alone: "
                "%.0f %%\n",
                100.0 * cpuS / elapsedS, 100.0 * idleCpuPerS);
    std::printf("the view's CPU time: %.1f ms per frame (all its threads), i.e. %.0f frames/s "
                "if it had the machine to itself\n",
                viewCpuMsPerFrame, viewCpuMsPerFrame > 0.0 ? 1000.0 / viewCpuMsPerFrame : 0.0);
    return frames > 0 ? 0 : 1;
}
