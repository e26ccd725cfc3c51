// `rehabmotion-cli import --patient CLINIC_ID --input RAW.csv [--kind pre|post|follow-up]`: a raw
// recording made elsewhere becomes a processed, stored session of the patient; prints the new
// session's id alone on stdout, for scripts.
#include "commands/command_database.h"
#include "commands/command_line.h"
#include "commands/commands.h"
#include "rehab/session/session_import.h"

namespace rehab::cli {
namespace {

QString importUsage() {
    return QStringLiteral(
        "Usage: rehabmotion-cli [--database PATH] import --patient CLINIC_ID --input RAW.csv\n"
        "                       [--kind baseline|pre|post|follow-up] [--exercise TEXT]\n"
        "\n"
        "Imports a raw recording (docs/formats.md) into a new session of the patient: checks\n"
        "the file (errors give the line), calibrates the posture from the phases in its header,\n"
        "fuses every node, computes the clinical angles and their summary, and stores the raw\n"
        "samples, the angles and the ranges. Prints the new session's id alone on stdout.\n"
        "A file that cannot be imported stores nothing.\n"
        "\n"
        "Options:\n"
        "  --database PATH     the SQLite database (default: the workstation's own database)\n"
        "  --settings FILE     the settings file naming the database (default: the workstation's)\n"
        "  --patient CLINIC_ID the clinic's identifier of the patient (required)\n"
        "  --input FILE        the raw recording (required)\n"
        "  --kind KIND         baseline (default), pre (pre-treatment), post (post-treatment) or\n"
        "                      follow-up\n"
        "  --exercise TEXT     the exercise performed (default: \"Imported recording\")\n"
        "  --strict            refuse the recording when a functional movement fails its checks\n"
        "                      (default: calibrate that node by the N-pose, with a note)\n"
        "  -h, --help          show this help\n");
}

bool kindFromArgument(const QString& text, storage::SessionKind& kind) {
    if (text == QStringLiteral("pre")) {
        kind = storage::SessionKind::PreTreatment;
        return true;
    }
    if (text == QStringLiteral("post")) {
        kind = storage::SessionKind::PostTreatment;
        return true;
    }
    return storage::sessionKindFromKey(text, kind);
}

} // namespace

int importCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    CommandLine line(QStringLiteral("import"), importUsage());
    line.addDatabaseOptions();
    line.addValueOptions(
        {{"patient", "CLINIC_ID"}, {"input", "FILE"}, {"kind", "KIND"}, {"exercise", "TEXT"}});
    line.addSwitch({QStringLiteral("strict")});
    if (const std::optional<int> done = line.parse(arguments, out, err))
        return *done;
    const QString databasePath = line.databasePath();
    const QString settingsPath = line.settingsPath();
    const QString clinicId = line.value(QStringLiteral("patient"));
    const QString input = line.value(QStringLiteral("input"));
    const QString kindText = line.value(QStringLiteral("kind"));
    session::ImportOptions options;
    options.exercise = line.value(QStringLiteral("exercise"));
    if (line.isSet(QStringLiteral("strict")))
        options.processing.calibration.refuseFailedFunctional = true;
    if (clinicId.isEmpty() || input.isEmpty()) {
        return line.usageError(err, QStringLiteral("--patient and --input are required (see "
                                                   "rehabmotion-cli import --help)"));
    }
    if (!kindText.isEmpty() && !kindFromArgument(kindText, options.kind)) {
        err << "rehabmotion-cli import: unknown kind '" << kindText
            << "' (baseline, pre, post or follow-up)\n";
        return 2;
    }
    auto database = openCommandDatabase(databasePath, settingsPath);
    if (!database) {
        err << "rehabmotion-cli import: " << QString::fromStdString(database.error().message)
            << '\n';
        return 1;
    }
    auto patientId = patientIdByClinicId(**database, clinicId);
    if (!patientId) {
        err << "rehabmotion-cli import: " << QString::fromStdString(patientId.error().message)
            << '\n';
        return 1;
    }
    auto result = session::importRawRecording(**database, *patientId, input, options);
    if (!result) {
        err << "rehabmotion-cli import: " << QString::fromStdString(result.error().message) << '\n';
        return 1;
    }
    for (const std::string& note : result->notes) {
        err << "rehabmotion-cli import: note: " << QString::fromStdString(note) << '\n';
    }
    if (!result->resultStored) {
        // The session and its raw samples are stored; only its processed result is missing.
        err << "rehabmotion-cli import: " << result->storedResultError << '\n';
    }
    out << result->sessionId << '\n';
    return 0;
}

} // namespace rehab::cli
