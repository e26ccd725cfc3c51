// `rehabmotion-cli sessions --patient CLINIC_ID`: a patient's sessions, one tab-separated line each
// (id, start, kind, duration, simulated or measured, status, exercise, the three largest ranges),
// newest first, for scripts that pick a session to report or export.
#include "commands/command_database.h"
#include "commands/command_line.h"
#include "commands/commands.h"
#include "rehab/motion/units.h"

#include <algorithm>

namespace rehab::cli {
namespace {

QString sessionsUsage() {
    return QStringLiteral(
        "Usage: rehabmotion-cli [--database PATH] sessions --patient CLINIC_ID\n"
        "\n"
        "Lists the patient's sessions, newest first, as tab-separated columns under a header "
        "line:\n"
        "id, started_utc (ISO 8601), kind (baseline, pre-treatment, post-treatment, follow-up),\n"
        "duration_s, data (simulated or measured), status (complete, interrupted, recording),\n"
        "exercise, and the headline ranges: the three largest ranges of motion, in degrees,\n"
        "as 'angle min..max'.\n"
        "\n"
        "Options:\n"
        "  --database PATH     the SQLite database (default: the workstation's own database)\n"
        "  --settings FILE     the settings file naming the database (default: the workstation's)\n"
        "  --patient CLINIC_ID the clinic's identifier of the patient (required)\n"
        "  -h, --help          show this help\n");
}

QString headlineRanges(const storage::SessionRecord& session) {
    std::vector<storage::AngleSummary> measured;
    std::copy_if(session.summaries.begin(), session.summaries.end(), std::back_inserter(measured),
                 [](const storage::AngleSummary& s) { return s.measured(); });
    std::stable_sort(measured.begin(), measured.end(),
                     [](const auto& a, const auto& b) { return a.rangeDeg() > b.rangeDeg(); });
    QStringList parts;
    for (std::size_t i = 0; i < std::min<std::size_t>(3, measured.size()); ++i) {
        parts << QStringLiteral("%1 %2..%3")
                     .arg(storage::channelNameOf(measured[i]))
                     .arg(*measured[i].minDeg(), 0, 'f', 1)
                     .arg(*measured[i].maxDeg(), 0, 'f', 1);
    }
    return parts.isEmpty() ? QStringLiteral("-") : parts.join(QStringLiteral(", "));
}

QString oneLine(QString text) {
    text.replace(u'\t', u' ');
    text.replace(u'\n', u' ');
    text.replace(u'\r', u' ');
    return text.isEmpty() ? QStringLiteral("-") : text;
}

} // namespace

int sessionsCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    CommandLine line(QStringLiteral("sessions"), sessionsUsage());
    line.addDatabaseOptions();
    line.addValueOption({QStringLiteral("patient")}, QStringLiteral("CLINIC_ID"));
    if (const std::optional<int> done = line.parse(arguments, out, err))
        return *done;
    const QString clinicId = line.value(QStringLiteral("patient"));
    if (clinicId.trimmed().isEmpty())
        return line.usageError(err, QStringLiteral("--patient CLINIC_ID is required"));
    auto database = openCommandDatabase(line.databasePath(), line.settingsPath());
    if (!database) {
        err << "rehabmotion-cli sessions: " << QString::fromStdString(database.error().message)
            << '\n';
        return 1;
    }
    const Result<std::int64_t> patientId = patientIdByClinicId(**database, clinicId);
    if (!patientId) {
        err << "rehabmotion-cli sessions: " << QString::fromStdString(patientId.error().message)
            << '\n';
        return 1;
    }
    const auto sessions = (*database)->sessions().ofPatient(*patientId);
    if (!sessions) {
        err << "rehabmotion-cli sessions: " << QString::fromStdString(sessions.error().message)
            << '\n';
        return 1;
    }
    out << "id\tstarted_utc\tkind\tduration_s\tdata\tstatus\texercise\theadline_ranges\n";
    for (const storage::SessionRecord& s : *sessions) {
        out << s.id << '\t' << s.startedAtUtc.toUTC().toString(Qt::ISODate) << '\t'
            << storage::sessionKindKey(s.kind) << '\t' << QString::number(s.durationS, 'f', 1)
            << '\t' << (s.simulated ? "simulated" : "measured") << '\t'
            << storage::sessionStatusKey(s.status) << '\t' << oneLine(s.exercise) << '\t'
            << headlineRanges(s) << '\n';
    }
    return 0;
}

} // namespace rehab::cli
