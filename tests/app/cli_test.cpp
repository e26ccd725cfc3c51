// The command-line tool's contract: help and version on stdout with exit 0, usage errors on stderr
// with exit 2.
#include "cli_runner.h"
#include "commands/commands.h"
#include "rehab_version.h"

#include <gtest/gtest.h>

namespace {

using rehab::cli::testing::Outcome;
using rehab::cli::testing::runCli;

} // namespace

TEST(Cli, HelpListsTheCommands) {
    for (const QString& flag :
         {QStringLiteral("--help"), QStringLiteral("-h"), QStringLiteral("help")}) {
        const Outcome o = runCli({flag});
        EXPECT_EQ(o.exitCode, 0);
        EXPECT_TRUE(o.out.contains(QStringLiteral("Usage: rehabmotion-cli")));
        EXPECT_TRUE(o.err.isEmpty());
    }
}

TEST(Cli, VersionIsTheProjectVersion) {
    const Outcome o = runCli({QStringLiteral("--version")});
    EXPECT_EQ(o.exitCode, 0);
    EXPECT_EQ(o.out,
              QStringLiteral("rehabmotion-cli %1\n").arg(QStringLiteral(REHAB_VERSION_STRING)));
}

TEST(Cli, UnknownCommandIsAUsageError) {
    const Outcome o = runCli({QStringLiteral("frobnicate")});
    EXPECT_EQ(o.exitCode, 2);
    EXPECT_TRUE(o.out.isEmpty());
    EXPECT_TRUE(o.err.contains(QStringLiteral("unknown command or option 'frobnicate'")));
}

TEST(Cli, NoArgumentsIsAUsageError) {
    const Outcome o = runCli({});
    EXPECT_EQ(o.exitCode, 2);
    EXPECT_TRUE(o.err.contains(QStringLiteral("Usage:")));
}

// The normal ranges are the AAOS ones (resources/normative); the paper's Table 1 gives activity
// limits, which neither the report nor the angles summary compares with.
TEST(Cli, HelpNamesTheNormalRangesTheReportAndAnglesUse) {
    for (const char* command : {"report", "angles"}) {
        const Outcome o = runCli({QString::fromLatin1(command), QStringLiteral("--help")});
        EXPECT_EQ(o.exitCode, 0) << command;
        EXPECT_TRUE(o.out.contains(QStringLiteral("normal range"))) << command;
        EXPECT_TRUE(o.out.contains(QStringLiteral("(AAOS"))) << command;
        EXPECT_FALSE(o.out.contains(QStringLiteral("Table 1"))) << command << o.out.toStdString();
    }
}

// Every command's line is parsed alike (app/commands/command_line.h): --help prints its usage on
// stdout, an unknown option is a usage error (exit 2) named in "rehabmotion-cli <command>: ..." on
// stderr, as is an option whose value is missing; the session commands say it in one line.
TEST(Cli, EveryCommandReportsUsageErrorsAlike) {
    for (const rehab::cli::Command& command : rehab::cli::commands()) {
        const QString name = QString::fromLatin1(command.name);
        const Outcome help = runCli({name, QStringLiteral("--help")});
        EXPECT_EQ(help.exitCode, 0) << command.name;
        EXPECT_TRUE(help.out.startsWith(QStringLiteral("Usage: rehabmotion-cli"))) << command.name;
        EXPECT_TRUE(help.err.isEmpty()) << command.name;

        const Outcome unknown = runCli({name, QStringLiteral("--frobnicate")});
        EXPECT_EQ(unknown.exitCode, 2) << command.name;
        EXPECT_TRUE(unknown.out.isEmpty()) << command.name;
        EXPECT_TRUE(unknown.err.startsWith(
            QStringLiteral("rehabmotion-cli %1: unexpected argument '--frobnicate'").arg(name)))
            << unknown.err.toStdString();
        EXPECT_EQ(unknown.err.count(u'\n') == 1, command.usesDatabase) << command.name;
    }
    const Outcome missing = runCli({QStringLiteral("report"), QStringLiteral("--session")});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_EQ(missing.err, QStringLiteral("rehabmotion-cli report: --session needs a value (ID) "
                                          "(see rehabmotion-cli report --help)\n"));
    const Outcome missingFile = runCli({QStringLiteral("angles"), QStringLiteral("--input")});
    EXPECT_EQ(missingFile.exitCode, 2);
    EXPECT_TRUE(missingFile.err.startsWith(
        QStringLiteral("rehabmotion-cli angles: --input needs a value (FILE)\n\nUsage:")))
        << missingFile.err.toStdString();
}
