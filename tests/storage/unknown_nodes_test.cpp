// Issue 18, item 6 in storage: a recording stores only the nodes of its session's setup; the
// others are counted per id in a table of fixed size, whatever number of ids arrives.
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"
#include "rehab/storage/unknown_nodes.h"

#include <QDateTime>
#include <QTemporaryDir>
#include <array>
#include <gtest/gtest.h>

namespace {

using namespace rehab::storage;
using rehab::motion::NodeId;

TEST(UnknownNodeTally, TracksAtMostSixteenIdsAndCountsTheRestTogether) {
    UnknownNodeTally tally;
    const std::array<NodeId, 2> allowed = {3, 1};
    tally.setAllowed(allowed);
    EXPECT_TRUE(tally.isAllowed(1));
    EXPECT_TRUE(tally.isAllowed(3));
    EXPECT_FALSE(tally.isAllowed(2));
    int told = 0;
    std::uint64_t refused = 0;
    // Every id a packet can carry that the setup does not hold, twice.
    for (int pass = 0; pass < 2; ++pass) {
        for (std::uint32_t id = 0; id <= 65535; ++id) {
            if (tally.isAllowed(static_cast<NodeId>(id)))
                continue;
            told += tally.note(static_cast<NodeId>(id)) ? 1 : 0;
            ++refused;
        }
    }
    EXPECT_EQ(told, static_cast<int>(UnknownNodeTally::kMaxTrackedIds) + 1);
    const auto entries = tally.entries();
    ASSERT_EQ(entries.size(), UnknownNodeTally::kMaxTrackedIds);
    EXPECT_EQ(entries.front().nodeId, 0);
    EXPECT_EQ(entries.front().sampleCount, 2u);
    EXPECT_EQ(entries[1].nodeId, 2); // 1 is allowed
    EXPECT_EQ(tally.refusedSampleCount(), refused);
    EXPECT_EQ(tally.untrackedSampleCount(), refused - 2 * UnknownNodeTally::kMaxTrackedIds);
    // A new setup starts counting afresh; an empty one takes every node.
    tally.setAllowed({});
    EXPECT_TRUE(tally.isAllowed(4711));
    EXPECT_TRUE(tally.entries().empty());
    EXPECT_EQ(tally.refusedSampleCount(), 0u);
}

TEST(UnknownNodeTally, TheRecordingWriterStoresOnlyTheNodesOfTheSetup) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(QStringLiteral("nodes.sqlite"));
    auto db = Database::open(file);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    PatientRecord patient;
    patient.clinicId = QStringLiteral("P-N");
    patient.displayName = QStringLiteral("Nils Node");
    patient.heightM = 1.8;
    const auto patientId = (*db)->patients().add(patient);
    ASSERT_TRUE(patientId.has_value()) << patientId.error().message;

    SessionRecord header;
    header.patientId = *patientId;
    header.startedAtUtc = QDateTime::currentDateTimeUtc();
    header.sampleRateHz = 100.0;
    for (const NodeId id : {NodeId{1}, NodeId{2}}) {
        SessionNode node;
        node.nodeId = id;
        node.nodeKey = QStringLiteral("node-%1").arg(id);
        node.segment = id == 1 ? QStringLiteral("upper_arm_r") : QStringLiteral("forearm_r");
        header.nodes.push_back(node);
    }
    RecordingWriter writer(ConnectionSettings::sqlite(file));
    const auto sessionId = writer.start(header);
    ASSERT_TRUE(sessionId.has_value()) << sessionId.error().message;
    std::vector<rehab::motion::NodeSample> samples;
    for (int i = 0; i < 100; ++i) {
        for (const NodeId id : {NodeId{1}, NodeId{2}, NodeId{4711}}) {
            rehab::motion::NodeSample s;
            s.nodeId = id;
            s.sample.timeS = i / 100.0;
            s.sample.accMPerS2 = {0.0, 0.0, 9.81};
            samples.push_back(s);
        }
    }
    writer.addSamples(samples);
    ASSERT_TRUE(writer.finish(1.0, {}).has_value()) << writer.errorMessage().toStdString();

    const auto stray = (*db)->recordings().rawSamples(*sessionId, 4711);
    ASSERT_TRUE(stray.has_value());
    EXPECT_TRUE(stray->empty());
    for (const NodeId id : {NodeId{1}, NodeId{2}}) {
        const auto stored = (*db)->recordings().rawSamples(*sessionId, id);
        ASSERT_TRUE(stored.has_value());
        EXPECT_EQ(stored->size(), 100u) << id;
    }
    const auto entries = writer.unknownNodes().entries();
    ASSERT_EQ(entries.size(), 1u);
    EXPECT_EQ(entries.front().nodeId, 4711);
    EXPECT_EQ(entries.front().sampleCount, 100u);
}

} // namespace
