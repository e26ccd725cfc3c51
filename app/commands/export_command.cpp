// `rehabmotion-cli export --session ID --format csv|raw|bvh|c3d|sto|mot [--pseudonymise]
// --output FILE`: one stored session to a file other tools read (docs/formats.md, "Exports").
#include "commands/command_database.h"
#include "commands/command_line.h"
#include "commands/commands.h"
#include "rehab/session/app_settings.h"
#include "rehab/session/session_export.h"
#include "rehab_version.h"

#include <optional>

namespace rehab::cli {
namespace {

QString exportUsage() {
    return QStringLiteral(
        "Usage: rehabmotion-cli [--database PATH] export --session ID --format FORMAT\n"
        "                       --output FILE [--pseudonymise]\n"
        "\n"
        "Writes one stored session to a file (docs/formats.md, \"Exports\"). Formats:\n"
        "  csv   clinical joint angles, one column per angle, degrees (as the angles command)\n"
        "  raw   the raw recording CSV: every sample of every node, re-importable ('import')\n"
        "  bvh   the skeleton's motion (Biovision Hierarchy), for Blender and animation tools\n"
        "  c3d   joint centres and clinical angles as points (POINT:ANGLES, degrees)\n"
        "  sto   OpenSense orientations (DataType=Quaternion, one <body>_imu column per segment)\n"
        "  mot   OpenSim motion of the joint angles (inDegrees=yes)\n"
        "Simulated sessions are labelled as simulated in the file.\n"
        "\n"
        "Options:\n"
        "  --database PATH   the SQLite database (default: the workstation's own database)\n"
        "  --settings FILE   the settings file naming the database (default: the workstation's)\n"
        "  --session ID      the session's id (see 'rehabmotion-cli sessions')\n"
        "  --format FORMAT   csv, raw, bvh, c3d, sto or mot\n"
        "  --output FILE     the file to write (replaced only when the export succeeded)\n"
        "  --pseudonymise    leave out the patient's name and date of birth (the clinic\n"
        "                    identifier stays)\n"
        "  --identified      keep them (default: as the settings say, pseudonymised unless\n"
        "                    Settings > Pseudonymise exports is off)\n"
        "  -h, --help        show this help\n");
}

} // namespace

int exportCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    CommandLine line(QStringLiteral("export"), exportUsage());
    line.addDatabaseOptions();
    line.addValueOptions({{"session", "ID"}, {"format", "FORMAT"}, {"output", "FILE"}});
    line.addPseudonymiseOptions();
    if (const std::optional<int> done = line.parse(arguments, out, err))
        return *done;
    const QString databasePath = line.databasePath();
    const QString settingsPath = line.settingsPath();
    const QString sessionText = line.value(QStringLiteral("session"));
    const QString formatText = line.value(QStringLiteral("format"));
    const QString output = line.value(QStringLiteral("output"));
    const std::optional<bool> chosenPseudonymise = line.pseudonymise();
    if (sessionText.isEmpty() || formatText.isEmpty() || output.isEmpty()) {
        return line.usageError(err, QStringLiteral("--session, --format and --output are required "
                                                   "(see rehabmotion-cli export --help)"));
    }
    bool ok = false;
    const qint64 sessionId = sessionText.toLongLong(&ok);
    if (!ok || sessionId <= 0) {
        err << "rehabmotion-cli export: --session needs a session id (a positive whole number), "
               "not '"
            << sessionText << "'\n";
        return 2;
    }
    const auto format = reporting::exportFormatFromName(formatText);
    if (!format) {
        err << "rehabmotion-cli export: unknown format '" << formatText
            << "' (csv, raw, bvh, c3d, sto, mot)\n";
        return 2;
    }
    auto database = openCommandDatabase(databasePath, settingsPath);
    if (!database) {
        err << "rehabmotion-cli export: " << QString::fromStdString(database.error().message)
            << '\n';
        return 1;
    }
    const bool pseudonymise = chosenPseudonymise.value_or(
        (settingsPath.isEmpty() ? session::AppSettings() : session::AppSettings(settingsPath))
            .pseudonymiseExports());
    session::SessionExportOptions options;
    options.format = *format;
    options.pseudonymise = pseudonymise;
    options.softwareVersion = QStringLiteral(REHAB_VERSION_STRING);
    auto result = session::exportSession(**database, sessionId, output, options);
    if (!result) {
        err << "rehabmotion-cli export: " << QString::fromStdString(result.error().message) << '\n';
        return 1;
    }
    out << QStringLiteral("Wrote session %1 as %2 (%3 %4%5) to %6\n")
               .arg(sessionId)
               .arg(reporting::exportFormatName(*format))
               .arg(result->frameCount)
               .arg(*format == reporting::ExportFormat::RawCsv ? QStringLiteral("samples")
                                                               : QStringLiteral("frames"))
               .arg(pseudonymise ? QStringLiteral(", pseudonymised") : QString())
               .arg(output);
    return 0;
}

} // namespace rehab::cli
