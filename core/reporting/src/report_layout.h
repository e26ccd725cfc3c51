// The PDF report's small layout engine (issue 21: the report as content, a layout engine and
// sections). A report is a column of blocks (headings, text lines, table rows, chart rows), each
// with its height and a paint function; the Layouter stacks them onto pages, starting a new page
// where the next block does not fit and repeating a table's header row there. The Typesetter
// holds the fonts and the page size and builds those blocks: text wrapped to a width, key/value
// rows, and tables whose columns are fitted to their words. Nothing here knows what a report says.
// Private to rehab_reporting.
#pragma once

#include <QColor>
#include <QFont>
#include <QFontMetricsF>
#include <QImage>
#include <QLocale>
#include <QPainter>
#include <QRectF>
#include <QSizeF>
#include <QString>
#include <QStringList>
#include <QTextOption>
#include <array>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

namespace rehab::reporting::layout {

// Page geometry, points.
inline constexpr double kMarginX = 42.0;
inline constexpr double kHeaderTop = 26.0;
inline constexpr double kHeaderHeight = 38.0;
inline constexpr double kFooterHeight = 30.0;
inline constexpr double kContentGap = 12.0;

// Type sizes, points.
inline constexpr double kTitleSize = 16.0;
inline constexpr double kHeadingSize = 11.5;
inline constexpr double kBodySize = 9.0;
inline constexpr double kTableSize = 7.8;
inline constexpr double kCellPadPt = 2.5; // a table cell's inner margin, each side
inline constexpr double kSmallSize = 7.0;

inline const QColor kInk(0x1a, 0x20, 0x2c);
inline const QColor kMuted(0x5a, 0x67, 0x78);
inline const QColor kRule(0xcb, 0xd5, 0xe0);
inline const QColor kHeaderFill(0xe8, 0xee, 0xf5);
inline const QColor kStripe(0xf6, 0xf8, 0xfb);
inline const QColor kNormalFill(0xdc, 0xe3, 0xec);
inline const QColor kBefore(0x2b, 0x6c, 0xb0);
inline const QColor kAfter(0xdd, 0x6b, 0x20);
inline const QColor kLimit(0xc5, 0x30, 0x30);
inline const QColor kSimulated(0xc5, 0x30, 0x30);
inline const std::array<QColor, 4> kSeries = {QColor(0x2b, 0x6c, 0xb0), QColor(0xdd, 0x6b, 0x20),
                                              QColor(0x2f, 0x85, 0x5a), QColor(0x80, 0x5a, 0xd5)};

inline constexpr double kA4WidthPt = 595.0;
inline constexpr double kA4HeightPt = 842.0;
inline constexpr double kLetterWidthPt = 612.0;
inline constexpr double kLetterHeightPt = 792.0;

// Fonts are measured on, and painted to, devices of 72 dots per inch, so that a point is one
// device unit everywhere: the PDF writer runs at 72 dpi and the preview scales its painter.
inline constexpr int kDotsPerMeterAt72Dpi = 2835; // 72 / 0.0254

/// A 1x1 image at 72 dpi to measure text on.
QImage measuringDevice();

/// `value` with `decimals` decimals in the report's language, never "-0.0".
QString twoDigits(double value, const QLocale& locale, int decimals = 1);
/// A round axis step (1, 2, 2.5 or 5 times a power of ten) giving about `targetTicks` ticks.
double niceStep(double span, int targetTicks);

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

/// Fonts, measuring, and the blocks a report is built of, at one page size.
class Typesetter {
public:
    // Fonts --------------------------------------------------------------------------------
    QFont font(double sizePt, bool bold = false) const;
    QFontMetricsF metrics(const QFont& f) const { return QFontMetricsF(f, &measure); }
    double textHeight(const QFont& f, double width, const QString& text) const;
    /// A table cell wraps between words and, only where one word is wider than its cell (a German
    /// compound in a narrow column), inside that word: never cut at the cell's edge.
    static QTextOption cellOption(Qt::Alignment align);
    double cellHeight(const QFont& f, double width, const QString& text) const;
    /// The lines the text wraps into at `width`.
    QStringList wrapLines(const QFont& f, double width, const QString& text) const;
    // Building blocks ----------------------------------------------------------------------
    Block space(double h) const;
    Block heading(const QString& text, double size = kHeadingSize) const;
    Block textLine(const QString& text, double size = kBodySize, QColor colour = kInk) const;
    std::vector<Block> paragraph(const QString& text, double width, double size = kBodySize,
                                 QColor colour = kInk) const;
    /// Two label/value pairs per row.
    std::vector<Block> keyValues(const std::vector<std::pair<QString, QString>>& pairs) const;
    Block tableRow(const std::vector<Column>& columns, const QStringList& given, bool header,
                   bool stripe) const;
    /// The widest stretch of `text` between two line-break opportunities (Unicode UAX #14:
    /// spaces in German, between any two characters in Chinese).
    static double widestWord(const QFontMetricsF& m, const QString& text);
    /// The shares moved towards `need` (each column's share of the width): a column too narrow
    /// takes what it lacks from the columns with room above their own need, in proportion.
    static void widen(std::vector<Column>& columns, const std::vector<double>& need);
    /// The columns with their shares moved so that words are not broken: first every header's
    /// longest word (German "Änderung", "Normbereich," are single words that word wrap cannot
    /// break, and a header broken inside a word misreads every row), then, from the room left,
    /// every cell's longest word ("Horizontalabduktion"). A cell word that still does not fit is
    /// hyphenated (hyphenated()).
    std::vector<Column> fitted(std::vector<Column> columns,
                               const std::vector<QStringList>& rows) const;
    /// `text` with every unbreakable stretch wider than `widthPt` split by hyphens into pieces
    /// that fit, so that a cell wraps it there rather than cutting it at its edge.
    QString hyphenated(const QFont& f, double widthPt, const QString& text) const;
    void addTable(Layouter& layouter, const QString& title, const std::vector<Column>& given,
                  const std::vector<QStringList>& rows, const QString& emptyText) const;

    QStringList families; ///< font families in fallback order (reportFontFamilies())
    QImage measure = measuringDevice();
    QSizeF pageSize; ///< points
};

} // namespace rehab::reporting::layout
