// Entry point of rehabmotion-cli: a QCoreApplication (no display needed) around rehab::cli::run;
// for the report command a QGuiApplication on the offscreen platform, because painting a PDF
// needs fonts, and fonts need a QGuiApplication.
#include "cli.h"

#include <QGuiApplication>
#include <cstdio>
#include <memory>

namespace {

/// True when the command (after the global options) paints, i.e. is "report".
bool needsGui(const QStringList& arguments) {
    qsizetype i = 0;
    while (i + 1 < arguments.size() && (arguments[i] == QStringLiteral("--database") ||
                                        arguments[i] == QStringLiteral("--settings")))
        i += 2;
    return i < arguments.size() && arguments[i] == QStringLiteral("report");
}

} // namespace

int main(int argc, char* argv[]) {
    // Taken before the application is made: QGuiApplication consumes options of its own, among
    // them "--session", which is also the report command's.
    QStringList arguments;
    for (int i = 1; i < argc; ++i)
        arguments << QString::fromLocal8Bit(argv[i]);
    std::unique_ptr<QCoreApplication> app;
    if (needsGui(arguments)) {
        // The tool never opens a window, so it needs no display, whatever the environment says.
        qputenv("QT_QPA_PLATFORM", "offscreen");
        // Only the program name: the arguments are the commands', not Qt's.
        static int guiArgc = 1;
        app = std::make_unique<QGuiApplication>(guiArgc, argv);
    } else {
        app = std::make_unique<QCoreApplication>(argc, argv);
    }
    // No organisation name, as in the workstation, so both find the same data folder.
    QCoreApplication::setApplicationName(QStringLiteral("RehabMotion"));
    QTextStream out(stdout);
    QTextStream err(stderr);
    return rehab::cli::run(arguments, out, err);
}
