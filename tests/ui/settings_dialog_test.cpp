// The settings dialog on a temporary settings file: every field round-trips through OK/Apply, a
// corrupt value in the file is reported and replaced, a database location that cannot be opened is
// refused and nothing is saved, and the About box and the shortcut list show what they must.
#include "rehab/session/app_settings.h"
#include "rehab/ui/about_dialog.h"
#include "rehab/ui/settings_dialog.h"
#include "test_widgets.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using rehab::test::child;

using rehab::session::AngleUnit;
using rehab::session::AppSettings;
using rehab::session::HeightUnit;
using rehab::session::PaperSize;
using rehab::ui::SettingsDialog;

namespace {

void selectData(QComboBox* combo, const QVariant& data) {
    const int index = combo->findData(data);
    ASSERT_GE(index, 0) << data.toString().toStdString();
    combo->setCurrentIndex(index);
}

void click(SettingsDialog& dialog, QDialogButtonBox::StandardButton which) {
    child<QDialogButtonBox>(dialog, "settingsButtons")->button(which)->click();
}

class SettingsDialogTest : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(m_dir.isValid()); }
    QString path(const char* name) const { return m_dir.filePath(QString::fromLatin1(name)); }
    QTemporaryDir m_dir;
};

} // namespace

TEST_F(SettingsDialogTest, EveryFieldRoundTripsThroughApply) {
    const QString settingsPath = path("settings.conf");
    const QString databasePath = path("clinic.sqlite");
    const QString logoPath = path("logo.png");
    QImage logo(16, 16, QImage::Format_RGB32);
    logo.fill(Qt::blue);
    ASSERT_TRUE(logo.save(logoPath));

    AppSettings settings(settingsPath);
    SettingsDialog dialog(settings);
    dialog.show();
    EXPECT_FALSE(dialog.isModal());
    EXPECT_FALSE(child<QLabel>(dialog, "settingsProblems")->isVisible());
    EXPECT_EQ(child<QComboBox>(dialog, "languageCombo")->currentData().toString(),
              QStringLiteral("en"));
    EXPECT_FALSE(child<QLabel>(dialog, "settingsRestartNote")->isVisible());

    selectData(child<QComboBox>(dialog, "languageCombo"), QStringLiteral("de"));
    EXPECT_TRUE(child<QLabel>(dialog, "settingsRestartNote")
                    ->isVisible()); // the language changes on restart: say so
    selectData(child<QComboBox>(dialog, "angleUnitCombo"), static_cast<int>(AngleUnit::Radians));
    selectData(child<QComboBox>(dialog, "heightUnitCombo"),
               static_cast<int>(HeightUnit::FeetInches));
    selectData(child<QComboBox>(dialog, "sampleRateCombo"), 200);
    child<QRadioButton>(dialog, "sqliteRadio")->setChecked(true);
    child<QLineEdit>(dialog, "databaseFileEdit")->setText(databasePath);
    child<QLineEdit>(dialog, "clinicNameEdit")->setText(QStringLiteral("Riverside Physio"));
    child<QLineEdit>(dialog, "clinicLogoEdit")->setText(logoPath);
    child<QLineEdit>(dialog, "clinicianEdit")->setText(QStringLiteral("A. Clinician"));
    selectData(child<QComboBox>(dialog, "paperSizeCombo"), static_cast<int>(PaperSize::Letter));
    child<QCheckBox>(dialog, "pseudonymiseCheck")->setChecked(false);

    QSignalSpy applied(&dialog, &SettingsDialog::applied);
    click(dialog, QDialogButtonBox::Apply);
    ASSERT_EQ(applied.count(), 1) << child<QLabel>(dialog, "databaseMessage")->text().toStdString();
    EXPECT_TRUE(applied.at(0).at(0).toBool()); // language, database and rate need a restart
    EXPECT_TRUE(dialog.isVisible());           // Apply keeps the dialog open
    EXPECT_TRUE(child<QLabel>(dialog, "settingsRestartNote")->isVisible());
    EXPECT_TRUE(QFile::exists(databasePath)); // the new database was opened (created) once

    AppSettings reread(settingsPath);
    EXPECT_TRUE(reread.problems().empty());
    EXPECT_EQ(reread.language(), QStringLiteral("de"));
    EXPECT_EQ(reread.angleUnit(), AngleUnit::Radians);
    EXPECT_EQ(reread.heightUnit(), HeightUnit::FeetInches);
    EXPECT_EQ(reread.sampleRateHz(), 200);
    EXPECT_EQ(reread.database().backend, rehab::storage::Backend::Sqlite);
    EXPECT_EQ(reread.database().filePath, databasePath);
    EXPECT_EQ(reread.clinicName(), QStringLiteral("Riverside Physio"));
    EXPECT_EQ(reread.clinicLogoPath(), logoPath);
    EXPECT_EQ(reread.clinicianName(), QStringLiteral("A. Clinician"));
    EXPECT_EQ(reread.paperSize(), PaperSize::Letter);
    EXPECT_FALSE(reread.pseudonymiseExports());

    // A new dialog on the same file shows the stored values.
    SettingsDialog again(reread);
    EXPECT_EQ(child<QComboBox>(again, "languageCombo")->currentData().toString(),
              QStringLiteral("de"));
    EXPECT_EQ(child<QComboBox>(again, "sampleRateCombo")->currentData().toInt(), 200);
    EXPECT_EQ(child<QLineEdit>(again, "databaseFileEdit")->text(), databasePath);
    EXPECT_EQ(child<QLineEdit>(again, "clinicNameEdit")->text(),
              QStringLiteral("Riverside Physio"));
    EXPECT_FALSE(child<QCheckBox>(again, "pseudonymiseCheck")->isChecked());

    // OK writes and closes; Cancel closes and writes nothing.
    again.show();
    child<QLineEdit>(again, "clinicNameEdit")->setText(QStringLiteral("Changed then cancelled"));
    click(again, QDialogButtonBox::Cancel);
    EXPECT_FALSE(again.isVisible());
    EXPECT_EQ(AppSettings(settingsPath).clinicName(), QStringLiteral("Riverside Physio"));
    again.show();
    child<QLineEdit>(again, "clinicNameEdit")->setText(QStringLiteral("Hillside Physio"));
    click(again, QDialogButtonBox::Ok);
    EXPECT_FALSE(again.isVisible());
    EXPECT_EQ(AppSettings(settingsPath).clinicName(), QStringLiteral("Hillside Physio"));
}

TEST_F(SettingsDialogTest, ACorruptValueIsReportedAndReplacedOnApply) {
    const QString settingsPath = path("settings.conf");
    {
        QFile file(settingsPath);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        file.write("[units]\nangle=gradians\n[acquisition]\nsample_rate_hz=-3\n");
    }
    AppSettings settings(settingsPath);
    SettingsDialog dialog(settings);
    dialog.show();
    ASSERT_TRUE(child<QLabel>(dialog, "settingsProblems")->isVisible());
    const QString problems = child<QLabel>(dialog, "settingsProblems")->text();
    EXPECT_TRUE(problems.contains(QStringLiteral("units/angle"))) << problems.toStdString();
    EXPECT_TRUE(problems.contains(QStringLiteral("gradians")));
    EXPECT_TRUE(problems.contains(QStringLiteral("acquisition/sample_rate_hz")));
    // The fields show the defaults that are used instead.
    EXPECT_EQ(child<QComboBox>(dialog, "angleUnitCombo")->currentData().toInt(),
              static_cast<int>(AngleUnit::Degrees));
    EXPECT_EQ(child<QComboBox>(dialog, "sampleRateCombo")->currentData().toInt(), 100);

    ASSERT_TRUE(dialog.apply());
    EXPECT_FALSE(child<QLabel>(dialog, "settingsProblems")->isVisible());
    AppSettings reread(settingsPath);
    EXPECT_TRUE(reread.problems().empty());
    EXPECT_EQ(reread.angleUnit(), AngleUnit::Degrees);
    EXPECT_EQ(reread.sampleRateHz(), 100);
}

TEST_F(SettingsDialogTest, ADatabaseThatCannotBeOpenedIsRefusedAndNothingIsSaved) {
    const QString settingsPath = path("settings.conf");
    const QString notADatabase = path("notes.sqlite");
    {
        QFile file(notADatabase);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        file.write("These are my notes, not a database.\n");
    }
    AppSettings settings(settingsPath);
    const QString before = settings.database().filePath;
    SettingsDialog dialog(settings);
    dialog.show();
    child<QLineEdit>(dialog, "clinicNameEdit")->setText(QStringLiteral("Not saved"));
    child<QLineEdit>(dialog, "databaseFileEdit")->setText(notADatabase);
    QSignalSpy applied(&dialog, &SettingsDialog::applied);
    click(dialog, QDialogButtonBox::Ok);
    EXPECT_EQ(applied.count(), 0);
    EXPECT_TRUE(dialog.isVisible()); // stays open with the message next to the field
    EXPECT_EQ(child<QTabWidget>(dialog, "settingsTabs")->currentIndex(), 1);
    ASSERT_TRUE(child<QLabel>(dialog, "databaseMessage")->isVisible());
    EXPECT_TRUE(child<QLabel>(dialog, "databaseMessage")
                    ->text()
                    .contains(QStringLiteral("cannot be used")));

    AppSettings reread(settingsPath);
    EXPECT_EQ(reread.database().filePath, before);
    EXPECT_TRUE(reread.clinicName().isEmpty()); // nothing at all was written
    QFile file(notADatabase);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    EXPECT_EQ(file.readAll(), QByteArray("These are my notes, not a database.\n")); // untouched
}

TEST_F(SettingsDialogTest, AServerIsCheckedBeforeItIsSavedAndNoPasswordIsAsked) {
    AppSettings settings(path("settings.conf"));
    SettingsDialog dialog(settings);
    std::vector<rehab::storage::ConnectionSettings> checked;
    dialog.setDatabaseCheck(
        [&checked](const rehab::storage::ConnectionSettings& connection) -> rehab::Result<void> {
            checked.push_back(connection);
            if (connection.host == QStringLiteral("down.clinic"))
                return rehab::fail("the server does not answer.");
            return {};
        });
    child<QRadioButton>(dialog, "serverRadio")->setChecked(true);
    EXPECT_FALSE(child<QLineEdit>(dialog, "databaseFileEdit")->isEnabled());
    EXPECT_TRUE(child<QLineEdit>(dialog, "hostEdit")->isEnabled());
    child<QLineEdit>(dialog, "hostEdit")->setText(QStringLiteral("down.clinic"));
    child<QLineEdit>(dialog, "databaseNameEdit")->setText(QStringLiteral("rehab"));
    child<QLineEdit>(dialog, "userEdit")->setText(QStringLiteral("physio"));
    child<QSpinBox>(dialog, "portSpin")->setValue(6543);
    EXPECT_FALSE(dialog.apply());
    EXPECT_TRUE(child<QLabel>(dialog, "databaseMessage")
                    ->text()
                    .contains(QStringLiteral("does not answer")));
    EXPECT_EQ(AppSettings(path("settings.conf")).database().backend,
              rehab::storage::Backend::Sqlite);

    child<QLineEdit>(dialog, "hostEdit")->setText(QStringLiteral("db.clinic"));
    // TLS as a clinic wants it (issue 18): verify-full against the clinic's CA.
    child<QComboBox>(dialog, "sslModeCombo")
        ->setCurrentIndex(
            child<QComboBox>(dialog, "sslModeCombo")->findData(QStringLiteral("verify-full")));
    child<QLineEdit>(dialog, "sslRootCertEdit")
        ->setText(QStringLiteral("/etc/rehab/clinic-ca.crt"));
    ASSERT_TRUE(dialog.apply());
    ASSERT_EQ(checked.size(), 2U);
    EXPECT_EQ(checked.back().port, 6543);
    EXPECT_EQ(checked.back().sslMode, QStringLiteral("verify-full"));
    const auto stored = AppSettings(path("settings.conf")).database();
    EXPECT_EQ(stored.backend, rehab::storage::Backend::PostgreSql);
    EXPECT_EQ(stored.host, QStringLiteral("db.clinic"));
    EXPECT_EQ(stored.userName, QStringLiteral("physio"));
    EXPECT_EQ(stored.sslMode, QStringLiteral("verify-full"));
    EXPECT_EQ(stored.sslRootCertPath, QStringLiteral("/etc/rehab/clinic-ca.crt"));
    {
        // Opened again, the dialog shows what is stored.
        SettingsDialog again(settings);
        EXPECT_EQ(child<QComboBox>(again, "sslModeCombo")->currentData().toString(),
                  QStringLiteral("verify-full"));
        EXPECT_EQ(child<QLineEdit>(again, "sslRootCertEdit")->text(),
                  QStringLiteral("/etc/rehab/clinic-ca.crt"));
    }
    // An unchanged location is not opened again.
    ASSERT_TRUE(dialog.apply());
    EXPECT_EQ(checked.size(), 2U);
    // No field of the dialog takes a password.
    for (const QLineEdit* edit : dialog.findChildren<QLineEdit*>())
        EXPECT_NE(edit->echoMode(), QLineEdit::Password) << edit->objectName().toStdString();
}

TEST_F(SettingsDialogTest, ALogoThatIsNotAnImageIsRefused) {
    AppSettings settings(path("settings.conf"));
    SettingsDialog dialog(settings);
    dialog.show();
    const QString text = path("logo.txt");
    QFile file(text);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("not an image");
    file.close();
    child<QLineEdit>(dialog, "clinicLogoEdit")->setText(text);
    EXPECT_FALSE(dialog.apply());
    EXPECT_TRUE(child<QLabel>(dialog, "clinicLogoMessage")->isVisible());
    EXPECT_EQ(child<QTabWidget>(dialog, "settingsTabs")->currentIndex(), 2);
    EXPECT_TRUE(AppSettings(path("settings.conf")).clinicLogoPath().isEmpty());
}

TEST(AboutDialog, ShowsVersionLicencesAndTheMedicalDeviceNotice) {
    rehab::ui::AboutDialog about;
    EXPECT_FALSE(about.isModal());
    const QString text = about.text();
    EXPECT_FALSE(rehab::ui::AboutDialog::version().isEmpty());
    EXPECT_TRUE(text.contains(rehab::ui::AboutDialog::version()));
    EXPECT_TRUE(text.contains(QString::fromLatin1(qVersion())));
    for (const char* needle :
         {"LGPL-3.0", "MPL-2.0", "CC0", "OFL-1.1", "CC BY 4.0", "doi:10.3390/data6070072", "Chen",
          "not a certified medical device"}) {
        EXPECT_TRUE(text.contains(QString::fromLatin1(needle))) << needle;
    }
}

TEST(KeyboardShortcutsDialog, ListsEveryActionWithAShortcut) {
    QAction record(QStringLiteral("&Record"));
    record.setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    QAction marker(QStringLiteral("Add &marker"));
    marker.setShortcut(QKeySequence(Qt::Key_M));
    QAction none(QStringLiteral("No shortcut"));
    rehab::ui::KeyboardShortcutsDialog dialog({&record, &none, &marker});
    ASSERT_EQ(child<QTableWidget>(dialog, "shortcutTable")->rowCount(), 2);
    EXPECT_EQ(child<QTableWidget>(dialog, "shortcutTable")->item(0, 0)->text(),
              QStringLiteral("Record"));
    EXPECT_EQ(child<QTableWidget>(dialog, "shortcutTable")->item(0, 1)->text(),
              QKeySequence(Qt::CTRL | Qt::Key_R).toString(QKeySequence::NativeText));
    EXPECT_EQ(child<QTableWidget>(dialog, "shortcutTable")->item(1, 0)->text(),
              QStringLiteral("Add marker"));
}
