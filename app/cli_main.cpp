// Entry point of rehabmotion-cli: a QCoreApplication (no display needed) around rehab::cli::run.
#include "cli.h"

#include <QCoreApplication>
#include <cstdio>

int main(int argc, char* argv[]) {
    QCoreApplication app(argc, argv);
    // No organisation name, as in the workstation, so both find the same data folder.
    QCoreApplication::setApplicationName(QStringLiteral("RehabMotion"));
    QTextStream out(stdout);
    QTextStream err(stderr);
    QStringList arguments = QCoreApplication::arguments();
    arguments.removeFirst();
    return rehab::cli::run(arguments, out, err);
}
