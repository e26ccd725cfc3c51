// The workstation's source options, run as a user would: a malformed replay file ends before the
// window opens with a message and a non-zero status; Bluetooth without an adapter still opens the
// window and says why no nodes can stream.
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"

#include <QDateTime>
#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace {

struct WorkstationRun {
    int exitCode = -1;
    bool finished = false;
    QString out;
    QString err;
};

/// Runs the workstation with `arguments`; its data and settings go into `home` so the user's are
/// never touched. With `virtualDisplay`, under xvfb-run (Qt 3D needs an X server to render).
WorkstationRun runWorkstation(const QStringList& arguments, const QTemporaryDir& home,
                              bool virtualDisplay) {
    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("QT3D_RENDERER"), QStringLiteral("opengl"));
    env.insert(QStringLiteral("HOME"), home.path());
    env.insert(QStringLiteral("XDG_DATA_HOME"), home.filePath(QStringLiteral("data")));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), home.filePath(QStringLiteral("config")));
    process.setProcessEnvironment(env);
    const QString program = QStringLiteral(REHAB_WORKSTATION_PATH);
    if (virtualDisplay) {
        process.start(QStringLiteral("xvfb-run"),
                      QStringList{QStringLiteral("-a"), QStringLiteral("-s"),
                                  QStringLiteral("-screen 0 1280x800x24"), program} +
                          arguments);
    } else {
        process.start(program, arguments);
    }
    WorkstationRun run;
    // Well inside the 20 s a test may take; the runs below need 1-5 s.
    run.finished = process.waitForFinished(18000);
    if (!run.finished) {
        process.kill();
        process.waitForFinished(2000);
    }
    run.exitCode = process.exitCode();
    run.out = QString::fromLocal8Bit(process.readAllStandardOutput());
    run.err = QString::fromLocal8Bit(process.readAllStandardError());
    return run;
}

} // namespace

TEST(WorkstationSources, AMalformedReplayFileEndsWithAMessageBeforeTheWindowOpens) {
    QTemporaryDir home;
    ASSERT_TRUE(home.isValid());
    const QString path = home.filePath(QStringLiteral("broken.csv"));
    {
        QFile file(path);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        file.write("# rehabmotion-raw 1\n# rate_hz 100\n# node 1 segment no_such_segment\n");
    }
    const WorkstationRun run =
        runWorkstation({QStringLiteral("--replay"), path, QStringLiteral("--database"),
                        home.filePath(QStringLiteral("db.sqlite"))},
                       home, false);
    ASSERT_TRUE(run.finished) << "the workstation did not exit";
    EXPECT_NE(run.exitCode, 0);
    EXPECT_TRUE(run.err.contains(QStringLiteral("Cannot replay"))) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(path)) << run.err.toStdString();
    // It ended before opening the database, so it did not create one.
    EXPECT_FALSE(QFile::exists(home.filePath(QStringLiteral("db.sqlite"))));
}

TEST(WorkstationSources, AMissingReplayFileAndABadSpeedAreRefused) {
    QTemporaryDir home;
    ASSERT_TRUE(home.isValid());
    const WorkstationRun missing = runWorkstation(
        {QStringLiteral("--replay"), home.filePath(QStringLiteral("nothing.csv"))}, home, false);
    ASSERT_TRUE(missing.finished);
    EXPECT_NE(missing.exitCode, 0);
    EXPECT_TRUE(missing.err.contains(QStringLiteral("Cannot replay"))) << missing.err.toStdString();

    const WorkstationRun badSpeed =
        runWorkstation({QStringLiteral("--replay"), home.filePath(QStringLiteral("nothing.csv")),
                        QStringLiteral("--speed"), QStringLiteral("-2")},
                       home, false);
    ASSERT_TRUE(badSpeed.finished);
    EXPECT_NE(badSpeed.exitCode, 0);
    EXPECT_TRUE(badSpeed.err.contains(QStringLiteral("--speed"))) << badSpeed.err.toStdString();

    const WorkstationRun badSource =
        runWorkstation({QStringLiteral("--source"), QStringLiteral("usb")}, home, false);
    ASSERT_TRUE(badSource.finished);
    EXPECT_NE(badSource.exitCode, 0);
    EXPECT_TRUE(badSource.err.contains(QStringLiteral("Unknown --source")))
        << badSource.err.toStdString();
}

TEST(WorkstationSources, HelpListsTheSourceOptions) {
    QTemporaryDir home;
    ASSERT_TRUE(home.isValid());
    const WorkstationRun run = runWorkstation({QStringLiteral("--help")}, home, false);
    ASSERT_TRUE(run.finished);
    EXPECT_EQ(run.exitCode, 0);
    for (const char* option : {"--source", "--replay", "--speed"}) {
        EXPECT_TRUE(run.out.contains(QLatin1String(option))) << option << "\n"
                                                             << run.out.toStdString();
    }
}

TEST(WorkstationSources, BluetoothWithoutAnAdapterStillOpensTheWindow) {
    if (QStandardPaths::findExecutable(QStringLiteral("xvfb-run")).isEmpty()) {
        GTEST_SKIP() << "xvfb-run is not installed: the window needs an X server for Qt 3D";
    }
    QTemporaryDir home;
    ASSERT_TRUE(home.isValid());
    const QString shot = home.filePath(QStringLiteral("ble.png"));
    const WorkstationRun run = runWorkstation(
        {QStringLiteral("--source"), QStringLiteral("ble"), QStringLiteral("--database"),
         home.filePath(QStringLiteral("db.sqlite")), QStringLiteral("--screenshot"), shot,
         QStringLiteral("--screenshot-delay-ms"), QStringLiteral("1500")},
        home, true);
    ASSERT_TRUE(run.finished) << "the workstation did not exit";
    EXPECT_EQ(run.exitCode, 0) << run.err.toStdString();
    EXPECT_TRUE(QFile::exists(shot));
    // This machine has no Bluetooth adapter (or it is off, or the scan fails): the source says so
    // and the window shows it, without blocking.
    EXPECT_TRUE(run.err.contains(QStringLiteral("Bluetooth"))) << run.err.toStdString();
}

TEST(WorkstationSources, ReplayingAStoredSessionThatDoesNotExistEndsWithAMessage) {
    QTemporaryDir home;
    ASSERT_TRUE(home.isValid());
    const QString database = home.filePath(QStringLiteral("db.sqlite"));
    const WorkstationRun missing =
        runWorkstation({QStringLiteral("--replay-session"), QStringLiteral("77"),
                        QStringLiteral("--database"), database},
                       home, false);
    ASSERT_TRUE(missing.finished) << "the workstation did not exit";
    EXPECT_NE(missing.exitCode, 0);
    EXPECT_TRUE(missing.err.contains(QStringLiteral("Cannot replay session 77")))
        << missing.err.toStdString();

    const WorkstationRun notAnId =
        runWorkstation({QStringLiteral("--replay-session"), QStringLiteral("seven")}, home, false);
    ASSERT_TRUE(notAnId.finished);
    EXPECT_EQ(notAnId.exitCode, 2);
    EXPECT_TRUE(notAnId.err.contains(QStringLiteral("--replay-session")))
        << notAnId.err.toStdString();

    const WorkstationRun twoSources =
        runWorkstation({QStringLiteral("--replay-session"), QStringLiteral("1"),
                        QStringLiteral("--source"), QStringLiteral("sim")},
                       home, false);
    ASSERT_TRUE(twoSources.finished);
    EXPECT_EQ(twoSources.exitCode, 2);
}

// The crash of issue 18: a raw CSV whose header says `# rate_hz 1e12` once imported without a word,
// and replaying it aborted the workstation with std::bad_alloc through Qt's event loop (the rate
// sized the rest detector's buffers). Now the file is refused at its line 2, and a stored session
// carrying such a rate (an old or hand-edited database) ends the replay with a message and a
// status of 2, not an abort.
TEST(WorkstationSources, AnImplausibleRateIsRefusedOnReplayOfAFileAndOfAStoredSession) {
    QTemporaryDir home;
    ASSERT_TRUE(home.isValid());
    const QString csv = home.filePath(QStringLiteral("crafted.csv"));
    {
        QFile file(csv);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        file.write("# rehabmotion-raw 1\n# rate_hz 1e12\n# node 1 segment pelvis\n"
                   "time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z\n"
                   "0,1,0,0,0,0,0,9.81,20,0,-40\n");
    }
    const WorkstationRun file =
        runWorkstation({QStringLiteral("--replay"), csv, QStringLiteral("--database"),
                        home.filePath(QStringLiteral("other.sqlite"))},
                       home, false);
    ASSERT_TRUE(file.finished) << "the workstation did not exit";
    EXPECT_NE(file.exitCode, 0) << file.err.toStdString();
    EXPECT_TRUE(file.err.contains(QStringLiteral("Line 2: the sampling rate 1e+12 Hz")))
        << file.err.toStdString();

    const QString database = home.filePath(QStringLiteral("crafted.sqlite"));
    std::int64_t sessionId = 0;
    {
        auto db = rehab::storage::Database::open(database);
        ASSERT_TRUE(db.has_value()) << db.error().message;
        rehab::storage::PatientRecord patient;
        patient.clinicId = QStringLiteral("C-1");
        patient.displayName = QStringLiteral("Crafted Rate");
        patient.heightM = 1.7;
        auto patientId = (*db)->patients().add(patient);
        ASSERT_TRUE(patientId.has_value());
        rehab::storage::SessionRecord header;
        header.patientId = *patientId;
        header.startedAtUtc = QDateTime::currentDateTimeUtc();
        header.sourceDescription = QStringLiteral("test");
        header.sampleRateHz = 100.0;
        header.nodes = {{1, QStringLiteral("n-1"), QStringLiteral("pelvis"), {}, {}}};
        rehab::storage::RecordingWriter writer(
            rehab::storage::ConnectionSettings::sqlite(database));
        auto id = writer.start(header);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        std::vector<rehab::motion::NodeSample> samples(100);
        for (std::size_t i = 0; i < samples.size(); ++i) {
            samples[i].nodeId = 1;
            samples[i].sample.timeS = 0.01 * static_cast<double>(i);
            samples[i].sample.accMPerS2 = {0.0, 0.0, 9.81};
        }
        writer.addSamples(samples);
        ASSERT_TRUE(writer.finish(1.0, {}).has_value());
        sessionId = *id;
    }
    {
        QSqlDatabase sql =
            QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("crafted"));
        sql.setDatabaseName(database);
        ASSERT_TRUE(sql.open());
        QSqlQuery update(sql);
        ASSERT_TRUE(
            update.exec(QStringLiteral("UPDATE sessions SET sample_rate_hz = 1e12 WHERE id = %1")
                            .arg(sessionId)));
        sql.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("crafted"));
    const WorkstationRun stored =
        runWorkstation({QStringLiteral("--replay-session"), QString::number(sessionId),
                        QStringLiteral("--database"), database},
                       home, false);
    ASSERT_TRUE(stored.finished) << "the workstation did not exit";
    EXPECT_EQ(stored.exitCode, 2) << stored.err.toStdString();
    EXPECT_TRUE(stored.err.contains(QStringLiteral("1e+12 Hz is outside 10-2000 Hz")))
        << stored.err.toStdString();
    EXPECT_FALSE(stored.err.contains(QStringLiteral("bad_alloc"))) << stored.err.toStdString();
}

TEST(WorkstationSettings, ABadPageOrLanguageIsRefusedWithTheChoices) {
    QTemporaryDir home;
    ASSERT_TRUE(home.isValid());
    const QString database = home.filePath(QStringLiteral("db.sqlite"));
    const WorkstationRun page = runWorkstation({QStringLiteral("--page"), QStringLiteral("reports"),
                                                QStringLiteral("--database"), database},
                                               home, false);
    ASSERT_TRUE(page.finished);
    EXPECT_EQ(page.exitCode, 2);
    EXPECT_TRUE(page.err.contains(QStringLiteral("patients, sensors, capture, replay or compare")))
        << page.err.toStdString();
    const WorkstationRun language =
        runWorkstation({QStringLiteral("--language"), QStringLiteral("fr"),
                        QStringLiteral("--database"), database},
                       home, false);
    ASSERT_TRUE(language.finished);
    EXPECT_EQ(language.exitCode, 2);
    EXPECT_TRUE(language.err.contains(QStringLiteral("en, zh_CN, de")))
        << language.err.toStdString();
    EXPECT_FALSE(QFile::exists(database)); // both ended before the database was opened
}

TEST(WorkstationSettings, TheSettingsFileChoosesTheDatabaseReportsABadValueAndKeepsTheLayout) {
    QTemporaryDir home;
    ASSERT_TRUE(home.isValid());
    const QString settings = home.filePath(QStringLiteral("rehab.conf"));
    const QString database = home.filePath(QStringLiteral("from-settings.sqlite"));
    {
        QFile file(settings);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        file.write("[units]\nangle=gradians\n[acquisition]\nsample_rate_hz=50\n[database]\n"
                   "backend=sqlite\nfile=" +
                   database.toUtf8() + "\n");
    }
    const WorkstationRun run = runWorkstation(
        {QStringLiteral("--settings"), settings, QStringLiteral("--page"),
         QStringLiteral("patients"), QStringLiteral("--language"), QStringLiteral("de"),
         QStringLiteral("--screenshot"), home.filePath(QStringLiteral("shot.png")),
         QStringLiteral("--screenshot-delay-ms"), QStringLiteral("500")},
        home, true);
    ASSERT_TRUE(run.finished) << "the workstation did not exit";
    EXPECT_EQ(run.exitCode, 0) << run.err.toStdString();
    EXPECT_TRUE(QFile::exists(database)); // the database of the settings, not the default one
    EXPECT_TRUE(run.err.contains(QStringLiteral("units/angle"))) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("gradians")));
    QFile file(settings);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray text = file.readAll();
    EXPECT_TRUE(text.contains("geometry=")) << text.toStdString(); // the layout was saved on quit
    EXPECT_TRUE(text.contains("state="));
    EXPECT_FALSE(text.contains("language=")); // --language does not change the setting
}
