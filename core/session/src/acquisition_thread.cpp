// The acquisition thread's start, stop and hand-over of objects.
#include "rehab/session/acquisition_thread.h"

namespace rehab::session {

AcquisitionThread::AcquisitionThread() {
    m_thread.setObjectName(QStringLiteral("acquisition"));
    m_context = new QObject;
    m_context->moveToThread(&m_thread);
    QObject::connect(&m_thread, &QThread::finished, m_context, &QObject::deleteLater);
    m_thread.start();
}

AcquisitionThread::~AcquisitionThread() {
    m_thread.quit();
    m_thread.wait();
}

void AcquisitionThread::adopt(QObject& object) {
    object.moveToThread(&m_thread);
}

} // namespace rehab::session
