// The audit log read back, written from outside the library, and its hash chain verified
// (audit_chain.cpp computes the hashes).
#include "rehab/storage/audit_log.h"

#include "audit_chain.h"
#include "session_store.h"
#include "store_context.h"

#include <QStringList>

using namespace Qt::StringLiterals;

namespace rehab::storage {

using detail::failWith;
using detail::sqlInteger;

Result<std::vector<AuditEntry>> AuditLog::entries(std::optional<std::int64_t> patientId) {
    // A patient created after an entry cannot be its subject: SQLite may give a deleted patient's
    // id to a new one, whose clinic id must not appear on the old entries.
    Result<QSqlQuery> query = m_context.connection.run(
        u"read the audit log"_s,
        u"SELECT a.id, a.at_utc, a.clinician, a.action, a.patient_id, p.clinic_id, a.detail, "
        u"a.prev_hash, a.row_hash FROM audit_log a LEFT JOIN patients p "
        u"ON p.id = a.patient_id AND p.created_at_utc <= a.at_utc"_s +
            (patientId ? u" WHERE a.patient_id = ?"_s : QString()) + u" ORDER BY a.id DESC"_s,
        patientId ? QVariantList{sqlInteger(*patientId)} : QVariantList{});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<AuditEntry> entries;
    while (query->next()) {
        AuditEntry entry;
        entry.id = query->value(0).toLongLong();
        entry.atUtc = detail::utcFromText(query->value(1).toString());
        entry.clinician = query->value(2).toString();
        entry.action = query->value(3).toString();
        if (!query->value(4).isNull())
            entry.patientId = query->value(4).toLongLong();
        entry.patientClinicId = query->value(5).toString();
        entry.detail = query->value(6).toString();
        entry.prevHash = query->value(7).toString();
        entry.rowHash = query->value(8).toString();
        entries.push_back(std::move(entry));
    }
    return entries;
}

Result<void> AuditLog::log(const QString& action, std::optional<std::int64_t> patientId,
                           const QString& detailText) {
    static const QStringList kActions = {u"view"_s,   u"search"_s, u"export"_s, u"import"_s,
                                         u"delete"_s, u"create"_s, u"update"_s, u"recover"_s};
    if (!kActions.contains(action))
        return failWith(
            u"'%1' is not an audit action (one of %2)."_s.arg(action, kActions.join(u", "_s)));
    return m_context.audit(action, patientId, detailText);
}

Result<void> AuditLog::logForSession(const QString& action, std::int64_t sessionId,
                                     const QString& detailText) {
    Result<std::int64_t> patientId = m_context.patientOfSession(sessionId);
    if (!patientId)
        return tl::unexpected(patientId.error());
    return log(action, *patientId, detailText);
}

Result<AuditVerification> AuditLog::verifyChain() {
    return detail::verifyAuditChain(m_context.connection);
}

} // namespace rehab::storage
