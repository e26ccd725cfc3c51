// The keys the database stores for the record enums, and the validation of a patient record.
#include "rehab/storage/records.h"

#include <array>

using namespace Qt::StringLiterals;

namespace rehab::storage {

namespace {

constexpr double kMinHeightM = 0.5;
constexpr double kMaxHeightM = 2.5;
// From a premature newborn to the heaviest patients a clinic's scales weigh.
constexpr double kMinWeightKg = 2.0;
constexpr double kMaxWeightKg = 400.0;
constexpr int kEarliestBirthYear = 1900;

constexpr std::array<SessionKind, 4> kAllSessionKinds = {
    SessionKind::Baseline, SessionKind::PreTreatment, SessionKind::PostTreatment,
    SessionKind::FollowUp};
constexpr std::array<SessionStatus, 3> kAllStatuses = {
    SessionStatus::Recording, SessionStatus::Complete, SessionStatus::Interrupted};
constexpr std::array<Sex, 4> kAllSexes = {Sex::Unknown, Sex::Female, Sex::Male, Sex::Diverse};
constexpr std::array<AffectedSide, 5> kAllSides = {AffectedSide::Unknown, AffectedSide::Left,
                                                   AffectedSide::Right, AffectedSide::Both,
                                                   AffectedSide::None};

template <typename Enum, std::size_t N>
bool enumFromKey(const std::array<Enum, N>& all, QString (*keyOf)(Enum), const QString& key,
                 Enum& out) {
    for (const Enum candidate : all) {
        if (keyOf(candidate) == key) {
            out = candidate;
            return true;
        }
    }
    return false;
}

} // namespace

std::vector<PatientProblem> patientProblems(const PatientRecord& patient) {
    std::vector<PatientProblem> problems;
    const auto refuse = [&](PatientField field, const QString& message) {
        problems.push_back({field, message});
    };
    if (patient.clinicId.trimmed().isEmpty())
        refuse(PatientField::ClinicId, u"Clinic ID is required."_s);
    if (patient.displayName.trimmed().isEmpty())
        refuse(PatientField::DisplayName, u"Name is required."_s);
    if (patient.dateOfBirth.isValid() && patient.dateOfBirth > QDate::currentDate())
        refuse(PatientField::DateOfBirth, u"Date of birth cannot be in the future."_s);
    if (patient.dateOfBirth.isValid() && patient.dateOfBirth.year() < kEarliestBirthYear)
        refuse(PatientField::DateOfBirth, u"Date of birth cannot be before 1900."_s);
    if (!(patient.heightM >= kMinHeightM && patient.heightM <= kMaxHeightM))
        refuse(PatientField::Height, u"Height must be between 0.5 and 2.5 m."_s);
    if (patient.weightKg &&
        !(*patient.weightKg >= kMinWeightKg && *patient.weightKg <= kMaxWeightKg))
        refuse(PatientField::Weight, u"Weight must be between 2 and 400 kg."_s);
    if (sexKey(patient.sex).isEmpty())
        refuse(PatientField::Sex, u"Sex is not one of the known values."_s);
    if (affectedSideKey(patient.affectedSide).isEmpty())
        refuse(PatientField::AffectedSide, u"Affected side is not one of the known values."_s);
    return problems;
}

QString sessionKindKey(SessionKind kind) {
    switch (kind) {
    case SessionKind::Unknown:
        return u"unknown"_s;
    case SessionKind::Baseline:
        return u"baseline"_s;
    case SessionKind::PreTreatment:
        return u"pre-treatment"_s;
    case SessionKind::PostTreatment:
        return u"post-treatment"_s;
    case SessionKind::FollowUp:
        return u"follow-up"_s;
    }
    return {};
}

bool sessionKindFromKey(const QString& key, SessionKind& kind) {
    kind = SessionKind::Unknown;
    return enumFromKey(kAllSessionKinds, &sessionKindKey, key, kind);
}

QString sessionStatusKey(SessionStatus status) {
    switch (status) {
    case SessionStatus::Unknown:
        return u"unknown"_s;
    case SessionStatus::Recording:
        return u"recording"_s;
    case SessionStatus::Complete:
        return u"complete"_s;
    case SessionStatus::Interrupted:
        return u"interrupted"_s;
    }
    return {};
}

bool sessionStatusFromKey(const QString& key, SessionStatus& status) {
    status = SessionStatus::Unknown;
    return enumFromKey(kAllStatuses, &sessionStatusKey, key, status);
}

QString sexKey(Sex sex) {
    switch (sex) {
    case Sex::Unknown:
        return u"unknown"_s;
    case Sex::Female:
        return u"female"_s;
    case Sex::Male:
        return u"male"_s;
    case Sex::Diverse:
        return u"diverse"_s;
    }
    return {};
}

bool sexFromKey(const QString& key, Sex& sex) {
    return enumFromKey(kAllSexes, &sexKey, key, sex);
}

QString affectedSideKey(AffectedSide side) {
    switch (side) {
    case AffectedSide::Unknown:
        return u"unknown"_s;
    case AffectedSide::Left:
        return u"left"_s;
    case AffectedSide::Right:
        return u"right"_s;
    case AffectedSide::Both:
        return u"both"_s;
    case AffectedSide::None:
        return u"none"_s;
    }
    return {};
}

bool affectedSideFromKey(const QString& key, AffectedSide& side) {
    return enumFromKey(kAllSides, &affectedSideKey, key, side);
}

} // namespace rehab::storage
