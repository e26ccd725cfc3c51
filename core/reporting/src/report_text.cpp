// The report's names for data keys. The texts are marked with QT_TRANSLATE_NOOP so that lupdate
// finds them although they are translated through a table.
#include "rehab/reporting/report_text.h"

#include <array>
#include <utility>

namespace rehab::reporting {
namespace {

using Entry = std::pair<const char*, const char*>; // key, English source text

template <std::size_t N>
QString lookUp(const std::array<Entry, N>& table, const QString& key) {
    for (const Entry& entry : table) {
        if (key == QLatin1String(entry.first))
            return QCoreApplication::translate("rehab::reporting::ReportText", entry.second);
    }
    return key;
}

constexpr std::array<Entry, 42> kAngles{{
    {"spine_flexion", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Spine flexion")},
    {"spine_lateral_bending",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Spine lateral bending")},
    {"spine_axial_rotation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Spine axial rotation")},
    {"neck_flexion", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Neck flexion")},
    {"neck_lateral_bending",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Neck lateral bending")},
    {"neck_axial_rotation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Neck axial rotation")},
    {"shoulder_l_flexion",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left shoulder flexion")},
    {"shoulder_l_abduction",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left shoulder abduction")},
    {"shoulder_l_internal_rotation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left shoulder internal rotation")},
    {"shoulder_r_flexion",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right shoulder flexion")},
    {"shoulder_r_abduction",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right shoulder abduction")},
    {"shoulder_r_internal_rotation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right shoulder internal rotation")},
    {"elbow_l_flexion", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left elbow flexion")},
    {"elbow_r_flexion", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right elbow flexion")},
    {"wrist_l_flexion", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left wrist flexion")},
    {"wrist_r_flexion", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right wrist flexion")},
    {"hip_l_flexion", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left hip flexion")},
    {"hip_l_abduction", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left hip abduction")},
    {"hip_l_internal_rotation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left hip internal rotation")},
    {"hip_r_flexion", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right hip flexion")},
    {"hip_r_abduction", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right hip abduction")},
    {"hip_r_internal_rotation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right hip internal rotation")},
    {"knee_l_flexion", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left knee flexion")},
    {"knee_r_flexion", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right knee flexion")},
    {"ankle_l_dorsiflexion",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left ankle dorsiflexion")},
    {"ankle_r_dorsiflexion",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right ankle dorsiflexion")},
    {"shoulder_l_elevation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left shoulder elevation")},
    {"shoulder_l_plane_of_elevation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left shoulder plane of elevation")},
    {"shoulder_l_horizontal_abduction",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left shoulder horizontal abduction")},
    {"forearm_l_pronation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left forearm pronation")},
    {"wrist_l_radial_deviation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left wrist radial deviation")},
    {"knee_l_varus", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left knee varus")},
    {"knee_l_internal_rotation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left knee internal rotation")},
    {"ankle_l_inversion",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left ankle inversion")},
    {"shoulder_r_elevation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right shoulder elevation")},
    {"shoulder_r_plane_of_elevation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right shoulder plane of elevation")},
    {"shoulder_r_horizontal_abduction",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right shoulder horizontal abduction")},
    {"forearm_r_pronation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right forearm pronation")},
    {"wrist_r_radial_deviation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right wrist radial deviation")},
    {"knee_r_varus", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right knee varus")},
    {"knee_r_internal_rotation",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right knee internal rotation")},
    {"ankle_r_inversion",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right ankle inversion")},
}};

constexpr std::array<Entry, 16> kSegments{{
    {"pelvis", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Pelvis")},
    {"thorax", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Thorax")},
    {"neck", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Neck")},
    {"head", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Head")},
    {"upper_arm_l", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left upper arm")},
    {"upper_arm_r", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right upper arm")},
    {"forearm_l", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left forearm")},
    {"forearm_r", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right forearm")},
    {"hand_l", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left hand")},
    {"hand_r", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right hand")},
    {"thigh_l", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left thigh")},
    {"thigh_r", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right thigh")},
    {"shank_l", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left shank")},
    {"shank_r", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right shank")},
    {"foot_l", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left foot")},
    {"foot_r", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right foot")},
}};

constexpr std::array<Entry, 5> kKinds{{
    {"unknown", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Unknown kind")},
    {"baseline", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Baseline")},
    {"pre-treatment", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Pre-treatment")},
    {"post-treatment", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Post-treatment")},
    {"follow-up", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Follow-up")},
}};

constexpr std::array<Entry, 4> kStatuses{{
    {"unknown", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Unknown status")},
    {"complete", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Complete")},
    {"interrupted", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Interrupted")},
    {"recording", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Recording")},
}};

constexpr std::array<Entry, 4> kSexes{{
    {"unknown", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Not stated")},
    {"female", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Female")},
    {"male", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Male")},
    {"diverse", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Diverse")},
}};

constexpr std::array<Entry, 5> kSides{{
    {"unknown", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Not stated")},
    {"left", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Left")},
    {"right", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Right")},
    {"both", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Both sides")},
    {"none", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "None")},
}};

// Exercise keys, and the English texts that sessions stored before the keys hold instead.
constexpr std::array<Entry, 6> kExercises{{
    {"simulated_circuit",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Simulated exercise circuit")},
    {"free_exercise", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Free exercise")},
    {"imported_recording", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Imported recording")},
    {"Simulated exercise circuit",
     QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Simulated exercise circuit")},
    {"Free exercise", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Free exercise")},
    {"Imported recording", QT_TRANSLATE_NOOP("rehab::reporting::ReportText", "Imported recording")},
}};

} // namespace

QString ReportText::exerciseName(const QString& exercise) {
    return lookUp(kExercises, exercise);
}

QString ReportText::angleName(const QString& channel) {
    return lookUp(kAngles, channel);
}
QString ReportText::segmentName(const QString& segment) {
    return lookUp(kSegments, segment);
}
QString ReportText::sessionKindName(const QString& kindKey) {
    return lookUp(kKinds, kindKey);
}
QString ReportText::sessionStatusName(const QString& statusKey) {
    return lookUp(kStatuses, statusKey);
}
QString ReportText::sexName(const QString& sexKey) {
    return lookUp(kSexes, sexKey);
}
QString ReportText::affectedSideName(const QString& sideKey) {
    return lookUp(kSides, sideKey);
}

} // namespace rehab::reporting
