// The audit trail (issue 18, item 5) on SQLite and on a real PostgreSQL server: the log refuses
// UPDATE and DELETE, every entry is chained by SHA-256 exactly as docs/data-model.md ("Audit log")
// defines it, `AuditLog::verifyChain` names the first entry edited or removed behind the triggers'
// back, PostgreSQL takes the time and chain from the server, schema 5 entries are chained by the
// migration, and the reads, searches and sessions a clinician causes are logged.
//
// The truth of every hash is recomputed here from the documented canonical form, written out in
// this file (expectedHash), never by calling the library's own hashing.
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"
#include "test_backends.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QSettings>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <gtest/gtest.h>
#include <unistd.h>
#include <vector>

using namespace Qt::StringLiterals;

namespace {

using namespace rehab::storage;
using rehab::storage::testing::rawValue;
using rehab::storage::testing::runRawSql;
using rehab::storage::testing::TestDatabase;

const QString kGenesis = QString(64, u'0');

/// docs/data-model.md, "Audit log": a line feed, the UTF-8 byte length in decimal, a colon, the
/// text.
QByteArray field(const QString& value) {
    const QByteArray utf8 = value.toUtf8();
    return QByteArray("\n") + QByteArray::number(utf8.size()) + QByteArray(":") + utf8;
}

struct RawRow {
    qint64 id = 0;
    QString atUtc;
    QString clinician;
    QString action;
    QString patientId; ///< decimal, empty for NULL
    QString detail;
    QString prevHash;
    QString rowHash;
};

QString expectedHash(const QString& prevHash, const RawRow& row) {
    const QByteArray input = prevHash.toUtf8() + QByteArray("rehabmotion-audit-1") +
                             field(QString::number(row.id)) + field(row.atUtc) +
                             field(row.clinician) + field(row.action) + field(row.patientId) +
                             field(row.detail);
    return QString::fromLatin1(QCryptographicHash::hash(input, QCryptographicHash::Sha256).toHex());
}

/// A connection of the test's own, behind the library's back; returns the error text ("" when the
/// statement ran) instead of failing the test, for statements that are meant to be refused.
QString rawError(const ConnectionSettings& settings, const QString& sql,
                 const QString& password = {}) {
    static int number = 0;
    const QString name = u"audit-raw-%1"_s.arg(++number);
    QString error;
    {
        QSqlDatabase db = rehab::storage::testing::addRawConnection(settings, name);
        if (!password.isEmpty())
            db.setPassword(password);
        if (!db.open()) {
            error = u"open: "_s + db.lastError().text();
        } else {
            QSqlQuery query(db);
            if (!query.exec(sql))
                error = query.lastError().text();
        }
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return error;
}

std::vector<RawRow> rawRows(const ConnectionSettings& settings) {
    std::vector<RawRow> rows;
    const QString name = u"audit-rows"_s;
    {
        QSqlDatabase db = rehab::storage::testing::addRawConnection(settings, name);
        EXPECT_TRUE(db.open()) << db.lastError().text().toStdString();
        QSqlQuery query(db);
        EXPECT_TRUE(query.exec(u"SELECT id, at_utc, clinician, action, patient_id, detail, "
                               u"prev_hash, row_hash FROM audit_log ORDER BY id"_s))
            << query.lastError().text().toStdString();
        while (query.next()) {
            RawRow row;
            row.id = query.value(0).toLongLong();
            row.atUtc = query.value(1).toString();
            row.clinician = query.value(2).toString();
            row.action = query.value(3).toString();
            row.patientId = query.value(4).isNull() ? QString() : query.value(4).toString();
            row.detail = query.value(5).toString();
            row.prevHash = query.value(6).toString();
            row.rowHash = query.value(7).toString();
            rows.push_back(row);
        }
        query.finish();
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return rows;
}

/// Checks every stored hash against the documented form; returns the first id that differs.
std::optional<qint64> firstMismatch(const std::vector<RawRow>& rows) {
    QString prev = kGenesis;
    for (const RawRow& row : rows) {
        if (row.prevHash != prev || row.rowHash != expectedHash(prev, row))
            return row.id;
        prev = row.rowHash;
    }
    return std::nullopt;
}

class AuditTrailTest : public ::testing::TestWithParam<Backend> {
protected:
    void SetUp() override {
        m_database = std::make_unique<TestDatabase>(GetParam());
        if (const auto error = m_database->create())
            FAIL() << "No " << rehab::storage::testing::backendName(GetParam())
                   << " database for this test: " << *error;
        open();
    }

    void open() {
        m_db.reset();
        auto db = Database::open(settings());
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_db = std::move(*db);
        // Unicode, a line feed and the canonical form's own separators: the length prefix must
        // keep the form unambiguous.
        m_db->setClinician(u"Dr. Ölçü 中文\n3:x"_s);
    }

    const ConnectionSettings& settings() const { return m_database->settings(); }
    bool isSqlite() const { return GetParam() == Backend::Sqlite; }

    std::int64_t addPatient(const QString& clinicId, const QString& name) {
        PatientRecord p;
        p.clinicId = clinicId;
        p.displayName = name;
        p.heightM = 1.7;
        auto id = m_db->patients().add(p);
        EXPECT_TRUE(id.has_value()) << id.error().message;
        return id.value_or(0);
    }

    /// A handful of entries of different kinds.
    void writeSomeEntries() {
        const std::int64_t a = addPatient(u"P-A1"_s, u"Anna Audit"_s);
        addPatient(u"P-B2"_s, u"Bert Audit"_s);
        ASSERT_TRUE(m_db->patients().get(a).has_value());
        ASSERT_TRUE(m_db->patients().all().has_value());
        ASSERT_TRUE(m_db->patients().search(u"Audit"_s).has_value());
    }

    std::unique_ptr<TestDatabase> m_database;
    std::unique_ptr<Database> m_db;
};

TEST_P(AuditTrailTest, EveryEntryIsChainedByTheDocumentedCanonicalForm) {
    writeSomeEntries();
    const std::vector<RawRow> rows = rawRows(settings());
    ASSERT_GE(rows.size(), 5u);
    EXPECT_EQ(rows.front().prevHash, kGenesis);
    EXPECT_EQ(firstMismatch(rows), std::nullopt);
    // Ids are consecutive: the chain's order is the ids' order.
    for (std::size_t i = 1; i < rows.size(); ++i)
        EXPECT_EQ(rows[i].id, rows[i - 1].id + 1);
    EXPECT_EQ(rows.front().clinician, u"Dr. Ölçü 中文\n3:x"_s);

    auto verified = m_db->audit().verifyChain();
    ASSERT_TRUE(verified.has_value()) << verified.error().message;
    EXPECT_TRUE(verified->intact()) << verified->problem.toStdString();
    EXPECT_EQ(verified->rowCount, static_cast<std::int64_t>(rows.size()));
}

TEST_P(AuditTrailTest, UpdateAndDeleteAreRefusedWithAClearMessage) {
    writeSomeEntries();
    const std::vector<RawRow> before = rawRows(settings());
    const QString update = rawError(settings(), u"UPDATE audit_log SET clinician = 'Mallory'"_s);
    EXPECT_TRUE(update.contains(u"append-only"_s)) << update.toStdString();
    const QString remove = rawError(settings(), u"DELETE FROM audit_log"_s);
    EXPECT_TRUE(remove.contains(u"append-only"_s)) << remove.toStdString();
    if (!isSqlite()) {
        const QString truncate = rawError(settings(), u"TRUNCATE audit_log"_s);
        EXPECT_TRUE(truncate.contains(u"append-only"_s)) << truncate.toStdString();
    }
    const std::vector<RawRow> after = rawRows(settings());
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t i = 0; i < after.size(); ++i) {
        EXPECT_EQ(after[i].clinician, before[i].clinician);
        EXPECT_EQ(after[i].rowHash, before[i].rowHash);
    }
}

TEST_P(AuditTrailTest, AnEntryEditedBehindTheTriggersBackIsTheOneVerifyNames) {
    writeSomeEntries();
    std::vector<RawRow> rows = rawRows(settings());
    ASSERT_GE(rows.size(), 5u);
    const qint64 target = rows[2].id;
    ASSERT_TRUE(runRawSql(
        settings(),
        {isSqlite() ? u"DROP TRIGGER audit_log_no_update"_s
                    : u"DROP TRIGGER audit_log_refuse ON audit_log"_s,
         u"UPDATE audit_log SET detail = 'nothing happened' WHERE id = %1"_s.arg(target)}));

    // The truth: the documented form of the edited row no longer gives its stored hash.
    rows = rawRows(settings());
    EXPECT_EQ(firstMismatch(rows), target);
    EXPECT_NE(expectedHash(rows[2].prevHash, rows[2]), rows[2].rowHash);

    auto verified = m_db->audit().verifyChain();
    ASSERT_TRUE(verified.has_value()) << verified.error().message;
    EXPECT_FALSE(verified->intact());
    EXPECT_EQ(verified->firstBrokenId, target);
    EXPECT_TRUE(verified->problem.contains(u"changed"_s)) << verified->problem.toStdString();
    EXPECT_EQ(verified->rowCount, static_cast<std::int64_t>(rows.size()));
}

TEST_P(AuditTrailTest, ARemovedEntryIsNamedAtTheEntryAfterIt) {
    writeSomeEntries();
    const std::vector<RawRow> rows = rawRows(settings());
    ASSERT_GE(rows.size(), 5u);
    ASSERT_TRUE(runRawSql(settings(), {isSqlite() ? u"DROP TRIGGER audit_log_no_delete"_s
                                                  : u"DROP TRIGGER audit_log_refuse ON audit_log"_s,
                                       u"DELETE FROM audit_log WHERE id = %1"_s.arg(rows[1].id)}));
    auto verified = m_db->audit().verifyChain();
    ASSERT_TRUE(verified.has_value()) << verified.error().message;
    EXPECT_EQ(verified->firstBrokenId, rows[2].id);
    EXPECT_TRUE(verified->problem.contains(u"removed"_s)) << verified->problem.toStdString();
    EXPECT_EQ(verified->rowCount, static_cast<std::int64_t>(rows.size()) - 1);
}

TEST_P(AuditTrailTest, AnEntryInsertedBehindTheLibrarysBackCannotChooseItsTimeOrHash) {
    writeSomeEntries();
    const std::vector<RawRow> before = rawRows(settings());
    const QString forged =
        u"INSERT INTO audit_log (id, at_utc, clinician, action, patient_id, "
        u"detail, prev_hash, row_hash) VALUES (%1, '2000-01-01T00:00:00.000Z', "
        u"'Mallory', 'view', NULL, 'forged', '%2', '%2')"_s.arg(before.back().id + 1)
            .arg(QString(64, u'a'));
    ASSERT_EQ(rawError(settings(), forged), QString());
    const std::vector<RawRow> after = rawRows(settings());
    ASSERT_EQ(after.size(), before.size() + 1);
    const RawRow& row = after.back();
    auto verified = m_db->audit().verifyChain();
    ASSERT_TRUE(verified.has_value()) << verified.error().message;
    if (isSqlite()) {
        // SQLite computes nothing itself: the forged hash stays and verify names the entry.
        EXPECT_EQ(row.atUtc, u"2000-01-01T00:00:00.000Z"_s);
        EXPECT_EQ(firstMismatch(after), row.id);
        EXPECT_EQ(verified->firstBrokenId, row.id);
    } else {
        // PostgreSQL's trigger numbers, times and chains the entry with the server's clock.
        EXPECT_EQ(row.id, before.back().id + 1);
        EXPECT_EQ(row.clinician, u"Mallory"_s);
        EXPECT_FALSE(row.atUtc.startsWith(u"2000-"_s)) << row.atUtc.toStdString();
        const QDateTime at = QDateTime::fromString(row.atUtc, Qt::ISODateWithMs);
        EXPECT_TRUE(at.isValid()) << row.atUtc.toStdString();
        EXPECT_GE(at, QDateTime::fromString(before.back().atUtc, Qt::ISODateWithMs));
        EXPECT_EQ(row.prevHash, before.back().rowHash);
        EXPECT_EQ(firstMismatch(after), std::nullopt);
        EXPECT_TRUE(verified->intact()) << verified->problem.toStdString();
    }
}

TEST_P(AuditTrailTest, SchemaFiveEntriesAreChainedByTheMigrationWithTheirContent) {
    // Turn the fresh database back into schema 5's audit log (schema 2's table) with three
    // entries.
    QStringList statements;
    // Schema 7's tables did not exist in schema 5.
    statements << u"DROP TABLE session_protocol_steps"_s << u"DROP TABLE patient_protocols"_s;
    if (isSqlite()) {
        statements << u"DROP TABLE audit_log"_s
                   << u"CREATE TABLE audit_log (id INTEGER PRIMARY KEY, at_utc TEXT NOT NULL, "
                      u"clinician TEXT NOT NULL, action TEXT NOT NULL, patient_id INTEGER NULL, "
                      u"patient_clinic_id TEXT NOT NULL DEFAULT '', detail TEXT NOT NULL "
                      u"DEFAULT '')"_s
                   << u"CREATE INDEX audit_log_by_patient ON audit_log (patient_id, id)"_s;
    } else {
        statements << u"DROP TABLE audit_log CASCADE"_s
                   << u"DROP FUNCTION rehab_audit_append, rehab_audit_refuse, rehab_audit_hash, "
                      u"rehab_audit_field"_s
                   << u"CREATE TABLE audit_log (id BIGINT GENERATED BY DEFAULT AS IDENTITY "
                      u"PRIMARY KEY, at_utc TEXT NOT NULL, clinician TEXT NOT NULL, action TEXT "
                      u"NOT NULL, patient_id BIGINT NULL, patient_clinic_id TEXT NOT NULL "
                      u"DEFAULT '', detail TEXT NOT NULL DEFAULT '')"_s
                   << u"CREATE INDEX audit_log_by_patient ON audit_log (patient_id, id)"_s;
    }
    statements
        << u"INSERT INTO audit_log (id, at_utc, clinician, action, patient_id, patient_clinic_id, "
           u"detail) VALUES (1, '2026-03-01T08:00:00.000Z', 'Dr. Alt', 'create', 7, 'P-7', "
           u"'patient created')"_s
        << u"INSERT INTO audit_log (id, at_utc, clinician, action, patient_id, patient_clinic_id, "
           u"detail) VALUES (2, '2026-03-01T08:01:00.000Z', 'Dr. Alt', 'view', 7, 'P-7', "
           u"'patient record')"_s
        << u"INSERT INTO audit_log (id, at_utc, clinician, action, patient_id, patient_clinic_id, "
           u"detail) VALUES (5, '2026-03-02T09:00:00.000Z', 'Dr. Ümit', 'export', NULL, '', "
           u"'identified export')"_s
        << (isSqlite() ? u"PRAGMA user_version = 5"_s : u"UPDATE rehab_schema SET version = 5"_s);
    m_db.reset();
    ASSERT_TRUE(runRawSql(settings(), statements));

    open();
    EXPECT_EQ(m_db->schemaVersion(), Database::currentSchemaVersion());
    const std::vector<RawRow> rows = rawRows(settings());
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0].id, 1);
    EXPECT_EQ(rows[1].atUtc, u"2026-03-01T08:01:00.000Z"_s);
    EXPECT_EQ(rows[2].id, 5);
    EXPECT_EQ(rows[2].clinician, u"Dr. Ümit"_s);
    EXPECT_EQ(rows[2].patientId, QString());
    EXPECT_EQ(firstMismatch(rows), std::nullopt);
    // The clinic id left the entries (it would outlive a deleted patient).
    const QVariant column = rawValue(
        settings(), isSqlite() ? u"SELECT count(*) FROM pragma_table_info('audit_log') WHERE "
                                 u"name = 'patient_clinic_id'"_s
                               : u"SELECT count(*) FROM information_schema.columns WHERE "
                                 u"table_name = 'audit_log' AND column_name = "
                                 u"'patient_clinic_id'"_s);
    EXPECT_EQ(column.toInt(), 0);
    // New entries continue the chain after the migrated ones, and are refused change as well.
    addPatient(u"P-NEW"_s, u"Nora New"_s);
    const std::vector<RawRow> extended = rawRows(settings());
    ASSERT_GT(extended.size(), 3u);
    EXPECT_EQ(extended[3].id, 6);
    EXPECT_EQ(extended[3].prevHash, rows[2].rowHash);
    EXPECT_EQ(firstMismatch(extended), std::nullopt);
    EXPECT_TRUE(
        rawError(settings(), u"DELETE FROM audit_log WHERE id = 1"_s).contains(u"append-only"_s));
}

TEST_P(AuditTrailTest, ReadsSearchesAndSessionsAreLoggedWithTheClinician) {
    const std::int64_t a = addPatient(u"P-R1"_s, u"Rita Read"_s);
    m_db->setClinician(u"Dr. Who"_s);
    ASSERT_TRUE(m_db->patients().all().has_value());
    ASSERT_TRUE(m_db->patients().search(u"Rita"_s).has_value());
    SessionRecord header;
    header.patientId = a;
    header.clinician = u"Dr. Recorder"_s;
    header.startedAtUtc = QDateTime::currentDateTimeUtc();
    header.sampleRateHz = 100.0;
    std::int64_t sessionId = 0;
    {
        RecordingWriter writer(settings());
        auto started = writer.start(header);
        ASSERT_TRUE(started.has_value()) << started.error().message;
        sessionId = *started;
        ASSERT_TRUE(writer.finish(1.0, {}).has_value());
    }
    ASSERT_TRUE(
        m_db->audit()
            .logForSession(u"export"_s, sessionId, u"session exported as C3D to /tmp/x.c3d"_s)
            .has_value());
    EXPECT_FALSE(m_db->audit().log(u"rewrite"_s, a, u"x"_s).has_value());

    const auto log = m_db->audit().entries();
    ASSERT_TRUE(log.has_value()) << log.error().message;
    ASSERT_GE(log->size(), 4u);
    // Newest first: export, session created, search, list.
    EXPECT_EQ((*log)[0].action, u"export"_s);
    EXPECT_EQ((*log)[0].patientId, a);
    EXPECT_EQ((*log)[0].patientClinicId, u"P-R1"_s);
    EXPECT_EQ((*log)[0].clinician, u"Dr. Who"_s);
    EXPECT_EQ((*log)[1].action, u"create"_s);
    EXPECT_EQ((*log)[1].clinician, u"Dr. Recorder"_s);
    EXPECT_TRUE((*log)[1].detail.contains(QString::number(sessionId)));
    EXPECT_EQ((*log)[2].action, u"search"_s);
    EXPECT_FALSE((*log)[2].detail.contains(u"Rita"_s)) << "the words searched may be a name";
    EXPECT_TRUE((*log)[2].detail.contains(QString::number(a)));
    EXPECT_EQ((*log)[3].action, u"view"_s);
    EXPECT_TRUE((*log)[3].detail.startsWith(u"list of patients"_s));
    EXPECT_EQ((*log)[3].clinician, u"Dr. Who"_s);
    EXPECT_EQ(firstMismatch(rawRows(settings())), std::nullopt);
}

std::string backendParamName(const ::testing::TestParamInfo<Backend>& info) {
    return rehab::storage::testing::backendName(info.param);
}

INSTANTIATE_TEST_SUITE_P(Sqlite, AuditTrailTest, ::testing::Values(Backend::Sqlite),
                         backendParamName);
INSTANTIATE_TEST_SUITE_P(PostgreSql, AuditTrailTest, ::testing::Values(Backend::PostgreSql),
                         backendParamName);

// PostgreSQL as a clinic sets it up (docs/data-model.md, "Audit log"): the schema owned by an
// administrator role, the workstations logging in as a role that may only SELECT and INSERT on the
// audit log. That role can append (the server chains its entries) but cannot change, delete or
// unprotect the log, even by dropping the trigger.
using AuditRoleTest = AuditTrailTest;

TEST_P(AuditRoleTest, AnInsertOnlyRoleAppendsButCannotChangeDeleteOrUnprotectTheLog) {
    writeSomeEntries();
    const QString role = u"rehab_ws_%1"_s.arg(::getpid());
    const QString password = u"ws-%1-pw"_s.arg(::getpid());
    ASSERT_TRUE(runRawSql(settings(), {u"DROP ROLE IF EXISTS %1"_s.arg(role),
                                       u"CREATE ROLE %1 LOGIN PASSWORD '%2'"_s.arg(role, password),
                                       u"GRANT USAGE ON SCHEMA public TO %1"_s.arg(role),
                                       u"GRANT SELECT, INSERT ON audit_log TO %1"_s.arg(role)}));
    ConnectionSettings asWorkstation = settings();
    asWorkstation.userName = role;
    const auto asRole = [&](const QString& sql) {
        return rawError(asWorkstation, sql, password);
    };
    const std::size_t before = rawRows(settings()).size();
    EXPECT_EQ(asRole(u"INSERT INTO audit_log (clinician, action, detail) VALUES "
                     u"('Dr. Workstation', 'view', 'by the workstation role')"_s),
              QString());
    for (const QString& sql :
         {u"UPDATE audit_log SET clinician = 'Mallory'"_s, u"DELETE FROM audit_log"_s,
          u"TRUNCATE audit_log"_s, u"DROP TRIGGER audit_log_refuse ON audit_log"_s,
          u"ALTER TABLE audit_log DISABLE TRIGGER ALL"_s}) {
        const QString error = asRole(sql);
        EXPECT_TRUE(error.contains(u"permission denied"_s) || error.contains(u"must be owner"_s))
            << sql.toStdString() << ": " << error.toStdString();
    }
    const std::vector<RawRow> rows = rawRows(settings());
    ASSERT_EQ(rows.size(), before + 1);
    EXPECT_EQ(rows.back().clinician, u"Dr. Workstation"_s);
    EXPECT_EQ(firstMismatch(rows), std::nullopt);
    EXPECT_TRUE(
        runRawSql(settings(), {u"DROP OWNED BY %1"_s.arg(role), u"DROP ROLE %1"_s.arg(role)}));
}

INSTANTIATE_TEST_SUITE_P(PostgreSql, AuditRoleTest, ::testing::Values(Backend::PostgreSql),
                         backendParamName);

// sslmode=verify-full for real: the fixture's server listens on 127.0.0.1 with TLS and a
// certificate for "localhost" signed by a CA of its own (postgres_server.sh). The library connects
// with that CA and that name, and refuses a server whose certificate another CA would have to
// vouch for, or whose name is not the one asked for, before any patient data moves.
using PostgresTlsTest = AuditTrailTest;

TEST_P(PostgresTlsTest, VerifyFullConnectsToTheRightServerAndRefusesAWrongCaOrName) {
    const auto server = rehab::storage::testing::postgresServer();
    ASSERT_TRUE(server.error.isEmpty()) << server.error.toStdString();
    ConnectionSettings tls = ConnectionSettings::postgreSql(u"localhost"_s, server.port,
                                                            settings().databaseName, server.user);
    tls.sslMode = u"verify-full"_s;
    tls.sslRootCertPath = server.stateDir + u"/ca.crt"_s;
    {
        auto db = Database::open(tls);
        ASSERT_TRUE(db.has_value()) << db.error().message;
        const std::int64_t before = m_db->audit().verifyChain()->rowCount;
        PatientRecord p;
        p.clinicId = u"P-TLS"_s;
        p.displayName = u"Tilda Tls"_s;
        p.heightM = 1.6;
        ASSERT_TRUE((*db)->patients().add(p).has_value());
        auto verified = (*db)->audit().verifyChain();
        ASSERT_TRUE(verified.has_value());
        EXPECT_TRUE(verified->intact());
        EXPECT_EQ(verified->rowCount, before + 1);
    }
    ConnectionSettings otherCa = tls;
    otherCa.sslRootCertPath = server.stateDir + u"/other-ca.crt"_s;
    auto refused = Database::open(otherCa);
    ASSERT_FALSE(refused.has_value());
    EXPECT_NE(refused.error().message.find("certificate verify failed"), std::string::npos)
        << refused.error().message;

    ConnectionSettings otherName = tls;
    otherName.host = u"127.0.0.1"_s;
    refused = Database::open(otherName);
    ASSERT_FALSE(refused.has_value());
    EXPECT_NE(refused.error().message.find("does not match host name"), std::string::npos)
        << refused.error().message;
}

INSTANTIATE_TEST_SUITE_P(PostgreSql, PostgresTlsTest, ::testing::Values(Backend::PostgreSql),
                         backendParamName);

// Connection settings: sslmode from the settings file and from a connection URI.
TEST(PostgresConnectionSettingsTest, SslModeComesFromAUriOrTheSettingsAndABadOneIsRefused) {
    auto uri = ConnectionSettings::fromUri(
        u"postgresql://rehab@db.clinic.example:6543/rehabmotion?sslmode=verify-full&"
        u"sslrootcert=/etc/rehab/clinic-ca.crt"_s);
    ASSERT_TRUE(uri.has_value()) << uri.error().message;
    EXPECT_EQ(uri->backend, Backend::PostgreSql);
    EXPECT_EQ(uri->host, u"db.clinic.example"_s);
    EXPECT_EQ(uri->port, 6543);
    EXPECT_EQ(uri->databaseName, u"rehabmotion"_s);
    EXPECT_EQ(uri->userName, u"rehab"_s);
    EXPECT_EQ(uri->sslMode, u"verify-full"_s);
    EXPECT_EQ(uri->sslRootCertPath, u"/etc/rehab/clinic-ca.crt"_s);
    EXPECT_TRUE(uri->description().contains(u"verify-full"_s));

    auto withPassword = ConnectionSettings::fromUri(u"postgresql://rehab:secret@host/db"_s);
    ASSERT_FALSE(withPassword.has_value());
    EXPECT_NE(withPassword.error().message.find("password"), std::string::npos);
    auto badMode = ConnectionSettings::fromUri(u"postgresql://rehab@host/db?sslmode=maybe"_s);
    ASSERT_FALSE(badMode.has_value());
    EXPECT_NE(badMode.error().message.find("maybe"), std::string::npos);
    EXPECT_FALSE(ConnectionSettings::fromUri(u"postgresql://rehab@host/db?options=x"_s));

    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    {
        QSettings file(dir.filePath(u"s.ini"_s), QSettings::IniFormat);
        uri->toSettings(file);
    }
    QSettings file(dir.filePath(u"s.ini"_s), QSettings::IniFormat);
    const ConnectionSettings read = ConnectionSettings::fromSettings(file, u"unused"_s);
    EXPECT_EQ(read.sslMode, u"verify-full"_s);
    EXPECT_EQ(read.sslRootCertPath, u"/etc/rehab/clinic-ca.crt"_s);

    // An unknown mode from a hand-edited settings file is refused before any connection.
    ConnectionSettings edited = read;
    edited.sslMode = u"verify-fool"_s;
    auto opened = Database::open(edited);
    ASSERT_FALSE(opened.has_value());
    EXPECT_NE(opened.error().message.find("verify-fool"), std::string::npos);
}

} // namespace
