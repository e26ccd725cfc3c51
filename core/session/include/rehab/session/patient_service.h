// The patients and their sessions as the UI reaches them: the patient list and search, one
// patient's record, creating, correcting and deleting patients, correcting and deleting sessions,
// a patient's remembered protocol and node setup, and the audit entries of a patient.
//
// Single-row reads and writes are synchronous (a few milliseconds on the window's connection).
// Reading all of a patient's sessions with their setups and summaries can take longer than a
// frame for a patient with many sessions: sessionsOf() runs on the service's worker thread, on a
// database connection of its own (storage connections belong to the thread that opened them),
// and delivers the result on the asking object's thread.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/session/database_connection.h"
#include "rehab/session/records.h"
#include "rehab/session/report_data.h"

#include <QObject>
#include <QPointer>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

QT_BEGIN_NAMESPACE
class QThread;
QT_END_NAMESPACE

namespace rehab::storage {
class Database;
}

namespace rehab::session {

class PatientService : public QObject {
    Q_OBJECT
public:
    /// `database` is the window's connection (this thread's); it must outlive the service. The
    /// worker thread opens its own connection with the same settings when it is first needed.
    explicit PatientService(storage::Database& database, QObject* parent = nullptr);
    /// Waits for the worker's job in progress; results not yet delivered are dropped.
    ~PatientService() override;

    /// Who the audit entries name (the window's clinician).
    QString clinician() const;
    /// Sets who the audit entries name, on the window's connection and on every job's.
    void setClinician(const QString& clinician);
    /// The SQLite file, or the description of the PostgreSQL connection.
    QString databaseLocation() const;
    /// Sessions the opening of the database found left "recording" by a writer that no longer
    /// ran, and completed with what was stored.
    std::vector<std::int64_t> recoveredSessionIds() const;
    /// For a long job (an import, an export) on a thread of its own: the window's connection
    /// settings and clinician.
    JobConnection jobConnection() const;

    // Patients -------------------------------------------------------------------------------
    /// Every patient, or those whose name or clinic id matches the words of `search`.
    Result<std::vector<PatientRecord>> patients(const QString& search = {}) const;
    Result<PatientRecord> patient(std::int64_t patientId) const;
    /// The id of the patient with this clinic id (reads nobody else's record).
    std::optional<std::int64_t> findId(const QString& clinicId) const;
    Result<std::int64_t> add(const PatientRecord& patient) const;
    Result<void> update(const PatientRecord& patient) const;
    /// What deleting the patient would delete (sessions, samples, markers).
    Result<DeletionPreview> deletionPreview(std::int64_t patientId) const;
    /// Deletes the patient with everything stored of them (audited without their clinic id).
    Result<DeletionPreview> remove(std::int64_t patientId) const;
    /// The patient's audit entries, newest first.
    Result<std::vector<AuditEntry>> auditEntries(std::int64_t patientId) const;
    /// The movements of the protocol remembered for the patient (empty when none).
    Result<QStringList> protocol(std::int64_t patientId) const;
    Result<void> setProtocol(std::int64_t patientId, const QStringList& movements) const;
    /// The node setup remembered for the patient (empty when none).
    Result<std::vector<NodeSetupEntry>> nodeSetup(std::int64_t patientId) const;
    Result<void> setNodeSetup(std::int64_t patientId,
                              const std::vector<NodeSetupEntry>& setup) const;

    // Sessions -------------------------------------------------------------------------------
    using SessionsResult = Result<std::vector<SessionRecord>>;
    /// The patient's sessions, newest first, with setup and summaries, read on the worker thread;
    /// `done` runs on `receiver`'s thread (not at all once `receiver` is gone or the service is
    /// destroyed). Requests are served in the order they were made.
    void sessionsOf(std::int64_t patientId, QObject* receiver,
                    std::function<void(const SessionsResult&)> done);

    /// A job for the worker thread: it is given the worker's connection (acting for the window's
    /// clinician at the time the job was posted), or why that could not be opened, and returns
    /// what to run on the asking thread with its result.
    using WorkerJob = std::function<std::function<void()>(Result<storage::Database*> connection)>;
    /// Runs `job` on the worker thread and what it returns on `receiver`'s thread (not at all once
    /// `receiver` is gone or the service is destroyed). Jobs run in the order they were posted.
    /// For the reads that can take longer than a frame: sessionsOf() and ComparisonQueries'
    /// curves and trend.
    void runOnWorker(QObject* receiver, WorkerJob job);
    /// runOnWorker() for a read with a result: `read` runs on the worker's connection (not at all
    /// when that cannot be opened: `done` then gets why), `done` on `receiver`'s thread.
    template <class T>
    void readOnWorker(QObject* receiver, std::function<Result<T>(storage::Database&)> read,
                      std::function<void(const Result<T>&)> done) {
        runOnWorker(
            receiver,
            [read = std::move(read),
             done = std::move(done)](Result<storage::Database*> database) -> std::function<void()> {
                auto result = std::make_shared<const Result<T>>(
                    database ? read(**database) : Result<T>(tl::unexpected(database.error())));
                return [result, done] {
                    done(*result);
                };
            });
    }
    /// One session with setup and summaries (synchronous: one row).
    Result<SessionRecord> session(std::int64_t sessionId) const;
    /// Corrects what the clinician said about a session (audited); the measurement stays.
    Result<void> updateSessionDetails(std::int64_t sessionId, SessionKind kind,
                                      const QString& exercise, const QString& notes) const;
    /// Deletes one session (audited); refused while it is being recorded.
    Result<void> removeSession(std::int64_t sessionId) const;
    /// The content of a session's (or a comparison's) PDF report (synchronous: the summaries and
    /// the curves' points of one or two sessions).
    Result<reporting::ReportContent> reportContent(const ReportRequest& request) const;
    /// Records in the audit log that the session left the database (`description`: what was
    /// written where, e.g. a PDF report to a path).
    Result<void> logSessionExport(std::int64_t sessionId, const QString& description) const;

private:
    class Worker;
    storage::Database& m_database;
    QThread* m_thread = nullptr;
    Worker* m_worker = nullptr; ///< lives on m_thread
};

} // namespace rehab::session
