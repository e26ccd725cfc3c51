// The patients: validation, storing and correcting records, the list and the full-text search,
// the deletion that wipes the file of what it freed, and the node setup and protocol remembered
// per patient. Every read of a record and every change is audited in its transaction.
#include "rehab/storage/patient_repository.h"

#include "rehab/motion/body_model.h"
#include "store_context.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <functional>

using namespace Qt::StringLiterals;

namespace rehab::storage {

using detail::failWith;
using detail::kPatientColumns;
using detail::nonNull;
using detail::patientFromRow;
using detail::SqlConnection;
using detail::sqlInteger;
using detail::Transaction;

namespace {

// Search words beyond this many add nothing but cost.
constexpr qsizetype kMaxSearchWords = 8;

/// After a deletion, nothing of the deleted rows may stay readable in the files (issue 18,
/// docs/data-model.md "Deleting a patient"): secure_delete (set on every connection) has zeroed the
/// cells and freed pages as they were written to the WAL; the full-text index still holds the
/// words in its old segments until they are merged ('optimize'); the WAL still holds the frames
/// written before the deletion until a checkpoint copies the file's pages back and truncates it;
/// VACUUM then rewrites the file without free pages; and the migration backups beside the file
/// hold every patient as of their migration, so they go too.
Result<void> wipeDeletedContent(const SqlConnection& connection) {
    const QString what = u"wipe the deleted patient from the database file"_s;
    for (const QString& statement :
         {u"INSERT INTO patients_fts (patients_fts) VALUES ('optimize')"_s,
          u"PRAGMA wal_checkpoint(TRUNCATE)"_s, u"VACUUM"_s,
          u"PRAGMA wal_checkpoint(TRUNCATE)"_s}) {
        Result<QSqlQuery> r = connection.run(what, statement);
        if (!r)
            return tl::unexpected(r.error());
        // A checkpoint that another connection's reader blocked says so in its first column
        // instead of failing: the WAL would keep the old frames.
        if (statement.startsWith(u"PRAGMA wal_checkpoint"_s) && r->next() &&
            r->value(0).toInt() != 0)
            return failWith(u"another program is reading the database; close it and delete "
                            u"again"_s);
    }
    const QFileInfo file(connection.settings().filePath);
    QDir folder = file.absoluteDir();
    const QStringList backups =
        folder.entryList({file.fileName() + u".schema*-backup-*"_s}, QDir::Files | QDir::Hidden);
    for (const QString& backup : backups) {
        if (!folder.remove(backup))
            return failWith(
                u"the migration backup %1 could not be removed"_s.arg(folder.filePath(backup)));
    }
    return {};
}

Result<void> validatePatient(const PatientRecord& patient) {
    const std::vector<PatientProblem> problems = patientProblems(patient);
    if (!problems.empty())
        return failWith(problems.front().message);
    return {};
}

QVariantList patientValues(const PatientRecord& patient) {
    return {patient.clinicId.trimmed(),
            patient.displayName.trimmed(),
            patient.dateOfBirth.isValid() ? QVariant(patient.dateOfBirth.toString(Qt::ISODate))
                                          : QVariant(),
            patient.heightM,
            nonNull(patient.notes),
            sexKey(patient.sex),
            detail::optionalReal(patient.weightKg),
            affectedSideKey(patient.affectedSide),
            nonNull(patient.diagnosis)};
}

/// The words of a search text: letters and digits only, lower case, so that they can be neither
/// FTS5 nor tsquery syntax.
QStringList searchWords(const QString& text) {
    static const QRegularExpression separators(u"[^\\p{L}\\p{N}]+"_s);
    QStringList words = text.toLower().split(separators, Qt::SkipEmptyParts);
    if (words.size() > kMaxSearchWords)
        words.resize(kMaxSearchWords);
    return words;
}

/// "3 patients (ids 1, 4, 9)" for the audit log: internal numbers only, never names.
QString patientIdList(const std::vector<PatientRecord>& patients) {
    constexpr std::size_t kMaxListed = 50;
    QStringList ids;
    for (std::size_t i = 0; i < patients.size() && i < kMaxListed; ++i)
        ids << QString::number(patients[i].id);
    if (patients.size() > kMaxListed)
        ids << u"..."_s;
    return u"%1 patients (ids %2)"_s.arg(patients.size()).arg(ids.join(u", "_s));
}

/// Replaces every row a per-patient table holds for the patient, in one transaction with its
/// audit entry: `insertRows` writes the new rows (given the time of the change). Refuses an
/// unknown patient, changing nothing.
Result<void> replacePatientRows(const SqlConnection& connection, std::int64_t patientId,
                                const QString& table, const QString& what,
                                const std::function<Result<void>(const QString&)>& insertRows,
                                const std::function<Result<void>()>& audit) {
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return r;
    Result<QVariant> exists =
        connection.value(u"look up the patient"_s, u"SELECT id FROM patients WHERE id = ?"_s,
                         {sqlInteger(patientId)});
    if (!exists)
        return tl::unexpected(exists.error());
    if (!exists->isValid())
        return failWith(u"There is no patient with the id %1."_s.arg(patientId));
    if (Result<QSqlQuery> r = connection.run(u"replace the "_s + what,
                                             u"DELETE FROM "_s + table + u" WHERE patient_id = ?"_s,
                                             {sqlInteger(patientId)});
        !r)
        return tl::unexpected(r.error());
    if (Result<void> r = insertRows(detail::utcText(QDateTime::currentDateTimeUtc())); !r)
        return r;
    if (Result<void> r = audit(); !r)
        return r;
    return transaction.commit();
}

} // namespace

Result<std::int64_t> PatientRepository::add(const PatientRecord& patient) {
    if (Result<void> r = validatePatient(patient); !r)
        return tl::unexpected(r.error());
    // Leading and trailing blanks are typing accidents; they must not make "P-17 " a new patient.
    const QString clinicId = patient.clinicId.trimmed();
    const SqlConnection& connection = m_context.connection;
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return tl::unexpected(r.error());

    Result<QVariant> existing = connection.value(
        u"look up the clinic ID"_s, u"SELECT id FROM patients WHERE clinic_id = ?"_s, {clinicId});
    if (!existing)
        return tl::unexpected(existing.error());
    if (existing->isValid())
        return failWith(u"A patient with clinic ID %1 already exists."_s.arg(clinicId));

    QVariantList values = patientValues(patient);
    values.append(detail::utcText(QDateTime::currentDateTimeUtc()));
    Result<std::int64_t> id = connection.insertReturningId(
        u"store the patient"_s,
        u"INSERT INTO patients (clinic_id, display_name, date_of_birth, height_m, notes, sex, "
        u"weight_kg, affected_side, diagnosis, created_at_utc) "
        u"VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"_s,
        values);
    if (!id)
        return tl::unexpected(id.error());
    if (Result<void> r = m_context.audit(u"create"_s, *id, u"patient created"_s); !r)
        return tl::unexpected(r.error());
    if (Result<void> r = transaction.commit(); !r)
        return tl::unexpected(r.error());
    return *id;
}

Result<void> PatientRepository::update(const PatientRecord& patient) {
    if (Result<void> r = validatePatient(patient); !r)
        return r;
    const QString clinicId = patient.clinicId.trimmed();
    const SqlConnection& connection = m_context.connection;
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return r;
    Result<QVariant> existing = connection.value(
        u"look up the clinic ID"_s, u"SELECT id FROM patients WHERE clinic_id = ? AND id <> ?"_s,
        {clinicId, sqlInteger(patient.id)});
    if (!existing)
        return tl::unexpected(existing.error());
    if (existing->isValid())
        return failWith(u"A patient with clinic ID %1 already exists."_s.arg(clinicId));
    QVariantList values = patientValues(patient);
    values.append(sqlInteger(patient.id));
    Result<QSqlQuery> updated = connection.run(
        u"update the patient"_s,
        u"UPDATE patients SET clinic_id = ?, display_name = ?, date_of_birth = ?, height_m = ?, "
        u"notes = ?, sex = ?, weight_kg = ?, affected_side = ?, diagnosis = ? WHERE id = ?"_s,
        values);
    if (!updated)
        return tl::unexpected(updated.error());
    if (updated->numRowsAffected() != 1)
        return failWith(u"There is no patient with the id %1."_s.arg(patient.id));
    if (Result<void> r = m_context.audit(u"update"_s, patient.id, u"patient record changed"_s); !r)
        return r;
    return transaction.commit();
}

Result<std::vector<PatientRecord>> PatientRepository::all() {
    Result<QSqlQuery> query =
        m_context.connection.run(u"read the patients"_s, u"SELECT "_s + kPatientColumns +
                                                             u" FROM patients p ORDER BY p.id"_s);
    if (!query)
        return tl::unexpected(query.error());
    std::vector<PatientRecord> result;
    while (query->next())
        result.push_back(patientFromRow(*query));
    query->finish();
    // The list shows names: a read of patient records like any other.
    if (Result<void> r = m_context.audit(u"view"_s, std::nullopt,
                                         u"list of patients: %1"_s.arg(patientIdList(result)));
        !r)
        return tl::unexpected(r.error());
    return result;
}

std::optional<std::int64_t> PatientRepository::findId(const QString& clinicId) {
    Result<QVariant> id = m_context.connection.value(
        u"look up the clinic ID"_s, u"SELECT id FROM patients WHERE clinic_id = ?"_s,
        {clinicId.trimmed()});
    if (!id || !id->isValid())
        return std::nullopt;
    return id->toLongLong();
}

Result<PatientRecord> PatientRepository::get(std::int64_t id) {
    Result<QSqlQuery> query = m_context.connection.run(
        u"read the patient"_s,
        u"SELECT "_s + kPatientColumns + u" FROM patients p WHERE p.id = ?"_s, {sqlInteger(id)});
    if (!query)
        return tl::unexpected(query.error());
    if (!query->next())
        return failWith(u"There is no patient with the id %1."_s.arg(id));
    PatientRecord record = patientFromRow(*query);
    query->finish();
    if (Result<void> r = m_context.audit(u"view"_s, id, u"patient record"_s); !r)
        return tl::unexpected(r.error());
    return record;
}

Result<std::vector<PatientRecord>> PatientRepository::search(const QString& text) {
    const QStringList words = searchWords(text);
    std::vector<PatientRecord> result;
    if (words.isEmpty())
        return result;
    const SqlConnection& connection = m_context.connection;
    Result<QSqlQuery> query = [&] {
        if (connection.isSqlite()) {
            // Each word as an FTS5 prefix query ("word"*); words are letters and digits only.
            QStringList terms;
            for (const QString& word : words)
                terms << u"\"%1\"*"_s.arg(word);
            return connection.run(u"search the patients"_s,
                                  u"SELECT "_s + kPatientColumns +
                                      u" FROM patients_fts f JOIN patients p ON p.id = f.rowid "
                                      u"WHERE patients_fts MATCH ? ORDER BY f.rank, p.id"_s,
                                  {terms.join(u' ')});
        }
        QStringList terms;
        for (const QString& word : words)
            terms << word + u":*"_s;
        // The expression of the index patients_text_search (schema.cpp).
        const QString document =
            u"to_tsvector('simple', regexp_replace(p.clinic_id || ' ' || p.display_name || ' ' || "
            u"p.diagnosis || ' ' || p.notes, '[[:punct:][:space:]]+', ' ', 'g'))"_s;
        return connection.run(u"search the patients"_s,
                              u"SELECT "_s + kPatientColumns + u" FROM patients p WHERE "_s +
                                  document + u" @@ to_tsquery('simple', ?) ORDER BY ts_rank("_s +
                                  document + u", to_tsquery('simple', ?)) DESC, p.id"_s,
                              {terms.join(u" & "_s), terms.join(u" & "_s)});
    }();
    if (!query)
        return tl::unexpected(query.error());
    while (query->next())
        result.push_back(patientFromRow(*query));
    query->finish();
    // Not the words searched for: they may be a name, and the entry outlives the patient.
    if (Result<void> r = m_context.audit(
            u"search"_s, std::nullopt,
            u"search for %1 words found: %2"_s.arg(words.size()).arg(patientIdList(result)));
        !r)
        return tl::unexpected(r.error());
    return result;
}

Result<DeletionPreview> PatientRepository::deletionPreview(std::int64_t patientId) {
    const SqlConnection& connection = m_context.connection;
    Result<QSqlQuery> patientRow = connection.run(
        u"read the patient"_s, u"SELECT clinic_id, display_name FROM patients WHERE id = ?"_s,
        {sqlInteger(patientId)});
    if (!patientRow)
        return tl::unexpected(patientRow.error());
    if (!patientRow->next())
        return failWith(u"There is no patient with the id %1."_s.arg(patientId));
    DeletionPreview preview;
    preview.patientId = patientId;
    preview.clinicId = patientRow->value(0).toString();
    preview.displayName = patientRow->value(1).toString();
    patientRow->finish();
    Result<QSqlQuery> counts = connection.run(
        u"count the patient's data"_s,
        u"SELECT (SELECT count(*) FROM sessions WHERE patient_id = ?), "
        u"(SELECT count(*) FROM sample_chunks c JOIN sessions s ON s.id = c.session_id "
        u" WHERE s.patient_id = ?), "
        u"(SELECT coalesce(sum(c.sample_count), 0) FROM sample_chunks c JOIN sessions s "
        u" ON s.id = c.session_id WHERE s.patient_id = ?), "
        u"(SELECT count(*) FROM angle_chunks c JOIN sessions s ON s.id = c.session_id "
        u" WHERE s.patient_id = ?), "
        u"(SELECT count(*) FROM markers m JOIN sessions s ON s.id = m.session_id "
        u" WHERE s.patient_id = ?)"_s,
        {sqlInteger(patientId), sqlInteger(patientId), sqlInteger(patientId), sqlInteger(patientId),
         sqlInteger(patientId)});
    if (!counts)
        return tl::unexpected(counts.error());
    if (counts->next()) {
        preview.sessionCount = counts->value(0).toLongLong();
        preview.sampleChunkCount = counts->value(1).toLongLong();
        preview.sampleCount = counts->value(2).toLongLong();
        preview.angleChunkCount = counts->value(3).toLongLong();
        preview.markerCount = counts->value(4).toLongLong();
    }
    return preview;
}

Result<DeletionPreview> PatientRepository::remove(std::int64_t patientId) {
    const SqlConnection& connection = m_context.connection;
    Transaction transaction(connection);
    if (Result<void> r = transaction.begin(true); !r)
        return tl::unexpected(r.error());
    Result<DeletionPreview> preview = deletionPreview(patientId);
    if (!preview)
        return preview;
    if (Result<void> r =
            m_context.audit(u"delete"_s, patientId,
                            u"patient deleted with %1 sessions, %2 raw samples, %3 markers"_s
                                .arg(preview->sessionCount)
                                .arg(preview->sampleCount)
                                .arg(preview->markerCount));
        !r)
        return tl::unexpected(r.error());
    // Foreign keys cascade to sessions, their setup, chunks, gaps, markers and summaries.
    if (Result<QSqlQuery> r =
            connection.run(u"delete the patient"_s, u"DELETE FROM patients WHERE id = ?"_s,
                           {sqlInteger(patientId)});
        !r)
        return tl::unexpected(r.error());
    // The audit log keeps what was done, when and by whom, and the patient's internal number; the
    // clinic id was never in its entries (schema 6), only joined while the patient exists.
    if (Result<void> r = transaction.commit(); !r)
        return tl::unexpected(r.error());
    if (connection.isSqlite()) {
        if (Result<void> r = wipeDeletedContent(connection); !r) {
            return failWith(u"The patient %1 was deleted, but the database file could not be "
                            u"wiped of what the deletion freed: %2"_s.arg(
                                preview->clinicId, QString::fromStdString(r.error().message)));
        }
    }
    return preview;
}

Result<void> PatientRepository::setNodeSetup(std::int64_t patientId,
                                             const std::vector<NodeSetupEntry>& setup) {
    QStringList keys;
    for (const NodeSetupEntry& entry : setup) {
        const QString key = entry.nodeKey.trimmed();
        if (key.isEmpty())
            return failWith(u"Every node of a setup needs its key."_s);
        if (keys.contains(key))
            return failWith(u"Node %1 is listed twice in the setup."_s.arg(key));
        if (!motion::segmentFromName(entry.segment.toStdString()))
            return failWith(u"\"%1\" is not a body segment."_s.arg(entry.segment));
        keys << key;
    }
    const SqlConnection& connection = m_context.connection;
    return replacePatientRows(
        connection, patientId, u"patient_node_setups"_s, u"node setup"_s,
        [&](const QString& now) -> Result<void> {
            for (const NodeSetupEntry& entry : setup) {
                if (Result<QSqlQuery> r = connection.run(
                        u"store the node setup"_s,
                        u"INSERT INTO patient_node_setups (patient_id, node_key, node_id, "
                        u"segment, updated_at_utc) VALUES (?, ?, ?, ?, ?)"_s,
                        {sqlInteger(patientId), entry.nodeKey.trimmed(), sqlInteger(entry.nodeId),
                         entry.segment, now});
                    !r)
                    return tl::unexpected(r.error());
            }
            return {};
        },
        [&] { return m_context.audit(u"update"_s, patientId, u"node setup changed"_s); });
}

Result<std::vector<NodeSetupEntry>> PatientRepository::nodeSetup(std::int64_t patientId) {
    Result<QSqlQuery> query = m_context.connection.run(
        u"read the node setup"_s,
        u"SELECT node_id, node_key, segment FROM patient_node_setups WHERE patient_id = ? "
        u"ORDER BY node_id, node_key"_s,
        {sqlInteger(patientId)});
    if (!query)
        return tl::unexpected(query.error());
    std::vector<NodeSetupEntry> setup;
    while (query->next()) {
        NodeSetupEntry entry;
        entry.nodeId = static_cast<motion::NodeId>(query->value(0).toInt());
        entry.nodeKey = query->value(1).toString();
        entry.segment = query->value(2).toString();
        setup.push_back(std::move(entry));
    }
    return setup;
}

Result<void> PatientRepository::setProtocol(std::int64_t patientId, const QStringList& movements) {
    QStringList keys;
    for (const QString& movement : movements) {
        const QString key = movement.trimmed();
        if (key.isEmpty())
            return failWith(u"Every step of a protocol needs its movement."_s);
        if (keys.contains(key))
            return failWith(u"The movement %1 is listed twice in the protocol."_s.arg(key));
        keys << key;
    }
    const SqlConnection& connection = m_context.connection;
    return replacePatientRows(
        connection, patientId, u"patient_protocols"_s, u"protocol"_s,
        [&](const QString& now) -> Result<void> {
            for (qsizetype i = 0; i < keys.size(); ++i) {
                if (Result<QSqlQuery> r = connection.run(
                        u"store the protocol"_s,
                        u"INSERT INTO patient_protocols (patient_id, step_index, movement, "
                        u"updated_at_utc) VALUES (?, ?, ?, ?)"_s,
                        {sqlInteger(patientId), sqlInteger(static_cast<std::int64_t>(i)), keys[i],
                         now});
                    !r)
                    return tl::unexpected(r.error());
            }
            return {};
        },
        [&] { return m_context.audit(u"update"_s, patientId, u"recording protocol changed"_s); });
}

Result<QStringList> PatientRepository::protocol(std::int64_t patientId) {
    Result<QSqlQuery> query = m_context.connection.run(
        u"read the protocol"_s,
        u"SELECT movement FROM patient_protocols WHERE patient_id = ? ORDER BY step_index"_s,
        {sqlInteger(patientId)});
    if (!query)
        return tl::unexpected(query.error());
    QStringList movements;
    while (query->next())
        movements << query->value(0).toString();
    return movements;
}

} // namespace rehab::storage
