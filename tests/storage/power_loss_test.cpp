// Power loss, simulated: a SQLite VFS of the test's own (registered as the default, so that Qt's
// SQLite driver, which uses the system's libsqlite3, writes through it) passes every call to the
// real one and remembers each file's content as of its last successful xSync, which is all a disk
// guarantees to keep when the power goes. A "cut" writes those images into a fresh folder (a file
// never synced does not exist there; the -shm index is rebuilt by SQLite), which is then opened as
// the workstation would after the power came back. Every commit the storage reported done before
// the cut (a patient added, an audit entry, a recording batch confirmed by flush()) must be there.
// A control run with synchronous = NORMAL shows the simulation does drop unsynced commits.
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <cstdio>
#include <cstring>
#include <gtest/gtest.h>
#include <map>
#include <mutex>
#include <sqlite3.h>
#include <string>

using namespace Qt::StringLiterals;

namespace {

using namespace rehab::storage;

/// The VFS. One at a time (the test registers it for its own duration).
class PowerCutVfs {
public:
    PowerCutVfs() {
        s_instance = this;
        m_real = sqlite3_vfs_find(nullptr);
        m_vfs = *m_real;
        m_vfs.zName = "powercut";
        m_vfs.szOsFile = static_cast<int>(sizeof(File)) + m_real->szOsFile;
        m_vfs.xOpen = &PowerCutVfs::open;
        m_vfs.xDelete = &PowerCutVfs::remove;
        m_methods.iVersion = 3;
        m_methods.xClose = [](sqlite3_file* f) {
            File* file = asFile(f);
            const int rc = file->real->pMethods->xClose(file->real);
            file->path.~basic_string();
            return rc;
        };
        m_methods.xRead = [](sqlite3_file* f, void* buffer, int amount, sqlite3_int64 offset) {
            return real(f)->pMethods->xRead(real(f), buffer, amount, offset);
        };
        m_methods.xWrite = [](sqlite3_file* f, const void* data, int amount, sqlite3_int64 offset) {
            return real(f)->pMethods->xWrite(real(f), data, amount, offset);
        };
        m_methods.xTruncate = [](sqlite3_file* f, sqlite3_int64 size) {
            return real(f)->pMethods->xTruncate(real(f), size);
        };
        m_methods.xSync = [](sqlite3_file* f, int flags) {
            const int rc = real(f)->pMethods->xSync(real(f), flags);
            if (rc == SQLITE_OK)
                s_instance->remember(*asFile(f));
            return rc;
        };
        m_methods.xFileSize = [](sqlite3_file* f, sqlite3_int64* size) {
            return real(f)->pMethods->xFileSize(real(f), size);
        };
        m_methods.xLock = [](sqlite3_file* f, int lock) {
            return real(f)->pMethods->xLock(real(f), lock);
        };
        m_methods.xUnlock = [](sqlite3_file* f, int lock) {
            return real(f)->pMethods->xUnlock(real(f), lock);
        };
        m_methods.xCheckReservedLock = [](sqlite3_file* f, int* out) {
            return real(f)->pMethods->xCheckReservedLock(real(f), out);
        };
        m_methods.xFileControl = [](sqlite3_file* f, int op, void* arg) {
            return real(f)->pMethods->xFileControl(real(f), op, arg);
        };
        m_methods.xSectorSize = [](sqlite3_file* f) {
            return real(f)->pMethods->xSectorSize(real(f));
        };
        m_methods.xDeviceCharacteristics = [](sqlite3_file* f) {
            return real(f)->pMethods->xDeviceCharacteristics(real(f));
        };
        m_methods.xShmMap = [](sqlite3_file* f, int page, int size, int extend,
                               void volatile** out) {
            return real(f)->pMethods->xShmMap(real(f), page, size, extend, out);
        };
        m_methods.xShmLock = [](sqlite3_file* f, int offset, int n, int flags) {
            return real(f)->pMethods->xShmLock(real(f), offset, n, flags);
        };
        m_methods.xShmBarrier = [](sqlite3_file* f) {
            real(f)->pMethods->xShmBarrier(real(f));
        };
        m_methods.xShmUnmap = [](sqlite3_file* f, int deleteFlag) {
            return real(f)->pMethods->xShmUnmap(real(f), deleteFlag);
        };
        m_methods.xFetch = [](sqlite3_file* f, sqlite3_int64 offset, int amount, void** out) {
            return real(f)->pMethods->xFetch(real(f), offset, amount, out);
        };
        m_methods.xUnfetch = [](sqlite3_file* f, sqlite3_int64 offset, void* p) {
            return real(f)->pMethods->xUnfetch(real(f), offset, p);
        };
        m_registered = sqlite3_vfs_register(&m_vfs, 1) == SQLITE_OK;
    }
    ~PowerCutVfs() {
        sqlite3_vfs_register(m_real, 1);
        sqlite3_vfs_unregister(&m_vfs);
        s_instance = nullptr;
    }
    PowerCutVfs(const PowerCutVfs&) = delete;
    PowerCutVfs& operator=(const PowerCutVfs&) = delete;

    bool registered() const { return m_registered; }

    /// The power goes: the files of `folder` as the disk holds them (their content at their last
    /// sync) are written into `into` under the same names.
    void cut(const QString& folder, const QString& into) {
        QDir().mkpath(into);
        const std::string prefix = QDir(folder).absolutePath().toStdString() + "/";
        const std::lock_guard lock(m_mutex);
        for (const auto& [path, bytes] : m_durable) {
            if (path.rfind(prefix, 0) != 0 || path.ends_with("-shm"))
                continue;
            QFile file(QDir(into).filePath(QString::fromStdString(path.substr(prefix.size()))));
            EXPECT_TRUE(file.open(QIODevice::WriteOnly));
            file.write(bytes.data(), static_cast<qint64>(bytes.size()));
        }
    }

private:
    struct File {
        sqlite3_file base;
        sqlite3_file* real;
        std::string path;
    };

    static File* asFile(sqlite3_file* f) { return reinterpret_cast<File*>(f); }
    static sqlite3_file* real(sqlite3_file* f) { return asFile(f)->real; }

    static int open(sqlite3_vfs*, const char* name, sqlite3_file* f, int flags, int* outFlags) {
        File* file = asFile(f);
        file->real = reinterpret_cast<sqlite3_file*>(file + 1);
        sqlite3_vfs* realVfs = s_instance->m_real;
        const int rc = realVfs->xOpen(realVfs, name, file->real, flags, outFlags);
        if (rc != SQLITE_OK) {
            file->base.pMethods = nullptr;
            return rc;
        }
        new (&file->path) std::string(name != nullptr ? name : "");
        file->base.pMethods = &s_instance->m_methods;
        return SQLITE_OK;
    }

    static int remove(sqlite3_vfs*, const char* name, int syncDir) {
        {
            const std::lock_guard lock(s_instance->m_mutex);
            s_instance->m_durable.erase(name);
        }
        return s_instance->m_real->xDelete(s_instance->m_real, name, syncDir);
    }

    /// A successful sync: the file's whole content is now what the disk keeps.
    void remember(File& file) {
        sqlite3_int64 size = 0;
        if (file.real->pMethods->xFileSize(file.real, &size) != SQLITE_OK)
            return;
        std::string bytes(static_cast<std::size_t>(size), '\0');
        if (size > 0 && file.real->pMethods->xRead(file.real, bytes.data(), static_cast<int>(size),
                                                   0) != SQLITE_OK)
            return;
        const std::lock_guard lock(m_mutex);
        m_durable[file.path] = std::move(bytes);
    }

    static inline PowerCutVfs* s_instance = nullptr;
    sqlite3_vfs* m_real = nullptr;
    sqlite3_vfs m_vfs{};
    sqlite3_io_methods m_methods{};
    bool m_registered = false;
    std::mutex m_mutex;
    std::map<std::string, std::string> m_durable;
};

std::vector<rehab::motion::NodeSample> batch(double fromS, int count) {
    std::vector<rehab::motion::NodeSample> out;
    for (int i = 0; i < count; ++i) {
        rehab::motion::NodeSample s;
        s.nodeId = 3;
        s.sample.timeS = fromS + i * 0.01;
        s.sample.gyrRadPerS = {0.1, -0.2, 0.3};
        s.sample.accMPerS2 = {0.0, 0.0, 9.81};
        s.sample.magMicroT = {20.0, 0.0, -40.0};
        out.push_back(s);
    }
    return out;
}

PatientRecord patientNumber(int n) {
    PatientRecord p;
    p.clinicId = u"PL-%1"_s.arg(n);
    p.displayName = u"Power Loss %1"_s.arg(n);
    p.heightM = 1.7;
    return p;
}

struct Cut {
    QString folder;
    std::int64_t committedSamples = 0; ///< reported committed by flush() before the cut
    std::size_t patients = 0;          ///< patients().add() calls that had returned
    std::size_t auditEntries = 0;      ///< audit entries the log held before the cut
};

} // namespace

TEST(PowerLossTest, EveryCommitReportedDoneSurvivesACutDuringARecording) {
    PowerCutVfs vfs;
    ASSERT_TRUE(vfs.registered());
    QTemporaryDir live;
    QTemporaryDir cuts;
    ASSERT_TRUE(live.isValid() && cuts.isValid());
    const QString path = live.filePath(u"clinic.sqlite"_s);
    auto db = Database::open(path);
    ASSERT_TRUE(db.has_value()) << db.error().message;
    auto patientId = (*db)->patients().add(patientNumber(0));
    ASSERT_TRUE(patientId.has_value());
    std::size_t patients = 1;

    SessionRecord header;
    header.patientId = *patientId;
    header.startedAtUtc = QDateTime::currentDateTimeUtc();
    header.sourceDescription = u"power-loss test"_s;
    header.sampleRateHz = 100.0;
    header.nodes = {{3, u"n-3"_s, u"pelvis"_s, {}, {}}};
    RecordingWriter writer(ConnectionSettings::sqlite(path));
    auto sessionId = writer.start(header);
    ASSERT_TRUE(sessionId.has_value()) << sessionId.error().message;

    // 25 cuts during the recording, each after a confirmed batch and with the next batch queued or
    // being committed (the documented window: what is not yet committed may be lost).
    constexpr int kCuts = 25;
    std::vector<Cut> taken;
    double timeS = 0.0;
    for (int c = 0; c < kCuts; ++c) {
        writer.addSamples(batch(timeS, 150));
        timeS += 1.5;
        ASSERT_TRUE(writer.flush().has_value());
        if (c % 5 == 0) { // a clinical row and its audit entry on the UI's connection
            ASSERT_TRUE((*db)->patients().add(patientNumber(c + 1)).has_value());
            ++patients;
        }
        Cut cut;
        cut.committedSamples = writer.stats().committedSamples;
        cut.patients = patients;
        cut.auditEntries = (*db)->audit().entries()->size();
        writer.addSamples(batch(timeS, 150)); // queued: inside the window
        timeS += 1.5;
        cut.folder = cuts.filePath(u"cut-%1"_s.arg(c));
        vfs.cut(live.path(), cut.folder);
        taken.push_back(cut);
    }
    ASSERT_TRUE(writer.finish(timeS, {}).has_value());

    std::int64_t lost = 0;
    for (const Cut& cut : taken) {
        SCOPED_TRACE(cut.folder.toStdString());
        auto after = Database::open(QDir(cut.folder).filePath(u"clinic.sqlite"_s));
        ASSERT_TRUE(after.has_value()) << after.error().message;
        EXPECT_EQ((*after)->integrityCheck().value_or(u"failed"_s), u"ok"_s);
        auto stored = (*after)->recordings().rawSamples(*sessionId, 3);
        ASSERT_TRUE(stored.has_value()) << stored.error().message;
        lost += std::max<std::int64_t>(0, cut.committedSamples -
                                              static_cast<std::int64_t>(stored->size()));
        EXPECT_GE(static_cast<std::int64_t>(stored->size()), cut.committedSamples);
        EXPECT_GE((*after)->patients().all()->size(), cut.patients);
        EXPECT_GE((*after)->audit().entries()->size(), cut.auditEntries);
    }
    EXPECT_EQ(lost, 0);
    std::printf("[ power loss ] %d cuts, %lld committed samples lost\n", kCuts,
                static_cast<long long>(lost));
}

// The control: the same simulation with synchronous = NORMAL (what the workstation used before
// issue 18) loses commits that were reported done, so the test above could fail.
TEST(PowerLossTest, WithSynchronousNormalACutLosesReportedCommits) {
    PowerCutVfs vfs;
    ASSERT_TRUE(vfs.registered());
    QTemporaryDir live;
    QTemporaryDir cut;
    ASSERT_TRUE(live.isValid() && cut.isValid());
    const std::string path = live.filePath(u"plain.sqlite"_s).toStdString();
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    for (const char* sql :
         {"PRAGMA journal_mode = WAL", "PRAGMA synchronous = NORMAL", "CREATE TABLE t (x INTEGER)"})
        ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sql;
    constexpr int kCommits = 20;
    for (int i = 0; i < kCommits; ++i)
        ASSERT_EQ(sqlite3_exec(db, "INSERT INTO t VALUES (1)", nullptr, nullptr, nullptr),
                  SQLITE_OK);
    vfs.cut(live.path(), cut.path());
    sqlite3_close(db);

    sqlite3* after = nullptr;
    const std::string restored = QDir(cut.path()).filePath(u"plain.sqlite"_s).toStdString();
    int rows = 0;
    if (QFileInfo::exists(QString::fromStdString(restored)) &&
        sqlite3_open(restored.c_str(), &after) == SQLITE_OK) {
        sqlite3_stmt* count = nullptr;
        if (sqlite3_prepare_v2(after, "SELECT count(*) FROM t", -1, &count, nullptr) == SQLITE_OK &&
            sqlite3_step(count) == SQLITE_ROW)
            rows = sqlite3_column_int(count, 0);
        sqlite3_finalize(count);
    }
    sqlite3_close(after);
    EXPECT_LT(rows, kCommits) << "NORMAL kept every commit: the simulation would prove nothing";
}
