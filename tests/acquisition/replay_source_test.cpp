// Replay: a recording comes out as it went in, at its pace times the speed factor; a raw CSV file
// replays; recordings that cannot be replayed are refused with a message.
#include "rehab/acquisition/replay_source.h"
#include "rehab/motion/raw_recording.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace rehab::acquisition;
using rehab::motion::Segment;

namespace {

ReplayRecording twoNodes(double durationS) {
    ReplayRecording r;
    r.sampleRateHz = 100.0;
    r.name = QStringLiteral("test");
    r.nodes = {{1, Segment::UpperArmL, QStringLiteral("a")},
               {2, Segment::ForearmL, QStringLiteral("b")}};
    const int n = static_cast<int>(durationS * 100.0);
    for (int i = 0; i < n; ++i) {
        for (const int id : {1, 2}) {
            rehab::motion::NodeSample s;
            s.nodeId = static_cast<rehab::motion::NodeId>(id);
            s.sample.timeS = 5.0 + i * 0.01; // recordings need not start at zero
            s.sample.gyrRadPerS.x() = i;
            r.samples.push_back(s);
        }
    }
    return r;
}

SampleBatch replayAll(ReplaySource& source, int timeoutMs) {
    SampleBatch all;
    QObject::connect(&source, &ReplaySource::samplesReady, &source,
                     [&](const SampleBatch& b) { all.insert(all.end(), b.begin(), b.end()); });
    QSignalSpy finished(&source, &ReplaySource::finished);
    source.start();
    EXPECT_TRUE(finished.count() > 0 || finished.wait(timeoutMs));
    return all;
}

} // namespace

TEST(ReplaySource, ReplaysEverySampleInOrderAtTheSpeedFactor) {
    const ReplayRecording recording = twoNodes(2.0);
    ReplaySource source(recording, 10.0); // 2 s of recording in about 0.2 s
    EXPECT_FALSE(source.isSimulated());
    EXPECT_TRUE(source.description().contains(QStringLiteral("test")));
    QElapsedTimer clock;
    clock.start();
    const SampleBatch all = replayAll(source, 10000);
    const double wallS = static_cast<double>(clock.elapsed()) * 1e-3;
    ASSERT_EQ(all.size(), recording.samples.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        EXPECT_EQ(all[i].nodeId, recording.samples[i].nodeId);
        EXPECT_DOUBLE_EQ(all[i].sample.timeS, recording.samples[i].sample.timeS);
        EXPECT_DOUBLE_EQ(all[i].sample.gyrRadPerS.x(), recording.samples[i].sample.gyrRadPerS.x());
    }
    // Not faster than the factor allows (the last sample is due at 1.99 s / 10); a busy machine
    // may be slower, so there is no upper bound.
    EXPECT_GE(wallS, 0.19);
    EXPECT_EQ(source.state(), SourceState::Stopped);
}

TEST(ReplaySource, ReplaysARawCsvFile) {
    rehab::motion::RawRecording raw;
    raw.sampleRateHz = 100.0;
    raw.nodes = {{3, Segment::Pelvis}};
    for (int i = 0; i < 50; ++i) {
        rehab::motion::NodeSample s;
        s.nodeId = 3;
        s.sample.timeS = i * 0.01;
        s.sample.accMPerS2 = {0.0, 0.0, 9.81};
        raw.samples.push_back(s);
    }
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("walk.csv")).toStdString();
    ASSERT_TRUE(rehab::motion::writeRawCsvFile(path, raw).has_value());
    auto source = ReplaySource::fromRawCsvFile(path, 20.0);
    ASSERT_TRUE(source.has_value()) << source.error().message;
    ASSERT_EQ((*source)->nodes().size(), 1u);
    EXPECT_EQ((*source)->nodes()[0].segment, Segment::Pelvis);
    const SampleBatch all = replayAll(**source, 10000);
    ASSERT_EQ(all.size(), 50u);
    EXPECT_NEAR(all.back().sample.accMPerS2.z(), 9.81, 1e-5); // the file's 1e-6 precision

    const auto missing =
        ReplaySource::fromRawCsvFile(dir.filePath(QStringLiteral("no.csv")).toStdString());
    ASSERT_FALSE(missing.has_value());
    EXPECT_FALSE(missing.error().message.empty());
}

TEST(ReplaySource, RefusesWhatCannotBeReplayedWithAMessage) {
    const auto refused = [](ReplayRecording r, double speed) {
        ReplaySource source(std::move(r), speed);
        QSignalSpy errors(&source, &ReplaySource::errorOccurred);
        source.start();
        EXPECT_EQ(source.state(), SourceState::Failed);
        return errors.count() == 1
                   ? QString::fromStdString(
                         qvariant_cast<rehab::Error>(errors.front().front()).message)
                   : QString();
    };
    EXPECT_TRUE(refused(twoNodes(0.1), 0.0).contains(QStringLiteral("speed")));
    EXPECT_TRUE(refused(ReplayRecording{}, 1.0).contains(QStringLiteral("no samples")));
    auto undeclared = twoNodes(0.1);
    undeclared.samples[3].nodeId = 9;
    EXPECT_TRUE(refused(undeclared, 1.0).contains(QStringLiteral("node 9")));
    auto backwards = twoNodes(0.1);
    backwards.samples[6].sample.timeS = 0.0;
    EXPECT_TRUE(refused(backwards, 1.0).contains(QStringLiteral("time order")));
}
