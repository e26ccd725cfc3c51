// Parsing a rehabmotion-cli command's arguments with QCommandLineParser.
#include "commands/command_line.h"

#include <QCommandLineOption>

namespace rehab::cli {

QString messagePrefix(const QString& command) {
    return QStringLiteral("rehabmotion-cli %1: ").arg(command);
}

CommandLine::CommandLine(QString command, QString usage)
    : m_command(std::move(command))
    , m_usage(std::move(usage)) {
    // "-input" is read as "--input", not as the letters i, n, p, u, t.
    m_parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    addSwitch({QStringLiteral("h"), QStringLiteral("help")});
}

void CommandLine::addDatabaseOptions() {
    addValueOption({QStringLiteral("database")}, QStringLiteral("PATH"));
    addValueOption({QStringLiteral("settings")}, QStringLiteral("FILE"));
    m_oneLineErrors = true;
}

void CommandLine::addPseudonymiseOptions() {
    addSwitch({QStringLiteral("pseudonymise"), QStringLiteral("pseudonymize")});
    addSwitch({QStringLiteral("identified")});
}

void CommandLine::addValueOption(const QStringList& names, const QString& valueName) {
    m_parser.addOption(QCommandLineOption(names, QString(), valueName));
    for (const QString& name : names)
        m_valueNames.insert(name, valueName);
}

void CommandLine::addValueOptions(
    std::initializer_list<std::pair<const char*, const char*>> options) {
    for (const auto& [name, valueName] : options)
        addValueOption({QString::fromLatin1(name)}, QString::fromLatin1(valueName));
}

void CommandLine::addSwitch(const QStringList& names) {
    m_parser.addOption(QCommandLineOption(names));
}

std::optional<int> CommandLine::parse(const QStringList& arguments, QTextStream& out,
                                      QTextStream& err, qsizetype maxPositional) {
    // QCommandLineParser takes the program's name first.
    if (!m_parser.parse(QStringList{QStringLiteral("rehabmotion-cli")} + arguments)) {
        const QStringList unknown = m_parser.unknownOptionNames();
        if (!unknown.isEmpty()) {
            return parseError(
                err,
                QStringLiteral("unexpected argument '%1'").arg(typedAs(arguments, unknown[0])));
        }
        // A value is missing only after the last argument: the parser takes whatever follows an
        // option as its value, a negative number too.
        const QString last = arguments.isEmpty() ? QString() : arguments.last();
        QString lastName = last;
        while (lastName.startsWith(u'-'))
            lastName.remove(0, 1);
        if (m_valueNames.contains(lastName)) {
            return parseError(
                err, QStringLiteral("%1 needs a value (%2)").arg(last, m_valueNames[lastName]));
        }
        return parseError(err, m_parser.errorText());
    }
    if (m_parser.isSet(QStringLiteral("help"))) {
        out << m_usage;
        return 0;
    }
    const QStringList extra = m_parser.positionalArguments().mid(maxPositional);
    if (!extra.isEmpty())
        return parseError(err, QStringLiteral("unexpected argument '%1'").arg(extra.front()));
    return std::nullopt;
}

std::vector<std::pair<QString, QString>>
CommandLine::valuesInOrder(const QStringList& names) const {
    // optionNames() lists every option found, in order, once each time it was given; values()
    // lists an option's values in the same order.
    std::vector<std::pair<QString, QString>> result;
    QHash<QString, qsizetype> taken;
    for (const QString& name : m_parser.optionNames()) {
        if (!names.contains(name))
            continue;
        const QStringList all = m_parser.values(name);
        qsizetype& index = taken[name];
        if (index < all.size())
            result.emplace_back(name, all[index]);
        ++index;
    }
    return result;
}

QString CommandLine::lastGiven(const QStringList& names) const {
    const QStringList given = m_parser.optionNames();
    for (auto it = given.crbegin(); it != given.crend(); ++it) {
        if (names.contains(*it))
            return *it;
    }
    return {};
}

std::optional<bool> CommandLine::pseudonymise() const {
    const QString last = lastGiven({QStringLiteral("pseudonymise"), QStringLiteral("pseudonymize"),
                                    QStringLiteral("identified")});
    if (last.isEmpty())
        return std::nullopt;
    return last != QStringLiteral("identified");
}

int CommandLine::usageError(QTextStream& err, const QString& message, bool withUsage) const {
    err << messagePrefix(m_command) << message << '\n';
    if (withUsage)
        err << '\n' << m_usage;
    return 2;
}

int CommandLine::parseError(QTextStream& err, const QString& message) const {
    if (m_oneLineErrors) {
        return usageError(
            err, QStringLiteral("%1 (see rehabmotion-cli %2 --help)").arg(message, m_command));
    }
    return usageError(err, message, true);
}

QString CommandLine::typedAs(const QStringList& arguments, const QString& name) const {
    // The argument as the user typed it, for messages: "--frob" rather than the parser's "frob".
    for (const QString& argument : arguments) {
        QString bare = argument.section(u'=', 0, 0);
        while (bare.startsWith(u'-'))
            bare.remove(0, 1);
        if (bare == name && argument.startsWith(u'-'))
            return argument.section(u'=', 0, 0);
    }
    return QStringLiteral("--") + name;
}

} // namespace rehab::cli
