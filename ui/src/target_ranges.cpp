// A patient's own target ranges, checked by the core and kept in the settings file.
#include "rehab/ui/target_ranges.h"

#include "rehab/motion/normative_ranges.h"
#include "rehab/motion/units.h"

#include <QSettings>
#include <QStringList>
#include <algorithm>

namespace rehab::ui {
namespace {

QString groupOf(std::int64_t patientId) {
    return QStringLiteral("targetRanges/%1").arg(patientId);
}

QString keyOf(motion::AngleChannel channel) {
    const std::string_view name = motion::angleChannelInfo(channel).name;
    return QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size()));
}

} // namespace

Result<void> TargetRanges::set(motion::AngleChannel channel, double minDeg, double maxDeg) {
    auto checked =
        motion::checkTargetRange(channel, motion::degToRad(minDeg), motion::degToRad(maxDeg));
    if (!checked) {
        return tl::unexpected(checked.error());
    }
    m_targets[motion::index(channel)] = *checked;
    return {};
}

bool TargetRanges::empty() const {
    return std::none_of(m_targets.begin(), m_targets.end(),
                        [](const auto& target) { return target.has_value(); });
}

motion::AngleLimit TargetRanges::effective(motion::AngleChannel channel) const {
    const auto& target = m_targets[motion::index(channel)];
    return target ? *target : motion::normativeRange(channel).normal;
}

TargetRanges TargetRanges::load(const QString& settingsPath, std::int64_t patientId,
                                QString* problems) {
    TargetRanges out;
    QSettings settings(settingsPath, QSettings::IniFormat);
    settings.beginGroup(groupOf(patientId));
    QStringList skipped;
    for (const auto& info : motion::angleChannelTable()) {
        const QString key = keyOf(info.channel);
        if (!settings.contains(key)) {
            continue;
        }
        // A hand-edited "a, b" reads back as a list: join it before splitting on spaces.
        const QVariant value = settings.value(key);
        const QString text = value.canConvert<QStringList>() && value.toStringList().size() > 1
                                 ? value.toStringList().join(u' ')
                                 : value.toString();
        const QStringList parts = text.simplified().split(u' ', Qt::SkipEmptyParts);
        bool minOk = false;
        bool maxOk = false;
        const double minDeg = parts.size() == 2 ? parts[0].toDouble(&minOk) : 0.0;
        const double maxDeg = parts.size() == 2 ? parts[1].toDouble(&maxOk) : 0.0;
        if (!minOk || !maxOk || !out.set(info.channel, minDeg, maxDeg)) {
            skipped << key;
        }
    }
    if (problems != nullptr) {
        *problems = skipped.join(QStringLiteral(", "));
    }
    return out;
}

Result<void> TargetRanges::save(const QString& settingsPath, std::int64_t patientId) const {
    QSettings settings(settingsPath, QSettings::IniFormat);
    settings.remove(groupOf(patientId));
    settings.beginGroup(groupOf(patientId));
    for (const auto& info : motion::angleChannelTable()) {
        if (const auto& target = m_targets[motion::index(info.channel)]) {
            settings.setValue(keyOf(info.channel),
                              QStringLiteral("%1 %2")
                                  .arg(motion::radToDeg(target->minRad), 0, 'g', 10)
                                  .arg(motion::radToDeg(target->maxRad), 0, 'g', 10));
        }
    }
    settings.endGroup();
    settings.sync();
    if (settings.status() != QSettings::NoError) {
        return fail("The target ranges could not be written to " + settingsPath.toStdString() +
                    ".");
    }
    return {};
}

} // namespace rehab::ui
