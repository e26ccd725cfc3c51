// rehab-soak's command line, parsed with QCommandLineParser.
#include "soak.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <cmath>

namespace rehab::soak {
namespace {

QString soakUsage() {
    return QStringLiteral(
        "Usage: rehab-soak [options]\n"
        "\n"
        "Runs the simulated suit (15 nodes at 100 Hz) with 10 % packet loss, 20 ms jitter\n"
        "(packets arrive out of order), clock offsets and drift, two nodes dropping out and\n"
        "reconnecting every minute and magnetic disturbance episodes, through the live pipeline\n"
        "and the recording writer into a database file, then checks the stored session: in\n"
        "order, gaps marked, memory flat, angles and summary against the simulator's truth.\n"
        "Everything it stores is marked as simulated. Exit code 1 when a check fails, 2 on a\n"
        "usage error. A developer's reliability run (docs/reliability.md), not a clinical tool.\n"
        "\n"
        "Options:\n"
        "  --minutes M       session time to simulate (default 120)\n"
        "  --speed X         X times real time (default 0: as fast as the machine goes)\n"
        "  --database FILE   the SQLite file to record into (default: a temporary file, removed\n"
        "                    at the end); an existing RehabMotion database keeps its data\n"
        "  --seed N          random seed of the radio (default 7)\n"
        "  --no-dropouts     no node loses its link (to tell the faults' effects apart)\n"
        "  --no-disturbances no magnetic disturbance episodes\n"
        "  --ideal-clocks    node clocks without offset or drift\n"
        "  --stray-node ID   also deliver a sample of node ID (not in the setup) every 10 ms,\n"
        "                    as a neighbouring suit or a crafted packet would: it must be\n"
        "                    ignored and counted, never stored\n"
        "  --verbose         print every angle's error against the truth\n"
        "  -h, --help        show this help\n");
}

ParsedOptions soakUsageError(QTextStream& err, const QString& message, bool withUsage = false) {
    err << "rehab-soak: " << message << '\n';
    if (withUsage)
        err << '\n' << soakUsage();
    return {std::nullopt, 2};
}

/// The numbers of the command line into `options`; a message for the first one out of range.
std::optional<QString> readSoakNumbers(const QCommandLineParser& parser, SoakOptions& options) {
    bool ok = true;
    if (parser.isSet(QStringLiteral("minutes"))) {
        const QString value = parser.value(QStringLiteral("minutes"));
        options.minutes = value.toDouble(&ok);
        if (!ok || !std::isfinite(options.minutes) || options.minutes < 0.5 ||
            options.minutes > 24 * 60)
            return QStringLiteral("--minutes must be a number from 0.5 to 1440, not '%1'")
                .arg(value);
    }
    if (parser.isSet(QStringLiteral("speed"))) {
        const QString value = parser.value(QStringLiteral("speed"));
        options.speed = value.toDouble(&ok);
        if (!ok || !std::isfinite(options.speed) || options.speed < 0.0)
            return QStringLiteral(
                       "--speed must be 0 (as fast as possible) or a positive factor, not '%1'")
                .arg(value);
    }
    if (parser.isSet(QStringLiteral("stray-node"))) {
        const QString value = parser.value(QStringLiteral("stray-node"));
        const uint id = value.toUInt(&ok);
        if (!ok || id > 65535)
            return QStringLiteral("--stray-node must be a node id from 0 to 65535, not '%1'")
                .arg(value);
        options.strayNode = static_cast<motion::NodeId>(id);
    }
    if (parser.isSet(QStringLiteral("seed"))) {
        const QString value = parser.value(QStringLiteral("seed"));
        options.seed = value.toULongLong(&ok);
        if (!ok)
            return QStringLiteral("--seed must be a whole number, not '%1'").arg(value);
    }
    return std::nullopt;
}

} // namespace

ParsedOptions parseSoakOptions(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    QCommandLineParser parser;
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    const QStringList valueOptions = {QStringLiteral("minutes"), QStringLiteral("speed"),
                                      QStringLiteral("database"), QStringLiteral("seed"),
                                      QStringLiteral("stray-node")};
    for (const QString& name : valueOptions)
        parser.addOption(QCommandLineOption(name, QString(), QStringLiteral("VALUE")));
    for (const char* name : {"no-dropouts", "no-disturbances", "ideal-clocks", "verbose"})
        parser.addOption(QCommandLineOption(QString::fromLatin1(name)));
    parser.addOption(QCommandLineOption(QStringList{QStringLiteral("h"), QStringLiteral("help")}));
    // QCommandLineParser takes the program's name first.
    if (!parser.parse(QStringList{QStringLiteral("rehab-soak")} + arguments)) {
        if (!parser.unknownOptionNames().isEmpty())
            return soakUsageError(
                err, QStringLiteral("unknown option '%1'").arg(parser.unknownOptionNames().front()),
                true);
        return soakUsageError(err, parser.errorText(), true);
    }
    if (parser.isSet(QStringLiteral("help"))) {
        out << soakUsage();
        return {std::nullopt, 0};
    }
    if (!parser.positionalArguments().isEmpty()) {
        return soakUsageError(
            err, QStringLiteral("unknown argument '%1'").arg(parser.positionalArguments().front()),
            true);
    }
    SoakOptions options;
    if (const std::optional<QString> problem = readSoakNumbers(parser, options))
        return soakUsageError(err, *problem);
    options.databasePath = parser.value(QStringLiteral("database"));
    options.dropouts = !parser.isSet(QStringLiteral("no-dropouts"));
    options.disturbances = !parser.isSet(QStringLiteral("no-disturbances"));
    options.idealClocks = parser.isSet(QStringLiteral("ideal-clocks"));
    options.verbose = parser.isSet(QStringLiteral("verbose"));
    return {options, 0};
}

} // namespace rehab::soak
