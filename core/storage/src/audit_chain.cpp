// The audit log's hash chain; the canonical form is described in audit_chain.h.
#include "audit_chain.h"

#include "session_store.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QSqlQuery>
#include <QVariant>
#include <vector>

using namespace Qt::StringLiterals;

namespace rehab::storage::detail {
namespace {

constexpr auto kCanonicalTag = "rehabmotion-audit-1";
constexpr qsizetype kHashHexLength = 64;

void appendField(QByteArray& out, const QString& value) {
    const QByteArray utf8 = value.toUtf8();
    out.append('\n');
    out.append(QByteArray::number(utf8.size()));
    out.append(':');
    out.append(utf8);
}

/// The hashed fields of a row selected as id, at_utc, clinician, action, patient_id, detail.
AuditRowContent contentOfRow(const QSqlQuery& query) {
    AuditRowContent row;
    row.id = query.value(0).toLongLong();
    row.atUtc = query.value(1).toString();
    row.clinician = query.value(2).toString();
    row.action = query.value(3).toString();
    if (!query.value(4).isNull())
        row.patientId = query.value(4).toLongLong();
    row.detail = query.value(5).toString();
    return row;
}

QString shortHash(const QString& hash) {
    return hash.size() > 12 ? hash.left(12) + u"..."_s : hash;
}

} // namespace

QString auditGenesisHash() {
    return QString(kHashHexLength, u'0');
}

QByteArray auditCanonicalContent(const AuditRowContent& row) {
    QByteArray out(kCanonicalTag);
    appendField(out, QString::number(row.id));
    appendField(out, row.atUtc);
    appendField(out, row.clinician);
    appendField(out, row.action);
    appendField(out, row.patientId ? QString::number(*row.patientId) : QString());
    appendField(out, row.detail);
    return out;
}

QString auditRowHash(const QString& prevHash, const AuditRowContent& row) {
    QCryptographicHash hash(QCryptographicHash::Sha256);
    hash.addData(prevHash.toUtf8());
    hash.addData(auditCanonicalContent(row));
    return QString::fromLatin1(hash.result().toHex());
}

namespace {

Result<void> insertSealed(const SqlConnection& connection, const QString& prevHash,
                          const AuditRowContent& row, const QString& rowHash) {
    Result<QSqlQuery> stored = connection.run(
        u"write the audit log"_s,
        u"INSERT INTO audit_log (id, at_utc, clinician, action, patient_id, detail, prev_hash, "
        u"row_hash) VALUES (?, ?, ?, ?, ?, ?, ?, ?)"_s,
        {sqlInteger(row.id), row.atUtc, nonNull(row.clinician), row.action,
         row.patientId ? sqlInteger(*row.patientId) : QVariant(), nonNull(row.detail), prevHash,
         rowHash});
    if (!stored)
        return tl::unexpected(stored.error());
    return {};
}

Result<void> appendOnSqlite(const SqlConnection& connection, AuditRowContent row) {
    Result<QSqlQuery> last =
        connection.run(u"read the end of the audit log"_s,
                       u"SELECT id, row_hash FROM audit_log ORDER BY id DESC LIMIT 1"_s);
    if (!last)
        return tl::unexpected(last.error());
    QString prevHash = auditGenesisHash();
    row.id = 1;
    if (last->next()) {
        row.id = last->value(0).toLongLong() + 1;
        prevHash = last->value(1).toString();
    }
    last->finish();
    row.atUtc = utcText(QDateTime::currentDateTimeUtc());
    return insertSealed(connection, prevHash, row, auditRowHash(prevHash, row));
}

} // namespace

Result<void> writeAudit(const SqlConnection& connection, const QString& clinician,
                        const QString& action, std::optional<std::int64_t> patientId,
                        const QString& detail) {
    AuditRowContent row;
    row.clinician = clinician;
    row.action = action;
    row.patientId = patientId;
    row.detail = detail;
    if (!connection.isSqlite()) {
        // The trigger audit_log_append numbers the entry, takes the server's clock and chains it.
        Result<QSqlQuery> stored = connection.run(
            u"write the audit log"_s,
            u"INSERT INTO audit_log (clinician, action, patient_id, detail) VALUES (?, ?, ?, ?)"_s,
            {nonNull(clinician), action, patientId ? sqlInteger(*patientId) : QVariant(),
             nonNull(detail)});
        if (!stored)
            return tl::unexpected(stored.error());
        return {};
    }
    if (connection.inTransaction())
        return appendOnSqlite(connection, row);
    // Reading the chain's end and appending must not interleave with another process's append.
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return r;
    if (Result<void> r = appendOnSqlite(connection, row); !r)
        return r;
    return transaction.commit();
}

Result<AuditVerification> verifyAuditChain(const SqlConnection& connection) {
    Result<QSqlQuery> query = connection.run(
        u"read the audit log"_s,
        u"SELECT id, at_utc, clinician, action, patient_id, detail, prev_hash, row_hash "
        u"FROM audit_log ORDER BY id"_s);
    if (!query)
        return tl::unexpected(query.error());
    AuditVerification result;
    QString expectedPrev = auditGenesisHash();
    std::optional<std::int64_t> previousId;
    while (query->next()) {
        AuditRowContent row = contentOfRow(*query);
        const QString prevHash = query->value(6).toString();
        const QString rowHash = query->value(7).toString();
        ++result.rowCount;
        if (result.firstBrokenId)
            continue; // count the rest
        if (prevHash != expectedPrev) {
            result.firstBrokenId = row.id;
            result.problem =
                previousId ? u"prev_hash is %1, but entry %2 before it has row_hash %3: an entry "
                             u"between them was removed, or entry %2 was rewritten"_s.arg(
                                 shortHash(prevHash), QString::number(*previousId),
                                 shortHash(expectedPrev))
                           : u"prev_hash of the first entry is %1, not the start of a chain: the "
                             u"entries before it were removed"_s.arg(shortHash(prevHash));
            continue;
        }
        const QString recomputed = auditRowHash(prevHash, row);
        if (recomputed != rowHash) {
            result.firstBrokenId = row.id;
            result.problem =
                u"row_hash is %1, but the entry's content gives %2: the entry was "
                u"changed after it was written"_s.arg(shortHash(rowHash), shortHash(recomputed));
            continue;
        }
        expectedPrev = rowHash;
        previousId = row.id;
    }
    return result;
}

Result<void> sealLegacyAuditRows(const SqlConnection& connection) {
    Result<QSqlQuery> query = connection.run(
        u"read the audit log"_s,
        u"SELECT id, at_utc, clinician, action, patient_id, detail FROM audit_log_v5 "
        u"ORDER BY id"_s);
    if (!query)
        return tl::unexpected(query.error());
    std::vector<AuditRowContent> rows;
    while (query->next()) {
        AuditRowContent row = contentOfRow(*query);
        rows.push_back(std::move(row));
    }
    query->finish();
    QString prevHash = auditGenesisHash();
    for (const AuditRowContent& row : rows) {
        const QString rowHash = auditRowHash(prevHash, row);
        if (Result<void> r = insertSealed(connection, prevHash, row, rowHash); !r)
            return r;
        prevHash = rowHash;
    }
    if (Result<QSqlQuery> r =
            connection.run(u"update the database schema"_s, u"DROP TABLE audit_log_v5"_s);
        !r)
        return tl::unexpected(r.error());
    return {};
}

} // namespace rehab::storage::detail
