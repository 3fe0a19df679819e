// core/messages.h and core/check.h: the lines flypath writes, and what a
// broken invariant becomes.

#include <catch2/catch.hpp>

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/check.h"
#include "core/error.h"
#include "core/exit_status.h"
#include "core/messages.h"

using namespace flypath;

TEST_CASE("warn, note, say and sayError begin a line on the stream they are given", "[core]") {
    std::ostringstream err;
    warn(err) << "manifest.json is damaged"
              << "; rendering every frame again\n";
    note(err) << "left out " << 3 << " frames\n";
    say(err) << "farm: wrote submit.sh\n";
    sayError(err) << "--fps must be a positive number\n";
    CHECK(err.str() ==
          "flypath: warning: manifest.json is damaged; rendering every frame again\n"
          "flypath: note: left out 3 frames\n"
          "flypath: farm: wrote submit.sh\n"
          "flypath: error: --fps must be a positive number\n");
    std::ostringstream other;
    warn(other) << "only here\n";
    CHECK(other.str() == "flypath: warning: only here\n");
}

TEST_CASE("messageLine puts the prefix before a message built as text", "[core]") {
    CHECK(messageLine(MessageKind::Plain, "stopped") == "flypath: stopped");
    CHECK(messageLine(MessageKind::Note, "--threads 64") == "flypath: note: --threads 64");
    CHECK(messageLine(MessageKind::Warning, "x") == "flypath: warning: x");
    CHECK(messageLine(MessageKind::Error, "x") == "flypath: error: x");
}

TEST_CASE("FLYPATH_CHECK passes silently and throws InternalError when broken", "[core]") {
    const std::vector<int> images{1, 2, 3};
    const std::size_t chunk = 3;
    CHECK_NOTHROW([&] { FLYPATH_CHECK(images.size() == chunk, "one image per frame"); }());
    int evaluated = 0;
    const auto message = [&] {
        ++evaluated;
        return std::string("built");
    };
    FLYPATH_CHECK(true, message());
    CHECK(evaluated == 0);
    try {
        FLYPATH_CHECK(images.size() == chunk + 1,
                      "the backend returned " + std::to_string(images.size()) + " images");
        FAIL("no exception");
    } catch (const InternalError& e) {
        const std::string what = e.what();
        CHECK(what.rfind("check failed at tests/messages_test.cpp:", 0) == 0);
        CHECK(what.find(": images.size() == chunk + 1 (the backend returned 3 images)") !=
              std::string::npos);
    }
}

TEST_CASE("a failed FLYPATH_CHECK ends a command as a bug, exit 70", "[core][exit]") {
    std::ostringstream err;
    const int code = runReportingErrors(
        []() -> int {
            FLYPATH_CHECK(1 + 1 == 3, "");
            return 0;
        },
        err);
    CHECK(code == static_cast<int>(ExitCode::InternalError));
    CHECK(err.str().rfind("flypath: internal error: check failed at tests/messages_test.cpp:", 0) ==
          0);
    CHECK(err.str().find(": 1 + 1 == 3\nflypath: this is a bug in flypath ") != std::string::npos);
}

TEST_CASE("InternalError is the logic_error kind, apart from Error", "[core][exit]") {
    CHECK_THROWS_AS(throw InternalError("x"), std::logic_error);
    bool caughtAsError = false;
    try {
        throw InternalError("x");
    } catch (const Error&) {
        caughtAsError = true;
    } catch (const std::exception&) {
    }
    CHECK_FALSE(caughtAsError);
}
