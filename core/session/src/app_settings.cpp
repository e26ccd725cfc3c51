// The program's settings on a QSettings INI file, every value validated as it is read (see the
// header).
#include "rehab/session/app_settings.h"

#include "rehab/storage/database.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>
#include <QVariant>
#include <algorithm>
#include <optional>

using namespace Qt::StringLiterals;

namespace rehab::session {

namespace {

constexpr auto kLanguageKey = "ui/language";
constexpr auto kAngleUnitKey = "units/angle";
constexpr auto kHeightUnitKey = "units/height";
constexpr auto kSampleRateKey = "acquisition/sample_rate_hz";
constexpr auto kClinicNameKey = "clinic/name";
constexpr auto kClinicLogoKey = "clinic/logo";
constexpr auto kClinicianKey = "clinic/clinician";
constexpr auto kPaperSizeKey = "reports/paper_size";
constexpr auto kPseudonymiseKey = "exports/pseudonymise";
constexpr auto kGeometryKey = "window/geometry";
constexpr auto kStateKey = "window/state";
constexpr auto kBackendKey = "database/backend";
constexpr auto kFileKey = "database/file";
constexpr auto kHostKey = "database/host";
constexpr auto kPortKey = "database/port";
constexpr auto kNameKey = "database/name";
constexpr auto kUserKey = "database/user";
constexpr auto kSslModeKey = "database/sslmode";
constexpr auto kSslRootCertKey = "database/sslrootcert";

constexpr int kDefaultSampleRateHz = 100;
constexpr int kDefaultPort = 5432;

/// A value as text. An unquoted comma in a hand-edited INI file makes QSettings read a list
/// ("Smith, Jones Physio"); such a value is joined back rather than lost.
std::optional<QString> readText(const QSettings& settings, const char* key) {
    const QString name = QString::fromLatin1(key);
    if (!settings.contains(name))
        return std::nullopt;
    const QVariant value = settings.value(name);
    if (value.typeId() == QMetaType::QStringList)
        return value.toStringList().join(u", "_s);
    return value.toString();
}

/// The key's value parsed, or nothing when it is missing or bad (C++20 has no optional::and_then).
template <typename Parse>
auto readParsed(const QSettings& settings, const char* key, Parse parse)
    -> decltype(parse(QString())) {
    if (const auto text = readText(settings, key))
        return parse(*text);
    return std::nullopt;
}

std::optional<QString> parseLanguage(const QString& text) {
    QString code = text.trimmed();
    code.replace(u'-', u'_');
    for (const QString& supported : AppSettings::supportedLanguages()) {
        if (code.compare(supported, Qt::CaseInsensitive) == 0)
            return supported;
    }
    return std::nullopt;
}

std::optional<AngleUnit> parseAngleUnit(const QString& text) {
    const QString value = text.trimmed().toLower();
    if (value == u"degrees"_s)
        return AngleUnit::Degrees;
    if (value == u"radians"_s)
        return AngleUnit::Radians;
    return std::nullopt;
}

std::optional<HeightUnit> parseHeightUnit(const QString& text) {
    const QString value = text.trimmed().toLower();
    if (value == u"cm"_s)
        return HeightUnit::Centimetres;
    if (value == u"ft_in"_s)
        return HeightUnit::FeetInches;
    return std::nullopt;
}

std::optional<PaperSize> parsePaperSize(const QString& text) {
    const QString value = text.trimmed().toLower();
    if (value == u"a4"_s)
        return PaperSize::A4;
    if (value == u"letter"_s)
        return PaperSize::Letter;
    return std::nullopt;
}

std::optional<bool> parseBool(const QString& text) {
    const QString value = text.trimmed().toLower();
    if (value == u"true"_s || value == u"1"_s || value == u"yes"_s)
        return true;
    if (value == u"false"_s || value == u"0"_s || value == u"no"_s)
        return false;
    return std::nullopt;
}

std::optional<int> parseSampleRate(const QString& text) {
    bool ok = false;
    const int rate = text.trimmed().toInt(&ok);
    const auto rates = AppSettings::supportedSampleRatesHz();
    if (!ok || std::find(rates.begin(), rates.end(), rate) == rates.end())
        return std::nullopt;
    return rate;
}

std::optional<int> parsePort(const QString& text) {
    bool ok = false;
    const int port = text.trimmed().toInt(&ok);
    if (!ok || port < 1 || port > 65535)
        return std::nullopt;
    return port;
}

std::optional<storage::Backend> parseBackend(const QString& text) {
    const QString value = text.trimmed().toLower();
    if (value == u"sqlite"_s)
        return storage::Backend::Sqlite;
    if (value == u"postgresql"_s)
        return storage::Backend::PostgreSql;
    return std::nullopt;
}

QString sampleRatesText() {
    QStringList rates;
    for (int rate : AppSettings::supportedSampleRatesHz())
        rates << QString::number(rate);
    return rates.join(u", "_s);
}

} // namespace

QStringList AppSettings::supportedLanguages() {
    return {u"en"_s, u"zh_CN"_s, u"de"_s};
}

std::vector<int> AppSettings::supportedSampleRatesHz() {
    return {50, 100, 200};
}

QString AppSettings::defaultFilePath() {
    return QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation) +
           u"/rehabmotion.conf"_s;
}

AppSettings::AppSettings()
    : AppSettings(defaultFilePath()) {}

AppSettings::AppSettings(const QString& filePath)
    : m_settings(std::make_unique<QSettings>(filePath, QSettings::IniFormat)) {
    checkAll();
}

AppSettings::~AppSettings() = default;

QString AppSettings::filePath() const {
    return m_settings->fileName();
}

void AppSettings::revalidate() {
    m_settings->sync();
    checkAll();
}

void AppSettings::checkAll() {
    m_problems.clear();
    if (m_settings->status() == QSettings::FormatError) {
        m_problems.push_back({QString(), QString(), tr("a settings file in INI format")});
        return;
    }
    const auto check = [this](const char* key, auto parse, const QString& expected) {
        if (const auto text = readText(*m_settings, key); text && !parse(*text))
            m_problems.push_back({QString::fromLatin1(key), *text, expected});
    };
    check(kLanguageKey, parseLanguage, supportedLanguages().join(u", "_s));
    check(kAngleUnitKey, parseAngleUnit, tr("degrees or radians"));
    check(kHeightUnitKey, parseHeightUnit, tr("cm or ft_in"));
    check(kSampleRateKey, parseSampleRate, tr("%1 (Hz)").arg(sampleRatesText()));
    check(kPaperSizeKey, parsePaperSize, tr("A4 or Letter"));
    check(kPseudonymiseKey, parseBool, tr("true or false"));
    check(kBackendKey, parseBackend, tr("sqlite or postgresql"));
    check(kPortKey, parsePort, tr("a port number from 1 to 65535"));
    if (const auto logo = readText(*m_settings, kClinicLogoKey);
        logo && !logo->isEmpty() && !QFileInfo(*logo).isReadable()) {
        m_problems.push_back({QString::fromLatin1(kClinicLogoKey), *logo,
                              tr("an image file that exists and can be read")});
    }
    const auto backend = readParsed(*m_settings, kBackendKey, parseBackend);
    if (backend == storage::Backend::PostgreSql) {
        if (readText(*m_settings, kHostKey).value_or(QString()).trimmed().isEmpty()) {
            m_problems.push_back({QString::fromLatin1(kHostKey), QString(),
                                  tr("the clinic server's host name (PostgreSQL)")});
        }
        if (readText(*m_settings, kNameKey).value_or(QString()).trimmed().isEmpty()) {
            m_problems.push_back({QString::fromLatin1(kNameKey), QString(),
                                  tr("the clinic server's database name (PostgreSQL)")});
        }
    }
}

QStringList AppSettings::problemMessages() const {
    QStringList messages;
    for (const SettingProblem& problem : m_problems) {
        if (problem.key.isEmpty()) {
            messages << QCoreApplication::translate(
                            "rehab::session::AppSettings",
                            "The settings file %1 cannot be read; the defaults are used. Fix or "
                            "delete the file, or save the settings again in File > Settings.")
                            .arg(filePath());
            continue;
        }
        messages << QCoreApplication::translate(
                        "rehab::session::AppSettings",
                        "The setting %1 in %2 is '%3', but it must be %4. The default is used "
                        "until you change it in File > Settings.")
                        .arg(problem.key, filePath(), problem.value, problem.expected);
    }
    return messages;
}

Result<void> AppSettings::sync() {
    m_settings->sync();
    if (m_settings->status() == QSettings::AccessError) {
        return fail(ErrorCode::Io,
                    REHAB_TR_NOOP("rehab::session::AppSettings",
                                  "Cannot write the settings file %1. Check that its folder exists "
                                  "and that you may write to it."),
                    filePath());
    }
    return {};
}

QString AppSettings::language() const {
    return readParsed(*m_settings, kLanguageKey, parseLanguage).value_or(u"en"_s);
}

Result<void> AppSettings::setLanguage(const QString& code) {
    const auto language = parseLanguage(code);
    if (!language) {
        return fail(tr("The language '%1' is not available; choose one of %2.")
                        .arg(code, supportedLanguages().join(u", "_s))
                        .toStdString());
    }
    m_settings->setValue(QString::fromLatin1(kLanguageKey), *language);
    return {};
}

AngleUnit AppSettings::angleUnit() const {
    return readParsed(*m_settings, kAngleUnitKey, parseAngleUnit).value_or(AngleUnit::Degrees);
}

void AppSettings::setAngleUnit(AngleUnit unit) {
    m_settings->setValue(QString::fromLatin1(kAngleUnitKey), toString(unit));
}

HeightUnit AppSettings::heightUnit() const {
    return readParsed(*m_settings, kHeightUnitKey, parseHeightUnit)
        .value_or(HeightUnit::Centimetres);
}

void AppSettings::setHeightUnit(HeightUnit unit) {
    m_settings->setValue(QString::fromLatin1(kHeightUnitKey), toString(unit));
}

storage::ConnectionSettings AppSettings::database() const {
    const auto fallback = storage::ConnectionSettings::sqlite(storage::Database::defaultFilePath());
    const auto backendText = readText(*m_settings, kBackendKey);
    const auto backend = backendText ? backendText->isEmpty()
                                           ? std::optional(storage::Backend::Sqlite)
                                           : parseBackend(*backendText)
                                     : std::optional(storage::Backend::Sqlite);
    if (!backend)
        return fallback;
    if (*backend == storage::Backend::Sqlite) {
        const QString file = readText(*m_settings, kFileKey).value_or(QString()).trimmed();
        return file.isEmpty() ? fallback : storage::ConnectionSettings::sqlite(file);
    }
    const QString host = readText(*m_settings, kHostKey).value_or(QString()).trimmed();
    const QString name = readText(*m_settings, kNameKey).value_or(QString()).trimmed();
    if (host.isEmpty() || name.isEmpty())
        return fallback;
    const int port = readParsed(*m_settings, kPortKey, parsePort).value_or(kDefaultPort);
    storage::ConnectionSettings server = storage::ConnectionSettings::postgreSql(
        host, port, name, readText(*m_settings, kUserKey).value_or(QString()).trimmed());
    // An unknown mode is kept as written: opening the database then refuses it with a message
    // naming the mode, rather than connecting with less protection than was asked for.
    server.sslMode = readText(*m_settings, kSslModeKey).value_or(QString()).trimmed();
    server.sslRootCertPath = readText(*m_settings, kSslRootCertKey).value_or(QString()).trimmed();
    return server;
}

Result<void> AppSettings::setDatabase(const storage::ConnectionSettings& connection) {
    if (connection.backend == storage::Backend::Sqlite) {
        if (connection.filePath.trimmed().isEmpty())
            return fail(tr("Choose the database file.").toStdString());
    } else {
        if (connection.host.trimmed().isEmpty())
            return fail(tr("Enter the clinic server's host name.").toStdString());
        if (connection.databaseName.trimmed().isEmpty())
            return fail(tr("Enter the name of the database on the clinic server.").toStdString());
        if (connection.port < 1 || connection.port > 65535)
            return fail(tr("The server port must be from 1 to 65535.").toStdString());
    }
    // ConnectionSettings writes the same keys as the ones read above, never a password.
    connection.toSettings(*m_settings);
    return {};
}

int AppSettings::sampleRateHz() const {
    return readParsed(*m_settings, kSampleRateKey, parseSampleRate).value_or(kDefaultSampleRateHz);
}

Result<void> AppSettings::setSampleRateHz(int rateHz) {
    if (!parseSampleRate(QString::number(rateHz))) {
        return fail(tr("The sampling rate must be one of %1 Hz, not %2 Hz.")
                        .arg(sampleRatesText())
                        .arg(rateHz)
                        .toStdString());
    }
    m_settings->setValue(QString::fromLatin1(kSampleRateKey), rateHz);
    return {};
}

QString AppSettings::clinicName() const {
    return readText(*m_settings, kClinicNameKey).value_or(QString()).trimmed();
}

void AppSettings::setClinicName(const QString& name) {
    m_settings->setValue(QString::fromLatin1(kClinicNameKey), name.trimmed());
}

QString AppSettings::clinicLogoPath() const {
    const QString path = readText(*m_settings, kClinicLogoKey).value_or(QString()).trimmed();
    return path.isEmpty() || QFileInfo(path).isReadable() ? path : QString();
}

void AppSettings::setClinicLogoPath(const QString& path) {
    m_settings->setValue(QString::fromLatin1(kClinicLogoKey), path.trimmed());
}

QString AppSettings::clinicianName() const {
    return readText(*m_settings, kClinicianKey).value_or(QString()).trimmed();
}

void AppSettings::setClinicianName(const QString& name) {
    m_settings->setValue(QString::fromLatin1(kClinicianKey), name.trimmed());
}

PaperSize AppSettings::paperSize() const {
    return readParsed(*m_settings, kPaperSizeKey, parsePaperSize).value_or(PaperSize::A4);
}

void AppSettings::setPaperSize(PaperSize size) {
    m_settings->setValue(QString::fromLatin1(kPaperSizeKey), toString(size));
}

bool AppSettings::pseudonymiseExports() const {
    return readParsed(*m_settings, kPseudonymiseKey, parseBool).value_or(true);
}

void AppSettings::setPseudonymiseExports(bool pseudonymise) {
    m_settings->setValue(QString::fromLatin1(kPseudonymiseKey), pseudonymise);
}

QByteArray AppSettings::windowGeometry() const {
    return m_settings->value(QString::fromLatin1(kGeometryKey)).toByteArray();
}

void AppSettings::setWindowGeometry(const QByteArray& geometry) {
    m_settings->setValue(QString::fromLatin1(kGeometryKey), geometry);
}

QByteArray AppSettings::windowState() const {
    return m_settings->value(QString::fromLatin1(kStateKey)).toByteArray();
}

void AppSettings::setWindowState(const QByteArray& state) {
    m_settings->setValue(QString::fromLatin1(kStateKey), state);
}

QString AppSettings::toString(AngleUnit unit) {
    return unit == AngleUnit::Radians ? u"radians"_s : u"degrees"_s;
}

QString AppSettings::toString(HeightUnit unit) {
    return unit == HeightUnit::FeetInches ? u"ft_in"_s : u"cm"_s;
}

QString AppSettings::toString(PaperSize size) {
    return size == PaperSize::Letter ? u"Letter"_s : u"A4"_s;
}

} // namespace rehab::session
