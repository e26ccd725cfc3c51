// The new-patient dialog.
#include "rehab/ui/patient_dialog.h"

#include <QCheckBox>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QVBoxLayout>

namespace rehab::ui {

PatientDialog::PatientDialog(SaveFunction save, QWidget* parent)
    : QDialog(parent)
    , m_save(std::move(save)) {
    setWindowTitle(tr("New patient"));
    m_clinicId = new QLineEdit(this);
    m_clinicId->setPlaceholderText(tr("e.g. P-2026-0042"));
    m_name = new QLineEdit(this);
    m_dateKnown = new QCheckBox(tr("Known"), this);
    m_dateOfBirth = new QDateEdit(QDate(1970, 1, 1), this);
    m_dateOfBirth->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
    m_dateOfBirth->setCalendarPopup(true);
    m_dateOfBirth->setEnabled(false);
    connect(m_dateKnown, &QCheckBox::toggled, m_dateOfBirth, &QWidget::setEnabled);
    m_height = new QDoubleSpinBox(this);
    m_height->setRange(0.5, 2.5);
    m_height->setDecimals(2);
    m_height->setSingleStep(0.01);
    m_height->setSuffix(tr(" m"));
    m_height->setValue(1.70);
    m_height->setToolTip(tr("Body height sets the segment lengths of the skeleton."));
    m_notes = new QPlainTextEdit(this);
    m_notes->setMaximumHeight(80);
    m_error = new QLabel(this);
    m_error->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_error->setWordWrap(true);
    m_error->hide();

    auto* dateRow = new QHBoxLayout;
    dateRow->addWidget(m_dateKnown);
    dateRow->addWidget(m_dateOfBirth, 1);

    auto* form = new QFormLayout;
    form->addRow(tr("Clinic ID"), m_clinicId);
    form->addRow(tr("Name"), m_name);
    form->addRow(tr("Date of birth"), dateRow);
    form->addRow(tr("Height"), m_height);
    form->addRow(tr("Notes"), m_notes);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &PatientDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &PatientDialog::reject);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_error);
    layout->addWidget(buttons);
}

storage::PatientRecord PatientDialog::patient() const {
    storage::PatientRecord patient;
    patient.id = m_savedId;
    patient.clinicId = m_clinicId->text().trimmed();
    patient.displayName = m_name->text().trimmed();
    if (m_dateKnown->isChecked()) {
        patient.dateOfBirth = m_dateOfBirth->date();
    }
    patient.heightM = m_height->value();
    patient.notes = m_notes->toPlainText();
    return patient;
}

void PatientDialog::accept() {
    const auto saved = m_save(patient());
    if (!saved) {
        m_error->setText(QString::fromStdString(saved.error().message));
        m_error->show();
        return;
    }
    m_savedId = *saved;
    QDialog::accept();
}

} // namespace rehab::ui
