// A dialog whose one long job (importing a recording, exporting a session) runs on a thread of its
// own, so that the window and the capture carry on meanwhile. The job's result comes back to the
// dialog's thread through a queued call. Closing the dialog while the job runs hides it at once; it
// closes for good (and is deleted, with Qt::WA_DeleteOnClose) when the job has ended, so a file or
// a session is never left half-written, and the window never waits for it.
#pragma once

#include <QDialog>
#include <QMetaObject>
#include <QPointer>
#include <functional>
#include <memory>

class QCloseEvent;
class QThread;

namespace rehab::ui {

class BackgroundJobDialog : public QDialog {
    Q_OBJECT
public:
    using QDialog::QDialog;
    /// Waits for a running job: it finishes what it writes.
    ~BackgroundJobDialog() override;

    bool isJobRunning() const { return m_thread != nullptr; }

protected:
    /// Runs `job` on a thread of its own (it must not touch this dialog or the UI's database
    /// connection), then `done` with its result on the dialog's thread. One job at a time: false,
    /// and nothing started, while one runs.
    template <typename R>
    bool startJob(std::function<R()> job, std::function<void(const R&)> done);
    /// True when the dialog was closed while the job ran: `done` then reports elsewhere (the
    /// status bar, an error message), since the dialog is no longer on screen.
    bool closedDuringJob() const { return m_closeWhenDone; }
    void closeEvent(QCloseEvent* event) override;

private:
    void startThread(std::function<void()> work);
    void joinThread();
    void closeIfAsked();

    QThread* m_thread = nullptr;
    bool m_closeWhenDone = false;
};

template <typename R>
bool BackgroundJobDialog::startJob(std::function<R()> job, std::function<void(const R&)> done) {
    if (m_thread != nullptr) {
        return false;
    }
    QPointer<BackgroundJobDialog> self(this);
    startThread([self, job = std::move(job), done = std::move(done)] {
        auto result = std::make_shared<const R>(job());
        // The dialog waits for this thread before it goes away, so `self` is alive while the call
        // is queued; QPointer covers the rest.
        QMetaObject::invokeMethod(
            self.data(),
            [self, result, done] {
                if (self) {
                    self->joinThread();
                    done(*result);
                    self->closeIfAsked();
                }
            },
            Qt::QueuedConnection);
    });
    return true;
}

} // namespace rehab::ui
