// File > Settings: every program setting (language, units, database location or clinic server,
// default sampling rate, clinic and report details, the export default) with OK, Apply and Cancel.
// Values are validated next to their fields; a new database location is opened once (the SQLite
// file, or the clinic server answering) before it is saved. Settings that only take effect on the
// next start (language, database, sampling rate) say so. Problems found in the settings file
// (a hand-edited or corrupt value) are listed at the top. The dialog is non-modal: capture goes on
// while it is open.
#pragma once

#include "rehab/motion/result.h"
#include "rehab/session/app_settings.h"

#include <QDialog>
#include <functional>

QT_BEGIN_NAMESPACE
class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;
class QSpinBox;
class QTabWidget;
QT_END_NAMESPACE

namespace rehab::ui {

class SettingsDialog : public QDialog {
    Q_OBJECT
public:
    /// Checks that a database location can be used (by default: opens it with
    /// session::checkDatabaseConnection).
    using DatabaseCheck = std::function<Result<void>(const storage::ConnectionSettings&)>;

    explicit SettingsDialog(session::AppSettings& settings, QWidget* parent = nullptr);

    /// Replaces the database check (tests).
    void setDatabaseCheck(DatabaseCheck check) { m_databaseCheck = std::move(check); }

    /// Validates the fields and writes them to the settings; false (with the message shown next
    /// to the field) if a value is refused, and then nothing is written.
    bool apply();
    /// Shows the stored settings in the fields again.
    void reload();

    // Object names the tests find these parts by (findChild); keep them stable:
    // - "settingsTabs" (QTabWidget)
    // - "settingsProblems" (QLabel)
    // - "languageCombo" (QComboBox)
    // - "angleUnitCombo" (QComboBox)
    // - "heightUnitCombo" (QComboBox)
    // - "sampleRateCombo" (QComboBox)
    // - "sqliteRadio" (QRadioButton)
    // - "serverRadio" (QRadioButton)
    // - "databaseFileEdit" (QLineEdit)
    // - "hostEdit" (QLineEdit)
    // - "portSpin" (QSpinBox)
    // - "databaseNameEdit" (QLineEdit)
    // - "userEdit" (QLineEdit)
    // - "sslModeCombo" (QComboBox): libpq's sslmode ("" for its default) and the CA file verify-ca
    //   / verify-full check against.
    // - "sslRootCertEdit" (QLineEdit)
    // - "databaseMessage" (QLabel)
    // - "clinicNameEdit" (QLineEdit)
    // - "clinicLogoEdit" (QLineEdit)
    // - "clinicLogoMessage" (QLabel)
    // - "clinicianEdit" (QLineEdit)
    // - "paperSizeCombo" (QComboBox)
    // - "pseudonymiseCheck" (QCheckBox)
    // - "settingsRestartNote" (QLabel)
    // - "settingsButtons" (QDialogButtonBox)

Q_SIGNALS:
    /// The settings were written (OK or Apply). `restartNeeded`: a setting that takes effect on
    /// the next start changed.
    void applied(bool restartNeeded);

protected:
    void changeEvent(QEvent* event) override;

private:
    QWidget* buildGeneralTab();
    QWidget* buildDatabaseTab();
    QWidget* buildClinicTab();
    void retranslate();
    void updateDatabaseFields();
    void updateRestartNote();
    void browseDatabaseFile();
    void browseLogo();
    bool checkDatabase();
    storage::ConnectionSettings enteredDatabase() const;
    bool restartSettingsChanged() const;

    session::AppSettings& m_settings;
    DatabaseCheck m_databaseCheck;
    /// A setting that takes effect on the next start was applied in this dialog.
    bool m_restartPending = false;

    QTabWidget* m_tabs = nullptr;
    QLabel* m_problemsLabel = nullptr;
    QLabel* m_languageLabel = nullptr;
    QLabel* m_angleUnitLabel = nullptr;
    QLabel* m_heightUnitLabel = nullptr;
    QLabel* m_sampleRateLabel = nullptr;
    QComboBox* m_language = nullptr;
    QComboBox* m_angleUnit = nullptr;
    QComboBox* m_heightUnit = nullptr;
    QComboBox* m_sampleRate = nullptr;
    QRadioButton* m_sqlite = nullptr;
    QRadioButton* m_server = nullptr;
    QLabel* m_fileLabel = nullptr;
    QLabel* m_hostLabel = nullptr;
    QLabel* m_portLabel = nullptr;
    QLabel* m_nameLabel = nullptr;
    QLabel* m_userLabel = nullptr;
    QLineEdit* m_databaseFile = nullptr;
    QPushButton* m_browseDatabase = nullptr;
    QLineEdit* m_host = nullptr;
    QSpinBox* m_port = nullptr;
    QLineEdit* m_databaseName = nullptr;
    QLineEdit* m_user = nullptr;
    QLabel* m_sslModeLabel = nullptr;
    QComboBox* m_sslMode = nullptr;
    QLabel* m_sslRootCertLabel = nullptr;
    QLineEdit* m_sslRootCert = nullptr;
    QLabel* m_passwordNote = nullptr;
    QPushButton* m_testDatabase = nullptr;
    QLabel* m_databaseMessage = nullptr;
    QLabel* m_clinicNameLabel = nullptr;
    QLabel* m_logoLabel = nullptr;
    QLabel* m_clinicianLabel = nullptr;
    QLabel* m_paperSizeLabel = nullptr;
    QLineEdit* m_clinicName = nullptr;
    QLineEdit* m_clinicLogo = nullptr;
    QPushButton* m_browseLogo = nullptr;
    QLabel* m_logoMessage = nullptr;
    QLineEdit* m_clinician = nullptr;
    QComboBox* m_paperSize = nullptr;
    QCheckBox* m_pseudonymise = nullptr;
    QLabel* m_restartLabel = nullptr;
    QDialogButtonBox* m_buttons = nullptr;
};

} // namespace rehab::ui
