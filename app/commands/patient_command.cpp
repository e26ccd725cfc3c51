// `rehabmotion-cli patient add`: registers a patient in the database, for batch work and scripts
// (e.g. before `import`); `patient list` lists the registered patients; `patient delete` deletes
// one with all their data, through the same storage call as the workstation's Delete button.
#include "commands/command_database.h"
#include "commands/commands.h"

#include <QDate>
#include <algorithm>
#include <cmath>

namespace rehab::cli {
namespace {

// The height the workstation's patient form proposes; stored when the command is given none
// (the database requires one) and said so in the output.
constexpr double kDefaultHeightCm = 170.0;

QString patientUsage() {
    return QStringLiteral(
        "Usage: rehabmotion-cli [--database PATH] patient add --id CLINIC_ID --name NAME\n"
        "                       [--birth YYYY-MM-DD] [--height-cm H]\n"
        "       rehabmotion-cli [--database PATH] patient list\n"
        "       rehabmotion-cli [--database PATH] patient delete --id CLINIC_ID [--yes]\n"
        "\n"
        "add: stores a new patient. The clinic identifier must be new; the height (50-250 cm)\n"
        "sizes the skeleton (170 cm when not given). Prints the new patient's clinic id.\n"
        "list: one line per patient: clinic id, name, date of birth, height.\n"
        "delete: deletes the patient and all their sessions, recordings and markers, and wipes\n"
        "them from the database file's free space, its write-ahead log, its full-text index and\n"
        "its migration backups. Asks first (type 'yes'), unless --yes is given. The audit log\n"
        "keeps the deletion's time, the clinician and the patient's internal number only.\n"
        "\n"
        "Options:\n"
        "  --database PATH   the SQLite database (default: the workstation's own database)\n"
        "  --settings FILE   the settings file naming the database (default: the workstation's)\n"
        "  --id CLINIC_ID    the clinic's identifier of the patient (required)\n"
        "  --name NAME       the patient's name (required)\n"
        "  --birth DATE      date of birth, YYYY-MM-DD\n"
        "  --height-cm H     body height in centimetres\n"
        "  --yes             delete without asking (scripts)\n"
        "  -h, --help        show this help\n");
}

int listPatients(const QString& databasePath, const QString& settingsPath, QTextStream& out,
                 QTextStream& err) {
    auto database = openCommandDatabase(databasePath, settingsPath);
    if (!database) {
        err << "patient list: " << fromStd(database.error().message) << '\n';
        return 1;
    }
    const auto patients = (*database)->patients().all();
    if (!patients) {
        err << "patient list: " << fromStd(patients.error().message) << '\n';
        return 1;
    }
    for (const storage::PatientRecord& p : *patients) {
        out << p.clinicId << '\t' << p.displayName << '\t'
            << (p.dateOfBirth.isValid() ? p.dateOfBirth.toString(Qt::ISODate) : QStringLiteral("-"))
            << '\t' << QString::number(p.heightM * 100.0, 'f', 0) << " cm\n";
    }
    return 0;
}

int deletePatient(const QString& databasePath, const QString& settingsPath, const QString& clinicId,
                  bool confirmed, QTextStream& out, QTextStream& err) {
    if (clinicId.trimmed().isEmpty()) {
        err << "patient delete: --id CLINIC_ID is required\n";
        return 2;
    }
    auto database = openCommandDatabase(databasePath, settingsPath);
    if (!database) {
        err << "patient delete: " << fromStd(database.error().message) << '\n';
        return 1;
    }
    const auto patients = (*database)->patients().all();
    if (!patients) {
        err << "patient delete: " << fromStd(patients.error().message) << '\n';
        return 1;
    }
    const auto found =
        std::find_if(patients->begin(), patients->end(), [&](const storage::PatientRecord& p) {
            return p.clinicId == clinicId.trimmed();
        });
    if (found == patients->end()) {
        err << "patient delete: no patient has the clinic id '" << clinicId.trimmed() << "'\n";
        return 1;
    }
    const auto preview = (*database)->patients().deletionPreview(found->id);
    if (!preview) {
        err << "patient delete: " << fromStd(preview.error().message) << '\n';
        return 1;
    }
    if (!confirmed) {
        out << "Delete " << preview->displayName << " (clinic id " << preview->clinicId << ") with "
            << preview->sessionCount << " sessions, " << preview->sampleCount << " raw samples and "
            << preview->markerCount
            << " markers permanently? It cannot be undone. Type 'yes' to delete: " << Qt::flush;
        QTextStream in(stdin);
        if (in.readLine().trimmed() != QStringLiteral("yes")) {
            err << "patient delete: not deleted\n";
            return 1;
        }
    }
    const auto deleted = (*database)->patients().remove(found->id);
    if (!deleted) {
        err << "patient delete: " << fromStd(deleted.error().message) << '\n';
        return 1;
    }
    out << "Deleted " << deleted->clinicId << ": " << deleted->sessionCount << " sessions, "
        << deleted->sampleCount << " raw samples, " << deleted->markerCount << " markers.\n";
    return 0;
}

} // namespace

int patientCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    QString databasePath;
    QString settingsPath;
    QString action;
    QString clinicId;
    QString name;
    QString birth;
    QString height;
    bool heightGiven = false;
    bool yes = false;
    for (qsizetype i = 0; i < arguments.size(); ++i) {
        const QString& a = arguments[i];
        QString* target = nullptr;
        if (a == QStringLiteral("-h") || a == QStringLiteral("--help")) {
            out << patientUsage();
            return 0;
        } else if (a == QStringLiteral("--yes")) {
            yes = true;
            continue;
        } else if (a == QStringLiteral("--database")) {
            target = &databasePath;
        } else if (a == QStringLiteral("--settings")) {
            target = &settingsPath;
        } else if (a == QStringLiteral("--id")) {
            target = &clinicId;
        } else if (a == QStringLiteral("--name")) {
            target = &name;
        } else if (a == QStringLiteral("--birth")) {
            target = &birth;
        } else if (a == QStringLiteral("--height-cm")) {
            target = &height;
            heightGiven = true;
        } else if (action.isEmpty() && !a.startsWith(u'-')) {
            action = a;
            continue;
        } else {
            err << "patient: unknown argument '" << a << "' (see rehabmotion-cli patient --help)\n";
            return 2;
        }
        if (!takeOptionValue(arguments, i, *target)) {
            err << "patient: " << a << " needs a value\n";
            return 2;
        }
    }
    if (action == QStringLiteral("list"))
        return listPatients(databasePath, settingsPath, out, err);
    if (action == QStringLiteral("delete"))
        return deletePatient(databasePath, settingsPath, clinicId, yes, out, err);
    if (action != QStringLiteral("add")) {
        err << (action.isEmpty() ? QStringLiteral("patient: say what to do: add, list or delete\n")
                                 : QStringLiteral("patient: unknown action '%1' (add, list or "
                                                  "delete)\n")
                                       .arg(action));
        return 2;
    }
    if (clinicId.trimmed().isEmpty() || name.trimmed().isEmpty()) {
        err << "patient add: --id CLINIC_ID and --name NAME are required\n";
        return 2;
    }

    storage::PatientRecord patient;
    patient.clinicId = clinicId.trimmed();
    patient.displayName = name.trimmed();
    if (!birth.isEmpty()) {
        patient.dateOfBirth = QDate::fromString(birth, Qt::ISODate);
        if (!patient.dateOfBirth.isValid() || birth.size() != 10) {
            err << "patient add: --birth '" << birth << "' is not a date of the form YYYY-MM-DD\n";
            return 2;
        }
    }
    double heightCm = kDefaultHeightCm;
    if (heightGiven) {
        bool ok = false;
        heightCm = height.toDouble(&ok);
        if (!ok || !std::isfinite(heightCm)) {
            err << "patient add: --height-cm '" << height << "' is not a number of centimetres\n";
            return 2;
        }
    }
    patient.heightM = heightCm / 100.0;

    auto database = openCommandDatabase(databasePath, settingsPath);
    if (!database) {
        err << "patient add: " << fromStd(database.error().message) << '\n';
        return 1;
    }
    const Result<std::int64_t> id = (*database)->patients().add(patient);
    if (!id) {
        err << "patient add: " << fromStd(id.error().message) << '\n';
        return 1;
    }
    out << patient.clinicId << '\n';
    if (!heightGiven) {
        err << "patient add: no --height-cm given; stored " << kDefaultHeightCm
            << " cm (edit it in the workstation)\n";
    }
    return 0;
}

} // namespace rehab::cli
