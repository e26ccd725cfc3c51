// The session commands of rehabmotion-cli run as a user runs them: the real program in its own
// process, on a database in a temporary folder. patient add / list, sessions, report (session,
// comparison, pseudonymised, Chinese, Letter), the global --database option, and the exit codes
// with their one-line messages.
#include "report_fixture.h"
#include "report_pdf_support.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTranslator>
#include <gtest/gtest.h>

namespace rehab::cli {
namespace {

using rehab::testing::pdfInfo;
using rehab::testing::pdfText;

struct CliRun {
    int exitCode = -1;
    QString out;
    QString err;
};

class SessionCommandsTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        m_database = m_dir.filePath(QStringLiteral("clinic.sqlite"));
        // An empty settings file and home, so that no setting of this machine leaks in.
        m_settings = m_dir.filePath(QStringLiteral("settings.conf"));
        m_runtime = m_dir.filePath(QStringLiteral("runtime"));
        ASSERT_TRUE(QDir().mkpath(m_runtime));
        ASSERT_TRUE(QFile::setPermissions(
            m_runtime, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner));
    }

    CliRun cli(const QStringList& arguments, const QByteArray& input = {}) const {
        QProcess process;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("HOME"), m_dir.path());
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), m_dir.filePath(QStringLiteral("config")));
        env.insert(QStringLiteral("XDG_DATA_HOME"), m_dir.filePath(QStringLiteral("data")));
        // A runtime folder of the user's own (0700), as a desktop session has: without one Qt
        // warns on stderr, which the one-line message checks would count.
        env.insert(QStringLiteral("XDG_RUNTIME_DIR"), m_runtime);
        process.setProcessEnvironment(env);
        process.start(QStringLiteral(REHAB_CLI_PATH), arguments);
        CliRun run;
        if (!process.waitForStarted(10000))
            return run;
        process.write(input);
        process.closeWriteChannel();
        if (!process.waitForFinished(120000))
            return run;
        run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
        run.out = QString::fromUtf8(process.readAllStandardOutput());
        run.err = QString::fromUtf8(process.readAllStandardError());
        return run;
    }

    /// The global options every command of this test gets.
    QStringList db() const {
        return {QStringLiteral("--database"), m_database, QStringLiteral("--settings"), m_settings};
    }

    /// Two stored sessions of patient P-4711 (written directly through the storage API, as the
    /// workstation records them).
    void storeTwoSessions() {
        const CliRun added = cli(
            db() + QStringList{QStringLiteral("patient"), QStringLiteral("add"),
                               QStringLiteral("--id"), QStringLiteral("P-4711"),
                               QStringLiteral("--name"), QStringLiteral("Annegret Beispielfrau"),
                               QStringLiteral("--birth"), QStringLiteral("1961-04-23"),
                               QStringLiteral("--height-cm"), QStringLiteral("168")});
        ASSERT_EQ(added.exitCode, 0) << added.err.toStdString();
        auto database = storage::Database::open(m_database);
        ASSERT_TRUE(database.has_value()) << database.error().message;
        const auto patients = (*database)->patients().all();
        ASSERT_TRUE(patients.has_value());
        ASSERT_EQ(patients->size(), 1u);
        testing::FixtureSession before;
        before.startedAtUtc = QDateTime(QDate(2026, 10, 1), QTime(9, 0), Qt::UTC);
        before.durationS = 20.0;
        before.angles = testing::fixtureAngles(1.0);
        before.markers = {{3.0, QStringLiteral("start")}, {5.0, QStringLiteral("Annegret winced")}};
        testing::FixtureSession after = before;
        after.startedAtUtc = QDateTime(QDate(2026, 11, 3), QTime(9, 0), Qt::UTC);
        after.kind = storage::SessionKind::PostTreatment;
        after.angles = testing::fixtureAngles(1.2);
        auto b = testing::storeFixtureSession(**database, patients->front().id, before);
        auto a = testing::storeFixtureSession(**database, patients->front().id, after);
        ASSERT_TRUE(b.has_value() && a.has_value());
        m_before = *b;
        m_after = *a;
    }

    QTemporaryDir m_dir;
    QString m_database;
    QString m_settings;
    QString m_runtime;
    std::int64_t m_before = 0;
    std::int64_t m_after = 0;
};

TEST_F(SessionCommandsTest, PatientAddStoresThePatientAndListShowsIt) {
    const CliRun added = cli(
        db() + QStringList{QStringLiteral("patient"), QStringLiteral("add"), QStringLiteral("--id"),
                           QStringLiteral("P-1"), QStringLiteral("--name"), QStringLiteral("Bo Li"),
                           QStringLiteral("--birth"), QStringLiteral("1980-02-29"),
                           QStringLiteral("--height-cm"), QStringLiteral("181.5")});
    ASSERT_EQ(added.exitCode, 0) << added.err.toStdString();
    EXPECT_EQ(added.out, QStringLiteral("P-1\n"));
    EXPECT_TRUE(QFileInfo::exists(m_database));
    auto database = storage::Database::open(m_database);
    ASSERT_TRUE(database.has_value());
    const auto patients = (*database)->patients().all();
    ASSERT_TRUE(patients.has_value());
    ASSERT_EQ(patients->size(), 1u);
    EXPECT_EQ(patients->front().displayName, QStringLiteral("Bo Li"));
    EXPECT_EQ(patients->front().dateOfBirth, QDate(1980, 2, 29));
    // Stored as a double in metres: 1e-9 m is far below any meaning.
    EXPECT_NEAR(patients->front().heightM, 1.815, 1e-9);

    const CliRun list = cli(db() + QStringList{QStringLiteral("patient"), QStringLiteral("list")});
    ASSERT_EQ(list.exitCode, 0);
    EXPECT_TRUE(list.out.startsWith(QStringLiteral("P-1\tBo Li\t1980-02-29\t182 cm")))
        << list.out.toStdString();
}

TEST_F(SessionCommandsTest, PatientAddRefusesBadInputWithOneLineAndKeepsTheStore) {
    ASSERT_EQ(cli(db() + QStringList{QStringLiteral("patient"), QStringLiteral("add"),
                                     QStringLiteral("--id"), QStringLiteral("P-1"),
                                     QStringLiteral("--name"), QStringLiteral("Bo Li")})
                  .exitCode,
              0);
    const std::vector<std::pair<QStringList, int>> bad = {
        {{QStringLiteral("--id"), QStringLiteral("P-1"), QStringLiteral("--name"),
          QStringLiteral("Other")},
         1}, // duplicate clinic id
        {{QStringLiteral("--id"), QStringLiteral("P-2"), QStringLiteral("--name"),
          QStringLiteral("X"), QStringLiteral("--height-cm"), QStringLiteral("400")},
         1}, // height out of range
        {{QStringLiteral("--id"), QStringLiteral("P-3"), QStringLiteral("--name"),
          QStringLiteral("X"), QStringLiteral("--birth"), QStringLiteral("23.04.1961")},
         2},                                                  // not ISO
        {{QStringLiteral("--name"), QStringLiteral("X")}, 2}, // no id
        {{QStringLiteral("--id")}, 2},                        // no value
    };
    for (const auto& [arguments, code] : bad) {
        const CliRun run =
            cli(db() + QStringList{QStringLiteral("patient"), QStringLiteral("add")} + arguments);
        EXPECT_EQ(run.exitCode, code) << arguments.join(u' ').toStdString();
        EXPECT_EQ(run.err.count(u'\n'), 1) << run.err.toStdString();
        EXPECT_TRUE(run.out.isEmpty());
    }
    auto database = storage::Database::open(m_database);
    ASSERT_TRUE(database.has_value());
    EXPECT_EQ((*database)->patients().all()->size(), 1u);
}

// patient delete: asks and deletes only on "yes", or at once with --yes; an unknown clinic id is
// refused; the other patient stays; the files hold none of the deleted patient's words (the
// storage test checks every word and the backups; here: the name through the real program).
TEST_F(SessionCommandsTest, PatientDeleteAsksOrTakesYesAndWipesThePatient) {
    storeTwoSessions();
    const CliRun other =
        cli(db() + QStringList{QStringLiteral("patient"), QStringLiteral("add"),
                               QStringLiteral("--id"), QStringLiteral("P-0001"),
                               QStringLiteral("--name"), QStringLiteral("Other Person"),
                               QStringLiteral("--height-cm"), QStringLiteral("180")});
    ASSERT_EQ(other.exitCode, 0) << other.err.toStdString();
    const QStringList remove =
        db() + QStringList{QStringLiteral("patient"), QStringLiteral("delete"),
                           QStringLiteral("--id"), QStringLiteral("P-4711")};
    const CliRun declined = cli(remove, "no\n");
    EXPECT_EQ(declined.exitCode, 1);
    EXPECT_TRUE(declined.out.contains(QStringLiteral("Annegret Beispielfrau")));
    EXPECT_TRUE(declined.out.contains(QStringLiteral("2 sessions")));
    EXPECT_TRUE(declined.err.contains(QStringLiteral("not deleted")));
    EXPECT_TRUE(cli(db() + QStringList{QStringLiteral("patient"), QStringLiteral("list")})
                    .out.contains(QStringLiteral("P-4711")));

    const CliRun unknown =
        cli(db() + QStringList{QStringLiteral("patient"), QStringLiteral("delete"),
                               QStringLiteral("--id"), QStringLiteral("NOBODY"),
                               QStringLiteral("--yes")});
    EXPECT_EQ(unknown.exitCode, 1);
    EXPECT_TRUE(unknown.err.contains(QStringLiteral("NOBODY"))) << unknown.err.toStdString();

    const CliRun deleted = cli(remove + QStringList{QStringLiteral("--yes")});
    ASSERT_EQ(deleted.exitCode, 0) << deleted.err.toStdString();
    EXPECT_TRUE(deleted.out.contains(QStringLiteral("Deleted P-4711: 2 sessions")))
        << deleted.out.toStdString();
    const CliRun list = cli(db() + QStringList{QStringLiteral("patient"), QStringLiteral("list")});
    EXPECT_FALSE(list.out.contains(QStringLiteral("P-4711")));
    EXPECT_TRUE(list.out.contains(QStringLiteral("P-0001")));
    for (const QString& name : QDir(m_dir.path()).entryList({QStringLiteral("clinic.sqlite*")})) {
        QFile file(m_dir.filePath(name));
        ASSERT_TRUE(file.open(QIODevice::ReadOnly));
        const QByteArray bytes = file.readAll().toLower();
        EXPECT_FALSE(bytes.contains("beispielfrau")) << name.toStdString();
        EXPECT_FALSE(bytes.contains("annegret")) << name.toStdString();
    }
}

TEST_F(SessionCommandsTest, SessionsListsIdDateKindAndHeadlineRanges) {
    storeTwoSessions();
    const CliRun run =
        cli(db() + QStringList{QStringLiteral("sessions"), QStringLiteral("--patient"),
                               QStringLiteral("P-4711")});
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    const QStringList lines = run.out.split(u'\n', Qt::SkipEmptyParts);
    ASSERT_EQ(lines.size(), 3);
    EXPECT_TRUE(lines[0].startsWith(QStringLiteral("id\tstarted_utc\tkind")));
    // Newest first: the post-treatment session, with its largest range first (elbow 4..124).
    const QStringList newest = lines[1].split(u'\t');
    ASSERT_EQ(newest.size(), 8);
    EXPECT_EQ(newest[0].toLongLong(), m_after);
    EXPECT_EQ(newest[1], QStringLiteral("2026-11-03T09:00:00Z"));
    EXPECT_EQ(newest[2], QStringLiteral("post-treatment"));
    EXPECT_EQ(newest[4], QStringLiteral("simulated"));
    EXPECT_TRUE(newest[7].startsWith(QStringLiteral("elbow_r_flexion 4.0..124.0")))
        << newest[7].toStdString();
    EXPECT_EQ(lines[2].split(u'\t')[0].toLongLong(), m_before);

    const CliRun unknown =
        cli(db() + QStringList{QStringLiteral("sessions"), QStringLiteral("--patient"),
                               QStringLiteral("P-9")});
    EXPECT_EQ(unknown.exitCode, 1);
    EXPECT_TRUE(unknown.err.contains(QStringLiteral("no patient with the clinic id 'P-9'")));
    EXPECT_EQ(unknown.err.count(u'\n'), 1);
}

TEST_F(SessionCommandsTest, ReportWritesSessionAndComparisonPdfs) {
    storeTwoSessions();
    const QString single = m_dir.filePath(QStringLiteral("single.pdf"));
    const CliRun one = cli(db() + QStringList{QStringLiteral("report"), QStringLiteral("--session"),
                                              QString::number(m_before), QStringLiteral("--output"),
                                              single, QStringLiteral("--identified")});
    ASSERT_EQ(one.exitCode, 0) << one.err.toStdString();
    const QString text = pdfText(single);
    EXPECT_TRUE(text.contains(QStringLiteral("P-4711")));
    EXPECT_TRUE(text.contains(QStringLiteral("Annegret Beispielfrau")));
    EXPECT_TRUE(text.contains(QStringLiteral("Right elbow flexion")));
    EXPECT_TRUE(text.contains(QStringLiteral("104.0")));
    EXPECT_TRUE(text.contains(QStringLiteral("SIMULATED DATA")));
    EXPECT_TRUE(pdfInfo(single).contains(QStringLiteral("(A4)")));

    // Without --identified or --pseudonymise, as the settings say: they pseudonymise by default
    // (issue 20: the CLI's report named the patient although Settings said pseudonymise).
    const QString byDefault = m_dir.filePath(QStringLiteral("default.pdf"));
    const CliRun plain =
        cli(db() + QStringList{QStringLiteral("report"), QStringLiteral("--session"),
                               QString::number(m_before), QStringLiteral("--output"), byDefault});
    ASSERT_EQ(plain.exitCode, 0) << plain.err.toStdString();
    const QString defaultText = pdfText(byDefault);
    EXPECT_FALSE(defaultText.contains(QStringLiteral("Annegret"))) << defaultText.toStdString();
    EXPECT_FALSE(defaultText.contains(QStringLiteral("P-4711")));
    EXPECT_TRUE(defaultText.contains(QStringLiteral("104.0"))); // the same measurements

    const QString comparison = m_dir.filePath(QStringLiteral("comparison.pdf"));
    const CliRun two =
        cli(db() + QStringList{QStringLiteral("report"), QStringLiteral("--session"),
                               QString::number(m_after), QStringLiteral("--compare"),
                               QString::number(m_before), QStringLiteral("--output"), comparison,
                               QStringLiteral("--paper"), QStringLiteral("letter")});
    ASSERT_EQ(two.exitCode, 0) << two.err.toStdString();
    const QString compared = pdfText(comparison);
    EXPECT_TRUE(compared.contains(QStringLiteral("Before and after comparison")));
    // Elbow range 100.0 before, 120.0 after: +20.0 deg, +20 %.
    EXPECT_TRUE(compared.contains(QStringLiteral("+20.0")));
    EXPECT_TRUE(pdfInfo(comparison).contains(QStringLiteral("(letter)")));
}

// A pseudonymised report can leave the clinic (docs/reliability.md): neither its text nor its PDF
// metadata (pdftotext, pdfinfo) holds any identifying field of the patient or the session: name,
// birth date, clinic id, the session's date and time (the year only), the clinician, the exercise
// and notes (free text), the marker labels; a random pseudonym of this report stands in for the
// clinic id, a new one each time; the file is the owner's alone (0600).
TEST_F(SessionCommandsTest, PseudonymisedReportLeavesEveryIdentifyingFieldOut) {
    storeTwoSessions();
    QStringList pseudonyms;
    for (const QString& name : {QStringLiteral("pseudo-1.pdf"), QStringLiteral("pseudo-2.pdf")}) {
        const QString pdf = m_dir.filePath(name);
        const CliRun run =
            cli(db() + QStringList{QStringLiteral("report"), QStringLiteral("--session"),
                                   QString::number(m_before), QStringLiteral("--compare"),
                                   QString::number(m_after), QStringLiteral("--output"), pdf,
                                   QStringLiteral("--pseudonymise")});
        ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
        const QString text = pdfText(pdf);
        const QString info = pdfInfo(pdf);
        ASSERT_FALSE(text.isEmpty());
        for (const QString& secret :
             {QStringLiteral("P-4711"), QStringLiteral("Annegret"), QStringLiteral("Beispielfrau"),
              QStringLiteral("1961"), QStringLiteral("4/23/61"), QStringLiteral("Weiss"),
              QStringLiteral("Elbow flexion and shoulder"), QStringLiteral("Moved freely"),
              QStringLiteral("10/1/26"), QStringLiteral("11/3/26"), QStringLiteral("2026-10-01"),
              QStringLiteral("Simulated sensor suit"), QStringLiteral("Annegret winced")}) {
            EXPECT_FALSE(text.contains(secret)) << secret.toStdString();
            EXPECT_FALSE(info.contains(secret)) << secret.toStdString();
        }
        // The sessions' time of day (9:00 UTC); pdfinfo's own CreationDate is the printing time.
        EXPECT_FALSE(text.contains(QStringLiteral("9:00")));
        const QRegularExpression pseudonym(QStringLiteral("PSN-[0-9A-Z]{16}"));
        const QRegularExpressionMatch found = pseudonym.match(text);
        ASSERT_TRUE(found.hasMatch()) << text.left(400).toStdString();
        EXPECT_TRUE(info.contains(found.captured())) << info.toStdString();
        pseudonyms << found.captured();
        EXPECT_TRUE(text.contains(QStringLiteral("2026"))); // the year stays
        EXPECT_EQ(QFileInfo(pdf).permissions(), QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                                    QFileDevice::ReadUser | QFileDevice::WriteUser);
    }
    EXPECT_NE(pseudonyms[0], pseudonyms[1]);
}

TEST_F(SessionCommandsTest, ChineseReportEmbedsTheCjkFont) {
    storeTwoSessions();
    const QString pdf = m_dir.filePath(QStringLiteral("zh.pdf"));
    const CliRun run =
        cli(db() + QStringList{QStringLiteral("report"), QStringLiteral("--session"),
                               QString::number(m_before), QStringLiteral("--output"), pdf,
                               QStringLiteral("--language"), QStringLiteral("zh_CN"),
                               QStringLiteral("--identified")});
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    // The translation is compiled into the program (no "no zh_CN translation" note).
    EXPECT_TRUE(run.err.isEmpty()) << run.err.toStdString();
    const QString fonts = testing::runTool(QStringLiteral("pdffonts"), {pdf}).out;
    EXPECT_TRUE(fonts.contains(QStringLiteral("DejaVuSans"))) << fonts.toStdString();
    const QString text = pdfText(pdf);
    EXPECT_TRUE(text.contains(QStringLiteral("P-4711")));
    // The report's own texts in Chinese, as far as translations/rehabmotion_zh_CN.ts has them (the
    // program compiles in the same .qm this test reads): each translated title must be in the PDF.
    QTranslator zh;
    ASSERT_TRUE(zh.load(QStringLiteral(REHAB_ZH_QM_PATH)));
    for (const char* source : {"Range of motion report", "Patient ID", "Right elbow flexion"}) {
        const QString translated = zh.translate("rehab::reporting::ReportText", source);
        if (translated.isEmpty())
            continue; // not translated yet: the report keeps the English text
        EXPECT_TRUE(text.contains(translated.normalized(QString::NormalizationForm_KC)))
            << source << " -> " << translated.toStdString();
        EXPECT_FALSE(text.contains(QString::fromLatin1(source))) << source;
    }
}

TEST_F(SessionCommandsTest, ReportRefusesBadRequestsWithOneLineAndExitCodes) {
    storeTwoSessions();
    const QString pdf = m_dir.filePath(QStringLiteral("never.pdf"));
    const std::vector<std::pair<QStringList, int>> bad = {
        {{QStringLiteral("--session"), QStringLiteral("999"), QStringLiteral("--output"), pdf}, 1},
        {{QStringLiteral("--session"), QStringLiteral("abc"), QStringLiteral("--output"), pdf}, 2},
        {{QStringLiteral("--session"), QString::number(m_before)}, 2},
        {{QStringLiteral("--session"), QString::number(m_before), QStringLiteral("--output"), pdf,
          QStringLiteral("--language"), QStringLiteral("fr")},
         2},
        {{QStringLiteral("--session"), QString::number(m_before), QStringLiteral("--output"), pdf,
          QStringLiteral("--paper"), QStringLiteral("a5")},
         2},
        {{QStringLiteral("--session"), QString::number(m_before), QStringLiteral("--compare"),
          QString::number(m_before), QStringLiteral("--output"), pdf},
         1},
        {{QStringLiteral("--session"), QString::number(m_before), QStringLiteral("--output"),
          m_dir.path()},
         1}, // a folder
    };
    for (const auto& [arguments, code] : bad) {
        const CliRun run = cli(db() + QStringList{QStringLiteral("report")} + arguments);
        EXPECT_EQ(run.exitCode, code) << arguments.join(u' ').toStdString();
        EXPECT_EQ(run.err.count(u'\n'), 1) << run.err.toStdString();
        EXPECT_TRUE(run.err.startsWith(QStringLiteral("rehabmotion-cli report: ")))
            << run.err.toStdString();
    }
    EXPECT_FALSE(QFileInfo::exists(pdf));
}

TEST_F(SessionCommandsTest, GlobalDatabaseOptionIsRefusedByCommandsWithoutADatabase) {
    const CliRun run = cli({QStringLiteral("--database"), m_database, QStringLiteral("simulate"),
                            QStringLiteral("--help")});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_TRUE(run.err.contains(QStringLiteral("does not use a database")));
    const CliRun missing = cli({QStringLiteral("--database")});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_EQ(missing.err.count(u'\n'), 1);
}

TEST_F(SessionCommandsTest, WithoutDatabaseOptionTheSettingsDatabaseIsUsed) {
    // A settings file naming the database: the session commands use it when --database is not
    // given.
    {
        QFile settings(m_settings);
        ASSERT_TRUE(settings.open(QIODevice::WriteOnly));
        settings.write(QStringLiteral("[database]\nbackend=sqlite\nfile=%1\n")
                           .arg(m_dir.filePath(QStringLiteral("from-settings.sqlite")))
                           .toUtf8());
    }
    const CliRun added = cli({QStringLiteral("--settings"), m_settings, QStringLiteral("patient"),
                              QStringLiteral("add"), QStringLiteral("--id"), QStringLiteral("S-1"),
                              QStringLiteral("--name"), QStringLiteral("Via Settings")});
    ASSERT_EQ(added.exitCode, 0) << added.err.toStdString();
    EXPECT_TRUE(QFileInfo::exists(m_dir.filePath(QStringLiteral("from-settings.sqlite"))));
    EXPECT_FALSE(QFileInfo::exists(m_database));
}

} // namespace

namespace {

/// Runs one statement on the SQLite file behind the program's back.
bool rawSqlite(const QString& file, const QString& sql) {
    bool ok = false;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"),
                                                    QStringLiteral("session-commands-raw"));
        db.setDatabaseName(file);
        ok = db.open();
        QSqlQuery query(db);
        ok = ok && query.exec(sql);
        EXPECT_TRUE(ok) << sql.toStdString() << ": " << query.lastError().text().toStdString();
        db.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("session-commands-raw"));
    return ok;
}

} // namespace

// Issue 18, item 5: `audit verify` says "N rows, chain intact", or names the first edited row with
// a non-zero exit; `--clinician` (and REHAB_CLINICIAN) names who acted in every entry.
TEST_F(SessionCommandsTest, AuditVerifyNamesTheEditedRowAndTheClinicianComesFromTheOption) {
    const CliRun added =
        cli(QStringList{QStringLiteral("--clinician"), QStringLiteral("Dr. Cli")} + db() +
            QStringList{QStringLiteral("patient"), QStringLiteral("add"), QStringLiteral("--id"),
                        QStringLiteral("P-77"), QStringLiteral("--name"),
                        QStringLiteral("Audrey Audit"), QStringLiteral("--height-cm"),
                        QStringLiteral("170")});
    ASSERT_EQ(added.exitCode, 0) << added.err.toStdString();
    ASSERT_EQ(cli(db() + QStringList{QStringLiteral("patient"), QStringLiteral("list")}).exitCode,
              0);

    const CliRun listed = cli(db() + QStringList{QStringLiteral("audit"), QStringLiteral("list")});
    ASSERT_EQ(listed.exitCode, 0) << listed.err.toStdString();
    const QStringList lines = listed.out.split(u'\n', Qt::SkipEmptyParts);
    ASSERT_EQ(lines.size(), 3) << listed.out.toStdString(); // header, list view, creation
    EXPECT_TRUE(lines[2].contains(QStringLiteral("\tDr. Cli\tcreate\tP-77\t")))
        << lines[2].toStdString();
    EXPECT_TRUE(lines[1].contains(QStringLiteral("\tview\t-\tlist of patients")))
        << lines[1].toStdString();

    const CliRun intact =
        cli(db() + QStringList{QStringLiteral("audit"), QStringLiteral("verify")});
    EXPECT_EQ(intact.exitCode, 0) << intact.err.toStdString();
    EXPECT_EQ(intact.out, QStringLiteral("2 rows, chain intact\n"));

    // Behind the trigger's back: the first entry now claims another clinician.
    ASSERT_TRUE(rawSqlite(m_database, QStringLiteral("DROP TRIGGER audit_log_no_update")));
    ASSERT_TRUE(rawSqlite(
        m_database, QStringLiteral("UPDATE audit_log SET clinician = 'Dr. Other' WHERE id = 1")));
    const CliRun broken =
        cli(db() + QStringList{QStringLiteral("audit"), QStringLiteral("verify")});
    EXPECT_EQ(broken.exitCode, 1);
    EXPECT_TRUE(broken.err.startsWith(
        QStringLiteral("rehabmotion-cli audit verify: chain broken at row 1 of 2: ")))
        << broken.err.toStdString();
    EXPECT_TRUE(broken.err.contains(QStringLiteral("changed"))) << broken.err.toStdString();
    EXPECT_EQ(broken.err.count(u'\n'), 1);
}

} // namespace rehab::cli
