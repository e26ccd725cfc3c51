// The report's layout engine: measuring, wrapping and table fitting (see the header).
#include "report_layout.h"

#include <QFontDatabase>
#include <QPainterPath>
#include <QTextBoundaryFinder>
#include <QTextLayout>
#include <algorithm>
#include <cmath>

namespace rehab::reporting::layout {

QImage measuringDevice() {
    QImage image(1, 1, QImage::Format_ARGB32_Premultiplied);
    image.setDotsPerMeterX(kDotsPerMeterAt72Dpi);
    image.setDotsPerMeterY(kDotsPerMeterAt72Dpi);
    return image;
}

QString twoDigits(double value, const QLocale& locale, int decimals) {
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

QFont Typesetter::font(double sizePt, bool bold) const {
    QFont f;
    f.setFamilies(families);
    f.setPointSizeF(sizePt);
    f.setBold(bold);
    f.setHintingPreference(QFont::PreferNoHinting);
    return f;
}

double Typesetter::textHeight(const QFont& f, double width, const QString& text) const {
    return metrics(f)
        .boundingRect(QRectF(0, 0, std::max(1.0, width), 1e6), Qt::TextWordWrap, text)
        .height();
}

QTextOption Typesetter::cellOption(Qt::Alignment align) {
    QTextOption option(align);
    option.setWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
    return option;
}

double Typesetter::cellHeight(const QFont& f, double width, const QString& text) const {
    QPainter painter(const_cast<QImage*>(&measure));
    painter.setFont(f);
    return painter
        .boundingRect(QRectF(0, 0, std::max(1.0, width), 1e6), text,
                      cellOption(Qt::AlignLeft | Qt::AlignTop))
        .height();
}

QStringList Typesetter::wrapLines(const QFont& f, double width, const QString& text) const {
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

Block Typesetter::space(double h) const {
    return {h, [](QPainter&, const QRectF&) {
            }};
}

Block Typesetter::heading(const QString& text, double size) const {
    const QFont f = font(size, true);
    const double h = metrics(f).height() + 8.0;
    return {h, [f, text](QPainter& p, const QRectF& r) {
                p.setFont(f);
                p.setPen(kInk);
                p.drawText(QRectF(r.left(), r.top() + 4.0, r.width(), r.height() - 4.0),
                           Qt::AlignLeft | Qt::AlignTop, text);
            }};
}

Block Typesetter::textLine(const QString& text, double size, QColor colour) const {
    const QFont f = font(size);
    const double h = metrics(f).lineSpacing() + 1.0;
    return {h, [f, text, colour](QPainter& p, const QRectF& r) {
                p.setFont(f);
                p.setPen(colour);
                p.drawText(r, Qt::AlignLeft | Qt::AlignVCenter, text);
            }};
}

std::vector<Block> Typesetter::paragraph(const QString& text, double width, double size,
                                         QColor colour) const {
    std::vector<Block> blocks;
    for (const QString& line : wrapLines(font(size), width, text))
        blocks.push_back(textLine(line, size, colour));
    return blocks;
}

std::vector<Block>
Typesetter::keyValues(const std::vector<std::pair<QString, QString>>& pairs) const {
    std::vector<Block> rows;
    const QFont labelFont = font(kBodySize, true);
    const QFont valueFont = font(kBodySize);
    const double width = pageSize.width() - 2 * kMarginX;
    const double half = width / 2.0;
    const double labelWidth = 92.0;
    for (std::size_t i = 0; i < pairs.size(); i += 2) {
        const auto first = pairs.begin() + static_cast<std::ptrdiff_t>(i);
        const std::vector<std::pair<QString, QString>> cells(
            first, first + static_cast<std::ptrdiff_t>(std::min<std::size_t>(2, pairs.size() - i)));
        double h = metrics(valueFont).lineSpacing();
        for (const auto& cell : cells)
            h = std::max(h, textHeight(valueFont, half - labelWidth - 8.0, cell.second));
        h += 3.0;
        rows.push_back(
            {h, [=](QPainter& p, const QRectF& r) {
                 for (std::size_t c = 0; c < cells.size(); ++c) {
                     const double x = r.left() + static_cast<double>(c) * half;
                     p.setFont(labelFont);
                     p.setPen(kMuted);
                     p.drawText(QRectF(x, r.top(), labelWidth, r.height()),
                                Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, cells[c].first);
                     p.setFont(valueFont);
                     p.setPen(kInk);
                     p.drawText(
                         QRectF(x + labelWidth, r.top(), half - labelWidth - 8.0, r.height()),
                         Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, cells[c].second);
                 }
             }});
    }
    return rows;
}

Block Typesetter::tableRow(const std::vector<Column>& columns, const QStringList& given,
                           bool header, bool stripe) const {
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

double Typesetter::widestWord(const QFontMetricsF& m, const QString& text) {
    double widest = 0.0;
    QTextBoundaryFinder breaks(QTextBoundaryFinder::Line, text);
    qsizetype from = 0;
    for (qsizetype at = breaks.toNextBoundary(); at != -1; at = breaks.toNextBoundary()) {
        widest = std::max(widest, m.horizontalAdvance(text.mid(from, at - from).trimmed()));
        from = at;
    }
    return widest;
}

void Typesetter::widen(std::vector<Column>& columns, const std::vector<double>& need) {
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

std::vector<Column> Typesetter::fitted(std::vector<Column> columns,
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
            need[c] = std::max(need[c], share(widestWord(cellMetrics, row.value(qsizetype(c)))));
    }
    widen(columns, need);
    return columns;
}

QString Typesetter::hyphenated(const QFont& f, double widthPt, const QString& text) const {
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
            while (fit + 1 <= most && m.horizontalAdvance(piece.left(fit + 1) + u'-') <= widthPt)
                ++fit;
            result += piece.left(fit) + QStringLiteral("- ");
            piece = piece.mid(fit);
        }
        result += piece;
    }
    return result;
}

void Typesetter::addTable(Layouter& layouter, const QString& title,
                          const std::vector<Column>& given, const std::vector<QStringList>& rows,
                          const QString& emptyText) const {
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

} // namespace rehab::reporting::layout
