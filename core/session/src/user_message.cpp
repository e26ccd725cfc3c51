// See user_message.h.
#include "rehab/session/user_message.h"

#include <QCoreApplication>
#include <string>
#include <vector>

namespace rehab::session {

QString userMessage(const Error& error) {
    if (error.text.source == nullptr)
        return QString::fromStdString(error.message);
    std::vector<ErrorArg> args;
    args.reserve(error.args.size());
    for (const ErrorArg& arg : error.args)
        args.push_back({arg.nested ? userMessage(*arg.nested).toStdString() : arg.text, nullptr});
    // translate() fills %n itself, with the plural form the language has for the count; the
    // arguments then go in in one pass, as for the English text (UTF-8 keeps '%' and the digits
    // single bytes), so that an argument's own "%2" is never filled again.
    const QString translated =
        QCoreApplication::translate(error.text.context, error.text.source, nullptr, error.count);
    return QString::fromStdString(detail::fillPlaceholders(translated.toStdString(), args));
}

} // namespace rehab::session
