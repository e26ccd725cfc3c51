// An Error in the user's language: the one place where the workstation turns a rehab::Error into
// the text it shows. The core keeps error texts untranslated (rehab/motion/result.h); this looks
// each up in the installed translators and fills in its arguments, nested errors translated too.
#pragma once

#include "rehab/motion/result.h"

#include <QString>

namespace rehab::session {

/// The error's text in the language of the installed translators (QCoreApplication::translate
/// with the context and source REHAB_TR_NOOP marked), %1..%n filled with its arguments; the
/// English `message` when the error is not translatable or no translation is installed.
QString userMessage(const Error& error);

} // namespace rehab::session
