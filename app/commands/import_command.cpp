// `rehabmotion-cli import --patient CLINIC_ID --input RAW.csv [--kind pre|post|follow-up]`: a raw
// recording made elsewhere becomes a processed, stored session of the patient; prints the new
// session's id alone on stdout, for scripts.
#include "commands/command_database.h"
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
    QString databasePath;
    QString settingsPath;
    QString clinicId;
    QString input;
    QString kindText;
    session::ImportOptions options;
    for (qsizetype i = 0; i < arguments.size(); ++i) {
        const QString& a = arguments[i];
        QString* target = nullptr;
        if (a == QStringLiteral("-h") || a == QStringLiteral("--help")) {
            out << importUsage();
            return 0;
        } else if (a == QStringLiteral("--strict")) {
            options.processing.calibration.refuseFailedFunctional = true;
            continue;
        } else if (a == QStringLiteral("--database")) {
            target = &databasePath;
        } else if (a == QStringLiteral("--settings")) {
            target = &settingsPath;
        } else if (a == QStringLiteral("--patient")) {
            target = &clinicId;
        } else if (a == QStringLiteral("--input")) {
            target = &input;
        } else if (a == QStringLiteral("--kind")) {
            target = &kindText;
        } else if (a == QStringLiteral("--exercise")) {
            target = &options.exercise;
        } else {
            err << "import: unknown argument '" << a << "' (see rehabmotion-cli import --help)\n";
            return 2;
        }
        if (!takeOptionValue(arguments, i, *target)) {
            err << "import: " << a << " needs a value\n";
            return 2;
        }
    }
    if (clinicId.isEmpty() || input.isEmpty()) {
        err << "import: --patient and --input are required (see rehabmotion-cli import --help)\n";
        return 2;
    }
    if (!kindText.isEmpty() && !kindFromArgument(kindText, options.kind)) {
        err << "import: unknown kind '" << kindText << "' (baseline, pre, post or follow-up)\n";
        return 2;
    }
    auto database = openCommandDatabase(databasePath, settingsPath);
    if (!database) {
        err << "import: " << QString::fromStdString(database.error().message) << '\n';
        return 1;
    }
    auto patientId = patientIdByClinicId(**database, clinicId);
    if (!patientId) {
        err << "import: " << QString::fromStdString(patientId.error().message) << '\n';
        return 1;
    }
    auto result = session::importRawRecording(**database, *patientId, input, options);
    if (!result) {
        err << "import: " << QString::fromStdString(result.error().message) << '\n';
        return 1;
    }
    for (const std::string& note : result->notes) {
        err << "import: note: " << QString::fromStdString(note) << '\n';
    }
    if (!result->resultStored) {
        // The session and its raw samples are stored; only its processed result is missing.
        err << "import: " << result->storedResultError << '\n';
    }
    out << result->sessionId << '\n';
    return 0;
}

} // namespace rehab::cli
