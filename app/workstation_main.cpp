// Entry point of the RehabMotion workstation: reads the settings (--settings FILE), loads the
// translation of the chosen language, parses the command line, opens the database, makes the
// sensor source (the simulated suit, Bluetooth nodes, or the replay of a raw recording) at the
// configured sampling rate, hands the pipeline each node's latest stored calibration and shows the
// main window on the chosen page. Everything else lives in the libraries.
#include "rehab/session/app_settings.h"
#include "rehab/session/calibration_store.h"
#include "rehab/session/session_controller.h"
#include "rehab/session/source_factory.h"
#include "rehab/storage/database.h"
#include "rehab/ui/main_window.h"
#include "rehab/ui/skeleton_view.h"
#include "rehab/ui/workstation_context.h"
#include "rehab_version.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
#include <QMessageBox>
#include <QTimer>
#include <QTranslator>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <optional>
#include <string>

namespace {

/// No exception may cross a Qt event handler (Qt's event loop is not exception safe, and one
/// escaping it aborts the program: a crafted recording once did so with std::bad_alloc). The core
/// returns errors as values; this is the last net under every event of every thread (notify() runs
/// in the receiver's thread): the operation is abandoned, the user is told, and the workstation
/// keeps running.
class GuardedApplication final : public QApplication {
public:
    using QApplication::QApplication;

    bool notify(QObject* receiver, QEvent* event) override {
        try {
            return QApplication::notify(receiver, event);
        } catch (const std::exception& e) {
            reportAbandoned(QString::fromLocal8Bit(e.what()));
        } catch (...) {
            reportAbandoned(QStringLiteral("unknown exception"));
        }
        return false;
    }

private:
    void reportAbandoned(const QString& what) {
        std::fprintf(stderr, "rehabmotion: an operation failed and was abandoned (%s)\n",
                     qPrintable(what));
        // Shown from the GUI thread, whichever thread the event was for; non-modal, as every
        // message while the sources run.
        QMetaObject::invokeMethod(
            this,
            [what] {
                auto* box = new QMessageBox(
                    QMessageBox::Warning, QApplication::translate("main", "RehabMotion"),
                    QApplication::translate("main",
                                            "An operation failed and was abandoned (%1). The "
                                            "workstation keeps running; what is stored is kept.")
                        .arg(what),
                    QMessageBox::Ok, QApplication::activeWindow());
                box->setAttribute(Qt::WA_DeleteOnClose);
                box->setModal(false);
                box->show();
            },
            Qt::QueuedConnection);
    }
};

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

/// The value of `--name VALUE` or `--name=VALUE`, read before the parser exists: the settings
/// file and the language decide which translation the parser's own help text is in.
QString earlyOption(const QStringList& arguments, const QString& name) {
    const QString flag = QStringLiteral("--") + name;
    for (qsizetype i = 1; i < arguments.size(); ++i) {
        if (arguments[i] == flag && i + 1 < arguments.size()) {
            return arguments[i + 1];
        }
        if (arguments[i].startsWith(flag + QLatin1Char('='))) {
            return arguments[i].mid(flag.size() + 1);
        }
    }
    return {};
}

/// Loads Qt's and RehabMotion's translations of `language` ("en", "zh_CN", "de"). English is the
/// source language and needs none.
void installTranslations(QApplication& app, const QString& language) {
    const QLocale locale(language);
    // Numbers and dates in the window follow the chosen language, as the reports do: one decimal
    // mark per language (German "86,2" on screen and on paper), whatever the system's locale.
    QLocale::setDefault(locale);
    auto* qtTranslator = new QTranslator(&app);
    if (qtTranslator->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                           QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QApplication::installTranslator(qtTranslator);
    }
    auto* translator = new QTranslator(&app);
    if (translator->load(locale, QStringLiteral("rehabmotion"), QStringLiteral("_"),
                         QStringLiteral(":/i18n"))) {
        QApplication::installTranslator(translator);
    }
}

} // namespace

int main(int argc, char* argv[]) {
    rehab::ui::keepLargeBuffersInHeap();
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

    GuardedApplication app(argc, argv);
    // No organisation name: data goes to ~/.local/share/RehabMotion, not
    // .../RehabMotion/RehabMotion.
    QApplication::setApplicationName(QStringLiteral("RehabMotion"));
    QApplication::setApplicationVersion(QStringLiteral(REHAB_VERSION_STRING));

    // The settings first: their language decides the translation of everything after this.
    const QStringList arguments = QApplication::arguments();
    const QString settingsPath = earlyOption(arguments, QStringLiteral("settings"));
    rehab::session::AppSettings settings(
        settingsPath.isEmpty() ? rehab::session::AppSettings::defaultFilePath() : settingsPath);
    QString language = settings.language();
    const QString languageOverride = earlyOption(arguments, QStringLiteral("language"));
    if (!languageOverride.isEmpty()) {
        // Checked on a scratch copy so that --language never changes the stored setting.
        const QStringList languages = rehab::session::AppSettings::supportedLanguages();
        const auto match = std::find_if(languages.begin(), languages.end(),
                                        [&languageOverride](const QString& code) {
                                            QString given = languageOverride;
                                            given.replace(QLatin1Char('-'), QLatin1Char('_'));
                                            return given.compare(code, Qt::CaseInsensitive) == 0;
                                        });
        if (match == languages.end()) {
            std::fprintf(stderr, "rehabmotion: --language must be one of %s, not '%s'.\n",
                         qPrintable(languages.join(QStringLiteral(", "))),
                         qPrintable(languageOverride));
            return 2;
        }
        language = *match;
    }
    installTranslations(app, language);
    for (const QString& problem : settings.problemMessages()) {
        std::fprintf(stderr, "rehabmotion: %s\n", qPrintable(problem));
    }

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
    const QCommandLineOption sourceOption(
        QStringLiteral("source"),
        QApplication::translate(
            "main", "Where the samples come from: sim (the simulated suit, the default) "
                    "or ble (Bluetooth LE: RehabMotion nodes and WitMotion sensors)."),
        QStringLiteral("sim|ble"), QStringLiteral("sim"));
    const QCommandLineOption replayOption(
        QStringLiteral("replay"),
        QApplication::translate("main",
                                "Replay this raw recording (docs/formats.md) instead of a live "
                                "source."),
        QStringLiteral("file.csv"));
    const QCommandLineOption speedOption(
        QStringLiteral("speed"),
        QApplication::translate("main", "Replay speed factor (with --replay); 1 is real time."),
        QStringLiteral("x"), QStringLiteral("1"));
    const QCommandLineOption replaySessionOption(
        QStringLiteral("replay-session"),
        QApplication::translate("main",
                                "Replay the stored session with this id (the sessions table's "
                                "key) from the database instead of a live source."),
        QStringLiteral("id"));
    const QCommandLineOption settingsOption(
        QStringLiteral("settings"),
        QApplication::translate("main", "Read and write the settings in this file instead of the "
                                        "default one."),
        QStringLiteral("file"));
    const QCommandLineOption languageOption(
        QStringLiteral("language"),
        QApplication::translate("main",
                                "Show the program in this language (en, zh_CN or de) instead of "
                                "the one in the settings."),
        QStringLiteral("code"));
    const QCommandLineOption pageOption(
        QStringLiteral("page"), QApplication::translate("main", "Open the window on this page."),
        QStringLiteral("patients|sensors|capture|replay|compare"));
    parser.addOptions({databaseOption, screenshotOption, delayOption, sourceOption, replayOption,
                       replaySessionOption, speedOption, settingsOption, languageOption,
                       pageOption});
    parser.process(app);

    const int sourceChoices = (parser.isSet(replayOption) ? 1 : 0) +
                              (parser.isSet(sourceOption) ? 1 : 0) +
                              (parser.isSet(replaySessionOption) ? 1 : 0);
    if (sourceChoices > 1) {
        std::fputs("rehabmotion: choose one of --source, --replay and --replay-session.\n", stderr);
        return 2;
    }
    if (parser.isSet(speedOption) && !parser.isSet(replayOption) &&
        !parser.isSet(replaySessionOption)) {
        std::fputs("rehabmotion: --speed only applies with --replay or --replay-session.\n",
                   stderr);
        return 2;
    }
    const bool replayStoredSession = parser.isSet(replaySessionOption);
    bool sessionIdOk = false;
    const qint64 replaySessionId = parser.value(replaySessionOption).toLongLong(&sessionIdOk);
    if (replayStoredSession && (!sessionIdOk || replaySessionId <= 0)) {
        std::fprintf(stderr, "rehabmotion: --replay-session needs a session id, not '%s'.\n",
                     qPrintable(parser.value(replaySessionOption)));
        return 2;
    }
    std::optional<rehab::ui::WorkstationPage> startPage;
    if (parser.isSet(pageOption)) {
        startPage = rehab::ui::workstationPageFromName(parser.value(pageOption));
        if (!startPage) {
            std::fprintf(stderr,
                         "rehabmotion: --page must be patients, sensors, capture, replay or "
                         "compare, not '%s'.\n",
                         qPrintable(parser.value(pageOption)));
            return 2;
        }
    }
    // Before the database and the window: a bad file or option ends here with its message. A
    // stored session can only be read once the database is open, below.
    std::unique_ptr<rehab::acquisition::SensorSource> source;
    rehab::session::SourceChoice sourceChoice;
    sourceChoice.sourceName = parser.value(sourceOption);
    sourceChoice.replayPath = parser.value(replayOption);
    sourceChoice.sampleRateHz = settings.sampleRateHz();
    if (const auto speed = rehab::session::parseSpeedFactor(parser.value(speedOption)); !speed) {
        std::fprintf(stderr, "rehabmotion: %s\n", speed.error().message.c_str());
        return 2;
    } else {
        sourceChoice.speedFactor = *speed;
    }
    if (!replayStoredSession) {
        auto made = rehab::session::makeSensorSource(sourceChoice);
        if (!made) {
            std::fprintf(stderr, "rehabmotion: %s\n", made.error().message.c_str());
            return 2;
        }
        source = std::move(*made);
    }

    // The settings may name a clinic's PostgreSQL server (never a password: libpq reads
    // PGPASSFILE or ~/.pgpass); --database always means an SQLite file.
    const rehab::storage::ConnectionSettings connection =
        parser.isSet(databaseOption)
            ? rehab::storage::ConnectionSettings::sqlite(parser.value(databaseOption))
            : settings.database();
    // Opening also recovers sessions that a crash left "recording": they are marked interrupted
    // and keep what was committed.
    auto database = rehab::storage::Database::open(connection);
    if (!database) {
        const QString message = QString::fromStdString(database.error().message);
        std::fprintf(stderr, "rehabmotion: %s\n", qPrintable(message));
        QMessageBox::critical(nullptr, QApplication::translate("main", "RehabMotion"), message);
        return 1;
    }

    if (replayStoredSession) {
        auto made = rehab::session::makeStoredSessionSource(**database, replaySessionId,
                                                            sourceChoice.speedFactor);
        if (!made) {
            std::fprintf(stderr, "rehabmotion: %s\n", made.error().message.c_str());
            return 2;
        }
        source = std::move(*made);
    }

    rehab::session::SessionController controller(std::move(source), 1.75);
    QStringList unreadableCalibrations;
    controller.setNodeCalibrations(
        rehab::session::CalibrationStore(**database)
            .latestOfNodes(controller.source(), &unreadableCalibrations));
    for (const QString& problem : unreadableCalibrations) {
        std::fprintf(stderr, "rehabmotion: cannot read the calibration of %s\n",
                     qPrintable(problem));
    }
    // The window shows source errors (no adapter, no nodes found) non-modally; a log line too.
    QObject::connect(&controller, &rehab::session::SessionController::errorOccurred,
                     [](const rehab::Error& error) {
                         // The log is English; the window shows the user's language.
                         std::fprintf(stderr, "rehabmotion: %s\n", error.message.c_str());
                     });
    rehab::ui::MainWindow window(controller, **database, settings);
    window.context().setDisplayLanguage(language);
    if (startPage) {
        window.showPage(*startPage);
    }
    window.show();
    // Started once the event loop runs, so that an error raised inside start() reaches the shown
    // window.
    QTimer::singleShot(0, &controller, [&controller] { controller.start(); });
    // Recovered recordings (marked interrupted, summaries computed) are announced by the window.

    if (const QStringList problems = settings.problemMessages(); !problems.isEmpty()) {
        // Non-modal, like every message while the sources run.
        auto* box =
            new QMessageBox(QMessageBox::Warning, QApplication::translate("main", "RehabMotion"),
                            problems.join(QLatin1Char('\n')), QMessageBox::Ok, &window);
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->setModal(false);
        box->show();
    }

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
