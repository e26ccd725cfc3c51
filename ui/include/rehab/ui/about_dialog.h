// Help > About: the program's version (the one CMake project version), the Qt version, the
// licences of what it is built on and the data it was validated with, the paper it follows, and
// that it is not a certified medical device. Help > Keyboard shortcuts: every action with a
// shortcut, as the user's platform writes it. Both are non-modal.
#pragma once

#include <QDialog>
#include <QList>

QT_BEGIN_NAMESPACE
class QAction;
class QLabel;
class QTableWidget;
QT_END_NAMESPACE

namespace rehab::ui {

class AboutDialog : public QDialog {
    Q_OBJECT
public:
    explicit AboutDialog(QWidget* parent = nullptr);

    /// The program's version, e.g. "0.8.0" (from CMake's project version).
    static QString version();
    /// The text shown (rich text), for tests.
    QString text() const;

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    QLabel* m_text = nullptr;
};

class KeyboardShortcutsDialog : public QDialog {
    Q_OBJECT
public:
    /// Lists the actions that have a shortcut, in the given order.
    explicit KeyboardShortcutsDialog(QList<QAction*> actions, QWidget* parent = nullptr);

    // Object names the tests find these parts by (findChild); keep them stable:
    // - "shortcutTable" (QTableWidget)

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    QList<QAction*> m_actions;
    QTableWidget* m_table = nullptr;
};

} // namespace rehab::ui
