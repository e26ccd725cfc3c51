// Left and right in channel names, and the left/right pairs.
#include "rehab/reporting/body_sides.h"

#include "rehab/motion/clinical_angles.h"

#include <algorithm>

namespace rehab::reporting {

std::optional<BodySide> sideOfChannel(const QString& channel) {
    if (channel.contains(QStringLiteral("_r_")) || channel.endsWith(QStringLiteral("_r"))) {
        return BodySide::Right;
    }
    if (channel.contains(QStringLiteral("_l_")) || channel.endsWith(QStringLiteral("_l"))) {
        return BodySide::Left;
    }
    return std::nullopt;
}

QString otherSideChannel(const QString& channel) {
    QString other = channel;
    if (channel.contains(QStringLiteral("_r_"))) {
        return other.replace(QStringLiteral("_r_"), QStringLiteral("_l_"));
    }
    if (channel.contains(QStringLiteral("_l_"))) {
        return other.replace(QStringLiteral("_l_"), QStringLiteral("_r_"));
    }
    return {};
}

std::optional<BodySide> bodySideFromKey(const QString& affectedSideKey) {
    if (affectedSideKey == QStringLiteral("left")) {
        return BodySide::Left;
    }
    if (affectedSideKey == QStringLiteral("right")) {
        return BodySide::Right;
    }
    return std::nullopt;
}

std::vector<SidePair> sidePairs(const std::vector<QString>& channels,
                                std::optional<BodySide> affected) {
    const BodySide first = affected.value_or(BodySide::Left);
    std::vector<SidePair> out;
    for (const QString& channel : channels) {
        if (sideOfChannel(channel) != first) {
            continue;
        }
        const QString other = otherSideChannel(channel);
        if (std::find(channels.begin(), channels.end(), other) != channels.end()) {
            out.push_back({channel, other});
        }
    }
    return out;
}

std::optional<double> percentOfReference(double rangeDeg, double referenceRangeDeg) {
    if (!motion::isMovementRange(referenceRangeDeg)) {
        return std::nullopt;
    }
    return 100.0 * rangeDeg / referenceRangeDeg;
}

} // namespace rehab::reporting
