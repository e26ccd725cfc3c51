// The commands of rehabmotion-cli. Each command parses its own arguments (everything after its
// name) with a CommandLine (command_line.h: QCommandLineParser, -h/--help, --database/--settings,
// the usage error's format) and writes results to `out`, problems to `err` as
// "rehabmotion-cli <command>: ..."; it returns the exit code (0 success, 1 the command failed, 2 a
// usage error). Keep commands thin: the work itself belongs in the libraries.
#pragma once

#include <QString>
#include <QStringList>
#include <QTextStream>
#include <span>
#include <string>

namespace rehab::cli {

using CommandFunction = int (*)(const QStringList& arguments, QTextStream& out, QTextStream& err);

struct Command {
    const char* name;    ///< e.g. "angles"
    const char* summary; ///< one line for the help text
    CommandFunction run;
    /// True for commands that work on the database: they accept `--database PATH`, and the global
    /// `rehabmotion-cli --database PATH <command>` hands it to them (as their first arguments).
    bool usesDatabase = false;
};

/// Every command, in the order the help lists them.
std::span<const Command> commands();

/// Text from the core (UTF-8 std::string) for printing.
inline QString fromStd(const std::string& s) {
    return QString::fromStdString(s);
}
/// A number with a fixed count of decimals, in the C locale (the CLI's output is for scripts too).
inline QString fixed(double v, int decimals) {
    return QString::number(v, 'f', decimals);
}

} // namespace rehab::cli
