// Tests of the range-of-motion CSV export: header, rows in degrees (parsed back), empty fields for
// unmeasured channels, and failures that leave nothing behind.
#include "rehab/motion/body_model.h"
#include "rehab/motion/joint_angles.h"
#include "rehab/motion/units.h"
#include "rehab/reporting/range_summary_csv.h"

#include <QDir>
#include <QFile>
#include <QStringList>
#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <vector>

using namespace Qt::StringLiterals;

namespace {

using rehab::motion::AngleChannel;
using rehab::motion::AngleSummary;
using rehab::motion::radToDeg;
using rehab::reporting::SummaryHeader;
using rehab::reporting::writeRangeSummaryCsv;

// Degrees are written with 3 decimals, so a parsed value is within half a unit of the last digit.
constexpr double kDegreesTolerance = 0.0005 + 1e-12;
// Percentages are written with 1 decimal.
constexpr double kPercentTolerance = 0.05 + 1e-12;

const QString kColumns = u"angle,min_deg,max_deg,range_deg,normal_min_deg,normal_max_deg,"
                         u"share_of_normal_pct,samples,out_of_range_samples"_s;

AngleSummary range(AngleChannel channel, std::int64_t samples, double minRad, double maxRad,
                   std::int64_t outOfRange) {
    AngleSummary summary = AngleSummary::of(channel);
    summary.sampleCount = samples;
    summary.minRad = minRad;
    summary.maxRad = maxRad;
    summary.outOfRangeCount = outOfRange;
    return summary;
}

SummaryHeader header(bool simulated) {
    SummaryHeader h;
    h.patientLabel = u"P-0001 Anna Example"_s;
    h.sessionStartUtc = QDateTime(QDate(2024, 5, 6), QTime(9, 30, 12, 345), Qt::UTC);
    h.exercise = u"Elbow flexion"_s;
    h.simulated = simulated;
    return h;
}

QStringList linesOf(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    QString text = QString::fromUtf8(file.readAll());
    EXPECT_TRUE(text.endsWith(u'\n'));
    text.chop(1);
    return text.split(u'\n');
}

class RangeSummaryCsvTest : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(m_dir.isValid()); }
    QTemporaryDir m_dir;
};

TEST_F(RangeSummaryCsvTest, WritesHeaderAndOneRowPerChannelInDegrees) {
    const QString path = m_dir.filePath(u"summary.csv"_s);
    const std::vector<AngleSummary> ranges = {
        range(AngleChannel::ElbowRFlexion, 3790, -0.0523598, 2.4434609527920614, 12),
        range(AngleChannel::KneeLFlexion, 0, 0.0, 0.0, 0),
        range(AngleChannel::AnkleLDorsiflexion, 120, -0.4, 0.2, 120),
    };
    auto written = writeRangeSummaryCsv(path, header(false), ranges);
    ASSERT_TRUE(written.has_value()) << written.error().message;

    const QStringList lines = linesOf(path);
    ASSERT_EQ(lines.size(), 6 + qsizetype(ranges.size()));
    EXPECT_EQ(lines[0], u"# rehabmotion-summary 1"_s);
    EXPECT_EQ(lines[1], u"# patient P-0001 Anna Example"_s);
    EXPECT_EQ(lines[2], u"# session_start_utc 2024-05-06T09:30:12.345Z"_s);
    EXPECT_EQ(lines[3], u"# exercise Elbow flexion"_s);
    EXPECT_EQ(lines[4], u"# data measured"_s);
    EXPECT_EQ(lines[5], kColumns);

    for (std::size_t i = 0; i < ranges.size(); ++i) {
        SCOPED_TRACE(i);
        const AngleSummary& r = ranges[i];
        const QStringList fields = lines[6 + qsizetype(i)].split(u',');
        ASSERT_EQ(fields.size(), 9);
        const auto& channel = rehab::motion::angleChannelInfo(*r.channel);
        const auto& joint = rehab::motion::jointInfo(channel.joint);
        EXPECT_EQ(fields[0].toStdString(), std::string(channel.name));
        EXPECT_NEAR(fields[4].toDouble(), radToDeg(joint.limitMinRad), kDegreesTolerance);
        EXPECT_NEAR(fields[5].toDouble(), radToDeg(joint.limitMaxRad), kDegreesTolerance);
        EXPECT_EQ(fields[7].toLongLong(), r.sampleCount);
        EXPECT_EQ(fields[8].toLongLong(), r.outOfRangeCount);
        if (r.sampleCount == 0) {
            for (const int k : {1, 2, 3, 6})
                EXPECT_TRUE(fields[k].isEmpty()) << k;
            continue;
        }
        bool ok = false;
        EXPECT_NEAR(fields[1].toDouble(&ok), radToDeg(r.minRad), kDegreesTolerance);
        EXPECT_TRUE(ok);
        EXPECT_NEAR(fields[2].toDouble(&ok), radToDeg(r.maxRad), kDegreesTolerance);
        EXPECT_TRUE(ok);
        EXPECT_NEAR(fields[3].toDouble(&ok), radToDeg(r.rangeRad()), kDegreesTolerance);
        EXPECT_TRUE(ok);
        EXPECT_NEAR(fields[6].toDouble(&ok), 100.0 * r.shareOfNormalRange().value_or(0.0),
                    kPercentTolerance);
        EXPECT_TRUE(ok);
        // Exactly three decimals, so columns line up for a reader.
        EXPECT_EQ(fields[1].section(u'.', 1).size(), 3);
        EXPECT_EQ(fields[6].section(u'.', 1).size(), 1);
    }
}

TEST_F(RangeSummaryCsvTest, MarksSimulatedDataAndKeepsHeaderValuesOnOneLine) {
    const QString path = m_dir.filePath(u"simulated.csv"_s);
    SummaryHeader h = header(true);
    h.exercise = u"Elbow\nflexion\r\nslow"_s;
    auto written = writeRangeSummaryCsv(path, h, {});
    ASSERT_TRUE(written.has_value()) << written.error().message;
    const QStringList lines = linesOf(path);
    ASSERT_EQ(lines.size(), 6);
    EXPECT_TRUE(lines[3].startsWith(u"# exercise Elbow flexion"_s)) << lines[3].toStdString();
    EXPECT_EQ(lines[4], u"# data simulated"_s);
    EXPECT_EQ(lines[5], kColumns);
}

TEST_F(RangeSummaryCsvTest, ReplacesAnExistingFile) {
    const QString path = m_dir.filePath(u"again.csv"_s);
    const std::vector<AngleSummary> two = {range(AngleChannel::ElbowLFlexion, 5, 0.0, 1.0, 0),
                                           range(AngleChannel::ElbowRFlexion, 5, 0.0, 1.0, 0)};
    ASSERT_TRUE(writeRangeSummaryCsv(path, header(false), two).has_value());
    ASSERT_TRUE(writeRangeSummaryCsv(path, header(false), std::span(two).first(1)).has_value());
    EXPECT_EQ(linesOf(path).size(), 7);
    EXPECT_EQ(QDir(m_dir.path()).entryList(QDir::Files), QStringList{u"again.csv"_s});
}

TEST_F(RangeSummaryCsvTest, FailsInAMissingFolderAndWritesNothing) {
    const QString folder = m_dir.filePath(u"missing"_s);
    const QString path = folder + u"/summary.csv"_s;
    auto written = writeRangeSummaryCsv(path, header(false), {});
    ASSERT_FALSE(written.has_value());
    EXPECT_NE(written.error().message.find(path.toStdString()), std::string::npos);
    EXPECT_FALSE(QFileInfo::exists(folder));
    EXPECT_TRUE(QDir(m_dir.path()).isEmpty());
}

TEST_F(RangeSummaryCsvTest, FailsWhenThePathIsAFolderAndWritesNothing) {
    const QString path = m_dir.filePath(u"folder.csv"_s);
    ASSERT_TRUE(QDir().mkpath(path));
    auto written = writeRangeSummaryCsv(path, header(false), {});
    ASSERT_FALSE(written.has_value());
    EXPECT_NE(written.error().message.find(path.toStdString()), std::string::npos);
    EXPECT_TRUE(QFileInfo(path).isDir());
    EXPECT_EQ(QDir(m_dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot),
              QStringList{u"folder.csv"_s});
    EXPECT_TRUE(QDir(path).isEmpty());
}

} // namespace
