// Reading a PDF back with poppler-utils (pdftotext, pdfinfo, pdffonts, pdftoppm), independently of
// Qt, for the report tests.
#pragma once

#include <QDir>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QString>
#include <QStringList>

namespace rehab::testing {

struct ToolRun {
    int exitCode = -1;
    QString out;
    QString err;
};

inline ToolRun runTool(const QString& program, const QStringList& arguments) {
    QProcess process;
    process.start(program, arguments);
    ToolRun run;
    if (!process.waitForStarted(10000)) {
        run.err = QStringLiteral("%1 did not start").arg(program);
        return run;
    }
    process.waitForFinished(120000);
    run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    run.out = QString::fromUtf8(process.readAllStandardOutput());
    run.err = QString::fromUtf8(process.readAllStandardError());
    return run;
}

/// The text of the PDF (or of one page, 1-based), Unicode NFKC-normalised: pdftotext returns some
/// CJK characters as Kangxi radicals (U+2F00 block) and Latin ligatures (fi, fl) as one
/// character, which NFKC maps back to the ordinary characters.
inline QString pdfText(const QString& pdf, int page = 0) {
    QStringList arguments;
    if (page > 0)
        arguments << QStringLiteral("-f") << QString::number(page) << QStringLiteral("-l")
                  << QString::number(page);
    arguments << pdf << QStringLiteral("-");
    return runTool(QStringLiteral("pdftotext"), arguments)
        .out.normalized(QString::NormalizationForm_KC);
}

inline QString pdfInfo(const QString& pdf) {
    return runTool(QStringLiteral("pdfinfo"), {pdf}).out;
}

inline int pdfPageCount(const QString& pdf) {
    const QRegularExpression pages(QStringLiteral("^Pages:\\s+(\\d+)"),
                                   QRegularExpression::MultilineOption);
    const QRegularExpressionMatch m = pages.match(pdfInfo(pdf));
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

/// Renders every page with pdftoppm into `folder`; returns the images in page order.
inline std::vector<QImage> renderPages(const QString& pdf, const QString& folder) {
    const ToolRun run = runTool(QStringLiteral("pdftoppm"),
                                {QStringLiteral("-r"), QStringLiteral("40"), QStringLiteral("-png"),
                                 pdf, folder + QStringLiteral("/page")});
    std::vector<QImage> images;
    if (run.exitCode != 0)
        return images;
    QStringList files =
        QDir(folder).entryList({QStringLiteral("page*.png")}, QDir::Files, QDir::Name);
    for (const QString& file : files)
        images.emplace_back(folder + u'/' + file);
    return images;
}

/// The share of pixels that are not (nearly) white: a rendered page with text and charts has some.
inline double inkShare(const QImage& image) {
    if (image.isNull())
        return 0.0;
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    qint64 ink = 0;
    for (int y = 0; y < rgb.height(); ++y) {
        for (int x = 0; x < rgb.width(); ++x) {
            const QRgb p = rgb.pixel(x, y);
            if (qRed(p) < 200 || qGreen(p) < 200 || qBlue(p) < 200)
                ++ink;
        }
    }
    return static_cast<double>(ink) / (static_cast<double>(rgb.width()) * rgb.height());
}

} // namespace rehab::testing
