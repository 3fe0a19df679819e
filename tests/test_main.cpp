// The one translation unit that defines the test programs' main(): Catch2's
// session, then the list of skipped cases, and exit code 77 when a case was
// skipped and none failed (tests/test_skip.h).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <iostream>

#include "test_skip.h"

namespace flypath::test {

namespace {
std::vector<std::string>& skipped() {
    static std::vector<std::string> cases;
    return cases;
}
}  // namespace

void markCaseSkipped(const std::string& tool, const std::string& install) {
    const std::string entry = Catch::getResultCapture().getCurrentTestName() + ": needs " + tool;
    skipped().push_back(entry);
    std::cout << "SKIPPED: " << entry << " (" << install << ")" << std::endl;
}

const std::vector<std::string>& skippedCases() {
    return skipped();
}

}  // namespace flypath::test

int main(int argc, char* argv[]) {
    const int failures = Catch::Session().run(argc, argv);
    const std::vector<std::string>& skipped = flypath::test::skippedCases();
    if (skipped.empty())
        return failures;
    // Catch2 2.13 has no skipped state: its summary above counts these cases
    // as passed, so say plainly that they did not run.
    std::cout << "SKIPPED " << skipped.size() << " test case" << (skipped.size() == 1 ? "" : "s")
              << " (counted as passed above, but not run):\n";
    for (const std::string& entry : skipped)
        std::cout << "  " << entry << "\n";
    return failures != 0 ? failures : flypath::test::kSkipExitCode;
}
