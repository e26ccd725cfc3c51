// The audit log as a hash chain (schema 6, docs/data-model.md "Audit log"): appending an entry,
// checking the chain, and sealing the entries an older schema wrote. Private to rehab_storage.
//
// Each row stores prev_hash, the row_hash of the row before it (64 zeros for the first), and
// row_hash = hex(SHA-256(UTF-8(prev_hash + canonical content))). The canonical content is the
// text "rehabmotion-audit-1" followed, for each of id, at_utc, clinician, action, patient_id
// (decimal; empty when none) and detail, by a line feed, the field's length in UTF-8 bytes in
// decimal, a colon and the field's text. The length prefix makes the form unambiguous whatever
// the fields hold. PostgreSQL computes the same in its insert trigger (schema.cpp).
#pragma once

#include "rehab/storage/records.h"
#include "sql_connection.h"

#include <QByteArray>
#include <QString>
#include <cstdint>
#include <optional>

namespace rehab::storage::detail {

/// The prev_hash of the first row.
QString auditGenesisHash();

/// The fields of one audit row that the hash covers.
struct AuditRowContent {
    std::int64_t id = 0;
    QString atUtc;
    QString clinician;
    QString action;
    std::optional<std::int64_t> patientId;
    QString detail;
};

/// The canonical content (see the top of this file), as UTF-8 bytes.
QByteArray auditCanonicalContent(const AuditRowContent& row);
/// hex(SHA-256(prevHash + canonical content)).
QString auditRowHash(const QString& prevHash, const AuditRowContent& row);

/// Appends one entry and extends the chain. On SQLite the hash and time are computed here, under
/// the write lock (a transaction of its own unless the caller holds one); on PostgreSQL the
/// server's insert trigger assigns the id, the time (its clock) and the hashes.
Result<void> writeAudit(const SqlConnection& connection, const QString& clinician,
                        const QString& action, std::optional<std::int64_t> patientId,
                        const QString& detail);

/// Walks the chain in id order and recomputes every hash.
Result<AuditVerification> verifyAuditChain(const SqlConnection& connection);

/// Schema 5 to 6 on SQLite: copies the rows of audit_log_v5 into the new audit_log in id order
/// with their hashes, then drops audit_log_v5 (PostgreSQL does the same in SQL).
Result<void> sealLegacyAuditRows(const SqlConnection& connection);

} // namespace rehab::storage::detail
