// The PDF report's renderer on content built in the test: the text poppler extracts (patient id,
// every angle name, the table's numbers), pages pdftoppm renders, pseudonymisation (also in the
// PDF metadata), Chinese text with an embedded CJK font, A4 and Letter, pagination with repeated
// table headers and the SIMULATED label on every page, a write failure that keeps the old file, and
// the left/right table with the unaffected side as the reference.
#include "rehab/reporting/report_document.h"
#include "rehab/reporting/report_text.h"
#include "report_pdf_support.h"

#include <QCoreApplication>
#include <QFile>
#include <QPainter>
#include <QTemporaryDir>
#include <QTranslator>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <set>

namespace rehab::reporting {
namespace {

using testing::pdfInfo;
using testing::pdfPageCount;
using testing::pdfText;

/// An angle as a session summarises it; its normal range and share follow from the channel's
/// published (AAOS) values, as in a report of a stored session.
AngleSummary angle(const QString& channel, double minDeg, double maxDeg) {
    AngleSummary a = AngleSummary::named(channel.toStdString());
    a.sampleCount = 6000;
    a.minRad = motion::degToRad(minDeg);
    a.maxRad = motion::degToRad(maxDeg);
    a.outOfRangeS = 0.0;
    return a;
}

ReportCurve curve(const QString& channel, double lo, double hi) {
    ReportCurve c;
    c.channel = channel;
    for (int i = 0; i <= 600; ++i) {
        c.timeS.push_back(i * 0.1);
        c.valuesDeg.push_back(lo + (hi - lo) * 0.5 * (1.0 - std::cos(i * 0.1 * 2.0 * M_PI / 4.0)));
    }
    return c;
}

ReportSession session(std::int64_t id, const QDateTime& start, double gain) {
    ReportSession s;
    s.id = id;
    s.startedAtUtc = start;
    s.durationS = 62.0;
    s.kindKey = QStringLiteral("pre-treatment");
    s.statusKey = QStringLiteral("complete");
    s.exercise = QStringLiteral("Elbow flexion");
    s.clinician = QStringLiteral("Dr. Weiss");
    s.sourceDescription = QStringLiteral("Simulated sensor suit (2 nodes)");
    s.simulated = true;
    s.sampleRateHz = 100.0;
    s.notes = QStringLiteral("Moved freely. Mild pain at the end of flexion.");
    ReportNode upper;
    upper.nodeId = 3;
    upper.nodeKey = QStringLiteral("sim-3");
    upper.segment = QStringLiteral("upper_arm_r");
    upper.postureCalibrated = true;
    ReportCalibration c;
    c.calibratedAtUtc = start.addSecs(-600);
    c.gyroEstimated = true;
    c.gyroBiasDegPerS = 0.17;
    c.magFitted = true;
    c.magResidualPercent = 1.4;
    c.magCoveragePercent = 82.0;
    upper.calibration = c;
    ReportNode fore;
    fore.nodeId = 4;
    fore.nodeKey = QStringLiteral("sim-4");
    fore.segment = QStringLiteral("forearm_r");
    s.nodes = {upper, fore};
    s.angles = {angle(QStringLiteral("shoulder_r_abduction"), 2.4, 2.4 + 70.0 * gain),
                angle(QStringLiteral("elbow_r_flexion"), 3.2, 3.2 + 100.0 * gain),
                angle(QStringLiteral("knee_r_flexion"), 1.5, 1.5 + 40.0 * gain)};
    s.markers = {{12.5, QStringLiteral("start of flexion")}, {40.0, QStringLiteral("rest")}};
    s.curves = {curve(QStringLiteral("elbow_r_flexion"), 3.2, 3.2 + 100.0 * gain)};
    return s;
}

ReportContent singleContent() {
    ReportContent c;
    c.clinicName = QStringLiteral("Physio am Markt");
    c.patient.clinicId = QStringLiteral("P-4711");
    c.patient.displayName = QStringLiteral("Annegret Beispielfrau");
    c.patient.dateOfBirth = QDate(1961, 4, 23);
    c.patient.sexKey = QStringLiteral("female");
    c.patient.heightM = 1.68;
    c.patient.affectedSideKey = QStringLiteral("right");
    c.patient.diagnosis = QStringLiteral("Frozen shoulder");
    c.session = session(7, QDateTime(QDate(2026, 11, 2), QTime(9, 30), Qt::UTC), 1.0);
    ReportTrend trend;
    trend.channel = QStringLiteral("elbow_r_flexion");
    trend.points = {{5, QDateTime(QDate(2026, 10, 1), QTime(9, 0), Qt::UTC), 80.0},
                    {6, QDateTime(QDate(2026, 10, 15), QTime(9, 0), Qt::UTC), 90.0},
                    {7, QDateTime(QDate(2026, 11, 2), QTime(9, 30), Qt::UTC), 100.0}};
    c.trends = {trend};
    return c;
}

ReportContent comparisonContent() {
    ReportContent c = singleContent();
    ReportSession after = session(9, QDateTime(QDate(2026, 12, 1), QTime(10, 0), Qt::UTC), 1.2);
    after.kindKey = QStringLiteral("post-treatment");
    c.after = after;
    return c;
}

ReportOptions options(PaperSize paper = PaperSize::A4,
                      const QString& language = QStringLiteral("en")) {
    ReportOptions o;
    o.paper = paper;
    o.language = language;
    o.printedAt = QDateTime(QDate(2026, 12, 15), QTime(8, 0), Qt::UTC);
    o.softwareVersion = QStringLiteral("9.8.7");
    return o;
}

class ReportDocumentTest : public ::testing::Test {
protected:
    // REHAB_KEEP_REPORTS=1 keeps the PDFs for a look (their folder is printed).
    void SetUp() override {
        if (qEnvironmentVariableIsSet("REHAB_KEEP_REPORTS")) {
            m_dir.setAutoRemove(false);
            std::printf("reports in %s\n", qPrintable(m_dir.path()));
        }
    }
    QString write(const ReportContent& content, const ReportOptions& o, const QString& name) {
        const QString path = m_dir.filePath(name);
        const ReportDocument document(content, o);
        const Result<void> written = document.writePdf(path);
        EXPECT_TRUE(written.has_value()) << (written ? std::string() : written.error().message);
        return path;
    }
    QTemporaryDir m_dir;
};

TEST_F(ReportDocumentTest, SessionReportHasThePatientEveryAngleAndTheTableNumbers) {
    const QString pdf = write(singleContent(), options(), QStringLiteral("session.pdf"));
    const QString text = pdfText(pdf);
    EXPECT_TRUE(text.contains(QStringLiteral("P-4711"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("Annegret Beispielfrau")));
    EXPECT_TRUE(text.contains(QStringLiteral("Physio am Markt")));
    for (const char* channel : {"shoulder_r_abduction", "elbow_r_flexion", "knee_r_flexion"})
        EXPECT_TRUE(text.contains(ReportText::angleName(QString::fromLatin1(channel)))) << channel;
    // Against the AAOS table (Norkin & White): elbow min 3.2, max 103.2, range 100.0, normal
    // 0-150, 67 % of it reached. Shoulder abduction: 2.4, 72.4, 70.0, no published adduction value
    // and so no share. Knee: 1.5, 41.5, 40.0, 0-135, 30 %.
    for (const char* number : {"3.2", "103.2", "100.0", "150", "67", "2.4", "72.4", "70.0", "1.5",
                               "41.5", "40.0", "135", "30"})
        EXPECT_TRUE(text.contains(QString::fromLatin1(number))) << number;
    EXPECT_TRUE(text.contains(QStringLiteral("Page 1 of")));
    EXPECT_TRUE(text.contains(QStringLiteral("RehabMotion 9.8.7")));
    EXPECT_TRUE(text.contains(QStringLiteral("start of flexion")));
    EXPECT_TRUE(text.contains(QStringLiteral("Mild pain at the end of flexion")));
    // Table cells wrap: compare with line breaks as spaces.
    const QString flat = text.simplified();
    EXPECT_TRUE(flat.contains(ReportText::segmentName(QStringLiteral("upper_arm_r"))));
    EXPECT_TRUE(flat.contains(QStringLiteral("1.4 % spread, 82 % coverage")));
}

TEST_F(ReportDocumentTest, ComparisonReportHasBeforeAfterAndChange) {
    const QString pdf = write(comparisonContent(), options(), QStringLiteral("comparison.pdf"));
    const QString text = pdfText(pdf);
    EXPECT_TRUE(text.contains(QStringLiteral("Before and after comparison")));
    // Elbow: before 100.0, after 120.0 (max 123.2), change +20.0 = +20 %.
    for (const char* number :
         {"100.0", "120.0", "123.2", "+20.0", "+20", "84.0", "+14.0", "48.0", "+8.0"})
        EXPECT_TRUE(text.contains(QString::fromLatin1(number))) << number;
    for (const char* channel : {"shoulder_r_abduction", "elbow_r_flexion", "knee_r_flexion"})
        EXPECT_TRUE(text.contains(ReportText::angleName(QString::fromLatin1(channel))));
    EXPECT_TRUE(text.contains(QStringLiteral("session 7")));
    EXPECT_TRUE(text.contains(QStringLiteral("session 9")));
}

TEST_F(ReportDocumentTest, AnAngleHeldStillInOneSessionIsNotPerformedThereWithNoChange) {
    // The knee moved 40 deg before and 0.3 deg after (under the 5 deg of a still joint): without
    // a protocol, "-99 %" would compare a movement with none.
    ReportContent c = comparisonContent();
    for (AngleSummary& a : c.after->angles) {
        if (a.channelName() == "knee_r_flexion")
            a.maxRad = a.minRad + motion::degToRad(0.3);
    }
    const QString text = pdfText(write(c, options(), QStringLiteral("still.pdf"))).simplified();
    EXPECT_TRUE(text.contains(QStringLiteral("not performed"))) << text.toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("-39.7"))) << text.toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("-99"))) << text.toStdString();
    // The angles moved in both keep their change.
    EXPECT_TRUE(text.contains(QStringLiteral("+20.0"))) << text.toStdString();
}

TEST_F(ReportDocumentTest, AnAngleMeasuredAfterOnlyIsNotPerformedBeforeAndNotInTheHeadline) {
    // The right wrist moved 60 deg in the session after and was not measured before: the table
    // says "not performed" for before, and the headline (changes only) leaves it out.
    ReportContent c = comparisonContent();
    c.after->angles.push_back(angle(QStringLiteral("wrist_r_flexion"), 0.0, 60.0));
    const QString text =
        pdfText(write(c, options(), QStringLiteral("after-only.pdf"))).simplified();
    const qsizetype table = text.indexOf(QStringLiteral("Range of motion, before and after"));
    ASSERT_GE(table, 0) << text.toStdString();
    const qsizetype wrist = text.indexOf(QStringLiteral("Right wrist flexion"));
    ASSERT_GE(wrist, 0) << text.toStdString();
    EXPECT_GT(wrist, table) << "in the headline: " << text.left(table).toStdString();
    EXPECT_TRUE(text.mid(wrist, 120).contains(QStringLiteral("not performed")))
        << text.mid(wrist, 120).toStdString();
    // The elbow, moved in both, is still the headline's first line.
    EXPECT_LT(text.indexOf(QStringLiteral("Right elbow flexion")), table);
}

TEST_F(ReportDocumentTest, AnglesHeldStillInBothSessionsAreNamedUnderTheTableNotListed) {
    // The right wrist 1 -> 3 deg and the left ankle 0.5 -> 0.8 deg: under the 5 deg of a still
    // joint in both sessions. They get no row of the before/after table (its rows would read
    // 1.0 -> 3.0, "+2.0"), and are named once, under it.
    ReportContent c = comparisonContent();
    c.session.angles.push_back(angle(QStringLiteral("wrist_r_flexion"), 0.0, 1.0));
    c.after->angles.push_back(angle(QStringLiteral("wrist_r_flexion"), 0.0, 3.0));
    c.session.angles.push_back(angle(QStringLiteral("ankle_l_dorsiflexion"), 0.0, 0.5));
    c.after->angles.push_back(angle(QStringLiteral("ankle_l_dorsiflexion"), 0.0, 0.8));
    const QString text = pdfText(write(c, options(), QStringLiteral("unmoved.pdf"))).simplified();
    const QString note = QStringLiteral("Not moved in either session (range under 5°): ");
    const qsizetype at = text.indexOf(note);
    ASSERT_GE(at, 0) << text.toStdString();
    const QString named = text.mid(at + note.size(), 80);
    EXPECT_TRUE(named.contains(QStringLiteral("Right wrist flexion"))) << named.toStdString();
    EXPECT_TRUE(named.contains(QStringLiteral("Left ankle dorsiflexion"))) << named.toStdString();
    // Named there only: the wrist has no row (its name appears once in the whole report).
    EXPECT_EQ(text.count(QStringLiteral("Right wrist flexion")), 1) << text.toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("+2.0"))) << text.toStdString();
    // The angles moved in both keep their rows and change.
    EXPECT_TRUE(text.contains(QStringLiteral("+20.0"))) << text.toStdString();
}

TEST_F(ReportDocumentTest, EveryPageRendersWithInkAndIsLabelledSimulated) {
    const QString pdf = write(comparisonContent(), options(), QStringLiteral("pages.pdf"));
    const int pages = pdfPageCount(pdf);
    ASSERT_GE(pages, 2);
    QTemporaryDir images;
    const std::vector<QImage> rendered = testing::renderPages(pdf, images.path());
    ASSERT_EQ(static_cast<int>(rendered.size()), pages);
    for (int i = 0; i < pages; ++i) {
        // A page of text and charts inks well over 0.5 % of its pixels; a blank one none.
        EXPECT_GT(testing::inkShare(rendered[static_cast<std::size_t>(i)]), 0.005)
            << "page " << i + 1;
        const QString text = pdfText(pdf, i + 1);
        EXPECT_TRUE(text.contains(QStringLiteral("SIMULATED DATA"))) << "page " << i + 1;
        EXPECT_TRUE(text.contains(QStringLiteral("Page %1 of %2").arg(i + 1).arg(pages)));
        EXPECT_TRUE(text.contains(QStringLiteral("P-4711")));
    }
}

TEST_F(ReportDocumentTest, MeasuredSessionsAreNotLabelledSimulated) {
    ReportContent c = singleContent();
    c.session.simulated = false;
    const QString text = pdfText(write(c, options(), QStringLiteral("measured.pdf")));
    EXPECT_FALSE(text.contains(QStringLiteral("SIMULATED")));
    EXPECT_TRUE(text.contains(QStringLiteral("Measured")));
}

TEST_F(ReportDocumentTest, PseudonymisedReportHasNoNameOrBirthDateAnywhere) {
    ReportContent c = comparisonContent();
    c.pseudonymised = true;
    c.patient.displayName.clear();
    c.patient.dateOfBirth = QDate();
    c.patient.diagnosis.clear();
    const QString pdf = write(c, options(), QStringLiteral("pseudonymised.pdf"));
    const QString text = pdfText(pdf);
    EXPECT_TRUE(text.contains(QStringLiteral("P-4711")));
    EXPECT_TRUE(text.contains(QStringLiteral("Pseudonymised report")));
    const QString info = pdfInfo(pdf);
    QFile file(pdf);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.readAll();
    for (const QString& secret :
         {QStringLiteral("Annegret"), QStringLiteral("Beispielfrau"), QStringLiteral("1961"),
          QStringLiteral("4/23/61"), QStringLiteral("Frozen shoulder")}) {
        EXPECT_FALSE(text.contains(secret, Qt::CaseInsensitive)) << secret.toStdString();
        EXPECT_FALSE(info.contains(secret, Qt::CaseInsensitive)) << secret.toStdString();
        EXPECT_FALSE(bytes.contains(secret.toUtf8())) << secret.toStdString();
    }
    // The notes may name the patient: withheld, not printed.
    EXPECT_FALSE(text.contains(QStringLiteral("Mild pain")));
    EXPECT_TRUE(info.contains(QStringLiteral("P-4711"))) << info.toStdString();
}

TEST_F(ReportDocumentTest, IdentifiedReportTitleLeavesTheNameOutOfTheMetadata) {
    const QString info = pdfInfo(write(singleContent(), options(), QStringLiteral("meta.pdf")));
    EXPECT_TRUE(info.contains(QStringLiteral("Title:")));
    EXPECT_FALSE(info.contains(QStringLiteral("Beispielfrau")));
    EXPECT_TRUE(info.contains(QStringLiteral("RehabMotion 9.8.7")));
}

TEST_F(ReportDocumentTest, LetterAndA4PageSizes) {
    EXPECT_TRUE(pdfInfo(write(singleContent(), options(PaperSize::A4), QStringLiteral("a4.pdf")))
                    .contains(QStringLiteral("595 x 842 pts (A4)")));
    EXPECT_TRUE(
        pdfInfo(write(singleContent(), options(PaperSize::Letter), QStringLiteral("letter.pdf")))
            .contains(QStringLiteral("612 x 792 pts (letter)")));
}

// Translates a few of the report's strings into Chinese: the renderer's use of the installed
// translator, independent of the .ts files (which the lead merges).
class ChineseTranslator : public QTranslator {
public:
    bool isEmpty() const override { return false; }
    QString translate(const char* context, const char* source, const char* disambiguation,
                      int n) const override {
        (void)disambiguation;
        (void)n;
        if (QByteArray(context) != "rehab::reporting::ReportText")
            return {};
        const QByteArray s(source);
        if (s == "Patient ID")
            return QStringLiteral("患者编号");
        if (s == "Right elbow flexion")
            return QStringLiteral("右肘屈曲");
        if (s == "Range of motion report")
            return QStringLiteral("关节活动度报告");
        if (s == "Page %1 of %2")
            return QStringLiteral("第 %1 页，共 %2 页");
        return {};
    }
};

TEST_F(ReportDocumentTest, ChineseReportRendersWithAnEmbeddedCjkFont) {
    ChineseTranslator translator;
    QCoreApplication::installTranslator(&translator);
    ReportContent c = singleContent();
    c.patient.displayName = QStringLiteral("王小明");
    c.session.notes = QStringLiteral("肩关节活动受限，右侧。");
    const QString pdf =
        write(c, options(PaperSize::A4, QStringLiteral("zh_CN")), QStringLiteral("zh.pdf"));
    QCoreApplication::removeTranslator(&translator);
    const QString text = pdfText(pdf);
    for (const QString& expected :
         {QStringLiteral("王小明"), QStringLiteral("患者编号"), QStringLiteral("右肘屈曲"),
          QStringLiteral("关节活动度报告"), QStringLiteral("肩关节活动受限")}) {
        const QString normalised = expected.normalized(QString::NormalizationForm_KC);
        EXPECT_TRUE(text.contains(normalised)) << expected.toStdString() << "\n"
                                               << text.toStdString();
    }
    // Not compared: the page line, whose 页 pdftotext returns as U+2EDA (CJK RADICAL C-SIMPLIFIED
    // LEAF), a radicals-supplement character that NFKC leaves alone (measured here).
    EXPECT_TRUE(text.contains(QStringLiteral("第 1")));
    // The digits of the table survive too (they come from the Latin font).
    EXPECT_TRUE(text.contains(QStringLiteral("103.2")));
    EXPECT_TRUE(text.contains(QStringLiteral("P-4711")));
    const QString fonts = testing::runTool(QStringLiteral("pdffonts"), {pdf}).out;
    EXPECT_TRUE(fonts.contains(QStringLiteral("NotoSansCJKsc"))) << fonts.toStdString();
    // Every font is embedded: the "emb" column says "yes" on each font line.
    for (const QString& line : fonts.split(u'\n').mid(2)) {
        if (!line.trimmed().isEmpty()) {
            EXPECT_TRUE(line.contains(QStringLiteral(" yes "))) << line.toStdString();
        }
    }
}

TEST_F(ReportDocumentTest, LongTablesSplitAcrossPagesWithTheirHeaderRepeated) {
    ReportContent c = singleContent();
    for (int i = 0; i < 150; ++i)
        c.session.markers.push_back(
            {60.0 + i, QStringLiteral("marker-%1").arg(i, 3, 10, QLatin1Char('0'))});
    const QString pdf = write(c, options(PaperSize::Letter), QStringLiteral("long.pdf"));
    const int pages = pdfPageCount(pdf);
    ASSERT_GE(pages, 3);
    int pagesWithMarkers = 0;
    for (int page = 1; page <= pages; ++page) {
        const QString text = pdfText(pdf, page);
        if (!text.contains(QStringLiteral("marker-")))
            continue;
        ++pagesWithMarkers;
        // The marker table's header row, on every page the table reaches.
        EXPECT_TRUE(text.contains(QStringLiteral("Marker"))) << "page " << page;
        EXPECT_TRUE(text.contains(QStringLiteral("Time (s)"))) << "page " << page;
    }
    EXPECT_GE(pagesWithMarkers, 2);
    const QString all = pdfText(pdf);
    EXPECT_TRUE(all.contains(QStringLiteral("marker-000")));
    EXPECT_TRUE(all.contains(QStringLiteral("marker-149")));
}

TEST_F(ReportDocumentTest, ClinicLogoIsOnEveryPage) {
    ReportContent c = comparisonContent();
    QImage logo(120, 60, QImage::Format_RGB32);
    logo.fill(QColor(0x2b, 0x6c, 0xb0));
    c.clinicLogo = logo;
    const QString pdf = write(c, options(), QStringLiteral("logo.pdf"));
    const int pages = pdfPageCount(pdf);
    // pdfimages -list: two header lines, then one line per image drawn, with its page number.
    const QStringList lines =
        testing::runTool(QStringLiteral("pdfimages"), {QStringLiteral("-list"), pdf})
            .out.split(u'\n', Qt::SkipEmptyParts)
            .mid(2);
    std::set<int> pagesWithImage;
    for (const QString& line : lines)
        pagesWithImage.insert(line.simplified().section(u' ', 0, 0).toInt());
    EXPECT_EQ(static_cast<int>(pagesWithImage.size()), pages);
}

TEST_F(ReportDocumentTest, GermanReportUsesGermanNumbers) {
    const QString text = pdfText(write(
        singleContent(), options(PaperSize::A4, QStringLiteral("de")), QStringLiteral("de.pdf")));
    // QLocale("de") writes a decimal comma: 103.2 deg is "103,2".
    EXPECT_TRUE(text.contains(QStringLiteral("103,2")));
    EXPECT_TRUE(text.contains(QStringLiteral("P-4711")));
}

TEST_F(ReportDocumentTest, PreviewImagesHaveThePageSize) {
    const ReportDocument document(singleContent(), options(PaperSize::A4));
    ASSERT_GE(document.pageCount(), 1);
    const QImage page = document.pageImage(0, 72.0);
    EXPECT_EQ(page.width(), 595);
    EXPECT_EQ(page.height(), 842);
    EXPECT_GT(testing::inkShare(page), 0.005);
}

TEST_F(ReportDocumentTest, AFailedWriteKeepsTheEarlierFileAndSaysWhy) {
    const QString pdf = write(singleContent(), options(), QStringLiteral("keep.pdf"));
    QFile file(pdf);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray before = file.readAll();
    file.close();
    const ReportDocument document(singleContent(), options());
    const Result<void> folder = document.writePdf(m_dir.path());
    ASSERT_FALSE(folder.has_value());
    EXPECT_NE(folder.error().message.find("folder"), std::string::npos);
    const Result<void> missing =
        document.writePdf(m_dir.filePath(QStringLiteral("no/such/folder/report.pdf")));
    ASSERT_FALSE(missing.has_value());
    EXPECT_NE(missing.error().message.find("Could not write"), std::string::npos);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    EXPECT_EQ(file.readAll(), before);
}

} // namespace
} // namespace rehab::reporting

namespace rehab::reporting {
namespace {

/// The text of the left/right section, lines joined: from its title to the next section's (the
/// range chart's, "Range reached ...").
QString sectionOf(const QString& text, const QString& title) {
    const qsizetype at = text.indexOf(title);
    if (at < 0)
        return {};
    const qsizetype end = text.indexOf(QStringLiteral("Range reached"), at);
    return text.mid(at, end < 0 ? -1 : end - at).simplified();
}

TEST_F(ReportDocumentTest, LeftRightTableHasTheUnaffectedSideAsTheReference) {
    // The right elbow (affected) reaches 3.2-103.2 deg (range 100.0), the left one 0.0-140.0
    // (140.0): 40.0 deg less, 71 % of the reference. The shoulder and knee have no left side.
    ReportContent c = singleContent();
    ASSERT_EQ(c.patient.affectedSideKey, QStringLiteral("right"));
    c.session.angles.push_back(angle(QStringLiteral("elbow_l_flexion"), 0.0, 140.0));
    // The wrists barely moved (under 5 deg on both sides): no row. The hips differ by 0.04 deg:
    // printed as 0.0, without a sign.
    c.session.angles.push_back(angle(QStringLiteral("wrist_r_flexion"), 0.0, 1.0));
    c.session.angles.push_back(angle(QStringLiteral("wrist_l_flexion"), 0.0, 2.0));
    c.session.angles.push_back(angle(QStringLiteral("hip_r_flexion"), 0.0, 50.04));
    c.session.angles.push_back(angle(QStringLiteral("hip_l_flexion"), 0.0, 50.0));
    const QString text = pdfText(write(c, options(), QStringLiteral("sides.pdf")));
    const QString title =
        QStringLiteral("Affected right side, unaffected left side as the reference");
    const QString section = sectionOf(text, title);
    ASSERT_FALSE(section.isEmpty()) << text.toStdString();
    EXPECT_TRUE(section.contains(QStringLiteral("Reference range"))) << section.toStdString();
    for (const char* cell :
         {"Right elbow flexion", "3.2 – 103.2", "100.0", "0.0 – 140.0", "140.0", "-40.0", "71"})
        EXPECT_TRUE(section.contains(QString::fromUtf8(cell)))
            << cell << ": " << section.toStdString();
    // The motions measured on one side have no row, nor the unmoved wrists.
    EXPECT_FALSE(section.contains(ReportText::angleName(QStringLiteral("knee_r_flexion"))))
        << section.toStdString();
    EXPECT_FALSE(section.contains(ReportText::angleName(QStringLiteral("wrist_r_flexion"))));
    EXPECT_TRUE(section.contains(ReportText::angleName(QStringLiteral("hip_r_flexion"))));
    EXPECT_FALSE(section.contains(QStringLiteral("+0.0")));
    EXPECT_FALSE(section.contains(QStringLiteral("-0.0")));

    // No affected side recorded: left and right side by side, the left first, no reference.
    c.patient.affectedSideKey = QStringLiteral("unknown");
    const QString plain = pdfText(write(c, options(), QStringLiteral("sides-none.pdf")));
    const QString none =
        sectionOf(plain, QStringLiteral("Left and right (no affected side recorded)"));
    ASSERT_FALSE(none.isEmpty()) << plain.toStdString();
    EXPECT_FALSE(none.contains(QStringLiteral("Reference")));
    for (const char* cell : {"Left elbow flexion", "+40.0", "140"})
        EXPECT_TRUE(none.contains(QString::fromUtf8(cell))) << cell << ": " << none.toStdString();

    // A session measuring one side only: no left/right section at all.
    const QString one = pdfText(write(singleContent(), options(), QStringLiteral("one.pdf")));
    EXPECT_FALSE(one.contains(title));
}

TEST_F(ReportDocumentTest, ComparisonReportsLeftRightOfTheSessionAfter) {
    ReportContent c = comparisonContent();
    // After: right elbow 3.2-123.2 (120.0), left 0.0-150.0 (150.0): -30.0, 80 %.
    c.after->angles.push_back(angle(QStringLiteral("elbow_l_flexion"), 0.0, 150.0));
    const QString text = pdfText(write(c, options(), QStringLiteral("sides-after.pdf")));
    const QString section = sectionOf(
        text, QStringLiteral(
                  "Affected right side, unaffected left side as the reference, session after"));
    ASSERT_FALSE(section.isEmpty()) << text.toStdString();
    for (const char* cell : {"3.2 – 123.2", "120.0", "150.0", "-30.0", "80"})
        EXPECT_TRUE(section.contains(QString::fromUtf8(cell)))
            << cell << ": " << section.toStdString();
}

} // namespace
} // namespace rehab::reporting

namespace rehab::reporting {
namespace {

/// Page 1's text with line breaks as spaces (a headline line may wrap).
QString pageOne(const QString& pdf) {
    return pdfText(pdf, 1).simplified();
}

TEST_F(ReportDocumentTest, ComparisonPageOneOpensWithTheAffectedSidesChangesLargestFirst) {
    ReportContent c = comparisonContent();
    ASSERT_EQ(c.patient.affectedSideKey, QStringLiteral("right"));
    // Ranges the test sets (min-max, deg; AAOS normal): right elbow 100 -> 120 (+20, 0-150),
    // right shoulder abduction 70 -> 84 (+14, no published adduction value), right knee 40 -> 48
    // (+8, 0-135), from session(); right shoulder flexion 90 -> 80 (-10, -60-180); the
    // unaffected left elbow 138 -> 141 (0-150); the right wrist 1 -> 3 (unmoved, under 5 deg) and
    // the right hip 1 -> 60 (moved in the session after only) stay out of the headline.
    c.session.angles.push_back(angle(QStringLiteral("shoulder_r_flexion"), 0.0, 90.0));
    c.after->angles.push_back(angle(QStringLiteral("shoulder_r_flexion"), 0.0, 80.0));
    c.session.angles.push_back(angle(QStringLiteral("elbow_l_flexion"), 0.0, 138.0));
    c.after->angles.push_back(angle(QStringLiteral("elbow_l_flexion"), 0.0, 141.0));
    c.session.angles.push_back(angle(QStringLiteral("wrist_r_flexion"), 0.0, 1.0));
    c.after->angles.push_back(angle(QStringLiteral("wrist_r_flexion"), 0.0, 3.0));
    c.session.angles.push_back(angle(QStringLiteral("hip_r_flexion"), 0.0, 1.0));
    c.after->angles.push_back(angle(QStringLiteral("hip_r_flexion"), 0.0, 60.0));
    const QString page = pageOne(write(c, options(), QStringLiteral("headline.pdf")));
    const QStringList expected = {
        QStringLiteral("Result: affected right side, largest changes first"),
        QStringLiteral("Right elbow flexion: 100° → 120° (+20°); normal 0–150° (AAOS); "
                       "unaffected side 141° after"),
        QStringLiteral("Right shoulder abduction: 70° → 84° (+14°)"),
        QStringLiteral("Right shoulder flexion: 90° → 80° (-10°); normal -60–180° (AAOS)"),
        QStringLiteral("Right knee flexion: 40° → 48° (+8°); normal 0–135° (AAOS)"),
        // The tables follow the headline.
        QStringLiteral("Range of motion, before and after")};
    qsizetype last = -1;
    for (const QString& text : expected) {
        const qsizetype at = page.indexOf(text);
        EXPECT_GT(at, last) << text.toStdString() << "\n" << page.toStdString();
        last = std::max(last, at);
    }
    EXPECT_LT(page.indexOf(expected[1]), page.indexOf(QStringLiteral("Patient ID")));
    for (const char* left : {"Right wrist flexion:", "Right hip flexion:", "Left elbow flexion:"})
        EXPECT_FALSE(page.contains(QString::fromUtf8(left))) << left;
    // No sensor table before the results.
    const qsizetype sensors = page.indexOf(QStringLiteral("Sensor setup"));
    EXPECT_TRUE(sensors < 0 || sensors > last) << page.toStdString();

    // No affected side recorded: every side's moved angles, the other side named as such.
    c.patient.affectedSideKey = QStringLiteral("unknown");
    const QString plain = pageOne(write(c, options(), QStringLiteral("headline-none.pdf")));
    EXPECT_TRUE(plain.contains(QStringLiteral("Result: largest changes first")));
    EXPECT_TRUE(plain.contains(QStringLiteral(
        "Left elbow flexion: 138° → 141° (+3°); normal 0–150° (AAOS); other side 120° after")))
        << plain.toStdString();
    EXPECT_TRUE(
        plain.contains(QStringLiteral("(+20°); normal 0–150° (AAOS); other side 141° after")));
}

TEST_F(ReportDocumentTest, SessionPageOneOpensWithTheAffectedSidesRangesAgainstNormal) {
    ReportContent c = singleContent();
    // Right elbow 3.2-103.2 (3 to 103, 100; AAOS 0-150), shoulder abduction 2.4-72.4 (2 to 72,
    // 70; no published adduction value), knee 1.5-41.5 (2 to 42, 40; 0-135); the unaffected left
    // elbow 0-140.
    c.session.angles.push_back(angle(QStringLiteral("elbow_l_flexion"), 0.0, 140.0));
    // Into extension: the right hip from -12.6 (13 deg of extension) to 97.4, printed -13 to 97,
    // range 110 (AAOS -30-120).
    c.session.angles.push_back(angle(QStringLiteral("hip_r_flexion"), -12.6, 97.4));
    const QString page = pageOne(write(c, options(), QStringLiteral("headline-one.pdf")));
    for (const char* line :
         {"Result: affected right side against the normal range",
          "Right shoulder abduction: range 70° (2° to 72°)",
          "Right elbow flexion: range 100° (3° to 103°); normal 0–150° (AAOS); unaffected side "
          "140°",
          "Right knee flexion: range 40° (2° to 42°); normal 0–135° (AAOS)",
          "Right hip flexion: range 110° (-13° to 97°); normal -30–120° (AAOS)"})
        EXPECT_TRUE(page.contains(QString::fromUtf8(line))) << line << "\n" << page.toStdString();
    EXPECT_FALSE(page.contains(QStringLiteral("Left elbow flexion: range")));
    // The range table (its header's "Minimum (°)") follows the headline.
    EXPECT_LT(page.indexOf(QStringLiteral("Result:")), page.indexOf(QStringLiteral("Minimum (°)")));

    // Nothing on the affected side moved: the headline says so instead of listing nothing.
    for (AngleSummary& a : c.session.angles) {
        if (channelNameOf(a).contains(QStringLiteral("_r_")))
            a.maxRad = a.minRad + motion::degToRad(2.0);
    }
    const QString still = pageOne(write(c, options(), QStringLiteral("headline-still.pdf")));
    EXPECT_TRUE(still.contains(QStringLiteral("No angle of the affected side moved (5° or more)")))
        << still.toStdString();
}

} // namespace
} // namespace rehab::reporting
