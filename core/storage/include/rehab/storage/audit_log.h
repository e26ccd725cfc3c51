// The audit log of the clinical data store (schema 6: append-only, a hash chain;
// docs/data-model.md): reading its entries, writing the entries of work done outside the library
// (exports to files, imports) and verifying the chain. Reached through Database::audit(); the
// repositories write their own entries in the transactions of what they audit.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/storage/records.h"

#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

namespace rehab::storage {

namespace detail {
struct StoreContext;
}

class AuditLog {
public:
    explicit AuditLog(detail::StoreContext& context)
        : m_context(context) {}
    AuditLog(const AuditLog&) = delete;
    AuditLog& operator=(const AuditLog&) = delete;

    /// Audit entries, newest first; of one patient when patientId is given.
    Result<std::vector<AuditEntry>> entries(std::optional<std::int64_t> patientId = std::nullopt);
    /// The one way to write an entry from outside the library (exports to files, imports): action
    /// is one of view, search, export, import, delete, create, update, recover; the clinician is
    /// Database::clinician(). The detail must not hold a patient's name or free text.
    Result<void> log(const QString& action, std::optional<std::int64_t> patientId,
                     const QString& detail);
    /// log() for an entry about a session: the patient is the session's.
    Result<void> logForSession(const QString& action, std::int64_t sessionId,
                               const QString& detail);
    /// Recomputes the whole hash chain and reports the first entry that does not match.
    Result<AuditVerification> verifyChain();

private:
    detail::StoreContext& m_context;
};

} // namespace rehab::storage
