// File > Export report...: the dialog previews every page of the report (painted by the PDF's
// renderer), re-lays it out when the paper changes, saves the PDF, and says why when it cannot; its
// left/right table follows an affected side chosen on Compare for one comparison;
// the main window's action opens it non-modally for the selected session.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/session/app_settings.h"
#include "rehab/session/session_controller.h"
#include "rehab/ui/report_dialog.h"
#include "rehab/ui/workstation_context.h"
#include "report_fixture.h"
#include "report_pdf_support.h"
#include "test_widgets.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTranslator>
#include <QXmlStreamReader>
#include <algorithm>
#include <gtest/gtest.h>
#include <map>

using rehab::test::child;

namespace rehab::ui {
namespace {

class ReportDialogTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        auto db = storage::Database::open(m_dir.filePath(QStringLiteral("report.sqlite")));
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_database = std::move(*db);
        m_controller = std::make_unique<session::SessionController>(
            std::make_unique<acquisition::SimulatedSuit>(
                acquisition::SimulatedSuitConfig::fullBody()),
            1.75);
        m_context = std::make_unique<WorkstationContext>(*m_controller, *m_database);
        auto patient = m_database->patients().add(testing::fixturePatient());
        ASSERT_TRUE(patient.has_value());
        testing::FixtureSession s;
        s.startedAtUtc = QDateTime(QDate(2026, 10, 1), QTime(9, 0), Qt::UTC);
        s.durationS = 20.0;
        s.angles = testing::fixtureAngles(1.0);
        auto before = testing::storeFixtureSession(*m_database, *patient, s);
        s.startedAtUtc = s.startedAtUtc.addDays(30);
        s.angles = testing::fixtureAngles(1.2);
        auto after = testing::storeFixtureSession(*m_database, *patient, s);
        ASSERT_TRUE(before.has_value() && after.has_value());
        m_before = *before;
        m_after = *after;
    }

    QTemporaryDir m_dir;
    std::unique_ptr<storage::Database> m_database;
    std::unique_ptr<session::SessionController> m_controller;
    std::unique_ptr<WorkstationContext> m_context;
    std::int64_t m_before = 0;
    std::int64_t m_after = 0;
};

TEST_F(ReportDialogTest, PreviewShowsEveryPageAndFollowsThePaper) {
    ReportDialog dialog(*m_context, m_before, std::nullopt);
    dialog.show();
    ASSERT_NE(dialog.document(), nullptr);
    EXPECT_FALSE(dialog.isModal());
    EXPECT_GE(dialog.previewPageCount(), 1);
    EXPECT_EQ(dialog.previewPageCount(), dialog.document()->pageCount());
    auto* first = dialog.findChild<QLabel*>(QStringLiteral("reportPage1"));
    ASSERT_NE(first, nullptr);
    // A4 at the preview's 80 dpi: 595 pt wide -> 661 px (times the device pixel ratio).
    EXPECT_NEAR(first->pixmap().deviceIndependentSize().width(), 595.0 * 80.0 / 72.0, 1.0);
    EXPECT_DOUBLE_EQ(dialog.document()->pageSizePt().width(), 595.0);
    child<QComboBox>(dialog, "reportPaper")->setCurrentIndex(1); // Letter
    EXPECT_DOUBLE_EQ(dialog.document()->pageSizePt().width(), 612.0);
}

TEST_F(ReportDialogTest, TheDialogFitsTheScreen) {
    // Issue 20: the preview was 860 px tall on an 800 px screen, its buttons off the bottom.
    ReportDialog dialog(*m_context, m_before, std::nullopt);
    dialog.show();
    const QRect available = dialog.screen()->availableGeometry();
    EXPECT_LE(dialog.height(), available.height() - 48) << available.height();
    EXPECT_LE(dialog.width(), available.width() - 48) << available.width();
    // Still a usable preview where there is room: at least 400 px of it.
    EXPECT_GE(dialog.height(), std::min(400, available.height() - 48));
    auto* save = dialog.findChild<QPushButton*>();
    ASSERT_NE(save, nullptr);
    EXPECT_TRUE(save->isVisible());
}

TEST_F(ReportDialogTest, SavesThePdfOfAComparison) {
    ReportDialog dialog(*m_context, m_after, m_before);
    QSignalSpy saved(&dialog, &ReportDialog::saved);
    const QString pdf = m_dir.filePath(QStringLiteral("comparison.pdf"));
    child<QCheckBox>(dialog, "reportPseudonymise")->setChecked(true);
    ASSERT_TRUE(dialog.saveTo(pdf));
    EXPECT_EQ(saved.count(), 1);
    EXPECT_TRUE(QFileInfo(pdf).size() > 1000);
}

/// A word pdftotext found, with its box in points.
struct PdfWord {
    QString text;
    QRectF box;
    int page = 0;
};

/// Every word of the PDF with its box (pdftotext -bbox, independent of Qt's layout).
std::vector<PdfWord> pdfWords(const QString& pdf) {
    const testing::ToolRun run = testing::runTool(
        QStringLiteral("pdftotext"), {QStringLiteral("-bbox"), pdf, QStringLiteral("-")});
    EXPECT_EQ(run.exitCode, 0) << run.err.toStdString();
    std::vector<PdfWord> words;
    QXmlStreamReader xml(run.out);
    int page = 0;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        if (xml.name() == QStringLiteral("page")) {
            ++page;
        } else if (xml.name() == QStringLiteral("word")) {
            const auto a = xml.attributes();
            const QPointF topLeft(a.value(QStringLiteral("xMin")).toDouble(),
                                  a.value(QStringLiteral("yMin")).toDouble());
            const QPointF bottomRight(a.value(QStringLiteral("xMax")).toDouble(),
                                      a.value(QStringLiteral("yMax")).toDouble());
            const QString text = xml.readElementText().normalized(QString::NormalizationForm_KC);
            words.push_back({text, QRectF(topLeft, bottomRight), page});
        }
    }
    return words;
}

/// Page `page` (1-based) as pdftoppm renders it, in grey at `dpi` (independent of Qt's painter).
QImage renderedPage(const QString& pdf, int page, int dpi) {
    const QString prefix = pdf + QStringLiteral("-page%1").arg(page);
    const testing::ToolRun run = testing::runTool(
        QStringLiteral("pdftoppm"),
        {QStringLiteral("-r"), QString::number(dpi), QStringLiteral("-f"), QString::number(page),
         QStringLiteral("-l"), QString::number(page), QStringLiteral("-singlefile"),
         QStringLiteral("-gray"), QStringLiteral("-png"), pdf, prefix});
    EXPECT_EQ(run.exitCode, 0) << run.err.toStdString();
    return QImage(prefix + QStringLiteral(".png"));
}

/// True when the last third of the word's box holds ink on the rendered page: a word cut at its
/// cell's edge keeps its full box in the PDF's text (pdftotext ignores the clip), but nothing is
/// drawn at its end. A third, not less: a full-width "）" inks only the left of its advance.
bool endIsDrawn(const QImage& page, const QRectF& boxPt, double pxPerPt) {
    const double endWidthPt = std::max(1.5, boxPt.width() / 3.0);
    const QRectF end(boxPt.right() - endWidthPt, boxPt.top() + boxPt.height() * 0.2, endWidthPt,
                     boxPt.height() * 0.6);
    const QRect px(QPoint(int(end.left() * pxPerPt), int(end.top() * pxPerPt)),
                   QPoint(int(end.right() * pxPerPt), int(end.bottom() * pxPerPt)));
    for (int y = std::max(0, px.top()); y <= std::min(page.height() - 1, px.bottom()); ++y) {
        for (int x = std::max(0, px.left()); x <= std::min(page.width() - 1, px.right()); ++x) {
            if (qGray(page.pixel(x, y)) < 150) // text is ink or grey (#6b7280 is 115), never paler
                return true;
        }
    }
    return false;
}

TEST_F(ReportDialogTest, TheComparisonTablesWordsFitTheirColumnsInGermanAndChinese) {
    // Both languages' column headers of the comparison table, from the translation files the
    // program ships: every word is printed whole (not cut at its cell), and no word of the report
    // overlaps another word on its page (a word too long for its cell runs into its neighbour).
    const char* const headers[] = {
        "Before min (°)",    "Before max (°)",        "Before range (°)", "After min (°)",
        "After max (°)",     "After range (°)",       "Change (°)",       "Change (%)",
        "Reached after (%)", "Normal range, AAOS (°)"};
    // With the angles whose German names hold the longest single words ("Horizontalabduktion",
    // "Innenrotation") beside the usual four.
    auto patient = m_database->patients().get(m_database->sessions().get(m_before)->patientId);
    ASSERT_TRUE(patient.has_value());
    testing::FixtureSession s;
    s.startedAtUtc = QDateTime(QDate(2026, 11, 2), QTime(9, 0), Qt::UTC);
    s.durationS = 20.0;
    const auto longNames = [](double gain) {
        std::vector<testing::FixtureAngle> angles = testing::fixtureAngles(gain);
        angles.push_back(
            {motion::AngleChannel::ShoulderRHorizontalAbduction, 0.0, 30.0 * gain, 2.0});
        angles.push_back({motion::AngleChannel::HipRInternalRotation, 0.0, 25.0 * gain, 2.0});
        return angles;
    };
    s.angles = longNames(1.0);
    const auto longNamesBeforeId = testing::storeFixtureSession(*m_database, patient->id, s);
    s.startedAtUtc = s.startedAtUtc.addDays(20);
    s.angles = longNames(1.3);
    const auto longNamesAfterId = testing::storeFixtureSession(*m_database, patient->id, s);
    ASSERT_TRUE(longNamesBeforeId.has_value() && longNamesAfterId.has_value());
    const std::int64_t longNamesBefore = *longNamesBeforeId;
    const std::int64_t longNamesAfter = *longNamesAfterId;
    for (const QString& language : {QStringLiteral("de"), QStringLiteral("zh_CN")}) {
        SCOPED_TRACE(language.toStdString());
        QTranslator translator;
        ASSERT_TRUE(translator.load(QLocale(language), QStringLiteral("rehabmotion"),
                                    QStringLiteral("_"), QStringLiteral(REHAB_QM_DIR)));
        QCoreApplication::installTranslator(&translator);
        session::AppSettings settings(m_dir.filePath(language + QStringLiteral(".conf")));
        ASSERT_TRUE(settings.setLanguage(language).has_value());
        m_context->setSettings(&settings);
        const QString pdf = m_dir.filePath(language + QStringLiteral(".pdf"));
        {
            ReportDialog dialog(*m_context, longNamesAfter, longNamesBefore);
            ASSERT_TRUE(dialog.saveTo(pdf));
        }
        m_context->setSettings(nullptr);

        const std::vector<PdfWord> words = pdfWords(pdf);
        ASSERT_GT(words.size(), 100U);
        QString all;
        for (const PdfWord& w : words)
            all += w.text;
        for (const char* source : headers) {
            const QString header =
                QCoreApplication::translate("rehab::reporting::ReportText", source)
                    .normalized(QString::NormalizationForm_KC); // as the words read back
            SCOPED_TRACE(header.toStdString());
            EXPECT_NE(header, QString::fromUtf8(source)) << "not translated";
            for (const QString& word : header.split(u' ', Qt::SkipEmptyParts)) {
                if (language == QStringLiteral("zh_CN")) {
                    // Chinese wraps between any two characters, so a header's line break may fall
                    // inside a "word": every character is printed (the overlap check below finds
                    // one that runs over its cell).
                    for (const QChar c : word)
                        EXPECT_TRUE(all.contains(c)) << word.toStdString();
                } else {
                    const bool whole =
                        std::any_of(words.begin(), words.end(),
                                    [&](const PdfWord& w) { return w.text == word; });
                    EXPECT_TRUE(whole) << word.toStdString();
                }
            }
        }
        // Every word of three letters or more is drawn to its end (not cut at its cell's edge).
        constexpr int kDpi = 144;
        std::map<int, QImage> pages;
        for (const PdfWord& w : words) {
            if (w.text.size() < 3)
                continue;
            if (pages.count(w.page) == 0)
                pages[w.page] = renderedPage(pdf, w.page, kDpi);
            ASSERT_FALSE(pages[w.page].isNull());
            EXPECT_TRUE(endIsDrawn(pages[w.page], w.box, kDpi / 72.0))
                << "page " << w.page << ": \"" << w.text.toStdString() << "\" is cut";
        }
        // No word overlaps another on its page: a header or a cell's word too long for its column
        // (German compounds such as "Schulterinnenrotation") would run into its neighbour.
        // 0.3 pt wide and half a line high: boxes of neighbouring glyph runs touch, and a CJK
        // font's boxes reach a little into the lines above and below; text drawn over text on one
        // line overlaps by far more.
        constexpr double kOverlapPt = 0.3;
        for (std::size_t i = 0; i < words.size(); ++i) {
            for (std::size_t j = i + 1; j < words.size(); ++j) {
                if (words[i].page != words[j].page)
                    continue;
                const QRectF common = words[i].box.intersected(words[j].box);
                const double lineHeight = std::min(words[i].box.height(), words[j].box.height());
                EXPECT_FALSE(common.width() > kOverlapPt && common.height() > 0.5 * lineHeight)
                    << "page " << words[i].page << ": \"" << words[i].text.toStdString()
                    << "\" overlaps \"" << words[j].text.toStdString() << "\"";
            }
        }
        QCoreApplication::removeTranslator(&translator);
    }
}

TEST_F(ReportDialogTest, TheLeftRightTableFollowsTheSideChosenForTheComparison) {
    // Both elbows measured after: the right one (the record's affected side) 4-124 deg, the left
    // one 0-140 deg.
    auto patient = m_database->patients().get(m_database->sessions().get(m_before)->patientId);
    ASSERT_TRUE(patient.has_value());
    testing::FixtureSession s;
    s.startedAtUtc = QDateTime(QDate(2026, 12, 1), QTime(9, 0), Qt::UTC);
    s.durationS = 20.0;
    s.angles = testing::fixtureAngles(1.2);
    s.angles.push_back({motion::AngleChannel::ElbowLFlexion, 0.0, 140.0, 2.0});
    const auto both = testing::storeFixtureSession(*m_database, patient->id, s);
    ASSERT_TRUE(both.has_value());
    ReportDialog dialog(*m_context, m_before, *both);
    const QString recorded = m_dir.filePath(QStringLiteral("record-side.pdf"));
    ASSERT_TRUE(dialog.saveTo(recorded))
        << child<QLabel>(dialog, "reportMessage")->text().toStdString();
    EXPECT_TRUE(testing::pdfText(recorded).contains(
        QStringLiteral("Affected right side, unaffected left side as the reference")));
    // Chosen on Compare for this comparison: the left side.
    dialog.setAffectedSideOverride(QStringLiteral("left"));
    const QString chosen = m_dir.filePath(QStringLiteral("chosen-side.pdf"));
    ASSERT_TRUE(dialog.saveTo(chosen));
    const QString text = testing::pdfText(chosen).simplified();
    EXPECT_TRUE(
        text.contains(QStringLiteral("Affected left side, unaffected right side as the reference")))
        << text.toStdString();
    // The left elbow's 140.0 against the right's 120.0: +20.0, 117 % of the reference.
    EXPECT_TRUE(text.contains(QStringLiteral("+20.0"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("117")));
}

TEST_F(ReportDialogTest, SayWhyWhenTheFileCannotBeWritten) {
    ReportDialog dialog(*m_context, m_before, std::nullopt);
    dialog.show();
    EXPECT_FALSE(dialog.saveTo(m_dir.path())); // a folder
    EXPECT_TRUE(child<QLabel>(dialog, "reportMessage")->isVisible());
    EXPECT_TRUE(child<QLabel>(dialog, "reportMessage")->text().contains(QStringLiteral("folder")));
}

TEST_F(ReportDialogTest, AnUnknownSessionDisablesSaving) {
    ReportDialog dialog(*m_context, 424242, std::nullopt);
    EXPECT_EQ(dialog.document(), nullptr);
    EXPECT_FALSE(child<QPushButton>(dialog, "reportSave")->isEnabled());
    EXPECT_FALSE(child<QLabel>(dialog, "reportMessage")->text().isEmpty());
}

} // namespace
} // namespace rehab::ui
