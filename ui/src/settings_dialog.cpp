// The settings dialog: fields built once, their texts set in retranslate(), values read from and
// written to AppSettings (see the header).
#include "rehab/ui/settings_dialog.h"

#include "rehab/session/database_connection.h"
#include "rehab/session/user_message.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QImageReader>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>

using namespace Qt::StringLiterals;

namespace rehab::ui {

namespace {

void selectData(QComboBox* combo, const QVariant& data) {
    const int index = combo->findData(data);
    if (index >= 0)
        combo->setCurrentIndex(index);
}

QLabel* messageLabel(const QString& objectName) {
    auto* label = new QLabel;
    label->setObjectName(objectName);
    label->setWordWrap(true);
    label->setTextFormat(Qt::PlainText);
    label->setVisible(false);
    return label;
}

void showMessage(QLabel* label, const QString& text, bool error) {
    label->setText(text);
    label->setStyleSheet(error ? u"color: #b00020;"_s : u"color: #1b5e20;"_s);
    label->setVisible(!text.isEmpty());
}

} // namespace

SettingsDialog::SettingsDialog(session::AppSettings& settings, QWidget* parent)
    : QDialog(parent)
    , m_settings(settings)
    , m_databaseCheck(session::checkDatabaseConnection) {
    setObjectName(u"settingsDialog"_s);
    setModal(false);

    m_problemsLabel = messageLabel(u"settingsProblems"_s);
    m_tabs = new QTabWidget;
    m_tabs->setObjectName(u"settingsTabs"_s);
    m_tabs->addTab(buildGeneralTab(), QString());
    m_tabs->addTab(buildDatabaseTab(), QString());
    m_tabs->addTab(buildClinicTab(), QString());

    m_restartLabel = messageLabel(u"settingsRestartNote"_s);
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Apply |
                                     QDialogButtonBox::Cancel);
    m_buttons->setObjectName(u"settingsButtons"_s);
    connect(m_buttons->button(QDialogButtonBox::Ok), &QPushButton::clicked, this, [this] {
        if (apply())
            accept();
    });
    connect(m_buttons->button(QDialogButtonBox::Apply), &QPushButton::clicked, this,
            [this] { apply(); });
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_problemsLabel);
    layout->addWidget(m_tabs);
    layout->addWidget(m_restartLabel);
    layout->addWidget(m_buttons);

    retranslate();
    reload();
}

QWidget* SettingsDialog::buildGeneralTab() {
    auto* page = new QWidget;
    auto* form = new QFormLayout(page);

    m_language = new QComboBox;
    m_language->setObjectName(u"languageCombo"_s);
    // Each language in its own name, so that a user who cannot read the current one finds theirs.
    m_language->addItem(u"English"_s, u"en"_s);
    m_language->addItem(u"简体中文"_s, u"zh_CN"_s);
    m_language->addItem(u"Deutsch"_s, u"de"_s);
    m_languageLabel = new QLabel;
    m_languageLabel->setBuddy(m_language);
    form->addRow(m_languageLabel, m_language);

    m_angleUnit = new QComboBox;
    m_angleUnit->setObjectName(u"angleUnitCombo"_s);
    m_angleUnit->addItem(QString(), static_cast<int>(session::AngleUnit::Degrees));
    m_angleUnit->addItem(QString(), static_cast<int>(session::AngleUnit::Radians));
    m_angleUnitLabel = new QLabel;
    m_angleUnitLabel->setBuddy(m_angleUnit);
    form->addRow(m_angleUnitLabel, m_angleUnit);

    m_heightUnit = new QComboBox;
    m_heightUnit->setObjectName(u"heightUnitCombo"_s);
    m_heightUnit->addItem(QString(), static_cast<int>(session::HeightUnit::Centimetres));
    m_heightUnit->addItem(QString(), static_cast<int>(session::HeightUnit::FeetInches));
    m_heightUnitLabel = new QLabel;
    m_heightUnitLabel->setBuddy(m_heightUnit);
    form->addRow(m_heightUnitLabel, m_heightUnit);

    m_sampleRate = new QComboBox;
    m_sampleRate->setObjectName(u"sampleRateCombo"_s);
    for (int rate : session::AppSettings::supportedSampleRatesHz())
        m_sampleRate->addItem(QString(), rate);
    m_sampleRateLabel = new QLabel;
    m_sampleRateLabel->setBuddy(m_sampleRate);
    form->addRow(m_sampleRateLabel, m_sampleRate);

    for (QComboBox* combo : {m_language, m_sampleRate}) {
        connect(combo, &QComboBox::currentIndexChanged, this, &SettingsDialog::updateRestartNote);
    }
    return page;
}

QWidget* SettingsDialog::buildDatabaseTab() {
    auto* page = new QWidget;
    auto* layout = new QVBoxLayout(page);
    m_sqlite = new QRadioButton;
    m_sqlite->setObjectName(u"sqliteRadio"_s);
    m_server = new QRadioButton;
    m_server->setObjectName(u"serverRadio"_s);
    layout->addWidget(m_sqlite);

    auto* fileRow = new QHBoxLayout;
    m_fileLabel = new QLabel;
    m_databaseFile = new QLineEdit;
    m_databaseFile->setObjectName(u"databaseFileEdit"_s);
    m_databaseFile->setClearButtonEnabled(true);
    m_fileLabel->setBuddy(m_databaseFile);
    m_browseDatabase = new QPushButton;
    m_browseDatabase->setObjectName(u"browseDatabaseButton"_s);
    connect(m_browseDatabase, &QPushButton::clicked, this, &SettingsDialog::browseDatabaseFile);
    fileRow->addWidget(m_fileLabel);
    fileRow->addWidget(m_databaseFile, 1);
    fileRow->addWidget(m_browseDatabase);
    layout->addLayout(fileRow);

    layout->addWidget(m_server);
    auto* serverForm = new QFormLayout;
    m_host = new QLineEdit;
    m_host->setObjectName(u"hostEdit"_s);
    m_port = new QSpinBox;
    m_port->setObjectName(u"portSpin"_s);
    m_port->setRange(1, 65535);
    m_port->setValue(5432);
    m_databaseName = new QLineEdit;
    m_databaseName->setObjectName(u"databaseNameEdit"_s);
    m_user = new QLineEdit;
    m_user->setObjectName(u"userEdit"_s);
    m_hostLabel = new QLabel;
    m_portLabel = new QLabel;
    m_nameLabel = new QLabel;
    m_userLabel = new QLabel;
    m_hostLabel->setBuddy(m_host);
    m_portLabel->setBuddy(m_port);
    m_nameLabel->setBuddy(m_databaseName);
    m_userLabel->setBuddy(m_user);
    serverForm->addRow(m_hostLabel, m_host);
    serverForm->addRow(m_portLabel, m_port);
    serverForm->addRow(m_nameLabel, m_databaseName);
    serverForm->addRow(m_userLabel, m_user);
    // TLS as libpq spells it (docs/data-model.md): the modes are libpq's own words, not ours.
    m_sslMode = new QComboBox;
    m_sslMode->setObjectName(u"sslModeCombo"_s);
    m_sslMode->addItem(QString(), QString());
    for (const QString& mode : storage::ConnectionSettings::sslModes())
        m_sslMode->addItem(mode, mode);
    m_sslModeLabel = new QLabel;
    m_sslModeLabel->setBuddy(m_sslMode);
    serverForm->addRow(m_sslModeLabel, m_sslMode);
    m_sslRootCert = new QLineEdit;
    m_sslRootCert->setObjectName(u"sslRootCertEdit"_s);
    m_sslRootCertLabel = new QLabel;
    m_sslRootCertLabel->setBuddy(m_sslRootCert);
    serverForm->addRow(m_sslRootCertLabel, m_sslRootCert);
    layout->addLayout(serverForm);
    m_passwordNote = new QLabel;
    m_passwordNote->setWordWrap(true);
    layout->addWidget(m_passwordNote);

    auto* testRow = new QHBoxLayout;
    m_testDatabase = new QPushButton;
    m_testDatabase->setObjectName(u"testDatabaseButton"_s);
    connect(m_testDatabase, &QPushButton::clicked, this, [this] { checkDatabase(); });
    testRow->addWidget(m_testDatabase);
    testRow->addStretch(1);
    layout->addLayout(testRow);
    m_databaseMessage = messageLabel(u"databaseMessage"_s);
    layout->addWidget(m_databaseMessage);
    layout->addStretch(1);

    connect(m_sqlite, &QRadioButton::toggled, this, &SettingsDialog::updateDatabaseFields);
    for (QLineEdit* edit : {m_databaseFile, m_host, m_databaseName, m_user, m_sslRootCert}) {
        connect(edit, &QLineEdit::textEdited, this, [this] {
            showMessage(m_databaseMessage, QString(), false);
            updateRestartNote();
        });
    }
    connect(m_port, &QSpinBox::valueChanged, this, &SettingsDialog::updateRestartNote);
    connect(m_sslMode, &QComboBox::currentIndexChanged, this, &SettingsDialog::updateRestartNote);
    connect(m_server, &QRadioButton::toggled, this, &SettingsDialog::updateRestartNote);
    return page;
}

QWidget* SettingsDialog::buildClinicTab() {
    auto* page = new QWidget;
    auto* form = new QFormLayout(page);
    m_clinicName = new QLineEdit;
    m_clinicName->setObjectName(u"clinicNameEdit"_s);
    m_clinicNameLabel = new QLabel;
    m_clinicNameLabel->setBuddy(m_clinicName);
    form->addRow(m_clinicNameLabel, m_clinicName);

    auto* logoRow = new QHBoxLayout;
    m_clinicLogo = new QLineEdit;
    m_clinicLogo->setObjectName(u"clinicLogoEdit"_s);
    m_clinicLogo->setClearButtonEnabled(true);
    m_browseLogo = new QPushButton;
    m_browseLogo->setObjectName(u"browseLogoButton"_s);
    connect(m_browseLogo, &QPushButton::clicked, this, &SettingsDialog::browseLogo);
    connect(m_clinicLogo, &QLineEdit::textEdited, this,
            [this] { showMessage(m_logoMessage, QString(), false); });
    logoRow->addWidget(m_clinicLogo, 1);
    logoRow->addWidget(m_browseLogo);
    m_logoLabel = new QLabel;
    m_logoLabel->setBuddy(m_clinicLogo);
    form->addRow(m_logoLabel, logoRow);
    m_logoMessage = messageLabel(u"clinicLogoMessage"_s);
    form->addRow(QString(), m_logoMessage);

    m_clinician = new QLineEdit;
    m_clinician->setObjectName(u"clinicianEdit"_s);
    m_clinicianLabel = new QLabel;
    m_clinicianLabel->setBuddy(m_clinician);
    form->addRow(m_clinicianLabel, m_clinician);

    m_paperSize = new QComboBox;
    m_paperSize->setObjectName(u"paperSizeCombo"_s);
    m_paperSize->addItem(QString(), static_cast<int>(session::PaperSize::A4));
    m_paperSize->addItem(QString(), static_cast<int>(session::PaperSize::Letter));
    m_paperSizeLabel = new QLabel;
    m_paperSizeLabel->setBuddy(m_paperSize);
    form->addRow(m_paperSizeLabel, m_paperSize);

    m_pseudonymise = new QCheckBox;
    m_pseudonymise->setObjectName(u"pseudonymiseCheck"_s);
    form->addRow(QString(), m_pseudonymise);
    return page;
}

void SettingsDialog::retranslate() {
    setWindowTitle(tr("Settings"));
    m_tabs->setTabText(0, tr("General"));
    m_tabs->setTabText(1, tr("Database"));
    m_tabs->setTabText(2, tr("Clinic and reports"));

    m_languageLabel->setText(tr("&Language:"));
    m_language->setToolTip(tr("The language of the program. It changes when you restart "
                              "RehabMotion."));
    m_angleUnitLabel->setText(tr("&Angles in:"));
    m_angleUnit->setItemText(0, tr("Degrees"));
    m_angleUnit->setItemText(1, tr("Radians (research)"));
    m_angleUnit->setToolTip(tr("The unit of the live angle readout on the Capture page; curves, "
                               "tables and reports stay in degrees, as Table 1 gives them."));
    m_heightUnitLabel->setText(tr("&Height in:"));
    m_heightUnit->setToolTip(tr("How a patient's height is shown on the Patients page; it is "
                                "entered in centimetres."));
    m_heightUnit->setItemText(0, tr("Centimetres"));
    m_heightUnit->setItemText(1, tr("Feet and inches"));
    m_sampleRateLabel->setText(tr("Default &sampling rate:"));
    for (int i = 0; i < m_sampleRate->count(); ++i)
        m_sampleRate->setItemText(i, tr("%1 Hz").arg(m_sampleRate->itemData(i).toInt()));
    m_sampleRate->setToolTip(tr("How often each sensor node measures. The simulated suit and the "
                                "Bluetooth nodes use it from the next start."));

    m_sqlite->setText(tr("A database &file on this computer (SQLite)"));
    m_fileLabel->setText(tr("File:"));
    m_browseDatabase->setText(tr("&Browse..."));
    m_server->setText(tr("The clinic's database &server (PostgreSQL)"));
    m_hostLabel->setText(tr("Host:"));
    m_host->setToolTip(tr("The server's name or address, or the folder of its Unix socket."));
    m_portLabel->setText(tr("Port:"));
    m_nameLabel->setText(tr("Database:"));
    m_userLabel->setText(tr("User:"));
    m_sslModeLabel->setText(tr("Encryption (sslmode):"));
    m_sslMode->setItemText(0, tr("Default (prefer)"));
    m_sslMode->setToolTip(tr("Over a clinic's network choose verify-full: the connection is "
                             "encrypted and the server must prove it is the one named above."));
    m_sslRootCertLabel->setText(tr("CA certificate:"));
    m_sslRootCert->setToolTip(tr("The certificate of the authority that signed the server's "
                                 "certificate (empty: ~/.postgresql/root.crt)."));
    m_passwordNote->setText(tr("RehabMotion never stores a password. The server's password is "
                               "read from ~/.pgpass (or the file named by PGPASSFILE); ask your "
                               "administrator to set it up."));
    m_testDatabase->setText(tr("&Test connection"));
    m_testDatabase->setToolTip(tr("Opens the database once to check that it can be used."));

    m_clinicNameLabel->setText(tr("Clinic &name:"));
    m_logoLabel->setText(tr("Clinic &logo:"));
    m_clinicLogo->setToolTip(tr("An image file (PNG, JPEG or SVG) printed at the top of reports."));
    m_browseLogo->setText(tr("B&rowse..."));
    m_clinicianLabel->setText(tr("&Clinician:"));
    m_clinician->setToolTip(tr("Your name, printed on reports and written in the audit log."));
    m_paperSizeLabel->setText(tr("Report &paper size:"));
    m_paperSize->setItemText(0, tr("A4"));
    m_paperSize->setItemText(1, tr("Letter"));
    m_pseudonymise->setText(tr("&Pseudonymise exports by default (replace the patient's name)"));

    if (const QStringList problems = m_settings.problemMessages(); !problems.isEmpty())
        showMessage(m_problemsLabel, problems.join(u'\n'), true);
    updateRestartNote();
}

void SettingsDialog::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QDialog::changeEvent(event);
}

void SettingsDialog::reload() {
    selectData(m_language, m_settings.language());
    selectData(m_angleUnit, static_cast<int>(m_settings.angleUnit()));
    selectData(m_heightUnit, static_cast<int>(m_settings.heightUnit()));
    selectData(m_sampleRate, m_settings.sampleRateHz());

    const storage::ConnectionSettings database = m_settings.database();
    const bool sqlite = database.backend == storage::Backend::Sqlite;
    m_sqlite->setChecked(sqlite);
    m_server->setChecked(!sqlite);
    m_databaseFile->setText(sqlite ? database.filePath : session::defaultDatabaseFilePath());
    m_host->setText(database.host);
    m_port->setValue(database.port);
    m_databaseName->setText(database.databaseName);
    m_user->setText(database.userName);
    selectData(m_sslMode, database.sslMode);
    m_sslRootCert->setText(database.sslRootCertPath);
    showMessage(m_databaseMessage, QString(), false);

    m_clinicName->setText(m_settings.clinicName());
    m_clinicLogo->setText(m_settings.clinicLogoPath());
    showMessage(m_logoMessage, QString(), false);
    m_clinician->setText(m_settings.clinicianName());
    selectData(m_paperSize, static_cast<int>(m_settings.paperSize()));
    m_pseudonymise->setChecked(m_settings.pseudonymiseExports());
    updateDatabaseFields();
    updateRestartNote();
}

void SettingsDialog::updateDatabaseFields() {
    const bool sqlite = m_sqlite->isChecked();
    for (QWidget* widget :
         std::initializer_list<QWidget*>{m_fileLabel, m_databaseFile, m_browseDatabase}) {
        widget->setEnabled(sqlite);
    }
    for (QWidget* widget : std::initializer_list<QWidget*>{
             m_hostLabel, m_host, m_portLabel, m_port, m_nameLabel, m_databaseName, m_userLabel,
             m_user, m_sslModeLabel, m_sslMode, m_sslRootCertLabel, m_sslRootCert,
             m_passwordNote}) {
        widget->setEnabled(!sqlite);
    }
}

storage::ConnectionSettings SettingsDialog::enteredDatabase() const {
    if (m_sqlite->isChecked())
        return storage::ConnectionSettings::sqlite(m_databaseFile->text().trimmed());
    storage::ConnectionSettings server = storage::ConnectionSettings::postgreSql(
        m_host->text().trimmed(), m_port->value(), m_databaseName->text().trimmed(),
        m_user->text().trimmed());
    server.sslMode = m_sslMode->currentData().toString();
    server.sslRootCertPath = m_sslRootCert->text().trimmed();
    return server;
}

bool SettingsDialog::restartSettingsChanged() const {
    const storage::ConnectionSettings stored = m_settings.database();
    const storage::ConnectionSettings entered = enteredDatabase();
    const bool databaseChanged =
        stored.backend != entered.backend ||
        (entered.backend == storage::Backend::Sqlite
             ? stored.filePath != entered.filePath
             : stored.host != entered.host || stored.port != entered.port ||
                   stored.databaseName != entered.databaseName ||
                   stored.userName != entered.userName || stored.sslMode != entered.sslMode ||
                   stored.sslRootCertPath != entered.sslRootCertPath);
    return databaseChanged || m_language->currentData().toString() != m_settings.language() ||
           m_sampleRate->currentData().toInt() != m_settings.sampleRateHz();
}

void SettingsDialog::updateRestartNote() {
    if (!m_restartLabel)
        return;
    showMessage(m_restartLabel,
                m_restartPending || restartSettingsChanged()
                    ? tr("The language, the database and the sampling rate change when you "
                         "restart RehabMotion.")
                    : QString(),
                false);
}

void SettingsDialog::browseDatabaseFile() {
    auto* dialog =
        new QFileDialog(this, tr("Database file"), QFileInfo(m_databaseFile->text()).absolutePath(),
                        tr("RehabMotion databases (*.sqlite);;All files (*)"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setAcceptMode(QFileDialog::AcceptSave);
    dialog->setOption(QFileDialog::DontConfirmOverwrite);
    dialog->setDefaultSuffix(u"sqlite"_s);
    connect(dialog, &QFileDialog::fileSelected, this, [this](const QString& file) {
        m_databaseFile->setText(file);
        showMessage(m_databaseMessage, QString(), false);
        updateRestartNote();
    });
    dialog->open();
}

void SettingsDialog::browseLogo() {
    auto* dialog =
        new QFileDialog(this, tr("Clinic logo"), QFileInfo(m_clinicLogo->text()).absolutePath(),
                        tr("Images (*.png *.jpg *.jpeg *.svg)"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setFileMode(QFileDialog::ExistingFile);
    connect(dialog, &QFileDialog::fileSelected, this, [this](const QString& file) {
        m_clinicLogo->setText(file);
        showMessage(m_logoMessage, QString(), false);
    });
    dialog->open();
}

bool SettingsDialog::checkDatabase() {
    const storage::ConnectionSettings entered = enteredDatabase();
    if (entered.backend == storage::Backend::Sqlite && entered.filePath.isEmpty()) {
        showMessage(m_databaseMessage, tr("Choose the database file."), true);
        return false;
    }
    if (entered.backend == storage::Backend::PostgreSql &&
        (entered.host.isEmpty() || entered.databaseName.isEmpty())) {
        showMessage(m_databaseMessage,
                    tr("Enter the server's host and the name of the database on it."), true);
        return false;
    }
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const Result<void> result = m_databaseCheck(entered);
    QApplication::restoreOverrideCursor();
    if (!result) {
        showMessage(m_databaseMessage,
                    tr("This database cannot be used: %1 Nothing was changed; correct the "
                       "location or choose another one.")
                        .arg(session::userMessage(result.error())),
                    true);
        return false;
    }
    showMessage(m_databaseMessage, tr("The database can be used: %1").arg(entered.description()),
                false);
    return true;
}

bool SettingsDialog::apply() {
    // Validate everything first, so that a refused value leaves the stored settings untouched.
    const QString logo = m_clinicLogo->text().trimmed();
    if (!logo.isEmpty() && !QImageReader(logo).canRead()) {
        m_tabs->setCurrentIndex(2);
        showMessage(m_logoMessage,
                    tr("The logo %1 is not an image that can be read. Choose a PNG, JPEG or SVG "
                       "file, or leave the field empty.")
                        .arg(logo),
                    true);
        return false;
    }
    const storage::ConnectionSettings stored = m_settings.database();
    const storage::ConnectionSettings entered = enteredDatabase();
    const bool databaseChanged =
        stored.description() != entered.description() || stored.backend != entered.backend;
    // A bad database key in the file is replaced by what the fields show (the value in use).
    const bool databaseKeyBad =
        std::any_of(m_settings.problems().begin(), m_settings.problems().end(),
                    [](const session::SettingProblem& problem) {
                        return problem.key.startsWith(u"database/"_s);
                    });
    if (databaseChanged && !checkDatabase()) {
        m_tabs->setCurrentIndex(1);
        return false;
    }
    const bool restartNeeded = restartSettingsChanged();

    // The remaining setters refuse only values the fields cannot hold; report one if it happens.
    const auto refuse = [this](const Error& error) {
        showMessage(m_problemsLabel, session::userMessage(error), true);
        return false;
    };
    if (auto ok = m_settings.setLanguage(m_language->currentData().toString()); !ok)
        return refuse(ok.error());
    if (auto ok = m_settings.setSampleRateHz(m_sampleRate->currentData().toInt()); !ok)
        return refuse(ok.error());
    if (databaseChanged || databaseKeyBad) {
        if (auto ok = m_settings.setDatabase(entered); !ok)
            return refuse(ok.error());
    }
    m_settings.setAngleUnit(static_cast<session::AngleUnit>(m_angleUnit->currentData().toInt()));
    m_settings.setHeightUnit(static_cast<session::HeightUnit>(m_heightUnit->currentData().toInt()));
    m_settings.setClinicName(m_clinicName->text());
    m_settings.setClinicLogoPath(logo);
    m_settings.setClinicianName(m_clinician->text());
    m_settings.setPaperSize(static_cast<session::PaperSize>(m_paperSize->currentData().toInt()));
    m_settings.setPseudonymiseExports(m_pseudonymise->isChecked());
    if (auto ok = m_settings.sync(); !ok)
        return refuse(ok.error());
    // The values just written are good: the file's earlier problems are gone.
    m_settings.revalidate();
    if (m_settings.problems().empty())
        showMessage(m_problemsLabel, QString(), false);
    m_restartPending = m_restartPending || restartNeeded;
    updateRestartNote();
    Q_EMIT applied(restartNeeded);
    return true;
}

} // namespace rehab::ui
