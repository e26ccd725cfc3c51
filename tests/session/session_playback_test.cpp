// Offline playback and the stored result: the estimator's offline mode gives the live pipeline's
// frames (exactly for the same samples without the start's smoothing, exactly after the settle
// time with it, closely for the samples read back from the database), a stored session comes back
// with its markers, gaps and the patient's height, its stored result agrees with the live curve,
// is reproducible bit for bit, is what Replay and the exports show, and a failed processing keeps
// the raw samples; the timeline finds frames by time, and bad input is refused with a message.
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/units.h"
#include "rehab/session/pipeline.h"
#include "rehab/session/session_export.h"
#include "rehab/session/session_playback.h"
#include "rehab/session/stored_result.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"

#include <QDateTime>
#include <QTemporaryDir>
#include <QThread>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <gtest/gtest.h>
#include <map>

using namespace rehab;
using motion::AngleChannel;
using motion::Segment;

namespace {

const std::vector<Segment> kSegments = {Segment::Pelvis,   Segment::Thorax, Segment::UpperArmR,
                                        Segment::ForearmR, Segment::ThighR, Segment::ShankR};

/// An elbow-flexion recording of the simulated subject with the paper's sensor noise.
acquisition::ReplayRecording simulatedRecording(double durationS) {
    motion::SimulatedRecordingParams params;
    params.simulator.exercise = motion::Exercise::ElbowFlexion;
    params.simulator.heightM = 1.70;
    params.simulator.seed = 11;
    params.segments = kSegments;
    params.exerciseDurationS = durationS;
    const motion::SimulatedRecording simulated = motion::simulateRecording(params);
    auto recording = acquisition::ReplayRecording::fromRaw(simulated.raw, QStringLiteral("test"));
    recording.simulated = true;
    return recording;
}

/// The live pipeline's angle samples for `recording`, delivered in uneven batches as a source
/// would deliver them.
std::vector<session::AngleFrame> liveAngles(const acquisition::ReplayRecording& recording,
                                            double heightM,
                                            const session::PipelineSettings& settings = {}) {
    auto output = std::make_shared<session::PipelineOutput>(100000);
    session::Pipeline pipeline(output);
    EXPECT_TRUE(pipeline.configure(recording.nodes, recording.sampleRateHz, heightM, settings));
    std::size_t next = 0;
    std::size_t batchSize = 1;
    while (next < recording.samples.size()) {
        const std::size_t end = std::min(recording.samples.size(), next + batchSize);
        pipeline.processBatch(acquisition::SampleBatch(recording.samples.begin() + next,
                                                       recording.samples.begin() + end));
        next = end;
        batchSize = batchSize % 37 + 5; // 6, 11, ... : never aligned with the 6-node frames
    }
    std::uint64_t cursor = 0;
    std::vector<session::AngleFrame> angles;
    output->anglesSince(cursor, angles);
    return angles;
}

/// The largest difference of any angle between the timeline's frames from `fromS` on and the live
/// samples at the same microsecond.
double maxAngleDifferenceRad(const session::SessionTimeline& timeline,
                             const std::vector<session::AngleFrame>& live, std::size_t* compared,
                             double fromS = -1e300) {
    // Frames are matched by time; stored times are rounded to the microsecond.
    std::map<long long, const session::AngleFrame*> byMicros;
    for (const auto& sample : live) {
        byMicros[std::llround(sample.timeS * 1e6)] = &sample;
    }
    double worst = 0.0;
    *compared = 0;
    for (const auto& frame : timeline.frames) {
        const auto found = byMicros.find(std::llround(frame.timeS * 1e6));
        if (found == byMicros.end() || frame.timeS < fromS) {
            continue;
        }
        ++*compared;
        for (std::size_t c = 0; c < motion::kAngleChannelCount; ++c) {
            const double a = frame.anglesRad[c];
            const double b = found->second->anglesRad[c];
            if (std::isfinite(a) || std::isfinite(b)) {
                worst = std::max(worst, std::abs(a - b));
            }
        }
    }
    return worst;
}

class StoredPlaybackTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        m_path = m_dir.filePath(QStringLiteral("playback.sqlite"));
        auto db = storage::Database::open(m_path);
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_db = std::move(*db);
        storage::PatientRecord patient;
        patient.clinicId = QStringLiteral("P-1");
        patient.displayName = QStringLiteral("Playback Patient");
        patient.heightM = 1.70;
        auto id = m_db->patients().add(patient);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        m_patientId = *id;
    }

    /// Stores `recording` through a RecordingWriter as a live recording would be; returns its id.
    std::int64_t store(const acquisition::ReplayRecording& recording,
                       const std::vector<storage::Marker>& markers,
                       const std::vector<session::AngleFrame>& angles) {
        storage::SessionRecord header;
        header.patientId = m_patientId;
        header.startedAtUtc = QDateTime::currentDateTimeUtc();
        header.exercise = QStringLiteral("Elbow flexion");
        header.sourceDescription = QStringLiteral("Simulated sensor suit (6 nodes)");
        header.simulated = true;
        header.sampleRateHz = recording.sampleRateHz;
        for (const auto& node : recording.nodes) {
            const auto name = motion::segmentName(node.segment);
            header.nodes.push_back({node.nodeId,
                                    QStringLiteral("sim-%1").arg(node.nodeId),
                                    QString::fromUtf8(name.data(), qsizetype(name.size())),
                                    {},
                                    {}});
        }
        storage::RecordingWriter writer(storage::ConnectionSettings::sqlite(m_path));
        auto id = writer.start(header);
        EXPECT_TRUE(id.has_value()) << id.error().message;
        writer.addSamples(recording.samples);
        std::vector<storage::AngleFrame> frames;
        for (const auto& a : angles) {
            frames.push_back({a.timeS, a.anglesRad});
        }
        writer.addAngleFrames(frames);
        for (const auto& marker : markers) {
            writer.addMarker(marker.timeS, marker.label);
        }
        EXPECT_TRUE(writer.finish(recording.samples.back().sample.timeS, {}).has_value());
        return id.value_or(0);
    }

    QTemporaryDir m_dir;
    QString m_path;
    std::unique_ptr<storage::Database> m_db;
    std::int64_t m_patientId = 0;
};

} // namespace

TEST(SessionPlayback, GivesExactlyTheLivePipelinesFramesForTheSameSamples) {
    const auto recording = simulatedRecording(8.0);
    const auto live = liveAngles(recording, 1.70);
    session::PlaybackOptions options;
    options.subjectHeightM = 1.70;
    options.offline.smoothStart = false; // the causal estimator alone
    options.offline.hingeBothSides = false;
    auto timeline = session::playRecording(recording, options);
    ASSERT_TRUE(timeline.has_value()) << timeline.error().message;

    // One frame per published angle sample, at the same times.
    ASSERT_EQ(timeline->frames.size(), live.size());
    std::size_t compared = 0;
    // Tolerance 0: the same samples through the same code in the same order give the same
    // numbers; the pipeline's framing does not depend on how the samples were batched.
    EXPECT_EQ(maxAngleDifferenceRad(*timeline, live, &compared), 0.0);
    EXPECT_EQ(compared, live.size());
    EXPECT_TRUE(timeline->simulated);
    EXPECT_EQ(timeline->nodes.size(), kSegments.size());
    EXPECT_EQ(timeline->droppedSampleCount, 0u);

    // The frames carry orientations and joint points consistent with the body of 1.70 m: the
    // pelvis stands on the floor (above it by the leg's length) and the forearm hangs from the
    // upper arm's distal end.
    const auto& frame = timeline->frames.back();
    EXPECT_GT(frame.points.originM[motion::index(Segment::Pelvis)].z(), 0.7);
    EXPECT_LT(frame.points.originM[motion::index(Segment::Pelvis)].z(), 1.1);
    // 1 mm: the two points are the same joint computed along two paths of the tree.
    EXPECT_LT((frame.points.originM[motion::index(Segment::ForearmR)] -
               frame.points.distalEndM[motion::index(Segment::UpperArmR)])
                  .norm(),
              1e-3);
    EXPECT_NEAR(frame.pose.qWorldFromSegment[motion::index(Segment::ForearmR)].norm(), 1.0, 1e-9);
}

TEST_F(StoredPlaybackTest, MatchesTheAnglesTheLivePipelineStoredWithTheSession) {
    const auto recording = simulatedRecording(6.0);
    const auto live = liveAngles(recording, 1.70);
    const double t0 = recording.samples.front().sample.timeS;
    const std::int64_t id =
        store(recording,
              {{t0 + 4.0, QStringLiteral("second")}, {t0 + 1.5, QStringLiteral("first")}}, live);
    ASSERT_GT(id, 0);

    auto timeline = session::playStoredSession(*m_db, id);
    ASSERT_TRUE(timeline.has_value()) << timeline.error().message;
    EXPECT_EQ(timeline->sessionId, id);
    EXPECT_DOUBLE_EQ(timeline->subjectHeightM, 1.70); // the patient's height
    EXPECT_TRUE(timeline->simulated);

    // Against the angles the live pipeline computed and the writer stored with the session.
    const auto stored = m_db->recordings().angleSeries(id, QStringLiteral("elbow_r_flexion"));
    ASSERT_TRUE(stored.has_value()) << stored.error().message;
    ASSERT_FALSE(stored->timeS.empty());
    std::vector<session::AngleFrame> storedAngles;
    for (std::size_t i = 0; i < stored->timeS.size(); ++i) {
        session::AngleFrame s;
        s.anglesRad.fill(std::nan(""));
        s.timeS = stored->timeS[i];
        s.anglesRad[motion::index(AngleChannel::ElbowRFlexion)] = stored->valuesRad[i];
        storedAngles.push_back(s);
    }
    std::size_t compared = 0;
    const double worstRad =
        maxAngleDifferenceRad(*timeline, storedAngles, &compared, t0 + motion::kFilterSettleS);
    // Nearly every stored frame after the settle time has its replayed twin at the same
    // microsecond (the first settle time is smoothed backwards and differs, by design).
    EXPECT_GE(compared, (storedAngles.size() - 200) * 95 / 100);
    // 0.05 deg: the database keeps sample values as float32 (7 significant digits) and times to
    // the microsecond, so the replayed filters see inputs differing by about 1e-7 relative and the
    // stored angles are float32 too; over a few seconds of fusion these rounding differences stay
    // orders of magnitude below the 1 deg accuracy the paper reports, which is what matters.
    EXPECT_LT(motion::radToDeg(worstRad), 0.05) << "worst " << motion::radToDeg(worstRad) << " deg";
    std::printf("[ replay   ] %zu frames compared, worst elbow difference %.2e deg\n", compared,
                motion::radToDeg(worstRad));

    ASSERT_EQ(timeline->markers.size(), 2u);
    EXPECT_EQ(timeline->markers[0].label, QStringLiteral("first")); // in time order
    EXPECT_NEAR(timeline->markers[0].timeS, t0 + 1.5, 1e-6);
}

TEST_F(StoredPlaybackTest, ReportsAMissingSessionWithAMessage) {
    auto timeline = session::playStoredSession(*m_db, 4242);
    ASSERT_FALSE(timeline.has_value());
    EXPECT_NE(timeline.error().message.find("4242"), std::string::npos) << timeline.error().message;
}

TEST_F(StoredPlaybackTest, ReadsOnAThreadOfItsOwnWhatTheWindowsConnectionReads) {
    // The Replay page reads on its load thread with a connection of its own (JobConnection):
    // the same input as the window's connection reads, and a missing session says so.
    const auto recording = simulatedRecording(3.0);
    const double t0 = recording.samples.front().sample.timeS;
    const std::int64_t id = store(recording, {{t0 + 1.0, QStringLiteral("mark")}}, {});
    ASSERT_GT(id, 0);
    const auto here = session::readStoredSession(*m_db, id);
    ASSERT_TRUE(here.has_value()) << here.error().message;
    const session::JobConnection connection{storage::ConnectionSettings::sqlite(m_path),
                                            QStringLiteral("Dr. Replay")};
    std::optional<Result<session::StoredSessionInput>> there;
    std::optional<Result<session::StoredSessionInput>> missing;
    std::unique_ptr<QThread> thread(QThread::create([&] {
        there = session::readStoredSession(connection, id);
        missing = session::readStoredSession(connection, 4242);
    }));
    thread->start();
    ASSERT_TRUE(thread->wait(60000));
    ASSERT_TRUE(there.has_value() && there->has_value())
        << (there && !*there ? (*there).error().message : "");
    EXPECT_EQ((*there)->recording.samples.size(), here->recording.samples.size());
    EXPECT_EQ((*there)->recording.nodes.size(), here->recording.nodes.size());
    EXPECT_DOUBLE_EQ((*there)->options.subjectHeightM, here->options.subjectHeightM);
    EXPECT_DOUBLE_EQ((*there)->options.subjectHeightM, 1.70); // the patient's height
    ASSERT_EQ((*there)->markers.size(), 1u);
    EXPECT_EQ((*there)->markers.front().label, QStringLiteral("mark"));
    ASSERT_TRUE(missing.has_value());
    ASSERT_FALSE(missing->has_value());
    EXPECT_NE(missing->error().message.find("4242"), std::string::npos);
}

TEST(SessionPlayback, RefusesAnImpossibleHeightAndAnEmptyRecording) {
    const auto recording = simulatedRecording(1.0);
    session::PlaybackOptions options;
    options.subjectHeightM = 3.5;
    EXPECT_FALSE(session::playRecording(recording, options).has_value());
    acquisition::ReplayRecording empty;
    EXPECT_FALSE(session::playRecording(empty).has_value());
}

TEST(SessionPlayback, CanBeCancelledFromItsProgressCallback) {
    const auto recording = simulatedRecording(10.0); // 6000 samples: progress at 0 and 4096
    session::PlaybackOptions options;
    int calls = 0;
    options.progress = [&](double share) {
        EXPECT_GE(share, 0.0);
        EXPECT_LE(share, 1.0);
        return ++calls < 2;
    };
    auto timeline = session::playRecording(recording, options);
    ASSERT_FALSE(timeline.has_value());
    EXPECT_EQ(calls, 2);
}

TEST(SessionPlayback, FindsTheFrameAtAnyTime) {
    session::SessionTimeline timeline;
    EXPECT_FALSE(timeline.frameIndexAt(1.0).has_value());
    EXPECT_EQ(timeline.frameAt(1.0), nullptr);
    for (double t : {10.0, 10.01, 10.02, 10.03}) {
        session::BodyFrame frame;
        frame.timeS = t;
        timeline.frames.push_back(frame);
    }
    EXPECT_DOUBLE_EQ(timeline.startS(), 10.0);
    EXPECT_DOUBLE_EQ(timeline.endS(), 10.03);
    EXPECT_EQ(timeline.frameIndexAt(0.0), 0u);    // before the start: the first frame
    EXPECT_EQ(timeline.frameIndexAt(10.0), 0u);   // exactly on a frame
    EXPECT_EQ(timeline.frameIndexAt(10.015), 1u); // between frames: the earlier one
    EXPECT_EQ(timeline.frameIndexAt(99.0), 3u);   // after the end: the last frame
    EXPECT_DOUBLE_EQ(timeline.frameAt(10.029)->timeS, 10.02);
}

namespace {

/// Every channel's stored series of the session, by channel.
std::array<storage::AngleSeries, motion::kAngleChannelCount> storedSeries(storage::Database& db,
                                                                          std::int64_t id) {
    std::array<storage::AngleSeries, motion::kAngleChannelCount> out;
    for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
        auto series = db.recordings().angleSeries(
            id, QString::fromLatin1(info.name.data(), qsizetype(info.name.size())));
        EXPECT_TRUE(series.has_value()) << series.error().message;
        if (series) {
            out[motion::index(info.channel)] = std::move(*series);
        }
    }
    return out;
}

/// Bitwise equality of two series of doubles (NaN equals NaN of the same bits).
bool bitIdentical(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

} // namespace

TEST(SessionPlayback, SmoothingTheStartChangesNothingAfterTheSettleTime) {
    const auto recording = simulatedRecording(8.0);
    // Without the hinge heading correction, whose window (4 s) would carry what the start's
    // orientations were past the settle time: this test is about the smoothing alone.
    session::PipelineSettings settings;
    settings.hingeHeadingCorrection = false;
    const auto live = liveAngles(recording, 1.70, settings);
    session::PlaybackOptions options;
    options.subjectHeightM = 1.70;
    options.pipeline = settings;
    auto timeline = session::playRecording(recording, options);
    ASSERT_TRUE(timeline.has_value()) << timeline.error().message;
    ASSERT_EQ(timeline->frames.size(), live.size());
    const double t0 = recording.samples.front().sample.timeS;
    std::size_t compared = 0;
    // Tolerance 0: from the settle time on the offline mode takes the forward (causal) pass's
    // orientations unchanged, through the same framing.
    EXPECT_EQ(maxAngleDifferenceRad(*timeline, live, &compared, t0 + motion::kFilterSettleS), 0.0);
    EXPECT_GT(compared, live.size() / 2);
}

TEST_F(StoredPlaybackTest, TheStoredResultAgreesWithTheLiveCurveAfterTheSettleTime) {
    const auto recording = simulatedRecording(20.0);
    const auto live = liveAngles(recording, 1.70);
    const std::int64_t id = store(recording, {}, live);
    ASSERT_GT(id, 0);
    auto result = session::reprocessStoredSession(*m_db, id);
    ASSERT_TRUE(result.has_value()) << result.error().message;

    auto session = m_db->sessions().get(id);
    ASSERT_TRUE(session.has_value()) << session.error().message;
    ASSERT_TRUE(session->result.has_value());
    EXPECT_EQ(session->result->status, storage::StoredResultStatus::Stored);
    EXPECT_EQ(session->result->estimatorVersion, motion::kEstimatorVersion);
    EXPECT_EQ(session->result->frameCount, static_cast<std::int64_t>(result->timesS.size()));
    EXPECT_FALSE(session->summaries.empty());

    // The stored series (what Replay, Compare, the report and the exports read) against the live
    // pipeline's angles of the same samples, frame by frame at the same microsecond.
    const auto stored = storedSeries(*m_db, id);
    std::map<long long, const session::AngleFrame*> byMicros;
    for (const auto& sample : live) {
        byMicros[std::llround(sample.timeS * 1e6)] = &sample;
    }
    const double settledS = recording.samples.front().sample.timeS + motion::kFilterSettleS;
    double worstDeg = 0.0;
    std::size_t compared = 0;
    for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
        const storage::AngleSeries& series = stored[motion::index(info.channel)];
        for (std::size_t k = 0; k < series.timeS.size(); ++k) {
            const auto found = byMicros.find(std::llround(series.timeS[k] * 1e6));
            if (series.timeS[k] < settledS || found == byMicros.end()) {
                continue;
            }
            const double liveRad = found->second->anglesRad[motion::index(info.channel)];
            ASSERT_EQ(std::isfinite(liveRad), std::isfinite(series.valuesRad[k])) << info.name;
            if (std::isfinite(liveRad)) {
                worstDeg =
                    std::max(worstDeg, motion::radToDeg(std::abs(liveRad - series.valuesRad[k])));
                ++compared;
            }
        }
    }
    // The same comparison before the store's rounding: what the estimator itself computes from the
    // stored samples, against the live pipeline.
    double worstUnroundedDeg = 0.0;
    double worstStartDeg = 0.0; // in the settle time, where the backward pass takes over
    for (std::size_t k = 0; k < result->timesS.size(); ++k) {
        const auto found = byMicros.find(std::llround(result->timesS[k] * 1e6));
        if (found == byMicros.end()) {
            continue;
        }
        for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
            const double a = result->anglesRad[motion::index(info.channel)][k];
            const double b = found->second->anglesRad[motion::index(info.channel)];
            if (std::isfinite(a) && std::isfinite(b)) {
                double& worst = result->timesS[k] < settledS ? worstStartDeg : worstUnroundedDeg;
                worst = std::max(worst, motion::radToDeg(std::abs(a - b)));
            }
        }
    }
    std::printf("[ stored   ] before the store's rounding: worst %.2e deg after the settle time, "
                "%.3f deg within it\n",
                worstUnroundedDeg, worstStartDeg);
    EXPECT_GT(compared, live.size()); // several measured channels, most frames
    // The bound, 0.5 deg after the settle time. What is left: the store's 0.01 deg step
    // (at most half of it) and float32 sample values (docs/validation.md has the figure).
    EXPECT_LT(worstDeg, 0.5);
    std::printf("[ stored   ] %zu values compared after %.1f s, worst live-stored %.4f deg\n",
                compared, motion::kFilterSettleS, worstDeg);
}

TEST_F(StoredPlaybackTest, ProcessingTwiceGivesABitIdenticalResult) {
    const auto recording = simulatedRecording(6.0);
    const std::int64_t id = store(recording, {}, liveAngles(recording, 1.70));
    auto first = session::reprocessStoredSession(*m_db, id);
    ASSERT_TRUE(first.has_value()) << first.error().message;
    const auto storedFirst = storedSeries(*m_db, id);
    auto second = session::reprocessStoredSession(*m_db, id);
    ASSERT_TRUE(second.has_value()) << second.error().message;
    const auto storedSecond = storedSeries(*m_db, id);

    EXPECT_TRUE(bitIdentical(first->timesS, second->timesS));
    for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
        const std::size_t c = motion::index(info.channel);
        EXPECT_TRUE(bitIdentical(first->anglesRad[c], second->anglesRad[c])) << info.name;
        EXPECT_TRUE(bitIdentical(storedFirst[c].timeS, storedSecond[c].timeS)) << info.name;
        EXPECT_TRUE(bitIdentical(storedFirst[c].valuesRad, storedSecond[c].valuesRad)) << info.name;
        EXPECT_EQ(first->ranges[c].minRad, second->ranges[c].minRad) << info.name;
        EXPECT_EQ(first->ranges[c].maxRad, second->ranges[c].maxRad) << info.name;
        EXPECT_EQ(first->ranges[c].sampleCount, second->ranges[c].sampleCount) << info.name;
    }
}

TEST_F(StoredPlaybackTest, ReplayAndTheExportsShowTheStoredResult) {
    const auto recording = simulatedRecording(6.0);
    const std::int64_t id = store(recording, {}, liveAngles(recording, 1.70));
    ASSERT_TRUE(session::reprocessStoredSession(*m_db, id).has_value());
    const auto stored = storedSeries(*m_db, id);

    // Half the store's step of 0.01 deg, plus rounding of the degrees themselves: the store
    // rounds each value to that step; the replay computes the same unrounded values again.
    constexpr double kToleranceDeg = 0.005 + 1e-9;
    auto timeline = session::playStoredSession(*m_db, id);
    ASSERT_TRUE(timeline.has_value()) << timeline.error().message;
    auto motionExport = session::motionOfSession(*m_db, id, {});
    ASSERT_TRUE(motionExport.has_value()) << motionExport.error().message;
    auto anglesExport = session::storedAnglesOfSession(*m_db, id);
    ASSERT_TRUE(anglesExport.has_value()) << anglesExport.error().message;
    ASSERT_EQ(timeline->frames.size(), motionExport->frames.size());
    std::size_t measured = 0;
    for (const motion::AngleChannelInfo& info : motion::angleChannelTable()) {
        const std::size_t c = motion::index(info.channel);
        ASSERT_EQ(stored[c].timeS.size(), timeline->frames.size()) << info.name;
        for (std::size_t k = 0; k < timeline->frames.size(); ++k) {
            const double replayed = timeline->frames[k].anglesRad[c];
            const double storedRad = stored[c].valuesRad[k];
            EXPECT_NEAR(timeline->frames[k].timeS, stored[c].timeS[k], 1e-6);
            ASSERT_EQ(std::isfinite(replayed), std::isfinite(storedRad)) << info.name << " " << k;
            if (!std::isfinite(replayed)) {
                continue;
            }
            ++measured;
            EXPECT_LE(motion::radToDeg(std::abs(replayed - storedRad)), kToleranceDeg) << info.name;
            const double exported = motionExport->frames[k].anglesRad[c];
            EXPECT_LE(motion::radToDeg(std::abs(exported - storedRad)), kToleranceDeg) << info.name;
        }
        // The angles CSV export writes the stored series itself: equal, not close.
        if (!anglesExport->anglesRad[c].empty()) {
            EXPECT_TRUE(bitIdentical(anglesExport->anglesRad[c], stored[c].valuesRad)) << info.name;
        }
    }
    EXPECT_GT(measured, timeline->frames.size());
}

TEST_F(StoredPlaybackTest, AFailedProcessingKeepsTheRawSamplesAndMarksTheSummaryMissing) {
    const auto recording = simulatedRecording(4.0);
    const std::int64_t id = store(recording, {}, liveAngles(recording, 1.70));
    auto before = m_db->recordings().info(id);
    ASSERT_TRUE(before.has_value());
    session::StoredResultOptions options;
    options.playback.subjectHeightM = 4.0; // no body model for that: the processing fails
    auto result = session::reprocessStoredSession(*m_db, id, options);
    ASSERT_FALSE(result.has_value());
    EXPECT_NE(result.error().message.find("raw samples are kept"), std::string::npos)
        << result.error().message;

    auto session = m_db->sessions().get(id);
    ASSERT_TRUE(session.has_value());
    ASSERT_TRUE(session->result.has_value());
    EXPECT_EQ(session->result->status, storage::StoredResultStatus::Failed);
    EXPECT_FALSE(session->result->message.isEmpty());
    EXPECT_TRUE(session->summaries.empty());
    auto after = m_db->recordings().info(id);
    ASSERT_TRUE(after.has_value());
    ASSERT_EQ(after->size(), before->size());
    for (std::size_t n = 0; n < after->size(); ++n) {
        EXPECT_EQ((*after)[n].sampleCount, (*before)[n].sampleCount);
    }
    // Processed again with a valid height, the session gets its result.
    ASSERT_TRUE(session::reprocessStoredSession(*m_db, id).has_value());
    auto again = m_db->sessions().get(id);
    ASSERT_TRUE(again.has_value());
    ASSERT_TRUE(again->result.has_value());
    EXPECT_EQ(again->result->status, storage::StoredResultStatus::Stored);
    EXPECT_FALSE(again->summaries.empty());
}
