// The patient dialog: the form, the store's field rules shown next to each field, and the save.
#include "rehab/ui/patient_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QVBoxLayout>
#include <algorithm>
#include <array>

namespace rehab::ui {
namespace {

constexpr const char* kContext = "rehab::ui::PatientDialog";

// The messages of storage::patientProblems(), for lupdate: the store writes English, the dialog
// shows them in the user's language.
[[maybe_unused]] constexpr std::array kStorageMessages = {
    QT_TRANSLATE_NOOP("rehab::ui::PatientDialog", "Clinic ID is required."),
    QT_TRANSLATE_NOOP("rehab::ui::PatientDialog", "Name is required."),
    QT_TRANSLATE_NOOP("rehab::ui::PatientDialog", "Date of birth cannot be in the future."),
    QT_TRANSLATE_NOOP("rehab::ui::PatientDialog", "Date of birth cannot be before 1900."),
    QT_TRANSLATE_NOOP("rehab::ui::PatientDialog", "Height must be between 0.5 and 2.5 m."),
    QT_TRANSLATE_NOOP("rehab::ui::PatientDialog", "Weight must be between 2 and 400 kg."),
    QT_TRANSLATE_NOOP("rehab::ui::PatientDialog", "Sex is not one of the known values."),
    QT_TRANSLATE_NOOP("rehab::ui::PatientDialog", "Affected side is not one of the known values."),
};

constexpr std::array kAllFields = {
    storage::PatientField::ClinicId,    storage::PatientField::DisplayName,
    storage::PatientField::DateOfBirth, storage::PatientField::Height,
    storage::PatientField::Weight,      storage::PatientField::Sex,
    storage::PatientField::AffectedSide};

QString fieldObjectName(storage::PatientField field) {
    switch (field) {
    case storage::PatientField::ClinicId:
        return QStringLiteral("clinicIdError");
    case storage::PatientField::DisplayName:
        return QStringLiteral("nameError");
    case storage::PatientField::DateOfBirth:
        return QStringLiteral("dateOfBirthError");
    case storage::PatientField::Height:
        return QStringLiteral("heightError");
    case storage::PatientField::Weight:
        return QStringLiteral("weightError");
    case storage::PatientField::Sex:
        return QStringLiteral("sexError");
    case storage::PatientField::AffectedSide:
        return QStringLiteral("affectedSideError");
    }
    return {};
}

// A field with its error line under it, as one form row.
QWidget* withErrorLine(QWidget* field, QLabel* error, QWidget* parent) {
    auto* box = new QWidget(parent);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(field);
    layout->addWidget(error);
    return box;
}

} // namespace

QString translatedStorageMessage(const QString& message) {
    const QByteArray source = message.toUtf8();
    return QCoreApplication::translate(kContext, source.constData());
}

PatientDialog::PatientDialog(SaveFunction save, QWidget* parent)
    : QDialog(parent)
    , m_save(std::move(save)) {
    setObjectName(QStringLiteral("patientDialog"));
    setWindowTitle(tr("New patient"));
    m_clinicId = new QLineEdit(this);
    m_clinicId->setObjectName(QStringLiteral("clinicIdEdit"));
    m_clinicId->setPlaceholderText(tr("e.g. P-2026-0042"));
    m_clinicId->setToolTip(tr("The clinic's own identifier of the patient; must be unique."));
    m_name = new QLineEdit(this);
    m_name->setObjectName(QStringLiteral("nameEdit"));
    m_dateKnown = new QCheckBox(tr("Known"), this);
    m_dateOfBirth = new QDateEdit(QDate(1970, 1, 1), this);
    m_dateOfBirth->setObjectName(QStringLiteral("dateOfBirthEdit"));
    m_dateOfBirth->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
    m_dateOfBirth->setCalendarPopup(true);
    // Wider than the store accepts, so that a mistyped year gets a message instead of a silent
    // clamp.
    m_dateOfBirth->setDateRange(QDate(1800, 1, 1), QDate(2199, 12, 31));
    m_dateOfBirth->setEnabled(false);
    connect(m_dateKnown, &QCheckBox::toggled, m_dateOfBirth, &QWidget::setEnabled);
    m_sex = new QComboBox(this);
    m_sex->setObjectName(QStringLiteral("sexCombo"));
    m_sex->addItem(tr("Unknown"), static_cast<int>(storage::Sex::Unknown));
    m_sex->addItem(tr("Female"), static_cast<int>(storage::Sex::Female));
    m_sex->addItem(tr("Male"), static_cast<int>(storage::Sex::Male));
    m_sex->addItem(tr("Diverse"), static_cast<int>(storage::Sex::Diverse));
    m_height = new QDoubleSpinBox(this);
    m_height->setObjectName(QStringLiteral("heightEdit"));
    m_height->setRange(0.0, 3.0); // the store's 0.5-2.5 m rule speaks for itself, next to the field
    m_height->setDecimals(2);
    m_height->setSingleStep(0.01);
    m_height->setSuffix(tr(" m"));
    m_height->setValue(1.70);
    m_height->setToolTip(tr("Body height sets the segment lengths of the skeleton."));
    m_weight = new QDoubleSpinBox(this);
    m_weight->setObjectName(QStringLiteral("weightEdit"));
    m_weight->setRange(0.0, 500.0);
    m_weight->setDecimals(1);
    m_weight->setSuffix(tr(" kg"));
    m_weight->setSpecialValueText(tr("not recorded"));
    m_weight->setValue(0.0);
    m_weight->setToolTip(tr("Leave at \"not recorded\" when the weight is unknown."));
    m_side = new QComboBox(this);
    m_side->setObjectName(QStringLiteral("affectedSideCombo"));
    m_side->addItem(tr("Unknown"), static_cast<int>(storage::AffectedSide::Unknown));
    m_side->addItem(tr("Left"), static_cast<int>(storage::AffectedSide::Left));
    m_side->addItem(tr("Right"), static_cast<int>(storage::AffectedSide::Right));
    m_side->addItem(tr("Both"), static_cast<int>(storage::AffectedSide::Both));
    m_side->addItem(tr("None"), static_cast<int>(storage::AffectedSide::None));
    m_diagnosis = new QLineEdit(this);
    m_diagnosis->setObjectName(QStringLiteral("diagnosisEdit"));
    m_notes = new QPlainTextEdit(this);
    m_notes->setObjectName(QStringLiteral("notesEdit"));
    m_notes->setMaximumHeight(80);
    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("patientDialogError"));
    m_error->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_error->setWordWrap(true);
    m_error->hide();

    // A field's message disappears as soon as the user changes that field.
    using storage::PatientField;
    connect(m_clinicId, &QLineEdit::textEdited, this,
            [this] { clearFieldError(PatientField::ClinicId); });
    connect(m_name, &QLineEdit::textEdited, this,
            [this] { clearFieldError(PatientField::DisplayName); });
    connect(m_dateOfBirth, &QDateEdit::dateChanged, this,
            [this] { clearFieldError(PatientField::DateOfBirth); });
    connect(m_dateKnown, &QCheckBox::toggled, this,
            [this] { clearFieldError(PatientField::DateOfBirth); });
    connect(m_height, &QDoubleSpinBox::valueChanged, this,
            [this] { clearFieldError(PatientField::Height); });
    connect(m_weight, &QDoubleSpinBox::valueChanged, this,
            [this] { clearFieldError(PatientField::Weight); });

    auto* dateRow = new QWidget(this);
    auto* dateLayout = new QHBoxLayout(dateRow);
    dateLayout->setContentsMargins(0, 0, 0, 0);
    dateLayout->addWidget(m_dateKnown);
    dateLayout->addWidget(m_dateOfBirth, 1);

    auto* form = new QFormLayout;
    form->addRow(tr("Clinic ID"),
                 withErrorLine(m_clinicId, addFieldError(PatientField::ClinicId), this));
    form->addRow(tr("Name"), withErrorLine(m_name, addFieldError(PatientField::DisplayName), this));
    form->addRow(tr("Date of birth"),
                 withErrorLine(dateRow, addFieldError(PatientField::DateOfBirth), this));
    form->addRow(tr("Sex"), withErrorLine(m_sex, addFieldError(PatientField::Sex), this));
    form->addRow(tr("Height"), withErrorLine(m_height, addFieldError(PatientField::Height), this));
    form->addRow(tr("Weight"), withErrorLine(m_weight, addFieldError(PatientField::Weight), this));
    form->addRow(tr("Affected side"),
                 withErrorLine(m_side, addFieldError(PatientField::AffectedSide), this));
    form->addRow(tr("Diagnosis"), m_diagnosis);
    form->addRow(tr("Notes"), m_notes);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &PatientDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &PatientDialog::reject);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_error);
    layout->addWidget(buttons);
}

QLabel* PatientDialog::addFieldError(storage::PatientField field) {
    auto* label = new QLabel(this);
    label->setObjectName(fieldObjectName(field));
    label->setStyleSheet(QStringLiteral("color: #b00020;"));
    label->setWordWrap(true);
    label->hide();
    m_fieldErrors[field] = label;
    return label;
}

QLabel* PatientDialog::fieldErrorLabel(storage::PatientField field) const {
    const auto it = m_fieldErrors.find(field);
    return it == m_fieldErrors.end() ? nullptr : it->second;
}

void PatientDialog::showFieldError(storage::PatientField field, const QString& message) {
    if (QLabel* label = fieldErrorLabel(field)) {
        // Two problems of one field (a date both invalid and ...) are shown one per line.
        label->setText(label->text().isEmpty() ? message : label->text() + u'\n' + message);
        label->show();
    }
}

void PatientDialog::clearFieldError(storage::PatientField field) {
    if (QLabel* label = fieldErrorLabel(field)) {
        label->clear();
        label->hide();
    }
}

void PatientDialog::clearErrors() {
    for (const storage::PatientField field : kAllFields) {
        clearFieldError(field);
    }
    m_error->clear();
    m_error->hide();
}

void PatientDialog::setPatient(const storage::PatientRecord& patient) {
    m_editedId = patient.id;
    setWindowTitle(tr("Edit patient %1").arg(patient.clinicId));
    m_clinicId->setText(patient.clinicId);
    m_name->setText(patient.displayName);
    m_dateKnown->setChecked(patient.dateOfBirth.isValid());
    if (patient.dateOfBirth.isValid()) {
        m_dateOfBirth->setDate(patient.dateOfBirth);
    }
    m_sex->setCurrentIndex(std::max(0, m_sex->findData(static_cast<int>(patient.sex))));
    m_height->setValue(patient.heightM);
    m_weight->setValue(patient.weightKg.value_or(0.0));
    m_side->setCurrentIndex(std::max(0, m_side->findData(static_cast<int>(patient.affectedSide))));
    m_diagnosis->setText(patient.diagnosis);
    m_notes->setPlainText(patient.notes);
    clearErrors();
}

storage::PatientRecord PatientDialog::patient() const {
    storage::PatientRecord patient;
    patient.id = m_savedId != 0 ? m_savedId : m_editedId;
    patient.clinicId = m_clinicId->text().trimmed();
    patient.displayName = m_name->text().trimmed();
    if (m_dateKnown->isChecked()) {
        patient.dateOfBirth = m_dateOfBirth->date();
    }
    patient.sex = static_cast<storage::Sex>(m_sex->currentData().toInt());
    patient.heightM = m_height->value();
    // The spin box's lowest value is its "not recorded" text.
    if (m_weight->value() > m_weight->minimum()) {
        patient.weightKg = m_weight->value();
    }
    patient.affectedSide = static_cast<storage::AffectedSide>(m_side->currentData().toInt());
    patient.diagnosis = m_diagnosis->text().trimmed();
    patient.notes = m_notes->toPlainText();
    return patient;
}

bool PatientDialog::validate() {
    clearErrors();
    const storage::PatientRecord record = patient();
    bool ok = true;
    for (const storage::PatientProblem& problem : storage::patientProblems(record)) {
        showFieldError(problem.field, translatedStorageMessage(problem.message));
        ok = false;
    }
    if (!record.clinicId.isEmpty() && m_clinicIdTaken &&
        m_clinicIdTaken(record.clinicId, m_editedId)) {
        showFieldError(storage::PatientField::ClinicId,
                       tr("Another patient already has the clinic ID %1.").arg(record.clinicId));
        ok = false;
    }
    if (!ok) {
        m_error->setText(tr("Please correct the fields marked in red."));
        m_error->show();
        // Put the cursor where the first problem is.
        for (const storage::PatientField field : kAllFields) {
            if (const QLabel* label = fieldErrorLabel(field); label && !label->isHidden()) {
                QWidget* target = field == storage::PatientField::ClinicId      ? m_clinicId
                                  : field == storage::PatientField::DisplayName ? m_name
                                  : field == storage::PatientField::DateOfBirth
                                      ? static_cast<QWidget*>(m_dateOfBirth)
                                  : field == storage::PatientField::Height ? m_height
                                  : field == storage::PatientField::Weight ? m_weight
                                  : field == storage::PatientField::Sex
                                      ? static_cast<QWidget*>(m_sex)
                                      : static_cast<QWidget*>(m_side);
                target->setFocus();
                break;
            }
        }
    }
    return ok;
}

void PatientDialog::accept() {
    if (!validate()) {
        return;
    }
    const auto saved = m_save(patient());
    if (!saved) {
        // What the database still refused (e.g. a clinic ID another workstation took meanwhile):
        // the form stays as typed so nothing is lost.
        m_error->setText(
            tr("The patient was not saved: %1")
                .arg(translatedStorageMessage(QString::fromStdString(saved.error().message))));
        m_error->show();
        return;
    }
    m_savedId = *saved;
    QDialog::accept();
}

} // namespace rehab::ui
