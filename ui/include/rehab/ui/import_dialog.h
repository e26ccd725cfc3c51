// File > Import recording...: a raw recording CSV made elsewhere becomes a processed, stored
// session of the current patient. The file is checked first (errors name the line) and a file that
// cannot be imported stores nothing. Not modal: capture carries on while it is open.
#pragma once

#include <QDialog>
#include <cstdint>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace rehab::ui {

class WorkstationContext;

class ImportDialog : public QDialog {
    Q_OBJECT
public:
    ImportDialog(WorkstationContext& context, std::int64_t patientId, QWidget* parent = nullptr);

    QLineEdit* fileEdit() const { return m_file; }
    QComboBox* kindCombo() const { return m_kind; }
    QLineEdit* exerciseEdit() const { return m_exercise; }
    QPushButton* importButton() const { return m_import; }
    QLabel* statusLabel() const { return m_status; }
    /// The session the last import stored (0 before, or when it failed).
    std::int64_t importedSessionId() const { return m_importedSessionId; }

public Q_SLOTS:
    /// Imports the file; true on success (then the new session is selected).
    bool importNow();

Q_SIGNALS:
    void imported(qint64 sessionId);

private:
    void browse();

    WorkstationContext& m_context;
    std::int64_t m_patientId = 0;
    std::int64_t m_importedSessionId = 0;
    QLineEdit* m_file = nullptr;
    QComboBox* m_kind = nullptr;
    QLineEdit* m_exercise = nullptr;
    QPushButton* m_import = nullptr;
    QLabel* m_status = nullptr;
};

} // namespace rehab::ui
