// Live range bars: one row per chosen joint angle, each a track with the angle's normal range of
// both directions (the published AAOS values, normative_ranges.h; or the patient's own target
// range when the clinician set one) as a green band and a marker at the current value. A
// direction without a published value is not bounded (its band runs to the end of the track). A
// value further outside the range than the measurement tolerance (motion::kLimitToleranceRad)
// turns the row to the warning colour, so the clinician sees at a glance which joint left its
// normal range. An angle without a value reads "not measured", never 0.
//
// Like the other live views it is fed at display rate by its owner (setValues()); painting reads
// only the values it was handed.
#pragma once

#include "rehab/motion/clinical_angles.h"
#include "rehab/ui/target_ranges.h"

#include <QColor>
#include <QWidget>
#include <vector>

namespace rehab::ui {

/// A reading in degrees as the window shows it, to a tenth: rounded, and never "-0.0".
double shownDegrees(double degrees);

class RangeBars : public QWidget {
    Q_OBJECT
public:
    explicit RangeBars(QWidget* parent = nullptr);

    /// The rows, top to bottom. Values of other channels are ignored.
    void setChannels(const std::vector<motion::AngleChannel>& channels);
    const std::vector<motion::AngleChannel>& channels() const { return m_channels; }
    /// The current angles (radians, by AngleChannel); a non-finite value shows as "not measured".
    void setValues(const motion::AngleValues& anglesRad);
    /// Forgets the values (every row "not measured").
    void clearValues();

    /// The value of a row's channel in degrees, NaN when not measured or not shown.
    double valueDeg(motion::AngleChannel channel) const;
    /// Whether the channel's current value is outside its normal (or target) range, beyond the
    /// tolerance.
    bool isOutOfRange(motion::AngleChannel channel) const;
    /// The patient's target ranges: their rows show and flag the target instead of the norm.
    void setTargetRanges(const TargetRanges& targets);
    /// The range a row shows and flags, degrees; NaN where a direction is unbounded.
    std::pair<double, double> shownRangeDeg(motion::AngleChannel channel) const;
    /// The row's tooltip text.
    QString toolTipText(motion::AngleChannel channel) const;
    /// The row's rectangle in widget coordinates (for tests), empty for a channel not shown.
    QRect rowRect(motion::AngleChannel channel) const;

    static QColor normalColor();
    static QColor warningColor();

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;
    bool event(QEvent* event) override;

private:
    int rowHeight() const;

    std::vector<motion::AngleChannel> m_channels;
    motion::AngleValues m_valuesRad{};
    TargetRanges m_targets;
};

} // namespace rehab::ui
