#pragma once
// Visible skips for the test programs (Catch2 2.13 has no SKIP macro).
//
// A case that needs a missing tool records itself as skipped, prints
// "SKIPPED: <case>: needs <tool> ...", and returns: the cases after it still
// run. When the program ends with no failure and at least one skipped case,
// its exit code is 77, which ctest reports as skipped (SKIP_RETURN_CODE in
// tests/CMakeLists.txt). catch_discover_tests runs each case in its own
// process, so under ctest exactly the cases that skipped show as skipped; run
// by hand, the program lists them at the end and exits 77, never 0. A failure
// anywhere wins over a skip (test_main.cpp).

#include <string>
#include <vector>

namespace flypath::test {

/// ctest marks a test that exits with this code as skipped, never as passed.
inline constexpr int kSkipExitCode = 77;

/// Records the running case as skipped for want of `tool` and prints why,
/// with `install` (how to get it). Use FLYPATH_SKIP_UNLESS, which also returns.
void markCaseSkipped(const std::string& tool, const std::string& install);

/// The cases skipped so far, each as "<case>: needs <tool>".
const std::vector<std::string>& skippedCases();

}  // namespace flypath::test

/// Ends the running case as skipped when `available` is false. Use it in the
/// TEST_CASE body itself (it returns from the enclosing function), before
/// anything the case checks.
#define FLYPATH_SKIP_UNLESS(available, tool, install)            \
    do {                                                         \
        if (!(available)) {                                      \
            ::flypath::test::markCaseSkipped((tool), (install)); \
            return;                                              \
        }                                                        \
    } while (false)
