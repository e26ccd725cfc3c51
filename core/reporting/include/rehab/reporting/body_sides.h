// The two sides of the body in stored channel names ("elbow_r_flexion", "hip_l_abduction"): which
// side a channel is on and the same motion on the other side, and the pairs a left/right table
// shows, with the unaffected side as the patient's own reference. Shared by the Compare page and
// the PDF report so that both pair and order the sides alike.
#pragma once

#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

namespace rehab::reporting {

enum class BodySide : std::uint8_t { Left, Right };

/// The side of a channel from its name's side part (the body model's naming rule); nullopt for
/// an angle of the trunk or neck.
std::optional<BodySide> sideOfChannel(const QString& channel);
/// The same motion on the other side ("elbow_r_flexion" -> "elbow_l_flexion"); empty for the
/// trunk and neck.
QString otherSideChannel(const QString& channel);
/// "left" / "right" as the patient record's affected-side key has them; nullopt for any other
/// key ("unknown", "both", "none": no side is the reference).
std::optional<BodySide> bodySideFromKey(const QString& affectedSideKey);

/// One motion measured on both sides: `first` is the affected side's channel (the left one when
/// no side is affected), `second` the other side's, the reference.
struct SidePair {
    QString first;
    QString second;
};
/// The motions of `channels` measured on both sides, each once, in the order of `channels`.
/// `affected` chooses which side comes first; none puts the left side first.
std::vector<SidePair> sidePairs(const std::vector<QString>& channels,
                                std::optional<BodySide> affected);

/// The affected side's range as a share of the unaffected side's, percent; nullopt when the
/// reference range is under motion::kMinRangeForRelativeChangeDeg (a share of it would mostly
/// measure noise).
std::optional<double> percentOfReference(double rangeDeg, double referenceRangeDeg);

} // namespace rehab::reporting
