// The stored records the UI shows and edits (patients, sessions, summaries, comparisons), as the
// session layer hands them to it: the UI includes this header, not storage's, and reaches the
// database only through the session services (patient_service.h, calibration_store.h,
// recording_service.h). The types are storage's own, named here without copying them.
#pragma once

#include "rehab/storage/connection_settings.h"
#include "rehab/storage/records.h"

namespace rehab::session {

using storage::AffectedSide;
using storage::AngleComparison;
using storage::AngleSeries;
using storage::AngleSummary;
using storage::AuditEntry;
using storage::Backend;
using storage::ConnectionSettings;
using storage::DeletionPreview;
using storage::Marker;
using storage::NodeSetupEntry;
using storage::PatientField;
using storage::PatientProblem;
using storage::PatientRecord;
using storage::ProtocolStep;
using storage::SessionComparison;
using storage::SessionKind;
using storage::SessionRecord;
using storage::SessionStatus;
using storage::Sex;
using storage::StepWindow;
using storage::StoredCalibration;
using storage::TrendPoint;

using storage::affectedSideKey;
using storage::patientProblems;

} // namespace rehab::session
