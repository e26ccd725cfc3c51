// Who is acting: the one place the workstation, its dialogs and rehabmotion-cli take the clinician
// named in every audit entry, session and report from. In this order: the command line's
// --clinician (the CLI hands it on as REHAB_CLINICIAN, so child programs agree), the environment
// variable REHAB_CLINICIAN, the settings' clinic/clinician, and finally the operating system's
// login name. The window shows the name and where it came from.
#pragma once

#include <QString>

namespace rehab::session {

class AppSettings;

/// The environment variable that names the acting clinician.
inline constexpr char kClinicianEnvironmentVariable[] = "REHAB_CLINICIAN";

struct ClinicianIdentity {
    enum class Source : unsigned char { Option, Environment, Settings, OsLogin };

    QString name;
    Source source = Source::OsLogin;

    /// `option` is a name given on the command line (empty if none); `settings` may be null.
    static ClinicianIdentity resolve(const QString& option, const AppSettings* settings);
    /// The operating system's login name (USER, else the password database); "unknown" if none.
    static QString osLoginName();
    /// Where the name came from, in English for the CLI ("--clinician", "REHAB_CLINICIAN",
    /// "settings", "operating system login").
    QString sourceText() const;
};

} // namespace rehab::session
