#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "core/atomic_file.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

/// The pid of a child that has exited and been reaped: a process that no
/// longer exists (until the kernel hands the number out again).
pid_t deadPid() {
    const pid_t pid = ::fork();
    if (pid == 0)
        ::_exit(0);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return pid;
}

fs::path named(const std::string& name) {
    return fs::path("frames") / name;
}

}  // namespace

TEST_CASE("temporaries carry the writer's pid and machine id", "[render]") {
    const std::string& id = processMachineId();
    CHECK(id.size() == 12);
    CHECK(id.find_first_not_of("0123456789abcdef") == std::string::npos);
    const std::string suffix = ".tmp-" + std::to_string(::getpid()) + "-" + id;
    CHECK(temporaryFileFor("out/manifest.json") == fs::path("out/manifest.json" + suffix));
    CHECK(temporaryFileKeepingExtension("frames/frame_0007.png") ==
          fs::path("frames/frame_0007" + suffix + ".png"));
}

TEST_CASE("only provably dead temporaries are stale", "[render]") {
    const std::string& id = processMachineId();
    const std::string dead = std::to_string(deadPid());
    // Written here (same host, boot and pid namespace) by a process that is gone.
    CHECK(isStaleTemporary(named("frame_0001.tmp-" + dead + "-" + id + ".png")));
    CHECK(isStaleTemporary(named("manifest.json.tmp-" + dead + "-" + id)));
    // This process's own, and a live process's (pid 1 always exists).
    CHECK_FALSE(isStaleTemporary(temporaryFileKeepingExtension("frames/frame_0001.png")));
    CHECK_FALSE(isStaleTemporary(named("frame_0001.tmp-1-" + id + ".png")));
    // Another node's, boot's or pid namespace's: its pid means nothing here.
    std::string other = id;
    other[0] = other[0] == '0' ? '1' : '0';
    CHECK_FALSE(isStaleTemporary(named("frame_0001.tmp-" + dead + "-" + other + ".png")));
    // The old form, without a machine id, and names that only look alike.
    CHECK_FALSE(isStaleTemporary(named("frame_0001.tmp-" + dead + ".png")));
    CHECK_FALSE(isStaleTemporary(named("frame_0001.tmp-" + dead + "-" + id.substr(0, 6))));
    CHECK_FALSE(isStaleTemporary(named("frame_0001.tmp--" + id + ".png")));
    CHECK_FALSE(isStaleTemporary(named("frame_0001.png")));
}
