// A combo box whose closed box ends a choice too long for it with "…" instead of cutting it off
// mid-letter (a QComboBox clips), and shows the whole choice as its tool tip. The open list is
// unchanged: it shows every choice whole.
#pragma once

#include <QComboBox>

namespace rehab::ui {

class ElidingComboBox : public QComboBox {
    Q_OBJECT
public:
    explicit ElidingComboBox(QWidget* parent = nullptr);

    /// The text the closed box shows now: the current choice, elided to the room it has.
    QString shownText() const;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QRect textRect() const;
};

} // namespace rehab::ui
