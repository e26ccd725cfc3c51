// rehabmotion-cli: the batch side of RehabMotion. Each command is a function of its arguments and
// the two output streams, so that it can be tested without spawning a process.
#pragma once

#include <QStringList>
#include <QTextStream>

namespace rehab::cli {

/// Runs the command line `arguments` (without the program name); returns the process exit code:
/// 0 success, 1 the command failed, 2 a usage error.
int run(const QStringList& arguments, QTextStream& out, QTextStream& err);

} // namespace rehab::cli
