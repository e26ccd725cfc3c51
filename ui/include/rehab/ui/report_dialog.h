// File > Export report...: a non-modal dialog that previews the PDF report of a session (or of a
// before/after comparison) page by page, painted by the same renderer as the PDF, and saves it.
// Non-modal, and its file chooser is a sheet of the dialog (open(), not exec()), so acquisition is
// never blocked while it is open.
#pragma once

#include "rehab/reporting/report_document.h"

#include <QDialog>
#include <QString>
#include <cstdint>
#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QScrollArea;
class QVBoxLayout;

namespace rehab::ui {

class WorkstationContext;

class ReportDialog : public QDialog {
    Q_OBJECT
public:
    /// The report of `sessionId`, or the comparison of it with `compareSessionId`.
    ReportDialog(WorkstationContext& context, std::int64_t sessionId,
                 std::optional<std::int64_t> compareSessionId, QWidget* parent = nullptr);
    ~ReportDialog() override;

    // Object names the tests find these parts by (findChild); keep them stable:
    // - "reportPseudonymise" (QCheckBox)
    // - "reportPaper" (QComboBox)
    // - "reportSave" (QPushButton)
    // - "reportMessage" (QLabel): What went wrong, or empty.
    /// The preview's page images, one QLabel each.
    int previewPageCount() const;
    /// The affected side the report's left/right table and patient section use instead of the
    /// patient record's ("left", "right", "none"; nullopt: the record's), as chosen on Compare
    /// for one comparison. Refreshes the preview.
    void setAffectedSideOverride(std::optional<QString> sideKey);
    /// The report's language (en, de, zh_CN): the window's (WorkstationContext::displayLanguage),
    /// else the settings'.
    QString language() const;
    /// The laid-out report (null when it could not be made: see messageLabel()).
    const reporting::ReportDocument* document() const { return m_document.get(); }

public Q_SLOTS:
    /// Reads the report's data again and repaints the preview (after an option changed).
    void refresh();
    /// Writes the PDF; false with the reason in messageLabel() (and the status bar).
    bool saveTo(const QString& filePath);
    /// Asks for a file name (a sheet, not a blocking dialog), then saveTo().
    void chooseFileAndSave();

Q_SIGNALS:
    /// A PDF was written.
    void saved(const QString& filePath);

private:
    void changeEvent(QEvent* event) override;
    void retranslate();
    void showPages();

    WorkstationContext& m_context;
    std::int64_t m_sessionId = 0;
    std::optional<std::int64_t> m_compareSessionId;
    std::optional<QString> m_affectedSideOverride;
    std::unique_ptr<reporting::ReportDocument> m_document;
    QCheckBox* m_pseudonymise = nullptr;
    QLabel* m_paperLabel = nullptr;
    QComboBox* m_paper = nullptr;
    QPushButton* m_save = nullptr;
    QPushButton* m_close = nullptr;
    QLabel* m_message = nullptr;
    QScrollArea* m_scroll = nullptr;
    QWidget* m_pagesWidget = nullptr;
    QVBoxLayout* m_pagesLayout = nullptr;
};

} // namespace rehab::ui
