// The PDF report of a session or of a before/after comparison: laid out once into pages of A4 or
// Letter, then painted by the same code onto a QPdfWriter (the file) or a QImage (the preview).
// Needs a QGuiApplication (fonts). Coordinates are PostScript points (1/72 inch) throughout.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/reporting/report_content.h"

#include <QDateTime>
#include <QImage>
#include <QSizeF>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <memory>

class QPainter;

namespace rehab::reporting {

enum class PaperSize : std::uint8_t { A4, Letter };

/// "a4" or "letter" (case-insensitive); false for anything else.
bool paperSizeFromKey(const QString& key, PaperSize& paper);

struct ReportOptions {
    PaperSize paper = PaperSize::A4;
    /// "en", "zh_CN" or "de": the font (Noto Sans CJK for Chinese) and the number and date
    /// formats. The texts come from the translator installed in the application.
    QString language = QStringLiteral("en");
    /// The date of printing; the current time when invalid.
    QDateTime printedAt;
    /// The version printed in the footer; QCoreApplication::applicationVersion() when empty.
    QString softwareVersion;
};

/// The font families the report uses for a language, in fallback order (Latin, then the CJK font
/// for Chinese characters); registers the Noto CJK font of /usr/share/fonts/opentype/noto with the
/// application on first use.
QStringList reportFontFamilies(const QString& language);

class ReportDocument {
public:
    ReportDocument(ReportContent content, ReportOptions options);
    ~ReportDocument();
    ReportDocument(ReportDocument&&) noexcept;
    ReportDocument& operator=(ReportDocument&&) noexcept;
    ReportDocument(const ReportDocument&) = delete;
    ReportDocument& operator=(const ReportDocument&) = delete;

    int pageCount() const;
    /// The page in points (A4 595 x 842, Letter 612 x 792).
    QSizeF pageSizePt() const;
    /// Paints page `pageIndex` (0-based) with the painter's coordinates in points from the page's
    /// top left corner.
    void paintPage(int pageIndex, QPainter& painter) const;
    /// The page as an image at `dotsPerInch`, for the preview.
    QImage pageImage(int pageIndex, double dotsPerInch) const;
    /// The PDF's title: the kind of report, the clinic id and the session ids, never the name.
    QString title() const;
    /// Writes the PDF. A file that cannot be written gets a message and leaves any earlier file
    /// of that name as it was.
    Result<void> writePdf(const QString& filePath) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace rehab::reporting
