// The error and result types used by every RehabMotion library: no exception leaves the core.
#pragma once

#include <string>
#include <tl/expected.hpp>
#include <utility>

namespace rehab {

/// An error a user can read: what went wrong and, where possible, what to do about it.
struct Error {
    std::string message;
};

template <typename T>
using Result = tl::expected<T, Error>;

/// Shorthand for `return rehab::fail("...")` in functions returning Result<T>.
inline tl::unexpected<Error> fail(std::string message) {
    return tl::unexpected<Error>(Error{std::move(message)});
}

} // namespace rehab
