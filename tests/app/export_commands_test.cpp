// `rehabmotion-cli import` and `rehabmotion-cli export` as a script runs them: a simulated raw
// recording imported into a patient (the new session's id alone on stdout), exported in every
// format, pseudonymised without the patient's name, and bad input refused with a one-line message
// and the documented exit code.
#include "cli_runner.h"
#include "rehab/storage/database.h"

#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace {

using rehab::cli::testing::Outcome;
using rehab::cli::testing::runCli;

class ExportCommandsTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        m_database = m_dir.filePath(QStringLiteral("cli.sqlite"));
        {
            auto db = rehab::storage::Database::open(m_database);
            ASSERT_TRUE(db.has_value()) << db.error().message;
            rehab::storage::PatientRecord patient;
            patient.clinicId = QStringLiteral("CLI-3");
            patient.displayName = QStringLiteral("Carla Kommandozeile");
            patient.dateOfBirth = QDate(1970, 5, 6);
            patient.heightM = 1.72;
            ASSERT_TRUE((*db)->patients().add(patient).has_value());
        }
        m_raw = m_dir.filePath(QStringLiteral("elbow.csv"));
        const Outcome sim = runCli({QStringLiteral("simulate"), QStringLiteral("--exercise"),
                                    QStringLiteral("elbow_flexion"), QStringLiteral("--duration-s"),
                                    QStringLiteral("5"), QStringLiteral("--nodes"),
                                    QStringLiteral("arm"), QStringLiteral("--output"), m_raw,
                                    QStringLiteral("--seed"), QStringLiteral("4")});
        ASSERT_EQ(sim.exitCode, 0) << sim.err.toStdString();
    }

    Outcome import(const QString& input, const QString& kind = QStringLiteral("pre")) {
        return runCli({QStringLiteral("--database"), m_database, QStringLiteral("import"),
                       QStringLiteral("--patient"), QStringLiteral("CLI-3"),
                       QStringLiteral("--input"), input, QStringLiteral("--kind"), kind});
    }

    Outcome exportAs(const QString& session, const QString& format, const QString& output,
                     bool pseudonymise) {
        QStringList args = {QStringLiteral("--database"),
                            m_database,
                            QStringLiteral("export"),
                            QStringLiteral("--session"),
                            session,
                            QStringLiteral("--format"),
                            format,
                            QStringLiteral("--output"),
                            output};
        if (pseudonymise) {
            args << QStringLiteral("--pseudonymise");
        }
        return runCli(args);
    }

    QTemporaryDir m_dir;
    QString m_database;
    QString m_raw;
};

TEST_F(ExportCommandsTest, ImportPrintsTheSessionIdAloneAndEveryFormatExports) {
    const Outcome imported = import(m_raw);
    ASSERT_EQ(imported.exitCode, 0) << imported.err.toStdString();
    const QString id = imported.out.trimmed();
    EXPECT_EQ(imported.out, id + QLatin1Char('\n')) << "the id alone on stdout";
    bool ok = false;
    EXPECT_GT(id.toLongLong(&ok), 0);
    ASSERT_TRUE(ok) << imported.out.toStdString();
    {
        auto db = rehab::storage::Database::open(m_database);
        ASSERT_TRUE(db.has_value());
        auto session = (*db)->sessions().get(id.toLongLong());
        ASSERT_TRUE(session.has_value());
        EXPECT_EQ(session->kind, rehab::storage::SessionKind::PreTreatment);
        EXPECT_TRUE(session->simulated);
    }

    for (const char* format : {"csv", "raw", "bvh", "c3d", "sto", "mot"}) {
        for (bool pseudonymise : {false, true}) {
            const QString output = m_dir.filePath(
                QStringLiteral("s.%1.%2").arg(pseudonymise ? 1 : 0).arg(QLatin1String(format)));
            const Outcome run = exportAs(id, QLatin1String(format), output, pseudonymise);
            ASSERT_EQ(run.exitCode, 0) << format << ": " << run.err.toStdString();
            EXPECT_TRUE(run.err.isEmpty());
            QFile file(output);
            ASSERT_TRUE(file.open(QIODevice::ReadOnly)) << format;
            const QByteArray bytes = file.readAll();
            EXPECT_GT(bytes.size(), 1000) << format;
            if (pseudonymise) {
                EXPECT_FALSE(bytes.contains("Kommandozeile")) << format;
                EXPECT_FALSE(bytes.contains("Carla")) << format;
                EXPECT_FALSE(bytes.contains("1970-05-06")) << format;
            }
        }
    }
    // The exported raw recording imports again.
    const Outcome again = import(m_dir.filePath(QStringLiteral("s.1.raw")), QStringLiteral("post"));
    ASSERT_EQ(again.exitCode, 0) << again.err.toStdString();
    EXPECT_NE(again.out.trimmed(), id);
}

TEST_F(ExportCommandsTest, BadInputGetsAOneLineMessageAndTheRightExitCode) {
    // A malformed file: exit 1, the line named, nothing stored.
    const QString bad = m_dir.filePath(QStringLiteral("bad.csv"));
    {
        QFile file(bad);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        file.write("# rehabmotion-raw 1\n# rate_hz 100\n# node 1 segment pelvis\n"
                   "time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z\n"
                   "0.0,1,0,abc,0,0,9.81,0,20,0,-40\n");
    }
    const Outcome refused = import(bad);
    EXPECT_EQ(refused.exitCode, 1);
    EXPECT_TRUE(refused.out.isEmpty());
    EXPECT_TRUE(refused.err.contains(QStringLiteral("Line 5"))) << refused.err.toStdString();
    EXPECT_EQ(refused.err.count(QLatin1Char('\n')), 1) << refused.err.toStdString();
    {
        auto db = rehab::storage::Database::open(m_database);
        ASSERT_TRUE(db.has_value());
        auto patients = (*db)->patients().all();
        ASSERT_TRUE(patients.has_value());
        auto sessions = (*db)->sessions().ofPatient(patients->front().id);
        ASSERT_TRUE(sessions.has_value());
        EXPECT_TRUE(sessions->empty());
    }
    // An unknown patient, kind or format; a missing session.
    const Outcome nobody = runCli({QStringLiteral("--database"), m_database,
                                   QStringLiteral("import"), QStringLiteral("--patient"),
                                   QStringLiteral("NOBODY"), QStringLiteral("--input"), m_raw});
    EXPECT_EQ(nobody.exitCode, 1);
    EXPECT_TRUE(nobody.err.contains(QStringLiteral("NOBODY"))) << nobody.err.toStdString();
    EXPECT_EQ(import(m_raw, QStringLiteral("sometime")).exitCode, 2);
    const QString out = m_dir.filePath(QStringLiteral("x.out"));
    EXPECT_EQ(exportAs(QStringLiteral("1"), QStringLiteral("fbx"), out, false).exitCode, 2);
    EXPECT_EQ(exportAs(QStringLiteral("abc"), QStringLiteral("bvh"), out, false).exitCode, 2);
    const Outcome missing = exportAs(QStringLiteral("77"), QStringLiteral("bvh"), out, false);
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(missing.err.contains(QStringLiteral("77"))) << missing.err.toStdString();
    EXPECT_FALSE(QFile::exists(out));
    EXPECT_EQ(runCli({QStringLiteral("export"), QStringLiteral("--session")}).exitCode, 2);
    EXPECT_EQ(runCli({QStringLiteral("export"), QStringLiteral("--help")}).exitCode, 0);
    EXPECT_EQ(runCli({QStringLiteral("import"), QStringLiteral("--help")}).exitCode, 0);
}

} // namespace
