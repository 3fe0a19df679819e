#include <exception>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "render/content_hash.h"
#include "render/manifest.h"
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
