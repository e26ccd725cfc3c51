// The session details dialog: kind, exercise and notes of a stored session.
#include "rehab/ui/session_details_dialog.h"

#include "rehab/ui/capture_page.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QVBoxLayout>
#include <algorithm>

namespace rehab::ui {

void makeListOpenBelow(QComboBox* combo) {
    // The style sheet property turns SH_ComboBox_Popup off for this box only.
    combo->setStyleSheet(QStringLiteral("QComboBox { combobox-popup: 0; }"));
}

void addSessionKinds(QComboBox* combo) {
    for (auto kind : {storage::SessionKind::Baseline, storage::SessionKind::PreTreatment,
                      storage::SessionKind::PostTreatment, storage::SessionKind::FollowUp}) {
        combo->addItem(sessionKindLabel(kind), static_cast<int>(kind));
    }
    makeListOpenBelow(combo);
}

SessionDetailsDialog::SessionDetailsDialog(const storage::SessionRecord& session, QWidget* parent)
    : QDialog(parent)
    , m_sessionId(session.id) {
    setObjectName(QStringLiteral("sessionDetailsDialog"));
    setWindowTitle(
        tr("Correct session of %1")
            .arg(session.startedAtUtc.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"))));
    m_kind = new QComboBox(this);
    m_kind->setObjectName(QStringLiteral("sessionDetailsKind"));
    addSessionKinds(m_kind);
    if (session.kind == storage::SessionKind::Unknown) {
        // Kept unless the clinician picks a kind: saving the other fields leaves it stored as is.
        m_kind->insertItem(0, sessionKindLabel(session.kind), static_cast<int>(session.kind));
    }
    m_kind->setCurrentIndex(std::max(0, m_kind->findData(static_cast<int>(session.kind))));
    m_exercise = new QLineEdit(session.exercise, this);
    m_exercise->setObjectName(QStringLiteral("sessionDetailsExercise"));
    m_notes = new QPlainTextEdit(session.notes, this);
    m_notes->setObjectName(QStringLiteral("sessionDetailsNotes"));
    m_notes->setMaximumHeight(100);

    auto* form = new QFormLayout;
    form->addRow(tr("Session kind"), m_kind);
    form->addRow(tr("Exercise"), m_exercise);
    form->addRow(tr("Notes"), m_notes);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
}

storage::SessionKind SessionDetailsDialog::kind() const {
    return static_cast<storage::SessionKind>(m_kind->currentData().toInt());
}

QString SessionDetailsDialog::exercise() const {
    return m_exercise->text().trimmed();
}

QString SessionDetailsDialog::notes() const {
    return m_notes->toPlainText();
}

} // namespace rehab::ui
