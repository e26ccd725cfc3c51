// The commands of rehabmotion-cli.
#include "cli.h"

#include "commands/commands.h"
#include "rehab/session/clinician_identity.h"
#include "rehab_version.h"

namespace rehab::cli {
namespace {

QString usage() {
    QString text = QStringLiteral(
        "Usage: rehabmotion-cli [--help] [--version] <command> [options]\n"
        "\n"
        "RehabMotion measures joint range of motion with wearable inertial sensors. This is its\n"
        "command-line tool for batch work; the workstation itself is the program 'rehabmotion'.\n"
        "\n"
        "Options:\n"
        "  -h, --help       Show this help and exit.\n"
        "  -v, --version    Show the version and exit.\n"
        "  --database PATH  The SQLite database of the session commands (patient, sessions,\n"
        "                   report, import, export, audit), or a PostgreSQL URI such as\n"
        "                   postgresql://user@host/db?sslmode=verify-full; default: the\n"
        "                   workstation's own database.\n"
        "  --settings FILE  The settings file the session commands take their defaults from\n"
        "                   (database, clinic, language); default: the workstation's.\n"
        "  --clinician NAME Who acts, named in the audit log and on sessions and reports\n"
        "                   (as REHAB_CLINICIAN; default: the settings' clinician, else the\n"
        "                   login name).\n"
        "\n"
        "Commands:\n"
        "  help             Show this help.\n"
        "  version          Show the version.\n");
    for (const Command& command : commands()) {
        text += QStringLiteral("  %1 %2\n")
                    .arg(QString::fromLatin1(command.name), -16)
                    .arg(QString::fromUtf8(command.summary));
    }
    text += QStringLiteral("\n'rehabmotion-cli <command> --help' describes a command.\n"
                           "Exit status: 0 on success, 1 when a command fails, 2 on a usage "
                           "error.\n");
    return text;
}

QString versionText() {
    return QStringLiteral("rehabmotion-cli %1\n").arg(QStringLiteral(REHAB_VERSION_STRING));
}

} // namespace

int run(const QStringList& allArguments, QTextStream& out, QTextStream& err) {
    // Global options before the command name; they are handed on to the command.
    QStringList globalOptions;
    QStringList arguments = allArguments;
    // --clinician NAME names who acts, for every command; handed on as REHAB_CLINICIAN, the one
    // variable session::ClinicianIdentity reads, so that the command and any program it starts
    // agree.
    while (!arguments.isEmpty() && (arguments.front() == QStringLiteral("--database") ||
                                    arguments.front() == QStringLiteral("--settings") ||
                                    arguments.front() == QStringLiteral("--clinician"))) {
        if (arguments.front() == QStringLiteral("--clinician")) {
            if (arguments.size() < 2 || arguments[1].trimmed().isEmpty()) {
                err << "rehabmotion-cli: --clinician needs a name\n";
                return 2;
            }
            qputenv(session::kClinicianEnvironmentVariable, arguments[1].trimmed().toLocal8Bit());
            arguments = arguments.mid(2);
            continue;
        }
        if (arguments.size() < 2) {
            err << "rehabmotion-cli: " << arguments.front()
                << (arguments.front() == QStringLiteral("--database")
                        ? " needs the path of an SQLite file\n"
                        : " needs the path of a settings file\n");
            return 2;
        }
        globalOptions << arguments[0] << arguments[1];
        arguments = arguments.mid(2);
    }
    if (arguments.isEmpty()) {
        err << usage();
        return 2;
    }
    const QString& first = arguments.front();
    if (first == QStringLiteral("-h") || first == QStringLiteral("--help") ||
        first == QStringLiteral("help")) {
        out << usage();
        return 0;
    }
    if (first == QStringLiteral("-v") || first == QStringLiteral("--version") ||
        first == QStringLiteral("version")) {
        out << versionText();
        return 0;
    }
    for (const Command& command : commands()) {
        if (first == QLatin1String(command.name)) {
            if (!globalOptions.isEmpty() && !command.usesDatabase) {
                err << QStringLiteral("rehabmotion-cli: the %1 command does not use a database; "
                                      "--database and --settings are for the session commands\n")
                           .arg(first);
                return 2;
            }
            return command.run(globalOptions + arguments.mid(1), out, err);
        }
    }
    err << QStringLiteral("rehabmotion-cli: unknown command or option '%1'\n\n").arg(first)
        << usage();
    return 2;
}

} // namespace rehab::cli
