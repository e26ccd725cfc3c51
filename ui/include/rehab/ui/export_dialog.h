// File > Export session data...: one stored session to a file other tools read (CSV of the
// angles, the raw recording CSV, BVH, C3D, OpenSim .sto/.mot), optionally pseudonymised. Not
// modal: capture carries on while it is open.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/session/session_export.h"
#include "rehab/ui/background_job_dialog.h"

#include <QString>
#include <cstdint>
#include <utility>
#include <vector>

class QCheckBox;
class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace rehab::ui {

class WorkstationContext;

class ExportDialog : public BackgroundJobDialog {
    Q_OBJECT
public:
    ExportDialog(WorkstationContext& context, std::int64_t sessionId, QWidget* parent = nullptr);

    /// Lets the user choose which of `choices` (session id, what to call it) to export, e.g. the
    /// two sessions Compare shows; the dialog's session is preselected among them.
    void offerSessions(const std::vector<std::pair<std::int64_t, QString>>& choices);

    std::int64_t sessionId() const { return m_sessionId; }
    // Object names the tests find these parts by (findChild); keep them stable:
    // - "exportFormatCombo" (QComboBox)
    // - "exportPseudonymiseCheck" (QCheckBox)
    // - "exportFileEdit" (QLineEdit)
    // - "exportButton" (QPushButton)
    // - "exportStatusLabel" (QLabel): The outcome of the last export: what was written, or why not.

public Q_SLOTS:
    /// Starts writing the export on a thread of its own (false if there is nothing to start: no
    /// file chosen, or an export already running). exportFinished() follows, and on success
    /// exported(); the status label says what happened.
    bool exportNow();
    bool isExporting() const { return isJobRunning(); }

Q_SIGNALS:
    void exported(const QString& filePath);
    void exportFinished(bool written);

private:
    void browse();
    void onExportFinished(const QString& path, const Result<session::SessionExportResult>& result);
    void formatChanged();
    void sessionChanged();
    QString defaultFileStem() const;

    WorkstationContext& m_context;
    std::int64_t m_sessionId = 0;
    QFormLayout* m_form = nullptr;
    QComboBox* m_session = nullptr; ///< shown when offerSessions() gave a choice
    QComboBox* m_format = nullptr;
    QLabel* m_formatHelp = nullptr;
    QCheckBox* m_pseudonymise = nullptr;
    QLineEdit* m_file = nullptr;
    QPushButton* m_export = nullptr;
    QLabel* m_status = nullptr;
    QProgressBar* m_progress = nullptr;
};

} // namespace rehab::ui
