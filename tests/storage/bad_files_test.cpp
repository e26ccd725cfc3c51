// Database files a user or a disk can spoil: cut short, with damaged pages, empty, or locked by
// another program. Each must give a message a user can act on, and nothing already stored may be
// lost: the open refuses without writing to the file, and once the cause is gone (the other
// program ends) the data is all there. docs/reliability.md lists what each case shows.
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"

#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <cstdio>
#include <gtest/gtest.h>

using namespace Qt::StringLiterals;

namespace {

using namespace rehab::storage;

// Generous for a loaded 2-core CI machine (the helper only opens a file).
constexpr int kProcessTimeoutMs = 30000;

QByteArray contentOf(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

void writeContent(const QString& path, const QByteArray& bytes) {
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    ASSERT_EQ(file.write(bytes), bytes.size());
}

class BadFilesTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        m_file = m_dir.filePath(u"clinic.sqlite"_s);
        auto db = Database::open(m_file);
        ASSERT_TRUE(db.has_value()) << db.error().message;
        // Enough patients and sessions for the file to span many pages.
        for (int i = 0; i < 60; ++i) {
            PatientRecord patient;
            patient.clinicId = u"P-%1"_s.arg(i);
            patient.displayName = u"Patient %1"_s.arg(i);
            patient.heightM = 1.7;
            patient.notes = QString(400, QLatin1Char('n'));
            auto id = (*db)->patients().add(patient);
            ASSERT_TRUE(id.has_value()) << id.error().message;
            SessionRecord session;
            session.patientId = *id;
            session.startedAtUtc = QDateTime::currentDateTimeUtc();
            session.exercise = u"Elbow flexion"_s;
            session.durationS = 60.0;
            session.sampleRateHz = 100.0;
            auto sid = (*db)->sessions().add(session);
            ASSERT_TRUE(sid.has_value()) << sid.error().message;
        }
        // Closing checkpoints the write-ahead log into the file.
    }

    /// Opens the file and reads every patient; returns the first error, empty if all worked.
    static std::string openAndRead(const QString& path, std::size_t* patientCount = nullptr) {
        auto db = Database::open(path);
        if (!db) {
            return db.error().message;
        }
        auto patients = (*db)->patients().all();
        if (!patients) {
            return patients.error().message;
        }
        if (patientCount != nullptr) {
            *patientCount = patients->size();
        }
        for (const auto& p : *patients) {
            if (auto sessions = (*db)->sessions().ofPatient(p.id); !sessions) {
                return sessions.error().message;
            }
        }
        auto integrity = (*db)->integrityCheck();
        if (!integrity) {
            return integrity.error().message;
        }
        return *integrity == u"ok"_s ? std::string() : integrity->toStdString();
    }

    QTemporaryDir m_dir;
    QString m_file;
};

TEST_F(BadFilesTest, TheIntactFileOpensWithAllItsData) {
    std::size_t count = 0;
    EXPECT_EQ(openAndRead(m_file, &count), "");
    EXPECT_EQ(count, 60u);
}

TEST_F(BadFilesTest, AFileCutShortGivesAMessageAndIsNotChanged) {
    const QByteArray intact = contentOf(m_file);
    ASSERT_GT(intact.size(), 8 * 4096);
    const QByteArray truncated = intact.left(intact.size() / 2);
    writeContent(m_file, truncated);
    const std::string message = openAndRead(m_file);
    std::printf("cut short: %s\n", message.c_str());
    EXPECT_FALSE(message.empty()) << "a truncated file was read as if it were whole";
    // In a clinician's words first, SQLite's after.
    EXPECT_EQ(message.rfind("The database file ", 0), 0U) << message;
    EXPECT_NE(message.find("is damaged. It was not changed. Restore it from your backup"),
              std::string::npos)
        << message;
    EXPECT_EQ(contentOf(m_file), truncated) << "the open changed the damaged file";
}

TEST_F(BadFilesTest, DamagedPagesGiveAMessageAndAreNotChanged) {
    QByteArray damaged = contentOf(m_file);
    ASSERT_GT(damaged.size(), 8 * 4096);
    // Every page after the first two overwritten with a pattern (the header and the schema page
    // stay, as when a disk loses sectors in the middle of the file).
    for (qsizetype i = 2 * 4096; i < damaged.size(); ++i) {
        damaged[i] = static_cast<char>(0xA5 ^ (i & 0xFF));
    }
    writeContent(m_file, damaged);
    const std::string message = openAndRead(m_file);
    std::printf("damaged pages: %s\n", message.c_str());
    EXPECT_FALSE(message.empty()) << "a damaged file was read as if it were whole";
    EXPECT_NE(message.find("is damaged. It was not changed."), std::string::npos) << message;
    EXPECT_EQ(contentOf(m_file), damaged) << "the open changed the damaged file";
}

TEST_F(BadFilesTest, ADamagedHeaderGivesAMessageAndIsNotChanged) {
    QByteArray damaged = contentOf(m_file);
    for (qsizetype i = 16; i < 100; ++i) { // the SQLite header after its magic string
        damaged[i] = static_cast<char>(0xFF);
    }
    writeContent(m_file, damaged);
    const std::string message = openAndRead(m_file);
    std::printf("damaged header: %s\n", message.c_str());
    EXPECT_FALSE(message.empty());
    EXPECT_NE(message.find("is not a database file, or its beginning is damaged. It was not "
                           "changed."),
              std::string::npos)
        << message;
    EXPECT_EQ(contentOf(m_file), damaged);
}

TEST_F(BadFilesTest, AnEmptyFileBecomesANewDatabaseWithoutAMessage) {
    // A zero-byte file holds nothing to lose (as left behind by a copy that failed at once); SQLite
    // treats it as a new database, and so does the store.
    const QString empty = m_dir.filePath(u"empty.sqlite"_s);
    writeContent(empty, QByteArray());
    std::size_t count = 99;
    EXPECT_EQ(openAndRead(empty, &count), "");
    EXPECT_EQ(count, 0u);
}

TEST_F(BadFilesTest, AFileLockedByAnotherProgramGivesAMessageAndKeepsItsData) {
    QProcess holder;
    holder.setProgram(QStringLiteral(REHAB_TEST_LOCK_HOLDER));
    holder.setArguments({m_file});
    holder.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    holder.start();
    ASSERT_TRUE(holder.waitForStarted(kProcessTimeoutMs));
    while (!holder.canReadLine()) {
        ASSERT_TRUE(holder.waitForReadyRead(kProcessTimeoutMs)) << "the lock holder did not start";
    }
    ASSERT_EQ(holder.readLine().trimmed(), "locked");

    const std::string message = openAndRead(m_file);
    std::printf("locked: %s\n", message.c_str());
    EXPECT_FALSE(message.empty());
    EXPECT_NE(message.find("is in use by another program"), std::string::npos) << message;
    // A recording started on the locked file fails at once with a message, and stores nothing.
    RecordingWriter writer(ConnectionSettings::sqlite(m_file));
    SessionRecord header;
    header.patientId = 1;
    header.startedAtUtc = QDateTime::currentDateTimeUtc();
    header.sampleRateHz = 100.0;
    const auto started = writer.start(header);
    EXPECT_FALSE(started.has_value());
    if (!started) {
        std::printf("locked, recording: %s\n", started.error().message.c_str());
        EXPECT_NE(started.error().message.find("is in use by another program"), std::string::npos)
            << started.error().message;
    }

    holder.closeWriteChannel();
    ASSERT_TRUE(holder.waitForFinished(kProcessTimeoutMs));
    EXPECT_EQ(holder.exitCode(), 0);
    std::size_t count = 0;
    EXPECT_EQ(openAndRead(m_file, &count), "");
    EXPECT_EQ(count, 60u);
}

} // namespace
