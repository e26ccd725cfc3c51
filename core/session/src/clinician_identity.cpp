// The acting clinician; the order of the sources is in the header.
#include "rehab/session/clinician_identity.h"

#include "rehab/session/app_settings.h"

#include <pwd.h>
#include <unistd.h>

using namespace Qt::StringLiterals;

namespace rehab::session {

QString ClinicianIdentity::osLoginName() {
    if (const QString user = qEnvironmentVariable("USER").trimmed(); !user.isEmpty())
        return user;
    if (const passwd* entry = ::getpwuid(::geteuid()); entry != nullptr && entry->pw_name)
        return QString::fromLocal8Bit(entry->pw_name);
    return u"unknown"_s;
}

ClinicianIdentity ClinicianIdentity::resolve(const QString& option, const AppSettings* settings) {
    if (const QString name = option.trimmed(); !name.isEmpty())
        return {name, Source::Option};
    if (const QString name = qEnvironmentVariable(kClinicianEnvironmentVariable).trimmed();
        !name.isEmpty())
        return {name, Source::Environment};
    if (settings != nullptr) {
        if (const QString name = settings->clinicianName(); !name.isEmpty())
            return {name, Source::Settings};
    }
    return {osLoginName(), Source::OsLogin};
}

QString ClinicianIdentity::sourceText() const {
    switch (source) {
    case Source::Option:
        return u"--clinician"_s;
    case Source::Environment:
        return QString::fromLatin1(kClinicianEnvironmentVariable);
    case Source::Settings:
        return u"settings"_s;
    case Source::OsLogin:
        return u"operating system login"_s;
    }
    return {};
}

} // namespace rehab::session
