// AppSettings on a temporary INI file: defaults, round trips, refused values, and a hand-edited
// file whose bad keys fall back to their defaults and are reported by name.
#include "rehab/session/app_settings.h"
#include "rehab/session/clinician_identity.h"
#include "rehab/storage/database.h"

#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using rehab::session::AngleUnit;
using rehab::session::AppSettings;
using rehab::session::HeightUnit;
using rehab::session::PaperSize;
using rehab::storage::Backend;
using rehab::storage::ConnectionSettings;

namespace {

QString writeFile(const QTemporaryDir& dir, const QByteArray& text) {
    const QString path = dir.filePath(QStringLiteral("settings.conf"));
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(text);
    return path;
}

bool reports(const AppSettings& settings, const QString& key) {
    for (const auto& problem : settings.problems()) {
        if (problem.key == key)
            return true;
    }
    return false;
}

} // namespace

TEST(AppSettings, MissingFileGivesTheDefaults) {
    QTemporaryDir dir;
    AppSettings settings(dir.filePath(QStringLiteral("none.conf")));
    EXPECT_TRUE(settings.problems().empty());
    EXPECT_EQ(settings.language(), QStringLiteral("en"));
    EXPECT_EQ(settings.angleUnit(), AngleUnit::Degrees);
    EXPECT_EQ(settings.heightUnit(), HeightUnit::Centimetres);
    EXPECT_EQ(settings.sampleRateHz(), 100);
    EXPECT_EQ(settings.paperSize(), PaperSize::A4);
    EXPECT_TRUE(settings.pseudonymiseExports());
    EXPECT_TRUE(settings.clinicName().isEmpty());
    EXPECT_TRUE(settings.windowGeometry().isEmpty());
    const ConnectionSettings database = settings.database();
    EXPECT_EQ(database.backend, Backend::Sqlite);
    EXPECT_EQ(database.filePath, rehab::storage::Database::defaultFilePath());
}

TEST(AppSettings, EveryValueSurvivesAWriteAndARead) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("settings.conf"));
    {
        AppSettings settings(path);
        ASSERT_TRUE(settings.setLanguage(QStringLiteral("zh_CN")));
        settings.setAngleUnit(AngleUnit::Radians);
        settings.setHeightUnit(HeightUnit::FeetInches);
        ASSERT_TRUE(settings.setSampleRateHz(200));
        settings.setClinicName(QStringLiteral("Smith, Jones Physio"));
        settings.setClinicianName(QStringLiteral("Dr. Li"));
        settings.setPaperSize(PaperSize::Letter);
        settings.setPseudonymiseExports(false);
        settings.setWindowGeometry(QByteArray("\x01\x02geometry", 10));
        settings.setWindowState(QByteArray("state"));
        ConnectionSettings server = ConnectionSettings::postgreSql(
            QStringLiteral("db.clinic"), 6543, QStringLiteral("rehab"), QStringLiteral("physio"));
        server.sslMode = QStringLiteral("verify-full");
        server.sslRootCertPath = QStringLiteral("/etc/rehab/ca.crt");
        ASSERT_TRUE(settings.setDatabase(server));
        ASSERT_TRUE(settings.sync());
    }
    AppSettings settings(path);
    EXPECT_TRUE(settings.problems().empty())
        << settings.problemMessages().join(u'\n').toStdString();
    EXPECT_EQ(settings.language(), QStringLiteral("zh_CN"));
    EXPECT_EQ(settings.angleUnit(), AngleUnit::Radians);
    EXPECT_EQ(settings.heightUnit(), HeightUnit::FeetInches);
    EXPECT_EQ(settings.sampleRateHz(), 200);
    EXPECT_EQ(settings.clinicName(), QStringLiteral("Smith, Jones Physio"));
    EXPECT_EQ(settings.clinicianName(), QStringLiteral("Dr. Li"));
    EXPECT_EQ(settings.paperSize(), PaperSize::Letter);
    EXPECT_FALSE(settings.pseudonymiseExports());
    EXPECT_EQ(settings.windowGeometry(), QByteArray("\x01\x02geometry", 10));
    EXPECT_EQ(settings.windowState(), QByteArray("state"));
    const ConnectionSettings database = settings.database();
    EXPECT_EQ(database.backend, Backend::PostgreSql);
    EXPECT_EQ(database.host, QStringLiteral("db.clinic"));
    EXPECT_EQ(database.port, 6543);
    EXPECT_EQ(database.databaseName, QStringLiteral("rehab"));
    EXPECT_EQ(database.userName, QStringLiteral("physio"));
    EXPECT_EQ(database.sslMode, QStringLiteral("verify-full"));
    EXPECT_EQ(database.sslRootCertPath, QStringLiteral("/etc/rehab/ca.crt"));

    // No password key is ever written.
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    EXPECT_FALSE(file.readAll().toLower().contains("password"));
}

TEST(AppSettings, ValuesOutsideTheirRangeAreRefusedAndNothingChanges) {
    QTemporaryDir dir;
    AppSettings settings(dir.filePath(QStringLiteral("settings.conf")));
    ASSERT_TRUE(settings.setLanguage(QStringLiteral("de")));
    ASSERT_TRUE(settings.setSampleRateHz(50));
    EXPECT_FALSE(settings.setLanguage(QStringLiteral("fr")));
    EXPECT_FALSE(settings.setSampleRateHz(120));
    EXPECT_FALSE(settings.setDatabase(ConnectionSettings::sqlite(QString())));
    EXPECT_FALSE(settings.setDatabase(ConnectionSettings::postgreSql(
        QString(), 5432, QStringLiteral("rehab"), QStringLiteral("physio"))));
    const auto badPort = settings.setDatabase(ConnectionSettings::postgreSql(
        QStringLiteral("host"), 70000, QStringLiteral("rehab"), QStringLiteral("physio")));
    ASSERT_FALSE(badPort);
    EXPECT_NE(badPort.error().message.find("65535"), std::string::npos);
    EXPECT_EQ(settings.language(), QStringLiteral("de"));
    EXPECT_EQ(settings.sampleRateHz(), 50);
    EXPECT_EQ(settings.database().backend, Backend::Sqlite);
}

TEST(AppSettings, AHandEditedFileFallsBackToDefaultsAndNamesEachBadKey) {
    QTemporaryDir dir;
    const QString path = writeFile(dir, "[ui]\nlanguage=klingon\n"
                                        "[units]\nangle=gradians\nheight=ft_in\n"
                                        "[acquisition]\nsample_rate_hz=fast\n"
                                        "[reports]\npaper_size=A3\n"
                                        "[exports]\npseudonymise=maybe\n"
                                        "[clinic]\nname=Smith, Jones Physio\n"
                                        "logo=/no/such/logo.png\n"
                                        "[database]\nbackend=oracle\nport=99999\n");
    AppSettings settings(path);
    for (const char* key :
         {"ui/language", "units/angle", "acquisition/sample_rate_hz", "reports/paper_size",
          "exports/pseudonymise", "clinic/logo", "database/backend", "database/port"}) {
        EXPECT_TRUE(reports(settings, QString::fromLatin1(key))) << key;
    }
    EXPECT_FALSE(reports(settings, QStringLiteral("units/height")));
    EXPECT_EQ(settings.problems().size(), 8U);
    EXPECT_EQ(settings.problemMessages().size(), 8);
    EXPECT_TRUE(settings.problemMessages().join(u'\n').contains(QStringLiteral("gradians")));

    EXPECT_EQ(settings.language(), QStringLiteral("en"));
    EXPECT_EQ(settings.angleUnit(), AngleUnit::Degrees);
    EXPECT_EQ(settings.heightUnit(), HeightUnit::FeetInches); // the good key is kept
    EXPECT_EQ(settings.sampleRateHz(), 100);
    EXPECT_EQ(settings.paperSize(), PaperSize::A4);
    EXPECT_TRUE(settings.pseudonymiseExports());
    EXPECT_TRUE(settings.clinicLogoPath().isEmpty());
    // An unquoted comma makes QSettings read a list; the name is joined back, not lost.
    EXPECT_EQ(settings.clinicName(), QStringLiteral("Smith, Jones Physio"));
    EXPECT_EQ(settings.database().backend, Backend::Sqlite);
    EXPECT_EQ(settings.database().filePath, rehab::storage::Database::defaultFilePath());
}

TEST(AppSettings, AServerWithoutHostOrNameIsReportedAndTheLocalFileUsed) {
    QTemporaryDir dir;
    const QString path = writeFile(dir, "[database]\nbackend=postgresql\nport=5432\n");
    AppSettings settings(path);
    EXPECT_TRUE(reports(settings, QStringLiteral("database/host")));
    EXPECT_TRUE(reports(settings, QStringLiteral("database/name")));
    EXPECT_EQ(settings.database().backend, Backend::Sqlite);
}

TEST(AppSettings, LanguageCodesAreAcceptedInEitherSpelling) {
    QTemporaryDir dir;
    AppSettings settings(dir.filePath(QStringLiteral("settings.conf")));
    ASSERT_TRUE(settings.setLanguage(QStringLiteral("zh-cn")));
    EXPECT_EQ(settings.language(), QStringLiteral("zh_CN"));
}

TEST(AppSettings, AnUnwritableFileSaysSoWhenSynced) {
    AppSettings settings(QStringLiteral("/proc/rehabmotion-no-such-dir/settings.conf"));
    settings.setClinicName(QStringLiteral("x"));
    const auto result = settings.sync();
    ASSERT_FALSE(result);
    EXPECT_NE(result.error().message.find("Cannot write"), std::string::npos);
}

// Issue 18, item 5: one place names the acting clinician for the window, its dialogs and the CLI,
// in the documented order: --clinician, REHAB_CLINICIAN, the settings, the login.
TEST(ClinicianIdentity, TheOptionThenTheEnvironmentThenTheSettingsThenTheLogin) {
    using rehab::session::ClinicianIdentity;
    const QByteArray saved = qgetenv(rehab::session::kClinicianEnvironmentVariable);
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    AppSettings settings(dir.filePath(QStringLiteral("c.conf")));
    qunsetenv(rehab::session::kClinicianEnvironmentVariable);

    ClinicianIdentity identity = ClinicianIdentity::resolve(QString(), &settings);
    EXPECT_EQ(identity.source, ClinicianIdentity::Source::OsLogin);
    EXPECT_EQ(identity.name, ClinicianIdentity::osLoginName());
    EXPECT_FALSE(identity.name.isEmpty());

    settings.setClinicianName(QStringLiteral("Dr. Settings"));
    identity = ClinicianIdentity::resolve(QString(), &settings);
    EXPECT_EQ(identity.source, ClinicianIdentity::Source::Settings);
    EXPECT_EQ(identity.name, QStringLiteral("Dr. Settings"));

    qputenv(rehab::session::kClinicianEnvironmentVariable, "  Dr. Environment ");
    identity = ClinicianIdentity::resolve(QString(), &settings);
    EXPECT_EQ(identity.source, ClinicianIdentity::Source::Environment);
    EXPECT_EQ(identity.name, QStringLiteral("Dr. Environment"));
    EXPECT_EQ(identity.sourceText(), QStringLiteral("REHAB_CLINICIAN"));

    identity = ClinicianIdentity::resolve(QStringLiteral("Dr. Option"), &settings);
    EXPECT_EQ(identity.source, ClinicianIdentity::Source::Option);
    EXPECT_EQ(identity.name, QStringLiteral("Dr. Option"));
    // Blank is not a name: the next source answers.
    identity = ClinicianIdentity::resolve(QStringLiteral("   "), nullptr);
    EXPECT_EQ(identity.source, ClinicianIdentity::Source::Environment);

    if (saved.isNull())
        qunsetenv(rehab::session::kClinicianEnvironmentVariable);
    else
        qputenv(rehab::session::kClinicianEnvironmentVariable, saved);
}
