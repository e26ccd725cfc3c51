// Replaying a stored session: its raw samples, read back from the database, as a recording that
// ReplaySource plays through the same pipeline as a live source. Lives in the session layer because
// it joins storage and acquisition, which never include each other.
#pragma once

#include "rehab/acquisition/replay_source.h"
#include "rehab/motion/result.h"
#include "rehab/storage/database.h"

#include <cstdint>

namespace rehab::session {

/// The session's node setup and every node's raw samples merged in time order. Fails with a
/// message a user can read when the session does not exist, names a segment this program does not
/// know, or holds no raw samples.
Result<acquisition::ReplayRecording> replayRecordingOfSession(storage::Database& database,
                                                              std::int64_t sessionId);

} // namespace rehab::session
