// What the file exports of a session (docs/formats.md, "Exports") are written from: plain values
// that core/session assembles from the database, so that the format writers need neither storage
// nor a pipeline and can be tested on hand-made data. Also the list of formats and the one rule
// for writing an export file (all or nothing).
#pragma once

#include "rehab/motion/body_frame.h"
#include "rehab/motion/body_model.h"
#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/pose.h"
#include "rehab/motion/result.h"

#include <Eigen/Geometry>
#include <QByteArray>
#include <QDate>
#include <QDateTime>
#include <QString>
#include <QStringList>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace rehab::reporting {

enum class ExportFormat : std::uint8_t {
    AnglesCsv, ///< "csv": clinical angles, one column per angle (the angles command's CSV)
    RawCsv,    ///< "raw": the raw recording CSV, re-importable
    Bvh,       ///< "bvh": the skeleton's motion for animation tools (Blender)
    C3d,       ///< "c3d": joint centres and clinical angles as points, for gait software
    Sto,       ///< "sto": OpenSense orientations (DataType=Quaternion)
    Mot,       ///< "mot": OpenSim motion of joint angles (inDegrees=yes)
};

/// Every format, in the order the CLI's help and the export dialog list them.
const std::array<ExportFormat, 6>& allExportFormats();
/// "csv", "raw", "bvh", "c3d", "sto", "mot".
QString exportFormatName(ExportFormat format);
std::optional<ExportFormat> exportFormatFromName(const QString& name);
/// The file name suffix without the dot ("csv" for both CSV formats).
QString exportFileSuffix(ExportFormat format);

/// Who and what an export is of. Pseudonymised: patientName is empty and birthDate null, and no
/// writer prints either; the clinic identifier stays (it is the pseudonym the clinic resolves).
struct ExportMetadata {
    QString patientClinicId;
    QString patientName; ///< empty when pseudonymised
    QDate birthDate;     ///< null when pseudonymised or unknown
    bool pseudonymised = true;
    std::int64_t sessionId = 0;
    QDateTime sessionStartUtc;
    QString sessionKind; ///< e.g. "pre-treatment"
    QString exercise;
    QString sourceDescription;
    /// Simulated data: every writer says so in the file's own metadata or comments.
    bool simulated = false;
    QString softwareVersion;
};

/// The comment lines (without a comment prefix) that text exports put before their data: the
/// software, the session, the patient (identifier, and name and birth date unless pseudonymised)
/// and whether the data is simulated.
QStringList metadataLines(const ExportMetadata& metadata);

using motion::BodyFrame;

/// A session's motion, ready for the BVH, C3D and OpenSim writers.
struct MotionExport {
    ExportMetadata metadata;
    /// The patient's body: segment lengths from the skeleton definition scaled by their height.
    motion::BodyModel body;
    /// Frames per second of `frames` (the nominal rate of the nodes).
    double frameRateHz = 100.0;
    /// Segments that carry a node (the others move with their parent and are not measured).
    std::array<bool, motion::kSegmentCount> segmentMeasured{};
    /// The clinical angles the recording measures, in AngleChannel order.
    std::vector<motion::AngleChannel> channels;
    std::vector<BodyFrame> frames;
};

/// The pose of a frame with the pelvis where the motion put it: qWorldFromSegment and the pelvis
/// position (points.originM of the pelvis).
motion::Pose poseOf(const BodyFrame& frame);

/// Writes `bytes` to `filePath` through a temporary file that replaces the target only when
/// everything was written, so that a failed export never leaves a half-written file (or destroys
/// an older one). Fails with a message naming the file.
Result<void> saveExportFile(const QString& filePath, const QByteArray& bytes);

} // namespace rehab::reporting
