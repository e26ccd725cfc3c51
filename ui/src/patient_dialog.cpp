// The patient dialog: the form, the store's field rules shown next to each field, and the save.
#include "rehab/ui/patient_dialog.h"

#include "rehab/session/user_message.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>
#include <array>
#include <cmath>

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
    m_dateKnown->setObjectName(QStringLiteral("dateKnownCheck"));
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
    // Wider ranges than the store accepts (0.5-2.5 m), so that a value out of it gets a message
    // next to the field instead of a silent clamp.
    m_height = new QDoubleSpinBox(this);
    m_height->setObjectName(QStringLiteral("heightEdit"));
    m_height->setToolTip(tr("Body height sets the segment lengths of the skeleton."));
    m_heightInches = new QDoubleSpinBox(this);
    m_heightInches->setObjectName(QStringLiteral("heightInchesEdit"));
    m_heightInches->setRange(0.0, 11.9);
    m_heightInches->setDecimals(1);
    m_heightInches->setSuffix(tr(" in"));
    m_heightInches->setToolTip(m_height->toolTip());
    setHeightUnit(session::HeightUnit::Centimetres);
    setHeightM(1.70);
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
    for (QDoubleSpinBox* box : {m_height, m_heightInches}) {
        connect(box, &QDoubleSpinBox::valueChanged, this,
                [this] { clearFieldError(PatientField::Height); });
    }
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
    auto* heightRow = new QWidget(this);
    auto* heightLayout = new QHBoxLayout(heightRow);
    heightLayout->setContentsMargins(0, 0, 0, 0);
    heightLayout->addWidget(m_height, 1);
    heightLayout->addWidget(m_heightInches, 1);
    form->addRow(tr("Height"), withErrorLine(heightRow, addFieldError(PatientField::Height), this));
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
    if (QWidget* widget = fieldWidget(field)) {
        widget->setProperty("invalid", true);
        const QString outline = QStringLiteral("border: 2px solid #b00020;");
        widget->setStyleSheet(outline);
        if (field == storage::PatientField::Height && m_heightInches->isVisibleTo(this)) {
            m_heightInches->setStyleSheet(outline);
        }
    }
}

QWidget* PatientDialog::fieldWidget(storage::PatientField field) const {
    switch (field) {
    case storage::PatientField::ClinicId:
        return m_clinicId;
    case storage::PatientField::DisplayName:
        return m_name;
    case storage::PatientField::DateOfBirth:
        return m_dateOfBirth;
    case storage::PatientField::Height:
        return m_height;
    case storage::PatientField::Weight:
        return m_weight;
    case storage::PatientField::Sex:
        return m_sex;
    case storage::PatientField::AffectedSide:
        return m_side;
    }
    return nullptr;
}

void PatientDialog::clearFieldError(storage::PatientField field) {
    if (QLabel* label = fieldErrorLabel(field)) {
        label->clear();
        label->hide();
    }
    if (QWidget* widget = fieldWidget(field)) {
        widget->setProperty("invalid", false);
        widget->setStyleSheet(QString());
        if (field == storage::PatientField::Height) {
            m_heightInches->setStyleSheet(QString());
        }
    }
    // The summary goes with the last field's message: it must not ask for a fix already made.
    const bool anyLeft = std::any_of(m_fieldErrors.begin(), m_fieldErrors.end(),
                                     [](const auto& entry) { return !entry.second->isHidden(); });
    if (!anyLeft && m_error->property("aboutFields").toBool()) {
        m_error->clear();
        m_error->hide();
        m_error->setProperty("aboutFields", false);
    }
}

void PatientDialog::setHeightUnit(session::HeightUnit unit) {
    const double keptM = m_height->maximum() > 0.0 ? heightM() : 0.0;
    m_heightUnit = unit;
    const QSignalBlocker blockFeet(m_height);
    const QSignalBlocker blockInches(m_heightInches);
    if (unit == session::HeightUnit::Centimetres) {
        m_height->setRange(0.0, 300.0);
        m_height->setDecimals(1);
        m_height->setSingleStep(1.0);
        m_height->setSuffix(tr(" cm"));
        m_heightInches->hide();
    } else {
        m_height->setRange(0.0, 9.0);
        m_height->setDecimals(0);
        m_height->setSingleStep(1.0);
        m_height->setSuffix(tr(" ft"));
        m_heightInches->show();
    }
    if (keptM > 0.0) {
        setHeightM(keptM);
    }
}

namespace {
constexpr double kMetresPerInch = 0.0254; // exact, by the international inch
}

double PatientDialog::heightM() const {
    if (m_heightUnit == session::HeightUnit::Centimetres) {
        return m_height->value() / 100.0;
    }
    return (m_height->value() * 12.0 + m_heightInches->value()) * kMetresPerInch;
}

void PatientDialog::setHeightM(double heightM) {
    if (m_heightUnit == session::HeightUnit::Centimetres) {
        m_height->setValue(heightM * 100.0);
        return;
    }
    const double inches = heightM / kMetresPerInch;
    double feet = std::floor(inches / 12.0);
    double rest = std::round((inches - feet * 12.0) * 10.0) / 10.0;
    if (rest >= 12.0) { // 5 ft 11.96 in rounds to 6 ft 0 in, not 5 ft 12.0 in
        feet += 1.0;
        rest = 0.0;
    }
    m_height->setValue(feet);
    m_heightInches->setValue(rest);
}

QString PatientDialog::heightMessage(double typed) const {
    if (m_heightUnit == session::HeightUnit::FeetInches) {
        return tr("Height must be between 1 ft 8 in and 8 ft 2 in.");
    }
    if (typed >= 0.5 && typed <= 2.5) {
        // The likeliest slip: metres typed into a field in centimetres.
        return tr("Height is in centimetres and must be between 50 and 250 cm: for %1 m, type %2.")
            .arg(QLocale().toString(typed, 'f', 2), QLocale().toString(typed * 100.0, 'f', 0));
    }
    return tr("Height must be between 50 and 250 cm.");
}

void PatientDialog::clearErrors() {
    for (const storage::PatientField field : kAllFields) {
        clearFieldError(field);
    }
    m_error->clear();
    m_error->hide();
    m_error->setProperty("aboutFields", false);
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
    setHeightM(patient.heightM);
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
    patient.heightM = heightM();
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
        QString message = translatedStorageMessage(problem.message);
        if (problem.field == storage::PatientField::Height) {
            message = heightMessage(m_height->value());
        } else if (problem.field == storage::PatientField::DateOfBirth &&
                   record.dateOfBirth > QDate::currentDate()) {
            message = tr("The date of birth %1 is in the future (today is %2).")
                          .arg(record.dateOfBirth.toString(Qt::ISODate),
                               QDate::currentDate().toString(Qt::ISODate));
        }
        showFieldError(problem.field, message);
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
        m_error->setProperty("aboutFields", true);
        m_error->show();
        // Put the cursor where the first problem is.
        for (const storage::PatientField field : kAllFields) {
            if (const QLabel* label = fieldErrorLabel(field); label && !label->isHidden()) {
                if (QWidget* target = fieldWidget(field)) {
                    target->setFocus();
                }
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
        m_error->setProperty("aboutFields", false);
        m_error->setText(tr("The patient was not saved: %1")
                             .arg(translatedStorageMessage(session::userMessage(saved.error()))));
        m_error->show();
        return;
    }
    m_savedId = *saved;
    QDialog::accept();
}

} // namespace rehab::ui
