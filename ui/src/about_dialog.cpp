// The About box and the keyboard-shortcut list (see the header).
#include "rehab/ui/about_dialog.h"

#include "rehab_version.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtGlobal>

using namespace Qt::StringLiterals;

namespace rehab::ui {

namespace {

QDialogButtonBox* closeButtons(QDialog* dialog) {
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
    return buttons;
}

} // namespace

AboutDialog::AboutDialog(QWidget* parent)
    : QDialog(parent) {
    setObjectName(u"aboutDialog"_s);
    setModal(false);
    m_text = new QLabel;
    m_text->setObjectName(u"aboutText"_s);
    m_text->setTextFormat(Qt::RichText);
    m_text->setWordWrap(true);
    m_text->setOpenExternalLinks(true);
    m_text->setTextInteractionFlags(Qt::TextBrowserInteraction);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_text);
    layout->addWidget(closeButtons(this));
    retranslate();
}

QString AboutDialog::version() {
    return QString::fromLatin1(REHAB_VERSION_STRING);
}

QString AboutDialog::text() const {
    return m_text->text();
}

void AboutDialog::retranslate() {
    setWindowTitle(tr("About RehabMotion"));
    const QString html =
        u"<h2>RehabMotion %1</h2>"_s.arg(version().toHtmlEscaped()) + u"<p>"_s +
        tr("Joint range of motion with wearable inertial sensors, for physiotherapy.")
            .toHtmlEscaped() +
        u"</p><p><b>"_s +
        tr("RehabMotion is not a certified medical device. Do not base a diagnosis or a treatment "
           "decision on its figures alone.")
            .toHtmlEscaped() +
        u"</b></p><p>"_s +
        tr("Built with Qt %1, running on Qt %2.")
            .arg(QString::fromLatin1(QT_VERSION_STR), QString::fromLatin1(qVersion()))
            .toHtmlEscaped() +
        u"</p><h3>"_s + tr("Licences").toHtmlEscaped() + u"</h3><ul>"_s + u"<li>"_s +
        tr("Qt: GNU Lesser General Public License v3 (LGPL-3.0)").toHtmlEscaped() + u"</li><li>"_s +
        tr("Eigen: Mozilla Public License 2.0 (MPL-2.0)").toHtmlEscaped() + u"</li><li>"_s +
        tr("tl::expected: CC0 1.0 (public domain)").toHtmlEscaped() + u"</li><li>"_s +
        tr("Noto Sans CJK (Chinese text in reports): SIL Open Font License 1.1 (OFL-1.1)")
            .toHtmlEscaped() +
        u"</li><li>"_s +
        tr("DejaVu Sans (Latin text in reports): Bitstream Vera licence with public-domain "
           "changes")
            .toHtmlEscaped() +
        u"</li></ul><h3>"_s + tr("Data and method").toHtmlEscaped() + u"</h3><p>"_s +
        tr("Orientation accuracy was validated on BROAD (CC BY 4.0): D. Laidig, M. Caruso, "
           "A. Cereatti, T. Seel, \"BROAD - A Benchmark for Robust Inertial Orientation "
           "Estimation\", Data 6(7):72, 2021, doi:10.3390/data6070072.")
            .toHtmlEscaped() +
        u"</p><p>"_s +
        tr("The method follows P.-z. Chen, J. Li, M. Luo, N.-h. Zhu, \"Real-Time Human Motion "
           "Capture Driven by a Wireless Sensor Network\", International Journal of Computer "
           "Games Technology, 2015 (CC BY).")
            .toHtmlEscaped() +
        u"</p><p>"_s +
        tr("Data from the built-in simulated sensor suit is always marked as simulated.")
            .toHtmlEscaped() +
        u"</p>"_s;
    m_text->setText(html);
}

void AboutDialog::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QDialog::changeEvent(event);
}

KeyboardShortcutsDialog::KeyboardShortcutsDialog(QList<QAction*> actions, QWidget* parent)
    : QDialog(parent)
    , m_actions(std::move(actions)) {
    setObjectName(u"keyboardShortcutsDialog"_s);
    setModal(false);
    m_table = new QTableWidget(0, 2);
    m_table->setObjectName(u"shortcutTable"_s);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionMode(QAbstractItemView::NoSelection);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_table);
    layout->addWidget(closeButtons(this));
    retranslate();
}

void KeyboardShortcutsDialog::retranslate() {
    setWindowTitle(tr("Keyboard shortcuts"));
    m_table->setHorizontalHeaderLabels({tr("Action"), tr("Shortcut")});
    m_table->setRowCount(0);
    for (QAction* action : m_actions) {
        if (!action || action->shortcut().isEmpty())
            continue;
        const int row = m_table->rowCount();
        m_table->insertRow(row);
        QString name = action->text();
        name.remove(u'&');
        if (name.endsWith(u"..."_s))
            name.chop(3);
        m_table->setItem(row, 0, new QTableWidgetItem(name));
        QStringList keys;
        for (const QKeySequence& key : action->shortcuts())
            keys << key.toString(QKeySequence::NativeText);
        m_table->setItem(row, 1, new QTableWidgetItem(keys.join(u", "_s)));
    }
}

void KeyboardShortcutsDialog::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QDialog::changeEvent(event);
}

} // namespace rehab::ui
