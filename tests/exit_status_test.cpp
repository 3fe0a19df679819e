// The top-level handler: what a command throws becomes one message and one exit code.

#include <catch2/catch.hpp>

#include <filesystem>
#include <new>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "core/error.h"
#include "core/exit_status.h"
#include "core/version.h"

using namespace flypath;

namespace {

struct Outcome {
    int code;
    std::string message;
};

Outcome run(const std::function<int()>& command) {
    std::ostringstream err;
    const int code = runReportingErrors(command, err);
    return {code, err.str()};
}

}  // namespace

TEST_CASE("a command's own exit code passes through, with nothing printed", "[exit]") {
    const Outcome o = run([] { return 3; });
    CHECK(o.code == 3);
    CHECK(o.message.empty());
}

TEST_CASE("an Error ends with its code and its message", "[exit]") {
    const Outcome o = run([]() -> int { throw Error(ExitCode::IoError, "cannot write 'x'"); });
    CHECK(o.code == 5);
    CHECK(o.message == "flypath: error: cannot write 'x'\n");
}

TEST_CASE("an Error(InternalError) that flypath throws on purpose reads as a bug too", "[exit]") {
    const Outcome o = run([]() -> int {
        throw Error(ExitCode::InternalError, "the render runner was given no frame check");
    });
    CHECK(o.code == 70);
    CHECK_THAT(o.message,
               Catch::StartsWith(
                   "flypath: internal error: the render runner was given no frame check\n") &&
                   Catch::Contains("this is a bug in flypath"));
}

TEST_CASE("an InputError prints each diagnostic with its location and exits 2", "[exit]") {
    Diagnostic located;
    located.where.file = "p.yaml";
    located.where.line = 3;
    located.where.column = 7;
    located.message = "bad fps";
    Diagnostic whole = located;
    whole.where.line = 0;
    whole.message = "no keys";
    const Outcome o = run([&]() -> int { throw InputError({located, whole}); });
    CHECK(o.code == 2);
    CHECK(o.message == "p.yaml:3:7: error: bad fps\np.yaml: error: no keys\n");
}

TEST_CASE("an unexpected std::exception is an internal error (70) that says it is a bug",
          "[exit]") {
    const Outcome logic = run([]() -> int { throw std::logic_error("segment index 9 of 4"); });
    CHECK(logic.code == 70);
    CHECK(logic.code == static_cast<int>(ExitCode::InternalError));
    CHECK_THAT(logic.message,
               Catch::StartsWith("flypath: internal error: segment index 9 of 4\n") &&
                   Catch::Contains(std::string("a bug in flypath ") + kVersion) &&
                   Catch::Contains("report it"));

    const Outcome memory = run([]() -> int { throw std::bad_alloc(); });
    CHECK(memory.code == 70);
    CHECK_THAT(memory.message, Catch::StartsWith("flypath: internal error: std::bad_alloc"));

    const Outcome other = run([]() -> int { throw 42; });
    CHECK(other.code == 70);
    CHECK_THAT(other.message, Catch::Contains("not a std::exception") && Catch::Contains("bug"));
}

TEST_CASE("a filesystem_error that reaches the top is an I/O error (5), not a bug", "[exit]") {
    const Outcome o = run([]() -> int {
        throw std::filesystem::filesystem_error("cannot create directory", "out/x",
                                                std::make_error_code(std::errc::permission_denied));
    });
    CHECK(o.code == 5);
    CHECK_THAT(o.message, Catch::StartsWith("flypath: error: ") && Catch::Contains("out/x") &&
                              !Catch::Contains("bug"));
}
