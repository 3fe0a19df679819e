#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "render/content_hash.h"
#include "render/manifest.h"
#include "render/output_layout.h"
#include "render_test_support.h"

using namespace flypath;

TEST_CASE("FNV-1a 64 matches its reference values", "[render]") {
    CHECK(ContentHash().hex() == "cbf29ce484222325");  // the offset basis: empty input
    ContentHash a;
    a.addBytes("a");
    CHECK(a.value() == 0xaf63dc4c8601ec8cull);
    ContentHash foobar;
    foobar.addBytes("foobar");
    CHECK(foobar.value() == 0x85944171f73967e8ull);
    ContentHash split1;
    split1.addField("ab");
    split1.addField("c");
    ContentHash split2;
    split2.addField("a");
    split2.addField("bc");
    CHECK(split1.value() != split2.value());
}

TEST_CASE("the manifest survives a JSON round trip", "[render]") {
    RenderManifest manifest;
    manifest.set(0, {"0123456789abcdef", 0.25});
    manifest.set(12, {"fedcba9876543210", 1.5});
    const RenderManifest back = RenderManifest::parse(manifest.toJson(), "test");
    REQUIRE(back.frames().size() == 2);
    REQUIRE(back.find(12) != nullptr);
    CHECK(back.find(12)->hash == "fedcba9876543210");
    CHECK(back.find(12)->cpuSeconds == Approx(1.5));
    CHECK(back.find(0)->hash == "0123456789abcdef");
    CHECK(back.find(5) == nullptr);
    CHECK(RenderManifest::parse(RenderManifest().toJson(), "empty").frames().empty());
}

TEST_CASE("a damaged manifest is an error naming the file", "[render]") {
    CHECK_THROWS_WITH(RenderManifest::parse("{\"frames\": [1, 2", "out/x/manifest.json"),
                      Catch::Contains("out/x/manifest.json"));
    CHECK_THROWS_WITH(RenderManifest::parse("[1, 2]", "m.json"),
                      Catch::Contains("not a flypath render manifest"));
    CHECK(RenderManifest::load("/nonexistent/manifest.json").frames().empty());
}

TEST_CASE("two concurrent runs with disjoint frames keep each other's entries", "[render]") {
    const auto dir = test::freshOutputDir("manifest_merge");
    // Two writers commit interleaved: even and odd frames. Threads, not
    // processes: each commit opens the lock file itself, and flock excludes
    // separate open files in one process as it does across processes (a
    // fork() of this test process could deadlock under the sanitizers).
    std::vector<std::string> errors(2);
    std::vector<std::thread> writers;
    for (int parity = 0; parity < 2; ++parity) {
        writers.emplace_back([&dir, &errors, parity] {
            try {
                for (int frame = parity; frame < 60; frame += 2)
                    commitManifestEntry(dir, frame, {ContentHash().hex(), 0.0});
            } catch (const std::exception& e) {
                errors[static_cast<size_t>(parity)] = e.what();
            }
        });
    }
    for (std::thread& writer : writers)
        writer.join();
    CHECK(errors[0].empty());
    CHECK(errors[1].empty());
    const RenderManifest merged = RenderManifest::load(manifestFile(dir));
    CHECK(merged.frames().size() == 60);
    for (int frame = 0; frame < 60; ++frame)
        CHECK(merged.find(frame) != nullptr);
}

TEST_CASE("a damaged entry is left out and named, the others are kept", "[render]") {
    // One bad entry used to discard the whole manifest (every frame re-rendered).
    const std::string text = R"({"flypath_manifest": 1, "hash": "fnv1a-64", "frames": {
        "0": {"hash": "0123456789abcdef", "cpu_seconds": 0.25},
        "1": {"cpu_seconds": 0.5},
        "x": {"hash": "0123456789abcdef"},
        "-3": {"hash": "0123456789abcdef"},
        "99999999999": {"hash": "0123456789abcdef"},
        "4": {"hash": "0123\"456789abcde"},
        "5": {"hash": "0123456789abcdef", "cpu_seconds": ".nan"},
        "6": [1, 2],
        "7": {"hash": "fedcba9876543210"}}})";
    const RenderManifest manifest = RenderManifest::parse(text, "m.json");
    REQUIRE(manifest.frames().size() == 2);
    CHECK(manifest.find(0)->hash == "0123456789abcdef");
    CHECK(manifest.find(7)->hash == "fedcba9876543210");
    CHECK(manifest.dropped() == std::vector<std::string>{
                                    "frame 1: no hash",
                                    "'x' is not a frame number",
                                    "'-3' is not a frame number",
                                    "'99999999999' is not a frame number",
                                    "frame 4: hash '0123\"456789abcde' is not 16 hex digits",
                                    "frame 5: cpu_seconds is not a number >= 0",
                                    "frame 6: not an object",
                                });
    CHECK(describeDroppedEntries(manifest, "out/manifest.json") ==
          "out/manifest.json: left out 7 damaged entries (frame 1: no hash, 'x' is not a frame "
          "number, '-3' is not a frame number, '99999999999' is not a frame number, frame 4: "
          "hash '0123\"456789abcde' is not 16 hex digits, ...); their frames render again");
    CHECK(describeDroppedEntries(RenderManifest::parse(manifest.toJson(), "m.json"), "m.json")
              .empty());
}

TEST_CASE("a manifest of another version is refused and never overwritten", "[render]") {
    const std::string future = R"({"flypath_manifest": 99, "frames": {}})";
    CHECK_THROWS_AS(RenderManifest::parse(future, "m.json"), UnknownManifestVersion);
    CHECK_THROWS_WITH(RenderManifest::parse(future, "m.json"),
                      Catch::Contains("'m.json' is a render manifest of version 99") &&
                          Catch::Contains("reads and writes version 1 only"));
    CHECK_THROWS_AS(RenderManifest::parse(R"({"flypath_manifest": "one", "frames": {}})", "m"),
                    UnknownManifestVersion);

    const auto dir = test::freshOutputDir("manifest_future");
    { std::ofstream(manifestFile(dir)) << future; }
    CHECK_THROWS_AS(commitManifestEntry(dir, 3, {ContentHash().hex(), 0.0}),
                    UnknownManifestVersion);
    std::ifstream in(manifestFile(dir));
    const std::string kept{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    CHECK(kept == future);
}

TEST_CASE("lock-free mode: each run writes its own fragment, readers merge them", "[render]") {
    namespace fs = std::filesystem;
    const fs::path dir = test::freshOutputDir("manifest_test/fragments");
    const std::string a = "aaaaaaaaaaaaaaaa";
    const std::string b = "bbbbbbbbbbbbbbbb";
    const std::string c = "cccccccccccccccc";
    // A locked run wrote frames 0 and 1 earlier.
    commitManifestEntries(dir, {{0, {a, 0.5}}, {1, {a, 0.5}}});
    fs::last_write_time(manifestFile(dir),
                        fs::last_write_time(manifestFile(dir)) - std::chrono::seconds(10));
    // A lock-free run renders frame 1 again and frame 2: its fragment only.
    ManifestWriter writer(dir, true);
    writer.commit({{1, {b, 0.25}}});
    writer.commit({{2, {b, 0.25}}});  // the fragment keeps every entry of the run
    CHECK_FALSE(fs::exists(dir / ".lock.tmp"));
    REQUIRE(fs::is_directory(manifestFragmentsDir(dir)));
    const auto fragments =
        std::distance(fs::directory_iterator(manifestFragmentsDir(dir)), fs::directory_iterator());
    CHECK(fragments == 1);
    CHECK(RenderManifest::load(manifestFile(dir)).find(2) == nullptr);  // manifest.json untouched
    RenderManifest merged = loadOutputManifest(dir);
    REQUIRE(merged.frames().size() == 3);
    CHECK(merged.find(0)->hash == a);
    CHECK(merged.find(1)->hash == b);  // the newer file wins
    CHECK(merged.find(2)->hash == b);
    // A newer locked commit wins over the older fragment for its frame.
    commitManifestEntries(dir, {{2, {c, 0.1}}});
    merged = loadOutputManifest(dir);
    CHECK(merged.find(2)->hash == c);
    CHECK(merged.find(1)->hash == b);
    // A damaged fragment is skipped and named; the others stay.
    std::ofstream(manifestFragmentsDir(dir) / "broken.json") << "not json {";
    merged = loadOutputManifest(dir);
    CHECK(merged.frames().size() == 3);
    REQUIRE(merged.dropped().size() == 1);
    CHECK_THAT(merged.dropped().front(), Catch::Contains("broken.json"));
}

TEST_CASE("OutputDirLock holds OUTDIR/.lock while it lives and releases it when it goes",
          "[render]") {
    const auto dir = test::freshOutputDir("manifest_lock");
    // flock locks an open file description: another open of the same file
    // stands for another process.
    const auto lockedElsewhere = [&] {
        const int fd = ::open(OutputLayout(dir).lock().c_str(), O_RDWR | O_CLOEXEC);
        REQUIRE(fd >= 0);
        const bool locked = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
        ::close(fd);
        return locked;
    };
    {
        const OutputDirLock lock(dir);
        CHECK(lockedElsewhere());
    }
    CHECK_FALSE(lockedElsewhere());
}
