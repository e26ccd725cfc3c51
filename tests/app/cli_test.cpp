// The command-line tool's contract: help and version on stdout with exit 0, usage errors on stderr
// with exit 2.
#include "cli_runner.h"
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
