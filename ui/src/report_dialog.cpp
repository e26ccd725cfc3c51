// The report preview and export dialog (see the header).
#include "rehab/ui/report_dialog.h"

#include "rehab/session/app_settings.h"
#include "rehab/session/report_data.h"
#include "rehab/session/user_message.h"
#include "rehab/ui/workstation_context.h"
#include "rehab_version.h"

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QPixmap>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QVBoxLayout>

namespace rehab::ui {

namespace {
// Preview resolution: a page about as wide as the dialog on an ordinary screen.
constexpr double kPreviewDpi = 80.0;
// The dialog's size where the screen has room: about one page wide, most of a page tall.
constexpr int kPreferredWidthPx = 720;
constexpr int kPreferredHeightPx = 860;
// Left for the window frame and title bar, which the available geometry does not include.
constexpr int kFrameAllowancePx = 48;
} // namespace

ReportDialog::ReportDialog(WorkstationContext& context, std::int64_t sessionId,
                           std::optional<std::int64_t> compareSessionId, QWidget* parent)
    : QDialog(parent)
    , m_context(context)
    , m_sessionId(sessionId)
    , m_compareSessionId(compareSessionId) {
    setObjectName(QStringLiteral("reportDialog"));
    setModal(false);

    m_pseudonymise = new QCheckBox(this);
    m_pseudonymise->setObjectName(QStringLiteral("reportPseudonymise"));
    if (session::AppSettings* settings = m_context.settings())
        m_pseudonymise->setChecked(settings->pseudonymiseExports());
    m_paperLabel = new QLabel(this);
    m_paper = new QComboBox(this);
    m_paper->setObjectName(QStringLiteral("reportPaper"));
    m_paper->addItem(tr("A4"), static_cast<int>(reporting::PaperSize::A4));
    m_paper->addItem(tr("Letter"), static_cast<int>(reporting::PaperSize::Letter));
    if (session::AppSettings* settings = m_context.settings();
        settings && settings->paperSize() == session::PaperSize::Letter)
        m_paper->setCurrentIndex(1);
    m_paperLabel->setBuddy(m_paper);
    m_save = new QPushButton(this);
    m_save->setObjectName(QStringLiteral("reportSave"));
    m_save->setDefault(true);
    m_close = new QPushButton(this);
    m_close->setObjectName(QStringLiteral("reportClose"));
    m_message = new QLabel(this);
    m_message->setObjectName(QStringLiteral("reportMessage"));
    m_message->setWordWrap(true);
    m_message->setStyleSheet(QStringLiteral("color: #c53030;"));
    m_message->hide();

    m_pagesWidget = new QWidget;
    m_pagesLayout = new QVBoxLayout(m_pagesWidget);
    m_pagesLayout->setAlignment(Qt::AlignHCenter | Qt::AlignTop);
    m_pagesLayout->setSpacing(12);
    m_scroll = new QScrollArea(this);
    m_scroll->setObjectName(QStringLiteral("reportPreview"));
    m_scroll->setWidget(m_pagesWidget);
    m_scroll->setWidgetResizable(true);
    m_scroll->setBackgroundRole(QPalette::Dark);

    auto* options = new QHBoxLayout;
    options->addWidget(m_pseudonymise);
    options->addSpacing(16);
    options->addWidget(m_paperLabel);
    options->addWidget(m_paper);
    options->addStretch(1);
    options->addWidget(m_save);
    options->addWidget(m_close);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(options);
    layout->addWidget(m_message);
    layout->addWidget(m_scroll, 1);

    connect(m_pseudonymise, &QCheckBox::toggled, this, &ReportDialog::refresh);
    connect(m_paper, &QComboBox::currentIndexChanged, this, &ReportDialog::refresh);
    connect(m_save, &QPushButton::clicked, this, &ReportDialog::chooseFileAndSave);
    connect(m_close, &QPushButton::clicked, this, &QDialog::close);

    retranslate();
    // About one page wide, and as tall as the screen allows: on a 1280x800 screen the whole dialog,
    // its buttons included, stays on the screen (the preview scrolls).
    const QScreen* screen = parent != nullptr ? parent->screen() : QGuiApplication::primaryScreen();
    QSize size(kPreferredWidthPx, kPreferredHeightPx);
    if (screen != nullptr) {
        const QRect available = screen->availableGeometry();
        size = size.boundedTo(
            QSize(available.width() - kFrameAllowancePx, available.height() - kFrameAllowancePx));
    }
    resize(size);
    refresh();
}

ReportDialog::~ReportDialog() = default;

int ReportDialog::previewPageCount() const {
    return m_pagesLayout->count();
}

QString ReportDialog::language() const {
    if (!m_context.displayLanguage().isEmpty())
        return m_context.displayLanguage();
    if (session::AppSettings* settings = m_context.settings())
        return settings->language();
    return QStringLiteral("en");
}

void ReportDialog::refresh() {
    session::ReportRequest request;
    request.sessionId = m_sessionId;
    request.compareSessionId = m_compareSessionId;
    request.pseudonymise = m_pseudonymise->isChecked();
    if (session::AppSettings* settings = m_context.settings()) {
        request.clinicName = settings->clinicName();
        request.clinicLogoPath = settings->clinicLogoPath();
    }
    Result<reporting::ReportContent> content = m_context.patients().reportContent(request);
    if (content && m_affectedSideOverride) {
        content->patient.affectedSideKey = *m_affectedSideOverride;
    }
    if (!content) {
        m_document.reset();
        m_message->setText(
            tr("The report could not be made: %1").arg(session::userMessage(content.error())));
        m_message->show();
        m_save->setEnabled(false);
        showPages();
        return;
    }
    reporting::ReportOptions options;
    options.paper = static_cast<reporting::PaperSize>(m_paper->currentData().toInt());
    options.language = language();
    options.softwareVersion = QStringLiteral(REHAB_VERSION_STRING);
    m_document = std::make_unique<reporting::ReportDocument>(*content, options);
    m_message->hide();
    m_save->setEnabled(true);
    showPages();
}

void ReportDialog::setAffectedSideOverride(std::optional<QString> sideKey) {
    m_affectedSideOverride = std::move(sideKey);
    refresh();
}

void ReportDialog::showPages() {
    while (QLayoutItem* item = m_pagesLayout->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    if (!m_document)
        return;
    const double ratio = devicePixelRatioF();
    for (int i = 0; i < m_document->pageCount(); ++i) {
        QImage image = m_document->pageImage(i, kPreviewDpi * ratio);
        image.setDevicePixelRatio(ratio);
        auto* page = new QLabel(m_pagesWidget);
        page->setObjectName(QStringLiteral("reportPage%1").arg(i + 1));
        page->setPixmap(QPixmap::fromImage(image));
        page->setAccessibleName(tr("Page %1 of %2").arg(i + 1).arg(m_document->pageCount()));
        m_pagesLayout->addWidget(page);
    }
}

bool ReportDialog::saveTo(const QString& filePath) {
    if (!m_document) {
        m_context.showStatus(tr("There is no report to save."));
        return false;
    }
    const Result<void> written = m_document->writePdf(filePath);
    if (!written) {
        const QString message = session::userMessage(written.error());
        m_message->setText(message);
        m_message->show();
        m_context.showStatus(message, 10000);
        return false;
    }
    // A report that leaves the database is an export: logged with its destination.
    if (const Result<void> logged = m_context.patients().logSessionExport(
            m_sessionId,
            QStringLiteral("session %1 report as PDF%2 to %3")
                .arg(m_sessionId)
                .arg(m_pseudonymise->isChecked() ? QStringLiteral(" (pseudonymised)") : QString(),
                     QFileInfo(filePath).absoluteFilePath()));
        !logged) {
        m_context.showError(session::userMessage(logged.error()));
    }
    m_message->hide();
    m_context.showStatus(tr("Report saved to %1").arg(filePath));
    Q_EMIT saved(filePath);
    return true;
}

void ReportDialog::chooseFileAndSave() {
    auto* chooser =
        new QFileDialog(this, tr("Save report as PDF"), QString(), tr("PDF documents (*.pdf)"));
    chooser->setObjectName(QStringLiteral("reportFileDialog"));
    chooser->setAcceptMode(QFileDialog::AcceptSave);
    chooser->setDefaultSuffix(QStringLiteral("pdf"));
    chooser->selectFile(
        m_compareSessionId
            ? QStringLiteral("comparison-%1-%2.pdf").arg(m_sessionId).arg(*m_compareSessionId)
            : QStringLiteral("report-session-%1.pdf").arg(m_sessionId));
    chooser->setAttribute(Qt::WA_DeleteOnClose);
    connect(chooser, &QFileDialog::fileSelected, this, &ReportDialog::saveTo);
    chooser->open();
}

void ReportDialog::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QDialog::changeEvent(event);
}

void ReportDialog::retranslate() {
    setWindowTitle(m_compareSessionId ? tr("Report: comparison of sessions %1 and %2")
                                            .arg(m_sessionId)
                                            .arg(*m_compareSessionId)
                                      : tr("Report: session %1").arg(m_sessionId));
    m_pseudonymise->setText(tr("&Pseudonymise (no name, date of birth or notes)"));
    m_paperLabel->setText(tr("P&aper:"));
    m_save->setText(tr("&Save as PDF..."));
    m_close->setText(tr("&Close"));
    m_paper->setItemText(0, tr("A4"));
    m_paper->setItemText(1, tr("Letter"));
}

} // namespace rehab::ui
