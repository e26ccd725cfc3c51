// Layout and painting of the PDF report. The content is turned into a column of blocks (headings,
// table rows, chart rows, text lines), each with its height and a paint function; the layouter
// stacks them onto pages, starting a new page where the next block does not fit and repeating a
// table's header row there. Page header (clinic, SIMULATED label) and footer (patient id, date of
// printing, version, page number) are painted on every page.
#include "rehab/reporting/report_document.h"

#include "rehab/motion/clinical_angles.h"
#include "rehab/reporting/body_sides.h"
#include "rehab/reporting/export_privacy.h"
#include "rehab/reporting/report_headline.h"
#include "rehab/reporting/report_text.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QFont>
#include <QFontDatabase>
#include <QFontMetricsF>
#include <QLocale>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextBoundaryFinder>
#include <QTextLayout>
#include <QTextOption>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>

namespace rehab::reporting {
namespace {

// Page geometry, points.
constexpr double kMarginX = 42.0;
constexpr double kHeaderTop = 26.0;
constexpr double kHeaderHeight = 38.0;
constexpr double kFooterHeight = 30.0;
constexpr double kContentGap = 12.0;

// Type sizes, points.
constexpr double kTitleSize = 16.0;
constexpr double kHeadingSize = 11.5;
constexpr double kBodySize = 9.0;
constexpr double kTableSize = 7.8;
constexpr double kCellPadPt = 2.5; // a table cell's inner margin, each side
constexpr double kSmallSize = 7.0;

const QColor kInk(0x1a, 0x20, 0x2c);
const QColor kMuted(0x5a, 0x67, 0x78);
const QColor kRule(0xcb, 0xd5, 0xe0);
const QColor kHeaderFill(0xe8, 0xee, 0xf5);
const QColor kStripe(0xf6, 0xf8, 0xfb);
const QColor kNormalFill(0xdc, 0xe3, 0xec);
const QColor kBefore(0x2b, 0x6c, 0xb0);
const QColor kAfter(0xdd, 0x6b, 0x20);
const QColor kLimit(0xc5, 0x30, 0x30);
const QColor kSimulated(0xc5, 0x30, 0x30);
const std::array<QColor, 4> kSeries = {QColor(0x2b, 0x6c, 0xb0), QColor(0xdd, 0x6b, 0x20),
                                       QColor(0x2f, 0x85, 0x5a), QColor(0x80, 0x5a, 0xd5)};

constexpr double kA4WidthPt = 595.0;
constexpr double kA4HeightPt = 842.0;
constexpr double kLetterWidthPt = 612.0;
constexpr double kLetterHeightPt = 792.0;

// Fonts are measured on, and painted to, devices of 72 dots per inch, so that a point is one
// device unit everywhere: the PDF writer runs at 72 dpi and the preview scales its painter.
constexpr int kDotsPerMeterAt72Dpi = 2835; // 72 / 0.0254

QImage measuringDevice() {
    QImage image(1, 1, QImage::Format_ARGB32_Premultiplied);
    image.setDotsPerMeterX(kDotsPerMeterAt72Dpi);
    image.setDotsPerMeterY(kDotsPerMeterAt72Dpi);
    return image;
}

struct CjkFamilies {
    QString simplifiedChinese;
    bool loaded = false;
};

CjkFamilies registerCjkFont() {
    CjkFamilies result;
    const QStringList files = {
        QStringLiteral("/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc"),
        QStringLiteral("/usr/share/fonts/opentype/noto/NotoSansCJK-Bold.ttc")};
    for (const QString& file : files) {
        if (!QFileInfo::exists(file))
            continue;
        const int id = QFontDatabase::addApplicationFont(file);
        if (id < 0)
            continue;
        result.loaded = true;
        for (const QString& family : QFontDatabase::applicationFontFamilies(id)) {
            if (family.contains(QStringLiteral("SC")) && !family.contains(QStringLiteral("Mono")))
                result.simplifiedChinese = family;
        }
    }
    if (result.simplifiedChinese.isEmpty())
        result.simplifiedChinese = QStringLiteral("Noto Sans CJK SC"); // fontconfig may know it
    return result;
}

QString twoDigits(double value, const QLocale& locale, int decimals = 1) {
    QString text = locale.toString(value, 'f', decimals);
    const QString negativeZero = locale.toString(-0.0, 'f', decimals);
    if (text == QStringLiteral("-") + locale.toString(0.0, 'f', decimals) || text == negativeZero)
        text = locale.toString(0.0, 'f', decimals);
    return text;
}

double niceStep(double span, int targetTicks) {
    if (!(span > 0.0))
        return 1.0;
    const double raw = span / std::max(1, targetTicks);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double normalised = raw / magnitude;
    double step = 10.0;
    if (normalised <= 1.0)
        step = 1.0;
    else if (normalised <= 2.0)
        step = 2.0;
    else if (normalised <= 2.5)
        step = 2.5;
    else if (normalised <= 5.0)
        step = 5.0;
    return step * magnitude;
}

using PaintFunction = std::function<void(QPainter&, const QRectF&)>;

struct Block {
    double heightPt = 0.0;
    PaintFunction paint;
};

struct PlacedBlock {
    QRectF rect;
    PaintFunction paint;
};

/// Stacks blocks onto pages.
class Layouter {
public:
    explicit Layouter(QRectF content)
        : m_content(content)
        , m_y(content.top()) {
        m_pages.emplace_back();
    }

    /// Places the blocks together on one page (a heading with the first rows under it).
    void addGroup(const std::vector<Block>& blocks) {
        double total = 0.0;
        for (const Block& b : blocks)
            total += b.heightPt;
        if (m_y + total > m_content.bottom() && m_y > m_content.top() + 0.5)
            newPage();
        for (const Block& b : blocks)
            add(b);
    }

    void add(const Block& block) {
        if (m_y + block.heightPt > m_content.bottom() && m_y > m_content.top() + 0.5)
            newPage();
        m_pages.back().push_back(
            {QRectF(m_content.left(), m_y, m_content.width(), block.heightPt), block.paint});
        m_y += block.heightPt;
    }

    void addSpace(double heightPt) {
        if (m_y > m_content.top() + 0.5)
            m_y = std::min(m_y + heightPt, m_content.bottom());
    }

    /// While set, a page break inside the table repeats this header row.
    void setRepeatedHeader(std::optional<Block> header) { m_repeatedHeader = std::move(header); }

    double remainingPt() const { return m_content.bottom() - m_y; }
    std::vector<std::vector<PlacedBlock>> takePages() { return std::move(m_pages); }

private:
    void newPage() {
        m_pages.emplace_back();
        m_y = m_content.top();
        if (m_repeatedHeader) {
            m_pages.back().push_back(
                {QRectF(m_content.left(), m_y, m_content.width(), m_repeatedHeader->heightPt),
                 m_repeatedHeader->paint});
            m_y += m_repeatedHeader->heightPt;
        }
    }

    QRectF m_content;
    double m_y = 0.0;
    std::vector<std::vector<PlacedBlock>> m_pages;
    std::optional<Block> m_repeatedHeader;
};

struct Column {
    QString header;
    double widthShare = 0.1;
    Qt::Alignment align = Qt::AlignRight;
};

} // namespace

bool paperSizeFromKey(const QString& key, PaperSize& paper) {
    if (key.compare(QStringLiteral("a4"), Qt::CaseInsensitive) == 0) {
        paper = PaperSize::A4;
        return true;
    }
    if (key.compare(QStringLiteral("letter"), Qt::CaseInsensitive) == 0) {
        paper = PaperSize::Letter;
        return true;
    }
    return false;
}

QStringList reportFontFamilies(const QString& language) {
    // Registering a 20 MB font collection takes a while and the font database is the
    // application's: done once per process.
    static const CjkFamilies cjk = registerCjkFont();
    const QString latin = QStringLiteral("DejaVu Sans");
    // Latin letters and digits come from DejaVu Sans in every language, Chinese characters from
    // Noto Sans CJK SC (the simplified Chinese forms; also for Chinese names or notes in an English
    // or German report). Qt's PDF writer maps Noto CJK's own digits to no text, so a report drawn
    // in Noto alone would show its numbers but lose them to copy, search and pdftotext.
    (void)language;
    return {latin, cjk.simplifiedChinese};
}

struct ReportDocument::Impl {
    ReportContent content;
    ReportOptions options;
    QLocale locale;
    QStringList families;
    QImage measure = measuringDevice();
    QSizeF pageSize;
    std::vector<std::vector<PlacedBlock>> pages;

    // Fonts --------------------------------------------------------------------------------
    QFont font(double sizePt, bool bold = false) const {
        QFont f;
        f.setFamilies(families);
        f.setPointSizeF(sizePt);
        f.setBold(bold);
        f.setHintingPreference(QFont::PreferNoHinting);
        return f;
    }
    QFontMetricsF metrics(const QFont& f) const { return QFontMetricsF(f, &measure); }
    double textHeight(const QFont& f, double width, const QString& text) const {
        return metrics(f)
            .boundingRect(QRectF(0, 0, std::max(1.0, width), 1e6), Qt::TextWordWrap, text)
            .height();
    }
    /// A table cell wraps between words and, only where one word is wider than its cell (a German
    /// compound in a narrow column), inside that word: never cut at the cell's edge.
    static QTextOption cellOption(Qt::Alignment align) {
        QTextOption option(align);
        option.setWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
        return option;
    }
    double cellHeight(const QFont& f, double width, const QString& text) const {
        QPainter painter(const_cast<QImage*>(&measure));
        painter.setFont(f);
        return painter
            .boundingRect(QRectF(0, 0, std::max(1.0, width), 1e6), text,
                          cellOption(Qt::AlignLeft | Qt::AlignTop))
            .height();
    }
    /// The lines the text wraps into at `width`.
    QStringList wrapLines(const QFont& f, double width, const QString& text) const {
        QStringList lines;
        for (const QString& paragraph : text.split(u'\n')) {
            if (paragraph.trimmed().isEmpty()) {
                lines << QString();
                continue;
            }
            QTextLayout layout(paragraph, f, const_cast<QImage*>(&measure));
            layout.beginLayout();
            for (QTextLine line = layout.createLine(); line.isValid(); line = layout.createLine()) {
                line.setLineWidth(width);
                lines << paragraph.mid(line.textStart(), line.textLength()).trimmed();
            }
            layout.endLayout();
        }
        return lines;
    }

    // Formatting ---------------------------------------------------------------------------
    QString deg(std::optional<double> value, int decimals = 1) const {
        return value ? twoDigits(*value, locale, decimals) : QStringLiteral("–");
    }
    QString percent(std::optional<double> share) const {
        return share ? locale.toString(*share * 100.0, 'f', 0) : QStringLiteral("–");
    }
    // ISO 8601 in every language (never the locale's short format, whose "12/04/61" reads as a
    // different day in another country); a pseudonymised report prints the year of every date only
    // (HIPAA Safe Harbor, 45 CFR 164.514(b)(2)(i)(C); docs/reliability.md).
    QString dateTime(const QDateTime& utc) const {
        if (!utc.isValid())
            return QStringLiteral("–");
        if (content.pseudonymised)
            return QString::number(utc.toLocalTime().date().year());
        return utc.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"));
    }
    QString date(const QDate& d) const {
        return d.isValid() ? d.toString(Qt::ISODate) : QStringLiteral("–");
    }
    QString normalRange(const ReportAngle& a) const {
        if (!a.normalMinDeg || !a.normalMaxDeg)
            return QStringLiteral("–");
        return twoDigits(*a.normalMinDeg, locale, 0) + QStringLiteral(" – ") +
               twoDigits(*a.normalMaxDeg, locale, 0);
    }
    QString duration(double seconds) const {
        const int total = static_cast<int>(std::lround(seconds));
        return ReportText::tr("%1 min %2 s").arg(total / 60).arg(total % 60);
    }
    QString reportKind() const {
        return content.isComparison() ? ReportText::tr("Before and after comparison")
                                      : ReportText::tr("Range of motion report");
    }
    QString simulatedLabel() const { return ReportText::tr("SIMULATED DATA"); }

    // Building blocks ----------------------------------------------------------------------
    Block space(double h) const {
        return {h, [](QPainter&, const QRectF&) {
                }};
    }

    Block heading(const QString& text, double size = kHeadingSize) const {
        const QFont f = font(size, true);
        const double h = metrics(f).height() + 8.0;
        return {h, [f, text](QPainter& p, const QRectF& r) {
                    p.setFont(f);
                    p.setPen(kInk);
                    p.drawText(QRectF(r.left(), r.top() + 4.0, r.width(), r.height() - 4.0),
                               Qt::AlignLeft | Qt::AlignTop, text);
                }};
    }

    Block textLine(const QString& text, double size = kBodySize, QColor colour = kInk) const {
        const QFont f = font(size);
        const double h = metrics(f).lineSpacing() + 1.0;
        return {h, [f, text, colour](QPainter& p, const QRectF& r) {
                    p.setFont(f);
                    p.setPen(colour);
                    p.drawText(r, Qt::AlignLeft | Qt::AlignVCenter, text);
                }};
    }

    std::vector<Block> paragraph(const QString& text, double width, double size = kBodySize,
                                 QColor colour = kInk) const {
        std::vector<Block> blocks;
        for (const QString& line : wrapLines(font(size), width, text))
            blocks.push_back(textLine(line, size, colour));
        return blocks;
    }

    /// Two label/value pairs per row.
    std::vector<Block> keyValues(const std::vector<std::pair<QString, QString>>& pairs) const {
        std::vector<Block> rows;
        const QFont labelFont = font(kBodySize, true);
        const QFont valueFont = font(kBodySize);
        const double width = pageSize.width() - 2 * kMarginX;
        const double half = width / 2.0;
        const double labelWidth = 92.0;
        for (std::size_t i = 0; i < pairs.size(); i += 2) {
            const auto first = pairs.begin() + static_cast<std::ptrdiff_t>(i);
            const std::vector<std::pair<QString, QString>> cells(
                first,
                first + static_cast<std::ptrdiff_t>(std::min<std::size_t>(2, pairs.size() - i)));
            double h = metrics(valueFont).lineSpacing();
            for (const auto& cell : cells)
                h = std::max(h, textHeight(valueFont, half - labelWidth - 8.0, cell.second));
            h += 3.0;
            rows.push_back({h, [=](QPainter& p, const QRectF& r) {
                                for (std::size_t c = 0; c < cells.size(); ++c) {
                                    const double x = r.left() + static_cast<double>(c) * half;
                                    p.setFont(labelFont);
                                    p.setPen(kMuted);
                                    p.drawText(QRectF(x, r.top(), labelWidth, r.height()),
                                               Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
                                               cells[c].first);
                                    p.setFont(valueFont);
                                    p.setPen(kInk);
                                    p.drawText(QRectF(x + labelWidth, r.top(),
                                                      half - labelWidth - 8.0, r.height()),
                                               Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
                                               cells[c].second);
                                }
                            }});
        }
        return rows;
    }

    Block tableRow(const std::vector<Column>& columns, const QStringList& given, bool header,
                   bool stripe) const {
        const QFont f = font(kTableSize, header);
        const double width = pageSize.width() - 2 * kMarginX;
        double h = metrics(f).lineSpacing();
        std::vector<double> widths;
        QStringList cells;
        for (std::size_t c = 0; c < columns.size(); ++c) {
            widths.push_back(columns[c].widthShare * width);
            const double inner = widths.back() - 2 * kCellPadPt;
            cells << hyphenated(f, inner, given.value(qsizetype(c)));
            h = std::max(h, cellHeight(f, inner, cells.back()));
        }
        h += 2 * kCellPadPt;
        return {h, [=](QPainter& p, const QRectF& r) {
                    if (header)
                        p.fillRect(r, kHeaderFill);
                    else if (stripe)
                        p.fillRect(r, kStripe);
                    p.setFont(f);
                    p.setPen(kInk);
                    double x = r.left();
                    for (std::size_t c = 0; c < columns.size(); ++c) {
                        const QRectF cell(x + kCellPadPt, r.top() + kCellPadPt,
                                          widths[c] - 2 * kCellPadPt, r.height() - 2 * kCellPadPt);
                        const Qt::Alignment align = header ? (columns[c].align | Qt::AlignBottom)
                                                           : (columns[c].align | Qt::AlignTop);
                        p.drawText(cell, cells.value(qsizetype(c)), cellOption(align));
                        x += widths[c];
                    }
                    p.setPen(QPen(kRule, 0.5));
                    p.drawLine(QPointF(r.left(), r.bottom()), QPointF(r.right(), r.bottom()));
                }};
    }

    /// The widest stretch of `text` between two line-break opportunities (Unicode UAX #14:
    /// spaces in German, between any two characters in Chinese).
    static double widestWord(const QFontMetricsF& m, const QString& text) {
        double widest = 0.0;
        QTextBoundaryFinder breaks(QTextBoundaryFinder::Line, text);
        qsizetype from = 0;
        for (qsizetype at = breaks.toNextBoundary(); at != -1; at = breaks.toNextBoundary()) {
            widest = std::max(widest, m.horizontalAdvance(text.mid(from, at - from).trimmed()));
            from = at;
        }
        return widest;
    }

    /// The shares moved towards `need` (each column's share of the width): a column too narrow
    /// takes what it lacks from the columns with room above their own need, in proportion.
    static void widen(std::vector<Column>& columns, const std::vector<double>& need) {
        double missing = 0.0;
        double spare = 0.0;
        for (std::size_t c = 0; c < columns.size(); ++c) {
            const double have = columns[c].widthShare;
            if (need[c] > have)
                missing += need[c] - have;
            else
                spare += have - need[c];
        }
        if (missing <= 0.0 || spare <= 0.0)
            return;
        const double take = std::min(1.0, missing / spare);
        for (std::size_t c = 0; c < columns.size(); ++c) {
            double& share = columns[c].widthShare;
            if (need[c] > share)
                share += (need[c] - share) * std::min(1.0, spare / missing);
            else
                share -= (share - need[c]) * take;
        }
    }

    /// The columns with their shares moved so that words are not broken: first every header's
    /// longest word (German "Änderung", "Normbereich," are single words that word wrap cannot
    /// break, and a header broken inside a word misreads every row), then, from the room left,
    /// every cell's longest word ("Horizontalabduktion"). A cell word that still does not fit is
    /// hyphenated (hyphenated()).
    std::vector<Column> fitted(std::vector<Column> columns,
                               const std::vector<QStringList>& rows) const {
        const QFontMetricsF headerMetrics = metrics(font(kTableSize, true));
        const QFontMetricsF cellMetrics = metrics(font(kTableSize, false));
        const double width = pageSize.width() - 2 * kMarginX;
        const auto share = [width](double widthPt) {
            return (widthPt + 2 * kCellPadPt + 1.0) / width;
        };
        std::vector<double> need(columns.size(), 0.0);
        for (std::size_t c = 0; c < columns.size(); ++c)
            need[c] = share(widestWord(headerMetrics, columns[c].header));
        widen(columns, need);
        for (std::size_t c = 0; c < columns.size(); ++c) {
            for (const QStringList& row : rows)
                need[c] =
                    std::max(need[c], share(widestWord(cellMetrics, row.value(qsizetype(c)))));
        }
        widen(columns, need);
        return columns;
    }

    /// `text` with every unbreakable stretch wider than `widthPt` split by hyphens into pieces
    /// that fit, so that a cell wraps it there rather than cutting it at its edge.
    QString hyphenated(const QFont& f, double widthPt, const QString& text) const {
        const QFontMetricsF m = metrics(f);
        if (widestWord(m, text) <= widthPt)
            return text;
        QString result;
        QTextBoundaryFinder breaks(QTextBoundaryFinder::Line, text);
        qsizetype from = 0;
        for (qsizetype at = breaks.toNextBoundary(); at != -1; at = breaks.toNextBoundary()) {
            QString piece = text.mid(from, at - from);
            from = at;
            while (m.horizontalAdvance(piece.trimmed()) > widthPt && piece.size() > 2) {
                // At least three letters go to the next line ("Innenrota-tion", not "-ion").
                const qsizetype most = std::max<qsizetype>(1, piece.trimmed().size() - 3);
                qsizetype fit = 1;
                while (fit + 1 <= most &&
                       m.horizontalAdvance(piece.left(fit + 1) + u'-') <= widthPt)
                    ++fit;
                result += piece.left(fit) + QStringLiteral("- ");
                piece = piece.mid(fit);
            }
            result += piece;
        }
        return result;
    }

    void addTable(Layouter& layouter, const QString& title, const std::vector<Column>& given,
                  const std::vector<QStringList>& rows, const QString& emptyText) const {
        const std::vector<Column> columns = fitted(given, rows);
        QStringList headers;
        for (const Column& c : columns)
            headers << c.header;
        const Block header = tableRow(columns, headers, true, false);
        if (rows.empty()) {
            layouter.addGroup({heading(title), textLine(emptyText, kBodySize, kMuted)});
            return;
        }
        layouter.addGroup({heading(title), header, tableRow(columns, rows.front(), false, false)});
        layouter.setRepeatedHeader(header);
        for (std::size_t i = 1; i < rows.size(); ++i)
            layouter.add(tableRow(columns, rows[i], false, i % 2 == 1));
        layouter.setRepeatedHeader(std::nullopt);
    }

    // Sections -----------------------------------------------------------------------------
    void addTitle(Layouter& layouter) const {
        layouter.add(heading(reportKind(), kTitleSize));
        QString subtitle;
        if (content.isComparison()) {
            subtitle = ReportText::tr("Session %1 (%2) compared with session %3 (%4)")
                           .arg(content.session.id)
                           .arg(dateTime(content.session.startedAtUtc))
                           .arg(content.after->id)
                           .arg(dateTime(content.after->startedAtUtc));
        } else {
            subtitle = ReportText::tr("Session %1 of %2")
                           .arg(content.session.id)
                           .arg(dateTime(content.session.startedAtUtc));
        }
        layouter.add(textLine(subtitle, kBodySize, kMuted));
        if (content.anySimulated()) {
            for (const Block& b : paragraph(
                     ReportText::tr("This report shows SIMULATED data from the built-in sensor "
                                    "simulator, not measurements of the patient."),
                     pageSize.width() - 2 * kMarginX, kBodySize, kSimulated))
                layouter.add(b);
        }
        layouter.addSpace(6.0);
    }

    /// `comparison`: the report compares two sessions, and `before` is the angle in the first
    /// (nullptr where it did not measure it).
    static HeadlineAngle headlineAngle(const ReportAngle& a, bool comparison,
                                       const ReportAngle* before) {
        HeadlineAngle h;
        h.channel = a.channel;
        h.comparison = comparison;
        if (before)
            h.beforeRangeDeg = before->rangeDeg();
        h.minDeg = a.minDeg;
        h.maxDeg = a.maxDeg;
        h.normalMinDeg = a.normalMinDeg;
        h.normalMaxDeg = a.normalMaxDeg;
        return h;
    }

    /// The result first: the affected side's changes (or, for one session, its ranges) in plain
    /// words with the normal range and the unaffected side, before any table.
    void addHeadline(Layouter& layouter) const {
        const auto affected = bodySideFromKey(content.patient.affectedSideKey);
        const ReportSession& s = content.after ? *content.after : content.session;
        std::vector<HeadlineAngle> candidates;
        for (const ReportAngle& a : s.angles) {
            const ReportAngle* before =
                content.after ? findAngle(content.session, a.channel) : nullptr;
            candidates.push_back(headlineAngle(a, content.after.has_value(), before));
        }
        const double width = pageSize.width() - 2 * kMarginX;
        std::vector<Block> blocks = {heading(headlineTitle(content.isComparison(), affected))};
        const std::vector<HeadlineAngle> chosen = headlineAngles(candidates, affected);
        if (chosen.empty()) {
            for (const Block& b :
                 paragraph(headlineEmptyText(content.isComparison(), affected), width))
                blocks.push_back(b);
        }
        for (const HeadlineAngle& angle : chosen) {
            std::optional<HeadlineAngle> other;
            if (const ReportAngle* o = findAngle(s, otherSideChannel(angle.channel)))
                other = headlineAngle(*o, false, nullptr);
            for (const Block& b :
                 paragraph(headlineLine(angle, other, affected, locale), width, kBodySize + 0.5))
                blocks.push_back(b);
        }
        // Title and first line together; the rest follows (it fits page 1 but for a very long
        // list).
        layouter.addGroup(
            {blocks.begin(), blocks.begin() + std::min<std::ptrdiff_t>(2, blocks.size())});
        for (std::size_t i = 2; i < blocks.size(); ++i)
            layouter.add(blocks[i]);
        layouter.addSpace(8.0);
    }

    void addPatient(Layouter& layouter) const {
        const ReportPatient& patient = content.patient;
        std::vector<std::pair<QString, QString>> pairs;
        pairs.emplace_back(ReportText::tr("Patient ID"), patient.clinicId);
        if (!content.pseudonymised) {
            pairs.emplace_back(ReportText::tr("Name"), patient.displayName);
            pairs.emplace_back(ReportText::tr("Date of birth"), date(patient.dateOfBirth));
        }
        pairs.emplace_back(ReportText::tr("Sex"), ReportText::sexName(patient.sexKey));
        pairs.emplace_back(ReportText::tr("Height"),
                           patient.heightM > 0.0 ? ReportText::tr("%1 cm").arg(locale.toString(
                                                       patient.heightM * 100.0, 'f', 0))
                                                 : QStringLiteral("–"));
        pairs.emplace_back(ReportText::tr("Affected side"),
                           ReportText::affectedSideName(patient.affectedSideKey));
        if (!content.pseudonymised && !patient.diagnosis.isEmpty())
            pairs.emplace_back(ReportText::tr("Diagnosis"), patient.diagnosis);
        std::vector<Block> blocks = {heading(ReportText::tr("Patient"))};
        for (const Block& b : keyValues(pairs))
            blocks.push_back(b);
        layouter.addGroup(blocks);
        if (content.pseudonymised) {
            for (const Block& b : paragraph(
                     ReportText::tr("Pseudonymised report: the name, date of birth, diagnosis and "
                                    "notes are withheld."),
                     pageSize.width() - 2 * kMarginX, kSmallSize, kMuted))
                layouter.add(b);
        }
        layouter.addSpace(6.0);
    }

    std::vector<std::pair<QString, QString>> sessionFields(const ReportSession& s) const {
        return {
            {ReportText::tr("Session"), QString::number(s.id)},
            {ReportText::tr("Date"), dateTime(s.startedAtUtc)},
            {ReportText::tr("Kind"), ReportText::sessionKindName(s.kindKey)},
            {ReportText::tr("Duration"), duration(s.durationS)},
            {ReportText::tr("Exercise"),
             s.exercise.isEmpty() ? QStringLiteral("–") : ReportText::exerciseName(s.exercise)},
            {ReportText::tr("Clinician"),
             s.clinician.isEmpty() ? QStringLiteral("–") : s.clinician},
            {ReportText::tr("Data"), s.simulated ? simulatedLabel() : ReportText::tr("Measured")},
            {ReportText::tr("Status"), ReportText::sessionStatusName(s.statusKey)},
            {ReportText::tr("Sensor source"),
             s.sourceDescription.isEmpty() ? QStringLiteral("–") : s.sourceDescription},
            {ReportText::tr("Sampling rate"),
             s.sampleRateHz > 0.0
                 ? ReportText::tr("%1 Hz").arg(locale.toString(s.sampleRateHz, 'f', 0))
                 : QStringLiteral("–")},
        };
    }

    void addSessions(Layouter& layouter) const {
        if (!content.isComparison()) {
            std::vector<Block> blocks = {heading(ReportText::tr("Session"))};
            for (const Block& b : keyValues(sessionFields(content.session)))
                blocks.push_back(b);
            layouter.addGroup(blocks);
            layouter.addSpace(6.0);
            return;
        }
        const auto before = sessionFields(content.session);
        const auto after = sessionFields(*content.after);
        std::vector<QStringList> rows;
        for (std::size_t i = 0; i < before.size(); ++i)
            rows.push_back({before[i].first, before[i].second, after[i].second});
        addTable(layouter, ReportText::tr("Sessions"),
                 {{QString(), 0.24, Qt::AlignLeft},
                  {ReportText::tr("Before"), 0.38, Qt::AlignLeft},
                  {ReportText::tr("After"), 0.38, Qt::AlignLeft}},
                 rows, QString());
        layouter.addSpace(6.0);
    }

    QStringList nodeRow(const ReportNode& node) const {
        QString calibrated = ReportText::tr("No stored calibration");
        QString gyro = QStringLiteral("–");
        QString acc = QStringLiteral("–");
        QString mag = QStringLiteral("–");
        if (node.calibration) {
            const ReportCalibration& c = *node.calibration;
            calibrated = dateTime(c.calibratedAtUtc);
            gyro = c.gyroEstimated
                       ? ReportText::tr("%1 °/s").arg(twoDigits(c.gyroBiasDegPerS, locale, 2))
                       : ReportText::tr("not estimated");
            acc = c.accFitted ? ReportText::tr("%1 m/s² residual, %2 poses")
                                    .arg(twoDigits(c.accResidualMPerS2, locale, 3))
                                    .arg(c.accPoseCount)
                              : ReportText::tr("not fitted");
            mag = c.magFitted ? ReportText::tr("%1 % spread, %2 % coverage")
                                    .arg(twoDigits(c.magResidualPercent, locale, 1))
                                    .arg(locale.toString(c.magCoveragePercent, 'f', 0))
                              : ReportText::tr("not fitted");
        }
        return {QString::number(node.nodeId),
                ReportText::segmentName(node.segment),
                node.nodeKey,
                node.postureCalibrated ? ReportText::tr("Posture calibrated")
                                       : ReportText::tr("Assumed aligned"),
                calibrated,
                gyro,
                acc,
                mag};
    }

    void addSetup(Layouter& layouter, const ReportSession& s, const QString& title) const {
        std::vector<QStringList> rows;
        for (const ReportNode& node : s.nodes)
            rows.push_back(nodeRow(node));
        addTable(layouter, title,
                 {{ReportText::tr("Node"), 0.06, Qt::AlignRight},
                  {ReportText::tr("Segment"), 0.13, Qt::AlignLeft},
                  {ReportText::tr("Sensor"), 0.12, Qt::AlignLeft},
                  {ReportText::tr("Mounting"), 0.12, Qt::AlignLeft},
                  {ReportText::tr("Calibrated"), 0.13, Qt::AlignLeft},
                  {ReportText::tr("Gyroscope bias"), 0.1, Qt::AlignLeft},
                  {ReportText::tr("Accelerometer"), 0.17, Qt::AlignLeft},
                  {ReportText::tr("Magnetometer"), 0.17, Qt::AlignLeft}},
                 rows, ReportText::tr("The session has no stored sensor setup."));
        layouter.addSpace(6.0);
    }

    /// The channels of the comparison: those of the session before, then any only after.
    std::vector<QString> comparisonChannels() const {
        std::vector<QString> channels;
        for (const ReportAngle& a : content.session.angles)
            channels.push_back(a.channel);
        if (content.after) {
            for (const ReportAngle& a : content.after->angles) {
                if (std::find(channels.begin(), channels.end(), a.channel) == channels.end())
                    channels.push_back(a.channel);
            }
        }
        return channels;
    }

    /// comparisonChannels() without, in a comparison, the angles held still in both sessions
    /// (the angle table names those in one line under it).
    std::vector<QString> chartedChannels() const {
        std::vector<QString> channels = comparisonChannels();
        if (!content.after)
            return channels;
        std::erase_if(channels, [&](const QString& channel) {
            return !moved(findAngle(content.session, channel)) &&
                   !moved(findAngle(*content.after, channel));
        });
        return channels;
    }

    /// Measured and moved (motion::isMovementRange) in that session.
    static bool moved(const ReportAngle* x) { return x && motion::isMovementRange(x->rangeDeg()); }

    static const ReportAngle* findAngle(const ReportSession& s, const QString& channel) {
        for (const ReportAngle& a : s.angles) {
            if (a.channel == channel)
                return &a;
        }
        return nullptr;
    }

    void addAngleTable(Layouter& layouter) const {
        std::vector<QStringList> rows;
        if (!content.isComparison()) {
            for (const ReportAngle& a : content.session.angles) {
                rows.push_back(
                    {ReportText::angleName(a.channel), deg(a.minDeg), deg(a.maxDeg),
                     deg(a.rangeDeg()), normalRange(a), percent(a.shareOfNormal),
                     a.outOfRangeS ? twoDigits(*a.outOfRangeS, locale, 1) : QStringLiteral("–")});
            }
            addTable(layouter, ReportText::tr("Range of motion"),
                     {{ReportText::tr("Angle"), 0.3, Qt::AlignLeft},
                      {ReportText::tr("Minimum (°)"), 0.11, Qt::AlignRight},
                      {ReportText::tr("Maximum (°)"), 0.11, Qt::AlignRight},
                      {ReportText::tr("Range (°)"), 0.11, Qt::AlignRight},
                      {ReportText::tr("Normal range, AAOS (°)"), 0.13, Qt::AlignRight},
                      {ReportText::tr("Normal range reached (%)"), 0.12, Qt::AlignRight},
                      {ReportText::tr("Outside normal (s)"), 0.12, Qt::AlignRight}},
                     rows, ReportText::tr("No angle was measured in this session."));
        } else {
            QStringList unmoved;
            for (const QString& channel : comparisonChannels()) {
                const ReportAngle* b = findAngle(content.session, channel);
                const ReportAngle* a = findAngle(*content.after, channel);
                const ReportAngle* limits = b ? b : a;
                QString change = QStringLiteral("–");
                QString changePercent = QStringLiteral("–");
                // Measured in one session only (a protocol step not performed in the other), or
                // moved in one and held still in the other (under kMinRangeForRelativeChangeDeg,
                // what noise and sway give a still joint): the sessions did not do this movement
                // alike, and a change between them would compare different exercises.
                // Held still in both sessions: no row (as on Compare, whose "show all" lists
                // them); they are named in one line under the table instead.
                const motion::PairedMovement pairing =
                    motion::pairedMovement(b ? std::optional(b->rangeDeg()) : std::nullopt,
                                           a ? std::optional(a->rangeDeg()) : std::nullopt);
                if (pairing == motion::PairedMovement::HeldStill) {
                    unmoved << ReportText::angleName(channel);
                    continue;
                }
                const bool once = pairing == motion::PairedMovement::OneSessionOnly;
                const auto rangeText = [&](const ReportAngle* x) {
                    return !x || (once && !moved(x)) ? ReportText::tr("not performed")
                                                     : deg(x->rangeDeg());
                };
                if (a && b && !once) {
                    const double diff = a->rangeDeg() - b->rangeDeg();
                    change =
                        (diff > 0.0 ? QStringLiteral("+") : QString()) + twoDigits(diff, locale, 1);
                    if (motion::isMovementRange(b->rangeDeg())) {
                        const double pct = 100.0 * diff / b->rangeDeg();
                        changePercent = (pct > 0.0 ? QStringLiteral("+") : QString()) +
                                        twoDigits(pct, locale, 0);
                    }
                }
                rows.push_back(
                    {ReportText::angleName(channel), b ? deg(b->minDeg) : QStringLiteral("–"),
                     b ? deg(b->maxDeg) : QStringLiteral("–"), rangeText(b),
                     a ? deg(a->minDeg) : QStringLiteral("–"),
                     a ? deg(a->maxDeg) : QStringLiteral("–"), rangeText(a), change, changePercent,
                     normalRange(*limits), a ? percent(a->shareOfNormal) : QStringLiteral("–")});
            }
            addTable(layouter, ReportText::tr("Range of motion, before and after"),
                     {{ReportText::tr("Angle"), 0.18, Qt::AlignLeft},
                      {ReportText::tr("Before min (°)"), 0.075, Qt::AlignRight},
                      {ReportText::tr("Before max (°)"), 0.075, Qt::AlignRight},
                      {ReportText::tr("Before range (°)"), 0.08, Qt::AlignRight},
                      {ReportText::tr("After min (°)"), 0.075, Qt::AlignRight},
                      {ReportText::tr("After max (°)"), 0.075, Qt::AlignRight},
                      {ReportText::tr("After range (°)"), 0.08, Qt::AlignRight},
                      {ReportText::tr("Change (°)"), 0.08, Qt::AlignRight},
                      {ReportText::tr("Change (%)"), 0.085, Qt::AlignRight},
                      {ReportText::tr("Normal range, AAOS (°)"), 0.1, Qt::AlignRight},
                      {ReportText::tr("Reached after (%)"), 0.085, Qt::AlignRight}},
                     rows,
                     unmoved.isEmpty() ? ReportText::tr("No angle was measured in these sessions.")
                                       : ReportText::tr("No angle moved in these sessions."));
            if (!unmoved.isEmpty()) {
                const QString text =
                    ReportText::tr("Not moved in either session (range under %1°): %2.")
                        .arg(locale.toString(motion::kMinRangeForRelativeChangeDeg, 'f', 0),
                             unmoved.join(QStringLiteral(", ")));
                for (const Block& line :
                     paragraph(text, pageSize.width() - 2 * kMarginX, kBodySize, kMuted))
                    layouter.add(line);
            }
        }
        layouter.addSpace(8.0);
    }

    /// Left vs right of every motion measured on both sides that moved on either: the affected
    /// side next to the unaffected one, the patient's own reference (the session after, in a
    /// comparison). No section when there is none.
    void addSideTable(Layouter& layouter) const {
        const ReportSession& s = content.after ? *content.after : content.session;
        const auto affected = bodySideFromKey(content.patient.affectedSideKey);
        std::vector<QString> channels;
        for (const ReportAngle& a : s.angles)
            channels.push_back(a.channel);
        const std::vector<SidePair> pairs = sidePairs(channels, affected);
        std::vector<QStringList> rows;
        for (const SidePair& pair : pairs) {
            const ReportAngle* first = findAngle(s, pair.first);
            const ReportAngle* second = findAngle(s, pair.second);
            // A motion that stayed still on both sides compares noise: left out, as on Compare.
            if (!motion::isMovementRange(std::max(first->rangeDeg(), second->rangeDeg())))
                continue;
            // The sign of the printed (rounded) difference: never "+0.0" or "-0.0".
            const double diff = std::round(10.0 * (first->rangeDeg() - second->rangeDeg())) / 10.0;
            const auto share = percentOfReference(first->rangeDeg(), second->rangeDeg());
            rows.push_back({ReportText::angleName(pair.first),
                            deg(first->minDeg) + QStringLiteral(" – ") + deg(first->maxDeg),
                            deg(first->rangeDeg()),
                            deg(second->minDeg) + QStringLiteral(" – ") + deg(second->maxDeg),
                            deg(second->rangeDeg()),
                            (diff > 0.0 ? QStringLiteral("+") : QString()) +
                                twoDigits(diff == 0.0 ? 0.0 : diff, locale, 1),
                            share ? locale.toString(*share, 'f', 0) : QStringLiteral("–")});
        }
        if (rows.empty())
            return; // nothing moved on both sides
        const QString title =
            !affected ? ReportText::tr("Left and right (no affected side recorded)")
            : *affected == BodySide::Right
                ? ReportText::tr("Affected right side, unaffected left side as the reference")
                : ReportText::tr("Affected left side, unaffected right side as the reference");
        const bool ref = affected.has_value();
        addTable(
            layouter, content.after ? ReportText::tr("%1, session after").arg(title) : title,
            {{ref ? ReportText::tr("Angle (affected side)") : ReportText::tr("Angle"), 0.24,
              Qt::AlignLeft},
             {ref ? ReportText::tr("Affected min – max (°)") : ReportText::tr("Left min – max (°)"),
              0.14, Qt::AlignRight},
             {ref ? ReportText::tr("Affected range (°)") : ReportText::tr("Left range (°)"), 0.1,
              Qt::AlignRight},
             {ref ? ReportText::tr("Reference min – max (°)")
                  : ReportText::tr("Right min – max (°)"),
              0.14, Qt::AlignRight},
             {ref ? ReportText::tr("Reference range (°)") : ReportText::tr("Right range (°)"), 0.12,
              Qt::AlignRight},
             {ref ? ReportText::tr("Difference (°)") : ReportText::tr("Left − right (°)"), 0.12,
              Qt::AlignRight},
             {ref ? ReportText::tr("Of the reference (%)") : ReportText::tr("Left of right (%)"),
              0.14, Qt::AlignRight}},
            rows, QString());
        layouter.addSpace(8.0);
    }

    // Charts -------------------------------------------------------------------------------
    static void drawLegend(QPainter& p, QPointF at, const QFont& f,
                           const std::vector<std::pair<QColor, QString>>& entries) {
        p.setFont(f);
        const QFontMetricsF fm(f, p.device());
        double x = at.x();
        for (const auto& [colour, label] : entries) {
            p.fillRect(QRectF(x, at.y() - 6.0, 10.0, 6.0), colour);
            x += 13.0;
            p.setPen(kInk);
            p.drawText(QPointF(x, at.y()), label);
            x += fm.horizontalAdvance(label) + 12.0;
        }
    }

    /// Bars of the range reached per angle over the normal range: one row block per angle under
    /// a header with the degree axis.
    void addRangeChart(Layouter& layouter) const {
        const std::vector<QString> channels = chartedChannels();
        if (channels.empty())
            return;
        double lo = 0.0;
        double hi = 0.0;
        for (const QString& channel : channels) {
            for (const ReportSession* s :
                 {&content.session, content.after ? &*content.after : nullptr}) {
                if (!s)
                    continue;
                if (const ReportAngle* a = findAngle(*s, channel)) {
                    for (std::optional<double> v :
                         {a->minDeg, a->maxDeg, a->normalMinDeg, a->normalMaxDeg}) {
                        if (v) {
                            lo = std::min(lo, *v);
                            hi = std::max(hi, *v);
                        }
                    }
                }
            }
        }
        const double step = niceStep(hi - lo, 8);
        lo = std::floor(lo / step) * step;
        hi = std::ceil(hi / step) * step;
        if (hi <= lo)
            hi = lo + step;
        const double labelWidth = 150.0;
        const bool comparison = content.isComparison();
        const QFont small = font(kSmallSize);
        const QFont label = font(kTableSize);
        const QLocale loc = locale;
        auto xOf = [lo, hi, labelWidth](const QRectF& r, double value) {
            const double plotLeft = r.left() + labelWidth;
            return plotLeft + (value - lo) / (hi - lo) * (r.right() - 8.0 - plotLeft);
        };
        std::vector<std::pair<QColor, QString>> legend = {
            {kNormalFill, ReportText::tr("Normal range (AAOS)")}};
        if (comparison) {
            legend.emplace_back(kBefore, ReportText::tr("Before"));
            legend.emplace_back(kAfter, ReportText::tr("After"));
        } else {
            legend.emplace_back(kBefore, ReportText::tr("Range reached"));
        }
        const Block header{
            28.0, [=](QPainter& p, const QRectF& r) {
                drawLegend(p, QPointF(r.left() + labelWidth, r.top() + 9.0), small, legend);
                p.setFont(small);
                p.setPen(kMuted);
                for (double v = lo; v <= hi + 1e-9; v += step) {
                    const double x = xOf(r, v);
                    p.drawText(QRectF(x - 20.0, r.top() + 13.0, 40.0, 12.0), Qt::AlignCenter,
                               twoDigits(v, loc, 0) + QStringLiteral("°"));
                }
                p.setPen(QPen(kRule, 0.5));
                p.drawLine(QPointF(r.left(), r.bottom()), QPointF(r.right(), r.bottom()));
            }};
        const double rowHeight = comparison ? 17.0 : 13.0;
        std::vector<Block> rows;
        for (const QString& channel : channels) {
            const ReportAngle* b = findAngle(content.session, channel);
            const ReportAngle* a = comparison ? findAngle(*content.after, channel) : nullptr;
            const ReportAngle limits = b ? *b : *a;
            const std::optional<ReportAngle> before =
                b ? std::optional<ReportAngle>(*b) : std::nullopt;
            const std::optional<ReportAngle> after =
                a ? std::optional<ReportAngle>(*a) : std::nullopt;
            const QString name = ReportText::angleName(channel);
            rows.push_back(
                {rowHeight, [=](QPainter& p, const QRectF& r) {
                     p.setFont(label);
                     p.setPen(kInk);
                     p.drawText(QRectF(r.left(), r.top(), labelWidth - 6.0, r.height()),
                                Qt::AlignLeft | Qt::AlignVCenter, name);
                     p.setPen(QPen(kRule, 0.3));
                     for (double v = lo; v <= hi + 1e-9; v += step) {
                         const double x = xOf(r, v);
                         p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
                     }
                     if (limits.normalMinDeg && limits.normalMaxDeg) {
                         const double x0 = xOf(r, *limits.normalMinDeg);
                         const double x1 = xOf(r, *limits.normalMaxDeg);
                         p.fillRect(QRectF(x0, r.top() + 1.5, x1 - x0, r.height() - 3.0),
                                    kNormalFill);
                     }
                     const double barHeight = comparison ? 5.0 : 6.0;
                     auto bar = [&](const std::optional<ReportAngle>& s, double y, QColor colour) {
                         if (!s || !s->minDeg || !s->maxDeg)
                             return;
                         const double x0 = xOf(r, *s->minDeg);
                         const double x1 = xOf(r, *s->maxDeg);
                         p.fillRect(QRectF(x0, y, std::max(0.8, x1 - x0), barHeight), colour);
                     };
                     const double mid = r.center().y();
                     if (comparison) {
                         bar(before, mid - barHeight - 0.5, kBefore);
                         bar(after, mid + 0.5, kAfter);
                     } else {
                         bar(before, mid - barHeight / 2.0, kBefore);
                     }
                 }});
        }
        layouter.addGroup(
            {heading(comparison ? ReportText::tr("Range reached, before and after")
                                : ReportText::tr("Range reached against the normal range")),
             header, rows.front()});
        layouter.setRepeatedHeader(header);
        for (std::size_t i = 1; i < rows.size(); ++i)
            layouter.add(rows[i]);
        layouter.setRepeatedHeader(std::nullopt);
        layouter.addSpace(8.0);
    }

    struct Axis {
        double lo = 0.0;
        double hi = 1.0;
        double step = 1.0;
    };
    static Axis axisFor(double lo, double hi, int ticks) {
        if (!(hi > lo)) {
            lo -= 1.0;
            hi += 1.0;
        }
        Axis axis;
        axis.step = niceStep(hi - lo, ticks);
        axis.lo = std::floor(lo / axis.step) * axis.step;
        axis.hi = std::ceil(hi / axis.step) * axis.step;
        return axis;
    }

    /// One chart of an angle's curve (or the two curves of a comparison) over time.
    Block curveChart(const QString& channel, const ReportCurve* before, const ReportCurve* after,
                     const ReportAngle* limits, const std::vector<ReportMarker>& markers) const {
        double tMax = 1.0;
        double vLo = 0.0;
        double vHi = 0.0;
        for (const ReportCurve* c : {before, after}) {
            if (!c)
                continue;
            if (!c->timeS.empty())
                tMax = std::max(tMax, c->timeS.back());
            for (double v : c->valuesDeg) {
                vLo = std::min(vLo, v);
                vHi = std::max(vHi, v);
            }
        }
        if (limits && limits->normalMinDeg && limits->normalMaxDeg) {
            vLo = std::min(vLo, *limits->normalMinDeg);
            vHi = std::max(vHi, *limits->normalMaxDeg);
        }
        const Axis y = axisFor(vLo, vHi, 5);
        const Axis x = axisFor(0.0, tMax, 8);
        const QFont small = font(kSmallSize);
        const QFont titleFont = font(kTableSize, true);
        const QString title = ReportText::angleName(channel);
        const QString xLabel = ReportText::tr("Time (s)");
        const QString yLabel = ReportText::tr("Angle (°)");
        const std::optional<ReportCurve> b =
            before ? std::optional<ReportCurve>(*before) : std::nullopt;
        const std::optional<ReportCurve> a =
            after ? std::optional<ReportCurve>(*after) : std::nullopt;
        const std::optional<double> limitLo = limits ? limits->normalMinDeg : std::nullopt;
        const std::optional<double> limitHi = limits ? limits->normalMaxDeg : std::nullopt;
        const QLocale loc = locale;
        std::vector<std::pair<QColor, QString>> legend;
        if (a) {
            legend = {{kBefore, ReportText::tr("Before")}, {kAfter, ReportText::tr("After")}};
        }
        legend.emplace_back(kLimit, ReportText::tr("Normal limits"));
        return {
            150.0, [=](QPainter& p, const QRectF& r) {
                p.setFont(titleFont);
                p.setPen(kInk);
                p.drawText(QRectF(r.left(), r.top(), r.width(), 14.0),
                           Qt::AlignLeft | Qt::AlignVCenter, title);
                drawLegend(p, QPointF(r.left() + 200.0, r.top() + 10.0), small, legend);
                const QRectF plot(r.left() + 34.0, r.top() + 18.0, r.width() - 42.0,
                                  r.height() - 44.0);
                auto px = [&](double t) {
                    return plot.left() + (t - x.lo) / (x.hi - x.lo) * plot.width();
                };
                auto py = [&](double v) {
                    return plot.bottom() - (v - y.lo) / (y.hi - y.lo) * plot.height();
                };
                p.setFont(small);
                for (double v = y.lo; v <= y.hi + 1e-9; v += y.step) {
                    p.setPen(QPen(kRule, 0.3));
                    p.drawLine(QPointF(plot.left(), py(v)), QPointF(plot.right(), py(v)));
                    p.setPen(kMuted);
                    p.drawText(QRectF(r.left(), py(v) - 6.0, 31.0, 12.0),
                               Qt::AlignRight | Qt::AlignVCenter, twoDigits(v, loc, 0));
                }
                for (double t = x.lo; t <= x.hi + 1e-9; t += x.step) {
                    p.setPen(QPen(kRule, 0.3));
                    p.drawLine(QPointF(px(t), plot.top()), QPointF(px(t), plot.bottom()));
                    p.setPen(kMuted);
                    p.drawText(QRectF(px(t) - 20.0, plot.bottom() + 2.0, 40.0, 10.0),
                               Qt::AlignCenter, twoDigits(t, loc, 0));
                }
                p.drawText(QRectF(plot.left(), plot.bottom() + 12.0, plot.width(), 10.0),
                           Qt::AlignCenter, xLabel);
                p.save();
                p.translate(r.left() + 6.0, plot.center().y());
                p.rotate(-90.0);
                p.drawText(QRectF(-40.0, -6.0, 80.0, 10.0), Qt::AlignCenter, yLabel);
                p.restore();
                p.setPen(QPen(kLimit, 0.8, Qt::DashLine));
                for (std::optional<double> limit : {limitLo, limitHi}) {
                    if (limit)
                        p.drawLine(QPointF(plot.left(), py(*limit)),
                                   QPointF(plot.right(), py(*limit)));
                }
                p.setPen(QPen(kMuted, 0.5, Qt::DotLine));
                for (const ReportMarker& m : markers) {
                    if (m.timeS >= x.lo && m.timeS <= x.hi) {
                        p.drawLine(QPointF(px(m.timeS), plot.top()),
                                   QPointF(px(m.timeS), plot.bottom()));
                    }
                }
                p.save();
                p.setClipRect(plot);
                p.setRenderHint(QPainter::Antialiasing, true);
                for (const auto& [curve, colour] : {std::pair{b, kBefore}, std::pair{a, kAfter}}) {
                    if (!curve || curve->timeS.empty())
                        continue;
                    QPainterPath path;
                    path.moveTo(px(curve->timeS.front()), py(curve->valuesDeg.front()));
                    for (std::size_t i = 1; i < curve->timeS.size(); ++i)
                        path.lineTo(px(curve->timeS[i]), py(curve->valuesDeg[i]));
                    p.setPen(QPen(colour, 0.8));
                    p.drawPath(path);
                }
                p.restore();
            }};
    }

    static const ReportCurve* findCurve(const ReportSession& s, const QString& channel) {
        for (const ReportCurve& c : s.curves) {
            if (c.channel == channel)
                return &c;
        }
        return nullptr;
    }

    void addCurves(Layouter& layouter) const {
        std::vector<QString> channels;
        for (const ReportCurve& c : content.session.curves)
            channels.push_back(c.channel);
        if (content.after) {
            for (const ReportCurve& c : content.after->curves) {
                if (std::find(channels.begin(), channels.end(), c.channel) == channels.end())
                    channels.push_back(c.channel);
            }
        }
        if (channels.empty())
            return;
        bool first = true;
        for (const QString& channel : channels) {
            const ReportCurve* b = findCurve(content.session, channel);
            const ReportCurve* a = content.after ? findCurve(*content.after, channel) : nullptr;
            const ReportAngle* limits = findAngle(content.session, channel);
            if (!limits && content.after)
                limits = findAngle(*content.after, channel);
            const std::vector<ReportMarker> markers =
                content.isComparison() ? std::vector<ReportMarker>{} : content.session.markers;
            const Block chart = curveChart(channel, b, a, limits, markers);
            if (first) {
                const QString title =
                    content.byProtocolStep
                        ? ReportText::tr(
                              "Angle curves by protocol step (time from the step's start)")
                    : content.isComparison()
                        ? ReportText::tr(
                              "Angle curves, whole sessions (time from each session's start)")
                        : ReportText::tr("Angle curves (dotted lines: markers)");
                layouter.addGroup({heading(title), chart});
                first = false;
            } else {
                layouter.add(chart);
            }
            layouter.addSpace(4.0);
        }
        layouter.addSpace(6.0);
    }

    void addTrend(Layouter& layouter) const {
        std::vector<ReportTrend> trends;
        for (const ReportTrend& t : content.trends) {
            if (!t.points.empty())
                trends.push_back(t);
        }
        if (trends.empty())
            return;
        std::size_t sessionCount = 0;
        QDateTime first;
        QDateTime last;
        double vHi = 0.0;
        for (const ReportTrend& t : trends) {
            sessionCount = std::max(sessionCount, t.points.size());
            for (const ReportTrendPoint& point : t.points) {
                if (!first.isValid() || point.startedAtUtc < first)
                    first = point.startedAtUtc;
                if (!last.isValid() || point.startedAtUtc > last)
                    last = point.startedAtUtc;
                vHi = std::max(vHi, point.rangeDeg);
            }
        }
        const QString title = ReportText::tr("Trend of the range over the patient's sessions");
        if (sessionCount < 2) {
            layouter.addGroup(
                {heading(title), textLine(ReportText::tr("Only one session so far: no trend yet."),
                                          kBodySize, kMuted)});
            layouter.addSpace(6.0);
            return;
        }
        const Axis y = axisFor(0.0, vHi, 5);
        const double spanS = std::max(1.0, static_cast<double>(first.secsTo(last)));
        const QFont small = font(kSmallSize);
        const QLocale loc = locale;
        std::vector<std::pair<QColor, QString>> legend;
        for (std::size_t i = 0; i < trends.size() && i < kSeries.size(); ++i)
            legend.emplace_back(kSeries[i], ReportText::angleName(trends[i].channel));
        const QString yLabel = ReportText::tr("Range (°)");
        const bool yearOnly = content.pseudonymised;
        const Block chart{
            170.0, [=](QPainter& p, const QRectF& r) {
                drawLegend(p, QPointF(r.left() + 34.0, r.top() + 8.0), small, legend);
                const QRectF plot(r.left() + 34.0, r.top() + 18.0, r.width() - 50.0,
                                  r.height() - 40.0);
                auto px = [&](const QDateTime& t) {
                    return plot.left() +
                           static_cast<double>(first.secsTo(t)) / spanS * plot.width();
                };
                auto py = [&](double v) {
                    return plot.bottom() - (v - y.lo) / (y.hi - y.lo) * plot.height();
                };
                p.setFont(small);
                for (double v = y.lo; v <= y.hi + 1e-9; v += y.step) {
                    p.setPen(QPen(kRule, 0.3));
                    p.drawLine(QPointF(plot.left(), py(v)), QPointF(plot.right(), py(v)));
                    p.setPen(kMuted);
                    p.drawText(QRectF(r.left(), py(v) - 6.0, 31.0, 12.0),
                               Qt::AlignRight | Qt::AlignVCenter, twoDigits(v, loc, 0));
                }
                p.save();
                p.translate(r.left() + 6.0, plot.center().y());
                p.rotate(-90.0);
                p.drawText(QRectF(-40.0, -6.0, 80.0, 10.0), Qt::AlignCenter, yLabel);
                p.restore();
                // Date labels under the sessions of the first series, thinned to fit.
                p.setPen(kMuted);
                double lastLabelRight = -1e9;
                // Two sessions of one day are told apart by their time.
                bool sameDay = false;
                const auto& points = trends.front().points;
                for (std::size_t i = 1; i < points.size(); ++i) {
                    sameDay = sameDay || points[i].startedAtUtc.toLocalTime().date() ==
                                             points[i - 1].startedAtUtc.toLocalTime().date();
                }
                for (const ReportTrendPoint& point : points) {
                    const double x = px(point.startedAtUtc);
                    const QDateTime local = point.startedAtUtc.toLocalTime();
                    const QString text = yearOnly ? QString::number(local.date().year())
                                         : sameDay
                                             ? local.toString(QStringLiteral("yyyy-MM-dd HH:mm"))
                                             : local.date().toString(Qt::ISODate);
                    const double w = QFontMetricsF(small, p.device()).horizontalAdvance(text);
                    if (x - w / 2.0 > lastLabelRight + 4.0) {
                        p.drawText(QRectF(x - w / 2.0 - 2.0, plot.bottom() + 3.0, w + 4.0, 10.0),
                                   Qt::AlignCenter, text);
                        lastLabelRight = x + w / 2.0;
                    }
                }
                p.setRenderHint(QPainter::Antialiasing, true);
                for (std::size_t i = 0; i < trends.size() && i < kSeries.size(); ++i) {
                    QPainterPath path;
                    bool started = false;
                    for (const ReportTrendPoint& point : trends[i].points) {
                        const QPointF at(px(point.startedAtUtc), py(point.rangeDeg));
                        if (started)
                            path.lineTo(at);
                        else
                            path.moveTo(at);
                        started = true;
                    }
                    p.setPen(QPen(kSeries[i], 1.0));
                    p.setBrush(Qt::NoBrush);
                    p.drawPath(path);
                    p.setBrush(kSeries[i]);
                    for (const ReportTrendPoint& point : trends[i].points)
                        p.drawEllipse(QPointF(px(point.startedAtUtc), py(point.rangeDeg)), 1.8,
                                      1.8);
                }
                p.setBrush(Qt::NoBrush);
            }};
        layouter.addGroup({heading(title), chart});
        layouter.addSpace(8.0);
    }

    void addMarkers(Layouter& layouter, const ReportSession& s, const QString& title) const {
        std::vector<QStringList> rows;
        for (const ReportMarker& m : s.markers)
            rows.push_back({twoDigits(m.timeS, locale, 1), m.label});
        addTable(layouter, title,
                 {{ReportText::tr("Time (s)"), 0.15, Qt::AlignRight},
                  {ReportText::tr("Marker"), 0.85, Qt::AlignLeft}},
                 rows, ReportText::tr("No markers were set in this session."));
        layouter.addSpace(6.0);
    }

    void addNotes(Layouter& layouter, const ReportSession& s, const QString& title) const {
        const double width = pageSize.width() - 2 * kMarginX;
        if (content.pseudonymised) {
            layouter.addGroup(
                {heading(title), textLine(ReportText::tr("Withheld in a pseudonymised report."),
                                          kBodySize, kMuted)});
        } else if (s.notes.trimmed().isEmpty()) {
            layouter.addGroup(
                {heading(title), textLine(ReportText::tr("No notes."), kBodySize, kMuted)});
        } else {
            const std::vector<Block> lines = paragraph(s.notes, width);
            layouter.addGroup({heading(title), lines.front()});
            for (std::size_t i = 1; i < lines.size(); ++i)
                layouter.add(lines[i]);
        }
        layouter.addSpace(6.0);
    }

    void layout() {
        const QRectF contentRect(kMarginX, kHeaderTop + kHeaderHeight + kContentGap,
                                 pageSize.width() - 2 * kMarginX,
                                 pageSize.height() - (kHeaderTop + kHeaderHeight + kContentGap) -
                                     kFooterHeight - kContentGap);
        Layouter layouter(contentRect);
        addTitle(layouter);
        addHeadline(layouter);
        addPatient(layouter);
        addSessions(layouter);
        addAngleTable(layouter);
        addSideTable(layouter);
        addRangeChart(layouter);
        addCurves(layouter);
        addTrend(layouter);
        if (content.isComparison()) {
            addSetup(layouter, content.session,
                     ReportText::tr("Sensor setup and calibration, before (session %1)")
                         .arg(content.session.id));
            addSetup(layouter, *content.after,
                     ReportText::tr("Sensor setup and calibration, after (session %1)")
                         .arg(content.after->id));
            addMarkers(layouter, content.session,
                       ReportText::tr("Markers, before (session %1)").arg(content.session.id));
            addMarkers(layouter, *content.after,
                       ReportText::tr("Markers, after (session %1)").arg(content.after->id));
            addNotes(
                layouter, content.session,
                ReportText::tr("Clinician's notes, before (session %1)").arg(content.session.id));
            addNotes(
                layouter, *content.after,
                ReportText::tr("Clinician's notes, after (session %1)").arg(content.after->id));
        } else {
            addSetup(layouter, content.session, ReportText::tr("Sensor setup and calibration"));
            addMarkers(layouter, content.session, ReportText::tr("Markers"));
            addNotes(layouter, content.session, ReportText::tr("Clinician's notes"));
        }
        pages = layouter.takePages();
    }

    // Page furniture -----------------------------------------------------------------------
    void paintHeader(QPainter& p) const {
        const QRectF band(kMarginX, kHeaderTop, pageSize.width() - 2 * kMarginX, kHeaderHeight);
        double textLeft = band.left();
        if (!content.clinicLogo.isNull()) {
            const QSizeF logo = QSizeF(content.clinicLogo.size())
                                    .scaled(QSizeF(90.0, kHeaderHeight - 6.0), Qt::KeepAspectRatio);
            p.drawImage(QRectF(band.topLeft(), logo), content.clinicLogo);
            textLeft += logo.width() + 8.0;
        }
        const QRectF textRect(textLeft, band.top(), band.right() - textLeft - 130.0,
                              kHeaderHeight - 6.0);
        p.setPen(kInk);
        p.setFont(font(10.5, true));
        p.drawText(textRect, Qt::AlignLeft | Qt::AlignTop,
                   content.clinicName.isEmpty() ? ReportText::tr("RehabMotion")
                                                : content.clinicName);
        p.setFont(font(kSmallSize));
        p.setPen(kMuted);
        p.drawText(textRect, Qt::AlignLeft | Qt::AlignBottom, reportKind());
        if (content.anySimulated()) {
            const QFont f = font(10.0, true);
            const QString text = simulatedLabel();
            const double w = metrics(f).horizontalAdvance(text) + 14.0;
            const QRectF badge(band.right() - w, band.top() + 2.0, w, 18.0);
            p.setPen(QPen(kSimulated, 1.2));
            p.setBrush(Qt::NoBrush);
            p.drawRect(badge);
            p.setFont(f);
            p.setPen(kSimulated);
            p.drawText(badge, Qt::AlignCenter, text);
        }
        p.setPen(QPen(kRule, 0.8));
        p.drawLine(QPointF(band.left(), band.bottom()), QPointF(band.right(), band.bottom()));
    }

    void paintFooter(QPainter& p, int pageIndex) const {
        const double top = pageSize.height() - kFooterHeight;
        const QRectF band(kMarginX, top, pageSize.width() - 2 * kMarginX, 14.0);
        p.setPen(QPen(kRule, 0.8));
        p.drawLine(QPointF(band.left(), top - 4.0), QPointF(band.right(), top - 4.0));
        p.setFont(font(kSmallSize));
        p.setPen(kMuted);
        const QDateTime printed =
            options.printedAt.isValid() ? options.printedAt : QDateTime::currentDateTime();
        const QString version = options.softwareVersion.isEmpty()
                                    ? QCoreApplication::applicationVersion()
                                    : options.softwareVersion;
        QString left = ReportText::tr("Patient %1 · Printed %2 · RehabMotion %3")
                           .arg(content.patient.clinicId, dateTime(printed.toUTC()), version);
        if (content.anySimulated())
            left += QStringLiteral(" · ") + simulatedLabel();
        p.drawText(band, Qt::AlignLeft | Qt::AlignVCenter, left);
        p.drawText(band, Qt::AlignRight | Qt::AlignVCenter,
                   ReportText::tr("Page %1 of %2").arg(pageIndex + 1).arg(pages.size()));
    }
};

ReportDocument::ReportDocument(ReportContent content, ReportOptions options)
    : m_impl(std::make_unique<Impl>()) {
    m_impl->content = std::move(content);
    m_impl->options = std::move(options);
    m_impl->locale = QLocale(m_impl->options.language);
    m_impl->families = reportFontFamilies(m_impl->options.language);
    m_impl->pageSize = m_impl->options.paper == PaperSize::Letter
                           ? QSizeF(kLetterWidthPt, kLetterHeightPt)
                           : QSizeF(kA4WidthPt, kA4HeightPt);
    m_impl->layout();
}

ReportDocument::~ReportDocument() = default;
ReportDocument::ReportDocument(ReportDocument&&) noexcept = default;
ReportDocument& ReportDocument::operator=(ReportDocument&&) noexcept = default;

int ReportDocument::pageCount() const {
    return static_cast<int>(m_impl->pages.size());
}

QSizeF ReportDocument::pageSizePt() const {
    return m_impl->pageSize;
}

void ReportDocument::paintPage(int pageIndex, QPainter& painter) const {
    if (pageIndex < 0 || pageIndex >= pageCount())
        return;
    painter.save();
    painter.setRenderHint(QPainter::TextAntialiasing, true);
    m_impl->paintHeader(painter);
    for (const PlacedBlock& block : m_impl->pages[static_cast<std::size_t>(pageIndex)]) {
        painter.save();
        block.paint(painter, block.rect);
        painter.restore();
    }
    m_impl->paintFooter(painter, pageIndex);
    painter.restore();
}

QImage ReportDocument::pageImage(int pageIndex, double dotsPerInch) const {
    const double scale = dotsPerInch / 72.0;
    QImage image(static_cast<int>(std::ceil(m_impl->pageSize.width() * scale)),
                 static_cast<int>(std::ceil(m_impl->pageSize.height() * scale)),
                 QImage::Format_ARGB32_Premultiplied);
    image.setDotsPerMeterX(kDotsPerMeterAt72Dpi);
    image.setDotsPerMeterY(kDotsPerMeterAt72Dpi);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.scale(scale, scale);
    paintPage(pageIndex, painter);
    painter.end();
    return image;
}

QString ReportDocument::title() const {
    const ReportContent& c = m_impl->content;
    if (c.isComparison()) {
        return ReportText::tr("RehabMotion comparison, patient %1, sessions %2 and %3")
            .arg(c.patient.clinicId)
            .arg(c.session.id)
            .arg(c.after->id);
    }
    return ReportText::tr("RehabMotion report, patient %1, session %2")
        .arg(c.patient.clinicId)
        .arg(c.session.id);
}

Result<void> ReportDocument::writePdf(const QString& filePath) const {
    if (QFileInfo(filePath).isDir()) {
        return fail(
            ReportText::tr("Could not write %1: it is a folder.").arg(filePath).toStdString());
    }
    // QSaveFile renames the finished file over the target, so a failure keeps an earlier report.
    QSaveFile file(filePath);
    // A report leaves the clinic: owner-only (0600), whatever the umask (export_data.h).
    if (!file.open(QIODevice::WriteOnly) || !restrictToOwner(file)) {
        const QString reason = file.errorString();
        file.cancelWriting();
        return fail(ReportText::tr("Could not write %1: %2").arg(filePath, reason).toStdString());
    }
    {
        QPdfWriter writer(&file);
        writer.setResolution(72);
        writer.setPageSize(QPageSize(m_impl->options.paper == PaperSize::Letter ? QPageSize::Letter
                                                                                : QPageSize::A4));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0), QPageLayout::Point);
        writer.setTitle(title());
        const QString version = m_impl->options.softwareVersion.isEmpty()
                                    ? QCoreApplication::applicationVersion()
                                    : m_impl->options.softwareVersion;
        writer.setCreator(QStringLiteral("RehabMotion %1").arg(version));
        QPainter painter;
        if (!painter.begin(&writer)) {
            file.cancelWriting();
            return fail(ReportText::tr("Could not write %1: the PDF could not be started.")
                            .arg(filePath)
                            .toStdString());
        }
        for (int i = 0; i < pageCount(); ++i) {
            if (i > 0)
                writer.newPage();
            paintPage(i, painter);
        }
        painter.end();
    }
    if (!file.commit()) {
        return fail(ReportText::tr("Could not write %1: %2")
                        .arg(filePath, file.errorString())
                        .toStdString());
    }
    return {};
}

} // namespace rehab::reporting
