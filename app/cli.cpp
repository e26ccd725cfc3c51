// The commands of rehabmotion-cli.
#include "cli.h"

#include "rehab_version.h"

namespace rehab::cli {
namespace {

QString usage() {
    return QStringLiteral(
        "Usage: rehabmotion-cli [--help] [--version] <command> [options]\n"
        "\n"
        "RehabMotion measures joint range of motion with wearable inertial sensors. This is its\n"
        "command-line tool for batch work; the workstation itself is the program 'rehabmotion'.\n"
        "\n"
        "Options:\n"
        "  -h, --help       Show this help and exit.\n"
        "  -v, --version    Show the version and exit.\n"
        "\n"
        "Commands:\n"
        "  help             Show this help.\n"
        "  version          Show the version.\n"
        "\n"
        "Exit status: 0 on success, 1 when a command fails, 2 on a usage error.\n");
}

QString versionText() {
    return QStringLiteral("rehabmotion-cli %1\n").arg(QStringLiteral(REHAB_VERSION_STRING));
}

} // namespace

int run(const QStringList& arguments, QTextStream& out, QTextStream& err) {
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
    err << QStringLiteral("rehabmotion-cli: unknown command or option '%1'\n\n").arg(first)
        << usage();
    return 2;
}

} // namespace rehab::cli
