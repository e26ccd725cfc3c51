// The program's settings, kept in one QSettings INI file shared by the workstation, the
// command-line tool and the reports: language, units, database location, default sampling rate,
// clinic and report details, the export default and the window layout.
//
// Every getter validates what it reads: a hand-edited or corrupt file never yields an unusable
// value. A bad value falls back to the default and its key is reported by problems() (checked
// once when the file is opened) so that the user can be told which line to fix. Setters take
// typed values; the few with a range (language, sampling rate, port) refuse a value outside it
// with a message and leave the stored value alone.
//
// Passwords are never stored here (see rehab/storage/connection_settings.h).
#pragma once

#include "rehab/motion/result.h"
#include "rehab/storage/connection_settings.h"

#include <QByteArray>
#include <QCoreApplication>
#include <QString>
#include <QStringList>
#include <memory>
#include <vector>

QT_BEGIN_NAMESPACE
class QSettings;
QT_END_NAMESPACE

namespace rehab::session {

/// How angles are shown: degrees for the clinic, radians for research exports.
enum class AngleUnit : unsigned char { Degrees, Radians };
/// How a patient's height is entered and shown.
enum class HeightUnit : unsigned char { Centimetres, FeetInches };
/// The paper size of PDF reports.
enum class PaperSize : unsigned char { A4, Letter };

/// One value of the settings file that could not be used.
struct SettingProblem {
    QString key;      ///< e.g. "units/angle"
    QString value;    ///< what the file holds, as text
    QString expected; ///< what would be accepted, e.g. "degrees or radians"
};

class AppSettings {
    Q_DECLARE_TR_FUNCTIONS(rehab::session::AppSettings)

public:
    /// The languages the program is translated into: "en", "zh_CN", "de".
    static QStringList supportedLanguages();
    /// The sampling rates every source supports (the Bluetooth nodes accept 50, 100 or 200 Hz).
    static std::vector<int> supportedSampleRatesHz();
    /// <AppConfigLocation>/rehabmotion.conf, e.g. ~/.config/RehabMotion/rehabmotion.conf.
    static QString defaultFilePath();

    /// The settings in defaultFilePath().
    AppSettings();
    /// The settings in this INI file (created when first written): tests and `--settings FILE`.
    explicit AppSettings(const QString& filePath);
    ~AppSettings();
    AppSettings(const AppSettings&) = delete;
    AppSettings& operator=(const AppSettings&) = delete;

    QString filePath() const;
    /// The keys whose stored values could not be used when the file was opened (their defaults
    /// are used instead). Empty for a good or missing file.
    const std::vector<SettingProblem>& problems() const { return m_problems; }
    /// problems() as one sentence per key, for a message or a log.
    QStringList problemMessages() const;
    /// Re-checks every key of the file (after another program changed it).
    void revalidate();
    /// Writes pending changes to disk; fails with a message when the file cannot be written.
    Result<void> sync();

    // Language: "en" (the default), "zh_CN" or "de".
    QString language() const;
    Result<void> setLanguage(const QString& code);

    AngleUnit angleUnit() const;
    void setAngleUnit(AngleUnit unit);
    HeightUnit heightUnit() const;
    void setHeightUnit(HeightUnit unit);

    /// The database: an SQLite file (by default storage::Database::defaultFilePath()) or a clinic
    /// PostgreSQL server. Bad keys (unknown backend, a port outside 1..65535, a server without a
    /// host or database name) fall back to the default SQLite file.
    storage::ConnectionSettings database() const;
    Result<void> setDatabase(const storage::ConnectionSettings& connection);

    /// The rate the sources are asked for on their next start (default 100 Hz).
    int sampleRateHz() const;
    Result<void> setSampleRateHz(int rateHz);

    QString clinicName() const;
    void setClinicName(const QString& name);
    /// An image file shown on reports; empty for none.
    QString clinicLogoPath() const;
    void setClinicLogoPath(const QString& path);
    QString clinicianName() const;
    void setClinicianName(const QString& name);

    PaperSize paperSize() const;
    void setPaperSize(PaperSize size);

    /// Whether exports replace the patient's name by a pseudonym unless the user says otherwise
    /// (default true).
    bool pseudonymiseExports() const;
    void setPseudonymiseExports(bool pseudonymise);

    /// QMainWindow::saveGeometry() / saveState(): opaque to this class, empty until saved.
    QByteArray windowGeometry() const;
    void setWindowGeometry(const QByteArray& geometry);
    QByteArray windowState() const;
    void setWindowState(const QByteArray& state);

    /// Text forms used in the file and on the command line.
    static QString toString(AngleUnit unit);
    static QString toString(HeightUnit unit);
    static QString toString(PaperSize size);

private:
    void checkAll();

    std::unique_ptr<QSettings> m_settings;
    std::vector<SettingProblem> m_problems;
};

} // namespace rehab::session
