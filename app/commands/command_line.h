// The command line of one rehabmotion-cli command, parsed with QCommandLineParser: the options
// every command shares (-h/--help; --database and --settings for the session commands), the
// command's usage text, and how a usage error is reported: "rehabmotion-cli <command>: <problem>"
// on stderr and exit code 2 (commands.h).
#pragma once

#include <QCommandLineParser>
#include <QHash>
#include <QString>
#include <QStringList>
#include <QTextStream>
#include <initializer_list>
#include <optional>
#include <utility>
#include <vector>

namespace rehab::cli {

/// "rehabmotion-cli <command>: ", the start of every message a command writes to stderr
/// (`command` may name a subcommand too: "patient add").
QString messagePrefix(const QString& command);

class CommandLine {
public:
    /// `command` as typed ("angles"); `usage` is what -h/--help prints.
    CommandLine(QString command, QString usage);

    /// --database PATH and --settings FILE, which the session commands take (and which
    /// `rehabmotion-cli --database PATH <command>` hands on as their first arguments). Their usage
    /// errors are one line, for scripts that read stderr line by line; the other commands follow
    /// a parsing error with their usage.
    void addDatabaseOptions();
    /// --pseudonymise (or --pseudonymize) and --identified, of the commands that write a
    /// patient's data to a file (report, export); see pseudonymise().
    void addPseudonymiseOptions();
    /// An option taking a value; `names` without dashes (aliases after the first), `valueName`
    /// as the usage writes it (FILE, ID), named when the value is missing.
    void addValueOption(const QStringList& names, const QString& valueName);
    /// Several options taking a value, each {name, valueName} (no aliases).
    void addValueOptions(std::initializer_list<std::pair<const char*, const char*>> options);
    /// An option without a value.
    void addSwitch(const QStringList& names);

    /// Parses the command's arguments (everything after its name), with up to `maxPositional`
    /// arguments that are not options. std::nullopt: the command goes on; otherwise it is done
    /// with the exit code returned: 0 after printing the usage for -h/--help, 2 after a usage
    /// error (an unknown option, a missing value, an argument too many).
    std::optional<int> parse(const QStringList& arguments, QTextStream& out, QTextStream& err,
                             qsizetype maxPositional = 0);

    bool isSet(const QString& name) const { return m_parser.isSet(name); }
    /// The option's value (the last one when it was given more than once), empty when not set.
    QString value(const QString& name) const { return m_parser.value(name); }
    /// Every value of an option given more than once (e.g. --map), in command-line order.
    QStringList values(const QString& name) const { return m_parser.values(name); }
    QStringList positional() const { return m_parser.positionalArguments(); }
    /// Each value of these options, with the name it was given under, in command-line order
    /// (for options whose order matters to each other, e.g. the phases of import-xsens). For
    /// options without aliases.
    std::vector<std::pair<QString, QString>> valuesInOrder(const QStringList& names) const;
    /// Which of these options came last on the command line; empty when none was given (for
    /// switches that undo each other, e.g. --pseudonymise and --identified).
    QString lastGiven(const QStringList& names) const;
    /// true for --pseudonymise, false for --identified, whichever came last; std::nullopt when
    /// neither was given (the settings decide).
    std::optional<bool> pseudonymise() const;
    QString databasePath() const { return value(QStringLiteral("database")); }
    QString settingsPath() const { return value(QStringLiteral("settings")); }

    /// Writes the usage error "rehabmotion-cli <command>: <message>" (with the usage after it
    /// when `withUsage`) to `err` and returns 2, the exit code of a usage error.
    int usageError(QTextStream& err, const QString& message, bool withUsage = false) const;

private:
    int parseError(QTextStream& err, const QString& message) const;
    QString typedAs(const QStringList& arguments, const QString& name) const;

    QString m_command;
    QString m_usage;
    QCommandLineParser m_parser;
    QHash<QString, QString> m_valueNames; ///< option name -> its value's name in the usage
    bool m_oneLineErrors = false;
};

} // namespace rehab::cli
