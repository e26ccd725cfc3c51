// ComparisonQueries against a real SQLite file: the curves and the trend that the Compare page
// draws are read on the patient service's worker thread and delivered on the asking thread, in
// the order asked, never to an object that is gone, and a read that fails arrives as an error.
// The truth of the curves is the function the test wrote through the recording writer (a
// goniometer-like sine of known amplitude), not the query code.
#include "rehab/motion/units.h"
#include "rehab/session/comparison_queries.h"
#include "rehab/session/patient_service.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"

#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace rehab;
using motion::AngleChannel;

namespace {

/// The asynchronous reads of this test end within milliseconds; this only bounds a failure.
constexpr int kCurveDeliveryTimeoutMs = 10000;
constexpr double kCompareRateHz = 100.0;
constexpr double kCompareDurationS = 10.0;
/// Angles are stored in whole steps of 0.01 deg (docs/data-model.md, angle_chunks): a read-back
/// value lies within half a step of the value written.
constexpr double kCompareStoredAngleToleranceRad = 0.005 * std::numbers::pi / 180.0 + 1e-9;

/// The elbow's flexion written into a session: 0 to amplitude and back every 4 s.
double comparedElbowRad(double timeS, double amplitudeDeg) {
    return motion::degToRad(0.5 * amplitudeDeg *
                            (1.0 - std::cos(2.0 * std::numbers::pi * timeS / 4.0)));
}

class ComparisonQueriesTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        auto db = storage::Database::open(m_dir.filePath(QStringLiteral("compare.sqlite")));
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_db = std::move(*db);
        m_db->setClinician(QStringLiteral("Dr. Compare"));
        session::PatientRecord p;
        p.clinicId = QStringLiteral("C-1");
        p.displayName = QStringLiteral("Cora");
        p.heightM = 1.70;
        auto id = m_db->patients().add(p);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        m_patientId = *id;
    }

    /// A 10 s session at 100 Hz whose right elbow follows comparedElbowRad(t, amplitudeDeg).
    std::int64_t recordSession(storage::SessionKind kind, int day, double amplitudeDeg) {
        storage::SessionRecord header;
        header.patientId = m_patientId;
        header.startedAtUtc = QDateTime(QDate(2026, 5, day), QTime(9, 0), Qt::UTC);
        header.kind = kind;
        header.exercise = QStringLiteral("elbow_flexion");
        header.sourceDescription = QStringLiteral("Bluetooth nodes");
        header.sampleRateHz = kCompareRateHz;
        storage::RecordingWriter writer(m_db->settings());
        auto id = writer.start(header);
        EXPECT_TRUE(id.has_value()) << (id ? "" : id.error().message);
        if (!id) {
            return 0;
        }
        std::vector<motion::AngleFrame> frames;
        const int count = static_cast<int>(kCompareDurationS * kCompareRateHz);
        for (int i = 0; i < count; ++i) {
            motion::AngleFrame frame;
            frame.timeS = i / kCompareRateHz;
            frame.anglesRad.fill(std::numeric_limits<double>::quiet_NaN());
            frame.anglesRad[motion::index(AngleChannel::ElbowRFlexion)] =
                comparedElbowRad(frame.timeS, amplitudeDeg);
            frames.push_back(frame);
        }
        writer.addAngleFrames(frames);
        auto finished = writer.finish(kCompareDurationS, {});
        EXPECT_TRUE(finished.has_value()) << (finished ? "" : finished.error().message);
        return *id;
    }

    QTemporaryDir m_dir;
    std::unique_ptr<storage::Database> m_db;
    std::int64_t m_patientId = 0;
};

session::CurveRequest wholeCurve(std::int64_t sessionId) {
    session::CurveRequest request;
    request.sessionId = sessionId;
    request.channel = QStringLiteral("elbow_r_flexion");
    return request;
}

} // namespace

TEST_F(ComparisonQueriesTest, CurvesAreReadOffTheAskingThreadAndDeliveredOnItInTheOrderAsked) {
    const std::int64_t before = recordSession(storage::SessionKind::PreTreatment, 1, 90.0);
    const std::int64_t after = recordSession(storage::SessionKind::PostTreatment, 8, 120.0);
    ASSERT_TRUE(before > 0 && after > 0);

    session::PatientService service(*m_db);
    const session::ComparisonQueries queries(*m_db, service);
    session::CurveRequest step = wholeCurve(before);
    step.windowed = true;
    step.fromS = 1.0;
    step.toS = 3.0;
    QObject receiver;
    bool delivered = false;
    QThread* deliveredOn = nullptr;
    std::vector<storage::AngleSeries> curves;
    queries.curves({wholeCurve(after), step}, &receiver,
                   [&](const session::ComparisonQueries::CurvesResult& r) {
                       ASSERT_TRUE(r.has_value()) << r.error().message;
                       curves = *r;
                       deliveredOn = QThread::currentThread();
                       delivered = true;
                   });
    EXPECT_FALSE(delivered); // not inside the call: the reading is queued to the worker
    ASSERT_TRUE(QTest::qWaitFor([&] { return delivered; }, kCurveDeliveryTimeoutMs));
    EXPECT_EQ(deliveredOn, QThread::currentThread());
    ASSERT_EQ(curves.size(), 2U);

    // The session after, whole: every frame written, at its time, with its value.
    const storage::AngleSeries& afterCurve = curves[0];
    ASSERT_EQ(afterCurve.timeS.size(),
              static_cast<std::size_t>(kCompareDurationS * kCompareRateHz));
    ASSERT_EQ(afterCurve.valuesRad.size(), afterCurve.timeS.size());
    for (std::size_t i = 0; i < afterCurve.timeS.size(); i += 37) {
        EXPECT_NEAR(afterCurve.timeS[i], static_cast<double>(i) / kCompareRateHz, 1e-6);
        EXPECT_NEAR(afterCurve.valuesRad[i], comparedElbowRad(afterCurve.timeS[i], 120.0),
                    kCompareStoredAngleToleranceRad);
    }
    // The session before, from 1 to 3 s of its clock, on the window's own clock.
    const storage::AngleSeries& stepCurve = curves[1];
    ASSERT_GE(stepCurve.timeS.size(), 199U);
    ASSERT_LE(stepCurve.timeS.size(), 201U);
    EXPECT_NEAR(stepCurve.timeS.front(), 0.0, 0.011);
    for (std::size_t i = 0; i < stepCurve.timeS.size(); ++i) {
        EXPECT_NEAR(stepCurve.valuesRad[i], comparedElbowRad(stepCurve.timeS[i] + 1.0, 90.0),
                    kCompareStoredAngleToleranceRad);
    }
}

TEST_F(ComparisonQueriesTest, ACurveThatCannotBeReadArrivesAsAnErrorAndAGoneReceiverGetsNothing) {
    const std::int64_t before = recordSession(storage::SessionKind::PreTreatment, 1, 90.0);
    ASSERT_GT(before, 0);
    session::PatientService service(*m_db);
    const session::ComparisonQueries queries(*m_db, service);

    bool goneCalled = false;
    {
        auto gone = std::make_unique<QObject>();
        queries.curves({wholeCurve(before)}, gone.get(),
                       [&](const session::ComparisonQueries::CurvesResult&) { goneCalled = true; });
    } // the asking object is gone before its answer comes

    QObject receiver;
    std::optional<session::ComparisonQueries::CurvesResult> missing;
    queries.curves({wholeCurve(before), wholeCurve(before + 1000)}, &receiver,
                   [&](const session::ComparisonQueries::CurvesResult& r) { missing = r; });
    ASSERT_TRUE(QTest::qWaitFor([&] { return missing.has_value(); }, kCurveDeliveryTimeoutMs));
    ASSERT_FALSE(missing->has_value());
    EXPECT_FALSE(missing->error().message.empty());
    // Served in order: the first job's answer was due before this one's, and was dropped.
    EXPECT_FALSE(goneCalled);
}

TEST_F(ComparisonQueriesTest, TheTrendIsReadOnTheWorkerAndAuditedForTheWindowsClinician) {
    const QDateTime day(QDate(2026, 6, 1), QTime(9, 0), Qt::UTC);
    std::vector<std::int64_t> ids;
    for (int i = 0; i < 3; ++i) {
        storage::SessionRecord s;
        s.patientId = m_patientId;
        s.startedAtUtc = day.addDays(i);
        s.durationS = 30.0;
        s.kind = storage::SessionKind::FollowUp;
        s.sourceDescription = QStringLiteral("Bluetooth nodes");
        s.sampleRateHz = kCompareRateHz;
        motion::AngleSummary elbow = motion::AngleSummary::of(AngleChannel::ElbowRFlexion);
        elbow.sampleCount = 3000;
        elbow.minRad = 0.0;
        elbow.maxRad = motion::degToRad(60.0 + 30.0 * i);
        s.ranges = {elbow};
        auto id = m_db->sessions().add(s);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        ids.push_back(*id);
    }
    session::PatientService service(*m_db);
    const session::ComparisonQueries queries(*m_db, service);
    QObject receiver;
    std::optional<session::ComparisonQueries::TrendResult> trend;
    queries.trend(m_patientId, QStringLiteral("elbow_r_flexion"), &receiver,
                  [&](const session::ComparisonQueries::TrendResult& r) { trend = r; });
    ASSERT_TRUE(QTest::qWaitFor([&] { return trend.has_value(); }, kCurveDeliveryTimeoutMs));
    ASSERT_TRUE(trend->has_value()) << trend->error().message;
    ASSERT_EQ((*trend)->size(), 3U);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ((**trend)[i].sessionId, ids[i]); // oldest first
        EXPECT_NEAR((**trend)[i].summary.rangeDeg(), 60.0 + 30.0 * static_cast<double>(i), 1e-3);
    }
    // The worker's own connection audits the view in the name of the window's clinician.
    auto audit = m_db->audit().entries(m_patientId);
    ASSERT_TRUE(audit.has_value()) << audit.error().message;
    const auto view = std::find_if(audit->begin(), audit->end(), [](const auto& e) {
        return e.action == QStringLiteral("view") && e.detail.contains(QStringLiteral("trend"));
    });
    ASSERT_NE(view, audit->end());
    EXPECT_EQ(view->clinician, QStringLiteral("Dr. Compare"));
}
