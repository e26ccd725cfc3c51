// Shared by the libFuzzer targets: a check that stops the run with a crash the fuzzer records
// (an invariant the code promises was broken), independent of assert() and NDEBUG.
#pragma once

namespace rehab::fuzz {

inline void check(bool condition) {
    if (!condition) {
        __builtin_trap();
    }
}

} // namespace rehab::fuzz
