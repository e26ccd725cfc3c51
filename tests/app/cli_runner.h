// Runs rehabmotion-cli's entry point in-process and captures what it writes, for the CLI tests.
#pragma once

#include "cli.h"

#include <QString>
#include <QStringList>
#include <QTextStream>

namespace rehab::cli::testing {

struct Outcome {
    int exitCode = -1;
    QString out;
    QString err;
};

inline Outcome runCli(const QStringList& arguments) {
    Outcome outcome;
    QTextStream out(&outcome.out);
    QTextStream err(&outcome.err);
    outcome.exitCode = rehab::cli::run(arguments, out, err);
    out.flush();
    err.flush();
    return outcome;
}

} // namespace rehab::cli::testing
