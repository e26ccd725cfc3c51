// The patients of the clinical data store: their records, the search over them, their deletion
// with everything recorded of them, and what is remembered per patient for the next recording
// (node setup, recording protocol). Reached through Database::patients().
#pragma once

#include "rehab/motion/result.h"
#include "rehab/storage/records.h"

#include <QString>
#include <QStringList>
#include <cstdint>
#include <optional>
#include <vector>

namespace rehab::storage {

namespace detail {
struct StoreContext;
}

/// Every method that shows a patient's data or changes it writes an audit entry.
class PatientRepository {
public:
    explicit PatientRepository(detail::StoreContext& context)
        : m_context(context) {}
    PatientRepository(const PatientRepository&) = delete;
    PatientRepository& operator=(const PatientRepository&) = delete;

    /// Validates and stores a new patient; returns its id. Refuses an empty clinic id or name, a
    /// duplicate clinic id, a height outside 0.5-2.5 m, a weight outside 2-400 kg, or a date of
    /// birth in the future or before 1900, with a message naming the field.
    Result<std::int64_t> add(const PatientRecord& patient);
    /// Validates as add() and replaces the stored fields of patient.id.
    Result<void> update(const PatientRecord& patient);
    /// The list of patients (audited as a view: the list shows names).
    Result<std::vector<PatientRecord>> all();
    /// The internal id of the patient with this clinic id, if any (not audited: it reads no
    /// record; what the caller then reads is).
    std::optional<std::int64_t> findId(const QString& clinicId);
    /// One patient's record (audited as a view).
    Result<PatientRecord> get(std::int64_t id);
    /// Patients whose clinic id, name, diagnosis or notes contain words starting with every word
    /// of `text` (case-insensitive), best match first; an empty text finds nobody. Audited as a
    /// search with the ids found (not the words, which may be a name).
    Result<std::vector<PatientRecord>> search(const QString& text);
    /// What remove() would delete.
    Result<DeletionPreview> deletionPreview(std::int64_t patientId);
    /// Deletes the patient and all of their sessions, recordings and markers; returns what was
    /// deleted. The audit entries keep the patient's internal number only.
    Result<DeletionPreview> remove(std::int64_t patientId);

    // Node setups (schema 3) ------------------------------------------------------------------
    /// Replaces the node setup remembered for the patient. Refuses an unknown patient, an empty
    /// node key, a node listed twice and an unknown segment name, storing nothing.
    Result<void> setNodeSetup(std::int64_t patientId, const std::vector<NodeSetupEntry>& setup);
    /// The setup remembered for the patient, in node id order (empty if none was stored).
    Result<std::vector<NodeSetupEntry>> nodeSetup(std::int64_t patientId);

    // Recording protocols (schema 7) ----------------------------------------------------------
    /// Replaces the protocol remembered for the patient (movement keys in step order; empty
    /// forgets it). Refuses an unknown patient, an empty key and a movement listed twice.
    Result<void> setProtocol(std::int64_t patientId, const QStringList& movements);
    /// The protocol remembered for the patient, in step order (empty if none was stored).
    Result<QStringList> protocol(std::int64_t patientId);

private:
    detail::StoreContext& m_context;
};

} // namespace rehab::storage
