#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "core/directory_names.h"
#include "render_test_support.h"

using namespace flypath;
using flypath::test::freshOutputDir;

namespace fs = std::filesystem;

TEST_CASE("directoryNames lists a folder as directory_iterator does", "[core]") {
    const fs::path dir = freshOutputDir("directory_names");
    std::ofstream(dir / "frame_0001.png") << "x";
    fs::create_directory(dir / "sub");
    fs::create_symlink(dir / "frame_0001.png", dir / "link.png");
    fs::create_symlink(dir / "nowhere", dir / "dangling.png");
    REQUIRE(::mkfifo((dir / "pipe").c_str(), 0600) == 0);
    std::error_code ec;
    const std::vector<DirectoryName> names = directoryNames(dir, ec);
    CHECK_FALSE(ec);
    std::vector<std::string> listed, regular, expected;
    for (const DirectoryName& entry : names) {
        listed.push_back(entry.name);
        if (isRegularFileEntry(dir, entry))
            regular.push_back(entry.name);
    }
    for (const auto& entry : fs::directory_iterator(dir)) {
        expected.push_back(entry.path().filename().string());
        CHECK(isRegularFileEntry(dir, {entry.path().filename().string(), 0}) ==
              entry.is_regular_file());
    }
    std::sort(listed.begin(), listed.end());
    std::sort(expected.begin(), expected.end());
    std::sort(regular.begin(), regular.end());
    CHECK(listed == expected);
    CHECK(regular == std::vector<std::string>{"frame_0001.png", "link.png"});

    CHECK(directoryNames(dir / "missing", ec).empty());
    CHECK(ec == std::errc::no_such_file_or_directory);
    fs::remove_all(dir);
}
