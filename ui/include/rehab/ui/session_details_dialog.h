// The dialog that corrects what the clinician said about a stored session: its kind, exercise and
// notes (the measurement itself is never edited). The kinds are listed in one fixed order, in a
// list that opens under the box rather than around the current item, so a click picks what it
// points at.
#pragma once

#include "rehab/session/records.h"

#include <QDialog>

QT_BEGIN_NAMESPACE
class QComboBox;
class QLineEdit;
class QPlainTextEdit;
QT_END_NAMESPACE

namespace rehab::ui {

class SessionDetailsDialog : public QDialog {
    Q_OBJECT
public:
    explicit SessionDetailsDialog(const storage::SessionRecord& session, QWidget* parent = nullptr);

    std::int64_t sessionId() const { return m_sessionId; }
    storage::SessionKind kind() const;
    QString exercise() const;
    QString notes() const;

    // Object names the tests find these parts by (findChild); keep them stable:
    // - "sessionDetailsKind" (QComboBox)
    // - "sessionDetailsExercise" (QLineEdit)
    // - "sessionDetailsNotes" (QPlainTextEdit)

private:
    std::int64_t m_sessionId = 0;
    QComboBox* m_kind = nullptr;
    QLineEdit* m_exercise = nullptr;
    QPlainTextEdit* m_notes = nullptr;
};

/// Makes a combo box's list open below it in item order (Qt's default on some styles centres the
/// list on the current item, so the same screen position means another item each time).
void makeListOpenBelow(QComboBox* combo);
/// Fills a combo box with the session kinds in their fixed order (data: the kind as int).
void addSessionKinds(QComboBox* combo);

} // namespace rehab::ui
