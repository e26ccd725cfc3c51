// File > Import recording...: a raw recording CSV made elsewhere becomes a processed, stored
// session of the current patient. The file is checked first (errors name the line) and a file that
// cannot be imported stores nothing. Not modal, and the import runs on a thread of its own: capture
// and the rest of the window carry on while a long recording is processed.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/session/session_import.h"
#include "rehab/ui/background_job_dialog.h"

#include <cstdint>

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace rehab::ui {

class WorkstationContext;

class ImportDialog : public BackgroundJobDialog {
    Q_OBJECT
public:
    ImportDialog(WorkstationContext& context, std::int64_t patientId, QWidget* parent = nullptr);

    // Object names the tests find these parts by (findChild); keep them stable:
    // - "importFileEdit" (QLineEdit)
    // - "importKindCombo" (QComboBox)
    // - "importExerciseEdit" (QLineEdit)
    // - "importButton" (QPushButton)
    // - "importStatusLabel" (QLabel)
    /// The session the last import stored (0 before, or when it failed).
    std::int64_t importedSessionId() const { return m_importedSessionId; }
    bool isImporting() const { return isJobRunning(); }

public Q_SLOTS:
    /// Starts importing the file on a thread of its own (false if there is nothing to start:
    /// no file chosen, or an import already running). importFinished() follows; on success
    /// imported() too, and the new session is selected.
    bool importNow();

Q_SIGNALS:
    void imported(qint64 sessionId);
    void importFinished(bool stored);

private:
    void browse();
    void onImportFinished(const Result<session::ImportResult>& result);

    WorkstationContext& m_context;
    std::int64_t m_patientId = 0;
    std::int64_t m_importedSessionId = 0;
    QLineEdit* m_file = nullptr;
    QComboBox* m_kind = nullptr;
    QLineEdit* m_exercise = nullptr;
    QPushButton* m_import = nullptr;
    QLabel* m_status = nullptr;
    QProgressBar* m_progress = nullptr;
};

} // namespace rehab::ui
