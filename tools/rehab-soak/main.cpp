// rehab-soak: a developer's reliability run (docs/reliability.md, "Soak and faults"): a long,
// accelerated session of the simulated suit under bad radio conditions through the whole live path
// (protocol codec, timeline, the session Pipeline, the RecordingWriter on its own thread into a
// file database), then checks of what was stored: nothing crashed or failed, every node's stored
// samples are in time order, every hole is marked as a gap, the memory stayed flat, and the
// session's angles and summary match the simulator's ground truth within the body model's
// accuracy targets (docs/validation.md: hinge < 2 deg, universal joints < 3 deg RMSE). It prints a
// report and exits 1 when a check fails. Not a clinical command: not part of rehabmotion-cli, not
// installed by the package.
#include "soak.h"

#include <QCoreApplication>
#include <cstdio>

int main(int argc, char* argv[]) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("rehab-soak"));
    QTextStream out(stdout);
    QTextStream err(stderr);
    const rehab::soak::ParsedOptions parsed =
        rehab::soak::parseSoakOptions(QCoreApplication::arguments().mid(1), out, err);
    if (!parsed.options)
        return parsed.exitCode;
    return rehab::soak::runSoak(*parsed.options, out, err);
}
