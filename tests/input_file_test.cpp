// readInputFile: regular files only, up to a limit, never a read that never
// ends (core/input_file.h).

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/input_file.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

fs::path outputDir() {
    const fs::path dir = fs::path(FLYPATH_TEST_OUTPUT_DIR) / "input_file_test";
    fs::create_directories(dir);
    return dir;
}

/// The message readInputFile throws for `file` with a limit of `maxBytes`.
std::string refusalOf(const fs::path& file, std::uintmax_t maxBytes = 1024) {
    try {
        readInputFile(file, "the path file", maxBytes);
    } catch (const Error& e) {
        CHECK(e.code() == ExitCode::BadInput);
        return e.what();
    }
    FAIL("read " << file << " without an error");
    return "";
}

}  // namespace

TEST_CASE("a regular file up to the limit is read whole", "[core]") {
    const fs::path file = outputDir() / "ten.txt";
    std::ofstream(file, std::ios::binary) << std::string("0123456789");
    CHECK(readInputFile(file, "the path file", 10) == "0123456789");
    CHECK(refusalOf(file, 9) == "the path file is 10 bytes, more than the limit of 9 bytes");
    CHECK(refusalOf(fs::path("/nonexistent-dir") / "x.yaml") == "the path file does not exist");
    CHECK(refusalOf(outputDir()) == "the path file is a directory");
}

TEST_CASE("devices and pipes are refused without reading them", "[core]") {
    // Each of these would be read forever (or wait forever for a writer).
    CHECK(refusalOf("/dev/zero") == "the path file is not a regular file (a character device)");
    CHECK(refusalOf("/dev/urandom") == "the path file is not a regular file (a character device)");
    const fs::path fifo = outputDir() / "fifo";
    fs::remove(fifo);
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    CHECK(refusalOf(fifo) == "the path file is not a regular file (a pipe)");
    fs::remove(fifo);
}

TEST_CASE("the limit is stated in MiB when it is whole MiB", "[core]") {
    const fs::path file = outputDir() / "two-mib.txt";
    std::ofstream(file, std::ios::binary) << std::string(2 * 1024 * 1024 + 1, 'x');
    CHECK(refusalOf(file, 2 * 1024 * 1024) ==
          "the path file is 2097153 bytes, more than the limit of 2 MiB");
}
