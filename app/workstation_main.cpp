// Entry point of the RehabMotion workstation: parses the command line, opens the database, starts
// the sensor source and shows the main window. Everything else lives in the libraries.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/ui/main_window.h"
#include "rehab_version.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
#include <QMessageBox>
#include <QTimer>
#include <QTranslator>
#include <cstdio>
#include <cstdlib>

namespace {

/// Qt aborts when it cannot reach a display; say how to run the workstation instead.
bool displayAvailable() {
    const QByteArray platform = qgetenv("QT_QPA_PLATFORM");
    if (platform.startsWith("offscreen") || platform.startsWith("minimal") ||
        platform.startsWith("vnc")) {
        return true;
    }
    return !qEnvironmentVariableIsEmpty("DISPLAY") ||
           !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
}

void installTranslations(QApplication& app) {
    auto* qtTranslator = new QTranslator(&app);
    if (qtTranslator->load(QLocale(), QStringLiteral("qtbase"), QStringLiteral("_"),
                           QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QApplication::installTranslator(qtTranslator);
    }
    auto* translator = new QTranslator(&app);
    if (translator->load(QLocale(), QStringLiteral("rehabmotion"), QStringLiteral("_"),
                         QStringLiteral(":/i18n"))) {
        QApplication::installTranslator(translator);
    }
}

} // namespace

int main(int argc, char* argv[]) {
    if (!displayAvailable()) {
        std::fputs(
            "rehabmotion: no display found (DISPLAY and WAYLAND_DISPLAY are not set).\n"
            "The workstation needs a graphical session. On a machine without a screen, run\n"
            "it under a virtual X server:\n"
            "  xvfb-run -a -s \"-screen 0 1280x800x24\" env QT3D_RENDERER=opengl rehabmotion\n"
            "The command-line tool rehabmotion-cli needs no display.\n",
            stderr);
        return 1;
    }

    QApplication app(argc, argv);
    // No organisation name: data goes to ~/.local/share/RehabMotion, not .../RehabMotion/RehabMotion.
    QApplication::setApplicationName(QStringLiteral("RehabMotion"));
    QApplication::setApplicationVersion(QStringLiteral(REHAB_VERSION_STRING));
    installTranslations(app);

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate(
        "main", "RehabMotion workstation: joint range of motion with wearable inertial sensors."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption databaseOption(
        QStringLiteral("database"),
        QApplication::translate("main", "Use this SQLite database file instead of the default."),
        QStringLiteral("file"));
    const QCommandLineOption screenshotOption(
        QStringLiteral("screenshot"),
        QApplication::translate("main",
                                "Save a screenshot of the window to this PNG file and quit."),
        QStringLiteral("file"));
    const QCommandLineOption delayOption(
        QStringLiteral("screenshot-delay-ms"),
        QApplication::translate("main", "How long to run before taking the screenshot."),
        QStringLiteral("ms"), QStringLiteral("4000"));
    parser.addOptions({databaseOption, screenshotOption, delayOption});
    parser.process(app);

    const QString databasePath = parser.isSet(databaseOption)
                                     ? parser.value(databaseOption)
                                     : rehab::storage::Database::defaultFilePath();
    auto database = rehab::storage::Database::open(databasePath);
    if (!database) {
        const QString message = QString::fromStdString(database.error().message);
        std::fprintf(stderr, "rehabmotion: %s\n", qPrintable(message));
        QMessageBox::critical(nullptr, QApplication::translate("main", "RehabMotion"), message);
        return 1;
    }

    auto suit = std::make_unique<rehab::acquisition::SimulatedSuit>(
        rehab::acquisition::SimulatedSuitConfig::fullBody());
    rehab::session::SessionController controller(std::move(suit), 1.75);
    rehab::ui::MainWindow window(controller, **database);
    window.show();
    controller.start();

    if (parser.isSet(screenshotOption)) {
        const QString path = parser.value(screenshotOption);
        QTimer::singleShot(parser.value(delayOption).toInt(), &window, [&window, path] {
            window.saveScreenshot(path, [path](rehab::Result<void> result) {
                if (!result) {
                    std::fprintf(stderr, "rehabmotion: %s\n", result.error().message.c_str());
                    QApplication::exit(1);
                    return;
                }
                std::printf("Screenshot saved to %s\n", qPrintable(path));
                QApplication::quit();
            });
        });
    }
    return QApplication::exec();
}
