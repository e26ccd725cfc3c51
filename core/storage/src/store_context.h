// What every repository of a Database shares: the connection, the clinician named in audit
// entries, and the reads more than one repository makes (patients, sessions with their parts,
// angle series, protocol steps and the range of an angle over a window). Private to
// rehab_storage.
#pragma once

#include "audit_chain.h"
#include "rehab/storage/records.h"
#include "session_store.h"
#include "sql_connection.h"

#include <QSqlQuery>
#include <QString>
#include <QVariantList>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace rehab::storage::detail {

struct StoreContext {
    explicit StoreContext(ConnectionSettings settings)
        : connection(std::move(settings))
        , clinician(qEnvironmentVariable("USER")) {}

    /// Appends an audit entry by clinician (inside the caller's transaction, if any).
    Result<void> audit(const QString& action, std::optional<std::int64_t> patientId,
                       const QString& detailText) const {
        return writeAudit(connection, clinician, action, patientId, detailText);
    }
    /// The patient of the session; an error naming the id when there is no such session.
    Result<std::int64_t> patientOfSession(std::int64_t sessionId) const;
    /// The sessions matching `where` (on sessions s), newest first, with result, summaries,
    /// ranges and node setup, read in one snapshot. Not audited: the callers write their entries.
    Result<std::vector<SessionRecord>> loadSessions(const QString& where,
                                                    const QVariantList& values) const;

    SqlConnection connection;
    QString clinician;
};

/// The column list every patient query reads (on patients p), in the order patientFromRow()
/// expects.
extern const QString kPatientColumns;
PatientRecord patientFromRow(const QSqlQuery& query);

/// The column list every summary query reads (on range_summaries r), from column `first` on.
extern const QString kSummaryColumns;
AngleSummary summaryFromRow(const QSqlQuery& query, int first);

/// One channel's stored angle series, radians (no audit entry: the callers write theirs).
Result<AngleSeries> readAngleSeries(const SqlConnection& connection, std::int64_t sessionId,
                                    const QString& channel);
/// The session's protocol steps in step order (not audited).
Result<std::vector<ProtocolStep>> readProtocol(const SqlConnection& connection,
                                               std::int64_t sessionId);
/// The range of angle `name` from fromS to toS with the accumulator every session summary uses
/// (motion::RangeAccumulator: non-finite samples skipped, out-of-range counted against the
/// default limits), as a stored summary would show it.
Result<AngleSummary> windowSummary(const SqlConnection& connection, std::int64_t sessionId,
                                   const QString& name, double fromS, double toS,
                                   double sampleRateHz);
/// Each protocol step's range over its window, in step order (not audited).
Result<std::vector<ProtocolStepRange>> readStepRanges(const SqlConnection& connection,
                                                      std::int64_t sessionId, double sampleRateHz);

} // namespace rehab::storage::detail
