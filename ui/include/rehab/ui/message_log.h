// The status bar's messages of this run, kept so that one that was cut or went by quickly can be
// read again: MessageLog records the last kCapacity messages with the time each was shown, and
// MessageLogDialog lists them, newest first (View > Messages, or the button on the status bar).
#pragma once

#include <QDateTime>
#include <QDialog>
#include <QObject>
#include <QString>
#include <deque>

QT_BEGIN_NAMESPACE
class QLabel;
class QPushButton;
class QTableWidget;
QT_END_NAMESPACE

namespace rehab::ui {

struct LoggedMessage {
    QDateTime shownAt; ///< local time
    QString text;
};

class MessageLog : public QObject {
    Q_OBJECT
public:
    /// Enough for a working day's messages; older ones are dropped first.
    static constexpr std::size_t kCapacity = 200;

    explicit MessageLog(QObject* parent = nullptr);

    /// Records a message shown now. An empty text (the bar cleared) and the same text as the
    /// newest entry (a message shown again) add nothing.
    void add(const QString& text, const QDateTime& shownAt = QDateTime::currentDateTime());
    /// Oldest first.
    const std::deque<LoggedMessage>& messages() const { return m_messages; }
    void clear();

Q_SIGNALS:
    void changed();

private:
    std::deque<LoggedMessage> m_messages;
};

/// The log as a table (time, message), newest first and word-wrapped so that every message reads
/// whole; it follows the log while open.
class MessageLogDialog : public QDialog {
    Q_OBJECT
public:
    explicit MessageLogDialog(MessageLog& log, QWidget* parent = nullptr);

    // Object names the tests find these parts by (findChild); keep them stable:
    // - "messageLogTable" (QTableWidget)
    // - "messageLogClearButton" (QPushButton)

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void fill();

    MessageLog& m_log;
    QLabel* m_intro = nullptr;
    QTableWidget* m_table = nullptr;
    QPushButton* m_clearButton = nullptr;
    QPushButton* m_closeButton = nullptr;
};

} // namespace rehab::ui
