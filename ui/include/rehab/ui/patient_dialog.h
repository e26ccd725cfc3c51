// The dialog that creates or edits a patient. It checks every field with the store's own rules
// (storage::patientProblems) and shows each message in red under its field (outlined in red), with
// the height in the unit the Settings name, keeping the dialog open
// until the record is valid; the save itself goes through the same store, so whatever the database
// still refuses (a clinic ID taken meanwhile) is shown too.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/session/app_settings.h"
#include "rehab/session/records.h"

#include <QDialog>
#include <QString>
#include <cstdint>
#include <functional>
#include <map>

QT_BEGIN_NAMESPACE
class QCheckBox;
class QComboBox;
class QDateEdit;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
QT_END_NAMESPACE

namespace rehab::ui {

class PatientDialog : public QDialog {
    Q_OBJECT
public:
    /// Stores the patient; returns its id (a new one, or the edited patient's).
    using SaveFunction = std::function<Result<std::int64_t>(const storage::PatientRecord&)>;
    /// True when another patient (not `exceptId`) already has the clinic ID.
    using ClinicIdTaken = std::function<bool(const QString& clinicId, std::int64_t exceptId)>;

    explicit PatientDialog(SaveFunction save, QWidget* parent = nullptr);

    /// The unit the height is typed in (the Settings' unit; centimetres until set): centimetres in
    /// heightEdit(), or feet in heightEdit() and inches in heightInchesEdit(). Keeps the value.
    void setHeightUnit(session::HeightUnit unit);
    session::HeightUnit heightUnit() const { return m_heightUnit; }
    /// Edit mode: fills the form with a stored patient; saving keeps its id.
    void setPatient(const storage::PatientRecord& patient);
    /// Lets the dialog say "already used" next to the clinic ID before it tries to save.
    void setClinicIdTaken(ClinicIdTaken check) { m_clinicIdTaken = std::move(check); }

    /// The patient as entered (id set when editing, and after a successful save).
    storage::PatientRecord patient() const;
    std::int64_t savedPatientId() const { return m_savedId; }
    bool isEditing() const { return m_editedId != 0; }

    /// Checks the form as the store would and shows the messages; true when nothing is wrong.
    bool validate();

    // Object names the tests find these parts by (findChild); keep them stable:
    // - "clinicIdEdit" (QLineEdit)
    // - "nameEdit" (QLineEdit)
    // - "dateKnownCheck" (QCheckBox)
    // - "dateOfBirthEdit" (QDateEdit)
    // - "heightEdit" (QDoubleSpinBox): The height in centimetres, or its feet (heightUnit()).
    // - "heightInchesEdit" (QDoubleSpinBox): The inches of a height in feet and inches (hidden in
    //   centimetres).
    // - "weightEdit" (QDoubleSpinBox)
    // - "notesEdit" (QPlainTextEdit)
    // - "patientDialogError" (QLabel): The summary under the form: why saving failed.
    /// The red line under a field (hidden and empty while the field is fine).
    QLabel* fieldErrorLabel(storage::PatientField field) const;

public Q_SLOTS:
    void accept() override;

private:
    QLabel* addFieldError(storage::PatientField field);
    void showFieldError(storage::PatientField field, const QString& message);
    void clearFieldError(storage::PatientField field);
    void clearErrors();
    /// The input widget of a field, outlined in red while its error shows.
    QWidget* fieldWidget(storage::PatientField field) const;
    double heightM() const;
    void setHeightM(double heightM);
    /// The message for a refused height, in the unit typed.
    QString heightMessage(double typed) const;

    SaveFunction m_save;
    ClinicIdTaken m_clinicIdTaken;
    std::int64_t m_editedId = 0;
    std::int64_t m_savedId = 0;
    QLineEdit* m_clinicId = nullptr;
    QLineEdit* m_name = nullptr;
    QCheckBox* m_dateKnown = nullptr;
    QDateEdit* m_dateOfBirth = nullptr;
    QComboBox* m_sex = nullptr;
    QDoubleSpinBox* m_height = nullptr;
    QDoubleSpinBox* m_heightInches = nullptr;
    session::HeightUnit m_heightUnit = session::HeightUnit::Centimetres;
    QDoubleSpinBox* m_weight = nullptr;
    QComboBox* m_side = nullptr;
    QLineEdit* m_diagnosis = nullptr;
    QPlainTextEdit* m_notes = nullptr;
    QLabel* m_error = nullptr;
    std::map<storage::PatientField, QLabel*> m_fieldErrors;
};

/// The store's (English) validation message in the user's language; unknown messages unchanged.
QString translatedStorageMessage(const QString& message);

} // namespace rehab::ui
