// Schema 3: the node setup remembered per patient. A schema 2 file migrates after a backup and
// keeps its data; a setup is stored, replaced, read back after reopening, refused whole when one
// entry is wrong, and goes with its patient.
#include "rehab/storage/database.h"
#include "test_backends.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace Qt::StringLiterals;

namespace {

using namespace rehab::storage;
using rehab::storage::testing::rawValue;
using rehab::storage::testing::runRawSql;

PatientRecord somePatient(const QString& clinicId) {
    PatientRecord p;
    p.clinicId = clinicId;
    p.displayName = u"Ada Example"_s;
    p.heightM = 1.68;
    return p;
}

std::vector<NodeSetupEntry> rightArm() {
    return {{2, u"sim-2"_s, u"thorax"_s},
            {5, u"sim-5"_s, u"upper_arm_r"_s},
            {7, u"sim-7"_s, u"forearm_r"_s},
            {9, u"sim-9"_s, u"hand_r"_s}};
}

TEST(NodeSetupStore, ASchema2FileMigratesToSchema3AfterABackup) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(u"v2.sqlite"_s);
    std::int64_t patientId = 0;
    {
        auto db = Database::open(file);
        ASSERT_TRUE(db.has_value()) << db.error().message;
        auto id = (*db)->patients().add(somePatient(u"P-V2"_s));
        ASSERT_TRUE(id.has_value()) << id.error().message;
        patientId = *id;
    }
    // Schema 2 is the current schema without the setups table (3), the results and anchors
    // tables (5) and the protocol tables (7): take them away again and mark the file 2.
    const ConnectionSettings settings = ConnectionSettings::sqlite(file);
    ASSERT_TRUE(runRawSql(
        settings, {u"DROP TABLE patient_node_setups"_s, u"DROP TABLE session_results"_s,
                   u"DROP TABLE session_heading_anchors"_s, u"DROP TABLE session_protocol_steps"_s,
                   u"DROP TABLE patient_protocols"_s, u"PRAGMA user_version = 2"_s}));

    auto db = Database::open(file);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    EXPECT_EQ((*db)->schemaVersion(), Database::currentSchemaVersion());
    const QString backup = (*db)->backupFilePath();
    ASSERT_FALSE(backup.isEmpty());
    EXPECT_TRUE(backup.startsWith(file + u".schema2-backup-"_s)) << backup.toStdString();
    const ConnectionSettings backupSettings = ConnectionSettings::sqlite(backup);
    EXPECT_EQ(rawValue(backupSettings, u"PRAGMA user_version"_s).toInt(), 2);
    EXPECT_EQ(rawValue(backupSettings, u"SELECT clinic_id FROM patients"_s).toString(), u"P-V2"_s);
    // The data is still there and the new table works.
    auto patient = (*db)->patients().get(patientId);
    ASSERT_TRUE(patient.has_value()) << patient.error().message;
    EXPECT_EQ(patient->clinicId, u"P-V2"_s);
    auto empty = (*db)->patients().nodeSetup(patientId);
    ASSERT_TRUE(empty.has_value()) << empty.error().message;
    EXPECT_TRUE(empty->empty());
    ASSERT_TRUE((*db)->patients().setNodeSetup(patientId, rightArm()));
    EXPECT_EQ((*db)->integrityCheck().value_or(QString()).toStdString(), "ok");
}

TEST(NodeSetupStore, TheSetupIsRememberedReplacedAndRefusedWhole) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(u"setups.sqlite"_s);
    std::int64_t ada = 0;
    std::int64_t bert = 0;
    {
        auto db = Database::open(file);
        ASSERT_TRUE(db.has_value()) << db.error().message;
        ada = *(*db)->patients().add(somePatient(u"P-1"_s));
        bert = *(*db)->patients().add(somePatient(u"P-2"_s));
        ASSERT_TRUE((*db)->patients().setNodeSetup(ada, rightArm()));
        ASSERT_TRUE(
            (*db)->patients().setNodeSetup(bert, {{101, u"WT901 (AA:BB)"_s, u"thigh_l"_s}}));
    }
    auto db = Database::open(file);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    auto restored = (*db)->patients().nodeSetup(ada);
    ASSERT_TRUE(restored.has_value()) << restored.error().message;
    EXPECT_EQ(*restored, rightArm());

    // A wrong entry refuses the whole setup and keeps the stored one.
    auto badSegment = rightArm();
    badSegment[1].segment = u"left_ear"_s;
    const auto refused = (*db)->patients().setNodeSetup(ada, badSegment);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("left_ear"), std::string::npos);
    auto twice = rightArm();
    twice[2].nodeKey = u"sim-5"_s;
    EXPECT_FALSE((*db)->patients().setNodeSetup(ada, twice));
    EXPECT_FALSE((*db)->patients().setNodeSetup(999, rightArm()));
    EXPECT_EQ(*(*db)->patients().nodeSetup(ada), rightArm());

    // Replaced by a smaller one; the other patient's is untouched.
    ASSERT_TRUE((*db)->patients().setNodeSetup(ada, {{7, u"sim-7"_s, u"forearm_r"_s}}));
    EXPECT_EQ((*db)->patients().nodeSetup(ada)->size(), 1U);
    EXPECT_EQ((*db)->patients().nodeSetup(bert)->front().nodeId, 101);

    // It goes with its patient.
    ASSERT_TRUE((*db)->patients().remove(ada));
    EXPECT_EQ(rawValue(ConnectionSettings::sqlite(file),
                       u"SELECT count(*) FROM patient_node_setups WHERE patient_id = %1"_s.arg(ada))
                  .toInt(),
              0);
}

} // namespace
