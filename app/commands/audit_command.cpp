// `rehabmotion-cli audit verify`: walks the audit log's hash chain and names the first entry that
// does not match; `audit list`: the entries, newest first. The chain is described in
// docs/data-model.md ("Audit log").
#include "commands/command_database.h"
#include "commands/command_line.h"
#include "commands/commands.h"

namespace rehab::cli {
namespace {

QString auditUsage() {
    return QStringLiteral(
        "Usage: rehabmotion-cli [--database PATH] audit verify\n"
        "       rehabmotion-cli [--database PATH] audit list [--patient CLINIC_ID] [--limit N]\n"
        "\n"
        "verify: recomputes the SHA-256 hash chain of the audit log from the first entry to the\n"
        "last. Prints \"N rows, chain intact\" and exits 0, or names the first entry that was\n"
        "changed or whose predecessor was removed, and exits 1.\n"
        "list: one line per entry, newest first: id, time (UTC), clinician, action, patient\n"
        "(clinic id while the patient exists, else the internal number), detail.\n"
        "\n"
        "Options:\n"
        "  --database PATH      the SQLite database or a PostgreSQL URI (default: the\n"
        "                       workstation's own database)\n"
        "  --settings FILE      the settings file naming the database (default: the "
        "workstation's)\n"
        "  --patient CLINIC_ID  only the entries of this patient\n"
        "  --limit N            at most N entries (default: all)\n"
        "  -h, --help           show this help\n");
}

QString entryLine(QString text) {
    return text.replace(u'\n', u' ').replace(u'\t', u' ');
}

int verify(storage::Database& database, QTextStream& out, QTextStream& err) {
    const Result<storage::AuditVerification> result = database.audit().verifyChain();
    if (!result) {
        err << "rehabmotion-cli audit verify: " << QString::fromStdString(result.error().message)
            << '\n';
        return 1;
    }
    if (result->intact()) {
        out << result->rowCount << " rows, chain intact\n";
        return 0;
    }
    err << "rehabmotion-cli audit verify: chain broken at row " << *result->firstBrokenId << " of "
        << result->rowCount << ": " << result->problem << '\n';
    return 1;
}

int list(storage::Database& database, const QString& clinicId, qsizetype limit, QTextStream& out,
         QTextStream& err) {
    std::optional<std::int64_t> patientId;
    if (!clinicId.isEmpty()) {
        const Result<std::int64_t> id = patientIdByClinicId(database, clinicId);
        if (!id) {
            err << "rehabmotion-cli audit list: " << QString::fromStdString(id.error().message)
                << '\n';
            return 1;
        }
        patientId = *id;
    }
    const auto entries = database.audit().entries(patientId);
    if (!entries) {
        err << "rehabmotion-cli audit list: " << QString::fromStdString(entries.error().message)
            << '\n';
        return 1;
    }
    out << "id\tat_utc\tclinician\taction\tpatient\tdetail\n";
    qsizetype shown = 0;
    for (const storage::AuditEntry& e : *entries) {
        if (limit >= 0 && shown++ >= limit)
            break;
        const QString patient = !e.patientClinicId.isEmpty() ? e.patientClinicId
                                : e.patientId ? QStringLiteral("#%1").arg(*e.patientId)
                                              : QStringLiteral("-");
        out << e.id << '\t' << e.atUtc.toString(Qt::ISODateWithMs) << '\t' << entryLine(e.clinician)
            << '\t' << e.action << '\t' << entryLine(patient) << '\t' << entryLine(e.detail)
            << '\n';
    }
    return 0;
}

} // namespace

int auditCommand(const QStringList& arguments, QTextStream& out, QTextStream& err) {
    CommandLine line(QStringLiteral("audit"), auditUsage());
    line.addDatabaseOptions();
    line.addValueOptions({{"patient", "CLINIC_ID"}, {"limit", "N"}});
    if (const std::optional<int> done = line.parse(arguments, out, err, 1))
        return *done;
    qsizetype limit = -1;
    if (line.isSet(QStringLiteral("limit"))) {
        const QString value = line.value(QStringLiteral("limit"));
        bool ok = false;
        limit = value.toLongLong(&ok);
        if (!ok || limit < 0) {
            return line.usageError(
                err, QStringLiteral("--limit needs a number of entries, not '%1'").arg(value));
        }
    }
    const QString subcommand = line.positional().value(0);
    if (subcommand != QStringLiteral("verify") && subcommand != QStringLiteral("list")) {
        return line.usageError(err,
                               subcommand.isEmpty()
                                   ? QStringLiteral("say verify or list")
                                   : QStringLiteral("unknown subcommand '%1'").arg(subcommand),
                               true);
    }
    const QString clinicId = line.value(QStringLiteral("patient"));
    auto database = openCommandDatabase(line.databasePath(), line.settingsPath());
    if (!database) {
        err << "rehabmotion-cli audit: " << QString::fromStdString(database.error().message)
            << '\n';
        return 1;
    }
    if (subcommand == QStringLiteral("verify"))
        return verify(**database, out, err);
    return list(**database, clinicId, limit, out, err);
}

} // namespace rehab::cli
