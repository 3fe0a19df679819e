#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "core/child_process.h"
#include "core/error.h"
#include "render_test_support.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

std::string contents(const fs::path& file) {
    std::ifstream in(file);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

ExitStatus runToEnd(const ChildProcess::Spec& spec) {
    ChildProcess child(spec);
    child.wait();
    REQUIRE(child.finished());
    return child.status();
}

}  // namespace

TEST_CASE("a child runs in its folder with stdout and stderr in one file", "[render]") {
    const fs::path dir = test::freshOutputDir("child_output");
    fs::create_directories(dir / "work");
    const ExitStatus status =
        runToEnd({{"sh", "-c", "pwd; echo to-stderr >&2; read line || echo stdin-empty; exit 3"},
                  dir / "work",
                  dir / "child.log"});
    CHECK_FALSE(status.signaled);
    CHECK(status.code == 3);
    CHECK_FALSE(status.ok());
    CHECK(status.describe() == "exit code 3");
    const std::string log = contents(dir / "child.log");
    CHECK_THAT(log, Catch::Contains(fs::canonical(dir / "work").string() + "\n"));
    CHECK_THAT(log, Catch::Contains("to-stderr"));
    CHECK_THAT(log, Catch::Contains("stdin-empty"));  // stdin is /dev/null
}

TEST_CASE("a child starts with SIGTERM at its default even when flypath blocks it", "[render]") {
    sigset_t term;
    sigemptyset(&term);
    sigaddset(&term, SIGTERM);
    sigset_t previous;
    REQUIRE(::pthread_sigmask(SIG_BLOCK, &term, &previous) == 0);
    ExitStatus status;
    try {
        status = runToEnd({{"sh", "-c", "kill -TERM $$; sleep 5"}, {}, {}});
    } catch (...) {
        ::pthread_sigmask(SIG_SETMASK, &previous, nullptr);
        throw;
    }
    ::pthread_sigmask(SIG_SETMASK, &previous, nullptr);
    CHECK(status.signaled);
    CHECK(status.signal == SIGTERM);
    CHECK_THAT(status.describe(), Catch::StartsWith("killed by signal 15"));
}

TEST_CASE("a child that cannot start is an error that says why", "[render]") {
    const fs::path dir = test::freshOutputDir("child_errors");
    CHECK_THROWS_WITH(
        ChildProcess({{"flypath-no-such-program"}, {}, {}}),
        Catch::Contains("cannot run 'flypath-no-such-program'") && Catch::Contains("No such file"));
    CHECK_THROWS_WITH(ChildProcess({{"true"}, dir / "missing", {}}),
                      Catch::Contains("cannot enter '" + (dir / "missing").string() + "'"));
    CHECK_THROWS_WITH(ChildProcess({{"true"}, {}, dir / "missing" / "out.log"}),
                      Catch::Contains("cannot open '" + (dir / "missing" / "out.log").string()));
    CHECK_THROWS_AS(ChildProcess({{}, {}, {}}), Error);
}

TEST_CASE("stop ends a child that ignores SIGTERM and reaps it", "[render]") {
    const fs::path dir = test::freshOutputDir("child_stop");
    const fs::path log = dir / "child.log";
    ChildProcess child(
        {{"sh", "-c", "trap '' TERM; echo ready; while :; do sleep 0.05; done"}, {}, log});
    // Signal only once the trap is set, or SIGTERM alone would end it.
    for (int i = 0; i < 500 && contents(log).find("ready") == std::string::npos; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    REQUIRE_THAT(contents(log), Catch::Contains("ready"));
    child.stop(std::chrono::milliseconds(100));
    REQUIRE(child.finished());
    CHECK(child.status().signaled);
    CHECK(child.status().signal == SIGKILL);
}

TEST_CASE("a child reads the parent's stream on stdin and its stderr is captured", "[render]") {
    const fs::path dir = test::freshOutputDir("child_pipe");
    ChildProcess::Spec spec{{"sh", "-c", "tr a-z A-Z; echo oops >&2; exit 4"}, {}, dir / "out.log"};
    spec.pipeInput = true;
    spec.captureStderr = true;
    ChildProcess child(spec);
    const std::string text = "hello child\n";
    REQUIRE(child.writeInput(text.data(), text.size()));
    child.closeInput();
    child.wait();
    CHECK(child.status().code == 4);
    CHECK(contents(dir / "out.log") == "HELLO CHILD\n");  // stdout only
    CHECK(child.capturedStderr() == "oops\n");
}

TEST_CASE("writing to a child that stopped reading fails instead of raising SIGPIPE", "[render]") {
    ChildProcess::Spec spec{{"sh", "-c", "exec 0<&-; exit 0"}, {}, {}};
    spec.pipeInput = true;
    ChildProcess child(spec);
    child.wait();
    const std::vector<char> block(1 << 20, 'x');  // more than a socket buffer holds
    CHECK_FALSE(child.writeInput(block.data(), block.size()));
}

TEST_CASE("findOnPath takes a path as it is and looks a name up on PATH", "[render]") {
    const fs::path dir = test::freshOutputDir("child_find");
    const fs::path tool = dir / "tool";
    std::ofstream(tool) << "#!/bin/sh\n";
    fs::permissions(tool, fs::perms::owner_all);
    CHECK(findOnPath(tool.string()) == tool);
    CHECK_FALSE(findOnPath((dir / "missing").string()));
    CHECK(findOnPath("sh"));
    CHECK_FALSE(findOnPath("flypath-no-such-program"));
    CHECK(findExecutable("tool", "/nonexistent:" + dir.string()) == dir / "tool");
}

TEST_CASE("stopChildren stops children that ignore SIGTERM under one deadline", "[render]") {
    const fs::path dir = test::freshOutputDir("child_stop_all");
    std::vector<ChildProcess> children;
    for (int i = 0; i < 4; ++i) {
        const fs::path log = dir / ("child" + std::to_string(i) + ".log");
        children.emplace_back(ChildProcess::Spec{
            {"sh", "-c", "trap '' TERM; echo ready; while :; do sleep 0.05; done"}, {}, log});
        for (int k = 0; k < 500 && contents(log).find("ready") == std::string::npos; ++k)
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        REQUIRE_THAT(contents(log), Catch::Contains("ready"));
    }
    std::vector<ChildProcess*> all;
    for (ChildProcess& child : children)
        all.push_back(&child);
    const auto start = std::chrono::steady_clock::now();
    stopChildren(all, std::chrono::milliseconds(300));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const ChildProcess& child : children) {
        REQUIRE(child.finished());
        CHECK(child.status().signal == SIGKILL);
    }
    // One grace period for all four, not four in a row (1.2 s). A bound on
    // correctness, not a benchmark.
    CHECK(seconds < 1.0);
}

namespace {

bool processExists(pid_t pid) {
    return ::kill(pid, 0) == 0 || errno != ESRCH;
}

}  // namespace

TEST_CASE("a child dies with its parent, even when the parent gets SIGKILL", "[render]") {
    // A stand-in for flypath: a forked process that starts a long child,
    // reports the child's pid, and waits to be killed.
    int report[2];
    REQUIRE(::pipe(report) == 0);
    const pid_t parent = ::fork();
    REQUIRE(parent >= 0);
    if (parent == 0) {
        ::close(report[0]);
        try {
            ChildProcess child({{"sleep", "30"}, {}, {}});
            const pid_t pid = child.pid();
            if (::write(report[1], &pid, sizeof pid) != sizeof pid)
                ::_exit(2);
            ::pause();
        } catch (...) {
        }
        ::_exit(1);
    }
    ::close(report[1]);
    pid_t child = -1;
    const ssize_t got = ::read(report[0], &child, sizeof child);
    ::close(report[0]);
    REQUIRE(got == static_cast<ssize_t>(sizeof child));
    REQUIRE(processExists(child));
    ::kill(parent, SIGKILL);
    int ignored = 0;
    REQUIRE(::waitpid(parent, &ignored, 0) == parent);
    // The kernel sends the parent-death signal as the parent exits; the
    // orphan is reaped by init (or a subreaper) soon after.
    for (int i = 0; i < 500 && processExists(child); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    CHECK_FALSE(processExists(child));
    if (processExists(child))
        ::kill(child, SIGKILL);  // not left behind by a failing test
}

TEST_CASE("a child starts with SIGPIPE at its default even when flypath ignores it", "[render]") {
    // exec keeps an ignored signal ignored: the child must reset it itself.
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    struct sigaction previous {};
    REQUIRE(::sigaction(SIGPIPE, &ignore, &previous) == 0);
    ExitStatus status;
    try {
        status = runToEnd({{"sh", "-c", "kill -PIPE $$; sleep 5"}, {}, {}});
    } catch (...) {
        ::sigaction(SIGPIPE, &previous, nullptr);
        throw;
    }
    ::sigaction(SIGPIPE, &previous, nullptr);
    CHECK(status.signaled);
    CHECK(status.signal == SIGPIPE);
}
