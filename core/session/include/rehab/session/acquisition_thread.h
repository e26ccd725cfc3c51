// The session's acquisition thread: one event loop on which the sensor source lives with every
// object it makes (Bluetooth discovery agent, LE controllers and services, the simulated suit's
// engine and timer, the replay's timer), so that decoding, reassembly and time alignment never
// wait for the UI thread. Calls into the source go through run() (or a queued invocation).
#pragma once

#include <QObject>
#include <QThread>
#include <utility>

namespace rehab::session {

class AcquisitionThread {
public:
    /// Starts the thread at once.
    AcquisitionThread();
    /// Stops the thread; whatever still lives on it must have been deleted (run()) before.
    ~AcquisitionThread();
    AcquisitionThread(const AcquisitionThread&) = delete;
    AcquisitionThread& operator=(const AcquisitionThread&) = delete;

    /// Moves `object` (which must have no parent and live on the calling thread) and its children
    /// onto the acquisition thread.
    void adopt(QObject& object);
    /// Runs `work` on the acquisition thread and waits for it (directly when called from it). The
    /// acquisition thread never waits for another thread, so this cannot deadlock.
    template <typename Work>
    void run(Work&& work) {
        if (QThread::currentThread() == &m_thread) {
            std::forward<Work>(work)();
            return;
        }
        QMetaObject::invokeMethod(m_context, std::forward<Work>(work),
                                  Qt::BlockingQueuedConnection);
    }
    QThread& thread() { return m_thread; }

private:
    QThread m_thread;
    QObject* m_context = nullptr; ///< lives on m_thread; the receiver of run()'s calls
};

} // namespace rehab::session
