// Live range bars: one row per chosen joint angle, each a track spanning the angle's normal range
// (the paper's Table 1 limits) with a marker at the current value. A value further outside the
// range than the measurement tolerance (motion::kLimitToleranceRad) turns the row to the warning
// colour, so the clinician sees at a glance which joint left its normal range.
//
// Like the other live views it is fed at display rate by its owner (setValues()); painting reads
// only the values it was handed.
#pragma once

#include "rehab/motion/clinical_angles.h"

#include <QColor>
#include <QWidget>
#include <vector>

namespace rehab::ui {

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
    /// Whether the channel's current value is outside its Table 1 range (beyond the tolerance).
    bool isOutOfRange(motion::AngleChannel channel) const;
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
};

} // namespace rehab::ui
