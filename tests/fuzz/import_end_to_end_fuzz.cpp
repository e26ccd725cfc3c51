// libFuzzer target for the whole import (issue 18, item 1): any bytes go through the raw CSV
// reader, the posture calibration and joint angles (motion::computeRecordingAngles, as the import
// runs them), the storage of a session in a real SQLite file (Database, RecordingWriter, the same
// calls as session::importRawRecording), and the replay of what was stored (every node's samples
// read back and processed again). Each stage either works or refuses with a message: never a crash,
// a hang or a sanitizer report, nothing stored from a refused file, and what was stored reads back
// complete and is accepted again.
#include "fuzz_support.h"
#include "rehab/motion/raw_recording.h"
#include "rehab/motion/recording_angles.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QFile>
#include <QString>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

using rehab::fuzz::check;
namespace motion = rehab::motion;
namespace storage = rehab::storage;

namespace {

QString g_file;
std::int64_t g_patientId = 0;

} // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
    // The recording writer runs on a QThread; QtSql wants an application object. It lives until
    // the process ends and is never destroyed: libFuzzer exits from inside its driver, after which
    // a destructor would run on arguments that no longer exist.
    static int argc = 1;
    static char name[] = "rehab_import_end_to_end_fuzz";
    static char* argv[] = {name, nullptr};
    static QCoreApplication* app = new QCoreApplication(argc, argv);
    static_cast<void>(app);
    // In memory (tmpfs) where there is one: every commit is fsynced (synchronous = FULL).
    const QString dir = QFile::exists(QStringLiteral("/dev/shm")) ? QStringLiteral("/dev/shm")
                                                                  : QStringLiteral("/tmp");
    g_file = QStringLiteral("%1/rehab_import_fuzz_%2.sqlite")
                 .arg(dir)
                 .arg(QCoreApplication::applicationPid());
    for (const QString& suffix : {QString(), QStringLiteral("-wal"), QStringLiteral("-shm")})
        QFile::remove(g_file + suffix);
    auto db = storage::Database::open(g_file);
    check(db.has_value());
    storage::PatientRecord patient;
    patient.clinicId = QStringLiteral("FUZZ-1");
    patient.displayName = QStringLiteral("Fuzz Patient");
    patient.heightM = 1.7;
    const auto id = (*db)->patients().add(patient);
    check(id.has_value());
    g_patientId = *id;
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    const auto recording = motion::readRawCsv(in);
    if (!recording) {
        check(!recording.error().message.empty());
        return 0;
    }
    // The import stops where the posture calibration refuses; the storage below still takes the
    // recording then (without angles), so that whatever the reader accepts is also fuzzed through
    // the writer, the chunk codec and the read-back, not only the few inputs that calibrate.
    const auto angles = motion::computeRecordingAngles(*recording);
    if (!angles)
        check(!angles.error().message.empty());

    auto db = storage::Database::open(g_file);
    check(db.has_value());
    storage::SessionRecord header;
    header.patientId = g_patientId;
    header.startedAtUtc = QDateTime::currentDateTimeUtc();
    header.exercise = QStringLiteral("fuzz");
    header.sourceDescription = QStringLiteral("fuzzed raw recording");
    header.simulated = true;
    header.sampleRateHz = recording->sampleRateHz;
    for (const motion::RawNode& node : recording->nodes) {
        storage::SessionNode setup;
        setup.nodeId = node.id;
        setup.nodeKey = QStringLiteral("imported-%1").arg(node.id);
        const std::string_view segment = motion::segmentName(node.segment);
        setup.segment = QString::fromLatin1(segment.data(), static_cast<qsizetype>(segment.size()));
        header.nodes.push_back(setup);
    }
    storage::RecordingWriter writer((*db)->settings());
    const auto sessionId = writer.start(header);
    if (!sessionId) {
        // The writer checks the header's limits itself; a refusal says why and stores nothing.
        check(!sessionId.error().message.empty());
        return 0;
    }
    const double startS = recording->startTimeS();
    std::vector<motion::NodeSample> samples = recording->samples;
    for (motion::NodeSample& s : samples)
        s.sample.timeS -= startS;
    writer.addSamples(samples);
    std::vector<storage::AngleFrame> frames;
    for (std::size_t f = 0; angles && f < angles->timesS.size(); ++f) {
        storage::AngleFrame frame;
        frame.timeS = angles->timesS[f] - startS;
        frame.anglesRad.fill(std::numeric_limits<double>::quiet_NaN());
        for (motion::AngleChannel c : angles->channels)
            frame.anglesRad[motion::index(c)] = angles->anglesRad[motion::index(c)][f];
        frames.push_back(frame);
    }
    writer.addAngleFrames(frames);
    const auto finished = writer.finish(recording->endTimeS() - startS, {});
    check(finished.has_value());

    // The replay: every node's stored samples, in time order and complete, processed again.
    motion::RawRecording replayed;
    replayed.sampleRateHz = recording->sampleRateHz;
    replayed.nodes = recording->nodes;
    std::size_t stored = 0;
    for (const motion::RawNode& node : recording->nodes) {
        const auto back = (*db)->recordings().rawSamples(*sessionId, node.id);
        check(back.has_value());
        double lastS = -INFINITY;
        for (const motion::NodeSample& s : *back) {
            check(std::isfinite(s.sample.timeS) && s.sample.timeS >= lastS);
            lastS = s.sample.timeS;
            replayed.samples.push_back(s);
        }
        stored += back->size();
    }
    check(stored == recording->samples.size());
    std::stable_sort(replayed.samples.begin(), replayed.samples.end(),
                     [](const auto& a, const auto& b) { return a.sample.timeS < b.sample.timeS; });
    (void)motion::computeRecordingAngles(replayed); // may refuse (phases are not stored here)
    // Nothing accumulates across inputs: the session goes again.
    check((*db)->sessions().remove(*sessionId).has_value());
    return 0;
}
