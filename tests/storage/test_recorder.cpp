// A child process for the crash tests (crash_test.cpp): records synthetic data of 15 nodes into a
// database through a RecordingWriter and reports on stdout, one line per event, so that the parent
// can kill it, limit its file size or take away its write permission.
//
//   storage_test_recorder record <sqlite-file> <patient-id>
//       paces 15 nodes at 100 Hz in real time (as a sensor source would; the pacing is the data
//       source, not a wait for a result) and prints "committed <samples> <last-time-s>" after
//       every commit, until killed (or 60 s, then finishes and exits 0)
//   storage_test_recorder fill <sqlite-file> <patient-id> <max-file-bytes>
//       sets RLIMIT_FSIZE, then writes as fast as it can (1 s of data, flush, repeat) and prints
//       "error <message>" and exits 3 when the writer reports the failed write
//   storage_test_recorder readonly <sqlite-file> <patient-id>
//       gives up root (the file permissions must bind it), then tries Database::open and
//       RecordingWriter::start; prints "open-error <message>" / "start-error <message>", exits 3
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"

#include <QCoreApplication>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <grp.h>
#include <sys/resource.h>
#include <thread>
#include <unistd.h>

using namespace Qt::StringLiterals;
using namespace rehab;

namespace {

constexpr int kNodes = 15;
constexpr double kRateHz = 100.0;

std::vector<motion::NodeSample> secondOfData(int second, int fromTick, int ticks) {
    std::vector<motion::NodeSample> batch;
    batch.reserve(static_cast<std::size_t>(kNodes * ticks));
    for (int tick = fromTick; tick < fromTick + ticks; ++tick) {
        const double t = second + tick / kRateHz;
        for (int node = 0; node < kNodes; ++node) {
            motion::NodeSample s;
            s.nodeId = static_cast<motion::NodeId>(node);
            s.sample.timeS = t;
            s.sample.gyrRadPerS = {std::sin(t + node), 0.01 * node, std::cos(3 * t)};
            s.sample.accMPerS2 = {0.1 * std::sin(t), 9.81, 0.05 * node};
            s.sample.magMicroT = {20.0, -4.0 + node, 41.0 + std::sin(t)};
            batch.push_back(s);
        }
    }
    return batch;
}

std::vector<storage::AngleFrame> anglesOf(int second, int fromTick, int ticks) {
    std::vector<storage::AngleFrame> frames;
    for (int tick = fromTick; tick < fromTick + ticks; ++tick) {
        storage::AngleFrame frame;
        frame.timeS = second + tick / kRateHz;
        frame.anglesRad[motion::index(motion::AngleChannel::ElbowRFlexion)] =
            1.0 + std::sin(frame.timeS);
        frames.push_back(frame);
    }
    return frames;
}

storage::SessionRecord header(std::int64_t patientId) {
    storage::SessionRecord session;
    session.patientId = patientId;
    session.startedAtUtc = QDateTime::currentDateTimeUtc();
    session.exercise = u"Crash test"_s;
    session.sourceDescription = u"Synthetic data of the storage tests"_s;
    session.simulated = true;
    session.sampleRateHz = kRateHz;
    for (int node = 0; node < kNodes; ++node) {
        storage::SessionNode n;
        n.nodeId = static_cast<motion::NodeId>(node);
        n.nodeKey = u"sim-%1"_s.arg(node);
        n.segment = u"segment_%1"_s.arg(node);
        session.nodes.push_back(n);
    }
    return session;
}

void say(const QString& line) {
    std::printf("%s\n", qPrintable(line));
    std::fflush(stdout);
}

int record(const QString& file, std::int64_t patientId) {
    storage::RecordingWriter writer(storage::ConnectionSettings::sqlite(file));
    QObject::connect(
        &writer, &storage::RecordingWriter::batchCommitted, &writer,
        [](qint64 samples, double lastTimeS) {
            say(u"committed %1 %2"_s.arg(samples).arg(lastTimeS, 0, 'f', 3));
        },
        Qt::DirectConnection);
    auto id = writer.start(header(patientId));
    if (!id) {
        say(u"start-error "_s + QString::fromStdString(id.error().message));
        return 3;
    }
    say(u"session %1"_s.arg(*id));
    const auto begin = std::chrono::steady_clock::now();
    constexpr int kTicksPerBatch = 2; // 20 ms batches, as a BLE source delivers them
    for (int second = 0; second < 60; ++second) {
        for (int tick = 0; tick < static_cast<int>(kRateHz); tick += kTicksPerBatch) {
            writer.addSamples(secondOfData(second, tick, kTicksPerBatch));
            writer.addAngleFrames(anglesOf(second, tick, kTicksPerBatch));
            std::this_thread::sleep_until(
                begin + std::chrono::microseconds(
                            static_cast<long>((second + (tick + kTicksPerBatch) / kRateHz) * 1e6)));
        }
        writer.addMarker(second, u"second %1"_s.arg(second));
        if (writer.state() != storage::RecordingWriter::State::Recording) {
            say(u"error "_s + writer.errorMessage());
            return 3;
        }
    }
    return writer.finish(60.0, {}).has_value() ? 0 : 3;
}

int fill(const QString& file, std::int64_t patientId, rlim_t maxBytes) {
    // The default action of SIGXFSZ kills the process; ignored, the write fails with EFBIG like a
    // full disk fails with ENOSPC.
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{maxBytes, maxBytes};
    if (setrlimit(RLIMIT_FSIZE, &limit) != 0) {
        say(u"setup-error setrlimit failed"_s);
        return 2;
    }
    storage::RecordingWriter writer(storage::ConnectionSettings::sqlite(file));
    auto id = writer.start(header(patientId));
    if (!id) {
        say(u"start-error "_s + QString::fromStdString(id.error().message));
        return 3;
    }
    say(u"session %1"_s.arg(*id));
    for (int second = 0; second < 3600; ++second) {
        writer.addSamples(secondOfData(second, 0, static_cast<int>(kRateHz)));
        writer.addAngleFrames(anglesOf(second, 0, static_cast<int>(kRateHz)));
        if (auto flushed = writer.flush(); !flushed) {
            say(u"error "_s + QString::fromStdString(flushed.error().message));
            say(u"committed %1"_s.arg(writer.stats().committedSamples));
            return 3;
        }
    }
    say(u"no-error the file size limit was never reached"_s);
    return 0;
}

int readOnly(const QString& file, std::int64_t patientId) {
    if (getuid() == 0) {
        // nobody:nogroup, the conventional unprivileged ids on Debian.
        constexpr gid_t kNogroup = 65534;
        constexpr uid_t kNobody = 65534;
        if (setgroups(0, nullptr) != 0 || setgid(kNogroup) != 0 || setuid(kNobody) != 0) {
            say(u"setup-error could not give up root"_s);
            return 2;
        }
    }
    int failures = 0;
    if (auto db = storage::Database::open(file); !db) {
        say(u"open-error "_s + QString::fromStdString(db.error().message));
        ++failures;
    }
    storage::RecordingWriter writer(storage::ConnectionSettings::sqlite(file));
    if (auto id = writer.start(header(patientId)); !id) {
        say(u"start-error "_s + QString::fromStdString(id.error().message));
        ++failures;
    }
    return failures == 2 ? 3 : 0;
}

} // namespace

int main(int argc, char* argv[]) {
    QCoreApplication app(argc, argv);
    const QStringList args = QCoreApplication::arguments();
    if (args.size() < 4) {
        std::fputs(
            "usage: storage_test_recorder record|fill|readonly <file> <patient-id> [max-bytes]\n",
            stderr);
        return 2;
    }
    const QString mode = args[1];
    const QString file = args[2];
    const std::int64_t patientId = args[3].toLongLong();
    if (mode == u"record"_s)
        return record(file, patientId);
    if (mode == u"fill"_s && args.size() >= 5)
        return fill(file, patientId, static_cast<rlim_t>(args[4].toLongLong()));
    if (mode == u"readonly"_s)
        return readOnly(file, patientId);
    std::fputs("storage_test_recorder: unknown mode\n", stderr);
    return 2;
}
