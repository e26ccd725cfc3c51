// `rehabmotion-cli patient add`: registers a patient in the database, for batch work and scripts
// (e.g. before `import`); `patient list` lists the registered patients; `patient delete` deletes
// one with all their data, through the same storage call as the workstation's Delete button.
#include "commands/command_database.h"
#include "commands/command_line.h"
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
        err << "rehabmotion-cli patient list: " << fromStd(database.error().message) << '\n';
        return 1;
    }
    const auto patients = (*database)->patients().all();
    if (!patients) {
        err << "rehabmotion-cli patient list: " << fromStd(patients.error().message) << '\n';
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
        err << "rehabmotion-cli patient delete: --id CLINIC_ID is required\n";
        return 2;
    }
    auto database = openCommandDatabase(databasePath, settingsPath);
    if (!database) {
        err << "rehabmotion-cli patient delete: " << fromStd(database.error().message) << '\n';
        return 1;
    }
    const auto patients = (*database)->patients().all();
    if (!patients) {
        err << "rehabmotion-cli patient delete: " << fromStd(patients.error().message) << '\n';
        return 1;
    }
    const auto found =
        std::find_if(patients->begin(), patients->end(), [&](const storage::PatientRecord& p) {
            return p.clinicId == clinicId.trimmed();
        });
    if (found == patients->end()) {
        err << "rehabmotion-cli patient delete: no patient has the clinic id '"
            << clinicId.trimmed() << "'\n";
        return 1;
    }
    const auto preview = (*database)->patients().deletionPreview(found->id);
    if (!preview) {
        err << "rehabmotion-cli patient delete: " << fromStd(preview.error().message) << '\n';
        return 1;
    }
    if (!confirmed) {
        out << "Delete " << preview->displayName << " (clinic id " << preview->clinicId << ") with "
            << preview->sessionCount << " sessions, " << preview->sampleCount << " raw samples and "
            << preview->markerCount
            << " markers permanently? It cannot be undone. Type 'yes' to delete: " << Qt::flush;
        QTextStream in(stdin);
        if (in.readLine().trimmed() != QStringLiteral("yes")) {
            err << "rehabmotion-cli patient delete: not deleted\n";
            return 1;
        }
    }
    const auto deleted = (*database)->patients().remove(found->id);
    if (!deleted) {
        err << "rehabmotion-cli patient delete: " << fromStd(deleted.error().message) << '\n';
        return 1;
    }
    out << "Deleted " << deleted->clinicId << ": " << deleted->sessionCount << " sessions, "
        << deleted->sampleCount << " raw samples, " << deleted->markerCount << " markers.\n";
    return 0;
}

} // namespace

int patientCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    CommandLine line(QStringLiteral("patient"), patientUsage());
    line.addDatabaseOptions();
    line.addValueOptions(
        {{"id", "CLINIC_ID"}, {"name", "NAME"}, {"birth", "DATE"}, {"height-cm", "H"}});
    line.addSwitch({QStringLiteral("yes")});
    if (const std::optional<int> done = line.parse(arguments, out, err, 1))
        return *done;
    const QString databasePath = line.databasePath();
    const QString settingsPath = line.settingsPath();
    const QString action = line.positional().value(0);
    const QString clinicId = line.value(QStringLiteral("id"));
    const QString name = line.value(QStringLiteral("name"));
    const QString birth = line.value(QStringLiteral("birth"));
    const QString height = line.value(QStringLiteral("height-cm"));
    const bool heightGiven = line.isSet(QStringLiteral("height-cm"));
    if (action == QStringLiteral("list"))
        return listPatients(databasePath, settingsPath, out, err);
    if (action == QStringLiteral("delete"))
        return deletePatient(databasePath, settingsPath, clinicId,
                             line.isSet(QStringLiteral("yes")), out, err);
    if (action != QStringLiteral("add")) {
        return line.usageError(
            err, action.isEmpty()
                     ? QStringLiteral("say what to do: add, list or delete")
                     : QStringLiteral("unknown action '%1' (add, list or delete)").arg(action));
    }
    if (clinicId.trimmed().isEmpty() || name.trimmed().isEmpty()) {
        err << "rehabmotion-cli patient add: --id CLINIC_ID and --name NAME are required\n";
        return 2;
    }

    storage::PatientRecord patient;
    patient.clinicId = clinicId.trimmed();
    patient.displayName = name.trimmed();
    if (!birth.isEmpty()) {
        patient.dateOfBirth = QDate::fromString(birth, Qt::ISODate);
        if (!patient.dateOfBirth.isValid() || birth.size() != 10) {
            err << "rehabmotion-cli patient add: --birth '" << birth
                << "' is not a date of the form YYYY-MM-DD\n";
            return 2;
        }
    }
    double heightCm = kDefaultHeightCm;
    if (heightGiven) {
        bool ok = false;
        heightCm = height.toDouble(&ok);
        if (!ok || !std::isfinite(heightCm)) {
            err << "rehabmotion-cli patient add: --height-cm '" << height
                << "' is not a number of centimetres\n";
            return 2;
        }
    }
    patient.heightM = heightCm / 100.0;

    auto database = openCommandDatabase(databasePath, settingsPath);
    if (!database) {
        err << "rehabmotion-cli patient add: " << fromStd(database.error().message) << '\n';
        return 1;
    }
    const Result<std::int64_t> id = (*database)->patients().add(patient);
    if (!id) {
        err << "rehabmotion-cli patient add: " << fromStd(id.error().message) << '\n';
        return 1;
    }
    out << patient.clinicId << '\n';
    if (!heightGiven) {
        err << "rehabmotion-cli patient add: no --height-cm given; stored " << kDefaultHeightCm
            << " cm (edit it in the workstation)\n";
    }
    return 0;
}

} // namespace rehab::cli
