// RecordingService against a real SQLite file: a recording started and stopped through it stores
// the session record the capture page stored before (patient, kind, exercise key, source, rate,
// clinician, protocol), the node setup with each node's key (SessionController::nodeKeyOf, the
// one rule for node keys) and the id of the sensor calibration each node starts from, and at Stop
// the gyroscope bias tracked while recording as each node's newest calibration.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/body_model.h"
#include "rehab/session/recording_service.h"
#include "rehab/storage/database.h"
#include "simulated_suit_for_tests.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <gtest/gtest.h>

using namespace rehab;

namespace {

class RecordingServiceTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        m_path = m_dir.filePath(QStringLiteral("recording_service.sqlite"));
        auto db = storage::Database::open(m_path);
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_db = std::move(*db);
        m_db->setClinician(QStringLiteral("Dr. Recording Service"));
        storage::PatientRecord patient;
        patient.clinicId = QStringLiteral("P-REC");
        patient.displayName = QStringLiteral("Test Patient");
        patient.heightM = 1.75;
        const auto id = m_db->patients().add(patient);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        m_patientId = *id;
    }

    QTemporaryDir m_dir;
    QString m_path;
    std::unique_ptr<storage::Database> m_db;
    std::int64_t m_patientId = 0;
};

} // namespace

TEST_F(RecordingServiceTest, StoresTheSessionRecordNodeKeysAndCalibrationIds) {
    session::SessionController controller(test::fastSimulatedSuit(), 1.75);
    const auto nodes = controller.source().nodes();
    ASSERT_GE(nodes.size(), 2u);
    // A stored sensor calibration for the second node only: the session must name it for that node
    // and none for the others. Its magnetometer fit is not in the live pipeline, so the bias stored
    // at Stop must take it from the stored record.
    const QString calibratedKey =
        session::SessionController::nodeKeyOf(controller.source(), nodes[1].nodeId);
    motion::SensorCalibration stored;
    stored.nodeKey = calibratedKey.toStdString();
    stored.calibratedAtUnixMs = 1000;
    stored.mag.fitted = true;
    stored.mag.hardIronMicroT = Eigen::Vector3d(4.0, 5.0, 6.0);
    const auto calibrationId = m_db->calibrations().add(stored);
    ASSERT_TRUE(calibrationId.has_value()) << calibrationId.error().message;

    session::RecordingService service(controller, *m_db);
    QSignalSpy started(&service, &session::RecordingService::recordingStarted);
    QSignalSpy calibrationsStored(&service, &session::RecordingService::trackedCalibrationsStored);
    controller.start();
    ASSERT_TRUE(QTest::qWaitFor([&] { return controller.output()->angleEndIndex() > 100; }, 10000));

    session::RecordingRequest request;
    request.patientId = m_patientId;
    request.kind = storage::SessionKind::PostTreatment;
    request.protocol = {{QStringLiteral("elbow_r_flexion"), {}, {}},
                        {QStringLiteral("knee_r_flexion"), {}, {}}};
    const auto sessionId = service.start(request);
    ASSERT_TRUE(sessionId.has_value()) << sessionId.error().message;
    EXPECT_TRUE(controller.isRecording());
    ASSERT_EQ(started.count(), 1);
    EXPECT_EQ(started.at(0).at(0).toLongLong(), *sessionId);

    // Record until every node's bias has been tracked (the exercise starts at rest).
    const std::uint64_t startIndex = controller.output()->angleEndIndex();
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
            const auto current = controller.currentCalibrations();
            return controller.output()->angleEndIndex() > startIndex + 200 &&
                   std::any_of(current.begin(), current.end(), [&](const auto& c) {
                       return c.nodeKey == stored.nodeKey && c.gyro.estimated;
                   });
        },
        20000));
    const std::vector<storage::ProtocolStep> steps = {{QStringLiteral("elbow_r_flexion"), 0.0, 1.0},
                                                      {QStringLiteral("knee_r_flexion"), 1.0, {}}};
    const session::RecordingStopped stopped = service.stop(steps);
    EXPECT_TRUE(stopped.wasRecording);
    EXPECT_FALSE(controller.isRecording());
    EXPECT_EQ(stopped.summary.storedSessionId, *sessionId);
    EXPECT_FALSE(stopped.summary.storageError.has_value()) << stopped.summary.storageError->message;
    EXPECT_TRUE(stopped.calibrationFailures.isEmpty())
        << stopped.calibrationFailures.join(QStringLiteral("; ")).toStdString();
    EXPECT_EQ(calibrationsStored.count(), 1);
    controller.stop();

    const auto session = m_db->sessions().get(*sessionId);
    ASSERT_TRUE(session.has_value()) << session.error().message;
    EXPECT_EQ(session->patientId, m_patientId);
    EXPECT_EQ(session->kind, storage::SessionKind::PostTreatment);
    EXPECT_EQ(session->exercise, QStringLiteral("simulated_circuit"));
    EXPECT_TRUE(session->simulated);
    EXPECT_EQ(session->sourceDescription, controller.source().description());
    EXPECT_DOUBLE_EQ(session->sampleRateHz, controller.source().sampleRateHz());
    EXPECT_EQ(session->clinician, QStringLiteral("Dr. Recording Service"));
    EXPECT_GT(session->durationS, 0.0);

    ASSERT_EQ(session->nodes.size(), nodes.size());
    for (const auto& node : nodes) {
        const auto storedNode =
            std::find_if(session->nodes.begin(), session->nodes.end(),
                         [&](const storage::SessionNode& n) { return n.nodeId == node.nodeId; });
        ASSERT_NE(storedNode, session->nodes.end()) << "node " << node.nodeId;
        const QString key = session::SessionController::nodeKeyOf(controller.source(), node.nodeId);
        EXPECT_EQ(storedNode->nodeKey, key);
        const auto segment = motion::segmentName(node.segment);
        EXPECT_EQ(storedNode->segment,
                  QString::fromLatin1(segment.data(), qsizetype(segment.size())));
        if (key == calibratedKey) {
            ASSERT_TRUE(storedNode->calibrationId.has_value());
            EXPECT_EQ(*storedNode->calibrationId, *calibrationId);
        } else {
            EXPECT_FALSE(storedNode->calibrationId.has_value()) << key.toStdString();
        }
    }

    const auto protocol = m_db->sessions().protocol(*sessionId);
    ASSERT_TRUE(protocol.has_value()) << protocol.error().message;
    EXPECT_EQ(*protocol, steps);

    // The tracked bias is the node's newest calibration, the stored magnetometer fit kept.
    const auto latest = m_db->calibrations().latest(calibratedKey);
    ASSERT_TRUE(latest.has_value() && latest->has_value());
    EXPECT_NE((*latest)->id, *calibrationId);
    EXPECT_TRUE((*latest)->calibration.gyro.estimated);
    EXPECT_TRUE((*latest)->calibration.mag.fitted);
    EXPECT_TRUE((*latest)->calibration.mag.hardIronMicroT.isApprox(stored.mag.hardIronMicroT));
}

TEST_F(RecordingServiceTest, RefusesWithoutPatientOrDataAndStoresNothing) {
    session::SessionController controller(test::fastSimulatedSuit(), 1.75);
    session::RecordingService service(controller, *m_db);
    session::RecordingRequest request;
    request.patientId = m_patientId;
    // Not streaming yet: no data arrives.
    const auto withoutData = service.start(request);
    ASSERT_FALSE(withoutData.has_value());
    EXPECT_FALSE(withoutData.error().message.empty());
    EXPECT_FALSE(controller.isRecording());

    controller.start();
    ASSERT_TRUE(
        QTest::qWaitFor([&] { return controller.output()->latestFrame().has_value(); }, 10000));
    request.patientId = 0;
    const auto withoutPatient = service.start(request);
    ASSERT_FALSE(withoutPatient.has_value());
    EXPECT_FALSE(controller.isRecording());

    const auto sessions = m_db->sessions().ofPatient(m_patientId);
    ASSERT_TRUE(sessions.has_value()) << sessions.error().message;
    EXPECT_TRUE(sessions->empty());
    // Stop without a recording does nothing.
    EXPECT_FALSE(service.stop().wasRecording);
    controller.stop();
}
