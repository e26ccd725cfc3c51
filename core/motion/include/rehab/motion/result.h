// The error and result types used by every RehabMotion library: no exception leaves the core.
// An Error carries a code a caller can act on and a text a person reads. The text is kept as its
// untranslated source with %1..%n placeholders and their arguments, so that the workstation shows
// it in the user's language (rehab::session::userMessage translates it with
// QCoreApplication::translate) while logs and the English-only command-line tool read `message`.
// The core stays Qt-free: REHAB_TR_NOOP only marks the text for lupdate (app/CMakeLists.txt makes
// it an alias of QT_TRANSLATE_NOOP) and carries its context along.
#pragma once

#include <charconv>
#include <concepts>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <tl/expected.hpp>
#include <type_traits>
#include <utility>
#include <vector>

/// Marks an error text for translation: `context` and `source` are string literals, `source` in
/// English with %1..%n where the arguments go. lupdate files it under `context` (the library's
/// name, e.g. "rehab::motion", or the class whose tr() had the same text before).
#define REHAB_TR_NOOP(context, source) (::rehab::ErrorText{context, source})
/// The same for a text with a count, %n, whose translation has plural forms (an alias of
/// QT_TRANSLATE_N_NOOP); see makeCountedError().
#define REHAB_TR_N_NOOP(context, source) (::rehab::ErrorText{context, source})

namespace rehab {

/// What a caller can act on; the text says the rest. Unknown (zero) is what rehab::fail(message)
/// gives and what errors not classified yet carry: a caller must not branch on it.
enum class ErrorCode : std::uint8_t {
    Unknown = 0,
    /// The input is malformed or out of range: a file's content, a parameter, a field typed in.
    /// Asking the user for other input can help; retrying the same cannot.
    InvalidInput,
    /// A file, folder, record (patient, session, calibration) or channel that does not exist.
    NotFound,
    /// Reading or writing a file failed (permissions, a full or removed disk). The input may be
    /// fine: retrying after the cause is fixed can help.
    Io,
    /// The database could not be opened, read or written (not a database, damaged, a lost
    /// server, a failed statement). Nothing already stored was changed.
    Database,
    /// A sensor node, the Bluetooth adapter or the simulated suit failed or went away.
    Device,
    /// A format version, file kind or feature this build does not handle.
    Unsupported,
    /// The user or the caller stopped the work before it finished.
    Cancelled,
    /// The resource is in use (the database locked by another program, a recording running).
    /// Retrying later can help.
    Busy,
};

/// The code's name for logs and tests ("NotFound").
constexpr std::string_view errorCodeName(ErrorCode code) {
    switch (code) {
    case ErrorCode::Unknown:
        return "Unknown";
    case ErrorCode::InvalidInput:
        return "InvalidInput";
    case ErrorCode::NotFound:
        return "NotFound";
    case ErrorCode::Io:
        return "Io";
    case ErrorCode::Database:
        return "Database";
    case ErrorCode::Device:
        return "Device";
    case ErrorCode::Unsupported:
        return "Unsupported";
    case ErrorCode::Cancelled:
        return "Cancelled";
    case ErrorCode::Busy:
        return "Busy";
    }
    return "Unknown";
}

/// An untranslated text and its translation context (both string literals, see REHAB_TR_NOOP).
struct ErrorText {
    const char* context = nullptr;
    const char* source = nullptr;
};

struct Error;

/// One %k argument: plain text (a file name, a number, a node id: the same in every language) or
/// a nested error, translated in its turn; `text` is the English either way.
struct ErrorArg {
    std::string text;
    std::shared_ptr<const Error> nested;
};

/// An error a user can read: what went wrong and, where possible, what to do about it.
struct Error {
    ErrorCode code = ErrorCode::Unknown;
    /// The English text with the arguments filled in: the command-line tool and the logs.
    std::string message;
    /// The source of `message` before the arguments; empty (null) when the text is not
    /// translatable (rehab::fail(message)), and the workstation then shows `message` itself.
    ErrorText text;
    std::vector<ErrorArg> args;
    /// What %n counts, for a text with plural forms (REHAB_TR_N_NOOP); -1 when it has none.
    int count = -1;
};

namespace detail {

/// Replaces %1..%99 in `source` with args[k-1] in one pass, as QString::arg does, so that an
/// argument's own "%2" is never replaced again. Placeholders without an argument stay.
inline std::string fillPlaceholders(std::string_view source, const std::vector<ErrorArg>& args,
                                    int count = -1) {
    std::string out;
    out.reserve(source.size() + 32);
    for (std::size_t i = 0; i < source.size(); ++i) {
        if (count >= 0 && source[i] == '%' && i + 1 < source.size() && source[i + 1] == 'n') {
            out += std::to_string(count);
            ++i;
            continue;
        }
        if (source[i] == '%' && i + 1 < source.size() && source[i + 1] >= '1' &&
            source[i + 1] <= '9') {
            std::size_t k = static_cast<std::size_t>(source[i + 1] - '0');
            std::size_t digits = 1;
            if (i + 2 < source.size() && source[i + 2] >= '0' && source[i + 2] <= '9') {
                k = k * 10 + static_cast<std::size_t>(source[i + 2] - '0');
                digits = 2;
            }
            if (k <= args.size()) {
                out += args[k - 1].text;
                i += digits;
                continue;
            }
        }
        out += source[i];
    }
    return out;
}

inline ErrorArg errorArg(std::string text) {
    return {std::move(text), nullptr};
}
inline ErrorArg errorArg(std::string_view text) {
    return {std::string(text), nullptr};
}
inline ErrorArg errorArg(const char* text) {
    return {std::string(text), nullptr};
}
inline ErrorArg errorArg(const Error& nested) {
    return {nested.message, std::make_shared<const Error>(nested)};
}
inline ErrorArg errorArg(char c) {
    return {std::string(1, c), nullptr};
}
template <std::integral T>
requires(!std::same_as<T, bool> && !std::same_as<T, char>) ErrorArg errorArg(T value) {
    return {std::to_string(value), nullptr};
}
/// The shortest text that reads back as the same number ("0.25", "1e-06").
template <std::floating_point T>
ErrorArg errorArg(T value) {
    char buffer[32];
    const auto written = std::to_chars(buffer, buffer + sizeof buffer, value);
    return {std::string(buffer, written.ptr), nullptr};
}
/// QString, QByteArray (whose toStdString() is UTF-8) and std::filesystem::path, without
/// including Qt here.
template <typename T>
requires requires(const T& v) {
    { v.toStdString() } -> std::convertible_to<std::string>;
}
ErrorArg errorArg(const T& value) {
    return {value.toStdString(), nullptr};
}
template <typename T>
requires requires(const T& v) {
    { v.string() } -> std::convertible_to<std::string>;
}
ErrorArg errorArg(const T& value) {
    return {value.string(), nullptr};
}

} // namespace detail

/// An error with a code and a translatable text, e.g.
/// `makeError(ErrorCode::NotFound, REHAB_TR_NOOP("rehab::motion", "%1 does not exist."), path)`.
/// Arguments are text, numbers, QStrings, paths or nested Errors (translated too).
template <typename... Args>
Error makeError(ErrorCode code, ErrorText text, Args&&... args) {
    Error error{code, {}, text, {}, -1};
    error.args.reserve(sizeof...(Args));
    (error.args.push_back(detail::errorArg(std::forward<Args>(args))), ...);
    error.message = detail::fillPlaceholders(text.source, error.args);
    return error;
}

/// An error whose text counts something (%n) and has plural forms in translation, e.g.
/// `makeCountedError(code, REHAB_TR_N_NOOP("ctx", "%n sample(s) were lost."), lost)`.
template <typename... Args>
Error makeCountedError(ErrorCode code, ErrorText text, int count, Args&&... args) {
    Error error = makeError(code, text, std::forward<Args>(args)...);
    error.count = count;
    error.message = detail::fillPlaceholders(text.source, error.args, count);
    return error;
}

template <typename T>
using Result = tl::expected<T, Error>;

/// `return rehab::fail(ErrorCode::..., REHAB_TR_NOOP(...), args...)` in functions returning
/// Result<T>.
template <typename... Args>
tl::unexpected<Error> fail(ErrorCode code, ErrorText text, Args&&... args) {
    return tl::unexpected<Error>(makeError(code, text, std::forward<Args>(args)...));
}

/// An error of code Unknown whose text is not translated (the command-line tool's own messages,
/// and code not converted yet).
inline tl::unexpected<Error> fail(std::string message) {
    return tl::unexpected<Error>(Error{ErrorCode::Unknown, std::move(message), {}, {}, -1});
}

/// The same error with another code (e.g. a parser's InvalidInput reported as the caller's Io).
inline Error withCode(Error error, ErrorCode code) {
    error.code = code;
    return error;
}

} // namespace rehab
