#pragma once
/// Invariants said out loud (pbrt's util/check.h, Filament's Panic.h): where
/// one component trusts what another gives it (an index, a count that must
/// match), FLYPATH_CHECK states it, and a broken one is an InternalError
/// (core/error.h: "flypath: internal error: ...", exit 70) instead of
/// undefined behaviour. Checks stay on in release builds: they guard what
/// runs once per frame or chunk, not inner loops.

#include <string>

namespace flypath {

/// Throws InternalError("check failed at FILE:LINE: CONDITION (MESSAGE)"), FILE
/// from its `src/` folder on. What FLYPATH_CHECK calls; not for direct use.
[[noreturn]] void checkFailed(const char* condition, const std::string& message, const char* file,
                              int line);

}  // namespace flypath

/// Throws InternalError when `condition` is false; `message` (a std::string or
/// a string literal, evaluated only then) says what broke.
#define FLYPATH_CHECK(condition, message)                                      \
    do {                                                                       \
        if (!(condition))                                                      \
            ::flypath::checkFailed(#condition, (message), __FILE__, __LINE__); \
    } while (false)
