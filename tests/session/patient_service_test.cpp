// PatientService against a real SQLite file: a patient's sessions are read on the service's worker
// thread (its own connection) and delivered on the asking thread, newest first, in the order
// asked, and never to an object that is gone; the quick single-row calls act on the window's
// connection and are audited as the repositories audit them.
#include "rehab/session/patient_service.h"
#include "rehab/storage/database.h"

#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <gtest/gtest.h>

using namespace rehab;

namespace {

/// The asynchronous reads of this test end within milliseconds; this only bounds a failure.
constexpr int kDeliveryTimeoutMs = 10000;

class PatientServiceTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        auto db = storage::Database::open(m_dir.filePath(QStringLiteral("patients.sqlite")));
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_db = std::move(*db);
        m_db->setClinician(QStringLiteral("Dr. Service"));
    }

    std::int64_t addPatient(const QString& clinicId, const QString& name) {
        session::PatientRecord p;
        p.clinicId = clinicId;
        p.displayName = name;
        p.heightM = 1.70;
        auto id = m_db->patients().add(p);
        EXPECT_TRUE(id.has_value()) << (id ? "" : id.error().message);
        return id.value_or(0);
    }

    std::int64_t addSession(std::int64_t patientId, const QDateTime& startUtc) {
        session::SessionRecord s;
        s.patientId = patientId;
        s.startedAtUtc = startUtc;
        s.durationS = 30.0;
        s.exercise = QStringLiteral("elbow_flexion");
        s.sourceDescription = QStringLiteral("Bluetooth nodes");
        s.sampleRateHz = 100.0;
        auto id = m_db->sessions().add(s);
        EXPECT_TRUE(id.has_value()) << (id ? "" : id.error().message);
        return id.value_or(0);
    }

    QTemporaryDir m_dir;
    std::unique_ptr<storage::Database> m_db;
};

} // namespace

TEST_F(PatientServiceTest, DeliversAPatientsSessionsNewestFirstOnTheAskingThread) {
    const std::int64_t patient = addPatient(QStringLiteral("P-1"), QStringLiteral("Ada"));
    const std::int64_t other = addPatient(QStringLiteral("P-2"), QStringLiteral("Ben"));
    const QDateTime day(QDate(2026, 3, 1), QTime(9, 0), Qt::UTC);
    const std::int64_t oldest = addSession(patient, day);
    const std::int64_t newest = addSession(patient, day.addDays(2));
    const std::int64_t middle = addSession(patient, day.addDays(1));
    addSession(other, day.addDays(3));

    session::PatientService service(*m_db);
    QObject receiver;
    std::vector<std::int64_t> ids;
    bool delivered = false;
    QThread* deliveredOn = nullptr;
    service.sessionsOf(patient, &receiver, [&](const session::PatientService::SessionsResult& r) {
        ASSERT_TRUE(r.has_value()) << r.error().message;
        for (const auto& s : *r) {
            ids.push_back(s.id);
        }
        deliveredOn = QThread::currentThread();
        delivered = true;
    });
    // Not before the event loop runs: the read is on the worker thread.
    EXPECT_FALSE(delivered);
    ASSERT_TRUE(QTest::qWaitFor([&] { return delivered; }, kDeliveryTimeoutMs));
    EXPECT_EQ(deliveredOn, QThread::currentThread());
    EXPECT_EQ(ids, (std::vector<std::int64_t>{newest, middle, oldest}));
}

TEST_F(PatientServiceTest, AnswersInTheOrderAskedAndNeverToAReceiverThatIsGone) {
    const std::int64_t first = addPatient(QStringLiteral("P-1"), QStringLiteral("Ada"));
    const std::int64_t second = addPatient(QStringLiteral("P-2"), QStringLiteral("Ben"));
    addSession(second, QDateTime(QDate(2026, 3, 1), QTime(9, 0), Qt::UTC));

    session::PatientService service(*m_db);
    QObject receiver;
    std::vector<std::pair<std::int64_t, std::size_t>> answers;
    int goneCalls = 0;
    {
        QObject gone;
        service.sessionsOf(first, &gone, [&](const auto&) { ++goneCalls; });
    }
    for (const std::int64_t id : {first, second, first}) {
        service.sessionsOf(id, &receiver, [&answers, id](const auto& r) {
            answers.emplace_back(id, r ? r->size() : 999u);
        });
    }
    ASSERT_TRUE(QTest::qWaitFor([&] { return answers.size() == 3; }, kDeliveryTimeoutMs));
    EXPECT_EQ(answers, (std::vector<std::pair<std::int64_t, std::size_t>>{
                           {first, 0u}, {second, 1u}, {first, 0u}}));
    EXPECT_EQ(goneCalls, 0);
}

TEST_F(PatientServiceTest, TheQuickCallsActOnTheStoreAndAreAudited) {
    session::PatientService service(*m_db);
    EXPECT_EQ(service.clinician(), QStringLiteral("Dr. Service"));
    session::PatientRecord p;
    p.clinicId = QStringLiteral("P-77");
    p.displayName = QStringLiteral("Cleo Example");
    p.heightM = 1.62;
    const auto id = service.add(p);
    ASSERT_TRUE(id.has_value()) << id.error().message;
    addPatient(QStringLiteral("P-78"), QStringLiteral("Dan Other"));
    EXPECT_EQ(service.findId(QStringLiteral("P-77")), *id);
    EXPECT_FALSE(service.findId(QStringLiteral("P-00")).has_value());
    // An empty search lists everyone; words find the matching patient only.
    ASSERT_EQ(service.patients().value_or(std::vector<session::PatientRecord>{}).size(), 2u);
    const auto found = service.patients(QStringLiteral("  Cleo "));
    ASSERT_TRUE(found.has_value()) << found.error().message;
    ASSERT_EQ(found->size(), 1u);
    EXPECT_EQ(found->front().id, *id);

    auto stored = service.patient(*id);
    ASSERT_TRUE(stored.has_value()) << stored.error().message;
    stored->displayName = QStringLiteral("Cleo Changed");
    ASSERT_TRUE(service.update(*stored).has_value());
    EXPECT_EQ(m_db->patients().get(*id)->displayName, QStringLiteral("Cleo Changed"));

    ASSERT_TRUE(service.setProtocol(*id, {QStringLiteral("elbow_r_flexion")}).has_value());
    EXPECT_EQ(service.protocol(*id).value_or(QStringList{}),
              QStringList{QStringLiteral("elbow_r_flexion")});

    const std::int64_t sessionId =
        addSession(*id, QDateTime(QDate(2026, 3, 1), QTime(9, 0), Qt::UTC));
    ASSERT_TRUE(service
                    .updateSessionDetails(sessionId, session::SessionKind::FollowUp,
                                          QStringLiteral("knee_flexion"), QStringLiteral("n"))
                    .has_value());
    EXPECT_EQ(m_db->sessions().get(sessionId)->kind, session::SessionKind::FollowUp);
    const auto preview = service.deletionPreview(*id);
    ASSERT_TRUE(preview.has_value()) << preview.error().message;
    EXPECT_EQ(preview->sessionCount, 1);
    ASSERT_TRUE(service.removeSession(sessionId).has_value());
    EXPECT_FALSE(m_db->sessions().get(sessionId).has_value());
    ASSERT_TRUE(service.remove(*id).has_value());
    EXPECT_FALSE(m_db->patients().get(*id).has_value());
    const auto audit = service.auditEntries(*id);
    ASSERT_TRUE(audit.has_value()) << audit.error().message;
    ASSERT_FALSE(audit->empty());
    EXPECT_EQ(audit->front().action, QStringLiteral("delete"));
    EXPECT_EQ(audit->front().clinician, QStringLiteral("Dr. Service"));
}
