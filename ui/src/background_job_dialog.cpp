// The dialog with a background job (see the header).
#include "rehab/ui/background_job_dialog.h"

#include <QCloseEvent>
#include <QThread>

namespace rehab::ui {

BackgroundJobDialog::~BackgroundJobDialog() {
    if (m_thread != nullptr) {
        m_thread->wait();
        delete m_thread;
    }
}

void BackgroundJobDialog::closeEvent(QCloseEvent* event) {
    if (m_thread != nullptr) {
        hide();
        m_closeWhenDone = true;
        event->ignore();
        return;
    }
    QDialog::closeEvent(event);
}

void BackgroundJobDialog::startThread(std::function<void()> work) {
    m_thread = QThread::create(std::move(work));
    m_thread->setObjectName(QStringLiteral("dialog-job"));
    m_thread->start();
}

void BackgroundJobDialog::joinThread() {
    m_thread->wait();
    delete m_thread;
    m_thread = nullptr;
}

void BackgroundJobDialog::closeIfAsked() {
    if (m_closeWhenDone) {
        close();
    }
}

} // namespace rehab::ui
