// `rehabmotion-cli report`: the PDF report of a stored session or of a before/after comparison,
// in the language and on the paper asked for (defaults from the program's settings).
#include "commands/command_database.h"
#include "commands/command_line.h"
#include "commands/commands.h"
#include "rehab/reporting/report_document.h"
#include "rehab/session/app_settings.h"
#include "rehab/session/report_data.h"
#include "rehab_version.h"

#include <QFileInfo>
#include <QGuiApplication>
#include <QTranslator>
#include <memory>
#include <optional>

namespace rehab::cli {
namespace {

QString reportUsage() {
    return QStringLiteral(
        "Usage: rehabmotion-cli [--database PATH] report --session ID [--compare ID]\n"
        "                       --output FILE.pdf [options]\n"
        "\n"
        "Writes the PDF report of a stored session: the result first (the affected side's\n"
        "ranges, or with --compare its changes, in plain words), patient, session, every\n"
        "measured angle against its normal range (AAOS, resources/normative), charts, markers,\n"
        "notes, then the sensor setup and calibration. With --compare, the report compares two\n"
        "sessions of one patient (the earlier is 'before'). Session ids are listed by\n"
        "'rehabmotion-cli sessions --patient CLINIC_ID'.\n"
        "\n"
        "Options:\n"
        "  --database PATH      the SQLite database (default: the workstation's own database)\n"
        "  --session ID         the session to report (required)\n"
        "  --compare ID         the other session of a before/after comparison\n"
        "  --output FILE        where to write the PDF (required)\n"
        "  --pseudonymise       leave out the name, date of birth, diagnosis and notes\n"
        "  --identified         keep them (default: as the settings say, pseudonymised unless\n"
        "                       Settings > Pseudonymise exports is off)\n"
        "  --language CODE      en, zh_CN or de (default: the workstation's language)\n"
        "  --paper SIZE         a4 or letter (default: the workstation's report paper size)\n"
        "  --settings FILE      the settings file for the defaults (clinic name and logo,\n"
        "                       language, paper; default: the workstation's settings)\n"
        "  -h, --help           show this help\n");
}

bool parseId(const QString& text, std::int64_t& id) {
    bool ok = false;
    id = text.toLongLong(&ok);
    return ok && id > 0;
}

} // namespace

int reportCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    CommandLine line(QStringLiteral("report"), reportUsage());
    line.addDatabaseOptions();
    line.addValueOptions({{"session", "ID"},
                          {"compare", "ID"},
                          {"output", "FILE"},
                          {"language", "CODE"},
                          {"paper", "SIZE"}});
    line.addPseudonymiseOptions();
    if (const std::optional<int> done = line.parse(arguments, out, err))
        return *done;
    const QString databasePath = line.databasePath();
    const QString settingsPath = line.settingsPath();
    const QString sessionText = line.value(QStringLiteral("session"));
    const QString compareText = line.value(QStringLiteral("compare"));
    const QString output = line.value(QStringLiteral("output"));
    const QString language = line.value(QStringLiteral("language"));
    const QString paperText = line.value(QStringLiteral("paper"));
    const std::optional<bool> pseudonymise = line.pseudonymise();

    session::ReportRequest request;
    if (sessionText.isEmpty() || !parseId(sessionText, request.sessionId)) {
        err << (sessionText.isEmpty()
                    ? QStringLiteral("rehabmotion-cli report: --session ID is required\n")
                    : QStringLiteral("rehabmotion-cli report: --session '%1' is not a session id\n")
                          .arg(sessionText));
        return 2;
    }
    if (!compareText.isEmpty()) {
        std::int64_t other = 0;
        if (!parseId(compareText, other)) {
            err << "rehabmotion-cli report: --compare '" << compareText
                << "' is not a session id\n";
            return 2;
        }
        request.compareSessionId = other;
    }
    if (output.isEmpty()) {
        err << "rehabmotion-cli report: --output FILE.pdf is required\n";
        return 2;
    }

    const std::unique_ptr<session::AppSettings> settings =
        settingsPath.isEmpty() ? std::make_unique<session::AppSettings>()
                               : std::make_unique<session::AppSettings>(settingsPath);
    reporting::ReportOptions options;
    options.language = language.isEmpty() ? settings->language() : language;
    if (!session::AppSettings::supportedLanguages().contains(options.language)) {
        err << "rehabmotion-cli report: unknown language '" << options.language
            << "' (en, zh_CN or de)\n";
        return 2;
    }
    options.paper = settings->paperSize() == session::PaperSize::Letter
                        ? reporting::PaperSize::Letter
                        : reporting::PaperSize::A4;
    if (!paperText.isEmpty() && !reporting::paperSizeFromKey(paperText, options.paper)) {
        err << "rehabmotion-cli report: unknown paper size '" << paperText << "' (a4 or letter)\n";
        return 2;
    }
    options.softwareVersion = QStringLiteral(REHAB_VERSION_STRING);
    request.pseudonymise = pseudonymise.value_or(settings->pseudonymiseExports());
    request.clinicName = settings->clinicName();
    request.clinicLogoPath = settings->clinicLogoPath();

    if (qobject_cast<QGuiApplication*>(QCoreApplication::instance()) == nullptr) {
        err << "rehabmotion-cli report: PDF reports need a QGuiApplication (run the "
               "rehabmotion-cli program)\n";
        return 1;
    }

    auto database = openCommandDatabase(databasePath, settingsPath);
    if (!database) {
        err << "rehabmotion-cli report: " << QString::fromStdString(database.error().message)
            << '\n';
        return 1;
    }

    // The report's texts in the language asked for; the workstation's .qm files are compiled in.
    QTranslator translator;
    bool translated = false;
    if (options.language != QStringLiteral("en")) {
        translated =
            translator.load(QStringLiteral(":/i18n/rehabmotion_%1.qm").arg(options.language));
        if (translated)
            QCoreApplication::installTranslator(&translator);
        else
            err << "rehabmotion-cli report: no " << options.language
                << " translation in this program; the texts stay in English\n";
    }

    const Result<reporting::ReportContent> content =
        session::assembleReportContent(**database, request);
    Result<void> written;
    int pages = 0;
    if (content) {
        const reporting::ReportDocument document(*content, options);
        pages = document.pageCount();
        written = document.writePdf(output);
    }
    if (translated)
        QCoreApplication::removeTranslator(&translator);
    if (!content) {
        err << "rehabmotion-cli report: " << QString::fromStdString(content.error().message)
            << '\n';
        return 1;
    }
    if (!written) {
        err << "rehabmotion-cli report: " << QString::fromStdString(written.error().message)
            << '\n';
        return 1;
    }
    if (auto logged = (*database)->audit().logForSession(
            QStringLiteral("export"), request.sessionId,
            QStringLiteral("session %1 report as PDF%2 to %3")
                .arg(request.sessionId)
                .arg(request.pseudonymise ? QStringLiteral(" (pseudonymised)") : QString(),
                     QFileInfo(output).absoluteFilePath()));
        !logged) {
        err << "rehabmotion-cli report: " << QString::fromStdString(logged.error().message) << '\n';
        return 1;
    }
    out << "Wrote " << output << " (" << pages << (pages == 1 ? " page" : " pages") << ")\n";
    return 0;
}

} // namespace rehab::cli
