// The dialog that creates a patient. It validates through the same store that saves the patient, so
// the message next to the form is exactly the reason the database gave.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/storage/records.h"

#include <QDialog>
#include <cstdint>
#include <functional>

QT_BEGIN_NAMESPACE
class QCheckBox;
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
    using SaveFunction = std::function<Result<std::int64_t>(const storage::PatientRecord&)>;

    explicit PatientDialog(SaveFunction save, QWidget* parent = nullptr);

    /// The patient as entered (id set after a successful save).
    storage::PatientRecord patient() const;
    std::int64_t savedPatientId() const { return m_savedId; }

    // The fields, for tests that fill the form like a user.
    QLineEdit* clinicIdEdit() const { return m_clinicId; }
    QLineEdit* nameEdit() const { return m_name; }
    QDoubleSpinBox* heightEdit() const { return m_height; }
    QLabel* errorLabel() const { return m_error; }

public Q_SLOTS:
    void accept() override;

private:
    SaveFunction m_save;
    std::int64_t m_savedId = 0;
    QLineEdit* m_clinicId = nullptr;
    QLineEdit* m_name = nullptr;
    QCheckBox* m_dateKnown = nullptr;
    QDateEdit* m_dateOfBirth = nullptr;
    QDoubleSpinBox* m_height = nullptr;
    QPlainTextEdit* m_notes = nullptr;
    QLabel* m_error = nullptr;
};

} // namespace rehab::ui
