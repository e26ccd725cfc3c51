// The status bar's message log and its dialog (see the header).
#include "rehab/ui/message_log.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace rehab::ui {

MessageLog::MessageLog(QObject* parent)
    : QObject(parent) {}

void MessageLog::add(const QString& text, const QDateTime& shownAt) {
    const QString trimmed = text.trimmed();
    if (trimmed.isEmpty() || (!m_messages.empty() && m_messages.back().text == trimmed)) {
        return;
    }
    m_messages.push_back({shownAt, trimmed});
    while (m_messages.size() > kCapacity) {
        m_messages.pop_front();
    }
    Q_EMIT changed();
}

void MessageLog::clear() {
    m_messages.clear();
    Q_EMIT changed();
}

MessageLogDialog::MessageLogDialog(MessageLog& log, QWidget* parent)
    : QDialog(parent)
    , m_log(log) {
    setObjectName(QStringLiteral("messageLogDialog"));
    m_intro = new QLabel(this);
    m_intro->setWordWrap(true);
    m_table = new QTableWidget(0, 2, this);
    m_table->setObjectName(QStringLiteral("messageLogTable"));
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setWordWrap(true);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_clearButton = new QPushButton(this);
    m_clearButton->setObjectName(QStringLiteral("messageLogClearButton"));
    m_closeButton = new QPushButton(this);
    connect(m_clearButton, &QPushButton::clicked, &m_log, &MessageLog::clear);
    connect(m_closeButton, &QPushButton::clicked, this, &QDialog::close);
    connect(&m_log, &MessageLog::changed, this, &MessageLogDialog::fill);

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_clearButton);
    buttons->addStretch(1);
    buttons->addWidget(m_closeButton);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_intro);
    layout->addWidget(m_table, 1);
    layout->addLayout(buttons);
    resize(640, 360);
    retranslate();
}

void MessageLogDialog::retranslate() {
    setWindowTitle(tr("Messages"));
    m_intro->setText(tr("The status bar's messages since the program started, newest first (the "
                        "last %1).")
                         .arg(MessageLog::kCapacity));
    m_table->setHorizontalHeaderLabels({tr("Time"), tr("Message")});
    m_clearButton->setText(tr("Clear"));
    m_clearButton->setToolTip(tr("Forget the messages listed (they are not stored anywhere)"));
    m_closeButton->setText(tr("Close"));
    fill();
}

void MessageLogDialog::fill() {
    const auto& messages = m_log.messages();
    m_table->setRowCount(static_cast<int>(messages.size()));
    int row = 0;
    for (auto it = messages.rbegin(); it != messages.rend(); ++it, ++row) {
        auto* time = new QTableWidgetItem(it->shownAt.toString(QStringLiteral("HH:mm:ss")));
        time->setToolTip(QLocale().toString(it->shownAt, QLocale::LongFormat));
        m_table->setItem(row, 0, time);
        auto* text = new QTableWidgetItem(it->text);
        text->setToolTip(it->text);
        m_table->setItem(row, 1, text);
    }
    m_table->resizeColumnToContents(0);
    m_table->resizeRowsToContents();
}

void MessageLogDialog::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QDialog::changeEvent(event);
}

} // namespace rehab::ui
