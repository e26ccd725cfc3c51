// The patients and their sessions for the UI (patient_service.h).
#include "rehab/session/patient_service.h"

#include "rehab/storage/database.h"

#include <QMetaObject>
#include <QThread>
#include <utility>

namespace rehab::session {

/// Owns the worker thread's own connection, opened on the thread at its first job and closed
/// there when the thread ends.
class PatientService::Worker : public QObject {
public:
    explicit Worker(storage::ConnectionSettings settings)
        : m_settings(std::move(settings)) {}

    /// The worker's connection acting for `clinician`, or why it cannot be opened (then tried
    /// again at the next job).
    Result<storage::Database*> connection(const QString& clinician) {
        if (!m_database) {
            auto opened = storage::Database::open(m_settings);
            if (!opened) {
                return tl::unexpected(opened.error());
            }
            m_database = std::move(*opened);
        }
        m_database->setClinician(clinician);
        return m_database.get();
    }

private:
    storage::ConnectionSettings m_settings;
    std::unique_ptr<storage::Database> m_database;
};

PatientService::PatientService(storage::Database& database, QObject* parent)
    : QObject(parent)
    , m_database(database)
    , m_thread(new QThread(this))
    , m_worker(new Worker(database.settings())) {
    m_thread->setObjectName(QStringLiteral("patient-service"));
    m_worker->moveToThread(m_thread);
    // The worker and its connection are destroyed on the worker thread, as QtSql wants.
    connect(m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    m_thread->start();
}

PatientService::~PatientService() {
    m_thread->quit();
    m_thread->wait();
}

QString PatientService::clinician() const {
    return m_database.clinician();
}

void PatientService::setClinician(const QString& clinician) {
    m_database.setClinician(clinician);
}

QString PatientService::databaseLocation() const {
    return m_database.filePath();
}

std::vector<std::int64_t> PatientService::recoveredSessionIds() const {
    return m_database.recoveredSessionIds();
}

JobConnection PatientService::jobConnection() const {
    return {m_database.settings(), m_database.clinician()};
}

Result<std::vector<PatientRecord>> PatientService::patients(const QString& search) const {
    const QString text = search.trimmed();
    // An empty search shows everyone; the store's search finds nobody for no words.
    return text.isEmpty() ? m_database.patients().all() : m_database.patients().search(text);
}

Result<PatientRecord> PatientService::patient(std::int64_t patientId) const {
    return m_database.patients().get(patientId);
}

std::optional<std::int64_t> PatientService::findId(const QString& clinicId) const {
    return m_database.patients().findId(clinicId);
}

Result<std::int64_t> PatientService::add(const PatientRecord& patient) const {
    return m_database.patients().add(patient);
}

Result<void> PatientService::update(const PatientRecord& patient) const {
    return m_database.patients().update(patient);
}

Result<DeletionPreview> PatientService::deletionPreview(std::int64_t patientId) const {
    return m_database.patients().deletionPreview(patientId);
}

Result<DeletionPreview> PatientService::remove(std::int64_t patientId) const {
    return m_database.patients().remove(patientId);
}

Result<std::vector<AuditEntry>> PatientService::auditEntries(std::int64_t patientId) const {
    return m_database.audit().entries(patientId);
}

Result<QStringList> PatientService::protocol(std::int64_t patientId) const {
    return m_database.patients().protocol(patientId);
}

Result<void> PatientService::setProtocol(std::int64_t patientId,
                                         const QStringList& movements) const {
    return m_database.patients().setProtocol(patientId, movements);
}

Result<std::vector<NodeSetupEntry>> PatientService::nodeSetup(std::int64_t patientId) const {
    return m_database.patients().nodeSetup(patientId);
}

Result<void> PatientService::setNodeSetup(std::int64_t patientId,
                                          const std::vector<NodeSetupEntry>& setup) const {
    return m_database.patients().setNodeSetup(patientId, setup);
}

void PatientService::runOnWorker(QObject* receiver, WorkerJob job) {
    // Run on the worker thread, handed back through this service (on the asking thread), which
    // drops it when the receiver has gone meanwhile. A result posted to a service being destroyed
    // is discarded with the service's pending events.
    QPointer<QObject> target(receiver);
    PatientService* service = this;
    Worker* worker = m_worker;
    const QString clinician = m_database.clinician();
    QMetaObject::invokeMethod(
        m_worker,
        [service, worker, target, clinician, job = std::move(job)] {
            std::function<void()> deliver = job(worker->connection(clinician));
            QMetaObject::invokeMethod(
                service,
                [target, deliver = std::move(deliver)] {
                    if (target && deliver) {
                        deliver();
                    }
                },
                Qt::QueuedConnection);
        },
        Qt::QueuedConnection);
}

void PatientService::sessionsOf(std::int64_t patientId, QObject* receiver,
                                std::function<void(const SessionsResult&)> done) {
    readOnWorker<std::vector<SessionRecord>>(
        receiver,
        [patientId](storage::Database& database) {
            return database.sessions().ofPatient(patientId);
        },
        std::move(done));
}

Result<SessionRecord> PatientService::session(std::int64_t sessionId) const {
    return m_database.sessions().get(sessionId);
}

Result<void> PatientService::updateSessionDetails(std::int64_t sessionId, SessionKind kind,
                                                  const QString& exercise,
                                                  const QString& notes) const {
    return m_database.sessions().updateDetails(sessionId, kind, exercise, notes);
}

Result<void> PatientService::removeSession(std::int64_t sessionId) const {
    return m_database.sessions().remove(sessionId);
}

Result<reporting::ReportContent> PatientService::reportContent(const ReportRequest& request) const {
    return assembleReportContent(m_database, request);
}

Result<void> PatientService::logSessionExport(std::int64_t sessionId,
                                              const QString& description) const {
    return m_database.audit().logForSession(QStringLiteral("export"), sessionId, description);
}

} // namespace rehab::session
