// Reading a report's data from a real database (sessions stored through the RecordingWriter):
// the single-session and the comparison content, pseudonymisation, thinned curves, the trend,
// calibrations, and the refusals (unknown session, sessions of two patients, one session twice).
#include "rehab/reporting/report_document.h"
#include "rehab/session/report_data.h"
#include "report_fixture.h"
#include "report_pdf_support.h"

#include <QRegularExpression>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace rehab::session {
namespace {

using rehab::testing::FixtureSession;

class ReportDataTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        auto db = storage::Database::open(m_dir.filePath(QStringLiteral("report.sqlite")));
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_db = std::move(*db);
        auto patient = m_db->patients().add(testing::fixturePatient());
        ASSERT_TRUE(patient.has_value()) << patient.error().message;
        m_patientId = *patient;
        m_beforeId = store(QDateTime(QDate(2026, 10, 1), QTime(9, 0), Qt::UTC), 1.0,
                           storage::SessionKind::PreTreatment);
        m_afterId = store(QDateTime(QDate(2026, 11, 1), QTime(9, 0), Qt::UTC), 1.2,
                          storage::SessionKind::PostTreatment);
    }

    std::int64_t store(const QDateTime& start, double gain, storage::SessionKind kind,
                       std::int64_t patientId = 0) {
        FixtureSession s;
        s.startedAtUtc = start;
        s.durationS = 30.0;
        s.kind = kind;
        s.angles = testing::fixtureAngles(gain);
        s.markers = {{5.0, QStringLiteral("Annegret starts")}, {20.0, QStringLiteral("rest")}};
        auto id = testing::storeFixtureSession(*m_db, patientId ? patientId : m_patientId, s);
        EXPECT_TRUE(id.has_value()) << (id ? std::string() : id.error().message);
        return id ? *id : 0;
    }

    QTemporaryDir m_dir;
    std::unique_ptr<storage::Database> m_db;
    std::int64_t m_patientId = 0;
    std::int64_t m_beforeId = 0;
    std::int64_t m_afterId = 0;
};

TEST_F(ReportDataTest, SessionContentHasPatientAnglesSetupCurvesAndTrend) {
    ReportRequest request;
    request.sessionId = m_beforeId;
    request.clinicName = QStringLiteral("Physio am Markt");
    const auto content = assembleReportContent(*m_db, request);
    ASSERT_TRUE(content.has_value()) << content.error().message;
    EXPECT_FALSE(content->isComparison());
    EXPECT_EQ(content->patient.clinicId, QStringLiteral("P-4711"));
    EXPECT_EQ(content->patient.displayName, QStringLiteral("Annegret Beispielfrau"));
    EXPECT_EQ(content->patient.dateOfBirth, QDate(1961, 4, 23));
    EXPECT_EQ(content->clinicName, QStringLiteral("Physio am Markt"));
    const reporting::ReportSession& s = content->session;
    EXPECT_EQ(s.id, m_beforeId);
    EXPECT_TRUE(s.simulated);
    EXPECT_EQ(s.kindKey, QStringLiteral("pre-treatment"));
    ASSERT_EQ(s.angles.size(), 4u);
    // Channel table order: shoulder flexion and abduction, elbow, knee.
    EXPECT_EQ(s.angles[0].channelName(), "shoulder_r_flexion");
    EXPECT_EQ(s.angles[2].channelName(), "elbow_r_flexion");
    // The stored range (degrees, written as float32 in storage: 1e-4 deg is far below print
    // precision) and the elbow's normal range (AAOS: 0-150 deg).
    EXPECT_NEAR(s.angles[2].minDeg().value_or(0.0), 4.0, 1e-4);
    EXPECT_NEAR(s.angles[2].maxDeg().value_or(0.0), 104.0, 1e-4);
    ASSERT_TRUE(reporting::normalRangeDeg(s.angles[2]).has_value());
    EXPECT_NEAR(reporting::normalRangeDeg(s.angles[2])->second, 150.0, 1e-9);
    EXPECT_NEAR(s.angles[2].shareOfNormalRange().value_or(0.0), 100.0 / 150.0, 1e-4);
    ASSERT_EQ(s.nodes.size(), 5u);
    ASSERT_TRUE(s.nodes[0].calibration.has_value());
    EXPECT_TRUE(s.nodes[0].calibration->magFitted);
    EXPECT_NEAR(s.nodes[0].calibration->magCoveragePercent, 82.0, 1e-9);
    ASSERT_EQ(s.markers.size(), 2u);
    EXPECT_EQ(s.markers[0].label, QStringLiteral("Annegret starts"));
    // Curves of the four angles with the largest ranges, thinned to at most 1000 points that
    // keep the extremes (to the storage's float32 precision).
    ASSERT_EQ(s.curves.size(), 4u);
    EXPECT_EQ(s.curves[0].channel, QStringLiteral("elbow_r_flexion"));
    EXPECT_LE(s.curves[0].valuesDeg.size(), 1000u);
    EXPECT_NEAR(*std::max_element(s.curves[0].valuesDeg.begin(), s.curves[0].valuesDeg.end()),
                104.0, 1e-3);
    ASSERT_EQ(content->trends.size(), 4u);
    ASSERT_EQ(content->trends[0].points.size(), 2u);
    EXPECT_EQ(content->trends[0].points[0].sessionId, m_beforeId);
    EXPECT_NEAR(content->trends[0].points[1].rangeDeg, 120.0, 1e-3);
}

TEST_F(ReportDataTest, ComparisonPutsTheEarlierSessionFirst) {
    ReportRequest request;
    request.sessionId = m_afterId;
    request.compareSessionId = m_beforeId;
    const auto content = assembleReportContent(*m_db, request);
    ASSERT_TRUE(content.has_value()) << content.error().message;
    ASSERT_TRUE(content->isComparison());
    EXPECT_EQ(content->session.id, m_beforeId);
    EXPECT_EQ(content->after->id, m_afterId);
    EXPECT_EQ(content->after->curves.size(), 4u);
}

TEST_F(ReportDataTest, SessionsWithProtocolsAreReportedStepByStepAndAMissingStepIsNotPerformed) {
    // The fixture moves every angle through its whole range in each 10 s (periods 3-6 s). Before:
    // elbow, shoulder abduction and knee steps; after: elbow and shoulder abduction only.
    FixtureSession before;
    before.startedAtUtc = QDateTime(QDate(2026, 12, 1), QTime(9, 0), Qt::UTC);
    before.durationS = 30.0;
    before.angles = testing::fixtureAngles(1.0);
    before.protocol = {{QStringLiteral("elbow_r_flexion"), 0.0, 10.0},
                       {QStringLiteral("shoulder_r_abduction"), 10.0, 20.0},
                       {QStringLiteral("knee_r_flexion"), 20.0, 30.0}};
    FixtureSession after = before;
    after.startedAtUtc = before.startedAtUtc.addDays(7);
    after.kind = storage::SessionKind::PostTreatment;
    after.angles = testing::fixtureAngles(1.2);
    after.protocol.pop_back();
    const auto beforeId = testing::storeFixtureSession(*m_db, m_patientId, before);
    const auto afterId = testing::storeFixtureSession(*m_db, m_patientId, after);
    ASSERT_TRUE(beforeId && afterId);
    ReportRequest request;
    request.sessionId = *beforeId;
    request.compareSessionId = *afterId;
    const auto content = assembleReportContent(*m_db, request);
    ASSERT_TRUE(content.has_value()) << content.error().message;
    EXPECT_TRUE(content->byProtocolStep);
    // Each session's angles are its steps' movements, in step order: the shoulder flexion the
    // fixture also moves is in no protocol and not reported.
    std::vector<QString> channels;
    for (const auto& a : content->session.angles)
        channels.push_back(reporting::channelNameOf(a));
    EXPECT_EQ(channels, (std::vector<QString>{QStringLiteral("elbow_r_flexion"),
                                              QStringLiteral("shoulder_r_abduction"),
                                              QStringLiteral("knee_r_flexion")}));
    ASSERT_EQ(content->after->angles.size(), 2U);
    // The elbow's step range is its fixture range, 4-104 deg before and 4-124 deg after, to the
    // store's 0.01 deg steps (and the raised cosine's sampled peak, 0.01 deg at 100 Hz).
    EXPECT_NEAR(content->session.angles[0].rangeDeg(), 100.0, 0.02);
    EXPECT_NEAR(content->after->angles[0].rangeDeg(), 120.0, 0.02);

    // The PDF: the knee reads "not performed" after, with no change.
    const QString pdf = m_dir.filePath(QStringLiteral("protocol.pdf"));
    ASSERT_TRUE(reporting::ReportDocument(*content, reporting::ReportOptions{}).writePdf(pdf));
    const QString text = testing::pdfText(pdf).simplified();
    EXPECT_TRUE(text.contains(QStringLiteral("not performed"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("+20.0"))) << text.toStdString(); // the elbow's gain
}

TEST_F(ReportDataTest, PseudonymisedContentHasNoNameBirthDateNotesOrNameInMarkers) {
    ReportRequest request;
    request.sessionId = m_beforeId;
    request.pseudonymise = true;
    const auto content = assembleReportContent(*m_db, request);
    ASSERT_TRUE(content.has_value()) << content.error().message;
    EXPECT_TRUE(content->pseudonymised);
    EXPECT_TRUE(content->patient.displayName.isEmpty());
    EXPECT_FALSE(content->patient.dateOfBirth.isValid());
    EXPECT_TRUE(content->patient.diagnosis.isEmpty());
    EXPECT_TRUE(content->session.notes.isEmpty());
    // No free text at all: marker labels, exercise, clinician, source description.
    EXPECT_EQ(content->session.markers[0].label, QStringLiteral("marker"));
    EXPECT_TRUE(content->session.exercise.isEmpty());
    EXPECT_TRUE(content->session.clinician.isEmpty());
    EXPECT_TRUE(content->session.sourceDescription.isEmpty());
    // A random pseudonym of this report instead of the clinic id, another one the next time; the
    // session numbered within the report.
    EXPECT_TRUE(QRegularExpression(QStringLiteral("^PSN-[0-9A-Z]{16}$"))
                    .match(content->patient.clinicId)
                    .hasMatch())
        << content->patient.clinicId.toStdString();
    EXPECT_EQ(content->session.id, 1);
    const auto again = assembleReportContent(*m_db, request);
    ASSERT_TRUE(again.has_value());
    EXPECT_NE(again->patient.clinicId, content->patient.clinicId);
}

TEST_F(ReportDataTest, RefusesUnknownSessionsAndSessionsOfTwoPatients) {
    ReportRequest unknown;
    unknown.sessionId = 9999;
    EXPECT_FALSE(assembleReportContent(*m_db, unknown).has_value());

    auto other = m_db->patients().add(testing::fixturePatient(QStringLiteral("P-0002")));
    ASSERT_TRUE(other.has_value());
    const std::int64_t foreign = store(QDateTime(QDate(2026, 11, 5), QTime(9, 0), Qt::UTC), 1.0,
                                       storage::SessionKind::Baseline, *other);
    ReportRequest mixed;
    mixed.sessionId = m_beforeId;
    mixed.compareSessionId = foreign;
    const auto refused = assembleReportContent(*m_db, mixed);
    ASSERT_FALSE(refused.has_value());
    EXPECT_NE(refused.error().message.find("different patients"), std::string::npos);

    ReportRequest same;
    same.sessionId = m_beforeId;
    same.compareSessionId = m_beforeId;
    EXPECT_FALSE(assembleReportContent(*m_db, same).has_value());
}

TEST(ThinCurve, KeepsEveryBinsExtremesInTimeOrder) {
    std::vector<double> t;
    std::vector<double> v;
    for (int i = 0; i < 10000; ++i) {
        t.push_back(i * 0.01);
        v.push_back(i == 4321 ? 150.0 : (i == 777 ? -20.0 : 10.0));
    }
    const reporting::ReportCurve c = thinCurve(QStringLiteral("x"), t, v, 200);
    EXPECT_LE(c.timeS.size(), 200u);
    EXPECT_TRUE(std::is_sorted(c.timeS.begin(), c.timeS.end()));
    EXPECT_EQ(*std::max_element(c.valuesDeg.begin(), c.valuesDeg.end()), 150.0);
    EXPECT_EQ(*std::min_element(c.valuesDeg.begin(), c.valuesDeg.end()), -20.0);
}

} // namespace
} // namespace rehab::session
