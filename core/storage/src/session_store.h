// Session rows shared by Database (complete sessions, recovery) and RecordingWriter (live ones):
// validation, insertion with the node setup, summaries and the recovery of sessions
// whose writer died. Private to rehab_storage.
#pragma once

#include "rehab/motion/range_of_motion.h"
#include "rehab/storage/records.h"
#include "sql_connection.h"

#include <QDateTime>
#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

namespace rehab::storage::detail {

/// ISO 8601 UTC with milliseconds ("2026-05-01T09:30:00.000Z"); sorts correctly as text.
QString utcText(const QDateTime& time);
QDateTime utcFromText(const QString& text);
/// QtSql binds a null QString as SQL NULL, which the NOT NULL text columns refuse; an empty text is
/// what "nothing entered" means for them.
QString nonNull(const QString& text);
/// A nullable double for binding.
QVariant optionalReal(const std::optional<double>& value);
QString angleName(motion::AngleChannel channel);
std::optional<motion::AngleChannel> angleFromName(const QString& name);

/// "<host>:<pid>" of this process: who is writing a session that is "recording".
QString recorderIdentity();

Result<void> validateSession(const SessionRecord& session);
/// Inserts the session row and its node setup (the caller holds a write transaction).
Result<std::int64_t> insertSession(const SqlConnection& connection, const SessionRecord& session,
                                   SessionStatus status, const QString& recorder);
/// Replaces the protocol steps of a session (the caller holds a write transaction).
Result<void> replaceProtocolSteps(const SqlConnection& connection, std::int64_t sessionId,
                                  const std::vector<ProtocolStep>& steps);
/// The problem of a protocol, empty when it can be stored.
std::optional<QString> protocolProblem(const std::vector<ProtocolStep>& steps);

/// Inserts one summary row per range (the caller holds a write transaction).
Result<void> insertSummaries(const SqlConnection& connection, std::int64_t sessionId,
                             const std::vector<AngleSummary>& ranges, double sampleRateHz);

/// Marks sessions left "recording" by a writer that no longer runs as interrupted, and completes
/// interrupted sessions left without summaries (a writer that failed or was destroyed unfinished):
/// their duration and summaries are computed from what was committed. Returns their ids.
Result<std::vector<std::int64_t>> recoverInterruptedSessions(const SqlConnection& connection,
                                                             const QString& clinician);

/// Marks one session interrupted now, without computing anything (a writer that failed).
Result<void> markInterrupted(const SqlConnection& connection, std::int64_t sessionId);

} // namespace rehab::storage::detail
