// Crash safety with real child processes (storage_test_recorder): a recording killed with SIGKILL
// keeps everything it committed, the file passes PRAGMA integrity_check and the next open marks the
// session interrupted with usable data; a file size limit (a full disk) and a read-only file stop
// the writer with a clear error, keeping what was written.
#include "rehab/storage/database.h"
#include "test_backends.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace Qt::StringLiterals;

namespace {

using namespace rehab::storage;

// Generous for a loaded 2-core CI machine; the child reports a commit every ~0.5 s.
constexpr int kLineTimeoutMs = 15000;

/// A new database at `file` with one patient; sets `patientId`.
void createDatabaseWithPatient(const QString& file, const QString& clinicId,
                               std::int64_t& patientId) {
    auto db = Database::open(file);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    PatientRecord patient;
    patient.clinicId = clinicId;
    patient.displayName = u"Crash Test"_s;
    patient.heightM = 1.7;
    auto id = (*db)->patients().add(patient);
    ASSERT_TRUE(id.has_value()) << id.error().message;
    patientId = *id;
}

class CrashTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        m_file = m_dir.filePath(u"crash.sqlite"_s);
        createDatabaseWithPatient(m_file, u"P-CRASH"_s, m_patientId);
    }

    /// Starts the helper; its stdout is read line by line with readLine().
    void startChild(const QStringList& arguments) {
        m_child.setProgram(QStringLiteral(REHAB_TEST_RECORDER));
        m_child.setArguments(arguments);
        m_child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        m_child.start();
        ASSERT_TRUE(m_child.waitForStarted(kLineTimeoutMs)) << m_child.errorString().toStdString();
    }

    /// The next line of the child, or an empty string when it ended or timed out.
    QString readLine() {
        while (!m_child.canReadLine()) {
            if (m_child.state() != QProcess::Running && m_child.bytesAvailable() == 0)
                return {};
            if (!m_child.waitForReadyRead(kLineTimeoutMs) && !m_child.canReadLine())
                return m_child.canReadLine() ? QString()
                                             : QString::fromUtf8(m_child.readAll()).trimmed();
        }
        return QString::fromUtf8(m_child.readLine()).trimmed();
    }

    QTemporaryDir m_dir;
    QString m_file;
    std::int64_t m_patientId = 0;
    QProcess m_child;
};

TEST_F(CrashTest, KilledDuringARecordingLosesAtMostTheLastSecond) {
    startChild({u"record"_s, m_file, QString::number(m_patientId)});
    const QString first = readLine();
    ASSERT_TRUE(first.startsWith(u"session "_s)) << first.toStdString();
    const std::int64_t sessionId = first.mid(8).toLongLong();

    // Wait for four commits: enough to kill in the middle of a recording, not at its start.
    qint64 committedSamples = 0;
    std::vector<double> commitTimes;
    while (commitTimes.size() < 4) {
        const QString line = readLine();
        ASSERT_TRUE(line.startsWith(u"committed "_s)) << "child said: " << line.toStdString();
        const QStringList parts = line.split(u' ');
        ASSERT_EQ(parts.size(), 3);
        committedSamples = parts[1].toLongLong();
        commitTimes.push_back(parts[2].toDouble());
    }
    ASSERT_EQ(::kill(static_cast<pid_t>(m_child.processId()), SIGKILL), 0);
    ASSERT_TRUE(m_child.waitForFinished(kLineTimeoutMs));
    EXPECT_EQ(m_child.exitStatus(), QProcess::CrashExit);

    // Commits follow each other within a second of session time: at any moment at most that much
    // was uncommitted (the writer's interval is 0.5 s; the slack is a busy machine's).
    for (std::size_t i = 1; i < commitTimes.size(); ++i)
        EXPECT_LE(commitTimes[i] - commitTimes[i - 1], 1.0) << i;

    auto db = Database::open(m_file);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    auto integrity = (*db)->integrityCheck();
    ASSERT_TRUE(integrity.has_value());
    EXPECT_EQ(integrity->toStdString(), "ok");
    EXPECT_EQ((*db)->recoveredSessionIds(), std::vector<std::int64_t>{sessionId});
    auto session = (*db)->sessions().get(sessionId);
    ASSERT_TRUE(session.has_value()) << session.error().message;
    EXPECT_EQ(session->status, SessionStatus::Interrupted);
    EXPECT_GT(session->durationS, 1.0);

    auto info = (*db)->recordings().info(sessionId);
    ASSERT_TRUE(info.has_value());
    ASSERT_EQ(info->size(), 15U);
    qint64 survived = 0;
    for (const NodeRecordingInfo& node : *info)
        survived += node.sampleCount;
    // Everything reported committed survived; the child may have committed more after its report.
    EXPECT_GE(survived, committedSamples);
    auto samples = (*db)->recordings().rawSamples(sessionId, 7);
    ASSERT_TRUE(samples.has_value()) << samples.error().message;
    EXPECT_EQ(static_cast<qint64>(samples->size()), info->at(7).sampleCount);
    // The summaries were rebuilt from the committed angles.
    ASSERT_FALSE(session->ranges.empty());
    const auto elbow =
        std::find_if(session->ranges.begin(), session->ranges.end(), [](const auto& r) {
            return r.channel == rehab::motion::AngleChannel::ElbowRFlexion;
        });
    ASSERT_NE(elbow, session->ranges.end());
    EXPECT_GT(elbow->sampleCount, 100);
    // Opening again finds nothing more to recover.
    db->reset();
    auto again = Database::open(m_file);
    ASSERT_TRUE(again.has_value());
    EXPECT_TRUE((*again)->recoveredSessionIds().empty());
}

TEST_F(CrashTest, AFullDiskStopsTheRecordingWithAClearErrorAndKeepsWhatWasWritten) {
    const qint64 sizeNow = QFileInfo(m_file).size();
    // About 3 s of 15 nodes at 100 Hz fit in 1 MB more; the WAL file hits the limit first.
    startChild(
        {u"fill"_s, m_file, QString::number(m_patientId), QString::number(sizeNow + 1024 * 1024)});
    const QString first = readLine();
    ASSERT_TRUE(first.startsWith(u"session "_s)) << first.toStdString();
    const std::int64_t sessionId = first.mid(8).toLongLong();
    const QString error = readLine();
    ASSERT_TRUE(error.startsWith(u"error Recording stopped: "_s)) << error.toStdString();
    EXPECT_TRUE(error.contains(m_file)) << error.toStdString();
    EXPECT_TRUE(error.contains(u"What was recorded until then is kept."_s)) << error.toStdString();
    // In plain words first: a file size limit gives SQLITE_IOERR (a real full disk SQLITE_FULL),
    // both mapped in sql_connection.cpp.
    EXPECT_TRUE(error.contains(u"could not be written to the disk (it may be full"_s))
        << error.toStdString();
    const QString committed = readLine();
    ASSERT_TRUE(committed.startsWith(u"committed "_s)) << committed.toStdString();
    const qint64 committedSamples = committed.mid(10).toLongLong();
    EXPECT_GT(committedSamples, 0);
    ASSERT_TRUE(m_child.waitForFinished(kLineTimeoutMs));
    EXPECT_EQ(m_child.exitCode(), 3);

    auto db = Database::open(m_file);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    EXPECT_EQ((*db)->integrityCheck().value_or(QString()).toStdString(), "ok");
    auto session = (*db)->sessions().get(sessionId);
    ASSERT_TRUE(session.has_value());
    EXPECT_EQ(session->status, SessionStatus::Interrupted);
    auto info = (*db)->recordings().info(sessionId);
    ASSERT_TRUE(info.has_value());
    qint64 survived = 0;
    for (const NodeRecordingInfo& node : *info)
        survived += node.sampleCount;
    EXPECT_EQ(survived, committedSamples);
}

// A real full disk, not only a file size limit: a 4 MB tmpfs mounted for the test (root only; CI
// runs as root) holds the database; the recording fills it, stops with SQLite's FULL in plain
// words, and keeps every sample it reported committed.
TEST_F(CrashTest, AReallyFullFileSystemStopsTheRecordingAndKeepsWhatWasCommitted) {
    if (::geteuid() != 0)
        GTEST_SKIP() << "mounting a tmpfs needs root (CI runs as root)";
    const QString mountPoint = m_dir.filePath(u"small-disk"_s);
    ASSERT_TRUE(QDir().mkpath(mountPoint));
    const QByteArray where = mountPoint.toLocal8Bit();
    if (::mount("tmpfs", where.constData(), "tmpfs", 0, "size=4m,mode=0700") != 0)
        GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno)
                     << "): a container without CAP_SYS_ADMIN";
    struct Unmount {
        QByteArray path;
        ~Unmount() { ::umount2(path.constData(), MNT_DETACH); }
    } unmount{where};
    const QString file = mountPoint + u"/full.sqlite"_s;
    std::int64_t patientId = 0;
    createDatabaseWithPatient(file, u"P-FULL"_s, patientId);
    ASSERT_GT(patientId, 0);
    // No file size limit of its own (1 TB): only the file system's 4 MB binds.
    startChild({u"fill"_s, file, QString::number(patientId), QString::number(1LL << 40)});
    const QString first = readLine();
    ASSERT_TRUE(first.startsWith(u"session "_s)) << first.toStdString();
    const std::int64_t sessionId = first.mid(8).toLongLong();
    const QString error = readLine();
    ASSERT_TRUE(error.startsWith(u"error Recording stopped: "_s)) << error.toStdString();
    // SQLite's FULL (ENOSPC), not the IOERR a file size limit gives: its own plain words.
    EXPECT_TRUE(error.contains(u"The disk holding the database "_s + file + u" is full."_s))
        << error.toStdString();
    EXPECT_TRUE(error.contains(u"What was recorded until then is kept."_s)) << error.toStdString();
    const QString committed = readLine();
    ASSERT_TRUE(committed.startsWith(u"committed "_s)) << committed.toStdString();
    const qint64 committedSamples = committed.mid(10).toLongLong();
    EXPECT_GT(committedSamples, 0);
    ASSERT_TRUE(m_child.waitForFinished(kLineTimeoutMs));
    EXPECT_EQ(m_child.exitCode(), 3);

    // Copied off the full file system (opening writes: the recovery marks the session
    // interrupted), as IT would, with its WAL.
    const QString rescued = m_dir.filePath(u"rescued.sqlite"_s);
    for (const QString& suffix : {QString(), u"-wal"_s}) {
        if (QFileInfo::exists(file + suffix)) {
            ASSERT_TRUE(QFile::copy(file + suffix, rescued + suffix));
        }
    }
    auto db = Database::open(rescued);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    EXPECT_EQ((*db)->integrityCheck().value_or(QString()).toStdString(), "ok");
    auto info = (*db)->recordings().info(sessionId);
    ASSERT_TRUE(info.has_value()) << info.error().message;
    qint64 survived = 0;
    for (const NodeRecordingInfo& node : *info)
        survived += node.sampleCount;
    EXPECT_EQ(survived, committedSamples);
}

TEST_F(CrashTest, AReadOnlyFileIsRefusedWithAClearErrorAndLeftUnchanged) {
    // Readable by everyone, writable by nobody; the folder must let the unprivileged child in.
    ASSERT_EQ(::chmod(m_file.toLocal8Bit().constData(), 0444), 0);
    ASSERT_EQ(::chmod(m_dir.path().toLocal8Bit().constData(), 0755), 0);
    QFile file(m_file);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray before = file.readAll();
    file.close();

    startChild({u"readonly"_s, m_file, QString::number(m_patientId)});
    const QString open = readLine();
    EXPECT_TRUE(open.startsWith(u"open-error "_s)) << open.toStdString();
    EXPECT_TRUE(open.contains(u"read-only"_s)) << open.toStdString();
    EXPECT_TRUE(open.contains(u"cannot be written"_s) || open.contains(u"It was not changed"_s))
        << open.toStdString();
    const QString start = readLine();
    EXPECT_TRUE(start.startsWith(u"start-error "_s)) << start.toStdString();
    EXPECT_TRUE(start.contains(m_file)) << start.toStdString();
    ASSERT_TRUE(m_child.waitForFinished(kLineTimeoutMs));
    EXPECT_EQ(m_child.exitCode(), 3);

    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    EXPECT_EQ(file.readAll(), before);
    ::chmod(m_dir.path().toLocal8Bit().constData(), 0700);
}

} // namespace
