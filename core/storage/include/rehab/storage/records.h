// The clinical records the workstation keeps: patients and their measured sessions.
#pragma once

#include "rehab/motion/range_of_motion.h"

#include <QDate>
#include <QDateTime>
#include <QString>
#include <cstdint>
#include <vector>

namespace rehab::storage {

struct PatientRecord {
    std::int64_t id = 0;   ///< database key; 0 until stored
    QString clinicId;      ///< the clinic's own identifier; required, unique
    QString displayName;   ///< required
    QDate dateOfBirth;     ///< optional (null QDate when unknown)
    double heightM = 0.0;  ///< 0.5-2.5 m
    QString notes;
};

enum class SessionKind : std::uint8_t { Baseline, PreTreatment, PostTreatment, FollowUp };

/// "baseline", "pre-treatment", "post-treatment", "follow-up": the spelling stored in the database.
QString sessionKindKey(SessionKind kind);
/// The inverse of sessionKindKey; false for an unknown key.
bool sessionKindFromKey(const QString& key, SessionKind& kind);

struct SessionRecord {
    std::int64_t id = 0;
    std::int64_t patientId = 0;
    QDateTime startedAtUtc;
    double durationS = 0.0;
    SessionKind kind = SessionKind::Baseline;
    QString exercise;           ///< what the patient did, e.g. "Elbow flexion"
    QString sourceDescription;  ///< e.g. "Simulated sensor suit (6 nodes)"
    bool simulated = false;     ///< true when the data came from the simulator, shown wherever listed
    std::vector<motion::RangeSummary> ranges;  ///< one per measured angle channel
};

} // namespace rehab::storage
